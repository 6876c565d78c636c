#!/usr/bin/env python3
"""Writes the small-angle and tiny-feature PSLG fixtures of issue #16's
quality items into fixtures/front/ (or the directory given): wedges of 4°,
10° and 20°, a star of segments with small angles at one junction, a slit
meeting the boundary at 10°, and two airfoil elements 0.002 apart in a
unit box. Coordinates are computed, so they are printed with repr (round
trip exact). `--check` compares instead of writing (exit 1 on a difference).

Usage: gen-pslg-quality-fixtures.py [--check] [DIR]"""
import importlib.util
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from polyfile import poly_text, write_or_check  # noqa: E402


def poly(comment, points, segments, holes=()):
    """A .poly text numbered from 1: points [(x, y)], segments [(i, j)] 0-based."""
    return poly_text(comment, points, segments, holes, base=1)


def ring(n, first=0):
    return [(first + i, first + (i + 1) % n) for i in range(n)]


def wedge(deg):
    a = math.radians(deg)
    pts = [(0.0, 0.0), (1.0, 0.0), (math.cos(a), math.sin(a))]
    return poly(f"A {deg} degree wedge: apex at the origin, both long sides of length 1\n"
                "(tools/gen-pslg-quality-fixtures.py).", pts, ring(3))


def star_small():
    """Unit square; a junction at (0.5, 0.5) with dangling segments of length
    0.35 at 0°, 8°, 20°, 35°, 135° and 250°: corners of 8°, 12° and 15°."""
    pts = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.5, 0.5)]
    segs = ring(4)
    for deg in (0, 8, 20, 35, 135, 250):
        a = math.radians(deg)
        pts.append((0.5 + 0.35 * math.cos(a), 0.5 + 0.35 * math.sin(a)))
        segs.append((4, len(pts) - 1))
    return poly("Unit square, six dangling segments from a junction at (0.5, 0.5) at 0, 8, 20,\n"
                "35, 135 and 250 degrees: corners of 8, 12 and 15 degrees between them\n"
                "(tools/gen-pslg-quality-fixtures.py).", pts, segs)


def slit_angle():
    """Unit square; a slit from (0.2, 0) on the bottom side into the square
    at 10° to it, 0.6 long: a 10° corner between slit and boundary."""
    a = math.radians(10)
    pts = [(0.0, 0.0), (0.2, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0),
           (0.2 + 0.6 * math.cos(a), 0.6 * math.sin(a))]
    segs = ring(5) + [(1, 5)]
    return poly("Unit square with a slit from (0.2, 0) at 10 degrees to the bottom side, 0.6 long:\n"
                "a 10 degree corner between slit and boundary (tools/gen-pslg-quality-fixtures.py).",
                pts, segs)


def naca0012(chord, n):
    """Closed NACA 0012 outline (sharp trailing edge), anticlockwise from the
    trailing edge, cosine-spaced: 2n - 2 points, leading edge at the origin."""
    xs = [0.5 * (1 - math.cos(math.pi * i / (n - 1))) for i in range(n)]

    def t(x):
        return 0.6 * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x * x
                      + 0.2843 * x ** 3 - 0.1036 * x ** 4)
    lower = [(x * chord, -t(x) * chord) for x in reversed(xs)]  # TE → LE
    upper = [(x * chord, t(x) * chord) for x in xs[1:-1]]       # LE → TE, no repeats
    # lower runs TE→LE along y < 0 and upper LE→TE along y > 0: clockwise; reverse.
    return list(reversed(lower + upper))


def place(outline, angle_deg, dx, dy):
    a = math.radians(angle_deg)
    c, s = math.cos(a), math.sin(a)
    return [(dx + c * x + s * y, dy - s * x + c * y) for x, y in outline]


def seg_dist(p, a, b):
    ab = (b[0] - a[0], b[1] - a[1])
    ap = (p[0] - a[0], p[1] - a[1])
    t = max(0.0, min(1.0, (ap[0] * ab[0] + ap[1] * ab[1]) / (ab[0] ** 2 + ab[1] ** 2)))
    q = (a[0] + t * ab[0], a[1] + t * ab[1])
    return math.hypot(p[0] - q[0], p[1] - q[1])


def gap(p, q):
    """Smallest distance between the outlines p and q (vertex to segment, both ways)."""
    d = min(seg_dist(x, q[i], q[(i + 1) % len(q)]) for x in p for i in range(len(q)))
    return min(d, min(seg_dist(x, p[i], p[(i + 1) % len(p)]) for x in q for i in range(len(p))))


def airfoil_gap():
    """A main element (chord 0.5) and a flap (chord 0.2, 25° down) under its
    trailing edge, the flap lowered until the two are 0.002 apart."""
    main = place(naca0012(0.5, 60), 0.0, 0.2, 0.55)
    flap0 = naca0012(0.2, 30)
    lo, hi = 0.0, 0.2
    for _ in range(100):
        # Bisect the flap's drop below the main trailing edge for a gap of 0.002.
        mid = 0.5 * (lo + hi)
        flap = place(flap0, 25.0, 0.63, 0.55 - mid)
        if gap(main, flap) < 0.002:
            lo = mid
        else:
            hi = mid
    flap = place(flap0, 25.0, 0.63, 0.55 - hi)
    box = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    pts = box + main + flap
    segs = ring(4) + ring(len(main), 4) + ring(len(flap), 4 + len(main))
    # Points on each chord line, at a third of the chord: inside both outlines.
    holes = [place([(0.17, 0.0)], 0.0, 0.2, 0.55)[0], place([(0.06, 0.0)], 25.0, 0.63, 0.55 - hi)[0]]
    return poly(f"Two NACA 0012 elements in a unit box, holes: a main element (chord 0.5, {len(main)} points)\n"
                f"and a flap (chord 0.2, 25 degrees down, {len(flap)} points) whose smallest distance\n"
                f"to it is 0.002 (gap {gap(main, flap):.6f}; tools/gen-pslg-quality-fixtures.py).",
                pts, segs, holes)


def wedge4_far():
    """A 4° corner at the origin whose domain opens into a 2 × 2 square far
    from it: the floor the corner needs must not hold in the square."""
    a = math.radians(4)
    pts = [(0.0, 0.0), (3.0, 0.0), (3.0, 2.0), (1.0, 2.0), (math.cos(a), math.sin(a))]
    return poly("A 4 degree corner at the origin (sides of length 3 and 1) opening into the\n"
                "square [1, 3] x [0, 2]: angles away from the corner must reach the usual target\n"
                "(tools/gen-pslg-quality-fixtures.py).", pts, ring(5))


class Lcg:
    """Numerical Recipes' 32-bit LCG (as tools/gen-bench-domains.py): the
    same numbers on every Python."""

    def __init__(self, seed):
        self.state = seed

    def uniform(self, lo, hi):
        self.state = (1664525 * self.state + 1013904223) % 2**32
        return lo + (hi - lo) * self.state / 2**32


def notched_island(rng, cx, cy, r):
    """A disk of 32 rim points (radius r·0.93..1) with two or three notches:
    a point sunk between two neighbouring rim points so the lake's corner
    there is 15°–20° (half-angle β: depth d with sin δ / (cos δ − 1 + d) = tan β,
    δ half the rim spacing). Clockwise, as a hole's boundary is listed."""
    n, delta = 32, math.pi / 32
    rim = [r * rng.uniform(0.93, 1.0) for _ in range(n)]
    notches = {int(rng.uniform(0, n)) for _ in range(3)}
    pts = []
    for i in range(n):
        t = 2 * math.pi * i / n
        pts.append((cx + rim[i] * math.cos(t), cy + rim[i] * math.sin(t)))
        if i in notches:
            beta = math.radians(rng.uniform(15.0, 20.0) / 2)
            rr = min(rim[i], rim[(i + 1) % n])
            d = math.sin(delta) / math.tan(beta) - math.cos(delta) + 1
            pts.append((cx + rr * (1 - d) * math.cos(t + delta), cy + rr * (1 - d) * math.sin(t + delta)))
    return list(reversed(pts))


def sharp_islands():
    """The unit square holding 12 notched islands (holes, radius 0.04–0.08,
    at least 0.02 apart and from the sides): the lake has corners of
    15°–20° at the notches, the islands' sharp rim points are reflex."""
    rng = Lcg(16)
    box = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    loops, holes = [box], []
    while len(holes) < 12:
        r = rng.uniform(0.04, 0.08)
        cx, cy = rng.uniform(r + 0.02, 1 - r - 0.02), rng.uniform(r + 0.02, 1 - r - 0.02)
        if any(math.hypot(cx - x, cy - y) < r + s + 0.02 for x, y, s in holes):
            continue
        loops.append(notched_island(rng, cx, cy, r))
        holes.append((cx, cy, r))
    pts, segs = [], []
    for loop in loops:
        segs += ring(len(loop), len(pts))
        pts += loop
    return poly("The unit square with 12 notched islands (holes): lake corners of 15-20 degrees\n"
                "at the notches, issue #16's angle floor near islands (tools/gen-pslg-quality-fixtures.py).",
                pts, segs, [(x, y) for x, y, _ in holes])


def markers():
    """Triangle's boundary-marker rules on one domain: the unit square whose
    sides carry segment markers 2 and 3 (the bottom, split at (0.5, 0)),
    5 (right) and none (top, left); a corner with its own vertex marker 7;
    a square hole with one side marked 4; a slit inside (marker 6), an
    unmarked inner segment, a marked segment (8) hanging from the bottom's
    middle vertex (three segments meet there) and an interior point with
    its own marker 9."""
    pts = [((0.0, 0.0), 0), ((1.0, 0.0), 0), ((1.0, 1.0), 7), ((0.0, 1.0), 0), ((0.5, 0.0), 0),
           ((0.6, 0.6), 0), ((0.8, 0.6), 0), ((0.8, 0.8), 0), ((0.6, 0.8), 0),
           ((0.2, 0.2), 0), ((0.4, 0.4), 0), ((0.2, 0.6), 0), ((0.4, 0.8), 0),
           ((0.3, 0.1), 9), ((0.5, 0.3), 0)]
    segs = [(0, 4, 2), (4, 1, 3), (1, 2, 5), (2, 3, 0), (3, 0, 0),
            (5, 6, 0), (6, 7, 4), (7, 8, 0), (8, 5, 0),
            (9, 10, 6), (11, 12, 0), (4, 14, 8)]
    comment = ("Boundary markers as Triangle assigns them: sides marked 2, 3, 5 and unmarked, a\n"
               "corner marked 7, a hole with one side marked 4, a slit marked 6, an unmarked inner\n"
               "segment, a segment marked 8 from the bottom's middle vertex and an interior point\n"
               "marked 9 (tools/gen-pslg-quality-fixtures.py).")
    out = [f"# {line}" for line in comment.splitlines()]
    out.append(f"{len(pts)} 2 0 1")
    out += [f"{i + 1} {x!r} {y!r} {m}" for i, ((x, y), m) in enumerate(pts)]
    out.append(f"{len(segs)} 1")
    out += [f"{k + 1} {a + 1} {b + 1} {m}" for k, (a, b, m) in enumerate(segs)]
    out += ["1", "1 0.7 0.7"]
    return "\n".join(out) + "\n"


def archipelago(seed):
    """tools/gen-bench-domains.py's lake of 30 islands from another LCG seed."""
    spec = importlib.util.spec_from_file_location(
        "gen_bench_domains", os.path.join(os.path.dirname(os.path.abspath(__file__)), "gen-bench-domains.py"))
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    return bench.archipelago(seed, (
        f"tools/gen-bench-domains.py's lake of 30 islands (holes) from LCG seed {seed}: no lake corner\n"
        "below 120 degrees, islands 0.01 from each other and the shore; issue #16's 30 degree promise\n"
        "(tools/gen-pslg-quality-fixtures.py)."))


FIXTURES = {
    "wedge4.poly": lambda: wedge(4),
    "wedge10.poly": lambda: wedge(10),
    "wedge20.poly": lambda: wedge(20),
    "wedge4_far.poly": wedge4_far,
    "star_small.poly": star_small,
    "slit_angle.poly": slit_angle,
    "airfoil_gap.poly": airfoil_gap,
    "sharp_islands.poly": sharp_islands,
    "markers.poly": markers,
    "archipelago_s2.poly": lambda: archipelago(2),
    "archipelago_s8.poly": lambda: archipelago(8),
}


def main():
    args = sys.argv[1:]
    check = "--check" in args
    args = [a for a in args if a != "--check"]
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out_dir = args[0] if args else os.path.join(root, "fixtures", "front")
    os.makedirs(out_dir, exist_ok=True)
    sys.exit(write_or_check(out_dir, ((name, make()) for name, make in FIXTURES.items()), check))

if __name__ == "__main__":
    main()
