"""Sequences on meshes built in code: tapered, tilted and bent columns, an infeasible lean."""
from __future__ import annotations

import math

import numpy as np
import pytest

from planner import errors
from planner.artefacts import layers_doc, write_json
from planner.intake import intake_file
from planner.params import PlanParams
from planner.pipeline import _orient_and_sequence, plan_file
from tests import plan_checks
from tests.meshgen import bent_centreline, leaning_from_base, straight_centreline, sweep, tapered_column


def _plan(tmp_path, mesh, **params):
    """The layer sequence of a mesh (orientation, skeleton, sequence: the stages these tests are
    about) written as ``layers.json``, solid (M = R): the later stages are planned by the tests of
    whole plans, here they would only cost time."""
    p = tmp_path / "m.stl"
    mesh.export(p)
    out = tmp_path / "out"
    out.mkdir()
    prm = PlanParams(**params)
    it, _, seq = _orient_and_sequence(intake_file(str(p), prm), prm, lambda name: 0.0,
                                      lambda *a, **k: None, lambda *a: None, {})
    assert seq.stats.get("segment_plan") is None, "one sequence expected"
    write_json(out / "layers.json", layers_doc(it, prm, seq.layers))
    return p, out


def _clean(res):
    kmax = res["doc"]["params"]["layer_thickness_max"]
    assert res["thickness"] == [] and res["overhang"] == [] and res["crossing"] == [] and res["t_order"] == []
    assert res["above_last"] <= 0.5 * kmax
    assert abs(res["volume_sum"] - res["mesh"].volume) <= 0.005 * res["mesh"].volume


def test_tapered_column_is_planar(tmp_path):
    p, out = _plan(tmp_path, tapered_column(height=12.0))
    res = plan_checks.check(p, out / "layers.json")
    _clean(res)
    assert max(res["tilts"]) < 0.5


def test_tilted_column_within_alpha_needs_no_tilt(tmp_path):
    mesh = sweep(straight_centreline(12.0, tilt_deg=0.0), 5.0, 40)
    # shear it by 30°: walls lean 30°, inside the 45° limit
    v = mesh.vertices.copy()
    v[:, 0] += np.tan(np.radians(30)) * v[:, 2]
    mesh.vertices = v
    p, out = _plan(tmp_path, mesh)
    res = plan_checks.check(p, out / "layers.json")
    _clean(res)
    assert max(res["tilts"]) < 0.5


@pytest.mark.slow
def test_bent_column_tilts_with_margin(tmp_path):
    mesh = sweep(bent_centreline(straight=8, bend_radius=40, lean_deg=55, tail=6), 5.0, 40)
    p, out = _plan(tmp_path, mesh, overhang_margin=2.0)
    res = plan_checks.check(p, out / "layers.json")
    _clean(res)
    assert max(res["tilts"]) >= 55 - 45 + 2 - 0.5
    # the margin is honoured: every deposited facet keeps 2° clear of alpha
    assert res["worst_dot"] >= -math.sin(math.radians(43)) - 1e-6


def test_column_leaning_from_its_base_is_rejected_with_reason(tmp_path):
    p = tmp_path / "lean.stl"
    leaning_from_base(height=8.0, tilt_deg=60).export(p)
    with pytest.raises(errors.InfeasibleSequence) as e:
        plan_file(p, tmp_path / "o", PlanParams(support="none"))
    assert e.value.details["layer"] <= 1
    assert "tilt" in e.value.message and "per layer" in e.value.message


def test_parameters_change_the_plan(tmp_path):
    mesh = tapered_column(height=6.0)
    p = tmp_path / "c.stl"
    mesh.export(p)
    a = plan_file(p, tmp_path / "a", PlanParams())
    b = plan_file(p, tmp_path / "b", PlanParams(nozzle_diameter=0.6))
    assert len(b.layers) < len(a.layers)
    assert max(L.k_max for L in b.layers) <= 0.54 + 1e-9


@pytest.mark.slow
def test_hook_that_turns_faster_than_the_plain_greedy_follows(tmp_path):
    # bend radius 20 mm to an 80° lean: the plain greedy falls behind the turn (fallback scans and
    # re-planning with anticipation carry it)
    mesh = sweep(bent_centreline(straight=10, bend_radius=20, lean_deg=80, tail=10), 5.0, 40)
    p, out = _plan(tmp_path, mesh)
    res = plan_checks.check(p, out / "layers.json")
    _clean(res)
    assert max(res["tilts"]) >= 80 - 45 - 0.5


def test_plan_is_deterministic(tmp_path):
    mesh = tapered_column(height=5.0)
    p = tmp_path / "c.stl"
    mesh.export(p)
    plan_file(p, tmp_path / "a", PlanParams())
    plan_file(p, tmp_path / "b", PlanParams())
    assert (tmp_path / "a" / "layers.json").read_bytes() == (tmp_path / "b" / "layers.json").read_bytes()


@pytest.mark.slow
def test_s_curve_tilts_both_ways(tmp_path):
    # an S whose lean reaches 51° one way and then the other: the direction must swing back
    z = np.arange(0.0, 80.0 + 1e-9, 0.4)
    x = 16.0 * np.sin(np.pi * z / 40.0) ** 2 * np.where(z < 40.0, 1.0, -1.0)
    mesh = sweep(np.column_stack([x, np.zeros_like(z), z]), 4.0, 40)
    p, out = _plan(tmp_path, mesh)
    res = plan_checks.check(p, out / "layers.json")
    _clean(res)
    doc = res["doc"]["layers"]
    nx = [L["normal"][0] for L in doc]
    assert max(nx) > 0.05 and min(nx) < -0.05, "the build direction must lean to both sides"
