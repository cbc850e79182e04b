#!/usr/bin/env python3
"""Writes issue 11's environments and load-case decks into examples/loadcases/.

    /usr/bin/python3 examples/loadcases/generator/make_loadcases.py [-o DIR]

Each deck includes a bundled model (hbm_meshes/), its controllers (active decks) and an environment
include written here, and carries its pulse as curves of body acceleration. Gravity acts from t = 0;
every pulse starts at T_SETTLE (the end of the 300 ms gravity settling, which is also the end of the
controllers' hold phase TSTAT: they hold the settled posture). The vehicle is the reference frame:
the seat is fixed and the pulse is the inertial load of the vehicle's acceleration, so every
displacement is relative to the seat. The output depends only on the inputs (byte-identical files)."""

import argparse
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import env  # noqa: E402  (puts the occupant generator on the path)
import anthropometry  # noqa: E402
import occupant  # noqa: E402
from booster import CUSHION_ANGLE, booster_env  # noqa: E402
import driver  # noqa: E402
from kfile import curve, row  # noqa: E402

T_SETTLE = 300.0  # ms
SHORT_MS = 50.0  # ms, the default tests' shortened runs


def ramp_hold(peak, rate, hold):
    """0 -> peak at `rate` (g/s), then `hold` ms: points (ms after onset, g)."""
    t1 = 1000.0 * peak / rate
    return [(0.0, 0.0), (t1, peak), (t1 + hold, peak)]


# Child pulses (issue 11). Reading of the issue: the steering pulses rise to 0.3 g in about 0.2 s
# (1.5 g/s) and on to their peak at that rate; P1 (slow start) reaches 0.3 g only after 1.9 s and then
# rises at 1.5 g/s to its 0.8 g peak; P2 (fast start) reaches 0.3 g in 0.2 s like the plain pulses but
# then creeps to its 0.6 g peak over 1.7 s. So at equal peaks P1 has the slower onset than the 0.8 g
# pulse and P2 than the 0.6 g pulse. Every pulse holds its peak 500 ms. Braking: 1 g reached in 0.2 s.
CHILD_PULSES = {
    "brake1g": ("x", ramp_hold(1.0, 5.0, 600.0)),
    "steer08": ("y", ramp_hold(0.8, 1.5, 500.0)),
    "steer06": ("y", ramp_hold(0.6, 1.5, 500.0)),
    "P1": ("y", [(0.0, 0.0), (1900.0, 0.3), (1900.0 + 1000.0 * 0.5 / 1.5, 0.8), (1900.0 + 1000.0 * 0.5 / 1.5 + 500.0, 0.8)]),
    "P2": ("y", [(0.0, 0.0), (200.0, 0.3), (1900.0, 0.6), (2400.0, 0.6)]),
}


MS2 = 1.0 / 9.81  # g per m/s^2
JERK = 40.0 * MS2  # g/s: the braking pulses' onset, 40 m/s^3 [M: volunteer braking tests reach their
# level in 0.1-0.25 s]


def brake_steps(levels):
    """A braking pulse of constant levels: [(start ms, level m/s^2), ...], each level reached from the one
    before at JERK; points (ms after onset, g), the last level held to ADULT_RUN."""
    pts, g_prev = [(0.0, 0.0)], 0.0
    for t0, level in levels:
        g_to = level * MS2
        if t0 > pts[-1][0]:
            pts.append((t0, g_prev))
        pts.append((t0 + 1000.0 * abs(g_to - g_prev) / JERK, g_to))
        g_prev = g_to
    pts.append((ADULT_RUN, g_prev))
    return pts


ADULT_RUN = 1500.0  # ms after onset: the forward excursions of braking volunteers peak within ~1 s
# Adult driver braking from 50 km/h (issue 11): constant 3, 6 and 9.5 m/s^2; BAS+ (brake assist: the
# driver's 3 m/s^2 for 0.4 s, then full braking at 10 m/s^2); AUT (autonomous: 4 m/s^2 partial braking
# for 0.6 s, then full 10 m/s^2). The timings of BAS+ and AUT are hbm's reading [M]. From 50 km/h the car
# stops after 1.4 s at 9.5 m/s^2 (later at lower levels); the runs end 1.5 s after onset with the
# deceleration held (the stop is not modelled).
ADULT_PULSES = {
    "brake3": brake_steps([(0.0, 3.0)]),
    "brake6": brake_steps([(0.0, 6.0)]),
    "brake95": brake_steps([(0.0, 9.5)]),
    "BAS": brake_steps([(0.0, 3.0), (400.0, 10.0)]),
    "AUT": brake_steps([(0.0, 4.0), (600.0, 10.0)]),
}


AEB_SETTLE = 500.0  # ms of gravity before the AEB braking (issue 11)
AEB_DV = 15.0 / 3.6  # m/s: 1 g braking from 50 to 35 km/h
CRASH_T0 = (650.0, 830.0, 970.0)  # ms: the crash initiation times (issue 11)
CRASH_DV, CRASH_T = 35.0 / 3.6, 100.0  # m/s and ms: a half-sine 35 km/h frontal pulse of 100 ms [M]
FIRE_DELAY = 20.0  # ms after t0: pretensioner and airbag (issue 11)
CRASH_AFTER = 150.0  # ms of crash run after t0


def aeb_crash_pulse(t0):
    """1 g braking from AEB_SETTLE (onset 1 g/ms) until 15 km/h are gone, then, from t0, the crash pulse
    alone (the recorded crash pulse of a braking car includes its braking): points (ms after AEB_SETTLE, g)."""
    t_brake = 1000.0 * AEB_DV / 9.81  # ms at 1 g
    rel = t0 - AEB_SETTLE
    pts = [(0.0, 0.0), (1.0, 1.0)]
    if rel > t_brake + 1.0:
        pts += [(t_brake + 1.0, 1.0), (t_brake + 2.0, 0.0), (rel, 0.0)]
    else:
        pts += [(rel, 1.0)]
    peak = CRASH_DV * np.pi / (2.0 * CRASH_T * 1e-3) / 9.81  # g: the half-sine's peak for its delta-v
    for k in range(1, 21):
        tau = CRASH_T * k / 20.0
        pts.append((rel + tau, peak * np.sin(np.pi * tau / CRASH_T)))
    pts.append((rel + CRASH_AFTER, 0.0))
    return pts


def body_load_curves(axis, pulse, angle, lcid0, end, settle=None):
    """*LOAD_BODY_X/Y/Z with curves: gravity (from t = 0) and the inertial load of the pulse (from
    T_SETTLE) in the occupant's axes, turned from the vehicle's by `angle` about y. *LOAD_BODY_i with
    value c accelerates towards -i; the apparent acceleration is -g up + a_inertial."""
    fwd, up = env.vehicle_axes(angle)
    lat = np.array([0.0, 1.0, 0.0])  # inertial push towards +y: the child's inboard side, away from the shoulder belt
    d = {"x": fwd, "y": lat, None: np.zeros(3)}[axis]
    settle = T_SETTLE if settle is None else settle
    times = [0.0] + [settle + t for t, _ in pulse] + [end + 1000.0]
    vals = [0.0] + [v for _, v in pulse] + [pulse[-1][1]]
    out, lc = [], lcid0
    for k, name in enumerate("XYZ"):
        pts = [(t, env.G * (up[k] - v * d[k])) for t, v in zip(times, vals)]
        if all(abs(p[1]) < 1e-15 for p in pts):
            continue
        out.append(f"*LOAD_BODY_{name}\n" + row([lc, 1.0]) + curve(lc, pts, f"body load {name} (mm/ms^2): gravity and the pulse"))
        lc += 1
    return "".join(out)


def case_deck(title, model, controllers, env_file, axis, pulse, end, d3plot=20.0, hands_file=None,
              angle=CUSHION_ANGLE, settle=None):
    d = [f"*KEYWORD\n*TITLE\n{title}\n", f"*INCLUDE\n../../hbm_meshes/{model}/{model}.k\n"]
    if controllers:
        d.append(f"*INCLUDE\n../../hbm_meshes/{model}/{controllers}\n")
    d.append(f"*INCLUDE\n{env_file}\n")
    if hands_file:
        d.append(f"$ the hands held to the booster (about 100 N); delete this include to free them\n*INCLUDE\n{hands_file}\n")
    d.append(body_load_curves(axis, pulse, angle, 9001, end, settle))
    d.append("*CONTROL_TERMINATION\n" + row([float(end)]))
    d.append("*DATABASE_GLSTAT\n" + row([1.0]) + "*DATABASE_NODOUT\n" + row([1.0]))
    d.append("*DATABASE_BINARY_D3PLOT\n" + row([d3plot]) + "*END\n")
    return "".join(d)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--out", default=os.path.abspath(os.path.join(HERE, "..")))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    targets = anthropometry.load(os.path.join(env.ROOT, "hbm_meshes", "child6", "inputs.json"))
    body, _ = occupant.build(targets)
    text, hands, info = booster_env(body)
    files = {"child6_booster_env.k": text, "child6_booster_hands.k": hands}
    cases = {}
    for label, ctl in (("passive", None), ("active", "child6_active_attentive.k")):
        for name, end in (("gravity", T_SETTLE), ("gravity4s", 4000.0)):
            cases[f"child_{name}_{label}"] = (None, [(0.0, 0.0)], end)
        for name, (axis, pulse) in CHILD_PULSES.items():
            cases[f"child_{name}_{label}"] = (axis, pulse, T_SETTLE + pulse[-1][0])
        for key, (axis, pulse, end) in list(cases.items()):
            if key.endswith(label):
                files[f"{key}.k"] = case_deck(f"{key}: child6 {label} on the booster, {key.split('_')[1]}", "child6", ctl,
                                              "child6_booster_env.k", axis, pulse, end, hands_file="child6_booster_hands.k")
    envs = {"child6_booster_env.k": info}
    angle = {c: CUSHION_ANGLE for c in cases}
    env_of = {c: "child6_booster_env.k" for c in cases}
    # the adult driver: braking matrix, attentive and inattentive (active models)
    targets = anthropometry.load(os.path.join(env.ROOT, "hbm_meshes", "adult50m", "inputs.json"))
    body, _ = occupant.build(targets)
    text, dinfo = driver.driver_env(body, t_fire=None)
    files["adult50m_driver_env.k"] = text
    envs["adult50m_driver_env.k"] = dinfo
    for preset in ("attentive", "inattentive"):
        for name, pulse in ADULT_PULSES.items():
            key = f"adult_{name}_{preset}"
            cases[key] = ("x", pulse, T_SETTLE + pulse[-1][0])
            angle[key], env_of[key] = driver.RECLINE, "adult50m_driver_env.k"
            files[f"{key}.k"] = case_deck(f"{key}: adult50m driver, {preset}, {name}", "adult50m",
                                          f"adult50m_active_{preset}.k", "adult50m_driver_env.k", "x", pulse,
                                          cases[key][2], angle=driver.RECLINE)
    # AEB then crash: one continuous run per crash initiation time, pretensioner and airbag fired 20 ms
    # after t0 (each its own environment file: the firing time is in its curves and sensor)
    settle = {c: T_SETTLE for c in cases}
    crash_t0 = {}
    for t0 in CRASH_T0:
        env_name = f"adult50m_driver_env_fire{t0 + FIRE_DELAY:.0f}.k"
        text, finfo = driver.driver_env(body, t_fire=t0 + FIRE_DELAY)
        files[env_name] = text
        envs[env_name] = finfo
        key = f"adult_aeb_crash_t{t0:.0f}"
        pulse = aeb_crash_pulse(t0)
        cases[key] = ("x", pulse, t0 + CRASH_AFTER)
        angle[key], settle[key] = driver.RECLINE, AEB_SETTLE
        files[f"{key}.k"] = case_deck(f"{key}: adult50m driver, attentive, AEB 1 g braking then a 35 km/h crash at {t0:.0f} ms",
                                      "adult50m", "adult50m_active_attentive.k", env_name, "x", pulse, t0 + CRASH_AFTER,
                                      d3plot=5.0, angle=driver.RECLINE, settle=AEB_SETTLE)
        env_of[key] = env_name
        crash_t0[key] = t0
    manifest = {k[:-2]: {"deck": k, "end_ms": float(v[2]), "pulse_axis": v[0], "pulse_g": v[1], "settle_ms": settle[k[:-2]],
                         "angle_deg": angle[k[:-2]], "environment": env_of[k[:-2]], "crash_t0_ms": crash_t0.get(k[:-2])}
                for k, v in ((f"{c}.k", cases[c]) for c in sorted(cases))}
    # Decks that are the same deck over their first SHORT_MS (the same includes, and gravity alone: every
    # pulse starts after it) share one shortened run in the default tests: the gravity deck of the group
    # (test loadcases_short_groups runs two members of each group a few ms and compares them bitwise).
    groups = {}
    for name in sorted(manifest, key=lambda n: (manifest[n]["pulse_axis"] is not None, n)):
        head = "".join(line for line in files[manifest[name]["deck"]].splitlines(True)
                       if line.startswith(("*INCLUDE", "../", "child6_", "adult5")))
        key = head + str(manifest[name]["pulse_axis"] is None or SHORT_MS < manifest[name]["settle_ms"])
        manifest[name]["short_run"] = groups.setdefault(key, name)
    manifest = {"cases": manifest, "environments": envs}
    files["cases.json"] = json.dumps(manifest, indent=1, sort_keys=True) + "\n"
    for name, t in files.items():
        with open(os.path.join(a.out, name), "w") as f:
            f.write(t)
    print(json.dumps(info, indent=1))


if __name__ == "__main__":
    main()
