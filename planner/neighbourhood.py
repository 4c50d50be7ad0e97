"""N(S0): the facets a next layer can deposit (paper §4.2, spec §2).

Facets above the plane P0 whose graph-geodesic distance (Dijkstra on the mesh's edge graph,
an upper bound of the true surface geodesic) from the facets cut by P0 to the facet's
centroid is within the threshold, plus the cut facets themselves. Virtual cap faces of an open rim and facets
lying on the plate are excluded. The optimiser additionally checks, exactly, every facet
that actually lies between two chosen planes, so an under-estimated neighbourhood can cost
an iteration but never a violation.
"""
from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from .part import Part


def edge_graph(part: Part) -> csr_matrix:
    g = part.meta.get("_edge_graph")
    if g is None:
        e, w = part.edges, np.maximum(part.edge_lengths, 1e-12)
        nv = len(part.vertices)
        g = csr_matrix((np.concatenate([w, w]), (np.concatenate([e[:, 0], e[:, 1]]),
                                                   np.concatenate([e[:, 1], e[:, 0]]))), shape=(nv, nv))
        part.meta["_edge_graph"] = g
    return g


def plate_faces(part: Part, contact: float) -> np.ndarray:
    """(m,) bool: faces resting on the plate: every corner within ``contact`` (parameter
    ``plate_contact``, spec §2 tolerance 1) of z = 0. They take no part in the facet rule
    (first-layer squish), whatever their normal; ``tools/check_plan.py`` applies the same rule."""
    key = ("_plate_faces", float(contact))
    m = part.meta.get(key)
    if m is None:
        m = part.triangles[:, :, 2].max(axis=1) <= contact
        part.meta[key] = m
    return m


def neighbourhood(part: Part, origin, normal, threshold: float, s: np.ndarray | None = None,
                  height_tol: float = 1e-6, eligible: np.ndarray | None = None) -> np.ndarray:
    """Indices of the facets in N(S0) for the plane (origin, normal).

    ``eligible`` (m,) bool: the facets that may count (default: every real face).
    """
    n = np.asarray(normal, float)
    if s is None:
        s = (part.vertices - np.asarray(origin, float)) @ n
    above = s > 0
    fa = above[part.faces]
    cnt = fa.sum(axis=1)
    cut = np.flatnonzero((cnt > 0) & (cnt < 3))
    if eligible is None:
        eligible = ~part.virtual
    if len(cut) == 0:
        return np.zeros(0, np.int64)
    sources = np.unique(part.faces[cut])
    dist = dijkstra(edge_graph(part), directed=False, indices=sources, min_only=True, limit=threshold)
    # a facet's distance is taken at its centroid: min over corners of (corner distance + |centroid - corner|)
    reached = np.isfinite(dist)[part.faces].any(axis=1)
    ri = np.flatnonzero(reached)
    corner = part.triangles[ri] - part.centroids[ri, None, :]
    near_f = np.zeros(len(part.faces), bool)
    near_f[ri] = (dist[part.faces[ri]] + np.linalg.norm(corner, axis=2)).min(axis=1) <= threshold
    cent_h = (part.centroids - np.asarray(origin, float)) @ n
    is_cut = np.zeros(len(part.faces), bool)
    is_cut[cut] = True
    sel = eligible & ((near_f & (cent_h >= -height_tol)) | is_cut)
    return np.flatnonzero(sel)
