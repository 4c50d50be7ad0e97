"""Toolpaths and machine programs of finished plans, checked from the artefacts (spec §2
"Toolpaths", §3).

Everything here is recomputed with numpy/shapely from what a plan writes (layers.json, the
toolpath, program.gcode, the UR5 program): the bead coverage of each layer's material, E by
Eq. 14 with the thickness taken from the geometry, the deposited volume, the toolpath's
invariants, the G-code through the independent reader's forward kinematics
(:mod:`tests.gcode_reader`), and the UR5 waypoints through a Denavit-Hartenberg forward
kinematics written out below. The planner is only called to plan and to load/write artefacts.

Plans: the bundled example column (quick) and, marked ``slow``, the shared bent column and
open bent column, all with default parameters, through the session's ``plan_cache`` (so other
test files reuse them). Under xdist a file lock in the session's shared temporary folder
lets a plan made by one worker serve the others.
"""
from __future__ import annotations

import contextlib
import fcntl
import json
import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon

import planner
import tests.arm_oracle as arm_oracle
from planner.machine_config import MachineConfig, NozzleModel, Ur5Calibration
from planner.params import PlanParams
from planner.pipeline import plan_file
from planner.toolpath_io import SCHEMA_TOOLPATH, load_toolpath, write_toolpath
from planner.ur5_program import PreflightFailed
from tests.conftest import shared_mesh
from tests.gcode_reader import forward_kinematics, parse_gcode

EXAMPLE = Path(planner.__file__).parent / "data" / "example_column.stl"

PRINT, TRAVEL, RETRACT, ROTATE, APPROACH = 0, 1, 2, 3, 4

#: mesh key -> (file name or None for the bundled example)
MESHES = {"example": None, "bent": "bent_column.stl", "open": "open_bent_column.stl", "tube": "corpus/round_tube.stl"}
ALL = [pytest.param("example", id="example_column"),
       pytest.param("bent", id="bent_column", marks=pytest.mark.slow),
       pytest.param("open", id="open_bent_column", marks=pytest.mark.slow)]


# --- plans, shared between xdist workers -----------------------------------------------------------

def _mesh(key: str) -> Path:
    return EXAMPLE if MESHES[key] is None else shared_mesh(MESHES[key])


@contextlib.contextmanager
def _locked(path: Path):
    with open(path, "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def _shared_dir(tmp_path_factory, worker_id) -> Path:
    """A folder every xdist worker of this session sees (the parent of the workers' base temps)."""
    base = tmp_path_factory.getbasetemp()
    d = (base.parent if worker_id != "master" else base) / "toolpath_programs_plans"
    d.mkdir(parents=True, exist_ok=True)
    return d


@pytest.fixture(scope="session")
def plan_dir(plan_cache, tmp_path_factory, worker_id):
    """``plan_dir(key) -> out dir`` of the default plan of a mesh (see the module docstring)."""
    shared = _shared_dir(tmp_path_factory, worker_id)

    def get(key: str) -> Path:
        mesh = _mesh(key)
        marker = shared / f"{key}.done"
        with _locked(shared / f"{key}.lock"):
            if marker.exists():
                out = Path(marker.read_text())
                if (out / "report.json").exists():
                    return out
            out = plan_cache(mesh)
            marker.write_text(str(out))
            return out
    return get


# --- artefact readers -------------------------------------------------------------------------------

@cache
def _layers_doc(out: str) -> dict:
    return json.loads((Path(out) / "layers.json").read_text())


@cache
def _toolpath(out: str):
    d = Path(out)
    path = d / "toolpath.npz" if (d / "toolpath.npz").exists() else d / "toolpath.json"
    return load_toolpath(path)


#: layers.json rounds origins to 7 decimals: a plane's offset is known to ≤ 0.5e-7·√3 mm
LAYERS_ROUNDING = 1e-7


def _toolpath_rounding(out: str) -> float:
    """Rounding of the toolpath's float columns in the artefact (JSON: 6 decimals; npz: none)."""
    return 0.0 if (Path(out) / "toolpath.npz").exists() else 0.5e-6


@cache
def _gcode(out: str):
    return parse_gcode(Path(out) / "program.gcode")


@cache
def _ur5(out: str) -> tuple[dict, dict]:
    d = Path(out)
    if (d / "ur5_program.npz").exists():
        with np.load(d / "ur5_program.npz", allow_pickle=False) as z:
            head = json.loads(str(z["header"]))
            cols = {k: z[k] for k in z.files if k != "header"}
    else:
        head = json.loads((d / "ur5_program.json").read_text())
        cols = {k: np.asarray(v) for k, v in head.pop("waypoints").items()}
    return head, cols


def _report(out: Path) -> dict:
    return json.loads((Path(out) / "report.json").read_text())


def _planes(doc: dict) -> tuple[np.ndarray, np.ndarray]:
    O = np.array([L["origin"] for L in doc["layers"]], float)
    N = np.array([L["normal"] for L in doc["layers"]], float)
    N /= np.linalg.norm(N, axis=1)[:, None]
    return O, N


def _prev_planes(doc: dict) -> tuple[np.ndarray, np.ndarray]:
    """The plane below each layer: the plate (z = 0, +Z) for layer 0, else the previous layer."""
    O, N = _planes(doc)
    return np.vstack([np.zeros(3), O[:-1]]), np.vstack([[0.0, 0.0, 1.0], N[:-1]])


def _frame(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Own orthonormal (u, v) ⟂ n: the plate's y axis (x when n is near y) projected onto the plane."""
    n = np.asarray(n, float) / np.linalg.norm(n)
    e = np.array([0.0, 1.0, 0.0]) if abs(n[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = e - (e @ n) * n
    u /= np.linalg.norm(u)
    return u, np.cross(n, u)


def _to2d(pts, o, u, v) -> np.ndarray:
    d = np.asarray(pts, float).reshape(-1, 3) - o
    return np.column_stack([d @ u, d @ v])


def _geometry(entries: list[dict], o, u, v):
    polys = [Polygon(_to2d(e["outer"], o, u, v), [_to2d(h, o, u, v) for h in e["holes"]]) for e in entries]
    polys = [shapely.make_valid(p) if not p.is_valid else p for p in polys]
    return shapely.union_all(polys) if polys else Polygon()


def _holds_a_bead(geom, w1: float) -> bool:
    """Whether some polygon's largest inscribed circle has a radius ≥ w1/2 (the inward
    offset by w1/2 is not empty)."""
    return not geom.buffer(-0.5 * w1, quad_segs=8).is_empty


def _runs(kind: np.ndarray, layer: np.ndarray) -> list[tuple[int, int]]:
    """[start, stop) of runs of consecutive PRINT moves of one layer (start ≥ 1)."""
    pr = kind == PRINT
    brk = np.r_[True, ~pr[:-1] | (layer[1:] != layer[:-1])]
    starts = np.flatnonzero(pr & brk)
    out = []
    for s in starts:
        e = s
        while e < len(kind) and pr[e] and layer[e] == layer[s]:
            e += 1
        out.append((int(s), int(e)))
    return out


#: variable bead widths (gap fill) are buffered in steps of this many mm (≤ half a step per side)
WIDTH_STEP = 0.002


def _bead_pieces(xy: np.ndarray, w: np.ndarray) -> list:
    """The bead of a run through points ``xy`` (m, 2) with widths ``w`` (m,) at the points:
    each segment buffered by half its mean end width. Consecutive segments of the same width
    (to WIDTH_STEP) are buffered as one polyline, which keeps the unions fast."""
    if np.ptp(w) <= 1e-9:
        return [shapely.LineString(xy).buffer(0.5 * float(w[0]), quad_segs=8)]
    ws = np.round(0.5 * (w[:-1] + w[1:]) / WIDTH_STEP) * WIDTH_STEP
    cut = np.flatnonzero(np.diff(ws) != 0) + 1
    return [shapely.LineString(xy[a:b + 1]).buffer(0.5 * float(ws[a]), quad_segs=8)
            for a, b in zip(np.r_[0, cut], np.r_[cut, len(ws)])]


def _compute_coverage(out: str) -> list[dict]:
    """Per layer: material area, area covered by the beads, bead area, bead area outside
    the region grown by 0.05 mm, and whether the material holds a bead at all."""
    doc, tp = _layers_doc(out), _toolpath(out)
    w1 = float(doc["params"]["nozzle_diameter"])
    by_layer: dict[int, list] = {}
    for s, e in _runs(tp.kind, tp.layer):
        by_layer.setdefault(int(tp.layer[s]), []).append((s, e))
    res = []
    for i, L in enumerate(doc["layers"]):
        o, n = np.asarray(L["origin"], float), np.asarray(L["normal"], float)
        u, v = _frame(n)
        mat = _geometry(L["material"], o, u, v)
        reg = _geometry(L["region"], o, u, v)
        pieces = []
        for s, e in by_layer.get(i, []):
            pieces.extend(_bead_pieces(_to2d(tp.pos[s - 1:e], o, u, v), tp.width[s - 1:e]))
        beads = shapely.union_all(pieces) if pieces else Polygon()
        res.append({"index": i, "material": mat.area, "covered": beads.intersection(mat).area if pieces else 0.0,
                    "bead_area": beads.area, "outside": beads.difference(reg.buffer(0.05)).area if pieces else 0.0,
                    "holds_bead": bool(mat.area > 0 and _holds_a_bead(mat, w1))})
    return res


@pytest.fixture(scope="session")
def coverage(plan_dir, tmp_path_factory, worker_id):
    """``coverage(key) -> per-layer list`` (computed once per session, shared by the workers)."""
    shared = _shared_dir(tmp_path_factory, worker_id)
    memo: dict = {}

    def get(key: str) -> list[dict]:
        if key not in memo:
            out = str(plan_dir(key))
            path = shared / f"{key}.coverage.json"
            with _locked(shared / f"{key}.coverage.lock"):
                if path.exists():
                    doc = json.loads(path.read_text())
                    if doc["out"] == out:
                        memo[key] = doc["layers"]
                if key not in memo:
                    memo[key] = _compute_coverage(out)
                    path.write_text(json.dumps({"out": out, "layers": memo[key]}))
        return memo[key]
    return get


# --- 1. coverage ------------------------------------------------------------------------------------

def _excluded(cov: list[dict]) -> list[dict]:
    """Layers whose material cannot hold a bead (largest inscribed circle radius < w1/2)."""
    return [c for c in cov if c["material"] > 0 and not c["holds_bead"]]


def _case(key: str, check: str):
    marks = [pytest.mark.slow] if key != "example" else []
    names = dict(example="example_column", bent="bent_column", open="open_bent_column")
    return pytest.param(key, check, id=f"{names[key]}-{check}", marks=marks)


# The order of the first tests matters for the run time only: with ``-n 2`` xdist hands each
# worker a first chunk of consecutive tests ((33 tests // 2) // 4 = 4 here); these start the example and
# open column plans on one worker, the bent column and the collision plan on the other.
COVERAGE_CASES = [_case("example", "layers"), _case("open", "layers"), _case("example", "overall"),
                  _case("open", "overall"), _case("bent", "layers"), _case("bent", "overall")]


@pytest.mark.parametrize("key, check", COVERAGE_CASES)
def test_beads_cover_the_material(coverage, key, check):
    cov = coverage(key)
    if check == "layers":
        skip = {c["index"] for c in _excluded(cov)}
        low = [(c["index"], round(c["covered"] / c["material"], 4), round(c["material"] - c["covered"], 4))
               for c in cov if c["material"] > 0 and c["index"] not in skip and c["covered"] < 0.97 * c["material"]]
        assert not low, (f"{len(low)} layers whose beads cover < 97 % of the material "
                         f"(index, fraction, mm² missed): {low[:12]}")
    else:
        total = sum(c["material"] for c in cov)
        assert total > 0
        thin = sum(c["material"] for c in _excluded(cov))
        assert thin < 0.01 * total, f"layers too thin for a bead hold {thin / total:.2%} of the material"
        overall = sum(c["covered"] for c in cov) / total
        assert overall >= 0.98, f"overall coverage {overall:.4f}"


# (section 7, placed here for the scheduling reason above)
@pytest.mark.slow
def test_wide_nozzle_hits_the_plate_on_tilted_layers(plan_dir, tmp_path):
    # The lowest part of a tilted head is the bottom rim of its cylinder: a cone height up the
    # axis and a cylinder radius across it, at z_tip + H·n_z − R·sin θ. From the default plan's
    # print waypoints, the smallest radius that reaches the plate; twice that must collide.
    cone_h = 1.0
    base = _toolpath(str(plan_dir("bent")))
    pr = np.flatnonzero(base.kind == PRINT)
    n = base.axis[pr]
    sin_t = np.sqrt(np.clip(1 - n[:, 2] ** 2, 0, 1))
    tilted = sin_t > math.sin(math.radians(5.0))
    assert tilted.any(), "the bent column's plan tilts"
    r_hit = float(np.min((base.pos[pr, 2] + cone_h * n[:, 2])[tilted] / sin_t[tilted]))
    radius = max(2.0 * r_hit, 200.0)
    nozzle = NozzleModel(cone_half_angle=30.0, cone_height=cone_h, cylinder_radius=radius, cylinder_height=5.0)
    out = tmp_path / "out"
    exc = _failing_plan(shared_mesh("bent_column.stl"), out, MachineConfig(nozzle=nozzle, programs=("ur5",)))
    msg = exc.message
    assert "collision" in msg and "plate" in msg, msg
    lay = exc.details["layer"]
    assert f"layer {lay}" in msg, msg
    # independently: the first print waypoint whose rim dips below z = 0 names the layer
    doc = json.loads((out / "layers.json").read_text())
    tp = load_toolpath(out / "toolpath.npz" if (out / "toolpath.npz").exists() else out / "toolpath.json")
    pr = np.flatnonzero(tp.kind == PRINT)
    n = tp.axis[pr]
    sin_t = np.sqrt(np.clip(1 - n[:, 2] ** 2, 0, 1))
    low = tp.pos[pr, 2] + cone_h * n[:, 2] - radius * sin_t
    hit = np.flatnonzero(low < -1e-6)
    assert len(hit), "the wide head reaches below the plate"
    assert int(tp.layer[pr[hit[0]]]) == lay, (int(tp.layer[pr[hit[0]]]), msg)
    nz = doc["layers"][lay]["normal"][2]
    assert math.degrees(math.acos(min(1.0, nz))) > 5.0, "the colliding layer is tilted"


@pytest.mark.parametrize("key", ALL)
def test_beads_stay_inside_the_part(coverage, key):
    cov = coverage(key)
    bad = [(c["index"], c["outside"], c["bead_area"]) for c in cov
           if c["outside"] > 1e-3 * max(c["bead_area"], 1e-9) + 1e-9]
    assert not bad, f"beads outside the part's contour + 0.05 mm (layer, mm², bead mm²): {bad[:10]}"


# --- 2. E by Eq. 14 ---------------------------------------------------------------------------------

@pytest.mark.parametrize("key", ALL)
def test_e_per_segment_is_eq14_with_geometric_thickness(plan_dir, key):
    out = str(plan_dir(key))
    doc, tp = _layers_doc(out), _toolpath(out)
    rm = 0.5 * float(doc["params"]["filament_diameter"])
    P0, N0 = _prev_planes(doc)
    _, N = _planes(doc)
    pr = np.flatnonzero(tp.kind == PRINT)
    assert len(pr) and pr[0] >= 1
    assert np.all(tp.layer[pr - 1] == tp.layer[pr])        # a run starts at a move of its own layer
    li = tp.layer[pr]
    a, b = tp.pos[pr - 1], tp.pos[pr]

    def k_of(x):
        return np.einsum("ij,ij->i", x - P0[li], N0[li]) / np.einsum("ij,ij->i", N[li], N0[li])

    ka, kb = k_of(a), k_of(b)
    L = np.linalg.norm(b - a, axis=1)
    w = 0.5 * (tp.width[pr - 1] + tp.width[pr])
    E = w * 0.5 * (ka + kb) * L / (4.0 * rm * rm)
    assert np.all(E > 0) and np.all(tp.e[pr] > 0)
    rnd = _toolpath_rounding(out)
    # the planes of layers.json are rounded (LAYERS_ROUNDING on k) and JSON toolpaths round
    # positions, widths and E to 6 decimals: allow for both on top of 1e-6
    dk = LAYERS_ROUNDING / np.abs(np.einsum("ij,ij->i", N[li], N0[li]))
    tol = 1e-6 * E + E * dk / (0.5 * (ka + kb)) + rnd * (1.0 + E * (4.0 / L + 2.0 / (0.5 * (ka + kb)) + 2.0 / w))
    err = np.abs(tp.e[pr] - E)
    j = int(np.argmax(err - tol))
    assert np.all(err <= tol), f"move {pr[j]} (layer {li[j]}): e {tp.e[pr[j]]!r}, Eq. 14 gives {E[j]!r}"
    # the thickness column is the geometric k at the move's end, and within the layer's range
    dth = np.abs(tp.thickness[pr] - kb)
    assert np.all(dth <= dk + 4 * rnd + 1e-12), f"move {pr[int(np.argmax(dth - dk))]}: thickness column off by {dth.max():.2e}"
    kmin = np.array([Ly["thickness"]["min"] for Ly in doc["layers"]])[li]
    kmax = np.array([Ly["thickness"]["max"] for Ly in doc["layers"]])[li]
    assert np.all(kb >= kmin - 1e-4) and np.all(kb <= kmax + 1e-4)
    assert np.all(tp.e[tp.kind != PRINT] == 0)


# --- 3. extruded volume ----------------------------------------------------------------------------

@pytest.mark.parametrize("key", ALL)
def test_extruded_volume_matches_printed_material(plan_dir, key):
    out = str(plan_dir(key))
    doc, tp = _layers_doc(out), _toolpath(out)
    rm = 0.5 * float(doc["params"]["filament_diameter"])
    beads = float(tp.e.sum()) * 4.0 * rm * rm
    rep = _report(Path(out))
    printed_rep = rep["volumes"]["printed"]
    assert abs(beads - printed_rep) <= 0.03 * printed_rep, (beads, printed_rep)
    P0, N0 = _prev_planes(doc)
    ours = 0.0
    for i, L in enumerate(doc["layers"]):
        o, n = np.asarray(L["origin"], float), np.asarray(L["normal"], float)
        n = n / np.linalg.norm(n)
        u, v = _frame(n)
        hollow = _geometry(L["region"], o, u, v).difference(_geometry(L["material"], o, u, v))
        hv = 0.0
        if hollow.area > 0:
            c = hollow.centroid
            x = o + c.x * u + c.y * v
            hv = hollow.area * float((x - P0[i]) @ N0[i]) / float(n @ N0[i])
        ours += float(L["volume"]) - hv
    assert abs(beads - ours) <= 0.03 * ours, (beads, ours)
    assert abs(ours - printed_rep) <= 1e-3 * printed_rep, (ours, printed_rep)


# --- 4. toolpath invariants -------------------------------------------------------------------------

@pytest.mark.parametrize("key", ALL)
def test_toolpath_invariants(plan_dir, key):
    out = str(plan_dir(key))
    doc, tp = _layers_doc(out), _toolpath(out)
    c = float(doc["params"]["clearance"])
    O, N = _planes(doc)
    rnd = _toolpath_rounding(out)
    dax = np.r_[False, np.linalg.norm(np.diff(tp.axis, axis=0), axis=1) > 1e-9 + 4 * rnd]
    bad = np.flatnonzero(dax & (tp.kind != ROTATE))
    assert len(bad) == 0, f"axis changes on non-ROTATE moves {bad[:10]}"
    # the axis is the layer's normal
    assert np.allclose(tp.axis, N[tp.layer], atol=1e-9 + 2 * rnd)
    rot = np.flatnonzero(tp.kind == ROTATE)
    assert len(rot) and rot.min() >= 1
    heights = []
    for pts in (tp.pos[rot - 1], tp.pos[rot]):
        for lay in (tp.layer[rot - 1], tp.layer[rot]):
            heights.append(np.einsum("ij,ij->i", pts - O[lay], N[lay]))
    h = np.min(heights, axis=0)
    j = int(np.argmin(h))
    assert h[j] >= c * (1 - 1e-9) - LAYERS_ROUNDING - 2 * rnd, f"ROTATE move {rot[j]} at {h[j]:.4f} mm < clearance {c}"
    # every change of layer happens on a ROTATE move (the first move of a layer after the first)
    change = np.flatnonzero(np.diff(tp.layer) != 0) + 1
    assert np.all(tp.kind[change] == ROTATE), f"layer changes without rotation at moves {change[tp.kind[change] != ROTATE][:10]}"
    pr = np.flatnonzero(tp.kind == PRINT)
    off = np.abs(np.einsum("ij,ij->i", tp.pos[pr] - O[tp.layer[pr]], N[tp.layer[pr]]))
    assert off.max() <= 1e-6, f"a printed point lies {off.max():.2e} mm off its layer's plane"
    assert np.all(np.diff(tp.layer) >= 0)


@pytest.mark.parametrize("key", ALL)
def test_bead_widths_are_physical(plan_dir, key):
    """Regular loops are w1 = nozzle diameter wide; gap-fill paths vary, narrower than w1 or
    squeezed at most a quarter wider (a bead cannot be spread much beyond the nozzle)."""
    out = str(plan_dir(key))
    doc, tp = _layers_doc(out), _toolpath(out)
    w1 = float(doc["params"]["nozzle_diameter"])
    pr = np.flatnonzero(tp.kind == PRINT)
    w = tp.width[pr]
    assert np.all(w > 0)
    assert np.any(np.abs(w - w1) <= 1e-9), "regular loops are the nozzle's width"
    wide = np.flatnonzero(w > 1.25 * w1 + 1e-9 + _toolpath_rounding(out))
    assert len(wide) == 0, f"{len(wide)} print moves wider than 1.25·w1 (max {w.max():.4f} mm), first {pr[wide[0]]}"


# --- 5. G-code -------------------------------------------------------------------------------------

@pytest.mark.parametrize("key", ALL)
def test_gcode_reproduces_the_toolpath(plan_dir, key):
    out = str(plan_dir(key))
    doc, tp, g = _layers_doc(out), _toolpath(out), _gcode(out)
    assert len(g.xyz) == len(tp)
    assert np.array_equal(g.layer, tp.layer)
    tip, axis = forward_kinematics(g.machine, g.xyz, g.a, g.c)
    dp = np.linalg.norm(tip - tp.pos, axis=1)
    da = np.linalg.norm(axis - tp.axis, axis=1)
    assert dp.max() <= 1e-3, f"move {int(np.argmax(dp))}: tip {dp.max():.2e} mm off"
    assert da.max() <= 1e-6, f"move {int(np.argmax(da))}: axis {da.max():.2e} off"
    # rotary axes change only on ROTATE lines, at clearance
    ch = np.flatnonzero((g.a[1:] != g.a[:-1]) | (g.c[1:] != g.c[:-1])) + 1
    assert np.all(tp.kind[ch] == ROTATE), f"A/C change on non-ROTATE lines {ch[tp.kind[ch] != ROTATE][:10]}"
    words_ac = np.flatnonzero(g.has("A") | g.has("C"))
    assert np.all((words_ac == 0) | (tp.kind[words_ac] == ROTATE))
    O, N = _planes(doc)
    c = float(doc["params"]["clearance"])
    for r in ch:
        for pt in (tip[r - 1], tip[r]):
            for lay in (tp.layer[r - 1], tp.layer[r]):
                h = float((pt - O[lay]) @ N[lay])
                assert h >= c * (1 - 1e-6) - 1e-3, f"line {g.line_no[r]}: rotation {h:.4f} mm above layer {lay}"
    de = np.abs(g.e - tp.e)
    assert de.max() <= 1e-5 + _toolpath_rounding(out), f"move {int(np.argmax(de))}: E off by {de.max():.2e}"
    assert np.all(g.has("E") == (tp.kind == PRINT))
    # the G-code's E words come from the rounded running total (within 0.5e-5 of it); a JSON
    # toolpath rounds each E to 6 decimals, independently: their sum drifts like a random walk
    # (5 sigma of n uniform errors of ±rnd)
    assert abs(g.e.sum() - tp.e.sum()) <= 1e-4 + 5 * _toolpath_rounding(out) * math.sqrt(len(tp) / 3)


# --- 6. UR5 program --------------------------------------------------------------------------------


def dh_fk(q: np.ndarray, frames: bool = False) -> np.ndarray:
    """(n, 4, 4) flange poses (mm) of joint values q (n, 6): T = Π Rz(θ)·Tz(d)·Tx(a)·Rx(α) (the
    oracle's FK, tests/arm_oracle.py); with ``frames`` (n, 7, 3): the origins of DH frames 0..6."""
    F = arm_oracle.frames(q)
    return F[:, :, :3, 3] if frames else F[:, 6]


def rotvec_matrix(r: np.ndarray) -> np.ndarray:
    """(n, 3, 3) Rodrigues rotation of rotation vectors r (n, 3), radians."""
    r = np.atleast_2d(np.asarray(r, float))
    th = np.linalg.norm(r, axis=1)
    k = np.where(th[:, None] > 1e-12, r / np.where(th > 1e-12, th, 1.0)[:, None], 0.0)
    K = np.zeros((len(r), 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 0] = -k[:, 2], k[:, 1], k[:, 2]
    K[:, 1, 2], K[:, 2, 0], K[:, 2, 1] = -k[:, 0], -k[:, 1], k[:, 0]
    s, c = np.sin(th)[:, None, None], np.cos(th)[:, None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def pose_matrix(p) -> np.ndarray:
    p = np.atleast_2d(np.asarray(p, float))
    T = np.zeros((len(p), 4, 4))
    T[:, :3, :3] = rotvec_matrix(p[:, 3:])
    T[:, :3, 3] = p[:, :3]
    T[:, 3, 3] = 1.0
    return T


def test_own_dh_matches_the_published_zero_pose():
    # q = 0: the arm stretched along −x, flange at (a2 + a3, −(d4 + d6), d1 − d5)
    T = dh_fk(np.zeros((1, 6)))[0]
    assert np.allclose(T[:3, 3], [-817.25, -191.45, -5.491], atol=1e-3)


@pytest.mark.parametrize("key", ALL)
def test_ur5_program_reproduces_tcp_and_toolpath(plan_dir, key):
    out = str(plan_dir(key))
    tp = _toolpath(out)
    head, cols = _ur5(out)
    assert head["schema"] == "hollowprint.ur5_program/1"
    cal = head["calibration"]
    assert cal["mount"] == "nozzle_on_robot"
    q, tcp = np.asarray(cols["q"], float), np.asarray(cols["tcp"], float)
    assert len(q) == len(tcp) == len(tp) == head["count"]
    assert np.array_equal(cols["kind"], tp.kind) and np.array_equal(cols["layer"], tp.layer)
    assert np.allclose(cols["e"], tp.e, atol=1e-6)
    # own forward kinematics on ≤ 200 000 evenly spread waypoints (all of a small plan)
    sel = np.unique(np.linspace(0, len(q) - 1, min(len(q), 200_000)).astype(int))
    T_tool = pose_matrix(cal["tool_offset"])[0]
    T_tcp = dh_fk(q[sel]) @ T_tool
    stored = pose_matrix(tcp[sel])
    dp = np.linalg.norm(T_tcp[:, :3, 3] - stored[:, :3, 3], axis=1)
    assert dp.max() <= 0.01, f"waypoint {sel[int(np.argmax(dp))]}: TCP {dp.max():.4f} mm from the stored pose"
    dr = np.abs(T_tcp[:, :3, :3] - stored[:, :3, :3]).max(axis=(1, 2))
    assert dr.max() <= 1e-5, f"waypoint {sel[int(np.argmax(dr))]}: TCP rotation off by {dr.max():.2e}"
    stored = pose_matrix(tcp)
    # the stored TCP is the toolpath through the plate pose: tip at pos, z along the flow (−n)
    Tp = pose_matrix(cal["plate_pose"])[0]
    want = tp.pos @ Tp[:3, :3].T + Tp[:3, 3]
    dpos = np.linalg.norm(stored[:, :3, 3] - want, axis=1)
    assert dpos.max() <= 1e-4 + 4 * _toolpath_rounding(out), f"waypoint {int(np.argmax(dpos))}: {dpos.max():.2e} mm"
    z_want = -tp.axis @ Tp[:3, :3].T
    assert np.abs(stored[:, :3, 2] - z_want).max() <= 1e-6 + 4 * _toolpath_rounding(out)
    # x axis: the plate's x projected perpendicular to z (y where x is nearly along z)
    zp = -tp.axis
    ref = np.tile([1.0, 0.0, 0.0], (len(tp), 1))
    ref[np.abs(zp[:, 0]) > 0.9] = [0.0, 1.0, 0.0]
    x = ref - np.einsum("ij,ij->i", ref, zp)[:, None] * zp
    x /= np.linalg.norm(x, axis=1)[:, None]
    assert np.abs(stored[:, :3, 0] - x @ Tp[:3, :3].T).max() <= 1e-5
    # joints inside ±2π, no jumps
    assert np.all(np.abs(q) <= 2 * math.pi + 1e-9)
    step = np.abs(np.diff(q, axis=0)).max()
    assert step < 0.5, f"joint step {step:.3f} rad"


# --- 7. preflight failures -------------------------------------------------------------------------

def _failing_plan(mesh: Path, out: Path, machine: MachineConfig, **params) -> PreflightFailed:
    with pytest.raises(PreflightFailed) as ei:
        plan_file(mesh, out, PlanParams(**params), machine=machine)
    rep = _report(out)
    assert rep["ok"] is False and rep["error"]["code"] == "preflight_failed"
    assert rep["error"]["message"] == ei.value.message
    return ei.value


@pytest.mark.parametrize("pose", [(2000.0, -400.0, 0.0, 0.0, 0.0, 0.0), (0.0, -400.0, 1500.0, 0.0, 0.0, 0.0)],
                         ids=["far_in_x", "high_in_z"])
def test_unreachable_calibration_fails_the_plan(tmp_path, pose):
    # a 0.8 mm nozzle: half the layers and loops of the default plan, so the plan reaches its
    # preflight in a few seconds
    machine = MachineConfig(ur5=Ur5Calibration(plate_pose=pose), programs=("ur5",))
    exc = _failing_plan(EXAMPLE, tmp_path / "out", machine, nozzle_diameter=0.8)
    msg = exc.message
    assert "out of reach" in msg, msg
    lay = exc.details.get("layer")
    assert isinstance(lay, int) and f"layer {lay}" in msg, msg
    assert not (tmp_path / "out" / "ur5_program.json").exists()
    assert not (tmp_path / "out" / "ur5_program.npz").exists()


# --- 8. toolpath artefact formats ------------------------------------------------------------------

def test_toolpath_json_and_npz_have_the_same_content(plan_dir, tmp_path):
    from planner.toolpath_model import ARRAYS, Toolpath
    full = _toolpath(str(plan_dir("example")))
    # the moves of the first layers (tens of thousands): JSON of the whole plan takes long to write
    m = int(np.searchsorted(full.layer, 12))
    tp = Toolpath(**{a: getattr(full, a)[:m] for a in ARRAYS}, meta=full.meta)
    assert m > 1000 and set(np.unique(tp.kind)) >= {PRINT, TRAVEL, RETRACT, ROTATE, APPROACH}
    pj = write_toolpath(tp, tmp_path / "j", force="json")
    pn = write_toolpath(tp, tmp_path / "n", force="npz")
    assert pj.name == "toolpath.json" and pn.name == "toolpath.npz"
    head = json.loads(pj.read_text())
    assert head["schema"] == SCHEMA_TOOLPATH == "hollowprint.toolpath/1"
    assert head["count"] == len(tp) and head["frame"] == "plate"
    with np.load(pn, allow_pickle=False) as z:
        assert json.loads(str(z["header"]))["schema"] == SCHEMA_TOOLPATH
    a, b = load_toolpath(pj), load_toolpath(pn)
    assert len(a) == len(b) == len(tp)
    assert a.meta == b.meta == json.loads(json.dumps(tp.meta))
    for name in ("layer", "kind"):
        assert np.array_equal(getattr(a, name), getattr(b, name))
        assert getattr(a, name).dtype == getattr(b, name).dtype
    for name in ("pos", "axis", "thickness", "feed", "e", "width"):
        x, y = getattr(a, name), getattr(b, name)
        assert x.dtype == y.dtype == np.float64 and x.shape == y.shape
        assert np.abs(x - y).max() <= 0.5e-6 + 1e-12, name        # JSON keeps 6 decimals
        assert np.array_equal(y, getattr(tp, name))


# --- 9. inspect -------------------------------------------------------------------------------------

def test_inspect_prints_hollow_filament_time_and_programs(plan_dir, capsys):
    from service.cli import main
    out = plan_dir("example")
    assert main(["inspect", str(out)]) == 0
    text = capsys.readouterr().out
    lines = text.splitlines()
    rep = _report(out)

    def line(word):
        hits = [ln for ln in lines if ln.split()[:1] == [word]]
        assert hits, f"no {word!r} line in:\n{text}"
        return hits

    assert "paper" in line("hollow")[0] and "saved" in line("hollow")[0]
    fil = line("filament")[0]
    assert f"{rep['material']['filament_length_mm'] / 1000:.2f} m" in fil
    assert any("estimated print" in ln for ln in line("time"))
    progs = " ".join(line("program"))
    assert "gcode" in progs and "ur5" in progs and "preflight ok" in progs
    assert "check     ok" in text


@pytest.mark.parametrize("key", [*ALL, pytest.param("tube", id="corpus_round_tube", marks=pytest.mark.slow)])
def test_the_whole_arm_keeps_clear_of_the_cell(plan_dir, key):
    """Issue 19, checked by an independent oracle (tests/arm_oracle.py: UR's published DH table
    and link offsets, capsules sampled every 2 mm): at the program's waypoints and on the joint
    move from the start configuration, every link keeps the cell's clearance from the table and
    the plate, the non-adjacent links keep theirs from each other, and the links keep clear of the
    beads printed by then. The programs of 2026-12-16 put the elbow 130–166 mm below the table."""
    from arm_oracle import cell_clearance, printed_clearance
    out = str(plan_dir(key))
    head, cols = _ur5(out)
    q = np.asarray(cols["q"], float)
    cal = head["calibration"]
    arm = head["checks"]["arm"]
    worst = {k: v["waypoint"] for k, v in arm["links"].items()}
    sel = np.unique(np.concatenate([np.linspace(0, len(q) - 1, min(len(q), 1500)).astype(int),
                                    [w for w in worst.values() if w > 0]]))
    q0 = np.asarray(cal["q_start"], float)
    start = q0 + np.linspace(0.0, 1.0, 60)[:, None] * (q[0] - q0)        # the joint move to waypoint 0
    got = cell_clearance(np.vstack([start, q[sel]]), cal)
    need = cal["link_clearance"]
    for link, (d, what, _row) in got.items():
        assert d >= need - 0.05, f"the {link} comes within {d:.1f} mm of {what} (the cell wants {need} mm)"
        # the planner's report finds each link's nearest approach at least as near as the oracle
        assert arm["links"][link]["clearance_mm"] <= d + 1.5, link
    rows = np.unique(np.linspace(0, len(q) - 1, 150).astype(int))
    assert printed_clearance(q, rows, cols, cal) >= need - 0.05
    rep = json.loads((Path(out) / "report.json").read_text())
    assert rep["programs"]["ur5"]["arm"]["links"] == arm["links"]


def test_preflight_refuses_a_cell_whose_table_the_arm_cannot_clear():
    """A table higher than the elbow-up branch can clear: refused, naming the link."""
    from planner import ur5
    from planner.arm import Cell
    from planner.machine_config import Ur5Calibration
    q = np.array([[-np.pi / 2, -np.pi / 2, np.pi / 2, -np.pi / 2, -np.pi / 2, 0.0]])
    T = ur5.fk(q)
    high = Cell.from_calibration(Ur5Calibration(table_z=5000.0))
    pf = ur5.preflight(T, q[0], arm=high)
    assert not pf.all_ok and pf.reason[0] == "arm_below_table"
    assert "come down to the table" in pf.describe(0) and "capsule" in pf.describe(0)
    assert ur5.preflight(T, q[0], arm=Cell.from_calibration(Ur5Calibration(table_z=-500.0))).all_ok
