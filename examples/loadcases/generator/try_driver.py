#!/usr/bin/env python3
"""Writes a test deck of the driver environment (driver.py) with gravity into a folder and runs
`hbm check` on it (and, with --solve T, a short solve), for the verification of the environment.

    /usr/bin/python3 examples/loadcases/generator/try_driver.py [--model adult50m] [--t-fire 5] [--solve 40] [--set SCALE=0.9] [-o DIR]
"""

import argparse
import ast
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import env  # noqa: E402  (puts the occupant generator on the path)
import airbag  # noqa: E402
import anthropometry  # noqa: E402
import occupant  # noqa: E402
from driver import RECLINE, driver_env  # noqa: E402
from kfile import row  # noqa: E402
from make_loadcases import body_load_curves  # noqa: E402

HBM = os.environ.get("HBM", "/work/main/build/hbm")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", default="adult50m")
    ap.add_argument("--t-fire", type=float, default=5.0, help="ms; negative: no firing (braking)")
    ap.add_argument("--solve", type=float, default=0.0, help="end time (ms) of a solve after the check")
    ap.add_argument("-o", "--out", default=None)
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="override an airbag.py constant (a Python literal), e.g. --set SCALE=0.9")
    a = ap.parse_args()
    for kv in a.set:
        name, value = kv.split("=", 1)
        setattr(airbag, name, ast.literal_eval(value))
    out = a.out or tempfile.mkdtemp(prefix="driver_")
    os.makedirs(out, exist_ok=True)
    body, _ = occupant.build(anthropometry.load(os.path.join(env.ROOT, "hbm_meshes", a.model, "inputs.json")))
    t_fire = a.t_fire if a.t_fire >= 0 else None
    text, info = driver_env(body, t_fire)
    with open(os.path.join(out, "driver_env.k"), "w") as f:
        f.write(text)
    end = a.solve or 40.0
    deck = (f"*KEYWORD\n*TITLE\n{a.model} driver test, gravity, t_fire {t_fire}\n"
            f"*INCLUDE\n{os.path.join(env.ROOT, 'hbm_meshes', a.model, a.model + '.k')}\n*INCLUDE\ndriver_env.k\n"
            + body_load_curves(None, [(0.0, 0.0)], RECLINE, 9001, end)
            + "*CONTROL_TERMINATION\n" + row([float(end)]) + "*DATABASE_GLSTAT\n" + row([0.5])
            + "*DATABASE_NODOUT\n" + row([0.5]) + "*DATABASE_BINARY_D3PLOT\n" + row([5.0]) + "*END\n")
    path = os.path.join(out, "driver_test.k")
    with open(path, "w") as f:
        f.write(deck)
    with open(os.path.join(out, "info.json"), "w") as f:
        json.dump(info, f, indent=1)
    print(out)
    r = subprocess.run([HBM, "check", path], capture_output=True, text=True)
    print(r.stdout[-4000:], r.stderr[-4000:])
    if a.solve and r.returncode == 0:
        t0 = time.time()
        r = subprocess.run([HBM, "solve", path, "--out", os.path.join(out, "run"), "-q", "-t", "1"], capture_output=True, text=True)
        print(r.stdout[-3000:], r.stderr[-3000:], f"wall {time.time() - t0:.1f} s")


if __name__ == "__main__":
    main()
