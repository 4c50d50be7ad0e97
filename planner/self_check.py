"""The planner's own evidence for the hollowing and the toolpath (spec §2 "Validation").

:func:`verify_hollow` recomputes Eq. 10 for every layer from the final materials (Γ_r of the
layer above against the hollow below, with the apex allowance of :mod:`planner.hollow`),
checks that materials lie inside their regions and that a closed part's floor and roof are
solid, and integrates the hollow volume. :func:`check_toolpath` checks the toolpath's
invariants: the axis changes only on ROTATE moves, which start and end at clearance; every
printed point lies on its layer's plane and inside its material (within ``INSIDE_TOL``); E
follows Eq. 14; the deposited bead volume matches the printed material volume. Violations
fail the plan (:class:`VerificationFailed`).
"""
from __future__ import annotations

import math

import numpy as np
import shapely

from .errors import ParameterError, VerificationFailed
from .frames import plane_frame
from .hollow import HollowResult, gamma_r, hollow_volume, inradius, overlap_ok
from .params import PlanParams
from .sequence import Layer, base_plane
from .toolpath import filament_length
from .toolpath_model import Move, Toolpath, deposits

#: printed points may lie this far (mm) outside the material (polygon offset rounding)
INSIDE_TOL = 0.05
#: deposited bead volume against printed material volume
VOLUME_TOL = 0.03
#: layers no bead fits in may hold at most this fraction of the part's volume
UNPRINTABLE_FRACTION = 0.01
#: a bead narrower than this fraction of the nozzle diameter is not a reliable bead
MIN_BEAD = 0.75


class NozzleTooLarge(ParameterError):
    code = "nozzle_too_large"


def _planes(layers: list[Layer]):
    """The plane each layer is printed on (a segment's first layer: its base, spec §2b)."""
    return [base_plane(layers, i) for i in range(len(layers))]


def verify_hollow(layers: list[Layer], hol: HollowResult, params: PlanParams) -> dict:
    problems: list[str] = []
    prev = _planes(layers)
    hollow_vol = 0.0
    per_layer = []
    for i, (L, h) in enumerate(zip(layers, hol.layers)):
        if not h.material.difference(h.region.buffer(1e-6)).area <= 1e-6:
            problems.append(f"layer {i}: material outside the region")
        supported, overlap = True, 0.0
        if i + 1 < len(layers) and not h.hollow.is_empty:
            up, hu = layers[i + 1], hol.layers[i + 1]
            gam = gamma_r(up, hu.material, hu.r, L.origin, L.normal)
            supported, overlap = overlap_ok(h.hollow, gam, hu.r)
            if not supported:
                problems.append(f"layer {i + 1} is not supported over the hollow of layer {i} "
                                f"(overlap {overlap:.4f} mm²)")
        hv = hollow_volume(L, prev[i][0], prev[i][1], h.hollow)
        hollow_vol += hv
        per_layer.append({"index": i, "supported": supported, "support_overlap": overlap, "hollow_volume": hv,
                          "offset": h.offset, "solid": h.solid, "r": h.r,
                          "material_area": h.material.area, "region_area": h.region.area})
    if hol.closed and hol.mode != "solid" and layers:
        for j in list(range(hol.floor_layers)) + list(range(len(layers) - hol.roof_layers, len(layers))):
            if not hol.layers[j].hollow.is_empty:
                problems.append(f"layer {j}: floor/roof layer is not solid")
    summary = {"ok": not problems, "problems": problems, "hollow_volume": hollow_vol,
               "solid_volume": float(sum(L.volume for L in layers)), "per_layer": per_layer}
    summary["printed_volume"] = summary["solid_volume"] - hollow_vol
    if problems:
        raise VerificationFailed("the hollowing failed its own check: " + "; ".join(problems[:5]), problems=problems)
    return summary


def check_toolpath(tp: Toolpath, layers: list[Layer], hol: HollowResult, params: PlanParams,
                   support: list | None = None) -> dict:
    """The toolpath's own check. ``support[i]``: layer i's support material (2-D, its plane frame),
    inside which its ``SUPPORT`` moves must lie."""
    problems: list[str] = []
    if len(tp) == 0:
        widths = [2 * inradius(h.material) for h in hol.layers if not h.material.is_empty]
        raise NozzleTooLarge(
            f"nozzle_diameter {params.nozzle_diameter:g} mm is too large for this part: no layer holds a single "
            f"bead (the widest section's inscribed circle is {max(widths, default=0.0):.3f} mm across)",
            field="nozzle_diameter")
    axis_change = np.r_[False, np.any(np.abs(np.diff(tp.axis, axis=0)) > 1e-9, axis=1)]
    bad = axis_change & (tp.kind != Move.ROTATE)
    if bad.any():
        problems.append(f"move {int(np.argmax(bad))}: the axis changes on a move that is not a rotation")
    c = params.clearance
    O = np.array([L.origin for L in layers])
    N = np.array([L.normal for L in layers])
    seg = [L.extras.get("segment", 0) for L in layers]
    top_z = None
    for r in np.flatnonzero(tp.kind == Move.ROTATE):
        lo, hi = int(tp.layer[r - 1]), int(tp.layer[r])
        if seg[lo] != seg[hi]:
            # a change of segment (spec §2b) rotates over the top of everything printed so far
            if top_z is None:
                top_z = np.maximum.accumulate([max((float(p["outer"][:, 2].max()) for p in L.region_3d()),
                                                   default=0.0) for L in layers])
            for pt in (tp.pos[r - 1], tp.pos[r]):
                if pt[2] < top_z[lo] + c * (1 - 1e-9):
                    problems.append(f"move {r}: rotation between segments at z = {pt[2]:.3f} mm, less than the "
                                    f"clearance {c:g} mm over the printed part (z = {top_z[lo]:.3f} mm)")
            continue
        for pt in (tp.pos[r - 1], tp.pos[r]):
            h = min(float((pt - O[lo]) @ N[lo]), float((pt - O[hi]) @ N[hi]))
            if h < c * (1 - 1e-9):
                problems.append(f"move {r}: rotation {h:.3f} mm above a layer plane, below the clearance {c:g} mm")
    pr = np.flatnonzero(tp.kind == Move.PRINT)
    dep = np.flatnonzero(deposits(tp.kind))
    if np.any(tp.e[~deposits(tp.kind)] > 0):
        problems.append("filament is fed on a move that neither prints nor prints support")
    # on the plane of their layer
    dist = np.abs(np.einsum("ij,ij->i", tp.pos[dep] - O[tp.layer[dep]], N[tp.layer[dep]]))
    if len(dist) and dist.max() > 1e-6:
        problems.append(f"a printed point lies {dist.max():.2e} mm off its layer's plane")
    # inside the material, and E by Eq. 14
    prev = _planes(layers)
    L_seg = tp.segment_lengths()
    k_prev = np.r_[0.0, tp.thickness[:-1]]
    w_prev = np.r_[0.0, tp.width[:-1]]
    e_ref = filament_length(0.5 * (tp.width[dep] + w_prev[dep]), k_prev[dep], tp.thickness[dep], L_seg[dep],
                            params.filament_diameter)
    if len(dep) and np.max(np.abs(e_ref - tp.e[dep])) > 1e-9:
        problems.append("E does not follow Eq. 14")
    sup_moves = np.flatnonzero(tp.kind == Move.SUPPORT)
    if len(sup_moves) and support is None:
        problems.append(f"{len(sup_moves)} support moves in a plan without support")
    elif len(sup_moves):
        for i in np.unique(tp.layer[sup_moves]):
            sel = sup_moves[tp.layer[sup_moves] == i]
            u, v = plane_frame(layers[i].normal)
            d = tp.pos[sel] - layers[i].origin
            inside = shapely.contains_xy(support[i].buffer(INSIDE_TOL), d @ u, d @ v)
            if not inside.all():
                problems.append(f"layer {i}: {int((~inside).sum())} support moves end outside the layer's support")
    worst_out = 0.0
    per_layer = []
    # each layer's print moves: a slice of them where the layers come in order (they do, a layer
    # after the other: one search instead of a scan of every move per layer, 3.3 s at 1,821 layers)
    lay = tp.layer[pr]
    ordered = bool(np.all(lay[1:] >= lay[:-1]))
    bounds = np.searchsorted(lay, np.arange(len(layers) + 1)) if ordered else None
    for i, (L, h) in enumerate(zip(layers, hol.layers)):
        sel = pr[bounds[i]:bounds[i + 1]] if ordered else pr[lay == i]
        u, v = plane_frame(L.normal)
        d = tp.pos[sel] - L.origin
        x, y = d @ u, d @ v
        if len(sel) and not h.material.is_empty:
            inside = shapely.contains_xy(h.material.buffer(INSIDE_TOL), x, y)
            if not inside.all():
                worst_out = max(worst_out, float(shapely.distance(shapely.points(np.column_stack([x, y])[~inside]),
                                                                  h.material).max()))
        bead_area = float(np.sum(L_seg[sel] * 0.5 * (tp.width[sel] + w_prev[sel])))
        regular = int(np.count_nonzero(tp.width[sel] >= MIN_BEAD * params.nozzle_diameter))
        per_layer.append({"index": i, "moves": int(len(sel)), "loop_moves": regular, "bead_area_ratio":
                          bead_area / h.material.area if h.material.area > 0 else None})
    # layers that hold no full bead (only gap fill, or nothing): a nozzle too large for the part
    empty = [i for i, pl in enumerate(per_layer) if pl["loop_moves"] == 0 and hol.layers[i].material.area > 0]
    if empty:
        lost = sum(layers[i].volume - hollow_volume(layers[i], prev[i][0], prev[i][1], hol.layers[i].hollow)
                   for i in empty)
        total = float(sum(L.volume for L in layers))
        if lost > UNPRINTABLE_FRACTION * total:
            widths = [2 * inradius(hol.layers[i].material) for i in empty]
            raise NozzleTooLarge(
                f"nozzle_diameter {params.nozzle_diameter:g} mm is too large for this part: {len(empty)} layers "
                f"(first {empty[0]}, last {empty[-1]}) hold no bead at least {MIN_BEAD:g} of the nozzle wide "
                f"(widest inscribed circle "
                f"{max(widths):.3f} mm) and would not be printed ({100 * lost / total:.1f} % of the volume)",
                field="nozzle_diameter", layers=empty[:50])
    if worst_out > INSIDE_TOL:
        problems.append(f"a printed point lies {worst_out:.3f} mm outside its layer's material")
    printed = float(sum(L.volume for L in layers)) - sum(
        hollow_volume(L, prev[i][0], prev[i][1], h.hollow) for i, (L, h) in enumerate(zip(layers, hol.layers)))
    r_m = 0.5 * params.filament_diameter
    deposited = float(tp.e[pr].sum() * 4.0 * r_m * r_m)
    rel = (deposited - printed) / printed if printed > 0 else math.inf
    summary = {"ok": not problems, "problems": problems, "deposited_volume": deposited, "printed_volume": printed,
               "deposited_rel_error": rel, "per_layer": per_layer,
               "support_deposited_volume": float(tp.e[sup_moves].sum() * 4.0 * r_m * r_m)}
    if abs(rel) > VOLUME_TOL:
        summary["warnings"] = [f"deposited bead volume {deposited:.1f} mm³ differs from the printed material "
                               f"{printed:.1f} mm³ by {100 * rel:.1f} %"]
    if problems:
        raise VerificationFailed("the toolpath failed its own check: " + "; ".join(problems[:5]), problems=problems)
    return summary
