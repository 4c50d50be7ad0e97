"""The planner's own check of a finished sequence (spec §2 "Validation").

Recomputes from the layers and the part: thickness range of every layer's section along its
normal, the overhang of every facet between consecutive planes near the layer, the volume
balance, the order of t and the coverage of the top. Any violation fails the plan.

The facet rule takes the two tolerances of spec §2 exactly as ``tools/check_plan.py`` does:
facets within ``plate_contact`` of the plate rest on it, and the overhanging facets of all
layers are grouped into edge-connected patches, of which only those holding a disc of
``overhang_feature`` are overhangs (:mod:`planner.tolerance`); the others are reported as
tessellation noise.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from .constants import tol
from .errors import VerificationFailed
from .grid import FaceGrid
from .neighbourhood import plate_faces
from .params import PlanParams
from .part import Part
from .sequence import Layer
from .tolerance import overhang_patches

TOL = 1e-4


def verify_layers(part: Part, layers: list[Layer], params: PlanParams, support: bool = False) -> dict:
    """The check of the module docstring; raises :class:`VerificationFailed` on any violation.

    With ``support`` (spec §2c: the sequence left overhangs to support material) the real
    overhang patches are not violations here: they are returned under the key ``"_overhang"``
    as ``(patches, over_n, over_layer)`` for :mod:`planner.support`, which must hold every one
    of them (:func:`planner.support.verify_support`), and described under ``"overhangs"``."""
    kmin, kmax = params.k_min, params.k_max
    sin_a = math.sin(math.radians(params.overhang_angle))
    real = ~part.virtual & ~plate_faces(part, params.plate_contact)
    cent, fn = part.centroids, part.face_normals
    edge = float(np.median(part.edge_lengths))
    grid = part.meta.get("_grid") or FaceGrid.build(part)
    part.meta["_grid"] = grid
    prev_o, prev_n, prev_t = np.zeros(3), np.array([0.0, 0.0, 1.0]), -1.0
    problems: list[str] = []
    worst_dot = 1.0
    # facets that break the facet rule, with the normal and index of the (last) layer depositing them
    over_n = np.zeros((len(part.faces), 3))
    over_layer = np.full(len(part.faces), -1, np.int64)
    for L in layers:
        n = L.normal
        pts = np.vstack([np.vstack([p["outer"]] + p["holes"]) for p in L.region_3d()]) if L.polygons else None
        if pts is None or not len(pts):
            problems.append(f"layer {L.index}: empty region")
            continue
        k = ((pts - prev_o) @ prev_n) / (n @ prev_n)
        if k.min() < kmin - TOL or k.max() > kmax + TOL:
            problems.append(f"layer {L.index}: thickness {k.min():.4f}–{k.max():.4f} outside [{kmin:g}, {kmax:g}]")
        # only faces whose centroid can be near the region matter: a box query on the face grid
        reach = kmax + 3 * edge
        cand = grid.faces_in_box(pts.min(axis=0) - reach, pts.max(axis=0) + reach)
        cc = cent[cand]
        between = (((cc - prev_o) @ prev_n) >= -1e-3) & (((cc - L.origin) @ n) <= 1e-3) & real[cand]
        idx = cand[between]
        if len(idx):
            near = np.isfinite(cKDTree(pts).query(cent[idx], distance_upper_bound=kmax + 3 * edge)[0])
            d = fn[idx[near]] @ n
            if len(d):
                worst_dot = min(worst_dot, float(d.min()))
                bad = idx[near][d < -sin_a - 1e-6]
                over_n[bad] = n
                over_layer[bad] = L.index
        if L.t <= prev_t:
            problems.append(f"layer {L.index}: t does not increase ({L.t} after {prev_t})")
        prev_o, prev_n, prev_t = L.origin, n, L.t
    over = np.flatnonzero(over_layer >= 0)
    patches = overhang_patches(part, over, over_n[over], over_layer[over], params.feature_size)
    noise = [pt for pt in patches if pt.narrow]
    real = [pt for pt in patches if not pt.narrow]
    for pt in ([] if support else real[:5]):
        dsc = pt.describe(part)
        worst = float((fn[pt.faces] * over_n[pt.faces]).sum(axis=1).min())
        problems.append(f"layers {dsc['layers'][0]}–{dsc['layers'][1]}: an overhang patch of {dsc['faces']} facets "
                        f"({dsc['area_mm2']:.3g} mm² around {tuple(dsc['centre'])}) faces "
                        f"{math.degrees(math.asin(min(1.0, -worst))):.3f}° below its layers (limit "
                        f"{params.overhang_angle:g}°) and is wider than overhang_feature = {params.feature_size:g} mm")
    above = float(((part.vertices - prev_o) @ prev_n).max()) if layers else math.inf
    # the sequence ends with a plane tol.top below the top: a limit under it (k_min < 2 µm) would
    # refuse every plan (2000 layers of a 30 mm cylinder did); tools/check_plan.py takes 0.5·k_max
    if above > max(0.5 * kmin, 2.0 * tol.top):
        problems.append(f"the part reaches {above:.4f} mm above the last plane")
    vol = float(sum(L.volume for L in layers))
    rel = abs(vol - part.volume) / part.volume
    if rel > 0.005:
        problems.append(f"layer volumes sum to {vol:.2f} mm³ against the part's {part.volume:.2f} mm³")
    summary = {"layers": len(layers), "volume_sum": vol, "part_volume": part.volume, "volume_rel_error": rel,
               "worst_overhang_dot": worst_dot, "above_last_plane": above, "problems": problems,
               "overhang_noise": {"patches": len(noise), "facets": int(sum(len(pt.faces) for pt in noise)),
                                  "feature_mm": params.feature_size, "plate_contact_mm": params.plate_contact},
               "ok": not problems}
    if support:
        summary["overhangs"] = {"patches": len(real), "facets": int(sum(len(pt.faces) for pt in real)),
                                "area_mm2": float(sum(part.face_areas[pt.faces].sum() for pt in real))}
        summary["_overhang"] = (real, over_n, over_layer)
    if problems:
        raise VerificationFailed("the plan failed its own check: " + "; ".join(problems[:5]), problems=problems)
    return summary
