"""Curved skeleton D(t) by Laplacian-based point-cloud contraction (Cao et al. 2010; paper §4.1).

Stages (see ``shared/notes/laplacian-contraction.md`` for the parameters' provenance):

1. even surface samples, normalised (bounding box centred, longest side 1.6);
2. fixed 1-rings from a Delaunay triangulation of each point's kNN in its PCA plane;
3. iterated contraction: least squares [W_L·L; W_H]·P' = [0; W_H·P] with cotangent weights
   recomputed on the current points, W_L ×3 per iteration (cap 2048), W_H from the
   shrinkage of each ring; stop when the mean ring size stalls;
4. farthest-point sampling (ball radius 2 % of the diagonal), nodes joined where the rings
   of their points connect, minimum spanning tree, pruning of short leaf spurs;
5. with a single branch, the path from the plate upwards is smoothed, fitted with a cubic
   B-spline, extended along its end tangents
   to the plate and to the part's surface, and parametrised by arc length, t ∈ [0, 1].
   The skeleton is a guide, not a gate (spec §2): with several branches, genus > 0, a squat
   part or a failed contraction, t is the volume fraction below the plane (``guide="volume"``).

Units: millimetres, plate frame. D(0) lies on the plate (z = 0).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import trimesh
from scipy.interpolate import splev, splprep
from scipy.sparse import coo_matrix, csr_matrix, diags, vstack
from scipy.sparse.csgraph import connected_components, minimum_spanning_tree
from scipy.sparse.linalg import splu
from scipy.spatial import Delaunay, cKDTree

from .errors import MultiBranch, SkeletonError
from .part import Part
from .raycast import first_hit

PRUNE_FACTOR = 1.5


@dataclass
class Skeleton:
    """D(t) as a dense arc-length polyline; t ∈ [0, 1] from the plate to the tip.

    ``points`` (m, 3) and ``t`` (m,) sample the curve (uniform in arc length); evaluation
    interpolates linearly between them, and beyond t = 1 continues along the end tangent.
    """

    points: np.ndarray
    t: np.ndarray
    length: float
    tck: object = None
    info: dict = field(default_factory=dict)
    #: ``"curve"``: the planes are placed along D(t) (paper §4.1); ``"volume"``: the skeleton is
    #: only a guide (its points are the principal axis, for reports), and t is the volume fraction
    #: below the plane (spec §2: genus > 0, several branches, a failed contraction, a squat part)
    guide: str = "curve"

    def __call__(self, t) -> np.ndarray:
        t = np.atleast_1d(np.asarray(t, float))
        out = np.empty((len(t), 3))
        inside = t <= 1.0
        for k in range(3):
            out[inside, k] = np.interp(t[inside], self.t, self.points[:, k])
        if (~inside).any():
            out[~inside] = self.points[-1] + (t[~inside, None] - 1.0) * self.length * self.end_tangent
        return out

    @property
    def end_tangent(self) -> np.ndarray:
        d = self.points[-1] - self.points[-2]
        return d / np.linalg.norm(d)

    def first_crossing(self, origin, normal, t_after: float, t_max: float = 50.0) -> float | None:
        """Smallest t > t_after where D crosses the plane from below (or touches it)."""
        n = np.asarray(normal, float)
        ts = np.concatenate([self.t, 1.0 + np.geomspace(1e-4, t_max, 400)])
        g = (self(ts) - np.asarray(origin, float)) @ n
        idx = np.flatnonzero((ts[:-1] >= t_after) & (g[:-1] < 0) & (g[1:] >= 0))
        if not len(idx):
            return None
        i = idx[0]
        w = g[i] / (g[i] - g[i + 1])
        return float(ts[i] + w * (ts[i + 1] - ts[i]))


#: parts lower than this fraction of their narrower horizontal extent are "squat"
SQUAT_RATIO = 0.5


def extract_skeleton(part: Part, samples: int = 2000, seed: int = 0) -> Skeleton:
    """D(t) where the contraction gives one branch; otherwise a volume-fraction guide.

    The skeleton is a guide, not a gate (spec §2): a part of genus > 0, a squat part, a part
    whose skeleton branches and a part whose contraction falls apart all get a skeleton with
    ``guide = "volume"`` (t = V(P)/V(Ω)), and ``info["guide_reason"]`` says which case applied."""
    ext = np.ptp(part.vertices, axis=0)
    genus = int(part.meta.get("genus", 0))
    if genus > 0:
        return _volume_guide(part, f"genus {genus}: a curve skeleton does not describe a part with "
                                   f"{'a through-hole' if genus == 1 else f'{genus} through-holes'}", {"genus": genus})
    if ext[2] < SQUAT_RATIO * min(ext[0], ext[1]):
        # a slab or disc has no curve skeleton (the contraction yields a sheet)
        return _volume_guide(part, f"squat part (height {ext[2]:.1f} mm < {SQUAT_RATIO:g} × width)", {})
    try:
        return _contracted(part, samples, seed)
    except MultiBranch as exc:
        return _volume_guide(part, exc.message.split(";")[0], dict(exc.details, branched=True))
    except SkeletonError as exc:
        return _volume_guide(part, f"the contraction failed ({exc.message})", {})


def _volume_guide(part: Part, reason: str, info: dict) -> Skeleton:
    """The guide used without a single-branch skeleton: the principal axis for reports, t by volume."""
    info = dict(info, guide="volume_fraction", guide_reason=reason,
                fallback=f"{reason}: t is the volume fraction below the plane")
    sk = _finish(part, _principal_axis(part), radius_mm=0.02 * float(np.linalg.norm(np.ptp(part.vertices, axis=0))),
                 info=info)
    sk.guide = "volume"
    return sk


def _contracted(part: Part, samples: int, seed: int) -> Skeleton:
    mesh = part.to_trimesh(real_only=False)
    pts, _ = trimesh.sample.sample_surface_even(mesh, samples, seed=seed)
    if len(pts) < 0.5 * samples:
        pts, _ = trimesh.sample.sample_surface(mesh, samples, seed=seed)
    pts = np.unique(np.asarray(pts, float), axis=0)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre = 0.5 * (lo + hi)
    scale = 1.6 / float((hi - lo).max())
    P0 = (pts - centre) * scale
    n = len(P0)
    k = int(np.clip(round(0.012 * n), 8, 30))
    rings = _rings(P0, k)
    contracted, iters, history = _contract(P0, rings)
    nodes, node_pts, edges = _graph(P0, contracted, rings)
    tree = _mst(nodes, edges)
    radius = _local_radius(P0, nodes, node_pts)
    tree = _prune(tree, nodes, radius)
    branches, leaves, junctions = _branch_count(tree)
    info = {"samples": int(n), "k": k, "iterations": iters, "ring_ratio": history,
            "nodes": int(len(nodes)), "leaves": int(leaves), "junctions": int(junctions)}
    if branches > 1:
        raise MultiBranch(
            f"the skeleton has {branches} branches ({leaves} ends, {junctions} junction(s)); the planes follow "
            "the volume fraction instead of a curve", branches=int(branches),
            ends=int(leaves), junctions=int(junctions))
    try:
        path = _longest_path(tree, nodes)
        poly = nodes[path] / scale + centre
    except SkeletonError:
        poly = None
    height = float(part.bounds[1, 2] - part.bounds[0, 2])
    if poly is None or np.linalg.norm(poly[-1] - poly[0]) < 0.2 * height:
        # a squat part contracts to a point: its skeleton is the principal axis through it
        poly = _principal_axis(part)
        info["fallback"] = "the contraction collapsed to a point (a compact part): principal axis used"
    if poly[0, 2] > poly[-1, 2]:
        poly = poly[::-1]
    return _finish(part, poly, radius_mm=0.02 * np.linalg.norm(hi - lo), info=info)


def _principal_axis(part: Part) -> np.ndarray:
    """A straight polyline along the part's most vertical principal axis, through its centroid."""
    v = part.vertices
    c = v.mean(axis=0)
    _, _, vt = np.linalg.svd(v - c, full_matrices=False)
    axis = vt[np.argmax(np.abs(vt[:, 2]))]
    if axis[2] < 0:
        axis = -axis
    if axis[2] < 0.3:
        axis = np.array([0.0, 0.0, 1.0])
    proj = (v - c) @ axis
    s = np.linspace(proj.min(), proj.max(), 20)
    return c + s[:, None] * axis


# --- contraction ------------------------------------------------------------------------

def _rings(P: np.ndarray, k: int) -> np.ndarray:
    """(T, 3) int ring triangles (i, j, l) with i the centre point.

    Each point's kNN (itself first) are projected onto their PCA plane (one batched SVD) and
    Delaunay-triangulated; the triangles incident to the point form its 1-ring.
    """
    tree = cKDTree(P)
    _, knn = tree.query(P, k=k)
    Q = P[knn] - P[knn].mean(axis=1, keepdims=True)              # (n, k, 3)
    _, _, vt = np.linalg.svd(Q, full_matrices=False)              # batched
    Q2 = np.einsum("nkj,nij->nki", Q, vt[:, :2, :])              # (n, k, 2)
    out = []
    for i in range(len(P)):
        try:
            simp = Delaunay(Q2[i]).simplices
        except Exception:
            continue
        has = simp[(simp == 0).any(axis=1)]
        if not len(has):
            continue
        shift = np.argmax(has == 0, axis=1)
        idx = (shift[:, None] + np.arange(3)[None, :]) % 3
        out.append(knn[i][np.take_along_axis(has, idx, axis=1)])
    if not out:
        raise SkeletonError("could not build point neighbourhoods for the skeleton (degenerate sampling)")
    return np.vstack(out).astype(np.int64)


def _cot_laplacian(P: np.ndarray, rings: np.ndarray) -> csr_matrix:
    i, j, l = rings[:, 0], rings[:, 1], rings[:, 2]
    def cot(a, b, c):  # cotangent of the angle at a in triangle (a, b, c)
        u, v = P[b] - P[a], P[c] - P[a]
        cr = np.linalg.norm(np.cross(u, v), axis=1)
        return np.einsum("ij,ij->i", u, v) / np.maximum(cr, 1e-12)
    cl = np.clip(cot(l, i, j), -1e4, 1e4)   # angle at l weights edge (i, j)
    cj = np.clip(cot(j, i, l), -1e4, 1e4)   # angle at j weights edge (i, l)
    n = len(P)
    W = coo_matrix((np.concatenate([cl, cj]), (np.concatenate([i, i]), np.concatenate([j, l]))), shape=(n, n)).tocsr()
    rs = np.asarray(W.sum(axis=1)).ravel()
    big = np.abs(rs) > 1e4
    if big.any():
        f = np.ones(n)
        f[big] = 1e4 / np.abs(rs[big])
        W = diags(f) @ W
        rs = rs * f
    return (diags(rs) - W).tocsr()


def _ring_size(P: np.ndarray, rings: np.ndarray) -> np.ndarray:
    """Shortest ring edge length per point."""
    d = np.minimum(np.linalg.norm(P[rings[:, 1]] - P[rings[:, 0]], axis=1),
                   np.linalg.norm(P[rings[:, 2]] - P[rings[:, 0]], axis=1))
    s = np.full(len(P), np.inf)
    np.minimum.at(s, rings[:, 0], d)
    s[~np.isfinite(s)] = np.nanmean(d)
    return np.maximum(s, 1e-9)


def _contract(P0: np.ndarray, rings: np.ndarray):
    n = len(P0)
    e = np.concatenate([np.linalg.norm(P0[rings[:, 1]] - P0[rings[:, 0]], axis=1)])
    WL = 1.0 / (5.0 * e.mean())
    WH0 = np.ones(n)
    s0 = _ring_size(P0, rings)
    P = P0.copy()
    box0 = np.ptp(P0, axis=0)
    hist = [1.0]
    iters = 0
    WH = WH0.copy()
    for it in range(20):
        L = _cot_laplacian(P, rings)
        A = vstack([WL * L, diags(WH)]).tocsc()
        AtA = (A.T @ A).tocsc()
        b = np.vstack([np.zeros((n, 3)), WH[:, None] * P])
        rhs = A.T @ b
        try:
            lu = splu(AtA)
            Pn = lu.solve(rhs)
        except Exception:
            break
        if not np.all(np.isfinite(Pn)) or np.any(np.ptp(Pn, axis=0) > 1.2 * box0 + 1e-9):
            break
        st = _ring_size(Pn, rings)
        a = float(st.sum() / s0.sum())
        P = Pn
        iters = it + 1
        hist.append(round(a, 4))
        if hist[-2] - a < 0.01 and it >= 2:      # a stall only counts after a few iterations
            break
        WL = min(WL * 3.0, 2048.0)
        WH = np.minimum(WH0 * s0 / st, 1e4)
    return P, iters, hist


# --- graph --------------------------------------------------------------------------------

def _graph(P0, P, rings):
    diag = float(np.linalg.norm(np.ptp(P0, axis=0)))
    r = 0.02 * diag
    tree = cKDTree(P)
    n = len(P)
    owner = np.full(n, -1, np.int64)
    centres = []
    order = np.arange(n)
    for i in order:            # farthest-point style ball sampling: one pass over points
        if owner[i] >= 0:
            continue
        idx = np.asarray(tree.query_ball_point(P[i], r), np.int64)
        idx = idx[owner[idx] < 0]
        owner[idx] = len(centres)
        owner[i] = len(centres)
        centres.append(i)
    m = len(centres)
    nodes = np.stack([np.bincount(owner, weights=P[:, c], minlength=m) for c in range(3)], 1)
    nodes /= np.bincount(owner, minlength=m)[:, None]
    a = owner[rings[:, 0]]
    e = np.concatenate([np.stack([a, owner[rings[:, 1]]], 1), np.stack([a, owner[rings[:, 2]]], 1)])
    e = e[e[:, 0] != e[:, 1]]
    e = np.unique(np.sort(e, axis=1), axis=0)
    return nodes, owner, e


def _mst(nodes, edges):
    m = len(nodes)
    w = np.linalg.norm(nodes[edges[:, 0]] - nodes[edges[:, 1]], axis=1) + 1e-12
    g = coo_matrix((w, (edges[:, 0], edges[:, 1])), shape=(m, m)).tocsr()
    ncomp, lab = connected_components(g, directed=False)
    if ncomp > 1:
        # keep the largest component (the rest are stray samples)
        big = np.argmax(np.bincount(lab))
        keep = lab == big
        g = g.multiply(keep[:, None]).multiply(keep[None, :]).tocsr()
    t = minimum_spanning_tree(g)
    t = t + t.T
    return t.tocsr()


def _local_radius(P0, nodes, owner):
    m = len(nodes)
    d = np.linalg.norm(P0 - nodes[owner], axis=1)
    cnt = np.maximum(np.bincount(owner, minlength=m), 1)
    return np.bincount(owner, weights=d, minlength=m) / cnt


def _adjacency(tree) -> list[set]:
    coo = tree.tocoo()
    adj = [set() for _ in range(tree.shape[0])]
    for a, b in zip(coo.row.tolist(), coo.col.tolist()):
        adj[a].add(b)
    return adj


def _prune(tree, nodes, radius):
    adj = _adjacency(tree)
    changed = True
    while changed:
        changed = False
        for leaf in [i for i, a in enumerate(adj) if len(a) == 1]:
            if len(adj[leaf]) != 1:
                continue
            path = [leaf]
            prev, cur = leaf, next(iter(adj[leaf]))
            length = np.linalg.norm(nodes[leaf] - nodes[cur])
            while len(adj[cur]) == 2:
                nxt = next(x for x in adj[cur] if x != prev)
                path.append(cur)
                length += np.linalg.norm(nodes[cur] - nodes[nxt])
                prev, cur = cur, nxt
            if len(adj[cur]) >= 3 and length < PRUNE_FACTOR * radius[cur]:
                for a, b in zip(path, path[1:] + [cur]):
                    adj[a].discard(b)
                    adj[b].discard(a)
                changed = True
    rows = [a for a, s in enumerate(adj) for _ in s]
    cols = [b for s in adj for b in s]
    m = len(adj)
    return coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(m, m)).tocsr()


def _branch_count(tree):
    deg = np.diff(tree.indptr)
    active = deg > 0
    leaves = int((deg == 1).sum())
    junctions = int((deg >= 3).sum())
    if junctions == 0:
        return (1 if active.any() else 0), leaves, 0
    # segments of the tree reduced to its leaves and junctions: edges = nodes - 1
    return int(leaves + junctions - 1), leaves, junctions


def _longest_path(tree, nodes):
    from scipy.sparse.csgraph import shortest_path
    deg = np.diff(tree.indptr)
    active = np.flatnonzero(deg > 0)
    if len(active) < 2:
        raise SkeletonError("the skeleton collapsed to a point")
    start = active[np.argmin(nodes[active, 2])]
    d, pred = shortest_path(tree, indices=start, return_predecessors=True, unweighted=True)
    end = int(np.nanargmax(np.where(np.isfinite(d), d, -1)))
    path = [end]
    while path[-1] != start:
        path.append(int(pred[path[-1]]))
    return np.array(path[::-1])


# --- curve --------------------------------------------------------------------------------

def _finish(part: Part, poly: np.ndarray, radius_mm: float, info: dict) -> Skeleton:
    p = poly.copy()
    for _ in range(10):                       # Laplacian smoothing, ends fixed
        p[1:-1] += 0.5 * (0.5 * (p[:-2] + p[2:]) - p[1:-1])
    tck = None
    if len(p) >= 4:
        sigma = 0.25 * radius_mm
        try:
            tck, _ = splprep(p.T, k=3, s=len(p) * sigma ** 2)
            dense = np.array(splev(np.linspace(0, 1, 400), tck)).T
        except Exception:
            dense = p
    else:
        dense = p
    # extend the start to the plate along its tangent (straight down if it points up)
    t0 = dense[0] - dense[min(5, len(dense) - 1)]
    t0 = t0 / np.linalg.norm(t0)
    if t0[2] > -0.2:
        t0 = np.array([0.0, 0.0, -1.0])
    start = dense[0] + (dense[0, 2] / -t0[2]) * t0
    # extend the end to the surface along its tangent
    t1 = dense[-1] - dense[max(-6, -len(dense))]
    t1 = t1 / np.linalg.norm(t1)
    hit = first_hit(part, dense[-1], t1)
    end = dense[-1] + (hit if hit is not None else 0.0) * t1
    curve = np.vstack([start, dense, end])
    seg = np.linalg.norm(np.diff(curve, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 1e-9])
    curve = curve[keep]
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(curve, axis=0), axis=1))])
    length = float(s[-1])
    if length <= 0:
        raise SkeletonError("the skeleton has zero length")
    tt = np.linspace(0.0, 1.0, 1001)
    pts = np.column_stack([np.interp(tt * length, s, curve[:, k]) for k in range(3)])
    info = dict(info, length=length, start_extension=float(np.linalg.norm(start - dense[0])),
                end_extension=float(np.linalg.norm(end - dense[-1])))
    return Skeleton(points=pts, t=tt, length=length, tck=tck, info=info)
