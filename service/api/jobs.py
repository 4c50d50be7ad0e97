"""/v1/jobs: submit, list, detail, transitions, live progress (SSE), cancel, release."""
from __future__ import annotations

import asyncio
import base64
import hashlib
import json
from datetime import UTC, datetime
from typing import Annotated

from fastapi import APIRouter, File, Form, Header, Query, Request, Response, UploadFile
from fastapi.responses import StreamingResponse
from sqlalchemy import select
from sqlalchemy.exc import IntegrityError

from .. import jobs as crud
from ..access import job_visible
from ..auth import Principal, require
from ..db import fetch_one, session_scope
from ..errors import NotFound, PayloadTooLarge, Unprocessable
from ..intake_pool import IntakePool, intake_pool
from ..models import Artefact, Job, JobEvent, JobState, Role, utcnow
from ..schemas import (
    ArtefactPublic,
    ErrorBody,
    ErrorInfo,
    JobDetail,
    JobList,
    JobPublic,
    JobStatus,
    ReleaseRequest,
    TransitionPublic,
)
from ..uploads import parse_machine_field, parse_params_field
from .deps import Caller, Context, Ctx

router = APIRouter(prefix="/jobs", tags=["jobs"])

E = {401: {"model": ErrorBody, "description": "missing or invalid API key"},
     403: {"model": ErrorBody, "description": "the key's role may not do this"}}
E404 = {404: {"model": ErrorBody, "description": "no such job (or not yours)"}}
E409 = {409: {"model": ErrorBody, "description": "the job's state does not allow this"}}
E422 = {422: {"model": ErrorBody, "description": "invalid input (code says what)"}}
FINAL = {JobState.succeeded.value, JobState.failed.value, JobState.cancelled.value}


def _detail(s, job: Job) -> JobDetail:
    arts = s.scalars(select(Artefact).where(Artefact.job_id == job.id).order_by(Artefact.id))
    return JobDetail(**JobPublic.of(job).model_dump(), artefacts=[ArtefactPublic.of(a) for a in arts])


def _request_hash(mesh_sha: str, params: dict, machine: dict | None, webhook: str | None, name: str) -> str:
    doc = json.dumps({"mesh": mesh_sha, "params": params, "machine": machine, "webhook": webhook, "name": name},
                     sort_keys=True, default=str)
    return hashlib.sha256(doc.encode()).hexdigest()


@router.post("", status_code=201, response_model=JobDetail,
             responses={200: {"model": JobDetail, "description": "an earlier submission with this Idempotency-Key"},
                        413: {"model": ErrorBody, "description": "upload over the size cap"},
                        429: {"model": ErrorBody, "description": "the key's quota is used up (Retry-After)"},
                        503: {"model": ErrorBody, "description": "intake_busy: every upload place is taken "
                                                                 "(Retry-After); or the database or store is down"},
                        **E, **E422},
             summary="Submit a mesh for planning")
def submit_job(ctx: Ctx, caller: Caller, response: Response,
               file: Annotated[UploadFile, File(description="the mesh: STL, OBJ, PLY, OFF or 3MF")],
               params: Annotated[str | None, Form(description="JSON object of plan parameters (spec §3a)")] = None,
               machine: Annotated[str | None, Form(description="JSON machine configuration (optional)")] = None,
               webhook_url: Annotated[str | None, Form(description="HTTPS URL called on state changes")] = None,
               name: Annotated[str | None, Form(max_length=200, description="display name")] = None,
               idempotency_key: Annotated[str | None, Header(max_length=200)] = None) -> JobDetail:
    """Validate the mesh and parameters fully, store the mesh, record the job, then enqueue it.

    Nothing is stored when any check fails. With an ``Idempotency-Key``, repeating the same
    request returns the first job (200); the same key with a different request is a 422.
    """
    require(caller, Role.submitter, Role.operator)
    pool = intake_pool(ctx.settings)
    with pool.admitted():          # at most intake_queue uploads hold a request thread (503 intake_busy beyond)
        return _submit(ctx, caller, response, pool, file, params, machine, webhook_url, name, idempotency_key)


def _submit(ctx: Context, caller: Principal, response: Response, pool: IntakePool, file: UploadFile,
            params: str | None, machine: str | None, webhook_url: str | None, name: str | None,
            idempotency_key: str | None) -> JobDetail:
    cap = ctx.settings.max_upload_bytes
    data = file.file.read(cap + 1)
    if len(data) > cap:
        raise PayloadTooLarge(f"the upload exceeds the cap of {cap / 2**20:.0f} MiB", limit=cap)
    p = parse_params_field(params)
    params_doc = p.model_dump(mode="json", exclude_defaults=True)
    machine_doc = parse_machine_field(machine)
    if webhook_url:
        from ..webhooks import check_webhook_url
        webhook_url = check_webhook_url(webhook_url, ctx.settings)
    mesh_sha = hashlib.sha256(data).hexdigest()
    if idempotency_key is not None and not idempotency_key.strip():
        raise Unprocessable("Idempotency-Key must not be empty", code="idempotency_key_invalid")
    rhash = _request_hash(mesh_sha, params_doc, machine_doc, webhook_url, name or file.filename or "")
    if idempotency_key:
        with session_scope(ctx.db, write=False) as s:
            old = crud.find_idempotent(s, caller.key_id, idempotency_key)
            if old is not None:
                return _replay(s, old, rhash, response)
    st = ctx.settings
    over = [f"{name} = {val} (the service allows {cap})" for name, val, cap in (
        ("max_layers", p.max_layers, st.max_job_layers), ("max_faces", p.max_faces, st.max_job_faces),
        ("build_volume", max(p.build_volume), st.max_job_extent),
        ("geodesic_threshold", p.geodesic_threshold or 0.0, st.max_job_extent)) if val > cap]
    over += [f"{name} = {val:g} (the service allows {floor:g} and up)" for name, val, floor in (
        ("search_tolerance", p.search_tolerance, st.min_job_search_tolerance),
        ("layer_thickness_min", p.k_min, st.min_job_layer_thickness)) if val < floor]
    if over:
        raise Unprocessable("parameters over this service's limits: " + "; ".join(over), code="params_over_limit")
    if caller.role != Role.admin:                            # admins are exempt from the quota
        with session_scope(ctx.db, write=False) as s:
            crud.check_quota(s, caller.key_id, st.submit_per_minute, st.max_active_jobs)
    up = pool.check(data, file.filename, p)
    ctx.store.put_bytes(data)
    display = (name or up.filename or "mesh").strip()[:200] or "mesh"
    try:
        with session_scope(ctx.db) as s:
            job = crud.create_job(s, owner=caller.key_id, name=display, mesh_sha256=up.sha256, mesh_size=up.size,
                                  mesh_format=up.format, params=params_doc, machine=machine_doc,
                                  idempotency_key=idempotency_key, request_hash=rhash, webhook_url=webhook_url)
            s.add(Artefact(job_id=job.id, name="mesh", filename=f"mesh.{up.format}", sha256=up.sha256, size=up.size,
                           content_type="application/octet-stream", created_at=utcnow()))
            job_id = job.id
    except IntegrityError:
        if not idempotency_key:
            raise
        with session_scope(ctx.db, write=False) as s:          # a concurrent twin won the race
            old = crud.find_idempotent(s, caller.key_id, idempotency_key)
            return _replay(s, old, rhash, response)
    from worker.dispatch import enqueue_plan
    enqueue_plan(ctx.celery, ctx.db, job_id)                     # after the commit; a miss is re-sent later
    response.headers["Location"] = f"/v1/jobs/{job_id}"
    with session_scope(ctx.db, write=False) as s:
        return _detail(s, s.get(Job, job_id))


def _replay(s, old: Job, rhash: str, response: Response) -> JobDetail:
    if old.request_hash != rhash:
        raise Unprocessable("this Idempotency-Key was used for a different request", code="idempotency_key_reused",
                            job_id=old.id)
    response.status_code = 200
    response.headers["Location"] = f"/v1/jobs/{old.id}"
    return _detail(s, old)


def _cursor(c: str | None) -> tuple[datetime, str] | None:
    if not c:
        return None
    try:
        at, jid = base64.urlsafe_b64decode(c.encode() + b"==").decode().split("|", 1)
        return datetime.fromisoformat(at), jid
    except Exception:
        raise Unprocessable("invalid cursor", code="cursor_invalid") from None


@router.get("", response_model=JobList, responses={**E, **E422}, summary="List jobs (newest first)")
def list_jobs(ctx: Ctx, caller: Caller,
              state: Annotated[list[JobState] | None, Query(description="filter by state (repeatable)")] = None,
              owner: Annotated[str | None, Query(max_length=16, description="key id (operators)")] = None,
              created_after: datetime | None = None, created_before: datetime | None = None,
              limit: Annotated[int, Query(ge=1, le=200)] = 50,
              cursor: Annotated[str | None, Query(max_length=200)] = None) -> JobList:
    """Submitters see their own jobs; operators and admins see all."""
    require(caller, Role.submitter, Role.operator, Role.machine)
    cur = _cursor(cursor)
    with session_scope(ctx.db, write=False) as s:
        rows = crud.list_jobs(s, caller, state=[x.value for x in state] if state else None, owner=owner,
                              created_after=created_after, created_before=created_before, limit=limit + 1,
                              cursor=cur)
        nxt = None
        if len(rows) > limit:
            rows = rows[:limit]
            last = rows[-1]
            nxt = base64.urlsafe_b64encode(f"{last.created_at.isoformat()}|{last.id}".encode()).decode().rstrip("=")
        return JobList(data=[JobPublic.of(j) for j in rows], next_cursor=nxt)


@router.get("/{job_id}", response_model=JobDetail, responses={**E, **E404}, summary="Job state, progress and artefacts")
def get_job(ctx: Ctx, caller: Caller, job_id: str) -> JobDetail:
    require(caller, Role.submitter, Role.operator, Role.machine)
    with session_scope(ctx.db, write=False) as s:
        return _detail(s, crud.get_visible(s, job_id, caller))


_STATUS_SQL = ("SELECT id, state, progress, stage, version, updated_at, cancel_requested, error_code, error_message, "
               "owner, released_to, machine_id FROM jobs WHERE id = {p}")


def _machines_of(db_url: str, caller) -> list[tuple[str, str | None]]:
    with session_scope(db_url, write=False) as s:
        return crud.machines_of_key(s, caller)


def _status_row(db_url: str, job_id: str):
    return fetch_one(db_url, _STATUS_SQL, (job_id,))


@router.get("/{job_id}/status", response_model=JobStatus, responses={**E, **E404},
            summary="Job state and progress only (cheap, for polling)")
async def get_status(ctx: Ctx, caller: Caller, job_id: str) -> Response:
    """One primary-key read of a few columns. It runs on the event loop (~15 µs on SQLite, a
    loopback round trip on PostgreSQL): a thread hop would cost more than the query."""
    require(caller, Role.submitter, Role.operator, Role.machine)
    row = _status_row(ctx.db, job_id) if len(job_id) <= 32 else None
    # the one access rule (service/access.py); a machine key's machines are read only for machine keys
    machines = await asyncio.to_thread(_machines_of, ctx.db, caller) if caller.role == Role.machine and row else ()
    if row is None or not job_visible(caller, row[9], row[10], row[11], machines):
        raise NotFound(f"no job {job_id[:40]!r}", code="job_not_found")
    jid, state, progress, stage, version, updated, cancel, ecode, emsg = row[:9]
    if isinstance(updated, str):
        updated = datetime.fromisoformat(updated)
    if updated.tzinfo is None:
        updated = updated.replace(tzinfo=UTC)
    st = JobStatus(id=jid, state=state, progress=min(max(progress or 0.0, 0.0), 1.0), stage=stage, version=version,
                   updated_at=updated, cancel_requested=bool(cancel),
                   error=ErrorInfo(code=ecode, message=emsg or "") if ecode else None)
    return Response(st.model_dump_json(), media_type="application/json")


@router.get("/{job_id}/transitions", response_model=list[TransitionPublic], responses={**E, **E404},
            summary="Every state change with time and actor")
def get_transitions(ctx: Ctx, caller: Caller, job_id: str) -> list[TransitionPublic]:
    require(caller, Role.submitter, Role.operator, Role.machine)
    with session_scope(ctx.db, write=False) as s:
        crud.get_visible(s, job_id, caller)
        evs = s.scalars(select(JobEvent).where(JobEvent.job_id == job_id).order_by(JobEvent.id))
        return [TransitionPublic.of(e) for e in evs]


@router.get("/{job_id}/events", responses={200: {"content": {"text/event-stream": {}},
                                                 "description": "Server-Sent Events: `progress` on every change, "
                                                                "`end` when the job is final"}, **E, **E404},
            response_class=StreamingResponse, summary="Live progress as Server-Sent Events")
async def stream_events(ctx: Ctx, caller: Caller, request: Request, job_id: str,
                        max_seconds: Annotated[float, Query(gt=0, le=86400)] = 3600.0):
    """Each event's ``data`` is the job as in ``GET /v1/jobs/{id}``; ``id`` is its version."""
    require(caller, Role.submitter, Role.operator, Role.machine)

    def snapshot() -> tuple[int, str, str]:
        with session_scope(ctx.db, write=False) as s:
            job = crud.get_visible(s, job_id, caller)
            return job.version, job.state, JobPublic.of(job).model_dump_json()

    first = await asyncio.to_thread(snapshot)          # 404 before the stream starts

    async def gen():
        version, state, body = first
        yield f"id: {version}\nevent: progress\ndata: {body}\n\n"
        loop = asyncio.get_running_loop()
        t_end = loop.time() + max_seconds
        last_beat = loop.time()
        while state not in FINAL and loop.time() < t_end:
            if await request.is_disconnected():
                return
            await asyncio.sleep(ctx.settings.sse_poll_seconds)
            try:
                v, state, body = await asyncio.to_thread(snapshot)
            except NotFound:
                return
            if v != version:
                version = v
                yield f"id: {version}\nevent: progress\ndata: {body}\n\n"
            elif loop.time() - last_beat > 15:
                last_beat = loop.time()
                yield ": keep-alive\n\n"
        if state in FINAL:
            yield f"id: {version}\nevent: end\ndata: {body}\n\n"

    return StreamingResponse(gen(), media_type="text/event-stream",
                             headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"})


@router.post("/{job_id}/cancel", status_code=202, response_model=JobPublic, responses={**E, **E404, **E409},
             summary="Cancel a queued or running job")
def cancel_job(ctx: Ctx, caller: Caller, job_id: str) -> JobPublic:
    """A queued job is cancelled at once; a running one stops at its next progress step
    (``cancel_requested`` is true until then)."""
    require(caller, Role.submitter, Role.operator)
    with session_scope(ctx.db) as s:
        job = crud.get_visible(s, job_id, caller)
        crud.request_cancel(s, job, caller.key_id, operator=caller.has(Role.operator))
        return JobPublic.of(job)


@router.post("/{job_id}/release", response_model=JobPublic, responses={**E, **E404, **E409, **E422},
             summary="Release a succeeded plan to a machine or a machine pool (operators)")
def release_job(ctx: Ctx, caller: Caller, job_id: str, body: ReleaseRequest) -> JobPublic:
    require(caller, Role.operator)
    with session_scope(ctx.db) as s:
        job = crud.get_visible(s, job_id, caller)
        crud.release(s, job, body.target, caller.key_id)
        return JobPublic.of(job)
