"""Part, material and section numbering of the generated occupants (stable across models)."""

HEAD, NECK_FLESH, TORSO_FLESH, THORAX_ORGANS, ABDOMEN_ORGANS, BUTTOCK_FLESH = 1, 2, 3, 4, 5, 6
RIBS, CARTILAGE, STERNUM, INTERCOSTAL, PELVIS = 7, 8, 9, 10, 11
CERVICAL0, THORACIC0, LUMBAR0 = 20, 30, 50  # C1 = 21 .. C7 = 27, T1 = 31 .. T12 = 42, L1 = 51 .. L5 = 55
LEFT, RIGHT = 100, 200  # limb parts: side base + the offsets below
LIMB = {"upper_arm": 1, "forearm": 3, "hand": 5, "thigh": 7, "shank": 9, "foot": 11}  # flesh; bone = +1
MUSCLE0 = 1000  # muscle parts 1001 ...
SPINE_LAWS = ("cervical", "thoracic", "lumbar")  # the joint laws of the spine (write.JOINT_LAWS)

# materials
M_FLESH, M_THORAX, M_ABDOMEN, M_RIB, M_CARTILAGE, M_STERNUM, M_INTERCOSTAL, M_RIGID, M_MUSCLE = range(1, 10)
# sections
S_SOLID, S_BONE_SHELL, S_RIB, S_CARTILAGE, S_STERNUM, S_INTERCOSTAL, S_HEAD = range(1, 8)
S_MUSCLE0 = 100

BONE_NAMES = {"upper_arm": "HUMERUS", "forearm": "FOREARM_BONES", "hand": "HAND_BONES",
              "thigh": "FEMUR", "shank": "TIBIA_FIBULA", "foot": "FOOT_BONES"}


def vertebra_part(name):
    region, k = name[0], int(name[1:])
    return {"C": CERVICAL0, "T": THORACIC0, "L": LUMBAR0}[region] + k


def limb_part(side, segment, bone=False):
    return (LEFT if side == "L" else RIGHT) + LIMB[segment] + (1 if bone else 0)
