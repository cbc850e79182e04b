"""The gravity-settling deck of a model: a rigid flat seat with a backrest and a floor, gravity, outputs."""

import numpy as np

from kfile import curve, element_rows, node_rows, row

SEAT_PART, SEAT_MAT, SEAT_SEC = 900, 900, 900
RECLINE = 5.0  # degrees: the seat's (and the occupant's) tilt back
# Contact thickness of the rigid seat shells: with 1 mm the soft buttock nodes were pushed through the
# thin penalty band and released (the seat held the thighs while the buttocks' base sank 34 mm).
SEAT_T = 10.0


def plane(first_node, first_elem, corner, u, v, nu, nv):
    """Quads on the parallelogram corner + [0,1] u + [0,1] v, nu x nv cells."""
    nodes, elems = [], []
    ids = {}
    for j in range(nv + 1):
        for i in range(nu + 1):
            ids[i, j] = first_node + len(nodes)
            nodes.append((ids[i, j], np.asarray(corner) + i / nu * np.asarray(u) + j / nv * np.asarray(v)))
    for j in range(nv):
        for i in range(nu):
            elems.append((first_elem + len(elems), SEAT_PART, (ids[i, j], ids[i + 1, j], ids[i + 1, j + 1], ids[i, j + 1])))
    return nodes, elems


def gravity_deck(body, model_file, controller_file, end_time, title):
    lay, mesh, S = body.lay, body.mesh, body.t.stature
    x = np.array(mesh.x)
    n0 = 10 * (len(mesh.x) // 10 + 100)
    e0 = 10 * (max(mesh.next_eid["shell"], 1) // 10 + 100)
    h = 0.5 * SEAT_T + 0.5  # mid-surfaces half the contact thickness plus 0.5 mm away from the skin
    x_back = x[:, 0].min() - h
    x_front = body.seat_front  # the cushion ends ahead of the thighs' tubes, short of the shanks
    w = 0.5 * S
    nodes, elems = [], []
    for corner, u, v, nu, nv in (
            ((x_back, -w / 2, -h), (x_front - x_back, 0, 0), (0, w, 0), 16, 10),  # seat under z = 0
            ((x_back, -w / 2, -h), (0, 0, lay.z_c7 + 40.0), (0, w, 0), 12, 10),  # backrest
            ((x_back, -w / 2, body.z_floor - h), (x[:, 0].max() + 50.0 - x_back, 0, 0), (0, w, 0), 10, 8)):  # floor
        nn, ee = plane(n0 + len(nodes), e0 + len(elems), corner, u, v, nu, nv)
        nodes += nn
        elems += ee
    # the backrest plane faces +x: its quads are (x fixed) in the z-y plane; orientation does not matter for
    # the automatic contact (both sides)
    d = [f"*KEYWORD\n*TITLE\n{title}\n", f"*INCLUDE\n{model_file}\n"]
    if controller_file:
        d.append(f"*INCLUDE\n{controller_file}\n")
    d.append("*NODE\n" + node_rows(nodes))
    d.append("*ELEMENT_SHELL\n" + element_rows(elems))
    d.append("*PART\nSEAT (rigid, fixed)\n" + row([SEAT_PART, SEAT_SEC, SEAT_MAT]))
    d.append("*SECTION_SHELL\n" + row([SEAT_SEC, 2, 1.0, 2]) + row([SEAT_T] * 4))
    d.append("*MAT_RIGID\n" + row([SEAT_MAT, 7.8e-6, 10.0, 0.3]) + row([1.0, 7, 7]))
    # skin (segment set 1) against the seat, friction 0.3 [the contact friction]
    d.append("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n" + row([1]) + row([1, SEAT_PART, 0, 3]) +
             row([0.3, 0.3, 0.0, 0.0, 20.0]) + row([]))
    # Gravity tilted by RECLINE about y: the seat pan is tilted RECLINE up at the front and the back,
    # at 90 degrees to the pan, reclined by RECLINE (the model stays in its own axes). *LOAD_BODY_Z
    # 9.81 accelerates towards -z; *LOAD_BODY_X towards -x, the back.
    b = np.radians(RECLINE)
    d.append("*LOAD_BODY_Z\n" + row([1, float(np.cos(b))]) + "*LOAD_BODY_X\n" + row([1, float(np.sin(b))]) +
             curve(1, [(0.0, 9.81e-3), (1.0e6, 9.81e-3)], "gravity (mm/ms^2)"))
    d.append("*CONTROL_TERMINATION\n" + row([float(end_time)]))
    d.append("*DATABASE_GLSTAT\n" + row([1.0]))
    d.append("*DATABASE_NODOUT\n" + row([1.0]))
    d.append("*DATABASE_BINARY_D3PLOT\n" + row([50.0]))
    d.append("*END\n")
    return "".join(d)
