"""Intake: read, validate, repair and orient a mesh (spec §2 "Intake").

Output is an :class:`Intake`: the :class:`~planner.part.Part` in the plate frame, the 4×4
transform from the file's coordinates (after unit scaling) to the plate frame, and a report
(statistics, every repair made, warnings). Errors are the typed ones of
:mod:`planner.errors`, each with a message a user can act on.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from . import errors
from .constants import tol
from .mesh_io import RawMesh, read_mesh, read_mesh_bytes
from .params import PlanParams
from .part import Part
from .poses import stable_rests

#: boundary loops shorter than this fraction of the bounding-box diagonal are holes to fill
SMALL_HOLE_FRACTION = 0.05
#: vertices closer than this fraction of the part's size (or tol.merge) are one vertex
WELD_RELATIVE = 1e-7
#: bodies enclosing less than this fraction of the total volume are debris (dropped, spec §2)
DEBRIS_VOLUME_FRACTION = 1e-3
#: a base candidate must cover at least this fraction of the surface
BASE_MIN_AREA_FRACTION = 0.01
#: flat faces within this relative area of the largest compete on closeness to -Z
BASE_AREA_TIE = 0.02


@dataclass
class Intake:
    part: Part
    transform: np.ndarray                   # (4, 4) file (unit-scaled) -> plate frame
    sha256: str
    report: dict[str, Any] = field(default_factory=dict)
    #: the orientation candidates (spec §2 "Orientation"): dicts with ``rotation`` (3×3), ``how``
    #: (mode and facts) and ``screen`` (the area that overhangs under a vertical build, mm²)
    candidates: list[dict] = field(default_factory=list)
    #: which of them this intake is placed in
    candidate: int = 0
    _closed: Any = None

    @property
    def warnings(self) -> list[str]:
        return self.report.get("warnings", [])

    def oriented(self, k: int) -> Intake:
        """The same mesh placed in orientation candidate ``k`` (raises TooLarge if it does not fit)."""
        if k == self.candidate:
            return self
        return self._closed.place(self.candidates, k)


def intake_file(path: str, params: PlanParams | None = None) -> Intake:
    raw, data = read_mesh(path, max_faces=(params or PlanParams()).max_faces)
    return intake_raw(raw, hashlib.sha256(data).hexdigest(), params or PlanParams(), source=str(path))


def intake_bytes(data: bytes, name: str, params: PlanParams | None = None) -> Intake:
    raw = read_mesh_bytes(data, name, max_faces=(params or PlanParams()).max_faces)
    return intake_raw(raw, hashlib.sha256(data).hexdigest(), params or PlanParams(), source=name)


def intake_raw(raw: RawMesh, sha256: str, params: PlanParams, source: str = "") -> Intake:
    repairs: list[dict[str, Any]] = []
    warnings: list[str] = []
    v = raw.vertices
    f = raw.faces
    if not np.all(np.isfinite(v)):
        bad = int((~np.isfinite(v).all(axis=1)).sum())
        raise errors.NonFiniteMesh(f"{bad} vertices have non-finite coordinates (NaN or infinity)",
                                   vertices=bad)
    if len(f) > params.max_faces:
        raise errors.TooManyFaces(
            f"the mesh has {len(f)} faces, more than the limit of {params.max_faces} (parameter max_faces)",
            faces=int(len(f)), limit=params.max_faces)
    v = v * params.unit_scale
    stats_in = {"vertices": int(len(v)), "faces": int(len(f)), "format": raw.file_format}

    mesh = trimesh.Trimesh(v, f, process=False, validate=False)
    mesh = _repair(mesh, repairs, params.repair)
    if len(mesh.faces) == 0:
        raise errors.ZeroVolumeMesh("every face of the mesh is degenerate (zero area)")

    # bodies -----------------------------------------------------------------------
    labels = trimesh.graph.connected_component_labels(mesh.face_adjacency, node_count=len(mesh.faces))
    n_bodies = int(labels.max() + 1) if len(labels) else 0
    if n_bodies > 1:
        mesh = _drop_debris(mesh, labels, n_bodies, repairs, warnings, params.repair)

    # manifoldness and boundary ------------------------------------------------------
    _, counts = np.unique(_edge_keys(mesh.faces, len(mesh.vertices)), return_counts=True)
    if np.any(counts > 2):
        raise errors.NotManifold(f"{int((counts > 2).sum())} edges are shared by more than two faces "
                                 "(non-manifold); the part must be a single manifold surface",
                                 edges=int((counts > 2).sum()))
    diag = float(np.linalg.norm(mesh.extents))
    verts, faces, virtual, rims, filled = _close(mesh.vertices, mesh.faces, SMALL_HOLE_FRACTION * diag,
                                                   params.repair)
    if filled:
        repairs.append({"repair": "filled_holes", "count": filled,
                        "message": f"filled {filled} small hole(s) (boundary loops shorter than "
                                   f"{SMALL_HOLE_FRACTION:.0%} of the size)"})
    if rims:
        warnings.append(f"the mesh is open: {rims} boundary loop(s) left open as rims (no roof there); "
                        "the planner closes them virtually for volumes")

    # genus on the closed surface: chi = V - E + F = 2 - 2g. Genus > 0 (a tube, a ring, a plate
    # with holes) is no reason to refuse (spec §2): it is reported, and the skeleton stage then
    # guides the sequence by the volume fraction instead of a curve
    n_edges = len(np.unique(_edge_keys(faces, len(verts))))
    chi = len(verts) - n_edges + len(faces)
    if chi > 2 or chi % 2:
        raise errors.NotManifold(f"the surface is not a closed orientable manifold (Euler characteristic {chi})",
                                 euler=int(chi))
    genus = (2 - chi) // 2

    # orientation: outward normals (positive volume). Inward ones are refused, not flipped: the
    # spec's checker reads the file's normals as given, and a flipped plan would fail it
    vol = _volume(verts, faces)
    if vol < 0 and mesh.metadata.get("winding_flipped_share", 0.0) > 0.5:
        # the winding repair turned most of the file's faces over: the file's own majority points out
        faces = faces[:, ::-1].copy()
        vol = -vol
    if vol < 0:
        what = ("the open surface's normals point into its capped volume" if rims else
                "the mesh's face normals point inwards (its volume comes out negative)")
        raise errors.InwardNormals(
            f"{what}: every wall would read as an overhang. Export the file with outward normals "
            "(in most CAD tools a setting of the STL export; PrusaSlicer, Meshmixer or Blender "
            "\"recalculate outside\" fix it) and upload it again", volume=float(vol), open_rims=int(rims))
    scale = float(np.max(np.ptp(verts, axis=0)))
    # vol <= 1e-9 * scale**3, as cube roots: a Python float's ** raises OverflowError beyond ~1e308
    if not np.isfinite(vol) or np.cbrt(vol) <= 1e-3 * max(scale, 1e-12) or scale <= 0:
        raise errors.ZeroVolumeMesh(f"the mesh encloses no volume ({vol:.3g} mm³): it is flat or degenerate",
                                    volume=float(vol))

    # orient and place ----------------------------------------------------------------
    common = {
        "source": source,
        "input": stats_in,
        "units": params.units,
        "unit_scale": params.unit_scale,
        "vertices": int(len(verts)),
        "faces": int((~virtual).sum()),
        "virtual_cap_faces": int(virtual.sum()),
        "open": bool(rims > 0),
        "open_rims": int(rims),
        "watertight_input": bool(rims == 0 and not filled),
        "genus": int(genus),
        "genus_note": ("genus > 0 is planned (spec §2): the sequence is guided by the volume fraction"
                       if genus > 0 else None),
        "bodies": 1,
        "volume": float(vol),
        "repairs": repairs,
    }
    closed = _Closed(verts, faces, virtual, rims, int(genus), sha256, common, list(warnings), params)
    candidates = _orientation_candidates(verts, faces, virtual, params)
    first_error = None
    for k in range(len(candidates)):
        try:
            intake = closed.place(candidates, k)
        except errors.TooLarge as exc:
            candidates[k]["dropped"] = exc.message
            first_error = first_error or exc
            continue
        return intake
    raise first_error


@dataclass
class _Closed:
    """The repaired, closed mesh before orientation, kept so that the pipeline can place the
    part in each orientation candidate (``orientation = auto``)."""

    verts: np.ndarray
    faces: np.ndarray
    virtual: np.ndarray
    rims: int
    genus: int
    sha256: str
    common: dict
    warnings: list
    params: PlanParams

    def place(self, candidates: list[dict], k: int) -> Intake:
        """The :class:`Intake` of candidate ``k``: rotated, placed on the plate at the origin."""
        params = self.params
        rot, how = np.asarray(candidates[k]["rotation"], float), candidates[k]["how"]
        warnings = list(self.warnings)
        if how["mode"] == "as_is":
            warnings.append(f"orientation: {how['reason']}")
        scale = float(np.max(np.ptp(self.verts, axis=0)))
        vr = self.verts @ rot.T
        base_z = vr[:, 2].min()
        low = vr[:, 2] <= base_z + 1e-6 * scale + 1e-9
        cx, cy = vr[low, 0].mean(), vr[low, 1].mean()
        shift = np.array([-cx, -cy, -base_z])
        vr = vr + shift
        T = np.eye(4)
        T[:3, :3] = rot
        T[:3, 3] = shift
        extents = np.ptp(vr, axis=0)
        bv = np.asarray(params.build_volume, float)
        if np.any(extents > bv + 1e-9):
            raise errors.TooLarge(
                f"the part measures {extents[0]:.1f} × {extents[1]:.1f} × {extents[2]:.1f} mm, larger than the build "
                f"volume {bv[0]:g} × {bv[1]:g} × {bv[2]:g} mm (check the units: now '{params.units}')",
                extents=extents.round(3).tolist(), build_volume=bv.tolist())
        size = float(extents.max())
        if size < 5.0:
            warnings.append(f"the part is only {size:.3g} mm long: are the units right? (units='{params.units}'; "
                            "a file in inches or metres needs units=inch or units=m)")
        elif size > 2000.0:
            warnings.append(f"the part is {size:.0f} mm long: are the units right? (units='{params.units}')")
        part = Part(vertices=vr, faces=self.faces, virtual=self.virtual, open_rims=self.rims)
        part.meta["genus"] = self.genus
        report = {k_: v for k_, v in self.common.items() if v is not None}
        report.update({
            "area": float(part.face_areas[~self.virtual].sum()),
            "bounds": part.bounds.round(6).tolist(),
            "extents": extents.round(6).tolist(),
            "orientation": dict(how, candidate=k),
            "warnings": warnings,
        })
        it = Intake(part=part, transform=T, sha256=self.sha256, report=report)
        it.candidates = candidates
        it.candidate = k
        it._closed = self
        return it


def _drop_debris(mesh: trimesh.Trimesh, labels: np.ndarray, n_bodies: int, repairs: list, warnings: list,
                 allowed: bool) -> trimesh.Trimesh:
    """Keep the one body that holds the volume; drop debris, refuse several real bodies.

    A body's volume is taken with its open boundary loops capped (an open vase encloses its
    volume; a 2-face sliver encloses none). Bodies with less than
    :data:`DEBRIS_VOLUME_FRACTION` of the total volume are debris: dropped with a warning
    naming each one (spec §2). Two or more bodies above it are refused, naming them."""
    vols = np.abs(_body_volumes(mesh.vertices, mesh.faces, labels, n_bodies))
    faces_per = np.bincount(labels, minlength=n_bodies)
    total = float(vols.sum())
    keep = vols >= DEBRIS_VOLUME_FRACTION * max(total, 1e-300)
    if not keep.any():
        keep = faces_per == faces_per.max()
    if keep.sum() > 1:
        order = np.flatnonzero(keep)[np.argsort(-vols[keep])]
        desc = [_body_desc(mesh, labels, b, vols[b], int(faces_per[b])) for b in order[:8]]
        raise errors.SeveralBodies(
            f"the mesh has {int(keep.sum())} separate bodies that each enclose volume ("
            + "; ".join(d["text"] for d in desc) + (" …" if keep.sum() > 8 else "")
            + "): only one body per job is supported: join them into one solid, or submit each as its own job",
            bodies=int(keep.sum()), faces_per_body=[int(faces_per[b]) for b in order],
            body_volumes=[float(vols[b]) for b in order], body_list=[{k: v for k, v in d.items() if k != "text"}
                                                                     for d in desc])
    dropped = np.flatnonzero(~keep)
    if not allowed:
        raise errors.SeveralBodies(f"the mesh has {n_bodies} bodies, {len(dropped)} of them debris enclosing "
                                   "less than 0.1 % of the volume (enable repair to drop them)", bodies=n_bodies)
    desc = [_body_desc(mesh, labels, b, vols[b], int(faces_per[b])) for b in dropped[np.argsort(-faces_per[dropped])]]
    shown = "; ".join(d["text"] for d in desc[:5]) + (f"; and {len(desc) - 5} more" if len(desc) > 5 else "")
    msg = (f"dropped {len(dropped)} debris bod{'y' if len(dropped) == 1 else 'ies'} enclosing less than "
           f"{DEBRIS_VOLUME_FRACTION:.1%} of the volume: {shown}")
    repairs.append({"repair": "dropped_debris", "count": int(len(dropped)), "message": msg,
                    "bodies": [{k: v for k, v in d.items() if k != "text"} for d in desc[:50]]})
    warnings.append(msg)
    mesh.update_faces(keep[labels])
    mesh.remove_unreferenced_vertices()
    return mesh


def _body_desc(mesh: trimesh.Trimesh, labels: np.ndarray, b: int, vol: float, nf: int) -> dict:
    pts = mesh.vertices[np.unique(mesh.faces[labels == b])]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    c = 0.5 * (lo + hi)
    ext = hi - lo
    return {"body": int(b), "faces": nf, "volume_mm3": round(float(vol), 6), "centre": c.round(3).tolist(),
            "extents": ext.round(3).tolist(),
            "text": f"body {b}: {nf} face{'s' if nf != 1 else ''}, {vol:.4g} mm³, {ext[0]:.3g} × {ext[1]:.3g} × "
                    f"{ext[2]:.3g} mm at ({c[0]:.3g}, {c[1]:.3g}, {c[2]:.3g})"}


def _body_volumes(v: np.ndarray, f: np.ndarray, labels: np.ndarray, n_bodies: int) -> np.ndarray:
    """(n_bodies,) signed volume of every body, its boundary loops capped by fans (vectorised)."""
    t = v[f]
    det = np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2]))
    vol = np.bincount(labels, weights=det, minlength=n_bodies)
    directed = f[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
    owner = np.repeat(np.arange(len(f)), 3)
    _, inv, cnt = np.unique(_edge_keys(f, len(v)), return_inverse=True, return_counts=True)
    bmask = cnt[inv.ravel()] == 1
    if bmask.any():
        boundary, bbody = directed[bmask], labels[owner[bmask]]
        nv = len(v)
        g = coo_matrix((np.ones(len(boundary)), (boundary[:, 0], boundary[:, 1])), shape=(nv, nv))
        _, lab = connected_components(g, directed=False)
        _, loop = np.unique(lab[boundary[:, 0]], return_inverse=True)
        loop = loop.ravel()
        nl = int(loop.max()) + 1
        cen = np.stack([np.bincount(loop, weights=v[boundary[:, 0], k], minlength=nl) for k in range(3)], 1)
        cen /= np.bincount(loop, minlength=nl)[:, None]
        c, b1, b0 = cen[loop], v[boundary[:, 1]], v[boundary[:, 0]]
        vol += np.bincount(bbody, weights=np.einsum("ij,ij->i", c, np.cross(b1, b0)), minlength=n_bodies)
    return vol / 6.0


def _repair(mesh: trimesh.Trimesh, repairs: list, allowed: bool) -> trimesh.Trimesh:
    n0 = len(mesh.vertices)
    mesh = _weld(mesh)
    merged = n0 - len(mesh.vertices)
    area = mesh.area_faces
    faces = mesh.faces
    degenerate = (area <= 1e-12 * max(mesh.scale, 1e-12) ** 2) | (faces[:, 0] == faces[:, 1]) | \
        (faces[:, 1] == faces[:, 2]) | (faces[:, 0] == faces[:, 2])
    key = np.sort(faces, axis=1)
    order = np.lexsort((key[:, 2], key[:, 1], key[:, 0]))
    sk = key[order]
    duplicate = np.zeros(len(faces), bool)
    duplicate[order[1:]] = np.all(sk[1:] == sk[:-1], axis=1)
    if duplicate.any():
        # a few repeated faces are a writer's slip, repaired; a file whose faces nearly all repeat
        # holds identical copies of one body (2,000 copies were once accepted as one part): refused
        _, mult = np.unique(key[~degenerate], axis=0, return_counts=True)
        if len(mult) and (mult >= 2).mean() > 0.9:
            copies = int(np.median(mult))
            raise errors.SeveralBodies(
                f"the file holds {copies} identical copies of one body (every face repeats {copies} times): "
                "submit one copy", bodies=copies, identical_copies=copies)
    drop = degenerate | duplicate
    needs = merged or drop.any()
    if needs and not allowed:
        raise errors.MeshError("the mesh needs repair (duplicate vertices, degenerate or duplicate faces) "
                               "and repair is disabled")
    if merged:
        repairs.append({"repair": "merged_vertices", "count": int(merged),
                        "message": f"merged {merged} duplicate vertices"})
    if drop.any():
        mesh.update_faces(~drop)
        mesh.remove_unreferenced_vertices()
        if degenerate.any():
            repairs.append({"repair": "removed_degenerate_faces", "count": int(degenerate.sum()),
                            "message": f"removed {int(degenerate.sum())} degenerate (zero-area) faces"})
        if (duplicate & ~degenerate).any():
            c = int((duplicate & ~degenerate).sum())
            repairs.append({"repair": "removed_duplicate_faces", "count": c,
                            "message": f"removed {c} duplicate faces"})
    if len(mesh.faces) and not mesh.is_winding_consistent:
        if not allowed:
            raise errors.MeshError("the faces' winding is inconsistent and repair is disabled")
        before = mesh.faces.copy()
        trimesh.repair.fix_winding(mesh)
        after = mesh.faces
        same = np.zeros(len(after), bool)
        for r in range(3):                                   # the same cyclic order: not flipped
            same |= np.all(np.roll(before, r, axis=1) == after, axis=1)
        area = mesh.area_faces
        # the share of the file's face area the fix turned over: more than half, and the
        # orientation that comes out is the fix's choice, not the file's (see intake_raw)
        mesh.metadata["winding_flipped_share"] = float(area[~same].sum() / max(area.sum(), 1e-300))
        repairs.append({"repair": "fixed_winding", "message": "made the faces' winding consistent"})
    return mesh


def _edge_keys(f: np.ndarray, nv: int) -> np.ndarray:
    """(3m,) int64 key of the undirected edge of every half-edge (v0v1, v1v2, v2v0 per face)."""
    e = f[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2).astype(np.int64)
    return np.minimum(e[:, 0], e[:, 1]) * (nv + 1) + np.maximum(e[:, 0], e[:, 1])


def _weld(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """Merge vertices with identical coordinates (STL stores every corner separately)."""
    v = np.ascontiguousarray(mesh.vertices, dtype=np.float64)
    order = np.lexsort((v[:, 2], v[:, 1], v[:, 0]))
    sv = v[order]
    new = np.ones(len(v), bool)
    new[1:] = np.any(sv[1:] != sv[:-1], axis=1)
    gid = np.cumsum(new) - 1
    remap = np.empty(len(v), np.int64)
    remap[order] = gid
    uv = sv[new]
    # then vertices closer than the merge tolerance (float32 exports scatter one corner over a
    # few nearby coordinates, which leaves slits that open the surface)
    with np.errstate(all="ignore"):
        scale = float(np.ptp(uv, axis=0).max()) if len(uv) > 1 else 0.0
    # (coordinates beyond ~1e15 mm are refused later as non-finite or too large: no near-weld there)
    if len(uv) > 1 and np.isfinite(scale) and 0 < scale < 1e15:
        radius = max(tol.merge, WELD_RELATIVE * scale)
        pairs = cKDTree(uv).query_pairs(radius, output_type="ndarray")
        if len(pairs):
            g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(uv), len(uv)))
            _, lab = connected_components(g, directed=False)
            first = np.full(lab.max() + 1, -1)
            first[lab[::-1]] = np.arange(len(uv))[::-1]         # each cluster keeps its first vertex
            keep = np.unique(first)
            pos = np.full(len(uv), -1)
            pos[keep] = np.arange(len(keep))
            remap = pos[first[lab]][remap]
            uv = uv[keep]
    return trimesh.Trimesh(uv, remap[mesh.faces], process=False, validate=False)


def _close(v: np.ndarray, f: np.ndarray, small: float, allowed: bool):
    """Cap every boundary loop with a fan around its centroid.

    Returns vertices, faces, the virtual-face mask, the number of open rims (large loops,
    caps virtual) and of filled holes (small loops, caps real: a repair).
    """
    directed = f[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
    nv = len(v)
    _, inv, cnt = np.unique(_edge_keys(f, nv), return_inverse=True, return_counts=True)
    boundary = directed[cnt[inv.ravel()] == 1]
    if len(boundary) == 0:
        return v, f, np.zeros(len(f), bool), 0, 0
    g = coo_matrix((np.ones(len(boundary)), (boundary[:, 0], boundary[:, 1])), shape=(nv, nv))
    _, lab = connected_components(g, directed=False)
    loop_of_edge = lab[boundary[:, 0]]
    loops, loop_idx = np.unique(loop_of_edge, return_inverse=True)
    nl = len(loops)
    length = np.bincount(loop_idx, weights=np.linalg.norm(v[boundary[:, 0]] - v[boundary[:, 1]], axis=1),
                         minlength=nl)
    cnt = np.bincount(loop_idx, minlength=nl)
    centre = np.stack([np.bincount(loop_idx, weights=v[boundary[:, 0], k], minlength=nl) for k in range(3)], 1)
    centre /= cnt[:, None]
    is_small = length < small
    if is_small.any() and not allowed:
        raise errors.MeshError(f"the mesh has {int(is_small.sum())} small hole(s) and repair is disabled")
    new_v = np.vstack([v, centre])
    c_idx = nv + loop_idx
    cap = np.stack([c_idx, boundary[:, 1], boundary[:, 0]], axis=1)
    faces = np.vstack([f, cap])
    virtual = np.concatenate([np.zeros(len(f), bool), ~is_small[loop_idx]])
    return new_v, faces, virtual, int((~is_small).sum()), int(is_small.sum())


def _volume(v: np.ndarray, f: np.ndarray) -> float:
    t = v[f]
    return float(np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])).sum() / 6.0)


#: at most this many stable resting faces of the convex hull become orientation candidates
MAX_HULL_CANDIDATES = 8


def _orientation_candidates(v: np.ndarray, f: np.ndarray, virtual: np.ndarray, params: PlanParams) -> list[dict]:
    """The resting orientations to try, in the order spec §2 gives them.

    ``rotation`` given: that one. ``flat``: the largest flat face-cluster down (or the file's
    orientation when there is none). ``auto``: the largest flat face-cluster, then the other
    stable resting faces of the convex hull (:func:`planner.poses.stable_rests`) by the area they
    rest on, then the file's own orientation; duplicates (same down direction) dropped. Every
    candidate carries ``screen``: the facets that overhang under a vertical build (plate
    contact and narrow patches excluded, spec §2 tolerances). Candidates whose screen is empty
    print with planar layers and no tilt at all, so they are tried first (the least tilt),
    keeping the order among themselves and among the others."""
    rot, how = _orientation(v, f, virtual, params)
    cands = [{"rotation": rot, "how": how}]
    if params.rotation is None and params.orientation == "auto":
        try:
            with np.errstate(all="ignore"):
                hull = stable_rests(v, f, ~virtual)
        except Exception:            # a degenerate hull (qhull refuses flat input): no further candidates
            hull = []
        for area, r in hull[:MAX_HULL_CANDIDATES]:
            cands.append({"rotation": r, "how": {"mode": "stable_hull_face", "rest_area": area,
                                                 "down_in_file": (r.T @ [0.0, 0.0, -1.0]).round(9).tolist()}})
        cands.append({"rotation": np.eye(3), "how": {"mode": "file", "reason": "the file's own orientation"}})
        kept: list[dict] = []
        for c in cands:
            down = c["rotation"].T @ np.array([0.0, 0.0, -1.0])
            if all(down @ (k["rotation"].T @ np.array([0.0, 0.0, -1.0])) < 1 - 1e-6 for k in kept):
                kept.append(c)
        cands = kept
    base = Part(vertices=v, faces=f, virtual=virtual)     # normals and areas once, in the file frame
    for c in cands:
        c["screen"] = _screen(base, c["rotation"], params)
    if len(cands) > 1:
        cands.sort(key=lambda c: c["screen"]["area_mm2"] > 0)        # stable: the planar ones first
    return cands


#: above this many downward facets the screen counts them all instead of testing each patch's
#: width (the union of a 200k-facet patch costs ~4 s per candidate; the screen only orders the
#: candidates, the verification decides)
SCREEN_EXACT_MAX_FACES = 50_000


def _screen(base: Part, rot: np.ndarray, params: PlanParams) -> dict:
    """What overhangs when the part (``base``, file frame), rotated by ``rot``, is printed with
    horizontal layers: facets facing more than α down, off the plate by more than plate_contact,
    in patches wider than overhang_feature (spec §2). Its area is what tilt or support must take
    care of.

    Only the rotated normals' and corners' z are needed to find the facets (the facet's normal
    turned by ``rot``, not recomputed from turned corners); the rotated part is built only for
    the patch test of a few facets."""
    from .tolerance import overhang_patches
    z = base.vertices @ rot[2]
    z -= z.min()
    nz = base.face_normals @ rot[2]
    bad = (nz < -np.sin(np.radians(params.overhang_angle)) - 1e-6) & ~base.virtual
    bad &= z[base.faces].max(axis=1) > params.plate_contact
    fids = np.flatnonzero(bad)
    if len(fids) > SCREEN_EXACT_MAX_FACES:
        return {"area_mm2": round(float(base.face_areas[fids].sum()), 6), "patches": None}
    vr = base.vertices @ rot.T
    vr[:, 2] -= vr[:, 2].min()
    part = Part(vertices=vr, faces=base.faces, virtual=base.virtual)
    up = np.tile([0.0, 0.0, 1.0], (len(fids), 1))
    wide = [pt for pt in overhang_patches(part, fids, up, np.zeros(len(fids), np.int64), params.feature_size)
            if not pt.narrow]
    return {"area_mm2": round(float(sum(part.face_areas[pt.faces].sum() for pt in wide)), 6), "patches": len(wide)}


def _orientation(v: np.ndarray, f: np.ndarray, virtual: np.ndarray, params: PlanParams):
    """Rotation (3, 3) taking the file frame to the plate frame, and a description."""
    if params.rotation is not None:
        r = np.asarray(params.rotation, float)
        if r.size == 3:
            rot = Rotation.from_euler("xyz", r, degrees=True).as_matrix()
        else:
            rot = r.reshape(3, 3)
            if not np.allclose(rot @ rot.T, np.eye(3), atol=1e-6) or np.linalg.det(rot) < 0:
                raise errors.ParameterError("rotation: the 3×3 matrix is not a proper rotation")
        return rot, {"mode": "given", "rotation": rot.round(12).tolist()}
    mesh = trimesh.Trimesh(v, f[~virtual], process=False)
    normals, areas, anchors = _flat_clusters(mesh)
    scale = float(np.max(np.ptp(v, axis=0)))
    best = None
    if len(areas):
        # a base must be a supporting plane: nothing of the part below it (hull vertices suffice)
        support = np.zeros(len(areas), bool)
        anchor_off = np.einsum("ij,ij->i", anchors, normals)
        for lo in range(0, len(areas), 64):              # blocks keep the (n, 64) products small
            blk = slice(lo, lo + 64)
            support[blk] = (v @ normals[blk].T).max(axis=0) - anchor_off[blk] <= 1e-6 * scale + 1e-9
        # a base must be a real face of the part, not a sliver: at least 1 % of its surface
        total_area = float(mesh.area_faces.sum())
        cand = np.flatnonzero(support & (areas >= BASE_MIN_AREA_FRACTION * total_area))
        if len(cand):
            amax = areas[cand].max()
            near = cand[areas[cand] >= (1 - BASE_AREA_TIE) * amax]
            # among (near-)equal candidates keep the one closest to the file's own down (-Z)
            best = near[np.argmax(-normals[near, 2])]
    if best is None:
        return np.eye(3), {"mode": "as_is", "reason": "no flat face of at least 1 % of the surface lies on the "
                                                      "convex hull: the file's orientation is kept"}
    m = normals[best]
    rot = trimesh.geometry.align_vectors(m, [0.0, 0.0, -1.0])[:3, :3]
    return rot, {"mode": "largest_flat_base", "base_area": float(areas[best]),
                 "base_normal_in_file": m.round(9).tolist()}


def _flat_clusters(mesh: trimesh.Trimesh):
    """Normals, areas and a point of each set of coplanar faces (same plane within 1e-4 of the size).

    Vectorised: faces are grouped by their quantised unit normal and plane offset.
    """
    n = mesh.face_normals
    area = mesh.area_faces
    ok = area > 0
    if not ok.any():
        return np.zeros((0, 3)), np.zeros(0), np.zeros((0, 3))
    scale = max(float(mesh.scale), 1e-12)
    d = np.einsum("ij,ij->i", n, mesh.triangles_center)
    q = np.round(n * 1e4).astype(np.int64) + 2 ** 14                 # 15 bits each
    qd = np.clip(np.round(d / scale * 1e4).astype(np.int64), -2 ** 16, 2 ** 16) + 2 ** 16   # 17 bits
    key = (((q[:, 0] << 15 | q[:, 1]) << 15 | q[:, 2]) << 17 | qd)[ok]
    _, inv = np.unique(key, return_inverse=True)
    inv = inv.ravel()
    k = inv.max() + 1
    areas = np.bincount(inv, weights=area[ok], minlength=k)
    normals = np.stack([np.bincount(inv, weights=(n[ok, j] * area[ok]), minlength=k) for j in range(3)], 1)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    centres = np.stack([np.bincount(inv, weights=(mesh.triangles_center[ok, j] * area[ok]), minlength=k)
                        for j in range(3)], 1) / areas[:, None]
    top = np.argsort(areas)[-128:]
    return normals[top], areas[top], centres[top]
