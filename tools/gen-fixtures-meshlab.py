#!/usr/bin/env python3
"""Regenerates the MeshLab-written fixtures in fixtures/io/ (meshlab-*) with
pymeshlab. Run with the venv made by tools/setup-venv.sh:

    tools/setup-venv.sh && tools/.venv/bin/python tools/gen-fixtures-meshlab.py
"""
import math
import os

import numpy as np
import pymeshlab

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "io")


def torus(n=10, m=6):
    v, c = [], []
    for i in range(n):
        for j in range(m):
            u, w = 2 * math.pi * i / n, 2 * math.pi * j / m
            v.append(((2 + math.cos(w)) * math.cos(u), (2 + math.cos(w)) * math.sin(u), math.sin(w)))
            c.append((i / n, j / m, 1 - i / n, 1.0))
    idx = lambda i, j: (i % n) * m + (j % m)
    f = []
    for i in range(n):
        for j in range(m):
            f += [(idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)), (idx(i, j), idx(i + 1, j + 1), idx(i, j + 1))]
    mesh = pymeshlab.Mesh(vertex_matrix=np.array(v), face_matrix=np.array(f, dtype=np.int32), v_color_matrix=np.array(c))
    return mesh


def cube_quads():
    v = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    f = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
    return pymeshlab.Mesh(vertex_matrix=np.array(v, dtype=float), face_list_of_indices=f)


def main():
    ms = pymeshlab.MeshSet()
    ms.add_mesh(torus(), "torus")
    ms.compute_normal_per_vertex()
    ms.save_current_mesh(os.path.join(OUT, "meshlab-torus-colors-normals-binary.ply"), binary=True,
                         save_vertex_color=True, save_vertex_normal=True)
    ms.save_current_mesh(os.path.join(OUT, "meshlab-torus-colors-normals-ascii.ply"), binary=False,
                         save_vertex_color=True, save_vertex_normal=True)
    ms.save_current_mesh(os.path.join(OUT, "meshlab-torus-normals.obj"), save_vertex_normal=True)
    ms.add_mesh(cube_quads(), "cube")
    ms.save_current_mesh(os.path.join(OUT, "meshlab-cube-quads.ply"), binary=False)
    ms.save_current_mesh(os.path.join(OUT, "meshlab-cube-quads.obj"), save_polygonal=True)
    # The same mesh through both tools: MeshLab re-saves OpenMesh's cube, so
    # `chimesh diff` must find them equal although MeshLab reorders.
    ms.load_new_mesh(os.path.join(OUT, "openmesh-cube-quads.obj"))
    ms.save_current_mesh(os.path.join(OUT, "meshlab-resave-of-openmesh-cube-quads.obj"), save_polygonal=True,
                         save_vertex_normal=False)


if __name__ == "__main__":
    main()
