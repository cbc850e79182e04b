#!/usr/bin/python3
"""Issue 10's gravity check of a bundled model: the passive run slumps, the active run holds its head.

    gravity_settle_check.py PASSIVE_RUN ACTIVE_RUN [--settle 300] [--rest 200 2] [--drop 20] [--hold 10]

Each RUN is the output folder of `hbm solve hbm_meshes/<model>/gravity_{passive,active}.k`. The head
(HEAD_CG of /nodout) of the active run is measured from where it settled: the first output time after
--settle ms (the end of the controllers' hold phase, TSTAT 300 ms, when they take over) at which it
has moved less than --rest MM over the preceding --rest MS (it comes to rest after the take-over's
transient). The figures from the --settle time itself are printed as well. Passes when
the passive head has dropped (down, in z) by at least --drop mm from the start by the end, the active
head stays within --hold mm of its settled position over the rest of the run, and both runs end with
an energy ratio in
[0.97, 1.03] (from glstat: total energy / (initial + external work), which hbm writes as energy_ratio)
after normal termination (hbm ends a run with a negative volume as an error termination). Prints the
figures of each run.
"""

import argparse
import json
import sys

import h5py
import numpy as np


def head_track(run):
    with h5py.File(f"{run}/history.h5", "r") as f:
        n = f["nodout"]
        names = [x.decode() if isinstance(x, bytes) else str(x) for x in n.attrs["names"]]
        k = next(i for i, s in enumerate(names) if s.split()[0].upper() == "HEAD_CG")
        t = n["time"][:]
        x = n["coordinates"][:, k, :]
        g = f["glstat"]
        ratio = g["energy_ratio"][:]
        gt = g["time"][:]
    return t, x, gt, ratio


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("passive")
    ap.add_argument("active")
    ap.add_argument("--settle", type=float, default=300.0)
    ap.add_argument("--rest", type=float, nargs=2, default=(200.0, 2.0), metavar=("MS", "MM"))
    ap.add_argument("--drop", type=float, default=20.0)
    ap.add_argument("--hold", type=float, default=10.0)
    a = ap.parse_args()
    ok = True
    for label, run in (("passive", a.passive), ("active", a.active)):
        with open(f"{run}/summary.json") as f:
            summary = json.load(f)
        # hbm stops with an error termination on a negative volume (or any other failure)
        print(f"{label}: termination {summary['termination']}, {summary['cycles']} cycles, "
              f"{summary['wall_seconds']:.0f} s wall on {summary['threads']} thread(s)")
        ok &= summary["termination"] == "normal"
        t, x, gt, ratio = head_track(run)
        i_settle = int(np.searchsorted(t, a.settle))
        i0 = i_settle
        if label == "active":
            win, tol = a.rest
            i0 = next((i for i in range(i_settle, len(t)) if t[i] - win >= a.settle and
                       np.linalg.norm(x[np.searchsorted(t, t[i] - win):i + 1] - x[i], axis=1).max() < tol), None)
            if i0 is None:
                print("active: the head never came to rest")
                sys.exit(1)
            ds = np.linalg.norm(x[i_settle:] - x[i_settle], axis=1)
            print(f"active: from {t[i_settle]:.0f} ms: largest deviation {ds.max():.1f} mm, at the end {ds[-1]:.1f} mm; "
                  f"at rest ({tol:g} mm over {win:g} ms) from {t[i0]:.0f} ms")
        d = x[i0:] - x[i0]
        dev = np.linalg.norm(d, axis=1)
        after = ratio[np.searchsorted(gt, a.settle):]
        print(f"{label}: head at {t[i0]:.0f} ms {np.round(x[i0], 1)}; at {t[-1]:.0f} ms moved "
              f"x {d[-1, 0]:+.1f} y {d[-1, 1]:+.1f} z {d[-1, 2]:+.1f} mm; largest deviation {dev.max():.1f} mm; "
              f"energy ratio after settling {after.min():.4f}..{after.max():.4f}")
        ok &= 0.97 <= after.min() and after.max() <= 1.03
        if label == "passive":
            drop = x[0, 2] - x[-1, 2]
            print(f"passive: head dropped {drop:.1f} mm from the start")
            ok &= drop >= a.drop
        else:
            ok &= dev.max() <= a.hold
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
