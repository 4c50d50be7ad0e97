"""Vectorised ray–triangle intersection (Möller–Trumbore) for a few rays against a part."""
from __future__ import annotations

import numpy as np

from .part import Part


def first_hit(part: Part, origin, direction, real_only: bool = False) -> float | None:
    """Distance along the unit ``direction`` from ``origin`` to the nearest face hit (> 0), or None."""
    o = np.asarray(origin, float)
    d = np.asarray(direction, float)
    tri = part.triangles if not real_only else part.triangles[part.real_faces]
    e1 = tri[:, 1] - tri[:, 0]
    e2 = tri[:, 2] - tri[:, 0]
    pv = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, pv)
    ok = np.abs(det) > 1e-14
    inv = np.zeros_like(det)
    inv[ok] = 1.0 / det[ok]
    tv = o - tri[:, 0]
    u = np.einsum("ij,ij->i", tv, pv) * inv
    qv = np.cross(tv, e1)
    v = (qv @ d) * inv
    t = np.einsum("ij,ij->i", e2, qv) * inv
    hit = ok & (u >= -1e-12) & (v >= -1e-12) & (u + v <= 1 + 1e-12) & (t > 1e-9)
    if not hit.any():
        return None
    return float(t[hit].min())
