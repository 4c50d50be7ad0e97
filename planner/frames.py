"""Plane frames: a right-handed orthonormal (u, v, n) for a plane normal n.

2-D coordinates of a point x on a plane (p, n) are ((x - p)·u, (x - p)·v); a loop that is
counter-clockwise in these coordinates is counter-clockwise seen from +n.
"""
from __future__ import annotations

import numpy as np


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    n = np.linalg.norm(v)
    if not np.isfinite(n) or n == 0:
        raise ValueError("a direction must be a finite non-zero vector")
    return v / n


def plane_frame(normal) -> tuple[np.ndarray, np.ndarray]:
    """(u, v) with u × v = n, chosen deterministically from n."""
    n = unit(normal)
    a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(n, a)
    u /= np.linalg.norm(u)
    return u, np.cross(n, u)


def to_2d(points: np.ndarray, origin, normal) -> np.ndarray:
    u, v = plane_frame(normal)
    d = np.asarray(points, dtype=np.float64) - np.asarray(origin, dtype=np.float64)
    return np.column_stack([d @ u, d @ v])


def to_3d(points2: np.ndarray, origin, normal) -> np.ndarray:
    u, v = plane_frame(normal)
    p = np.asarray(points2, dtype=np.float64)
    return np.asarray(origin, dtype=np.float64) + p[:, :1] * u + p[:, 1:2] * v


def angle_deg(a, b) -> float:
    a, b = unit(a), unit(b)
    return float(np.degrees(np.arccos(np.clip(a @ b, -1.0, 1.0))))
