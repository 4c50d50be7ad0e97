"""Helpers for the service tests: real PostgreSQL databases, Redis, and service processes.

PostgreSQL (127.0.0.1:5432, trust auth) and Redis (127.0.0.1:6379) are the machine's real
servers. When one is truly absent the tests that need it skip with a clear message — except
under CI=true, where an absent server is a failure (CI must test the real thing).
"""
from __future__ import annotations

import os
import secrets
import signal
import socket
import subprocess
import sys
import time
from contextlib import contextmanager
from pathlib import Path

import httpx
import pytest

ROOT = Path(__file__).resolve().parents[1]
PG_ADMIN = os.environ.get("HOLLOWPRINT_TEST_PG", "postgresql+psycopg://postgres@127.0.0.1:5432/test")
REDIS_HOST, REDIS_PORT = "127.0.0.1", 6379


def _absent(what: str, exc: Exception):
    msg = f"{what} is not reachable ({type(exc).__name__}: {exc}); start it to run this test"
    if os.environ.get("CI", "").lower() == "true":
        pytest.fail(msg)
    pytest.skip(msg)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextmanager
def pg_database():
    """A fresh, empty PostgreSQL database; dropped afterwards. Yields its SQLAlchemy URL."""
    import psycopg

    admin = PG_ADMIN.replace("postgresql+psycopg://", "postgresql://")
    name = f"hp_test_{secrets.token_hex(4)}"
    try:
        conn = psycopg.connect(admin, autocommit=True, connect_timeout=3)
    except Exception as exc:
        _absent("PostgreSQL at 127.0.0.1:5432", exc)
    with conn:
        conn.execute(f'CREATE DATABASE "{name}"')
    url = PG_ADMIN.rsplit("/", 1)[0] + f"/{name}"
    try:
        yield url
    finally:
        from service.db import dispose_all
        dispose_all()
        with psycopg.connect(admin, autocommit=True) as conn:
            conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


def redis_url_for_test() -> str:
    """A Redis database number of its own for this xdist worker, flushed first."""
    import redis

    worker = os.environ.get("PYTEST_XDIST_WORKER", "gw0")
    db = 10 + (int(worker[2:]) if worker[2:].isdigit() else 0) % 6
    try:
        r = redis.Redis(REDIS_HOST, REDIS_PORT, db=db, socket_connect_timeout=2)
        r.flushdb()
    except Exception as exc:
        _absent("Redis at 127.0.0.1:6379", exc)
    return f"redis://{REDIS_HOST}:{REDIS_PORT}/{db}"


def service_env(data_dir: Path, **over) -> dict[str, str]:
    env = dict(os.environ)
    env.pop("HOLLOWPRINT_DEBUG", None)
    env.update({
        "HOLLOWPRINT_DATA_DIR": str(data_dir),
        "HOLLOWPRINT_LEASE_SECONDS": "3",
        "HOLLOWPRINT_RECONCILE_SECONDS": "1",
        "HOLLOWPRINT_REQUEUE_AFTER": "4",
        "HOLLOWPRINT_PROGRESS_MIN_INTERVAL": "0.1",
        "HOLLOWPRINT_SSE_POLL_SECONDS": "0.1",
        # the tests run many jobs on one machine id; the plate confirmation has its own tests
        "HOLLOWPRINT_PLATE_CONFIRM": "false",
        "PYTHONUNBUFFERED": "1",
    })
    env.update({f"HOLLOWPRINT_{k.upper()}": str(v) for k, v in over.items()})
    return env


class Proc:
    """A child process in its own session (so kill -9 takes its children too), logging to a file."""

    def __init__(self, args: list[str], env: dict[str, str], log: Path) -> None:
        self.log = log
        self._fh = open(log, "ab")
        self.p = subprocess.Popen(args, env=env, cwd=ROOT, stdout=self._fh, stderr=subprocess.STDOUT,
                                  start_new_session=True)

    def alive(self) -> bool:
        return self.p.poll() is None

    def kill9(self) -> None:
        try:
            os.killpg(self.p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.p.wait(10)

    def stop(self, timeout: float = 15) -> None:
        if self.alive():
            try:
                os.killpg(self.p.pid, signal.SIGTERM)
                self.p.wait(timeout)
            except (ProcessLookupError, subprocess.TimeoutExpired):
                self.kill9()
        self._fh.close()

    def tail(self, n: int = 60) -> str:
        try:
            return "\n".join(self.log.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return ""


def hollowprint(*args: str) -> list[str]:
    return [sys.executable, "-m", "service.cli", *args]


def start_api(env: dict[str, str], log: Path, *, worker: bool = False, extra: tuple[str, ...] = ()) -> tuple[Proc, str]:
    port = free_port()
    args = hollowprint("serve", "--port", str(port), *(() if worker else ("--no-worker",)), *extra)
    proc = Proc(args, env, log)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if not proc.alive():
            raise RuntimeError(f"the API exited:\n{proc.tail()}")
        try:
            if httpx.get(url + "/healthz", timeout=1).status_code == 200:
                return proc, url
        except httpx.HTTPError:
            pass
        time.sleep(0.2)
    proc.stop()
    raise RuntimeError(f"the API did not start:\n{proc.tail()}")


def start_worker(env: dict[str, str], log: Path, concurrency: int = 1) -> Proc:
    return Proc(hollowprint("worker", "--concurrency", str(concurrency), "--log-level", "info"), env, log)


def create_key(env: dict[str, str], role: str, name: str = "test", machine: str | None = None,
               pools: list[str] | None = None) -> str:
    """``hollowprint keys create``; a machine key may be assigned its machine id and pools."""
    extra = (["--machine", machine] if machine else []) + [a for p in pools or [] for a in ("--pool", p)]
    out = subprocess.run(hollowprint("keys", "create", "--role", role, "--name", name, *extra), env=env, cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    return out.stdout.strip()


def wait_state(client: httpx.Client, job_id: str, states: set[str], timeout: float = 120.0,
               procs: tuple[Proc, ...] = ()) -> dict:
    deadline = time.monotonic() + timeout
    last = None
    while time.monotonic() < deadline:
        r = client.get(f"/v1/jobs/{job_id}")
        assert r.status_code == 200, r.text
        last = r.json()
        if last["state"] in states:
            return last
        time.sleep(0.2)
    logs = "\n---\n".join(p.tail() for p in procs)
    raise AssertionError(f"job {job_id} still {last and last['state']} after {timeout} s:\n{last}\n{logs}")


def tiny_column(path: Path, height: float = 5.0, radius: float = 4.0) -> Path:
    """A small straight column (288 faces) that plans in ≈ 3 s with skeleton_samples=300."""
    sys.path.insert(0, str(ROOT / "tests"))
    import meshgen

    m = meshgen.sweep(meshgen.straight_centreline(height, step=1.0), radius, segments=24)
    m.export(path)
    return path


FAST_PARAMS = '{"skeleton_samples": 300}'


def fake_ur_agent_toml(url: str, machine_id: str, key: str, journal: Path, work_dir: Path) -> str:
    """An agent config for the fake UR controller on 127.0.0.1 (ur_rtde driver, UR analog
    extruder on DO1/AO0), with timeouts for 2 loaded cores and fast polling."""
    return f"""
[service]
url = "{url}"
machine_id = "{machine_id}"
key = "{key}"
[robot]
host = "127.0.0.1"
driver = "ur_rtde"
stall_timeout = 3.0        # the fake shares 2 loaded cores with everything else
command_timeout = 30.0
path_upload_timeout = 60.0
[extruder]
driver = "ur_analog"
digital_pin = 1
analog_pin = 0
[agent]
journal = "{journal}"
work_dir = "{work_dir}"
poll_seconds = 0.5
renew_seconds = 1.0
"""
