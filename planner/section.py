"""Plane–mesh sections (paper §2.2, Eq. 1), vectorised.

A plane (p, n) splits the vertices into *above* (signed distance s > 0) and *not above*
(s <= 0); this binary rule makes every crossing face cut exactly two of its edges, so
sections of a closed manifold are closed loops with no special cases for vertices on the
plane. Segment directions come from the face winding (from the edge crossed downwards to
the edge crossed upwards), which orients outer loops counter-clockwise and holes
clockwise seen from +n. Loops are chained by edge ids and ordered with vectorised list
ranking: no Python loop over edges or segments.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from .frames import plane_frame
from .part import Part


@dataclass
class Segments:
    """Oriented section segments of one plane.

    edge_points : (e, 3) float, intersection point of each crossing edge (indexed by ``edge_ids``)
    start, end  : (k,) int, index into ``edge_points`` of each segment's ends
    faces       : (k,) int, the face each segment lies in
    """

    edge_ids: np.ndarray
    edge_points: np.ndarray
    start: np.ndarray
    end: np.ndarray
    faces: np.ndarray

    @property
    def a(self) -> np.ndarray:
        return self.edge_points[self.start]

    @property
    def b(self) -> np.ndarray:
        return self.edge_points[self.end]

    def __len__(self) -> int:
        return len(self.start)


def signed_distance(part: Part, origin, normal) -> np.ndarray:
    """(n,) float: (v - p)·n for every vertex."""
    return (part.vertices - np.asarray(origin, float)) @ np.asarray(normal, float)


def crossing_faces(part: Part, above: np.ndarray, faces: np.ndarray | None = None) -> np.ndarray:
    fa = above[part.faces if faces is None else part.faces[faces]]
    # some corner above and some not (comparisons, not an integer sum: a sixth of a plane check)
    idx = np.flatnonzero((fa[:, 0] != fa[:, 1]) | (fa[:, 0] != fa[:, 2]))
    return idx if faces is None else faces[idx]


class FaceSpans:
    """The faces of a part by their extent along one normal ``n``: which faces a plane
    ``x·n = offset`` can cross, by two binary searches over the faces sorted by their lowest
    corner (an offset scan of parallel planes tested every face of the band on each plane).

    :meth:`crossing` returns a superset of the crossing faces, ascending: the signed distances
    the section uses, ``(v - q)·n``, and ``v·n - q·n`` differ by round-off, which the window's
    margin (1e-9 of the coordinates' scale) covers many times over; :func:`section_segments`
    then decides each candidate exactly."""

    def __init__(self, part: Part, normal) -> None:
        pn = part.vertices @ np.asarray(normal, float)
        fs = pn[part.faces]
        self.lo, self.hi = fs.min(axis=1), fs.max(axis=1)
        ext = self.hi - self.lo
        # the few longest faces (slivers, caps) are tested on every plane: the window of the
        # sorted lows is the others' longest extent
        self.cut = float(np.quantile(ext, 0.99)) if len(ext) else 0.0
        long = ext > self.cut
        self.long = np.flatnonzero(long)
        short = np.flatnonzero(~long)
        self.order = short[np.argsort(self.lo[short], kind="stable")]
        self.lo_sorted = self.lo[self.order]
        self.scale = 1.0 + (float(np.abs(pn).max()) if len(pn) else 0.0)

    def crossing(self, offset: float) -> np.ndarray:
        m = 1e-9 * (self.scale + abs(offset))
        a = np.searchsorted(self.lo_sorted, offset - self.cut - m, "left")
        b = np.searchsorted(self.lo_sorted, offset + m, "right")
        c = self.order[a:b]
        c = c[self.hi[c] >= offset - m]
        if len(self.long):
            L = self.long
            c = np.concatenate([c, L[(self.lo[L] <= offset + m) & (self.hi[L] >= offset - m)]])
        return np.sort(c)


def section_segments(part: Part, origin, normal, s: np.ndarray | None = None,
                     faces: np.ndarray | None = None) -> Segments:
    """Oriented segments of the plane's section. ``faces`` restricts the search to a subset."""
    n = np.asarray(normal, float)
    if s is None:
        s = signed_distance(part, origin, n)
    above = s > 0
    cf = crossing_faces(part, above, faces)
    if len(cf) == 0:
        z = np.zeros(0, np.int64)
        return Segments(z, np.zeros((0, 3)), z, z, z)
    fv = part.faces[cf]                          # (k, 3)
    fe = part.face_edges[cf]                     # (k, 3) edge k joins corner k and k+1
    a = above[fv]
    a_next = a[:, [1, 2, 0]]                     # the next corner's side (np.roll is slower)
    down = a & ~a_next                           # edge crossed from above to below
    up = ~a & a_next
    k = np.arange(len(cf))
    e_start = fe[k, np.argmax(down, axis=1)]
    e_end = fe[k, np.argmax(up, axis=1)]
    eids, inv = _unique_ids(np.concatenate([e_start, e_end]), len(part.edges))
    ev = part.edges[eids]
    s0, s1 = s[ev[:, 0]], s[ev[:, 1]]
    t = s0 / (s0 - s1)
    p0, p1 = part.vertices[ev[:, 0]], part.vertices[ev[:, 1]]
    pts = p0 + t[:, None] * (p1 - p0)
    return Segments(eids, pts, inv[: len(cf)], inv[len(cf):], cf)


def _unique_ids(ids: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """``np.unique(ids, return_inverse=True)`` for ids in [0, n): by marking, not sorting, when
    n is not much larger than the ids (a plane check's section: a third of its time was the sort)."""
    if n > 64 * len(ids):
        u, inv = np.unique(ids, return_inverse=True)
        return u, inv.ravel()
    mark = np.zeros(n, bool)
    mark[ids] = True
    u = np.flatnonzero(mark)
    pos = np.empty(n, np.int64)
    pos[u] = np.arange(len(u))
    return u, pos[ids]


def section_area_moments(seg: Segments, origin, normal) -> tuple[float, np.ndarray]:
    """Area (mm²) of the section and its first moments (2,) in the plane frame at ``origin``.

    Exact for closed loops; needs no chaining (sums over oriented segments).
    """
    if len(seg) == 0:
        return 0.0, np.zeros(2)
    u, v = plane_frame(normal)
    o = np.asarray(origin, float)
    A, B = seg.a - o, seg.b - o
    xa, ya, xb, yb = A @ u, A @ v, B @ u, B @ v
    cr = xa * yb - xb * ya
    area = 0.5 * cr.sum()
    mx = ((xa + xb) * cr).sum() / 6.0
    my = ((ya + yb) * cr).sum() / 6.0
    return float(area), np.array([mx, my])


def chain_loops(seg: Segments) -> list[np.ndarray]:
    """Order the segments into closed loops; returns a list of (m, 3) point arrays."""
    k = len(seg)
    if k == 0:
        return []
    order = np.argsort(seg.start, kind="stable")
    pos = np.searchsorted(seg.start[order], seg.end)
    pos = np.minimum(pos, k - 1)
    nxt = order[pos]
    if not np.array_equal(seg.start[nxt], seg.end):
        raise RuntimeError("section segments do not close into loops (surface not closed?)")
    g = coo_matrix((np.ones(k), (np.arange(k), nxt)), shape=(k, k))
    ncomp, lab = connected_components(g, directed=True, connection="weak")
    root = np.full(ncomp, k, np.int64)
    np.minimum.at(root, lab, np.arange(k))
    # break each cycle before its root, then rank the lists by pointer jumping
    succ = nxt.copy()
    succ[succ == root[lab]] = -1
    dist = (succ >= 0).astype(np.int64)
    ptr = succ.copy()
    while np.any(ptr >= 0):
        live = ptr >= 0
        dist[live] += dist[ptr[live]]
        nxt_ptr = np.full(k, -1, np.int64)
        nxt_ptr[live] = ptr[ptr[live]]
        ptr = nxt_ptr
    size = np.bincount(lab, minlength=ncomp)
    rank = size[lab] - 1 - dist
    ordered = np.lexsort((rank, lab))
    pts = seg.edge_points[seg.start[ordered]]
    bounds = np.cumsum(size)[:-1]
    return np.split(pts, bounds)


@dataclass
class PolygonWithHoles:
    outer: np.ndarray               # (m, 2) counter-clockwise
    holes: list[np.ndarray]         # each (h, 2) clockwise

    def area(self) -> float:
        return _area(self.outer) + sum(_area(h) for h in self.holes)

    def to_shapely(self) -> shapely.Polygon:
        return shapely.Polygon(self.outer, self.holes)


def _area(p: np.ndarray) -> float:
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def loops_to_polygons(loops2: list[np.ndarray], min_area: float = 1e-12) -> list[PolygonWithHoles]:
    """Group oriented 2-D loops into polygons with holes (holes go to the smallest outer holding them)."""
    outers, holes = [], []
    for lp in loops2:
        if len(lp) < 3:
            continue
        a = _area(lp)
        if a > min_area:
            outers.append((a, lp))
        elif a < -min_area:
            holes.append(lp)
    outers.sort(key=lambda x: x[0])
    polys = [PolygonWithHoles(lp, []) for _, lp in outers]
    if holes and polys:
        shp = [shapely.Polygon(p.outer) for p in polys]
        for h in holes:
            probe = h.mean(axis=0) if len(h) < 4 else h[0]
            probe = shapely.Point(h[0])
            for poly, sp in zip(polys, shp):      # ascending area: first hit is the smallest
                if sp.covers(probe):
                    poly.holes.append(h)
                    break
    return polys


def section_polygons(part: Part, origin, normal, s: np.ndarray | None = None
                     ) -> tuple[list[PolygonWithHoles], list[np.ndarray]]:
    """Polygons with holes (2-D, plane frame at ``origin``) and the 3-D loops of a section."""
    seg = section_segments(part, origin, normal, s=s)
    loops3 = chain_loops(seg)
    u, v = plane_frame(normal)
    o = np.asarray(origin, float)
    loops2 = [np.column_stack([(lp - o) @ u, (lp - o) @ v]) for lp in loops3]
    return loops_to_polygons(loops2), loops3
