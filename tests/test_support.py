"""Support only where nothing else works (spec §2c, issue 15 part 2) on a part built in code: a
spool, whose upper flange is a flat ceiling in every orientation. Every plan is checked by the
independent ``tools/check_plan.py --support``; G-code and UR5 program are read back by their own
readers."""
from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

from planner import errors
from planner.params import PlanParams
from planner.pipeline import plan_file
from planner.support import plan_support, verify_support
from planner.toolpath_io import load_toolpath
from planner.toolpath_model import Move
from planner.verify import verify_layers
from tests.conftest import checked_ok
from tests.gcode_reader import parse_gcode
from tests.meshgen import spool


def _spool():
    return spool(flange_r=5.0, core_r=2.5, flange_h=1.0, core_h=3.0, segments=32)


@pytest.fixture(scope="module")
def planned(tmp_path_factory):
    d = tmp_path_factory.mktemp("spool")
    p = d / "spool.stl"
    _spool().export(p)
    res = plan_file(p, d / "plan", PlanParams(orientation="flat"))
    return p, d / "plan", res


def test_a_part_no_direction_prints_gets_support_and_passes_the_checker(planned):
    mesh, out, res = planned
    checked_ok(mesh, out / "layers.json")
    sup = res.report["support"]
    assert sup["used"] and sup["mode"] == "minimal"
    assert sup["volume_mm3"] > 0 and 0 < sup["filament_share_pct"] < 60
    assert sup["verification"]["ok"] and sup["verification"]["held_patches"] == sup["patches"] >= 1
    # the ceiling is the upper flange's underside: the support stands on the lower flange, under it
    ov = sup["overhangs"][0]
    assert ov["centre"][2] == pytest.approx(4.0, abs=0.5) and ov["area_mm2"] > 40
    # the candidate kept says it needed support, and the support-free try before it was refused
    cands = res.report["orientation"]["candidates"]
    assert cands[0]["outcome"] == "refused" and cands[-1]["outcome"] == "kept" and cands[-1]["support"]


def test_layers_json_schema_2_carries_the_support_material(planned):
    mesh, out, res = planned
    doc = json.loads((out / "layers.json").read_text())
    assert doc["schema"] == "hollowprint.layers/2"
    assert doc["segments"][0]["parent"] is None and doc["segments"][0]["base"]["normal"] == [0.0, 0.0, 1.0]
    seg = trimesh.load(out / doc["segments"][0]["mesh"], force="mesh")
    assert seg.volume == pytest.approx(trimesh.load(mesh, force="mesh").volume, rel=1e-3)
    assert all(L["segment"] == 0 and "support_material" in L for L in doc["layers"])
    with_support = [L for L in doc["layers"] if L["support_material"]]
    assert with_support, "no layer carries support"
    # support lies on its layer's plane, outside the part's section
    import shapely.geometry as sg

    from planner.frames import plane_frame
    for L in with_support:
        o, n = np.asarray(L["origin"]), np.asarray(L["normal"])
        u, v = plane_frame(n)
        flat = lambda pts: [((np.asarray(q) - o) @ u, (np.asarray(q) - o) @ v) for q in pts]
        for poly in L["support_material"]:
            pts = np.asarray(poly["outer"])
            assert np.abs((pts - o) @ n).max() < 1e-5
        sup = sg.MultiPolygon([sg.Polygon(flat(p["outer"]), [flat(h) for h in p["holes"]]) for p in L["support_material"]])
        reg = sg.MultiPolygon([sg.Polygon(flat(p["outer"]), [flat(h) for h in p["holes"]]) for p in L["region"]])
        assert sup.buffer(0).intersection(reg.buffer(0)).area < 1e-3 * sup.area + 1e-4    # snapping only


def test_support_is_its_own_move_kind_in_toolpath_gcode_and_ur5_program(planned):
    mesh, out, res = planned
    tp = load_toolpath(next(out.glob("toolpath.*")))
    sup = tp.kind == Move.SUPPORT
    assert sup.any() and (tp.e[sup] > 0).all()
    assert tp.e[sup].sum() == pytest.approx(res.report["support"]["filament_mm"])
    text = (out / "program.gcode").read_text()
    assert "; support\n" in text and "; part\n" in text
    g = parse_gcode(out / "program.gcode")
    assert g.e.sum() == pytest.approx(tp.e.sum(), abs=1e-3)         # support filament is fed too
    from machine_agent.program import load_program
    prog = load_program(next(out.glob("ur5_program.*")))
    kinds = prog.header["kinds"]
    assert kinds[str(int(Move.SUPPORT))] == "support"
    assert (prog.rate[prog.kind == int(Move.SUPPORT)] > 0).any()
    assert (prog.e[prog.kind == int(Move.SUPPORT)] > 0).any()
    # the whole-arm check ran over every waypoint, support moves included
    assert res.report["programs"]["ur5"]["arm"]["checked_configurations"] >= int((prog.kind == int(Move.SUPPORT)).sum())


def test_support_none_refuses_and_names_the_patch(tmp_path):
    p = tmp_path / "spool.stl"
    _spool().export(p)
    with pytest.raises(errors.InfeasibleSequence) as e:
        plan_file(p, tmp_path / "o", PlanParams(orientation="flat", support="none"))
    assert "patch" in e.value.details and "support" in e.value.message
    report = json.loads((tmp_path / "o" / "report.json").read_text())
    assert report["ok"] is False and report["error"]["code"] == "sequence_infeasible"


def test_the_planners_support_check_catches_missing_support(planned):
    _, _, res = planned
    params = PlanParams(orientation="flat")
    check = verify_layers(res.intake.part, res.layers, params, support=True)
    patches, over_n, over_layer = check["_overhang"]
    sp = plan_support(res.intake.part, res.layers, patches, over_n, over_layer, params)
    assert verify_support(res.intake.part, res.layers, sp, patches, over_n, over_layer, params)["ok"]
    # without the support layer right under the ceiling the patch stands on nothing
    top = max(j for j, g in enumerate(sp.polygons) if not g.is_empty)
    from shapely.geometry import Polygon
    sp.polygons[top] = Polygon()
    with pytest.raises(errors.VerificationFailed, match="stands on support at only"):
        verify_support(res.intake.part, res.layers, sp, patches, over_n, over_layer, params)
    # and without the planner's support mode the same layers are an overhang
    with pytest.raises(errors.VerificationFailed, match="overhang patch"):
        verify_layers(res.intake.part, res.layers, params)


def test_a_support_free_plan_reports_no_support(tmp_path):
    p = tmp_path / "cyl.stl"
    trimesh.creation.cylinder(radius=3.0, height=2.0, sections=24).export(p)
    res = plan_file(p, tmp_path / "o", PlanParams())
    assert res.report["support"]["used"] is False and res.report["support"]["filament_share_pct"] == 0.0
    assert res.report["support"]["volume_mm3"] == 0.0
    assert json.loads((tmp_path / "o" / "layers.json").read_text())["schema"] == "hollowprint.layers/1"
    assert not (tmp_path / "o" / "segment_0.stl").exists()


def test_hatch_lines_stay_inside_pieces_a_rotation_makes_touch():
    """Two support pieces a rounding apart (from the corpus' three-legged node): rotated for the
    hatch, they overlapped, GEOS read the invalid shape inside out, and a line ran outside the
    support. Every hatch line must end inside the support, at every angle the layers use."""
    from pathlib import Path

    import shapely

    from planner.support import hatch
    g = shapely.from_wkb((Path(__file__).parent / "data" / "support_near_touching.wkb").read_bytes())
    for angle in (45.0, 135.0):
        for spacing in (0.4, 2.0):
            lines = hatch(g, spacing, angle, 0.2)
            assert lines
            ends = np.vstack(lines)
            assert shapely.distance(shapely.points(ends), g).max() < 1e-6
