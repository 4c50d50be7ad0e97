"""Bad parameters and machine settings give clear errors (never a crash or a traceback)."""
from __future__ import annotations

import json

import pytest

from planner.errors import ParameterError
from planner.machine_config import MachineConfig
from planner.params import PlanParams
from planner.pipeline import plan_file
from service.cli import main
from tests.meshgen import tapered_column


@pytest.fixture(scope="module")
def thin_column(tmp_path_factory):
    p = tmp_path_factory.mktemp("thin") / "thin.stl"
    tapered_column(height=8, r0=0.7, r1=0.7, segments=24).export(p)
    return p


def test_nozzle_larger_than_the_thinnest_section(thin_column, tmp_path):
    with pytest.raises(ParameterError) as exc:
        plan_file(thin_column, tmp_path / "out", PlanParams(nozzle_diameter=2.0))
    assert exc.value.code == "nozzle_too_large"
    assert "nozzle_diameter 2 mm is too large" in exc.value.message
    # the failure is recorded in report.json as well
    rep = json.loads((tmp_path / "out" / "report.json").read_text())
    assert rep["ok"] is False and rep["error"]["code"] == "nozzle_too_large"


def test_cli_reports_nozzle_error_with_exit_2(thin_column, tmp_path, capsys):
    rc = main(["plan", str(thin_column), "--out", str(tmp_path / "o"), "-q", "--param", "nozzle_diameter=2"])
    assert rc == 2
    err = capsys.readouterr().err
    assert "nozzle_too_large" in err and "Traceback" not in err
    assert main(["inspect", str(tmp_path / "o")]) == 1
    assert "FAILED" in capsys.readouterr().out


def test_thin_column_with_a_fine_nozzle_plans(thin_column, tmp_path):
    res = plan_file(thin_column, tmp_path / "out", PlanParams(shell_thickness=0.4))
    assert res.report["ok"] and res.report["volumes"]["printed"] > 0


@pytest.mark.parametrize("cfg, field", [
    ({"ur5": {"mount": "ceiling"}}, "ur5.mount"),
    ({"nozzle": {"cone_half_angle": 95}}, "nozzle.cone_half_angle"),
    ({"nozzle": {"cone_height": 50, "cylinder_radius": 5}}, "nozzle"),
    ({"ac": {"a_limits": [10, -10]}}, "ac"),
    ({"programs": ["gcode", "fanuc"]}, "programs"),
    ({"unknown": 1}, "unknown"),
])
def test_bad_machine_config_is_named(cfg, field, tmp_path):
    path = tmp_path / "m.json"
    path.write_text(json.dumps(cfg))
    with pytest.raises(ParameterError) as exc:
        MachineConfig.from_file(path)
    assert field in exc.value.message


def test_unreadable_machine_file(tmp_path):
    p = tmp_path / "m.json"
    p.write_text("{not json")
    with pytest.raises(ParameterError, match="cannot read machine configuration"):
        MachineConfig.from_file(p)
    p.write_text("[1, 2]")
    with pytest.raises(ParameterError, match="JSON object"):
        MachineConfig.from_file(p)
