"""Issue 17 items 1 and 2: uploads are checked in recycled child processes under a memory cap,
and at most ``intake_queue`` of them hold a request thread, so machine and status requests are
answered whatever submitters upload. The tests count work (children started, recycled, refused
requests), never wall time."""
from __future__ import annotations

import io
import os

import pytest
import trimesh
from fastapi.testclient import TestClient
from service_util import FAST_PARAMS, tiny_column

from service.app import create_app
from service.auth import create_key
from service.intake_pool import intake_pool
from service.settings import Settings
from worker.celery_app import make_celery


def _app(tmp_path, **over):
    # a config of its own gives each test a pool of its own (pools are shared per config)
    settings = Settings(data_dir=tmp_path, intake_max_tasks=over.pop("intake_max_tasks", 1000 + len(str(tmp_path))),
                        **over)
    return settings, create_app(settings, celery_app=make_celery(settings))


def _submit(client, key, data, name="tiny.stl"):
    return client.post("/v1/jobs", files={"file": (name, data, "application/octet-stream")},
                       data={"params": FAST_PARAMS}, headers={"Authorization": f"Bearer {key}"})


def _sphere_stl(subdivisions: int) -> bytes:
    m = trimesh.creation.icosphere(subdivisions=subdivisions, radius=30)
    m.apply_translation([40, 40, 30])
    b = io.BytesIO()
    m.export(b, file_type="stl")
    return b.getvalue()


def test_the_upload_is_checked_in_a_child_process_that_is_kept(tmp_path):
    settings, app = _app(tmp_path, intake_processes=1, intake_max_tasks=991)
    mesh = tiny_column(tmp_path / "t.stl").read_bytes()
    with TestClient(app) as c:
        key = create_key(settings.database_url, "s", "submitter")[0]
        assert _submit(c, key, mesh).status_code == 201
        assert _submit(c, key, mesh).status_code == 201
        pool = intake_pool(settings)
        assert (pool.started, pool.recycled) == (1, 0), pool.peaks_mb       # one child served both
        (child,) = pool._idle
        assert child.alive() and child.pid != os.getpid()
        bad = _submit(c, key, b"solid x\nendsolid x\n", name="x.stl")
        assert bad.status_code == 422 and bad.json()["error"]["code"] == "mesh_empty"   # the same codes as in-process


def test_a_child_that_grew_is_replaced_after_its_answer(tmp_path):
    settings, app = _app(tmp_path, intake_processes=1, intake_recycle_mb=1, intake_max_tasks=992)
    mesh = tiny_column(tmp_path / "t.stl").read_bytes()
    with TestClient(app) as c:
        key = create_key(settings.database_url, "s", "submitter")[0]
        for _ in range(2):
            assert _submit(c, key, mesh).status_code == 201
        pool = intake_pool(settings)
        assert pool.started == 2 and pool.recycled == 2 and not pool._idle


def test_a_mesh_over_the_memory_cap_is_refused_and_the_next_upload_is_served(tmp_path):
    """A 327k-face sphere needs far more than 600 MiB of address space to check: 422
    mesh_too_large, not a dead API; the next small upload gets a fresh child."""
    settings, app = _app(tmp_path, intake_processes=1, intake_memory_mb=600, intake_max_tasks=993)
    with TestClient(app) as c:
        key = create_key(settings.database_url, "s", "submitter")[0]
        r = _submit(c, key, _sphere_stl(7), name="sphere.stl")
        assert r.status_code == 422, r.text
        assert r.json()["error"]["code"] == "mesh_too_large"
        pool = intake_pool(settings)
        assert pool.recycled == 1 and not pool._idle             # the child that ran out is gone
        assert _submit(c, key, tiny_column(tmp_path / "t.stl").read_bytes()).status_code == 201
        assert pool.started == 2


def test_uploads_beyond_the_queue_get_503_while_machines_are_still_answered(tmp_path):
    settings, app = _app(tmp_path, intake_processes=1, intake_queue=2, intake_max_tasks=994)
    mesh = tiny_column(tmp_path / "t.stl").read_bytes()
    pool = intake_pool(settings)
    with TestClient(app) as c:
        sub = create_key(settings.database_url, "s", "submitter")[0]
        mach = create_key(settings.database_url, "m", "machine", machine_id="cell-1", pools=["default"])[0]
        with pool.admitted(), pool.admitted():                   # two uploads in flight
            r = _submit(c, sub, mesh)
            assert r.status_code == 503 and r.json()["error"]["code"] == "intake_busy"
            assert int(r.headers["Retry-After"]) >= 1
            auth = {"Authorization": f"Bearer {mach}"}
            assert c.post("/v1/machines", json={"machine_id": "cell-1", "pool": "default"}, headers=auth).status_code < 300
            hb = c.post("/v1/machines/cell-1/heartbeat", json={"state": "idle"}, headers=auth)
            assert hb.status_code < 300, hb.text                 # the machine route has its own threads
            assert c.get("/v1/jobs", headers={"Authorization": f"Bearer {sub}"}).status_code == 200
        assert pool.started == 0                                 # the refused upload was never parsed
        assert _submit(c, sub, mesh).status_code == 201


def test_a_check_over_the_time_limit_is_refused_and_its_child_killed(tmp_path):
    settings, app = _app(tmp_path, intake_processes=1, intake_timeout=0.05, intake_max_tasks=995)
    with TestClient(app) as c:
        key = create_key(settings.database_url, "s", "submitter")[0]
        r = _submit(c, key, tiny_column(tmp_path / "t.stl").read_bytes())   # a spawned child needs > 50 ms to start
        assert r.status_code == 422 and r.json()["error"]["code"] == "mesh_intake_timeout"
        pool = intake_pool(settings)
        assert pool.started == 1 and not pool._idle


def test_the_queue_must_leave_threads_to_machines():
    with pytest.raises(ValueError, match="intake_queue"):
        Settings(api_threads=20, intake_queue=16)
    assert Settings(api_threads=40, intake_queue=32).intake_queue == 32


def test_a_script_without_a_main_guard_can_check_uploads(tmp_path):
    """The children are fresh interpreters (``python -m service.intake_pool``): nothing imports
    the parent's main module again (multiprocessing's spawn did, so a script without a main
    guard ran itself once per child and the check failed)."""
    import subprocess
    import sys
    from pathlib import Path
    tiny_column(tmp_path / "t.stl")
    script = tmp_path / "unguarded.py"
    script.write_text(
        "from pathlib import Path\n"
        "from planner.params import PlanParams\n"
        "from service.intake_pool import IntakeConfig, IntakePool\n"
        "print('top level ran', flush=True)\n"
        f"up = IntakePool(IntakeConfig(processes=1)).check(Path({str(tmp_path / 't.stl')!r}).read_bytes(), 't.stl', "
        "PlanParams())\n"
        "print('faces', up.faces, flush=True)\n")
    root = Path(__file__).resolve().parents[1]
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120, cwd=root,
                       env={**os.environ, "PYTHONPATH": str(root)})
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.count("top level ran") == 1 and "faces" in r.stdout, r.stdout


def test_a_child_of_a_big_parent_measures_its_own_memory(tmp_path):
    """Linux carries ru_maxrss over fork and exec: a child started by an API process of 1.4 GB
    reported 1.4 GB and was replaced after every upload. The child measures its own peak."""
    import subprocess
    import sys
    from pathlib import Path
    root = Path(__file__).resolve().parents[1]
    tiny_column(tmp_path / "t.stl")
    script = ("import numpy as np\n"
              "ballast = np.ones(100_000_000)                       # 800 MB resident in the parent\n"
              "from pathlib import Path\n"
              "from planner.params import PlanParams\n"
              "from service.intake_pool import IntakeConfig, IntakePool\n"
              "pool = IntakePool(IntakeConfig(processes=1))\n"
              f"data = Path({str(tmp_path / 't.stl')!r}).read_bytes()\n"
              "for _ in range(2):\n"
              "    pool.check(data, 't.stl', PlanParams())\n"
              "print(pool.started, pool.recycled, list(pool.peaks_mb))\n")
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120, cwd=root,
                       env={**os.environ, "PYTHONPATH": str(root)})
    assert r.returncode == 0, r.stderr[-2000:]
    started, recycled, *_ = r.stdout.split()
    assert (started, recycled) == ("1", "0"), r.stdout
