"""Mass balance: each segment's flesh mass from its mesh, the rest (bone, organs not meshed) on its rigid bodies.

hbm's rule for a rigid part with *PART_INERTIA is LS-DYNA's: the body's mass, centre and inertia are the
card's, and the nodal masses of its nodes (its elements' nodes and its *CONSTRAINED_EXTRA_NODES) do not add.
So each body's card carries its own mass plus the lumped mass of the flesh nodes it holds, at their places.
A node's segment is its rigid body's segment when it is on one, else the segment of its node set.
"""

import numpy as np

import parts as P

MAX_SHIFT = 60.0  # mm in the adult male, scaled with stature: the bones' own centres stay inside the segment
SEGMENTS = ["head_neck", "torso", "pelvis"] + [
    f"{s}_{side}" for side in ("L", "R") for s in ("upper_arm", "forearm", "hand", "thigh", "shank", "foot")]


def target_mass(t, seg):
    """de Leva's segments; hbm's torso is his upper + middle trunk (C7 to the omphalion), the pelvis his lower."""
    if seg == "torso":
        return t.segment_mass("upper_trunk") + t.segment_mass("mid_trunk")
    if seg == "pelvis":
        return t.segment_mass("lower_trunk")
    return t.segment_mass(seg.rsplit("_", 1)[0] if seg[-2:] in ("_L", "_R") else seg)


def body_nodes(body, b):
    ids = set(b.extra)
    for _, ns in body.mesh.parts[b.pid].elements:
        ids.update(ns[:8])
    return ids


def node_segments(body):
    seg = {}
    for name, ids in body.segments.items():
        for n in ids:
            seg[n] = name
    owner = {}
    for b in body.bodies.values():
        for n in body_nodes(body, b):
            if n in owner and owner[n] != b.pid:
                raise ValueError(f"node {n} is on rigid parts {owner[n]} and {b.pid}")
            owner[n] = b.pid
    return seg, owner


def residual_weights(body, seg):
    bs = [b for b in body.bodies.values() if b.segment == seg]
    if seg == "pelvis":
        return {b.pid: (0.8 if b.pid == P.PELVIS else 0.2 / (len(bs) - 1)) for b in bs}
    if seg == "torso":  # dense abdominal organs: the vertebrae's share grows towards the lumbar spine
        w = {b.pid: 1.0 + 2.0 * (b.centre[2] > 0) * 0 + (body.lay.z_c7 - b.centre[2]) / body.lay.z_c7 * 3.0 for b in bs}
        total = sum(w.values())
        return {pid: v / total for pid, v in w.items()}
    return {b.pid: 1.0 / len(bs) for b in bs}


def balance(body):
    t, mesh = body.t, body.mesh
    m = mesh.lumped()
    x = np.array(mesh.x)
    seg_of, owner = node_segments(body)
    report = {}
    flesh = {s: 0.0 for s in SEGMENTS}
    for i in range(len(mesh.x)):
        n = i + 1
        if m[i] == 0.0:
            continue
        s = body.bodies[owner[n]].segment if n in owner else seg_of.get(n)
        if s is None:
            raise ValueError(f"node {n} with mass {m[i]:.3g} belongs to no segment")
        flesh[s] += m[i]
    for s in SEGMENTS:
        target = target_mass(t, s)
        rest = target - flesh[s]
        weights = residual_weights(body, s)
        if s == "head_neck":
            head = t.head_share * target
            body.bodies[P.HEAD].residual = head
            rest -= head
            weights = {pid: w for pid, w in ((b.pid, 1.0) for b in body.bodies.values()
                                             if b.segment == s and b.pid != P.HEAD)}
            weights = {pid: 1.0 / len(weights) for pid in weights}
        if rest < 0.02 * target:
            raise ValueError(f"{t.name}: segment {s}: flesh {flesh[s]:.3f} kg leaves {rest:.3f} kg of {target:.3f} "
                             "for its bones (the geometry is too large for the mass)")
        for pid, w in weights.items():
            body.bodies[pid].residual = w * rest
        report[s] = {"target": target, "flesh": flesh[s], "bone": rest + (body.bodies[P.HEAD].residual
                                                                         if s == "head_neck" else 0.0)}
    for b in body.bodies.values():
        finish(body, b, m, x)
    correct_centre(body, m, x, seg_of, owner, ["pelvis"], body.pelvis_target(), [P.PELVIS])
    spine = [b.pid for b in body.bodies.values() if b.segment == "torso"]
    correct_centre(body, m, x, seg_of, owner, ["torso", "pelvis"], body.torso_target(), spine)
    return report


def finish(body, b, m, x):
    ids = sorted(body_nodes(body, b))
    mn = np.array([m[n - 1] for n in ids])
    xn = np.array([x[n - 1] for n in ids])
    total = b.residual + mn.sum()
    c = (b.residual * b.centre + (mn[:, None] * xn).sum(axis=0)) / total
    inertia = np.diag(b.residual * np.array([b.gyration[1] ** 2 + b.gyration[2] ** 2, b.gyration[0] ** 2 +
                                              b.gyration[2] ** 2, b.gyration[0] ** 2 + b.gyration[1] ** 2]) / 2)
    for p, mass in ((b.centre, b.residual), *zip(xn, mn)):
        r = p - c
        inertia += mass * (r @ r * np.eye(3) - np.outer(r, r))
    b.inertia = (total, c, inertia)


def segment_centre(body, m, x, seg_of, owner, segs):
    mass, moment = 0.0, np.zeros(3)
    for i in range(len(x)):
        n = i + 1
        if n in owner or seg_of.get(n) not in segs:
            continue
        mass += m[i]
        moment += m[i] * x[i]
    for b in body.bodies.values():
        if b.segment in segs:
            mass += b.inertia[0]
            moment += b.inertia[0] * b.inertia[1]
    return mass, moment / mass


def correct_centre(body, m, x, seg_of, owner, segs, target, movers):
    """Shift the own mass of the `movers` so that the centre of `segs` is at `target`."""
    mass, c = segment_centre(body, m, x, seg_of, owner, segs)
    own = sum(body.bodies[p].residual for p in movers)
    shift = (np.asarray(target) - c) * mass / own
    # The bones' own centres move at most MAX_SHIFT (they stay inside the segment); what is left is
    # the model's CoG error, reported and checked by the tests (1 cm).
    n = np.linalg.norm(shift)
    if n > MAX_SHIFT * body.s:
        shift *= MAX_SHIFT * body.s / n
    for p in movers:
        body.bodies[p].centre = body.bodies[p].centre + shift
        finish(body, body.bodies[p], m, x)
    body.centre_shifts = getattr(body, "centre_shifts", {})
    _, after = segment_centre(body, m, x, seg_of, owner, segs)
    body.centre_shifts["+".join(segs)] = {"before": [round(float(v), 2) for v in (c - target)],
                                          "after": [round(float(v), 2) for v in (after - target)],
                                          "bone_shift": round(float(np.linalg.norm(shift)), 2)}
