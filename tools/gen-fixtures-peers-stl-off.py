#!/usr/bin/env python3
"""The Python half of tools/gen-fixtures-peers-stl-off.sh: pymeshlab, trimesh, meshio
and numpy-stl each save OpenMesh's 12 x 8 torus fixture as binary and ASCII STL (and,
where they write it, OFF), into fixtures/io/peers/.

usage: gen-fixtures-peers-stl-off.py FIXTURES_IO_DIR OUT_DIR   (in tools/.venv)
"""
import os
import sys

import meshio
import numpy as np
import pymeshlab
import trimesh
from stl import Mode, mesh as stl_mesh

TORUS = "openmesh-torus-normals-colors-binary.ply"
CUBE = "openmesh-cube-quads.ply"


def meshlab(src, out):
    ms = pymeshlab.MeshSet()
    ms.load_new_mesh(os.path.join(src, TORUS))
    ms.save_current_mesh(os.path.join(out, "meshlab-torus-binary.stl"), binary=True, save_face_color=False)
    ms.save_current_mesh(os.path.join(out, "meshlab-torus-ascii.stl"), binary=False, save_face_color=False)
    ms.save_current_mesh(os.path.join(out, "meshlab-torus.off"))
    # Face colours from the vertex colours, in both attribute conventions: MeshLab
    # writes `COLOR=`/`MATERIAL=` and red in the low bits (Materialise) with
    # colormode=True, red in the high bits with bit 15 set (VisCAM) otherwise.
    ms.compute_color_transfer_vertex_to_face()
    for mode, name in [(True, "materialise"), (False, "viscam")]:
        path = os.path.join(out, f"meshlab-torus-colours-{name}-binary.stl")
        ms.save_current_mesh(path, binary=True, save_face_color=True, colormode=mode)
    ms.save_current_mesh(os.path.join(out, "meshlab-torus-face-colours.off"), save_face_color=True,
                         save_vertex_color=False)
    ms.load_new_mesh(os.path.join(src, CUBE))
    ms.save_current_mesh(os.path.join(out, "meshlab-cube-quads.off"), save_polygonal=True)


def trimesh_peer(src, out):
    m = trimesh.load(os.path.join(src, TORUS), process=False)
    for file_type, name in [("stl", "binary.stl"), ("stl_ascii", "ascii.stl"), ("off", "off")]:
        data = m.export(file_type=file_type)
        mode = "wb" if isinstance(data, bytes) else "w"
        with open(os.path.join(out, f"trimesh-torus-{name}".replace("-off", ".off")), mode) as f:
            f.write(data)


def meshio_peer(src, out):
    m = meshio.read(os.path.join(src, TORUS))
    m = meshio.Mesh(m.points.astype(np.float32), [("triangle", m.cells_dict["triangle"])])
    meshio.write(os.path.join(out, "meshio-torus-binary.stl"), m, binary=True)
    meshio.write(os.path.join(out, "meshio-torus-ascii.stl"), m, binary=False)
    meshio.write(os.path.join(out, "meshio-torus.off"), m)


def numpy_stl(src, out):
    t = trimesh.load(os.path.join(src, TORUS), process=False)
    m = stl_mesh.Mesh(np.zeros(len(t.faces), dtype=stl_mesh.Mesh.dtype))
    m.vectors[:] = np.asarray(t.vertices, dtype=np.float32)[t.faces]
    m.update_normals()
    m.save(os.path.join(out, "numpy-stl-torus-binary.stl"), mode=Mode.BINARY)
    m.save(os.path.join(out, "numpy-stl-torus-ascii.stl"), mode=Mode.ASCII)


def main():
    src, out = sys.argv[1], sys.argv[2]
    meshlab(src, out)
    trimesh_peer(src, out)
    meshio_peer(src, out)
    numpy_stl(src, out)


if __name__ == "__main__":
    main()
