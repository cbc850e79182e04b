"""The seated skeleton: landmark positions and the torso's cross-section profile.

Axes: x forward, y to the occupant's left, z up; mm. The seat surface is z = 0 under the buttocks and the
H-point (mid-point of the hip joint centres) is at x = 0. Upright torso, thighs horizontal, shanks
vertical, upper arms hanging, forearms and hands forward.
"""

import numpy as np

THORACIC, LUMBAR, CERVICAL = 12, 5, 7


def interp(u, knots, values):
    return float(np.interp(u, knots, values))


class Layout:
    def __init__(self, t):
        self.t = t
        S, SH = t.stature, t.seated_height
        L = t.length
        self.z_hip = L("buttock_depth")
        self.hip_half = 0.5 * L("hip_joints")
        self.z_vertex = SH
        self.z_c7 = SH - L("head_neck")  # cervicale: the C7/T1 joint and the top of the torso mesh
        self.head_height = L("head_height")
        self.z_oc = SH - 0.70 * self.head_height  # occipital condyles [M]
        self.z_s1 = self.z_hip + 0.055 * S  # lumbosacral joint above the hip joints [M]
        # Torso profile over u = z / z_c7 (breadths and depths from the stature proportions).
        self.u_knots = [0.0, 0.12, 0.30, 0.50, 0.75, 0.90, 1.0]
        hb, wb, cb = L("hip_breadth"), L("waist_breadth"), L("chest_breadth")
        wd, cd = L("waist_depth"), L("chest_depth")
        self.b_knots = [0.40 * hb, 0.41 * hb, 0.42 * hb, 0.5 * wb, 0.5 * cb, 0.5 * cb, 0.42 * cb]
        self.a_knots = [0.057 * S, 0.060 * S, 0.5 * wd, 0.5 * wd, 0.5 * cd, 0.47 * cd, 0.36 * cd]
        self.back_knots = [-0.068 * S, -0.070 * S, -0.070 * S, -0.068 * S, -0.068 * S, -0.068 * S, -0.062 * S]
        # Vertebral levels T1..L5 evenly between C7/T1 and L5/S1; cervical C1..C7 between OC and C7/T1.
        dz = (self.z_c7 - self.z_s1) / (THORACIC + LUMBAR)
        self.spine_joint_z = [self.z_c7 - k * dz for k in range(THORACIC + LUMBAR + 1)]  # C7/T1 ... L5/S1
        self.vertebra_z = [self.z_c7 - (k + 0.5) * dz for k in range(THORACIC + LUMBAR)]  # T1 ... L5
        dc = (self.z_oc - self.z_c7) / (CERVICAL + 0.5)
        self.cervical_z = [self.z_oc - (k + 0.5) * dc for k in range(CERVICAL)]  # C1 ... C7
        self.cervical_joint_z = [self.z_oc - k * dc for k in range(CERVICAL)] + [self.z_c7]  # OC/C1 ... C7/T1
        # Standing stature from the seated posture: (vertex - hip joint) + thigh + shank + ankle height;
        # the shank closes it, so the stature is the input's exactly.
        self.shank_length = S - (SH - self.z_hip) - L("thigh") - L("ankle_height")
        x_c7 = self.spine_x(self.z_c7)
        self.x_oc = x_c7 + 0.012 * S
        self.neck_radius = 0.41 * L("neck_diameter")
        hl, hb_ = L("head_length"), L("head_breadth")
        self.head_centre = np.array([self.x_oc + 0.010 * S, 0.0, SH - 0.5 * self.head_height])
        self.head_semi = np.array([0.5 * hl, 0.5 * hb_, 0.5 * self.head_height])
        # Head CoG 0.011 S in front of and 0.17 head heights above the condyles [M] (about 2 cm and 4 cm
        # in an adult, as the head-neck literature places it).
        self.head_cg = np.array([self.x_oc + 0.011 * S, 0.0, self.z_oc + 0.17 * self.head_height])

    # torso cross-section at height z: centre x, half-depth a (x), half-breadth b (y)
    def section(self, z):
        u = min(max(z / self.z_c7, 0.0), 1.0)
        a = interp(u, self.u_knots, self.a_knots)
        b = interp(u, self.u_knots, self.b_knots)
        back = interp(u, self.u_knots, self.back_knots)
        return back + a, a, b

    def spine_x(self, z):
        xc, a, _ = self.section(z)
        return xc - 0.45 * a

    def spine_point(self, z):
        return np.array([self.spine_x(z), 0.0, z])

    def cervical_x(self, z):
        """The cervical spine runs straight from C7/T1 to the condyles."""
        x0 = self.spine_x(self.z_c7)
        return x0 + (self.x_oc - x0) * (z - self.z_c7) / (self.z_oc - self.z_c7)

    # landmarks used by the CoG targets
    def h_point(self):
        return np.array([0.0, 0.0, self.z_hip])

    def omphalion_z(self):
        return self.spine_joint_z[THORACIC + 3]  # L3/L4 level

    def xiphoid_z(self):
        return self.vertebra_z[8]  # T9
