"""Support-free hollowing (spec §2 "Support-free hollowing", §3b layers.json), checked from the
artefacts alone.

Nothing here imports ``planner.hollow``: plane frames, the projection of a layer's material
along −n onto the plane below, the shrink by r = min k_p·sin α, the hollow H = R − M, the
hollow volume and the closure of the hollow are recomputed from layers.json / report.json with
numpy, shapely and trimesh (ray casting included: there is no rtree/embree in the venv, so
rays are intersected with the mesh's triangles here, candidates found with a k-d tree).

Plans (four shared-mesh ones: s_column with ``hollow_mode`` paper and maximal, bent_column and
open_bent_column in paper mode — the maximal mode's hollow is the paper one's united with the
offset region less Γ_r, on the same sections, so the harder closed mesh, with its top and slits,
carries it) go through the session's ``plan_cache`` (the paper ones are the default plans other modules use)
and are shared between xdist workers through marker and lock files, like
tests/test_toolpath_programs.py.

Closure is tested twice: exactly in 2-D (each hollow prism is capped by the region of the layer
above and rests on the region of the layer below) and with rays (no straight line from the
hollow leaves the mesh before it crosses printed material). Planner bugs these tests found are
marked ``known_bug`` (strict xfail on the failing assertion only, so a fix shows as XPASS):
s_column's two planes inside the mesh's slits (sections of ~35 % of their neighbours, hollow open
into the slits), maximal mode leaving the hollow open under s_column's top surface, the open
mesh's opening walled off (a roof), and s_column's self-intersecting region loops.
"""
from __future__ import annotations

import fcntl
import json
import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest
import shapely
import trimesh
from scipy.spatial import cKDTree
from shapely.geometry import LinearRing, MultiPolygon, Polygon

import planner
from planner.errors import ParameterError, PlanError
from planner.params import PlanParams
from planner.pipeline import plan_file
from tests.conftest import CHECKER, run_checker, shared_mesh

EXAMPLE = Path(planner.__file__).parent / "data" / "example_column.stl"

CLOSED = ("bent_column.stl", "s_column.stl")
OPEN = ("open_bent_column.stl",)
MODES = ("paper", "maximal")
#: every (mesh, mode) plan; this order spreads the first plans over the xdist workers. The maximal
#: mode runs on s_column only: its top and slits are the harder case (a bug was found there); on
#: bent_column and the open column it takes the same code on the same kind of sections, and each
#: of those plans with its checks cost the suite about a minute of CPU
PLANS = [("s_column.stl", "paper"), ("s_column.stl", "maximal"), ("bent_column.stl", "paper"),
         ("open_bent_column.stl", "paper")]
#: the modes planned for the open mesh
OPEN_MODES = tuple(mode for m, mode in PLANS if m in OPEN)


def _key(name: str, mode: str) -> str:
    return f"{Path(name).stem}-{mode}"


PLAN_IDS = [_key(m, mode) for m, mode in PLANS]

# Planner bugs found by these tests (see the module docstring); strict, so a fix shows up as XPASS.
BUG_S_SLITS = ("planner bug: s_column's planes 61 (z≈22.1) and 134 (z≈47.1) lie inside the mesh's thin slits "
               "(its frame flips); their sections are 49 and 29 mm² against ≈140 and ≈105 mm² for the neighbours, "
               "and the hollows beside them open into the slits, i.e. to the outside")
BUG_S_TOP = ("planner bug (maximal): the hollows of s_column's layers 194-198 are not covered by the region of "
             "the layer above (4-9 mm² each): the hollow is open through the part's top surface")
BUG_OPEN_RIM = ("planner bug: on the open mesh the hollow keeps a wall from the virtual segment that closes each "
                "section across the opening (layers 156-185; paper: l0 = 1.4-5.1 mm, maximal: 0.4 mm), so the "
                "opening gets covered: a roof on an open mesh")
BUG_S_RINGS = "planner bug: s_column layers 61 and 134 write the region as one self-intersecting loop"


class PlanFailed(Exception):
    """The plan a test needs could not be made (reported once, by the test that tried)."""


def known_bug(reason: str):
    """Strict xfail on a failed check only (a planning error still fails the test)."""
    return pytest.mark.xfail(strict=True, reason=reason, raises=AssertionError)


def plan_params(selected, bugs: dict[str, str] | None = None) -> list:
    """pytest params (name, mode) for the given plans; those in ``bugs`` strictly xfail."""
    bugs = bugs or {}
    return [pytest.param(m, mode, id=_key(m, mode),
                         marks=[known_bug(bugs[_key(m, mode)])] if _key(m, mode) in bugs else [])
            for m, mode in selected]


#: tolerance of check_plan.py on the support overlap (fraction of the shrunk projection's area)
CHECKER_TOL = 1e-3
#: the planner's documented apex allowance (fraction of the shrunk projection's area)
APEX_TOL = 2e-4
#: hollow pieces smaller than this (mm²) are numerical slivers of R − M (7-digit rounding)
SLIVER = 1e-3

EMPTY = Polygon()


# --- plans, shared between xdist workers -------------------------------------------------------

def _needed(session) -> list[tuple[str, str]]:
    """The (mesh, mode) plans the selected tests of this module use, in PLANS order."""
    need = set()
    for item in session.items:
        if item.module is None or item.module.__name__ != __name__ or not hasattr(item, "callspec"):
            continue
        prm = item.callspec.params
        names = [prm["name"]] if "name" in prm else ([OPEN[0]] if "mode" in prm else [])
        modes = [prm["mode"]] if "mode" in prm else list(MODES)
        need.update((n, m) for n in names for m in modes if (n, m) in PLANS)
    return [p for p in PLANS if p in need]


@pytest.fixture(scope="session")
def hollow_plan(plan_cache, tmp_path_factory, worker_id, request):
    """``hollow_plan(mesh_name, mode) -> (mesh path, out dir)``, planned once per run.

    Plans go through the session's ``plan_cache``; a marker file shares each finished plan
    with the other xdist workers. A worker that finds its plan being made by another one
    plans another plan the selected tests need meanwhile, so two workers never wait for
    each other while plans remain.
    """
    shared = tmp_path_factory.getbasetemp()
    if worker_id != "master":
        shared = shared.parent
    shared = shared / "hollowing_plans"
    shared.mkdir(parents=True, exist_ok=True)
    needed = _needed(request.session)

    def done(key: str) -> Path | None:
        failed = shared / f"{key}.failed"
        if failed.exists():
            raise PlanFailed(f"planning {key} failed earlier in this run: {failed.read_text()}")
        marker = shared / f"{key}.done"
        if marker.exists():
            out = Path(marker.read_text())
            if (out / "report.json").exists():
                return out
        return None

    def make(name: str, mode: str, block: bool) -> Path | None:
        key = _key(name, mode)
        with open(shared / f"{key}.lock", "w") as lock:
            try:
                fcntl.flock(lock, fcntl.LOCK_EX | (0 if block else fcntl.LOCK_NB))
            except BlockingIOError:
                return None
            try:
                out = done(key)
                if out is None:
                    try:
                        out = plan_cache(shared_mesh(name), hollow_mode=mode)
                    except Exception as exc:      # remembered: the other tests of this plan fail fast
                        (shared / f"{key}.failed").write_text(f"{type(exc).__name__}: {exc}")
                        raise
                    tmp = shared / f".{key}.done.{worker_id}"
                    tmp.write_text(str(out))
                    tmp.replace(shared / f"{key}.done")
                return out
            finally:
                fcntl.flock(lock, fcntl.LOCK_UN)

    def get(name: str, mode: str) -> tuple[Path, Path]:
        mesh = shared_mesh(name)
        key = _key(name, mode)
        while (out := done(key)) is None:
            out = make(name, mode, block=False)
            if out is not None:
                break
            # someone else is planning it: plan another needed one meanwhile, else wait
            for n, m in needed:
                if (n, m) == (name, mode) or (shared / f"{_key(n, m)}.done").exists() \
                        or (shared / f"{_key(n, m)}.failed").exists():
                    continue
                try:
                    if make(n, m, block=False) is not None:
                        break
                except (Exception, pytest.skip.Exception):
                    pass          # the test that needs that plan reports its problem
            else:
                out = make(name, mode, block=True)
                break
        return mesh, out
    return get


# --- independent geometry ------------------------------------------------------------------------

def _unit(v) -> np.ndarray:
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def _frame(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """An orthonormal (u, v) with u × v = n (deliberately not the planner's choice of u)."""
    a = np.array([0.0, 0.0, 1.0]) if abs(n[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = np.cross(a, n)
    u /= np.linalg.norm(u)
    return u, np.cross(n, u)


def _polygonal(g) -> Polygon | MultiPolygon:
    if g is None or g.is_empty:
        return EMPTY
    if isinstance(g, (Polygon, MultiPolygon)):
        return g
    parts = [p for p in shapely.get_parts(g) if isinstance(p, (Polygon, MultiPolygon)) and p.area > 0]
    return _polygonal(shapely.union_all(parts)) if parts else EMPTY


def _drop_small(g, min_area: float = SLIVER):
    parts = [p for p in shapely.get_parts(_polygonal(g)) if p.area > min_area]
    if not parts:
        return EMPTY
    return parts[0] if len(parts) == 1 else MultiPolygon(parts)


def _geom(polys: list[dict], to2d) -> Polygon | MultiPolygon:
    """Spec §3b loops (3-D points) as one valid 2-D shapely geometry; ``to2d``: (m,3) -> (m,2)."""
    parts = []
    for p in polys:
        outer = np.asarray(p["outer"], float).reshape(-1, 3)
        if len(outer) < 3:
            continue
        holes = [to2d(np.asarray(h, float).reshape(-1, 3)) for h in p.get("holes", []) if len(h) >= 3]
        parts.append(shapely.make_valid(Polygon(to2d(outer), holes)))
    return _polygonal(shapely.union_all(parts)) if parts else EMPTY


@dataclass
class Plan:
    mesh_path: Path
    out: Path
    doc: dict
    report: dict
    O: np.ndarray          # (N,3) layer origins
    N: np.ndarray          # (N,3) unit normals
    U: np.ndarray          # (N,3) frame u
    V: np.ndarray          # (N,3) frame v
    PO: np.ndarray         # (N,3) origin of the plane below each layer (the plate for layer 0)
    PN: np.ndarray         # (N,3) its normal
    region: list
    material: list
    hollow: list           # R − M, slivers dropped
    sin_a: float

    @property
    def params(self) -> dict:
        return self.doc["params"]

    @property
    def layers(self) -> list[dict]:
        return self.doc["layers"]

    def to2d(self, i: int):
        o, u, v = self.O[i], self.U[i], self.V[i]
        return lambda X: np.column_stack([(X - o) @ u, (X - o) @ v])

    def to3d(self, i: int, xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, float).reshape(-1, 2)
        return self.O[i] + xy[:, :1] * self.U[i] + xy[:, 1:2] * self.V[i]

    def k(self, i: int, X: np.ndarray) -> np.ndarray:
        """Local thickness of layer i at points X of its plane (spec §2: along n, to the plane below)."""
        return ((X - self.PO[i]) @ self.PN[i]) / float(self.N[i] @ self.PN[i])

    def region_points(self, i: int) -> np.ndarray:
        L = self.layers[i]
        pts = [q for p in L["region"] for q in p["outer"]] + [q for p in L["region"] for h in p["holes"] for q in h]
        return np.asarray(pts, float).reshape(-1, 3)

    def mesh(self) -> trimesh.Trimesh:
        m = trimesh.load(str(self.mesh_path), force="mesh")
        m.apply_scale({"mm": 1.0, "cm": 10.0, "m": 1000.0, "inch": 25.4}[self.params.get("units", "mm")])
        m.apply_transform(np.asarray(self.doc["mesh"]["transform"], float))
        return m


@lru_cache(maxsize=8)
def _load(mesh_path: str, out: str) -> Plan:
    doc = json.loads((Path(out) / "layers.json").read_text())
    report = json.loads((Path(out) / "report.json").read_text())
    assert doc["schema"] == "hollowprint.layers/1"
    layers = doc["layers"]
    O = np.array([L["origin"] for L in layers], float)
    N = np.array([_unit(L["normal"]) for L in layers], float)
    UV = [_frame(n) for n in N]
    U = np.array([a for a, _ in UV])
    V = np.array([b for _, b in UV])
    PO = np.vstack([np.zeros(3), O[:-1]])
    PN = np.vstack([np.array([0.0, 0.0, 1.0]), N[:-1]])
    plan = Plan(Path(mesh_path), Path(out), doc, report, O, N, U, V, PO, PN, [], [], [],
                math.sin(math.radians(doc["params"]["overhang_angle"])))
    for i, L in enumerate(layers):
        to2d = plan.to2d(i)
        R, M = _geom(L["region"], to2d), _geom(L["material"], to2d)
        plan.region.append(R)
        plan.material.append(M)
        plan.hollow.append(_drop_small(R.difference(M)) if not M.is_empty else _drop_small(R))
    return plan


def load_plan(mesh: Path, out: Path) -> Plan:
    return _load(str(mesh), str(out))


# --- 1. support (Eq. 10-11) ----------------------------------------------------------------------

@dataclass
class SupportRow:
    layer: int             # S = layer i+1 rests on S0 = layer i
    r: float
    gamma_area: float      # area of Γ_r(S)
    overlap_area: float    # area of Γ_r(S) ∩ H(S0)
    disc_fits: bool        # the overlap contains a disc of radius r


def support_rows(P: Plan) -> list[SupportRow]:
    rows = []
    for i in range(len(P.layers) - 1):
        j = i + 1
        n, n0, p0 = P.N[j], P.N[i], P.O[i]
        H0 = _polygonal(P.region[i].difference(P.material[i]))     # H(S0) = R(S0) − M(S0), raw
        k = ((P.region_points(j) - p0) @ n0) / float(n @ n0)
        r = max(0.0, float(k.min()) * P.sin_a)
        if H0.is_empty or not P.layers[j]["material"]:
            rows.append(SupportRow(j, r, 0.0, 0.0, False))
            continue
        to2d0 = P.to2d(i)

        def project(X, n=n, n0=n0, p0=p0, to2d0=to2d0):
            d = ((X - p0) @ n0) / float(n @ n0)
            return to2d0(X - d[:, None] * n[None, :])
        gam = _geom(P.layers[j]["material"], project).buffer(-r)
        if gam.is_empty:
            rows.append(SupportRow(j, r, 0.0, 0.0, False))
            continue
        ov = _polygonal(gam.intersection(H0))
        fits = (not ov.is_empty) and ov.area > 0 and not ov.buffer(-r).is_empty
        rows.append(SupportRow(j, r, gam.area, ov.area, fits))
    return rows


@pytest.mark.slow
@pytest.mark.parametrize("name,mode", PLANS, ids=PLAN_IDS)
def test_every_layer_is_supported(hollow_plan, name, mode):
    mesh, out = hollow_plan(name, mode)
    P = load_plan(mesh, out)
    assert P.params["hollow_mode"] == mode
    hollow_layers = [i for i, h in enumerate(P.hollow) if not h.is_empty]
    assert len(hollow_layers) > 0.5 * len(P.layers), f"only {len(hollow_layers)} of {len(P.layers)} layers hollow"
    rows = support_rows(P)
    checked = [r for r in rows if r.gamma_area > 0]
    assert checked, "no layer rests on a hollow: the support test would be vacuous"
    # the checker's tolerance
    bad = [(r.layer, r.overlap_area, r.gamma_area) for r in rows if r.overlap_area > CHECKER_TOL * max(r.gamma_area, 1e-9)]
    assert not bad, f"layers resting on hollow beyond {CHECKER_TOL:g} of Γ_r (layer, overlap mm², Γ_r mm²): {bad[:10]}"
    # the planner's own, stronger apex allowance: below 2e-4 of Γ_r and no disc of radius r
    bad = [(r.layer, r.overlap_area, r.overlap_area / r.gamma_area, r.r) for r in checked
           if r.overlap_area > APEX_TOL * r.gamma_area or r.disc_fits]
    assert not bad, f"apex allowance exceeded (layer, overlap mm², fraction, r): {bad[:10]}"
    if CHECKER.exists():
        res = run_checker(mesh, out / "layers.json", support=True)
        assert res.returncode == 0, res.stdout + res.stderr


@pytest.mark.slow
@pytest.mark.parametrize("name,mode", PLANS, ids=PLAN_IDS)
def test_walls_keep_min_wall(hollow_plan, name, mode):
    """The hollow keeps at least l_L from the part's real surface in both modes (paper: l0 ≥ l_L;
    maximal: offset(R, −l_L) − Γ_r). The surface is the mesh file's own section by each layer's
    plane (trimesh), so on the open mesh the rim — closed only by the planner's virtual cap,
    with no wall by design (no roof) — does not count as a wall."""
    mesh, out = hollow_plan(name, mode)
    P = load_plan(mesh, out)
    wall = P.params["min_wall"]
    surface = P.mesh()
    # 0.04 mm: the planner offsets with 4 segments per quarter circle (chord error ≈ 0.03 mm at 0.4 mm)
    bad = []
    for i, H in enumerate(P.hollow):
        if H.is_empty:
            continue
        segs = trimesh.intersections.mesh_plane(surface, P.N[i], P.O[i])
        if len(segs) == 0:
            continue
        to2d = P.to2d(i)
        lines = shapely.multilinestrings(shapely.linestrings(to2d(segs.reshape(-1, 3)).reshape(-1, 2, 2)))
        outside = _drop_small(H.intersection(lines.buffer(wall - 0.04)), 1e-6)
        if outside.area > 1e-4:
            bad.append((i, outside.area))
    assert not bad, f"hollow closer than min_wall = {wall} mm to the outer contour (layer, mm²): {bad[:10]}"


@pytest.mark.slow
@pytest.mark.parametrize("name,mode", plan_params(PLANS))
def test_loops_are_simple_and_oriented(hollow_plan, name, mode):
    """Spec §3b: loops on the layer's plane, outer CCW and holes CW seen from +n, polygons valid."""
    mesh, out = hollow_plan(name, mode)
    P = load_plan(mesh, out)
    bad = []
    for i, L in enumerate(P.layers):
        to2d = P.to2d(i)
        for key in ("region", "material"):
            for p in L[key]:
                outer = np.asarray(p["outer"], float)
                off = float(np.abs((outer - P.O[i]) @ P.N[i]).max())
                if off > 1e-5:
                    bad.append((i, key, f"{off:.2g} mm off the plane"))
                ring = LinearRing(to2d(outer))
                holes = [LinearRing(to2d(np.asarray(h, float))) for h in p["holes"]]
                if not ring.is_simple or not all(h.is_simple for h in holes):
                    bad.append((i, key, shapely.is_valid_reason(Polygon(ring))))
                    continue
                if not ring.is_ccw or any(h.is_ccw for h in holes):
                    bad.append((i, key, "orientation"))
                if not Polygon(ring, holes).is_valid:
                    bad.append((i, key, shapely.is_valid_reason(Polygon(ring, holes))))
    assert not bad, f"bad loops (layer, which, why): {bad[:10]}"


def _projector(P: Plan, j: int, i: int):
    """2-D points of layer j's frame -> 2-D points of layer i's frame, projected along −n(j)."""
    n, n0, p0, to2d0 = P.N[j], P.N[i], P.O[i], P.to2d(i)

    def f(xy):
        X = P.to3d(j, xy)
        d = ((X - p0) @ n0) / float(n @ n0)
        return to2d0(X - d[:, None] * n[None, :])
    return f


def enclosure_gaps(P: Plan) -> tuple[list, list]:
    """Between consecutive layers S0 = i and S = i+1 (prisms along −n(S)):
    ceiling: H(S0) not under R(S) — the hollow below opens upwards out of the part;
    floor:   H(S) not over R(S0) — the hollow above opens downwards out of the part.
    Returns ([(i, mm²)], [(i+1, mm²)])."""
    ceil, floor = [], []
    for i in range(len(P.layers) - 1):
        j = i + 1
        if P.hollow[i].is_empty and P.hollow[j].is_empty:
            continue
        f = _projector(P, j, i)
        if not P.hollow[i].is_empty:
            RS = _polygonal(shapely.transform(P.region[j], f)) if not P.region[j].is_empty else EMPTY
            a = _drop_small(P.hollow[i].difference(RS), 1e-6).area
            if a > 1e-3:
                ceil.append((i, round(a, 4)))
        if not P.hollow[j].is_empty:
            HS = _polygonal(shapely.make_valid(shapely.transform(P.hollow[j], f)))
            a = _drop_small(HS.difference(P.region[i]), 1e-6).area
            if a > 1e-3:
                floor.append((j, round(a, 4)))
    return ceil, floor


@pytest.mark.slow
@pytest.mark.parametrize("name,mode", plan_params(PLANS))
def test_hollow_is_enclosed_between_layers(hollow_plan, name, mode):
    """Exact 2-D form of "the hollow is closed": each hollow prism is capped by the layer above and
    rests on the layer below (for the open mesh only the floor side: its top is open by design)."""
    mesh, out = hollow_plan(name, mode)
    P = load_plan(mesh, out)
    ceil, floor = enclosure_gaps(P)
    if name not in CLOSED:
        ceil = []
    assert not floor and not ceil, (f"hollow of layer S not resting on R(S0) (S, mm²): {floor[:10]}; "
                                    f"hollow of layer S0 not covered by R(S) (S0, mm²): {ceil[:10]}")


# --- 2. the hollow is closed (roof and floor), or open at the rim -----------------------------------

STEP = 0.1            # material sampling along a ray (mm)
FINE_STEP = 0.005     # re-sampling of a ray that seems to leave the part before meeting material
CAND_STEP = 0.4       # sampling of a ray for triangle candidates (mm)


def fibonacci_sphere(m: int) -> np.ndarray:
    k = np.arange(m) + 0.5
    z = 1.0 - 2.0 * k / m
    phi = k * math.pi * (3.0 - math.sqrt(5.0))
    s = np.sqrt(1.0 - z * z)
    return np.column_stack([s * np.cos(phi), s * np.sin(phi), z])


def _sample_hollow(H, m: int, rng) -> np.ndarray:
    """m points inside H: half on a curve 0.01 mm inside its boundary, half uniformly inside."""
    Hs = _drop_small(H.buffer(-0.01), 1e-6)
    if Hs.is_empty:
        return np.array([[H.representative_point().x, H.representative_point().y]])
    b = Hs.boundary
    nb = m // 2 if m > 1 else 1
    pts = shapely.line_interpolate_point(b, rng.uniform(0.0, b.length, nb))
    out = [np.column_stack([shapely.get_x(pts), shapely.get_y(pts)])]
    x0, y0, x1, y1 = Hs.bounds
    need = m - nb
    got = []
    for _ in range(50 if need else 0):
        xy = np.column_stack([rng.uniform(x0, x1, 4 * need), rng.uniform(y0, y1, 4 * need)])
        got.append(xy[shapely.contains_xy(Hs, xy[:, 0], xy[:, 1])])
        if sum(len(g) for g in got) >= need:
            break
    if need:
        out.append(np.vstack(got)[:need])
    return np.vstack(out)


def hollow_points(P: Plan, n_ends: int = 12, per_end: int = 10, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """(X, layer) points of the hollow, half a layer below their layer's plane along n (inside the
    hollow prism between the layer's plane and the one below): ``per_end`` points in each of the
    ``n_ends`` lowest and highest hollow layers (floor and roof side), one near the boundary of
    every other hollow layer (walls)."""
    rng = np.random.default_rng(seed)
    hl = [i for i, h in enumerate(P.hollow) if h.area > 1e-2]
    assert hl, "no hollow"
    ends = set(hl[:n_ends] + hl[-n_ends:])
    X, lay = [], []
    for i in hl:
        xy = _sample_hollow(P.hollow[i], per_end if i in ends else 1, rng)
        x3 = P.to3d(i, xy)
        x3 = x3 - 0.5 * P.k(i, x3)[:, None] * P.N[i][None, :]
        X.append(x3)
        lay.append(np.full(len(x3), i))
    return np.vstack(X), np.concatenate(lay)


class Marcher:
    """Walks points along rays through the layer slabs and tests them for material.

    Slab J (1..N) is layer J−1's prism: between plane J−1 (the plate for J = 1) and plane J; J = 0
    below the plate, J = N+1 above the last plane. A point is material when, in the slab the walk
    puts it in (verified: above the lower plane, on or below the upper one), its projection along
    n onto the layer's plane lies in the layer's material M — so a positive is always a point of
    a printed prism; a wrong slab (planes crossing far from the part) can only give a negative.
    """

    def __init__(self, P: Plan):
        self.P = P
        self.n = len(P.layers)
        self.EO = np.vstack([np.zeros(3), P.O])
        self.EN = np.vstack([np.array([0.0, 0.0, 1.0]), P.N])
        self.M = P.material
        for g in self.M:
            shapely.prepare(g)

    def _sd(self, Y, J):
        return np.einsum("ij,ij->i", Y - self.EO[J], self.EN[J])

    def walk(self, Y: np.ndarray, J: np.ndarray) -> np.ndarray:
        J = J.copy()
        for _ in range(400):
            m = J <= self.n
            up = np.zeros(len(J), bool)
            up[m] = self._sd(Y[m], J[m]) > 0
            if not up.any():
                break
            J += up
        for _ in range(400):
            m = J >= 1
            down = np.zeros(len(J), bool)
            down[m] = self._sd(Y[m], J[m] - 1) <= 0
            if not down.any():
                break
            J -= down
        return J

    def material(self, Y: np.ndarray, J: np.ndarray) -> np.ndarray:
        res = np.zeros(len(Y), bool)
        ok = (J >= 1) & (J <= self.n)
        # verify the slab: strictly above the lower plane, on or below the upper one
        idx = np.flatnonzero(ok)
        if len(idx):
            lo = self._sd(Y[idx], J[idx] - 1) > 0
            hi = self._sd(Y[idx], J[idx]) <= 0
            idx = idx[lo & hi]
        if not len(idx):
            return res
        L = J[idx] - 1
        order = np.argsort(L, kind="stable")
        idx, L = idx[order], L[order]
        cuts = np.flatnonzero(np.diff(L)) + 1
        for grp in np.split(idx, cuts):
            lay = int(J[grp[0]] - 1)
            if self.M[lay].is_empty:
                continue
            d = Y[grp] - self.P.O[lay]
            res[grp] = shapely.contains_xy(self.M[lay], d @ self.P.U[lay], d @ self.P.V[lay])
        return res

    def first_material(self, X, D, J0, t_end, step, chunk=32) -> np.ndarray:
        """Distance along each ray to its first material sample (t = step, 2·step, … ≤ t_end); inf if none."""
        t_mat = np.full(len(X), np.inf)
        J = J0.copy()
        active = t_end > 0
        kk = 0
        while active.any():
            ids = np.flatnonzero(active)
            ts = step * (kk + 1 + np.arange(chunk))
            Jc = J[ids]
            Js = np.empty((len(ids), chunk), int)
            Ys = X[ids, None, :] + ts[None, :, None] * D[ids, None, :]
            for c in range(chunk):
                Jc = self.walk(Ys[:, c], Jc)
                Js[:, c] = Jc
            hit = self.material(Ys.reshape(-1, 3), Js.ravel()).reshape(len(ids), chunk)
            hit &= ts[None, :] <= t_end[ids, None]
            got = hit.any(axis=1)
            t_mat[ids[got]] = ts[np.argmax(hit[got], axis=1)]
            J[ids] = Jc
            active[ids[got | (ts[-1] >= t_end[ids])]] = False
            kk += chunk
        return t_mat


def _box_exit(X, D, lo, hi) -> np.ndarray:
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (lo[None, :] - X) / D
        t2 = (hi[None, :] - X) / D
    tmax = np.where(D > 0, t2, np.where(D < 0, t1, np.inf))
    return tmax.min(axis=1)


def _ray_tri(X, D, tri, eps=1e-9):
    """Möller–Trumbore, one ray per triangle: (hit, t). Inclusive at edges (conservative)."""
    v0, e1, e2 = tri[:, 0], tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    h = np.cross(D, e2)
    a = np.einsum("ij,ij->i", e1, h)
    ok = np.abs(a) > 1e-14
    f = np.where(ok, 1.0 / np.where(ok, a, 1.0), 0.0)
    s = X - v0
    u = f * np.einsum("ij,ij->i", s, h)
    q = np.cross(s, e1)
    v = f * np.einsum("ij,ij->i", D, q)
    t = f * np.einsum("ij,ij->i", e2, q)
    hit = ok & (u >= -eps) & (v >= -eps) & (u + v <= 1 + eps) & (t > 1e-9)
    return hit, t


class MeshRays:
    """First crossing of ray segments with a triangle mesh (no rtree/embree needed)."""

    def __init__(self, mesh: trimesh.Trimesh):
        self.tri = np.asarray(mesh.triangles, float)
        v, f, idx = trimesh.remesh.subdivide_to_size(mesh.vertices, mesh.faces, max_edge=1.0, return_index=True)
        sub = v[f]
        c = sub.mean(axis=1)
        self.rho = float(np.linalg.norm(sub - c[:, None, :], axis=2).max())
        self.parent = np.asarray(idx)
        self.tree = cKDTree(c)

    def first_crossing(self, X, D, t_lim, step=CAND_STEP, batch=400_000) -> np.ndarray:
        """Smallest t in (0, t_lim] where ray X + tD meets a triangle; inf if none."""
        out = np.full(len(X), np.inf)
        R = 0.5 * step + self.rho + 1e-6
        nseg = np.ceil(np.maximum(t_lim, 0) / step).astype(int) + 1
        rays = np.repeat(np.arange(len(X)), nseg)
        start = np.repeat(np.cumsum(nseg) - nseg, nseg)
        ts = np.minimum((np.arange(len(rays)) - start) * step, t_lim[rays])
        pairs = []
        for b in range(0, len(rays), batch):
            rr, tt = rays[b:b + batch], ts[b:b + batch]
            Y = X[rr] + tt[:, None] * D[rr]
            dist, _ = self.tree.query(Y, distance_upper_bound=R)
            near = np.isfinite(dist)
            if not near.any():
                continue
            lists = self.tree.query_ball_point(Y[near], R)
            cnt = np.fromiter((len(x) for x in lists), int, len(lists))
            sub = np.fromiter((j for x in lists for j in x), int, int(cnt.sum()))
            pairs.append(np.unique(rr[near].repeat(cnt) * len(self.tri) + self.parent[sub]))
        if not pairs:
            return out
        key = np.unique(np.concatenate(pairs))
        ray, tri = key // len(self.tri), key % len(self.tri)
        hit, t = _ray_tri(X[ray], D[ray], self.tri[tri])
        hit &= t <= t_lim[ray]
        np.minimum.at(out, ray[hit], t[hit])
        return out

    def inside(self, X) -> np.ndarray:
        """Parity of the crossings of a fixed skew ray (watertight meshes only)."""
        d = _unit([0.3141, 0.5926, 0.7425])
        res = np.zeros(len(X), bool)
        for i, x in enumerate(X):
            hit, _ = _ray_tri(np.broadcast_to(x, (len(self.tri), 3)), np.broadcast_to(d, (len(self.tri), 3)), self.tri)
            res[i] = hit.sum() % 2 == 1
        return res


@dataclass
class RayResult:
    points: np.ndarray       # the sampled points of the hollow
    X: np.ndarray            # ray origins (each point repeated once per direction)
    D: np.ndarray            # directions
    layer: np.ndarray        # the hollow layer each ray starts in
    t_mat: np.ndarray        # first material along the ray (inf: none)
    t_cross: np.ndarray      # first crossing of the mesh surface before t_mat (inf: none)
    refined: int             # rays re-sampled at FINE_STEP

    @property
    def blocked(self) -> np.ndarray:
        """Material met before the ray leaves the part."""
        return self.t_mat < self.t_cross

    @property
    def escaped(self) -> np.ndarray:
        """Neither material nor mesh surface before the bounding box: the ray sees the outside."""
        return ~np.isfinite(self.t_mat) & ~np.isfinite(self.t_cross)


def shoot_rays(P: Plan, n_dirs=200, seed=0) -> RayResult:
    mesh = P.mesh()
    mr = MeshRays(mesh)
    pts, lay = hollow_points(P, seed=seed)
    dirs = fibonacci_sphere(n_dirs)
    X = np.repeat(pts, len(dirs), axis=0)
    D = np.tile(dirs, (len(pts), 1))
    L = np.repeat(lay, len(dirs))
    lo, hi = mesh.bounds[0] - 1.0, mesh.bounds[1] + 1.0
    t_box = _box_exit(X, D, lo, hi)
    mc = Marcher(P)
    J0 = L + 1
    t_mat = mc.first_material(X, D, J0, t_box, STEP)
    t_cross = mr.first_crossing(X, D, np.minimum(t_mat, t_box))
    # a ray that seems to leave the part first: look again, finely, for a sliver of material
    sus = np.flatnonzero(t_cross < t_mat)
    if len(sus):
        t_fine = mc.first_material(X[sus], D[sus], J0[sus], t_cross[sus], FINE_STEP, chunk=64)
        t_mat[sus] = np.minimum(t_mat[sus], t_fine)
    return RayResult(pts, X, D, L, t_mat, t_cross, len(sus))


@lru_cache(maxsize=2)
def _rays(mesh_path: str, out: str) -> RayResult:
    return shoot_rays(_load(mesh_path, out))


@pytest.mark.slow
@pytest.mark.parametrize("name,mode", plan_params([p for p in PLANS if p[0] in CLOSED]))
def test_closed_hollow_has_roof_and_floor(hollow_plan, name, mode):
    """No straight line from the hollow leaves the part without crossing material."""
    mesh, out = hollow_plan(name, mode)
    P = load_plan(mesh, out)
    res = _rays(str(mesh), str(out))
    # the sample points are inside the part (so "leaving the mesh" means reaching the outside)
    mr = MeshRays(P.mesh())
    inside = mr.inside(res.points)
    assert inside.all(), f"points of the hollow outside the part: {res.points[~inside][:5].round(3).tolist()}"
    leak = ~res.blocked
    if leak.any():
        j = np.flatnonzero(leak)
        ex = [(int(res.layer[i]), res.X[i].round(3).tolist(), res.D[i].round(3).tolist(), round(float(res.t_cross[i]), 3))
              for i in j[:: max(1, len(j) // 5)][:5]]
        raise AssertionError(f"{leak.sum()} of {len(leak)} rays from the hollow leave the part without crossing "
                             f"material (from hollow layers {np.unique(res.layer[leak]).tolist()}; e.g. (layer, "
                             f"start, direction, distance to the surface): {ex}")
    # the sampling really went through the roof and the floor
    up, down = res.D @ P.N[-1] > 0.9, res.D[:, 2] < -0.9
    assert up.sum() > 100 and down.sum() > 100


def rim_plane(mesh: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(point, outward unit normal, rim vertices) of the open mesh's boundary loop (planar)."""
    e = mesh.edges_sorted
    rim = mesh.vertices[np.unique(e[trimesh.grouping.group_rows(e, require_count=1)])]
    assert len(rim) >= 3, "the mesh has no open boundary"
    c = rim.mean(axis=0)
    _, sv, vt = np.linalg.svd(rim - c)
    assert sv[2] < 1e-3 * sv[0], "the open rim is not planar"
    n = vt[2] if vt[2] @ (c - mesh.vertices.mean(axis=0)) > 0 else -vt[2]
    return c, n, rim


@pytest.mark.slow
@pytest.mark.parametrize("mode", OPEN_MODES)
def test_open_hollow_reaches_the_rim(hollow_plan, mode):
    """Open mesh: no roof — some hollow point sees the outside through the opening; rays that move
    away from the opening still meet material (floor and walls are closed)."""
    mesh, out = hollow_plan(OPEN[0], mode)
    P = load_plan(mesh, out)
    assert not P.report["hollowing"]["closed"]
    c, nc, rim = rim_plane(P.mesh())
    res = _rays(str(mesh), str(out))
    # floor and walls: a ray from below the rim plane moving away from it cannot pass the opening
    below = (res.X - c) @ nc < -0.05
    away = res.D @ nc < -0.05
    sel = below & away
    assert sel.sum() > 1000
    leak = sel & ~res.blocked
    assert not leak.any(), (f"{leak.sum()} rays heading away from the opening leave the part without crossing "
                            f"material, e.g. from hollow layers {np.unique(res.layer[leak])[:10]}")
    # no roof: some rays cross neither material nor the mesh, and they leave through the opening
    esc = res.escaped
    assert esc.any(), "no ray from the hollow reaches the outside: the open column got a roof"
    Xe, De = res.X[esc], res.D[esc]
    assert (De @ nc > 0).all()
    t = ((c - Xe) @ nc) / (De @ nc)
    hitp = Xe + t[:, None] * De
    u = np.cross(nc, [1.0, 0, 0] if abs(nc[0]) < 0.9 else [0, 1.0, 0])
    u /= np.linalg.norm(u)
    v = np.cross(nc, u)
    opening = Polygon(np.column_stack([(rim - c) @ u, (rim - c) @ v])).convex_hull
    assert shapely.contains_xy(opening, (hitp - c) @ u, (hitp - c) @ v).all()


@pytest.mark.slow
@pytest.mark.parametrize("mode", OPEN_MODES)
def test_open_hollow_is_not_walled_off_at_the_opening(hollow_plan, mode):
    """In the layers whose planes cross the opening, the section is closed by a virtual segment
    on the rim's plane; no wall belongs there, so the hollow should reach it."""
    mesh, out = hollow_plan(OPEN[0], mode)
    P = load_plan(mesh, out)
    c, nc, _ = rim_plane(P.mesh())
    rows = []
    for i in range(len(P.layers)):
        pts = P.region_points(i)
        on = np.abs((pts - c) @ nc) < 1e-3
        if on.sum() < 2 or P.hollow[i].is_empty:
            continue
        seg = shapely.MultiPoint(P.to2d(i)(pts[on])).convex_hull
        if seg.length < 4 * P.params["min_wall"]:
            continue      # the plane only grazes the rim: the walls beside it keep the hollow a wall away
        rows.append((i, round(float(P.hollow[i].distance(seg)), 3)))
    assert len(rows) >= 5, "no hollow layer crosses the opening"
    wall = P.params["min_wall"]
    # the first crossing layer's slab still holds real wall facets just below the rim, which the
    # hollow keeps a wall from: it may stay up to one wall away; every later one must reach the rim
    first = rows[0]
    assert first[1] <= wall + 0.05, f"hollow kept more than a wall from the opening: {first}"
    far = [r for r in rows[1:] if r[1] > 0.5 * wall]
    assert not far, f"hollow kept away from the opening (layer, mm): {far}"


# --- 3. volumes ------------------------------------------------------------------------------------

def hollow_volumes(P: Plan) -> np.ndarray:
    """∫_H k dA per layer = area(H) · k(centroid of H) (k is linear over the plane)."""
    out = np.zeros(len(P.layers))
    for i, H in enumerate(P.hollow):
        if H.is_empty:
            continue
        c = H.centroid
        out[i] = H.area * float(P.k(i, P.to3d(i, [[c.x, c.y]]))[0])
    return out


@pytest.mark.slow
@pytest.mark.parametrize("name,mode", PLANS, ids=PLAN_IDS)
def test_hollow_volume_and_material_saved(hollow_plan, name, mode):
    mesh, out = hollow_plan(name, mode)
    P = load_plan(mesh, out)
    vol = P.report["volumes"]
    solid, hollow, printed, saved = vol["solid"], vol["hollow"], vol["printed"], vol["material_saved"]
    assert hollow > 0
    assert 0.0 < saved < 1.0
    assert printed == pytest.approx(solid - hollow, rel=1e-6)
    assert saved == pytest.approx(hollow / solid, rel=1e-9)
    ours = hollow_volumes(P)
    assert ours.sum() == pytest.approx(hollow, rel=0.01), (ours.sum(), hollow)
    per = np.array([p["hollow_volume"] for p in P.report["per_layer"]])
    worst = np.abs(ours - per) - (1e-3 + 0.01 * np.abs(per))
    w = int(worst.argmax())
    assert worst[w] <= 0, f"layer {w}: hollow {ours[w]:.4f} vs reported {per[w]:.4f} mm³"
    assert solid == pytest.approx(P.doc["mesh"]["volume"], rel=1e-6)
    assert P.report["volumes"]["layers_sum"] == pytest.approx(sum(L["volume"] for L in P.layers), rel=1e-6)


@pytest.mark.slow
@pytest.mark.parametrize("name,mode", plan_params(PLANS))
def test_hollow_lies_inside_each_slab(hollow_plan, name, mode):
    """The hollow of a layer is part of the solid between its plane and the one below."""
    mesh, out = hollow_plan(name, mode)
    P = load_plan(mesh, out)
    ours = hollow_volumes(P)
    lv = np.array([L["volume"] for L in P.layers])
    bad = [(i, round(float(ours[i]), 3), float(lv[i])) for i in np.flatnonzero(ours > lv * (1 + 1e-6) + 1e-6)]
    assert not bad, f"hollow prism larger than the layer's slab of the part (layer, hollow mm³, slab mm³): {bad}"


# --- 4. modes compared, solid shells ----------------------------------------------------------------

@pytest.mark.slow
@pytest.mark.parametrize("name", sorted({m for m, mode in PLANS if mode == "maximal"}))
def test_maximal_saves_at_least_as_much_as_paper(hollow_plan, name):
    saved = {}
    for mode in MODES:
        mesh, out = hollow_plan(name, mode)
        saved[mode] = load_plan(mesh, out).report["volumes"]["material_saved"]
    assert saved["maximal"] >= saved["paper"] - 1e-9, saved


@pytest.mark.slow
@pytest.mark.parametrize("name,mode", [p for p in PLANS if p[0] in CLOSED],
                         ids=[i for p, i in zip(PLANS, PLAN_IDS) if p[0] in CLOSED])
def test_closed_mesh_first_and_last_layers_solid(hollow_plan, name, mode):
    mesh, out = hollow_plan(name, mode)
    P = load_plan(mesh, out)
    for i in (0, len(P.layers) - 1):
        R, M = P.region[i], P.material[i]
        assert R.area > 0
        assert M.area >= 0.99 * R.area, f"layer {i}: material {M.area:.3f} of region {R.area:.3f} mm²"
    # the solid floor and roof are at least shell_thickness thick (sum of the layers' least thickness)
    shell = P.params["shell_thickness"]
    solid = [P.material[i].area >= (1 - 1e-6) * P.region[i].area and P.hollow[i].is_empty
             for i in range(len(P.layers))]
    kmin = [float(P.k(i, P.region_points(i)).min()) for i in range(len(P.layers))]
    floor = next(i for i, s in enumerate(solid) if not s)
    roof = next(i for i, s in enumerate(reversed(solid)) if not s)
    assert sum(kmin[:floor]) >= shell - 1e-6, (floor, sum(kmin[:floor]))
    assert sum(kmin[len(kmin) - roof:]) >= shell - 1e-6, (roof, sum(kmin[len(kmin) - roof:]))


# --- 5. solid mode ---------------------------------------------------------------------------------

@pytest.mark.slow
def test_solid_mode_prints_everything(plan_cache):
    out = plan_cache(EXAMPLE, hollow_mode="solid")
    P = load_plan(EXAMPLE, out)
    assert P.params["hollow_mode"] == "solid"
    for i, (R, M) in enumerate(zip(P.region, P.material)):
        assert R.area > 0
        assert R.symmetric_difference(M).area <= 1e-6 * R.area, f"layer {i}: material differs from the region"
    assert all(h.is_empty for h in P.hollow)
    vol = P.report["volumes"]
    assert vol["hollow"] == 0.0 and vol["material_saved"] == 0.0
    assert vol["printed"] == pytest.approx(vol["solid"], rel=1e-6)
    assert all(p["hollow_volume"] == 0.0 for p in P.report["per_layer"])
    assert hollow_volumes(P).sum() == 0.0


# --- 6. bad parameters -----------------------------------------------------------------------------

def test_shell_thicker_than_the_part_prints_solid_with_a_warning(tmp_path):
    # nothing is left to hollow: the plan prints solid and says why (it used to refuse the part).
    # A 12 mm column with 8 mm floor and roof shells (a small part: the rule, not the mesh, is tested)
    from service_util import tiny_column
    mesh = tiny_column(tmp_path / "c.stl", height=12.0, radius=4.0)
    res = plan_file(mesh, tmp_path / "out", PlanParams(shell_thickness=8))
    assert res.hollow.mode == "solid" and all(h.hollow.is_empty for h in res.hollow.layers)
    rep = json.loads((tmp_path / "out" / "report.json").read_text())
    assert rep["ok"] is True and rep["volumes"]["material_saved"] == 0.0
    assert any("shell_thickness" in w and "solid" in w for w in rep["warnings"])


@pytest.mark.parametrize("values,field", [
    ({"hollow_mode": "hollowest"}, "hollow_mode"),
    ({"shell_thickness": -1}, "shell_thickness"),
    ({"shell_thickness": "thick"}, "shell_thickness"),
    ({"min_wall": 0}, "min_wall"),
])
def test_bad_hollowing_values_are_named(values, field):
    with pytest.raises(ParameterError) as ei:
        PlanParams.from_mapping(values)
    assert field in str(ei.value)
    assert isinstance(ei.value, PlanError)
    assert any(e["field"] == field for e in ei.value.details["errors"])


def test_slab_bands_over_a_pool_equal_the_sequential_bands(tmp_path):
    """The hollowing's slab bands computed on worker processes (WKB back) are the sequential
    ones exactly, so a plan with ``pool_map`` is the plan without it."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    from service_util import tiny_column

    from planner.hollow import slab_bands, slab_surface
    from planner.intake import intake_file
    from planner.params import PlanParams
    from planner.pipeline import _orient_and_sequence
    mesh = tiny_column(tmp_path / "c.stl", height=12.0, radius=4.0)
    p = PlanParams()
    it, _, seq = _orient_and_sequence(intake_file(str(mesh), p), p, lambda n: 0.0, lambda *a, **k: None,
                                      lambda *a: None, {})
    which = list(range(len(seq.layers)))
    with ProcessPoolExecutor(2, mp_context=mp.get_context("spawn")) as pool:
        got = slab_bands(it.part, seq.layers, which, p.l_low, pool.map)
    for i in which:
        want = slab_surface(it.part, seq.layers, i, p.l_low)
        assert got[i].equals_exact(want, 0.0) and got[i].wkb == want.wkb, i
