"""Times reading a mesh file and computing its topology from Python, for
tools/bench-python.

usage: bench_python.py RUNS PLY_PATH   (the torus is written there if missing)

Each library does what its users would, end to end, in one process:
  chimesh    chimesh.read + chimesh.info (the whole report: homology too)
  trimesh    trimesh.load + euler_number (its default load, merging vertices)
  pymeshlab  load_new_mesh + get_topological_measures
  meshio     meshio.read + V - E + F with numpy (unique sorted edges)
Runs alternate between the libraries (run 1 of each, then run 2, …) so that
a slow phase of the machine hits them all. Medians of the wall clock and of
the process's CPU time (all its threads; the fairer figure on a shared
machine, where waiting for a core inflates the wall clock) are printed with
each one's ratio to chimesh's. A library that is not installed is skipped.
"""

import os
import statistics
import sys
import time

import numpy as np


def torus(path, n=1000, m=1000):
    """tools/bench-io's torus: an n × m grid, 2nm triangles, float32 positions."""
    u = np.repeat(np.arange(n) / n * 2 * np.pi, m)
    v = np.tile(np.arange(m) / m * 2 * np.pi, n)
    xyz = np.stack(
        [(2 + np.cos(v)) * np.cos(u), (2 + np.cos(v)) * np.sin(u), np.sin(v)], axis=1
    ).astype("<f4")
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    i, j = i.reshape(-1), j.reshape(-1)
    vid = lambda a, b: (a % n) * m + (b % m)
    t1 = np.stack([vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)], axis=1)
    t2 = np.stack([vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)], axis=1)
    tris = np.empty((2 * n * m, 3), dtype="<i4")
    tris[0::2], tris[1::2] = t1, t2
    faces = np.zeros(len(tris), dtype=[("n", "u1"), ("v", "<i4", (3,))])
    faces["n"], faces["v"] = 3, tris
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        f"element vertex {len(xyz)}\nproperty float x\nproperty float y\nproperty float z\n"
        f"element face {len(tris)}\nproperty list uchar int vertex_indices\nend_header\n"
    )
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(header.encode())
        f.write(xyz.tobytes())
        f.write(faces.tobytes())
    os.replace(tmp, path)


def chimesh_run(path):
    import chimesh

    return chimesh.info(chimesh.read(path))["euler_characteristic"]


def chimesh_mmap_run(path):
    import chimesh

    return chimesh.info(chimesh.read(path, mmap=True))["euler_characteristic"]


def trimesh_run(path):
    import trimesh

    return trimesh.load(path).euler_number


def pymeshlab_run(path):
    import pymeshlab

    ms = pymeshlab.MeshSet()
    ms.load_new_mesh(path)
    t = ms.get_topological_measures()
    return t["vertices_number"] - t["edges_number"] + t["faces_number"]


def meshio_run(path):
    import meshio

    mesh = meshio.read(path)
    tris = mesh.cells_dict["triangle"]
    edges = np.sort(tris[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    n_edges = len(np.unique(edges, axis=0))
    return len(mesh.points) - n_edges + len(tris)


LIBRARIES = [
    ("chimesh", chimesh_run),
    ("chimesh (mmap)", chimesh_mmap_run),
    ("trimesh", trimesh_run),
    ("pymeshlab", pymeshlab_run),
    ("meshio", meshio_run),
]


def available(name):
    module = name.split()[0]
    try:
        __import__(module)
        return True
    except ImportError:
        print(f"{name}: not installed, skipped", file=sys.stderr)
        return False


def main():
    runs, path = int(sys.argv[1]), sys.argv[2]
    if not os.path.exists(path):
        torus(path)
    size = os.path.getsize(path) / 1e6
    libraries = [(n, f) for n, f in LIBRARIES if available(n)]
    wall = {n: [] for n, _ in libraries}
    cpu = {n: [] for n, _ in libraries}
    for _ in range(runs):
        for name, run in libraries:
            t, c = time.perf_counter(), time.process_time()
            chi = run(path)
            wall[name].append(time.perf_counter() - t)
            cpu[name].append(time.process_time() - c)
            if chi != 0:
                raise SystemExit(f"{name}: χ = {chi}, expected 0 (a torus)")
    print(f"{path}: {size:.0f} MB, 2,000,000 triangles; medians of {runs} alternating runs")
    print(f"  {'':16} {'wall s':>8} {'× chimesh':>10} {'CPU s':>8} {'× chimesh':>10}")
    w = {n: statistics.median(t) for n, t in wall.items()}
    c = {n: statistics.median(t) for n, t in cpu.items()}
    for name, _ in libraries:
        print(
            f"  {name:16} {w[name]:8.3f} {w[name] / w['chimesh']:10.1f} "
            f"{c[name]:8.3f} {c[name] / c['chimesh']:10.1f}"
        )
    peers = [n for n in w if not n.startswith("chimesh")]
    if peers:
        fastest_w = min(w[n] for n in peers)
        fastest_c = min(c[n] for n in peers)
        print(
            f"fastest peer / chimesh: {fastest_w / w['chimesh']:.1f}× wall, "
            f"{fastest_c / c['chimesh']:.1f}× CPU"
        )


if __name__ == "__main__":
    main()
