"""Reading mesh files safely: STL (ASCII/binary), OBJ, PLY, OFF, 3MF.

Only bytes are parsed; the file name serves to pick the format. Nothing here touches
the filesystem beyond reading the given path, and every failure of the parsers becomes an
:class:`~planner.errors.UnreadableMesh` or :class:`~planner.errors.EmptyMesh`.
"""
from __future__ import annotations

import io
import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

from .errors import EmptyMesh, UnreadableMesh

FORMATS = ("stl", "obj", "ply", "off", "3mf")

# trimesh logs parser chatter at WARNING; our own report says what matters.
logging.getLogger("trimesh").setLevel(logging.ERROR)


@dataclass(frozen=True)
class RawMesh:
    """Vertices (n, 3) float64 and faces (m, 3) int64 exactly as read (no merging)."""

    vertices: np.ndarray
    faces: np.ndarray
    file_format: str


def detect_format(name: str, data: bytes) -> str:
    ext = Path(name).suffix.lower().lstrip(".")
    if ext in FORMATS:
        return ext
    head = data[:512].lstrip().lower()
    if head.startswith(b"solid") or len(data) >= 84 and _plausible_binary_stl(data):
        return "stl"
    if head.startswith(b"ply"):
        return "ply"
    if head.startswith(b"off"):
        return "off"
    if data[:2] == b"PK":
        return "3mf"
    raise UnreadableMesh(
        f"cannot tell the format of {Path(name).name!r}: use one of {', '.join(FORMATS)}",
        filename=Path(name).name)


def _plausible_binary_stl(data: bytes) -> bool:
    n = int.from_bytes(data[80:84], "little")
    return 84 + 50 * n == len(data)


def read_mesh_bytes(data: bytes, name: str) -> RawMesh:
    """Parse ``data`` (the file's bytes) as the format ``name`` suggests."""
    if not data or not data.strip():
        raise EmptyMesh("the file is empty", filename=Path(name).name)
    fmt = detect_format(name, data)
    if fmt == "stl" and not data.lstrip().lower().startswith(b"solid") and not _plausible_binary_stl(data):
        raise UnreadableMesh("not a valid STL file: the binary header's triangle count does not match "
                             "the file size and it is not ASCII STL", filename=Path(name).name)
    try:
        loaded = trimesh.load(io.BytesIO(data), file_type=fmt, force="mesh", process=False,
                              validate=False)
    except Exception as exc:  # parsers raise anything from ValueError to struct.error
        raise UnreadableMesh(f"cannot parse the file as {fmt.upper()}: {type(exc).__name__}: {exc}"[:400],
                             filename=Path(name).name, format=fmt) from None
    vertices = np.asarray(getattr(loaded, "vertices", np.zeros((0, 3))), dtype=np.float64).reshape(-1, 3)
    faces = np.asarray(getattr(loaded, "faces", np.zeros((0, 3))), dtype=np.int64)
    if faces.size == 0 or vertices.size == 0:
        raise EmptyMesh(f"the {fmt.upper()} file holds no triangles", filename=Path(name).name, format=fmt)
    faces = faces.reshape(-1, 3)
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise UnreadableMesh("the file's faces refer to vertices that do not exist", format=fmt)
    return RawMesh(vertices=vertices, faces=faces, file_format=fmt)


def read_mesh(path: str | Path) -> tuple[RawMesh, bytes]:
    """Read a mesh file from disk. Returns the parsed mesh and the raw bytes (for sha256)."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise UnreadableMesh(f"cannot read {p.name}: {exc.strerror or exc}", filename=p.name) from None
    return read_mesh_bytes(data, p.name), data
