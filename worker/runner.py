"""One run of a plan job: claim, plan stage by stage with progress in the database, store
the artefacts, finish — all conditional on the run's token.

A heartbeat thread renews the lease every ``lease_seconds / 3``; if the lease is lost (the
reconciler presumed this worker dead and re-queued the job) or a cancel is requested, the
next progress call stops the plan. The artefacts are written to the content-addressed store
before the success is committed, so a crash between the two leaves at most unreferenced
blobs (removed by the retention sweep), never a job pointing at a missing artefact.
"""
from __future__ import annotations

import contextlib
import json
import logging
import shutil
import signal
import socket
import threading
import time
from dataclasses import dataclass
from pathlib import Path

from planner.errors import PlanError
from planner.machine_config import MachineConfig
from planner.params import PlanParams
from planner.pipeline import STAGES, plan_file
from service import jobs
from service.db import session_scope
from service.models import Job
from service.settings import Settings
from service.store import ArtefactStore, StoreError

log = logging.getLogger("hollowprint.worker")

CONTENT_TYPES = {".json": "application/json", ".gcode": "text/x-gcode", ".png": "image/png",
                 ".npz": "application/octet-stream", ".stl": "model/stl", ".obj": "model/obj",
                 ".ply": "application/octet-stream", ".off": "application/octet-stream",
                 ".3mf": "model/3mf", ".bin": "application/octet-stream"}


class Stop(Exception):
    """Raised inside the planner's progress callback to end a run early."""

    def __init__(self, why: str) -> None:
        super().__init__(why)
        self.why = why            # "cancel", "lease_lost" or "time_limit"


class _Deadline(BaseException):
    """Raised by the time-limit alarm wherever the plan is (a BaseException, so no ``except
    Exception`` inside the planner can swallow it)."""


@contextlib.contextmanager
def _time_limit_alarm(deadline: float):
    """SIGALRM at ``deadline`` (time.monotonic) raising :class:`_Deadline`, so the time limit holds
    inside stages that report no progress for long (a 60 s limit let a job run 71 s). Only in the
    main thread of a process, where signals are delivered (Celery's pool children run tasks
    there); elsewhere the progress checks alone enforce it."""
    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "setitimer"):
        yield
        return

    def on_alarm(signum, frame):
        raise _Deadline()
    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, max(deadline - time.monotonic(), 0.001))
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


class Transient(Exception):
    """An infrastructure failure (database, store): the job goes back to the queue."""


@dataclass
class RunOutcome:
    status: str                   # succeeded, failed, cancelled, lease_lost, skipped, requeued
    detail: str = ""


def worker_name() -> str:
    import os
    return f"{socket.gethostname()}:{os.getpid()}"


class _Lease(threading.Thread):
    def __init__(self, settings: Settings, job_id: str, token: str) -> None:
        super().__init__(daemon=True, name=f"lease-{job_id}")
        self.s, self.job_id, self.token = settings, job_id, token
        self.lost = threading.Event()
        self.cancel = threading.Event()
        self.done = threading.Event()

    def run(self) -> None:
        period = max(self.s.lease_seconds / 3.0, 0.2)
        while not self.done.wait(period):
            try:
                with session_scope(self.s.database_url) as db:
                    ours, cancel = jobs.heartbeat(db, self.job_id, self.token, self.s.lease_seconds)
            except Exception as exc:          # database away: keep trying until the lease runs out
                log.warning("heartbeat of job %s failed: %s", self.job_id, exc)
                continue
            if not ours:
                self.lost.set()
                return
            if cancel:
                self.cancel.set()


def run_plan(settings: Settings, store: ArtefactStore, job_id: str, *, loops_offer=None) -> RunOutcome:
    """Plan job ``job_id`` if it is ours to run. Idempotent: a second call for a finished or
    running job does nothing."""
    me = worker_name()
    with session_scope(settings.database_url) as db:
        c = jobs.claim(db, job_id, me, settings.lease_seconds, settings.max_attempts)
        if c is None:
            return RunOutcome("skipped", "not claimable (finished, running elsewhere or cancelled)")
        job = db.get(Job, job_id)
        params_doc, machine_doc, fmt = dict(job.params), job.machine, job.mesh_format
        mesh_sha = job.mesh_sha256
    token = c.token
    log.info("job %s: run %d on %s", job_id, c.attempt, me)
    work = Path(settings.work_dir) / job_id / token
    lease = _Lease(settings, job_id, token)
    lease.start()
    stages: dict[str, dict] = {}
    last = {"t": 0.0}
    # the time limit is enforced here, at every progress step: Celery's soft limit raises
    # asynchronously and broad error handling inside the planner could swallow it (it stays
    # as a backstop, and the hard limit kills the child)
    deadline = time.monotonic() + settings.plan_soft_time_limit

    def check() -> None:
        if lease.lost.is_set():
            raise Stop("lease_lost")
        if lease.cancel.is_set():
            raise Stop("cancel")
        if time.monotonic() > deadline:
            raise Stop("time_limit")

    def progress(stage: str, frac: float, msg: str) -> None:
        check()
        if stage not in STAGES:         # the planner's closing "artefacts written to <scratch>" line
            return
        st = stages.setdefault(stage, {"fraction": 0.0, "message": "", "started": time.time()})
        st["fraction"], st["message"] = round(float(frac), 4), msg[:300]
        if frac >= 1.0:
            st["seconds"] = round(time.time() - st["started"], 3)
        now = time.monotonic()
        if frac in (0.0, 1.0) or now - last["t"] >= settings.progress_min_interval:
            last["t"] = now
            try:
                with session_scope(settings.database_url) as db:
                    if not jobs.record_progress(db, job_id, token, stages, stage):
                        lease.lost.set()
            except Stop:
                raise
            except Exception as exc:
                log.warning("progress of job %s not recorded: %s", job_id, exc)
            check()

    try:
        try:
            work.mkdir(parents=True, exist_ok=True)
            mesh_path = work / f"mesh.{fmt}"
            store.get_to_file(mesh_sha, mesh_path)
        except (OSError, StoreError) as exc:
            raise Transient(f"cannot fetch the mesh from the store: {exc}") from exc
        params = PlanParams.model_validate(params_doc)
        machine = MachineConfig.from_mapping(machine_doc) if machine_doc else _default_machine(settings)
        mapper = None
        if loops_offer is not None:
            from .fanout import make_loops_mapper
            mapper = make_loops_mapper(settings.database_url, store, job_id, token, me, settings.fanout_chunk_layers,
                                       settings.fanout_min_layers, lambda n: loops_offer(job_id, token, n), check)
        out = work / "out"
        try:
            with _time_limit_alarm(deadline):
                res = plan_file(mesh_path, out, params, progress=progress, machine=machine, loops_mapper=mapper)
        except PlanError as exc:
            rows = _store_files(store, {"report": out / "report.json"} if (out / "report.json").exists() else {})
            with session_scope(settings.database_url) as db:
                ok = jobs.finish_failure(db, job_id, token, exc.code, exc.message, _jsonable(exc.details), stages)
                if ok:
                    jobs.add_artefacts(db, job_id, rows)
            return RunOutcome("failed" if ok else "lease_lost", exc.code)
        rows = _store_files(store, res.files)
        summary = _summary(res.report)
        with session_scope(settings.database_url) as db:
            ok = jobs.finish_success(db, job_id, token, rows, summary, stages)
        if not ok:
            return RunOutcome("lease_lost", "the job was taken over; results discarded")
        log.info("job %s: succeeded (%d artefacts)", job_id, len(rows))
        return RunOutcome("succeeded")
    except (Stop, _Deadline) as stop:
        if isinstance(stop, _Deadline) or stop.why == "time_limit":
            with session_scope(settings.database_url) as db:
                jobs.finish_failure(db, job_id, token, "time_limit",
                                    f"the plan exceeded the time limit of {settings.plan_soft_time_limit} s", {}, stages)
            return RunOutcome("failed", "time_limit")
        if stop.why == "cancel":
            with session_scope(settings.database_url) as db:
                jobs.finish_cancelled(db, job_id, token)
            return RunOutcome("cancelled")
        return RunOutcome("lease_lost", "the job was taken over by another run")
    except (Transient, StoreError) as exc:
        log.warning("job %s: transient failure: %s", job_id, exc)
        try:
            with session_scope(settings.database_url) as db:
                jobs.give_back(db, job_id, token, f"transient failure: {exc}"[:1000])
        except Exception:
            pass                          # the lease runs out and the reconciler re-queues
        return RunOutcome("requeued", str(exc))
    except BaseException as exc:
        from celery.exceptions import SoftTimeLimitExceeded
        if isinstance(exc, SoftTimeLimitExceeded):
            code, msg = "time_limit", f"the plan exceeded the time limit of {settings.plan_soft_time_limit} s"
        elif isinstance(exc, Exception) and _is_db_error(exc):
            log.warning("job %s: database failure: %s", job_id, exc)
            return RunOutcome("requeued", str(exc))        # the lease runs out; the reconciler re-queues
        elif isinstance(exc, Exception):
            log.exception("job %s: internal error", job_id)
            code, msg = "internal_error", f"internal error in the planner ({type(exc).__name__}: {exc})"[:1000]
        else:
            raise                         # KeyboardInterrupt/SystemExit: the lease decides
        with session_scope(settings.database_url) as db:
            jobs.finish_failure(db, job_id, token, code, msg, {}, stages)
        return RunOutcome("failed", code)
    finally:
        lease.done.set()
        shutil.rmtree(work, ignore_errors=True)


def _is_db_error(exc: Exception) -> bool:
    from sqlalchemy.exc import DBAPIError, OperationalError
    return isinstance(exc, (OperationalError, DBAPIError))


def _default_machine(settings: Settings) -> MachineConfig:
    return MachineConfig.from_file(str(settings.machine_config)) if settings.machine_config else MachineConfig()


def _store_files(store: ArtefactStore, files: dict[str, Path]) -> list[dict]:
    rows = []
    for name, path in files.items():
        info = store.put_file(Path(path))
        suffix = Path(path).suffix.lower()
        rows.append({"name": name, "filename": Path(path).name, "sha256": info.sha256, "size": info.size,
                     "content_type": CONTENT_TYPES.get(suffix, "application/octet-stream")})
    return rows


def _summary(report: dict) -> dict:
    v, s = report.get("volumes", {}), report.get("sequence", {})
    return {"layers": s.get("layers"), "tilt_max_deg": s.get("tilt_max_deg"),
            "material_saved": v.get("material_saved"), "volume_solid": v.get("solid"),
            "volume_printed": v.get("printed"),
            "filament_length_mm": report.get("material", {}).get("filament_length_mm"),
            "filament_mass_g": report.get("material", {}).get("filament_mass_g"),
            "estimated_print_s": report.get("time", {}).get("estimated_print_s"),
            "moves": report.get("toolpath", {}).get("moves"), "warnings": report.get("warnings", [])}


def _jsonable(d: dict) -> dict:
    return json.loads(json.dumps(d, default=str))


__all__ = ["run_plan", "RunOutcome", "STAGES"]
