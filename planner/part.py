"""The part as the planner sees it: a closed triangle mesh in the plate frame.

An open mesh (a rim left open, as in the paper's first example) is closed here by fan
caps over its boundary loops; the cap faces are *virtual*: they bound the volume and the
sections, but are not surface of the part (they take no part in the overhang rule).
Arrays are float64 in millimetres, plate frame (Z up, plate at z = 0).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import trimesh


@dataclass(eq=False)
class Part:
    vertices: np.ndarray          # (n, 3) float
    faces: np.ndarray             # (m, 3) int, outward winding, closed surface
    virtual: np.ndarray           # (m,) bool, True for cap faces of an open rim
    open_rims: int = 0            # number of boundary loops that were capped
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        # plain ndarrays, not trimesh's TrackedArray (a subclass whose every ufunc and fancy index
        # goes through Python-level hashing hooks: a third of a small part's plane check was that)
        self.vertices = np.asarray(self.vertices).view(np.ndarray)
        self.faces = np.asarray(self.faces).view(np.ndarray)
        self.virtual = np.asarray(self.virtual).view(np.ndarray)

    @cached_property
    def triangles(self) -> np.ndarray:
        """(m, 3, 3) float: the corners of every face."""
        return self.vertices[self.faces]

    @cached_property
    def face_normals(self) -> np.ndarray:
        tri = self.triangles
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        length = np.linalg.norm(n, axis=1)
        length[length == 0] = 1.0
        return n / length[:, None]

    @cached_property
    def face_areas(self) -> np.ndarray:
        tri = self.triangles
        return 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)

    @cached_property
    def centroids(self) -> np.ndarray:
        return self.triangles.mean(axis=1)

    @cached_property
    def face_det(self) -> np.ndarray:
        """(m,) float: det[a, b, c] of each face (6× the signed volume of its tetrahedron at 0)."""
        t = self.triangles
        return np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2]))

    @cached_property
    def face_cross_sum(self) -> np.ndarray:
        """(m, 3) float: a×b + b×c + c×a of each face (twice its area vector)."""
        t = self.triangles
        return np.cross(t[:, 0], t[:, 1]) + np.cross(t[:, 1], t[:, 2]) + np.cross(t[:, 2], t[:, 0])

    @cached_property
    def volume(self) -> float:
        return float(self.face_det.sum() / 6.0)

    @cached_property
    def _edge_index(self) -> tuple[np.ndarray, np.ndarray]:
        e = self.faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
        lo, hi = np.minimum(e[:, 0], e[:, 1]), np.maximum(e[:, 0], e[:, 1])
        key = lo.astype(np.int64) * (len(self.vertices) + 1) + hi
        ukey, inv = np.unique(key, return_inverse=True)
        n1 = len(self.vertices) + 1
        edges = np.stack([ukey // n1, ukey % n1], axis=1)
        return edges, inv.reshape(-1, 3)

    @property
    def edges(self) -> np.ndarray:
        """(e, 2) int: unique undirected edges, sorted pairs."""
        return self._edge_index[0]

    @property
    def face_edges(self) -> np.ndarray:
        """(m, 3) int: index into :attr:`edges` of the edges (v0v1, v1v2, v2v0) of each face."""
        return self._edge_index[1]

    @cached_property
    def edge_lengths(self) -> np.ndarray:
        return np.linalg.norm(self.vertices[self.edges[:, 0]] - self.vertices[self.edges[:, 1]], axis=1)

    @cached_property
    def vertex_reach(self) -> np.ndarray:
        """(n,) float: the longest edge at each vertex (mm): how far its faces reach from it."""
        r = np.zeros(len(self.vertices))
        np.maximum.at(r, self.edges[:, 0], self.edge_lengths)
        np.maximum.at(r, self.edges[:, 1], self.edge_lengths)
        return r

    @cached_property
    def vertex_faces(self) -> tuple[np.ndarray, np.ndarray]:
        """CSR of the faces around each vertex: vertex v's faces are
        ``indices[indptr[v]:indptr[v + 1]]`` (ascending)."""
        f = self.faces.ravel()
        order = np.argsort(f, kind="stable")
        indptr = np.zeros(len(self.vertices) + 1, np.int64)
        np.cumsum(np.bincount(f, minlength=len(self.vertices)), out=indptr[1:])
        return indptr, (order // 3).astype(np.int64)

    def faces_of(self, vertices: np.ndarray) -> np.ndarray:
        """The faces (ascending, unique) with a corner among ``vertices`` (indices)."""
        indptr, indices = self.vertex_faces
        v = np.asarray(vertices, np.int64)
        start, stop = indptr[v], indptr[v + 1]
        n = stop - start
        if not n.sum():
            return np.zeros(0, np.int64)
        at = np.repeat(start - np.concatenate([[0], np.cumsum(n)[:-1]]), n) + np.arange(n.sum())
        return np.unique(indices[at])

    @cached_property
    def real_faces(self) -> np.ndarray:
        return np.flatnonzero(~self.virtual)

    @cached_property
    def bounds(self) -> np.ndarray:
        return np.array([self.vertices.min(axis=0), self.vertices.max(axis=0)])

    def to_trimesh(self, real_only: bool = False) -> trimesh.Trimesh:
        faces = self.faces[self.real_faces] if real_only else self.faces
        return trimesh.Trimesh(self.vertices, faces, process=False)
