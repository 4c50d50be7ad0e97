"""Mesh intake off the API's request threads (issue 17, items 1 and 2).

The upload check parses and repairs a whole mesh. Done in the API process it took the shared
request threads (45 slow 3MF uploads delayed a machine heartbeat to 16.8 s) and kept its
memory (+1.2-1.7 GB per 1.3M-face STL, never returned). Here it runs in child processes:

* **Admission.** At most ``intake_queue`` uploads are inside the submit route at once (the
  rest get 503 ``intake_busy`` with ``Retry-After`` at once, before their mesh is parsed), so
  uploads hold at most that many of the API's ``api_threads`` request threads: the machine
  and status routes keep the others, whatever submitters send.
* **Isolation.** ``intake_processes`` children (fresh interpreters, ``python -m
  service.intake_pool``, started lazily and shared by every app of the process) each check
  one mesh at a time under an address-space cap of ``intake_memory_mb`` (a parse that needs
  more is 422 ``mesh_too_large``) and a wall limit of ``intake_timeout`` seconds (422
  ``mesh_intake_timeout``, the child is killed).
* **Recycling.** A child whose peak resident memory passed ``intake_recycle_mb``, or that has
  checked ``intake_max_tasks`` meshes, exits after its answer and is replaced, so a big
  upload's memory goes back to the system.

``intake_processes = 0`` checks in the request thread (one user on a laptop; never for a
shared service): the same answers, without the isolation.
"""
from __future__ import annotations

import logging
import os
import socket
import subprocess
import sys
import threading
from collections import deque
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from multiprocessing.connection import Connection
from typing import Any

from .errors import ServiceError, Unavailable, Unprocessable

log = logging.getLogger("hollowprint.service.intake")
#: the checkout (or site-packages) holding the service package: the child imports from here
_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class IntakeBusy(Unavailable):
    """Every intake place is taken: come back after ``Retry-After`` seconds."""

    code = "intake_busy"

    def __init__(self, queue: int) -> None:
        super().__init__(f"{queue} uploads are being checked already; retry shortly",
                         headers={"Retry-After": "5"}, intake_queue=queue)


@dataclass(frozen=True)
class IntakeConfig:
    processes: int = 2
    queue: int = 16
    memory_mb: int = 6144
    recycle_mb: int = 512
    max_tasks: int = 200
    timeout: float = 300.0

    @classmethod
    def from_settings(cls, st: Any) -> IntakeConfig:
        return cls(processes=st.intake_processes, queue=st.intake_queue, memory_mb=st.intake_memory_mb,
                   recycle_mb=st.intake_recycle_mb, max_tasks=st.intake_max_tasks, timeout=st.intake_timeout)


# --- the child ---------------------------------------------------------------------------

def _child_main(conn: Connection, memory_mb: int) -> None:
    """Loop of one intake child: receive ``(data, filename, params_json)``, answer
    ``("ok", upload_fields, peak_mb, pid)`` or ``("err", status, code, message, details, peak_mb, pid)``."""
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[var] = "1"          # one mesh, one thread; BLAS pools would eat the address space
    import resource
    if memory_mb > 0:
        cap = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))

    from planner.params import PlanParams

    from .uploads import check_mesh_upload

    def peak_mb() -> float:
        # VmHWM: this process image's own high-water mark. Not ru_maxrss: Linux carries that over
        # fork and exec, so a child of a 1.4 GB parent reported 1.4 GB for a 12k-face check and
        # was replaced after every upload (seen in a test run from a fresh clone)
        try:
            with open("/proc/self/status") as fh:
                for line in fh:
                    if line.startswith("VmHWM:"):
                        return int(line.split()[1]) / 1024.0
        except OSError:
            pass
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0

    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        if msg is None:
            return
        data, filename, params_json = msg
        try:
            up = check_mesh_upload(data, filename, PlanParams.model_validate_json(params_json))
            answer: tuple = ("ok", asdict(up), peak_mb(), os.getpid())
        except ServiceError as exc:
            answer = ("err", exc.status, exc.code, exc.message, exc.details, peak_mb(), os.getpid())
        except MemoryError:
            answer = ("err", 422, "mesh_too_large",
                      f"checking this mesh needs more than the {memory_mb} MiB an upload may use", {},
                      float("inf"), os.getpid())
        except Exception as exc:       # noqa: BLE001 - reported as the file's fault, logged by the parent
            answer = ("err", 422, "mesh_unreadable", f"cannot read the file ({type(exc).__name__})", {},
                      peak_mb(), os.getpid())
        del data, msg
        try:
            conn.send(answer)
        except (OSError, ValueError):
            return


# --- the parent --------------------------------------------------------------------------

class _Child:
    """One intake child: ``python -m service.intake_pool FD MEMORY_MB``, talking over a socket
    pair (a fresh interpreter that imports only what the check needs; multiprocessing's spawn
    would import the parent's main module again, which a script without a main guard runs)."""

    def __init__(self, memory_mb: int) -> None:
        ours, theirs = socket.socketpair()
        env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in (_ROOT, os.environ.get("PYTHONPATH")) if p)}
        self.proc = subprocess.Popen([sys.executable, "-m", "service.intake_pool", str(theirs.fileno()), str(memory_mb)],
                                     pass_fds=[theirs.fileno()], stdin=subprocess.DEVNULL, env=env, cwd=_ROOT,
                                     start_new_session=True)
        theirs.close()
        self.conn = Connection(ours.detach())
        self.tasks = 0

    @property
    def pid(self) -> int:
        return self.proc.pid

    def alive(self) -> bool:
        return self.proc.poll() is None

    def exitcode(self, wait: float = 0.0) -> int | None:
        try:
            return self.proc.wait(wait) if wait else self.proc.poll()
        except subprocess.TimeoutExpired:
            return None

    def stop(self) -> None:
        try:
            self.conn.send(None)
        except (OSError, ValueError):
            pass
        if self.exitcode(2) is None:
            self.proc.kill()
            self.exitcode(2)
        self.conn.close()

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
        self.exitcode(5)
        self.conn.close()


class IntakePool:
    """The intake children and the admission bound (see the module's docstring)."""

    def __init__(self, config: IntakeConfig) -> None:
        self.config = config
        self._admit = threading.BoundedSemaphore(max(1, config.queue))
        self._slots = threading.BoundedSemaphore(max(1, config.processes))
        self._idle: list[_Child] = []
        self._lock = threading.Lock()
        self.started = 0           # children started so far (the tests count work with these)
        self.recycled = 0
        self.peaks_mb: deque[float] = deque(maxlen=100)    # the latest answers' peak memory of their child

    @contextmanager
    def admitted(self) -> Iterator[None]:
        """Hold one of the ``queue`` upload places, or raise :class:`IntakeBusy` at once."""
        if not self._admit.acquire(blocking=False):
            raise IntakeBusy(self.config.queue)
        try:
            yield
        finally:
            self._admit.release()

    def check(self, data: bytes, filename: str | None, params: Any):
        """:func:`service.uploads.check_mesh_upload` in a child; the same answers and errors."""
        from .uploads import MeshUpload, check_mesh_upload
        if self.config.processes <= 0:
            return check_mesh_upload(data, filename, params)
        with self._slots:
            child = self._take()
            try:
                answer = self._ask(child, (data, filename, params.model_dump_json()))
            except BaseException:
                child.kill()
                raise
            self._give_back(child, answer)
        if answer[0] == "ok":
            return MeshUpload(**answer[1])
        _, status, code, message, details = answer[:5]
        if code == "mesh_unreadable" and not details:
            log.warning("intake of %r failed: %s", filename, message)
        raise ServiceError(message, code=code, status=status, **(details or {}))

    def _ask(self, child: _Child, payload: tuple) -> tuple:
        try:
            child.conn.send(payload)
            ready = child.conn.poll(self.config.timeout)
            if ready:
                return child.conn.recv()
        except (EOFError, OSError):
            exitcode = child.exitcode(2)
            log.warning("an intake child ended checking %r (exit %s)", payload[1], exitcode)
            if exitcode == -9:          # SIGKILL: the kernel's OOM killer (the address-space cap raises MemoryError)
                raise Unprocessable(f"checking this mesh needs more memory than an upload may use "
                                    f"({self.config.memory_mb} MiB)", code="mesh_too_large") from None
            raise Unprocessable(f"cannot read the file (the mesh parser stopped with exit status {exitcode})",
                                code="mesh_unreadable") from None
        raise Unprocessable(f"checking the mesh took longer than {self.config.timeout:.0f} s",
                            code="mesh_intake_timeout", limit_s=self.config.timeout)

    def _take(self) -> _Child:
        with self._lock:
            while self._idle:
                child = self._idle.pop()
                if child.alive():
                    return child
                child.conn.close()
            self.started += 1
        return _Child(self.config.memory_mb)

    def _give_back(self, child: _Child, answer: tuple) -> None:
        child.tasks += 1
        self.peaks_mb.append(round(float(answer[-2]), 1))
        if answer[-2] > self.config.recycle_mb or child.tasks >= self.config.max_tasks:
            self.recycled += 1
            threading.Thread(target=child.stop, name="intake-recycle", daemon=True).start()
            return
        with self._lock:
            self._idle.append(child)

    def close(self) -> None:
        with self._lock:
            idle, self._idle = self._idle, []
        for child in idle:
            child.stop()


_POOLS: dict[IntakeConfig, IntakePool] = {}
_POOLS_LOCK = threading.Lock()


def intake_pool(settings: Any) -> IntakePool:
    """The process-wide pool for these settings (children are shared by every app of the process)."""
    cfg = IntakeConfig.from_settings(settings)
    with _POOLS_LOCK:
        pool = _POOLS.get(cfg)
        if pool is None:
            pool = _POOLS[cfg] = IntakePool(cfg)
        return pool


def _close_all() -> None:
    for pool in list(_POOLS.values()):
        pool.close()


import atexit  # noqa: E402

atexit.register(_close_all)


if __name__ == "__main__":          # an intake child: python -m service.intake_pool FD MEMORY_MB
    _child_main(Connection(int(sys.argv[1])), int(sys.argv[2]))
