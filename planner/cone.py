"""The support-free cone Φ (paper §3.2, Eqs. 7–8).

A facet with outward unit normal m is self-supported under build direction b when
m·b >= cos(α + 90°) = -sin α. Each facet admits a spherical cap Φ(m) of angular radius
90° + α around m; Φ = ∩ Φ(m) is their intersection on the Gaussian sphere. Membership is
exact; the direction of Φ closest to a given one is found by a small constrained solve on
the unit sphere (SLSQP) over the caps that can be active, and verified exactly.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from .frames import unit


@dataclass
class SupportCone:
    normals: np.ndarray          # (k, 3) unit facet normals
    alpha_deg: float             # effective self-supporting angle (α minus any margin)

    #: per-cap bounds (m·b >= bound); default -sin α for every cap
    bounds: np.ndarray | None = None

    def __post_init__(self) -> None:
        self.normals = np.asarray(self.normals, dtype=np.float64).reshape(-1, 3)
        if self.bounds is None:
            self.bound = -np.sin(np.radians(self.alpha_deg))
        else:
            self.bound = np.asarray(self.bounds, float).reshape(-1)

    @classmethod
    def from_caps(cls, normals: np.ndarray, bounds: np.ndarray) -> SupportCone:
        """Caps m_i·b >= bounds_i with their own bounds (facet caps and reach constraints)."""
        return cls(np.asarray(normals, float).reshape(-1, 3), 0.0, bounds=np.asarray(bounds, float).reshape(-1))

    @classmethod
    def from_facets(cls, normals: np.ndarray, alpha_deg: float, margin_deg: float = 0.0) -> SupportCone:
        n = np.asarray(normals, float).reshape(-1, 3)
        if len(n):
            n = np.unique(np.round(n, 9), axis=0)       # identical normals give identical caps
        return cls(n, alpha_deg - margin_deg)

    def slack(self, b) -> np.ndarray:
        """(k,) m·b + sin α for every facet: >= 0 where the facet is supported."""
        return self.normals @ unit(b) - self.bound

    def contains(self, b, tol: float = 0.0) -> bool:
        return bool(len(self.normals) == 0 or self.slack(b).min() >= -tol)

    def worst(self, b) -> float:
        """The largest overhang beyond the limit, degrees (<= 0 when b is in Φ)."""
        if not len(self.normals):
            return -90.0
        d = np.clip(self.normals @ unit(b), -1, 1)
        return float(np.degrees(np.arcsin(-d.min())) - self.alpha_deg)

    def closest(self, target, margin: float = 0.0) -> np.ndarray | None:
        """The direction of Φ nearest to ``target`` (unit), or None if Φ is empty.

        ``margin`` (a dot-product slack) asks for a direction strictly inside every cap.
        """
        t = unit(target)
        if self.contains(t, tol=-margin):
            return t
        m = self.normals
        rhs = np.broadcast_to(self.bound + margin, (len(m),))
        # only caps whose boundary lies within 90° of the target can bind near it
        sel = (m @ t) < rhs + 1.0
        if not sel.any():
            sel = np.ones(len(m), bool)
        rel, rhs_rel = m[sel], rhs[sel]
        cons = [{"type": "ineq", "fun": lambda x: rel @ x - rhs_rel * np.linalg.norm(x),
                 "jac": lambda x: rel - np.outer(rhs_rel, x / np.linalg.norm(x))},
                {"type": "eq", "fun": lambda x: np.array([x @ x - 1.0]), "jac": lambda x: 2 * x[None, :]}]
        best = None
        starts = [t]
        mean = rel.mean(axis=0)
        if np.linalg.norm(mean) > 1e-9 and np.linalg.norm(t + mean / np.linalg.norm(mean)) > 1e-6:
            starts.append(unit(t + mean / np.linalg.norm(mean)))
        for x0 in starts:
            res = minimize(lambda x: -(x @ t), x0, jac=lambda x: -t, constraints=cons, method="SLSQP",
                           options={"maxiter": 200, "ftol": 1e-12})
            x = unit(res.x)
            if (self.normals @ x - rhs).min() >= -1e-9 and (best is None or x @ t > best @ t):
                best = x
        return best
