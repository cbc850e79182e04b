#!/usr/bin/env python3
"""Figures of issue 11's load cases from their runs: the table in docs/load-cases.md.

    /usr/bin/python3 examples/loadcases/generator/report.py RUNS [--cases examples/loadcases/cases.json]
                     [--markdown FILE]

RUNS holds one folder per case (hbm solve --out RUNS/<case>), as examples/loadcases/run_cases.sh writes
them. Displacements are relative to the seat (the vehicle is the reference frame: the seat is fixed) in
vehicle axes (forward, lateral towards the child's inboard side +y, up), measured from the settled
position at the pulse onset (gravity cases: from t = 0). Peaks are the largest magnitudes over the run
after that time, with their times. Shoulder-belt slip-off: the belt's centre line point nearest the
outboard shoulder joint centre (SHOULDER_R) lies farther from T1, along the T1-to-shoulder line, than the
shoulder joint centre itself (the belt has slid off the shoulder onto the arm). Prints the table
(markdown) and writes it to FILE when given."""

import argparse
import json
import os
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from env import vehicle_axes  # noqa: E402


def vehicle(d, angle):
    """d in vehicle axes (forward, lateral, up); `angle`: cases.json angle_deg (env.vehicle_axes)."""
    fwd, up = vehicle_axes(angle)
    return np.stack([d @ fwd, d[..., 1], d @ up], axis=-1)


def contact_force(run, cid):
    """(time, |slave force|) of contact interface `cid` from /rcforc."""
    with h5py.File(os.path.join(run, "history.h5"), "r") as f:
        r = f["rcforc"]
        k = list(r["ids"][:]).index(cid)
        return r["time"][:], np.linalg.norm(r["slave_force"][:, k, :], axis=1)


def load(run):
    with h5py.File(os.path.join(run, "history.h5"), "r") as f:
        n = f["nodout"]
        ids = n["ids"][:]
        names = [x.decode() if isinstance(x, bytes) else str(x) for x in n.attrs["names"]]
        t, x = n["time"][:], n["coordinates"][:]
        g = f["glstat"]
        ratio = g["energy_ratio"][:]
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    by_name = {s.split()[0]: k for k, s in enumerate(names) if s}
    by_id = {int(i): k for k, i in enumerate(ids)}
    return t, x, by_name, by_id, ratio, summary


def peak(t, d, i0):
    """Largest |component| of d (T, 3) after index i0 per component: (value, time)."""
    out = []
    for c in range(3):
        k = i0 + int(np.argmax(np.abs(d[i0:, c])))
        out.append((float(d[k, c]), float(t[k])))
    return out


def slip_off(t, x, by_name, by_id, centre, i0):
    if not centre or any(c not in by_id for c in centre):
        return None
    s, t1 = x[:, by_name["SHOULDER_R"]], x[:, by_name["T1"]]
    belt = x[:, [by_id[c] for c in centre]]
    for k in range(i0, len(t)):
        u = s[k] - t1[k]
        L = np.linalg.norm(u)
        u /= L
        j = int(np.argmin(np.linalg.norm(belt[k] - s[k], axis=1)))
        if (belt[k, j] - t1[k]) @ u > L:
            return float(t[k])
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs")
    ap.add_argument("--cases", default=os.path.join(HERE, "..", "cases.json"))
    ap.add_argument("--markdown")
    a = ap.parse_args()
    with open(a.cases) as f:
        manifest = json.load(f)
    child = ["| case | end (ms) | nasion fwd / lat / up (mm @ ms) | forehead fwd / lat / up | upper sternum fwd / lat / up "
             "| booster lat | shoulder belt slip-off | energy ratio | wall (s), cycles |",
             "|---|---|---|---|---|---|---|---|---|"]
    adult = ["| case | end (ms) | head CG fwd (mm @ ms) | head CG down | T1 fwd | pelvis (H-point) fwd | energy ratio "
             "| wall (s), cycles |", "|---|---|---|---|---|---|---|---|"]
    crash = ["| case | t0 (ms) | head fwd / down at t0 (mm) | head to wheel centre at t0 (mm) | head velocity at t0 "
             "(m/s fwd) | peak mid-sternum deflection (mm @ ms) | peak airbag contact force (kN @ ms) | energy ratio "
             "| wall (s), cycles |", "|---|---|---|---|---|---|---|---|---|"]
    found = 0
    for case, c in sorted(manifest["cases"].items()):
        run = os.path.join(a.runs, case)
        if not os.path.exists(os.path.join(run, "summary.json")):
            continue
        found += 1
        env = manifest["environments"][c["environment"]]
        t, x, by_name, by_id, ratio, summary = load(run)
        onset = c["settle_ms"] if c["pulse_axis"] else 0.0
        i0 = min(int(np.searchsorted(t, onset)), len(t) - 1)
        disp = lambda k: vehicle(x[:, k] - x[i0, k], c["angle_deg"])
        term = summary["termination"]
        tail = [f"{ratio.min():.4f}..{ratio.max():.4f}" + ("" if term == "normal" else f" ({term})"),
                f"{summary['wall_seconds']:.0f}, {summary['cycles']}"]
        if case.startswith("child"):
            cells = []
            for name in ("NASION", "FOREHEAD", "STERNUM_UPPER"):
                cells.append(" / ".join(f"{v:+.0f} @ {tt:.0f}" for v, tt in peak(t, disp(by_name[name]), i0)))
            b = env["booster_node"]
            if b in by_id:
                v, tt = peak(t, disp(by_id[b]), i0)[1]
                cells.append(f"{v:+.0f} @ {tt:.0f}")
            else:
                cells.append("-")
            so = slip_off(t, x, by_name, by_id, env["shoulder_centre_nodes"], i0)
            cells.append("-" if so is None else (f"yes, {so:.0f} ms" if so is not False else "no"))
            child.append(f"| {case} | {t[-1]:.0f} | " + " | ".join(cells + tail) + " |")
        elif c.get("crash_t0_ms") is not None:
            t0 = c["crash_t0_ms"]
            k0 = min(int(np.searchsorted(t, t0)), len(t) - 1)
            hd = disp(by_name["HEAD_CG"])[k0]
            w = env["wheel_centre_node"]
            dist = float(np.linalg.norm(x[k0, by_name["HEAD_CG"]] - x[k0, by_id[w]])) if w in by_id else float("nan")
            v = vehicle(np.gradient(x[:, by_name["HEAD_CG"]], t, axis=0), c["angle_deg"])[k0, 0]  # mm/ms = m/s
            chest = np.linalg.norm(x[:, by_name["STERNUM_MID"]] - x[:, by_name["SPINE_MID"]], axis=1)
            defl = chest[0] - chest
            kd = k0 + int(np.argmax(defl[k0:]))
            tf, F = contact_force(run, env["contacts"]["airbag_skin"])
            kf = int(np.argmax(F))
            crash.append(f"| {case} | {t0:.0f} | {hd[0]:+.0f} / {-hd[2]:+.0f} | {dist:.0f} | {v:+.2f} | "
                         f"{defl[kd]:.1f} @ {t[kd]:.0f} | {F[kf]:.2f} @ {tf[kf]:.0f} | " + " | ".join(tail) + " |")
        else:
            head = peak(t, disp(by_name["HEAD_CG"]), i0)
            cells = [f"{head[0][0]:+.0f} @ {head[0][1]:.0f}", f"{-head[2][0]:+.0f} @ {head[2][1]:.0f}"]
            for name in ("T1", "H_POINT"):
                v, tt = peak(t, disp(by_name[name]), i0)[0]
                cells.append(f"{v:+.0f} @ {tt:.0f}")
            adult.append(f"| {case} | {t[-1]:.0f} | " + " | ".join(cells + tail) + " |")
    rows = []
    for table in (child, adult, crash):
        if len(table) > 2:
            rows += ([""] if rows else []) + table
    text = "\n".join(rows) + "\n"
    print(text)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(text)
    sys.exit(0 if found else 1)


if __name__ == "__main__":
    main()
