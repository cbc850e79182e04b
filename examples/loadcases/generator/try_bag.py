#!/usr/bin/env python3
"""Writes a deck of the driver airbag alone (airbag.py, held on its retainer, no wheel, no occupant, no
gravity), fired at --t-fire, and runs `hbm check` and (with --solve T) a solve: the bag's deployment
without the rest of the driver's environment, for tuning the bag.

    /usr/bin/python3 examples/loadcases/generator/try_bag.py [--t-fire 1] [--solve 30] [--set SCALE=0.9] [-o DIR]
"""

import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import env  # noqa: E402
import airbag  # noqa: E402
import tryout  # noqa: E402
from kfile import row  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    tryout.add_options(ap, 1.0)
    a = ap.parse_args()
    out = tryout.setup(a, "bag_")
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
    tryout.check_and_solve(path, out, a.solve, 2000)


if __name__ == "__main__":
    main()
