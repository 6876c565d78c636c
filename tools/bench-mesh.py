"""Driver for tools/bench-mesh: runs chimesh (whole process), Triangle and
Gmsh (their meshing calls alone) on the same domains and prints figures.

Times are CPU seconds (user + system; best of REPEATS): the machine is
shared, and wall time there measures the neighbours as much as the mesher.
chimesh's are its whole process's (rusage of the child), the peers' those
of their meshing call in this process."""
import json, math, os, resource, subprocess, sys, time

import numpy as np
import triangle
import gmsh

CHIMESH = sys.argv[1]
QUICK = "--quick" in sys.argv  # fewer cases, one repeat
REPEATS = 1 if QUICK else 3


def square():
    return [[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]], []


def lshape():
    return [[(0, 0), (1, 0), (1, 0.5), (0.5, 0.5), (0.5, 1), (0, 1)]], []


def annulus(h):
    n = max(16, math.ceil(2 * math.pi * 0.25 / h))
    hole = [(0.5 + 0.25 * math.cos(-i * 2 * math.pi / n), 0.5 + 0.25 * math.sin(-i * 2 * math.pi / n)) for i in range(n)]
    return [square()[0][0], hole], [(0.5, 0.5)]


def discretize(loop, h):
    """The same split as chimesh: ceil(len/h) equal parts, (a(k-j)+bj)/k."""
    out = []
    for i, a in enumerate(loop):
        b = loop[(i + 1) % len(loop)]
        k = max(1, math.ceil(math.dist(a, b) / h))
        for j in range(k):
            out.append(((a[0] * (k - j) + b[0] * j) / k, (a[1] * (k - j) + b[1] * j) / k))
    return out


def quality(pts, tris):
    p = pts[tris]
    a, b, c = p[:, 0], p[:, 1], p[:, 2]
    la, lb, lc = np.linalg.norm(b - c, axis=1), np.linalg.norm(c - a, axis=1), np.linalg.norm(a - b, axis=1)
    area = 0.5 * np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    q = 4 * math.sqrt(3) * area / (la**2 + lb**2 + lc**2)

    def ang(x, y, z):
        return np.arccos(np.clip((y**2 + z**2 - x**2) / (2 * y * z), -1, 1))

    mins = np.degrees(np.minimum(np.minimum(ang(la, lb, lc), ang(lb, lc, la)), ang(lc, la, lb)))
    return {"min_angle": float(mins.min()), "below_30": float((mins < 30).mean()), "mean_q": float(q.mean())}


def run_chimesh(name, h, smooth):
    """Times the whole process without smoothing (best of REPEATS); a second
    run with `--smooth` gives the smoothed quality."""
    cmd = [CHIMESH, "mesh", name, "--h", repr(h), "--json"]
    best, out = None, None
    for _ in range(REPEATS):
        t0 = child_cpu()
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
        dt = child_cpu() - t0
        best = dt if best is None else min(best, dt)
    raw = json.loads(out)["quality"]
    smoothed = json.loads(subprocess.run(cmd + ["--smooth", str(smooth)], check=True, capture_output=True, text=True).stdout)["quality"]
    rss = peak_rss(cmd)
    return {"tris": raw["triangles"], "secs": best, "min_angle": raw["min_angle"], "below_30": raw["below_30"], "mean_q": raw["mean_q"],
            "smoothed_min_angle": smoothed["min_angle"], "smoothed_mean_q": smoothed["mean_q"], "rss_bytes_per_tri": rss / max(1, raw["triangles"])}


def child_cpu():
    """User + system CPU seconds of all waited-for children so far."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def peak_rss(cmd):
    """Peak resident set of one run of `cmd`, in bytes. Measured by
    /usr/bin/time from a small process: a child forked straight from this
    Python would carry Python's own high-water mark into its rusage."""
    out = subprocess.run(["/usr/bin/time", "-f", "%M", *cmd], check=True, capture_output=True, text=True)
    return int(out.stderr.strip().splitlines()[-1]) * 1024


def run_triangle(loops, holes, h):
    pts, segs = [], []
    for loop in loops:
        d = discretize(loop, h)
        base = len(pts)
        pts += d
        segs += [(base + i, base + (i + 1) % len(d)) for i in range(len(d))]
    data = {"vertices": np.array(pts), "segments": np.array(segs)}
    if holes:
        data["holes"] = np.array(holes)
    # Triangle's switch parser reads plain decimals only (no exponent).
    opts = "pq30Ya%.15f" % (math.sqrt(3) / 4 * h * h)
    best, res = None, None
    for _ in range(REPEATS):
        t0 = time.process_time()
        res = triangle.triangulate(data, opts)
        dt = time.process_time() - t0
        best = dt if best is None else min(best, dt)
    tris = res["triangles"]
    return {"tris": len(tris), "secs": best, **quality(res["vertices"], tris)}


def run_gmsh(loops, h):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    gmsh.option.setNumber("Mesh.MeshSizeMin", h)
    gmsh.option.setNumber("Mesh.MeshSizeMax", h)
    gmsh.model.add("d")
    curve_loops = []
    for loop in loops:
        d = discretize(loop, h)
        tags = [gmsh.model.geo.addPoint(x, y, 0, h) for x, y in d]
        lines = [gmsh.model.geo.addLine(tags[i], tags[(i + 1) % len(tags)]) for i in range(len(tags))]
        curve_loops.append(gmsh.model.geo.addCurveLoop(lines))
    gmsh.model.geo.addPlaneSurface(curve_loops)
    gmsh.model.geo.synchronize()
    t0 = time.process_time()
    gmsh.model.mesh.generate(2)
    dt = time.process_time() - t0
    tags, coords, _ = gmsh.model.mesh.getNodes()
    pts = coords.reshape(-1, 3)[:, :2]
    index = {t: i for i, t in enumerate(tags)}
    types, _, nodes = gmsh.model.mesh.getElements(2)
    tri = np.array([index[t] for t in nodes[list(types).index(2)]]).reshape(-1, 3)
    gmsh.finalize()
    return {"tris": len(tri), "secs": dt, **quality(pts, tri)}


def h_for(tris, area):
    return math.sqrt(area / (tris * math.sqrt(3) / 4))


CASES = [("square", square, 1.0, 1e5), ("square", square, 1.0, 1e6), ("lshape", lshape, 0.75, 1e5), ("annulus", None, 1 - math.pi / 16, 1e5)]
if QUICK:
    CASES = [("square", square, 1.0, 1e5), ("annulus", None, 1 - math.pi / 16, 2e4)]

print(f"{'case':22} {'mesher':8} {'tris':>9} {'cpu s':>8} {'tris/s':>11} {'min∠':>7} {'<30°':>8} {'mean q':>7}  notes")
for name, make, area, target in CASES:
    h = h_for(target, area)
    loops, holes = annulus(h) if name == "annulus" else make()
    label = f"{name} ~{int(target):,}"
    c = run_chimesh(name, h, smooth=3)
    t = run_triangle(loops, holes, h)
    rows = [("chimesh", c), ("triangle", t)]
    # Gmsh runs at ~10⁴ triangles/s here: at 10⁶ that is minutes, so only on request.
    if target <= 1e5 or "--gmsh-all" in sys.argv:
        rows.append(("gmsh", run_gmsh(loops, h)))
    for mesher, r in rows:
        note = ""
        if mesher == "chimesh":
            note = f"after 3 smoothing passes: min∠ {r['smoothed_min_angle']:.2f}, mean q {r['smoothed_mean_q']:.4f}; peak RSS {r['rss_bytes_per_tri']:.0f} B/tri"
        print(f"{label:22} {mesher:8} {r['tris']:9d} {r['secs']:8.3f} {r['tris'] / r['secs']:11,.0f} {r['min_angle']:7.2f} {100 * r['below_30']:7.3f}% {r['mean_q']:7.4f}  {note}")
    for mesher, r in rows[1:]:
        ratio = (c["tris"] / c["secs"]) / (r["tris"] / r["secs"])
        print(f"{'':22} chimesh/{mesher} triangles/s ratio: {ratio:.3f}")
