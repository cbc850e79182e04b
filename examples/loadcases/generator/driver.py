"""Driver's seat for the adult occupants (issue 11):

* a rigid fixed seat (cushion and backrest as hbm_meshes/generator/seat.py) and a floor under the feet;
* a rigid fixed steering wheel: a rim (a tube of 15 mm radius on a 190 mm circle), a hub disc and a
  column going forward-down, the wheel plane 25 degrees from vertical (top forward) [M], its centre
  WHEEL_DIST ahead of the sternum's skin at the sternum's height;
* a rigid fixed knee bolster KNEE_GAP ahead of the knees;
* a three-point belt fitted over the skin: the outboard (-y) lap anchor, the lap strap over the pelvis,
  a slipring at the inboard buckle, the shoulder strap across the chest to a slipring at the D-ring above
  and behind the outboard shoulder, the retractor on the pillar below it, locked from t = 0 with a
  4 kN load limiter, and a pretensioner (SBPRTY 4: 2 kN for 10 ms, capped at 4 kN) fired at
  `t_fire`;
* a driver airbag on the hub (airbag.py) fired at `t_fire`;
* contact friction 0.3 everywhere.

The occupant keeps its own axes; the vehicle is turned by RECLINE about y as in seat.py's gravity deck:
vehicle up is (sin 5, 0, cos 5) and forward (cos 5, 0, -sin 5) in these axes (gravity is tilted, the
model is not rotated)."""

import numpy as np

import airbag
from belts import WIDTH as BELT_W, Belt
from env import Env, Skin, vehicle_axes
from kfile import row

RECLINE = 5.0  # degrees, as hbm_meshes/generator/seat.py
T_RIGID = 10.0  # mm, contact thickness of the rigid shells
GAP = 0.5  # mm between contact surfaces at t = 0
FRICTION, FRICTION_RING = 0.3, 0.3
WHEEL_TILT = 25.0  # degrees from vertical, top forward (the column 25 degrees below horizontal) [M]
WHEEL_R, RIM_R = 190.0, 15.0  # mm: rim circle radius and tube radius [M]
HUB_R = 80.0  # mm, hub disc radius
COLUMN_R, COLUMN_L = 30.0, 350.0  # mm, column tube radius and length
WHEEL_DIST = 300.0  # mm from the sternum's skin to the wheel centre along vehicle forward (brief: a 1 g
# braking occupant does not reach it, a crash occupant does)
KNEE_GAP = 70.0  # mm from the knees' skin to the bolster [issue brief: 60-80 mm]
BOLSTER_TILT = 30.0  # degrees from vertical, top forward [M]
# Retractor: locked from t = 0, a stiff spool (2 mm to 4 kN) and a 4 kN torsion-bar plateau [M: a typical
# driver load limiter]; pretensioner SBPRTY 4: the spool pulls at 2 kN (reached in 3 ms) for 10 ms [M: a
# retractor pretensioner's belt force], capped by LMTFRC = the 4 kN limit, then locks (SBPRTY 5 with
# LMTFRC 4 kN pulled to 4 kN within 4 ms of firing on the seated occupant).
PAYOUT = [(0.0, 0.0), (2.0, 4.0), (1000.0, 4.0)]  # mm, kN
LIMIT = 4.0  # kN
PRE_FORCE = [(0.0, 0.0), (3.0, 2.0), (10.0, 2.0)]  # ms after firing, kN
SPOOL_LEN = 150.0  # mm: the retractor's element, longer than the pull-in (~30-100 mm; it shrinks by it)


def add_seat(env, body):
    """Cushion, backrest and floor (one rigid fixed part) as seat.py: mid-surfaces T_RIGID/2 + GAP from
    the occupant's back, seat plane and soles."""
    x = np.array(body.mesh.x)
    h = 0.5 * T_RIGID + GAP
    x_back = x[:, 0].min() - h
    w = 0.5 * body.t.stature
    seat = env.rigid_part("DRIVER SEAT: cushion, backrest and floor (rigid, fixed)", T_RIGID)
    env.plane(seat, (x_back, -w / 2, -h), (body.seat_front - x_back, 0, 0), (0, w, 0), 16, 10)
    env.plane(seat, (x_back, -w / 2, -h), (0, w, 0), (0, 0, body.lay.z_c7 + 40.0), 10, 12)
    env.plane(seat, (x_back, -w / 2, body.z_floor - h), (x[:, 0].max() + 100.0 - x_back, 0, 0), (0, w, 0), 12, 8)
    return seat


def torus(env, pid, c, e1, e2, n, R, r, nphi=48, npsi=8):
    """Quads of a tube of radius r around the circle c + R (cos e1 + sin e2)."""
    ids = {}
    for i in range(nphi):
        f = 2 * np.pi * i / nphi
        radial = np.cos(f) * e1 + np.sin(f) * e2
        for j in range(npsi):
            p = 2 * np.pi * j / npsi
            ids[i, j] = env.node(c + (R + r * np.cos(p)) * radial + r * np.sin(p) * n)
    for i in range(nphi):
        for j in range(npsi):
            env.shells.append((env.ids.take("shell"), pid, (ids[i, j], ids[(i + 1) % nphi, j],
                                                             ids[(i + 1) % nphi, (j + 1) % npsi], ids[i, (j + 1) % npsi])))


def tube(env, pid, c, axis, e1, e2, r, L, nphi=12, nl=7):
    """Quads of an open cylinder of radius r from c along `axis` (unit) for L."""
    ids = {}
    for k in range(nl + 1):
        for i in range(nphi):
            f = 2 * np.pi * i / nphi
            ids[i, k] = env.node(c + k / nl * L * axis + r * (np.cos(f) * e1 + np.sin(f) * e2))
    for k in range(nl):
        for i in range(nphi):
            env.shells.append((env.ids.take("shell"), pid, (ids[i, k], ids[(i + 1) % nphi, k], ids[(i + 1) % nphi, k + 1], ids[i, k + 1])))


def disc(env, pid, c, e1, e2, R):
    """Quads of a flat disc (airbag.disc_grid's O-grid, coarse); returns the centre node id."""
    uv, quads, _ = airbag.disc_grid(R, m=4, nr=2)
    ids = [env.node(c + u * e1 + v * e2) for u, v in uv]
    for q in quads:
        env.shells.append((env.ids.take("shell"), pid, tuple(ids[k] for k in q)))
    return ids[int(np.argmin(np.hypot(uv[:, 0], uv[:, 1])))]


def wheel_frame(body, skin_x):
    """Wheel centre and axes (e1 up the wheel plane, e2 = y, n = e1 x e2 towards the driver), and the
    sternum's skin point."""
    fwd, up = vehicle_axes(RECLINE)
    st = body.mesh.coords(body.named["STERNUM_MID"])
    near = skin_x[(np.abs(skin_x[:, 1]) < 25.0) & (np.abs(skin_x[:, 2] - st[2]) < 20.0)]
    front = near[np.argmax(near @ fwd)]
    c = front + WHEEL_DIST * fwd
    a = np.radians(WHEEL_TILT)
    e1 = np.sin(a) * fwd + np.cos(a) * up
    e2 = np.array([0.0, 1.0, 0.0])
    n = np.cross(e1, e2)
    assert n @ fwd < 0.0
    return c, e1, e2, n, front


def add_wheel(env, c, e1, e2, n):
    """Rim, hub and column (one rigid fixed part); returns (part, centre node)."""
    pid = env.rigid_part("STEERING WHEEL: rim, hub and column (rigid, fixed)", T_RIGID)
    torus(env, pid, c, e1, e2, n, WHEEL_R, RIM_R)
    centre = disc(env, pid, c, e1, e2, HUB_R)
    # spokes: three strips from the hub to the rim (left, right, down), in the wheel plane
    for ang in (0.0, np.pi, -0.5 * np.pi):
        radial = np.cos(ang) * e2 + np.sin(ang) * e1
        side = np.cross(n, radial)
        env.plane(pid, c + HUB_R * radial - 20.0 * side, (WHEEL_R - HUB_R) * radial, 40.0 * side, 4, 1)
    tube(env, pid, c - 20.0 * n, -n, e1, e2, COLUMN_R, COLUMN_L)
    return pid, centre


def add_knee_bolster(env, body, skin_x):
    """A plane KNEE_GAP ahead of the knees' skin, BOLSTER_TILT from vertical (top forward)."""
    fwd, up = vehicle_axes(RECLINE)
    a = np.radians(BOLSTER_TILT)
    eb = np.sin(a) * fwd + np.cos(a) * up  # up the bolster
    nb = np.cos(a) * fwd - np.sin(a) * up  # its normal, away from the driver
    knees = [body.mesh.coords(body.named[k]) for k in ("KNEE_L", "KNEE_R")]
    near = np.vstack([skin_x[np.linalg.norm(skin_x - k, axis=1) < 120.0] for k in knees])
    d = (near @ nb).max() + KNEE_GAP
    mid = 0.5 * (knees[0] + knees[1])
    p0 = mid + (d - mid @ nb) * nb  # the bolster point in front of the knees' midpoint
    pid = env.rigid_part("KNEE BOLSTER (rigid, fixed)", T_RIGID)
    half_w, half_h = 250.0, 100.0
    env.plane(pid, p0 - half_w * np.array([0.0, 1.0, 0.0]) - half_h * eb, (0.0, 2 * half_w, 0.0), 2 * half_h * eb, 20, 8)
    return pid, float((near @ nb).max())


def add_belt(env, body, skin, t_fire):
    """The three-point belt (lap anchor -y, buckle +y, D-ring above and behind the -y shoulder)."""
    fwd, up = vehicle_axes(RECLINE)
    ey = np.array([0.0, 1.0, 0.0])
    X = lambda n: body.mesh.coords(body.named[n])
    seg = lambda s: np.array([body.mesh.coords(n) for n in sorted(body.segments[s])])
    hp = X("H_POINT")
    thighs = seg("thigh_L")
    y_side = thighs[:, 1].max() + 12.0  # the lap strap's ends, beside the thighs
    z_thigh = thighs[thighs[:, 0] < hp[0] + 60.0][:, 2].max()  # top of the thighs at the hip crease
    torso = np.vstack([seg("torso"), seg("pelvis")])
    near = torso[(np.abs(torso[:, 1]) < 40.0) & (torso[:, 2] > 0.5 * z_thigh) & (torso[:, 2] < 1.5 * z_thigh)]
    x_lap = near[:, 0].max() + 0.5 * BELT_W  # the lap belt just ahead of the belly, on the thighs
    side = lambda s: np.array([x_lap, s * y_side, 0.6 * z_thigh])
    lap_anchor = hp - 80.0 * fwd - 160.0 * up + (-240.0 - hp[1]) * ey  # outboard, behind and below the hip [M]
    buckle = hp - 50.0 * fwd - 20.0 * up + (210.0 - hp[1]) * ey  # inboard, beside the hip [M]
    sh = X("SHOULDER_R")
    d_ring = sh - 100.0 * fwd + 230.0 * up + (-240.0 - sh[1]) * ey  # above and behind the shoulder, outboard [M]
    retractor = d_ring - 450.0 * up - 30.0 * fwd  # low on the pillar [M]
    belt = Belt(env, skin, "BELT")
    belt.start(lap_anchor)
    lap = belt.strap(side(-1) + (0, 40.0, 0), side(1) - (0, 40.0, 0), np.array([0.2, 0.0, 1.0]), "lap")
    belt.ring(buckle, FRICTION_RING, None, "buckle")
    # the shoulder strap starts just above the fitted lap strap (an adult's thighs are low at the hip
    # crease: the lap strap lies on the pelvis' flesh above them), inboard of the left forearm (the 1D leg
    # from the buckle passes beside the hip), and ends above the shoulder on the line to the D-ring
    y_strap = seg("forearm_L")[:, 1].min() - 0.5 * BELT_W - 5.0
    a = np.array([x_lap, y_strap, lap[:, 2].max() + 0.5 * BELT_W + 2.0])
    top = a + 0.78 * (d_ring - a)
    belt.strap(a, top, np.array([1.0, 0.0, 0.6]), "shoulder")
    belt.ring(d_ring, FRICTION_RING, None, "D-ring")
    pre = (4, PRE_FORCE, t_fire, LIMIT) if t_fire is not None else None
    belt.end(retractor, PAYOUT, SPOOL_LEN, pre)
    return belt, {"lap_anchor": lap_anchor, "buckle": buckle, "d_ring": d_ring, "retractor": retractor}


def contact(env, ssid, msid, sstyp, mstyp, mu=FRICTION, sfs=1.0):
    """An *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID (its id: from the 'dev' range)."""
    cid = env.ids.take("dev")
    env.blocks.append("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n" + row([cid]) + row([ssid, msid, sstyp, mstyp]) +
                      row([mu, mu, 0.0, 0.0, 20.0]) + row([sfs, sfs]))
    return cid


def driver_env(body, t_fire=None):
    """Keyword text of the driver's environment for `body` (an adult), and its named parts, nodes and
    contacts. t_fire (ms): the pretensioner and the airbag fire then; None: neither (braking cases)."""
    env = Env()
    skin = Skin(body)
    sx = skin.points
    seat = add_seat(env, body)
    c, e1, e2, n, sternum_skin = wheel_frame(body, sx)
    wheel, wheel_node = add_wheel(env, c, e1, e2, n)
    bolster, knee_front = add_knee_bolster(env, body, sx)
    belt, anchors = add_belt(env, body, skin, t_fire)
    belt_text = belt.text()
    bag, bag_text = ({}, "") if t_fire is None else airbag.driver_airbag(env, c, e1, e2, t_fire)
    skin_set = 1  # the model's skin (*SET_SEGMENT 1)
    cids = {"seat": contact(env, skin_set, seat, 0, 3), "wheel": contact(env, skin_set, wheel, 0, 3),
            "knee_bolster": contact(env, skin_set, bolster, 0, 3)}
    straps = env.part_set(belt.pids2, "BELT 2D straps")
    cids["belt"] = contact(env, straps, skin_set, 2, 0)
    if bag:
        # fabric nodes are light: the penalty is scaled down (docs/theory/airbags.md, the impactor test: SFS 0.05)
        cids["airbag_skin"] = contact(env, bag["airbag_part_set"], skin_set, 2, 0, sfs=0.1)
        cids["airbag_wheel"] = contact(env, bag["airbag_part_set"], wheel, 2, 3, sfs=0.1)
    history_ids = [wheel_node] + ([bag["airbag_front_centre_node"]] if bag else []) + belt.centre_lines["lap"] + belt.centre_lines["shoulder"]
    history = "*DATABASE_HISTORY_NODE\n" + "".join(row(history_ids[k:k + 8]) for k in range(0, len(history_ids), 8))
    text = (f"*KEYWORD\n*TITLE\n{body.t.name} in the driver's seat: wheel, knee bolster, three-point belt"
            f"{', pretensioner and airbag fired at %g ms' % t_fire if t_fire is not None else ''}\n"
            + env.text() + bag_text + belt_text + history + "*END\n")
    fwd, _ = vehicle_axes(RECLINE)
    info = {"seat": seat, "wheel": wheel, "knee_bolster": bolster, "belt_2d": belt.pids2, "belt_1d": belt.pid1,
            "retractor": belt.retractor[0], "pretensioner": belt.pretensioner[0] if belt.pretensioner else None,
            "t_fire": t_fire, "contacts": cids, "wheel_centre_node": wheel_node,
            "wheel_centre": [float(v) for v in c], "sternum_to_wheel_mm": float(np.linalg.norm(c - sternum_skin)),
            "knee_to_bolster_mm": KNEE_GAP, "lap_centre_nodes": belt.centre_lines["lap"],
            "shoulder_centre_nodes": belt.centre_lines["shoulder"],
            "anchors": {k: [float(x) for x in v] for k, v in anchors.items()}}
    info.update(bag)
    return text, info
