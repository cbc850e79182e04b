"""Hill-type line muscles of the neck and the lumbar spine, and the posture controllers driving them.

Each muscle is one *MAT_MUSCLE truss between two attachment points, in a part of its own so that the
controllers can drive it. Attachment points are offsets (mm in the adult male, scaled with stature)
from the bodies' anatomical centres, after the origins and insertions of anatomy atlases; the
physiological cross-sections (PCSA, mm^2 in the adult male, scaled with stature squared) are hbm's
readings of Borst et al. (2011, neck) and Christophy et al. (2012, lumbar spine) [M].
"""

import numpy as np

import actuators
import parts as P
from kfile import row
from layout import THORACIC

# name, origin, insertion, PCSA, role (flexor +1 / extensor -1 in the sagittal plane, 0 a lateral bender only)
NECK = [
    ("SCM_STERNAL", ("T1", "manubrium"), ("HEAD", "mastoid"), 160, 1),
    ("SCM_CLAVICULAR", ("T1", "clavicle"), ("HEAD", "mastoid"), 120, 1),
    ("TRAPEZIUS_UPPER_1", ("T1", "scapula"), ("HEAD", "occiput_sup"), 120, -1),
    ("TRAPEZIUS_UPPER_2", ("T1", "scapula"), ("C6", "spinous"), 100, -1),
    ("SPLENIUS_CAPITIS_1", ("T1", "spinous"), ("HEAD", "mastoid"), 90, -1),
    ("SPLENIUS_CAPITIS_2", ("T3", "spinous"), ("HEAD", "occiput_lat"), 90, -1),
    ("SEMISPINALIS_CAPITIS_1", ("T1", "transverse"), ("HEAD", "occiput_sup"), 130, -1),
    ("SEMISPINALIS_CAPITIS_2", ("C5", "transverse"), ("HEAD", "occiput_inf"), 100, -1),
    ("LONGUS_CAPITIS_1", ("C4", "anterior"), ("HEAD", "basiocciput"), 40, 1),
    ("LONGUS_CAPITIS_2", ("C6", "anterior"), ("HEAD", "basiocciput"), 40, 1),
    ("LONGUS_COLLI_1", ("C3", "anterior"), ("C1", "anterior"), 25, 1),
    ("LONGUS_COLLI_2", ("C5", "anterior"), ("C2", "anterior"), 30, 1),
    ("LONGUS_COLLI_3", ("T1", "anterior"), ("C4", "anterior"), 30, 1),
    ("SCALENUS_ANTERIOR", ("T1", "first_rib"), ("C4", "transverse"), 80, 1),
    ("SCALENUS_MEDIUS", ("T1", "first_rib_lat"), ("C3", "transverse"), 90, 1),
    ("SCALENUS_POSTERIOR", ("T1", "transverse"), ("C5", "transverse"), 60, -1),
    ("LEVATOR_SCAPULAE_1", ("T1", "scapula"), ("C1", "transverse"), 100, -1),
    ("LEVATOR_SCAPULAE_2", ("T1", "scapula"), ("C3", "transverse"), 100, -1),
    ("MULTIFIDUS_C_1", ("C6", "transverse"), ("C4", "spinous"), 60, -1),
    ("MULTIFIDUS_C_2", ("C7", "transverse"), ("C5", "spinous"), 60, -1),
    ("MULTIFIDUS_C_3", ("T1", "transverse"), ("C6", "spinous"), 60, -1),
    ("MULTIFIDUS_C_4", ("C5", "transverse"), ("C3", "spinous"), 60, -1),
    ("SEMISPINALIS_CERVICIS", ("T2", "transverse"), ("C2", "spinous"), 120, -1),
    ("SPLENIUS_CERVICIS", ("T3", "spinous"), ("C2", "transverse"), 60, -1),
    ("RECTUS_CAPITIS_POSTERIOR", ("C2", "spinous"), ("HEAD", "occiput_inf"), 50, -1),
    ("OBLIQUUS_CAPITIS_SUPERIOR", ("C1", "transverse"), ("HEAD", "occiput_lat"), 40, -1),
]

LUMBAR = [
    ("ILIOCOSTALIS_1", ("PELVIS", "iliac_crest_post"), ("T12", "rib_angle"), 240, -1),
    ("ILIOCOSTALIS_2", ("PELVIS", "iliac_crest_post"), ("T11", "rib_angle"), 240, -1),
    ("ILIOCOSTALIS_3", ("PELVIS", "iliac_crest_post"), ("T10", "rib_angle"), 240, -1),
    ("ILIOCOSTALIS_4", ("PELVIS", "iliac_crest_post"), ("L1", "rib_angle"), 240, -1),
] + [(f"LONGISSIMUS_L{k}", ("PELVIS", "psis"), (f"L{k}", "transverse"), 160, -1) for k in range(1, 6)] + [
    (f"MULTIFIDUS_L{k}", ("PELVIS", "sacrum"), (f"L{k}", "spinous"), 140, -1) for k in range(1, 6)] + [
    ("QUADRATUS_LUMBORUM_1", ("PELVIS", "iliac_crest"), ("T12", "transverse"), 60, 0),
    ("QUADRATUS_LUMBORUM_2", ("PELVIS", "iliac_crest"), ("L1", "transverse"), 60, 0),
    ("QUADRATUS_LUMBORUM_3", ("PELVIS", "iliac_crest"), ("L3", "transverse"), 60, 0),
] + [(f"PSOAS_L{k}", (f"L{k}", "psoas"), ("FEMUR", "lesser_trochanter"), 120, 1) for k in range(1, 6)] + [
    ("RECTUS_ABDOMINIS_1", ("PELVIS", "pubis"), ("RIB", "rib5_front"), 250, 1),
    ("RECTUS_ABDOMINIS_2", ("PELVIS", "pubis"), ("RIB", "rib7_front"), 250, 1),
    ("OBLIQUUS_EXTERNUS_1", ("PELVIS", "asis"), ("RIB", "rib8_lat"), 250, 1),
    ("OBLIQUUS_EXTERNUS_2", ("PELVIS", "iliac_crest"), ("RIB", "rib10_lat"), 250, 1),
    ("OBLIQUUS_INTERNUS_1", ("PELVIS", "asis"), ("RIB", "rib10_front"), 200, 1),
    ("OBLIQUUS_INTERNUS_2", ("PELVIS", "iliac_crest"), ("RIB", "rib11_lat"), 200, 1),
]

# The abdominal wall pulls the ribcage, not a vertebra: driven by the lumbar controller it would fold the
# thoracic spine (which has no muscles of its own here), so it stays passive.
ABDOMINAL_WALL = ("RECTUS_ABDOMINIS", "OBLIQUUS_EXTERNUS", "OBLIQUUS_INTERNUS")

# offsets from a vertebra's centre (x, y for the left side, z), mm in the adult male; the transverse
# processes by region: anterolateral in the neck, posterolateral in the thorax, lateral in the lumbar spine
VERTEBRA_POINTS = {"spinous": (-38, 3, -4), "anterior": (10, 8, 0), "rib_angle": (-45, 55, 0), "psoas": (5, 22, 0)}
TRANSVERSE = {"C": (-6, 28, 0), "T": (-25, 28, 0), "L": (-20, 38, 0)}

# The dorsal (erector) muscles lie on the laminae behind the vertebral bodies, not on the straight line
# between their ends: their via points are kept at least this far behind each vertebra's centre (mm in
# the adult male), which gives them the extension moment arms of the anatomy (at L3/L4 about 5-6 cm for
# the erector spinae, McGill and Norman 1987; at C7/T1 3-5 cm for the capitis and cervicis extensors,
# Vasavada et al. 1998) [M].
DORSAL = {"neck": (("TRAPEZIUS", "SPLENIUS", "SEMISPINALIS", "MULTIFIDUS"), 40.0),
          "lumbar": (("ILIOCOSTALIS", "LONGISSIMUS", "MULTIFIDUS"), 50.0)}
HEAD_POINTS = {"mastoid": (-10, 45, 15), "occiput_sup": (-45, 20, 35), "occiput_inf": (-35, 12, 12),
               "occiput_lat": (-35, 35, 20), "basiocciput": (15, 8, 0)}


class MuscleLine:
    def __init__(self, name, side, pid, nodes, pcsa, role, region, head):
        self.name, self.side, self.pid, self.nodes = name, side, pid, list(nodes)
        self.pcsa, self.role, self.region, self.head = pcsa, role, region, head


def add(body):
    lay, s, m = body.lay, body.s, body.mesh
    body.muscles = []
    z1 = lay.vertebra_z[0]

    def vertebra(name):
        if name[0] == "C":
            z = lay.cervical_z[int(name[1:]) - 1]
            return np.array([lay.cervical_x(z), 0.0, z])
        k = int(name[1:]) - 1 + (THORACIC if name[0] == "L" else 0)
        return lay.spine_point(lay.vertebra_z[k])

    def torso_front(z):
        xc, a, b = lay.section(z)
        return xc + a, b

    cage = sorted({n for pid in (P.RIBS, P.CARTILAGE, P.STERNUM) for _, ns in m.parts[pid].elements for n in ns})

    def nearest_rib_node(p):
        """The ribcage node nearest to p: the abdominal muscles pull on the ribs, not on a flesh node."""
        x = np.array([m.coords(n) for n in cage])
        return cage[int(np.argmin(np.linalg.norm(x - p, axis=1)))]

    def attach(owner, point, side):
        sgn = 1.0 if side == "L" else -1.0
        flip = np.array([1.0, sgn, 1.0])
        if owner == "HEAD":
            p = np.array([lay.x_oc, 0.0, lay.z_oc]) + s * flip * np.array(HEAD_POINTS[point])
            return body.point(P.HEAD, p)
        if owner == "RIB":  # a node of the ribcage: deformable
            r = int(point[3:].split("_")[0])
            z = lay.vertebra_z[r - 1]
            xf, b = torso_front(z)
            xc = lay.section(z)[0]
            p = np.array([xf - 10 * s, sgn * 40 * s, z]) if point.endswith("front") else np.array([xc, sgn * 0.9 * b, z])
            return nearest_rib_node(p)
        if owner == "FEMUR":
            p = np.array([25 * s, sgn * (lay.hip_half - 10 * s), lay.z_hip - 30 * s])
            return body.point(P.limb_part(side, "thigh", True), p)
        if owner == "PELVIS":
            z = lay.z_s1
            xs = lay.spine_x(z)
            xf, b = torso_front(lay.z_hip + 20 * s)
            pts = {"iliac_crest": (xs + 10 * s, 110 * s, z + 20 * s), "psis": (xs - 30 * s, 40 * s, z - 20 * s),
                   "iliac_crest_post": (xs - 40 * s, 65 * s, z + 10 * s),
                   "sacrum": (xs - 45 * s, 15 * s, z - 15 * s), "pubis": (xf - 25 * s, 20 * s, lay.z_hip + 20 * s),
                   "asis": (xf - 50 * s, 105 * s, z - 10 * s)}
            x, y, zz = pts[point]
            return body.point(P.PELVIS, (x, sgn * y, zz))
        c = vertebra(owner)
        if point in ("manubrium", "clavicle", "scapula", "first_rib", "first_rib_lat"):
            z = lay.z_c7 - 0.02 * lay.t.stature
            xf, b = torso_front(z)
            pts = {"manubrium": (xf - 15 * s, 20 * s, z), "clavicle": (xf - 30 * s, 70 * s, z + 10 * s),
                   "scapula": (c[0] - 40 * s, 110 * s, z), "first_rib": (c[0] + 30 * s, 45 * s, z1 - 10 * s),
                   "first_rib_lat": (c[0] + 10 * s, 60 * s, z1 - 10 * s)}
            x, y, zz = pts[point]
            p = np.array([x, sgn * y, zz])
        else:
            off = TRANSVERSE[owner[0]] if point == "transverse" else VERTEBRA_POINTS[point]
            p = c + s * flip * np.array(off)
        return body.point(P.vertebra_part(owner), p)

    # The spine's bodies from the pelvis up. A muscle spanning several levels runs through a via point on
    # each vertebra between its ends (a chain of trusses in one *PART_AVERAGED part, one force): a
    # straight line from T1 to the skull would cut in front of the cervical spine as the neck flexes
    # and turn an extensor into a flexor.
    chain = ["PELVIS"] + [f"L{k}" for k in range(5, 0, -1)] + [f"T{k}" for k in range(12, 0, -1)] + \
        [f"C{k}" for k in range(7, 0, -1)] + ["HEAD"]

    def via_points(a, b, pa, pb, dorsal):
        if a not in chain or b not in chain:
            return []
        ia, ib = chain.index(a), chain.index(b)
        step = 1 if ib > ia else -1
        out = []
        for k in range(ia + step, ib, step):
            c = vertebra(chain[k])
            t = (c[2] - pa[2]) / (pb[2] - pa[2]) if abs(pb[2] - pa[2]) > 1e-9 else 0.5
            if 0.05 < t < 0.95:  # a vertebra beside the muscle's span, not between its ends, takes no via
                p = pa + t * (pb - pa)
                p[0] = min(p[0], c[0] - dorsal * s)
                out.append(body.point(P.vertebra_part(chain[k]), p))
        return out

    pid = P.MUSCLE0
    for region, table in (("neck", NECK), ("lumbar", LUMBAR)):
        for side in ("L", "R"):
            for name, (o_body, o_pt), (i_body, i_pt), pcsa, role in table:
                pid += 1
                n1, n2 = attach(o_body, o_pt, side), attach(i_body, i_pt, side)
                if np.linalg.norm(m.coords(n1) - m.coords(n2)) < 5 * s:
                    raise ValueError(f"muscle {name}_{side}: origin and insertion coincide")
                names, depth = DORSAL[region]
                dorsal = depth if name.startswith(names) else -np.inf
                nodes = [n1] + via_points(o_body, i_body, m.coords(n1), m.coords(n2), dorsal) + [n2]
                body.muscles.append(MuscleLine(f"{name}_{side}", side, pid, nodes, pcsa * s * s, role, region,
                                               i_body == "HEAD"))


def muscle_cards(body):
    """Parts, sections, the one *MAT_MUSCLE and the truss elements."""
    out = ["*MAT_MUSCLE_TITLE\nHill muscle: PIS 0.5 MPa, SRM 10 lengths/s, exponential passive (CER 6); massless lines (the flesh carries the muscles' mass) [M]\n",
           row([P.M_MUSCLE, 1.0e-9, 1.0, 0.01, 5.0e-4, 0.6, 6.0, 0.0]), row([0.0, 1.0, 1.0, 1.0, 0.0])]
    eid = 1
    for mu in body.muscles:
        sec = P.S_MUSCLE0 + (mu.pid - P.MUSCLE0)
        out.append(f"*SECTION_BEAM\n{row([sec, 3])}{row([round(mu.pcsa, 3)])}")
        kw = "PART_AVERAGED" if len(mu.nodes) > 2 else "PART"
        out.append(f"*{kw}\n{mu.name}\n{row([mu.pid, sec, P.M_MUSCLE])}")
    rows = []
    for mu in body.muscles:
        for a, b in zip(mu.nodes[:-1], mu.nodes[1:]):
            rows.append(f"{1000000 + eid:8d}{mu.pid:8d}{a:8d}{b:8d}\n")
            eid += 1
    out.append("*ELEMENT_BEAM\n" + "".join(rows))
    return "".join(out)


def controllers(body, preset):
    """*HBM_CONTROLLER_PID cards: head in space (all axes, optimal recruitment of the muscles that insert on
    the skull), cervical (C4 against T1) and lumbar (T12 against the pelvis, not the abdominal wall), the
    last two in flexion-extension and lateral bending (table rows per axis)."""
    label = {1: "attentive", 2: "inattentive"}[preset]
    # The model's own presets on PRESET 0 cards: hbm's PRESET 1/2 impose a co-contraction of 0.4/0.1 on
    # every driven muscle, whose compression buckles this model's cervical column (measured: C4 flexed
    # 38 degrees against T1 within 40 ms of a gravity run); resting tone here is a few per cent.
    delay, gain, cocon = {1: (20.0, 1.0, 0.05), 2: (60.0, 0.25, 0.02)}[preset]
    # head gains scale with the head's gravity moment (mass times size) against the adult male's 5.2 kg
    hs = body.t.segment_mass("head_neck") * body.s / (0.0694 * 75.0) * gain
    out = [f"*KEYWORD\n*TITLE\nhbm occupant {body.t.name}: posture controllers, {label} preset\n",
           "$ Include after the model. Gains: docs/models.md; presets: docs/controllers.md.\n"]
    oc_node = next(j for j in body.joints if j["name"] == "OC-C1")["nodes"][0]
    # 1: head in space; demand a moment (kN mm = N m): KP 5 N m/rad, KI 1 N m/(rad s), KD 0.3 N m s/rad
    out.append("*HBM_CONTROLLER_PID_TITLE\nhead in space\n" + row([1, P.HEAD, 0, 0, 0.0]) +
               row([5.0 * hs, 0.001 * hs, 300.0 * hs, None, 10.0, -20.0 * hs, 20.0 * hs]) +
               row([delay, 10.0, 40.0, cocon, 0]) + row([1, 3.0, oc_node]))
    out.append("*HBM_CONTROLLER_MUSCLES\n" + row([1]) + "".join(row([mu.pid, mu.role]) for mu in body.muscles
                                                                if mu.region == "neck" and mu.head))
    # 2: cervical spine, C4 against T1; 3: lumbar, T12 against the pelvis. Axis 2 (flexion positive) drives
    # the flexors (role +1) or the extensors (-1); axis 1 (positive: the top tilts to the right, -y) the
    # right-side muscles or the left-side ones.
    for cid, title, pid, ref, region, pick, kp in (
            (2, "cervical spine (C4 against T1)", P.vertebra_part("C4"), P.vertebra_part("T1"), "neck",
             lambda mu: not mu.head, 1.5),
            (3, "lumbar spine (T12 against the pelvis)", P.vertebra_part("T12"), P.PELVIS, "lumbar",
             lambda mu: not mu.name.startswith(ABDOMINAL_WALL), 0.5)):
        out.append(f"*HBM_CONTROLLER_PID_TITLE\n{title}\n" + row([cid, pid, ref, 0, 0.0]) +
                   row([kp * gain, 0.0003 * gain, 50.0 * gain, None, 10.0, -1.0, 1.0]) +
                   row([delay, 10.0, 40.0, cocon, 0]))
        driven = [mu for mu in body.muscles if mu.region == region and pick(mu)]
        out.append("*HBM_CONTROLLER_MUSCLES\n" + row([cid]) + "".join(
            (row([mu.pid, mu.role, 1.0, 2]) if mu.role else "") + row([mu.pid, 1 if mu.side == "R" else -1, 1.0, 1])
            for mu in driven))
    # joint torque actuators at every spinal level (actuators.py): the spine's intrinsic stiffness, with no
    # neural delay; the inattentive preset halves them (a quarter, as its muscle gains, would leave the
    # levels below gravity's own stiffness)
    out.append(actuators.spine_actuators(body, {1: 1.0, 2: 0.5}[preset]))
    out.append("*END\n")
    return "".join(out)
