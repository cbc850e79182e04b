#!/usr/bin/env python3
"""Writes a test deck of the driver environment (driver.py) with gravity into a folder and runs
`hbm check` on it (and, with --solve T, a short solve), for the verification of the environment.

    /usr/bin/python3 examples/loadcases/generator/try_driver.py [--model adult50m] [--t-fire 5] [--solve 40] [--set SCALE=0.9] [-o DIR]
"""

import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import env  # noqa: E402  (puts the occupant generator on the path)
import anthropometry  # noqa: E402
import occupant  # noqa: E402
from driver import RECLINE, driver_env  # noqa: E402
from kfile import row  # noqa: E402
from make_loadcases import body_load_curves  # noqa: E402
import tryout  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", default="adult50m")
    tryout.add_options(ap, 5.0, "ms; negative: no firing (braking)")
    a = ap.parse_args()
    out = tryout.setup(a, "driver_")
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
    tryout.check_and_solve(path, out, a.solve, 4000)


if __name__ == "__main__":
    main()
