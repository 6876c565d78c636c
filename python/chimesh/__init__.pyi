# Type stubs for the chimesh package (PEP 561; `py.typed` marks them).
# The runtime is chimesh/__init__.py over the native chimesh._chimesh.

import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, "os.PathLike[str]"]
_Faces = Union[npt.ArrayLike, Sequence[Sequence[int]]]

KINDS: Tuple[str, ...]

class Error(ValueError):
    """What chimesh refuses, with the command line's message."""

class Mesh:
    """A polygon mesh: positions, faces, and the attributes its file held."""

    def __init__(self, core: Any) -> None: ...
    @property
    def n_vertices(self) -> int: ...
    @property
    def n_faces(self) -> int: ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...
    @property
    def face_offsets(self) -> npt.NDArray[np.int64]: ...
    @property
    def face_indices(self) -> npt.NDArray[np.int64]: ...
    @property
    def is_triangles(self) -> bool: ...
    @property
    def faces(self) -> Union[npt.NDArray[np.int64], List[npt.NDArray[np.int64]]]: ...
    @property
    def vertex_attributes(self) -> Dict[str, np.ndarray]: ...
    @property
    def face_attributes(self) -> Dict[str, np.ndarray]: ...
    @property
    def corner_attributes(self) -> Dict[str, np.ndarray]:
        """Per-corner attributes, each a pool and its index: `name` an (P, k)
        array of the file's dtype (OBJ's `vt`/`vn` lines; a PLY face list's
        corners in face order) and `name_index` an int64 (C,) array, each
        face corner's pool row in `face_indices` order, -1 for none."""
        ...
    @property
    def elements(self) -> Dict[str, Dict[str, np.ndarray]]: ...
    @property
    def warnings(self) -> List[str]: ...
    @classmethod
    def from_arrays(
        cls,
        vertices: npt.ArrayLike,
        faces: _Faces,
        *,
        vertex_attributes: Optional[Mapping[str, npt.ArrayLike]] = ...,
        face_attributes: Optional[Mapping[str, npt.ArrayLike]] = ...,
        corner_attributes: Optional[Mapping[str, npt.ArrayLike]] = ...,
        **attributes: npt.ArrayLike,
    ) -> "Mesh":
        """`corner_attributes` as `Mesh.corner_attributes` gives them (a pool
        `name` with `name_index`, -1 for none), or an array with one row per
        face corner."""
        ...
    def to_trimesh(self, **kwargs: Any) -> Any: ...
    @classmethod
    def from_trimesh(cls, m: Any) -> "Mesh": ...
    def to_simplex_tree(self) -> Any: ...

class Diff:
    """`chimesh diff`'s verdict: falsy when the meshes are the same."""

    report: Dict[str, Any]
    differences: List[str]
    def __init__(self, report: Dict[str, Any]) -> None: ...
    @property
    def same(self) -> bool: ...
    def __bool__(self) -> bool: ...

def read(path: _Path, strict: bool = ..., *, weld: bool = ..., mmap: bool = ...) -> Mesh: ...
def write(mesh: Mesh, path: _Path) -> List[str]: ...
def info(mesh: Mesh, generators: bool = ..., shortest: bool = ...) -> Dict[str, Any]: ...
def canon(mesh: Mesh, precision: Optional[int] = ...) -> str: ...
def surface(
    kind: Optional[str] = ...,
    *operands: str,
    h: float = ...,
    flat: bool = ...,
    word: Optional[str] = ...,
    boundary: int = ...,
) -> Mesh: ...
def mesh(
    domain: Union[str, _Path, Mapping[str, npt.ArrayLike]] = ...,
    h: float = ...,
    *,
    smooth: int = ...,
    min_angle: float = ...,
    grade: float = ...,
    max_area: Optional[float] = ...,
    convex_hull: bool = ...,
    strict: bool = ...,
    cleanup: bool = ...,
    size: Optional[_Path] = ...,
    max_memory: Optional[int] = ...,
) -> Mesh: ...
def diff(a: Mesh, b: Mesh, tol: Optional[float] = ...) -> Diff: ...
