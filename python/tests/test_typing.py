"""The installed package ships type stubs that match it, and says what a
mesh holds when printed."""

import ast
import inspect
import pathlib

import chimesh

PACKAGE = pathlib.Path(chimesh.__file__).parent


def stub_tree():
    return ast.parse((PACKAGE / "__init__.pyi").read_text())


def test_the_stubs_are_installed_and_marked():
    assert (PACKAGE / "py.typed").exists()
    assert (PACKAGE / "__init__.pyi").exists()


def test_every_public_function_has_a_stub_with_its_parameters():
    stubs = {n.name: n for n in stub_tree().body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    for name in chimesh.__all__:
        assert name in stubs, f"{name} has no stub"
        runtime = getattr(chimesh, name)
        if inspect.isfunction(runtime):
            a = stubs[name].args
            stubbed = [p.arg for p in a.posonlyargs + a.args]
            stubbed += [a.vararg.arg] if a.vararg else []
            stubbed += [p.arg for p in a.kwonlyargs]
            params = inspect.signature(runtime).parameters.values()
            real = [p.name for p in params if p.kind is not inspect.Parameter.VAR_KEYWORD]
            assert stubbed == real, name


def test_mesh_stub_lists_the_public_members():
    mesh = next(n for n in stub_tree().body if isinstance(n, ast.ClassDef) and n.name == "Mesh")
    stubbed = {n.name for n in mesh.body if isinstance(n, ast.FunctionDef)}
    public = {n for n in dir(chimesh.Mesh) if not n.startswith("_")}
    assert public <= stubbed, public - stubbed


def test_repr_says_the_counts():
    m = chimesh.surface("torus", h=0.25)
    assert repr(m) == f"<chimesh.Mesh: {m.n_vertices} vertices, {m.n_faces} faces>"
    assert m.n_vertices > 0 and m.n_faces > 0
