"""viewer.bin (schema hollowprint.viewer/1): round trip of a real small plan, format invariants,
corrupt input, and the 1M-point scale."""
from __future__ import annotations

import json
import math
import struct
from pathlib import Path

import numpy as np
import pytest
import shapely
from service_util import tiny_column

from planner.params import PlanParams
from planner.pipeline import plan_file
from planner.toolpath_io import load_toolpath
from planner.toolpath_model import Move
from planner.viewer_data import (
    ARRAYS,
    MAGIC,
    OPTIONAL,
    SCHEMA_VIEWER,
    LayerOutline,
    ViewerDataError,
    build_viewer_data,
    dequantize,
    pack_viewer_data,
    read_viewer_data,
    rings_3d,
)


@pytest.fixture(scope="module")
def plan(tmp_path_factory):
    d = tmp_path_factory.mktemp("viewer_plan")
    res = plan_file(tiny_column(d / "t.stl"), d / "out", PlanParams(skeleton_samples=300))
    tp = load_toolpath(res.files["toolpath"])     # toolpath.json: positions rounded to 1e-6 mm
    buf = build_viewer_data(res.intake.part, res.layers, res.hollow, tp, {"filament_mm": float(tp.e.sum())})
    header, arrays = read_viewer_data(buf)
    return res, tp, buf, header, arrays


@pytest.fixture(scope="module")
def pipeline_file(plan):
    res = plan[0]
    buf = Path(res.files["viewer"]).read_bytes()
    return buf, *read_viewer_data(buf)


def _tol(header) -> float:
    return header["quant"]["scale"] / 2 + 1e-9


def _split_header(buf: bytes) -> tuple[dict, bytes]:
    (h,) = struct.unpack_from("<I", buf, 8)
    return json.loads(buf[12:12 + h]), buf[12 + h:]


def _with_header(buf: bytes, header: dict) -> bytes:
    """``buf`` with its header replaced, padded to the same length so the data section stays put."""
    (h,) = struct.unpack_from("<I", buf, 8)
    hj = json.dumps(header, separators=(",", ":")).encode()
    assert len(hj) <= h
    return buf[:12] + hj + b" " * (h - len(hj)) + buf[12 + h:]


# --------------------------------------------------------------------------- the real plan
def test_pipeline_writes_the_viewer_artefact(plan, pipeline_file):
    res, tp, _, _, _ = plan
    buf, header, a = pipeline_file
    assert Path(res.files["viewer"]).name == "viewer.bin"
    assert res.report["files"]["viewer"] == "viewer.bin"
    assert buf[:8] == MAGIC
    assert header["schema"] == SCHEMA_VIEWER and header["units"] == "mm" and header["frame"] == "plate"
    st = header["stats"]
    assert st["material_saved_pct"] == pytest.approx(100 * res.report["volumes"]["material_saved"])
    assert st["print_time_s"] == pytest.approx(res.report["time"]["estimated_print_s"])
    assert st["filament_mm"] == pytest.approx(res.report["material"]["filament_length_mm"])
    # built from the in-memory toolpath: equal to the reloaded one up to toolpath.json's rounding
    assert np.abs(dequantize(header, a["path_position"]) - tp.pos).max() <= _tol(header) + 1e-6
    np.testing.assert_array_equal(a["path_kind"], tp.kind)
    assert a["contour_position"].shape == plan[4]["contour_position"].shape


def test_alignment_and_array_table(plan):
    _, _, buf, header, arrays = plan
    (h,) = struct.unpack_from("<I", buf, 8)
    assert (12 + h) % 8 == 0
    assert set(header["arrays"]) == set(ARRAYS) - set(OPTIONAL) and set(arrays) == set(ARRAYS)
    assert all(len(arrays[k]) == 0 for k in OPTIONAL)                # no robot given: none drawn
    for name, e in header["arrays"].items():
        assert e["offset"] % 8 == 0 and (12 + h + e["offset"]) % 8 == 0
        assert e["length"] == arrays[name].nbytes and list(arrays[name].shape) == e["shape"]
        assert arrays[name].dtype == np.dtype(e["dtype"]).newbyteorder("<")


def test_paths_round_trip(plan):
    _, tp, _, header, a = plan
    assert header["counts"]["path_points"] == len(tp) > 0
    assert np.abs(dequantize(header, a["path_position"]) - tp.pos).max() <= _tol(header)
    np.testing.assert_array_equal(a["path_kind"], tp.kind)
    np.testing.assert_array_equal(a["path_layer"], tp.layer)
    ts = header["thickness_scale"]
    assert np.abs(a["path_thickness"] * ts - tp.thickness).max() <= ts / 2 + 1e-12
    lo, hi = np.array(header["bbox"])
    assert (tp.pos >= lo - 1e-9).all() and (tp.pos <= hi + 1e-9).all()


def test_layer_ranges_tile_the_paths_in_order(plan):
    res, tp, _, header, a = plan
    layers = header["layers"]
    assert [L["index"] for L in layers] == list(range(len(res.layers))) == list(range(header["counts"]["layers"]))
    cover = np.zeros(len(tp), int)
    at = 0
    for k, L in enumerate(layers):
        assert L["path_start"] == at <= L["path_end"]
        cover[L["path_start"]:L["path_end"]] += 1
        assert (a["path_layer"][L["path_start"]:L["path_end"]] == k).all()
        at = L["path_end"]
        src = res.layers[k]
        assert L["thickness"] == pytest.approx([src.k_min, src.k_max])
        assert np.linalg.norm(L["normal"]) == pytest.approx(1.0)
        assert L["tilt_deg"] == pytest.approx(math.degrees(math.acos(np.clip(src.normal[2], -1, 1))), abs=1e-9)
    assert at == len(tp) and (cover == 1).all()
    first = np.array([L["path_start"] for L in layers if L["path_end"] > L["path_start"]])
    assert (a["path_kind"][first] != Move.PRINT).all()          # every layer starts with a non-print move here


def test_contours_on_their_planes_and_hollows_present(plan):
    res, _, _, header, a = plan
    pos = dequantize(header, a["contour_position"])
    off, lay, kind = a["contour_offsets"], a["contour_layer"], a["contour_kind"]
    assert len(off) == header["counts"]["contours"] + 1 and off[0] == 0 and off[-1] == len(pos)
    bound = math.sqrt(3) * header["quant"]["scale"] / 2 + 1e-6    # per-axis error s/2, in any direction
    for k, L in enumerate(header["layers"]):
        js = range(L["contour_start"], L["contour_end"])
        assert all(lay[j] == k for j in js)
        o, n = np.array(L["origin"]), np.array(L["normal"])
        for j in js:
            loop = pos[off[j]:off[j + 1]]
            assert len(loop) >= 3 and not np.allclose(loop[0], loop[-1])
            assert np.abs((loop - o) @ n).max() < bound
        hl = res.hollow.layers[k]
        kinds = kind[list(js)]
        assert (kinds == 0).any()
        assert (kinds == 1).any() == (not hl.hollow.is_empty)
        polys = [p for p in shapely.get_parts(hl.hollow) if p.geom_type == "Polygon" and not p.is_empty]
        n_hollow_pts = sum(len(r.coords) - 1 for p in polys for r in [p.exterior, *p.interiors])
        assert sum(off[j + 1] - off[j] for j in js if kind[j] == 1) == n_hollow_pts
    hollowed = [k for k, h in enumerate(res.hollow.layers) if not h.solid]
    assert hollowed, "the tiny column should have hollow layers"
    assert all((kind[lay == k] == 1).any() for k in hollowed)


def test_mesh_round_trip(plan):
    res, _, _, header, a = plan
    part = res.intake.part
    assert header["counts"]["mesh_vertices"] == len(part.vertices)
    assert np.abs(dequantize(header, a["mesh_position"]) - part.vertices).max() <= _tol(header)
    np.testing.assert_array_equal(a["mesh_index"], part.faces[~part.virtual])


# --------------------------------------------------------------------------- synthetic inputs
def test_tilted_contours_lie_on_their_plane():
    n = np.array([0.3, -0.2, 0.9])
    n /= np.linalg.norm(n)
    o = np.array([5.0, -3.0, 12.0])
    square = shapely.Polygon([(-8, -8), (8, -8), (8, 8), (-8, 8)], [[(-4, -4), (-4, 4), (4, 4), (4, -4)]])
    hollow = shapely.Polygon([(-4, -4), (4, -4), (4, 4), (-4, 4)])
    lo = LayerOutline(o, n, (0.1, 0.3), region=rings_3d(square, o, n), hollow=rings_3d(hollow, o, n))
    assert [len(r) for r in lo.region] == [4, 4] and len(lo.hollow) == 1
    header, a = read_viewer_data(pack_viewer_data(np.zeros((0, 3)), np.zeros((0, 3), int), np.zeros((0, 3)),
                                                  [], [], [], [lo]))
    L = header["layers"][0]
    assert L["tilt_deg"] == pytest.approx(math.degrees(math.acos(n[2])))
    assert list(a["contour_kind"]) == [0, 0, 1] and L["contour_start"] == 0 and L["contour_end"] == 3
    pts = dequantize(header, a["contour_position"])
    assert np.abs((pts - o) @ n).max() < math.sqrt(3) * header["quant"]["scale"] / 2 + 1e-6
    assert np.abs(pts - np.concatenate(lo.region + lo.hollow)).max() <= _tol(header)


def test_empty_plan_round_trips():
    header, a = read_viewer_data(pack_viewer_data(np.zeros((0, 3)), np.zeros((0, 3), int), np.zeros((0, 3)),
                                                  [], [], [], []))
    assert all(v == 0 for v in header["counts"].values())
    assert a["path_position"].shape == (0, 3) and list(a["contour_offsets"]) == [0]


def test_bad_input_is_rejected_when_building():
    lo = [LayerOutline(np.zeros(3), np.array([0, 0, 1.0]), (0.1, 0.2))]
    none = (np.zeros((0, 3)), np.zeros((0, 3), int))
    with pytest.raises(ValueError, match="non-decreasing"):
        pack_viewer_data(*none, np.zeros((2, 3)), [0, 0], [1, 0], [0, 0], lo * 2)
    with pytest.raises(ValueError, match="at most 65535"):
        pack_viewer_data(*none, np.zeros((0, 3)), [], [], [], lo * 65536)
    with pytest.raises(ValueError, match="non-finite"):
        pack_viewer_data(*none, np.full((1, 3), np.nan), [0], [0], [0], lo)


def test_a_million_points_pack_fast_and_small():
    P, L = 1_000_000, 400
    rng = np.random.default_rng(1)
    pos = rng.uniform([-60, -60, 0], [60, 60, 150], (P, 3))
    lay = np.repeat(np.arange(L), P // L)
    kind = rng.integers(0, 5, P)
    th = rng.uniform(0.04, 0.36, P)
    layers = [LayerOutline(np.array([0, 0, 0.36 * k]), np.array([0, 0, 1.0]), (0.04, 0.36)) for k in range(L)]
    buf = pack_viewer_data(np.zeros((0, 3)), np.zeros((0, 3), int), pos, kind, lay, th, layers)
    header, a = read_viewer_data(buf)
    assert a["path_position"].nbytes / P == 6 < 7.5
    # the whole file: 6 (position) + 1 (kind) + 2 (layer) + 2 (thickness) bytes a point, plus a small header
    assert len(buf) / P < 11.1
    assert np.abs(dequantize(header, a["path_position"][::997]) - pos[::997]).max() <= _tol(header)


# --------------------------------------------------------------------------- corrupt input
@pytest.fixture(scope="module")
def small_buf(plan) -> bytes:
    return plan[2]


def test_bad_magic(small_buf):
    with pytest.raises(ViewerDataError, match="magic"):
        read_viewer_data(b"HPVIEW02" + small_buf[8:])


@pytest.mark.parametrize("cut", [0, 5, 11, 40, -1])
def test_truncated(small_buf, cut):
    with pytest.raises(ViewerDataError, match="truncated|past the end"):
        read_viewer_data(small_buf[:cut])


def test_offset_beyond_the_end(small_buf):
    header, data = _split_header(small_buf)
    header["arrays"]["contour_kind"]["offset"] = len(data) + (-len(data) % 8)
    with pytest.raises(ViewerDataError, match="past the end"):
        read_viewer_data(_with_header(small_buf, header))


def test_misaligned_offset_and_wrong_length(small_buf):
    header, _ = _split_header(small_buf)
    header["arrays"]["path_kind"]["offset"] += 1
    with pytest.raises(ViewerDataError, match="multiple of 8"):
        read_viewer_data(_with_header(small_buf, header))
    header, _ = _split_header(small_buf)
    header["arrays"]["path_layer"]["length"] += 2
    with pytest.raises(ViewerDataError, match="length"):
        read_viewer_data(_with_header(small_buf, header))


def test_wrong_schema_garbled_header_and_misaligned_section(small_buf):
    header, _ = _split_header(small_buf)
    header["schema"] = "hollowprint.viewer/0"
    with pytest.raises(ViewerDataError, match="schema"):
        read_viewer_data(_with_header(small_buf, header))
    (h,) = struct.unpack_from("<I", small_buf, 8)
    with pytest.raises(ViewerDataError, match="JSON"):
        read_viewer_data(small_buf[:12] + b"{" * h + small_buf[12 + h:])
    with pytest.raises(ViewerDataError, match="align"):
        read_viewer_data(small_buf[:8] + struct.pack("<I", h + 1) + small_buf[12:])
    header, _ = _split_header(small_buf)
    header["layers"][0]["path_end"] += 1
    with pytest.raises(ViewerDataError, match="range"):
        read_viewer_data(_with_header(small_buf, header))


def test_the_pipeline_file_carries_the_robot_at_every_waypoint(plan, pipeline_file):
    """Issue 19: viewer.bin holds the joints of every waypoint (small plans) with the DH table and
    the link capsules in their DH frames; FK of those joints (the planner's) puts the tool
    capsule's end nozzle_length above the waypoint along its nozzle axis, in the plate frame
    (from the toolpath, independently of the arm code)."""
    from planner import ur5
    tp = plan[1]
    _, header, arrays = pipeline_file
    arm = header["arm"]
    names = [link["name"] for link in arm["links"]]
    assert names[:8] == ["base", "shoulder", "upper arm", "elbow", "forearm", "wrist 1", "wrist 2", "wrist 3"]
    assert names[-1] == "tool"
    wp = arrays["arm_sample_waypoint"].astype(int)
    np.testing.assert_array_equal(wp, np.arange(len(tp)))            # every waypoint
    np.testing.assert_array_equal(arrays["arm_sample_layer"], tp.layer[wp])
    q = arm["q"]["offset"] + arrays["arm_q"].astype(float) * arm["q"]["scale"]
    F = ur5.fk_all(q)
    tool = arm["links"][-1]
    to_plate = np.asarray(arm["to_plate"]).reshape(4, 4)
    end = (to_plate @ F[:, tool["fb"]] @ np.append(tool["b"], 1.0))[:, :3]
    want = tp.pos[wp] + 56.0 * tp.axis[wp]
    assert np.abs(end - want).max() < 0.5                             # uint16 joints
    assert arm["dh"]["d"][0] == pytest.approx(89.159) and arm["table"]["normal"] == pytest.approx([0.0, 0.0, 1.0])
    assert np.allclose(to_plate[:3, 3], [0.0, 400.0, 0.0])
