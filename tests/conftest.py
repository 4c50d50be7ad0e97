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
