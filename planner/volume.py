"""Exact volumes of a closed part clipped by planes (divergence theorem), vectorised.

V(P) = vol(part ∩ {x : (x - p)·n <= 0}) is the sum over the surface of the clipped part of
det[q0 - p, q1 - p, q2 - p] / 6; with the origin on the plane the cap on P contributes
nothing, so only faces below or crossing P count. Faces wholly below use the linear identity
det[a-p, b-p, c-p] = det[a, b, c] - p·(a×b + b×c + c×a) on cached per-face sums.

The volume of a layer between consecutive planes P0 and P is V(P) - V(P0); it equals the
part's volume between the planes whenever the planes do not cross inside the part, which
the optimiser guarantees (every section point of P lies at least k_min above P0).
"""
from __future__ import annotations

import numpy as np

from .part import Part


def volume_below(part: Part, origin, normal, s: np.ndarray | None = None) -> float:
    """vol(part ∩ {(x - origin)·normal <= 0}) in mm³ (normal need not be unit)."""
    p = np.asarray(origin, float)
    n = np.asarray(normal, float)
    if s is None:
        s = (part.vertices - p) @ n
    above = s > 0
    fa = above[part.faces]
    cnt = fa.sum(axis=1)
    below = cnt == 0
    total = part.face_det[below].sum() - p @ part.face_cross_sum[below].sum(axis=0)
    cf = np.flatnonzero((cnt > 0) & (cnt < 3))
    if len(cf):
        total += _clipped_det(part, cf, s, p)
    return float(total / 6.0)


def _clipped_det(part: Part, cf: np.ndarray, s: np.ndarray, p: np.ndarray) -> float:
    fv = part.faces[cf]
    c = part.vertices[fv] - p                        # (k, 3, 3) corners relative to the origin
    sv = s[fv]
    sn = sv[:, [1, 2, 0]]                            # the next corner's (np.roll is slower)
    cn = c[:, [1, 2, 0]]
    keep_v = sv <= 0
    cross = (sv > 0) != (sn > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(cross, sv / (sv - sn), 0.0)
    x = c + t[..., None] * (cn - c)                  # crossing point on edge (k, k+1)
    # polygon of the part below: corner k (if kept) then crossing point of edge k (if any)
    cand = np.stack([c[:, 0], x[:, 0], c[:, 1], x[:, 1], c[:, 2], x[:, 2]], axis=1)   # (k, 6, 3)
    mask = np.stack([keep_v[:, 0], cross[:, 0], keep_v[:, 1], cross[:, 1], keep_v[:, 2], cross[:, 2]], axis=1)
    order = np.argsort(~mask, axis=1, kind="stable")
    q = np.take_along_axis(cand, order[..., None], axis=1)
    m = mask.sum(axis=1)
    d = np.einsum("ij,ij->i", q[:, 0], np.cross(q[:, 1], q[:, 2]))
    quad = m == 4
    if quad.any():
        d[quad] += np.einsum("ij,ij->i", q[quad, 0], np.cross(q[quad, 2], q[quad, 3]))
    return float(d.sum())


def slab_volume(part: Part, plane0: tuple, plane1: tuple) -> float:
    """vol between two planes ((origin, normal) each) as V(P1) - V(P0), mm³."""
    return volume_below(part, *plane1) - volume_below(part, *plane0)
