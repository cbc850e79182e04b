"""Sections through a run: the skin (outer faces of the deformable hexahedra) and the membranes (belt
straps, fabric) cut by planes y = const, drawn in x-z, one panel per (y, time).

    sections.py RUN/states.h5 OUT.svg y,t [y,t ...] [--centre X,Z] [--scale PX_PER_MM] [--png]

This is how the slot at the hip crease that let the lap belt through was found (docs/load-cases.md,
"Results"): sections at y = 40, 60, 80 mm every 20 ms of a 2 g braking run. --png also writes OUT.png
with rsvg-convert (librsvg2-bin).
"""

import argparse
import subprocess
from collections import Counter

import h5py
import numpy as np

HEX_FACES = ((0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))
W, H = 420, 420  # panel size, px


def surfaces(f):
    """The outer faces of the deformable hexahedra and the membrane quads, as node-index arrays (n, 4)."""
    B = f["mesh/blocks"]
    skin, sheets = [], []
    for name in B:
        c = B[name]["connectivity"][:]
        kind = B[name].attrs.get("element_type", "")
        kind = kind.decode() if isinstance(kind, bytes) else kind
        if kind == "hex8" and "rigid" not in name:
            faces = [tuple(e[list(q)]) for e in c for q in HEX_FACES]
            count = Counter(tuple(sorted(q)) for q in faces)
            skin += [q for q in faces if count[tuple(sorted(q))] == 1]
        elif "membrane" in name:
            sheets += [tuple(e) for e in c]
    return np.array(skin, dtype=int).reshape(-1, 4), np.array(sheets, dtype=int).reshape(-1, 4)


def cut(X, quads, y0):
    """Segments where the quads cross the plane y = y0."""
    P = X[quads]
    d = P[:, :, 1] - y0
    out = []
    for i in np.nonzero((d.min(axis=1) < 0) & (d.max(axis=1) > 0))[0]:
        pts = []
        for a in range(4):
            b = (a + 1) % 4
            if (d[i, a] < 0) != (d[i, b] < 0):
                s = d[i, a] / (d[i, a] - d[i, b])
                pts.append(P[i, a] + s * (P[i, b] - P[i, a]))
        if len(pts) >= 2:
            out.append((pts[0], pts[1]))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("states")
    ap.add_argument("out")
    ap.add_argument("panels", nargs="+", help="y,t (mm, ms): the plane and the state nearest t")
    ap.add_argument("--centre", default="80,120", help="x,z of the panel centre (mm)")
    ap.add_argument("--scale", type=float, default=1.2, help="px per mm")
    ap.add_argument("--png", action="store_true")
    a = ap.parse_args()
    cx, cz = (float(v) for v in a.centre.split(","))
    f = h5py.File(a.states, "r")
    times = f["state_times"][:]
    skin, sheets = surfaces(f)
    svg = []
    for j, spec in enumerate(a.panels):
        y0, t = (float(v) for v in spec.split(","))
        k = int(np.argmin(abs(times - t)))
        X = f["states/%06d/coordinates" % k][:]
        ox, oz = (j % 4) * W, (j // 4) * H
        svg.append(f'<text x="{ox + 10}" y="{oz + 20}" font-size="16">t = {times[k]:.0f} ms, y = {y0:.0f} mm</text>')

        def px(p):
            return ox + W / 2 + a.scale * (p[0] - cx), oz + H / 2 - a.scale * (p[2] - cz)

        for colour, width, segs in (("#888", 1, cut(X, skin, y0)), ("red", 2, cut(X, sheets, y0))):
            for p, q in segs:
                (u1, v1), (u2, v2) = px(p), px(q)
                svg.append(f'<line x1="{u1:.1f}" y1="{v1:.1f}" x2="{u2:.1f}" y2="{v2:.1f}" stroke="{colour}" '
                           f'stroke-width="{width}"/>')
    rows = (len(a.panels) + 3) // 4
    head = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{4 * W}" height="{rows * H}">'
            '<rect width="100%" height="100%" fill="white"/>')
    with open(a.out, "w") as fh:
        fh.write("\n".join([head] + svg + ["</svg>"]))
    if a.png:
        subprocess.run(["rsvg-convert", a.out, "-o", a.out.rsplit(".", 1)[0] + ".png"], check=True)


if __name__ == "__main__":
    main()
