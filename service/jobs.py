"""Jobs in the database: creation, every state transition (with time and actor), the
worker's claim/lease/heartbeat/finish protocol and the reconciler's queries.

A run of a job is owned by the worker holding its ``run_token``; every write a worker makes
is conditional on that token (``WHERE run_token = :token AND state = 'running'``), so a
worker that lost its lease (it was presumed dead and the job was re-queued) can no longer
change the job. That is what makes a re-run exactly-once in effect.
"""
from __future__ import annotations

import secrets
from dataclasses import dataclass
from datetime import datetime, timedelta
from typing import Any

from sqlalchemy import and_, func, or_, select, update
from sqlalchemy.orm import Session

from .access import job_visible
from .errors import Conflict, Forbidden, NotFound, TooManyRequests, Unprocessable
from .models import FINAL_PLANNING, Artefact, Job, JobEvent, JobState, Machine, Role, utcnow

# share of the overall progress per planner stage (sums to 1)
STAGE_WEIGHTS = {"intake": 0.02, "skeleton": 0.08, "sequence": 0.35, "verify": 0.05, "hollow": 0.15,
                 "toolpath": 0.20, "programs": 0.10, "previews": 0.05}

ALLOWED = {
    JobState.queued: {JobState.running, JobState.cancelled, JobState.failed},
    JobState.running: {JobState.succeeded, JobState.failed, JobState.cancelled, JobState.queued},
    JobState.succeeded: {JobState.released},
    JobState.released: {JobState.succeeded, JobState.printing, JobState.cancelled},
    JobState.printing: {JobState.done, JobState.aborted, JobState.interrupted, JobState.cancelled},
    JobState.interrupted: {JobState.released, JobState.cancelled, JobState.done},   # done: a late end report
    JobState.aborted: {JobState.released, JobState.cancelled},
    JobState.done: set(),
    JobState.failed: set(),
    JobState.cancelled: set(),
}


def new_job_id() -> str:
    return secrets.token_hex(8)


def _event(s: Session, job: Job, frm: str | None, to: str, actor: str, detail: str | None = None) -> None:
    s.add(JobEvent(job_id=job.id, at=utcnow(), from_state=frm, to_state=to, actor=actor, detail=detail))
    if job.webhook_url:
        from .webhooks import enqueue
        enqueue(s, job, f"job.{to}", public_state(job, to))


def public_state(job: Job, state: str | None = None) -> dict[str, Any]:
    return {"job_id": job.id, "state": state or job.state, "progress": job.progress,
            "error": {"code": job.error_code, "message": job.error_message} if job.error_code else None}


def note_request(s: Session, job: Job, actor: str, detail: str) -> None:
    """Record a request that does not change the state (cancel, pause, ...): event + version bump."""
    job.version += 1
    job.updated_at = utcnow()
    s.add(JobEvent(job_id=job.id, at=utcnow(), from_state=job.state, to_state=job.state, actor=actor, detail=detail))


def add_artefacts(s: Session, job_id: str, rows: list[dict]) -> None:
    for a in rows:
        s.add(Artefact(job_id=job_id, created_at=utcnow(), **a))


def transition(s: Session, job: Job, to: JobState, actor: str, detail: str | None = None, **fields: Any) -> None:
    """Change ``job``'s state in the session (validated), with an event and a version bump."""
    frm = JobState(job.state)
    if to not in ALLOWED[frm]:
        raise Conflict(f"job {job.id} is {frm.value}; it cannot become {to.value}", state=frm.value)
    for k, v in fields.items():
        setattr(job, k, v)
    job.state = to.value
    job.version += 1
    job.updated_at = utcnow()
    if to in FINAL_PLANNING:
        job.finished_at = job.updated_at
        job.lease_until = None
    _event(s, job, frm.value, to.value, actor, detail)


# ---------------------------------------------------------------------------- API side
def create_job(s: Session, **fields: Any) -> Job:
    now = utcnow()
    job = Job(id=new_job_id(), state=JobState.queued.value, created_at=now, updated_at=now, version=1,
              stages={}, progress=0.0, attempts=0, enqueue_count=0, cancel_requested=False, **fields)
    s.add(job)
    s.flush()
    _event(s, job, None, JobState.queued.value, fields.get("owner", "?"), "submitted")
    return job


def check_quota(s: Session, owner: str, per_minute: int, max_active: int) -> None:
    """A key's submission quota (issue 17): at most ``per_minute`` jobs created in any 60 s and
    ``max_active`` queued or running at once; beyond either a 429 with ``Retry-After`` (when the
    oldest submission of the window leaves it; for active jobs a plan's typical minute). Both are
    counted in the database, so every API process sees the same count. 0 turns a limit off."""
    now = utcnow()
    if per_minute:
        since = now - timedelta(seconds=60)
        recent = list(s.scalars(select(Job.created_at).where(Job.owner == owner, Job.created_at > since)
                                .order_by(Job.created_at).limit(per_minute)))
        if len(recent) >= per_minute:
            oldest = recent[0] if recent[0].tzinfo else recent[0].replace(tzinfo=now.tzinfo)
            raise TooManyRequests(f"this key submitted {per_minute} jobs in the last minute (the limit)",
                                  retry_after=max(1.0, 60.0 - (now - oldest).total_seconds()),
                                  code="rate_limited", limit=per_minute)
    if max_active:
        active = s.scalar(select(func.count()).select_from(Job).where(
            Job.owner == owner, Job.state.in_((JobState.queued.value, JobState.running.value))))
        if active >= max_active:
            raise TooManyRequests(f"this key has {active} jobs queued or running (the limit is {max_active}): "
                                  "wait for them, or cancel some", retry_after=30.0, code="too_many_active_jobs",
                                  limit=max_active)


def find_idempotent(s: Session, owner: str, key: str) -> Job | None:
    return s.scalar(select(Job).where(Job.owner == owner, Job.idempotency_key == key))


def machines_of_key(s: Session, principal) -> list[tuple[str, str | None]]:
    """(id, pool) of the machines registered under a machine key (none for other roles)."""
    if principal.role != Role.machine:
        return []
    return [(mid, pool) for mid, pool in s.execute(select(Machine.id, Machine.pool).where(
        Machine.key_id == principal.key_id))]


def get_visible(s: Session, job_id: str, principal) -> Job:
    """The job if the caller may see it: its owner, operators and admins, and the machines it
    was released to (or is printing on). Anyone else gets the same 404 as for no job."""
    job = s.get(Job, job_id) if len(job_id) <= 32 else None
    if job is not None and not job_visible(principal, job.owner, job.released_to, job.machine_id,
                                           machines_of_key(s, principal)):
        job = None
    if job is None:
        raise NotFound(f"no job {job_id[:40]!r}", code="job_not_found")
    return job


def list_jobs(s: Session, principal, *, state: list[str] | None, owner: str | None, created_after: datetime | None,
              created_before: datetime | None, limit: int, cursor: tuple[datetime, str] | None) -> list[Job]:
    q = select(Job)
    if not principal.sees_all_jobs:
        q = q.where(Job.owner == principal.key_id)
    elif owner:
        q = q.where(Job.owner == owner)
    if state:
        q = q.where(Job.state.in_(state))
    if created_after:
        q = q.where(Job.created_at >= created_after)
    if created_before:
        q = q.where(Job.created_at < created_before)
    if cursor:
        c_at, c_id = cursor
        q = q.where(or_(Job.created_at < c_at, and_(Job.created_at == c_at, Job.id < c_id)))
    q = q.order_by(Job.created_at.desc(), Job.id.desc()).limit(limit)
    return list(s.scalars(q))


#: from release on a job concerns a robot (the part may be on its plate, or printing): cancelling
#: it, like pausing or resuming, is an operator's action, never the submitter's
ROBOT_STATES = frozenset({JobState.released, JobState.printing, JobState.interrupted, JobState.aborted})


def request_cancel(s: Session, job: Job, actor: str, operator: bool = False) -> Job:
    """Cancel ``job`` for ``actor``. ``operator``: the caller holds operator rights (operator or
    admin); without them only a job that has not been released can be cancelled (403)."""
    st = JobState(job.state)
    if st in ROBOT_STATES and not operator:
        raise Forbidden(f"job {job.id} is {st.value}: from its release on, only an operator may cancel it "
                        "(the part may be on a robot)", code="operator_required", state=st.value)
    if st in (JobState.released, JobState.interrupted, JobState.aborted):
        transition(s, job, JobState.cancelled, actor, f"cancelled while {st.value}")
        return job
    if st == JobState.printing:
        return command(s, job, "cancel", actor)
    if st == JobState.queued:
        transition(s, job, JobState.cancelled, actor, "cancelled before it ran", cancel_requested=True)
    elif st == JobState.running:
        if not job.cancel_requested:
            job.cancel_requested = True
            note_request(s, job, actor, "cancel requested")
    else:
        raise Conflict(f"job {job.id} is {st.value}: it can no longer be cancelled",
                       state=st.value)
    return job


#: an operator's commands to a printing job, delivered to its agent with the next lease renewal
COMMANDS = ("pause", "resume", "cancel")


def command(s: Session, job: Job, cmd: str, actor: str) -> Job:
    """An operator's pause / resume / cancel for a printing job (delivered with the next renewal)."""
    if cmd not in COMMANDS:
        raise Unprocessable(f"unknown command {cmd!r}", code="command_invalid")
    if job.state != JobState.printing.value:
        raise Conflict(f"job {job.id} is {job.state}: only a printing job takes {cmd}", state=job.state)
    job.print_command = cmd
    note_request(s, job, actor, f"{cmd} requested")
    return job


def release(s: Session, job: Job, target: str, actor: str) -> Job:
    if job.state != JobState.succeeded.value:
        raise Conflict(f"job {job.id} is {job.state}: only a succeeded plan can be released", state=job.state)
    transition(s, job, JobState.released, actor, f"released to {target}", released_to=target,
               released_at=utcnow())
    return job


def mark_enqueued(s: Session, job: Job) -> None:
    job.enqueued_at = utcnow()
    job.enqueue_count += 1


# -------------------------------------------------------------------------- worker side
@dataclass
class Claim:
    token: str
    attempt: int


def claim(s: Session, job_id: str, worker: str, lease_s: float, max_attempts: int) -> Claim | None:
    """Take the job for a run if it is queued (or running with an expired lease)."""
    now = utcnow()
    token = secrets.token_hex(8)
    prev = s.scalar(select(Job.state).where(Job.id == job_id))
    res = s.execute(
        update(Job)
        .where(Job.id == job_id, Job.cancel_requested.is_(False), Job.attempts < max_attempts,
               or_(Job.state == JobState.queued.value,
                   and_(Job.state == JobState.running.value, Job.lease_until < now)))
        .values(state=JobState.running.value, run_token=token, worker=worker, attempts=Job.attempts + 1,
                lease_until=now + timedelta(seconds=lease_s), updated_at=now, version=Job.version + 1,
                started_at=now, stage=None)
        .execution_options(synchronize_session=False))
    if res.rowcount != 1:
        job = s.get(Job, job_id)
        if job is not None and job.state in (JobState.queued.value, JobState.running.value):
            s.refresh(job)
            if job.cancel_requested and job.state == JobState.queued.value:
                transition(s, job, JobState.cancelled, "worker", "cancelled before it ran")
            elif job.attempts >= max_attempts and (job.state == JobState.queued.value or
                                                   (job.lease_until is not None and job.lease_until < now)):
                transition(s, job, JobState.failed, "worker", f"gave up after {job.attempts} runs",
                           error_code="too_many_attempts",
                           error_message=f"the plan was started {job.attempts} times and no run finished "
                                         "(workers died or were killed)")
        return None
    job = s.get(Job, job_id)
    s.refresh(job)
    _event(s, job, prev, JobState.running.value, worker,
           f"run {job.attempts}" + (" (took over an expired lease)" if prev == JobState.running.value else ""))
    return Claim(token, job.attempts)


def _owned(s: Session, job_id: str, token: str) -> Job | None:
    job = s.get(Job, job_id)
    if job is None:
        return None
    s.refresh(job)
    if job.run_token != token or job.state != JobState.running.value:
        return None
    return job


def heartbeat(s: Session, job_id: str, token: str, lease_s: float) -> tuple[bool, bool]:
    """Extend the lease. Returns (still ours, cancel requested)."""
    now = utcnow()
    res = s.execute(update(Job).where(Job.id == job_id, Job.run_token == token, Job.state == JobState.running.value)
                    .values(lease_until=now + timedelta(seconds=lease_s))
                    .execution_options(synchronize_session=False))
    if res.rowcount != 1:
        return False, False
    cancel = s.scalar(select(Job.cancel_requested).where(Job.id == job_id))
    return True, bool(cancel)


def record_progress(s: Session, job_id: str, token: str, stages: dict[str, Any], stage: str) -> bool:
    overall = sum(STAGE_WEIGHTS.get(k, 0.0) * float(v.get("fraction", 0.0)) for k, v in stages.items())
    res = s.execute(update(Job).where(Job.id == job_id, Job.run_token == token, Job.state == JobState.running.value)
                    .values(stages=stages, stage=stage, progress=min(overall, 0.999), version=Job.version + 1,
                            updated_at=utcnow())
                    .execution_options(synchronize_session=False))
    return res.rowcount == 1


def finish_success(s: Session, job_id: str, token: str, artefacts: list[dict], summary: dict,
                   stages: dict[str, Any]) -> bool:
    job = _owned(s, job_id, token)
    if job is None:
        return False
    add_artefacts(s, job_id, artefacts)
    transition(s, job, JobState.succeeded, job.worker or "worker", f"run {job.attempts}", summary=summary,
               progress=1.0, stage=None, stages=stages, run_token=None)
    return True


def finish_failure(s: Session, job_id: str, token: str, code: str, message: str, details: dict | None,
                   stages: dict[str, Any] | None = None) -> bool:
    job = _owned(s, job_id, token)
    if job is None:
        return False
    transition(s, job, JobState.failed, job.worker or "worker", f"{code}: {message}"[:2000], error_code=code,
               error_message=message, error_details=details or {}, run_token=None,
               **({"stages": stages} if stages else {}))
    return True


def finish_cancelled(s: Session, job_id: str, token: str) -> bool:
    job = _owned(s, job_id, token)
    if job is None:
        return False
    transition(s, job, JobState.cancelled, job.worker or "worker", "cancelled while running", run_token=None)
    return True


def give_back(s: Session, job_id: str, token: str, reason: str) -> bool:
    """Return a running job to the queue (a transient failure; the attempt still counts)."""
    job = _owned(s, job_id, token)
    if job is None:
        return False
    transition(s, job, JobState.queued, job.worker or "worker", reason, run_token=None, lease_until=None)
    return True


# ------------------------------------------------------------------------- reconciler
def requeue_lost(s: Session, now: datetime | None = None) -> list[str]:
    """Running jobs whose lease expired (their worker died): back to queued, ids returned."""
    now = now or utcnow()
    ids = []
    for job in s.scalars(select(Job).where(Job.state == JobState.running.value, Job.lease_until < now)
                         .with_for_update(skip_locked=True)):
        transition(s, job, JobState.queued, "reconciler",
                   f"worker {job.worker} lost: lease expired at {job.lease_until.isoformat()}", run_token=None,
                   lease_until=None)
        ids.append(job.id)
    return ids


def stale_queued(s: Session, requeue_after: float, now: datetime | None = None) -> list[Job]:
    """Queued jobs whose message may be lost (no worker took them in time), backing off."""
    now = now or utcnow()
    out = []
    for job in s.scalars(select(Job).where(Job.state == JobState.queued.value).with_for_update(skip_locked=True)):
        wait = requeue_after * (2 ** min(max(job.enqueue_count - 1, 0), 6))
        if (job.enqueued_at or job.created_at) + timedelta(seconds=wait) < now:
            out.append(job)
    return out


def changed_since(s: Session, principal, since: datetime, limit: int = 200) -> list[Job]:
    """Jobs visible to ``principal`` changed at or after ``since``, oldest change first (the
    change feed of ``GET /v1/events``; ``jobs.updated_at`` is indexed)."""
    q = select(Job).where(Job.updated_at >= since)
    if not principal.sees_all_jobs:
        q = q.where(Job.owner == principal.key_id)
    return list(s.scalars(q.order_by(Job.updated_at, Job.id).limit(limit)))
