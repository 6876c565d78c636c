#!/usr/bin/env python3
"""Writes the size-field fixtures of issue #17 into fixtures/front/sizing/.

Usage: tools/gen-sizing-fixtures.py [--check]

- airfoil_gap.poly: a unit box with a main element (a NACA 0012 section of
  chord 0.5 cut at 95% chord, so its trailing edge is a short blunt
  segment) and a flap (NACA 0012, chord 0.15) whose nose is 0.002 behind
  it; both are holes.
- tiny_hole.poly: the unit square with a 0.002 × 0.002 square hole 0.003
  above the middle of its bottom edge.
- two_regions.poly: the unit square split at x = 0.5; region 1 (left,
  attribute 1) has max area 0.0005, region 2 (right, attribute 2) 0.005.
- bg.node + bg.ele: a background size field over the unit square (its
  four corners and its centre, four triangles): size 0.01 at the centre,
  0.08 at the corners.
- bg_cone.ply + bg_cone.obj: the same background as a mesh (a 9 × 9 grid
  of the unit square, 128 triangles) whose vertex property `size` (OBJ:
  `v x y z size`) is 0.006 + 0.2·|p − (0.3, 0.4)|: a cone, so its linear
  interpolant rises by less than 0.3 per unit and the default grading
  leaves it as it is.

--check compares instead of writing (exit 1 on a difference).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from polyfile import poly_text, write_or_check  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "fixtures", "front", "sizing")


def naca(x0, y0, chord, n, cut=1.0):
    """A closed NACA 0012 outline, anticlockwise, from the cut trailing edge."""
    def half(x):
        return 0.6 * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2
                      + 0.2843 * x**3 - 0.1036 * x**4)
    xs = [cut * 0.5 * (1 - math.cos(math.pi * i / n)) for i in range(n + 1)]
    lower = [(x, -half(x)) for x in reversed(xs)]
    upper = [(x, half(x)) for x in xs[1:]]
    pts = lower + upper
    if cut >= 1.0:
        pts = pts[:-1]  # closed trailing edge: one point
    return [(x0 + chord * x, y0 + chord * y) for x, y in pts]


def poly(comment, loops, holes, regions=()):
    verts, segs = [], []
    for loop in loops:
        first = len(verts)
        verts += loop
        segs += [(first + i, first + (i + 1) % len(loop)) for i in range(len(loop))]
    return poly_text(comment, verts, segs, holes, regions)


def centroid(loop):
    return (sum(p[0] for p in loop) / len(loop), sum(p[1] for p in loop) / len(loop))


def files():
    box = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    main = naca(0.2, 0.5, 0.5, 60, cut=0.95)
    te = 0.2 + 0.5 * 0.95
    flap = naca(te + 0.002, 0.5, 0.15, 40)
    # Clockwise holes are fine for Triangle's format; a hole point inside each.
    yield "airfoil_gap.poly", poly(
        "Unit box, a NACA 0012 main element cut at 95% chord and a flap 0.002 behind it\n"
        "(both holes): the 0.002 gap of issue #17. tools/gen-sizing-fixtures.py",
        [box, main, flap],
        [(0.35, 0.5), (te + 0.002 + 0.05, 0.5)],
    )
    hole = [(0.5, 0.003), (0.502, 0.003), (0.502, 0.005), (0.5, 0.005)]
    yield "tiny_hole.poly", poly(
        "Unit square, a 0.002 square hole 0.003 above its bottom edge (issue #17).\n"
        "tools/gen-sizing-fixtures.py",
        [box, hole],
        [centroid(hole)],
    )
    verts = box + [(0.5, 0.0), (0.5, 1.0)]
    segs = [(0, 4), (4, 1), (1, 2), (2, 5), (5, 3), (3, 0), (4, 5)]
    yield "two_regions.poly", poly_text(
        "Unit square split at x = 0.5: left region attribute 1, max area 0.0005;\n"
        "right region attribute 2, max area 0.005. tools/gen-sizing-fixtures.py",
        verts, segs, [], [(0.25, 0.5, 1.0, 0.0005), (0.75, 0.5, 2.0, 0.005)],
    )
    yield "bg.node", (
        "# Background size field over the unit square: 0.01 at the centre, 0.08 at the\n"
        "# corners (first attribute). tools/gen-sizing-fixtures.py\n"
        "5 2 1 0\n1 0 0 0.08\n2 1 0 0.08\n3 1 1 0.08\n4 0 1 0.08\n5 0.5 0.5 0.01\n"
    )
    yield "bg.ele", (
        "# The four triangles of bg.node round its centre.\n"
        "4 3 0\n1 1 2 5\n2 2 3 5\n3 3 4 5\n4 4 1 5\n"
    )
    yield from cone_background()


def cone_background(n=8):
    """The bg_cone fixtures: the grid's vertices and two triangles per cell."""
    pts = [(i / n, j / n) for j in range(n + 1) for i in range(n + 1)]
    size = [0.006 + 0.2 * math.hypot(x - 0.3, y - 0.4) for x, y in pts]
    tris = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            b, c, d = a + 1, a + n + 2, a + n + 1
            tris += [(a, b, c), (a, c, d)]
    comment = ("Background size field over the unit square: size 0.006 + 0.2*|p - (0.3, 0.4)| "
               "per vertex. tools/gen-sizing-fixtures.py")
    ply = ["ply", "format ascii 1.0", f"comment {comment}", f"element vertex {len(pts)}",
           "property double x", "property double y", "property double z", "property double size",
           f"element face {len(tris)}", "property list uchar int vertex_indices", "end_header"]
    ply += [f"{x!r} {y!r} 0 {s!r}" for (x, y), s in zip(pts, size)]
    ply += [f"3 {a} {b} {c}" for a, b, c in tris]
    yield "bg_cone.ply", "\n".join(ply) + "\n"
    obj = [f"# {comment} The size is w of each v line."]
    obj += [f"v {x!r} {y!r} 0 {s!r}" for (x, y), s in zip(pts, size)]
    obj += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in tris]
    yield "bg_cone.obj", "\n".join(obj) + "\n"


def main():
    check = "--check" in sys.argv[1:]
    os.makedirs(OUT, exist_ok=True)
    sys.exit(write_or_check(OUT, files(), check))

if __name__ == "__main__":
    main()
