"""Rear seat with a booster cushion and a three-point belt for the child (issue 11):

* seat cushion plane 42 x 45 cm at 10 degrees to the floor, seat back plane 55 x 45 cm at 100 degrees to
  the cushion (rigid, fixed);
* a booster cushion (rigid box, 1.2 kg, free) on the cushion, friction 0.55 to the seat, with belt-guide
  loops at its sides;
* a three-point belt: lap anchorages at the cushion-back junction 5 cm from each side, the shoulder
  belt's upper anchorage 60 cm above and 23.5 cm behind the junction on the far (outboard, -y) side,
  guide points under the booster loops, sliprings at the guides and the buckle (friction 0.3), a
  locking retractor at the upper anchorage (pay-out 0 mm 0 N, 13 mm 13 N, 54 mm 50 N, 55 mm 1050 N);
* contact friction 0.3 everywhere else.

The occupant keeps its own axes (the booster's top is its seat plane z = 0); the vehicle is turned by
the cushion angle: vehicle up is (sin 10, 0, cos 10) and forward (cos 10, 0, -sin 10) in these axes."""

import numpy as np

from belts import WIDTH as BELT_W, Belt
from env import Env, Skin, vehicle_axes
from kfile import row

CUSHION_ANGLE = 10.0  # degrees, cushion to floor
BACK_ANGLE = 100.0  # degrees, back to cushion
CUSHION = (420.0, 450.0)  # depth, width (mm)
BACK = (550.0, 450.0)  # height, width (mm)
BOOSTER = (330.0, 400.0, 100.0)  # depth, width, height (mm)
BOOSTER_MASS = 1.2  # kg [M: a typical backless booster]
T_RIGID = 10.0  # mm, contact thickness of the rigid shells
GAP = 0.5  # mm between contact surfaces at t = 0
PAYOUT = [(0.0, 0.0), (13.0, 0.013), (54.0, 0.050), (55.0, 1.050), (100.0, 10.0)]  # mm, kN [issue 11]
FRICTION, FRICTION_BOOSTER, FRICTION_RING = 0.3, 0.55, 0.3


def upper_skin(body, env, title):
    """A *SET_SEGMENT of the skin without the shanks and feet: the model's knees are fixed at 90 degrees,
    so its shanks hang through the cushion plane ahead of the booster (a 6-year-old's thighs are
    shorter than the 42 cm cushion; a real child's legs rest on it); they take no part in the seat
    contacts. Returns the set id and the node ids left in it."""
    legs = set()
    for seg in ("shank_L", "shank_R", "foot_L", "foot_R"):
        legs |= set(body.segments[seg])
    faces = [f for f in body.skin if not any(n in legs for n in f)]
    faces += [ns for _, ns in body.mesh.parts[body.skin_shell_part].elements]
    sid = env.ids.take("set")
    env.blocks.append(f"*SET_SEGMENT_TITLE\n{title}\n" + row([sid]) + "".join(row(list(f)) for f in faces))
    return sid, sorted({n for f in faces for n in f})


def booster_env(body):
    """Keyword text of the environment for `body` (a child), and its named parts and nodes."""
    env = Env()
    skin = Skin(body)
    skin_set, kept = upper_skin(body, env, "SKIN without shanks and feet (seat contacts)")
    x = np.array(body.mesh.x)[np.array(kept) - 1]
    fwd, up = vehicle_axes(CUSHION_ANGLE)
    h = 0.5 * T_RIGID + GAP  # rigid mid-surfaces this far from the surfaces they face
    bx, bw, bh = BOOSTER
    z_cushion = -bh + 0.5 * T_RIGID - T_RIGID - GAP  # cushion mid-surface: the booster bottom surface (z = -bh) + the gap
    # seat back: the plane through the junction line (x_j, z_cushion), leaning BACK_ANGLE - 90 back from
    # the cushion normal; x_j puts it h behind the occupant's rearmost point
    b = np.radians(BACK_ANGLE - 90.0)
    n_back = np.array([np.cos(b), 0.0, np.sin(b)])  # its normal, pointing forward (and up)
    x_j = min((n_back @ (p - np.array([0.0, 0.0, z_cushion]))) for p in x) / np.cos(b) - h / np.cos(b)
    J = np.array([x_j, 0.0, z_cushion])
    cw = CUSHION[1]
    seat = env.rigid_part("REAR SEAT: cushion and back (rigid, fixed)", T_RIGID, density=1.0e-6)
    env.plane(seat, J + (0, -cw / 2, 0), (CUSHION[0], 0, 0), (0, cw, 0), 21, 15)
    u_back = np.array([-np.sin(b), 0.0, np.cos(b)]) * BACK[0]
    env.plane(seat, J + (0, -cw / 2, 0), (0, cw, 0), u_back, 15, 22)
    # booster: a rigid box from its bottom (on the cushion) to its top (the occupant's seat plane), its
    # back edge clear of the seat back
    zb0, zb1 = -bh + 0.5 * T_RIGID, -h
    xb0 = x_j + h + (zb0 - z_cushion) * np.tan(b) + 5.0  # the booster's back edge at the seat back
    area = 2 * (bx * bw + bx * bh + bw * bh)
    booster = env.rigid_part("BOOSTER CUSHION (rigid, free)", T_RIGID, density=BOOSTER_MASS / (area * T_RIGID), fixed=False)
    first = env.ids.next["node"]
    env.box(booster, (xb0, -bw / 2, zb0), (xb0 + bx, bw / 2, zb1), 25.0)
    booster_ref = first  # the box's first node: its bottom corner at the back, -y
    # belt geometry
    thighs = np.array(body.mesh.x)[np.array(sorted(body.segments["thigh_L"])) - 1]
    y_guide = thighs[:, 1].max() + 12.0
    hp = body.mesh.coords(body.named["H_POINT"])
    z_thigh = thighs[thighs[:, 0] < hp[0] + 60.0][:, 2].max()  # top of the thighs at the hip crease
    # the lap belt lies on the thighs just ahead of the belly: the torso's front at the thighs' height
    torso = np.array([body.mesh.coords(n) for n in sorted(body.segments["torso"] | body.segments["pelvis"])])
    near = torso[(np.abs(torso[:, 1]) < 40.0) & (torso[:, 2] > 0.5 * z_thigh) & (torso[:, 2] < 1.5 * z_thigh)]
    x_lap = near[:, 0].max() + 0.5 * BELT_W
    guide = lambda s: np.array([x_lap, s * y_guide, 0.6 * z_thigh])  # under the loops, at the hip crease
    anchor = lambda s: J + np.array([0.0, s * (cw / 2 - 50.0), 0.0])
    upper = anchor(-1) + 600.0 * up - 235.0 * fwd
    sh = body.mesh.coords(body.named["SHOULDER_R"])
    belt = Belt(env, skin, "BELT")
    belt.start(anchor(-1))
    belt.ring(guide(-1), FRICTION_RING, booster, "outboard guide")
    lap_push = np.array([0.2, 0.0, 1.0])
    belt.strap(guide(-1) + (0, 40.0, 0), guide(1) - (0, 40.0, 0), lap_push, "lap")
    belt.ring(guide(1), FRICTION_RING, booster, "inboard lap guide")
    buckle = anchor(1) + 60.0 * up + 20.0 * fwd
    belt.ring(buckle, FRICTION_RING, None, "buckle")
    belt.ring(guide(1) + (0, 0, 5.0), FRICTION_RING, booster, "inboard shoulder guide")
    top = sh + 0.45 * (upper - sh)
    # the shoulder strap starts above the thigh, inboard of the forearm that rests on it (the 1D leg from
    # the guide passes under the forearm: 1D belts have no contact)
    forearm = np.array([body.mesh.coords(n) for n in sorted(body.segments["forearm_L"])])
    y_strap = forearm[:, 1].min() - 0.5 * BELT_W - 5.0
    belt.strap(np.array([x_lap, y_strap, z_thigh + 0.5 * BELT_W]), top, np.array([1.0, 0.0, 0.6]), "shoulder")
    belt.end(upper, PAYOUT)
    belt_text = belt.text()
    # contacts: skin against the seat and the booster (0.3), the booster against the seat (0.55), the belt's
    # 2D straps against the skin (0.3)
    c = []
    c.append("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n" + row([env.ids.take("dev")]) + row([skin_set, seat, 0, 3]) +
             row([FRICTION, FRICTION, 0.0, 0.0, 20.0]) + row([]))
    c.append("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n" + row([env.ids.take("dev")]) + row([skin_set, booster, 0, 3]) +
             row([FRICTION, FRICTION, 0.0, 0.0, 20.0]) + row([]))
    c.append("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n" + row([env.ids.take("dev")]) + row([booster, seat, 3, 3]) +
             row([FRICTION_BOOSTER, FRICTION_BOOSTER, 0.0, 0.0, 20.0]) + row([]))
    straps = env.part_set(belt.pids2, "BELT 2D straps")
    c.append("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n" + row([env.ids.take("dev")]) + row([straps, skin_set, 2, 0]) +
             row([FRICTION, FRICTION, 0.0, 0.0, 20.0]) + row([]))
    # history nodes: the booster (a top corner) and the straps' centre lines (the slip-off check)
    history_ids = [booster_ref] + belt.centre_lines["lap"] + belt.centre_lines["shoulder"]
    history = "*DATABASE_HISTORY_NODE\n" + "".join(row(history_ids[k:k + 8]) for k in range(0, len(history_ids), 8))
    text = (f"*KEYWORD\n*TITLE\n{body.t.name} on a booster cushion, rear seat, three-point belt\n"
            + env.text() + belt_text + "".join(c) + history + "*END\n")
    hands = hands_text(body, env, booster)
    info = {"seat": seat, "booster": booster, "belt_2d": belt.pids2, "belt_1d": belt.pid1, "x_junction": float(x_j),
            "booster_node": booster_ref, "lap_centre_nodes": belt.centre_lines["lap"],
            "shoulder_centre_nodes": belt.centre_lines["shoulder"], "retractor": belt.retractor[0]}
    return text, hands, info


GRIP_T = 0.2  # mm, the grips' shell thickness (their contact band)
HAND_FORCE = 0.1  # kN: each hand's restraint lets go at about 100 N [issue 11]


def hands_text(body, env, booster):
    """The hands held to the booster: under each hand a rigid grip plate (merged with the booster) and a
    tiebreak contact (OPTION 2, brittle) of the hand's nodes to it. hbm's *CONSTRAINED_SPOTWELD refuses a
    node of a rigid body, so the point restraint is this tie: it fails node by node when
    (sigma_n / NFLS)^2 + (sigma_s / SFLS)^2 >= 1, sigma the tie force over the node's tributary area; with
    NFLS = SFLS = 100 N over the tied nodes' area, the hand lets go when its total tie force reaches about
    100 N (exactly so when the load spreads evenly over the tied nodes). Its own include file: leave it
    out and the hands are free."""
    out = [f"*KEYWORD\n*TITLE\n{body.t.name}: hands held to the booster (tiebreak, about 100 N)\n"]
    x = np.array(body.mesh.x)
    # The grip is a thin rigid shell 0.5 mm under the hand: outside its contact band (half thickness
    # 0.1 mm, so no initial penetration) and inside the tie tolerance, which is then 5 % of the grip
    # faces' diagonal (about 1 mm; docs/theory/contact.md "Tied contact").
    h = 0.5
    for side in ("L", "R"):
        hand = body.segments[f"hand_{side}"]
        # the hand's underside: its skin faces whose outward normal points down
        faces, normals = [], {}
        for f in body.skin:
            if all(n in hand for n in f):
                a, b_, c_, d = (x[n - 1] for n in f)
                nf = np.cross(c_ - a, d - b_)
                nf /= np.linalg.norm(nf)
                if nf[2] < -0.3:
                    faces.append(f)
                    for n in f:
                        normals.setdefault(n, []).append(nf)
        # the grip: a copy of that underside moved down by h along the nodes' mean normals
        pid = env.ids.take("part")
        mid, sid = env.ids.take("mat"), env.ids.take("sec")
        plate = Env(env.ids)
        copy = {}
        for n, ns in sorted(normals.items()):
            m = np.mean(ns, axis=0)
            copy[n] = plate.node(x[n - 1] + h * m / np.linalg.norm(m))
        for f in faces:
            plate.shells.append((env.ids.take("shell"), pid, tuple(copy[n] for n in f)))
        # the tied nodes' tributary area: a quarter of each adjacent face's area per node (hbm's reading of
        # the nodal area in the tiebreak criterion, docs/theory/contact.md)
        area = sum(0.5 * np.linalg.norm(np.cross(x[f[2] - 1] - x[f[0] - 1], x[f[3] - 1] - x[f[1] - 1])) for f in faces)
        stress = HAND_FORCE / area
        out.append(plate.text())
        out.append(f"*PART\nHAND GRIP {side} (rigid, with the booster)\n" + row([pid, sid, mid]))
        out.append("*SECTION_SHELL\n" + row([sid, 2, 1.0, 2]) + row([GRIP_T] * 4))
        out.append("*MAT_RIGID\n" + row([mid, 1.0e-6, 10.0, 0.3]) + row([0.0]))
        out.append("*CONSTRAINED_RIGID_BODIES\n" + row([booster, pid, 0]))
        sset = env.ids.take("set")
        out.append(f"*SET_SEGMENT_TITLE\nhand {side}: skin faces on its grip\n" + row([sset]) + "".join(row(list(f)) for f in faces))
        out.append("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_TIEBREAK_ID\n" + row([env.ids.take("dev")]) +
                   row([sset, pid, 0, 3]) + row([0.3, 0.3]) + row([]) + row([2, stress, stress]))
    out.append("*END\n")
    return "".join(out)
