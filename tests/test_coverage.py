"""Which parts get a plan (issue #14, spec §2): genus > 0, branched parts, tessellation noise and
the orientation search, on meshes built in code. Every plan is checked by the independent
``tools/check_plan.py`` (which applies the spec's two tolerances exactly)."""
from __future__ import annotations

import pytest
import trimesh

from planner import errors
from planner.params import PlanParams
from planner.pipeline import plan_file
from tests.conftest import checked_ok
from tests.meshgen import bent_column, fin_block, ledge_column, y_shape


def _plan(tmp_path, mesh: trimesh.Trimesh, name: str, **params):
    p = tmp_path / f"{name}.stl"
    mesh.export(p)
    res = plan_file(p, tmp_path / name, PlanParams(**params))
    summary = checked_ok(p, tmp_path / name / "layers.json")
    return res, summary


@pytest.mark.parametrize("name,mesh", [
    ("tube", trimesh.creation.annulus(r_min=3.0, r_max=5.0, height=15.0, sections=48)),
    ("ring", trimesh.creation.annulus(r_min=6.0, r_max=10.0, height=4.0, sections=64)),
])
def test_genus_one_parts_plan_with_planar_layers(tmp_path, name, mesh):
    res, summary = _plan(tmp_path, mesh, name)
    assert res.intake.report["genus"] == 1
    assert res.skeleton.guide == "volume" and "genus 1" in res.report["skeleton"]["guide_reason"]
    assert res.report["sequence"]["tilt_max_deg"] < 0.5
    assert res.report["genus"] == 1
    # t is the volume fraction below each plane: increasing, ending at 1
    ts = [L.t for L in res.layers]
    assert all(b > a for a, b in zip(ts, ts[1:])) and ts[-1] == pytest.approx(1.0, abs=1e-6)


def test_y_with_branches_leaning_30_degrees_is_one_sequence(tmp_path):
    res, summary = _plan(tmp_path, y_shape(30.0), "y30")
    assert summary["segments"] == 1
    assert res.report["sequence"]["tilt_max_deg"] < 0.5          # within α of the common direction: no tilt


def test_sliver_facets_and_a_tiny_ledge_are_noise(tmp_path):
    res, summary = _plan(tmp_path, ledge_column(0.02, slivers=True), "ledge")
    # the checker lets the same facets through as noise, and so does the planner's own verification
    assert summary["overhang_noise_facets"] > 0
    noise = res.report["verification"]["sequence"]["overhang_noise"]
    assert noise["facets"] > 0 and noise["feature_mm"] == pytest.approx(0.1)


def test_a_3mm_ledge_is_still_an_overhang(tmp_path):
    p = tmp_path / "ledge3.stl"
    ledge_column(3.0, slivers=False).export(p)
    # in the file's orientation (auto would stand it on its wide end, where it prints)
    with pytest.raises(errors.InfeasibleSequence) as e:
        plan_file(p, tmp_path / "o", PlanParams(rotation=[0, 0, 0], support="none"))
    d = e.value.details
    assert 9.0 < d["facet_centroid"][2] < 11.0
    assert "patch" in d and d["patch"]["extents"][0] > 2.0
    assert "support" in e.value.message and "segment" in e.value.message
    # the same column with noise-size tolerance turned off and the tiny ledge: refused too
    q = tmp_path / "tiny.stl"
    ledge_column(0.02, slivers=False).export(q)
    with pytest.raises(errors.InfeasibleSequence):
        plan_file(q, tmp_path / "o2", PlanParams(rotation=[0, 0, 0], overhang_feature=0.0, support="none"))


def test_orientation_auto_finds_the_base_that_plans(tmp_path):
    mesh = fin_block()
    p = tmp_path / "fin.stl"
    mesh.export(p)
    with pytest.raises(errors.InfeasibleSequence):
        plan_file(p, tmp_path / "flat", PlanParams(orientation="flat", support="none"))
    res, summary = _plan(tmp_path, mesh, "auto")
    cands = res.report["orientation"]["candidates"]
    kept = [c for c in cands if c["outcome"] == "kept"]
    assert len(kept) == 1 and kept[0]["overhang_area_mm2"] == 0.0
    assert res.report["sequence"]["tilt_max_deg"] < 0.5
    # the fin points up: the part stands 50 mm tall
    assert res.intake.part.bounds[1, 2] == pytest.approx(50.0, abs=1e-3)
    assert all("reason" in c for c in cands)


@pytest.mark.slow
def test_a_wide_bend_that_needs_early_tilt_plans(tmp_path):
    """r = 12 mm round a 25 mm bend leaning 60°: the ring normals turn ≈ 1.15° a layer while the
    thickness band allows ≈ 0.68° across the 24 mm section, so the layers have to start tilting
    well before the bend. The look-ahead's demand profile (the directions the facets above need,
    station by station) sets that lead at once; in the file's orientation (not laid down by
    orientation auto) it plans, checker ok."""
    mesh = bent_column(radius=12.0, lean_deg=60.0, bend_radius=25.0, straight=10.0, tail=8.0)
    res, summary = _plan(tmp_path, mesh, "wide", orientation="flat")
    assert summary["tilt_max_deg"] >= 14.0                     # the walls lean 60°: at least 15° - margin
    assert res.report["sequence"]["backtracks"] > 0             # the look-ahead had to act


def test_the_search_for_a_sequence_is_bounded(tmp_path, monkeypatch):
    """Re-plans and steering spend a budget of exact plane checks (a count, so the outcome does
    not depend on the machine); spent, the blocked layer is refused as it stands, saying so. The
    later orientation candidates get a twentieth of it each, so a refusal takes minutes at most."""
    from planner import pipeline, sequence
    assert pipeline.LATER_EFFORT < 1.0
    monkeypatch.setattr(sequence, "SEARCH_BUDGET", 60)
    mesh = bent_column(radius=12.0, lean_deg=60.0, bend_radius=25.0, straight=10.0, tail=8.0)
    p = tmp_path / "wide.stl"
    mesh.export(p)
    with pytest.raises(errors.InfeasibleSequence) as exc:
        plan_file(p, tmp_path / "out", PlanParams(orientation="flat", support="none"))
    assert exc.value.details["search_budget_spent"] is True and exc.value.details["plane_checks"] >= 60
    assert "spent its budget of 60 plane checks" in exc.value.message
