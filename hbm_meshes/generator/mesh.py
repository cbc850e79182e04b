"""Structured meshes of body segments: O-grid solids, tubes, ellipsoid shells, and their lumped masses.

Every builder returns node and element ids into one `Mesh`; element volumes use the 2 x 2 x 2 Gauss
rule (exact for a trilinear hexahedron) and the lumped masses are the equal shares hbm's solver gives
(rho V / 8 per hexahedron node, rho t A / 4 per shell node, rho A L / 2 per beam node).
"""

import math

import numpy as np

_G = 1.0 / math.sqrt(3.0)
_HEX_SIGNS = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                       [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], dtype=float)


def hex_volume(x):
    """Volume of a trilinear hexahedron with corner coordinates x (8 x 3): 2 x 2 x 2 Gauss, exact."""
    v = 0.0
    for gx in (-_G, _G):
        for gy in (-_G, _G):
            for gz in (-_G, _G):
                s = _HEX_SIGNS
                dn = np.empty((8, 3))
                dn[:, 0] = s[:, 0] * (1 + s[:, 1] * gy) * (1 + s[:, 2] * gz) / 8
                dn[:, 1] = s[:, 1] * (1 + s[:, 0] * gx) * (1 + s[:, 2] * gz) / 8
                dn[:, 2] = s[:, 2] * (1 + s[:, 0] * gx) * (1 + s[:, 1] * gy) / 8
                v += np.linalg.det(dn.T @ x)
    return v


def quad_area(x):
    """Area of a (possibly warped) quadrilateral: half the norm of the diagonals' cross product."""
    return 0.5 * np.linalg.norm(np.cross(x[2] - x[0], x[3] - x[1]))


class Part:
    def __init__(self, pid, title, kind, section, material, segment):
        self.pid, self.title, self.kind = pid, title, kind  # kind: solid, shell, beam
        self.section, self.material, self.segment = section, material, segment
        self.elements = []  # (eid, node ids)
        self.inertia = None  # rigid parts: (mass, centre, 6 inertia components)


class Mesh:
    def __init__(self):
        self.x = []  # node coordinates, node id = index + 1
        self.parts = {}
        self.next_eid = {"solid": 1, "shell": 1, "beam": 1}
        self.density = {}  # material id -> density (for the lumped masses)
        self.thickness = {}  # shell section id -> thickness
        self.area = {}  # beam section id -> area

    # --- nodes and elements
    def node(self, p):
        self.x.append(np.asarray(p, dtype=float))
        return len(self.x)

    def coords(self, nid):
        return self.x[nid - 1]

    def part(self, pid, title, kind, section, material, segment):
        if pid in self.parts:
            raise ValueError(f"part {pid} defined twice")
        self.parts[pid] = Part(pid, title, kind, section, material, segment)
        return self.parts[pid]

    def element(self, pid, nodes):
        p = self.parts[pid]
        if p.kind == "solid":
            x = np.array([self.coords(n) for n in nodes])
            if hex_volume(x) < 0:  # top and bottom faces swapped: the same hexahedron, positive volume
                nodes = list(nodes[4:]) + list(nodes[:4])
                x = np.array([self.coords(n) for n in nodes])
            if not hex_volume(x) > 0:
                raise ValueError(f"part {p.title}: degenerate hexahedron {nodes}")
        eid = self.next_eid[p.kind]
        self.next_eid[p.kind] += 1
        p.elements.append((eid, list(nodes)))
        return eid

    # --- masses
    def lumped(self):
        """Lumped nodal masses (index node id - 1) of the deformable and rigid elements' densities."""
        m = np.zeros(len(self.x))
        for p in self.parts.values():
            rho = self.density.get(p.material, 0.0)
            for _, ns in p.elements:
                x = np.array([self.coords(n) for n in ns])
                if p.kind == "solid":
                    share = rho * hex_volume(x) / 8
                elif p.kind == "shell":
                    share = rho * self.thickness[p.section] * quad_area(x) / 4
                else:
                    share = rho * self.area[p.section] * np.linalg.norm(x[1] - x[0]) / 2
                for n in ns[: {"solid": 8, "shell": 4, "beam": 2}[p.kind]]:
                    m[n - 1] += share
        return m


def ogrid_section(n, core=0.45, layers=(0.35, 0.7, 1.0)):
    """Unit-disc O-grid: a (n+1)^2 core square of half-size `core` and rings at radial fractions `layers`.

    Returns (points (P x 2) on the unit disc, quads (Q x 4) counter-clockwise, ring index per point
    (-1 core), ring quad layer per quad (-1 core)). The ring points blend the core square's boundary
    into the circle: p = (1 - t) s + t c, c the unit-circle point at the angle of s.
    """
    pts, ring, index = [], [], {}
    for j in range(n + 1):
        for i in range(n + 1):
            index[("c", i, j)] = len(pts)
            pts.append((core * (2 * i / n - 1), core * (2 * j / n - 1)))
            ring.append(-1)
    # square boundary, counter-clockwise from (-core, -core): 4n points
    boundary = [(i, 0) for i in range(n)] + [(n, j) for j in range(n)] + \
               [(n - i, n) for i in range(n)] + [(0, n - j) for j in range(n)]
    base = [index[("c", i, j)] for i, j in boundary]
    rings = [base]
    for layer, t in enumerate(layers):
        ids = []
        for k, b in enumerate(base):
            s = np.array(pts[b])
            ang = math.atan2(s[1], s[0])
            c = np.array((math.cos(ang), math.sin(ang)))
            p = (1 - t) * s + t * c
            ids.append(len(pts))
            pts.append((p[0], p[1]))
            ring.append(layer)
        rings.append(ids)
    quads, qlayer = [], []
    for j in range(n):
        for i in range(n):
            quads.append((index[("c", i, j)], index[("c", i + 1, j)], index[("c", i + 1, j + 1)], index[("c", i, j + 1)]))
            qlayer.append(-1)
    m = len(base)
    for layer in range(len(layers)):
        inner, outer = rings[layer], rings[layer + 1]
        for k in range(m):
            k1 = (k + 1) % m
            quads.append((inner[k], inner[k1], outer[k1], outer[k]))
            qlayer.append(layer)
    return np.array(pts), quads, np.array(ring), qlayer, rings


def annulus_section(n_theta, radii):
    """Unit annulus: rings at radial fractions `radii` (inner first), n_theta points each, quads CCW."""
    pts, rings = [], []
    for r in radii:
        ids = []
        for k in range(n_theta):
            a = 2 * math.pi * k / n_theta
            ids.append(len(pts))
            pts.append((r * math.cos(a), r * math.sin(a)))
        rings.append(ids)
    quads, qlayer = [], []
    for layer in range(len(radii) - 1):
        for k in range(n_theta):
            k1 = (k + 1) % n_theta
            quads.append((rings[layer][k], rings[layer][k1], rings[layer + 1][k1], rings[layer + 1][k]))
            qlayer.append(layer)
    return np.array(pts), quads, rings, qlayer


def frame(axis):
    """Two unit vectors perpendicular to `axis` (e1 in the plane of axis and +x where possible)."""
    d = np.asarray(axis, float) / np.linalg.norm(axis)
    ref = np.array((0.0, 1.0, 0.0)) if abs(d[1]) < 0.9 else np.array((1.0, 0.0, 0.0))
    e2 = ref - d * (ref @ d)
    e2 /= np.linalg.norm(e2)
    e1 = np.cross(e2, d)
    return d, e1, e2


def ellipsoid_shell(mesh, pid, centre, semi, n):
    """Quad shells on an ellipsoid (a cube's faces, n x n each, projected): returns the node ids."""
    centre, semi = np.asarray(centre, float), np.asarray(semi, float)
    ids = {}

    def nid(p):
        key = tuple(np.round(p, 9))
        if key not in ids:
            u = p / np.linalg.norm(p)
            ids[key] = mesh.node(centre + semi * u)
        return ids[key]

    g = np.linspace(-1.0, 1.0, n + 1)
    for axis in range(3):
        for sign in (-1.0, 1.0):
            a, b = [k for k in range(3) if k != axis]
            for j in range(n):
                for i in range(n):
                    corners = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = np.zeros(3)
                        p[axis] = sign
                        p[a], p[b] = g[i + di], g[j + dj]
                        corners.append(nid(p))
                    if (sign < 0) != (axis == 1):  # (a, b) = (x, z) on the y faces turns the normal
                        corners.reverse()
                    mesh.element(pid, corners)
    return sorted(set(ids.values()))
