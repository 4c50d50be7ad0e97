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
def plan_cache(tmp_path_factory, worker_id):
    """Plan a mesh once per test run: returns the out dir.

    The key is the mesh and the *resolved* parameters (``hollow_mode="paper"`` and the default
    are one plan). Finished plans are shared between the xdist workers through marker files
    next to their base temp dirs; a worker that needs a plan another one is making waits for it
    (an ``flock`` per plan) instead of planning it again."""
    import fcntl
    import hashlib

    from planner.params import PlanParams
    from planner.pipeline import plan_file
    cache: dict = {}
    shared = tmp_path_factory.getbasetemp()
    shared = (shared.parent if worker_id != "master" else shared) / "plan_cache"
    shared.mkdir(parents=True, exist_ok=True)

    def get(mesh: Path, **params):
        resolved = PlanParams(**params).model_dump_json()
        key = hashlib.sha256(f"{Path(mesh).resolve()}|{resolved}".encode()).hexdigest()[:20]
        if key in cache:
            return cache[key]
        marker = shared / f"{key}.done"
        with open(shared / f"{key}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            try:
                out = Path(marker.read_text()) if marker.exists() else None
                if out is None or not (out / "report.json").exists():
                    out = tmp_path_factory.mktemp(Path(mesh).stem)
                    plan_file(mesh, out, PlanParams(**params))
                    tmp = shared / f".{key}.{worker_id}"
                    tmp.write_text(str(out))
                    tmp.replace(marker)
            finally:
                fcntl.flock(lock, fcntl.LOCK_UN)
        cache[key] = out
        return out
    return get


def run_checker(mesh: Path, layers: Path, support: bool = True) -> subprocess.CompletedProcess:
    args = [sys.executable, str(CHECKER), str(mesh), str(layers)] + (["--support"] if support else [])
    return subprocess.run(args, capture_output=True, text=True, timeout=300)


def checked_ok(mesh: Path, layers: Path) -> dict:
    """``tools/check_plan.py --support`` on a plan: asserts it is ok, returns its JSON summary."""
    import json
    chk = run_checker(mesh, layers)
    summary = json.loads(chk.stdout.strip().splitlines()[-1])
    assert chk.returncode == 0 and summary["ok"], summary
    return summary


#: modules whose tests share an expensive module-scoped fixture (a running service, a plan):
#: under ``pytest -n 3 --dist loadgroup`` each runs on one worker, so the fixture is built once
#: (with plain ``--dist load`` every worker that gets one of its tests builds it again)
WHOLE_MODULES = {"test_agent_motion", "test_agent_sim", "test_agent_verify", "test_chaos_regressions", "test_fanout",
                 "test_fuzz_regressions", "test_gcode", "test_machine_protocol", "test_plan_errors", "test_previews",
                 "test_segments", "test_service_api", "test_viewer_data", "test_viewer_js", "test_web_ui", "test_webhooks"}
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
