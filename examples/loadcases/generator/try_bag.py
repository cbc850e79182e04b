#!/usr/bin/env python3
"""Writes a deck of the driver airbag alone (airbag.py, held on its retainer, no wheel, no occupant, no
gravity), fired at --t-fire, and runs `hbm check` and (with --solve T) a solve: the bag's deployment
without the rest of the driver's environment, for tuning the bag.

    /usr/bin/python3 examples/loadcases/generator/try_bag.py [--t-fire 1] [--solve 30] [--set SCALE=0.9] [-o DIR]
"""

import argparse
import ast
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import env  # noqa: E402
import airbag  # noqa: E402
from kfile import row  # noqa: E402

HBM = os.environ.get("HBM", "/work/main/build/hbm")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--t-fire", type=float, default=1.0)
    ap.add_argument("--solve", type=float, default=0.0, help="end time (ms) of a solve after the check")
    ap.add_argument("-o", "--out", default=None)
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="override an airbag.py constant (a Python literal), e.g. --set SCALE=0.9")
    a = ap.parse_args()
    for kv in a.set:
        name, value = kv.split("=", 1)
        setattr(airbag, name, ast.literal_eval(value))
    out = a.out or tempfile.mkdtemp(prefix="bag_")
    os.makedirs(out, exist_ok=True)
    e = env.Env()
    info, bag_text = airbag.driver_airbag(e, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], a.t_fire)
    end = a.solve or 30.0
    deck = ("*KEYWORD\n*TITLE\ndriver airbag alone\n" + e.text() + bag_text
            + "*CONTROL_TERMINATION\n" + row([float(end)]) + "*DATABASE_GLSTAT\n" + row([0.25])
            + "*DATABASE_BINARY_D3PLOT\n" + row([2.0]) + "*END\n")
    path = os.path.join(out, "bag.k")
    with open(path, "w") as f:
        f.write(deck)
    print(out, info)
    r = subprocess.run([HBM, "check", path], capture_output=True, text=True)
    print(r.stdout[-2000:], r.stderr[-2000:])
    if a.solve and r.returncode == 0:
        t0 = time.time()
        r = subprocess.run([HBM, "solve", path, "--out", os.path.join(out, "run"), "-q", "-t", "1"], capture_output=True, text=True)
        print(r.stdout[-3000:], r.stderr[-3000:], f"wall {time.time() - t0:.1f} s")


if __name__ == "__main__":
    main()
