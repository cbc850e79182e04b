#!/usr/bin/env python3
"""hbm's parametric occupant generator.

    python3 hbm_meshes/generator/occupant.py hbm_meshes/<model>/inputs.json [-o DIR]

Writes DIR/<name>.k (the passive model: mesh, materials, joints, muscles, reference points, segment sets),
DIR/<name>_active_attentive.k and DIR/<name>_active_inattentive.k (the posture controllers, to include
after the model), DIR/gravity_passive.k and DIR/gravity_active.k (3 s of gravity on a rigid flat seat
with a backrest), DIR/headneck_{flexion,extension}.k and DIR/spine_{flexion,extension}.k (the isolated
head-neck and thoracolumbar skeletons, the head rotated 0.5 rad, T1 0.3 rad) and DIR/<name>_report.json
(targets and what the mesh gives). DIR defaults to the inputs' folder. The output depends only on the inputs: the same inputs give byte-identical files.
"""

import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import anthropometry  # noqa: E402
import massbal  # noqa: E402
import muscles  # noqa: E402
import flexion  # noqa: E402
import parts as P  # noqa: E402
import seat  # noqa: E402
from body import Body  # noqa: E402
from layout import Layout  # noqa: E402
from write import write_model  # noqa: E402


FLEXION_ANGLE = 0.5  # rad, the isolated head-neck test's head rotation (29 degrees)
SPINE_FLEXION_ANGLE = 0.3  # rad, the isolated thoracolumbar spine's T1 rotation (17 degrees over 17 levels)


def build(targets):
    lay = Layout(targets)
    body = Body(targets, lay)
    m = body.mesh
    for pid, title, kind, sec, mat, seg in (
            (P.HEAD, "HEAD", "shell", P.S_HEAD, P.M_RIGID, "head_neck"),
            (P.NECK_FLESH, "NECK_FLESH", "solid", P.S_SOLID, P.M_FLESH, "head_neck"),
            (P.TORSO_FLESH, "TORSO_FLESH", "solid", P.S_SOLID, P.M_FLESH, "trunk"),
            (P.THORAX_ORGANS, "THORAX_ORGANS", "solid", P.S_SOLID, P.M_THORAX, "trunk"),
            (P.ABDOMEN_ORGANS, "ABDOMEN_ORGANS", "solid", P.S_SOLID, P.M_ABDOMEN, "trunk"),
            (P.BUTTOCK_FLESH, "BUTTOCK_FLESH", "solid", P.S_SOLID, P.M_FLESH, "trunk"),
            (P.RIBS, "RIBS", "shell", P.S_RIB, P.M_RIB, "trunk"),
            (P.CARTILAGE, "COSTAL_CARTILAGE", "shell", P.S_CARTILAGE, P.M_CARTILAGE, "trunk"),
            (P.STERNUM, "STERNUM", "shell", P.S_STERNUM, P.M_STERNUM, "trunk"),
            (P.INTERCOSTAL, "INTERCOSTAL", "shell", P.S_INTERCOSTAL, P.M_INTERCOSTAL, "trunk"),
            (P.PELVIS, "PELVIS", "solid", P.S_SOLID, P.M_RIGID, "lower_trunk")):
        m.part(pid, title, kind, sec, mat, seg)
    for name in [f"C{k}" for k in range(1, 8)] + [f"T{k}" for k in range(1, 13)] + [f"L{k}" for k in range(1, 6)]:
        m.part(P.vertebra_part(name), name, "solid", P.S_SOLID, P.M_RIGID, "spine")
    s = body.s
    m.density.update({P.M_FLESH: 1.0e-6, P.M_THORAX: 0.9e-6, P.M_ABDOMEN: 1.0e-6, P.M_RIB: 2.0e-6,
                      P.M_CARTILAGE: 1.1e-6, P.M_STERNUM: 2.0e-6, P.M_INTERCOSTAL: 1.0e-6})
    m.thickness.update({P.S_BONE_SHELL: 2.0, P.S_HEAD: 3.0, P.S_STERNUM: 6.0 * s, P.S_INTERCOSTAL: 3.0 * s,
                        P.S_RIB: 7.0 * s, P.S_CARTILAGE: 7.0 * s})
    body.torso()
    body.head()
    body.neck()
    body.limbs()
    body.landmarks()
    muscles.add(body)
    report = massbal.balance(body)
    return body, report


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("inputs")
    ap.add_argument("-o", "--out")
    a = ap.parse_args()
    targets = anthropometry.load(a.inputs)
    out = a.out or os.path.dirname(os.path.abspath(a.inputs))
    os.makedirs(out, exist_ok=True)
    body, report = build(targets)
    deck = write_model(body)
    base = os.path.join(out, targets.name)
    with open(base + ".k", "w") as f:
        f.write(deck.text())
    for preset, label in ((1, "attentive"), (2, "inattentive")):
        with open(f"{base}_active_{label}.k", "w") as f:
            f.write(muscles.controllers(body, preset))
    for label, ctl in (("passive", None), ("active", f"{targets.name}_active_attentive.k")):
        with open(os.path.join(out, f"gravity_{label}.k"), "w") as f:
            f.write(seat.gravity_deck(body, f"{targets.name}.k", ctl, 3000.0,
                                      f"{targets.name}: {label}, gravity on a rigid flat seat with backrest, reclined {seat.RECLINE:g} deg, 3 s"))
    for chain, angle in (("headneck", FLEXION_ANGLE), ("spine", SPINE_FLEXION_ANGLE)):
        for label, sign in (("flexion", 1.0), ("extension", -1.0)):
            with open(os.path.join(out, f"{chain}_{label}.k"), "w") as f:
                f.write(flexion.flexion_deck(body, sign * angle, chain))
    counts = {k: sum(len(p.elements) for p in body.mesh.parts.values() if p.kind == k) for k in ("solid", "shell", "beam")}
    summary = {"name": targets.name, "nodes": len(body.mesh.x), "elements": counts, "segments": report,
               "centre_corrections_mm": body.centre_shifts, "muscles": len(body.muscles)}
    with open(base + "_report.json", "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)
        f.write("\n")
    print(json.dumps(summary, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
