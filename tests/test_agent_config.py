"""``hollowprint agent --config F [--check]``: the agent's one config file is validated at
start, and every bad field is named (with the section) before anything connects."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from machine_agent.config import AgentConfig, ConfigError

ROOT = Path(__file__).resolve().parents[1]
GOOD = """
[service]
url = "http://127.0.0.1:8000"
machine_id = "ur5-cell-1"
key = "hp_abc_def"
[robot]
host = "127.0.0.1"
driver = "sim"
[extruder]
driver = "sim"
"""


def _check(tmp_path, text: str) -> subprocess.CompletedProcess:
    cfg = tmp_path / "agent.toml"
    cfg.write_text(text)
    return subprocess.run([sys.executable, "-m", "service.cli", "agent", "--config", str(cfg), "--check"],
                          capture_output=True, text=True, timeout=120, cwd=ROOT)


def test_the_example_config_and_a_minimal_one_are_valid(tmp_path):
    cfg = AgentConfig.from_file(ROOT / "agent.example.toml")
    assert cfg.service.machine_id and cfg.robot.driver in ("ur_rtde", "sim")
    r = _check(tmp_path, GOOD)
    assert r.returncode == 0, r.stderr
    assert "configuration ok: machine ur5-cell-1" in r.stdout


def test_every_bad_field_is_named_and_the_agent_does_not_start(tmp_path):
    bad = GOOD.replace('driver = "sim"\n[extruder]', 'driver = "kuka"\n[extruder]') + """
[motion]
max_speed = -1.0
acceleration = 99.0
[agent]
renew_seconds = 0
surprise = 1
"""
    r = _check(tmp_path, bad)
    assert r.returncode == 2 and r.stdout == ""
    err = r.stderr
    for field in ("robot.driver", "motion.max_speed", "motion.acceleration", "agent.renew_seconds", "agent.surprise"):
        assert field in err, (field, err)


@pytest.mark.parametrize("text,match", [
    ("[service\nurl = 1", "not valid TOML"),
    ("[robot]\nhost = '127.0.0.1'\n", "service"),
])
def test_unreadable_or_incomplete_configs_are_refused(tmp_path, text, match):
    p = tmp_path / "a.toml"
    p.write_text(text)
    with pytest.raises(ConfigError, match=match):
        AgentConfig.from_file(p)
    with pytest.raises(ConfigError, match="cannot read"):
        AgentConfig.from_file(tmp_path / "missing.toml")
