"""Celery tasks. They take ids, re-read the database and are idempotent.

``hollowprint.plan`` runs a job (see :mod:`worker.runner`); a redelivered or duplicated
message finds the job finished or owned by a live run and does nothing.
``hollowprint.chunk`` computes one fan-out chunk if no one has (see :mod:`worker.fanout`).
Retries happen only for transient infrastructure errors (database or store unreachable).
"""
from __future__ import annotations

import logging

from celery.signals import worker_init, worker_ready, worker_shutdown

from service.settings import get_settings
from service.store import StoreError, open_store

from .celery_app import TASK_CHUNK, TASK_PLAN, app
from .dispatch import send_chunks, send_plan

log = logging.getLogger("hollowprint.tasks")


def _offer(job_id: str, token: str, n: int) -> bool:
    return send_chunks(app, job_id, token, "toolpath", n)


_reconciler = None


@worker_ready.connect
def _start_reconciler(sender=None, **_kw) -> None:
    """Each worker's main process runs a reconciler (see :mod:`worker.reconciler`)."""
    global _reconciler
    from .reconciler import Reconciler

    settings = get_settings()
    _reconciler = Reconciler(settings, app, open_store(settings))
    _reconciler.start()


@worker_init.connect
def _load_planner(sender=None, **_kw) -> None:
    """The worker's main process loads the planner before its pool starts, and the pool's processes
    inherit it (forked): no task waits ~1 s for the imports (a helper's first fan-out chunk waited
    that long, long enough for the head to compute every chunk of a small job itself), and the pool's
    processes share those pages. (Importing on a thread in each pool process instead raced the first
    task's own import of the same modules: shapely half-initialised, a job that never ran.)"""
    try:
        import planner.fanout  # noqa: F401  (the chunks' loops)
        import planner.pipeline  # noqa: F401  (the plan task)
    except Exception:                      # a broken install: the first task reports it as well
        log.exception("loading the planner failed")


@worker_shutdown.connect
def _stop_reconciler(sender=None, **_kw) -> None:
    if _reconciler is not None:
        _reconciler.stop.set()


@app.task(name=TASK_PLAN, bind=True, acks_late=True, reject_on_worker_lost=True, max_retries=None)
def plan_task(self, job_id: str) -> str:
    from .runner import run_plan

    settings = get_settings()
    out = run_plan(settings, open_store(settings), job_id, loops_offer=_offer)
    if out.status == "requeued":
        # transient failure: the job is back in the queue in the database; send it again later
        send_plan_later(job_id, countdown=min(60, 5 * (self.request.retries + 1)))
    return out.status


def send_plan_later(job_id: str, countdown: float) -> None:
    try:
        app.send_task(TASK_PLAN, args=[job_id], countdown=countdown)
    except Exception:
        log.warning("could not re-send job %s; the reconciler will", job_id)


@app.task(name=TASK_CHUNK, bind=True, acks_late=True, reject_on_worker_lost=True,
          autoretry_for=(StoreError,), retry_backoff=True, max_retries=3)
def chunk_task(self, job_id: str, token: str, stage: str, index: int) -> str:
    from .fanout import helper_chunk

    settings = get_settings()
    return helper_chunk(settings.database_url, open_store(settings), job_id, token, stage, index)


__all__ = ["plan_task", "chunk_task", "send_plan"]
