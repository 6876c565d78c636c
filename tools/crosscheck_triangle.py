"""Cross-check of chimesh's PSLG mesher against Triangle (the `triangle`
PyPI package) on every PSLG fixture: the same input file, the same h (as
Triangle's max area √3/4·h²), the same regional areas. Checks chimesh's
output (Triangle files) for conformity to every input segment, region
attributes matching Triangle's by area, area limits; prints triangle counts,
min angles and times side by side. Exit 1 on any failed check.

Usage: crosscheck_triangle.py CHIMESH FIXTURES_DIR"""
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import triangle

H = 0.05
# (fixture, Triangle switches beyond pq<DEG>, chimesh flags, DEG, the smallest
# angle chimesh must reach: DEG, or the input's smallest corner where that is
# smaller; None: reported only, as for the airfoil gap, whose sizes are
# issue #17's graded sizing)
CASES = [
    ("slit.poly", "", [], 30, 30),
    ("tjunction.poly", "", [], 30, 30),
    ("star8.poly", "", [], 30, 30),
    ("island.poly", "", [], 30, 30),
    ("two_parts.poly", "", [], 30, 30),
    ("regions.poly", "A", [], 30, 30),
    ("companion.poly", "", [], 30, 30),
    ("duplicates.poly", "", [], 30, 30),
    ("crossing.poly", "", [], 30, 30),
    ("points.node", "c", ["--convex-hull"], 30, 30),
    ("open.poly", "c", ["--convex-hull"], 30, 30),
    ("square_hole.poly", "", [], 30, 30),
    ("square_hole.poly", "", ["--min-angle", "20"], 20, 20),
    ("square_hole.poly", "", ["--min-angle", "25"], 25, 25),
    ("square_hole.poly", "", ["--min-angle", "33"], 33, 33),
    ("wedge4.poly", "", [], 30, 4),
    ("wedge10.poly", "", [], 30, 10),
    ("wedge20.poly", "", [], 30, 20),
    ("star_small.poly", "", [], 30, 8),
    ("slit_angle.poly", "", [], 30, 10),
    ("airfoil_gap.poly", "", [], 30, None),
]


def read_rows(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].split()
            if line:
                rows.append(line)
    return rows


def poly_regions(path):
    """The regional attribute list of a .poly: (x, y, attribute, max area) rows."""
    rows = read_rows(path)
    i = 1 + int(rows[0][0])
    i += 1 + int(rows[i][0])
    if i >= len(rows):
        return []
    i += 1 + int(rows[i][0])
    if i >= len(rows):
        return []
    n = int(rows[i][0])
    return [[float(x) for x in r[1:5]] for r in rows[i + 1:i + 1 + n]]


def read_mesh(stem):
    node = read_rows(stem + ".node")
    base = int(node[1][0])
    pts = np.array([[float(r[1]), float(r[2])] for r in node[1:]])
    ele = read_rows(stem + ".ele")
    tris = np.array([[int(v) - base for v in r[1:4]] for r in ele[1:]])
    attrs = np.array([float(r[4]) for r in ele[1:]]) if int(ele[0][2]) else None
    segs = read_rows(stem + ".poly")
    nseg = int(segs[1][0])
    seg = np.array([[int(r[1]) - base, int(r[2]) - base] for r in segs[2:2 + nseg]])
    return pts, tris, attrs, seg


def areas(pts, tris):
    a, b, c = pts[tris[:, 0]], pts[tris[:, 1]], pts[tris[:, 2]]
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


def min_angle(pts, tris):
    worst = 180.0
    for t in tris:
        p = pts[t]
        for i in range(3):
            u, v = p[(i + 1) % 3] - p[i], p[(i + 2) % 3] - p[i]
            c = np.dot(u, v) / (np.linalg.norm(u) * np.linalg.norm(v))
            worst = min(worst, math.degrees(math.acos(max(-1.0, min(1.0, c)))))
    return worst


def covered(a, b, pts, seg):
    """Length of output segments lying on the input segment a–b."""
    ab = b - a
    total = 0.0
    for i, j in seg:
        p, q = pts[i], pts[j]
        ok = True
        for x in (p, q):
            t = np.dot(x - a, ab) / np.dot(ab, ab)
            if t < -1e-9 or t > 1 + 1e-9 or np.linalg.norm(a + t * ab - x) > 1e-9 * max(1.0, np.linalg.norm(ab)):
                ok = False
        if ok:
            total += np.linalg.norm(q - p)
    return total


def main():
    chimesh, fixtures = sys.argv[1], sys.argv[2]
    failures = 0
    print(f"h = {H}; Triangle: pq<DEG> + max area √3/4·h² (+ regional areas, -A, -c as the fixture needs)")
    print(f"{'fixture':18} {'DEG':>3} {'tris chimesh':>12} {'Triangle':>9} {'min° ch':>8} {'min° Tr':>8} {'ms ch':>7} {'ms Tr':>6}  checks")
    for name, extra, flags, deg, expect in CASES:
        path = os.path.join(fixtures, name)
        stem_in = os.path.splitext(name)[0]
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "m")
            t0 = time.perf_counter()
            r = subprocess.run([chimesh, "mesh", path, "--h", str(H), "-o", out + ".ele", "-o", out + ".poly", *flags],
                               capture_output=True, text=True)
            t_ch = 1e3 * (time.perf_counter() - t0)
            if r.returncode != 0:
                print(f"{name:18} {deg:3} chimesh failed: {r.stderr.strip()}")
                failures += 1
                continue
            pts, tris, attrs, seg = read_mesh(out)
        data = triangle.load(fixtures, stem_in)
        regions = poly_regions(path) if name.endswith(".poly") else []
        if regions:
            # triangle.load (20250106) misreads region lines; read them ourselves.
            data["regions"] = np.array(regions)
        else:
            data.pop("regions", None)
        area = math.sqrt(3) / 4 * H * H
        sw = f"pq{deg}" + extra + f"a{area:.10f}" + ("a" if "regions" in data else "")
        if name.endswith(".node"):
            sw = sw.replace("p", "", 1)
        t0 = time.perf_counter()
        tr = triangle.triangulate(data, sw)
        t_tr = 1e3 * (time.perf_counter() - t0)
        checks = []
        # Conformity: every input segment inside the meshed area is covered.
        if "segments" in data:
            v = data["vertices"]
            for k, (i, j) in enumerate(data["segments"]):
                a, b = v[i], v[j]
                c = covered(a, b, pts, seg)
                L = np.linalg.norm(b - a)
                if c > 1e-9 and abs(c - L) > 1e-9 * max(1.0, L):
                    checks.append(f"segment {k} covered {c:.6g} of {L:.6g}")
        # Total area and area per region attribute against Triangle's.
        ar_ch, ar_tr = areas(pts, tris), areas(tr["vertices"], tr["triangles"])
        if abs(ar_ch.sum() - ar_tr.sum()) > 1e-9 * ar_tr.sum():
            checks.append(f"area {ar_ch.sum():.9g} vs Triangle {ar_tr.sum():.9g}")
        if "triangle_attributes" in tr:
            ta = tr["triangle_attributes"][:, 0]
            for value in sorted(set(ta)):
                mine = ar_ch[attrs == value].sum() if attrs is not None else 0.0
                theirs = ar_tr[ta == value].sum()
                if abs(mine - theirs) > 1e-9 * max(1.0, theirs):
                    checks.append(f"attribute {value}: area {mine:.6g} vs {theirs:.6g}")
        # Area limits: global from h is Triangle's only; regional limits hold for both.
        for reg in data.get("regions", []):
            x, y, attr, limit = reg
            if limit > 0 and attrs is not None and (ar_ch[attrs == attr] > limit).any():
                checks.append(f"region {attr}: a triangle above {limit}")
        m_ch, m_tr = min_angle(pts, tris), min_angle(tr["vertices"], tr["triangles"])
        if expect is not None and m_ch < expect - 1e-9:
            checks.append(f"min angle {m_ch:.2f}° < {expect}°")
        failures += bool(checks)
        print(f"{name:18} {deg:3} {len(tris):12} {len(tr['triangles']):9} {m_ch:8.2f} {m_tr:8.2f} {t_ch:7.1f} {t_tr:6.1f}  {'; '.join(checks) or 'ok'}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
