"""Machines and the execution protocol of the machine agent, in the database.

An agent registers its machine (binding the machine id to its key), claims the next job
released to the machine or its pool with an atomic conditional UPDATE (several agents may
race: exactly one wins), and holds the job under a lease that it renews. Every write of the
agent is conditional on the claim's ``print_token``. A lease that lapses does **not** hand the
job to another robot: the reconciler makes it ``interrupted`` at the last layer reported, and
only an operator's resume releases it again (from that layer). The agent that held the lapsed
claim (the service was unreachable; the agent stops once the lease has lapsed by its own clock)
may still report the end it journalled, with the same token: ``layers_done`` then catches up
with what the robot really executed (never back), and a print that had completed becomes
``done``. Any other write of the dead claim is ``409 lease_lost``.

Layers are counted from 0; ``layers_done = n`` means layers 0..n-1 were executed.
"""
from __future__ import annotations

import hashlib
import secrets
from datetime import datetime, timedelta
from typing import Any

from sqlalchemy import select, update
from sqlalchemy.orm import Session

from .errors import Conflict, Forbidden, NotFound, Unprocessable
from .jobs import COMMANDS, command, note_request, transition  # noqa: F401 (command: the API's print commands)
from .models import ApiKey, Job, JobEvent, JobState, Machine, utcnow

PRINT_LEASE_S = 30.0


def register(s: Session, key_id: str, machine_id: str, pool: str | None, info: dict[str, Any],
             admin: bool = False) -> Machine:
    """Register (or update) a machine for machine key ``key_id``. A machine key registers only the
    machine id and the pools an operator assigned it (``hollowprint keys assign`` or
    ``PUT /v1/keys/{id}/assignment``); ``admin`` (an admin's key, or keyless loopback mode) may
    register any."""
    if not admin:
        ak = s.get(ApiKey, key_id)
        if ak is None or ak.machine_id is None:
            raise Forbidden(f"machine key {key_id} is not assigned to a machine: an operator assigns it its machine "
                            "id and pools first (hollowprint keys assign, or PUT /v1/keys/{key_id}/assignment)",
                            code="machine_not_assigned")
        if machine_id != ak.machine_id:
            raise Forbidden(f"machine key {key_id} is assigned machine {ak.machine_id!r}, not {machine_id!r}",
                            code="machine_key_mismatch", assigned=ak.machine_id)
        if pool is not None and pool not in (ak.pools or []):
            raise Forbidden(f"machine key {key_id} is not assigned pool {pool!r} (assigned: "
                            f"{', '.join(ak.pools or []) or 'none'})", code="pool_not_assigned",
                            assigned=ak.pools or [])
    m = s.get(Machine, machine_id)
    now = utcnow()
    if m is None:
        m = Machine(id=machine_id, pool=pool, key_id=key_id, state="idle", info=info, registered_at=now, last_seen=now)
        s.add(m)
    else:
        if m.key_id != key_id:
            raise Forbidden(f"machine {machine_id!r} is registered with another key", code="machine_key_mismatch")
        m.pool, m.info, m.last_seen = pool, info, now
    return m


def get_own(s: Session, key_id: str, machine_id: str, admin: bool = False) -> Machine:
    m = s.get(Machine, machine_id)
    if m is None:
        raise NotFound(f"no machine {machine_id!r}; register it first", code="machine_not_found")
    if m.key_id != key_id and not admin:
        raise Forbidden(f"machine {machine_id!r} belongs to another key", code="machine_key_mismatch")
    return m


def heartbeat(s: Session, m: Machine, state: str, job_id: str | None, layer: int | None, info: dict) -> Machine:
    """The agent is alive. The job it names is recorded only when the machine holds it (claimed by
    this machine and printing): a heartbeat cannot attach the machine to somebody else's job. It
    still counts as a sign of life (an agent whose claim lapsed keeps beating until it learns so)."""
    if job_id is not None:
        job = s.get(Job, job_id)
        if job is None or job.machine_id != m.id or job.state != JobState.printing.value:
            job_id, layer = None, None
    m.state, m.job_id, m.layer, m.last_seen = state, job_id, layer, utcnow()
    if info:
        m.info = {**(m.info or {}), **info}
    return m


def claim_next(s: Session, m: Machine, lease_s: float = PRINT_LEASE_S,
               plate_confirm: bool = True) -> tuple[Job, str] | None:
    """The oldest job released to this machine or its pool, claimed atomically (or None).

    With ``plate_confirm``, a machine whose plate may still hold a part (``plate_job_id``) only
    takes that same job again (its resume); any other waits for an operator's "plate cleared"."""
    targets = [f"machine:{m.id}"] + ([f"pool:{m.pool}"] if m.pool else [])
    now = utcnow()
    q = select(Job.id).where(Job.state == JobState.released.value, Job.released_to.in_(targets))
    if plate_confirm and m.plate_job_id is not None:
        q = q.where(Job.id == m.plate_job_id)
    cands = list(s.scalars(q.order_by(Job.released_at, Job.id).limit(5)))
    for jid in cands:
        token = secrets.token_hex(8)
        res = s.execute(update(Job).where(Job.id == jid, Job.state == JobState.released.value)
                        .values(state=JobState.printing.value, machine_id=m.id, print_token=token,
                                print_lease_until=now + timedelta(seconds=lease_s), print_command=None,
                                version=Job.version + 1, updated_at=now)
                        .execution_options(synchronize_session=False))
        if res.rowcount == 1:
            job = s.get(Job, jid)
            s.refresh(job)
            from .jobs import _event
            _event(s, job, JobState.released.value, JobState.printing.value, f"machine:{m.id}",
                   f"claimed; starting at layer {job.resume_from}")
            m.state, m.job_id, m.layer, m.last_seen = "printing", jid, job.resume_from, now
            if plate_confirm:
                m.plate_job_id = jid
            return job, token
    return None


def _load(s: Session, job_id: str) -> Job:
    """The job's current row, locked for this transaction (vs an operator's concurrent change)."""
    job = s.get(Job, job_id, with_for_update=True, populate_existing=True)
    if job is None:
        raise NotFound(f"no job {job_id[:40]!r}", code="job_not_found")
    return job


def _held(s: Session, job_id: str, token: str, machine_id: str, job: Job | None = None) -> Job:
    """``job`` (loaded if not given), provided this claim still holds it; else 409 lease_lost."""
    job = _load(s, job_id) if job is None else job
    if job.state != JobState.printing.value or job.print_token != token or job.machine_id != machine_id:
        raise Conflict(f"job {job_id} is not held by this claim (state {job.state}); stop and ask an operator",
                       code="lease_lost", state=job.state)
    return job


def renew(s: Session, job_id: str, token: str, machine_id: str, lease_s: float = PRINT_LEASE_S) -> Job:
    job = _held(s, job_id, token, machine_id)
    job.print_lease_until = utcnow() + timedelta(seconds=lease_s)
    m = s.get(Machine, machine_id)
    if m is not None:
        m.last_seen = utcnow()
    return job


def _catch_up(job: Job, layers_done: int | None) -> None:
    """Move ``layers_done`` forward to an agent's count (never back, never past the plan)."""
    if layers_done is None:
        return
    if layers_done < job.layers_done:
        raise Conflict(f"layers_done cannot go back ({job.layers_done} → {layers_done})", code="progress_backwards")
    total = (job.summary or {}).get("layers")
    if total is not None and layers_done > total:
        raise Unprocessable(f"the plan has {total} layers, not {layers_done}", code="progress_invalid")
    job.layers_done = layers_done


def report_progress(s: Session, job_id: str, token: str, machine_id: str, layers_done: int,
                    detail: dict[str, Any] | None) -> Job:
    job = _held(s, job_id, token, machine_id)
    _catch_up(job, layers_done)
    job.print_detail = detail
    job.print_lease_until = utcnow() + timedelta(seconds=PRINT_LEASE_S)
    job.version += 1
    job.updated_at = utcnow()
    m = s.get(Machine, machine_id)
    if m is not None:
        m.layer, m.last_seen = layers_done, utcnow()
    return job


def _claim_digest(token: str) -> str:
    """What the job keeps of a lapsed claim's token (enough to recognise its late end report)."""
    return hashlib.sha256(token.encode()).hexdigest()[:32]


def _lapsed_claim(job: Job, token: str, machine_id: str) -> bool:
    detail = job.print_detail or {}
    return (job.state == JobState.interrupted.value and job.machine_id == machine_id
            and detail.get("reason") == "lease lapsed" and isinstance(detail.get("lapsed_claim"), str)
            and secrets.compare_digest(detail["lapsed_claim"], _claim_digest(token)))


def _late_end(s: Session, job: Job, machine_id: str, outcome: JobState, reason: str | None,
              layers_done: int | None, detail: dict[str, Any] | None) -> Job:
    """The end report of a claim whose lease lapsed: the layers the robot executed while the
    service could not hear it are recorded; a complete print becomes ``done``, anything else
    stays ``interrupted`` (an operator resumes it, by default after the last executed layer)."""
    before = job.layers_done
    _catch_up(job, layers_done)
    total = (job.summary or {}).get("layers")
    # the dead claim may report once: its digest is consumed here, so a replay of the same token
    # (with more layers, or another outcome) finds no claim and is refused like any dead token
    info = {**{k: v for k, v in (job.print_detail or {}).items() if k != "lapsed_claim"},
            "layers_done": job.layers_done,
            "late_report": {"outcome": outcome.value, "reason": reason, "detail": detail or {}}}
    actor = f"machine:{machine_id}"
    if outcome == JobState.done:
        if total is not None and job.layers_done != total:
            raise Conflict(f"done after {job.layers_done} of {total} layers", code="incomplete")
        transition(s, job, JobState.done, actor, f"printed; reported after the lease lapsed (layers done "
                                                 f"{job.layers_done})", resume_from=job.layers_done, print_detail=info)
    else:
        job.resume_from, job.print_detail = job.layers_done, info
        note_request(s, job, actor, f"{outcome.value} reported after the lease lapsed: layers done "
                                    f"{before} → {job.layers_done}" + (f" ({reason})" if reason else ""))
    _machine_after_end(s, machine_id, outcome, only_if_on=job.id)
    return job


def finish(s: Session, job_id: str, token: str, machine_id: str, outcome: JobState, reason: str | None,
           layers_done: int | None, detail: dict[str, Any] | None) -> Job:
    """The agent ends its claim: ``done``, ``aborted`` (a fault; with the reason) or ``interrupted``.
    A claim whose lease lapsed may still report its end once (see the module docstring)."""
    job = _load(s, job_id)
    if _lapsed_claim(job, token, machine_id):
        return _late_end(s, job, machine_id, outcome, reason, layers_done, detail)
    job = _held(s, job_id, token, machine_id, job)
    total = (job.summary or {}).get("layers")
    _catch_up(job, layers_done)
    if outcome == JobState.done and total is not None and job.layers_done != total:
        raise Conflict(f"done after {job.layers_done} of {total} layers", code="incomplete")
    what = {JobState.done: "printed", JobState.aborted: f"aborted: {reason}",
            JobState.interrupted: f"interrupted: {reason}"}[outcome]
    if outcome == JobState.aborted and job.print_command == "cancel":
        # the robot stopped for the operator's cancel: the job ends there (a fault that happened
        # to meet a pending cancel ends the same way: the operator did not want the rest)
        outcome, what = JobState.cancelled, f"cancelled by {_commander(s, job, 'cancel')}; the robot stopped ({reason})"
    transition(s, job, outcome, f"machine:{machine_id}", f"{what} (layers done {job.layers_done})",
               print_token=None, print_lease_until=None, print_command=None,
               resume_from=job.layers_done, print_detail={**(detail or {}), "reason": reason,
                                                          "layers_done": job.layers_done})
    _machine_after_end(s, machine_id, outcome)
    return job


def _commander(s: Session, job: Job, cmd: str) -> str:
    """Who asked for the pending print command (the key id of its request), for the history."""
    ev = s.scalars(select(JobEvent).where(JobEvent.job_id == job.id, JobEvent.detail == f"{cmd} requested")
                   .order_by(JobEvent.id.desc()).limit(1)).first()
    return f"operator {ev.actor}" if ev is not None else "an operator"


def _machine_after_end(s: Session, machine_id: str, outcome: JobState, only_if_on: str | None = None) -> None:
    """The machine after a run's end: ``fault`` after an abort, else ``idle``, with no job. A
    late report (``only_if_on``) leaves a machine that has moved on to another job alone."""
    m = s.get(Machine, machine_id)
    if m is None or (only_if_on is not None and m.job_id not in (None, only_if_on)):
        return
    m.state = "fault" if outcome == JobState.aborted else "idle"
    m.job_id, m.last_seen = None, utcnow()


def plate_cleared(s: Session, m: Machine, actor: str) -> Machine:
    """An operator confirms the machine's plate is clear (the last part removed). Refused while
    the plate's job may still continue on it (printing, or released / interrupted / aborted: a
    resume would print its next layer onto an empty plate): cancel that job first."""
    if m.plate_job_id is not None:
        job = s.get(Job, m.plate_job_id)
        if job is not None and job.state == JobState.printing.value and job.machine_id == m.id:
            raise Conflict(f"machine {m.id} is printing job {job.id}: its plate is not clear",
                           code="machine_printing", job_id=job.id)
        if job is not None and job.state in (JobState.released.value, JobState.interrupted.value,
                                             JobState.aborted.value):
            raise Conflict(f"job {job.id} on the plate of machine {m.id} is {job.state} and could still be resumed "
                           "there: cancel it first (or resume it)", code="plate_job_resumable", job_id=job.id,
                           state=job.state)
        if job is not None:
            note_request(s, job, actor, f"plate of machine {m.id} confirmed clear")
    m.plate_job_id = None
    return m


def resume(s: Session, job: Job, actor: str, from_layer: int | None, target: str | None) -> Job:
    """Release an interrupted or aborted job again, to continue at ``from_layer`` (default: the
    first layer not reported done). The agent approaches that layer from clearance."""
    if job.state not in (JobState.interrupted.value, JobState.aborted.value):
        raise Conflict(f"job {job.id} is {job.state}: only an interrupted or aborted job can be resumed",
                       state=job.state)
    total = (job.summary or {}).get("layers") or 0
    uncertain = uncertain_layer(job)
    if from_layer is None and uncertain is not None:
        raise Conflict(f"the robot stopped during the last motion of layer {uncertain}: that layer may be complete. "
                       f"Look at the part, then resume with from_layer {uncertain} (print it again) or "
                       f"{uncertain + 1} (skip it)", code="resume_layer_uncertain", uncertain_layer=uncertain)
    start = job.layers_done if from_layer is None else from_layer
    if not 0 <= start < max(total, 1):
        raise Unprocessable(f"from_layer must lie in 0..{total - 1}", code="from_layer_invalid")
    if start < job.layers_done:
        raise Conflict(f"layers 0..{job.layers_done - 1} of job {job.id} were executed already; resuming at "
                       f"layer {start} would print layers twice", code="layers_already_executed",
                       layers_done=job.layers_done)
    transition(s, job, JobState.released, actor, f"resume from layer {start}", resume_from=start,
               released_to=target or job.released_to, released_at=utcnow())
    return job


def uncertain_layer(job: Job) -> int | None:
    """The layer an agent reported as maybe complete (it restarted during the layer's last
    motion; spec: when in doubt, a person decides), if it is the next one to print."""
    d = job.print_detail or {}
    k = d.get("uncertain_layer", ((d.get("late_report") or {}).get("detail") or {}).get("uncertain_layer"))
    return k if isinstance(k, int) and not isinstance(k, bool) and k == job.layers_done else None


def lapse_leases(s: Session, now: datetime | None = None) -> list[str]:
    """Printing jobs whose agent stopped renewing: ``interrupted`` (never handed to another robot)."""
    now = now or utcnow()
    out = []
    for job in s.scalars(select(Job).where(Job.state == JobState.printing.value, Job.print_lease_until < now)
                         .with_for_update(skip_locked=True)):
        transition(s, job, JobState.interrupted, "reconciler",
                   f"machine {job.machine_id} stopped renewing its lease; interrupted at layer {job.layers_done}",
                   print_token=None, print_lease_until=None, resume_from=job.layers_done,
                   print_detail={"reason": "lease lapsed", "layers_done": job.layers_done,
                                 "lapsed_claim": _claim_digest(job.print_token or "")})
        m = s.get(Machine, job.machine_id) if job.machine_id else None
        if m is not None and m.job_id == job.id:      # silent: not printing it any more, as far as we know
            m.state, m.job_id = "offline", None
        out.append(job.id)
    return out



