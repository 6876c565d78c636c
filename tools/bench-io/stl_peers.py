"""Times the Python STL peers on one file for tools/bench-io (src/main.rs, stl_peers).

usage: stl_peers.py FILE binary|ascii

Prints "LIBRARY OPERATION CPU_SECONDS" lines, the median of up to three runs
(one when a run takes over two seconds), for the operations
  read-soup  the file's triangles as stored (numpy-stl; trimesh with process=False)
  read-weld  a shared-vertex mesh (trimesh's default load, which merges vertices;
             meshio, whose reader merges points; numpy-stl followed by np.unique)
  write      the same encoding, to memory where the library allows it
A library that is not installed, or fails, is skipped with a note on stderr.
"""

import io
import os
import sys
import tempfile
import time


def timed(f):
    runs = []
    while len(runs) < 3:
        t = time.process_time()
        f()
        runs.append(time.process_time() - t)
        if runs[-1] > 2.0:
            break
    runs.sort()
    return runs[len(runs) // 2]


def numpy_stl(path, binary, report):
    import numpy as np
    from stl import mesh, Mode

    report("read-soup", lambda: mesh.Mesh.from_file(path, speedups=True))

    def weld():
        m = mesh.Mesh.from_file(path, speedups=True)
        np.unique(m.vectors.reshape(-1, 3), axis=0, return_inverse=True)

    report("read-weld", weld)
    m = mesh.Mesh.from_file(path)
    mode = Mode.BINARY if binary else Mode.ASCII
    report("write", lambda: m.save("torus", fh=io.BytesIO(), mode=mode))


def trimesh_peer(path, binary, report):
    import trimesh

    report("read-soup", lambda: trimesh.load(path, process=False))
    report("read-weld", lambda: trimesh.load(path))
    m = trimesh.load(path)
    report("write", lambda: m.export(file_type="stl" if binary else "stl_ascii"))


def meshio_peer(path, binary, report):
    import meshio

    report("read-weld", lambda: meshio.read(path))
    m = meshio.read(path)
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "out.stl")
        report("write", lambda: meshio.write(out, m, binary=binary))


def main():
    path, encoding = sys.argv[1], sys.argv[2]
    binary = encoding == "binary"
    for name, peer in [("numpy-stl", numpy_stl), ("trimesh", trimesh_peer), ("meshio", meshio_peer)]:
        def report(op, f, name=name):
            print(f"{name} {op} {timed(f):.6f}", flush=True)

        try:
            peer(path, binary, report)
        except Exception as e:  # a peer that cannot do it is skipped, not fatal
            print(f"{name}: {type(e).__name__}: {e}", file=sys.stderr)


if __name__ == "__main__":
    main()
