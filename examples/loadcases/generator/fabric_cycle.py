#!/usr/bin/env python3
"""Minimal reproduction of the negative internal energy of the driver airbag's fabric: one ELFORM 9
*MAT_FABRIC element (10 x 10 mm, 0.35 mm, E 0.4 GPa, CSE 1) driven through a closed strain cycle by
prescribed displacements (x: nodes 2, 3; y: nodes 3, 4; node 1 held), for PRBA 0.3 and 0, with and
without an *AIRBAG_REFERENCE_GEOMETRY (= the mesh: the total fibre law instead of the rate law). The
element ends where it started, so its stored energy must be 0; what is left is the net work of the cycle.

    legs (1 ms each): eps_b 0 -> -0.1; eps_a 0 -> 0.1; eps_b -> 0; eps_a -> 0

Hand value (small strain, D = 1/(1 - nu^2)): legs 2 + 3 + 4 store D E (0.07^2 + 0.03^2 - 0.1^2) / 2
= -0.0021 D E per unit volume with nu = 0.3 (sigma_b eliminated while sigma_a carries nu eps_b), i.e.
-0.032 J for the 35 mm^3 element; 0 with nu = 0.
Measured (/work/main/build/hbm when this was written): PRBA 0.3 ends at -0.0374 J, PRBA 0 at -0.0068 J, the same
with and without the reference geometry. PRBA 0.3: the Poisson term is eliminated with sigma_b, so the
law has no potential. PRBA 0: sigma_a is a true stress at constant thickness, so the fibre force grows
with the crossing stretch (loaded at lambda_b 0.9, unloaded at 1.0: ~10 % of the 0.061 J comes back
extra); leg 3 (eps_a held) also books -0.0016 J, unexplained.

    /usr/bin/python3 examples/loadcases/generator/fabric_cycle.py [-o DIR]
"""

import argparse
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HBM = os.environ.get("HBM", "/work/main/build/hbm")
L, U = 10.0, 1.0  # mm: element side, displacement of a 10 % strain


def deck(nu, reference):
    """The keyword text of one variant."""
    f = lambda *v: "".join(f"{x:>10}" for x in v) + "\n"  # noqa: E731
    xy = [(0, 0), (L, 0), (L, L), (0, L)]
    s = "*KEYWORD\n*TITLE\nfabric strain cycle\n*NODE\n" + "".join(f"{i + 1:8d}{x:16.6f}{y:16.6f}{0.0:16.6f}\n" for i, (x, y) in enumerate(xy))
    s += "*ELEMENT_SHELL\n" + "".join(f"{v:8d}" for v in (1, 1, 1, 2, 3, 4)) + "\n"
    s += "*PART\nfabric\n" + f(1, 1, 1) + "*SECTION_SHELL\n" + f(1, 9, 1.0, 2) + f(0.35, 0.35, 0.35, 0.35)
    s += "*MAT_FABRIC\n" + f(1, 1.0e-6, 0.4, 0.4, "", nu) + f(0.015, 0.0, 0.0, 1.0)
    if reference:
        s += "*AIRBAG_REFERENCE_GEOMETRY\n" + "".join(f"{i + 1:8d}{x:16.6f}{y:16.6f}{0.0:16.6f}\n" for i, (x, y) in enumerate(xy))
    s += "*BOUNDARY_SPC_NODE\n" + f(1, 0, 1, 1, 1, 1, 1, 1) + f(2, 0, 0, 1, 1, 1, 1, 1) + f(3, 0, 0, 0, 1, 1, 1, 1) + f(4, 0, 1, 0, 1, 1, 1, 1)
    s += "*DEFINE_CURVE\n" + f(1) + "".join(f"{t:20.6f}{u:20.6f}\n" for t, u in [(0, 0), (1, 0), (2, U), (3, U), (4, 0), (10, 0)])
    s += "*DEFINE_CURVE\n" + f(2) + "".join(f"{t:20.6f}{u:20.6f}\n" for t, u in [(0, 0), (1, -U), (2, -U), (3, 0), (4, 0), (10, 0)])
    s += "*BOUNDARY_PRESCRIBED_MOTION_NODE\n" + f(2, 1, 2, 1) + f(3, 1, 2, 1) + f(3, 2, 2, 2) + f(4, 2, 2, 2)
    s += "*CONTROL_TERMINATION\n" + f(4.0) + "*DATABASE_GLSTAT\n" + f(0.5) + "*END\n"
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--out", default=None)
    out = ap.parse_args().out or tempfile.mkdtemp(prefix="fabric_cycle_")
    for nu in (0.3, 0.0):
        for ref in (False, True):
            d = os.path.join(out, f"nu{nu}_{'ref' if ref else 'noref'}")
            os.makedirs(d, exist_ok=True)
            with open(os.path.join(d, "cycle.k"), "w") as fh:
                fh.write(deck(nu, ref))
            r = subprocess.run([HBM, "solve", os.path.join(d, "cycle.k"), "--out", os.path.join(d, "run"), "-q", "-t", "1"],
                               capture_output=True, text=True)
            if r.returncode:
                print(r.stdout[-1500:], r.stderr[-1500:])
                sys.exit(1)
            g = h5py.File(os.path.join(d, "run", "history.h5"))["glstat"]
            t, e = g["time"][:], g["internal_energy"][:]
            ie = ", ".join(f"{t[k]:.2f}: {e[k]:.4f}" for k in (abs(t[None, :] - np.arange(5.0)[:, None])).argmin(1))
            print(f"PRBA {nu}, reference geometry {ref}: internal energy (J) at t (ms) {ie}")


if __name__ == "__main__":
    main()
