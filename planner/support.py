"""Support material where no direction is support-free (spec §2c, beyond the paper).

Input: the finished sequence and the overhang patches its verification found (spec §2
tolerances: plate contact and feature size already applied, so only real overhangs remain).
A patch facet deposited by layer L is held from the layer below, L − 1: its triangle is moved
along L's normal onto L − 1's plane, and the union of these footprints, minus the part's own
section there, is that layer's support. Support then reaches down, layer by layer, along
each layer's normal onto the plane below, minus the part's section there, until it stands on
the part or, at the first layer, on the plate. Every support layer lies on a layer plane of
the part, so the nozzle prints it with the layer, at the layer's thickness.

The parts of a support layer right under the part's material of the next layers (two layers,
``INTERFACE_LAYERS``) are its interface, printed dense; the rest is sparse lines at
``support_density``. Both are one move kind, ``SUPPORT`` (:mod:`planner.toolpath_model`).

:func:`verify_support` checks what ``tools/check_plan.py --support`` checks, independently of
how the support was built: each support layer, moved onto the plane below, rests on that
layer's section or support (it may step out by k·tan α plus half a bead), and every overhang
patch has at least 95 % of its facets' centroids, moved onto the plane below along their layer's
normal, within half a bead of the support there.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.affinity import affine_transform
from shapely.geometry import Polygon
from shapely.geometry.base import BaseGeometry

from .errors import SupportImpossible, VerificationFailed
from .frames import plane_frame
from .hollow import projection_affine
from .params import PlanParams
from .part import Part
from .sequence import Layer
from .tolerance import Patch
from .unite import union_all

#: support layers right under the part's material that are printed dense (the interface)
INTERFACE_LAYERS = 2
#: support pieces smaller than this (mm²) are not printed
MIN_AREA = 1e-3
#: share of a patch's facets that must stand on support (tools/check_plan.py)
HELD_SHARE = 0.95
#: share of a support layer's area that may lie beyond what holds it (tools/check_plan.py)
LOOSE_SHARE = 1e-2


@dataclass
class SupportPlan:
    """Per layer (in the sequence's order), 2-D in the layer's plane frame at its origin."""

    polygons: list[BaseGeometry]
    interface: list[BaseGeometry]
    stats: dict = field(default_factory=dict)

    @property
    def any(self) -> bool:
        return any(not g.is_empty for g in self.polygons)

    @classmethod
    def none(cls, n_layers: int) -> SupportPlan:
        return cls([Polygon()] * n_layers, [Polygon()] * n_layers, {"layers": 0, "volume_mm3": 0.0, "patches": 0})


def _plane(L: Layer | None) -> tuple[np.ndarray, np.ndarray]:
    if L is None:
        return np.zeros(3), np.array([0.0, 0.0, 1.0])
    return np.asarray(L.origin, float), np.asarray(L.normal, float)


def polygonal(g: BaseGeometry) -> BaseGeometry:
    """Only the polygons (area above MIN_AREA) of a Boolean's result, valid, as one geometry."""
    if g.is_empty:
        return Polygon()
    parts = [p for p in shapely.get_parts(shapely.make_valid(g)) if p.geom_type in ("Polygon", "MultiPolygon")]
    parts = [q for p in parts for q in shapely.get_parts(p) if q.area > MIN_AREA]
    return union_all(parts) if parts else Polygon()


def _region(L: Layer) -> BaseGeometry:
    polys = [p.to_shapely() for p in L.polygons]
    return union_all(shapely.make_valid(np.array(polys, dtype=object))) if polys else Polygon()


def _footprints(part: Part, layers: list[Layer], faces: np.ndarray, over_n: np.ndarray,
                over_layer: np.ndarray) -> dict[int, BaseGeometry]:
    """Per layer j, the union of the given facets' triangles deposited by layer j + 1, moved along
    that layer's normal onto layer j's plane (2-D in j's frame)."""
    out: dict[int, BaseGeometry] = {}
    tri = part.triangles
    for L in np.unique(over_layer[faces]):
        fs = faces[over_layer[faces] == L]
        o0, n0 = _plane(layers[L - 1])
        n = over_n[fs[0]]
        u0, v0 = plane_frame(n0)
        t = tri[fs]                                              # (m, 3, 3)
        h = ((t - o0) @ n0) / float(n @ n0)
        p = t - h[:, :, None] * n[None, None, :]
        xy = np.stack([(p - o0) @ u0, (p - o0) @ v0], axis=-1)
        polys = shapely.polygons(np.concatenate([xy, xy[:, :1]], axis=1))
        polys = polys[shapely.area(polys) > 1e-12]
        if len(polys):
            # a hair of buffer closes the slivers between neighbouring triangles
            out[int(L) - 1] = union_all(shapely.make_valid(polys)).buffer(1e-4)
    return out


def first_layer_patches(patches: list[Patch], over_layer: np.ndarray) -> list[Patch]:
    """The patches too much of which the first layer deposits for support to hold them (nothing
    stands under the first layer but the plate it lies on)."""
    return [pt for pt in patches if (over_layer[pt.faces] == 0).mean() > 1.0 - HELD_SHARE]


def plan_support(part: Part, layers: list[Layer], patches: list[Patch], over_n: np.ndarray,
                 over_layer: np.ndarray, params: PlanParams) -> SupportPlan:
    """The support of every real overhang patch (see the module docstring). Raises
    :class:`SupportImpossible` when a patch lies in the first layer (nothing below it but the
    plate, which the first layer itself covers) or support would be printed where the planes
    below cross (negative thickness)."""
    m = len(layers)
    if not patches:
        return SupportPlan.none(m)
    faces = np.concatenate([pt.faces for pt in patches])
    first = first_layer_patches(patches, over_layer)
    if first:
        d = first[0].describe(part)
        raise SupportImpossible(
            f"an overhang patch of {d['faces']} facets ({d['area_mm2']:.3g} mm² around {tuple(d['centre'])}) "
            f"is deposited by the first layer: support cannot stand under it (lay the part on another face, "
            f"or raise plate_contact = {params.plate_contact:g} mm if it is a first-layer squish)",
            layer=0, patch=d, reason="first_layer")
    foot = _footprints(part, layers, faces[over_layer[faces] > 0], over_n, over_layer)
    regions = [_region(L) for L in layers]
    sup: list[BaseGeometry] = [Polygon()] * m
    carried: BaseGeometry = Polygon()
    kmin = params.k_min
    worst_k = [math.inf, -math.inf]
    for j in range(max(foot) if foot else -1, -1, -1):
        need = carried
        if j in foot:
            need = need.union(foot[j]) if not need.is_empty else foot[j]
        if need.is_empty:
            carried = Polygon()
            continue
        s = polygonal(need.difference(regions[j]))
        if s.is_empty:
            carried = Polygon()
            continue
        sup[j] = s
        # thickness of the support layer against the plane below it
        o, n = _plane(layers[j])
        po, pn = _plane(layers[j - 1] if j > 0 else None)
        u, v = plane_frame(n)
        xy = shapely.get_coordinates(s.boundary)
        pts = o + xy[:, :1] * u + xy[:, 1:2] * v
        k = ((pts - po) @ pn) / float(n @ pn)
        worst_k = [min(worst_k[0], float(k.min())), max(worst_k[1], float(k.max()))]
        if k.min() < 0.5 * kmin or k.max() > params.nozzle_diameter:
            bad = xy[np.argmin(k) if k.min() < 0.5 * kmin else np.argmax(k)]
            where = (o + bad[0] * u + bad[1] * v).round(3).tolist()
            raise SupportImpossible(
                f"layer {j}: support would be {k.min():.3f}–{k.max():.3f} mm thick against the plane below "
                f"(around {tuple(where)}): the layer planes tilt apart there, and support cannot be printed "
                f"where they do", layer=j, reason="planes_cross", k_min=float(k.min()), k_max=float(k.max()))
        if j > 0:
            carried = polygonal(affine_transform(s, projection_affine(layers[j], po, pn)))
    interface = _interface(layers, regions, sup)
    volume = 0.0
    for j, s in enumerate(sup):
        if not s.is_empty:
            volume += s.area * _mean_k(layers, j, s)
    stats = {"layers": int(sum(not s.is_empty for s in sup)), "patches": len(patches),
             "volume_mm3": volume, "area_mm2": float(sum(s.area for s in sup)),
             "thickness_min": worst_k[0] if np.isfinite(worst_k[0]) else None,
             "thickness_max": worst_k[1] if np.isfinite(worst_k[1]) else None,
             "overhangs": [pt.describe(part) for pt in patches[:20]]}
    return SupportPlan(sup, interface, stats)


def _mean_k(layers: list[Layer], j: int, s: BaseGeometry) -> float:
    o, n = _plane(layers[j])
    po, pn = _plane(layers[j - 1] if j > 0 else None)
    u, v = plane_frame(n)
    c = s.centroid
    x = o + c.x * u + c.y * v
    return float(((x - po) @ pn) / float(n @ pn))


def _interface(layers: list[Layer], regions: list[BaseGeometry], sup: list[BaseGeometry]) -> list[BaseGeometry]:
    """Per layer, the support right under the part's section of the next INTERFACE_LAYERS layers."""
    out: list[BaseGeometry] = []
    for j, s in enumerate(sup):
        if s.is_empty:
            out.append(Polygon())
            continue
        o, n = _plane(layers[j])
        under: list[BaseGeometry] = []
        for d in range(1, INTERFACE_LAYERS + 1):
            if j + d >= len(layers):
                break
            Lh = layers[j + d]
            under.append(shapely.make_valid(affine_transform(regions[j + d], projection_affine(Lh, o, n))))
        hit = polygonal(s.intersection(union_all(under))) if under else Polygon()
        out.append(hit)
    return out


def verify_support(part: Part, layers: list[Layer], sp: SupportPlan, patches: list[Patch], over_n: np.ndarray,
                   over_layer: np.ndarray, params: PlanParams) -> dict:
    """The checks of ``tools/check_plan.py --support`` on the support (module docstring).
    Raises :class:`VerificationFailed` on any violation."""
    R0 = params.nozzle_diameter
    tan_a = math.tan(math.radians(params.overhang_angle))
    problems: list[str] = []
    regions = [_region(L) for L in layers]
    loose_layers = 0
    for j, s in enumerate(sp.polygons):
        if s.is_empty or j == 0:
            continue                                     # the first layer's support stands on the plate
        o, n = _plane(layers[j])
        po, pn = _plane(layers[j - 1])
        g = shapely.make_valid(affine_transform(s, projection_affine(layers[j], po, pn)))
        base = regions[j - 1] if sp.polygons[j - 1].is_empty else regions[j - 1].union(sp.polygons[j - 1])
        k_lo = max(layers[j].k_min, 0.0)
        loose = g.difference(base.buffer(k_lo * tan_a + 0.5 * R0)).area
        if loose > LOOSE_SHARE * max(g.area, 1e-9):
            loose_layers += 1
            if loose_layers <= 3:
                problems.append(f"layer {j}: {loose:.3g} mm² of support stand on nothing below")
    cent = part.centroids
    # each patch facet's centroid, moved along its layer's normal onto the plane below, against
    # that layer's support grown by half a bead (one vectorised test per layer)
    faces = np.concatenate([pt.faces for pt in patches]) if patches else np.zeros(0, np.int64)
    held_face = np.zeros(len(part.faces), bool)
    for L in np.unique(over_layer[faces]):
        if L <= 0 or sp.polygons[L - 1].is_empty:
            continue
        fs = faces[over_layer[faces] == L]
        po, pn = _plane(layers[L - 1])
        n = over_n[fs]
        x = cent[fs] - (((cent[fs] - po) @ pn) / (n @ pn))[:, None] * n
        u, v = plane_frame(pn)
        held_face[fs] = shapely.contains_xy(sp.polygons[L - 1].buffer(0.5 * R0), (x - po) @ u, (x - po) @ v)
    held_patches = 0
    for pt in patches:
        held = int(held_face[pt.faces].sum())
        if held >= HELD_SHARE * len(pt.faces):
            held_patches += 1
        else:
            d = pt.describe(part)
            problems.append(f"an overhang patch of {d['faces']} facets around {tuple(d['centre'])} stands on support "
                            f"at only {held} of its facets")
    summary = {"patches": len(patches), "held_patches": held_patches, "loose_layers": loose_layers,
               "problems": problems, "ok": not problems}
    if problems:
        raise VerificationFailed("the support failed its own check: " + "; ".join(problems[:5]), problems=problems)
    return summary


def hatch(geom: BaseGeometry, spacing: float, angle_deg: float, inset: float) -> list[np.ndarray]:
    """Parallel lines ``spacing`` apart at ``angle_deg`` filling ``geom`` shrunk by ``inset``
    (2-D), as (2, 2) arrays in boustrophedon order (every other line reversed)."""
    if geom.is_empty:
        return []
    g = geom.buffer(-inset) if inset > 0 else geom
    if g.is_empty:
        g = geom                                    # a piece thinner than a bead: one line through it
    a = math.radians(angle_deg)
    c, s = math.cos(a), math.sin(a)
    # rotate by -angle so the lines are horizontal
    # (a rotation can make nearly touching pieces overlap by a rounding: repair, or GEOS answers garbage)
    gr = shapely.make_valid(affine_transform(g, [c, s, -s, c, 0.0, 0.0]))
    x0, y0, x1, y1 = gr.bounds
    ys = np.arange(y0 + 0.5 * spacing, y1, spacing)
    if not len(ys):
        ys = np.array([0.5 * (y0 + y1)])
    lines = shapely.linestrings(np.stack([np.stack([np.full(len(ys), x0 - 1.0), ys], axis=1),
                                          np.stack([np.full(len(ys), x1 + 1.0), ys], axis=1)], axis=1))
    cut = shapely.intersection(lines, gr)
    out: list[np.ndarray] = []
    for row, piece in enumerate(cut):
        segs = [p for p in shapely.get_parts(piece) if p.geom_type == "LineString" and p.length > 1e-6]
        segs.sort(key=lambda p: p.coords[0][0])
        if row % 2:
            segs = segs[::-1]
        for p in segs:
            xy = np.asarray(p.coords)[[0, -1]]
            if row % 2:
                xy = xy[::-1]
            # rotate back by +angle
            out.append(np.column_stack([c * xy[:, 0] - s * xy[:, 1], s * xy[:, 0] + c * xy[:, 1]]))
    return out


def support_paths(sp: SupportPlan, j: int, params: PlanParams) -> list[np.ndarray]:
    """Layer j's support toolpath (2-D in its plane frame): dense lines (one bead apart) on the
    interface, sparse lines at ``support_density`` elsewhere, crossing at 90° from layer to layer."""
    s = sp.polygons[j]
    if s.is_empty:
        return []
    w1 = params.nozzle_diameter
    angle = 45.0 + 90.0 * (j % 2)
    face = sp.interface[j]
    rest = polygonal(s.difference(face)) if not face.is_empty else s
    return (hatch(face, w1, angle, 0.5 * w1) if not face.is_empty else []) + \
        hatch(rest, w1 / params.support_density, angle, 0.5 * w1)
