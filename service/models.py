"""SQLAlchemy 2 models: the database is the source of truth for jobs (not the broker).

Times are timezone-aware UTC. A job's ``state`` changes only through
:mod:`service.jobs`, which records every transition in ``job_events`` with its actor.
"""
from __future__ import annotations

import enum
from datetime import UTC, datetime
from typing import Any

from sqlalchemy import JSON, BigInteger, Boolean, DateTime, Float, ForeignKey, Index, Integer, String, Text, UniqueConstraint
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column
from sqlalchemy.types import TypeDecorator


def utcnow() -> datetime:
    return datetime.now(UTC)


class UTCDateTime(TypeDecorator):
    """Stores UTC; always returns aware datetimes (SQLite keeps no zone)."""

    impl = DateTime(timezone=True)
    cache_ok = True

    def process_bind_param(self, value, dialect):
        if value is not None and value.tzinfo is None:
            value = value.replace(tzinfo=UTC)
        return value

    def process_result_value(self, value, dialect):
        if value is not None and value.tzinfo is None:
            value = value.replace(tzinfo=UTC)
        return value


class Base(DeclarativeBase):
    type_annotation_map = {dict[str, Any]: JSON, datetime: UTCDateTime}


class Role(enum.StrEnum):
    submitter = "submitter"
    operator = "operator"
    machine = "machine"
    admin = "admin"


class JobState(enum.StrEnum):
    queued = "queued"
    running = "running"
    succeeded = "succeeded"
    failed = "failed"
    cancelled = "cancelled"
    released = "released"          # a succeeded plan handed to a machine (or pool) by an operator
    printing = "printing"          # claimed by a machine agent under a lease
    done = "done"                  # printed to the last layer
    aborted = "aborted"            # the agent stopped on a fault (or an operator's cancel); needs an operator
    interrupted = "interrupted"    # the agent's lease lapsed or it restarted mid-print; needs an operator


FINAL_PLANNING = {JobState.succeeded, JobState.failed, JobState.cancelled}


class ApiKey(Base):
    __tablename__ = "api_keys"

    id: Mapped[str] = mapped_column(String(16), primary_key=True)       # public part of the key
    name: Mapped[str] = mapped_column(String(100))
    role: Mapped[str] = mapped_column(String(16))
    secret_hash: Mapped[str] = mapped_column(String(64))                 # sha256 hex of the secret part
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    revoked_at: Mapped[datetime | None] = mapped_column(default=None)
    # a machine key's assignment by an operator: the one machine id it may register, and its pools
    machine_id: Mapped[str | None] = mapped_column(String(64), default=None)
    pools: Mapped[list[str] | None] = mapped_column(JSON, default=None)


class Job(Base):
    __tablename__ = "jobs"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    state: Mapped[str] = mapped_column(String(16), index=True)
    created_at: Mapped[datetime] = mapped_column(default=utcnow, index=True)
    updated_at: Mapped[datetime] = mapped_column(default=utcnow, index=True)   # the UI's change feed
    version: Mapped[int] = mapped_column(Integer, default=0)             # bumped on every change (SSE)
    owner: Mapped[str] = mapped_column(String(16), index=True)           # API key id ("local" keyless)
    name: Mapped[str] = mapped_column(String(200))                       # display name of the upload
    mesh_sha256: Mapped[str] = mapped_column(String(64))
    mesh_size: Mapped[int] = mapped_column(BigInteger)
    mesh_format: Mapped[str] = mapped_column(String(8))
    params: Mapped[dict[str, Any]] = mapped_column(JSON)
    machine: Mapped[dict[str, Any] | None] = mapped_column(JSON, default=None)
    idempotency_key: Mapped[str | None] = mapped_column(String(200), default=None)
    request_hash: Mapped[str | None] = mapped_column(String(64), default=None)
    webhook_url: Mapped[str | None] = mapped_column(String(2000), default=None)

    stage: Mapped[str | None] = mapped_column(String(32), default=None)
    progress: Mapped[float] = mapped_column(Float, default=0.0)           # overall 0..1
    stages: Mapped[dict[str, Any]] = mapped_column(JSON, default=dict)   # stage -> {fraction, message, seconds}
    error_code: Mapped[str | None] = mapped_column(String(64), default=None)
    error_message: Mapped[str | None] = mapped_column(Text, default=None)
    error_details: Mapped[dict[str, Any] | None] = mapped_column(JSON, default=None)
    summary: Mapped[dict[str, Any] | None] = mapped_column(JSON, default=None)

    attempts: Mapped[int] = mapped_column(Integer, default=0)
    run_token: Mapped[str | None] = mapped_column(String(32), default=None)   # the live attempt's token
    worker: Mapped[str | None] = mapped_column(String(200), default=None)
    lease_until: Mapped[datetime | None] = mapped_column(default=None, index=True)
    cancel_requested: Mapped[bool] = mapped_column(Boolean, default=False)
    enqueued_at: Mapped[datetime | None] = mapped_column(default=None)
    enqueue_count: Mapped[int] = mapped_column(Integer, default=0)
    started_at: Mapped[datetime | None] = mapped_column(default=None)
    finished_at: Mapped[datetime | None] = mapped_column(default=None)

    released_to: Mapped[str | None] = mapped_column(String(100), default=None)    # "machine:<id>" or "pool:<name>"
    released_at: Mapped[datetime | None] = mapped_column(default=None)
    purged_at: Mapped[datetime | None] = mapped_column(default=None)              # artefacts removed by retention

    # execution on a machine (issue #5): one agent holds the job under a lease
    machine_id: Mapped[str | None] = mapped_column(String(64), default=None, index=True)
    print_token: Mapped[str | None] = mapped_column(String(32), default=None)
    print_lease_until: Mapped[datetime | None] = mapped_column(default=None)
    layers_done: Mapped[int] = mapped_column(Integer, default=0)                  # layers 0..n-1 executed
    resume_from: Mapped[int] = mapped_column(Integer, default=0)                  # first layer of the next run
    print_command: Mapped[str | None] = mapped_column(String(16), default=None)  # pause / resume / cancel
    print_detail: Mapped[dict[str, Any] | None] = mapped_column(JSON, default=None)   # where it stopped, why

    __table_args__ = (UniqueConstraint("owner", "idempotency_key", name="uq_jobs_owner_idempotency"),)


class JobEvent(Base):
    __tablename__ = "job_events"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id", ondelete="CASCADE"), index=True)
    at: Mapped[datetime] = mapped_column(default=utcnow)
    from_state: Mapped[str | None] = mapped_column(String(16))
    to_state: Mapped[str] = mapped_column(String(16))
    actor: Mapped[str] = mapped_column(String(200))
    detail: Mapped[str | None] = mapped_column(Text, default=None)


class Artefact(Base):
    __tablename__ = "artefacts"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id", ondelete="CASCADE"), index=True)
    name: Mapped[str] = mapped_column(String(64))
    filename: Mapped[str] = mapped_column(String(128))
    sha256: Mapped[str] = mapped_column(String(64), index=True)
    size: Mapped[int] = mapped_column(BigInteger)
    content_type: Mapped[str] = mapped_column(String(100))
    created_at: Mapped[datetime] = mapped_column(default=utcnow)

    __table_args__ = (UniqueConstraint("job_id", "name", name="uq_artefacts_job_name"),)


class Machine(Base):
    """A machine agent and its robot, as last reported."""

    __tablename__ = "machines"

    id: Mapped[str] = mapped_column(String(64), primary_key=True)
    pool: Mapped[str | None] = mapped_column(String(64), default=None, index=True)
    key_id: Mapped[str] = mapped_column(String(16))                  # the machine key bound to it
    state: Mapped[str] = mapped_column(String(16), default="idle")   # idle, printing, paused, fault, offline
    job_id: Mapped[str | None] = mapped_column(String(32), default=None)
    layer: Mapped[int | None] = mapped_column(Integer, default=None)
    #: the job whose part may still be on the plate (set when the machine claims a job; an
    #: operator's "plate cleared" resets it): no other job is claimed meanwhile
    plate_job_id: Mapped[str | None] = mapped_column(String(32), default=None)
    info: Mapped[dict[str, Any]] = mapped_column(JSON, default=dict)
    registered_at: Mapped[datetime] = mapped_column(default=utcnow)
    last_seen: Mapped[datetime] = mapped_column(default=utcnow)


class FanoutChunk(Base):
    """One piece of a fanned-out stage; claimed by any worker (the job's own worker included)."""

    __tablename__ = "fanout_chunks"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id", ondelete="CASCADE"), index=True)
    run_token: Mapped[str] = mapped_column(String(32))
    stage: Mapped[str] = mapped_column(String(32))
    index: Mapped[int] = mapped_column(Integer)
    state: Mapped[str] = mapped_column(String(16), default="pending")        # pending, running, done
    worker: Mapped[str | None] = mapped_column(String(200), default=None)
    lease_until: Mapped[datetime | None] = mapped_column(default=None)
    result_key: Mapped[str | None] = mapped_column(String(200), default=None)

    __table_args__ = (UniqueConstraint("run_token", "stage", "index", name="uq_chunks_run_stage_index"),)


class MqttCursor(Base):
    """The MQTT publisher's place in the job event log (one row): the last event it published, and
    the lease of the process publishing now (one at a time, so the messages keep their order)."""

    __tablename__ = "mqtt_cursor"

    name: Mapped[str] = mapped_column(String(32), primary_key=True)
    event_id: Mapped[int] = mapped_column(BigInteger, default=0)
    owner: Mapped[str | None] = mapped_column(String(200), default=None)
    lease_until: Mapped[datetime | None] = mapped_column(default=None)
    updated_at: Mapped[datetime] = mapped_column(default=utcnow)


class WebhookDelivery(Base):
    """Outbox of webhook calls: written in the same transaction as the state change."""

    __tablename__ = "webhook_deliveries"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id", ondelete="CASCADE"), index=True)
    url: Mapped[str] = mapped_column(String(2000))
    event: Mapped[str] = mapped_column(String(32))
    payload: Mapped[dict[str, Any]] = mapped_column(JSON)
    state: Mapped[str] = mapped_column(String(16), default="pending")        # pending, delivered, failed
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    next_at: Mapped[datetime] = mapped_column(default=utcnow)
    last_error: Mapped[str | None] = mapped_column(Text, default=None)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    delivered_at: Mapped[datetime | None] = mapped_column(default=None)


Index("ix_webhook_pending", WebhookDelivery.state, WebhookDelivery.next_at)
