"""Independent checks of a plan: from layers.json and the mesh file only (no planner code).

Everything is recomputed with trimesh/numpy/shapely: thickness along each layer's normal,
the overhang of the facets deposited by each layer, the volume balance (trimesh) and
per-layer volumes (manifold3d), t order, no crossing of consecutive planes inside the part,
and that nothing of the part is left above the last plane.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import trimesh
from scipy.spatial import cKDTree

TOL = 1e-3


def load(mesh_path, layers_path):
    doc = json.loads(Path(layers_path).read_text())
    mesh = trimesh.load(str(mesh_path), force="mesh")
    scale = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "inch": 25.4}[doc["params"].get("units", "mm")]
    mesh.apply_scale(scale)
    mesh.apply_transform(np.asarray(doc["mesh"]["transform"], float))
    return mesh, doc


def region_points(layer) -> np.ndarray:
    pts = [q for p in layer["region"] for q in p["outer"]]
    pts += [q for p in layer["region"] for h in p["holes"] for q in h]
    return np.asarray(pts, float).reshape(-1, 3)


def check(mesh_path, layers_path) -> dict:
    mesh, doc = load(mesh_path, layers_path)
    prm = doc["params"]
    kmin, kmax = prm["layer_thickness_min"], prm["layer_thickness_max"]
    sin_a = math.sin(math.radians(prm["overhang_angle"]))
    cent, fn = mesh.triangles_center, mesh.face_normals
    edge = float(np.median(mesh.edges_unique_length))
    on_plate = (np.abs(cent[:, 2]) < TOL) & (fn[:, 2] < -0.99)
    prev_o, prev_n, prev_t = np.zeros(3), np.array([0, 0, 1.0]), -np.inf
    out = {"thickness": [], "overhang": [], "crossing": [], "t_order": [], "k": [], "worst_dot": 1.0,
           "tilts": []}
    for L in doc["layers"]:
        o, n = np.asarray(L["origin"], float), np.asarray(L["normal"], float)
        n = n / np.linalg.norm(n)
        out["tilts"].append(math.degrees(math.acos(np.clip(n[2], -1, 1))))
        pts = region_points(L)
        k = ((pts - prev_o) @ prev_n) / (n @ prev_n)
        out["k"].append((float(k.min()), float(k.max())))
        if k.min() < kmin - TOL or k.max() > kmax + TOL:
            out["thickness"].append(L["index"])
        # the previous plane's section must lie below this plane (no crossing inside the part)
        if L["t"] <= prev_t:
            out["t_order"].append(L["index"])
        between = ((cent - prev_o) @ prev_n >= -TOL) & ((cent - o) @ n <= TOL) & ~on_plate
        idx = np.flatnonzero(between)
        if len(idx):
            near = np.isfinite(cKDTree(pts).query(cent[idx], distance_upper_bound=kmax + 3 * edge)[0])
            d = fn[idx[near]] @ n
            if len(d):
                out["worst_dot"] = min(out["worst_dot"], float(d.min()))
                if d.min() < -sin_a - 1e-6:
                    out["overhang"].append(L["index"])
        prev_o, prev_n, prev_t = o, n, L["t"]
    # consecutive planes: each layer's region lies strictly below the next plane
    for A, B in zip(doc["layers"][:-1], doc["layers"][1:]):
        pa = region_points(A)
        if ((pa - np.asarray(B["origin"])) @ np.asarray(B["normal"])).max() >= 0:
            out["crossing"].append(B["index"])
    out["above_last"] = float(((mesh.vertices - prev_o) @ prev_n).max())
    out["volume_sum"] = float(sum(L["volume"] for L in doc["layers"]))
    out["mesh"] = mesh
    out["doc"] = doc
    return out


def capped_volume(mesh: trimesh.Trimesh) -> float:
    """Volume of a mesh, closing open rims by fans (for open meshes)."""
    if mesh.is_watertight:
        return float(mesh.volume)
    m = mesh.copy()
    m.merge_vertices()
    e = m.edges
    key = e[:, 0] * len(m.vertices) + e[:, 1]
    rkey = e[:, 1] * len(m.vertices) + e[:, 0]
    b = e[~np.isin(key, rkey)]
    c = m.vertices[b[:, 0]].mean(axis=0)    # one rim assumed
    V = m.vertices
    t = np.stack([np.broadcast_to(c, (len(b), 3)), V[b[:, 1]], V[b[:, 0]]], 1)
    tri = np.vstack([m.triangles, t])
    return float(abs(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6))


def slab_volume_manifold(mesh: trimesh.Trimesh, lower, upper) -> float:
    """vol(part above plane `lower` and below plane `upper`), planes as (origin, normal), by manifold3d."""
    import manifold3d as mf
    man = mf.Manifold(mf.Mesh(vert_properties=np.asarray(mesh.vertices, np.float64).astype(np.float32),
                              tri_verts=np.asarray(mesh.faces, np.uint32)))
    (o0, n0), (o1, n1) = lower, upper
    n0, n1 = np.asarray(n0, float), np.asarray(n1, float)
    a = man.trim_by_plane(list(n0), float(np.asarray(o0) @ n0))       # keep n0·x >= n0·o0
    b = a.trim_by_plane(list(-n1), float(-(np.asarray(o1) @ n1)))     # keep n1·x <= n1·o1
    return float(b.volume())


def slab_mesh_manifold(mesh, lower, upper) -> trimesh.Trimesh:
    import manifold3d as mf
    man = mf.Manifold(mf.Mesh(vert_properties=np.asarray(mesh.vertices).astype(np.float32),
                              tri_verts=np.asarray(mesh.faces, np.uint32)))
    (o0, n0), (o1, n1) = lower, upper
    n0, n1 = np.asarray(n0, float), np.asarray(n1, float)
    s = man.trim_by_plane(list(n0), float(np.asarray(o0) @ n0)).trim_by_plane(list(-n1), float(-(np.asarray(o1) @ n1)))
    m = s.to_mesh()
    return trimesh.Trimesh(np.asarray(m.vert_properties)[:, :3], np.asarray(m.tri_verts), process=True)
