"""Joint torque actuators of the spine (*HBM_CONTROLLER_TORQUE), for the active versions.

One actuator per spinal joint, OC/C1 down to L5/S1: it turns the upper body of the joint (the head or
the vertebra above) and reacts on the one below, about the three global axes. Each level's gains come
from the gravity moment of what it carries: m g h, with m the mass above the joint's height and h the
height of that mass's centre above the joint (the inverted pendulum's stiffness against gravity):

    KP = 6 m g h            six times gravity's destabilising stiffness [M]
    KD = 2 zeta sqrt(KP I)  I = m h^2 (a point mass at h), zeta = 1 [M]
    KI = KP / 0.5 s         the hold phase's integral finds most of the gravity torque [M]
    TMAX = m g h            the PID part can add up to the gravity moment at 90 degrees of lean

They act with no neural delay: they stand for the intrinsic stiffness and damping of the spine's
muscles in their resting tone, not for a reflex (the posture controllers' muscles are the reflex,
with its delay). A delay would not do here: a vertebra's own inertia is small, so a level's local
mode is fast (hundreds of rad/s) and 20 ms of delay made it unstable (measured). Because a level's
reaction goes to the body below, only the lowest actuator (L5 on the pelvis) holds the whole trunk
against a rigid rotation; the others hold each level against its neighbours, which is what keeps the
segmented column from buckling under the muscles' compression (docs/models.md).

Two more hold each hip (the pelvis on the femur, reacting on the femur), with the gains of the body above
the hip joints shared by the two sides: the hips' passive stiffness is small near neutral (docs/models.md
joint laws), and without them the seated pelvis rolled back and the legs swung sideways on the seat over
seconds (the 3 s gravity run: the head drifted 19 mm from its settled position).
"""

import numpy as np

import massbal
import parts as P
from kfile import row

G = 9.81e-3  # mm/ms^2
TSTAT, TAVG = 300.0, 100.0  # ms: the gravity-only hold phase that finds the static torques, its averaging window


def mass_points(body):
    """Masses (kg) and places (mm) of the occupant: the free nodes by their lumped masses, the rigid bodies
    (which carry their flesh nodes) by their *PART_INERTIA mass at their centre."""
    m = np.asarray(body.mesh.lumped())
    x = np.array(body.mesh.x)
    _, owner = massbal.node_segments(body)
    free = np.array([i + 1 not in owner for i in range(len(m))])
    rigid = [b.inertia for b in body.bodies.values()]
    return (np.concatenate([m[free], [r[0] for r in rigid]]),
            np.vstack([x[free], np.array([np.asarray(r[1]) for r in rigid])]))


def carried(points, z):
    """Mass and centre of everything above height z."""
    m, x = points
    above = x[:, 2] > z
    mass = float(np.sum(m[above]))
    return mass, (m[above][:, None] * x[above]).sum(axis=0) / mass


def spine_actuators(body, gain):
    """The actuator cards; `gain` scales KP, KI, KD and TMAX (the preset)."""
    out = []
    held = [j for j in body.joints if j["stiffness"] in P.SPINE_LAWS] + [j for j in body.joints if j["stiffness"] == "hip"]
    points = mass_points(body)
    for aid, j in enumerate(held, start=1):
        mass, c = carried(points, j["point"][2])
        h = float(np.linalg.norm(c - j["point"]))
        share = 0.5 if j["stiffness"] == "hip" else 1.0  # the two hips share the body above them
        mgh = share * mass * G * h  # kN mm per rad = N m per rad
        kp = 6.0 * mgh
        kd = 2.0 * 1.0 * np.sqrt(kp * share * mass * h * h)  # kN mm = kg mm^2/ms^2, so this is kN mm ms
        ki = kp / 500.0
        axis = row([1, kp * gain, ki * gain, kd * gain, 5.0, mgh * gain])
        what = f"{mass:.2f} kg above" + (", half on each hip" if share < 1.0 else "")
        out.append(f"*HBM_CONTROLLER_TORQUE_TITLE\n{j['name']}: {what}, centre {h:.0f} mm away\n" +
                   row([aid, j["a"], j["b"], TSTAT, TAVG]) + axis * 3)
    return "".join(out)
