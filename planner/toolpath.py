"""Contour-parallel toolpaths with variable extrusion (paper §4.4, Eq. 13–14; spec §2).

Per layer, loops fill the material M(S) at interval w1 = R0: the first loop lies w1/2
inside M's boundary (outer contour and hollow contour alike), the next ones w1 further in
(Eq. 13 done with robust polygon offsets). Where the regular loops leave a core narrower
than a bead (a wall whose width is not a multiple of w1), one more loop is laid along that
core so the beads close the gap.

Every printed point lies on the layer's plane; its local build thickness is
k = ((x − p0)·n0)/(n·n0) against the previous plane (spec §2), and the filament fed on a
straight segment of length L is E = w1·w2·L/(4 r_m²) with w2 the mean of its end
thicknesses (Eq. 14).

Loops are printed nearest-first, each started at its vertex nearest to where the nozzle
is; jumps up to ``SEAM_JUMP`` beads stay on the plane, longer ones hop along n. Between
layers the nozzle retracts along n until it is at least ``clearance`` above both planes,
changes direction there (``ROTATE``), and approaches the next layer along its normal.
Coordinates: plate frame, mm; speeds mm/s.

The stage has two parts: :func:`layer_loops` (each layer's loops from its material alone — nearly
all of the time, independent per layer, so it may run on workers, see :mod:`planner.fanout`) and
:func:`assemble_toolpath` (ordering and moves, sequential because each layer starts where the
previous one ended). :func:`plan_toolpath` runs both.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from scipy.spatial import Delaunay, QhullError
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry
from shapely.geometry.polygon import orient

from .frames import plane_frame
from .params import PlanParams
from .sequence import Layer, base_plane
from .toolpath_model import Move, Toolpath

#: a jump between loops up to this many bead widths is a travel on the plane
SEAM_JUMP = 2.5
#: lift along n (mm) for longer jumps inside a layer (at most the clearance)
HOP = 1.0
#: a left-over strip smaller than this many squared beads is not worth a loop
GAP_MIN_AREA = 0.1
#: offset parts thinner than this many beads are left to the gap fill
THIN = 0.25
#: medial-axis vertices nearer the edge than this fraction of the largest half-width are spurs
SPUR_FRACTION = 0.1
#: the material is simplified to this fraction of a bead before its offsets
MATERIAL_SIMPLIFY = 0.005
#: the loops are simplified to this fraction of a bead: an offset of a finely tessellated section
#: keeps every near-collinear vertex and adds one at each (the s-column's 579k moves, 56 % of
#: them within 2 µm of the line through their neighbours), and every later stage (extrusion,
#: G-code, the arm's IK and clearance, the viewer) costs per move
LOOP_SIMPLIFY = 0.01
#: medial paths are simplified to this fraction of a bead
PATH_SIMPLIFY = 0.02
#: medial paths shorter than this many beads are dropped (a blob gets one stroke instead)
MIN_PATH = 0.25
#: segments per quarter circle in the offsets
QUAD_SEGS = 4
#: loops shorter than this (mm) are dropped
MIN_LOOP = 1e-3


@dataclass
class LayerLoops:
    """The loops of one layer, 2-D in its plane frame, each closed (last point = first)."""

    loops: list[np.ndarray]
    widths: list                 # per loop: its bead width (w1), or per point for a gap-fill path
    gap_loops: int


def offset_loops(material: BaseGeometry, w1: float) -> LayerLoops:
    """Contour-parallel loops filling ``material`` (2-D) at interval ``w1`` (mm).

    Loops are the rings of the inward offsets at w1/2, w1/2 + w1, ... after a morphological
    opening that removes their parts thinner than ``THIN`` beads (the two sides of such a part
    would lay two beads on one). What the loops' beads leave uncovered — walls whose width is not a
    multiple of w1, those thin pieces, corners — is a set of strips about a bead wide or
    less; each gets paths along its medial axis with a bead as wide as the strip
    (:func:`centre_paths`).
    """
    loops: list[np.ndarray] = []
    widths: list = []
    if material.is_empty:
        return LayerLoops(loops, widths, 0)
    # offsets of a simplified copy: loops are w1/2 inside anyway; this keeps their cost down
    # when Booleans have left the material with many near-collinear vertices
    material = material.simplify(MATERIAL_SIMPLIFY * w1)
    d = 0.5 * w1
    levels = []                            # T_l: the loops' polygons at offset level l
    offsets = []                           # O_l: the offset T_l was opened from
    while True:
        off = material.buffer(-d, quad_segs=QUAD_SEGS)
        if off.is_empty or off.area <= 0:
            break
        t = 0.5 * THIN * w1                # opening: keeps the parts at least THIN beads wide
        opened = off.buffer(-t, quad_segs=QUAD_SEGS).buffer(t, quad_segs=QUAD_SEGS)
        thick = [p for p in shapely.get_parts(opened) if isinstance(p, Polygon) and p.area > 0]
        if not thick:
            break
        for p in _simplified(thick, LOOP_SIMPLIFY * w1):
            rings = _rings(p)
            loops.extend(rings)
            widths.extend([w1] * len(rings))
        levels.append(thick[0] if len(thick) == 1 else MultiPolygon(thick))
        offsets.append(off)
        d += w1
    pieces = _uncovered(material, levels, offsets, w1)
    gaps = 0
    # the pieces are mostly Boolean dust (tens of thousands a layer): their areas in one call
    if len(pieces):
        for p in pieces[shapely.area(pieces) >= GAP_MIN_AREA * w1 * w1]:
            for path, wid in centre_paths(p, w1):
                loops.append(path)
                widths.append(wid)
                gaps += 1
    return LayerLoops(loops, widths, gaps)


def _simplified(polys: list[Polygon], tol: float) -> np.ndarray:
    """Each polygon simplified to ``tol`` (mm) by Douglas–Peucker, its rings kept valid: GEOS's
    topology-preserving simplifier checks every step against every segment (0.76 s for the
    s-column's 1,544 loop polygons, against 0.05 s); its rings are plain Douglas–Peucker's
    wherever that result is valid (all of those polygons, up to where each ring starts), so the
    plain result is kept where it is valid and only the others take the careful one."""
    arr = np.asarray(polys, dtype=object)
    out = shapely.simplify(arr, tol, preserve_topology=False)
    bad = (shapely.get_type_id(out) != shapely.GeometryType.POLYGON) | ~shapely.is_valid(out) | shapely.is_empty(out)
    if bad.any():
        out[bad] = shapely.simplify(arr[bad], tol, preserve_topology=True)
    return out


def _uncovered(material: BaseGeometry, levels: list[BaseGeometry], offsets: list[BaseGeometry],
               w1: float) -> np.ndarray:
    """The parts of ``material`` that no loop's bead covers (an array of Polygons), a bead covering
    w1/2 (mm) either side of its ring; ``levels`` are the loops' polygons T_0, T_1, ... of
    :func:`offset_loops`, ``offsets`` the offsets O_l they were opened from (T_l = O_l opened by
    t = THIN·w1/2).

    Level l's beads cover D_l − E_l, with D_l = T_l ⊕ w1/2 and E_l = T_l ⊖ w1/2. Both sequences
    are nested (T_{l+1} lies in T_l ⊖ (w1 − t), t the opening radius < w1/2), so the uncovered
    set is the disjoint union of material − D_0 and E_l − D_{l+1} (E_L for the last level): a few
    differences of two polygons each instead of a union of every loop's band, which cost 54 ms a
    layer on the s-column (bench/RESULTS.md, issue #7). The pieces lie at least w1/2 − t apart,
    so each is handled on its own.

    E_l is eroded from O_l: eroding an opening by at least its radius erodes the set itself
    ((O ⊖ t ⊕ t) ⊖ r = O ⊖ r for r ≥ t), and O_l lacks the arcs the opening puts at every convex
    corner, which made this erosion and the difference after it most of the pieces' time (the
    s-column's 1,478 levels: 4.0 s -> 2.5 s for the same strips to 0.09 mm² of 549,
    bench/RESULTS.md).
    """
    if not levels:
        pieces = [material]
    else:
        grown = [T.buffer(0.5 * w1, quad_segs=QUAD_SEGS) for T in levels]
        pieces = [material.difference(grown[0])]
        for i in range(len(levels)):
            inner = offsets[i].buffer(-0.5 * w1, quad_segs=QUAD_SEGS)
            pieces.append(inner.difference(grown[i + 1]) if i + 1 < len(levels) else inner)
    # tens of thousands of parts a layer (mostly dust): kept by type in one call, not one by one
    parts = shapely.get_parts(np.asarray(pieces, dtype=object))
    return parts[shapely.get_type_id(parts) == shapely.GeometryType.POLYGON]


#: boundaries with more segments than this are searched through an STR-tree of their segments
TREE_SEGMENTS = 256


def boundary_distance(poly: Polygon, pts: np.ndarray) -> np.ndarray:
    """Distance of each point (n, 2) to the polygon's boundary. GEOS measures a point against a
    line by every segment, so n points against a boundary of m segments cost n·m (a gap-fill strip
    round a branched part's section has thousands of each: minutes a layer); for a long boundary
    the nearest segment comes from an STR-tree of its segments instead, with the same point-to-
    segment distance, so the values are those of the direct call."""
    pts = np.asarray(pts, float).reshape(-1, 2)
    rings = [poly.exterior, *poly.interiors]
    m = sum(len(r.coords) - 1 for r in rings)
    if m <= TREE_SEGMENTS or len(pts) < 16:
        return shapely.distance(shapely.points(pts), poly.boundary)
    segs = []
    for r in rings:
        c = np.asarray(r.coords)
        segs.append(np.stack([c[:-1], c[1:]], axis=1))
    tree = shapely.STRtree(shapely.linestrings(np.concatenate(segs)))
    (i_in, _), dist = tree.query_nearest(shapely.points(pts), return_distance=True, all_matches=False)
    out = np.empty(len(pts))
    out[i_in] = dist
    return out


def points_along(xy: np.ndarray, at: np.ndarray) -> np.ndarray:
    """The points at arc lengths ``at`` (mm, in any order) along the polyline ``xy`` (m, 2):
    GEOS's ``line_interpolate_point`` (LengthIndexedLine), the same arithmetic in the same order
    (running segment lengths, the first segment whose end lies beyond the length, the fraction
    along it), so the same doubles; GEOS walks the line from its start for each length, n·m for
    n lengths, this is one binary search each (``tests/test_geometry.py`` compares the two)."""
    xy = np.asarray(xy, float)
    at = np.asarray(at, float)
    if len(xy) < 2:
        return np.repeat(xy[:1], len(at), axis=0)
    d = xy[1:] - xy[:-1]
    seg = np.sqrt(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1])
    cum = np.cumsum(seg)
    at = np.where(at < 0.0, cum[-1] + at, at)        # GEOS: a negative length counts from the end
    i = np.searchsorted(cum, at, side="right")
    beyond = i >= len(seg)
    i = np.minimum(i, len(seg) - 1)
    start = np.where(i > 0, cum[np.maximum(i - 1, 0)], 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = (at - start) / seg[i]
        out = d[i] * frac[:, None] + xy[i]
    out = np.where((frac >= 1.0)[:, None], xy[i + 1], out)
    out = np.where((frac <= 0.0)[:, None], xy[i], out)
    out[beyond] = xy[-1]
    out[at <= 0.0] = xy[0]
    return out


def voronoi_of_samples(pts: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The finite Voronoi diagram of points ``pts`` (n, 2), from their Delaunay triangulation: its
    vertices (t, 2) are the triangles' circumcentres, each as far (``radius``, (t,)) from the three
    points of its triangle and nearer to none, and its edges (e, 2; vertex indices) join the
    circumcentres of triangles that share a side. SciPy's ``Voronoi`` gives the same diagram (it
    merges the centres of cocircular points, which this keeps as coincident vertices joined by an
    edge of length ~0), but builds its ridges as Python lists and leaves the radii to a distance
    query of each vertex against the strip's boundary (1.1 s of the bent column's 4.7 s of gap fill
    besides the triangulation, bench/RESULTS.md): here both are array arithmetic.

    The triangulation is qhull's joggled one (``QJ``, its fixed seed: the same triangles every
    run): a round strip's samples lie on two circles, each all cocircular, and merging those facets
    took qhull 37 ms a strip of a straight cylinder's layer, six times the joggled triangulation's.
    Where points are cocircular it picks one of the equally valid triangulations; the centres are
    computed from the points themselves. A degenerate triangle (collinear points on the hull)
    has a centre far away or none; callers drop those with the vertices outside their region."""
    tri = Delaunay(pts, qhull_options="QJ")
    p = pts[tri.simplices]                                   # (t, 3, 2)
    a = p[:, 0]
    ba, ca = p[:, 1] - a, p[:, 2] - a
    bb = ba[:, 0] * ba[:, 0] + ba[:, 1] * ba[:, 1]
    cc = ca[:, 0] * ca[:, 0] + ca[:, 1] * ca[:, 1]
    d = 2.0 * (ba[:, 0] * ca[:, 1] - ba[:, 1] * ca[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        ux = (ca[:, 1] * bb - ba[:, 1] * cc) / d
        uy = (ba[:, 0] * cc - ca[:, 0] * bb) / d
    vertices = a + np.stack([ux, uy], axis=1)
    radius = np.sqrt(ux * ux + uy * uy)
    t = np.repeat(np.arange(len(tri.neighbors)), 3)
    u = tri.neighbors.ravel()
    keep = u > t                                             # each shared side once; -1: the hull
    return vertices, radius, np.stack([t[keep], u[keep]], axis=1)


def centre_paths(strip: Polygon, w1: float) -> list[tuple[np.ndarray, np.ndarray]]:
    """Open paths along the middle of a strip narrower than a bead, with the bead width at
    each point (twice the distance to the strip's edge, at most (1 + THIN)·w1: a bead squeezed a little wider).

    The middle is the strip's medial axis, taken from the Voronoi diagram of its densely
    sampled boundary (:func:`voronoi_of_samples`): Voronoi edges whose ends lie inside the strip
    and at least ``SPUR_FRACTION`` of the strip's largest half-width (to its samples) from its edge
    (spurs into the corners are dropped), merged into polylines. Returns [(points (m, 2), widths (m,)), ...].
    """
    step = 0.125 * w1
    ring_pts = []
    for ring in [strip.exterior, *strip.interiors]:
        n = max(8, int(math.ceil(ring.length / step)))
        at = np.linspace(0.0, ring.length, n, endpoint=False)
        ring_pts.append(points_along(np.asarray(ring.coords), at))
    pts = np.vstack(ring_pts)
    if len(pts) < 4:
        return []
    try:
        V, rad, rv = voronoi_of_samples(pts)
    except QhullError:                    # degenerate (collinear) samples: nothing to fill
        return []
    finite = np.isfinite(V).all(axis=1)
    inside = np.zeros(len(V), dtype=bool)
    inside[finite] = shapely.contains_xy(strip, V[finite, 0], V[finite, 1])
    if not inside.any():
        return []
    rad = np.where(inside, rad, 0.0)       # to the nearest sample
    rmax = float(rad.max())
    if rmax <= 0:
        return []
    # spurs: a vertex nearer the edge than SPUR_FRACTION of the largest half-width. A vertex is at
    # most step/2 farther from the samples than from the edge (every point of a ring lies within
    # step/2 of a sample), so only those that the samples put less than step/2 above the line
    # need their distance to the edge itself: near a corner between samples it is far less
    thr = SPUR_FRACTION * rmax
    near = inside & (rad >= thr) & (rad < thr + 0.5 * step)
    if near.any():
        rad[near] = boundary_distance(strip, V[near])
    keep_v = inside & (rad >= thr)
    rv = rv[keep_v[rv].all(axis=1)]
    out = []
    if len(rv):
        merged = shapely.line_merge(shapely.multilinestrings(shapely.linestrings(V[rv])))
        for line in shapely.get_parts(merged):
            if line.length < MIN_PATH * w1:
                continue
            xy = shapely.get_coordinates(line.simplify(PATH_SIMPLIFY * w1))
            if len(xy) < 2:
                continue
            r = boundary_distance(strip, xy)
            out.append((xy, np.minimum(2.0 * r, (1.0 + THIN) * w1)))
    if not out:
        # a blob about a bead across: one short stroke through its widest point along its long axis
        c = V[inside][np.argmax(rad[inside])]
        r_c = float(boundary_distance(strip, c[None])[0])      # to the edge, not to the samples
        xy = shapely.get_coordinates(strip.exterior)
        d = xy - xy.mean(axis=0)
        axis = np.linalg.svd(d, full_matrices=False)[2][0]
        ext = float(np.ptp(d @ axis))
        half = max(0.5 * (ext - 2.0 * r_c), 0.05 * w1)
        stroke = shapely.LineString([c - half * axis, c + half * axis]).intersection(strip)
        piece = min((g for g in shapely.get_parts(stroke) if g.geom_type == "LineString"),
                    key=lambda g: g.distance(shapely.Point(c)), default=None)
        seg = shapely.get_coordinates(piece) if piece is not None and piece.length > 0 else np.array([c, c])
        out.append((seg[[0, -1]], np.full(2, min(2.0 * r_c, (1.0 + THIN) * w1))))
    return out


def _rings(poly: Polygon) -> list[np.ndarray]:
    """Closed rings (last point = first) of a polygon: outer counter-clockwise, holes clockwise."""
    poly = orient(poly, 1.0)
    out = []
    for ring in [poly.exterior, *poly.interiors]:
        xy = np.asarray(ring.coords)
        if len(xy) >= 4 and ring.length > MIN_LOOP:
            out.append(xy)
    return out


def order_loops(loops: list[np.ndarray], start_xy: np.ndarray
                ) -> tuple[list[np.ndarray], list[int], list[bool], list[int]]:
    """Nearest-first order. A closed loop (last point = first) is rotated to start at its
    vertex nearest the nozzle; an open path is entered at its nearer end.

    Returns the oriented loops, each one's index in ``loops``, whether it was reversed, and
    the vertex a closed loop now starts at (per-point data must be rotated the same way).
    """
    n = len(loops)
    closed = [len(lp) > 2 and np.array_equal(lp[0], lp[-1]) for lp in loops]
    here = np.asarray(start_xy, float)
    out, order, flipped, shifts = [], [], [], []
    if n == 0:
        return out, order, flipped, shifts
    # every loop's entry candidates (a closed loop's vertices, an open path's two ends) in one
    # array, in loop order then vertex order: the first minimum of the distances is the loop the
    # per-loop search picked (lowest index among equals, then its first nearest vertex); a
    # branched part's layer holds thousands of loops, and a Python loop over them per step was
    # quadratic in Python
    cands = [loops[j][:-1] if closed[j] else loops[j][[0, -1]] for j in range(n)]
    P = np.vstack(cands)
    owner = np.repeat(np.arange(n), [len(c) for c in cands])
    local = np.concatenate([np.arange(len(c)) for c in cands])
    alive = np.ones(len(P), bool)
    left = n
    while left:
        if alive.sum() < 0.5 * len(P) and len(P) > 64:        # drop the loops done (keeps the order)
            P, owner, local = P[alive], owner[alive], local[alive]
            alive = np.ones(len(P), bool)
        d = P - here
        d2 = np.einsum("ij,ij->i", d, d)
        d2[~alive] = np.inf
        i = int(np.argmin(d2))
        j, k = int(owner[i]), int(local[i])
        if closed[j]:
            ring = loops[j][:-1]
            path = np.vstack([ring[k:], ring[:k], ring[k:k + 1]])
            rev = False
        else:
            rev = k == 1
            path = loops[j][::-1] if rev else loops[j]
            k = 0
        out.append(path)
        order.append(j)
        flipped.append(rev)
        shifts.append(k)
        here = path[-1]
        alive[owner == j] = False
        left -= 1
    return out, order, flipped, shifts


#: largest change of the nozzle axis (degrees) of one rotation move between segments (spec §2b)
SEGMENT_TURN_STEP = 10.0


def _turn(a: np.ndarray, b: np.ndarray, step_deg: float) -> list[np.ndarray]:
    """Unit axes from a (exclusive) to b (inclusive) along the great circle, at most step_deg apart."""
    a = np.asarray(a, float) / np.linalg.norm(a)
    b = np.asarray(b, float) / np.linalg.norm(b)
    ang = math.acos(float(np.clip(a @ b, -1.0, 1.0)))
    k = max(1, math.ceil(math.degrees(ang) / step_deg))
    if ang < 1e-12:
        return [b]
    out = []
    for j in range(1, k + 1):
        t = j / k
        v = (math.sin((1 - t) * ang) * a + math.sin(t * ang) * b) / math.sin(ang)
        out.append(v / np.linalg.norm(v))
    out[-1] = b
    return out


def local_thickness(points: np.ndarray, prev_origin, prev_normal, normal) -> np.ndarray:
    """(m,) k = ((x − p0)·n0)/(n·n0) for points x (m, 3) on the layer (spec §2)."""
    n0 = np.asarray(prev_normal, float)
    return ((points - np.asarray(prev_origin, float)) @ n0) / float(np.asarray(normal, float) @ n0)


def filament_length(w1, k_a: np.ndarray, k_b: np.ndarray, length: np.ndarray, filament_diameter: float) -> np.ndarray:
    """Eq. 14 with w2 the mean end thickness: E = w1·w2·L / (4 r_m²) (mm of filament; w1 is the
    bead width of the move)."""
    r_m = 0.5 * filament_diameter
    return w1 * 0.5 * (k_a + k_b) * length / (4.0 * r_m * r_m)


class _Builder:
    """Accumulates moves as lists of arrays (one concatenation at the end)."""

    def __init__(self) -> None:
        self.chunks: list[Toolpath] = []

    def add(self, pos, axis, layer, kind, thickness, feed, e, width=0.0) -> None:
        pos = np.atleast_2d(np.asarray(pos, float))
        m = len(pos)
        full = lambda v: np.broadcast_to(np.asarray(v, float), (m,)) if np.ndim(v) == 0 else np.asarray(v, float)
        self.chunks.append(Toolpath(pos, np.broadcast_to(np.asarray(axis, float), (m, 3)), np.full(m, layer),
                                    np.full(m, int(kind)), full(thickness), full(feed), full(e), full(width)))

    def build(self, meta: dict) -> Toolpath:
        return Toolpath.concat(self.chunks, meta)


#: share of the toolpath progress bar taken by :func:`layer_loops` when :func:`plan_toolpath`
#: computes the loops itself (the offsets and the gap fill: about 92 % of its time on the example column)
LOOPS_SHARE = 0.92


def _scaled(progress, lo: float, hi: float):
    """``progress(f, msg)`` rescaled to report f ∈ [0, 1] as lo + (hi − lo)·f (None stays None)."""
    if progress is None:
        return None
    return lambda f, msg: progress(lo + (hi - lo) * f, msg)


def layer_loops(materials: list[BaseGeometry], w1: float, progress=None) -> list[LayerLoops]:
    """:func:`offset_loops` of every layer's material (2-D, its layer's plane frame, mm) at
    bead width ``w1`` (mm), one :class:`LayerLoops` per material, in order.

    This is the expensive part of the toolpath stage, and each layer's result depends on its
    material only: it can be computed in any order or split over workers
    (:mod:`planner.fanout`); :func:`assemble_toolpath` then links the layers in sequence.
    ``progress(fraction, message)`` is called every 20 layers and after the last one.
    """
    out = []
    n = len(materials)
    for i, M in enumerate(materials):
        out.append(offset_loops(M, w1))
        if progress is not None and (i % 20 == 0 or i == n - 1):
            progress((i + 1) / n, f"layer {i + 1}/{n}: loops")
    return out


def assemble_toolpath(layers: list[Layer], loops: list[LayerLoops], params: PlanParams,
                      progress=None, support: list[list[np.ndarray]] | None = None) -> Toolpath:
    """The whole plan's moves from each layer's loops (see the module docstring).

    ``loops[i]`` are the loops of layer ``layers[i]`` (2-D in its plane frame, mm, as
    :func:`offset_loops` gives them; ``w1`` = ``params.nozzle_diameter``). The loops are ordered
    nearest-first from where the previous layer ended and lifted to the plate frame; this part is
    sequential and cheap. ``progress(fraction, message)`` is called every 20 layers and after the
    last one. ``support[i]``, if given, are layer i's support lines (2-D open paths in its plane
    frame, :func:`planner.support.support_paths`), printed after its loops as ``SUPPORT`` moves.
    """
    if len(loops) != len(layers):
        raise ValueError(f"{len(loops)} layers of loops for {len(layers)} layers")
    w1 = params.nozzle_diameter
    c = params.clearance
    hop = min(HOP, c)
    vp, vt = params.print_speed, params.travel_speed
    b = _Builder()
    here3: np.ndarray | None = None
    last_i = -1
    top_z = 0.0                       # the highest printed point so far (plate frame)
    stats = {"loops": 0, "gap_loops": 0, "hops": 0, "layers_without_material": 0}
    if support is not None:
        stats["support_lines"] = 0
    # support lines one row apart stay on the plane: they lie over the support region
    jump_support = 1.2 * w1 / params.support_density
    for i, (L, ll) in enumerate(zip(layers, loops)):
        n, o = L.normal, L.origin
        prev_o, prev_n = base_plane(layers, i)       # the layer below, or a segment's base (spec §2b)
        u, v = plane_frame(n)
        lift = lambda xy: o + xy[:, :1] * u + xy[:, 1:2] * v
        stats["loops"] += len(ll.loops)
        stats["gap_loops"] += ll.gap_loops
        sup = support[i] if support is not None else []
        if not ll.loops and not sup:
            stats["layers_without_material"] += 1
            continue
        start_xy = np.zeros(2) if here3 is None else np.array([(here3 - o) @ u, (here3 - o) @ v])
        if ll.loops:
            ordered, order, flipped, shifts = order_loops(ll.loops, start_xy)
        else:
            stats["layers_without_material"] += 1
            ordered, order, flipped, shifts = [], [], [], []
        widths = [ll.widths[k] for k in order]
        kinds = [Move.PRINT] * len(ordered)
        if sup:
            stats["support_lines"] += len(sup)
            ordered, widths, kinds = ordered + list(sup), widths + [w1] * len(sup), kinds + [Move.SUPPORT] * len(sup)
            flipped, shifts = flipped + [False] * len(sup), shifts + [0] * len(sup)
        first = lift(ordered[0][:1])[0]
        # change of layer: up to clearance above both planes, rotate there, approach
        if here3 is None:
            e_up = c
            b.add(first + e_up * n, n, i, Move.TRAVEL, 0.0, vt, 0.0)
        else:
            pn, po = layers[last_i].normal, layers[last_i].origin
            d_up = max(c, (c - float((here3 - o) @ n)) / float(pn @ n))
            up = here3 + d_up * pn
            b.add(up, pn, last_i, Move.RETRACT, 0.0, vt, 0.0)
            e_up = max(c, (c - float((first - po) @ pn)) / float(n @ pn))
            over = first + e_up * n
            if L.extras.get("segment", 0) != layers[last_i].extras.get("segment", 0):
                # a new segment (spec §2b) may start beside or under what is printed: go over the top
                # of everything printed so far, rotate there, and come down onto its first layer
                z_safe = max(top_z + c, up[2], over[2])
                b.add(np.array([up[0], up[1], z_safe]), pn, last_i, Move.TRAVEL, 0.0, vt, 0.0)
                # the turn between two segments' directions can be large: in steps of at most
                # SEGMENT_TURN_STEP (one joint move of the arm each), the first while moving over
                above = np.array([over[0], over[1], z_safe])
                for ax in _turn(pn, n, SEGMENT_TURN_STEP):
                    b.add(above, ax, i, Move.ROTATE, 0.0, vt, 0.0)
                b.add(over, n, i, Move.TRAVEL, 0.0, vt, 0.0)
                stats["segment_changes"] = stats.get("segment_changes", 0) + 1
            else:
                b.add(over, n, i, Move.ROTATE, 0.0, vt, 0.0)
        here = first
        for j, ring in enumerate(ordered):
            pts = lift(ring)
            k = local_thickness(pts, prev_o, prev_n, n)
            w = np.asarray(widths[j], float)
            if w.ndim == 0:
                w = np.full(len(pts), float(w))
            elif flipped[j]:
                w = w[::-1]
            elif shifts[j]:                       # a closed medial loop rotated to its new start
                k0 = shifts[j]
                w = np.concatenate([w[k0:-1], w[:k0], w[k0:k0 + 1]])
            if j == 0:
                b.add(first, n, i, Move.APPROACH, k[0], vt, 0.0, w[0])
            else:
                jump = float(np.linalg.norm(pts[0] - here))
                if jump <= SEAM_JUMP * w1 or (kinds[j] == Move.SUPPORT and kinds[j - 1] == Move.SUPPORT
                                              and jump <= jump_support):
                    b.add(pts[0], n, i, Move.TRAVEL, k[0], vt, 0.0, w[0])
                else:
                    stats["hops"] += 1
                    b.add(here + hop * n, n, i, Move.RETRACT, 0.0, vt, 0.0)
                    b.add(pts[0] + hop * n, n, i, Move.TRAVEL, 0.0, vt, 0.0)
                    b.add(pts[0], n, i, Move.APPROACH, k[0], vt, 0.0, w[0])
            seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
            e = filament_length(0.5 * (w[:-1] + w[1:]), k[:-1], k[1:], seg, params.filament_diameter)
            b.add(pts[1:], n, i, kinds[j], k[1:], vp, e, w[1:])
            here = pts[-1]
        here3, last_i = here, i
        top_z = max(top_z, float(max(lift(r)[:, 2].max() for r in ordered)))
        if progress is not None and (i % 20 == 0 or i == len(layers) - 1):
            progress((i + 1) / len(layers), f"layer {i + 1}/{len(layers)}: moves")
    if here3 is not None:
        n_last = layers[last_i].normal
        b.add(here3 + c * n_last, n_last, last_i, Move.RETRACT, 0.0, vt, 0.0)
    meta = {"bead_width": w1, "filament_diameter": params.filament_diameter, "clearance": c, "hop": hop,
            "seam_jump": SEAM_JUMP * w1, **stats}
    return b.build(meta)


def plan_toolpath(layers: list[Layer], materials: list[BaseGeometry], params: PlanParams,
                  progress=None, loops: list[LayerLoops] | None = None,
                  support: list[list[np.ndarray]] | None = None) -> Toolpath:
    """The whole plan's moves (see the module docstring): :func:`layer_loops` of ``materials``
    (or the precomputed ``loops``, one :class:`LayerLoops` per layer, e.g. from workers), then
    :func:`assemble_toolpath`.

    ``progress(fraction, message)``: when the loops are computed here, they take the first
    ``LOOPS_SHARE`` of the bar and the assembly the rest; with ``loops`` given, the assembly
    reports over the whole bar.
    """
    if loops is None:
        loops = layer_loops(materials, params.nozzle_diameter, progress=_scaled(progress, 0.0, LOOPS_SHARE))
        progress = _scaled(progress, LOOPS_SHARE, 1.0)
    return assemble_toolpath(layers, loops, params, progress=progress, support=support)


def print_time(tp: Toolpath) -> float:
    """Estimated time (s): move lengths over feeds (no acceleration model)."""
    L = tp.segment_lengths()
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(tp.feed > 0, L / tp.feed, 0.0)
    return float(t.sum())


def bead_volume(tp: Toolpath) -> float:
    """Deposited volume (mm³) in the bead model of Eq. 14: Σ w1·w2·L = Σ E·4 r_m²."""
    r_m = 0.5 * tp.meta["filament_diameter"]
    return float(tp.e.sum() * 4.0 * r_m * r_m)


def filament_mass(e_total_mm: float, filament_diameter: float, density_g_cm3: float = 1.24) -> float:
    """Mass (g) of a filament length (mm); default density of PLA."""
    area = math.pi * (0.5 * filament_diameter) ** 2
    return e_total_mm * area * density_g_cm3 / 1000.0
