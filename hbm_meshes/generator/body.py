"""Meshing of the occupant's segments: torso with spine, ribcage and pelvis; neck; head; limbs."""

import math

import numpy as np

import parts as P
from layout import CERVICAL, LUMBAR, THORACIC
from mesh import Mesh, annulus_section, ellipsoid_shell, frame, ogrid_section


RIB_SHARE = 0.55  # rib height over the vertebral spacing (13 mm in the adult male; the rest is intercostal) [M]
THIGH_CUT = 0.035  # fraction of stature ahead of the hip joints: the thighs' roots
ROOT_DEPTH = 10.0  # mm in the adult male, scaled: how far a thigh's root reaches into the buttocks


def ring_faces(levels, ring):
    """The quads on a closed ring of section points between consecutive levels (the outer faces of an
    extruded section, in level order, then around the ring)."""
    return [(lo[ring[k]], lo[ring[(k + 1) % len(ring)]], hi[ring[(k + 1) % len(ring)]], hi[ring[k]])
            for lo, hi in zip(levels[:-1], levels[1:]) for k in range(len(ring))]


def ray_triangle(p, w, a, b, c):
    """Distance along the unit direction w from p to the triangle abc (Moller-Trumbore), None if it misses."""
    e1, e2 = b - a, c - a
    h = np.cross(w, e2)
    det = e1 @ h
    if abs(det) < 1e-12:
        return None
    sv = p - a
    u = (sv @ h) / det
    q = np.cross(sv, e1)
    v = (w @ q) / det
    t = (e2 @ q) / det
    return t if u >= 0.0 and v >= 0.0 and u + v <= 1.0 and t > 0.0 else None


def ray_hit(quads, p, d):
    """Distance along -d from p to the first of the quads (4 x 3 corner arrays) it crosses (None if none).
    A warped quad is met at the mean of its two triangulations, so that mirror-image faces give
    mirror-image hits."""
    best = None
    for X in quads:
        hits = []
        for tris in (((0, 1, 2), (0, 2, 3)), ((0, 1, 3), (1, 2, 3))):
            ts = [t for t in (ray_triangle(p, -d, *(X[k] for k in tri)) for tri in tris) if t is not None]
            if ts:
                hits.append(min(ts))
        if hits and (best is None or np.mean(hits) < best):
            best = float(np.mean(hits))
    return best


def root_shift(quads, p, d, depth, reach=1.0e4):
    """How far a limb root's point p moves back (along -d) to lie `depth` behind the first of the quads
    met coming from ahead along its line (0 if it is that deep already, or the line misses them)."""
    t = ray_hit(quads, p + reach * d, d)
    return 0.0 if t is None else max(0.0, depth - (reach - t))


class RigidBody:
    def __init__(self, pid, name, segment, centre, gyration):
        self.pid, self.name, self.segment = pid, name, segment
        self.centre = np.asarray(centre, float)  # where its own (bone) mass sits
        self.gyration = np.asarray(gyration, float)  # radii of gyration of its own mass about x, y, z
        self.extra = []  # *CONSTRAINED_EXTRA_NODES
        self.residual = 0.0  # its own mass (set by the mass balance)
        self.inertia = None  # (mass, centre, tensor) written to *PART_INERTIA


class Body:
    """The whole occupant: mesh, rigid bodies, joints, segment node sets, skin faces, named nodes."""

    def __init__(self, targets, layout):
        self.t, self.lay = targets, layout
        self.mesh = Mesh()
        self.bodies = {}
        self.joints = []  # dicts: kind, name, a, b, point, axis, stiffness
        self.segments = {}  # segment name -> node ids
        self.skin = []  # (n1, n2, n3, n4) outward faces
        self.named = {}  # reference point name -> node id
        self.torso_levels = []  # (z, node ids by unit point) bottom to top
        S = targets.stature
        self.s = S / 1750.0  # size factor against the adult male
        self.h = 0.75 if self.s > 0.8 else 0.95  # axial element length factor (a child's elements longer)

    # --- helpers
    def fine(self, n):
        """Cells around a section: `n` in adults; a child (stature under 1.4 m) gets 3/4 of them (even), so
        that its elements are not smaller, and its step not shorter, than an adult's by much."""
        return n if self.s > 0.8 else max(4, 2 * round(0.375 * n))

    def rigid(self, pid, name, segment, centre, gyration):
        b = RigidBody(pid, name, segment, centre, gyration)
        self.bodies[pid] = b
        return b

    def box(self, pid, centre, half):
        """A rigid hexahedron (its own 8 nodes) centred at `centre`: the solid of a bone body."""
        c = np.asarray(centre, float)
        ids = [self.mesh.node(c + half * np.array(s)) for s in
               ((-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))]
        self.mesh.element(pid, ids)
        return ids

    def point(self, pid, p):
        """A node at p moving with rigid part pid (an extra node)."""
        n = self.mesh.node(p)
        self.bodies[pid].extra.append(n)
        return n

    def seg(self, name, ids):
        self.segments.setdefault(name, set()).update(ids)

    def joint(self, kind, name, a, b, point, axis=(0.0, 1.0, 0.0), stiffness=None):
        na, nb = self.point(a, point), self.point(b, point)
        nodes = [na, nb]
        if kind == "revolute":  # a second pair along the axis
            q = np.asarray(point) + 10.0 * self.s * np.asarray(axis)
            nodes += [self.point(a, q), self.point(b, q)]
        self.joints.append({"kind": kind, "name": name, "a": a, "b": b, "nodes": nodes, "point": np.asarray(point),
                            "stiffness": stiffness})
        return na, nb

    # --- torso: O-grid along z with the spine bodies, ribcage and pelvis
    def torso(self):
        lay, m, S = self.lay, self.mesh, self.t.stature
        n = self.fine(8)
        pts, quads, ring, qlayer, rings = ogrid_section(n, core=0.45, layers=(0.3, 0.6, 0.82, 1.0))
        nb = max(3, round(lay.z_s1 / (0.022 * S)))
        z_levels = [lay.z_s1 * k / nb for k in range(nb + 1)]
        # One level per lumbar vertebra; two per thoracic vertebra, the lower and upper edges of its
        # rib (the rib is a strip of shells of height RIB_HEIGHT between them).
        self.rib_h = RIB_SHARE * (lay.spine_joint_z[0] - lay.spine_joint_z[1])
        vertebra_level = {}  # level index -> vertebra index (0 = T1)
        for k in reversed(range(THORACIC + LUMBAR)):  # L5 up to T1
            z = lay.vertebra_z[k]
            for dz in ((0.0,) if k >= THORACIC else (-0.5 * self.rib_h, 0.5 * self.rib_h)):
                vertebra_level[len(z_levels)] = k
                z_levels.append(z + dz)
        z_levels.append(lay.z_c7)
        levels = []
        for z in z_levels:
            xc, a, b = lay.section(z)
            ids = [m.node((xc + a * u, b * v, z)) for u, v in pts]
            levels.append(ids)
        self.torso_levels = list(zip(z_levels, levels))
        z_t12 = lay.vertebra_z[THORACIC - 1]
        for i in range(len(levels) - 1):
            zm = 0.5 * (z_levels[i] + z_levels[i + 1])
            for q, ql in zip(quads, qlayer):
                if zm < lay.z_s1:
                    pid = P.BUTTOCK_FLESH
                elif ql == 3:
                    pid = P.TORSO_FLESH
                else:
                    pid = P.THORAX_ORGANS if zm > z_t12 else P.ABDOMEN_ORGANS
                m.element(pid, [levels[i][p] for p in q] + [levels[i + 1][p] for p in q])
        skin_ring = rings[4]
        for q in quads:  # the seat face under the buttocks (normal -z) and the shoulders' top (normal +z)
            self.skin.append(tuple(levels[0][p] for p in reversed(q)))
            self.skin.append(tuple(levels[-1][p] for p in q))
        self.skin.extend(ring_faces(levels, skin_ring))
        # Segment of each node: below L5/S1, the flesh ahead of the hip joints' plane (x > 0) and below
        # the hip joints is the thighs' (Zatsiorsky's standing cut through the hip joint leaves the
        # buttocks to the thigh; seated, that plane turns with the thigh); above, torso (C7 to the
        # omphalion level) and pelvis (omphalion to the hip joints), de Leva's upper + middle and lower trunk.
        for z, ids in zip(z_levels, levels):
            sub = "torso" if z > lay.omphalion_z() + 1e-9 else "pelvis"
            for nid in ids:
                x = m.coords(nid)
                if z < lay.z_s1 - 1e-9 and (x[0] > THIGH_CUT * S or z < lay.z_hip - 1e-9) and abs(x[1]) > 1e-9:
                    self.seg("thigh_L" if x[1] > 0 else "thigh_R", [nid])
                else:
                    self.seg(sub, [nid])
        # Vertebrae T1..L5: a rigid box at the spine point, carrying the flesh nodes around it.
        names = [f"T{k + 1}" for k in range(THORACIC)] + [f"L{k + 1}" for k in range(LUMBAR)]
        self.vertebra_centre = {}
        for k in range(THORACIC + LUMBAR):
            c = lay.spine_point(lay.vertebra_z[k])
            pid = P.vertebra_part(names[k])
            sub = "torso" if c[2] > lay.omphalion_z() else "pelvis"
            body = self.rigid(pid, names[k], sub, c, gyration=(18 * self.s, 18 * self.s, 22 * self.s))
            self.box(pid, c, 6.0 * self.s)
            for li in (li for li, kk in vertebra_level.items() if kk == k):
                xc, a, b = lay.section(z_levels[li])
                for p_, (u, v) in enumerate(pts):
                    x = xc + a * u
                    if ((x - c[0]) / (0.25 * a)) ** 2 + (v / 0.22) ** 2 <= 1.0:
                        body.extra.append(levels[li][p_])
            self.vertebra_centre[names[k]] = self.point(pid, c)
        # Pelvis: the inner nodes of the levels between 0.4 z_hip and L5/S1.
        zc = 0.5 * (lay.z_hip + lay.z_s1)
        pc = np.array([lay.section(zc)[0], 0.0, zc])
        pelvis = self.rigid(P.PELVIS, "PELVIS", "pelvis", pc, gyration=(60 * self.s, 55 * self.s, 65 * self.s))
        self.box(P.PELVIS, pc, 8.0 * self.s)
        for li, z in enumerate(z_levels):
            if 0.6 * lay.z_hip <= z <= lay.z_s1 + 1e-9:
                xc, a, b = lay.section(z)
                for p_, (u, v) in enumerate(pts):
                    if u * u / 0.45 ** 2 + v * v / 0.55 ** 2 <= 1.0:
                        pelvis.extra.append(levels[li][p_])
        self.named["H_POINT"] = self.point(P.PELVIS, lay.h_point())
        # Spine joints: C7/T1 (to the neck, in neck()), T1/T2 ... L5/S1 (pelvis).
        chain = [P.vertebra_part(nm) for nm in names] + [P.PELVIS]
        for k in range(1, len(chain)):
            z = lay.spine_joint_z[k]
            level = names[k - 1] + "-" + (names[k] if k < len(names) else "S1")
            region = "thoracic" if k < THORACIC else "lumbar"
            self.joint("spherical", level, chain[k - 1], chain[k], lay.spine_point(z), stiffness=region)
        self.ribcage(pts, rings, levels, vertebra_level, names)

    def ribcage(self, pts, rings, levels, vertebra_level, names):
        m = self.mesh
        rib_ring = rings[3]
        ang = [math.degrees(math.atan2(pts[i][1], pts[i][0])) for i in rib_ring]
        nr = len(rib_ring)
        k_back = min(range(nr), key=lambda k: abs(abs(ang[k]) - 180.0))
        k_front = min(range(nr), key=lambda k: abs(ang[k]))
        # rib path per side: ring indices from beside the spine round to the front midline
        paths = {}
        for side, step in (("L", -1), ("R", 1)):
            path, k = [], (k_back + step) % nr
            while k != k_front:
                path.append(k)
                k = (k + step) % nr
            paths[side] = path
        lower = {k: min(li for li, kk in vertebra_level.items() if kk == k) for k in range(THORACIC)}
        upper = {k: lower[k] + 1 for k in range(THORACIC)}
        sternum_cols = [(k_front - 1) % nr, k_front, (k_front + 1) % nr]
        rib_nodes = {}

        def strip(pid, lo, hi, chain):
            for e in range(len(chain) - 1):
                a_, b_ = rib_ring[chain[e]], rib_ring[chain[e + 1]]
                m.element(pid, [lo[a_], lo[b_], hi[b_], hi[a_]])

        for r in range(THORACIC):
            lo, hi = levels[lower[r]], levels[upper[r]]
            # bony rib down to b_deg from the front midline, then costal cartilage down to c_deg
            # (true ribs 1-7 reach the sternum's edge, false ribs 8-10 end free, 11-12 float) [M]
            b_deg, c_deg = (50, 0) if r < 7 else (55, 30) if r < 10 else ((100, 100) if r == 10 else (110, 110))
            for side, path in paths.items():
                chain = [p for p in path if abs(ang[p]) >= c_deg - 1e-9]
                bone = [p for p in chain if abs(ang[p]) >= b_deg - 1e-9]
                strip(P.RIBS, lo, hi, bone)
                strip(P.CARTILAGE, lo, hi, chain[len(bone) - 1:])
                vb = self.bodies[P.vertebra_part(names[r])]
                vb.extra += [lo[rib_ring[chain[0]]], hi[rib_ring[chain[0]]]]  # costovertebral joint
                rib_nodes[(r, side)] = chain
        # Sternum: shells across the front midline from rib 1's upper edge to rib 8's lower edge.
        for li in range(lower[7], upper[0]):
            lo, hi = levels[li], levels[li + 1]
            strip(P.STERNUM, lo, hi, sternum_cols)
        # Intercostal tissue: shells from each rib's lower edge to the next rib's upper edge.
        for r in range(THORACIC - 1):
            lo, hi = levels[upper[r + 1]], levels[lower[r]]
            for side in ("L", "R"):
                common = [p for p in rib_nodes[(r, side)] if p in rib_nodes[(r + 1, side)]]
                strip(P.INTERCOSTAL, lo, hi, common)
        level_of = upper
        for label, r in (("UPPER", 2), ("MID", 5), ("LOWER", 7)):
            self.named[f"STERNUM_{label}"] = levels[level_of[r]][rib_ring[k_front]]
            self.named[f"SPINE_{label}"] = self.vertebra_centre[names[r]]
        for nm in ("T1", "T8", "T12"):
            self.named[nm] = self.vertebra_centre[nm]

    # --- neck: a small O-grid from C7/T1 to the condyles, C1..C7 bodies, the top carried by the head
    def neck(self):
        lay, m = self.lay, self.mesh
        pts, quads, ring, qlayer, rings = ogrid_section(4, core=0.4, layers=(0.55, 1.0))
        r = lay.neck_radius
        z_levels = [lay.z_c7 + 1.0] + list(reversed(lay.cervical_z)) + [lay.z_oc]
        levels = []
        for z in z_levels:
            xc = lay.cervical_x(z) + 0.35 * r
            levels.append([m.node((xc + 0.92 * r * u, r * v, z)) for u, v in pts])
        for i in range(len(levels) - 1):
            for q in quads:
                m.element(P.NECK_FLESH, [levels[i][p] for p in q] + [levels[i + 1][p] for p in q])
        self.skin.extend(ring_faces(levels, rings[-1]))
        for ids in levels:
            self.seg("head_neck", ids)
        self.cervical_centre = {}
        for k in range(CERVICAL):  # C1 (top) .. C7
            li = len(z_levels) - 2 - k
            z = z_levels[li]
            c = np.array([lay.cervical_x(z), 0.0, z])
            pid = P.vertebra_part(f"C{k + 1}")
            body = self.rigid(pid, f"C{k + 1}", "head_neck", c, gyration=(12 * self.s, 12 * self.s, 15 * self.s))
            self.box(pid, c, 4.0 * self.s)
            rows = [li] + ([0] if k == CERVICAL - 1 else [])  # C7 also holds the neck's base
            for row in rows:
                for p_, (u, v) in enumerate(pts):
                    x = lay.cervical_x(z_levels[row]) + 0.35 * r + 0.92 * r * u
                    if (x - c[0]) ** 2 + (r * v) ** 2 <= (0.45 * r) ** 2:
                        body.extra.append(levels[row][p_])
            self.cervical_centre[f"C{k + 1}"] = self.point(pid, c)
        self.bodies[P.HEAD].extra.extend(levels[-1])  # the neck's top is carried by the skull base
        # joints OC/C1 ... C6/C7, C7/T1
        chain = [P.HEAD] + [P.vertebra_part(f"C{k + 1}") for k in range(CERVICAL)] + [P.vertebra_part("T1")]
        for k in range(len(chain) - 1):
            z = lay.cervical_joint_z[k]
            name = ("OC" if k == 0 else f"C{k}") + "-" + (f"C{k + 1}" if k < CERVICAL else "T1")
            na, _ = self.joint("spherical", name, chain[k], chain[k + 1], (lay.cervical_x(z), 0.0, z),
                               stiffness="cervical")
            if k == 0:
                self.named["OC"] = na

    # --- head: a rigid ellipsoid surface with the head's mass and inertia
    def head(self):
        lay = self.lay
        n = 8
        ids = ellipsoid_shell(self.mesh, P.HEAD, lay.head_centre, lay.head_semi, n)
        self.seg("head_neck", ids)
        H = lay.head_height
        self.rigid(P.HEAD, "HEAD", "head_neck", lay.head_cg, gyration=(0.28 * H, 0.30 * H, 0.26 * H))
        self.named["HEAD_CG"] = self.point(P.HEAD, lay.head_cg)
        x = np.array([self.mesh.coords(i) for i in ids])
        c, semi = lay.head_centre, lay.head_semi

        def nearest(p):
            return ids[int(np.argmin(np.linalg.norm(x - p, axis=1)))]

        front = lambda dz: c + np.array([semi[0] * math.sqrt(max(0.0, 1 - (dz / semi[2]) ** 2)), 0.0, dz])
        self.named["NASION"] = nearest(front(0.05 * H))
        self.named["FOREHEAD"] = nearest(front(0.25 * H))
        self.named["VERTEX"] = nearest(c + np.array([0.0, 0.0, semi[2]]))
        for side, sgn in (("L", 1), ("R", -1)):
            self.named[f"TRAGION_{side}"] = nearest(c + np.array([-0.1 * semi[0], sgn * semi[1], -0.05 * H]))
        self.skin_shell_part = P.HEAD

    # --- limbs: elliptic tubes of flesh on a rigid bone tube
    def tube(self, flesh, bone, p0, p1, r0, r1, n_theta, aspect, seg_len, segment, root=None):
        """A limb's flesh annulus from p0 to p1 around its bone. `root` (quads, depth), the quads as corner
        coordinate arrays: the first level's points move back along the axis through the quads (the first
        met coming from ahead) and `depth` beyond, at most half the radius r0 (where the quads recede
        steeply, at their lateral edge), so that the limb's root lies inside the neighbouring segment
        instead of leaving a slot before it."""
        m = self.mesh
        p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
        d, e1, e2 = frame(p1 - p0)
        length = np.linalg.norm(p1 - p0)
        pts, quads, rings, qlayer = annulus_section(n_theta, (0.35, 0.68, 1.0))
        ns = max(2, math.ceil(length / seg_len))
        levels = []
        for i in range(ns + 1):
            s = i / ns
            r = r0 + (r1 - r0) * s
            c = p0 + s * (p1 - p0)
            x = [c + r * u * e1 + r * aspect * v * e2 for u, v in pts]
            if i == 0 and root is not None:
                x = [q - min(0.5 * r0, root_shift(root[0], q, d, root[1])) * d for q in x]
            levels.append([m.node(q) for q in x])
        for i in range(ns):
            for q in quads:
                m.element(flesh, [levels[i][p] for p in q] + [levels[i + 1][p] for p in q])
            inner = rings[0]
            for k in range(n_theta):
                a_, b_ = inner[k], inner[(k + 1) % n_theta]
                m.element(bone, [levels[i][a_], levels[i + 1][a_], levels[i + 1][b_], levels[i][b_]])
        self.skin.extend(ring_faces(levels, rings[-1]))
        for ids in levels:
            self.seg(segment, ids)
        return levels

    def limbs(self):
        lay, t, S = self.lay, self.t, self.t.stature
        L = t.length
        g = 3.0 * self.s  # gap between neighbouring tubes
        hs = self.h * 0.022 * S  # axial element length
        # the torso's, head's and neck's skin (the limbs are not built yet), as corner coordinates once
        torso_skin = [np.array([self.mesh.coords(n) for n in f]) for f in self.skin]
        for side, sgn in (("L", 1.0), ("R", -1.0)):
            # leg: thigh forward from the hip, shank down from the knee, foot forward on the floor
            r_tp, r_td = 0.054 * S, 0.036 * S
            y_leg = sgn * max(lay.hip_half, r_tp + g)
            z_leg = max(lay.z_hip, r_tp + 1.0)  # the thigh's underside on the seat surface, not through it
            hip = np.array([0.0, sgn * lay.hip_half, lay.z_hip])
            knee = np.array([L("thigh"), y_leg, z_leg])
            ankle = knee - np.array([0.0, 0.0, lay.shank_length])
            x_front = lay.section(lay.z_hip)[0] + lay.section(lay.z_hip)[1]
            fpid, bpid = P.limb_part(side, "thigh"), P.limb_part(side, "thigh", True)
            self.part_pair(side, "thigh")
            # The thigh's root reaches ROOT_DEPTH into the buttocks: the crease between them is closed
            # (a slot there, up to 20 mm wide where the torso's front recedes, let a lap belt slip
            # through, docs/models.md); the segments overlap (the model has no self-contact).
            self.tube(fpid, bpid, (x_front + g, y_leg, z_leg), (knee[0], y_leg, z_leg), r_tp, r_td, self.fine(16),
                      1.0, hs, f"thigh_{side}", root=(torso_skin, ROOT_DEPTH * self.s))
            self.rigid(bpid, f"FEMUR_{side}", f"thigh_{side}", 0.5 * (hip + knee), (0.07 * S, 0.07 * S, 0.02 * S))
            self.joint("spherical", f"HIP_{side}", P.PELVIS, bpid, hip, stiffness="hip")
            r_sp, r_sd = 0.034 * S, 0.022 * S
            spid, sbpid = P.limb_part(side, "shank"), P.limb_part(side, "shank", True)
            self.part_pair(side, "shank")
            top = knee - np.array([0.0, 0.0, r_td + g])
            foot_r = 0.45 * L("ankle_height")  # the foot's top stays below the ankle and the shank's end
            bottom = ankle + np.array([0.0, 0.0, g])
            self.tube(spid, sbpid, top, bottom, r_sp, r_sd, self.fine(12), 1.0, hs, f"shank_{side}")
            self.rigid(sbpid, f"TIBIA_{side}", f"shank_{side}", 0.5 * (knee + ankle), (0.07 * S, 0.07 * S, 0.015 * S))
            self.joint("revolute", f"KNEE_{side}", bpid, sbpid, knee, axis=(0.0, 1.0, 0.0), stiffness="knee")
            lf = L("foot")
            z_floor = ankle[2] - L("ankle_height")
            zf = z_floor + foot_r
            fp, fbp = P.limb_part(side, "foot"), P.limb_part(side, "foot", True)
            self.part_pair(side, "foot")
            heel = np.array([ankle[0] - 0.22 * lf, y_leg, zf])
            toe = np.array([ankle[0] + 0.78 * lf, y_leg, zf])
            # the foot tube lies below the shank tube's end: start it ahead of the shank where they would meet
            self.tube(fp, fbp, heel, toe, foot_r, 0.8 * foot_r, self.fine(10), 1.6, hs, f"foot_{side}")
            self.rigid(fbp, f"FOOT_{side}", f"foot_{side}", 0.5 * (heel + toe), (0.05 * S, 0.05 * S, 0.02 * S))
            self.joint("revolute", f"ANKLE_{side}", sbpid, fbp, ankle, axis=(0.0, 1.0, 0.0), stiffness="ankle")
            self.z_floor = z_floor
            self.seat_front = knee[0] - r_sp - 10.0 * self.s
            # arm: upper arm down from the shoulder, forearm and hand forward
            r_ua, r_fa, r_h = 0.026 * S, 0.024 * S, 0.0145 * S
            z_sh = lay.z_c7 - 0.03 * S
            b_max = max(lay.section(z)[2] for z in np.linspace(z_sh - L("upper_arm"), z_sh, 20))
            y_arm = sgn * (b_max + r_ua + g)
            x_sh = lay.spine_x(z_sh) + 0.035 * S
            shoulder = np.array([x_sh, y_arm, z_sh])
            elbow = shoulder - np.array([0.0, 0.0, L("upper_arm")])
            wrist = elbow + np.array([L("forearm"), 0.0, 0.0])
            hand_end = wrist + np.array([L("hand"), 0.0, 0.0])
            up, ub = P.limb_part(side, "upper_arm"), P.limb_part(side, "upper_arm", True)
            self.part_pair(side, "upper_arm")
            self.tube(up, ub, shoulder - np.array([0, 0, g]), elbow, r_ua, 0.85 * r_ua, self.fine(12), 1.0, hs, f"upper_arm_{side}")
            self.rigid(ub, f"HUMERUS_{side}", f"upper_arm_{side}", 0.5 * (shoulder + elbow), (0.05 * S, 0.05 * S, 0.01 * S))
            self.joint("spherical", f"SHOULDER_{side}", P.vertebra_part("T1"), ub, shoulder, stiffness="shoulder")
            fa, fab = P.limb_part(side, "forearm"), P.limb_part(side, "forearm", True)
            self.part_pair(side, "forearm")
            self.tube(fa, fab, elbow + np.array([r_ua + g, 0, 0]), wrist, r_fa, 0.68 * r_fa, self.fine(12), 1.0, hs, f"forearm_{side}")
            self.rigid(fab, f"FOREARM_{side}", f"forearm_{side}", 0.5 * (elbow + wrist), (0.04 * S, 0.04 * S, 0.008 * S))
            self.joint("revolute", f"ELBOW_{side}", ub, fab, elbow, axis=(0.0, 1.0, 0.0), stiffness="elbow")
            hp, hb = P.limb_part(side, "hand"), P.limb_part(side, "hand", True)
            self.part_pair(side, "hand")
            self.tube(hp, hb, wrist + np.array([g, 0, 0]), hand_end, r_h, 0.8 * r_h, self.fine(8), 1.7, hs, f"hand_{side}")
            self.rigid(hb, f"HAND_{side}", f"hand_{side}", 0.5 * (wrist + hand_end), (0.02 * S, 0.02 * S, 0.01 * S))
            self.joint("spherical", f"WRIST_{side}", fab, hb, wrist, stiffness="wrist")
            self.named[f"KNEE_{side}"] = self.point(bpid, knee)
            self.named[f"ANKLE_{side}"] = self.point(sbpid, ankle)
            self.named[f"HEEL_{side}"] = self.point(fbp, (ankle[0], y_leg, z_floor))
            self.named[f"SHOULDER_{side}"] = self.point(ub, shoulder)

    def part_pair(self, side, segment):
        name = {"upper_arm": "UPPER_ARM", "forearm": "FOREARM", "hand": "HAND", "thigh": "THIGH", "shank": "SHANK",
                "foot": "FOOT"}[segment]
        self.mesh.part(P.limb_part(side, segment), f"{name}_FLESH_{side}", "solid", P.S_SOLID, P.M_FLESH,
                       f"{segment}_{side}")
        self.mesh.part(P.limb_part(side, segment, True), f"{P.BONE_NAMES[segment]}_{side}", "shell", P.S_BONE_SHELL,
                       P.M_RIGID, f"{segment}_{side}")

    # --- centre-of-mass targets (de Leva fractions along the segment axes between joint centres)
    def landmarks(self):
        lay = self.lay
        self.named["C7_T1"] = self.point(P.vertebra_part("T1"), lay.spine_point(lay.z_c7))
        self.named["L3_L4"] = self.point(P.vertebra_part("L4"), lay.spine_point(lay.omphalion_z()))

    def axis_target(self, top_node, fraction):
        """A CoG target: height at `fraction` of the way from `top_node` down to the H-point (de Leva's
        fractions along the segment axis, vertical in this upright posture), AP position at the centre of
        the torso's cross-section there, y = 0."""
        top, hp = self.mesh.coords(self.named[top_node]), self.mesh.coords(self.named["H_POINT"])
        z = top[2] + fraction * (hp[2] - top[2])
        return np.array([self.lay.section(z)[0], 0.0, z])

    def torso_target(self):
        return self.axis_target("C7_T1", self.t.com["trunk"])

    def pelvis_target(self):
        return self.axis_target("L3_L4", self.t.com["lower_trunk"])
