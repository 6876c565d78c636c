"""Size-field cases of issue #17, chimesh against Triangle (see bench-sizing).

Triangle runs `pq30` (graded by the input's features alone, its own sizing)
and `pq30a<A>` with A = 1.5·(√3/4)·h² (the issue's comparison: the same
size bound as chimesh's h), regional areas (`A` switch) where the .poly has
them. The issue asks chimesh ≤ 2× Triangle's graded count and min angle ≥ 28°.
Usage: bench_sizing.py CHIMESH SIZING_FIXTURES [--quick]"""
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import triangle

from crosscheck_triangle import min_angle, poly_regions, read_mesh

sys.setrecursionlimit(10000)


def circle(n):
    t = 2 * math.pi * np.arange(n) / n
    v = np.stack([np.cos(t), np.sin(t)], axis=1)
    s = np.stack([np.arange(n), (np.arange(n) + 1) % n], axis=1)
    return v, s


def write_poly(path, v, s):
    with open(path, "w") as f:
        f.write(f"{len(v)} 2 0 0\n")
        f.writelines(f"{i} {float(x)!r} {float(y)!r}\n" for i, (x, y) in enumerate(v))
        f.write(f"{len(s)} 0\n")
        f.writelines(f"{i} {a} {b}\n" for i, (a, b) in enumerate(s))
        f.write("0\n")


def run_chimesh(chimesh, args, tmp):
    out = os.path.join(tmp, "m")
    t0 = time.perf_counter()
    r = subprocess.run([chimesh, "mesh", *args, "--json", "-o", out + ".ele", "-o", out + ".poly"],
                       capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if r.returncode != 0:
        return None, dt, r.stderr.strip()
    summary = json.loads(r.stdout)
    pts, tris, attrs, _ = read_mesh(out)
    return (summary, tris, attrs), dt, ""


def run_triangle(data, switches):
    t0 = time.perf_counter()
    tr = triangle.triangulate(data, switches)
    return tr, time.perf_counter() - t0


def per_region(attrs):
    if attrs is None:
        return ""
    vals, counts = np.unique(attrs, return_counts=True)
    return " ".join(f"r{v:g}:{c}" for v, c in zip(vals, counts))


def main():
    chimesh, fixtures = sys.argv[1], sys.argv[2]
    quick = "--quick" in sys.argv[3:]
    n = 10_000 if quick else 100_000
    tmp = tempfile.mkdtemp()
    circle_path = os.path.join(tmp, "circle.poly")
    write_poly(circle_path, *circle(n))
    cases = [
        (f"circle {n}", circle_path, 0.05, []),
        ("airfoil gap", os.path.join(fixtures, "airfoil_gap.poly"), 0.05, []),
        ("tiny hole", os.path.join(fixtures, "tiny_hole.poly"), 0.05, []),
        ("two regions", os.path.join(fixtures, "two_regions.poly"), 0.2, []),
    ]
    print(f"{'case':14} {'chimesh':>9} {'pq30':>9} {'pq30a':>9} {'/pq30a':>6} {'min°':>6} {'min° Tr':>7}"
          f" {'s ch':>6} {'s Tr':>6}  edge/target (mean p5 p95), per region")
    bad = 0
    for name, path, h, flags in cases:
        ch, t_ch, err = run_chimesh(chimesh, [path, "--h", str(h), *flags], tmp)
        if ch is None:
            print(f"{name:14} chimesh failed: {err}")
            bad = 1
            continue
        summary, tris, attrs = ch
        data = triangle.load(os.path.dirname(path), os.path.splitext(os.path.basename(path))[0])
        regions = poly_regions(path)
        if regions:
            data["regions"] = np.array(regions)
        else:
            data.pop("regions", None)
        area = 1.5 * math.sqrt(3) / 4 * h * h
        ra = "A" if regions else ""
        graded, _ = run_triangle(data, "pq30" + ra + ("a" if regions else ""))
        bounded, t_tr = run_triangle(data, f"pq30{ra}a{area:.12f}" + ("a" if regions else ""))
        nt = len(tris)
        ratio = nt / len(bounded["triangles"])
        m_ch = summary["quality"]["min_angle"]
        m_tr = min_angle(bounded["vertices"], bounded["triangles"])
        z = summary["size_field"]["edge_over_target"]
        tr_regions = per_region(bounded.get("triangle_attributes", np.zeros((0, 1)))[:, 0]
                                if "triangle_attributes" in bounded else None)
        print(f"{name:14} {nt:9} {len(graded['triangles']):9} {len(bounded['triangles']):9} {ratio:6.2f}"
              f" {m_ch:6.2f} {m_tr:7.2f} {t_ch:6.2f} {t_tr:6.2f}  {z['mean']:.2f} {z['p5']:.2f} {z['p95']:.2f}"
              f"  {per_region(attrs)}{' | Triangle ' + tr_regions if tr_regions else ''}")
        if m_ch < 28.0:
            bad = 1
    # The background fields: chimesh only (Triangle has no background sizes).
    for name, bg in [("background", "bg.ele"), ("bg_cone.ply", "bg_cone.ply")]:
        ch, t_ch, err = run_chimesh(chimesh, ["square", "--h", "0.1", "--size", os.path.join(fixtures, bg)], tmp)
        if ch is None:
            print(f"{name:14} chimesh failed: {err}")
            bad = 1
            continue
        summary, tris, _ = ch
        z = summary["size_field"]
        print(f"{name:14} {len(tris):9} {'':>9} {'':>9} {'':>6} {summary['quality']['min_angle']:6.2f}"
              f" {'':>7} {t_ch:6.2f} {'':>6}  field {z['min']:.3g}–{z['max']:.3g},"
              f" edge/target {z['edge_over_target']['mean']:.2f} {z['edge_over_target']['p5']:.2f}"
              f" {z['edge_over_target']['p95']:.2f}")
    sys.exit(bad)


if __name__ == "__main__":
    main()
