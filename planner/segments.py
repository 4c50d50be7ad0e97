"""Segments (spec §2b): a part that no single support-free sequence covers is split by planes
into pieces printed one after another, each from its base plane with its own sequence.

How the cuts are searched (after Wu et al., "General support-effective decomposition for
multi-directional 3-D printing", T-ASE 2019, whose ``pymdp`` runs a beam search over clipping
planes scored by the overhang area that remains):

* A piece is first planned as one sequence. When that is refused, the refusal carries the
  layers planned before it (valid layers of this piece) and the layer that is blocked.
* **Cut planes** are those layers: a base of a later segment must be a plane on which printed
  material lies (the checker asks for exactly that), and a layer the sequence has printed is
  such a plane with its whole section printed. Candidates are the layers 0, 1.5, 4, 8 and
  14 mm below the blocked one (a cut lower down leaves the piece above room to tilt towards
  what it needs before it reaches the blocked place).
* **Separating planes** split what lies above a cut into pieces that lean different ways
  (the two branches of a Y, the arms of a T). They contain the cut plane's normal, so each
  piece's cut wall stands upright on its base and stays within the overhang limit for any
  tilt up to 90° − α away from it. Their direction and offset come from the overhanging
  facets above the cut: each needs the build direction to tilt towards its own horizontal
  normal, and for each of 12 azimuths the offset that best puts the facets needing "+s" on
  the +s side and those needing "−s" on the other is found by one sorted sweep.
* **Score** of a candidate: the overhang area each resulting piece would still have in its
  best single direction within ``max_tilt`` (a 3-axis proxy of what the piece's sequence will
  manage; the sequence may bend, so it is a ranking, not a verdict), plus a charge per piece
  (``SEGMENT_CHARGE`` of the part's area), as the peer weighs the number of pieces. The
  ``BEAM`` best candidates are planned for real, recursively (a piece that is refused again
  is cut again, down to ``MAX_DEPTH``), the first whose pieces all plan is taken, within a
  budget of ``MAX_PIECE_PLANS`` pieces planned.

Every piece is planned in its own frame, in which its base plane is the plate (z = 0, +Z):
the sequence, the facet rule's ``plate_contact`` and the hollowing then apply to a segment
exactly as to a part, and the layers are moved back to the plate frame afterwards.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import shapely
import trimesh
from scipy.spatial.transform import Rotation

from .errors import InfeasibleSequence, PlanError
from .frames import plane_frame
from .params import PlanParams
from .part import Part
from .section import PolygonWithHoles
from .sequence import REACH_SHARE, Layer, plan_sequence
from .skeleton import Skeleton, extract_skeleton
from .verify import verify_layers

#: layers this far (mm, along the blocked layer's normal) below the blocked one are cut candidates
CUT_DEPTHS_MM = (0.0, 1.5, 4.0, 8.0, 14.0)
#: azimuths of separating planes tried per cut
AZIMUTHS = 12
#: candidates planned for real per cut level
BEAM = 3
#: a piece is cut at most this many times deep
MAX_DEPTH = 4
#: each segment costs this share of the part's surface area in the score
SEGMENT_CHARGE = 0.01
#: pieces smaller than this share of the part's volume make a candidate worthless (slivers)
MIN_PIECE_SHARE = 0.004
#: budget of the whole search: pieces planned (a count, not seconds, so that the outcome does not
#: depend on the machine's load, as the sequence's own budget)
MAX_PIECE_PLANS = 24
#: a last-resort wall-clock guard (seconds) on top of the count
SEGMENT_BUDGET_S = 1800.0
#: a candidate must leave at most this share of the unsplit piece's overhang (best single direction)
MIN_GAIN = 0.25
#: degrees of slack below α the score's single-direction proxy asks for
PROXY_MARGIN_DEG = 5.0
#: search effort of each piece's sequence (a share of planner.sequence.SEARCH_BUDGET)
PIECE_EFFORT = 1.0
#: a piece's sequence anticipates turns of up to this many layers' tilt (the whole part's search
#: keeps planner.sequence.BACKTRACK_MAX_RATIO, which refuses a ledge quickly): a piece starts on a
#: cut below a branch that leans away, and its first layers have the whole turn to make
PIECE_LEAD_RATIO = 20.0
#: below the top level, a cut that leaves one piece (a restart of the sequence) is tried at most once
RESTARTS_PER_LEVEL = 1


@dataclass
class Segment:
    """One segment: its closed sub-mesh and base in the plate frame, its own frame, its layers.

    ``part`` is the sub-mesh in the segment's own frame (base at z = 0, normal +Z); ``host`` is
    the piece the segment's layers were planned on (the segment itself, or, for a segment that was
    cut, the whole piece before the cut: the hollowing and the sections see the same surface the
    sequence saw). ``to_plate`` is the 4×4 rigid map of the own frame to the plate frame."""
    index: int
    parent: int | None
    base_origin: np.ndarray
    base_normal: np.ndarray
    mesh: trimesh.Trimesh
    part: Part
    host: Part
    to_plate: np.ndarray
    layers: list[Layer]
    #: the skeleton its sequence was planned with; None for a segment cut from a refused sequence
    skeleton: Skeleton | None
    info: dict = field(default_factory=dict)


@dataclass
class SegmentPlan:
    segments: list[Segment]
    stats: dict
    #: print order: (segment index, layer index within the segment)
    order: list[tuple[int, int]] = field(default_factory=list)


# ---------------------------------------------------------------- frames and meshes

def own_frame(origin, normal) -> np.ndarray:
    """4×4 map of the plate frame to a frame in which the plane (origin, normal) is z = 0, +Z."""
    n = np.asarray(normal, float)
    n = n / np.linalg.norm(n)
    if n[2] > 1 - 1e-12:
        R = np.eye(3)
    else:
        R = Rotation.align_vectors([[0.0, 0.0, 1.0]], [n])[0].as_matrix()
    M = np.eye(4)
    M[:3, :3] = R
    M[:3, 3] = -R @ np.asarray(origin, float)
    return M


def _apply(M: np.ndarray, pts: np.ndarray) -> np.ndarray:
    return pts @ M[:3, :3].T + M[:3, 3]


def part_of(mesh: trimesh.Trimesh) -> Part:
    return Part(vertices=np.asarray(mesh.vertices, float), faces=np.asarray(mesh.faces, np.int64),
                virtual=np.zeros(len(mesh.faces), bool))


def _manifold(part_or_mesh):
    import manifold3d as mf
    v = np.ascontiguousarray(part_or_mesh.vertices, np.float64)
    f = np.ascontiguousarray(part_or_mesh.faces, np.uint64)
    m = mf.Manifold(mf.Mesh64(vert_properties=v, tri_verts=f))
    if m.status() != mf.Error.NoError:
        return None
    return m


def _to_trimesh(m) -> trimesh.Trimesh:
    g = m.to_mesh64()
    out = trimesh.Trimesh(np.asarray(g.vert_properties)[:, :3], np.asarray(g.tri_verts, np.int64), process=True)
    return out


def layer_to(L: Layer, M: np.ndarray, **extras) -> Layer:
    """The layer moved by the rigid map M (its 2-D loops re-expressed in the new plane's frame)."""
    R = M[:3, :3]
    o2 = R @ L.origin + M[:3, 3]
    n2 = R @ L.normal
    n2 = n2 / np.linalg.norm(n2)
    A = plane_affine(L.normal, n2, R)
    polys = [PolygonWithHoles(p.outer @ A.T, [h @ A.T for h in p.holes]) for p in L.polygons]
    return Layer(index=L.index, t=L.t, origin=o2, normal=n2, k_min=L.k_min, k_max=L.k_max, volume=L.volume,
                 polygons=polys, cone_ok=L.cone_ok, overhang_worst_deg=L.overhang_worst_deg,
                 iterations=L.iterations, extras={**L.extras, **extras})


def plane_affine(n_from, n_to, R) -> np.ndarray:
    """2×2 matrix taking 2-D coordinates in plane_frame(n_from) to plane_frame(n_to) after R."""
    u, v = plane_frame(np.asarray(n_from, float))
    u2, v2 = plane_frame(np.asarray(n_to, float))
    Ru, Rv = R @ u, R @ v
    return np.array([[Ru @ u2, Rv @ u2], [Ru @ v2, Rv @ v2]])


def geometry_to(g, A: np.ndarray):
    """A 2-D shapely geometry mapped by the 2×2 matrix A (a rotation: stays valid)."""
    if g is None or g.is_empty:
        return g
    return shapely.affinity.affine_transform(g, [A[0, 0], A[0, 1], A[1, 0], A[1, 1], 0.0, 0.0])


# ---------------------------------------------------------------- the search

class SegmentSearch:
    """The beam search of the module docstring over one part (plate frame)."""

    def __init__(self, part: Part, params: PlanParams, progress=None, budget_s: float = SEGMENT_BUDGET_S,
                 skeleton_samples: int | None = None):
        self.params = params
        self.say = progress or (lambda f, m: None)
        self.deadline = time.perf_counter() + budget_s
        self.volume = float(part.volume)
        self.area = float(part.face_areas.sum())
        self.sin_a = math.sin(math.radians(params.overhang_angle - params.overhang_margin))
        # the score's 3-axis proxy asks for PROXY_MARGIN_DEG of slack: a piece whose only direction
        # sits exactly on the limit for two faces at once (a ceiling half and its cut wall at 45°)
        # is not one a sequence reaches in practice, and planning it only costs time
        self.sin_proxy = math.sin(math.radians(params.overhang_angle - params.overhang_margin - PROXY_MARGIN_DEG))
        self.tried = 0
        self.log: list[dict] = []
        self.samples = skeleton_samples or params.skeleton_samples
        self._dirs_cache: dict = {}

    # -- planning one piece in its own frame
    def _plan_piece(self, part_own: Part):
        sk = extract_skeleton(part_own, samples=self.samples, seed=self.params.seed)
        self.tried += 1
        return sk, plan_sequence(part_own, sk, self.params, effort=PIECE_EFFORT, lead_ratio=PIECE_LEAD_RATIO)

    def solve(self, mesh_plate: trimesh.Trimesh, base_o, base_n, depth: int = 0,
              refusal: InfeasibleSequence | None = None) -> list[dict]:
        """Plan a piece (plate frame) from its base: a list of segment records in print order.
        ``refusal``: the piece's own refusal when it was planned already (the whole part)."""
        M = own_frame(base_o, base_n)
        own = mesh_plate.copy()
        own.apply_transform(M)
        # the base plane is z = 0 of the own frame: what numerical dust lies below it is lifted onto it
        v = own.vertices.copy()
        v[:, 2] = np.maximum(v[:, 2], 0.0)
        own = trimesh.Trimesh(v, own.faces, process=False)
        part_own = part_of(own)
        if self.tried >= MAX_PIECE_PLANS or time.perf_counter() > self.deadline:
            raise InfeasibleSequence(f"the segment search spent its budget ({self.tried} pieces planned)",
                                     reason="segment_budget")
        try:
            if refusal is not None:
                raise refusal
            sk, seq = self._plan_piece(part_own)
        except InfeasibleSequence as exc:
            if depth >= MAX_DEPTH or not getattr(exc, "partial_layers", None):
                raise
            return self._cut(mesh_plate, part_own, M, base_o, base_n, exc, depth)
        self.say(min(0.95, 0.1 + 0.1 * self.tried), f"segment planned: {len(seq.layers)} layers")
        rec = dict(mesh=mesh_plate, part=part_own, host=part_own, M=M, base=(np.asarray(base_o, float),
                   np.asarray(base_n, float)), layers=seq.layers, skeleton=sk)
        return [rec], [(rec, m) for m in range(len(seq.layers))]

    def _cut(self, mesh_plate, part_own: Part, M, base_o, base_n, exc: InfeasibleSequence, depth: int):
        prefix: list[Layer] = exc.partial_layers
        man = _manifold(part_own)
        if man is None:
            raise exc
        cands = self.candidates(part_own, man, prefix)
        whole = self._proxy(trimesh.Trimesh(part_own.vertices, part_own.faces, process=False), _PLATE)
        self.log.append({"depth": depth, "blocked_layer": len(prefix), "candidates": len(cands),
                         "overhang_unsplit_mm2": round(whole, 3), "best": [c["summary"] for c in cands[:BEAM]]})
        # a cut is worth planning only when it leaves much less overhang than the piece has in its
        # best single direction: a ceiling that faces down all around stays a ceiling in any piece
        cands = [c for c in cands if c["summary"]["overhang_left_mm2"] <= MIN_GAIN * whole]
        if not cands:
            raise exc
        last = exc
        Minv = np.linalg.inv(M)
        beam, restarts = [], 0
        for c in cands:
            single = len(c["pieces"]) == 1 and c["summary"]["separator"] is None
            if single and (depth > 0 and restarts >= RESTARTS_PER_LEVEL or depth >= 2):
                continue
            # the segment below the cut is the refused sequence's first layers on the cut sub-mesh:
            # a cut plane that crosses an overhang the sequence had not reached yet clips off facets
            # that its last layer would deposit; such a cut is no candidate (planner.verify decides)
            try:
                verify_layers(part_of(c["below"]), prefix[:c["j"] + 1], self.params)
            except PlanError:
                c["summary"]["refused"] = "the segment below the cut fails its own check"
                continue
            restarts += single
            beam.append(c)
            if len(beam) >= BEAM:
                break
        for c in beam:
            if self.tried >= MAX_PIECE_PLANS or time.perf_counter() > self.deadline:
                break
            j = c["j"]
            L = prefix[j]
            below = c["below"]
            self.say(min(0.95, 0.1 + 0.1 * self.tried),
                     f"cut on layer {j} of {len(prefix)}, {len(c['pieces'])} pieces above")
            parent = dict(mesh=_moved(below, Minv), part=part_of(below), host=part_own, M=M,
                          base=(np.asarray(base_o, float), np.asarray(base_n, float)),
                          layers=prefix[:j + 1], skeleton=None)
            bo = _apply(Minv, L.origin[None])[0]
            bn = Minv[:3, :3] @ L.normal
            try:
                recs, orders = [parent], []
                for piece in c["pieces"]:
                    kids, order = self.solve(_moved(piece, Minv), bo, bn, depth + 1)
                    kids[0]["parent_rec"] = parent
                    recs += kids
                    orders.append(order)
                sep = c["sep"]
                if sep is not None:
                    sep = (Minv[:3, :3] @ sep[0], float(sep[1] + (Minv[:3, :3] @ sep[0]) @ Minv[:3, 3]))
                return recs, [(parent, m) for m in range(j + 1)] + interleave(orders, bo, bn, sep)
            except InfeasibleSequence as e2:
                last = e2
                continue
        raise last

    # -- candidates
    def candidates(self, part_own: Part, man, prefix: list[Layer]) -> list[dict]:
        top = prefix[-1]
        # how far each earlier layer lies below the last one, along the last one's normal
        depth_of = np.array([float((top.origin - L.origin) @ top.normal) for L in prefix])
        js = sorted({int(np.flatnonzero(depth_of >= d - 1e-9).max()) for d in CUT_DEPTHS_MM
                     if np.any(depth_of >= d - 1e-9)}, reverse=True)
        out = []
        for j in js:
            L = prefix[j]
            n = L.normal / np.linalg.norm(L.normal)
            off = float(L.origin @ n)
            above, below = man.split_by_plane(n.tolist(), off)
            if above.is_empty() or below.is_empty():
                continue
            below_m = _to_trimesh(below)
            comps = [_to_trimesh(c) for c in above.decompose()]
            comps = [c for c in comps if c.volume > 0]
            opts = [(None, comps)]
            for sep in self._separators(comps, L):
                pieces = []
                for c in comps:
                    mc = _manifold(c)
                    if mc is None:
                        pieces = None
                        break
                    a, b = mc.split_by_plane(sep[0].tolist(), sep[1])
                    pieces += [_to_trimesh(x) for x in a.decompose()] + [_to_trimesh(x) for x in b.decompose()]
                if pieces:
                    opts.append((sep, [p for p in pieces if p.volume > 0]))
            for sep, pieces in opts:
                if any(p.volume < MIN_PIECE_SHARE * self.volume for p in pieces):
                    continue
                # every piece stands on the cut (a piece parted off above it would start in the air)
                if any(float(((p.vertices - L.origin) @ n).min()) > self.params.plate_contact for p in pieces):
                    continue
                rem = sum(self._proxy(p, L) for p in pieces)
                score = rem + SEGMENT_CHARGE * self.area * (1 + len(pieces))
                out.append(dict(j=j, below=below_m, pieces=pieces, score=score, sep=sep, summary={
                    "cut_layer": j, "depth_mm": round(float(depth_of[j]), 3), "pieces": len(pieces),
                    "separator": None if sep is None else {"normal": np.round(sep[0], 4).tolist(),
                                                            "offset": round(sep[1], 4)},
                    "overhang_left_mm2": round(rem, 3), "score": round(score, 3)}))
        out.sort(key=lambda c: (c["score"], -c["summary"]["depth_mm"]))
        return out

    def _separators(self, comps: list[trimesh.Trimesh], L: Layer) -> list[tuple[np.ndarray, float]]:
        """Planes containing the cut's normal that part the overhangs needing opposite tilts."""
        n = L.normal / np.linalg.norm(L.normal)
        u, v = plane_frame(n)
        F, A, C = [], [], []
        for c in comps:
            fn, ar, ce = c.face_normals, c.area_faces, c.triangles_center
            lift = (c.vertices[c.faces] - L.origin) @ n
            off_base = lift.max(axis=1) > self.params.plate_contact
            over = (fn @ n < -self.sin_a) & off_base
            F.append(fn[over])
            A.append(ar[over])
            C.append(ce[over])
        if not F:
            return []
        F, A, C = np.vstack(F), np.concatenate(A), np.vstack(C)
        if A.sum() <= 0:
            return []
        h = F - np.outer(F @ n, n)
        seps = []
        for k in range(AZIMUTHS):
            phi = math.pi * k / AZIMUTHS
            s = math.cos(phi) * u + math.sin(phi) * v
            need = h @ s
            plus = need > 1e-6
            minus = need < -1e-6
            if not (A[plus].sum() > 0 and A[minus].sum() > 0):
                continue
            x = C @ s
            order = np.argsort(x)
            # offset c between sorted facets: gain = area of '+' right of c + area of '−' left of c
            a_plus = np.where(plus[order], A[order], 0.0)
            a_minus = np.where(minus[order], A[order], 0.0)
            left_minus = np.r_[0.0, np.cumsum(a_minus)]
            right_plus = a_plus.sum() - np.r_[0.0, np.cumsum(a_plus)]
            gain = left_minus + right_plus
            best = int(np.argmax(gain))
            xs = x[order]
            if best == 0 or best == len(xs):
                continue
            c_off = 0.5 * (xs[best - 1] + xs[best])
            # ties (several azimuths part the overhangs equally well): the widest gap between the
            # two groups is the plane farthest from both, the least likely to clip a feature
            share = round(float(gain[best]) / float(A[plus | minus].sum()), 6)
            seps.append((share, float(xs[best] - xs[best - 1]), s, c_off))
        seps.sort(key=lambda t: (-t[0], -t[1]))
        return [(s, float(c)) for g, gap, s, c in seps[:3] if g > 0.6]

    def _dirs(self, n: np.ndarray) -> np.ndarray:
        key = tuple(np.round(n, 9))
        if key not in self._dirs_cache:
            u, v = plane_frame(n)
            top = min(self.params.max_tilt, 75.0)
            dirs = [n]
            for th in np.radians(np.arange(7.5, top + 1e-9, 7.5)):
                for ph in np.linspace(0, 2 * math.pi, 16, endpoint=False):
                    dirs.append(math.cos(th) * n + math.sin(th) * (math.cos(ph) * u + math.sin(ph) * v))
            self._dirs_cache[key] = np.array(dirs)
        return self._dirs_cache[key]

    def _proxy(self, piece: trimesh.Trimesh, L: Layer) -> float:
        """Overhang area (mm²) of a piece in its best single build direction from the cut.

        A direction tilted θ from the cut's normal serves a facet that overhangs the cut's normal
        only if the layers can have turned by θ when they reach it: about δ a layer (δ the
        look-ahead's per-layer turn, REACH_SHARE · atan((k_max − k_min) / span), span the piece's
        width), so by height h above the cut at most (h / k̄) · δ, k̄ the mean of the band."""
        n = L.normal / np.linalg.norm(L.normal)
        lift = (piece.vertices[piece.faces] - L.origin) @ n
        keep = lift.max(axis=1) > self.params.plate_contact
        fn, ar = piece.face_normals[keep], piece.area_faces[keep]
        h = lift[keep].mean(axis=1)
        D = self._dirs(n)
        over = (fn @ D.T) < -self.sin_proxy
        u, v = plane_frame(n)
        span = max(float(np.ptp(piece.vertices @ u)), float(np.ptp(piece.vertices @ v)), 1e-6)
        k_lo, k_hi = self.params.k_min, self.params.k_max
        delta = REACH_SHARE * math.atan2(k_hi - k_lo, span)
        reach = h / (0.5 * (k_lo + k_hi)) * delta                       # radians, per facet
        tilt = np.arccos(np.clip(D @ n, -1.0, 1.0))                     # radians, per direction
        late = (fn @ n < -self.sin_proxy)[:, None] & (tilt[None, :] > reach[:, None])
        return float((ar[:, None] * (over | late)).sum(axis=0).min())


#: region points this close (mm) to a separating plane are on the wall two pieces share
WALL_BAND = 1.0


def interleave(orders: list[list], base_o, base_n, sep) -> list:
    """Print order of the pieces above one cut. Pieces that share a wall (a separating plane) rise
    together: the next layer printed is always that of the piece whose top at the wall is lowest,
    so no piece stands more than a layer above its neighbour where the nozzle passes beside it
    (printed one after the other, the second piece's nozzle would run along the first one's wall).
    Pieces without a shared wall are printed one after another."""
    if sep is None or len(orders) < 2:
        return [x for o in orders for x in o]
    s, c = np.asarray(sep[0], float), float(sep[1])
    bn = np.asarray(base_n, float)

    def key(item):
        rec, m = item
        L = rec["layers"][m]
        Minv = rec.setdefault("Minv", np.linalg.inv(rec["M"]))
        pts = np.vstack([np.vstack([p["outer"]] + p["holes"]) for p in L.region_3d()]) if L.polygons else np.zeros((1, 3))
        P = _apply(Minv, pts)
        h = (P - base_o) @ bn
        wall = np.abs(P @ s - c) <= WALL_BAND
        return float(h[wall].max()) if wall.any() else float(h.max())

    heads = [0] * len(orders)
    keys = [key(o[0]) if o else math.inf for o in orders]
    out = []
    while True:
        k = int(np.argmin(keys))
        if not math.isfinite(keys[k]):
            break
        out.append(orders[k][heads[k]])
        heads[k] += 1
        keys[k] = key(orders[k][heads[k]]) if heads[k] < len(orders[k]) else math.inf
    return out


#: the plate as a layer (the base of a piece in its own frame)
_PLATE = Layer(index=-1, t=0.0, origin=np.zeros(3), normal=np.array([0.0, 0.0, 1.0]), k_min=0.0, k_max=0.0,
               volume=0.0, polygons=[])


def _moved(mesh: trimesh.Trimesh, M: np.ndarray) -> trimesh.Trimesh:
    out = mesh.copy()
    out.apply_transform(M)
    return out


def plan_segments(part: Part, params: PlanParams, progress=None, budget_s: float = SEGMENT_BUDGET_S,
                  refusal: InfeasibleSequence | None = None) -> SegmentPlan:
    """Segments of a part (plate frame) that no single sequence covers; raises InfeasibleSequence
    when the search finds none within its budget. ``refusal``: the whole part's own refusal (its
    ``partial_layers`` are the first cut candidates), when it was planned already."""
    t0 = time.perf_counter()
    search = SegmentSearch(part, params, progress, budget_s)
    mesh = trimesh.Trimesh(part.vertices, part.faces, process=False)
    recs, order = search.solve(mesh, np.zeros(3), np.array([0.0, 0.0, 1.0]), refusal=refusal)
    segs: list[Segment] = []
    index_of: dict[int, int] = {}
    for k, r in enumerate(recs):
        index_of[id(r)] = k
    for k, r in enumerate(recs):
        parent = r.get("parent_rec")
        segs.append(Segment(index=k, parent=None if parent is None else index_of[id(parent)],
                            base_origin=r["base"][0], base_normal=r["base"][1], mesh=r["mesh"], part=r["part"],
                            host=r["host"], to_plate=np.linalg.inv(r["M"]), layers=r["layers"], skeleton=r["skeleton"]))
    stats = {"segments": len(segs), "pieces_planned": search.tried, "seconds": round(time.perf_counter() - t0, 3),
             "search": search.log}
    return SegmentPlan(segs, stats, [(index_of[id(r)], m) for r, m in order])


# ---------------------------------------------------------------- the plan of every segment, in the plate frame

@dataclass
class AssembledPlan:
    """Every segment's layers and hollowing moved to the plate frame, in print order."""
    layers: list[Layer]
    hollow: object                  # planner.hollow.HollowResult over all layers
    check: dict                     # merged verify_layers summaries
    hcheck: dict                    # merged verify_hollow summaries
    segment_of: np.ndarray          # (layers,) segment index of each layer
    docs: list[dict]                # layers.json "segments" entries (without the mesh file name)


def verify_segments(sp: SegmentPlan, params: PlanParams) -> list[dict]:
    """Each segment's own check (planner.verify) on its closed sub-mesh, from its base (spec §2b)."""
    return [verify_layers(s.part, s.layers, params) for s in sp.segments]


def assemble(sp: SegmentPlan, part: Part, params: PlanParams, checks: list[dict]) -> AssembledPlan:
    """Hollow each segment in its own frame (its own hollowing, closed towards every cut), then
    move layers and hollowing to the plate frame; ``checks``: :func:`verify_segments`."""
    from .hollow import HollowLayer, HollowResult, hollow_layers
    from .self_check import verify_hollow

    layers: list[Layer] = []
    hls: list = []
    seg_of: list[int] = []
    hchecks, docs, per_seg = [], [], []
    floor = roof = 0
    hstats: dict = {}
    for s in sp.segments:
        hol = hollow_layers(s.host, s.layers, params)
        hchk = verify_hollow(s.layers, hol, params)
        hchecks.append(hchk)
        floor, roof = max(floor, hol.floor_layers), max(roof, hol.roof_layers)
        for k, v in hol.stats.items():
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                hstats[k] = hstats.get(k, 0) + v
        R = s.to_plate[:3, :3]
        bo, bn = s.base_origin, s.base_normal / np.linalg.norm(s.base_normal)
        below = (bo.copy(), bn.copy())
        moved = []
        for L, h in zip(s.layers, hol.layers):
            # every layer names the plane it is printed on: layers of segments may interleave
            L2 = layer_to(L, s.to_plate, segment=s.index, base=below)
            below = (L2.origin.copy(), L2.normal.copy())
            A = plane_affine(L.normal, L2.normal, R)
            moved.append((L2, HollowLayer(region=geometry_to(h.region, A), material=geometry_to(h.material, A),
                                          hollow=geometry_to(h.hollow, A), offset=h.offset, r=h.r, solid=h.solid,
                                          support_overlap=h.support_overlap, extras=dict(h.extras))))
        per_seg.append(moved)
        docs.append({"index": s.index, "parent": s.parent, "base": {"origin": bo, "normal": bn},
                     "layer_count": len(s.layers), "volume": float(s.part.volume)})
    order = sp.order or [(s.index, m) for s in sp.segments for m in range(len(s.layers))]
    for k, m in order:
        L2, h2 = per_seg[k][m]
        L2.index = len(layers)
        layers.append(L2)
        hls.append(h2)
        seg_of.append(k)
    for d in docs:
        d["layers"] = np.flatnonzero(np.asarray(seg_of) == d["index"]).tolist()
    hol_all = HollowResult(layers=hls, mode=params.hollow_mode, closed=True, floor_layers=floor, roof_layers=roof,
                           stats={**hstats, "segments": len(sp.segments)})
    vol = float(sum(c["volume_sum"] for c in checks))
    check = {"layers": len(layers), "segments": len(sp.segments), "volume_sum": vol, "part_volume": part.volume,
             "volume_rel_error": abs(vol - part.volume) / part.volume,
             "segment_volume_sum": float(sum(s.part.volume for s in sp.segments)),
             "worst_overhang_dot": min(c["worst_overhang_dot"] for c in checks),
             "above_last_plane": max(c["above_last_plane"] for c in checks), "problems": [],
             "overhang_noise": {"patches": sum(c["overhang_noise"]["patches"] for c in checks),
                                "facets": sum(c["overhang_noise"]["facets"] for c in checks),
                                "feature_mm": params.feature_size, "plate_contact_mm": params.plate_contact},
             "per_segment": [{k: v for k, v in c.items() if k in ("layers", "volume_sum", "part_volume",
                                                                  "volume_rel_error", "worst_overhang_dot")}
                             for c in checks],
             "ok": True}
    seg_sum = check["segment_volume_sum"]
    if abs(seg_sum - part.volume) > 5e-3 * part.volume:
        from .errors import VerificationFailed
        raise VerificationFailed(f"the segments' volumes add up to {seg_sum:.2f} mm³ against the part's "
                                 f"{part.volume:.2f} mm³", problems=["segment_volume"])
    per_layer = []
    for k, m in order:
        per_layer.append({**hchecks[k]["per_layer"][m], "index": len(per_layer)})
    hcheck = {"ok": True, "problems": [], "hollow_volume": float(sum(h["hollow_volume"] for h in hchecks)),
              "per_layer": per_layer}
    for k in hchecks[0]:
        if k not in hcheck and isinstance(hchecks[0][k], (int, float)) and not isinstance(hchecks[0][k], bool):
            hcheck[k] = float(sum(h.get(k, 0) for h in hchecks))
    return AssembledPlan(layers, hol_all, check, hcheck, np.array(seg_of, np.int64), docs)

