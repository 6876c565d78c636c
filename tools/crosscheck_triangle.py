"""Cross-check of chimesh's PSLG mesher against Triangle (the `triangle`
PyPI package) on every PSLG fixture: the same input file, the same h (as
Triangle's max area √3/4·h²), the same regional areas. Checks chimesh's
output (Triangle files) for conformity to every input segment, region
attributes matching Triangle's by area, area limits; prints triangle counts,
min angles and times side by side; compares boundary markers with
Triangle's on the fixtures of MARKER_CASES. Exit 1 on any failed check.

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


# Fixtures whose boundary markers are compared with Triangle's (see check_markers).
MARKER_CASES = ["markers.poly", "square_hole.poly", "slit.poly"]


def read_markers(stem):
    """chimesh's output markers: points and their markers from the .node,
    edges (0-based vertex pairs) and their markers from the .edge."""
    node = read_rows(stem + ".node")
    base = int(node[1][0])
    pts = np.array([[float(r[1]), float(r[2])] for r in node[1:]])
    vm = [int(r[-1]) for r in node[1:]]
    edge = read_rows(stem + ".edge")
    edges = [(int(r[1]) - base, int(r[2]) - base) for r in edge[1:]]
    em = [int(r[3]) for r in edge[1:]]
    return pts, vm, edges, em


def on_segment(a, b, x, inner):
    """Whether x lies on segment a–b (strictly between its ends if `inner`)."""
    ab = b - a
    t = np.dot(x - a, ab) / np.dot(ab, ab)
    lo, hi = (1e-9, 1 - 1e-9) if inner else (-1e-9, 1 + 1e-9)
    return lo < t < hi and np.linalg.norm(a + t * ab - x) <= 1e-9 * max(1.0, np.linalg.norm(ab))


def marker_classes(pts, vm, edges, em, data):
    """Markers by place: each input vertex's (by index), the set of markers of
    the vertices strictly inside each input segment and of the edges along
    it, and the set of markers of everything on no segment."""
    v, segs = data["vertices"], data.get("segments", [])
    at_input = {}
    for i, q in enumerate(v):
        hits = [k for k in range(len(pts)) if np.linalg.norm(pts[k] - q) <= 1e-12]
        if hits:
            at_input[i] = vm[hits[0]]
    inner, along, off = {}, {}, set()
    for k in range(len(pts)):
        ks = [s for s, (i, j) in enumerate(segs) if on_segment(v[i], v[j], pts[k], True)]
        for s in ks:
            inner.setdefault(s, set()).add(vm[k])
        if not ks and not any(np.linalg.norm(pts[k] - q) <= 1e-12 for q in v):
            off.add(("vertex", vm[k]))
    for (a, b), m in zip(edges, em):
        ks = [s for s, (i, j) in enumerate(segs)
              if on_segment(v[i], v[j], pts[a], False) and on_segment(v[i], v[j], pts[b], False)]
        for s in ks:
            along.setdefault(s, set()).add(m)
        if not ks:
            off.add(("edge", m))
    return at_input, inner, along, off


def check_markers(chimesh, fixtures, name):
    """chimesh's .node and .edge markers against Triangle's (`-e`) on the same
    input: every input vertex, the vertices inside and the edges along each
    input segment, and everything on no segment (0). Returns the problems."""
    path = os.path.join(fixtures, name)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "m")
        r = subprocess.run([chimesh, "mesh", path, "--h", str(H), "-o", out + ".ele", "-o", out + ".edge"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            return [f"chimesh failed: {r.stderr.strip()}"]
        mine = marker_classes(*read_markers(out), triangle.load(fixtures, os.path.splitext(name)[0]))
    data = triangle.load(fixtures, os.path.splitext(name)[0])
    data.pop("regions", None)
    tr = triangle.triangulate(data, f"pq30a{math.sqrt(3) / 4 * H * H:.10f}e")
    theirs = marker_classes(tr["vertices"], list(tr["vertex_markers"].ravel()), [tuple(e) for e in tr["edges"]],
                            list(tr["edge_markers"].ravel()), data)
    problems = []
    for what, m, t in zip(("input vertex", "inside segment", "along segment"), mine[:3], theirs[:3]):
        for k in sorted(set(m) | set(t)):
            if m.get(k) != t.get(k):
                problems.append(f"{what} {k}: {m.get(k)} vs Triangle {t.get(k)}")
    if mine[3] - theirs[3]:
        problems.append(f"off the segments: {sorted(mine[3] - theirs[3])} vs Triangle {sorted(theirs[3])}")
    return problems


def main():
    chimesh, fixtures = sys.argv[1], sys.argv[2]
    failures = 0
    print("boundary markers (.node, .edge) against Triangle's -e:")
    for name in MARKER_CASES:
        problems = check_markers(chimesh, fixtures, name)
        failures += bool(problems)
        print(f"  {name:18} {'; '.join(problems) or 'ok'}")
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
