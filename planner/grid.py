"""A uniform grid over the faces of a part, for band queries that cost O(cells + band).

Each face belongs to the cell of its centroid. Per cell we keep the faces (CSR), the sums of
``face_det`` and ``face_cross_sum`` (for volumes of everything wholly below a plane) and its
*reach*: the largest distance from the cell centre to a corner of one of its faces. A cell is
then wholly below a plane band when its centre is more than its reach below it, so the
per-layer work of the optimiser touches only the cells the band crosses.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .part import Part


@dataclass
class FaceGrid:
    centres: np.ndarray       # (c, 3) centre of each non-empty cell
    reach: np.ndarray         # (c,) max distance from centre to a corner of its faces
    indptr: np.ndarray        # (c + 1,) CSR into ``faces``
    faces: np.ndarray         # (m,) face indices grouped by cell
    det_sum: np.ndarray       # (c,)
    cross_sum: np.ndarray     # (c, 3)

    @classmethod
    def build(cls, part: Part, cell: float | None = None) -> FaceGrid:
        lo, hi = part.bounds
        ext = np.maximum(hi - lo, 1e-9)
        if cell is None:
            # about 4000 cells for the part's box, no smaller than the typical edge
            cell = max(float(np.cbrt(np.prod(ext) / 4000.0)), float(np.median(part.edge_lengths)))
        dims = np.maximum(np.ceil(ext / cell).astype(np.int64), 1)
        ijk = np.minimum(((part.centroids - lo) / cell).astype(np.int64), dims - 1)
        key = (ijk[:, 0] * dims[1] + ijk[:, 1]) * dims[2] + ijk[:, 2]
        order = np.argsort(key, kind="stable")
        ukey, start, counts = np.unique(key[order], return_index=True, return_counts=True)
        cell_of_face = np.empty(len(key), np.int64)
        cell_of_face[order] = np.repeat(np.arange(len(ukey)), counts)
        ci = np.stack([ukey // (dims[1] * dims[2]), (ukey // dims[2]) % dims[1], ukey % dims[2]], axis=1)
        centres = lo + (ci + 0.5) * cell
        corner_d = np.linalg.norm(part.triangles - centres[cell_of_face][:, None, :], axis=2).max(axis=1)
        reach = np.zeros(len(ukey))
        np.maximum.at(reach, cell_of_face, corner_d)
        det_sum = np.bincount(cell_of_face, weights=part.face_det, minlength=len(ukey))
        cross_sum = np.stack([np.bincount(cell_of_face, weights=part.face_cross_sum[:, k], minlength=len(ukey))
                              for k in range(3)], axis=1)
        indptr = np.concatenate([[0], np.cumsum(counts)])
        return cls(centres, reach, indptr, order, det_sum, cross_sum)

    def faces_of(self, cells: np.ndarray) -> np.ndarray:
        """Face indices of the given cells, concatenated (vectorised CSR gather)."""
        starts, ends = self.indptr[cells], self.indptr[cells + 1]
        lens = ends - starts
        if not len(lens):
            return np.zeros(0, np.int64)
        idx = np.repeat(starts - np.concatenate([[0], np.cumsum(lens)[:-1]]), lens) + np.arange(lens.sum())
        return self.faces[idx]

    def classify(self, p0: np.ndarray, n0: np.ndarray, lower: float, upper: float, slope: float):
        """Cells wholly below ``h < -(slope·R + lower)``, wholly above ``h > upper + slope·R``, or neither.

        ``h`` is the height above the plane (p0, n0) and R the in-plane distance from p0.
        Returns (below mask, candidate face indices).
        """
        d = self.centres - p0
        hc = d @ n0
        rc = np.linalg.norm(d - hc[:, None] * n0[None, :], axis=1)
        widen = slope * (rc + self.reach)
        below = hc + self.reach < -(widen + lower)
        above = hc - self.reach > upper + widen
        return below, self.faces_of(np.flatnonzero(~below & ~above))

    def highest(self, part: Part, p0: np.ndarray, n: np.ndarray) -> tuple[float, np.ndarray]:
        """The largest height (v - p0)·n over the part's vertices, and that vertex.

        Cells whose upper bound (centre height + reach) cannot beat the best lower bound are
        skipped, so only the top cells' faces are examined.
        """
        hc = (self.centres - p0) @ n
        ub = hc + self.reach
        lb = hc - self.reach
        vid = np.unique(part.faces[self.faces_of(np.flatnonzero(ub >= lb.max()))])
        h = (part.vertices[vid] - p0) @ n
        j = int(np.argmax(h))
        return float(h[j]), part.vertices[vid[j]]

    def height_bounds(self, p0: np.ndarray, n: np.ndarray) -> tuple[float, float]:
        """(lower, upper) bounds of the part's largest height (v - p0)·n, from the cells alone."""
        hc = (self.centres - p0) @ n
        return float((hc - self.reach).max()), float((hc + self.reach).max())

    def faces_in_box(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """Indices of every face that may have its centroid inside the box [lo, hi] (a superset)."""
        inside = np.all((self.centres + self.reach[:, None] >= lo) & (self.centres - self.reach[:, None] <= hi), axis=1)
        return self.faces_of(np.flatnonzero(inside))
