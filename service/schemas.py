"""Pydantic models of the HTTP API (request and response bodies)."""
from __future__ import annotations

from datetime import UTC, datetime
from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from .models import Artefact, Job, JobEvent


class ErrorInfo(BaseModel):
    code: str = Field(description="stable, machine-readable error code")
    message: str = Field(description="what went wrong, for people")
    details: dict[str, Any] = Field(default_factory=dict)


class ErrorBody(BaseModel):
    """The body of every 4xx/5xx answer."""

    error: ErrorInfo


class StageProgress(BaseModel):
    fraction: float = Field(ge=0, le=1)
    message: str = ""
    seconds: float | None = Field(None, description="wall time of the finished stage, s")


class MeshInfo(BaseModel):
    sha256: str
    size: int = Field(description="bytes")
    format: str


class ArtefactPublic(BaseModel):
    name: str = Field(description="artefact name, e.g. layers, toolpath, gcode, ur5_program, report")
    filename: str
    sha256: str
    size: int = Field(description="bytes")
    content_type: str
    url: str

    @classmethod
    def of(cls, a: Artefact) -> ArtefactPublic:
        return cls(name=a.name, filename=a.filename, sha256=a.sha256, size=a.size, content_type=a.content_type,
                   url=f"/v1/jobs/{a.job_id}/artefacts/{a.name}")


class JobPublic(BaseModel):
    id: str
    state: str = Field(description="queued, running, succeeded, failed, cancelled; then released, printing, "
                                    "done, aborted, interrupted")
    name: str
    owner: str = Field(description="id of the API key that submitted the job")
    created_at: datetime
    updated_at: datetime
    started_at: datetime | None = None
    finished_at: datetime | None = None
    progress: float = Field(ge=0, le=1, description="overall fraction done")
    stage: str | None = Field(None, description="the stage running now")
    stages: dict[str, StageProgress] = Field(default_factory=dict)
    attempts: int = Field(description="runs started (a worker death costs one)")
    cancel_requested: bool = False
    error: ErrorInfo | None = None
    summary: dict[str, Any] | None = Field(None, description="plan figures once succeeded (layers, material saved, ...)")
    mesh: MeshInfo
    params: dict[str, Any]
    released_to: str | None = None
    machine_id: str | None = Field(None, description="the machine printing (or that printed) it")
    layers_done: int = Field(0, description="layers executed on the machine")
    print_detail: dict[str, Any] | None = Field(None, description="where and why a print stopped")
    version: int = Field(description="increases with every change (for polling)")

    @classmethod
    def of(cls, j: Job) -> JobPublic:
        err = ErrorInfo(code=j.error_code, message=j.error_message or "", details=j.error_details or {}) \
            if j.error_code else None
        stages = {k: StageProgress(fraction=min(max(float(v.get("fraction", 0)), 0.0), 1.0),
                                   message=str(v.get("message", "")), seconds=v.get("seconds"))
                  for k, v in (j.stages or {}).items()}
        return cls(id=j.id, state=j.state, name=j.name, owner=j.owner, created_at=j.created_at,
                   updated_at=j.updated_at, started_at=j.started_at, finished_at=j.finished_at,
                   progress=min(max(j.progress or 0.0, 0.0), 1.0), stage=j.stage, stages=stages,
                   attempts=j.attempts, cancel_requested=j.cancel_requested, error=err, summary=j.summary,
                   mesh=MeshInfo(sha256=j.mesh_sha256, size=j.mesh_size, format=j.mesh_format), params=j.params,
                   released_to=j.released_to, machine_id=j.machine_id, layers_done=j.layers_done or 0,
                   print_detail=j.print_detail, version=j.version)


class JobDetail(JobPublic):
    artefacts: list[ArtefactPublic] = Field(default_factory=list)


class JobStatus(BaseModel):
    """The few fields a poller needs (one indexed row read; see GET /v1/jobs/{id} for all)."""

    id: str
    state: str
    progress: float = Field(ge=0, le=1)
    stage: str | None = None
    version: int
    updated_at: datetime
    cancel_requested: bool = False
    error: ErrorInfo | None = None


class JobList(BaseModel):
    data: list[JobPublic]
    next_cursor: str | None = Field(None, description="pass as ?cursor= for the next page; null on the last")


class TransitionPublic(BaseModel):
    at: datetime
    from_state: str | None
    to_state: str
    actor: str
    detail: str | None = None

    @classmethod
    def of(cls, e: JobEvent) -> TransitionPublic:
        return cls(at=e.at, from_state=e.from_state, to_state=e.to_state, actor=e.actor, detail=e.detail)


class ReleaseRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    machine: str | None = Field(None, min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.\-]+$")
    pool: str | None = Field(None, min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.\-]+$")

    @model_validator(mode="after")
    def _one(self) -> ReleaseRequest:
        if (self.machine is None) == (self.pool is None):
            raise ValueError("give exactly one of machine or pool")
        return self

    @property
    def target(self) -> str:
        return f"machine:{self.machine}" if self.machine else f"pool:{self.pool}"


class WhoAmI(BaseModel):
    key_id: str
    role: str
    name: str


class Health(BaseModel):
    status: str
    checks: dict[str, str] = Field(default_factory=dict)


_ID = r"^[A-Za-z0-9_.\-]+$"
#: layer numbers are stored in INTEGER columns (PostgreSQL: 32-bit); larger ones would be a 500
MAX_LAYER = 2 ** 31 - 1


#: the largest ``info`` object an agent may send (JSON bytes): agent version, robot model, ...
MAX_INFO_BYTES = 4096


def _bounded_info(v: dict[str, Any]) -> dict[str, Any]:
    import json
    if len(json.dumps(v, separators=(",", ":"), default=str)) > MAX_INFO_BYTES:
        raise ValueError(f"info takes at most {MAX_INFO_BYTES} bytes of JSON")
    return v


class KeyAssignment(BaseModel):
    model_config = ConfigDict(extra="forbid")
    machine_id: str = Field(min_length=1, max_length=64, pattern=_ID, description="the one machine id the key registers")
    pools: list[Annotated[str, Field(min_length=1, max_length=64, pattern=_ID)]] = Field(
        default_factory=list, max_length=16, description="the pools it may register that machine in")


class KeyPublic(BaseModel):
    id: str
    name: str
    role: str
    machine_id: str | None = None
    pools: list[str] = Field(default_factory=list)
    revoked: bool = False

    @classmethod
    def of(cls, k) -> KeyPublic:
        return cls(id=k.id, name=k.name, role=k.role, machine_id=k.machine_id, pools=list(k.pools or []),
                   revoked=k.revoked_at is not None)


class MachineRegister(BaseModel):
    model_config = ConfigDict(extra="forbid")
    machine_id: str = Field(min_length=1, max_length=64, pattern=_ID)
    pool: str | None = Field(None, min_length=1, max_length=64, pattern=_ID)
    info: dict[str, Any] = Field(default_factory=dict, description="agent version, robot model, ... "
                                                                  f"(at most {MAX_INFO_BYTES} bytes of JSON)")

    _info = field_validator("info")(_bounded_info)


#: a machine not heard from (heartbeat, claim, lease renewal or progress) for this long is offline
OFFLINE_AFTER_S = 60.0


class MachinePublic(BaseModel):
    id: str
    pool: str | None
    state: str = Field(description="idle, printing, paused, fault (as the agent reports), or offline: nothing heard "
                                   f"from the agent for {OFFLINE_AFTER_S:.0f} s, or its print lease lapsed")
    job_id: str | None
    layer: int | None
    plate_job_id: str | None = Field(None, description="the job whose part may still be on the plate: the machine "
                                                       "takes no other job until an operator confirms the plate clear")
    info: dict[str, Any]
    registered_at: datetime
    last_seen: datetime

    @classmethod
    def of(cls, m) -> MachinePublic:
        seen = m.last_seen if m.last_seen.tzinfo else m.last_seen.replace(tzinfo=UTC)
        silent = (datetime.now(UTC) - seen).total_seconds() > OFFLINE_AFTER_S
        return cls(id=m.id, pool=m.pool, state="offline" if silent else m.state, job_id=m.job_id, layer=m.layer,
                   plate_job_id=m.plate_job_id, info=m.info or {}, registered_at=m.registered_at,
                   last_seen=m.last_seen)


class MachineHeartbeat(BaseModel):
    model_config = ConfigDict(extra="forbid")
    state: str = Field(pattern=r"^(idle|printing|paused|fault|offline)$")
    job_id: str | None = Field(None, max_length=32)
    layer: int | None = Field(None, ge=0, le=MAX_LAYER)
    info: dict[str, Any] = Field(default_factory=dict, description=f"at most {MAX_INFO_BYTES} bytes of JSON")

    _info = field_validator("info")(_bounded_info)


class Claim(BaseModel):
    job: JobDetail
    token: str = Field(description="the claim; every later call of the agent for this job carries it")
    lease_seconds: float
    resume_from: int = Field(description="first layer to execute (0, or where an operator resumed it)")


class LeaseRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    machine_id: str = Field(min_length=1, max_length=64, pattern=_ID)
    token: str = Field(min_length=1, max_length=32)


class LeaseState(BaseModel):
    lease_until: datetime
    command: str | None = Field(None, description="pause, resume or cancel from an operator, else null")


class PrintProgress(LeaseRequest):
    layers_done: int = Field(ge=0, le=MAX_LAYER, description="layers 0..n-1 executed")
    detail: dict[str, Any] | None = None


class PrintFinish(LeaseRequest):
    outcome: str = Field(pattern=r"^(done|aborted|interrupted)$")
    reason: str | None = Field(None, max_length=2000)
    layers_done: int | None = Field(None, ge=0, le=MAX_LAYER)
    detail: dict[str, Any] | None = Field(None, description="where it stopped: layer, segment, robot state")


class PrintCommand(BaseModel):
    model_config = ConfigDict(extra="forbid")
    command: str = Field(pattern=r"^(pause|resume|cancel)$")


class ResumeRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    from_layer: int | None = Field(None, ge=0, le=MAX_LAYER, description="default: the first layer not reported done; "
                                   "required when the agent stopped during that layer's last motion (409 resume_layer_uncertain)")
    machine: str | None = Field(None, min_length=1, max_length=64, pattern=_ID)
    pool: str | None = Field(None, min_length=1, max_length=64, pattern=_ID)
