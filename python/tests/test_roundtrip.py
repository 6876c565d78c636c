"""Meshes through numpy and back through each format, bit for bit."""

import numpy as np
import pytest

import chimesh
from conftest import fixture


def torus():
    return chimesh.surface("torus", h=0.125)


@pytest.mark.parametrize("ext", ["ply", "obj", "off", "ply.gz"])
def test_positions_and_faces_survive_every_format_bit_exactly(tmp_path, ext):
    m = torus()
    path = tmp_path / f"t.{ext}"
    assert chimesh.write(m, path) == []
    back = chimesh.read(path)
    assert back.vertices.dtype == np.float64 and back.vertices.shape == (m.n_vertices, 3)
    assert back.vertices.tobytes() == m.vertices.tobytes()
    assert back.faces.shape == (m.n_faces, 3)
    assert np.array_equal(back.faces, m.faces)
    assert back.warnings == []


def test_stl_keeps_float32_positions_and_the_mesh(tmp_path):
    m = torus()
    m32 = chimesh.Mesh.from_arrays(m.vertices.astype(np.float32), m.faces)
    path = tmp_path / "t.stl"
    chimesh.write(m32, path)
    back = chimesh.read(path)
    # STL stores triangle corners, welded back by position: same mesh, its
    # own order, and each facet's normal as face properties.
    assert not chimesh.diff(chimesh.Mesh.from_arrays(back.vertices, back.faces), m32)
    assert list(back.face_attributes) == ["nx", "ny", "nz"]
    assert back.face_attributes["nx"].dtype == np.float32
    assert np.array_equal(np.sort(back.vertices, axis=0), np.sort(m32.vertices, axis=0))


def test_from_arrays_gives_back_its_arrays_and_polygons_as_lists():
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0.5, 0]], dtype=np.float64)
    faces = [[0, 1, 2, 3], [1, 4, 2]]
    m = chimesh.Mesh.from_arrays(v, faces)
    assert m.vertices.tobytes() == v.tobytes()
    assert not m.is_triangles
    assert [f.tolist() for f in m.faces] == faces
    assert m.face_offsets.tolist() == [0, 4, 7]
    with pytest.raises(ValueError):
        m.vertices[0, 0] = 5.0  # read-only: a Mesh is immutable


def test_attributes_keep_their_dtypes_through_binary_ply(tmp_path):
    m = torus()
    n, f = m.n_vertices, m.n_faces
    rng = np.random.default_rng(7)
    quality = rng.random(n).astype(np.float32)
    red = rng.integers(0, 256, n).astype(np.uint8)
    label = rng.integers(-5, 5, f).astype(np.int32)
    texcoord = rng.random((3 * f, 2)).astype(np.float32)
    a = chimesh.Mesh.from_arrays(
        m.vertices,
        m.faces,
        vertex_attributes={"quality": quality, "red": red},
        face_attributes={"label": label},
        corner_attributes={"texcoord": texcoord},
    )
    path = tmp_path / "a.ply"
    assert chimesh.write(a, path) == []
    b = chimesh.read(path)
    for got, want in [
        (b.vertex_attributes["quality"], quality),
        (b.vertex_attributes["red"], red),
        (b.face_attributes["label"], label),
        (b.corner_attributes["texcoord"], texcoord),
    ]:
        assert got.dtype == want.dtype and got.tobytes() == want.tobytes()
    # The list reads as a pool of the corners in order.
    assert np.array_equal(b.corner_attributes["texcoord_index"], np.arange(3 * f))
    assert not chimesh.diff(a, b)


def test_keyword_attributes_go_by_row_count_and_int64_is_narrowed():
    m = torus()
    a = chimesh.Mesh.from_arrays(
        m.vertices, m.faces, weight=np.arange(m.n_vertices), part=np.ones(m.n_faces, bool)
    )
    assert a.vertex_attributes["weight"].dtype == np.int32
    assert a.face_attributes["part"].dtype == np.uint8
    with pytest.raises(chimesh.Error, match="expected"):
        chimesh.Mesh.from_arrays(m.vertices, m.faces, odd=np.zeros(3))


def test_a_format_without_properties_names_what_it_dropped(tmp_path):
    m = torus()
    a = chimesh.Mesh.from_arrays(m.vertices, m.faces, weight=np.zeros(m.n_vertices, np.float32))
    dropped = chimesh.write(a, tmp_path / "a.obj")
    assert any("weight" in d for d in dropped), dropped


def test_file_attributes_read_as_ply_names(tmp_path):
    m = chimesh.read(fixture("io/cube-quads-colors.ply"))
    assert set(m.vertex_attributes) >= {"red", "green", "blue"}
    assert m.vertex_attributes["red"].dtype == np.uint8
    assert len(m.faces) == 6 and all(len(f) == 4 for f in m.faces)
