"""Compares `chimesh info --json` with Gudhi and pymeshlab (see
tools/crosscheck-topology, which sets up the venv and calls this).

Gudhi: Betti numbers over Z/2 and Z/3 of the simplicial complex of the
faces (persistence_dim_max=True so b2 of a closed surface is reported).
Only files whose faces form a simplicial complex are compared: Gudhi
collapses duplicate faces and cannot hold a face with a repeated vertex, so
for those the complexes differ and the file is listed as skipped. Polygons
are fan-triangulated when the diagonals are new edges (same homotopy type).

pymeshlab: vertex/edge/face counts, boundary edges, components (MeshLab
ignores isolated vertices, so ours minus isolated ones; and it counts
face-connected components, so meshes with pinched vertices are only noted)
and holes (our boundary loops, for meshes both call manifold), on triangle
meshes without degenerate or duplicate faces (MeshLab triangulates polygons
and deletes degenerate faces on load). MeshLab's genus is printed
next to ours where they differ: its formula assumes orientability.
"""
import importlib.machinery
import json
import os
import subprocess
import sys
import tempfile

import gudhi
import pymeshlab

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
FIXTURES = os.path.join(ROOT, "fixtures", "topology")
GENERATED = os.path.join(ROOT, "tools", "build", "topology")


def read_faces(path):
    """(vertex count, faces) of an ascii PLY or an OBJ file."""
    lines = open(path).read().splitlines()
    if path.endswith(".obj"):
        nv, faces = 0, []
        for line in lines:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                nv += 1
            elif parts[0] == "f":
                faces.append([int(p.split("/")[0]) - 1 for p in parts[1:]])
        return nv, faces
    header_end = lines.index("end_header")
    counts = {}
    order = []
    for line in lines[:header_end]:
        parts = line.split()
        if parts[0] == "element":
            counts[parts[1]] = int(parts[2])
            order.append(parts[1])
    body = lines[header_end + 1:]
    faces, at = [], 0
    for element in order:
        for k in range(counts[element]):
            if element == "face":
                parts = body[at + k].split()
                faces.append([int(x) for x in parts[1:1 + int(parts[0])]])
        at += counts[element]
    return counts.get("vertex", 0), faces


def simplicial_triangles(faces):
    """The faces as triangles, or None when they do not form a simplicial
    complex Gudhi can hold with the same homology."""
    edges = set()
    for f in faces:
        for i in range(len(f)):
            edges.add(frozenset((f[i], f[(i + 1) % len(f)])))
    seen, tris = set(), []
    for f in faces:
        if len(set(f)) != len(f) or len(f) < 3:
            return None
        key = frozenset(f)
        if key in seen:
            return None
        seen.add(key)
        for k in range(1, len(f) - 1):
            if k > 1 and frozenset((f[0], f[k])) in edges:
                return None
            tris.append((f[0], f[k], f[k + 1]))
    return tris


def gudhi_betti(nv, tris, field):
    st = gudhi.SimplexTree()
    for v in range(nv):
        st.insert([v])
    for t in tris:
        st.insert(list(t))
    st.compute_persistence(homology_coeff_field=field, persistence_dim_max=True)
    b = list(st.betti_numbers()) + [0, 0, 0]
    return b[:3]


def meshlab_measures(path):
    ms = pymeshlab.MeshSet()
    ms.load_new_mesh(path)
    return ms.get_topological_measures()


def write_generated():
    loader = importlib.machinery.SourceFileLoader("fixtures_gen", os.path.join(ROOT, "tools", "make-topology-fixtures"))
    gen = loader.load_module()
    os.makedirs(GENERATED, exist_ok=True)
    paths = []
    pts, tris = gen.grid(8)
    gen.OUT = GENERATED
    gen.write_obj("disk-8.obj", pts, tris, "disk n=8")
    paths.append(os.path.join(GENERATED, "disk-8.obj"))
    for kind in ["cylinder", "mobius", "torus", "klein", "rp2"]:
        p, t = gen.glue(8, kind)
        gen.write_ply(f"{kind}-8.ply", p, t, f"{kind} n=8")
        paths.append(os.path.join(GENERATED, f"{kind}-8.ply"))
    return paths


def main():
    chimesh = sys.argv[1]
    files = sorted(os.path.join(FIXTURES, f) for f in os.listdir(FIXTURES) if f.endswith((".ply", ".obj")))
    files += write_generated()
    failures = 0
    for path in files:
        name = os.path.relpath(path, ROOT)
        out = subprocess.run([chimesh, "info", "--json", path], capture_output=True, text=True)
        if out.returncode != 0:
            print(f"FAIL {name}: chimesh exited {out.returncode}: {out.stderr.strip()}")
            failures += 1
            continue
        ours = json.loads(out.stdout)
        notes, diffs = [], []
        nv, faces = read_faces(path)
        tris = simplicial_triangles(faces)
        if tris is None:
            notes.append("gudhi skipped (not a simplicial complex: duplicate or degenerate faces)")
        else:
            for field, key in [(2, "betti_z2"), (3, "betti_z3")]:
                theirs = gudhi_betti(nv, tris, field)
                if theirs != ours[key]:
                    diffs.append(f"{key}: chimesh {ours[key]} gudhi {theirs}")
            notes.append(f"gudhi Z/2 {ours['betti_z2']} Z/3 {ours['betti_z3']} agree" if not diffs else "")
        m = meshlab_measures(path)
        if ours["degenerate_faces"] or ours["duplicate_faces"]:
            notes.append("meshlab skipped (it deletes degenerate faces; its counts are off on duplicates)")
        elif any(len(f) != 3 for f in faces):
            notes.append("meshlab skipped (it triangulates polygons on load)")
        else:
            pairs = [
                ("vertices", ours["vertices"], m["vertices_number"]),
                ("edges", ours["edges"], m["edges_number"]),
                ("faces", ours["faces"], m["faces_number"]),
                ("boundary_edges", ours["boundary_edges"], m["boundary_edges"]),
                ("isolated_vertices", ours["isolated_vertices"], m["unreferenced_vertices"]),
            ]
            if ours["non_manifold_vertices"]:
                # MeshLab's components are face-connected: fans pinched at a
                # vertex count apart, though the complex is connected there.
                notes.append(f"meshlab components {m['connected_components_number']} (face-connected) "
                             f"vs chimesh {ours['components']} (the complex)")
            else:
                pairs.append(("components", ours["components"] - ours["isolated_vertices"],
                              m["connected_components_number"]))
            if ours["manifold"] or (ours["isolated_vertices"] and m["is_mesh_two_manifold"]):
                pairs.append(("boundary_loops", ours["boundary_loops"], m["number_holes"]))
            for key, a, b in pairs:
                if a != b:
                    diffs.append(f"{key}: chimesh {a} meshlab {b}")
            if ours["manifold"] and ours["genus"] != m["genus"]:
                notes.append(f"meshlab genus {m['genus']} vs chimesh genus {ours['genus']} crosscaps {ours['crosscaps']} "
                             f"({', '.join(ours['surface'])}): MeshLab's orientable-only formula")
        status = "FAIL" if diffs else "ok  "
        failures += bool(diffs)
        print(f"{status} {name}: " + "; ".join(d for d in diffs + notes if d))
    print(f"{len(files)} files, {failures} disagreements")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
