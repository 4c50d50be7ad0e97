"""Parts built in code that need orientation, tilt, segments or support (issue 15): a T (a bar on
a post), a mushroom whose cap leans to one side, an egg standing on a small flat base. Each is
planned standing as modelled (``rotation = [0, 0, 0]``, so orientation auto cannot lay it down)
and checked by the independent ``tools/check_plan.py --support``."""
from __future__ import annotations

import json

import numpy as np
import pytest

from planner.params import PlanParams
from planner.pipeline import plan_file
from tests.conftest import checked_ok
from tests.meshgen import egg, mushroom, tee

STANDING = PlanParams(rotation=[0.0, 0.0, 0.0])


def _plan(tmp_path, name, mesh, params=STANDING):
    p = tmp_path / f"{name}.stl"
    mesh.export(p)
    res = plan_file(p, tmp_path / name, params)
    summary = checked_ok(p, tmp_path / name / "layers.json")
    return res, summary


def test_a_mushroom_plans_without_support_by_tilting_early(tmp_path):
    res, summary = _plan(tmp_path, "mushroom", mushroom())
    rep = res.report
    assert not rep["support"]["used"] and rep["support"]["filament_share_pct"] == 0.0
    assert rep["segments"]["count"] == 1
    # the flare under the cap needs ≥ 10° of tilt towards +x; the layers turn at its narrow start
    # (a thin section can tilt fast), before it widens: within its first millimetre
    tilt = np.array([L["tilt_deg"] for L in rep["per_layer"]])
    assert tilt.max() >= 10.0
    stem_top = 12.0
    first_tilted = next(j for j, a in enumerate(tilt) if a > 1.0)
    assert res.layers[first_tilted].origin[2] < stem_top + 1.0
    reached = next(j for j, a in enumerate(tilt) if a >= 10.0)
    assert res.layers[reached].origin[2] < stem_top + 2.0
    assert res.layers[-1].normal[0] > 0.15          # towards the side the cap leans to


def test_an_egg_on_a_small_flat_base_gets_support_under_its_lower_band_only(tmp_path):
    res, summary = _plan(tmp_path, "egg", egg())
    sup = res.report["support"]
    assert sup["used"] and sup["volume_mm3"] > 0 and sup["patches"] >= 1
    # the support stands under the band just above the flat base, nowhere higher up
    layers = [j for j, L in enumerate(json.loads((tmp_path / "egg" / "layers.json").read_text())["layers"])
              if L.get("support_material")]
    assert layers and max(res.layers[j].origin[2] for j in layers) < 3.0
    for ov in sup["overhangs"]:
        assert ov["centre"][2] < 3.0
    # far below what a 3-axis slicer would add under a whole lower half, and the rest is support-free
    assert 0 < sup["filament_share_pct"] < 5.0


def test_a_t_plans(tmp_path):
    """A bar on a post: its underside either side of the post is a ceiling in every direction that
    prints the other side; it plans, support-free where a direction allows, with support under the
    ceilings otherwise."""
    res, summary = _plan(tmp_path, "tee", tee(post_r=2.0, post_h=6.0, bar=(14.0, 4.0, 2.0)))
    rep = res.report
    assert rep["sequence"]["layers"] > 10
    if rep["support"]["used"]:
        for ov in rep["support"]["overhangs"]:
            assert ov["centre"][2] == pytest.approx(6.0, abs=0.6)      # under the bar, nowhere else
    else:
        assert rep["segments"]["count"] > 1
