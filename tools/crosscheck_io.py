"""The comparison behind tools/crosscheck-io (see there)."""
import fnmatch
import os
import subprocess
import sys
import tempfile

import numpy as np
import pymeshlab
import trimesh

CHIMESH, OM_DUMP, FIXTURES = sys.argv[1:4]
FORMATS = {"ply": "ply", "ply-le": "ply", "ply-be": "ply", "obj": "obj", "off": "off",
           "stl": "stl", "stl-ascii": "stl"}

# Peer limitations that are expected and documented: (fixture glob, tool, format glob) -> why.
KNOWN = [
    ("corner-forms.obj", "openmesh", "*", "OpenMesh refuses inconsistently wound faces ('complex edge') and re-adds them on duplicated vertices"),
    ("cube-quads-colors.ply", "meshlab", "*", "MeshLab takes a face property named `flags` as its own face flags (odd values mark faces deleted)"),
    ("list-counts-ushort-uint.ply", "*", "*", "OpenMesh and MeshLab reject `uint`/`ushort` list counts (chimesh accepts them); trimesh reads them in ascii only"),
    ("tristrips-and-faces.ply", "meshlab", "*", "MeshLab takes a face property named `flags` as its own face flags (odd values mark faces deleted)"),
    ("uv-seam-cube.obj", "*", "ply*", "a UV seam on quads is written as a per-corner `texcoord` face list of 8 values; OpenMesh and MeshLab expect 6 (triangles)"),
    ("empty.obj", "meshlab", "obj", "MeshLab refuses an OBJ with no vertices (an empty mesh, which chimesh and OpenMesh read)"),
    ("custom-elements.ply", "trimesh", "ply-[lb]e", "trimesh reads a binary `edge` element as a structured array it then refuses ('edges are not (n, 2)')"),
    ("4off-homogeneous.off", "*", "off", "OpenMesh and MeshLab do not read `4OFF` (a homogeneous coordinate after x y z)"),
    ("vertex-w-weights.obj", "*", "off", "OBJ's `v x y z w` is written as `4OFF` (w kept), which OpenMesh and MeshLab do not read"),
    ("obj-groups-pyramid.obj", "meshlab", "stl-ascii", "MeshLab's ASCII STL reader loses a facet after an `endsolid` / `solid` pair when the next solid's name holds a space (`four sides`; `foursides` reads all 6)"),
    ("mixed-polygons.ply", "meshlab", "off", "MeshLab's OFF importer triangulates polygons itself and keeps 3 of the 6 triangles of this fixture's degenerate quad and pentagon (its PLY importer keeps all)"),
]


def off_face_colours(path):
    """Whether the first face line of an OFF file holds values after its indices."""
    with open(path, "rb") as f:
        lines = [l.split(b"#")[0].split() for l in f.read().split(b"\n")]
    lines = [l for l in lines if l]
    if len(lines) < 2 or lines[0][0] != b"OFF" and not lines[0][0].endswith(b"OFF"):
        return False
    nv, nf = int(lines[1][0]), int(lines[1][1])
    if nf == 0 or len(lines) <= 2 + nv:
        return False
    face = lines[2 + nv]
    return len(face) > 1 + int(face[0])


def header(path):
    with open(path, "rb") as f:
        head = f.read(4096)
    return head.split(b"end_header")[0].decode(errors="replace") if head.startswith(b"ply") else ""


def known(name, tool, fmt, out, ref):
    for n, t, f, why in KNOWN:
        if fnmatch.fnmatch(name, n) and fnmatch.fnmatch(tool, t) and fnmatch.fnmatch(fmt, f):
            return why
    h = header(out)
    if tool == "meshlab" and fmt == "ply-be" and ("double x" in h or "float64 x" in h):
        return "MeshLab misreads big-endian `double` coordinates"
    if tool == "trimesh" and fmt in ("ply-le", "ply-be") and len({len(f) for f in ref[1]}) > 1:
        return "trimesh's binary PLY reader takes every face's lists to be as long as the first face's"
    if tool == "openmesh" and "list uchar float texcoord" in h:
        return "OpenMesh 9 stops after the first face of a PLY with a per-corner `texcoord` face list (MeshLab's)"
    if tool == "openmesh" and "double red" in h:
        return "OpenMesh misreads `double` colour properties (vertex or face): the records after them shift"
    if tool == "openmesh" and fmt == "off" and off_face_colours(out):
        return "OpenMesh's OFF reader stops after the first face line that carries a colour"
    if tool == "trimesh" and fmt == "off" and any(len(f) != 3 for f in ref[1]):
        return "trimesh 5.2's OFF loader fails on polygons under numpy 2 (a TypeError in its string multiply)"
    if tool == "meshlab" and fmt == "stl-ascii" and as_stl(ref)[1] == 0:
        return "MeshLab refuses an ASCII STL without facets (`solid` / `endsolid`)"
    if tool == "openmesh" and "double nx" in h:
        return "OpenMesh cannot read `double` normals ('unsupported conversion type to integral')"
    return None


def read_ascii_ply(path):
    """Positions and faces from chimesh's own ascii output (any element layout)."""
    with open(path, "rb") as f:
        lines = f.read().decode().split("\n")
    elements, i = [], 2
    while lines[i] != "end_header":
        w = lines[i].split()
        if w[0] == "element":
            elements.append((w[1], int(w[2]), []))
        elif w[0] == "property":
            elements[-1][2].append((w[-1], w[1] == "list"))
        i += 1
    tokens = " ".join(lines[i + 1:]).split()
    at, pos, faces = 0, [], []
    for name, count, props in elements:
        for _ in range(count):
            rec = {}
            for pname, is_list in props:
                if is_list:
                    n = int(tokens[at]); rec[pname] = tokens[at + 1: at + 1 + n]; at += 1 + n
                else:
                    rec[pname] = tokens[at]; at += 1
            if name == "vertex":
                pos.append([float(rec["x"]), float(rec["y"]), float(rec["z"])])
            elif name == "face":
                faces.append([int(x) for x in rec.get("vertex_indices", rec.get("vertex_index", []))])
    return np.array(pos).reshape(-1, 3), faces


def openmesh(path):
    out = subprocess.run([OM_DUMP, path], capture_output=True, text=True)
    if out.returncode != 0:
        return None
    lines = out.stdout.splitlines()
    nv, nf = map(int, lines[0].split())
    pos = np.array([list(map(float, l.split())) for l in lines[1:1 + nv]]).reshape(-1, 3)
    faces = [list(map(int, l.split()[1:])) for l in lines[1 + nv:1 + nv + nf]]
    return pos, faces


def meshlab(path):
    ms = pymeshlab.MeshSet()
    try:
        ms.load_new_mesh(path)
    except pymeshlab.PyMeshLabException:
        return None
    m = ms.current_mesh()
    return m.vertex_matrix(), m.face_number()


def trimesh_read(path):
    # process=False keeps vertices as written (no merging, no reordering);
    # a point cloud loads as a PointCloud, which has vertices and no faces.
    try:
        m = trimesh.load(path, process=False)
        if isinstance(m, trimesh.Scene):
            m = m.to_geometry()
    except Exception:  # trimesh raises many types (ValueError, KeyError, IndexError, …)
        return None
    faces = getattr(m, "faces", None)
    return np.asarray(m.vertices, dtype=float).reshape(-1, 3), 0 if faces is None else len(faces)


def unique_rows(pos):
    return np.unique(pos, axis=0) if len(pos) else pos


def as_off(ref):
    """What chimesh's OFF holds: every vertex, the faces of three or more corners."""
    return ref[0], [f for f in ref[1] if len(f) >= 3]


def as_stl(ref):
    """What chimesh's STL holds: the distinct f32 positions of the vertices
    its triangles use (a polygon of n corners is n - 2 triangles; shorter
    faces and unused vertices are dropped), and the triangle count."""
    faces = [f for f in ref[1] if len(f) >= 3]
    used = sorted({v for f in faces for v in f})
    pos = ref[0][used].astype(np.float32).astype(float) if used else np.zeros((0, 3))
    return unique_rows(pos), sum(len(f) - 2 for f in faces)


def compare_stl(ref, got, tool):
    """STL stores each triangle's corners apart: the peers that weld them
    (OpenMesh, MeshLab) and trimesh (which does not, with process=False)
    are compared by their distinct positions and their triangle count."""
    if got is None:
        return f"{tool} could not read it"
    rpos, rtris = ref
    gpos = unique_rows(got[0])
    gtris = got[1] if isinstance(got[1], int) else len(got[1])
    if gpos.shape != rpos.shape:
        return f"{tool}: {len(gpos)} distinct positions, expected {len(rpos)}"
    if len(rpos) and not np.allclose(gpos, rpos, rtol=1e-6, atol=1e-6):
        return f"{tool}: coordinates differ (max {np.abs(gpos - rpos).max():.3g})"
    if gtris != rtris:
        return f"{tool}: {gtris} triangles, expected {rtris}"
    return None


def comparisons(fmt, ref, out):
    """(tool, problem or None) for each peer reading `out`, written as `fmt`."""
    if fmt.startswith("stl"):
        ref = as_stl(ref)
        return (("openmesh", compare_stl(ref, openmesh(out), "openmesh")),
                ("meshlab", compare_stl(ref, meshlab(out), "meshlab")),
                ("trimesh", compare_stl(ref, trimesh_read(out), "trimesh")))
    if fmt == "off":
        ref = as_off(ref)
    return (("openmesh", compare(ref, openmesh(out), "openmesh", True)),
            ("meshlab", compare(ref, meshlab(out), "meshlab", False)),
            ("trimesh", compare_trimesh(ref, trimesh_read(out))))


def compare_trimesh(ref, got):
    """trimesh gives each distinct (position, texture coordinate, normal)
    corner its own vertex (its vertices carry one UV and one normal), so
    positions are compared as sets when the counts differ."""
    if got is None or len(got[0]) == len(ref[0]):
        return compare(ref, got, "trimesh", False)
    rpos, gpos = unique_rows(ref[0]), unique_rows(got[0])
    if gpos.shape == rpos.shape and np.allclose(gpos, rpos, rtol=1e-6, atol=1e-6):
        return compare((ref[0], ref[1]), (ref[0], got[1]), "trimesh", False)
    return f"trimesh: {len(got[0])} vertices ({len(gpos)} distinct), expected {len(ref[0])}"


def compare(ref, got, tool, exact_faces):
    rpos, rfaces = ref
    if got is None:
        return f"{tool} could not read it"
    gpos, gfaces = got
    if gpos.shape != rpos.shape:
        return f"{tool}: {len(gpos)} vertices, expected {len(rpos)}"
    if len(rpos) and not np.allclose(gpos, rpos, rtol=1e-6, atol=1e-6):
        return f"{tool}: coordinates differ (max {np.abs(gpos - rpos).max():.3g})"
    if exact_faces:
        if gfaces != rfaces:
            return f"{tool}: faces differ ({len(gfaces)} vs {len(rfaces)})"
    elif gfaces != sum(len(f) - 2 for f in rfaces):
        return f"{tool}: {gfaces} triangles, expected {sum(len(f) - 2 for f in rfaces)}"
    return None


def main():
    # Not the refusals, the files with faces past their vertices, nor the
    # NaN STL (OFF refuses non-finite coordinates: nothing to compare).
    names = sorted(n for n in os.listdir(FIXTURES)
                   if n.endswith((".ply", ".obj", ".off", ".stl")) and not n.startswith("err-")
                   and "index-out-of-range" not in n and n != "quirk-stl-nan.stl")
    failures, checked, excused = 0, 0, 0
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            src = os.path.join(FIXTURES, name)
            ref_path = os.path.join(tmp, "ref.ply")
            subprocess.run([CHIMESH, "convert", src, ref_path, "--to", "ply"], check=True, capture_output=True)
            ref = read_ascii_ply(ref_path)
            for fmt, ext in FORMATS.items():
                out = os.path.join(tmp, f"out-{fmt}.{ext}")
                subprocess.run([CHIMESH, "convert", src, out, "--to", fmt], check=True, capture_output=True)
                for tool, problem in comparisons(fmt, ref, out):
                    checked += 1
                    why = known(name, tool, fmt, out, ref)
                    if problem and why:
                        excused += 1
                        print(f"known    {name} as {fmt}: {problem} ({why})")
                    elif problem:
                        failures += 1
                        print(f"MISMATCH {name} as {fmt}: {problem}")
    agree = checked - failures - excused
    print(f"{checked} comparisons: {agree} agree, {excused} differ for a known peer limitation, {failures} mismatches")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
