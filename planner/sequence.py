"""Greedy optimisation of the variable-direction planar slicer sequence (paper §4.2).

Each step maximises Vol(S, S0) over the next plane P subject to
  * the thickness band: k_min <= k_v <= k_max at every point v of the section of P, with
    k_v = ((v - p0)·n0) / (n·n0) (spec §2, our reading of Eq. 6);
  * the support-free cone: n ∈ Φ(N(S0)) (Eqs. 7-8), and every facet that actually lies
    between P0 and P (near the new layer) self-supported under n;
  * t > t(S0): P crosses the skeleton D after the previous plane.

Search (our resolution of "search over (t, n)"). A plane near P0 is written in P0's frame
(u, v, n0) at the section centroid o as the height field h(ξ, η) = c + aξ + bη, i.e.
n ∝ n0 - a·u - b·v. Planes through D(t) with normal n and these (c, a, b) are the same
3-parameter family. In (c, a, b)
  * "the section of P lies between the heights k_min and k_max" becomes linear: P must
    pass above the contour of the part at height k_min and below the contour at k_max;
  * each cap n·m >= -sin α becomes a half-plane in (a, b) (exact up to the factor
    |n0 - a u - b v| = 1/(n·n0), carried from the previous iterate);
  * Vol(S, S0) is, to first order, A·c + M_ξ·a + M_η·b (area and moments of S0).
So each step is a 3-variable linear program (HiGHS). The solution is then checked exactly
(section of P, thickness at every section vertex, overhang of every facet between the
planes); violating points and facets are added as cuts and the LP is solved again, until
the exact check passes within ``search_tolerance``. A layer that fails the exact check is
never emitted. When no plane satisfies the constraints the plan fails with the layer
index and the reason (e.g. the tilt the cone needs against the tilt the band allows).

The sequence ends when the whole part lies below the last plane: the last plane passes
``tol.top`` below the part's highest point along its normal (the top of a closed part, the
open rim of an open one), so the last layer is not empty.
"""
from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, cKDTree

from .cone import SupportCone
from .constants import tol
from .errors import InfeasibleSequence
from .frames import plane_frame, unit
from .grid import FaceGrid
from .neighbourhood import neighbourhood, plate_faces
from .params import PlanParams
from .part import Part
from .section import FaceSpans, PolygonWithHoles, section_area_moments, section_polygons, section_segments
from .skeleton import Skeleton
from .tolerance import OverhangLedger, grow
from .volume import volume_below

ProgressFn = Callable[[float, str], None]

#: how often a plan may step back to tilt earlier before it gives up
MAX_BACKTRACKS = 60
#: steering: how many layers before a blocked one are re-planned, and for how many after it
STEER_BACK = 6
STEER_AFTER = 8
#: steering stops after this many attempts (a count, not a clock, so plans are deterministic
#: whatever the machine's load): a clear failure soon beats a search that cannot end well
MAX_STEER_ATTEMPTS = 48
#: only shortfalls up to this multiple of the per-layer tilt allowance are anticipated
BACKTRACK_MAX_RATIO = 8.0

#: faces more than this (mm) below P0 or above the band are certainly untouched by the next plane
BAND_MARGIN = 0.02


@dataclass
class Layer:
    index: int
    t: float
    origin: np.ndarray
    normal: np.ndarray
    k_min: float
    k_max: float
    volume: float
    polygons: list[PolygonWithHoles]          # region R(S), 2-D in the layer's plane frame at origin
    cone_ok: bool = True
    overhang_worst_deg: float = -90.0         # worst facet beyond α (<= 0 is fine)
    iterations: int = 1
    extras: dict = field(default_factory=dict)

    def region_3d(self) -> list[dict]:
        u, v = plane_frame(self.normal)
        o = self.origin
        lift = lambda p: (o + p[:, :1] * u + p[:, 1:2] * v)
        return [{"outer": lift(p.outer), "holes": [lift(h) for h in p.holes]} for p in self.polygons]


def base_plane(layers: list[Layer], i: int) -> tuple[np.ndarray, np.ndarray]:
    """The plane layer i is printed on: its segment's base for a segment's first layer, else the
    layer before (the plate for the first layer)."""
    base = layers[i].extras.get("base") if layers else None
    if base is not None:
        return np.asarray(base[0], float), np.asarray(base[1], float)
    if i <= 0:
        return np.zeros(3), np.array([0.0, 0.0, 1.0])
    return layers[i - 1].origin, layers[i - 1].normal


@dataclass
class SequenceResult:
    layers: list[Layer]
    stats: dict


class _Cuts:
    """Linear constraints A x <= b on x = (c, a, b)."""

    def __init__(self) -> None:
        self.rows: list[np.ndarray] = []
        self.rhs: list[np.ndarray] = []

    def add(self, A: np.ndarray, b: np.ndarray) -> None:
        if len(A):
            self.rows.append(np.asarray(A, float).reshape(-1, 3))
            self.rhs.append(np.asarray(b, float).ravel())

    def matrices(self):
        if not self.rows:
            return np.zeros((0, 3)), np.zeros(0)
        return np.vstack(self.rows), np.concatenate(self.rhs)


#: exact plane checks one sequence search may spend on re-plans (look-ahead and steering) before a
#: blocked layer is refused as it stands: a count, not seconds, so the outcome does not depend on
#: the machine (the s-column, the most searching of the shared plans, spends 14,640)
SEARCH_BUDGET = 50_000


def plan_sequence(part: Part, skeleton: Skeleton, params: PlanParams,
                  progress: ProgressFn | None = None, effort: float = 1.0,
                  support: bool = False, thin_first: bool = False,
                  lead_ratio: float = BACKTRACK_MAX_RATIO) -> SequenceResult:
    """The layer sequence (spec §2): :class:`SequenceSearch` run to the top. ``effort`` scales
    SEARCH_BUDGET (the later orientation candidates get less: a refusal should not take minutes).

    ``support`` (spec §2c, ``support = minimal`` once no orientation plans support-free): a layer
    for which the search finds no support-free plane is not refused; it is laid parallel to the
    plane below (the thickest layer the band allows there), and the facets it deposits beyond the
    overhang limit are left to support material (:mod:`planner.support`). Such layers carry
    ``extras["supported_facets"]``; every other layer is searched as without support.

    ``thin_first`` (with ``support``): the first layer is laid k_min thick, parallel to the plate,
    so that the overhanging facets of a round bottom fall into the second layer, which support on
    the plate can hold (nothing can stand under the first layer).

    ``lead_ratio``: shortfalls of tilt up to this multiple of the per-layer allowance are
    anticipated by the look-ahead. A refusal (:class:`InfeasibleSequence`) carries the layers
    planned before it as ``partial_layers``: they are valid, and :mod:`planner.segments` cuts the
    part on one of them (spec §2b)."""
    search = SequenceSearch(part, skeleton, params, progress, effort, support, thin_first, lead_ratio)
    try:
        return search.run()
    except InfeasibleSequence as exc:
        exc.partial_layers = list(search.layers)
        raise


class SequenceSearch:
    """The greedy sequence search with its look-ahead and steering (spec §2), as state carried
    from layer to layer; one :class:`LayerStep` searches each next plane.

    State (inspectable between steps):
      ``layers``            the layers emitted so far (a re-plan cuts them back);
      ``p0, n0, t0, V0``    the last plane P0 (the plate at first), its t and the volume below it;
      ``ledger``            the overhanging facets tolerated as tessellation noise so far (spec §2 rule 2);
      ``ahead``             the look-ahead's reach constraints: for layer i, pairs (d, c) with
                            n_i·d >= c (layer i-k at most k per-layer tilts δ from a direction d a
                            later layer needs: the backward reachability of d, see :func:`_reach_back`);
      ``fails``             how often each blocked layer sent the look-ahead back;
      ``hint``              steering: a target direction per layer, tried when a thin feature blocks;
      ``hint_tries``, ``steer_base``  per blocked layer: steered candidates tried, and the direction
                            it had when first blocked (the candidates are taken around it);
      ``span_prev``         the extent of the previous section (mm), which bounds the tilt per layer;
      ``full_step``         whether the next step solves over the full trust region;
      ``tolerant``, ``over_ok``  whether the exact check lets narrow patches (noise) or, in the
                            support mode's fallback, every overhanging facet through;
      counters              ``checks`` (exact plane checks, against ``budget``), ``lp_solves``,
                            ``backtracks``, ``steer_attempts``, ``supported_layers``.
    """

    def __init__(self, part: Part, skeleton: Skeleton, params: PlanParams, progress: ProgressFn | None = None,
                 effort: float = 1.0, support: bool = False, thin_first: bool = False,
                 lead_ratio: float = BACKTRACK_MAX_RATIO) -> None:
        p = self.p = params
        self.part, self.skeleton, self.progress = part, skeleton, progress
        self.support, self.thin_first, self.lead_ratio = support, thin_first, lead_ratio
        self.budget = max(1, int(SEARCH_BUDGET * effort))
        self.kmin, self.kmax = p.k_min, p.k_max
        self.alpha_eff = p.overhang_angle - p.overhang_margin
        self.sin_eff = math.sin(math.radians(self.alpha_eff))
        # a facet overhangs a plane of normal n when its normal's dot with n is below this
        self.over_dot = -self.sin_eff + 0.5 * tol.cone
        self.sin_alpha = math.sin(math.radians(p.overhang_angle))
        self.tan_step = math.tan(math.radians(p.max_step_tilt))
        self.cos_tilt = math.cos(math.radians(p.max_tilt))
        self.eps_k = max(tol.thickness, 0.2 * p.search_tolerance)
        self.edge_len = float(np.median(part.edge_lengths))
        self.total_height = float(part.bounds[1, 2])
        self.grid = part.meta.get("_grid") or FaceGrid.build(part)
        part.meta["_grid"] = self.grid
        z = np.array([0.0, 0.0, 1.0])
        self.plate = (np.array([skeleton.points[0, 0], skeleton.points[0, 1], 0.0]), z, 0.0, 0.0)
        self.layers: list[Layer] = []
        self.p0, self.n0, self.t0, self.V0 = self.plate
        self.ledger = OverhangLedger(part, p.feature_size)
        self.tolerant = False
        self.over_ok = False
        self.ahead: dict[int, list[tuple[np.ndarray, float]]] = {}
        self.fails: dict[int, int] = {}
        self.hint: dict[int, np.ndarray] = {}
        self.hint_tries: dict[int, int] = {}
        self.steer_base: dict[int, np.ndarray] = {}
        self.span_prev: float | None = None
        self.full_step = True
        self.checks = self.lp_solves = self.backtracks = self.steer_attempts = self.supported_layers = 0
        self.t_start = time.perf_counter()

    def height_fraction(self, point) -> float:
        """Progress as the height reached, for the progress callback."""
        return min(0.999, float(point[2]) / max(self.total_height, 1e-9))

    def run(self) -> SequenceResult:
        while True:
            i = len(self.layers)
            if i >= self.p.max_layers:
                raise InfeasibleSequence(f"the plan exceeds max_layers = {self.p.max_layers} at layer {i}", layer=i)
            step = LayerStep(self, i)
            accepted = step.solve()
            if accepted is None:
                accepted = self.recover(step)
                if accepted is None:
                    continue                      # re-planning from an earlier layer
            if step.on_trust_edge(accepted):
                self.full_step = True             # the narrow trust region bound the solution: solve again in full
                continue
            self.full_step = False
            if self.emit(step, accepted):
                break
        stats = {"layers": len(self.layers), "lp_solves": self.lp_solves, "backtracks": self.backtracks,
                 "steer_attempts": self.steer_attempts, "plane_checks": self.checks,
                 "supported_layers": self.supported_layers, "seconds": time.perf_counter() - self.t_start,
                 "t_last": self.layers[-1].t if self.layers else 0.0}
        return SequenceResult(layers=self.layers, stats=stats)

    def _replan_from(self, first: int) -> None:
        """Drop the layers from ``first`` on and continue from the one before."""
        del self.layers[first:]
        self.ledger.truncate(len(self.layers))
        self.p0, self.n0, self.t0, self.V0 = _state_after(self.layers, self.plate)

    def recover(self, st: LayerStep):
        """No plane passed for layer ``st.i``: re-plan earlier layers (the look-ahead towards the
        direction it needs, or steering around a thin feature) and return None; or, in the support
        mode, the fallback plane; else raise the refusal."""
        i, p = st.i, self.p
        extra = np.unique(np.concatenate(st.flagged)) if st.flagged else np.zeros(0, np.int64)
        in_way = np.setdiff1d(np.concatenate([st.nb, extra]), st.noise_b)
        err = _infeasible(i, st.bp, self.p0, self.n0, in_way, self.alpha_eff, self.kmin, self.kmax,
                          st.lo_pts, st.hi_pts, whole=self.part, reach=self.ahead.get(i))
        target, need = _needed_direction(st.bp.face_normals[in_way], self.alpha_eff, self.ahead.get(i, []), self.n0)
        if target is None and self.ahead.get(i):
            # the reach constraints recorded for this layer contradict each other or its facets
            # (recorded while earlier plans put their layers elsewhere): forget those from here
            # on and start the backward pass afresh from what this layer's facets need
            for j in [j for j in self.ahead if j >= i]:
                del self.ahead[j]
            target, need = _needed_direction(st.bp.face_normals[in_way], self.alpha_eff, [], self.n0)
        allow = err.details.get("tilt_allowed_deg", 0.0)
        if self.checks >= self.budget and not self.support:
            raise InfeasibleSequence(err.message + f" (the search spent its budget of {self.budget} plane checks on "
                                     f"re-plans and steering before this layer)",
                                     **err.details, search_budget_spent=True, plane_checks=self.checks)
        spent = self.checks >= self.budget
        # a bend that turns faster than the band allows can be anticipated; a ledge cannot
        if (not spent and target is not None and i > 0 and self.backtracks < MAX_BACKTRACKS and need > 1e-6
                and need <= self.lead_ratio * allow):
            self.backtracks += 1
            self.fails[i] = self.fails.get(i, 0) + 1
            # the demand profile: what the facets above need, station by station, so the whole
            # turn ahead is anticipated at once, not one failure at a time
            profile = (_demand_profile(self.part, self.p0, self.n0, st.o, self.span_prev, self.alpha_eff, self.kmax,
                                       plate_faces(self.part, p.plate_contact))
                       if self.fails[i] == 1 else None)
            back = _reach_back(self.ahead, i, target, need, allow, self.fails[i] - 1, profile=profile)
            self._replan_from(i - back)
            if self.progress is not None:
                self.progress(self.height_fraction(self.p0),
                              f"layer {i}: needs {need:.2f}° of tilt, the band allows {allow:.2f}° a layer; "
                              f"re-planning from layer {i - back} to reach that direction in time")
            return None
        # a thin feature (a slot or ledge a parallel plane has to enter): steer the layers before it
        # towards slightly tilted directions, one candidate at a time, and re-plan from there
        # candidates around the direction the layer had when it was first blocked (not around an
        # already steered one, which would make the search wander)
        cand = _steer_candidates(self.steer_base.setdefault(i, self.n0.copy()))
        k_try = self.hint_tries.get(i, 0)
        if (not spent and i > 0 and k_try < len(cand) and self.backtracks < MAX_BACKTRACKS + len(cand)
                and self.steer_attempts < MAX_STEER_ATTEMPTS):
            self.hint_tries[i] = k_try + 1
            self.steer_attempts += 1
            self.backtracks += 1
            back = int(min(i, STEER_BACK))
            for j in range(i - back, i + STEER_AFTER):
                self.hint[j] = cand[k_try]
            self._replan_from(i - back)
            if self.progress is not None:
                self.progress(self.height_fraction(self.p0),
                              f"layer {i}: blocked by a thin feature; trying a steered direction "
                              f"({k_try + 1}/{len(cand)}) from layer {i - back}")
            return None
        if not self.support:
            raise err
        # spec §2c: no support-free plane here; lay the layer parallel to the one below and
        # leave what it deposits beyond the overhang limit to support material
        self.over_ok = self.tolerant = True
        accepted = _parallel_plane(st.plane_of, st.exact_lazy, self.kmin, self.kmax, self.eps_k, st.oh,
                                   st.h_top if st.top_v is not None else None)
        self.over_ok = False
        if accepted is None:
            raise err
        for j in [j for j in self.ahead if j >= i]:
            del self.ahead[j]
        for j in [j for j in self.hint if j >= i]:
            del self.hint[j]
        self.supported_layers += 1
        return accepted

    def emit(self, st: LayerStep, accepted) -> bool:
        """Append the accepted plane as layer ``st.i``; True when it is the last one."""
        q, n, d, iters = accepted
        p, i, bp = self.p, st.i, st.bp
        segP, k, dots = d["segP"], d["k"], d["dots"]
        pts_sec = segP.edge_points
        self.span_prev = float(np.ptp(pts_sec @ np.column_stack([st.u, st.v]), axis=0).max()) if len(pts_sec) else None
        below_sums = st.below_sums
        if self.skeleton.guide == "volume":
            # no single-branch skeleton: t is the volume fraction below the plane (spec §2)
            origin = q
            V = (below_sums[0] - origin @ below_sums[1]) / 6.0 + volume_below(bp, origin, n)
            t = max(V / self.part.volume, self.t0 + 1e-9)
        else:
            t = self.skeleton.first_crossing(q, n, self.t0)
            if t is None or t <= self.t0:
                t = self.t0 + 1e-6
                origin = q
            else:
                origin = self.skeleton(t)[0]
                origin = origin - ((origin - q) @ n) * n
            V = (below_sums[0] - origin @ below_sums[1]) / 6.0 + volume_below(bp, origin, n)
        polys, _ = section_polygons(bp, origin, n)
        worst = float(np.degrees(np.arcsin(np.clip(-dots.min(), -1, 1))) - p.overhang_angle) if len(dots) else -90.0
        layer = Layer(index=i, t=float(t), origin=origin, normal=n, k_min=float(k.min()), k_max=float(k.max()),
                      volume=float(V - self.V0), polygons=polys,
                      cone_ok=bool(len(dots) == 0 or dots.min() >= -self.sin_alpha),
                      overhang_worst_deg=worst, iterations=iters, extras={"V_below": V})
        self.layers.append(layer)
        if len(d["bad_f"]):
            layer.extras["supported_facets"] = int(len(d["bad_f"]))
        if len(d["noise"]):
            self.ledger.commit(st.fid_b[d["noise"]], n, i)
            layer.extras["noise_facets"] = int(len(d["noise"]))
        if self.progress is not None:
            frac = self.height_fraction(origin)
            self.progress(frac, f"layer {i}: t={t:.4f} tilt={math.degrees(math.acos(np.clip(n[2], -1, 1))):.2f}° "
                                f"k=[{k.min():.3f}, {k.max():.3f}]")
        self.p0, self.n0, self.t0, self.V0 = origin, n, float(t), V
        return bool(st.final or (self.grid.height_bounds(q, n)[0] <= tol.top
                                 and self.grid.highest(self.part, q, n)[0] <= tol.top + 1e-9))


class LayerStep:
    """The search for one next plane above P0 (spec §2, the module docstring): the band of faces
    it can reach, the sections S0 and the thickness contours, the linear program's cuts in
    x = (c, a, b), the exact check of a candidate plane, and the fallbacks (offset scan, the
    feature-size tolerance). :meth:`solve` returns ``(q, n, check, iterations)`` or None;
    ``flagged``, ``noise_b`` and ``x_last`` record what it tried."""

    def __init__(self, s: SequenceSearch, i: int) -> None:
        self.s, self.i = s, i
        p, part, grid, p0, n0 = s.p, s.part, s.grid, s.p0, s.n0
        kmin, kmax, eps_k = s.kmin, s.kmax, s.eps_k
        self.u, self.v = u, v = plane_frame(n0)
        # the part's highest point above P0 (exactly only when the top is near)
        h_lo, h_hi = grid.height_bounds(p0, n0)
        if h_lo > kmax + 2 * kmin + 1.0:
            self.h_top, self.top_v = h_lo, None
        else:
            self.h_top, self.top_v = grid.highest(part, p0, n0)
        self.final = h_top_final = self.h_top <= kmax - eps_k
        # work on the band of faces the next plane can reach; the rest lies wholly below or above
        # the band allows about (k_max - k_min)/span of tilt across a section: a trust region a little
        # larger than that keeps the band of faces narrow; a solution on its edge is re-solved in full
        self.step = step = s.tan_step if (s.full_step or not s.span_prev) else min(
            s.tan_step, max(2.5 * (kmax - kmin) / s.span_prev, math.tan(math.radians(0.2))))
        self.bp, self.below_sums = bp, _ = _band(part, grid, p0, n0, math.inf if h_top_final else kmax,
                                                 math.sqrt(2) * step, BAND_MARGIN)
        self.h = h = (bp.vertices - p0) @ n0                     # heights above P0 along n0
        self.fid_b = bp.meta["fid"]
        self.real_b = ~bp.virtual & ~plate_faces(part, p.plate_contact)[self.fid_b]
        self._above_p0: np.ndarray | None = None
        self._along: dict[bytes, tuple] = {}
        # the section S0 (the plate section is taken just above z = 0)
        lift = tol.plate if i == 0 else 0.0
        self.seg0 = seg0 = section_segments(bp, p0 + lift * n0, n0, s=h - lift)
        if len(seg0) == 0:
            raise InfeasibleSequence(f"layer {i}: the previous plane no longer cuts the part", layer=i)
        self.area0, self.mom0 = area0, mom0 = section_area_moments(seg0, p0, n0)
        self.o = o = p0 + (mom0[0] / area0) * u + (mom0[1] / area0) * v if area0 > 0 else seg0.a.mean(axis=0)
        self.cuts = _Cuts()
        # planes the lazy check has rejected in this step, by (q, n): True for a reason the
        # feature-size tolerance does not touch (thickness, crossing, top, reach), else the
        # overhanging facets it found; the tolerant retry re-checks the same scan planes
        self.rejected: dict[bytes, object] = {}
        # thickness band: the contours at heights k_min and k_max
        seg_lo = section_segments(bp, p0 + (kmin + eps_k) * n0, n0, s=h - (kmin + eps_k))
        seg_hi = section_segments(bp, p0 + (kmax - eps_k) * n0, n0, s=h - (kmax - eps_k))
        self.lo_pts, self.hi_pts = seg_lo.edge_points, seg_hi.edge_points
        self.oh = float((o - p0) @ n0)
        # the cone of N(S0)
        nb = neighbourhood(bp, p0, n0, p.geodesic_radius, s=h, eligible=self.real_b)
        self.nb = nb[self.real_b[nb]]
        self.cone_normals = bp.face_normals[self.nb]
        self.fill_cuts(self.cone_normals)
        objective = -np.array([area0, mom0[0] - area0 * ((o - p0) @ u), mom0[1] - area0 * ((o - p0) @ v)])
        self.free_bounds = [(None, None), (-step, step), (-step, step)]
        bounds = self.free_bounds
        if i in s.hint:
            # steer towards the hinted direction as fast as the band allows (tilt first, volume second)
            w = s.hint[i] / float(s.hint[i] @ n0)
            ad, bd = -float(w @ u), -float(w @ v)
            if abs(ad) + abs(bd) > 1e-9:
                bounds = [(None, None), (min(0.0, ad, step), max(0.0, ad)) if abs(ad) > 1e-12 else (0.0, 0.0),
                          (min(0.0, bd), max(0.0, bd)) if abs(bd) > 1e-12 else (0.0, 0.0)]
                bounds[1] = (max(bounds[1][0], -step), min(bounds[1][1], step))
                bounds[2] = (max(bounds[2][0], -step), min(bounds[2][1], step))
                big = 10.0 * area0 * kmax / max(ad * ad + bd * bd, 1e-12)
                objective = objective - big * np.array([0.0, ad, bd])
        self.objective, self.bounds = objective, bounds
        self.flagged: list[np.ndarray] = []
        self.noise_b = np.zeros(0, np.int64)           # local ids of cone facets set aside as noise
        self.x_last = None

    def xy(self, pts):
        d = pts - self.o
        return d @ self.u, d @ self.v

    def add_cone(self, ms: np.ndarray, s_factor: float, sin_lim: float | None = None) -> None:
        u, v, n0, step = self.u, self.v, self.s.n0, self.step
        sin_lim = self.s.sin_eff if sin_lim is None else sin_lim
        mu, mv, mn = ms @ u, ms @ v, ms @ n0
        rhs = mn + (sin_lim - tol.cone) * s_factor
        # a cap that holds over the whole trust region can never bind: leave it out of the LP
        live = rhs - (np.abs(mu) + np.abs(mv)) * step <= 0
        mu, mv, rhs = mu[live], mv[live], rhs[live]
        pos = rhs > 1e-12
        if pos.sum() > 8:
            # a·m_u + b·m_v <= r with r > 0 is (a, b)·p <= 1 for p = (m_u, m_v)/r: only the points on
            # the convex hull of the p's can bind (max of a linear function over a set)
            pts = np.column_stack([mu[pos], mv[pos]]) / rhs[pos, None]
            try:
                keep = np.zeros(len(rhs), bool)
                keep[np.flatnonzero(pos)[ConvexHull(pts).vertices]] = True
                keep |= ~pos
                mu, mv, rhs = mu[keep], mv[keep], rhs[keep]
            except Exception:       # degenerate (collinear) point sets: keep every row
                pass
        self.cuts.add(np.column_stack([np.zeros(len(rhs)), mu, mv]), rhs)

    def add_band(self, pts_lo, pts_hi, s_factor, thin=False) -> None:
        s = self.s
        # a linear function's extremes over a point set sit on its convex hull: keep hull points only
        pts_lo, pts_hi = _hull_points(pts_lo, self.xy), _hull_points(pts_hi, self.xy)
        if thin:
            # the LP only needs the contours roughly: the exact check adds whatever it misses as cuts
            pts_lo, pts_hi = pts_lo[:: max(1, len(pts_lo) // 24)], pts_hi[:: max(1, len(pts_hi) // 24)]
        if len(pts_hi):
            x, y = self.xy(pts_hi)
            self.cuts.add(np.column_stack([np.ones_like(x), x, y]), np.full(len(x), s.kmax / s_factor - s.eps_k - self.oh))
        if len(pts_lo):
            x, y = self.xy(pts_lo)
            self.cuts.add(-np.column_stack([np.ones_like(x), x, y]),
                          -np.full(len(x), s.kmin / s_factor + s.eps_k - self.oh))

    def fill_cuts(self, ms: np.ndarray) -> None:
        """The LP's starting constraints, with the cone of the facet normals ``ms``."""
        s = self.s
        self.cuts.rows.clear()
        self.cuts.rhs.clear()
        self.add_band(self.lo_pts, self.hi_pts, 1.0, thin=True)
        self.add_cone(_dedupe(ms), 1.0)
        for d_a, cos_a in s.ahead.get(self.i, []):
            self.add_cone(d_a[None, :], 1.0, -cos_a)
        # never build downwards / beyond max_tilt: n·z >= cos(max_tilt)
        z = np.array([0.0, 0.0, 1.0])
        zu, zv, zn = z @ self.u, z @ self.v, z @ s.n0
        self.cuts.add(np.array([[0.0, zu, zv]]), np.array([zn - max(s.cos_tilt, 1e-6)]))
        # leave at least k_min for a last layer: stay k_min below the top, or take it all
        if not self.final and self.top_v is not None and self.h_top < s.kmax + 2 * s.kmin:
            x, y = self.xy(self.top_v[None, :])
            self.cuts.add(np.array([[1.0, x[0], y[0]]]), np.array([self.h_top - 1.5 * s.kmin - self.oh - s.eps_k]))

    def plane_of(self, x):
        s = self.s
        p0, n0, o = s.p0, s.n0, self.o
        c, a, bb = x
        n = unit(n0 - a * self.u - bb * self.v)
        q = p0 + ((o - p0) - ((o - p0) @ n0) * n0) + (self.oh + c) * n0
        if self.final:
            # through the highest remaining point along n, tol.top below it
            top = float(((self.bp.vertices - q) @ n).max())
            q = q + (top - tol.top) * n
        return q, n

    def exact(self, q, n, lazy: bool = False):
        """Exact check of the plane (q, n): returns (ok, data).

        ``lazy`` (the offset scan and the support fallback, which read the data of a passing plane
        only): a failing plane is returned as ``(False, None)`` at its first failing check, the
        cheapest first, and the noise question stops at the first real overhang (the verdict is
        the same; at a million faces the narrow-patch test on every scanned plane was the cost)."""
        s, bp = self.s, self.bp
        p0, n0, kmin, kmax, eps_k = s.p0, s.n0, s.kmin, s.kmax, s.eps_k
        s.checks += 1
        key = None
        if lazy and not s.over_ok:
            key = q.tobytes() + n.tobytes()
            seen = self.rejected.get(key)
            if seen is True or (seen is not None and not s.tolerant):
                return False, None
            if seen is not None and not s.ledger.all_narrow(self.fid_b[seen], n):
                return False, None
        s_fac = 1.0 / float(n @ n0)
        sP = (bp.vertices - q) @ n
        # (a lazy check is an offset scan's: its planes share a normal, and the faces they can
        # cross are found by the normal's spans; the same section)
        segP = section_segments(bp, q, n, s=sP, faces=self.along(n)[0].crossing(float(q @ n)) if lazy else None)
        if len(segP) == 0:
            return False, None
        pts = segP.edge_points
        k = ((pts - p0) @ n0) * s_fac
        bad_hi = k > kmax - 0.5 * eps_k
        bad_lo = k < kmin + 0.5 * eps_k
        if lazy and (bad_hi.any() or bad_lo.any()):
            if key is not None:
                self.rejected[key] = True
            return False, None
        # the previous section must lie below P (planes do not cross in the part)
        seg0 = self.seg0
        above0 = ((seg0.edge_points - q) @ n) >= 0 if self.i > 0 else np.zeros(len(seg0.edge_points), bool)
        # the look-ahead's reach constraints of this layer
        bad_reach = [(d_a, c_a) for d_a, c_a in s.ahead.get(self.i, []) if float(n @ d_a) < c_a - 1e-9]
        # near the top: leave at least k_min for the last layer (the LP has this as a cut; the
        # offset scan needs it checked), measured at the highest point left above this plane
        bad_top = None
        if not self.final and self.top_v is not None and self.h_top < kmax + 2 * kmin:
            rem, v_top = s.grid.highest(s.part, q, n)
            if tol.top < rem < kmin + tol.top + 2 * eps_k:
                bad_top = v_top
        if lazy and (above0.any() or bad_top is not None or (not s.over_ok and bad_reach)):
            if key is not None:
                self.rejected[key] = True
            return False, None
        # facets deposited by this layer: between the planes and near its section
        cent = bp.centroids
        near_r = kmax + 3 * s.edge_len
        over = None
        if lazy and not s.over_ok:
            # only overhanging facets can fail the plane here: those first (the real facets not
            # below P0 that overhang under n, kept per normal), and only they are measured
            # against the section (the KD-tree query of every facet between the planes was a
            # third of the check); the same facets as below, so the same verdict
            o_n = self.along(n)[1]
            over = o_n[((cent[o_n] - q) @ n) <= 1e-3]
            if len(over):
                over = over[np.isfinite(cKDTree(pts).query(cent[over], distance_upper_bound=near_r)[0])]
            if len(over) and (not s.tolerant or not s.ledger.all_narrow(self.fid_b[over], n)):
                self.rejected[key] = over
                return False, None
        a = self.above_p0()
        idx = a[((cent[a] - q) @ n) <= 1e-3]
        if len(idx):
            d_near = cKDTree(pts).query(cent[idx], distance_upper_bound=near_r)[0]
            idx = idx[np.isfinite(d_near)]
        dots = bp.face_normals[idx] @ n
        bad_f = dots < s.over_dot
        noise = np.zeros(0, np.int64)
        if s.tolerant and bad_f.any():
            # spec §2 rule 2: overhanging facets that form, with those of the layers before, only
            # patches narrower than overhang_feature are tessellation noise
            cand = idx[bad_f]
            if lazy and not s.over_ok:
                # (the same facets as the early test above found all narrow: not asked again)
                if not (over is not None and np.array_equal(cand, over)) and not s.ledger.all_narrow(self.fid_b[cand], n):
                    self.rejected[key] = cand
                    return False, None
                narrow = np.ones(len(cand), bool)
            else:
                narrow = s.ledger.narrow(self.fid_b[cand], n)
            noise = cand[narrow]
            bad_f[np.flatnonzero(bad_f)[narrow]] = False
        ok = not (bad_hi.any() or bad_lo.any() or above0.any() or bad_top is not None
                  or (not s.over_ok and (bad_f.any() or bad_reach)))
        return ok, dict(segP=segP, sP=sP, k=k, dots=dots, pts=pts, bad_hi=bad_hi, bad_lo=bad_lo,
                        bad_f=idx[bad_f], noise=noise, above0=above0, s_fac=s_fac, bad_reach=bad_reach,
                        bad_top=bad_top)

    def above_p0(self) -> np.ndarray:
        """The band's real facets not below P0 (their centroids): the same for every plane of the step."""
        if self._above_p0 is None:
            self._above_p0 = np.flatnonzero((((self.bp.centroids - self.s.p0) @ self.s.n0) >= -1e-3) & self.real_b)
        return self._above_p0

    def along(self, n: np.ndarray) -> tuple[FaceSpans, np.ndarray]:
        """For the planes of normal ``n`` (an offset scan's): the band's faces by their extent along
        n, and the facets of :meth:`above_p0` that overhang under n."""
        key = n.tobytes()
        got = self._along.get(key)
        if got is None:
            a = self.above_p0()
            over = a[(self.bp.face_normals[a] @ n) < self.s.over_dot]
            got = self._along[key] = (FaceSpans(self.bp, n), over)
        return got

    def exact_lazy(self, q, n):
        return self.exact(q, n, lazy=True)

    def solve(self):
        """The LP with exact-check cuts, then the offset scan; strictly first, then with the
        feature-size tolerance when some facet in the way is tessellation noise."""
        s, i = self.s, self.i
        kmin, kmax, eps_k = s.kmin, s.kmax, s.eps_k
        accepted = None
        if s.thin_first and s.support and i == 0:
            s.over_ok = s.tolerant = True
            accepted = _parallel_plane(self.plane_of, self.exact_lazy, kmin, kmax, eps_k, self.oh, None,
                                       ks=[kmin + 2 * eps_k])
            s.over_ok = False
        s.tolerant = False
        cone_ms = self.cone_normals
        for attempt in range(0 if accepted is not None else 2):
            if attempt == 1:
                # nothing passed the strict check (every overhanging facet a violation): try again
                # with the feature-size tolerance, if some facet in the way is tessellation noise
                cand = self.nb[(self.cone_normals @ s.n0) < s.over_dot]
                cand = np.unique(np.concatenate([cand] + self.flagged)) if self.flagged else cand
                if not len(cand):
                    break
                narrow = s.ledger.narrow(self.fid_b[cand], s.n0)
                if not narrow.any():
                    break
                self.noise_b = cand[narrow]
                s.tolerant = True
                cone_ms = self.bp.face_normals[np.setdiff1d(self.nb, self.noise_b)]
                self.fill_cuts(cone_ms)
            x_last = None
            for it in range(12):
                A, b = self.cuts.matrices()
                if self.final:
                    x = _final_plane(A, b, self.bounds)
                else:
                    res = linprog(self.objective, A_ub=A, b_ub=b, bounds=self.bounds, method="highs")
                    if res.status != 0 and self.bounds is not self.free_bounds:
                        # a steering hint restricts the tilt to the way towards its direction; when the
                        # facets need another way, the hint steers (objective) but does not restrict
                        res = linprog(self.objective, A_ub=A, b_ub=b, bounds=self.free_bounds, method="highs")
                    x = res.x if res.status == 0 else None
                s.lp_solves += 1
                if x is None:
                    break
                x_last = x
                q, n = self.plane_of(x)
                ok, d = self.exact(q, n)
                if d is None:
                    break
                if ok:
                    accepted = (q, n, d, it + 1)
                    break
                if self.final and (d["bad_hi"].any() or d["bad_lo"].any()) and not len(d["bad_f"]):
                    k = d["k"]
                    raise InfeasibleSequence(
                        f"layer {i}: the last layer over the top would be {k.min():.3f}–{k.max():.3f} mm thick, outside "
                        f"[{kmin:g}, {kmax:g}] mm", layer=i, k_min=float(k.min()), k_max=float(k.max()))
                self.add_band(d["pts"][d["bad_lo"]], d["pts"][d["bad_hi"]], d["s_fac"])
                if len(d["bad_f"]):
                    self.flagged.append(d["bad_f"])
                    self.add_cone(self.bp.face_normals[d["bad_f"]], d["s_fac"])
                if d["above0"].any():
                    self.add_band(self.seg0.edge_points[d["above0"]], np.zeros((0, 3)), d["s_fac"])
                for d_a, c_a in d["bad_reach"]:
                    self.add_cone(d_a[None, :], d["s_fac"], -c_a)
                if d["bad_top"] is not None:
                    x_t, y_t = self.xy(np.asarray(d["bad_top"], float)[None, :])
                    h_t = float((np.asarray(d["bad_top"], float) - s.p0) @ s.n0)
                    self.cuts.add(np.array([[1.0, x_t[0], y_t[0]]]), np.array([h_t - 1.5 * kmin - self.oh - eps_k]))
            self.x_last = x_last
            if accepted is None and not self.final:
                # the facets a layer deposits depend on where its plane lies (a thin slot can be
                # crossed in one layer but not entered): scan the offset at search_tolerance steps
                accepted = _scan_offsets(self.plane_of, self.exact_lazy, x_last, s.n0, self.u, self.v, kmin, kmax,
                                         s.p.search_tolerance, cone_ms, s.alpha_eff, self.step)
                s.lp_solves += 1
            if accepted is not None:
                break
        return accepted

    def on_trust_edge(self, accepted) -> bool:
        """Whether the accepted plane lies on the edge of a narrowed trust region (the step is then
        solved again over the full one)."""
        if self.step >= self.s.tan_step:
            return False
        n = accepted[1]
        w = n / float(n @ self.s.n0)
        return max(abs(float(w @ self.u)), abs(float(w @ self.v))) >= self.step * (1 - 1e-6)


def _parallel_plane(plane_of, exact, kmin: float, kmax: float, eps_k: float, oh: float, h_top: float | None,
                    ks: list[float] | None = None):
    """The support mode's fallback (spec §2c): a plane parallel to the one below, as thick as the
    band allows (thinner where the top is near, so a last layer of at least k_min is left), or of
    the thicknesses ``ks``, checked exactly with overhanging facets allowed. None when even that fails."""
    if ks is None:
        ks = [kmax - eps_k]
        if h_top is not None:
            ks.append(h_top - 1.5 * kmin - eps_k)
        ks += [0.5 * (kmin + kmax), kmin + 2 * eps_k]
    for k in ks:
        if not kmin + eps_k <= k <= kmax - eps_k:
            continue
        q, n = plane_of(np.array([k - oh, 0.0, 0.0]))
        ok, d = exact(q, n)
        if ok:
            return q, n, d, 1
    return None


def _band(part: Part, grid: FaceGrid, p0: np.ndarray, n0: np.ndarray, upper: float, slope: float,
          margin: float):
    """The faces a plane near P0 can touch: a sub-part, and (det, cross) sums of the faces wholly below.

    A vertex at in-plane distance R from p0 is certainly below every candidate plane (and P0)
    when h < -(slope·R + margin), and certainly above when h > upper + slope·R + margin
    (candidate planes deviate from P0 by at most slope·R, see the trust region). Whole grid
    cells are classified first; only the faces of the cells the band crosses are tested.
    """
    below_cells, cand = grid.classify(p0, n0, margin, upper + margin, slope)
    det = float(grid.det_sum[below_cells].sum())
    cross = grid.cross_sum[below_cells].sum(axis=0)
    tri = part.vertices[part.faces[cand]]                       # (k, 3, 3)
    d = tri - p0
    h = d @ n0
    R = np.sqrt(np.maximum(np.einsum("ijk,ijk->ij", d, d) - h * h, 0.0))
    widen = slope * R + margin
    fb = (h < -widen).all(axis=1)
    fa = (h > upper + widen).all(axis=1)
    if fb.any():
        det += float(part.face_det[cand[fb]].sum())
        cross = cross + part.face_cross_sum[cand[fb]].sum(axis=0)
    fid = cand[~(fb | fa)]
    vid, inv = np.unique(part.faces[fid], return_inverse=True)
    sub = Part(vertices=part.vertices[vid], faces=inv.reshape(-1, 3), virtual=part.virtual[fid])
    sub.meta["vid"] = vid
    sub.meta["fid"] = fid
    return sub, (det, cross)


def _hull_points(pts: np.ndarray, xy) -> np.ndarray:
    """The points of ``pts`` (n, 3) on the convex hull of their in-plane coordinates."""
    if len(pts) <= 8:
        return pts
    x, y = xy(pts)
    try:
        hull = ConvexHull(np.column_stack([x, y]))
    except Exception:          # collinear or degenerate: keep all
        return pts
    return pts[hull.vertices]


def _scan_offsets(plane_of, exact, x_last, n0, u, v, kmin, kmax, step, cone_normals, alpha_eff, tan_step):
    """Fallback search: for a few directions (the last LP iterate, the previous direction and the
    cone's direction closest to it), scan the offset c from the thickest layer down to the thinnest
    and take the first plane that passes the exact check."""
    dirs = []
    if x_last is not None:
        dirs.append((float(x_last[1]), float(x_last[2])))
    dirs.append((0.0, 0.0))
    need = SupportCone.from_facets(cone_normals, alpha_eff).closest(n0, margin=tol.cone)
    if need is not None:
        w = need / float(need @ n0)
        a, b = -float(w @ u), -float(w @ v)
        if max(abs(a), abs(b)) <= tan_step:
            dirs.append((a, b))
    cs = np.arange(kmax, kmin - 1e-12, -max(step, (kmax - kmin) / 400.0))
    for a, b in dirs:
        for c in cs:
            q, n = plane_of(np.array([c, a, b]))
            ok, d = exact(q, n)
            if ok:
                return q, n, d, -1
    # then a ring of small tilts around the previous direction, on a coarser offset grid: a
    # slightly tilted plane can cross a thin feature that a parallel one has to enter
    coarse = np.linspace(kmax, kmin, 24)
    for frac in (1.0,):
        for ang in np.linspace(0.0, 2 * np.pi, 8, endpoint=False):
            a, b = frac * tan_step * math.cos(ang), frac * tan_step * math.sin(ang)
            for c in coarse:
                q, n = plane_of(np.array([c, a, b]))
                ok, d = exact(q, n)
                if ok:
                    return q, n, d, -1
    return None


def _state_after(layers: list[Layer], plate: tuple) -> tuple:
    """(origin, normal, t, volume below) of the last layer, or of the plate when there is none."""
    if not layers:
        return plate
    last = layers[-1]
    return last.origin, last.normal, last.t, last.extras["V_below"]


def _steer_candidates(n0: np.ndarray) -> list[np.ndarray]:
    """Directions 0.5°–2.5° away from n0 in 8 azimuths (nearest first)."""
    u, v = plane_frame(n0)
    out = []
    for deg in (1.0, 2.0):
        t = math.tan(math.radians(deg))
        for ang in np.linspace(0.0, 2 * np.pi, 8, endpoint=False):
            out.append(unit(n0 + t * (math.cos(ang) * u + math.sin(ang) * v)))
    return out


#: the look-ahead plans with this share of the per-layer tilt the band allows
REACH_SHARE = 0.8


def _needed_direction(normals: np.ndarray, alpha_eff: float, reach: list, n0: np.ndarray):
    """The direction nearest to ``n0`` that makes the blocking facets support-free and meets the
    layer's reach constraints; and the angle to it (degrees). (None, inf) when none exists."""
    caps = [np.asarray(normals, float).reshape(-1, 3)] + [d[None, :] for d, _ in reach]
    bounds = [np.full(len(caps[0]), -math.sin(math.radians(alpha_eff)))] + [np.array([c]) for _, c in reach]
    cone = SupportCone.from_caps(np.vstack(caps), np.concatenate(bounds))
    d = cone.closest(n0, margin=tol.cone)
    if d is None:
        return None, math.inf
    return d, math.degrees(math.acos(float(np.clip(d @ n0, -1, 1))))


def _reach_back(ahead: dict, i: int, target: np.ndarray, need_deg: float, allow_deg: float, repeat: int,
                profile: list | None = None) -> int:
    """The backward pass of the look-ahead: layer ``i`` must reach ``target``, which lies
    ``need_deg`` from where the plan is, with at most ``allow_deg`` of tilt per layer. Layer
    ``i - k`` then has to lie within ``k·δ`` of the target (δ = REACH_SHARE × the allowance, less
    on each repeated failure at the same layer): the set from which the target is still
    reachable in time. ``profile`` adds the stations further up (:func:`_demand_profile`):
    station m, reached at the earliest by layer ``i + J_m - 1``, constrains layer ``i + j`` to
    within ``(J_m - 1 - j)·δ`` of its direction, for the layers before and after ``i``. Those
    constraints are recorded in ``ahead``; returns how many layers to drop and re-plan. If a
    constrained layer cannot meet its constraint either, it fails in turn and passes a target
    further back, so the pass propagates to where the turn has to start (or to the plate, where
    the plan then fails with the reason)."""
    delta = max(REACH_SHARE * allow_deg * 0.7 ** repeat, 1e-3)
    stations = [(1, np.asarray(target, float), need_deg)] + list(profile or [])
    back = 0
    for J, _d, N in stations:
        back = max(back, int(math.ceil(max(0.0, N - (J - 1) * delta) / delta)) + 1)
    back = int(min(i, back))
    for J, d, N in stations:
        for j in range(-back, J - 1):
            r = (J - 1 - j) * delta
            if r >= min(89.0, N + 1e-9) and j >= 0:
                continue                          # already met from where the plan stands
            ahead.setdefault(i + j, []).append((d, math.cos(math.radians(min(r, 89.0)))))
    return back


#: the demand profile looks this many section spans ahead (at most PROFILE_MAX_MM), in stations
#: PROFILE_STATION_LAYERS × k_max apart
PROFILE_SPANS, PROFILE_MAX_MM, PROFILE_STATION_LAYERS = 2.0, 60.0, 3
#: the profile follows one turn: it ends where the need falls by more than PROFILE_SLACK_DEG or
#: the needed direction jumps by more than PROFILE_JUMP_DEG from one station to the next
PROFILE_SLACK_DEG, PROFILE_JUMP_DEG = 0.5, 5.0


def _demand_profile(part: Part, p0: np.ndarray, n0: np.ndarray, o: np.ndarray, span: float | None,
                    alpha_eff: float, kmax: float, on_plate: np.ndarray) -> list:
    """The directions the facets above the plane (p0, n0) need, station by station: for each
    height band (PROFILE_STATION_LAYERS × k_max thick) up to PROFILE_SPANS section spans ahead,
    the direction nearest n0 that makes every facet of the band near the section's axis
    support-free. Returns [(J, d, angle from n0 in degrees)], J the fewest layers that reach the
    band (its height / k_max); stops at the first band with no support-free direction (a real
    overhang: the refusal or the steering handles it there) and where the turn ends (the need
    falls, or the direction jumps: another branch)."""
    span = float(span) if span else float(np.ptp(part.vertices, axis=0).max())
    reach = min(PROFILE_MAX_MM, PROFILE_SPANS * max(span, 1.0))
    c = part.centroids
    h = (c - p0) @ n0
    lateral = np.linalg.norm((c - o) - np.outer((c - o) @ n0, n0), axis=1)
    real = ~part.virtual & ~on_plate
    near = real & (h > 0) & (h <= reach) & (lateral <= 0.5 * span + h + 2 * kmax)
    idx = np.flatnonzero(near)
    if not len(idx):
        return []
    step = PROFILE_STATION_LAYERS * kmax
    band = np.floor(h[idx] / step).astype(int)
    out = []
    prev = None
    for b in np.unique(band):
        d, N = _needed_direction(part.face_normals[idx[band == b]], alpha_eff, [], n0)
        if d is None:
            break
        # one turn at a time: where the need stops growing or jumps (another branch, a feature
        # beyond the bend) the profile ends; what lies beyond is the next shortfall's business
        if prev is not None and (N < prev[1] - PROFILE_SLACK_DEG or
                                 math.degrees(math.acos(float(np.clip(d @ prev[0], -1, 1)))) > PROFILE_JUMP_DEG):
            break
        prev = (d, N)
        J = max(1, int(math.ceil(b * step / kmax)))
        if N > 1e-6:
            out.append((J, d, N))
    return out


def _dedupe(normals: np.ndarray) -> np.ndarray:
    if not len(normals):
        return normals
    return np.unique(np.round(normals, 6), axis=0)


def _final_plane(A, b, bounds):
    """The last layer: keep the direction as close to n0 as the cuts allow (any c)."""
    if len(A):
        # minimise |a| + |b| subject to the cone cuts (rows with c-coefficient 0)
        cone_rows = np.abs(A[:, 0]) < 1e-15
        Ac, bc = A[cone_rows], b[cone_rows]
        # variables (c, a, b, ta, tb): min ta + tb, |a| <= ta, |b| <= tb
        nA = np.zeros((len(Ac) + 4, 5))
        nb = np.zeros(len(Ac) + 4)
        nA[: len(Ac), :3] = Ac
        nb[: len(Ac)] = bc
        nA[len(Ac) + 0, [1, 3]] = [1, -1]
        nA[len(Ac) + 1, [1, 3]] = [-1, -1]
        nA[len(Ac) + 2, [2, 4]] = [1, -1]
        nA[len(Ac) + 3, [2, 4]] = [-1, -1]
        res = linprog([0, 0, 0, 1, 1], A_ub=nA, b_ub=nb, bounds=[(0, 0)] + list(bounds[1:]) + [(0, None)] * 2,
                      method="highs")
        if res.status != 0:
            return None
        return np.array([0.0, res.x[1], res.x[2]])
    return np.zeros(3)


#: the overhang patch named in a refusal is grown over at most this many facets
PATCH_MAX_FACES = 200_000


def _patch(whole: Part, face: int, n0: np.ndarray, alpha_deg: float) -> dict:
    """The edge-connected patch of facets around ``face`` that face more than α below ``n0``:
    where it is, how large, and the least tilt from vertical that would make it support-free
    (None when no direction does: the bottom of a dome, a flat ceiling)."""
    sin_a = math.sin(math.radians(alpha_deg))
    bad = ((whole.face_normals @ n0) < -sin_a + 1e-9) & ~whole.virtual
    fs = np.flatnonzero(grow(whole, np.array([face]), bad, limit=PATCH_MAX_FACES))
    pts = whole.triangles[fs].reshape(-1, 3)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    up = SupportCone.from_facets(whole.face_normals[fs], alpha_deg).closest(np.array([0.0, 0.0, 1.0]))
    tilt = None if up is None else math.degrees(math.acos(float(np.clip(up[2], -1, 1))))
    return {"faces": int(len(fs)), "centre": (0.5 * (lo + hi)).round(3).tolist(), "extents": (hi - lo).round(3).tolist(),
            "area_mm2": round(float(whole.face_areas[fs].sum()), 4),
            "tilt_from_vertical_deg": None if tilt is None else round(tilt, 3)}


def _what_would_print(patch: dict | None, cone_empty: bool) -> str:
    """The part of a refusal that names the patch and says what would print it (spec §2b, §2c)."""
    if patch is None:
        return ""
    c, e = patch["centre"], patch["extents"]
    where = (f" The overhang patch: {patch['faces']} facets, {patch['area_mm2']:.3g} mm², {e[0]:.2f} × {e[1]:.2f} × "
             f"{e[2]:.2f} mm around ({c[0]:.2f}, {c[1]:.2f}, {c[2]:.2f}) mm")
    t = patch["tilt_from_vertical_deg"]
    if t is None or cone_empty:
        how = ("; no build direction makes it support-free, so only support under it (support = minimal, spec §2c) "
               "would print it")
    else:
        how = (f"; it needs the build direction tilted at least {t:.1f}° from vertical by the time it is printed, "
               "more than the layers before it can turn to: a segment that starts at this layer with its own "
               "direction (spec §2b) or support under the patch (spec §2c) would print it")
    return where + how + " (segments and support: issue 15; orientation auto tries the other resting faces)."


def _infeasible(i, part, p0, n0, facets, alpha_eff, kmin, kmax, lo_pts, hi_pts, whole: Part | None = None,
                reach: list | None = None):
    """The reason no next slicer exists, in words and numbers (``facets``: indices that constrain n;
    ``reach``: the look-ahead's constraints on this layer)."""
    facets = np.unique(np.asarray(facets, np.int64))
    normals = part.face_normals[facets]
    cone = SupportCone.from_facets(normals, alpha_eff)
    pts = np.vstack([lo_pts, hi_pts]) if len(lo_pts) or len(hi_pts) else np.zeros((0, 3))
    span = float(np.ptp(pts - p0, axis=0).max()) if len(pts) else 0.0
    allow = math.degrees(math.atan2(kmax - kmin, max(span, 1e-9)))
    where = ""
    facts: dict = {"layer": i, "tilt_allowed_deg": allow}
    if len(facets):
        d = normals @ n0
        j = int(np.argmin(d))
        over = math.degrees(math.asin(float(np.clip(-d[j], -1, 1))))
        c = part.centroids[facets[j]]
        where = f" (worst: a facet at ({c[0]:.2f}, {c[1]:.2f}, {c[2]:.2f}) mm facing {over:.1f}° below the layer plane)"
        facts.update(facet_centroid=c.round(4).tolist(), worst_facet_overhang_deg=over)
        if whole is not None and "fid" in part.meta:
            facts["patch"] = _patch(whole, int(part.meta["fid"][facets[j]]), n0, alpha_eff)
    need = cone.closest(n0)
    if need is None:
        return InfeasibleSequence(
            f"layer {i}: no build direction makes the facets the next layer deposits support-free "
            f"(α = {alpha_eff:g}°){where}: the part has a downward-facing feature there."
            + _what_would_print(facts.get("patch"), True), reason="cone_empty", **facts)
    tilt = math.degrees(math.acos(np.clip(need @ n0, -1, 1)))
    if tilt <= allow:
        # the facets alone are within reach of this layer: the look-ahead's lead or the band is what fails
        if reach:
            far = max(math.degrees(math.acos(float(np.clip(d @ n0, -1, 1)))) - math.degrees(math.acos(min(1.0, c)))
                      for d, c in reach)
            facts.update(reason="lead_infeasible", tilt_needed_deg=tilt, lead_needed_deg=far)
            return InfeasibleSequence(
                f"layer {i}: no feasible next slicer: its facets{where} need only {tilt:.2f}° of tilt, within the "
                f"{allow:.2f}° a layer the thickness band [{kmin:g}, {kmax:g}] mm allows over the {span:.1f} mm section, "
                f"but the look-ahead asks this layer to turn {far:.2f}° towards what the layers above need (the part "
                f"turns faster ahead than the band allows from here), and no plane meets both."
                + _what_would_print(facts.get("patch"), False), **facts)
        facts.update(reason="band_infeasible", tilt_needed_deg=tilt)
        return InfeasibleSequence(
            f"layer {i}: no feasible next slicer: its facets{where} need only {tilt:.2f}° of tilt, but no plane keeps "
            f"every point of the {span:.1f} mm section within the thickness band [{kmin:g}, {kmax:g}] mm above the "
            f"previous layer without crossing it." + _what_would_print(facts.get("patch"), False), **facts)
    facts.update(reason="tilt_exceeds_band", tilt_needed_deg=tilt)
    return InfeasibleSequence(
        f"layer {i}: no feasible next slicer: the facets the next layer deposits{where} need the build direction to "
        f"tilt by at least {tilt:.2f}° from the previous one, but the thickness band [{kmin:g}, {kmax:g}] mm over "
        f"a {span:.1f} mm section allows only about {allow:.2f}° per layer." + _what_would_print(facts.get("patch"), False),
        **facts)
