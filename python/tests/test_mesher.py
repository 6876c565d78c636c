"""chimesh.mesh against the `triangle` package on the same domains: every
triangle positively oriented, region areas summing to the domain's, the
regional attributes and markers carried."""

import numpy as np
import pytest

import chimesh
from conftest import fixture


def areas(vertices, faces):
    a, b, c = (vertices[faces[:, k], :2] for k in range(3))
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


# A 2×1 rectangle split at x = 1 into two regions (attributes 1 and 2),
# with a square hole of side 0.2 in the right one.
SPLIT = {
    "vertices": [[0, 0], [1, 0], [2, 0], [2, 1], [1, 1], [0, 1],
                 [1.4, 0.4], [1.6, 0.4], [1.6, 0.6], [1.4, 0.6]],
    "segments": [[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [5, 0], [1, 4],
                 [6, 7], [7, 8], [8, 9], [9, 6]],
    "segment_markers": [1, 1, 2, 3, 3, 4, 5, 6, 6, 6, 6],
    "holes": [[1.5, 0.5]],
    "regions": [[0.5, 0.5, 1, 0.005], [1.7, 0.5, 2, 0]],
}
REGION_AREAS = {1.0: 1.0, 2.0: 1.0 - 0.04}


def region_areas(vertices, faces, attribute):
    a = areas(vertices, faces)
    return {float(r): float(a[attribute == r].sum()) for r in np.unique(attribute)}


def test_the_split_rectangle_is_valid_and_its_regions_have_their_areas():
    m = chimesh.mesh(SPLIT, h=0.1)
    a = areas(m.vertices, m.faces)
    assert np.all(a > 0)
    assert a.sum() == pytest.approx(2.0 - 0.04, rel=1e-12)
    region = m.face_attributes["region"]
    got = region_areas(m.vertices, m.faces, region)
    assert got == pytest.approx(REGION_AREAS, rel=1e-12)
    assert a[region == 1].max() <= 0.005 * (1 + 1e-9)
    # Triangle's markers: the segments keep theirs, every vertex on the
    # boundary (outer or hole) has one, a vertex on no segment none.
    edges = m.elements["edge"]
    assert set(np.unique(edges["marker"])) == {1, 2, 3, 4, 5, 6}
    marker = m.vertex_attributes["marker"]
    boundary = np.unique(np.concatenate([edges["vertex1"], edges["vertex2"]])[
        np.tile(edges["marker"] != 5, 2)])
    assert np.all(marker[boundary] != 0)
    on_segment = np.zeros(m.n_vertices, bool)
    on_segment[edges["vertex1"]] = on_segment[edges["vertex2"]] = True
    assert np.all(marker[~on_segment] == 0)
    assert chimesh.info(m)["homology_z"] == ["Z", "Z", "0"]


def test_the_same_domain_as_triangle_has_the_same_regions():
    triangle = pytest.importorskip("triangle")
    ours = chimesh.mesh(SPLIT, h=0.1)
    d = {k: np.asarray(v, dtype=float if k in ("vertices", "holes", "regions") else np.int32)
         for k, v in SPLIT.items()}
    theirs = triangle.triangulate(d, "pqAa0.01")
    t_areas = areas(theirs["vertices"], theirs["triangles"])
    assert np.all(t_areas > 0)
    t_regions = region_areas(theirs["vertices"], theirs["triangles"],
                             theirs["triangle_attributes"][:, 0])
    o_regions = region_areas(ours.vertices, ours.faces, ours.face_attributes["region"])
    assert o_regions == pytest.approx(t_regions, rel=1e-12)
    # Both honour the area limits; the front aims for h, so it makes similar counts.
    assert 0.3 < ours.n_faces / len(theirs["triangles"]) < 3


def test_builtins_and_poly_files(tmp_path):
    square = chimesh.mesh("square", h=0.1)
    assert areas(square.vertices, square.faces).sum() == pytest.approx(1.0)
    poly = chimesh.mesh(fixture("front/regions.poly"), h=0.1)
    assert region_areas(poly.vertices, poly.faces, poly.face_attributes["region"]) == pytest.approx(
        {1.0: 1.0, 2.0: 1.0}
    )
    path = tmp_path / "regions.ply"
    assert chimesh.write(poly, path) == []
    back = chimesh.read(path)
    assert back.face_attributes["region"].tobytes() == poly.face_attributes["region"].tobytes()
    assert list(back.elements["edge"]) == ["vertex1", "vertex2", "marker"]


def test_repairs_are_warnings_and_strict_refuses_them():
    crossing = {"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]],
                "segments": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [1, 3]]}
    m = chimesh.mesh(crossing, h=0.2)
    assert any("cross" in w for w in m.warnings)
    with pytest.raises(chimesh.Error, match="cross"):
        chimesh.mesh(crossing, h=0.2, strict=True)


def test_bad_domains_are_errors():
    with pytest.raises(chimesh.Error, match="segment 0: vertex 9"):
        chimesh.mesh({"vertices": [[0, 0], [1, 0], [0, 1]], "segments": [[0, 9]]}, h=0.1)
    with pytest.raises(chimesh.Error, match="unknown keys"):
        chimesh.mesh({"vertices": [[0, 0]], "triangles": []}, h=0.1)
    with pytest.raises(chimesh.Error):
        chimesh.mesh("nowhere", h=0.1)
    with pytest.raises(chimesh.Error, match="grade"):
        chimesh.mesh("square", h=0.1, grade=0.5)


def test_options_reach_the_mesher():
    limited = chimesh.mesh("square", h=0.2, max_area=0.001)
    a = areas(limited.vertices, limited.faces)
    assert a.max() <= 0.001 and a.sum() == pytest.approx(1.0)
    assert limited.n_faces > chimesh.mesh("square", h=0.2).n_faces
    # A point set alone: its convex hull is meshed (Triangle's -c), a disk.
    points = {"vertices": np.random.default_rng(1).random((30, 2))}
    hull = chimesh.mesh(points, h=0.1, convex_hull=True)
    assert np.all(areas(hull.vertices, hull.faces) > 0)
    assert chimesh.info(hull)["surface"] == ["disk"]
    from_file = chimesh.mesh(fixture("front/points.node"), h=0.1)
    assert chimesh.info(from_file)["euler_characteristic"] == 1
