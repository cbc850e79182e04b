"""The model's keyword files."""

import numpy as np

import parts as P
from muscles import muscle_cards
from kfile import Deck, curve, element_rows, node_rows, node_set, row

# Joint moment-angle laws per region: M = k1 th + k3 th^3 (N m = kN mm, th in rad), k3 from the moment
# m_ref at th_ref degrees; extension (th < 0 about y) scaled by `ext`; damping c in N m s/rad.
# hbm's reading of the ranges reported for functional spinal units (cervical: Wheeldon et al. 2006;
# thoracic and lumbar: Panjabi et al. 1976, Heuer et al. 2007) and of passive limb joints [M].
JOINT_RPS = 0.1

# Node set ids of the segments (the contract with tests and users: docs/models.md).
SEGMENT_SET_IDS = {"head_neck": 1, "torso": 2, "pelvis": 3}
for _side, _base in (("L", 10), ("R", 20)):
    for _k, _seg in enumerate(("upper_arm", "forearm", "hand", "thigh", "shank", "foot")):
        SEGMENT_SET_IDS[f"{_seg}_{_side}"] = _base + 1 + _k

JOINT_LAWS = {
    "cervical": {"k1": 3.0, "flex": (2.0, 10.0), "ext": 1.25, "lat": (2.0, 10.0), "axial": (1.5, 10.0), "c": 0.05},
    "thoracic": {"k1": 20.0, "flex": (6.0, 5.0), "ext": 1.25, "lat": (6.0, 5.0), "axial": (4.0, 5.0), "c": 0.5},
    "lumbar": {"k1": 15.0, "flex": (10.0, 8.0), "ext": 1.2, "lat": (10.0, 8.0), "axial": (10.0, 3.0), "c": 0.5},
    "hip": {"k1": 1.0, "flex": (30.0, 60.0), "ext": 1.0, "lat": (30.0, 40.0), "axial": (20.0, 40.0), "c": 0.5},
    "shoulder": {"k1": 0.5, "flex": (10.0, 60.0), "ext": 1.0, "lat": (10.0, 60.0), "axial": (5.0, 60.0), "c": 0.2},
    "knee": {"k1": 1.0, "flex": (10.0, 40.0), "ext": 1.0, "lat": None, "axial": None, "c": 0.3},
    "elbow": {"k1": 0.5, "flex": (5.0, 40.0), "ext": 1.0, "lat": None, "axial": None, "c": 0.1},
    "ankle": {"k1": 1.0, "flex": (10.0, 30.0), "ext": 1.0, "lat": None, "axial": None, "c": 0.2},
    "wrist": {"k1": 0.3, "flex": (3.0, 40.0), "ext": 1.0, "lat": (3.0, 30.0), "axial": (2.0, 40.0), "c": 0.05},
}

MATERIALS = """*MAT_VISCOELASTIC_TITLE
flesh: skin, fat and muscle as one viscoelastic solid [M]
{flesh}*MAT_VISCOELASTIC_TITLE
thoracic organs (heart, lungs) [M]
{thorax}*MAT_VISCOELASTIC_TITLE
abdominal organs [M]
{abdomen}*MAT_PIECEWISE_LINEAR_PLASTICITY_TITLE
rib: cortical-trabecular beam, plastic with failure [M]
{rib}*MAT_ELASTIC_TITLE
costal cartilage [M]
{cart}*MAT_PIECEWISE_LINEAR_PLASTICITY_TITLE
sternum [M]
{sternum}*MAT_ELASTIC_TITLE
intercostal tissue [M]
{ic}*MAT_RIGID_TITLE
bone bodies (mass and inertia from *PART_INERTIA)
{rigid}"""


def moment_curve(lcid, law, key, s3, sign_ext, title):
    k1 = law["k1"] * s3
    if law[key] is None:
        return ""
    m_ref, th_ref = law[key]
    th_ref = np.radians(th_ref)
    k3 = max(0.0, (m_ref * s3 - k1 * th_ref) / th_ref ** 3)
    pts = []
    for th in np.linspace(-1.0, 1.0, 41):
        mom = k1 * th + k3 * th ** 3
        if th < 0 and sign_ext:
            mom *= law["ext"]
        pts.append((th, mom))
    return curve(lcid, pts, title)


def part_inertia_card(p, material, total, c, inertia):
    """*PART_INERTIA of part p: its mass `total` at centre c with the 3 x 3 `inertia` about c, at rest."""
    return (f"*PART_INERTIA\n{p.title}\n" + row([p.pid, p.section, material]) +
            row([float(c[0]), float(c[1]), float(c[2]), float(total), 0, 0]) +
            row([float(inertia[0, 0]), float(inertia[0, 1]), float(inertia[0, 2]), float(inertia[1, 1]),
                 float(inertia[1, 2]), float(inertia[2, 2])]) + row([0.0] * 6))


def joint_cards(body, joints, damping=None):
    """The joints with their coordinate systems, generalized stiffness and curves (JID = CID = position in
    body.joints + 1). `damping` (N m s/rad) replaces the laws' damping (the flexion test's settling)."""
    s3 = body.s ** 3
    out = []
    for jt in joints:
        j = body.joints.index(jt)
        jid, cid, lc = j + 1, j + 1, 1000 + 10 * j
        kw = "CONSTRAINED_JOINT_SPHERICAL_ID" if jt["kind"] == "spherical" else "CONSTRAINED_JOINT_REVOLUTE_ID"
        # RPS: a vertebra or T1 holds up to four joints, whose summed penalty frequencies would otherwise
        # set the model's step (docs/theory/joints.md); a tenth of the penalty gives about 3 times the
        # step. The gap it allows is microns (k = 0.025 m/dt^2: 3e2 kN/mm on a 50 g vertebra at 2 us).
        pairs = jt["nodes"] + [None] * (6 - len(jt["nodes"]))
        out.append(f"*{kw}\n{jid:10d}{jt['name']}\n" + row(pairs + [JOINT_RPS]))
        law = JOINT_LAWS[jt["stiffness"]]
        p = jt["point"]
        out.append("*DEFINE_COORDINATE_SYSTEM\n" + row([cid, float(p[0]), float(p[1]), float(p[2]), float(p[0]) + 1.0,
                                                        float(p[1]), float(p[2])]) +
                   row([float(p[0]), float(p[1]) + 1.0, float(p[2])]))
        ids = []
        for key, ext in (("lat", False), ("flex", True), ("axial", False)):
            text = moment_curve(lc + len(ids), law, key, s3, ext, f"{jt['name']} {key} moment (kN mm) vs angle (rad)")
            ids.append(lc + len(ids) if text else 0)
            out.append(text)
        c = (law["c"] * s3 if damping is None else damping) * 1000.0  # N m s/rad -> kN mm per rad/ms
        out.append(curve(lc + 5, [(-10.0, -10.0 * c), (10.0, 10.0 * c)], f"{jt['name']} damping moment vs rad/ms"))
        damp = [lc + 5 if i else 0 for i in ids]
        # the angles are those of body B relative to body A: a spinal joint's A is the body below, so that
        # flexion (the upper body turning forward, +y) is a positive angle and meets the flexion branch of
        # its curve (a = upper, b = lower in body.joints; the limbs' laws are symmetric)
        pa, pb = (jt["b"], jt["a"]) if jt["stiffness"] in P.SPINE_LAWS else (jt["a"], jt["b"])
        out.append("*CONSTRAINED_JOINT_STIFFNESS_GENERALIZED\n" + row([jid, pa, pb, cid, cid, jid]) +
                   row(ids + damp) + row([]) + row([]))
    return "".join(out)


def write_model(body):
    t, mesh = body.t, body.mesh
    d = Deck(f"hbm occupant {t.name}: stature {t.stature:g} mm, mass {t.mass:g} kg, seated height "
             f"{t.seated_height:g} mm (generated by hbm_meshes/generator; do not edit by hand)")
    d.comment("Units: mm, ms, kg (force kN, stress GPa, moment kN mm = N m). x forward, y left, z up;\n"
              "seat surface z = 0, H-point at x = 0. Values marked [M] in the generator are hbm's readings of\n"
              "the literature from memory; see docs/models.md.")
    d.kw("NODE", node_rows((i + 1, x) for i, x in enumerate(mesh.x)))
    s = body.s
    # sections
    d.kw("SECTION_SOLID_TITLE", "soft tissue hexahedra\n", row([P.S_SOLID, 1]))
    d.kw("SECTION_SHELL_TITLE", "rigid bone tubes\n", row([P.S_BONE_SHELL, 2, 1.0, 2]), row([2.0, 2.0, 2.0, 2.0]))
    d.kw("SECTION_SHELL_TITLE", "head surface\n", row([P.S_HEAD, 2, 1.0, 2]), row([3.0, 3.0, 3.0, 3.0]))
    d.kw("SECTION_SHELL_TITLE", "sternum\n", row([P.S_STERNUM, 2, 1.0, 3]), row([6.0 * s] * 4))
    d.kw("SECTION_SHELL_TITLE", "intercostal tissue\n", row([P.S_INTERCOSTAL, 2, 1.0, 2]), row([3.0 * s] * 4))
    d.kw("SECTION_SHELL_TITLE", "rib: a strip of shells, radial thickness 7 mm in the adult male\n",
         row([P.S_RIB, 2, 1.0, 3]), row([7.0 * s] * 4))
    d.kw("SECTION_SHELL_TITLE", "costal cartilage\n", row([P.S_CARTILAGE, 2, 1.0, 3]), row([7.0 * s] * 4))
    # materials (MID RO ...); viscoelastic: BULK G0 GI BETA
    mats = MATERIALS.format(
        flesh=row([P.M_FLESH, 1.0e-6, 5.0e-3, 5.0e-5, 1.0e-5, 0.1]),
        thorax=row([P.M_THORAX, 0.9e-6, 2.0e-3, 2.0e-5, 5.0e-6, 0.1]),
        abdomen=row([P.M_ABDOMEN, 1.0e-6, 2.0e-3, 2.0e-5, 5.0e-6, 0.1]),
        rib=row([P.M_RIB, 2.0e-6, 10.0, 0.3, 0.08, 1.0, 0.018]) + row([0.0, 0.0]) + row([0.0]) + row([0.0]),
        cart=row([P.M_CARTILAGE, 1.1e-6, 0.025, 0.4]),
        sternum=row([P.M_STERNUM, 2.0e-6, 10.0, 0.3, 0.08, 1.0, 0.018]) + row([0.0, 0.0]) + row([0.0]) + row([0.0]),
        ic=row([P.M_INTERCOSTAL, 1.0e-6, 0.005, 0.3]),
        rigid=row([P.M_RIGID, 1.0e-6, 10.0, 0.3]) + row([0.0, 0, 0]))
    d.parts.append(mats)
    # parts
    for pid in sorted(mesh.parts):
        p = mesh.parts[pid]
        if pid in body.bodies:
            d.parts.append(part_inertia_card(p, p.material, *body.bodies[pid].inertia))
        else:
            d.kw("PART", f"{p.title}\n", row([pid, p.section, p.material]))
    for kind, kw, width in (("solid", "ELEMENT_SOLID", 8), ("shell", "ELEMENT_SHELL", 4), ("beam", "ELEMENT_BEAM", 3)):
        rows = [(eid, p.pid, ns) for p in mesh.parts.values() if p.kind == kind for eid, ns in p.elements]
        if rows:
            d.kw(kw, element_rows(sorted(rows)))
    # rigid bodies' extra nodes
    sets = ""
    extra = ""
    for pid, b in sorted(body.bodies.items()):
        ids = sorted(set(b.extra))
        sets += node_set(1000 + pid, ids, f"extra nodes of {b.name}")
        extra += row([pid, 1000 + pid, 0])
    d.parts.append(sets)
    d.kw("CONSTRAINED_EXTRA_NODES_SET", extra)
    d.parts.append(joint_cards(body, body.joints))
    d.parts.append(muscle_cards(body))
    # named reference points
    def desc(name):
        return NAMED_DESC.get(name) or NAMED_DESC.get(name[:-2], "")

    hist = "".join(f"{nid:10d}{name} {desc(name)}\n" for name, nid in sorted(body.named.items(), key=lambda kv: kv[1]))
    d.kw("DATABASE_HISTORY_NODE_ID", hist)
    # segment node sets and the skin
    for name in sorted(body.segments, key=lambda n: SEGMENT_SET_IDS[n]):
        d.parts.append(node_set(SEGMENT_SET_IDS[name], sorted(body.segments[name]), f"SEGMENT_{name.upper()}"))
    skin = "".join(row(f) for f in body.skin)
    d.kw("SET_SEGMENT_TITLE", "SKIN: outer faces of the flesh (the head's surface is part 1)\n", row([1]), skin)
    return d


NAMED_DESC = {
    "HEAD_CG": "head centre of gravity", "NASION": "nasion", "FOREHEAD": "forehead", "VERTEX": "vertex",
    "TRAGION": "tragion (ear)", "T1": "T1 vertebral body", "T8": "T8 vertebral body", "T12": "T12 vertebral body",
    "STERNUM_UPPER": "upper sternum (rib 3 level)", "STERNUM_MID": "mid sternum (rib 6 level)",
    "STERNUM_LOWER": "lower sternum (rib 8 level)", "SPINE_UPPER": "spine at the upper sternum level",
    "SPINE_MID": "spine at the mid sternum level", "SPINE_LOWER": "spine at the lower sternum level",
    "H_POINT": "H-point (mid hip joint centres)", "OC": "occipital condyles (head-neck joint centre)", "C7_T1": "C7/T1 joint centre", "L3_L4": "L3/L4 joint centre",
    "KNEE": "knee joint centre", "ANKLE": "ankle joint centre", "HEEL": "heel (sole)", "SHOULDER": "shoulder joint",
}
