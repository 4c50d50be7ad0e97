"""The real surface inside a layer's slab, seen along the layer's normal (for the hollowing's
containment, :func:`planner.hollow.containment`).

Layer i's slab is the part of space between the plane below (layer i − 1's, or the plate for
the first layer: s₀ ≥ 0) and its own plane (s₁ ≤ 0). A hollow prism of layer i lies in that
slab, so it must keep a wall's distance from every piece of real surface *between the two
planes*: the outer surface leaning inwards, or a slit or ceiling inside the slab. Let F be that
piece of surface projected along n_i onto the layer's plane. The band the hollow must avoid is
F ⊕ wall (the Minkowski sum with a disc).

Uniting the projected facets costs GEOS an overlay of thousands of overlapping slivers per slab
at high face counts (5 s a slab at 1M faces, ``bench/RESULTS.md``). This module computes the
same set from F's outline instead:

* ∂F lies on the projection of the outline E of the surface inside the slab: its cuts by the two
  planes (section segments), and the mesh edges, clipped to the slab, where the projection
  folds (the two faces' projected orientations differ), where a face is seen edge-on, or where
  the surface inside the slab ends (the other face leaves the slab or is a virtual cap face).
  Elsewhere an edge has its two projected faces on either side of it and is inside F.
* E ⊆ F, so F ⊕ wall = (E ⊕ wall) ∪ F. A point of F farther than the wall from E lies in a
  hole of E ⊕ wall; such a hole does not meet ∂F ⊆ E, so it lies wholly inside F or wholly
  outside it, and one interior point tells which (the point on the facet above or below it
  must lie between the planes). So F ⊕ wall = E ⊕ wall with the holes inside F filled.

A wall along n puts thousands of E's pieces on or next to the layer's own cut (the lower cut,
folds, edges seen edge-on: collinear or nearly coincident lines, which GEOS would have to node):
pieces equal to a segment of the cut are dropped, and where such pieces are many, those within
``NEAR`` of the cut (:func:`_near`, never a false yes); the band is grown by ``NEAR`` more.
GEOS's buffer is a polygon inscribed in the exact one, so the distance is scaled by ``COVER``
(10 %): the band contains F ⊕ wall and lies within F ⊕ (wall + NEAR)·COVER. Unions go through
:func:`planner.unite.union_all` (libgeos/geos#965).

Frames: 2-D coordinates are in layer i's plane frame (:func:`planner.frames.plane_frame` at its
origin), mm. The two planes of a slab are assumed not to cross inside the part's slab (the
layer sequence guarantees it); a face cut by both keeps its corner on their common line out
of the outline.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.base import BaseGeometry

from .frames import plane_frame
from .part import Part
from .unite import union_all as union

#: clipped outline edges this close (mm) to a section segment are left to it; the band grows by it
NEAR = 2e-3
#: a face whose projected area is at most this (mm²) is seen edge-on
FLAT_AREA = 1e-12
#: segments per quarter circle in the band's buffer
QUAD_SEGS = 4
#: the buffer distance over the distance to cover: GEOS's buffer is a polygon inscribed in the
#: exact one (arcs as chords of 90°/QUAD_SEGS, 2 % short) of a simplified input (GEOS's own
#: 1 % of the distance; on zigzag lines it fell up to 4.3 % short at QUAD_SEGS 4, and 4 of 6,000
#: random polylines were not covered at +5 %, none at +8 %), so it is grown by this factor
COVER = 1.0 / math.cos(math.pi / (4 * QUAD_SEGS)) + 0.08
#: layers per task when the bands are computed over a process pool
BAND_CHUNK = 8

EMPTY = Polygon()


@dataclass
class SlabOutline:
    """What :func:`band` needs of one slab, 2-D in the layer's frame (mm): picklable arrays.

    segments : (k, 2, 2) the outline E's segments (sections first, then the clipped edges kept)
    triangles: (m, 3, 2) the projected facets inside the slab that are not seen edge-on
    lift     : (m, 3, 2) each of those corners' signed distances (s₀, s₁) to the two planes,
               so that the point of a facet over a projected point can be placed in the slab
    """

    segments: np.ndarray
    triangles: np.ndarray
    lift: np.ndarray


def _planes(layers, i: int):
    L = layers[i]
    below = (layers[i - 1].origin, layers[i - 1].normal) if i > 0 else (np.zeros(3), np.array([0.0, 0.0, 1.0]))
    return below, (L.origin, L.normal)


def _clip(s0a, s0b, s1a, s1b) -> tuple[np.ndarray, np.ndarray]:
    """Parameter interval [lo, hi] ⊆ [0, 1] of the segments a→b where s₀ ≥ 0 and s₁ ≤ 0
    (lo > hi where there is none); s are the ends' signed distances, linear along a segment."""
    lo, hi = np.zeros(len(s0a)), np.ones(len(s0a))
    with np.errstate(divide="ignore", invalid="ignore"):
        for sa, sb, sign in ((s0a, s0b, 1.0), (s1a, s1b, -1.0)):
            a, b = sign * sa, sign * sb                 # keep a + t (b − a) ≥ 0
            t = a / (a - b)
            rising = b > a
            lo = np.where(rising & (a < 0), np.maximum(lo, t), lo)
            hi = np.where(~rising & (b < 0), np.minimum(hi, t), hi)
            both_out = (a < 0) & (b < 0)
            lo = np.where(both_out, 1.0, lo)
            hi = np.where(both_out, 0.0, hi)
    return lo, hi


def _cut(part: Part, faces: np.ndarray, s: np.ndarray) -> np.ndarray:
    """The segments (k, 2, 3) where the plane s = 0 cuts the faces (a crossing face has exactly
    two crossed edges under the rule s > 0 / s ≤ 0 of :mod:`planner.section`)."""
    fv = part.faces[faces]
    a = s[fv] > 0
    cnt = a.sum(axis=1)
    cross = (cnt > 0) & (cnt < 3)
    fv, a = fv[cross], a[cross]
    if not len(fv):
        return np.zeros((0, 2, 3))
    crossed = a != a[:, [1, 2, 0]]                      # edge j joins corner j and j + 1
    k = np.repeat(np.arange(len(fv)), 2)
    j = np.flatnonzero(crossed.ravel()) % 3
    p, q = fv[k, j], fv[k, (j + 1) % 3]
    t = s[p] / (s[p] - s[q])
    pts = part.vertices[p] + t[:, None] * (part.vertices[q] - part.vertices[p])
    return pts.reshape(-1, 2, 3)


def slab_faces(part: Part, s0: np.ndarray, s1: np.ndarray) -> np.ndarray:
    """The real faces (ascending) with a point strictly between the planes, given every vertex's
    signed distances s0 to the plane below and s1 to the layer's plane."""
    # a face in the slab has a corner below the plane (its lowest along n_i) that is joined by an
    # edge to a corner above the plane below: within its longest edge of that plane
    near = part.faces_of(np.flatnonzero((s1 < 0) & (s0 > -part.vertex_reach)))
    near = near[~part.virtual[near]]
    f = part.faces[near]
    return near[(s0[f].max(axis=1) > 0) & (s1[f].min(axis=1) < 0)]


def _distances(part: Part, layers, i: int):
    """Every vertex's signed distances (mm) to the plane below and to layer i's plane."""
    (o0, n0), (o1, n1) = _planes(layers, i)
    V = part.vertices
    return V @ n0 - float(o0 @ n0), V @ n1 - float(o1 @ n1)


def outline(part: Part, layers, i: int) -> SlabOutline:
    """Layer i's :class:`SlabOutline` (see the module docstring)."""
    s0, s1 = _distances(part, layers, i)
    return outline_of(part, slab_faces(part, s0, s1), s0, s1, _planes(layers, i))


def outline_of(part: Part, S: np.ndarray, s0: np.ndarray, s1: np.ndarray, planes) -> SlabOutline:
    """The :class:`SlabOutline` of the slab faces ``S`` (:func:`slab_faces`) between ``planes``
    ((o0, n0) below, (o1, n1) the layer's), with every vertex's signed distances to them."""
    (o0, n0), (o1, n1) = planes
    V = part.vertices
    if not len(S):
        return SlabOutline(np.zeros((0, 2, 2)), np.zeros((0, 3, 2)), np.zeros((0, 3, 2)))
    u, v = plane_frame(n1)
    used = np.unique(part.faces[S])
    xy = np.zeros((len(V), 2))
    d = V[used] - o1
    xy[used] = np.column_stack([d @ u, d @ v])

    def project(P):
        D = P - o1
        return np.stack([D @ u, D @ v], axis=-1)

    tri = xy[part.faces[S]]                                          # (k, 3, 2)
    e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    area = 0.5 * (e1[..., 0] * e2[..., 1] - e1[..., 1] * e2[..., 0])  # signed: winding seen from +n
    flat = np.abs(area) <= FLAT_AREA

    # the cuts by the two planes, each clipped to the slab's side of the other plane
    empty = np.zeros((0, 2, 2))
    own, below = empty, empty
    for s_cut, (o, n), on_below in ((s1, (o0, n0), False), (s0, (o1, n1), True)):
        seg = _cut(part, S, s_cut)
        if not len(seg):
            continue
        so = (seg - o) @ n                                           # (k, 2): the other plane's s
        zero = np.zeros(len(seg))
        lo, hi = (_clip(zero, zero, so[:, 0], so[:, 1]) if on_below
                  else _clip(so[:, 0], so[:, 1], zero, zero))
        ok = hi > lo
        a3, d3 = seg[ok, 0], seg[ok, 1] - seg[ok, 0]
        cut = np.stack([project(a3 + lo[ok, None] * d3), project(a3 + hi[ok, None] * d3)], axis=1)
        if on_below:
            below = cut
        else:
            own = cut                                                # the cut by the layer's plane

    # mesh edges on the outline: the slab's surface ends there, folds, or is seen edge-on
    fe = part.face_edges[S]
    ue, inv = np.unique(fe.ravel(), return_inverse=True)              # the slab's edges, locally
    inv = inv.reshape(fe.shape)
    m = len(ue)
    count = np.bincount(inv.ravel(), minlength=m)
    pos = np.bincount(inv[(area > 0) & ~flat].ravel(), minlength=m)
    neg = np.bincount(inv[(area < 0) & ~flat].ravel(), minlength=m)
    on = np.bincount(inv[flat].ravel(), minlength=m) > 0
    sel = (count != 2) | ((pos > 0) & (neg > 0)) | on
    E = part.edges[ue[sel]]
    a_, b_ = E[:, 0], E[:, 1]
    lo, hi = _clip(s0[a_], s0[b_], s1[a_], s1[b_])
    ok = hi > lo
    A3, B3 = V[a_[ok]], V[b_[ok]]
    lo, hi = lo[ok, None], hi[ok, None]
    clipped = np.stack([project(A3 + lo * (B3 - A3)), project(A3 + hi * (B3 - A3))], axis=1)
    clipped = clipped[np.any(clipped[:, 0] != clipped[:, 1], axis=1)]   # edges seen end-on: points
    rest = np.concatenate([below, clipped])
    if len(rest) and len(own):
        rest = rest[~_same(rest, own)]          # a prism along n: its cuts coincide
        if len(rest) > NEAR_SHARE * len(own) or _mostly_near(rest, own, NEAR):   # a wall along n
            rest = rest[~_near(rest, own, NEAR)]
    keep = ~flat
    lift = np.stack([s0[part.faces[S[keep]]], s1[part.faces[S[keep]]]], axis=-1)
    return SlabOutline(np.concatenate([own, rest]), tri[keep], lift)


#: the clipped edges and the lower cut are tested against the layer's own cut when they are this
#: many times as many segments (a wall along n: folds, edges seen edge-on), or when most of a sample
#: of them lies near it (:func:`_mostly_near`); a leaning wall's lower cut lies apart from the upper
#: one, and the test would cost more than it saves
NEAR_SHARE = 1.5
#: segments of the sample :func:`_mostly_near` looks at
NEAR_SAMPLE = 32


def _mostly_near(segs: np.ndarray, ref: np.ndarray, tol: float) -> bool:
    """Whether at least half of up to ``NEAR_SAMPLE`` evenly spaced segments of ``segs`` have their
    midpoint within ``tol`` of ``ref``: a wall along n whose facets come in rows, whose lower cut and
    row edges are 1.5 times its own cut (a straight cylinder's slab inside one row of facets; the
    share rule left them to the band's union: 460 capsules, 29 ms a layer, bench/RESULTS.md).
    Only decides whether :func:`_near` runs; what it drops is its own verdict."""
    k = np.unique(np.linspace(0, len(segs) - 1, min(NEAR_SAMPLE, len(segs))).astype(np.int64))
    mid = 0.5 * (segs[k, 0] + segs[k, 1])
    _, d = shapely.STRtree(shapely.linestrings(ref)).query_nearest(shapely.points(mid), return_distance=True,
                                                                   all_matches=False)
    return bool(2 * np.count_nonzero(d <= tol) >= len(k))


def _same(segs: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """(k,) bool: the segment equals one of ``ref`` bit for bit (either direction)."""
    def rows(x):
        a, b = x[:, 0], x[:, 1]
        swap = (a[:, 0] > b[:, 0]) | ((a[:, 0] == b[:, 0]) & (a[:, 1] > b[:, 1]))
        lo, hi = np.where(swap[:, None], b, a), np.where(swap[:, None], a, b)
        return np.ascontiguousarray(np.concatenate([lo, hi], axis=1)).view([("", np.float64)] * 4).ravel()
    return np.isin(rows(segs), rows(ref))


#: collinear runs of a section are merged within this (mm) before :func:`_near` tests against them
COLLINEAR = 1e-9


def _near(segs: np.ndarray, ref: np.ndarray, tol: float) -> np.ndarray:
    """(k,) bool: the segment lies within ``tol`` of the segments ``ref`` (never a false yes).

    A segment passes at once when both ends lie within ``tol − COLLINEAR`` of the one reference
    segment nearest its midpoint, the reference's collinear runs merged (the distance to a segment
    is convex along a line, so every point of it does: a wall seen edge-on lies on its section's
    straight runs), else when no part of it lies outside the reference's buffer (a polygon inscribed in the exact
    tol-neighbourhood: a near-vertical curved wall's folds and edges, along its section)."""
    near = np.zeros(len(segs), bool)
    lines = shapely.get_parts(shapely.line_merge(shapely.multilinestrings(shapely.linestrings(ref))))
    runs = [shapely.get_coordinates(g) for g in shapely.simplify(lines, COLLINEAR, preserve_topology=False)]
    rs = np.concatenate([np.stack([c[:-1], c[1:]], axis=1) for c in runs if len(c) > 1])
    qi, ri = shapely.STRtree(shapely.linestrings(rs)).query_nearest(shapely.points(0.5 * (segs[:, 0] + segs[:, 1])),
                                                                    all_matches=False)
    j = np.empty(len(segs), np.int64)
    j[qi] = ri
    lim = tol - COLLINEAR
    run = (_point_segment_distance(segs[:, 0], rs[j]) <= lim) & (_point_segment_distance(segs[:, 1], rs[j]) <= lim)
    near[run] = True
    rest = np.flatnonzero(~run)
    if len(rest):
        # what of them lies outside the reference's buffer, in one overlay (a within test per
        # segment costs GEOS a relate each): a segment that comes within 1e-9 mm of it is not near
        zone = shapely.multilinestrings(list(lines)).buffer(tol, quad_segs=2)
        rest_lines = shapely.linestrings(segs[rest])
        outside = shapely.get_parts(shapely.difference(shapely.multilinestrings(rest_lines), zone))
        far = np.zeros(len(rest), bool)
        if len(outside):
            hit, _ = shapely.STRtree(outside).query(rest_lines, predicate="dwithin", distance=1e-9)
            far[hit] = True
        near[rest] = ~far
    return near


def _point_segment_distance(p: np.ndarray, seg: np.ndarray) -> np.ndarray:
    a, b = seg[:, 0], seg[:, 1]
    ab = b - a
    L2 = np.einsum("ij,ij->i", ab, ab)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(L2 > 0, np.einsum("ij,ij->i", p - a, ab) / L2, 0.0)
    t = np.clip(t, 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * ab), axis=1)


def _in_slab_facets(p: np.ndarray, ol: SlabOutline) -> bool:
    """Whether the point p (2,) is the projection of a point of a facet inside the slab."""
    T = ol.triangles
    if not len(T):
        return False
    a, b, c = T[:, 0], T[:, 1], T[:, 2]
    det = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    l1 = ((p[0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (p[1] - a[:, 1]) * (c[:, 0] - a[:, 0])) / det
    l2 = ((b[:, 0] - a[:, 0]) * (p[1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (p[0] - a[:, 0])) / det
    l0 = 1.0 - l1 - l2
    over = (l0 >= 0) & (l1 >= 0) & (l2 >= 0)
    if not over.any():
        return False
    lam = np.stack([l0[over], l1[over], l2[over]], axis=1)          # barycentric: linear in s too
    s = np.einsum("kj,kjc->kc", lam, ol.lift[over])
    return bool(np.any((s[:, 0] >= 0) & (s[:, 1] <= 0)))


def band(ol: SlabOutline, wall: float) -> BaseGeometry:
    """F ⊕ wall (see the module docstring): the outline grown by (``wall`` + ``NEAR``)·``COVER``
    (mm), its holes that lie inside F filled."""
    if not len(ol.segments):
        return EMPTY
    # each merged line grown on its own, then united: a wall seen edge-on leaves many collinear
    # pieces, whose buffer as one collection costs GEOS a noding of them all (seconds a slab)
    lines = shapely.get_parts(shapely.line_merge(shapely.multilinestrings(shapely.linestrings(ol.segments))))
    B = union(shapely.buffer(lines, COVER * (wall + NEAR), quad_segs=QUAD_SEGS))
    fill = []
    for poly in shapely.get_parts(B):
        for ring in poly.interiors:
            # the ring's hole less the islands in it (their own holes are other components)
            for face in shapely.get_parts(Polygon(ring).difference(B)):
                if face.geom_type != "Polygon" or face.is_empty:
                    continue
                p = shapely.get_coordinates(face.point_on_surface())[0]
                if _in_slab_facets(p, ol):
                    fill.append(face)
    g = union([B, *fill]) if fill else B
    parts = [q for q in shapely.get_parts(g) if q.geom_type == "Polygon" and not q.is_empty]
    return EMPTY if not parts else (parts[0] if len(parts) == 1 else shapely.MultiPolygon(parts))


def _bands_chunk(chunk: dict, wall: float) -> list[bytes]:
    """Worker side of :func:`bands`: the outlines and bands of a range of layers from the faces
    their slabs touch (a sub-mesh, vertex order kept) and the distances the caller computed, as
    WKB (exact coordinates). Bit for bit the sequential bands: the same arrays in the same order."""
    faces = chunk["faces"]
    sub = Part(chunk["vertices"], faces, np.zeros(len(faces), bool))
    return [shapely.to_wkb(band(outline_of(sub, S, s0, s1, planes), wall))
            for planes, S, s0, s1 in chunk["layers"]]


def _chunk_of(part: Part, items: list) -> dict:
    """One task of :func:`bands`: the faces of the layers' slabs as a sub-mesh (faces and vertices
    in their order in the part, so every array the worker builds is the one built here)."""
    faces = np.unique(np.concatenate([S for _, S, _, _ in items]))
    verts = np.unique(part.faces[faces])
    remap = np.full(len(part.vertices), -1, np.int64)
    remap[verts] = np.arange(len(verts))
    fpos = np.full(len(part.faces), -1, np.int64)
    fpos[faces] = np.arange(len(faces))
    return {"vertices": part.vertices[verts], "faces": remap[part.faces[faces]],
            "layers": [(planes, fpos[S], s0[verts], s1[verts]) for planes, S, s0, s1 in items]}


def bands(part: Part, layers, which: list[int], wall: float,
          map_fn: Callable | None = None) -> Mapping[int, BaseGeometry]:
    """The band of each layer in ``which``; with ``map_fn`` (an executor's ``map``) the outlines and
    buffers on its workers (each task a sub-mesh of the faces its layers' slabs touch; WKB comes
    back: the same geometries as here). The slab faces and the distances are found here.

    With ``map_fn`` the result is a :class:`LazyBands`: the tasks go out top layer first (the
    hollowing's order) and a band is waited for only when it is asked for, so the hollowing starts
    on the top layers while the workers still compute the bands below (it waited for all of them)."""
    if map_fn is None:
        return {i: band(outline(part, layers, i), wall) for i in which}
    order = sorted(which, reverse=True)

    def chunk(a: int) -> dict:
        # a chunk at a time: its layers' distances to every vertex are cut down to its sub-mesh
        # at once (all layers' would be 2 × 8 bytes × vertices × layers: 1.5 GB at 1M faces)
        items = []
        for i in order[a:a + BAND_CHUNK]:
            s0, s1 = _distances(part, layers, i)
            items.append((_planes(layers, i), slab_faces(part, s0, s1), s0, s1))
        return _chunk_of(part, items)

    chunks = (chunk(a) for a in range(0, len(order), BAND_CHUNK))
    n_chunks = -(-len(order) // BAND_CHUNK)
    return LazyBands(order, map_fn(_bands_chunk, chunks, [float(wall)] * n_chunks))


class LazyBands(Mapping):
    """The bands of :func:`bands` as its workers return them: ``order`` is the layers' order in the
    results (``results`` yields a list of WKB per task, in order); asking for a layer waits for the
    tasks up to its own, and a worker's error is raised there."""

    def __init__(self, order: list[int], results: Iterator[list[bytes]]) -> None:
        self._order = list(order)
        self._results = iter(results)
        self._got: dict[int, BaseGeometry] = {}
        self._k = 0

    def __getitem__(self, i: int) -> BaseGeometry:
        while i not in self._got and self._k < len(self._order):
            for wkb in next(self._results):
                self._got[self._order[self._k]] = shapely.from_wkb(wkb)
                self._k += 1
        return self._got[i]

    def __iter__(self) -> Iterator[int]:
        return iter(self._order)

    def __len__(self) -> int:
        return len(self._order)
