from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("HOLLOWPRINT_SHARED", ROOT.parent / "shared"))
MESHES = SHARED / "meshes"
CHECKER = SHARED / "tools" / "check_plan.py"


def shared_mesh(name: str) -> Path:
    p = MESHES / name
    if not p.exists():
        if os.environ.get("CI"):
            pytest.fail(f"shared mesh {p} is missing in CI (the shared/ folder must sit beside the checkout)")
        pytest.skip(f"shared mesh {p} is not present (set HOLLOWPRINT_SHARED)")
    return p


@pytest.fixture(scope="session")
def plan_cache(tmp_path_factory):
    """Plan a mesh once per session: returns (mesh path, out dir)."""
    from planner.params import PlanParams
    from planner.pipeline import plan_file
    cache: dict = {}

    def get(mesh: Path, **params):
        key = (str(mesh), tuple(sorted(params.items())))
        if key not in cache:
            out = tmp_path_factory.mktemp(Path(mesh).stem)
            plan_file(mesh, out, PlanParams(**params))
            cache[key] = out
        return cache[key]
    return get


def run_checker(mesh: Path, layers: Path, support: bool = True) -> subprocess.CompletedProcess:
    args = [sys.executable, str(CHECKER), str(mesh), str(layers)] + (["--support"] if support else [])
    return subprocess.run(args, capture_output=True, text=True, timeout=300)


#: modules whose tests share an expensive module-scoped fixture (a running service, a plan):
#: under ``pytest -n 2 --dist loadgroup`` each runs on one worker, so the fixture is built once
#: (with plain ``--dist load`` every worker that gets one of its tests builds it again)
WHOLE_MODULES = {"test_agent_motion", "test_agent_sim", "test_agent_verify", "test_fanout", "test_gcode",
                 "test_machine_protocol", "test_plan_errors", "test_previews", "test_service_api",
                 "test_viewer_data", "test_viewer_js", "test_web_ui", "test_webhooks"}
#: modules that drive the fake UR controller on the fixed UR ports (an inter-process lock keeps
#: them apart): one group, one worker, so no worker idles waiting for the other's lock
FAKE_UR_MODULES = {"test_ur_driver", "test_agent_fake_ur"}


def pytest_collection_modifyitems(config, items):
    for item in items:
        mod = item.module.__name__.rsplit(".", 1)[-1]
        if mod in FAKE_UR_MODULES:
            item.add_marker(pytest.mark.xdist_group("fake_ur"))
        elif mod in WHOLE_MODULES:
            item.add_marker(pytest.mark.xdist_group(mod))
