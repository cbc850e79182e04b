"""Anthropometric targets of a seated occupant from its generation inputs.

Segment mass fractions and centre-of-mass positions of adults: de Leva (1996), "Adjustments to
Zatsiorsky-Seluyanov's segment inertia parameters", J Biomech 29(9):1223-1230 (table 4: mass
fractions, CoM as a fraction of the segment length from its proximal end). The child's fractions
are hbm's reading of Jensen (1986, J Biomech 19:359) for age 6, from memory [M]; every value can be
overridden in the model's inputs.json. Lengths are fractions of stature after Drillis and Contini
(1966) as Winter's "Biomechanics and Motor Control of Human Movement" shows them [M], with the
child's head and trunk proportions overridden in its inputs.
"""

import json

# Mass fractions of the whole body. "head_neck" is de Leva's head (vertex to cervicale);
# hbm splits it into the rigid head and the neck by "head_share".
MASS_FRACTIONS = {
    "male": {"head_neck": 0.0694, "upper_trunk": 0.1596, "mid_trunk": 0.1633, "lower_trunk": 0.1117,
             "upper_arm": 0.0271, "forearm": 0.0162, "hand": 0.0061,
             "thigh": 0.1416, "shank": 0.0433, "foot": 0.0137},
    "female": {"head_neck": 0.0668, "upper_trunk": 0.1545, "mid_trunk": 0.1465, "lower_trunk": 0.1247,
               "upper_arm": 0.0255, "forearm": 0.0138, "hand": 0.0056,
               "thigh": 0.1478, "shank": 0.0481, "foot": 0.0129},
    "child": {"head_neck": 0.155, "upper_trunk": 0.150, "mid_trunk": 0.150, "lower_trunk": 0.120,
              "upper_arm": 0.025, "forearm": 0.015, "hand": 0.008,
              "thigh": 0.1055, "shank": 0.0455, "foot": 0.0135},
}

# Trunk CoM as a fraction of cervicale -> mid-hip from the cervicale (de Leva table 4: 0.5138 male,
# 0.4964 female); lower trunk (omphalion -> mid-hip) from the omphalion (0.6115 male, 0.4920 female).
COM_FRACTIONS = {
    "male": {"trunk": 0.5138, "lower_trunk": 0.6115, "head_neck": 0.5002},
    "female": {"trunk": 0.4964, "lower_trunk": 0.4920, "head_neck": 0.4841},
    "child": {"trunk": 0.50, "lower_trunk": 0.55, "head_neck": 0.50},
}

# Lengths and breadths as fractions of stature (Drillis-Contini) [M].
PROPORTIONS = {
    "adult": {"head_neck": 0.182, "head_height": 0.130, "head_length": 0.112, "head_breadth": 0.088,
              "neck_diameter": 0.068, "upper_arm": 0.186, "forearm": 0.146, "hand": 0.108,
              "thigh": 0.245, "shank": 0.246, "foot": 0.152, "ankle_height": 0.039,
              "hip_joints": 0.096, "hip_breadth": 0.210, "chest_breadth": 0.174, "chest_depth": 0.130,
              "waist_breadth": 0.160, "waist_depth": 0.125, "buttock_depth": 0.055},
    "child": {"head_neck": 0.215, "head_height": 0.170, "head_length": 0.155, "head_breadth": 0.125,
              "neck_diameter": 0.070, "upper_arm": 0.180, "forearm": 0.140, "hand": 0.100,
              "thigh": 0.230, "shank": 0.225, "foot": 0.150, "ankle_height": 0.040,
              "hip_joints": 0.100, "hip_breadth": 0.200, "chest_breadth": 0.180, "chest_depth": 0.135,
              "waist_breadth": 0.165, "waist_depth": 0.130, "buttock_depth": 0.048},
}


class Targets:
    """The inputs of one model and everything derived from them (mm, kg)."""

    def __init__(self, inputs):
        self.inputs = inputs
        self.name = inputs["name"]
        self.sex = inputs["sex"]  # male, female, child
        self.stature = float(inputs["stature"])
        self.mass = float(inputs["mass"])
        self.seated_height = float(inputs["seated_height"])
        self.fractions = dict(MASS_FRACTIONS[self.sex], **inputs.get("mass_fractions", {}))
        self.com = dict(COM_FRACTIONS[self.sex], **inputs.get("com_fractions", {}))
        group = "child" if self.sex == "child" else "adult"
        self.prop = dict(PROPORTIONS[group], **inputs.get("proportions", {}))
        self.head_share = float(inputs.get("head_share", 0.76))  # rigid head / (head + neck)
        total = self.fractions["head_neck"] + self.fractions["upper_trunk"] + self.fractions["mid_trunk"] + \
            self.fractions["lower_trunk"] + 2 * sum(self.fractions[k] for k in
                                                     ("upper_arm", "forearm", "hand", "thigh", "shank", "foot"))
        if abs(total - 1.0) > 2e-3:
            raise ValueError(f"{self.name}: mass fractions sum to {total:.4f}, not 1")

    def length(self, key):
        return self.prop[key] * self.stature

    def segment_mass(self, key):
        return self.fractions[key] * self.mass


def load(path):
    with open(path) as f:
        return Targets(json.load(f))
