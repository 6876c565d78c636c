"""Times the Python peers on one STL or OFF file for tools/bench-io (src/main.rs,
python_peers).

usage: python_peers.py FILE binary|ascii|off|convert   (binary, ascii, convert: STL)

Prints "LIBRARY OPERATION CPU_SECONDS" lines, the median of up to three runs
(one when a run takes over two seconds), for the operations
  read-soup  the file's triangles as stored (numpy-stl; trimesh with process=False)
  read-weld  a shared-vertex mesh (trimesh's default load, which merges vertices;
             meshio, whose reader merges points; numpy-stl followed by np.unique)
  write      the same encoding, to memory where the library allows it
and, for OFF (trimesh and meshio),
  read       the file into the library's mesh (trimesh with process=False)
  write      OFF, to memory where the library allows it
and, for convert (trimesh and meshio), an STL file to binary PLY on disk:
  convert    trimesh.load + export (its default load, which merges vertices, as
             chimesh welds); meshio.read + meshio.write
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


def trimesh_off(path, report):
    import trimesh

    report("read", lambda: trimesh.load(path, process=False))
    m = trimesh.load(path, process=False)
    report("write", lambda: m.export(file_type="off"))


def meshio_off(path, report):
    import meshio

    report("read", lambda: meshio.read(path))
    m = meshio.read(path)
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "out.off")
        report("write", lambda: meshio.write(out, m))


def trimesh_convert(path, report):
    import trimesh

    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "out.ply")
        report("convert", lambda: trimesh.load(path).export(out))


def meshio_convert(path, report):
    import meshio

    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "out.ply")
        report("convert", lambda: meshio.write(out, meshio.read(path), binary=True))


def main():
    path, encoding = sys.argv[1], sys.argv[2]
    binary = encoding == "binary"
    if encoding == "convert":
        peers = [("trimesh", trimesh_convert), ("meshio", meshio_convert)]
    elif encoding == "off":
        peers = [("trimesh", trimesh_off), ("meshio", meshio_off)]
    else:
        peers = [
            ("numpy-stl", lambda p, r: numpy_stl(p, binary, r)),
            ("trimesh", lambda p, r: trimesh_peer(p, binary, r)),
            ("meshio", lambda p, r: meshio_peer(p, binary, r)),
        ]
    for name, peer in peers:
        def report(op, f, name=name):
            print(f"{name} {op} {timed(f):.6f}", flush=True)

        try:
            peer(path, report)
        except Exception as e:  # a peer that cannot do it is skipped, not fatal
            print(f"{name}: {type(e).__name__}: {e}", file=sys.stderr)


if __name__ == "__main__":
    main()
