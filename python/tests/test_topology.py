"""The topology of every surface `chimesh surface` builds, against Gudhi's
Betti numbers of the same triangles."""

import numpy as np
import pytest

import chimesh

gudhi = pytest.importorskip("gudhi")

# (arguments of chimesh.surface, χ, H over Z)
SURFACES = [
    (("disk",), 1, ["Z", "0", "0"]),
    (("cylinder",), 0, ["Z", "Z", "0"]),
    (("mobius",), 0, ["Z", "Z", "0"]),
    (("torus",), 0, ["Z", "Z^2", "Z"]),
    (("klein",), 0, ["Z", "Z + Z/2", "0"]),
    (("rp2",), 1, ["Z", "Z/2", "0"]),
    (("sphere",), 2, ["Z", "0", "Z"]),
    (("genus-2",), -2, ["Z", "Z^4", "Z"]),
    (("crosscaps-3",), -1, ["Z", "Z^2 + Z/2", "0"]),
    (("connected-sum", "torus", "rp2"), -1, ["Z", "Z^2 + Z/2", "0"]),
]


def gudhi_betti(m, field):
    tree = m.to_simplex_tree()
    tree.compute_persistence(homology_coeff_field=field, persistence_dim_max=True)
    betti = tree.betti_numbers()
    return (betti + [0, 0, 0])[:3]


@pytest.mark.parametrize("args,chi,homology", SURFACES, ids=lambda a: " ".join(a) if isinstance(a, tuple) else None)
def test_surface_homology_matches_gudhi(args, chi, homology):
    m = chimesh.surface(*args, h=0.2)
    report = chimesh.info(m)
    assert report["euler_characteristic"] == chi
    assert report["homology_z"] == homology
    assert gudhi_betti(m, 2) == report["betti_z2"]
    assert gudhi_betti(m, 3) == report["betti_z3"]
    assert gudhi_betti(m, 11) == report["betti_q"]


def test_words_and_boundary_circles():
    torus = chimesh.surface(word="abAB", h=0.2)
    assert chimesh.info(torus)["surface"] == ["torus"]
    holed = chimesh.surface("torus", h=0.2, boundary=1)
    r = chimesh.info(holed)
    assert r["boundary_loops"] == 1 and r["euler_characteristic"] == -1
    assert gudhi_betti(holed, 2) == r["betti_z2"]


def test_flat_keeps_the_square():
    m = chimesh.surface("klein", h=0.25, flat=True)
    assert np.all(m.vertices[:, 2] == 0)


def test_generators_are_listed_when_asked():
    r = chimesh.info(chimesh.surface("torus", h=0.25), generators=True)
    assert len(r["generators"]["z2"]) == 2
    assert "generators" not in chimesh.info(chimesh.surface("torus", h=0.25))
