"""A seat belt routed from anchor to anchor through rings, laid over the occupant where it touches:
1D *ELEMENT_SEATBELT legs between anchors, rings and straps, 2D (shell) belt straps on the body
(docs/theory/seatbelts.md "2D belts"), *ELEMENT_SEATBELT_SLIPRING at each ring, a locking
*ELEMENT_SEATBELT_RETRACTOR at the end anchor."""

import numpy as np

from env import clear_points, fit_strap
from kfile import row

# Webbing: 48 mm wide, 1.2 mm thick, 60 g/m; about 8 % strain at 10 kN (a typical polyester webbing [M]).
WIDTH, THICK, MPUL = 48.0, 1.2, 6.0e-5
LOADING = [(0.0, 0.0), (0.02, 1.5), (0.05, 5.5), (0.08, 10.0), (0.2, 30.0)]  # strain, kN
LEG_H = 15.0  # mm, length of the 1D elements
# mm, *MAT_SEATBELT LMIN: a ring's element passes through the ring at this length. With LMIN 0 it shrank
# to 1e-6 of its length first, and the belt's step fell from 2.65 to 0.14 us (child, 2 g braking).
LMIN = 3.0
STRAP_H = 8.0  # mm, length of the 2D elements along the belt
STRAP_NW = 4  # 2D elements across the width
CLEAR = 0.5 * THICK + 2.0  # mm, belt mid-surface above the skin at the stations (the chords between stations sag by up to ~0.6 mm over the shoulder)


class Belt:
    """Builds one belt into `env`: call start(), then ring()/strap() in order, then end()."""

    def __init__(self, env, skin, title):
        self.env, self.skin, self.title = env, skin, title
        ids = env.ids
        self.pid1 = ids.take("part")
        mid1, mid2, sec1, sec2 = ids.take("mat"), ids.take("mat"), ids.take("sec"), ids.take("sec")
        self.sec2, self.mid2, self.pids2 = sec2, mid2, []
        lc = env.curve(LOADING, f"{title}: webbing force (kN) vs strain")
        env.blocks.append(f"*PART\n{title} 1D\n" + row([self.pid1, sec1, mid1]))
        env.blocks.append("*SECTION_SEATBELT\n" + row([sec1]))
        env.blocks.append("*SECTION_SEATBELT\n" + row([sec2, 0.0, THICK]))
        env.blocks.append("*MAT_SEATBELT\n" + row([mid1, MPUL, lc, 0, LMIN]))
        env.blocks.append("*MAT_SEATBELT_2D\n" + row([mid2, MPUL, lc]) + row([0.0]) + row([0, 0, 0.0, 0.0, 0.0, -0.1]) + row([0.0]))
        self.rows1, self.rows2, self.rings, self.cnrb = [], [], [], []
        self.last = None  # (node id, position) the next leg starts from
        self.fixed, self.attached = [], []  # anchor nodes; (node, rigid part) pairs
        self.centre_lines = {}  # strap name -> centre node of each row, in order from its start

    def _element1(self, n1, n2):
        eid = self.env.ids.take("belt")
        self.rows1.append((eid, n1, n2))
        return eid

    def _leg(self, p_end, n_end=None, last_len=None):
        """1D elements from the last point to p_end (at least 2); with `last_len`, the last element is that
        long (a retractor's spool element, long enough for the pull-in); returns (first, last) element ids."""
        n0, p0 = self.last
        p_end = np.asarray(p_end, float)
        L = np.linalg.norm(p_end - p0)
        if last_len is None:
            k = max(2, int(np.ceil(L / LEG_H)))
            fractions = [i / k for i in range(1, k + 1)]
        else:
            k = max(1, int(np.ceil((L - last_len) / LEG_H)))
            f0 = (L - last_len) / L
            fractions = [f0 * i / k for i in range(1, k + 1)] + [1.0]
            k += 1
        prev, first = n0, None
        for i, f in enumerate(fractions, start=1):
            nid = n_end if (i == k and n_end is not None) else self.env.node(p0 + f * (p_end - p0))
            e = self._element1(prev, nid)
            first = first or e
            prev = nid
        self.last = (prev, p_end)
        return first, e

    def start(self, p, attach=None):
        nid = self.env.node(p)
        self._hold(nid, attach)
        self.last = (nid, np.asarray(p, float))

    def _hold(self, nid, attach):
        if attach is None:
            self.fixed.append(nid)
        else:
            self.attached.append((nid, attach))

    def ring(self, p, friction, attach=None, title="ring"):
        """A slipring at p (fixed, or on rigid part `attach`): the leg into it and the next leg's first
        element are its two strands."""
        nid = self.env.node(p)
        first, e_in = self._leg(p, nid)
        self._close_ring(first)
        self._hold(nid, attach)
        self.rings.append([e_in, None, friction, nid, title])

    def _close_ring(self, first):
        if self.rings and self.rings[-1][1] is None:
            self.rings[-1][1] = first

    def strap(self, a, b, push, name):
        """A 2D strap (its own part) from a to b over the skin (pushed along `push`), joined to 1D legs at
        both ends."""
        pid = self.env.ids.take("part")
        self.env.blocks.append(f"*PART\n{self.title} 2D: {name}\n" + row([pid, self.sec2, self.mid2]))
        self.pids2.append(pid)
        n = max(2, int(np.ceil(np.linalg.norm(np.asarray(b) - np.asarray(a)) / STRAP_H)))
        c, w = fit_strap(self.skin, a, b, push, WIDTH, CLEAR, n)
        first, _ = self._leg(c[0])
        self._close_ring(first)
        env = self.env
        pts = [c[i] + (j / STRAP_NW - 0.5) * WIDTH * w for i in range(n + 1) for j in range(STRAP_NW + 1)]
        # the end rows stay straight: each is a nodal rigid body with its 1D node, and a row bent by a
        # fraction of a millimetre gives that body a tiny inertia about the row (and the belt a tiny step)
        m = STRAP_NW + 1
        pts[m:-m] = list(clear_points(self.skin, pts[m:-m], 0.5 * THICK + 1.0))
        grid = [[env.node(pts[i * (STRAP_NW + 1) + j]) for j in range(STRAP_NW + 1)] for i in range(n + 1)]
        for i in range(n):
            for j in range(STRAP_NW):
                self.rows2.append((env.ids.take("belt"), pid, grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]))
        self.cnrb.append([self.last[0]] + grid[0])
        end = env.node(c[-1])
        self.cnrb.append([end] + grid[-1])
        self.last = (end, c[-1])
        self.centre_lines[name] = [r[STRAP_NW // 2] for r in grid]
        return c

    def end(self, p, retractor_curve=None, spool_len=None, pretensioner=None):
        """The end anchor (fixed) at p; with `retractor_curve` (pull-out mm, force kN) a locking retractor
        (no sensor: locked from t = 0), its element `spool_len` long if given. `pretensioner`: (SBPRTY,
        curve points (ms after firing, value), firing time ms, LMTFRC kN) acting on that retractor,
        fired by a time sensor (*ELEMENT_SEATBELT_SENSOR type 3)."""
        nid = self.env.node(p)
        first, e_last = self._leg(p, nid, spool_len)
        self._close_ring(first)
        self.fixed.append(nid)
        self.retractor = self.pretensioner = None
        if retractor_curve:
            lc = self.env.curve(retractor_curve, f"{self.title}: retractor pay-out (mm) vs force (kN)")
            self.retractor = (self.env.ids.take("dev"), nid, e_last, lc)
        if pretensioner:
            kind, points, t_fire, lmtfrc = pretensioner
            lc = self.env.curve(points, f"{self.title}: pretensioner (type {kind}) vs time after firing (ms)")
            self.pretensioner = (self.env.ids.take("dev"), kind, self.env.ids.take("dev"), float(t_fire), lc, float(lmtfrc))
        return nid

    def text(self):
        env, out = self.env, []
        out.append("*ELEMENT_SEATBELT\n" + "".join(f"{e:8d}{self.pid1:8d}{a:8d}{b:8d}{0:8d}{0.0:16.1f}\n" for e, a, b in self.rows1))
        out.append("*ELEMENT_SEATBELT\n" + "".join(f"{e:8d}{p:8d}{a:8d}{b:8d}{0:8d}{0.0:16.1f}{c:8d}{d:8d}\n"
                                                   for e, p, a, b, c, d in self.rows2))
        for e1, e2, mu, nid, _ in self.rings:
            out.append("*ELEMENT_SEATBELT_SLIPRING\n" + row([env.ids.take("dev"), e1, e2, mu, nid, None, mu]))
        if self.retractor:
            rid, nid, e, lc = self.retractor
            out.append("*ELEMENT_SEATBELT_RETRACTOR\n" + row([rid, nid, e]) + row([0.0, 0.0, lc, 0, 0.0]))
        if self.pretensioner:
            pid, kind, sid, t_fire, lc, lmtfrc = self.pretensioner
            out.append("*ELEMENT_SEATBELT_SENSOR\n" + row([sid, 3, 0]) + row([t_fire]))
            out.append("*ELEMENT_SEATBELT_PRETENSIONER\n" + row([pid, kind, sid]) + row([self.retractor[0], 0.0, lc, lmtfrc]))
        for group in self.cnrb:
            sid = env.ids.take("set")
            out.append(f"*SET_NODE_LIST_TITLE\n{self.title}: 2D strap end and its 1D node\n" + row([sid]) +
                       "".join(row(group[k:k + 8]) for k in range(0, len(group), 8)))
            out.append("*CONSTRAINED_NODAL_RIGID_BODY\n" + row([0, 0, sid]))
        if self.fixed:
            out.append("*BOUNDARY_SPC_NODE\n" + "".join(row([n, 0, 1, 1, 1, 0, 0, 0]) for n in self.fixed))
        for nid, pid in self.attached:
            out.append("*CONSTRAINED_EXTRA_NODES_NODE\n" + row([pid, nid]))
        return "".join(out)
