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

Words (issue 18): `chimesh surface` builds a set of polygon words and
presets (non-manifold `aaa`, `aab`, `aaAA`, the dunce hat `aaA`, genus 2,
crosscaps 3, connected sums, boundary circles) as OBJ files; each is
compared with Gudhi over Z/2 and Z/3, and `info --generators` must give as
many Z/2 cycles as Gudhi's b1(Z/2) and as many Z/2 classes of H2 as its
b2(Z/2).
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


# (file name, `chimesh surface` arguments): words and presets with every
# kind of side: free, glued, three or four times.
WORDS = [
    ("aaa", ["--word", "aaa"]),
    ("aab", ["--word", "aab"]),
    ("aaAA", ["--word", "aaAA"]),
    ("dunce-hat-aaA", ["--word", "aaA"]),
    ("abab", ["--word", "abab"]),
    ("abcABc", ["--word", "abcABc"]),
    ("genus-2", ["genus-2"]),
    ("crosscaps-3", ["crosscaps-3"]),
    ("torus-sum-rp2", ["connected-sum", "torus", "rp2"]),
    ("klein-sum-aaa", ["connected-sum", "klein", "aaa"]),
    ("genus-1-boundary-2", ["genus-1", "--boundary", "2"]),
    ("crosscaps-2-boundary-1", ["crosscaps-2", "--boundary", "1"]),
]


def gudhi_diffs(ours, nv, tris):
    """Where chimesh's Betti numbers over Z/2 and Z/3 differ from Gudhi's,
    and Gudhi's over Z/2."""
    diffs, z2 = [], None
    for field, key in [(2, "betti_z2"), (3, "betti_z3")]:
        theirs = gudhi_betti(nv, tris, field)
        z2 = theirs if field == 2 else z2
        if theirs != ours[key]:
            diffs.append(f"{key}: chimesh {ours[key]} gudhi {theirs}")
    return diffs, z2


def check_words(chimesh):
    """Builds WORDS, compares each with Gudhi; returns the number that disagree."""
    os.makedirs(GENERATED, exist_ok=True)
    failures = 0
    for name, args in WORDS:
        path = os.path.join(GENERATED, f"word-{name}.obj")
        built = subprocess.run([chimesh, "surface", *args, "--h", "0.1", "-o", path], capture_output=True, text=True)
        out = built if built.returncode else subprocess.run(
            [chimesh, "info", "--json", "--generators", path], capture_output=True, text=True)
        if out.returncode != 0:
            print(f"FAIL word {name}: chimesh exited {out.returncode}: {out.stderr.strip()}")
            failures += 1
            continue
        ours = json.loads(out.stdout)
        nv, faces = read_faces(path)
        tris = simplicial_triangles(faces)
        if tris is None:
            print(f"FAIL word {name}: the glued mesh is not a simplicial complex")
            failures += 1
            continue
        diffs, b = gudhi_diffs(ours, nv, tris)
        g = ours["generators"]
        if len(g["z2"]) != b[1]:
            diffs.append(f"{len(g['z2'])} Z/2 cycles, gudhi b1(Z/2) = {b[1]}")
        if len(g["h2"]["z2"]) != b[2]:
            diffs.append(f"{len(g['h2']['z2'])} Z/2 classes of H2, gudhi b2(Z/2) = {b[2]}")
        failures += bool(diffs)
        status = "FAIL" if diffs else "ok  "
        detail = "; ".join(diffs) or (f"gudhi Z/2 {b} Z/3 {ours['betti_z3']} agree, "
                                      f"{len(g['z2'])} + {len(g['h2']['z2'])} generators over Z/2, H = {ours['homology_z']}")
        print(f"{status} word {name} ({' '.join(args)}): {detail}")
    return failures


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
            diffs += gudhi_diffs(ours, nv, tris)[0]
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
    word_failures = check_words(chimesh)
    failures += word_failures
    print(f"{len(files)} files and {len(WORDS)} words, {failures} disagreements")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
