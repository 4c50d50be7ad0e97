"""The command line: plan with a parameter file, inspect, help texts."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from tests.meshgen import tapered_column

ROOT = Path(__file__).resolve().parents[1]


def _run(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "service.cli", *args], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


def test_plan_with_params_file_then_inspect(tmp_path):
    mesh = tmp_path / "c.stl"
    tapered_column(height=4.0).export(mesh)
    params = tmp_path / "p.json"
    params.write_text(json.dumps({"nozzle_diameter": 0.6, "overhang_angle": 40}))
    out = tmp_path / "out"
    r = _run("plan", str(mesh), "--out", str(out), "--params", str(params), "--param", "overhang_margin=1")
    assert r.returncode == 0, r.stderr
    assert "artefacts in" in r.stdout and str(out.resolve()) in r.stdout
    assert "[ sequence]" in r.stderr                      # progress per stage on stderr
    doc = json.loads((out / "layers.json").read_text())
    assert doc["schema"] == "hollowprint.layers/1"
    assert doc["params"]["nozzle_diameter"] == 0.6 and doc["params"]["overhang_margin"] == 1
    assert doc["params"]["layer_thickness_max"] == 0.54
    for name in ("intake", "skeleton", "report"):
        assert (out / f"{name}.json").exists()
    r = _run("inspect", str(out))
    assert r.returncode == 0 and "layers" in r.stdout and "check     ok" in r.stdout


def test_help_texts():
    for args in (["--help"], ["plan", "--help"], ["inspect", "--help"]):
        r = _run(*args)
        assert r.returncode == 0 and "usage" in r.stdout


def test_inspect_missing_folder(tmp_path):
    r = _run("inspect", str(tmp_path / "nothing"))
    assert r.returncode == 2 and "cannot read" in r.stderr and "Traceback" not in r.stderr


def test_unknown_parameter_names_the_field(tmp_path):
    r = _run("plan", "x.stl", "--out", str(tmp_path), "--param", "nozle_diameter=0.4")
    assert r.returncode == 2 and "nozle_diameter" in r.stderr
