"""Per-corner attributes (OBJ `vt`/`vn`, MeshLab's PLY `texcoord` list) as a
pool and its index: `corner_attributes["texcoord"]` (P, k) and
`corner_attributes["texcoord_index"]` (C,) int64, -1 for a corner without."""

import numpy as np
import pytest

import chimesh
from conftest import fixture

# OBJ fixtures with `vt` and/or `vn` on their corners (seams, flat normals,
# faces without, every corner form, negative indices, MeshLab's and
# OpenMesh's files).
OBJ_FIXTURES = [
    "uv-seam-cube.obj",
    "flat-shaded-uv-seam.obj",
    "partial-uvs-seam.obj",
    "corner-forms.obj",
    "negative-indices-interleaved.obj",
    "meshlab-cube-quads.obj",
    "meshlab-torus-normals.obj",
    "openmesh-torus-normals.obj",
]

# MeshLab's wedge texture coordinates: vertex 0 is on a seam ((0, 0) in the
# first face, (0.5, 0.5) in the second).
MESHLAB_PLY = """ply
format ascii 1.0
comment TextureFile tex.png
element vertex 4
property float x
property float y
property float z
element face 2
property list uchar int vertex_indices
property list uchar float texcoord
end_header
0 0 0
1 0 0
1 1 0
0 1 0
3 0 1 2 6 0 0 1 0 1 1
3 0 2 3 6 0.5 0.5 1 1 0 1
"""


def parse_obj(path):
    """The `vt` and `vn` lines and each corner's references, read here
    independently of chimesh: {"texcoord": (rows, index), "normal": …}."""
    counts = {"v": 0, "vt": 0, "vn": 0}
    rows = {"vt": [], "vn": []}
    index = {"vt": [], "vn": []}
    for line in path.read_text().splitlines():
        words = line.split()
        if not words:
            continue
        if words[0] in counts:
            counts[words[0]] += 1
            if words[0] in rows:
                rows[words[0]].append([float(w) for w in words[1:]])
        elif words[0] == "f":
            for corner in words[1:]:
                parts = corner.split("/") + ["", ""]
                for key, ref in (("vt", parts[1]), ("vn", parts[2])):
                    r = int(ref) if ref else 0
                    r = r - 1 if r > 0 else counts[key] + r if r < 0 else -1
                    index[key].append(r)
    names = {"vt": "texcoord", "vn": "normal"}
    return {
        names[k]: (np.array(rows[k], dtype=np.float64), np.array(index[k], dtype=np.int64))
        for k in rows
        if rows[k]
    }


def geometry_lines(path):
    """The `v`, `vt`, `vn` and `f` lines of an OBJ, in order."""
    keep = ("v ", "vt ", "vn ", "f ")
    return [line for line in path.read_text().splitlines() if line.startswith(keep)]


def assert_same_bits(got, want):
    assert set(got) == set(want)
    for name, array in want.items():
        assert got[name].dtype == array.dtype, name
        assert got[name].shape == array.shape, name
        assert got[name].tobytes() == array.tobytes(), name


@pytest.mark.parametrize("name", OBJ_FIXTURES)
def test_obj_vt_and_vn_read_as_pool_and_index(name):
    path = fixture(f"io/{name}")
    m = chimesh.read(path)
    want = parse_obj(path)
    assert want, f"{name} has no vt or vn"
    corners = len(m.face_indices)
    expected = set(want) | {f"{k}_index" for k in want}
    assert set(m.corner_attributes) == expected
    for key, (rows, index) in want.items():
        pool = m.corner_attributes[key]
        assert pool.dtype == np.float64 and pool.ndim == 2
        assert np.array_equal(pool[:, : rows.shape[1]], rows)
        got = m.corner_attributes[f"{key}_index"]
        assert got.dtype == np.int64 and got.shape == (corners,)
        assert np.array_equal(got, index)


@pytest.mark.parametrize("name", OBJ_FIXTURES)
def test_obj_through_numpy_writes_the_same_vt_vn_and_faces(tmp_path, name):
    m = chimesh.read(fixture(f"io/{name}"))
    direct = tmp_path / "direct.obj"
    chimesh.write(m, direct)
    copy = chimesh.Mesh.from_arrays(
        m.vertices,
        m.faces,
        vertex_attributes=m.vertex_attributes,  # MeshLab's `v x y z r g b`
        face_attributes=m.face_attributes,
        corner_attributes=m.corner_attributes,
    )
    through = tmp_path / "numpy.obj"
    assert chimesh.write(copy, through) == []
    assert geometry_lines(through) == geometry_lines(direct)
    assert_same_bits(chimesh.read(through).corner_attributes, m.corner_attributes)
    assert not chimesh.diff(copy, m)


def test_meshlab_ply_texcoord_list_reads_as_a_pool_of_its_corners(tmp_path):
    path = tmp_path / "wedge.ply"
    path.write_text(MESHLAB_PLY)
    m = chimesh.read(path)
    uv = m.corner_attributes["texcoord"]
    assert uv.dtype == np.float32 and uv.shape == (6, 2)
    assert uv.tolist() == [[0, 0], [1, 0], [1, 1], [0.5, 0.5], [1, 1], [0, 1]]
    assert m.corner_attributes["texcoord_index"].tolist() == list(range(6))


@pytest.mark.parametrize("seam", [True, False])
def test_meshlab_ply_through_numpy_keeps_its_list_bit_exactly(tmp_path, seam):
    text = MESHLAB_PLY if seam else MESHLAB_PLY.replace("0.5 0.5 1 1", "0 0 1 1")
    (tmp_path / "wedge.ply").write_text(text)
    m = chimesh.read(tmp_path / "wedge.ply")
    copy = chimesh.Mesh.from_arrays(m.vertices, m.faces, corner_attributes=m.corner_attributes)
    assert chimesh.write(copy, tmp_path / "back.ply") == []
    back = chimesh.read(tmp_path / "back.ply")
    # Still a face list (not per-vertex u v, though the corners agree
    # without the seam), with its float32 values.
    assert not any(k in back.vertex_attributes for k in ("u", "texture_u", "s"))
    assert_same_bits(back.corner_attributes, m.corner_attributes)
    # And the OBJ of it has the corners' `vt`.
    chimesh.write(copy, tmp_path / "wedge.obj")
    obj = parse_obj(tmp_path / "wedge.obj")
    assert np.array_equal(obj["texcoord"][0], m.corner_attributes["texcoord"])
    assert obj["texcoord"][1].tolist() == list(range(6))


def test_a_uv_seam_written_as_ply_reads_back_as_the_same_corner_values(tmp_path):
    obj = chimesh.read(fixture("io/partial-uvs-seam.obj"))
    chimesh.write(obj, tmp_path / "seam.ply")
    ply = chimesh.read(tmp_path / "seam.ply")
    pool, index = obj.corner_attributes["texcoord"], obj.corner_attributes["texcoord_index"]
    got = ply.corner_attributes["texcoord"][ply.corner_attributes["texcoord_index"]]
    has = index >= 0
    # PLY's list gives every face one (0 0 where a corner had no `vt`).
    assert np.array_equal(got[has], pool[index[has]].astype(got.dtype))
    assert np.all(got[~has] == 0)


def test_a_pool_with_unused_rows_and_gaps_survives_obj(tmp_path):
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float64)
    faces = [[0, 1, 2], [0, 2, 3]]
    uvw = np.array([[0.1, 0.2, 0.0], [0.3, 0.4, 0.5], [np.pi, -0.0, 1e-300], [7, 8, 9]])
    index = np.array([2, 0, -1, 1, 1, 0])
    m = chimesh.Mesh.from_arrays(
        v, faces, corner_attributes={"texcoord": uvw, "texcoord_index": index}
    )
    assert m.corner_attributes["texcoord"].tobytes() == uvw.tobytes()
    assert m.corner_attributes["texcoord_index"].tolist() == index.tolist()
    assert chimesh.write(m, tmp_path / "m.obj") == []
    assert_same_bits(chimesh.read(tmp_path / "m.obj").corner_attributes, m.corner_attributes)


def test_other_corner_pools_become_face_lists(tmp_path):
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float64)
    faces = [[0, 1, 2], [0, 2, 3]]
    weight = np.array([[5], [6], [7]], dtype=np.int16)
    m = chimesh.Mesh.from_arrays(
        v,
        faces,
        corner_attributes={"weight": weight, "weight_index": np.array([-1, -1, -1, 2, 0, 1])},
    )
    assert chimesh.write(m, tmp_path / "w.ply") == []
    back = chimesh.read(tmp_path / "w.ply").corner_attributes
    # The first face has an empty list; the second its three values in order.
    assert back["weight"].dtype == np.int16 and back["weight"].tolist() == [[7], [5], [6]]
    assert back["weight_index"].tolist() == [-1, -1, -1, 0, 1, 2]


POOL = np.zeros((2, 2))


@pytest.mark.parametrize(
    "corner, message",
    [
        ({"texcoord": POOL, "texcoord_index": np.array([0, 1, 2])}, "row 2 of a pool of 2"),
        ({"texcoord": POOL, "texcoord_index": np.array([0, 1])}, "expected 3 values"),
        ({"texcoord": POOL, "texcoord_index": np.zeros(3)}, "1-D integer array"),
        ({"texcoord": POOL, "texcoord_index": np.zeros((3, 2), int)}, "rows of 2"),
        ({"weight": np.zeros(2), "weight_index": np.array([0, -1, 1])}, "face 0 has corners"),
        ({"texcoord": POOL}, "expected 3 rows, one per face corner"),
    ],
)
def test_bad_corner_arrays_are_refused_with_what_was_expected(corner, message):
    v = np.eye(3)
    with pytest.raises(chimesh.Error, match=message):
        chimesh.Mesh.from_arrays(v, [[0, 1, 2]], corner_attributes=corner)
