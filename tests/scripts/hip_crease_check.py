"""The thighs' roots close the hip crease (docs/models.md, "The thighs' roots").

hip_crease_check.py MODEL.k [...]: from the shipped mesh alone (not the generator), for each thigh
flesh tube (parts 107, 207) the rearmost node of each line of nodes along the tube (its root ring) must
lie inside the torso (parts 3-6: flesh, organs, buttocks) wherever the torso's skin
lies behind it on its line. A root point outside the torso with torso skin behind it is a slot a lap
belt can enter (it did: docs/load-cases.md, "Results"). Judged: the medial half of each root (|y| up
to the thigh's axis), which the generator closes everywhere. The lateral half is reported, not judged:
there the torso's front recedes steeply and the generator's shift is capped at half the thigh's radius
by the thigh's mass budget, so wedge-shaped slots remain (docs/models.md, "The thighs' roots").
Exits 1 with the offending points.
"""

import sys
from collections import Counter

import numpy as np

THIGHS, TORSO = (107, 207), (3, 4, 5, 6)  # the torso: its flesh layer, the organs inside, the buttocks
HEX_FACES = ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))


def read(path):
    nodes, hexes, kw = {}, {}, None
    for line in open(path):
        if line.startswith("*"):
            kw = line.strip().upper()
            continue
        if line.startswith("$") or not line.strip():
            continue
        if kw == "*NODE":
            nodes[int(line[:8])] = np.array([float(line[8:24]), float(line[24:40]), float(line[40:56])])
        elif kw == "*ELEMENT_SOLID":
            v = [int(line[i:i + 8]) for i in range(0, 80, 8)]
            hexes.setdefault(v[1], []).append(v[2:10])
    return nodes, hexes


def skin(X, elems):
    """Outer faces (used by one element) of a set of hexahedra, as coordinate arrays (4, 3)."""
    faces = [tuple(e[k] for k in f) for e in elems for f in HEX_FACES]
    count = Counter(tuple(sorted(f)) for f in faces)
    return [np.array([X[n] for n in f]) for f in faces if count[tuple(sorted(f))] == 1]


def crossings(faces, p, d):
    """Signed distances along d from p at which the line p + s d crosses the faces (both triangulations
    of a quad averaged, as the faces may be warped); Moller-Trumbore on all triangles at once."""
    F = np.asarray(faces)  # (n, 4, 3)
    dist = []
    for tris in (((0, 1, 2), (0, 2, 3)), ((0, 1, 3), (1, 2, 3))):
        best = np.full(len(F), np.nan)
        for t in tris:
            a, b, c = F[:, t[0]], F[:, t[1]], F[:, t[2]]
            e1, e2 = b - a, c - a
            h = np.cross(d, e2)
            det = np.einsum("ij,ij->i", e1, h)
            ok = np.abs(det) > 1e-12
            det = np.where(ok, det, 1.0)
            sv = p - a
            u = np.einsum("ij,ij->i", sv, h) / det
            q = np.cross(sv, e1)
            v = (q @ d) / det
            s = np.einsum("ij,ij->i", e2, q) / det
            hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & np.isnan(best)
            best[hit] = s[hit]
        dist.append(best)
    A, B = dist
    both = np.where(np.isnan(A), B, np.where(np.isnan(B), A, 0.5 * (A + B)))
    return sorted(both[~np.isnan(both)].tolist())


def check(path):
    X, H = read(path)
    torso = skin(X, [e for p in TORSO for e in H.get(p, [])])
    bad, judged, lateral = [], 0, []
    for part in THIGHS:
        elems = H[part]
        # The tube's hexahedra join consecutive levels (nodes 1-4 on one, 5-8 on the next): each corner pair
        # is a step along the tube; a root node has a step forward (+x) and none behind it.
        ahead, after = set(), set()
        for e in elems:
            for k in range(4):
                a, b = (e[k], e[k + 4]) if X[e[k]][0] < X[e[k + 4]][0] else (e[k + 4], e[k])
                ahead.add(a), after.add(b)
        roots = [X[n] for n in sorted(ahead - after)]
        y_axis = float(np.mean([r[1] for r in roots]))
        zs = [X[n][2] for e in elems for n in e]
        radius = 0.5 * (max(zs) - min(zs))
        axis = np.array([1.0, 0.0, 0.0])  # the seated thighs lie along +x
        if not roots:
            raise SystemExit(f"{path}: part {part}: no lines of nodes found")
        for r in roots:
            s = crossings(torso, r, axis)  # along +x from the root: negative = behind it
            inside = sum(1 for v in s if v > 0) % 2 == 1
            behind = [v for v in s if v <= 0]
            slot = not inside and bool(behind)
            if abs(r[1]) > abs(y_axis) + 1e-6:  # lateral half
                if slot:
                    lateral.append(-max(behind))
                continue
            judged += 1
            if slot:
                bad.append((part, r.round(1), round(-max(behind), 1)))
    print(f"{path}: {judged} medial root points judged, {len(bad)} in a slot; lateral: {len(lateral)} in a slot"
          + (f" (widest {max(lateral):.1f} mm)" if lateral else ""))
    for part, r, gap in bad:
        print(f"  part {part}: root point {r} lies {gap} mm ahead of the torso's skin (a slot)")
    return not bad


if __name__ == "__main__":
    ok = all([check(p) for p in sys.argv[1:]])
    sys.exit(0 if ok else 1)
