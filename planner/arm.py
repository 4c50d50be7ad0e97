"""The whole UR5 in its cell: links as capsules, the cell's solids, the part printed so far.

One implementation for the planner's preflight (:mod:`planner.ur5_program`) and the machine
agent's pre-motion verification (:mod:`machine_agent.verify`).

Model
-----
* **Links** are capsules (a segment and a radius) fixed in the DH frames of
  :func:`planner.ur5.fk_all` (mm): base, shoulder, upper arm, elbow, forearm, the three wrists
  and the tool's capsules on the flange. The DH table collapses the arm into one plane; the
  real links sit beside it along the joint-2 axis (UR5: the upper arm 135.85 mm, the forearm
  16.15 mm, the wrist 109.15 mm = d4 off the base's axis plane), and the capsules are placed
  there. Radii (:data:`LINK_RADII`) enclose the housings of the CB3 joints with a few mm to
  spare; a cell overrides them.
* **The cell** (:class:`Cell`): the table (the plane ``z = table_z``), the plate (a box under
  the plate frame's xy plane), the pedestal the base stands on (a vertical cylinder from the
  table up to the base plane, when the base stands above the table), and fixed obstacles
  (boxes, possibly rotated, or the convex hulls of point sets). Every link except the base (it is bolted to the cell) keeps
  ``clearance`` mm from each of them; non-adjacent links keep ``self_clearance`` mm from each
  other (:data:`SELF_PAIRS`).
* **The part printed so far** (:class:`Printed`) is what the program deposits: the centre lines
  of its print moves. At a waypoint of layer ``l`` every bead of layers ``0..l`` counts as
  printed (the rest of the current layer included: conservative). A link clears it when it
  lies ``clearance + BEAD_MM`` above the supporting plane of those beads with the layer's
  normal (exact and cheap: the beads lie on or below their own planes, and the largest height
  over a layer's beads is reached on their convex hull); links that come nearer are checked
  against the beads themselves, sampled at :data:`BEAD_SPACING_MM`.

Distances are exact for the table and the self pairs (closed form), and for boxes and the
pedestal to the golden-section tolerance of a convex function along the segment (signed
distance to a convex solid is convex); the search runs only where a bounding-sphere bound does
not already decide. Motions between configurations are sampled in joint space at
:data:`SWEEP_STEP_RAD` (see :func:`sweep`): a linear (Cartesian) move between two close
waypoints deviates from the joint-linear path by about L·Δq²/8 (< 0.3 mm for Δq = 0.05 rad and
a 1 m arm), well inside the clearance.
"""
from __future__ import annotations

import math
import threading
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import ConvexHull, QhullError, cKDTree

from . import ur5
from .parallel import thread_map

#: radius (mm) of each link's capsule (see the module docstring)
LINK_RADII = {"base": 76.0, "shoulder": 62.0, "upper arm": 60.0, "elbow": 56.0, "forearm": 46.0,
              "wrist 1": 46.0, "wrist 2": 46.0, "wrist 3": 46.0}
#: UR5 offsets along the joint-2/3/4 axes (mm) of the upper arm, the forearm and (d4) the wrist
UPPER_ARM_OFFSET, FOREARM_OFFSET = 135.85, 16.15
#: the half-width and height of a bead added to the clearance from the printed part (mm)
BEAD_MM = 1.0
#: print moves are sampled this densely (mm) where a link comes near the printed part
BEAD_SPACING_MM = 2.0
#: joint-space sampling of motions between configurations (rad per joint)
SWEEP_STEP_RAD = 0.05
#: golden-section iterations along a segment (interval 0.618^22 ≈ 2.5e-5 of its length)
GOLDEN_ITERATIONS = 22
#: nearest beads looked at per sample of a link near the print
NEAREST_BEADS = 8
#: every so many rows of a path the distance to a solid is computed exactly (see _segment_sdf)
ANCHOR_STRIDE = 16
#: points evaluated at once against a hull obstacle's faces
HULL_CHUNK = 8192
#: each link's smallest distance (the report) is exact to this (mm); pass or fail is exact
REPORT_TOL = 0.5
#: configurations checked at once (bounds the temporaries to a few hundred MB)
CHUNK = 20_000
#: rows of a chunk whose self-pair distances are computed at once
PAIR_ROWS = 2048


@dataclass(frozen=True)
class Capsule:
    """A segment from point ``a`` in DH frame ``fa`` to point ``b`` in frame ``fb`` (mm), radius."""

    name: str
    fa: int
    a: tuple[float, float, float]
    fb: int
    b: tuple[float, float, float]
    radius: float


def ur5_links(dh: ur5.Ur5Dh = ur5.UR5, radii: dict | None = None) -> tuple[Capsule, ...]:
    """The UR5's own links (no tool) as capsules in its DH frames."""
    r = {**LINK_RADII, **(radii or {})}
    d1, d4, d5, d6 = (v * ur5.MM_PER_M for v in (dh.d1, dh.d4, dh.d5, dh.d6))
    ua, fo = UPPER_ARM_OFFSET, FOREARM_OFFSET
    return (
        Capsule("base", 0, (0, 0, 0), 0, (0, 0, d1), r["base"]),
        Capsule("shoulder", 1, (0, 0, 0), 1, (0, 0, ua), r["shoulder"]),
        Capsule("upper arm", 1, (0, 0, ua), 2, (0, 0, ua), r["upper arm"]),
        Capsule("elbow", 2, (0, 0, ua), 2, (0, 0, fo), r["elbow"]),
        Capsule("forearm", 2, (0, 0, fo), 3, (0, 0, fo), r["forearm"]),
        Capsule("wrist 1", 3, (0, 0, fo), 3, (0, 0, d4), r["wrist 1"]),
        Capsule("wrist 2", 4, (0, 0, 0), 4, (0, 0, d5), r["wrist 2"]),
        Capsule("wrist 3", 5, (0, 0, 0), 5, (0, 0, d6), r["wrist 3"]),
    )


#: links that may touch each other's capsules (neighbours in the chain, and the wrists among
#: themselves, whose housings interlock by design) are not checked; these are
SELF_PAIRS = (
    ("forearm", "base"), ("forearm", "shoulder"),
    ("wrist 1", "base"), ("wrist 1", "shoulder"),
    ("wrist 2", "base"), ("wrist 2", "shoulder"), ("wrist 2", "upper arm"),
    ("wrist 3", "base"), ("wrist 3", "shoulder"), ("wrist 3", "upper arm"), ("wrist 3", "elbow"),
    ("tool", "base"), ("tool", "shoulder"), ("tool", "upper arm"), ("tool", "elbow"), ("tool", "forearm"),
)


@dataclass(frozen=True)
class Box:
    """A box obstacle: ``R`` (3, 3) its axes in the base frame, ``centre`` (3,) and ``half`` (3,) mm."""

    name: str
    centre: np.ndarray
    R: np.ndarray
    half: np.ndarray

    def lower_bound(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        """A lower bound of the signed distance of segments A→B (..., 3): the gap between the
        box and the segment's bounding box in the box's own axes (−inf where they overlap)."""
        a, b = (A - self.centre) @ self.R, (B - self.centre) @ self.R
        gap = np.linalg.norm(np.maximum(np.maximum(np.minimum(a, b) - self.half, -self.half - np.maximum(a, b)), 0.0),
                             axis=-1)
        return np.where(gap > 0, gap, -np.inf)

    def sdf(self, p: np.ndarray) -> np.ndarray:
        """Signed distance (mm) of points (..., 3): negative inside."""
        q = np.abs((p - self.centre) @ self.R) - self.half
        out = np.linalg.norm(np.maximum(q, 0.0), axis=-1)
        return out + np.minimum(q.max(axis=-1), 0.0)


@dataclass(frozen=True)
class Hull:
    """A convex obstacle: the hull of points, as its face planes ``normals`` (m, 3) · x <= ``offsets``."""

    name: str
    normals: np.ndarray
    offsets: np.ndarray
    sphere: tuple = (np.zeros(3), np.inf)

    def lower_bound(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        c, rad = self.sphere
        mid, half = 0.5 * (A + B), 0.5 * np.linalg.norm(B - A, axis=-1)
        return np.linalg.norm(mid - c, axis=-1) - half - rad

    @classmethod
    def of_points(cls, name: str, pts) -> Hull:
        pts = np.asarray(pts, float)
        h = ConvexHull(pts)
        eq = h.equations                                       # n·x + c <= 0 inside, n unit
        c = pts[h.vertices].mean(axis=0)
        return cls(name, eq[:, :3].copy(), -eq[:, 3].copy(),
                   (c, float(np.linalg.norm(pts[h.vertices] - c, axis=1).max())))

    def sdf(self, p: np.ndarray) -> np.ndarray:
        """max over the faces of the plane distance: the signed distance inside, a lower bound
        of the distance outside (conservative: a link may be kept a little further off an edge)."""
        flat = p.reshape(-1, 3)
        out = np.empty(len(flat))
        for a in range(0, len(flat), HULL_CHUNK):
            out[a:a + HULL_CHUNK] = (flat[a:a + HULL_CHUNK] @ self.normals.T - self.offsets).max(axis=1)
        return out.reshape(p.shape[:-1])


@dataclass(frozen=True)
class Cylinder:
    """A vertical cylinder obstacle (the pedestal): axis through (x, y), z from ``z0`` to ``z1``."""

    name: str
    x: float
    y: float
    radius: float
    z0: float
    z1: float

    def lower_bound(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        c = np.array([self.x, self.y, 0.5 * (self.z0 + self.z1)])
        rad = float(np.hypot(self.radius, 0.5 * (self.z1 - self.z0)))
        mid, half = 0.5 * (A + B), 0.5 * np.linalg.norm(B - A, axis=-1)
        return np.linalg.norm(mid - c, axis=-1) - half - rad

    def sdf(self, p: np.ndarray) -> np.ndarray:
        radial = np.hypot(p[..., 0] - self.x, p[..., 1] - self.y) - self.radius
        axial = np.abs(p[..., 2] - 0.5 * (self.z0 + self.z1)) - 0.5 * (self.z1 - self.z0)
        q = np.stack([radial, axial], axis=-1)
        return np.linalg.norm(np.maximum(q, 0.0), axis=-1) + np.minimum(q.max(axis=-1), 0.0)


@dataclass
class Cell:
    """The robot's surroundings and its links (see the module docstring); build it with
    :meth:`from_calibration`."""

    links: tuple[Capsule, ...]
    table_z: float
    solids: tuple = ()
    clearance: float = 10.0
    self_clearance: float = 5.0
    dh: ur5.Ur5Dh = ur5.UR5
    _pairs: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        names = self.names

        def family(n):                                         # "tool 2" pairs as "tool"
            return "tool" if n.startswith("tool") else n
        pairs = {(family(a), family(b)) for a, b in SELF_PAIRS}
        self._pairs = np.array([(i, j) for i, a in enumerate(names) for j, b in enumerate(names)
                                if (family(a), family(b)) in pairs], dtype=int).reshape(-1, 2)
        self._ra = np.array([c.radius for c in self.links])
        self._fa = np.array([c.fa for c in self.links])
        self._fb = np.array([c.fb for c in self.links])
        self._pa = np.array([(*c.a, 1.0) for c in self.links])
        self._pb = np.array([(*c.b, 1.0) for c in self.links])

    @property
    def names(self) -> list[str]:
        return [c.name for c in self.links]

    @property
    def flange_rigid(self) -> np.ndarray:
        """(L,) bool: links placed by the flange's pose alone — both ends in the flange frame (6) or
        on joint 6's axis (frame 5's z axis, which that rotation leaves in place) — so at a given
        flange pose they lie in the same place whichever IK branch reaches it."""
        def rigid(frame: int, p) -> bool:
            return frame == 6 or (frame == 5 and p[0] == 0.0 and p[1] == 0.0)
        return np.array([rigid(c.fa, c.a) and rigid(c.fb, c.b) for c in self.links])

    @property
    def obstacle_names(self) -> list[str]:
        """Index of :attr:`Clearance.what`: the table, the cell's solids, each link (self
        collision), then the printed part."""
        return ["table"] + [s.name for s in self.solids] + [f"the {n}" for n in self.names] + ["printed part"]

    @classmethod
    def from_calibration(cls, cal, dh: ur5.Ur5Dh = ur5.UR5) -> Cell:
        """The cell of a :class:`planner.machine_config.Ur5Calibration` (its ``cell`` section,
        ``table_z`` and ``link_clearance``), with the tool from ``cell.tool`` or, by default,
        one capsule from the flange to ``cell.nozzle_length`` above the nozzle tip."""
        cc = cal.cell
        links = list(ur5_links(dh, cc.link_radii))
        if cc.tool is not None:
            for i, t in enumerate(cc.tool):
                links.append(Capsule("tool" if i == 0 else f"tool {i + 1}", 6, tuple(t.a), 6, tuple(t.b), t.radius))
        else:
            T = ur5.pose_to_matrix(np.asarray(cal.tool_offset, float))
            tip, axis = T[:3, 3], T[:3, 2]
            top = tip - cc.nozzle_length * axis            # the nozzle model ends here; the tool body above it
            if np.linalg.norm(top) > 1e-6 and top @ axis > 0:
                links.append(Capsule("tool", 6, (0.0, 0.0, 0.0), 6, tuple(top), cc.tool_radius))
        table = cal.table
        solids = []
        if cal.mount == "nozzle_on_robot":
            P = ur5.pose_to_matrix(np.asarray(cal.plate_pose, float))
            sx, sy = cc.plate_size
            t = cc.plate_thickness
            solids.append(Box("plate", P[:3, :3] @ np.array([0.0, 0.0, -t / 2]) + P[:3, 3], P[:3, :3],
                              np.array([sx / 2, sy / 2, t / 2])))
        if table < -1.0 and cc.pedestal_radius > 0:
            solids.append(Cylinder("pedestal", 0.0, 0.0, cc.pedestal_radius, float(table), 0.0))
        for ob in cc.obstacles:
            if hasattr(ob, "vertices"):
                solids.append(Hull.of_points(ob.name, ob.vertices))
                continue
            R = ur5.rotvec_to_matrix(np.asarray(ob.rotation, float))
            solids.append(Box(ob.name, np.asarray(ob.center, float), R, np.asarray(ob.size, float) / 2))
        return cls(links=tuple(links), table_z=float(table), solids=tuple(solids),
                   clearance=float(cal.link_clearance), self_clearance=float(cc.self_clearance), dh=dh)

    # ------------------------------------------------------------------ geometry

    def segments(self, q: np.ndarray) -> np.ndarray:
        """(n, L, 2, 3) capsule end points (mm, base frame) of configurations q (n, 6)."""
        F = ur5.fk_all(np.asarray(q, float).reshape(-1, 6), self.dh)          # (n, 7, 4, 4)
        A = np.einsum("nlij,lj->nli", F[:, self._fa, :3, :], self._pa)
        B = np.einsum("nlij,lj->nli", F[:, self._fb, :3, :], self._pb)
        return np.stack([A, B], axis=2)

    def table_clear(self, q: np.ndarray) -> np.ndarray:
        """(...,) bool: every link but the base keeps ``clearance`` from the table (the cheap test
        the IK branch choice uses for all eight solutions)."""
        q = np.asarray(q, float)
        F = ur5.fk_all(q.reshape(-1, 6), self.dh)[:, :, 2, :]            # (n, 7, 4): z rows only
        za = np.einsum("nlj,lj->nl", F[:, self._fa[1:]], self._pa[1:])
        zb = np.einsum("nlj,lj->nl", F[:, self._fb[1:]], self._pb[1:])
        low = np.minimum(za, zb) - self._ra[1:]
        return (low.min(axis=1) >= self.table_z + self.clearance).reshape(q.shape[:-1])

    def clearance_of(self, q: np.ndarray, layer: np.ndarray | None = None,
                     printed: Printed | None = None, stop_at_failure: bool = False) -> Clearance:
        """Smallest surface distance (mm) of every link to anything in the cell, per configuration
        (with ``stop_at_failure`` only up to the chunk of the first configuration that fails)."""
        q = np.asarray(q, float).reshape(-1, 6)
        parts = []
        chunks = thread_map(lambda a: self._clearance_chunk(q[a:a + CHUNK], None if layer is None else layer[a:a + CHUNK],
                                                            printed), range(0, len(q), CHUNK))
        for part in chunks:                 # in order (threads where parallel.threads allows)
            parts.append(part)
            if stop_at_failure and np.any(part[0] < self.clearance - 1e-9):
                chunks.close()
                break
        if not parts:
            L = len(self.links)
            return Clearance(np.zeros((0, L)), np.zeros((0, L), np.int16), self)
        return Clearance(np.vstack([p[0] for p in parts]), np.vstack([p[1] for p in parts]), self)

    def _clearance_chunk(self, q, layer, printed):
        S = self.segments(q)                                      # (n, L, 2, 3)
        n, L = S.shape[:2]
        r = self._ra
        A, B = S[:, :, 0], S[:, :, 1]
        names = self.obstacle_names
        best = np.full((n, L), np.inf)
        what = np.zeros((n, L), dtype=np.int16)       # an index of obstacle_names: 2 bytes, not 8

        def take(d, k):
            better = d < best
            best[better] = d[better]
            what[better] = k if np.ndim(k) == 0 else np.broadcast_to(k, d.shape)[better]

        cell_links = np.arange(1, L)                              # the base is bolted down
        d = np.full((n, L), np.inf)
        d[:, cell_links] = np.minimum(A[:, cell_links, 2], B[:, cell_links, 2]) - r[cell_links] - self.table_z
        take(d, 0)
        for k, solid in enumerate(self.solids, start=1):
            d = np.full((n, L), np.inf)
            # exact only where a link may fail or be the nearest to this solid (the report)
            d[:, cell_links] = _segment_sdf(A[:, cell_links], B[:, cell_links], solid,
                                            r[cell_links], self.clearance) - r[cell_links]
            take(d, k)
        base = 1 + len(self.solids)
        if len(self._pairs):
            i, j = self._pairs[:, 0], self._pairs[:, 1]
            # row-wise closed form: in blocks of rows, the same values with a tenth of the
            # temporaries (the pairs' (n, P, 3) copies were the largest of a chunk)
            dd = np.concatenate([_segment_distance(A[a:a + PAIR_ROWS, i], B[a:a + PAIR_ROWS, i],
                                                   A[a:a + PAIR_ROWS, j], B[a:a + PAIR_ROWS, j])
                                 for a in range(0, n, PAIR_ROWS)]) - r[i] - r[j] + (
                self.clearance - self.self_clearance)         # on the links' clearance scale
            for col, (a, b) in enumerate(self._pairs):
                for me, other in ((a, b), (b, a)):
                    dm = np.full((n, L), np.inf)
                    dm[:, me] = dd[:, col]
                    take(dm, base + other)
        if printed is not None and layer is not None:
            d = printed.distance(A, B, r, np.asarray(layer), self.clearance)
            take(d, len(names) - 1)
        return best, what


@dataclass
class Clearance:
    """``distance`` (n, L): each link's smallest clearance (mm) over everything in the cell; for
    the self pairs it is counted on the same scale (distance − self_clearance + clearance), so
    one threshold, the cell's ``clearance``, decides everywhere. ``what`` (n, L) indexes
    :attr:`Cell.obstacle_names`."""

    distance: np.ndarray
    what: np.ndarray
    cell: Cell

    @property
    def ok(self) -> np.ndarray:
        """(n,) bool: every link keeps its clearance."""
        return np.all(self.distance >= self.cell.clearance - 1e-9, axis=1)

    def first_failure(self) -> tuple[int, int] | None:
        bad = ~self.ok
        if not bad.any():
            return None
        i = int(np.argmax(bad))
        j = int(np.argmin(self.distance[i]))
        return i, j

    def describe(self, i: int, j: int | None = None) -> str:
        """'the <link> comes within X mm of <obstacle> (clearance Y mm)'."""
        j = int(np.argmin(self.distance[i])) if j is None else j
        link, obstacle = self.cell.names[j], self.cell.obstacle_names[int(self.what[i, j])]
        d = float(self.distance[i, j])
        if obstacle.startswith("the "):
            gap = d - self.cell.clearance + self.cell.self_clearance
            return (f"the {link} comes within {gap:.1f} mm of {obstacle} (self-collision; at least "
                    f"{self.cell.self_clearance:g} mm needed)")
        if d < 0:
            return f"the {link} cuts {-d:.1f} mm into the {obstacle} (clearance {self.cell.clearance:g} mm)"
        return f"the {link} comes within {d:.1f} mm of the {obstacle} (at least {self.cell.clearance:g} mm needed)"

    def per_link(self, index: np.ndarray | None = None, layer: np.ndarray | None = None) -> dict:
        """{link: {clearance_mm, what, waypoint, layer}}: where each link comes nearest."""
        out = {}
        for j, name in enumerate(self.cell.names):
            if not len(self.distance):
                break
            i = int(np.argmin(self.distance[:, j]))
            d = float(self.distance[i, j])
            what = self.cell.obstacle_names[int(self.what[i, j])]
            if what.startswith("the "):
                d = d - self.cell.clearance + self.cell.self_clearance
            out[name] = {"clearance_mm": round(d, 2) if math.isfinite(d) else None, "what": what,
                         "waypoint": int(i if index is None else index[i]),
                         "layer": None if layer is None else int(layer[i])}
        return out


# ------------------------------------------------------------------------------ printed part

class Printed:
    """The part printed so far, from a program's print moves (base frame, mm).

    ``pos`` (m, 3) waypoint positions, ``kind`` (m,) move kinds, ``layer`` (m,) their layers,
    ``normal`` (m, 3) the layer normal at each waypoint (the flow is along −normal). A print
    waypoint's bead runs from the previous waypoint to it.
    """

    def __init__(self, pos, kind, layer, normal, print_kind) -> None:
        pos, layer = np.asarray(pos, float), np.asarray(layer, np.int64)
        # ``print_kind``: the move kind (or kinds: the part's and the support's) that lays a bead
        pr = np.flatnonzero(np.isin(np.asarray(kind), np.atleast_1d(print_kind)))
        pr = pr[pr > 0]
        self.a, self.b, self.bead_layer = pos[pr - 1], pos[pr], layer[pr]
        layers, first_any = np.unique(layer, return_index=True)
        self.layers = layers
        # one normal per layer, from its first print waypoint (travel moves may be tilting)
        pl, first_print = np.unique(layer[pr], return_index=True)
        first = first_any.copy()
        first[np.searchsorted(layers, pl)] = pr[first_print]
        self.normal = np.asarray(normal, float)[first]           # (K, 3)
        self._support = self._supports()
        # the beads' bounding box through each layer (a cheap lateral bound)
        lo = np.full((len(layers), 3), np.inf)
        hi = np.full((len(layers), 3), -np.inf)
        if len(self.b):
            k = np.searchsorted(layers, self.bead_layer)
            for arr in (self.a, self.b):
                np.minimum.at(lo, k, arr)
                np.maximum.at(hi, k, arr)
        self._lo, self._hi = np.minimum.accumulate(lo, axis=0), np.maximum.accumulate(hi, axis=0)
        self._tree = None
        self._lock = threading.Lock()

    @classmethod
    def from_tcp(cls, tcp_mm: np.ndarray, kind, layer, print_kind) -> Printed:
        """From UR TCP poses (m, 4, 4) (mm): the layer normal is the TCP's −z."""
        return cls(tcp_mm[:, :3, 3], kind, layer, -tcp_mm[:, :3, 2], print_kind)

    def _supports(self) -> np.ndarray:
        """(K,) the largest n_k · x over the beads of layers up to k (their hulls' vertices)."""
        K = len(self.layers)
        if not len(self.b):
            return np.full(K, -np.inf)
        verts, vl = [], []
        order = np.argsort(self.bead_layer, kind="stable")
        bl = self.bead_layer[order]
        cuts = np.searchsorted(bl, self.layers)
        ends = np.append(cuts[1:], len(bl))
        for k, (s, e) in enumerate(zip(cuts, ends)):
            if e <= s:
                continue
            pts = np.vstack([self.a[order[s:e]], self.b[order[s:e]]])
            verts.append(_hull_points(pts))
            vl.append(np.full(len(verts[-1]), k))
        V, Vl = np.vstack(verts), np.concatenate(vl)
        out = np.full(K, -np.inf)
        block = max(1, 4_000_000 // max(len(V), 1))
        for a in range(0, K, block):
            M = self.normal[a:a + block] @ V.T                          # (block, |V|)
            M[Vl[None, :] > np.arange(a, min(a + block, K))[:, None]] = -np.inf
            out[a:a + block] = M.max(axis=1)
        return out

    def __getstate__(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k != "_lock"}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._lock = threading.Lock()

    def _beads(self):
        with self._lock:                    # the clearance's chunks may run in threads
            if self._tree is None:
                seg = self.b - self.a
                n = np.maximum(1, np.ceil(np.linalg.norm(seg, axis=1) / BEAD_SPACING_MM).astype(int))
                rep = np.repeat(np.arange(len(seg)), n)
                t = (np.arange(len(rep)) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n, n)
                pts = np.vstack([self.a[rep] + t[:, None] * seg[rep], self.b])
                self._pts_layer = np.concatenate([self.bead_layer[rep], self.bead_layer])
                self._tree = cKDTree(pts)
            return self._tree, self._pts_layer

    def distance(self, A, B, r, layer, clearance: float) -> np.ndarray:
        """(n, L) clearance (mm) of the capsules (A, B, r) at waypoints of ``layer`` (n,) from the
        beads printed by then; ``inf`` where the links lie far above them."""
        # the last layer at or before each row's (a row before layer 0: nothing printed yet)
        k = np.searchsorted(self.layers, layer, side="right") - 1
        none = k < 0
        k = np.maximum(k, 0)
        nrm, sup = self.normal[k], self._support[k]
        h = np.minimum(np.einsum("nlj,nj->nl", A, nrm), np.einsum("nlj,nj->nl", B, nrm)) - sup[:, None]
        bound = h - r[None] - BEAD_MM                          # a lower bound of the clearance
        # and the gap between the capsule's box and the beads' box
        gap = np.maximum(np.maximum(np.minimum(A, B) - self._hi[k][:, None], self._lo[k][:, None] - np.maximum(A, B)), 0.0)
        bound = np.maximum(bound, np.linalg.norm(gap, axis=-1) - r[None] - BEAD_MM)
        bound[none] = np.inf
        out = np.where(bound >= clearance, np.inf, bound)
        near = np.argwhere(bound < clearance)
        if not len(near):
            return out
        tree, pl = self._beads()
        # sample the near capsules' axes; the nearest beads of each sample, printed ones only
        i, j = near[:, 0], near[:, 1]
        a, b = A[i, j], B[i, j]
        m = np.maximum(2, np.ceil(np.linalg.norm(b - a, axis=1) / BEAD_SPACING_MM).astype(int) + 1)
        own = np.repeat(np.arange(len(near)), m)
        t = (np.arange(len(own)) - np.repeat(np.cumsum(m) - m, m)) / np.repeat(m - 1, m)
        pts = a[own] + t[:, None] * (b - a)[own]
        reach = r[j] + BEAD_MM + clearance + BEAD_SPACING_MM
        K = min(NEAREST_BEADS, len(tree.data))
        dist, idx = tree.query(pts, k=K, distance_upper_bound=float(reach.max()))
        dist, idx = dist.reshape(len(pts), K), idx.reshape(len(pts), K)
        found = np.isfinite(dist)
        ok_layer = np.zeros_like(found)
        ok_layer[found] = pl[idx[found]] <= layer[i][own][np.nonzero(found)[0]]
        dmin = np.where(ok_layer, dist, np.inf).min(axis=1)
        # all K nearest are beads not printed yet: every printed one lies farther than the K-th
        unsure = ~np.isfinite(dmin) & found[:, -1]
        dmin[unsure] = dist[unsure, -1]
        best = np.full(len(near), np.inf)
        np.minimum.at(best, own, dmin)
        # a bead point lies within BEAD_SPACING_MM of a sample (sampling both the beads and the axis)
        out[i, j] = np.where(np.isfinite(best), best - r[j] - BEAD_MM - BEAD_SPACING_MM, np.inf)
        return out


def _hull_points(pts: np.ndarray) -> np.ndarray:
    """The vertices of the (planar or spatial) convex hull of pts; all of them if degenerate."""
    if len(pts) < 4:
        return pts
    c = pts - pts.mean(axis=0)
    _, s, vt = np.linalg.svd(c, full_matrices=False)
    dim = int(np.sum(s > 1e-9 * max(s[0], 1e-12)))
    try:
        if dim == 2:
            return pts[ConvexHull(c @ vt[:2].T).vertices]
        if dim == 3:
            return pts[ConvexHull(pts).vertices]
    except QhullError:
        pass
    return pts


# ------------------------------------------------------------------------------ primitives

_G = (math.sqrt(5.0) - 1.0) / 2.0


def _segment_sdf(A: np.ndarray, B: np.ndarray, solid, r: np.ndarray, clearance: float) -> np.ndarray:
    """Smallest signed distance of segments A→B (n, L, 3) (capsule radii r (L,)) to a convex
    solid (its ``sdf`` and a cheap ``lower_bound``). Exact (to golden-section accuracy) wherever it
    matters: where the capsule may come within ``clearance``, and per link (column) on the rows
    that may hold its smallest value to within REPORT_TOL (branch and bound on the bounds);
    elsewhere the value is a lower bound, which lies above both (less REPORT_TOL)."""
    sdf = solid.sdf
    n, L = A.shape[:2]
    mid = 0.5 * (A + B)
    half = 0.5 * np.linalg.norm(B - A, axis=-1)
    # consecutive rows are near each other (a dense path): exact at every ANCHOR_STRIDE-th row,
    # and the distance moves by at most the larger displacement of the two end points
    anchors = np.arange(0, n, ANCHOR_STRIDE)
    ends_a = np.minimum(sdf(A[anchors]), sdf(B[anchors]))
    exact_a = _golden(A[anchors].reshape(-1, 3), B[anchors].reshape(-1, 3), sdf,
                      ends_a.reshape(-1)).reshape(len(anchors), L)
    # a cheap bound decides the rows that are far from the solid (most of them)
    lower = solid.lower_bound(A, B)
    thresh = np.maximum(clearance + r, exact_a.min(axis=0))[None, :] + 1e-9
    close = lower < thresh
    ends = np.full((n, L), np.inf)
    if close.any():
        rows, cols = np.nonzero(close)
        ends[rows, cols] = np.minimum(sdf(A[rows, cols]), sdf(B[rows, cols]))
        lower[rows, cols] = np.maximum(lower[rows, cols], sdf(mid[rows, cols]) - half[rows, cols])
        near = np.minimum(np.rint(rows / ANCHOR_STRIDE).astype(int), len(anchors) - 1)
        ar = anchors[near]
        disp = np.maximum(np.linalg.norm(A[rows, cols] - A[ar, cols], axis=-1),
                          np.linalg.norm(B[rows, cols] - B[ar, cols], axis=-1))
        lower[rows, cols] = np.maximum(lower[rows, cols], exact_a[near, cols] - disp)
    out = np.where(close & (lower >= ends - 1e-6), ends, lower)     # the minimum at an end: exact
    open_ = close & (lower < ends - 1e-6)
    ends[anchors] = ends_a
    out[anchors] = exact_a
    open_[anchors] = False
    need = open_ & (lower < clearance + r[None, :])
    if need.any():
        rows, cols = np.nonzero(need)
        out[rows, cols] = _golden(A[rows, cols], B[rows, cols], sdf, ends[rows, cols])
        open_[rows, cols] = False
    for j in range(L):                                    # the per-link minimum, certified
        cand = np.flatnonzero(open_[:, j])
        if not len(cand):
            continue
        cand = cand[np.argsort(lower[cand, j])]
        best = min(float(ends[:, j].min()), float(out[~open_[:, j], j].min()) if (~open_[:, j]).any() else np.inf)
        for a in range(0, len(cand), 1024):
            rows = cand[a:a + 1024]
            rows = rows[lower[rows, j] < best - REPORT_TOL]
            if not len(rows):
                break
            out[rows, j] = _golden(A[rows, j], B[rows, j], sdf, ends[rows, j])
            best = min(best, float(out[rows, j].min()))
    return out


def _golden(a: np.ndarray, b: np.ndarray, sdf, ends: np.ndarray) -> np.ndarray:
    """min over t in [0, 1] of sdf(a + t (b - a)) (convex in t) for (m, 3) segments."""
    lo, hi = np.zeros(len(a)), np.ones(len(a))
    x1, x2 = hi - _G, lo + _G
    f1 = sdf(a + x1[:, None] * (b - a))
    f2 = sdf(a + x2[:, None] * (b - a))
    for _ in range(GOLDEN_ITERATIONS):
        left = f1 < f2
        hi = np.where(left, x2, hi)
        lo = np.where(left, lo, x1)
        x_new = np.where(left, hi - _G * (hi - lo), lo + _G * (hi - lo))
        f_new = sdf(a + x_new[:, None] * (b - a))
        x2, f2, x1, f1 = (np.where(left, x1, x_new), np.where(left, f1, f_new),
                          np.where(left, x_new, x2), np.where(left, f_new, f2))
    return np.minimum(ends, np.minimum(f1, f2))


def _segment_distance(P0, P1, Q0, Q1) -> np.ndarray:
    """Distance between segments P0→P1 and Q0→Q1 (..., 3), closed form (Ericson, §5.1.9)."""
    d1, d2, r = P1 - P0, Q1 - Q0, P0 - Q0
    a = np.einsum("...i,...i->...", d1, d1)
    e = np.einsum("...i,...i->...", d2, d2)
    f = np.einsum("...i,...i->...", d2, r)
    c = np.einsum("...i,...i->...", d1, r)
    b = np.einsum("...i,...i->...", d1, d2)
    eps = 1e-12
    a_, e_ = np.maximum(a, eps), np.maximum(e, eps)
    denom = a * e - b * b
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(denom > eps * a_ * e_, np.clip((b * f - c * e) / np.where(denom > 0, denom, 1.0), 0.0, 1.0), 0.0)
    t = (b * s + f) / e_
    s = np.where(t < 0, np.clip(-c / a_, 0.0, 1.0), np.where(t > 1, np.clip((b - c) / a_, 0.0, 1.0), s))
    t = np.clip(t, 0.0, 1.0)
    return np.linalg.norm(P0 + s[..., None] * d1 - Q0 - t[..., None] * d2, axis=-1)


# ------------------------------------------------------------------------------ motions

def sweep(q: np.ndarray, q_before: np.ndarray | None = None,
          step: float = SWEEP_STEP_RAD) -> tuple[np.ndarray, np.ndarray]:
    """Configurations to check for the motion through ``q`` (n, 6), starting at ``q_before``
    (a joint move to q[0]) if given: q itself plus joint-linear samples wherever consecutive
    configurations differ by more than ``step`` in a joint. Returns (configurations (m, 6),
    index (m,) of the waypoint each belongs to: the samples of a motion count for the waypoint
    it moves to and come before it)."""
    q = np.asarray(q, float).reshape(-1, 6)
    prev = np.vstack([q[:1] if q_before is None else np.asarray(q_before, float).reshape(1, 6), q[:-1]])
    gap = np.abs(q - prev).max(axis=1)
    count = np.where(np.isfinite(gap), np.ceil(gap / step), 1).astype(int).clip(min=1)
    if np.all(count == 1):
        return q, np.arange(len(q))
    idx = np.repeat(np.arange(len(q)), count)
    f = (np.arange(len(idx)) - np.repeat(np.cumsum(count) - count, count) + 1) / np.repeat(count, count)
    Q = prev[idx] + f[:, None] * (q[idx] - prev[idx])
    last = f == 1.0
    Q[last] = q[idx[last]]
    return Q, idx
