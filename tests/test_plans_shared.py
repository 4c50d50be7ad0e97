"""Plans of the shared meshes, checked by the independent routine in plan_checks.py."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from tests import plan_checks
from tests.conftest import CHECKER, run_checker, shared_mesh

pytestmark = pytest.mark.slow


def _assert_clean(res, top_tol):
    assert res["thickness"] == [], f"thickness violated at layers {res['thickness'][:10]}"
    assert res["overhang"] == [], f"overhang violated at layers {res['overhang'][:10]}"
    assert res["crossing"] == [], f"consecutive planes cross at layers {res['crossing'][:10]}"
    assert res["t_order"] == [], "t does not increase"
    assert res["above_last"] <= top_tol, f"part reaches {res['above_last']} mm above the last plane"


# s_column.stl's sweep flips its frame at z ≈ 22.1 and ≈ 47 mm, leaving thin slits whose ceilings face
# straight down; planes parallel to the greedy's would have to enter them, so its plan is steered
# (directions ≈ 1–2° off) across them. The independent checks must find no violation on any of these.
@pytest.mark.parametrize("name", ["bent_column.stl", "open_bent_column.stl", "s_column.stl"])
def test_column_plans_without_violation(plan_cache, name):
    mesh = shared_mesh(name)
    out = plan_cache(mesh)
    res = plan_checks.check(mesh, out / "layers.json")
    kmax = res["doc"]["params"]["layer_thickness_max"]
    _assert_clean(res, 0.5 * kmax)
    vol = plan_checks.capped_volume(res["mesh"])
    assert abs(res["volume_sum"] - vol) <= 0.005 * vol
    if CHECKER.exists():
        r = run_checker(mesh, out / "layers.json", support=True)
        assert r.returncode == 0, r.stdout + r.stderr


def test_bent_column_tilts_enough_and_vertical_plan_violates(plan_cache):
    mesh = shared_mesh("bent_column.stl")
    out = plan_cache(mesh)
    res = plan_checks.check(mesh, out / "layers.json")
    assert max(res["tilts"]) >= 14.0
    # the same number of planes, every normal +Z at the same heights: overhang violated
    doc = json.loads((out / "layers.json").read_text())
    flat = dict(doc)
    flat["layers"] = []
    z = 0.0
    kmax = doc["params"]["layer_thickness_max"]
    top = res["mesh"].bounds[1, 2]
    from planner.intake import intake_file
    from planner.section import section_polygons
    part = intake_file(str(mesh)).part
    i = 0
    while z < top:
        z = min(z + kmax, top - 1e-3)
        polys, loops = section_polygons(part, [0, 0, z], [0, 0, 1])
        flat["layers"].append({"index": i, "t": z / top, "origin": [0, 0, z], "normal": [0, 0, 1],
                               "region": [{"outer": lp.tolist(), "holes": []} for lp in loops], "volume": 0.0})
        i += 1
        if z >= top - 1e-3:
            break
    p = out / "flat_layers.json"
    p.write_text(json.dumps(flat))
    res_flat = plan_checks.check(mesh, p)
    assert res_flat["thickness"] == []
    assert len(res_flat["overhang"]) > 10, "a +Z-only plan of the bent column must violate the overhang rule"


def test_straight_cylinder_is_planar_at_max_thickness(plan_cache):
    mesh = shared_mesh("straight_cylinder.stl")
    out = plan_cache(mesh)
    res = plan_checks.check(mesh, out / "layers.json")
    _assert_clean(res, 0.5 * res["doc"]["params"]["layer_thickness_max"])
    kmax = res["doc"]["params"]["layer_thickness_max"]
    for L in res["doc"]["layers"]:
        n = np.asarray(L["normal"])
        assert math.degrees(math.acos(min(1.0, n[2]))) <= 0.5
    ks = res["k"]
    assert all(abs(kx - kmax) <= 1e-3 and abs(kn - kmax) <= 1e-3 for kn, kx in ks[:-1])
    vol = plan_checks.capped_volume(res["mesh"])
    assert abs(res["volume_sum"] - vol) <= 0.005 * vol


def test_layer_volumes_match_manifold3d(plan_cache):
    mesh = shared_mesh("bent_column.stl")
    out = plan_cache(mesh)
    res = plan_checks.check(mesh, out / "layers.json")
    layers = res["doc"]["layers"]
    for j in [1, 60, 140, 150, 170, len(layers) - 2]:
        A, B = layers[j - 1], layers[j]
        v = plan_checks.slab_volume_manifold(res["mesh"], (A["origin"], A["normal"]), (B["origin"], B["normal"]))
        assert abs(v - B["volume"]) <= 1e-3 * max(v, 1.0), (j, v, B["volume"])


def test_exact_volume_agrees_with_tetwild(plan_cache):
    pytest.importorskip("pytetwild")
    from planner.crosscheck import slab_volume_tetwild
    from planner.intake import intake_file
    mesh = shared_mesh("bent_column.stl")
    out = plan_cache(mesh)
    layers = json.loads((out / "layers.json").read_text())["layers"]
    part = intake_file(str(mesh)).part
    # a group of consecutive layers gives a slab thick enough for a coarse tetrahedralisation, and
    # one single tilted layer (its two planes not parallel); planar layers' slabs are checked
    # against manifold3d in test_layer_volumes_match_manifold3d
    for a, b in [(130, 150), (150, 151)]:
        A, B = layers[a], layers[b]
        tv = slab_volume_tetwild(part, (A["origin"], A["normal"]), (B["origin"], B["normal"]))
        ours = sum(L["volume"] for L in layers[a + 1: b + 1])
        assert abs(tv - ours) <= 0.01 * ours, (a, b, tv, ours)
