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


def test_inspect_into_a_closed_pipe_stops_quietly(tmp_path):
    """``hollowprint inspect DIR | head -1``: no BrokenPipeError traceback (issue 17 item 9)."""
    import subprocess
    import sys as _sys
    d = tmp_path / "plan"
    d.mkdir()
    (d / "report.json").write_text(json.dumps({"ok": False, "error": {"code": "x", "message": "y"},
                                               "timings": {f"stage{i}": {"seconds": 1.0} for i in range(5000)}}))
    p = subprocess.Popen([_sys.executable, "-m", "service.cli", "inspect", str(d)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, cwd=Path(__file__).resolve().parents[1])
    p.stdout.readline()
    p.stdout.close()                         # the reader goes away after one line
    err = p.stderr.read().decode()
    p.wait(timeout=60)
    assert "Traceback" not in err and "BrokenPipeError" not in err, err
