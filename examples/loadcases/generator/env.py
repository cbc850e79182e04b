"""Shared pieces of the vehicle environments: id ranges, rigid planes and boxes, the occupant's skin
as triangles, and the fitting of straps over the skin (belts.py builds the belts from them)."""

import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "hbm_meshes", "generator"))

from kfile import curve, element_rows, node_rows, row  # noqa: E402

G = 9.81e-3  # mm/ms^2 (hbm's units: mm, ms, kg, kN)


class Ids:
    """Id ranges of the environment, clear of the occupant models' (nodes and elements < 1.1e6, parts,
    materials, sections, curves and sets < 5000)."""

    def __init__(self, base=5000, node_base=3000000):
        self.next = {"node": node_base, "shell": node_base, "solid": node_base, "belt": node_base + 500000,
                     "part": base, "mat": base, "sec": base, "curve": base, "set": base, "dev": base}

    def take(self, kind, n=1):
        first = self.next[kind]
        self.next[kind] += n
        return first


class Env:
    """Keyword text of an environment being built, with its ids."""

    def __init__(self, ids=None):
        self.ids = ids or Ids()
        self.nodes, self.shells, self.blocks = [], [], []

    def node(self, p):
        nid = self.ids.take("node")
        self.nodes.append((nid, np.asarray(p, float)))
        return nid

    def rigid_part(self, title, thickness, density=7.8e-6, E=10.0, fixed=True):
        """A *MAT_RIGID shell part (E in GPa = kN/mm^2 sets the contact stiffness); fixed: CMO 1 7 7."""
        pid, mid, sid = self.ids.take("part"), self.ids.take("mat"), self.ids.take("sec")
        self.blocks.append(f"*PART\n{title}\n" + row([pid, sid, mid]))
        self.blocks.append("*SECTION_SHELL\n" + row([sid, 2, 1.0, 2]) + row([thickness] * 4))
        self.blocks.append("*MAT_RIGID\n" + row([mid, density, E, 0.3]) + (row([1.0, 7, 7]) if fixed else row([0.0])))
        return pid

    def plane(self, pid, corner, u, v, nu, nv):
        """Quads of part `pid` on corner + [0,1] u + [0,1] v (nu x nv cells); returns the node ids."""
        corner, u, v = (np.asarray(a, float) for a in (corner, u, v))
        ids = {}
        for j in range(nv + 1):
            for i in range(nu + 1):
                ids[i, j] = self.node(corner + i / nu * u + j / nv * v)
        for j in range(nv):
            for i in range(nu):
                self.shells.append((self.ids.take("shell"), pid, (ids[i, j], ids[i + 1, j], ids[i + 1, j + 1], ids[i, j + 1])))
        return ids

    def box(self, pid, lo, hi, cells):
        """The six faces of the box [lo, hi] (outward normals), `cells` per edge length in mm."""
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        d = hi - lo
        n = [max(1, int(round(d[k] / cells))) for k in range(3)]
        ex, ey, ez = np.diag(d)
        self.plane(pid, lo, ey, ex, n[1], n[0])  # bottom (-z)
        self.plane(pid, lo + ez, ex, ey, n[0], n[1])  # top (+z)
        self.plane(pid, lo, ex, ez, n[0], n[2])  # y = lo (-y)
        self.plane(pid, lo + ey, ez, ex, n[2], n[0])  # y = hi
        self.plane(pid, lo, ez, ey, n[2], n[1])  # x = lo
        self.plane(pid, lo + ex, ey, ez, n[1], n[2])  # x = hi

    def curve(self, points, title):
        lcid = self.ids.take("curve")
        self.blocks.append(curve(lcid, points, title))
        return lcid

    def node_set(self, ids, title):
        sid = self.ids.take("set")
        body = row([sid]) + "".join(row(list(ids)[k:k + 8]) for k in range(0, len(ids), 8))
        self.blocks.append(f"*SET_NODE_LIST_TITLE\n{title}\n" + body)
        return sid

    def part_set(self, pids, title):
        sid = self.ids.take("set")
        self.blocks.append(f"*SET_PART_LIST_TITLE\n{title}\n" + row([sid]) + row(list(pids)))
        return sid

    def text(self):
        out = []
        if self.nodes:
            out.append("*NODE\n" + node_rows(self.nodes))
        if self.shells:
            out.append("*ELEMENT_SHELL\n" + element_rows(self.shells))
        return "".join(out + self.blocks)


def vehicle_axes(angle):
    """The vehicle's forward and up directions in the occupant's axes, which are turned from the
    vehicle's by `angle` (degrees) about y (the seat's tilt: gravity is tilted, the model is not)."""
    a = np.radians(angle)
    return np.array([np.cos(a), 0.0, -np.sin(a)]), np.array([np.sin(a), 0.0, np.cos(a)])


class Skin:
    """The occupant's outer surface as triangles (skin faces of the flesh and the head's shells)."""

    def __init__(self, body):
        x = np.array(body.mesh.x)
        quads = list(body.skin) + [ns for _, ns in body.mesh.parts[body.skin_shell_part].elements]
        tris = []
        for q in quads:
            a, b, c, d = (n - 1 for n in q)
            tris.append((a, b, c))
            if d != c:
                tris.append((a, c, d))
        t = np.array(tris)
        self.p0, self.e1, self.e2 = x[t[:, 0]], x[t[:, 1]] - x[t[:, 0]], x[t[:, 2]] - x[t[:, 0]]
        self.points = x[np.unique(t)]  # the skin's nodes
        # unit normals and the projection's Gram terms (clear_points)
        n = np.cross(self.e1, self.e2)
        self.normal = n / np.linalg.norm(n, axis=1)[:, None]
        self.d00 = np.einsum("ij,ij->i", self.e1, self.e1)
        self.d01 = np.einsum("ij,ij->i", self.e1, self.e2)
        self.d11 = np.einsum("ij,ij->i", self.e2, self.e2)
        self.gram = self.d00 * self.d11 - self.d01 * self.d01

    def hits(self, origin, d):
        """(t, exiting) of every crossing of origin + t d with the skin (Moller-Trumbore on every
        triangle), sorted by t; exiting: the outward face normal points along d."""
        pv = np.cross(d, self.e2)
        det = np.einsum("ij,ij->i", self.e1, pv)
        ok = np.abs(det) > 1e-12
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
        s = origin - self.p0
        u = np.einsum("ij,ij->i", s, pv) * inv
        q = np.cross(s, self.e1)
        v = (q @ d) * inv
        t = np.einsum("ij,ij->i", self.e2, q) * inv
        hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1)
        exiting = (np.cross(self.e1, self.e2) @ d) > 0
        k = np.argsort(t[hit])
        return t[hit][k], exiting[hit][k]

    def lift(self, c, d, clearance):
        """How far c must move along d to lie `clearance` outside the skin. Inside a segment (the first
        crossing ahead leaves it) it moves to that crossing, and again while it is still inside another
        (segments overlap at the joints); outside, it moves only when a surface behind is closer than
        the clearance."""
        t, out = self.hits(c, d)
        moved = 0.0
        for _ in range(8):
            ahead = t > moved + 1e-6
            if not ahead.any() or not out[ahead][0]:
                break
            moved = t[ahead][0]
        behind = t[t <= moved + 1e-6]
        gap = moved - behind[-1] if len(behind) else np.inf
        return moved + max(0.0, clearance - gap) if moved > 0 or gap < clearance else 0.0


def clear_points(skin, pts, gap):
    """Moves each point that lies within `gap` in front of (or behind) a skin triangle it projects onto
    out along that triangle's normal to `gap`: the lift along one direction leaves points grazing
    faces that run along it (the torso's top beside the neck)."""
    n = skin.normal
    out = []
    for p in pts:
        p = np.array(p, float)
        for _ in range(4):
            r = p - skin.p0
            dist = np.einsum("ij,ij->i", r, n)
            q = r - dist[:, None] * n  # in-plane offset from p0
            # barycentric coordinates of the projection
            d20 = np.einsum("ij,ij->i", q, skin.e1)
            d21 = np.einsum("ij,ij->i", q, skin.e2)
            v = (skin.d11 * d20 - skin.d01 * d21) / skin.gram
            w = (skin.d00 * d21 - skin.d01 * d20) / skin.gram
            on = (v >= -0.1) & (w >= -0.1) & (v + w <= 1.1) & (dist < gap) & (dist > -3.0 * gap)  # edges too
            if not on.any():
                break
            k = np.flatnonzero(on)[np.argmin(dist[on])]
            p = p + (gap - dist[k]) * n[k]
        out.append(p)
    return np.array(out)


def taut_profile(s, h):
    """Upper convex hull of the profile points (s_i, h_i): a belt pulled taut over the body bridges its
    hollows."""
    pts = list(zip(s, h))
    hull = []
    for p in pts:
        while len(hull) >= 2 and (hull[-1][0] - hull[-2][0]) * (p[1] - hull[-2][1]) - (hull[-1][1] - hull[-2][1]) * (p[0] - hull[-2][0]) >= 0:
            hull.pop()
        hull.append(p)
    hs, hh = np.array(hull).T
    return np.interp(s, hs, hh)


def fit_strap(skin, a, b, push, width, clearance, n):
    """A straight strap from a to b laid over the skin: n + 1 stations; at each, the edges and the centre
    line are pushed along `push` (made normal to the strap) until they clear the skin by `clearance`,
    then the profile is pulled taut. Returns the centre points (n+1, 3) and the width direction."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    t = (b - a) / np.linalg.norm(b - a)
    d = np.asarray(push, float) - np.dot(push, t) * t
    d /= np.linalg.norm(d)
    w = np.cross(t, d)
    L = np.linalg.norm(b - a)
    s = np.linspace(0.0, L, n + 1)
    h = np.zeros(n + 1)
    for i in range(n + 1):  # the ends too: an end inside the body is lifted out as well
        c = a + s[i] * t
        for off in np.linspace(-0.5 * width, 0.5 * width, 7):
            h[i] = max(h[i], skin.lift(c + off * w, d, clearance))
    h = taut_profile(s, h)
    return a + s[:, None] * t + h[:, None] * d, w
