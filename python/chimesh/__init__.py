"""chimesh: a half-edge topology engine with file interchange, from Python.

Read PLY, OBJ, OFF and STL files (gzipped or not) faithfully — non-orientable
and non-manifold meshes included — ask for their topology (exact homology over
Z with torsion), mesh planar domains with an advancing front, glue surfaces
by identification, write them back, and compare meshes through a canonical
text that does not depend on element order. Arrays are numpy arrays; the work
runs in Rust with the GIL released.

    >>> import chimesh
    >>> klein = chimesh.surface("klein", h=0.1)
    >>> chimesh.info(klein)["homology_z"]
    ['Z', 'Z + Z/2', '0']

Errors: `chimesh.Error` (a `ValueError`) for anything chimesh refuses, with the
message the `chimesh` command line prints (file and line or byte); files the
operating system refuses raise the `OSError` subclass of their kind
(`FileNotFoundError`, `PermissionError`, …).
"""

import json
import os

import numpy as np

from . import _chimesh
from ._chimesh import Error

__all__ = [
    "Diff",
    "Error",
    "Mesh",
    "canon",
    "diff",
    "info",
    "mesh",
    "read",
    "surface",
    "write",
]

# The seven kinds glued from the unit square; anything else `surface` takes
# (genus-G, crosscaps-K, connected-sum, words, boundary circles) is a word.
KINDS = ("disk", "cylinder", "mobius", "torus", "klein", "rp2", "sphere")

# PLY's scalar types, the dtypes an attribute keeps.
_DTYPES = tuple(
    np.dtype(t)
    for t in ("int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64")
)


def _frozen(array):
    """`array`, read-only: a Mesh is immutable (from_arrays makes a new one)."""
    array.flags.writeable = False
    return array


class Mesh:
    """A polygon mesh: positions, faces, and the attributes its file held.

    Immutable: the arrays it gives are read-only; `Mesh.from_arrays` builds a
    changed copy. Made by `read`, `surface`, `mesh`, `from_arrays` and
    `from_trimesh`.
    """

    __slots__ = ("_core", "_cache")

    def __init__(self, core):
        if not isinstance(core, _chimesh.Core):
            raise TypeError(
                "Mesh() is made by chimesh.read, surface, mesh or Mesh.from_arrays"
            )
        self._core = core
        self._cache = {}

    def _cached(self, key, make):
        if key not in self._cache:
            self._cache[key] = make()
        return self._cache[key]

    @property
    def n_vertices(self):
        return self._core.n_vertices

    @property
    def n_faces(self):
        return self._core.n_faces

    @property
    def vertices(self):
        """The positions, a float64 array of shape (n, 3)."""
        return self._cached("vertices", lambda: _frozen(self._core.vertices()))

    def _face_parts(self):
        return self._cached(
            "faces_flat", lambda: tuple(_frozen(a) for a in self._core.faces())
        )

    @property
    def face_offsets(self):
        """int64, length F + 1: face i is face_indices[face_offsets[i]:face_offsets[i + 1]]."""
        return self._face_parts()[0]

    @property
    def face_indices(self):
        """Every face's vertex indices, int64, one run per face."""
        return self._face_parts()[1]

    @property
    def is_triangles(self):
        """Whether every face has three corners (so `faces` is an (F, 3) array)."""
        return bool(np.all(np.diff(self.face_offsets) == 3))

    @property
    def faces(self):
        """An int64 array of shape (F, 3) for a triangle mesh, else a list
        of int64 arrays, one per face."""

        def make():
            offsets, indices = self._face_parts()
            if self.is_triangles:
                return _frozen(indices.reshape(-1, 3))
            return np.split(indices, offsets[1:-1])

        return self._cached("faces", make)

    def _attributes(self):
        def make():
            vertex, face, corner, elements = self._core.attributes()
            frozen = lambda d: {k: _frozen(v) for k, v in d.items()}
            return (frozen(vertex), frozen(face), frozen(corner),
                    {name: frozen(p) for name, p in elements.items()})

        return self._cached("attributes", make)

    @property
    def vertex_attributes(self):
        """Per-vertex properties (PLY names: `red`, `nx`, `marker`, …), each
        a 1-D array of its declared type."""
        return self._attributes()[0]

    @property
    def face_attributes(self):
        """Per-face properties (`region`, colours, …), each a 1-D array."""
        return self._attributes()[1]

    @property
    def corner_attributes(self):
        """Per-corner properties as a pool and its index: `name`, an (P, k)
        array of the file's dtype (OBJ's `vt`/`vn` lines in file order;
        a PLY face list such as MeshLab's `texcoord`: its corners' values in
        face order), and `name_index`, int64 (C,): each face corner's pool
        row in `face_indices` order, -1 for a corner without a value.
        `pool[index]` gives one row per corner; `from_arrays` takes the
        same pairs back, bit for bit."""
        return self._attributes()[2]

    @property
    def elements(self):
        """Other elements of the file (PLY's `edge`; a meshed domain's
        segments), each a dict of its properties' arrays."""
        return self._attributes()[3]

    @property
    def warnings(self):
        """What the reader read past (one message per kind of quirk), or
        what the mesher repaired in its input."""
        return list(self._core.warnings)

    def __repr__(self):
        return f"<chimesh.Mesh: {self.n_vertices} vertices, {self.n_faces} faces>"

    @classmethod
    def from_arrays(
        cls,
        vertices,
        faces,
        *,
        vertex_attributes=None,
        face_attributes=None,
        corner_attributes=None,
        **attributes,
    ):
        """A mesh of `vertices` (n, 3) and `faces` ((F, k) int array, or a
        list of index sequences for polygons of mixed sizes).

        Attributes are 1-D numpy arrays of PLY's types (int8 … float64;
        int64 and bool are narrowed when their values fit). Keyword
        attributes go to the vertices when they have n rows, else to the
        faces when they have F; the dicts say it explicitly.

        Corner attributes are the pairs `corner_attributes` gives: a pool
        `name` (P, k) with `name_index` (C,) integers, -1 for a corner
        without a value (`texcoord` and `normal` stay a pool, as OBJ's
        `vt`/`vn`; any other name becomes a PLY face list, so each face has
        values on all its corners or on none), or an array alone with one
        row per face corner, optionally several columns.
        """
        vertices = np.ascontiguousarray(vertices, dtype=np.float64)
        if vertices.ndim != 2 or vertices.shape[1:] != (3,):
            if not (vertices.size == 0):
                raise Error(f"vertices: expected an (n, 3) array, got shape {vertices.shape}")
            vertices = vertices.reshape(0, 3)
        offsets, indices = _flat_faces(faces)
        per = {"vertex": dict(vertex_attributes or {}), "face": dict(face_attributes or {})}
        corner = dict(corner_attributes or {})
        n_faces = len(offsets) - 1
        for name, values in attributes.items():
            rows = len(values)
            if rows == len(vertices) and rows == n_faces:
                raise Error(
                    f"attribute `{name}` has {rows} rows, as many as vertices and faces: "
                    "pass it in vertex_attributes= or face_attributes="
                )
            if rows == len(vertices):
                per["vertex"][name] = values
            elif rows == n_faces:
                per["face"][name] = values
            else:
                raise Error(
                    f"attribute `{name}` has {rows} rows; expected {len(vertices)} (vertices) "
                    f"or {n_faces} (faces)"
                )
        core = _chimesh.from_arrays(
            vertices,
            offsets,
            indices,
            {k: _column(k, v) for k, v in per["vertex"].items()},
            {k: _column(k, v) for k, v in per["face"].items()},
            {k: _column(k, v) for k, v in corner.items()},
        )
        return cls(core)

    def to_trimesh(self, **kwargs):
        """A `trimesh.Trimesh` of this triangle mesh (process=False: vertices
        and faces as they are). trimesh is imported here, never before."""
        import trimesh

        if not self.is_triangles:
            raise Error("to_trimesh: trimesh holds triangles; this mesh has other polygons")
        kwargs.setdefault("process", False)
        return trimesh.Trimesh(
            vertices=np.array(self.vertices), faces=np.array(self.faces), **kwargs
        )

    @classmethod
    def from_trimesh(cls, m):
        """A mesh of a `trimesh.Trimesh`'s vertices and faces."""
        return cls.from_arrays(np.asarray(m.vertices), np.asarray(m.faces))

    def to_simplex_tree(self):
        """A `gudhi.SimplexTree` of the faces (triangles; a polygon is fanned
        from its first corner) and every vertex. Gudhi is imported here."""
        import gudhi

        tree = gudhi.SimplexTree()
        for v in range(self.n_vertices):
            tree.insert([v])
        offsets, indices = self._face_parts()
        if self.is_triangles:
            tree.insert_batch(indices.reshape(-1, 3).T, np.zeros(self.n_faces))
            return tree
        for i in range(self.n_faces):
            face = indices[offsets[i] : offsets[i + 1]]
            for j in range(1, len(face) - 1):
                tree.insert([face[0], face[j], face[j + 1]])
        return tree


def _flat_faces(faces):
    """(offsets, indices) int64 arrays of an (F, k) array or a list of faces."""
    if isinstance(faces, np.ndarray) and faces.ndim == 2:
        f, k = faces.shape
        offsets = np.arange(0, (f + 1) * k, k, dtype=np.int64)
        return offsets, np.ascontiguousarray(faces, dtype=np.int64).reshape(-1)
    faces = [np.asarray(face, dtype=np.int64).reshape(-1) for face in faces]
    sizes = np.array([len(face) for face in faces], dtype=np.int64)
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    indices = np.concatenate(faces) if faces else np.zeros(0, dtype=np.int64)
    return offsets, indices


def _column(name, values):
    """`values` as a contiguous array of one of PLY's types."""
    a = np.asarray(values)
    if a.dtype == np.bool_:
        a = a.astype(np.uint8)
    if a.dtype.kind in "iu" and a.dtype not in _DTYPES:
        for t in ("int32", "uint32"):
            info = np.iinfo(t)
            if a.size == 0 or (a.min() >= info.min and a.max() <= info.max):
                a = a.astype(t)
                break
        else:
            raise Error(f"attribute `{name}`: its values do not fit in PLY's 32-bit integers")
    return np.ascontiguousarray(a)


def read(path, strict=False, *, weld=True, mmap=False):
    """Reads a PLY, OBJ, OFF or STL file (gzipped or not; the format from the
    extension, else from the bytes), as `chimesh info` does: quirks it reads
    past are `Mesh.warnings`; `strict=True` refuses them. `weld=False` keeps
    an STL's triangle soup. `mmap=True` maps the file instead of reading it
    (faster for large binary files; the file must not change meanwhile)."""
    return Mesh(_chimesh.read(os.fspath(path), strict, weld, mmap))


def write(mesh, path):
    """Writes `mesh` to `path` atomically, in the format its extension names
    (.ply binary, .obj, .off, .stl; .gz after it compresses). Returns what the
    format could not carry (attributes it has no place for), as messages."""
    dropped, _converted = mesh._core.write(os.fspath(path))
    return dropped


def info(mesh, generators=False, shortest=False):
    """`chimesh info --json`'s object as a dict: counts, defects, components,
    boundary, orientability, genus, the surface's name, Betti numbers over
    Z/2, Q and Z/3, homology over Z with torsion, mesh diameter and the read's
    warnings; `generators=True` adds the homology generators
    (`chimesh info --generators`), and `shortest=True` with it makes the Z/2
    basis a shortest one (`--shortest`)."""
    return json.loads(mesh._core.info(generators, shortest))


def canon(mesh, precision=None):
    """`chimesh canon`'s text: the same whatever order the vertices and
    faces are in (vertices sorted at `precision` significant digits)."""
    if precision is None:
        return mesh._core.canon()
    return mesh._core.canon(precision)


def surface(kind=None, *operands, h=_chimesh.DEFAULT_H, flat=False, word=None, boundary=0):
    """A surface glued by identification, as `chimesh surface` builds it.

    `kind`: disk, cylinder, mobius, torus, klein, rp2, sphere (the unit
    square meshed at `h` and glued; embedded in R³ unless `flat`), genus-G,
    crosscaps-K, or "connected-sum" with two `operands` (kinds, presets or
    words); or `word=` a polygon word ("abAB", "a b a^-1 b^-1", "aaa").
    `boundary` cuts that many circles out (glued from the word)."""
    if word is None and kind in KINDS and not operands and boundary == 0:
        return Mesh(_chimesh.surface_kind(kind, float(h), bool(flat)))
    return Mesh(_chimesh.surface_word(kind, list(operands), word, int(boundary), float(h)))


def mesh(
    domain="square",
    h=0.05,
    *,
    smooth=0,
    min_angle=_chimesh.MIN_ANGLE,
    grade=_chimesh.GRADE,
    max_area=None,
    convex_hull=False,
    strict=False,
    cleanup=True,
    size=None,
    max_memory=None,
):
    """The advancing-front triangulation of `domain`, as `chimesh mesh`
    makes it (through its planar-straight-line-graph route).

    `domain`: a built-in name (square, lshape, annulus, key), a Triangle
    `.poly` or `.node` path, or a dict shaped like the `triangle` package's
    input: `vertices` (n, 2), and optionally `segments` (s, 2), `holes`
    (k, 2), `regions` (r, 4: x, y, attribute, max area), `vertex_markers`,
    `segment_markers`, `vertex_attributes`. The mesh carries Triangle's
    output: `vertex_attributes["marker"]`, `face_attributes["region"]` (the
    regional attribute, with regions) and `elements["edge"]` (the
    segments: vertex1, vertex2, marker). Options are `chimesh mesh`'s
    (`size` a background .node/.ele; `max_memory` bytes, default what the
    machine has available)."""
    if isinstance(domain, dict):
        domain = _pslg_dict(domain)
    else:
        domain = os.fspath(domain)
    options = {
        "smooth": int(smooth),
        "min_angle": float(min_angle),
        "grade": float(grade),
        "max_area": None if max_area is None else float(max_area),
        "convex_hull": bool(convex_hull),
        "strict": bool(strict),
        "cleanup": bool(cleanup),
        "size": None if size is None else os.fspath(size),
        "max_memory": None if max_memory is None else int(max_memory),
    }
    return Mesh(_chimesh.mesh(domain, float(h), options))


# Each key of a triangle-style dict: its dtype and the width of its rows.
_PSLG_KEYS = {
    "vertices": (np.float64, 2),
    "segments": (np.int64, 2),
    "holes": (np.float64, 2),
    "regions": (np.float64, 4),
    "vertex_markers": (np.int64, 1),
    "segment_markers": (np.int64, 1),
    "vertex_attributes": (np.float64, None),
}


def _pslg_dict(domain):
    unknown = sorted(set(domain) - set(_PSLG_KEYS))
    if unknown:
        raise Error(f"domain: unknown keys {unknown}; expected some of {sorted(_PSLG_KEYS)}")
    if "vertices" not in domain:
        raise Error("domain: a dict needs `vertices`, an (n, 2) array")
    out = {}
    for key, (dtype, width) in _PSLG_KEYS.items():
        if key not in domain:
            continue
        a = np.asarray(domain[key], dtype=dtype)
        if width is not None and a.size and (a.ndim > 2 or a.reshape(len(a), -1).shape[1] != width):
            raise Error(f"domain: `{key}` must have rows of {width} values, got shape {a.shape}")
        if key == "vertex_attributes" and a.ndim == 1:
            a = a.reshape(-1, 1)
        out[key] = np.ascontiguousarray(a.reshape(-1))
    n = len(out["vertices"]) // 2
    for key, rows in (("vertex_markers", n), ("vertex_attributes", n)):
        if key in out and out[key].size and out[key].size % rows:
            raise Error(f"domain: `{key}` needs one row per vertex ({n})")
    return out


class Diff:
    """`chimesh diff`'s verdict: falsy when the meshes are the same, and
    `differences` listing what differs (the report's dict is `report`)."""

    __slots__ = ("report", "differences")

    def __init__(self, report):
        self.report = report
        self.differences = _differences(report)

    @property
    def same(self):
        return self.report["same"]

    def __bool__(self):
        return not self.same

    def __str__(self):
        if self.same:
            r = self.report
            return f"same mesh: {r['vertices'][0]} vertices, {r['faces'][0]} faces"
        return "\n".join(self.differences)

    def __repr__(self):
        return f"<chimesh.Diff: {'same' if self.same else f'{len(self.differences)} differences'}>"


def _differences(r):
    out = []
    if r["vertices"][0] != r["vertices"][1] or r["faces"][0] != r["faces"][1]:
        out.append(
            f"counts differ: A has {r['vertices'][0]} vertices and {r['faces'][0]} faces, "
            f"B has {r['vertices'][1]} and {r['faces'][1]}"
        )
    for side, n, listed in (
        ("A", r["unmatched_vertices"][0], r["unmatched_vertices_a"]),
        ("B", r["unmatched_vertices"][1], r["unmatched_vertices_b"]),
    ):
        if n:
            out.append(f"{n} vertices of {side} have no match")
            out += [f"  {side} vertex {v['index']} at {tuple(v['position'])}" for v in listed]
    for label, n, listed in (
        ("faces only in A (A's canonical vertex numbers)", r["faces_only_in_a_count"], r["faces_only_in_a"]),
        ("faces only in B (B's canonical vertex numbers)", r["faces_only_in_b_count"], r["faces_only_in_b"]),
        ("faces of A flipped in B", r["flipped_faces_count"], r["flipped_faces"]),
    ):
        if n:
            out.append(f"{n} {label}")
            out += ["  " + " ".join(map(str, f)) for f in listed]
    out += [f"only in A: {p}" for p in r["properties_only_in_a"]]
    out += [f"only in B: {p}" for p in r["properties_only_in_b"]]
    out += list(r["property_differences"])
    return out


def diff(a, b, tol=None):
    """Whether `a` and `b` hold the same mesh whatever their element order
    (`chimesh diff`): vertices match within `tol` (None or 0: bit-equal),
    faces as vertex cycles, attributes by meaning. Falsy when equal."""
    report = _chimesh.diff(a._core, b._core, 0.0 if tol is None else float(tol))
    return Diff(json.loads(report))
