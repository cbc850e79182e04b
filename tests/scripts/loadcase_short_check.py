#!/usr/bin/python3
"""Issue 11's shortened load-case run check: the first 50 ms of a deck (hbm solve --end-time 50).

    loadcase_short_check.py RUN [--end 50]

Passes when the run ended normally at --end, its energy ratio stayed in [0.97, 1.03] (hbm's glstat
ratio, total energy over initial energy plus external work), the belt came under tension (gravity
alone pulls the occupant into it: the largest belt element force is above 1 N) without any element
force above 1 kN (no locked-in initial overlap), and no reference point of the occupant moved more
than 30 mm in 50 ms (settling into the seat and the belt takes a few millimetres; a run that launches
the occupant does not stay within it)."""

import argparse
import json
import sys

import h5py
import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--end", type=float, default=50.0)
    a = ap.parse_args()
    with open(f"{a.run}/summary.json") as f:
        s = json.load(f)
    ok = s["termination"] == "normal" and abs(s["end_time"] - a.end) < 0.01 * a.end
    with h5py.File(f"{a.run}/history.h5", "r") as f:
        ratio = f["glstat"]["energy_ratio"][:]
        n = f["nodout"]
        names = [x.decode() if isinstance(x, bytes) else str(x) for x in n.attrs["names"]]
        named = [k for k, nm in enumerate(names) if nm]
        d = n["coordinates"][:, named, :] - n["coordinates"][0, named, :]
        moved = float(np.linalg.norm(d, axis=2).max())
        belt = f["sbtout"]["belt_force"][:] if "sbtout" in f else np.zeros((1, 1))
    fmax = float(np.abs(belt).max())
    print(f"{a.run}: termination {s['termination']} at {s['end_time']:.3f}, {s['cycles']} cycles, "
          f"{s['wall_seconds']:.0f} s; energy ratio {ratio.min():.5f}..{ratio.max():.5f}; largest belt force "
          f"{1000 * fmax:.1f} N; reference points moved at most {moved:.1f} mm")
    ok &= 0.97 <= ratio.min() and ratio.max() <= 1.03
    ok &= 1e-3 < fmax < 1.0
    ok &= moved < 30.0
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
