#!/usr/bin/env python3
"""Writes a Triangle .poly file: the unit circle as a regular N-gon.

Usage: tools/gen-circle-poly.py N [RADIUS] > circle.poly

With N = 100000 the segments are ~6.3e-5 long, far below the mesher's
default h = 0.05: the input that ran out of steps in issue #13.
"""
import math
import sys

n = int(sys.argv[1])
r = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
out = [f"# regular {n}-gon of radius {r}", f"{n} 2 0 0"]
out += [f"{i} {r * math.cos(2 * math.pi * i / n)!r} {r * math.sin(2 * math.pi * i / n)!r}" for i in range(n)]
out.append(f"{n} 0")
out += [f"{i} {i} {(i + 1) % n}" for i in range(n)]
out.append("0")
print("\n".join(out))
