"""Segments (spec §2b, issue 15 part 1) on parts built in code: a Y whose branches lean ±60°
(no single direction serves both) is printed as a trunk and two branch pieces. Every plan is
checked by the independent ``tools/check_plan.py --support``, which checks each segment on its
own sub-mesh from its base, that the base lies on a layer printed before it and that the
segments add up to the part; the toolpath and the UR5 program are read back."""
from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

from planner import errors
from planner.intake import intake_file
from planner.machine_config import MachineConfig
from planner.params import PlanParams
from planner.pipeline import plan_file
from planner.segments import assemble, interleave, own_frame, plan_segments, verify_segments
from planner.toolpath import plan_toolpath
from planner.toolpath_io import load_toolpath
from planner.toolpath_model import Move
from planner.ur5_program import build_ur5_program, nozzle_preflight
from tests.conftest import checked_ok
from tests.meshgen import y_shape


@pytest.fixture(scope="module")
def y60(tmp_path_factory):
    d = tmp_path_factory.mktemp("y60")
    p = d / "y60.stl"
    y_shape(60.0).export(p)
    res = plan_file(p, d / "plan", PlanParams())
    return p, d / "plan", res


def test_a_y_at_60_degrees_plans_as_three_segments_and_passes_the_checker(y60):
    mesh, out, res = y60
    summary = checked_ok(mesh, out / "layers.json")
    assert summary["segments"] == 3 and summary["violations"]["segment_base"] == 0
    seg = res.report["segments"]
    assert seg["count"] == 3
    trunk, left, right = seg["list"]
    assert trunk["parent"] is None and left["parent"] == 0 and right["parent"] == 0
    # the branches start on a layer of the trunk, below the fork
    assert left["base"] == right["base"] and 0 < left["base"]["origin"][2] < 19.0
    # support-free: no support anywhere, the branches tilt towards their lean
    assert not res.report["support"]["used"] and res.report["support"]["filament_share_pct"] == 0.0
    assert 10.0 < res.report["sequence"]["tilt_max_deg"] < 45.0
    kept = res.report["orientation"]["candidates"][-1]
    assert kept["outcome"] == "kept" and kept["segments"] and kept["segment_count"] == 3


def test_layers_json_2_lists_the_segments_in_print_order(y60):
    mesh, out, res = y60
    doc = json.loads((out / "layers.json").read_text())
    assert doc["schema"] == "hollowprint.layers/2"
    segs = doc["segments"]
    assert [s["index"] for s in segs] == [0, 1, 2]
    vol = 0.0
    for s in segs:
        sub = trimesh.load(out / s["mesh"], force="mesh")
        assert sub.is_watertight
        vol += sub.volume
        mine = [L for L in doc["layers"] if L["segment"] == s["index"]]
        assert len(mine) == s["layer_count"] > 0
        # the part lies above its base plane, and each of its layers is printed after its parent's
        bo, bn = np.asarray(s["base"]["origin"]), np.asarray(s["base"]["normal"])
        assert ((sub.vertices - bo) @ bn).min() > -1e-6
        if s["parent"] is not None:
            first = min(L["index"] for L in mine)
            assert all(L["index"] < first for L in doc["layers"] if L["segment"] == s["parent"])
    part = trimesh.load(mesh, force="mesh")
    assert vol == pytest.approx(part.volume, rel=5e-3)
    assert [L["index"] for L in doc["layers"]] == list(range(len(doc["layers"])))


def test_the_branches_rise_together_and_the_toolpath_changes_segment_over_the_top(y60):
    mesh, out, res = y60
    doc = json.loads((out / "layers.json").read_text())
    seg = [L["segment"] for L in doc["layers"]]
    # the two branch pieces share a wall: their layers alternate instead of one piece after the other
    after = seg[seg.index(1):]
    assert after.count(1) > 20 and after.count(2) > 20
    assert sum(a != b for a, b in zip(after, after[1:])) > 40
    tp = load_toolpath(next(out.glob("toolpath.*")))
    assert res.report["toolpath"]["segment_changes"] > 40
    rot = np.flatnonzero(tp.kind == Move.ROTATE)
    layer_seg = np.asarray(seg)
    change = rot[layer_seg[tp.layer[rot - 1]] != layer_seg[tp.layer[rot]]]
    assert len(change)
    for r in change:
        # the rotation happens above everything printed so far, by the clearance
        printed = [np.asarray(p["outer"])[:, 2].max() for L in doc["layers"][:int(tp.layer[r - 1]) + 1]
                   for p in L["region"]]
        assert tp.pos[r - 1, 2] >= max(printed) + res.report["toolpath"]["clearance"] - 1e-6
        assert tp.pos[r, 2] >= max(printed) + res.report["toolpath"]["clearance"] - 1e-6
    # the first layer of a piece is laid on its base: its thickness is measured from the trunk's top
    k = tp.thickness[(tp.kind == Move.PRINT) & np.isin(tp.layer, [seg.index(1), seg.index(2)])]
    assert k.min() >= PlanParams().k_min - 1e-6 and k.max() <= PlanParams().k_max + 1e-6
    assert res.report["programs"]["ur5"]["collision"]["ok"]


def test_the_preflight_refuses_a_segment_order_in_which_the_nozzle_hits_an_earlier_segment(y60):
    """Printed one after the other, the second branch piece's nozzle runs along the first one's
    wall: the UR5 preflight names the layer, the place and the segment it would hit."""
    mesh, out, res = y60
    params = PlanParams()
    it = intake_file(str(mesh), params)
    sp = plan_segments(it.part, params)
    assert len(sp.segments) == 3
    sp.order = [(s.index, m) for s in sp.segments for m in range(len(s.layers))]    # no interleaving
    asm = assemble(sp, it.part, params, verify_segments(sp, params))
    tp = plan_toolpath(asm.layers, [h.material for h in asm.hollow.layers], params)
    groups = [(s.mesh, np.asarray(d["layers"])) for s, d in zip(sp.segments, asm.docs)]
    # the nozzle check alone (what the A/C G-code runs): the nozzle's cone touches the first piece
    with pytest.raises(errors.PlanError) as ec:
        nozzle_preflight(tp, asm.layers, it.part, MachineConfig().nozzle, segments=groups)
    dc = ec.value.details
    assert dc["reason"] == "collision_part" and dc["segment"] == 2 and dc["hit_segment"] == 1
    assert dc["layer"] in asm.docs[2]["layers"] and len(dc["point"]) == 3
    assert "segment 1 printed before segment 2" in ec.value.message
    # interleaved (the planner's order, the fixture's plan) the same pieces pass it: its toolpath and
    # segment meshes read back from the plan's files
    doc = json.loads((out / "layers.json").read_text())
    tp_ok = load_toolpath(next(out.glob("toolpath.*")))
    seg_of = np.asarray([L["segment"] for L in doc["layers"]])
    ok_groups = [(trimesh.load(out / d["mesh"], force="mesh"), np.flatnonzero(seg_of == d["index"]))
                 for d in doc["segments"]]
    assert nozzle_preflight(tp_ok, res.layers, it.part, MachineConfig().nozzle, segments=ok_groups)["ok"]
    with pytest.raises(errors.PlanError) as ei:
        build_ur5_program(tp, asm.layers, it.part, MachineConfig(), segments=groups)
    d = ei.value.details
    assert ei.value.code == "preflight_failed"
    # in the second branch piece, at a named place beside the first one
    assert d["layer"] in asm.docs[2]["layers"] and d["segment"] == 2 and len(d["point"]) == 3
    assert abs(d["point"][0]) < 3.0 and "segment 2" in ei.value.message
    if d.get("reason") == "collision_part":
        assert d["hit_segment"] == 1 and "segment 1 printed before segment 2" in ei.value.message
    else:                                   # the whole-arm check: the tool against the printed part
        assert "printed part" in d["obstacle"]


def test_own_frame_puts_the_base_on_the_plate():
    n = np.array([0.3, -0.2, 0.9])
    n /= np.linalg.norm(n)
    o = np.array([1.0, 2.0, 3.0])
    M = own_frame(o, n)
    assert M[:3, :3] @ n == pytest.approx([0, 0, 1], abs=1e-12)
    assert M[:3, :3] @ o + M[:3, 3] == pytest.approx([0, 0, 0], abs=1e-12)
    assert np.linalg.det(M[:3, :3]) == pytest.approx(1.0)


def test_interleave_prints_the_lowest_piece_at_the_wall_first():
    """Two pieces beside a wall x = 0, their layers at different heights: the merge is by height."""
    from planner.section import PolygonWithHoles
    from planner.sequence import Layer

    def rec(zs, x0):
        layers = [Layer(index=k, t=k, origin=np.array([0.0, 0.0, z]), normal=np.array([0.0, 0.0, 1.0]), k_min=0.1,
                        k_max=0.1, volume=1.0, polygons=[PolygonWithHoles(np.array([[x0, -1], [x0 + 1, -1],
                                                                                     [x0 + 1, 1], [x0, 1.0]]), [])])
                  for k, z in enumerate(zs)]
        return {"layers": layers, "M": np.eye(4)}
    a, b = rec([0.2, 0.5, 0.6], -1.0), rec([0.3, 0.4, 0.9], 0.0)
    out = interleave([[(a, m) for m in range(3)], [(b, m) for m in range(3)]], np.zeros(3),
                     np.array([0.0, 0.0, 1.0]), (np.array([1.0, 0.0, 0.0]), 0.0))
    assert [(r is a, m) for r, m in out] == [(True, 0), (False, 0), (False, 1), (True, 1), (True, 2), (False, 2)]
    # without a shared wall the pieces are printed one after the other
    seq = interleave([[(a, m) for m in range(3)], [(b, m) for m in range(3)]], np.zeros(3),
                     np.array([0.0, 0.0, 1.0]), None)
    assert [r is a for r, m in seq] == [True] * 3 + [False] * 3


def test_inspect_lists_the_segments(y60):
    import subprocess
    import sys
    mesh, out, res = y60
    r = subprocess.run([sys.executable, "-m", "service.cli", "inspect", str(out)], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    lines = [ln for ln in r.stdout.splitlines() if ln.strip().startswith("segment")]
    assert len(lines) == 3 and "on the plate" in lines[0] and "on segment 0" in lines[1] and "segment_2.stl" in lines[2]
