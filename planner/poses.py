"""Stable resting poses of a solid on the plate: orientation candidates of spec §2 (``auto``).

A part rests stably on a face of its convex hull when its centre of mass, dropped straight down
onto that face's plane, falls inside the face; from any other hull face it topples over the edge
the centre of mass lies beyond, onto the neighbour (Goldberg et al., "Part pose statistics",
1999). A pose's probability is the solid angle, seen from the centre of mass, of the hull faces
that topple into it. This is the quasi-static model of trimesh's ``compute_stable_poses`` with a
fixed centre of mass (``sigma = 0``), which walks a networkx topple graph, copies the hull once
per pose and, when the centre of mass is not strictly inside the hull, loops forever: more than
ten minutes on an 82k-face sphere (thousands of resting triangles). Here the topple step is one
vectorised test over the hull's edges, the basins come from pointer jumping (log₂ of the longest
topple path), and the area each pose rests on (the part's own faces in its plane) is matched
through a KD-tree over the poses' normals: O(hull · log hull + faces · log poses).
"""
from __future__ import annotations

import numpy as np
import trimesh
from scipy.spatial import ConvexHull, cKDTree


def _rotation_down(n: np.ndarray) -> np.ndarray:
    """The rotations taking each outward hull normal ``n`` (k, 3) to −z (trimesh's frame choice:
    rows x, y, z with z = −n and x horizontal)."""
    z = -n
    x = np.stack([-z[:, 1], z[:, 0], np.zeros(len(z))], axis=1)
    nx = np.linalg.norm(x, axis=1)
    flat = nx < 1e-12
    x[flat] = [1.0, 0.0, 0.0]
    x[~flat] /= nx[~flat, None]
    y = np.cross(z, x)
    y /= np.linalg.norm(y, axis=1)[:, None]
    return np.stack([x, y, z], axis=1)


def stable_rests(v: np.ndarray, f: np.ndarray, real: np.ndarray) -> list[tuple[float, np.ndarray]]:
    """``(rest_area, rotation)`` for every stable resting pose of the closed mesh ``(v, f)``,
    the largest rest area first (ties: the most probable pose first). ``rest_area`` is the area of
    the part's faces with ``real`` True whose three vertices lie in the resting plane (to 1e-6 of
    the part's diagonal); ``rotation`` (3, 3) takes the file frame to one where
    that plane faces straight down. Poses whose normals agree to 3 decimals are one pose."""
    mesh = trimesh.Trimesh(v, f, process=False)
    com = np.asarray(mesh.center_mass, float)
    if not np.isfinite(com).all():
        return []
    hull = ConvexHull(v)                                    # triangulated (Qt); QhullError on flat input
    simp = np.asarray(hull.simplices, np.int64).copy()
    nbr = np.asarray(hull.neighbors, np.int64).copy()       # nbr[i, k]: across the edge opposite vertex k
    n = np.asarray(hull.equations[:, :3], float)            # outward unit normals
    tri = v[simp]
    flip = np.einsum("ij,ij->i", np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), n) < 0
    simp[flip] = simp[flip][:, [0, 2, 1]]                   # counter-clockwise seen from outside
    nbr[flip] = nbr[flip][:, [0, 2, 1]]
    tri = v[simp]
    hull_area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    # the centre of mass projected onto each hull triangle's plane, inside the triangle?
    p = com - np.einsum("ij,ij->i", com - tri[:, 0], n)[:, None] * n
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    e = np.stack([np.cross(b - a, p - a), np.cross(c - b, p - b), np.cross(a - c, p - c)], axis=1)
    s = np.einsum("ikj,ij->ik", e, n)
    scale = (2 * hull_area)[:, None]
    inside = (s >= -1e-9 * scale).all(axis=1) & (scale[:, 0] > 0)
    if not inside.any():
        return []
    # one topple step per unstable face: across the edge whose wedge (from the face's centroid)
    # holds the projected centre of mass (trimesh's rule; the last neighbour when none does)
    src = np.repeat(np.arange(len(tri)), 3)
    dst = nbr.ravel()
    e1 = v[simp[:, [1, 2, 0]]].reshape(-1, 3)
    e2 = v[simp[:, [2, 0, 1]]].reshape(-1, 3)
    cen, nrm, q = tri[src].mean(axis=1), n[src], p[src]
    swap = np.einsum("ij,ij->i", np.cross(e1 - cen, e2 - cen), nrm) < 0
    e1, e2 = np.where(swap[:, None], e2, e1), np.where(swap[:, None], e1, e2)
    w = cen - q
    hit = ((np.einsum("ij,ij->i", w, np.cross(e1 - q, nrm)) >= 0)
           & (np.einsum("ij,ij->i", w, np.cross(nrm, e2 - q)) >= 0))
    succ = np.arange(len(tri))
    last = dst.reshape(-1, 3)[:, 2]
    hit3 = hit.reshape(-1, 3)
    first_hit = np.where(hit3.any(axis=1), dst.reshape(-1, 3)[np.arange(len(tri)), hit3.argmax(axis=1)], -1)
    unstable = ~inside
    step = np.where(first_hit >= 0, first_hit, last)
    succ[unstable & (step >= 0)] = step[unstable & (step >= 0)]
    for _ in range(64):                                             # pointer jumping to the sinks
        nxt = succ[succ]
        if np.array_equal(nxt, succ):
            break
        succ = nxt
    # each face's static probability: its solid angle seen from the centre of mass, over 4π
    r = tri - com
    ln = np.linalg.norm(r, axis=2)
    num = np.abs(np.einsum("ij,ij->i", r[:, 0], np.cross(r[:, 1], r[:, 2])))
    den = (ln[:, 0] * ln[:, 1] * ln[:, 2] + np.einsum("ij,ij->i", r[:, 0], r[:, 1]) * ln[:, 2]
           + np.einsum("ij,ij->i", r[:, 0], r[:, 2]) * ln[:, 1] + np.einsum("ij,ij->i", r[:, 1], r[:, 2]) * ln[:, 0])
    static = np.arctan2(num, den) / (2 * np.pi)
    sink = inside[succ]
    prob_face = np.bincount(succ[sink], weights=static[sink], minlength=len(tri))
    idx = np.flatnonzero(inside)
    key = np.round(n[idx], 3) + 0.0                      # -0.0 → 0.0: one key per direction
    _, first, inv = np.unique(key, axis=0, return_index=True, return_inverse=True)
    by_first = np.argsort(first, kind="stable")          # poses in the order of their first face
    first = first[by_first]
    rank = np.empty_like(by_first)
    rank[by_first] = np.arange(len(by_first))
    inv = rank[inv.ravel()]
    normals = n[idx[first]]
    prob = np.bincount(inv, weights=prob_face[idx], minlength=len(first))
    # the part's own faces in each pose's plane: normals within ~0.1° and vertices on the plane
    fn = np.asarray(mesh.face_normals, float)
    areas = np.asarray(mesh.area_faces, float)
    dist, near = cKDTree(normals).query(fn, k=1, distance_upper_bound=2e-3)
    face = np.flatnonzero(np.isfinite(dist))
    rest = np.zeros(len(normals))
    if len(face):
        pose = near[face]
        top = np.einsum("ij,ij->i", tri[idx[first], 0], normals)       # the resting plane's offset
        tol = 1e-6 * max(float(np.linalg.norm(np.ptp(v, axis=0))), 1e-9) + 1e-9
        d = np.einsum("ikj,ij->ik", v[f[face]], normals[pose])            # (pairs, 3) vertex offsets
        on = (np.abs(d - top[pose][:, None]) <= tol).all(axis=1)
        on &= real[face]
        rest = np.bincount(pose[on], weights=areas[face[on]], minlength=len(normals))
    likely = np.argsort(-prob)                           # the most probable pose first, as trimesh
    order = likely[np.argsort(-rest[likely], kind="stable")]
    rots = _rotation_down(normals[order])
    return [(float(rest[i]), rots[k]) for k, i in enumerate(order)]
