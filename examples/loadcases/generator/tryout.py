"""What the tuning scripts try_bag.py and try_driver.py share: their common options (--t-fire,
--solve, -o, --set overrides of airbag.py constants) and the check-then-solve of the deck they write."""

import ast
import os
import subprocess
import tempfile
import time

import airbag
import env

HBM = os.environ.get("HBM", os.path.join(env.ROOT, "build", "hbm"))


def add_options(ap, t_fire, t_fire_help="ms"):
    ap.add_argument("--t-fire", type=float, default=t_fire, help=t_fire_help)
    ap.add_argument("--solve", type=float, default=0.0, help="end time (ms) of a solve after the check")
    ap.add_argument("-o", "--out", default=None)
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="override an airbag.py constant (a Python literal), e.g. --set SCALE=0.9")


def setup(a, prefix):
    """Applies the --set overrides; returns the output folder (made)."""
    for kv in a.set:
        name, value = kv.split("=", 1)
        setattr(airbag, name, ast.literal_eval(value))
    out = a.out or tempfile.mkdtemp(prefix=prefix)
    os.makedirs(out, exist_ok=True)
    return out


def check_and_solve(path, out, solve, tail):
    """`hbm check` of the deck at `path`, then (solve > 0, check passed) a one-thread solve into out/run;
    prints the last `tail` characters of each."""
    r = subprocess.run([HBM, "check", path], capture_output=True, text=True)
    print(r.stdout[-tail:], r.stderr[-tail:])
    if solve and r.returncode == 0:
        t0 = time.time()
        r = subprocess.run([HBM, "solve", path, "--out", os.path.join(out, "run"), "-q", "-t", "1"], capture_output=True, text=True)
        print(r.stdout[-3000:], r.stderr[-3000:], f"wall {time.time() - t0:.1f} s")
