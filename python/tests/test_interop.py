"""trimesh in and out, lazily imported; the README's example runs."""

import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

import chimesh
from conftest import ROOT


def test_chimesh_imports_neither_trimesh_nor_gudhi():
    code = "import sys, chimesh; chimesh.surface('torus', h=0.25); print('trimesh' in sys.modules, 'gudhi' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]


def test_trimesh_round_trip_and_euler_number():
    trimesh = pytest.importorskip("trimesh")
    m = chimesh.surface("torus", h=0.2)
    t = m.to_trimesh()
    assert isinstance(t, trimesh.Trimesh)
    assert t.euler_number == chimesh.info(m)["euler_characteristic"]
    back = chimesh.Mesh.from_trimesh(t)
    assert back.vertices.tobytes() == m.vertices.tobytes()
    assert np.array_equal(back.faces, m.faces)


def test_the_readme_python_example_runs(tmp_path, monkeypatch):
    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## Python"):]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert blocks, "the README's Python section has a ```python block"
    monkeypatch.chdir(ROOT)
    exec(compile(blocks[0].replace("out.ply", str(tmp_path / "out.ply")), "README.md", "exec"), {})
