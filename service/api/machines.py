"""/v1/machines and the execution endpoints of the machine agent; operator commands."""
from __future__ import annotations

from fastapi import APIRouter, Response
from sqlalchemy import select

from .. import jobs as crud
from .. import machines as mx
from ..auth import require
from ..db import session_scope
from ..errors import NotFound
from ..models import Job, JobState, Machine, Role
from ..schemas import (
    Claim,
    ErrorBody,
    JobDetail,
    JobPublic,
    LeaseRequest,
    LeaseState,
    MachineHeartbeat,
    MachinePublic,
    MachineRegister,
    PrintCommand,
    PrintFinish,
    PrintProgress,
    ResumeRequest,
)
from .deps import Caller, Ctx
from .jobs import _detail

router = APIRouter(tags=["machines"])
E = {401: {"model": ErrorBody, "description": "missing or invalid API key"},
     403: {"model": ErrorBody, "description": "the key's role may not do this, or the machine is another key's"},
     404: {"model": ErrorBody, "description": "no such machine or job"},
     409: {"model": ErrorBody, "description": "the job's state or the claim does not allow this"},
     422: {"model": ErrorBody, "description": "invalid input"}}


@router.post("/machines", response_model=MachinePublic, responses=E, summary="Register (or update) a machine")
def register_machine(ctx: Ctx, caller: Caller, body: MachineRegister) -> MachinePublic:
    """The first registration binds the machine id to the calling machine key."""
    require(caller, Role.machine)
    with session_scope(ctx.db) as s:
        return MachinePublic.of(mx.register(s, caller.key_id, body.machine_id, body.pool, body.info,
                                            admin=caller.role == Role.admin))


@router.get("/machines", response_model=list[MachinePublic], responses=E, summary="Machines and what they do")
def list_machines(ctx: Ctx, caller: Caller) -> list[MachinePublic]:
    require(caller, Role.operator, Role.machine)
    with session_scope(ctx.db, write=False) as s:
        q = select(Machine).order_by(Machine.id)
        if not caller.has(Role.operator):
            q = q.where(Machine.key_id == caller.key_id)
        return [MachinePublic.of(m) for m in s.scalars(q)]


@router.post("/machines/{machine_id}/heartbeat", response_model=MachinePublic, responses=E,
             summary="The agent is alive; its state and current job/layer")
def machine_heartbeat(ctx: Ctx, caller: Caller, machine_id: str, body: MachineHeartbeat) -> MachinePublic:
    require(caller, Role.machine)
    with session_scope(ctx.db) as s:
        m = mx.get_own(s, caller.key_id, machine_id, admin=caller.role == Role.admin)
        return MachinePublic.of(mx.heartbeat(s, m, body.state, body.job_id, body.layer, body.info))


@router.post("/machines/{machine_id}/claim", response_model=Claim,
             responses={204: {"description": "nothing released to this machine or its pool"}, **E},
             summary="Claim the next job released to this machine (atomic: one agent wins)")
def claim_job(ctx: Ctx, caller: Caller, machine_id: str, response: Response):
    require(caller, Role.machine)
    with session_scope(ctx.db) as s:
        m = mx.get_own(s, caller.key_id, machine_id, admin=caller.role == Role.admin)
        got = mx.claim_next(s, m, plate_confirm=ctx.settings.plate_confirm)
        if got is None:
            return Response(status_code=204)
        job, token = got
        return Claim(job=_detail(s, job), token=token, lease_seconds=mx.PRINT_LEASE_S, resume_from=job.resume_from)


@router.post("/machines/{machine_id}/plate-cleared", response_model=MachinePublic, responses=E,
             summary="Confirm the machine's plate clear (operators): it may take a new job")
def machine_plate_cleared(ctx: Ctx, caller: Caller, machine_id: str) -> MachinePublic:
    """After a print (done, aborted, cancelled or interrupted) the part stays on the plate and
    the machine takes no other job until an operator has removed it and confirmed here (a
    resume of that same job needs no confirmation). 409 while the machine prints."""
    require(caller, Role.operator)
    with session_scope(ctx.db) as s:
        m = s.get(Machine, machine_id)
        if m is None:
            raise NotFound(f"no machine {machine_id[:64]!r}", code="machine_not_found")
        return MachinePublic.of(mx.plate_cleared(s, m, caller.key_id))


def _job_for_machine(s, caller, job_id: str, machine_id: str) -> Job:
    mx.get_own(s, caller.key_id, machine_id, admin=caller.role == Role.admin)
    return crud.get_visible(s, job_id, caller)


@router.post("/jobs/{job_id}/lease", response_model=LeaseState, responses=E,
             summary="Renew the claim's lease; returns an operator's pending command")
def renew_lease(ctx: Ctx, caller: Caller, job_id: str, body: LeaseRequest) -> LeaseState:
    require(caller, Role.machine)
    with session_scope(ctx.db) as s:
        _job_for_machine(s, caller, job_id, body.machine_id)
        job = mx.renew(s, job_id, body.token, body.machine_id)
        return LeaseState(lease_until=job.print_lease_until, command=job.print_command)


@router.post("/jobs/{job_id}/progress", response_model=LeaseState, responses=E,
             summary="Report layers executed (renews the lease)")
def print_progress(ctx: Ctx, caller: Caller, job_id: str, body: PrintProgress) -> LeaseState:
    require(caller, Role.machine)
    with session_scope(ctx.db) as s:
        _job_for_machine(s, caller, job_id, body.machine_id)
        job = mx.report_progress(s, job_id, body.token, body.machine_id, body.layers_done, body.detail)
        return LeaseState(lease_until=job.print_lease_until, command=job.print_command)


@router.post("/jobs/{job_id}/finish", response_model=JobPublic, responses=E,
             summary="End the claim: done, aborted (with the reason) or interrupted")
def print_finish(ctx: Ctx, caller: Caller, job_id: str, body: PrintFinish) -> JobPublic:
    require(caller, Role.machine)
    with session_scope(ctx.db) as s:
        _job_for_machine(s, caller, job_id, body.machine_id)
        job = mx.finish(s, job_id, body.token, body.machine_id, JobState(body.outcome), body.reason,
                        body.layers_done, body.detail)
        return JobPublic.of(job)


@router.post("/jobs/{job_id}/command", response_model=JobPublic, responses=E,
             summary="Pause, resume or cancel a printing job (operators)")
def print_command(ctx: Ctx, caller: Caller, job_id: str, body: PrintCommand) -> JobPublic:
    require(caller, Role.operator)
    with session_scope(ctx.db) as s:
        job = crud.get_visible(s, job_id, caller)
        return JobPublic.of(mx.command(s, job, body.command, caller.key_id))


@router.post("/jobs/{job_id}/resume", response_model=JobDetail, responses=E,
             summary="Release an interrupted or aborted job again, from a layer (operators)")
def resume_job(ctx: Ctx, caller: Caller, job_id: str, body: ResumeRequest) -> JobDetail:
    require(caller, Role.operator)
    if body.machine and body.pool:
        from ..errors import Unprocessable
        raise Unprocessable("give at most one of machine or pool", code="invalid_request")
    target = f"machine:{body.machine}" if body.machine else (f"pool:{body.pool}" if body.pool else None)
    with session_scope(ctx.db) as s:
        job = crud.get_visible(s, job_id, caller)
        mx.resume(s, job, caller.key_id, body.from_layer, target)
        return _detail(s, job)
