"""The toolpath stage fanned out over layer chunks (:mod:`planner.fanout`) is exact.

A generated 24 mm column (about 65 layers) is planned twice through :func:`planner.pipeline.plan_file`: once
sequentially (the session's ``plan_cache``) and once with a ``loops_mapper`` that sends chunks
of 7 layers through :func:`planner.fanout.compute_chunk` in a spawned process pool. The loops,
the toolpath arrays and every artefact must come out identical, bit for bit; the chunk payload
must be rejected when it is malformed.
"""
from __future__ import annotations

import io
import json
import multiprocessing as mp
from concurrent.futures import ProcessPoolExecutor
from dataclasses import fields
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon, box

from planner.fanout import (
    CHUNK_KEYS,
    LAYER_LOOPS_FIELDS,
    SCHEMA_CHUNK,
    chunk_ranges,
    chunked_mapper,
    compute_chunk,
    decode_chunk,
    decode_materials,
    encode_chunk,
    encode_materials,
)
from planner.params import PlanParams
from planner.pipeline import plan_file
from planner.toolpath import LayerLoops, assemble_toolpath, layer_loops, offset_loops, plan_toolpath
from planner.toolpath_model import ARRAYS

CHUNK = 7
W1 = PlanParams().nozzle_diameter


def roundtrip_mapper(materials, w1, progress=None) -> list[LayerLoops]:
    """Chunks of ``CHUNK`` layers, each through its wire formats: WKB records out, .npz back."""
    wkb = encode_materials(materials)
    out: list[LayerLoops] = []
    for a, b in chunk_ranges(len(wkb), CHUNK):
        out.extend(decode_chunk(compute_chunk(wkb[a:b], w1)))
    return out


def assert_same_loops(got: LayerLoops, want: LayerLoops, where: str) -> None:
    assert got.gap_loops == want.gap_loops, where
    assert len(got.loops) == len(want.loops) == len(got.widths) == len(want.widths), where
    for j, (x, y) in enumerate(zip(got.loops, want.loops)):
        assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes(), f"{where} loop {j}"
    for j, (x, y) in enumerate(zip(got.widths, want.widths)):
        assert type(x) is type(y), f"{where} widths {j}"
        if isinstance(x, np.ndarray):
            assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes(), f"{where} widths {j}"
        else:
            assert x == y, f"{where} widths {j}"


def assert_same_toolpath(got, want) -> None:
    for name in ARRAYS:
        a, b = getattr(got, name), getattr(want, name)
        assert a.dtype == b.dtype and a.shape == b.shape and np.array_equal(a, b), name
    assert got.meta == want.meta


# --- plans of the example, once per module -------------------------------------------------------

@pytest.fixture(scope="module")
def column(tmp_path_factory) -> Path:
    """A 24 mm straight column (≈ 65 layers, 10 chunks of 7): small enough to plan in seconds."""
    from service_util import tiny_column
    return tiny_column(tmp_path_factory.mktemp("fanout_mesh") / "column.stl", height=24.0, radius=5.0)


@pytest.fixture(scope="module")
def fanned(tmp_path_factory, column):
    """plan_file of the example with a chunked mapper over a 2-process pool: (result, out dir,
    the toolpath stage's progress reports, the mapper's calls)."""
    out = tmp_path_factory.mktemp("fanout_example")
    reports, calls = [], []
    with ProcessPoolExecutor(2, mp_context=mp.get_context("spawn")) as pool:
        mapper = chunked_mapper(CHUNK, map_chunks=pool.map)

        def loops_mapper(materials, w1, progress):
            calls.append((len(materials), w1))
            return mapper(materials, w1, progress)

        res = plan_file(column, out, loops_mapper=loops_mapper,
                        progress=lambda stage, f, msg: reports.append(f) if stage == "toolpath" else None)
    return res, out, reports, calls


@pytest.fixture(scope="module")
def sequential_dir(plan_cache, column):
    return plan_cache(column)


@pytest.fixture(scope="module")
def stages(fanned):
    """The example's layers and materials (from the fanned plan: they precede the toolpath stage)."""
    res = fanned[0]
    return res.layers, [h.material for h in res.hollow.layers]


@pytest.fixture(scope="module")
def sequential_loops(stages):
    return layer_loops(stages[1], W1)


@pytest.fixture(scope="module")
def chunked_loops(stages):
    return roundtrip_mapper(stages[1], W1)


# --- (a) loops and toolpath arrays ---------------------------------------------------------------

def test_chunked_loops_equal_sequential_loops(stages, sequential_loops, chunked_loops):
    layers = stages[0]
    got = chunked_loops
    assert len(got) == len(sequential_loops) == len(layers) > 2 * CHUNK
    for i, (g, w) in enumerate(zip(got, sequential_loops)):
        assert_same_loops(g, w, f"layer {i}")
    assert sum(ll.gap_loops for ll in got) > 0             # per-point widths made the trip too


def test_chunked_toolpath_equals_sequential_toolpath(stages, sequential_loops, chunked_loops):
    layers, materials = stages
    params = PlanParams()
    sequential = plan_toolpath(layers, materials, params)
    assert_same_toolpath(plan_toolpath(layers, materials, params, loops=chunked_loops), sequential)
    assert_same_toolpath(assemble_toolpath(layers, sequential_loops, params), sequential)
    assert sequential.meta["gap_loops"] > 0 and len(sequential) > 0


def test_loops_stream_sends_finished_layers_ahead_and_equals_sequential_loops(stages, sequential_loops):
    """The hollowing hands each final material to a LoopsStream top down; ranges go to the pool
    before the toolpath stage asks (the overlap), and the loops are layer_loops' bit for bit. A
    material replaced after it was sent (another object) has its range computed anew."""
    from planner.parallel import LocalPool, LoopsStream
    materials = stages[1]
    n = len(materials)
    pool = LocalPool(2)
    try:
        assert pool.loops_stream(5, W1) is None              # too few layers for the pool
        stream = pool.loops_stream(n, W1)
        assert isinstance(stream, LoopsStream) and len(stream.ranges) > 2
        for i in range(n - 1, -1, -1):
            stream.add(i, materials[i])
        assert stream.sent >= 1                              # sent while the "hollowing" ran
        reports = []
        got = stream.loops(list(materials), lambda f, m: reports.append(f))
        assert len(got) == n and reports[-1] == 1.0 and reports == sorted(reports)
        for i, (g, w) in enumerate(zip(got, sequential_loops)):
            assert_same_loops(g, w, f"layer {i}")

        stream = pool.loops_stream(n, W1)
        for i in range(n - 1, -1, -1):
            stream.add(i, materials[i])
        changed = list(materials)
        changed[0] = shapely.set_precision(materials[0].buffer(-W1), shapely.get_precision(materials[0]))
        got = stream.loops(changed)
        assert_same_loops(got[0], offset_loops(changed[0], W1), "replaced layer 0")
        for i in range(1, n):
            assert_same_loops(got[i], sequential_loops[i], f"layer {i}")
        with pytest.raises(ValueError, match="materials for a stream"):
            stream.loops(changed[1:])
    finally:
        pool.close()


def test_materials_round_trip_with_their_precision_grid(stages):
    """WKB drops a geometry's precision model, and GEOS buffers in it: the records keep it."""
    materials = stages[1]
    back = decode_materials(encode_materials(materials))
    assert len(back) == len(materials)
    for i, (m, b) in enumerate(zip(materials, back)):
        assert shapely.get_precision(b) == shapely.get_precision(m), i
        assert shapely.to_wkb(b) == shapely.to_wkb(m), i
    assert {float(shapely.get_precision(m)) for m in materials} != {0.0}   # the hollowed materials are gridded


def test_plain_wkb_is_accepted_as_floating_precision():
    g = shapely.set_precision(box(0, 0, 3.3, 1.7), 1e-3)
    for blob in (shapely.to_wkb(g), shapely.to_wkb(g, hex=True)):
        (b,) = decode_materials([blob])
        assert shapely.get_precision(b) == 0 and shapely.to_wkb(b) == shapely.to_wkb(g)
    (b,) = decode_materials(encode_materials([g]))
    assert shapely.get_precision(b) == 1e-3


# --- (b) the artefacts ---------------------------------------------------------------------------

def test_plan_file_with_mapper_writes_identical_artefacts(fanned, sequential_dir):
    res, out, _, calls = fanned
    assert calls == [(len(res.layers), W1)]
    assert_same_plan_dir(out, Path(sequential_dir))


def assert_same_plan_dir(out: Path, want: Path) -> None:
    """Every artefact byte for byte, the report but for its timings."""
    names = sorted(p.name for p in want.iterdir())
    assert names == sorted(p.name for p in out.iterdir())
    assert "program.gcode" in names and any(n.startswith("toolpath.") for n in names)
    for name in names:
        a, b = (want / name).read_bytes(), (out / name).read_bytes()
        if name == "report.json":
            ja, jb = json.loads(a), json.loads(b)
            assert ja.pop("timings").keys() == jb.pop("timings").keys()
            assert ja == jb
        else:
            assert a == b, name


def test_cli_plan_on_local_processes_writes_identical_artefacts(column, sequential_dir, tmp_path, capsys):
    """``hollowprint plan --jobs 2``: slab bands and loops on two local processes, the arm's clearance
    and the G-code on threads (planner.parallel), the artefacts those of the sequential plan; a bad
    --jobs is a usage error, not a crash."""
    from service.cli import build_parser
    args = build_parser().parse_args(["plan", str(column), "--out", str(tmp_path / "p"), "--jobs", "2", "-q"])
    assert args.func(args) == 0
    assert_same_plan_dir(tmp_path / "p", Path(sequential_dir))
    args = build_parser().parse_args(["plan", str(column), "--out", str(tmp_path / "q"), "--jobs", "0"])
    assert args.func(args) == 2
    assert "--jobs must be at least 1" in capsys.readouterr().err


def test_default_jobs_reads_the_environment(monkeypatch):
    from planner.parallel import default_jobs
    monkeypatch.setenv("HOLLOWPRINT_PLAN_JOBS", "3")
    assert default_jobs() == 3
    monkeypatch.setenv("HOLLOWPRINT_PLAN_JOBS", "many")
    with pytest.raises(ValueError, match="whole number"):
        default_jobs()
    monkeypatch.delenv("HOLLOWPRINT_PLAN_JOBS")
    assert 1 <= default_jobs() <= 4


def test_toolpath_progress_rises_to_one(fanned, stages):
    reports = fanned[2]
    assert reports[0] == 0.0 and reports[-1] == 1.0 and len(reports) > 4
    assert all(0.0 <= f <= 1.0 for f in reports) and reports == sorted(reports)
    # the sequential path's bar: loops first, then the assembly, never backwards
    layers, materials = stages
    seen = []
    plan_toolpath(layers[:45], materials[:45], PlanParams(), progress=lambda f, m: seen.append(f))
    assert seen == sorted(seen) and seen[-1] == 1.0 and all(0.0 < f <= 1.0 for f in seen)


def test_assemble_rejects_a_wrong_number_of_layers(stages, sequential_loops):
    layers = stages[0]
    with pytest.raises(ValueError, match="layers of loops"):
        assemble_toolpath(layers, sequential_loops[:-1], PlanParams())


# --- (c) the chunk payload -----------------------------------------------------------------------

def _synthetic_loops() -> list[LayerLoops]:
    """An empty layer, a ring, a strip 5.75 beads wide (gap fill, per-point widths) and two parts."""
    mats = [Polygon(), box(0, 0, 8, 8).difference(box(2, 2, 6, 6)), box(0, 0, 10, 5.75 * W1),
            box(0, 0, 2, 2).union(box(3, 0, 4.1, 1.3))]
    return [offset_loops(m, W1) for m in mats]


def test_chunk_round_trip_is_exact():
    loops = _synthetic_loops()
    assert loops[0].loops == [] and any(ll.gap_loops for ll in loops)
    assert any(isinstance(w, np.ndarray) for ll in loops for w in ll.widths)
    back = decode_chunk(encode_chunk(loops))
    assert len(back) == len(loops)
    for i, (g, w) in enumerate(zip(back, loops)):
        assert_same_loops(g, w, f"layer {i}")
    assert decode_chunk(encode_chunk([])) == []
    assert tuple(f.name for f in fields(LayerLoops)) == LAYER_LOOPS_FIELDS     # the format carries every field


def test_compute_chunk_equals_offset_loops():
    mats = [box(0, 0, 10, 5.75 * W1), Polygon(), box(0, 0, 3, 3)]
    back = decode_chunk(compute_chunk(encode_materials(mats), W1))
    for i, (g, m) in enumerate(zip(back, mats)):
        assert_same_loops(g, offset_loops(m, W1), f"layer {i}")


def _npz(**arrays) -> bytes:
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    return buf.getvalue()


def _arrays(data: bytes) -> dict[str, np.ndarray]:
    with np.load(io.BytesIO(data), allow_pickle=False) as z:
        return {k: z[k] for k in z.files}


@lru_cache(maxsize=1)
def _malformed() -> dict[str, bytes]:
    good = encode_chunk(_synthetic_loops())
    a = _arrays(good)
    cases = {"empty": b"", "garbage": b"not a chunk at all", "zip magic": b"PK\x03\x04" + b"\x00" * 40,
             "npy": (lambda buf: (np.save(buf, np.arange(5)), buf.getvalue())[1])(io.BytesIO()),
             "pickled": _npz(**{**a, "points": np.array([object()], dtype=object)}),
             "wrong schema": _npz(**{**a, "schema": np.array("hollowprint.other/1")}),
             "missing points": _npz(**{k: v for k, v in a.items() if k != "points"}),
             "short offsets": _npz(**{**a, "point_offsets": a["point_offsets"][:-1]}),
             "falling offsets": _npz(**{**a, "layer_offsets": a["layer_offsets"][::-1]}),
             "3-d points": _npz(**{**a, "points": np.zeros((len(a["points"]), 3))}),
             "float32 points": _npz(**{**a, "points": a["points"].astype(np.float32)}),
             "nan points": _npz(**{**a, "points": np.full_like(a["points"], np.nan)}),
             "too many gap loops": _npz(**{**a, "gap_loops": a["gap_loops"] + 100}),
             "short widths": _npz(**{**a, "width_values": a["width_values"][:-1]})}
    for cut in (1, 30, len(good) // 3, len(good) // 2, len(good) - 22, len(good) - 1):
        cases[f"truncated at {cut}"] = good[:cut]
    # a flipped byte inside a member's data: the zip's CRC check
    at = good.find(a["points"].tobytes())
    assert at > 0
    flip = bytearray(good)
    flip[at + len(a["points"].tobytes()) // 2] ^= 0xFF
    cases["flipped byte"] = bytes(flip)
    return cases


@pytest.mark.parametrize("case", list(_malformed()))
def test_decode_chunk_rejects_malformed_payloads(case):
    with pytest.raises(ValueError, match="malformed layer-loops chunk"):
        decode_chunk(_malformed()[case])


def test_chunk_keys_are_documented():
    assert set(_arrays(encode_chunk(_synthetic_loops()))) == set(CHUNK_KEYS)
    assert str(_arrays(encode_chunk([]))["schema"]) == SCHEMA_CHUNK


def test_decode_materials_rejects_garbage():
    for blob in (b"garbage", b"HPM1", b"HPM1" + b"\x00" * 8 + b"xx", None):
        with pytest.raises(ValueError):
            decode_materials([blob])


# --- (d) layer ranges ----------------------------------------------------------------------------

@pytest.mark.parametrize("n", [0, 1, 6, 7, 8, 13, 14, 15, 204])
@pytest.mark.parametrize("chunk", [1, 7, 50, 1000])
def test_chunk_ranges_cover_every_layer_once(n, chunk):
    ranges = chunk_ranges(n, chunk)
    covered = [i for a, b in ranges for i in range(a, b)]
    assert covered == list(range(n))
    assert all(0 < b - a <= chunk for a, b in ranges)
    assert len(ranges) == -(-n // chunk)
    if 0 < n < chunk:
        assert ranges == [(0, n)]
    if n == 0:
        assert ranges == []


def test_chunk_ranges_reject_bad_sizes():
    with pytest.raises(ValueError):
        chunk_ranges(10, 0)
    with pytest.raises(ValueError):
        chunk_ranges(-1, 7)
    with pytest.raises(ValueError):
        chunked_mapper(0)


@pytest.mark.parametrize("n_threads", [1, 2])
def test_a_failing_gcode_is_reported_before_the_ur5_program_on_threads(column, tmp_path, monkeypatch, n_threads):
    """With -j N the G-code is written on a thread while the UR5 program is built; when both
    fail, the G-code's error is the one raised (as in one thread, where it comes first), and the
    report names it."""
    from planner import parallel, pipeline
    from planner.errors import PlanError
    from planner.ur5_program import PreflightFailed

    class GcodeBroke(PlanError):
        code = "gcode_test_failure"

    def bad_gcode(*a, **k):
        raise GcodeBroke("the A/C program cannot be written (test)")

    def bad_ur5(*a, **k):
        raise PreflightFailed("the UR5 program fails (test)")
    monkeypatch.setattr(pipeline, "write_gcode_atomic", bad_gcode)
    monkeypatch.setattr(pipeline, "build_ur5_program", bad_ur5)
    with parallel.threads(n_threads), pytest.raises(GcodeBroke):
        plan_file(column, tmp_path / "o", PlanParams())
    assert json.loads((tmp_path / "o" / "report.json").read_text())["error"]["code"] == "gcode_test_failure"


@pytest.mark.parametrize("n_threads", [1, 2])
def test_a_failing_toolpath_write_is_reported_before_the_programs_on_threads(column, tmp_path, monkeypatch,
                                                                             n_threads):
    """With -j N the toolpath artefact is compressed on a thread during the programs stage; when
    its write and the UR5 program both fail, the write's error is raised (it comes first in one
    thread), and no toolpath file is left behind or listed."""
    from planner import parallel, pipeline
    from planner.errors import PlanError
    from planner.ur5_program import PreflightFailed

    class WriteBroke(PlanError):
        code = "toolpath_write_test_failure"

    def bad_write(*a, **k):
        raise WriteBroke("the disk is full (test)")

    def bad_ur5(*a, **k):
        raise PreflightFailed("the UR5 program fails (test)")
    monkeypatch.setattr(pipeline, "write_toolpath", bad_write)
    monkeypatch.setattr(pipeline, "build_ur5_program", bad_ur5)
    with parallel.threads(n_threads), pytest.raises(WriteBroke):
        plan_file(column, tmp_path / "o", PlanParams())
    rep = json.loads((tmp_path / "o" / "report.json").read_text())
    assert rep["error"]["code"] == "toolpath_write_test_failure" and "toolpath" not in rep["files"]


@pytest.mark.parametrize("n_threads", [1, 2])
def test_a_failing_preview_is_reported_after_the_ur5_program_is_written(column, tmp_path, monkeypatch, n_threads):
    """The UR5 program is written, the previews rendered and the viewer data built side by side
    (-j N); a preview's failure is raised after the UR5 program's write, which is listed."""
    from planner import parallel, pipeline
    from planner.errors import PlanError

    class PreviewBroke(PlanError):
        code = "preview_test_failure"

    def bad_previews(*a, **k):
        raise PreviewBroke("no image (test)")
    monkeypatch.setattr(pipeline, "render_previews", bad_previews)
    with parallel.threads(n_threads), pytest.raises(PreviewBroke):
        plan_file(column, tmp_path / "o", PlanParams())
    rep = json.loads((tmp_path / "o" / "report.json").read_text())
    assert rep["error"]["code"] == "preview_test_failure"
    assert "ur5_program" in rep["files"] and (tmp_path / "o" / rep["files"]["ur5_program"]).exists()


def test_write_npz_is_np_load_readable_and_exact(tmp_path):
    """The .npz artefacts' writer (zlib level 1): np.load reads every array back exactly, with its
    dtype, and no entry needs pickles."""
    from planner.artefacts import write_npz
    rng = np.random.default_rng(3)
    arrays = {"pos": rng.normal(size=(5000, 3)), "kind": rng.integers(0, 5, 5000).astype(np.int8),
              "layer": np.arange(5000, dtype=np.int32), "header": np.array('{"schema": "x"}')}
    with open(tmp_path / "a.npz", "wb") as f:
        write_npz(f, **arrays)
    with np.load(tmp_path / "a.npz", allow_pickle=False) as z:
        assert sorted(z.files) == sorted(arrays)
        for k, v in arrays.items():
            assert z[k].dtype == v.dtype and np.array_equal(z[k], v)
    np.savez_compressed(tmp_path / "b.npz", **arrays)
    assert (tmp_path / "a.npz").stat().st_size < 1.2 * (tmp_path / "b.npz").stat().st_size


def test_background_runs_at_once_on_one_thread_and_apart_on_more():
    import threading

    from planner import parallel
    me = threading.get_ident()
    assert parallel.background(threading.get_ident).result() == me
    with pytest.raises(ZeroDivisionError):
        parallel.background(lambda: 1 / 0)                    # one thread: raised here
    with parallel.threads(2):
        assert parallel.background(threading.get_ident).result() != me
        assert isinstance(parallel.background(lambda: 1 / 0).exception(), ZeroDivisionError)


def test_previews_drawn_on_an_executor_are_removed_when_the_programs_fail(column, tmp_path, monkeypatch):
    """``preview_submit``: the previews are drawn on an executor while the programs are computed;
    when the UR5 program then fails, the images already drawn are waited for and removed (the
    failed plan's report lists none), and the programs' error is the one raised."""
    from concurrent.futures import ThreadPoolExecutor

    from planner import pipeline
    from planner.ur5_program import PreflightFailed
    drawn, real = [], pipeline.render_previews

    def recorded_previews(*a, **k):
        out = real(*a, **k)
        drawn.extend(out.values())
        return out

    def bad_ur5(*a, **k):
        raise PreflightFailed("the UR5 program fails (test)")
    monkeypatch.setattr(pipeline, "render_previews", recorded_previews)
    monkeypatch.setattr(pipeline, "build_ur5_program", bad_ur5)
    with ThreadPoolExecutor(1) as ex, pytest.raises(PreflightFailed):
        plan_file(column, tmp_path / "o", PlanParams(), preview_submit=ex.submit)
    rep = json.loads((tmp_path / "o" / "report.json").read_text())
    assert rep["error"]["code"] == PreflightFailed.code
    assert len(drawn) == 3 and not any(p.exists() for p in drawn)
    assert not list((tmp_path / "o").glob("preview_*")) and not any(k.startswith("preview") for k in rep["files"])
