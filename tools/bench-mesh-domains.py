"""Driver for tools/bench-mesh-domains: issue #17's one- and two-thread speed
comparison on real domains (fixtures/front/bench/, from
tools/gen-bench-domains.py) and the unit square, at about 10⁵ and 10⁶
triangles.

Both meshers get the same discretized boundary (every segment split into
ceil(len/h) equal parts, as chimesh does): chimesh runs `mesh D.poly --h H
--grade 1` (the uniform mesher; the boundary is already at h) as a
process, Triangle `pq30Ya<A>` with A = 1.5·(√3/4)·h² (the issue's
comparison) in this process. They run alternately, REPEATS times each,
and the figures are medians: CPU seconds (chimesh: rusage of the child;
Triangle: process_time of its call) and wall seconds. The machine is
shared: wall ratios from alternated runs are fair between the two, but
absolute figures move with the load; instruction counts (cachegrind) are
the figure for A/B comparisons of chimesh alone.

Each case also runs chimesh with `--threads T` (default 2) in the same
alternation; its ratio to Triangle is the one the issue asks about on
wall time (Triangle is one thread). `B/tri` is the child's peak RSS
(wait4's ru_maxrss) over its triangles.

Usage: bench-mesh-domains.py CHIMESH FIXTURES_DIR [--quick] [--repeats N]
[--threads T] (--quick: 10⁵ triangles only)."""
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
import triangle


def read_poly(path):
    """Vertices, segments and hole points of a .poly (no attributes, no markers)."""
    rows = [line.split("#")[0].split() for line in open(path)]
    rows = [r for r in rows if r]
    nv = int(rows[0][0])
    verts = [(float(r[1]), float(r[2])) for r in rows[1:1 + nv]]
    ns = int(rows[1 + nv][0])
    segs = [(int(r[1]), int(r[2])) for r in rows[2 + nv:2 + nv + ns]]
    nh = int(rows[2 + nv + ns][0])
    holes = [(float(r[1]), float(r[2])) for r in rows[3 + nv + ns:3 + nv + ns + nh]]
    return verts, segs, holes


def area(verts, segs):
    """The largest loop's area minus the others' (each loop a closed chain of segments)."""
    nxt = dict(segs)
    seen, areas = set(), []
    for start in nxt:
        if start in seen:
            continue
        a, v = 0.0, start
        while v not in seen:
            seen.add(v)
            w = nxt[v]
            a += verts[v][0] * verts[w][1] - verts[w][0] * verts[v][1]
            v = w
        areas.append(abs(a) / 2)
    areas.sort()
    return areas[-1] - sum(areas[:-1])


def discretize(verts, segs, h):
    """Every segment in ceil(len/h) equal parts, (a(k−j) + bj)/k as chimesh splits."""
    pts = list(verts)
    out = []
    for a, b in segs:
        (ax, ay), (bx, by) = verts[a], verts[b]
        k = max(1, math.ceil(math.hypot(bx - ax, by - ay) / h))
        prev = a
        for j in range(1, k):
            pts.append(((ax * (k - j) + bx * j) / k, (ay * (k - j) + by * j) / k))
            out.append((prev, len(pts) - 1))
            prev = len(pts) - 1
        out.append((prev, b))
    return pts, out


def write_poly(path, pts, segs, holes):
    with open(path, "w") as f:
        f.write(f"{len(pts)} 2 0 0\n")
        f.writelines(f"{i} {x!r} {y!r}\n" for i, (x, y) in enumerate(pts))
        f.write(f"{len(segs)} 0\n")
        f.writelines(f"{i} {a} {b}\n" for i, (a, b) in enumerate(segs))
        f.write(f"{len(holes)}\n")
        f.writelines(f"{i} {x!r} {y!r}\n" for i, (x, y) in enumerate(holes))


def run_chimesh(chimesh, path, h, threads):
    """(triangles, CPU s, wall s, min angle, mean q, peak RSS bytes) of one run."""
    cmd = [chimesh, "mesh", path, "--h", repr(h), "--grade", "1", "--json", "--threads", str(threads)]
    w0 = time.perf_counter()
    with tempfile.TemporaryFile() as out:
        child = subprocess.Popen(cmd, stdout=out)
        _, status, usage = os.wait4(child.pid, 0)
        wall = time.perf_counter() - w0
        if status != 0:
            raise SystemExit(f"{' '.join(cmd)} failed ({status})")
        out.seek(0)
        summary = json.loads(out.read())
    q = summary["quality"]
    cpu = usage.ru_utime + usage.ru_stime
    return q["triangles"], cpu, wall, q["min_angle"], q["mean_q"], usage.ru_maxrss * 1024


def run_triangle(data, h):
    opts = "pq30Ya%.15f" % (1.5 * math.sqrt(3) / 4 * h * h)
    c0, w0 = time.process_time(), time.perf_counter()
    res = triangle.triangulate(data, opts)
    return len(res["triangles"]), time.process_time() - c0, time.perf_counter() - w0


def main():
    chimesh, fixtures = sys.argv[1], sys.argv[2]
    quick = "--quick" in sys.argv[3:]
    repeats = 5
    if "--repeats" in sys.argv:
        repeats = max(3, int(sys.argv[sys.argv.index("--repeats") + 1]))
    threads = 2
    if "--threads" in sys.argv:
        threads = int(sys.argv[sys.argv.index("--threads") + 1])
    square = ([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)], [(0, 1), (1, 2), (2, 3), (3, 0)], [])
    domains = [("square", square)]
    for name in ["archipelago", "rotor"]:
        domains.append((name, read_poly(os.path.join(fixtures, f"{name}.poly"))))
    targets = [1e5] if quick else [1e5, 1e6]
    tmp = tempfile.mkdtemp()
    print(f"medians of {repeats} alternated runs; CPU s and wall s; tris/s from CPU; "
          f"ratios are chimesh tris/s over Triangle's (CPU, wall)")
    print(f"{'case':24} {'triangles':>9} {'cpu':>7} {'wall':>7} {'tris/s':>10} {'min°':>6} {'q̄':>7}"
          f" {'B/tri':>6}  {'ratio cpu':>9} {'wall':>6}")
    for target in targets:
        for name, (verts, segs, holes) in domains:
            h = math.sqrt(area(verts, segs) / (target * math.sqrt(3) / 4))
            pts, dsegs = discretize(verts, segs, h)
            path = os.path.join(tmp, f"{name}.poly")
            write_poly(path, pts, dsegs, holes)
            data = {"vertices": np.array(pts), "segments": np.array(dsegs)}
            if holes:
                data["holes"] = np.array(holes)
            runs = {1: [], threads: []}
            tr = []
            for _ in range(repeats):
                for t in runs:
                    runs[t].append(run_chimesh(chimesh, path, h, t))
                tr.append(run_triangle(data, h))
            med = lambda rows, k: statistics.median(r[k] for r in rows)
            nt, ct, wt = tr[0][0], med(tr, 1), med(tr, 2)
            label = f"{name} ~{target:.0e}"
            for t, rows in runs.items():
                nc, cc, wc = rows[0][0], med(rows, 1), med(rows, 2)
                rc, rw = (nc / cc) / (nt / ct), (nc / wc) / (nt / wt)
                case = f"{label} chimesh -t{t}"
                print(f"{case:24} {nc:9} {cc:7.3f} {wc:7.3f} {nc / cc:10,.0f} {rows[0][3]:6.2f}"
                      f" {rows[0][4]:7.4f} {med(rows, 5) / nc:6.0f}  {rc:9.3f} {rw:6.3f}")
            case = f"{label} Triangle"
            print(f"{case:24} {nt:9} {ct:7.3f} {wt:7.3f} {nt / ct:10,.0f}")

if __name__ == "__main__":
    main()
