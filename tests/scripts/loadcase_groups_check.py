#!/usr/bin/python3
"""The shortened-run groups of examples/loadcases/cases.json are what they claim: decks that share a
shortened run ("short_run") compute the same first milliseconds. For every group with more than one
deck, the representative and the member whose pulse starts earliest are run for --ms (hbm solve
--end-time) and their /nodout coordinates and /glstat energies must be bitwise identical.

    loadcase_groups_check.py HBM CASES_JSON OUT_DIR [--ms 3]"""

import argparse
import json
import os
import subprocess
import sys

import h5py
import numpy as np


def run(hbm, deck, out, ms):
    subprocess.run([hbm, "solve", deck, "--out", out, "--end-time", str(ms), "-q", "-t", "1"], check=True,
                   stdout=subprocess.DEVNULL)
    with h5py.File(os.path.join(out, "history.h5"), "r") as f:
        return f["nodout"]["coordinates"][:], f["glstat"]["total_energy"][:]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hbm")
    ap.add_argument("cases")
    ap.add_argument("out")
    ap.add_argument("--ms", type=float, default=3.0)
    a = ap.parse_args()
    with open(a.cases) as f:
        cases = json.load(f)["cases"]
    folder = os.path.dirname(os.path.abspath(a.cases))
    groups = {}
    for name, c in cases.items():
        groups.setdefault(c["short_run"], []).append(name)
    ok = True
    for rep, members in sorted(groups.items()):
        others = sorted((m for m in members if m != rep), key=lambda m: (cases[m]["settle_ms"], m))
        if not others:
            continue
        x0, e0 = run(a.hbm, os.path.join(folder, cases[rep]["deck"]), os.path.join(a.out, rep), a.ms)
        x1, e1 = run(a.hbm, os.path.join(folder, cases[others[0]]["deck"]), os.path.join(a.out, others[0]), a.ms)
        same = x0.shape == x1.shape and np.array_equal(x0, x1) and np.array_equal(e0, e1)
        print(f"group {rep} ({len(members)} decks): {others[0]} {'identical' if same else 'DIFFERS'} over {a.ms} ms")
        ok &= same
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
