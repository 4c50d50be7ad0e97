"""Support-free hollowing (paper §2.3, §4.3; spec §2): split each layer's region R(S) into
material M(S) and hollow H(S), top-down, so that every layer rests on the one below.

Frames: every polygon here is 2-D in its own layer's plane frame (:func:`planner.frames.plane_frame`
at the layer's origin), millimetres.

Support rule (Eq. 10–11). Γ(S) is M(S) projected along −n(S) onto the plane of the layer
below S0; Γ_r(S) is Γ(S) shrunk by r = min_{p∈S} k_p·sin α. S is supported when
Γ_r(S) ∩ H(S0) = ∅. The rule is applied with one named allowance, the dome's apex: a
hollow piece under Γ_r(S) is accepted when its area is below ``APEX_AREA`` of Γ_r(S) *and*
no disc of radius r fits in it (every point of it is within r of material of S0, so S
bridges it by the same self-support the relaxation r stands for). Without it a hollow under
a solid roof could never start; with it the hollow grows by r per layer going down, which
is the self-supporting dome of spec §2.

Modes:
- ``paper``   H(S0) = R(S0) offset inwards by one distance l0 (Eq. 12: the smallest l0 in
              [l_L, l_U] that keeps the layer above supported, found by bisection; l_U is
              the largest inscribed radius, beyond it the offset is empty and the layer solid).
- ``maximal`` H(S0) = offset(R(S0), −l_L) − Γ_r(S), united with the paper hollow computed
              against the same Γ_r(S) (which carries the apex), so it never hollows less.
- ``solid``   H = ∅.
Closed meshes keep a solid floor and roof of at least ``shell_thickness`` (accumulated
minimum layer thickness); open meshes have no roof.

Printability: material narrower than a bead (w1 = R0) cannot be filled by contour-parallel
loops, so thin strands of M are widened to one bead (this only adds material, so support is
kept), and the hollow is what is left.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely import affinity
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry

from . import slab
from .frames import plane_frame
from .params import PlanParams
from .part import Part
from .sequence import Layer
from .unite import union_all

#: the apex allowance: overlap area below this fraction of Γ_r(S) (check_plan allows 1e-3)
APEX_AREA = 2e-4
#: the hollowing pass keeps to this fraction of the apex allowance (margin for rounding)
APEX_MARGIN = 0.8
#: overlaps below this area (mm²) are numerical residue whatever the size of Γ_r
APEX_FLOOR = 1e-9
#: the maximal hollow keeps this far (mm) from Γ_r, so Boolean residue never overlaps it
CLEAR = 1e-5
#: resolution of the bisection on the offset l0 (mm)
OFFSET_RESOLUTION = 2e-3
#: regions are simplified by this much (mm) before the offsets of the bisection
SIMPLIFY = 2e-3
#: pieces of hollow or material smaller than this (mm²) are dropped as numerical dust
DUST_AREA = 1e-4
#: coordinates of regions are snapped to this grid (mm) so Booleans stay robust
GRID = 1e-7
#: hollow slits narrower than twice this (mm) are closed (material gains at most this much)
SLIT = 2e-3
#: segments per quarter circle in polygon offsets
QUAD_SEGS = 4

EMPTY = Polygon()


@dataclass
class HollowLayer:
    """Hollowing of one layer (2-D, the layer's plane frame).

    region   : R(S)
    material : M(S), what is printed
    hollow   : H(S) = R(S) − M(S)
    offset   : l0 of the paper mode (mm), None where the layer is solid
    r        : relaxation r = k_min·sin α of this layer (mm)
    solid    : why the layer is solid ("floor", "roof", "mode", "unsupported", "") — "" when hollow
    support_overlap : area (mm²) of Γ_r(layer above) ∩ H(S) (0, or within the apex allowance)
    """

    region: BaseGeometry
    material: BaseGeometry
    hollow: BaseGeometry
    offset: float | None
    r: float
    solid: str = ""
    support_overlap: float = 0.0
    extras: dict = field(default_factory=dict)


@dataclass
class HollowResult:
    layers: list[HollowLayer]
    mode: str
    closed: bool
    floor_layers: int
    roof_layers: int
    stats: dict


def layer_region(L: Layer) -> BaseGeometry:
    """R(S) as one valid shapely geometry in the layer's frame."""
    polys = [p.to_shapely() for p in L.polygons]
    g = union_all([shapely.make_valid(p) for p in polys]) if polys else EMPTY
    return _polygonal(shapely.set_precision(_polygonal(g), GRID))


def _polygonal(g: BaseGeometry) -> BaseGeometry:
    """Keep only the areal part of a geometry (Booleans may leave lines and points)."""
    if g.is_empty:
        return EMPTY
    if isinstance(g, (Polygon, MultiPolygon)):
        return g
    parts = [p for p in shapely.get_parts(g) if isinstance(p, (Polygon, MultiPolygon))]
    return union_all(parts) if parts else EMPTY


def _overlay(name: str, a: BaseGeometry, b: BaseGeometry) -> BaseGeometry:
    """shapely's ``name`` overlay (intersection, difference, union) of a and b; on a GEOS
    topology error it is redone on repaired inputs with snap-rounding to ``GRID`` (then 10× and
    100× coarser): points move by at most that grid, far below any printed feature."""
    fn = getattr(shapely, name)
    try:
        return _polygonal(fn(a, b))
    except shapely.errors.GEOSException:
        pass
    a, b = shapely.make_valid(a), shapely.make_valid(b)
    for grid in (GRID, 10 * GRID, 100 * GRID):
        try:
            return _polygonal(fn(a, b, grid_size=grid))
        except shapely.errors.GEOSException:
            continue
    return _polygonal(fn(a.buffer(0), b.buffer(0), grid_size=1000 * GRID))


def _isect(a, b):
    return _overlay("intersection", a, b)


def _diff(a, b):
    return _overlay("difference", a, b)


def _union(a, b):
    return _overlay("union", a, b)


def _drop_dust(g: BaseGeometry, min_area: float = DUST_AREA) -> BaseGeometry:
    g = _polygonal(g)
    if g.is_empty:
        return EMPTY
    parts = [p for p in shapely.get_parts(g) if p.area > min_area]
    if not parts:
        return EMPTY
    return parts[0] if len(parts) == 1 else MultiPolygon(parts)


def projection_affine(upper: Layer, lower_origin, lower_normal) -> list[float]:
    """Affine map (shapely order [a, b, d, e, xoff, yoff]) taking 2-D points of ``upper``'s
    frame to 2-D points of the lower plane's frame, projecting along −n(upper)."""
    n = upper.normal
    u1, v1 = plane_frame(n)
    o1 = upper.origin
    n0 = np.asarray(lower_normal, float)
    o0 = np.asarray(lower_origin, float)
    u0, v0 = plane_frame(n0)
    denom = float(n @ n0)
    # x3 = o1 + U1 p ; x' = x3 - ((x3 - o0)·n0 / (n·n0)) n ; q = U0ᵀ (x' - o0)
    P = np.eye(3) - np.outer(n, n0) / denom           # x' - o0 = P (x3 - o0)
    U1 = np.column_stack([u1, v1])
    U0 = np.vstack([u0, v0])
    A = U0 @ P @ U1
    b = U0 @ P @ (o1 - o0)
    return [A[0, 0], A[0, 1], A[1, 0], A[1, 1], b[0], b[1]]


def gamma_r(upper: Layer, material: BaseGeometry, r: float, lower_origin, lower_normal) -> BaseGeometry:
    """Γ_r(S): M(S) projected along −n onto the lower plane, shrunk by r (lower frame)."""
    if material.is_empty:
        return EMPTY
    g = affinity.affine_transform(material, projection_affine(upper, lower_origin, lower_normal))
    g = _polygonal(g.buffer(-r, quad_segs=QUAD_SEGS)) if r > 0 else g
    # simplified and grown by the same tolerance: a superset of Γ_r with few vertices, so the
    # hollows below do not accumulate the vertices of every Boolean above them
    return _polygonal(g.simplify(SIMPLIFY).buffer(SIMPLIFY, quad_segs=QUAD_SEGS)) if not g.is_empty else g


def overlap_ok(hollow: BaseGeometry, gam: BaseGeometry, r: float, allowance: float = APEX_AREA
                ) -> tuple[bool, float]:
    """Eq. 10 with the apex allowance: (supported?, overlap area mm²). The hollowing pass asks
    for ``APEX_MARGIN`` of the allowance, so that the written (rounded) plan keeps inside it."""
    if hollow.is_empty or gam.is_empty:
        return True, 0.0
    try:
        # a hollow that keeps off Γ_r (every supported try of the bisection) needs no overlay: the
        # predicate is a fraction of the intersection's cost (the overlap would be empty: the same)
        shapely.prepare(gam)
        if not shapely.intersects(gam, hollow):
            return True, 0.0
    except shapely.errors.GEOSException:
        pass                                   # invalid input: the overlay below repairs it
    ov = _isect(hollow, gam)
    a = ov.area
    if a <= 1e-12:
        return True, 0.0
    ok = a <= max(allowance * gam.area, APEX_FLOOR) and ov.buffer(-r, quad_segs=QUAD_SEGS).is_empty
    return ok, a


def inradius(region: BaseGeometry) -> float:
    """Largest inscribed radius over the region's polygons (mm): the offset beyond which the
    uniform hollow is empty (the paper's l_U, Eq. 3, in its least conservative form)."""
    best = 0.0
    for p in shapely.get_parts(region):
        if p.area <= 0:
            continue
        c = shapely.maximum_inscribed_circle(p, max(OFFSET_RESOLUTION, 1e-3 * math.sqrt(p.area)))
        best = max(best, c.length)
    return best


def paper_offset(uniform, gam: BaseGeometry, r: float, l_low: float, l_up: float,
                 guess: float | None = None) -> tuple[float | None, BaseGeometry]:
    """Eq. 12: the smallest l0 ∈ [l_L, l_U] with the layer above supported (bisection).

    ``uniform(l)`` is the hollow for offset l (already clipped to the part's slab); it shrinks
    monotonically with l, so support is monotone in l0 and bisection is exact to
    ``OFFSET_RESOLUTION``. ``guess`` (the previous layer's l0) brackets the search. Returns
    (l0, hollow) or (None, EMPTY) when no such l0 leaves a hollow.
    """
    if l_up <= l_low:
        return None, EMPTY
    seen: dict[float, tuple[BaseGeometry, bool]] = {}

    def at(l: float) -> tuple[BaseGeometry, bool]:
        """The hollow for offset l and whether it keeps the layer above supported (each l once:
        the bracket and the bisection come back to offsets they have tried)."""
        if l not in seen:
            h = uniform(l)
            seen[l] = (h, h.is_empty or overlap_ok(h, gam, r, APEX_MARGIN * APEX_AREA)[0])
        return seen[l]

    h, ok = at(l_low)
    if h.is_empty:
        return None, EMPTY
    if ok:
        return l_low, h
    lo, hi = l_low, l_up                  # lo fails; hi gives an empty hollow (supported)
    if guess is not None and lo < guess < hi:
        step = 8 * OFFSET_RESOLUTION      # bracket around the previous layer's offset
        a, b = max(lo, guess - step), min(hi, guess + step)
        if a > lo and not at(a)[1]:
            lo = a
        if at(b)[1]:
            hi = b
            if a > l_low and at(a)[1]:
                hi = a
    while hi - lo > OFFSET_RESOLUTION:
        mid = 0.5 * (lo + hi)
        if at(mid)[1]:
            hi = mid
        else:
            lo = mid
    h, ok = at(hi)
    if h.is_empty or not ok:              # l_U itself leaves an unsupported hollow: the layer is solid
        return None, EMPTY
    return hi, h


@dataclass
class _Section:
    """A layer's region with the part of its boundary that is real surface (2-D, layer frame).

    ``virtual`` holds the boundary segments lying on the virtual caps of an open rim: the
    hollow may reach them (no wall, no roof there)."""

    region: BaseGeometry
    simple: BaseGeometry
    real: BaseGeometry            # boundary lines on real faces
    virtual: BaseGeometry         # boundary lines on virtual cap faces (empty for a closed part)
    size: float                   # diagonal of the region's bounding box (mm)

    def wall(self, l: float) -> BaseGeometry:
        """Points of the region within l of its real boundary (the uniform wall)."""
        if self.virtual.is_empty:
            return _diff(self.region, self.region.buffer(-l, quad_segs=QUAD_SEGS))
        return _isect(self.real.buffer(l, quad_segs=QUAD_SEGS), self.region)

    def uniform(self, l: float) -> BaseGeometry:
        """The paper's uniform hollow: the region offset inwards by l from its real boundary
        (on the simplified region, deepened by the simplification tolerance)."""
        if self.virtual.is_empty:
            return _drop_dust(self.simple.buffer(-(l + SIMPLIFY), quad_segs=QUAD_SEGS))
        return _drop_dust(_diff(self.simple, self.real.buffer(l + SIMPLIFY, quad_segs=QUAD_SEGS)))

    def inner(self, l: float) -> BaseGeometry:
        """Where a hollow may be as seen from this layer: the region minus its wall of l,
        extended across virtual boundaries (outside an open rim is open air, not wall)."""
        ext = self.region
        if not self.virtual.is_empty:
            ext = _union(ext, self.virtual.buffer(self.size, quad_segs=QUAD_SEGS))
            return _diff(ext, self.real.buffer(l, quad_segs=QUAD_SEGS))
        return _polygonal(self.region.buffer(-l, quad_segs=QUAD_SEGS))


def _section(part: Part, L: Layer, region: BaseGeometry) -> _Section:
    from .section import section_segments
    lines = EMPTY
    if part.virtual.any():
        seg = section_segments(part, L.origin, L.normal)
        virt = part.virtual[seg.faces]
        if virt.any():
            u, v = plane_frame(L.normal)
            a, b = seg.a[virt] - L.origin, seg.b[virt] - L.origin
            ab = np.stack([np.column_stack([a @ u, a @ v]), np.column_stack([b @ u, b @ v])], axis=1)
            lines = shapely.multilinestrings(shapely.linestrings(ab))
    boundary = region.boundary
    real = boundary if lines.is_empty else boundary.difference(lines.buffer(1e-6))
    x0, y0, x1, y1 = region.bounds if not region.is_empty else (0, 0, 0, 0)
    return _Section(region=region, simple=region.simplify(SIMPLIFY), real=real, virtual=lines,
                    size=float(math.hypot(x1 - x0, y1 - y0)))


def _inverse_affine(m: list[float]) -> list[float]:
    a, b, d, e, xo, yo = m
    A = np.linalg.inv(np.array([[a, b], [d, e]]))
    t = -A @ np.array([xo, yo])
    return [A[0, 0], A[0, 1], A[1, 0], A[1, 1], t[0], t[1]]


def slab_surface(part: Part, layers: list[Layer], i: int, wall: float) -> BaseGeometry:
    """The real surface between layer i's plane and the plane below, projected along n_i onto
    the layer's plane and grown by ``wall`` (2-D, layer i's frame; :mod:`planner.slab`).

    A hollow prism must keep this far from every facet it could reach between the two planes —
    the outer surface leaning inwards, or a slit or ceiling that lies between them."""
    return slab.band(slab.outline(part, layers, i), wall)


def slab_bands(part: Part, layers: list[Layer], which: list[int], wall: float,
               map_fn: Callable | None = None) -> Mapping[int, BaseGeometry]:
    """:func:`slab_surface` of the layers ``which``, through ``map_fn(fn, chunks, walls)`` (an
    executor's ``map``; the outlines are sent, WKB comes back: the same geometries as here)."""
    return slab.bands(part, layers, which, wall, map_fn)


def containment(secs: list[_Section], layers: list[Layer], i: int, wall: float, part: Part | None = None,
                band: BaseGeometry | None = None) -> BaseGeometry:
    """C_i: where layer i's hollow may lie so that its prism stays inside the part — under the
    region of the layer above and over the region of the layer below, each less a wall of
    ``wall`` mm along their real boundaries, and ``wall`` away from every real facet inside
    the slab (:func:`slab_surface`, or ``band`` when it was computed already) (2-D, layer i's
    frame)."""
    C = secs[i].region
    if band is None and part is not None:
        band = slab_surface(part, layers, i, wall)
    if band is not None and not band.is_empty:
        C = _diff(C, band)
    if i + 1 < len(layers):
        up = secs[i + 1].inner(wall)
        up = affinity.affine_transform(up, projection_affine(layers[i + 1], layers[i].origin, layers[i].normal))
        C = _isect(C, up)
    if i > 0:
        down = secs[i - 1].inner(wall)
        m = projection_affine(layers[i], layers[i - 1].origin, layers[i - 1].normal)
        C = _isect(C, affinity.affine_transform(down, _inverse_affine(m)))
    return _polygonal(C)


def printable(region: BaseGeometry, material: BaseGeometry, bead: float) -> BaseGeometry:
    """Widen material strands narrower than one bead to a bead (inside the region)."""
    if material.is_empty:
        return material
    half = 0.5 * bead
    core = material.buffer(-half * 0.999, quad_segs=QUAD_SEGS).buffer(half * 0.999, quad_segs=QUAD_SEGS)
    thin = _drop_dust(_diff(material, core), DUST_AREA)
    if thin.is_empty:
        return material
    grown = _isect(thin.buffer(half, quad_segs=QUAD_SEGS), region)
    return _union(material, grown)


def shell_counts(layers: list[Layer], shell: float, closed: bool) -> tuple[int, int]:
    """Number of solid floor and roof layers: the fewest whose minimum thicknesses add up to
    ``shell`` (mm). An open mesh has no roof."""
    k = np.array([L.k_min for L in layers])
    csum = np.cumsum(k)
    floor = int(np.searchsorted(csum, shell - 1e-9) + 1)
    roof = int(np.searchsorted(np.cumsum(k[::-1]), shell - 1e-9) + 1) if closed else 0
    return min(floor, len(layers)), min(roof, len(layers))


def hollow_layers(part: Part, layers: list[Layer], params: PlanParams, map_fn: Callable | None = None,
                  on_material: Callable[[int, BaseGeometry], None] | None = None) -> HollowResult:
    """Top-down support-free hollowing of a layer sequence (see the module docstring).

    ``map_fn`` (an executor's ``map``), if given, computes the layers' slab bands
    (:func:`slab_bands`, independent per layer) on its workers, top layer first, while the layers
    above are hollowed; the result is the same.
    ``on_material(i, material)``, if given, is called as soon as layer i's material is final (top
    down), with the object the result holds: the next stage may start on it meanwhile
    (:class:`planner.parallel.LoopsStream`)."""
    mode = params.hollow_mode
    closed = not bool(part.virtual.any())
    sin_a = math.sin(math.radians(params.overhang_angle))
    bead = params.nozzle_diameter
    l_low = params.l_low
    n = len(layers)
    regions = [layer_region(L) for L in layers]
    secs = [_section(part, L, R) for L, R in zip(layers, regions)]
    floor, roof = shell_counts(layers, params.shell_thickness, closed)
    stats = {"bisections": 0, "widened_layers": 0, "unsupported_solid": 0}
    if mode != "solid" and floor + roof >= n:
        # a part thinner than its floor and roof (a plate, a tray): nothing to hollow; it prints solid
        height = float(sum(L.k_min for L in layers))
        stats["solid_reason"] = (
            f"shell_thickness {params.shell_thickness:g} mm leaves no room for a hollow: floor and roof need "
            f"{floor} + {roof} layers of the {n} (the part is at least {height:.2f} mm thick along its build "
            "directions): printed solid")
        mode = "solid"
    bands = None
    if map_fn is not None and mode != "solid":
        bands = slab_bands(part, layers, list(range(floor, n - roof)), l_low, map_fn)
    out: list[HollowLayer | None] = [None] * n
    gam = EMPTY              # Γ_r of the layer above, in the current layer's frame
    r_up = 0.0               # the relaxation r of the layer above (that Γ_r was shrunk by)
    last_offset = None       # l0 of the layer above: brackets the next bisection
    for i in range(n - 1, -1, -1):
        L, R = layers[i], regions[i]
        r = max(0.0, L.k_min * sin_a)
        solid = ""
        if mode == "solid":
            solid = "mode"
        elif i < floor:
            solid = "floor"
        elif i >= n - roof:
            solid = "roof"
        offset = None
        H = EMPTY
        if not solid:
            sec = secs[i]
            C = containment(secs, layers, i, l_low, part, band=None if bands is None else bands[i])
            l_up = inradius(R) if sec.virtual.is_empty else sec.size
            offset, H = paper_offset(lambda l: _drop_dust(_isect(sec.uniform(l), C)),
                                     gam, r_up, l_low, l_up,
                                     guess=last_offset)
            last_offset = offset
            stats["bisections"] += 1
            if mode == "maximal":
                A = _isect(sec.uniform(l_low), C)
                if not gam.is_empty:
                    A = _diff(A, gam.buffer(CLEAR, quad_segs=QUAD_SEGS))
                A = _drop_dust(A)
                H = _drop_dust(_union(A, H)) if not H.is_empty else A
            if H.is_empty:
                solid = "unsupported"
                stats["unsupported_solid"] += 1
        M = R if H.is_empty else _diff(R, H)
        if not H.is_empty:
            # close hair-line slits of hollow inside the material (Boolean artefacts)
            M = _isect(M.buffer(SLIT, quad_segs=QUAD_SEGS).buffer(-SLIT, quad_segs=QUAD_SEGS), R)
            M2 = printable(R, M, bead)
            if M2 is not M:
                stats["widened_layers"] += 1
            M = M2
            H = _drop_dust(_diff(R, M))
            if H.is_empty:
                M = R
        M = _polygonal(shapely.set_precision(M, GRID))
        H = _drop_dust(shapely.set_precision(H, GRID)) if not H.is_empty else H
        ok, ov = overlap_ok(H, gam, r_up)
        if not ok:
            # the bisection assumes support is monotone in l0, and the clean-up above (slits, thin
            # strands, the precision grid) reshapes the hollow: where the result no longer holds
            # the layer above, the layer is solid rather than a plan that fails its own check
            M, H, solid = R, EMPTY, "unsupported"
            M = _polygonal(shapely.set_precision(M, GRID))
            stats["unsupported_solid"] += 1
            ok, ov = True, 0.0
        out[i] = HollowLayer(region=R, material=M, hollow=H, offset=offset, r=r, solid=solid,
                             support_overlap=ov, extras={"supported": ok})
        if on_material is not None:
            on_material(i, M)
        if i > 0:
            below = layers[i - 1]
            gam = gamma_r(L, M, r, below.origin, below.normal)
            r_up = r
    res = [h for h in out if h is not None]
    return HollowResult(layers=res, mode=mode, closed=closed, floor_layers=floor,
                        roof_layers=roof, stats=stats)


def hollow_volume(layer: Layer, prev_origin, prev_normal, hollow: BaseGeometry) -> float:
    """Volume (mm³) of the hollow prism of one layer: ∫_H k dA, exact because k is linear."""
    if hollow.is_empty:
        return 0.0
    c = hollow.centroid
    u, v = plane_frame(layer.normal)
    x = layer.origin + c.x * u + c.y * v
    n0 = np.asarray(prev_normal, float)
    k = float((x - np.asarray(prev_origin, float)) @ n0) / float(layer.normal @ n0)
    return hollow.area * k
