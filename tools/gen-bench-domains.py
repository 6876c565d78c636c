#!/usr/bin/env python3
"""Writes the real-domain benchmark fixtures of issue #17 into fixtures/front/bench/.

Usage: tools/gen-bench-domains.py [--check]

- archipelago.poly: a lake (a wobbly outline of 96 vertices round the unit
  square's centre) holding 30 islands, each a star-shaped polygon of
  12–40 vertices and radius 0.012–0.06, none within 0.01 of another or of
  the shore; every island is a hole (hole point at its centre).
- rotor.poly: a machine rotor: the disc of radius 1 (256 vertices), a
  shaft hole of radius 0.2 (64 vertices) and 10 slots, each a rectangle
  of width 0.09 from radius 0.62 to 0.86 with a semicircular outer end
  (12 vertices): every slot and the shaft
  are holes.

Both are deterministic (a fixed linear congruential generator, no
library), so --check can compare; --check exits 1 on a difference.
tools/bench-mesh-domains meshes them with chimesh and Triangle.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from polyfile import poly_text, write_or_check  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "fixtures", "front", "bench")


class Lcg:
    """Numerical Recipes' 32-bit LCG: the same numbers on every Python."""

    def __init__(self, seed):
        self.state = seed

    def uniform(self, lo, hi):
        self.state = (1664525 * self.state + 1013904223) % 2**32
        return lo + (hi - lo) * self.state / 2**32


def star(rng, cx, cy, r, n):
    """A star-shaped loop round (cx, cy): radius r·(0.88..1) per vertex, anticlockwise
    (no corner sharper than about 90°: the benchmark measures speed, not the angle floor)."""
    return [(cx + r * rng.uniform(0.88, 1.0) * math.cos(2 * math.pi * i / n),
             cy + r * rng.uniform(0.88, 1.0) * math.sin(2 * math.pi * i / n)) for i in range(n)]


def loops_poly(comment, loops, holes):
    """The .poly text of closed loops (each its own segment chain) and hole
    points; coordinates rounded to 12 digits, so the files stay short."""
    r12 = lambda p: (float(f"{p[0]:.12g}"), float(f"{p[1]:.12g}"))  # noqa: E731
    verts, segs = [], []
    for loop in loops:
        first = len(verts)
        verts += [r12(p) for p in loop]
        segs += [(first + i, first + (i + 1) % len(loop)) for i in range(len(loop))]
    return poly_text(comment, verts, segs, [r12(p) for p in holes])


def archipelago(seed=17, comment="A lake with 30 islands (holes) for issue #17's speed benchmark. tools/gen-bench-domains.py"):
    """The lake and its islands from LCG seed `seed` (17: the benchmark's;
    tools/gen-pslg-quality-fixtures.py writes other seeds)."""
    rng = Lcg(seed)
    # The shore: radius 0.47..0.5 round (0.5, 0.5).
    shore = [(0.5 + 0.5 * (0.94 + 0.06 * math.sin(5 * t) * math.cos(3 * t)) * math.cos(t),
              0.5 + 0.5 * (0.94 + 0.06 * math.sin(5 * t) * math.cos(3 * t)) * math.sin(t))
             for t in (2 * math.pi * i / 96 for i in range(96))]
    islands, holes = [], []
    while len(islands) < 30:
        r = rng.uniform(0.012, 0.06)
        cx, cy = rng.uniform(0.1, 0.9), rng.uniform(0.1, 0.9)
        if math.hypot(cx - 0.5, cy - 0.5) + r > 0.44 - 0.01:
            continue
        if any(math.hypot(cx - x, cy - y) < r + s + 0.01 for x, y, s in holes):
            continue
        n = int(rng.uniform(12, 41))
        islands.append(star(rng, cx, cy, r, n))
        holes.append((cx, cy, r))
    return loops_poly(
        comment,
        [shore] + islands, [(x, y) for x, y, _ in holes])


def circle(r, n, clockwise=False):
    s = -1 if clockwise else 1
    return [(r * math.cos(s * 2 * math.pi * i / n), r * math.sin(s * 2 * math.pi * i / n)) for i in range(n)]


def slot(angle, r0=0.62, r1=0.86, w=0.09, arc=9):
    """A slot along the ray at `angle`: its straight sides, then the outer semicircle."""
    c, s = math.cos(angle), math.sin(angle)
    local = [(r0, -w / 2), (r1, -w / 2)]
    local += [(r1 + w / 2 * math.sin(math.pi * k / arc), -w / 2 * math.cos(math.pi * k / arc)) for k in range(1, arc)]
    local += [(r1, w / 2), (r0, w / 2)]
    return [(x * c - y * s, x * s + y * c) for x, y in local]


def rotor():
    slots = [slot(2 * math.pi * k / 10) for k in range(10)]
    centres = [(0.74 * math.cos(2 * math.pi * k / 10), 0.74 * math.sin(2 * math.pi * k / 10)) for k in range(10)]
    return loops_poly(
        "A rotor: disc of radius 1, shaft hole of radius 0.2, 10 slots (holes), for issue #17's\n"
        "speed benchmark. tools/gen-bench-domains.py",
        [circle(1.0, 256), circle(0.2, 64)] + slots, [(0.0, 0.0)] + centres)


def files():
    yield "archipelago.poly", archipelago()
    yield "rotor.poly", rotor()


def main():
    os.makedirs(OUT, exist_ok=True)
    sys.exit(write_or_check(OUT, files(), "--check" in sys.argv[1:]))


if __name__ == "__main__":
    main()
