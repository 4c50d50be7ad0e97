"""The reconciler: makes the database's view of jobs come true, whatever the broker lost.

Every ``reconcile_seconds`` it

* re-queues running jobs whose lease expired (their worker died or was killed) and sends them;
* re-sends queued jobs nobody claimed within ``requeue_after`` (the broker lost the message,
  e.g. a Redis restart without persistence), backing off exponentially per job;
* (on a thread of its own, :class:`WebhookSender`, so a slow receiver never delays a lease
  lapse or a re-queue) delivers due webhooks (the outbox);
* (on a thread of its own, :class:`service.mqtt.MqttSender`, with ``mqtt_url`` set) publishes
  job and machine state over MQTT from the job event log;
* once an hour, applies the artefact retention.

Several reconcilers (one per worker, one in ``serve``) may run at once: rows are locked
(``FOR UPDATE SKIP LOCKED`` on PostgreSQL, the write lock on SQLite) and a duplicate message
is harmless because claiming a job is atomic.
"""
from __future__ import annotations

import logging
import threading
import time
from datetime import timedelta

from sqlalchemy import delete, select, update

from service import jobs
from service.db import session_scope
from service.models import FINAL_PLANNING, Artefact, Job, utcnow
from service.settings import Settings

from .dispatch import send_plan

log = logging.getLogger("hollowprint.reconciler")
RETENTION_PERIOD = 3600.0
ORPHAN_GRACE = 3600.0


def reconcile_once(settings: Settings, app, now=None) -> dict:
    counts = {"requeued_lost": 0, "resent": 0}
    with session_scope(settings.database_url) as s:
        lost = jobs.requeue_lost(s, now)
    for jid in lost:
        counts["requeued_lost"] += 1
        _send(settings, app, jid)
    from service.machines import lapse_leases
    with session_scope(settings.database_url) as s:
        counts["interrupted"] = len(lapse_leases(s, now))
    with session_scope(settings.database_url) as s:
        stale = [j.id for j in jobs.stale_queued(s, settings.requeue_after, now)]
    for jid in stale:
        if _send(settings, app, jid):
            counts["resent"] += 1
    return counts


def _send(settings: Settings, app, job_id: str) -> bool:
    if not send_plan(app, job_id):
        return False
    with session_scope(settings.database_url) as s:
        job = s.get(Job, job_id)
        if job is not None:
            jobs.mark_enqueued(s, job)
    return True


def apply_retention(settings: Settings, store, now=None) -> dict:
    """Delete the artefacts of jobs finished more than ``retention_days`` ago, then every blob
    no artefact refers to (older than an hour, so a blob being written is never taken)."""
    now = now or utcnow()
    cutoff = now - timedelta(days=settings.retention_days)
    final = [st.value for st in FINAL_PLANNING] + ["done"]
    with session_scope(settings.database_url) as s:
        old = list(s.scalars(select(Job.id).where(Job.state.in_(final), Job.finished_at < cutoff,
                                                  Job.purged_at.is_(None))))
        if old:
            s.execute(delete(Artefact).where(Artefact.job_id.in_(old)))
            s.execute(update(Job).where(Job.id.in_(old)).values(purged_at=now, version=Job.version + 1))
    with session_scope(settings.database_url, write=False) as s:
        live = set(s.scalars(select(Artefact.sha256).distinct()))
        live |= set(s.scalars(select(Job.mesh_sha256).where(Job.purged_at.is_(None))))
    removed = 0
    horizon = time.time() - ORPHAN_GRACE
    for sha, mtime in store.blobs():
        if sha not in live and mtime < horizon:
            store.delete(sha)
            removed += 1
    if hasattr(store, "sweep_tmp"):
        store.sweep_tmp()
    return {"jobs_purged": len(old), "blobs_removed": removed}


class WebhookSender(threading.Thread):
    """Delivers due webhooks every ``reconcile_seconds``, apart from the reconciler: a delivery may
    take up to ``webhook_deadline`` seconds, which must never hold up lapsing leases."""

    def __init__(self, settings: Settings, stop: threading.Event) -> None:
        super().__init__(daemon=True, name="webhooks")
        self.settings, self.stop = settings, stop

    def run(self) -> None:
        from service.webhooks import deliver_due
        while not self.stop.is_set():
            try:
                deliver_due(self.settings)
            except Exception as exc:
                log.warning("webhook delivery round failed: %s", exc)
            self.stop.wait(self.settings.reconcile_seconds)


class Reconciler(threading.Thread):
    def __init__(self, settings: Settings, app, store=None) -> None:
        super().__init__(daemon=True, name="reconciler")
        self.settings, self.app, self.store = settings, app, store
        self.stop = threading.Event()
        self._last_retention = 0.0
        self.webhooks = WebhookSender(settings, self.stop) if settings.webhook_allow_hosts else None
        self.mqtt = None
        if settings.mqtt_url:
            from service.mqtt import MqttSender
            self.mqtt = MqttSender(settings, self.stop)

    def start(self) -> None:
        super().start()
        if self.webhooks is not None:
            self.webhooks.start()
        if self.mqtt is not None:
            self.mqtt.start()

    def run(self) -> None:
        while not self.stop.is_set():
            try:
                c = reconcile_once(self.settings, self.app)
                if c.get("requeued_lost") or c.get("resent") or c.get("interrupted"):
                    log.info("reconciler: %s", c)
                if self.store is not None and time.monotonic() - self._last_retention > RETENTION_PERIOD:
                    self._last_retention = time.monotonic()
                    log.info("retention: %s", apply_retention(self.settings, self.store))
            except Exception as exc:
                log.warning("reconciler round failed: %s", exc)
            self.stop.wait(self.settings.reconcile_seconds)
