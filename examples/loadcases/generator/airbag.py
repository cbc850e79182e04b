"""A driver airbag: a flat circular bag of two *MAT_FABRIC membrane discs sewn at the rim (shared rim
nodes), flat and full size (SCALE 1: only the GAP between the discs folds it), mounted on the steering
wheel hub (the back disc's inner nodes held) and inflated by *AIRBAG_WANG_NEFSKE from `t_fire` on
(docs/theory/airbags.md). The *AIRBAG_REFERENCE_GEOMETRY (the flat bag; with SCALE < 1 the mesh starts
shrunk and slack under CSE 1, docs/theory/membranes.md "Reference geometry") puts the fabric on the total
(fibre) law. Why SCALE 1 and PRBA 0: the notes at those constants."""

import numpy as np

from kfile import node_rows, row

RADIUS = 310.0  # mm, flat radius of each disc: a 50-60 l class driver bag of ~620 mm flat diameter [M]; 330 and 320 mm touched the hands or forearms at t = 0
SCALE = 1.0  # the mesh at SCALE of the flat size. A shrunk mesh (0.45, 0.7, 0.85; PRBA 0) is slack in both
# fibres, has no stiffness against an element's collapse and a back-disc element collapses to zero area
# during the unfolding (0.7: 6.4 ms after firing, bag alone, try_bag.py; 0.85: 17.8 ms). At 1.0 the bag's
# edge is 4 mm from the adult50m's skin (arms), not touching.
M_SQUARE, N_RINGS = 12, 8  # O-grid: a 12 x 12 quad square in the middle, 8 rings out to the rim (48 rim nodes)
SQUARE = 0.35  # half-side of the middle square / RADIUS
GAP = 10.0  # mm between the two discs (folded), closing to 0 at the rim
STANDOFF = 28.0  # mm from the hub mid-surface to the back disc: clear of the rim tube (15 mm + its 5 mm
# contact half-thickness) and of the hub; the held nodes stand for the module housing
HELD_R = 60.0  # mm (flat): the back disc's nodes within this radius are held (the module's retainer ring [M])
# Fabric: nylon 6.6 coated, 0.35 mm, E 0.4 GPa, shear 15 MPa, 0.22 kg/m^2 [M: typical airbag fabric
# figures]; a shrunk mesh has SCALE^2 of the flat area, so the density is raised by 1/SCALE^2 to keep
# the bag's mass (0.15 kg). PRBA 0 (uncoupled yarns): with PRBA 0.3 and CSE 1 the fabric's internal
# energy runs negative as it wrinkles (bag alone, SCALE 1: -104 J with the rate law, -27 J with the
# fibre law by 15 ms) and an element collapses (16-18 ms). Eliminating a compressive stress after the
# Poisson coupling makes d(sigma_a)/d(eps_b) differ from d(sigma_b)/d(eps_a), so the law has no
# potential and a strain cycle can give energy back (report of the driver branch).
THICK, E_FAB, G_FAB, NU_FAB, AREAL = 0.35, 0.4, 0.015, 0.0, 2.2e-7
# Gas: nitrogen with constant heats (J/kg/K = kN mm/kg/K), ambient 101.325 kPa, 1.204 kg/m^3.
CV, CP, PE, RO = 743.0, 1040.0, 1.01325e-4, 1.204e-9
# Inflator (a single-stage pyrotechnic driver inflator [M]): 2 g/ms from 5 to 12 ms after firing,
# falling to 0 at 35 ms (42 g of gas); gas temperature 800 K falling to 600 K at 40 ms.
MDOT = [(0.0, 0.0), (5.0, 2.0e-3), (12.0, 2.0e-3), (35.0, 0.0)]  # ms, kg/ms
TGAS = [(0.0, 800.0), (40.0, 600.0)]  # ms, K
# Vents: two 30 mm holes, discharge coefficient 0.7 [M]; a 0-D fill of 60 l in 20 ms with this inflator
# peaks at ~50 kPa gauge at ~32 ms (hbm's gas is adiabatic: no heat loss to the fabric).
C23, A23 = 0.7, 2 * np.pi * 15.0 ** 2
ELFORM, CSE = 9, 1.0  # membrane form; *MAT_FABRIC CSE (1: no compressive stress)
REFERENCE = True  # write the full-size *AIRBAG_REFERENCE_GEOMETRY
DAMP = (0.5, 20.0)  # (D in 1/ms, from ms after firing on): *DAMPING_PART_MASS of the fabric, or None. Stands
# for the fabric's and the gas's dissipation (hbm does not compute *MAT_FABRIC DAMP): undamped, the full
# bag rings (fabric kinetic energy 100-170 J from 20 ms after firing on) and a front-disc element collapses
# at 52.7 ms after firing (adult50m gravity deck). Bag alone, 60 ms: D 0 ends with kinetic 354 J, energy
# ratio 1.026; D 0.2: 5.8 J, 1.047; D 0.5: 0.01 J, 0.9995. Off during the deployment (0-20 ms), which it
# would slow; in a crash it adds ~D m v = 0.5 kN at 5-10 m/s of the whole fabric: lower it there.


def disc_grid(R, m=M_SQUARE, nr=N_RINGS, square=SQUARE):
    """O-grid of a disc of radius R in (u, v): points (N, 2), quads (counter-clockwise about +w), the rim
    node indices (last ring, in order)."""
    a = square * R
    pts, idx = [], {}
    for j in range(m + 1):
        for i in range(m + 1):
            idx[i, j] = len(pts)
            pts.append((a * (-1 + 2 * i / m), a * (-1 + 2 * j / m)))
    quads = [(idx[i, j], idx[i + 1, j], idx[i + 1, j + 1], idx[i, j + 1]) for j in range(m) for i in range(m)]
    loop = ([idx[i, 0] for i in range(m)] + [idx[m, j] for j in range(m)] +
            [idx[i, m] for i in range(m, 0, -1)] + [idx[0, j] for j in range(m, 0, -1)])  # counter-clockwise
    prev = loop
    for k in range(1, nr + 1):
        ring = []
        for b in loop:
            q = np.array(pts[b])
            c = R * q / np.linalg.norm(q)
            ring.append(len(pts))
            pts.append(tuple(q + k / nr * (c - q)))
        nb = len(loop)
        quads += [(prev[b], ring[b], ring[(b + 1) % nb], prev[(b + 1) % nb]) for b in range(nb)]
        prev = ring
    return np.array(pts), quads, prev


def driver_airbag(env, centre, e1, e2, t_fire, title="DRIVER AIRBAG"):
    """Builds the bag into `env` on the hub at `centre` (e1, e2: the wheel plane's axes; e1 x e2 points to
    the driver). Returns a dict of its ids and the keyword text that must follow the nodes and shells."""
    centre, e1, e2 = (np.asarray(a, float) for a in (centre, e1, e2))
    n = np.cross(e1, e2)
    uv, quads, rim = disc_grid(RADIUS)
    rim_set = set(rim)
    ids = env.ids
    mid, sid = ids.take("mat"), ids.take("sec")
    pid_front, pid_back = ids.take("part"), ids.take("part")
    rho = AREAL / THICK / SCALE ** 2
    blocks = [f"*PART\n{title}: front disc (driver side)\n" + row([pid_front, sid, mid]),
              f"*PART\n{title}: back disc (hub side)\n" + row([pid_back, sid, mid]),
              "*SECTION_SHELL\n" + row([sid, ELFORM, 1.0, 2]) + row([THICK] * 4),
              "*MAT_FABRIC\n" + row([mid, rho, E_FAB, E_FAB, None, NU_FAB]) + row([G_FAB, 0.0, 0.0, CSE])]
    ref, node_of = [], {}

    def place(k, w):
        nid = env.node(centre + SCALE * (uv[k, 0] * e1 + uv[k, 1] * e2) + w * n)
        ref.append((nid, centre + uv[k, 0] * e1 + uv[k, 1] * e2 + w * n))
        return nid

    for k in rim:
        node_of["rim", k] = place(k, STANDOFF + 0.5 * GAP)
    for side, w in (("front", STANDOFF + GAP), ("back", STANDOFF)):
        for k in range(len(uv)):
            if k not in rim_set:
                node_of[side, k] = place(k, w)
    nodes = {s: [node_of["rim", k] if k in rim_set else node_of[s, k] for k in range(len(uv))] for s in ("front", "back")}
    for q in quads:  # front: counter-clockwise about n (outward); back: reversed (outward, towards the hub)
        f = tuple(nodes["front"][k] for k in q)
        b = tuple(nodes["back"][k] for k in reversed(q))
        env.shells.append((ids.take("shell"), pid_front, f))
        env.shells.append((ids.take("shell"), pid_back, b))
    if REFERENCE:
        blocks.append("*AIRBAG_REFERENCE_GEOMETRY\n" + node_rows(ref))
    parts = env.part_set([pid_front, pid_back], f"{title}: fabric")
    held = [nodes["back"][k] for k in range(len(uv)) if k not in rim_set and np.hypot(*uv[k]) <= HELD_R]
    held_set = env.node_set(held, f"{title}: back disc nodes on the retainer (held: the wheel is fixed)")
    blocks.append("*BOUNDARY_SPC_SET\n" + row([held_set, 0, 1, 1, 1, 1, 1, 1]))
    def shifted(points, before):
        """The curve `points` (ms after firing) from t_fire on, `before` until then, held after."""
        head = [(0.0, before)] if t_fire > 0 else []
        return head + [(t_fire + t, v) for t, v in points] + [(t_fire + 1.0e4, points[-1][1])]

    lc_m = env.curve(shifted(MDOT, 0.0), f"{title}: inflator mass flow (kg/ms) vs time, fired at {t_fire} ms")
    lc_t = env.curve(shifted(TGAS, TGAS[0][1]), f"{title}: inflator gas temperature (K) vs time")
    if DAMP:
        lc_d = env.curve([(0.0, 0.0), (t_fire + DAMP[1], 0.0), (t_fire + DAMP[1] + 1.0, DAMP[0]), (1.0e4, DAMP[0])],
                         f"{title}: fabric mass damping (1/ms) vs time")
        blocks.append("*DAMPING_PART_MASS_SET\n" + row([parts, lc_d, 1.0]))
    bag_id = ids.take("dev")
    blocks.append("*AIRBAG_WANG_NEFSKE_ID\n" + f"{bag_id:10d}{title}\n" + row([parts, 1]) + row([CV, CP, 0.0, lc_t, lc_m]) +
                  row([C23, 0, A23]) + row([PE, RO, 1.0]))
    centre_k = int(np.argmin(np.hypot(uv[:, 0], uv[:, 1])))
    info = {"airbag": bag_id, "airbag_parts": [pid_front, pid_back], "airbag_part_set": parts,
            "airbag_front_centre_node": nodes["front"][centre_k], "airbag_held_nodes": len(held),
            "airbag_mass": float(2 * np.pi * RADIUS ** 2 * AREAL)}
    return info, "".join(blocks)
