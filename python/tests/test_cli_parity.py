"""What Python says is what the `chimesh` binary says: the info object, the
canonical text, the diff verdict and the error messages."""

import json
import pathlib

import numpy as np
import pytest

import chimesh
from conftest import ROOT, fixture

HERE = pathlib.Path(__file__).parent

FILES = ["topology/torus.ply", "topology/klein.ply", "io/quirk-unknown-statements.obj",
         "topology/defect-book.obj", "io/cube-quads-colors.ply"]


def rel(path):
    return str(pathlib.Path(path).relative_to(ROOT))


def test_info_keys_are_the_committed_list():
    keys = (HERE / "info_keys.txt").read_text().split()
    assert list(chimesh.info(chimesh.read(fixture("topology/torus.ply")))) == keys


@pytest.mark.parametrize("name", FILES)
def test_info_is_the_cli_object(cli, name, monkeypatch):
    monkeypatch.chdir(ROOT)  # the same file name in both reports' warnings
    ours = chimesh.info(chimesh.read(rel(fixture(name))))
    theirs = cli.json("info", "--json", rel(fixture(name)))
    assert list(ours) == list(theirs)
    assert ours == theirs


def test_info_with_generators_is_the_cli_object(cli):
    name = rel(fixture("topology/klein.ply"))
    ours = chimesh.info(chimesh.read(fixture("topology/klein.ply")), generators=True)
    theirs = cli.json("info", "--json", "--generators", name)
    for r in (ours, theirs):
        r.pop("warnings")
    assert ours == theirs


def test_info_with_shortest_generators_is_the_cli_object(cli):
    name = rel(fixture("topology/torus.ply"))
    ours = chimesh.info(chimesh.read(fixture("topology/torus.ply")), generators=True, shortest=True)
    theirs = cli.json("info", "--json", "--generators", "--shortest", name)
    for r in (ours, theirs):
        r.pop("warnings")
    assert ours["generators"]["method"] == "shortest"
    assert ours == theirs


def test_shortest_needs_generators():
    with pytest.raises(chimesh.Error, match="shortest=True needs generators=True"):
        chimesh.info(chimesh.surface("torus", h=0.25), shortest=True)


def test_info_of_a_large_triangle_file_is_the_cli_object(cli, tmp_path):
    # Large enough to be mapped, triangles: the fast report on both sides,
    # and the half-edge mesh's report where the library is asked for it.
    m = chimesh.surface("klein", h=0.02)
    path = tmp_path / "klein.ply"
    chimesh.write(m, path)
    ours = chimesh.info(chimesh.read(path, mmap=True))
    theirs = cli.json("info", "--json", path)
    assert ours == theirs
    assert ours["homology_z"] == ["Z", "Z + Z/2", "0"]


@pytest.mark.parametrize("name", FILES)
def test_canon_is_the_cli_text(cli, name):
    assert chimesh.canon(chimesh.read(fixture(name))) == cli("canon", fixture(name)).stdout


def test_diff_ignores_order_and_lists_what_moved(tmp_path):
    m = chimesh.surface("torus", h=0.25)
    perm = np.random.default_rng(3).permutation(m.n_vertices)
    inverse = np.argsort(perm)
    shuffled = chimesh.Mesh.from_arrays(m.vertices[perm], inverse[m.faces][::-1])
    verdict = chimesh.diff(m, shuffled)
    assert not verdict and verdict.same and verdict.differences == []
    assert chimesh.canon(m) == chimesh.canon(shuffled)
    moved = m.vertices.copy()
    moved[0, 0] += 1e-9
    other = chimesh.Mesh.from_arrays(moved, m.faces)
    verdict = chimesh.diff(m, other)
    assert verdict and "1 vertices of A have no match" in verdict.differences
    assert not chimesh.diff(m, other, tol=1e-6)


def test_diff_verdict_is_the_clis(cli, tmp_path):
    a = chimesh.surface("torus", h=0.25)
    b = chimesh.surface("klein", h=0.25)
    chimesh.write(a, tmp_path / "a.ply")
    chimesh.write(b, tmp_path / "b.ply")
    theirs = json.loads(cli("diff", "--json", tmp_path / "a.ply", tmp_path / "b.ply", check=False).stdout)
    ours = chimesh.diff(chimesh.read(tmp_path / "a.ply"), chimesh.read(tmp_path / "b.ply"))
    theirs.pop("warnings")
    assert ours.report == theirs and bool(ours)


def cli_message(cli, *args):
    done = cli(*args, check=False)
    assert done.returncode == 2
    first = done.stderr.splitlines()[0]
    assert first.startswith("chimesh: ")
    return first[len("chimesh: "):]


@pytest.mark.parametrize("name", ["io/err-ascii-bad-number.ply", "io/err-zero-index.obj",
                                  "io/err-truncated-binary-body.ply", "io/index-out-of-range.ply",
                                  "io/err-stl-truncated-binary.stl"])
def test_file_errors_are_chimesh_errors_with_the_cli_message(cli, name, monkeypatch):
    monkeypatch.chdir(ROOT)
    with pytest.raises(chimesh.Error) as e:
        chimesh.read(rel(fixture(name)))
    assert isinstance(e.value, ValueError)
    assert str(e.value) == cli_message(cli, "info", rel(fixture(name)))


def test_a_bad_number_names_file_line_and_property():
    path = fixture("io/err-ascii-bad-number.ply")
    with pytest.raises(chimesh.Error) as e:
        chimesh.read(path)
    assert str(e.value) == (
        f"{path}: line 12: expected a number (float) for property `y` of vertex 2 (of 8), found `one 0`"
    )


def test_a_missing_file_is_file_not_found(cli, tmp_path):
    path = tmp_path / "missing.ply"
    with pytest.raises(FileNotFoundError) as e:
        chimesh.read(path)
    assert str(e.value) == f"{path}: cannot read: No such file or directory (os error 2)"
    assert str(e.value) == cli_message(cli, "info", path)


def test_strict_refuses_a_quirk_with_the_cli_message(cli, monkeypatch):
    monkeypatch.chdir(ROOT)
    name = rel(fixture("io/quirk-unknown-statements.obj"))
    lenient = chimesh.read(name)
    assert lenient.warnings == [
        f"{name}: line 4: skipped 5 unknown statements (`t`, `vw`, `$`)"
    ]
    with pytest.raises(chimesh.Error) as e:
        chimesh.read(name, strict=True)
    assert str(e.value) == cli_message(cli, "info", "--strict", name)


def test_requests_chimesh_refuses_are_errors(tmp_path):
    m = chimesh.surface("torus", h=0.25)
    with pytest.raises(chimesh.Error, match="cannot tell the format from the name"):
        chimesh.write(m, tmp_path / "t.xyz")
    with pytest.raises(chimesh.Error):
        chimesh.surface("doughnut")
    with pytest.raises(chimesh.Error):
        chimesh.surface("torus", h=-1)
    with pytest.raises(chimesh.Error, match="connected-sum takes two surfaces"):
        chimesh.surface("connected-sum", "torus")
    with pytest.raises(chimesh.Error, match="out of range|vertex"):
        chimesh.Mesh.from_arrays(np.zeros((3, 3)), [[0, 1, 7]])
    with pytest.raises(FileNotFoundError, match="cannot write"):
        chimesh.write(m, tmp_path / "no-such-dir" / "t.ply")
