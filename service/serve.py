"""``hollowprint serve``: the API, and (by default) an embedded worker process beside it.

The embedded worker is ``hollowprint worker`` started as a child process with the same
settings: with the default filesystem broker and SQLite database it needs no server at
all, and it runs exactly the task code of a production worker. The child is restarted if
it dies (its running job is then finished by the restarted worker: see the reconciler).
"""
from __future__ import annotations

import logging
import os
import signal
import subprocess
import sys
import threading
import time

from .settings import Settings

log = logging.getLogger("hollowprint.serve")


def _die_with_parent() -> None:
    """In the forked child before exec: SIGTERM when the API process dies, however it dies
    (a SIGKILLed API must not leave an orphaned worker). Linux ``prctl(PR_SET_PDEATHSIG)``."""
    try:
        import ctypes
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)      # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        pass                                                                    # not Linux: best effort


class WorkerSupervisor(threading.Thread):
    def __init__(self, concurrency: int, env: dict[str, str]) -> None:
        super().__init__(daemon=True, name="worker-supervisor")
        self.cmd = [sys.executable, "-m", "service.cli", "worker", "--concurrency", str(concurrency)]
        self.env = env
        self.proc: subprocess.Popen | None = None
        self.stopping = threading.Event()

    def run(self) -> None:
        backoff = 1.0
        while not self.stopping.is_set():
            t0 = time.monotonic()
            self.proc = subprocess.Popen(self.cmd, env=self.env, start_new_session=True, preexec_fn=_die_with_parent)
            rc = self.proc.wait()
            if self.stopping.is_set():
                return
            backoff = 1.0 if time.monotonic() - t0 > 30 else min(backoff * 2, 30.0)
            log.warning("embedded worker exited with %s; restarting in %.0f s", rc, backoff)
            self.stopping.wait(backoff)

    def stop(self, timeout: float = 20.0) -> None:
        self.stopping.set()
        p = self.proc
        if p is None or p.poll() is not None:
            return
        try:
            os.killpg(p.pid, signal.SIGTERM)      # warm shutdown: the running task is re-queued or finished
            p.wait(timeout)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass


def settings_env(settings: Settings) -> dict[str, str]:
    """The environment that gives a child process the same settings."""
    env = dict(os.environ)
    for name in ("data_dir", "database_url", "broker_url", "store_url", "work_dir", "auth", "host", "port"):
        v = getattr(settings, name)
        env[f"HOLLOWPRINT_{name.upper()}"] = str(v).lower() if isinstance(v, bool) else str(v)
    return env


def serve(settings: Settings, *, worker: bool = True, concurrency: int = 1, log_level: str = "info",
          api_processes: int = 1) -> int:
    import uvicorn

    from .app import create_app
    from .db import migrate

    migrate(settings.database_url)
    env = settings_env(settings)
    os.environ.update({k: v for k, v in env.items() if k.startswith("HOLLOWPRINT_")})
    sup = None
    if worker:
        sup = WorkerSupervisor(concurrency, env)
        sup.start()
    print(f"hollowprint: API on http://{settings.host}:{settings.port}  (auth {'on' if settings.auth else 'off'}); "
          f"web UI at http://{settings.host}:{settings.port}/ui/",
          flush=True)
    print(f"hollowprint: database {settings.database_url}", flush=True)
    print(f"hollowprint: artefacts in {settings.store_url}", flush=True)
    print(f"hollowprint: broker {settings.broker_url}"
          + (f" ({settings.broker_dir})" if settings.embedded_broker else "")
          + ("; embedded worker started" if worker else "; no embedded worker"), flush=True)
    ua_server = None
    if settings.opcua_endpoint:                    # docs/mes.md: the OPC UA server beside the API
        from .opcua import OpcUaServer
        try:
            ua_server = OpcUaServer(settings).start_thread()
        except BaseException:
            if sup is not None:
                sup.stop()
            raise
        print(f"hollowprint: OPC UA server at {settings.opcua_endpoint} (security {settings.opcua_security})",
              flush=True)
    try:
        if api_processes > 1:        # each process builds the app from the (exported) settings
            uvicorn.run("service.app:create_app", factory=True, workers=api_processes, host=settings.host,
                        port=settings.port, log_level=log_level, access_log=False, timeout_graceful_shutdown=5)
        else:
            # open event streams (the web UI) would hold a graceful shutdown forever: 5 s at most
            uvicorn.run(create_app(settings), host=settings.host, port=settings.port, log_level=log_level,
                        access_log=False, timeout_graceful_shutdown=5)
    finally:
        if ua_server is not None:
            ua_server.stop()
        if sup is not None:
            sup.stop()
    return 0
