"""LS-DYNA keyword writing: fixed-format fields (10 columns; 8 for element rows; 16 for node coordinates)."""


def num(v, width=10):
    """`v` in at most `width` columns with as many significant digits as fit."""
    if isinstance(v, int):
        s = str(v)
        if len(s) > width:
            raise ValueError(f"integer {v} does not fit in {width} columns")
        return s
    for digits in range(10, 1, -1):
        s = f"{v:.{digits}g}"
        if "." not in s and "e" not in s:
            s += "."
        if len(s) <= width:
            return s
    raise ValueError(f"{v} does not fit in {width} columns")


def row(values, width=10):
    """One card: each value right-aligned in `width` columns (None: blank field)."""
    return "".join(" " * width if v is None else num(v, width).rjust(width) for v in values).rstrip() + "\n"


class Deck:
    """An LS-DYNA keyword file being written: keyword blocks in order."""

    def __init__(self, title):
        self.parts = [f"*KEYWORD\n*TITLE\n{title}\n"]

    def kw(self, name, *cards):
        self.parts.append(f"*{name}\n" + "".join(cards))

    def comment(self, text):
        self.parts.append("".join(f"$ {line}\n" for line in text.splitlines()))

    def text(self):
        return "".join(self.parts) + "*END\n"


def node_rows(nodes):
    """*NODE rows: NID (8), X Y Z (16 each)."""
    out = []
    for nid, (x, y, z) in nodes:
        out.append(f"{nid:8d}" + "".join(num(float(c), 16).rjust(16) for c in (x, y, z)) + "\n")
    return "".join(out)


def element_rows(elements):
    """*ELEMENT_SOLID / _SHELL / _BEAM rows: EID PID N1..Nk, 8 columns each."""
    return "".join("".join(f"{v:8d}" for v in (eid, pid, *ns)) + "\n" for eid, pid, ns in elements)


def curve(lcid, points, title=None, sfo=1.0):
    """*DEFINE_CURVE(_TITLE) block text (abscissa, ordinate pairs in 20 columns)."""
    head = f"*DEFINE_CURVE_TITLE\n{title}\n" if title else "*DEFINE_CURVE\n"
    return head + row([lcid, 0, 1.0, sfo]) + "".join(row([float(a), float(o)], 20) for a, o in points)


def node_set(sid, ids, title=None):
    head = f"*SET_NODE_LIST_TITLE\n{title}\n" if title else "*SET_NODE_LIST\n"
    body = row([sid])
    ids = list(ids)
    for k in range(0, len(ids), 8):
        body += row(ids[k:k + 8])
    return head + body
