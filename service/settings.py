"""One settings object for the service, the workers and (later) the machine agent.

Every field is read from an environment variable ``HOLLOWPRINT_<FIELD>`` (or a ``.env``
file in the working directory). The defaults are the embedded mode: everything under
``data_dir`` — a SQLite database, a local artefact folder and a filesystem broker — so one
laptop runs the whole service with no servers. Redis, PostgreSQL and S3 come in by URL.

Durations are in seconds, sizes in bytes unless a name says otherwise.
"""
from __future__ import annotations

import ipaddress
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal
from urllib.parse import urlsplit

from pydantic import Field, field_validator, model_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

DEFAULT_DATA_DIR = Path("hollowprint-data")


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="HOLLOWPRINT_", env_file=".env", extra="ignore",
                                      validate_default=True)

    # --- where things live ---------------------------------------------------------
    data_dir: Path = Field(DEFAULT_DATA_DIR, description="root of the embedded defaults (database, artefacts, broker)")
    database_url: str = Field("", description="SQLAlchemy URL; default sqlite:///<data_dir>/hollowprint.db")
    broker_url: str = Field("", description="Celery broker; default filesystem:// under <data_dir>/broker; "
                                            "redis://127.0.0.1:6379/0 in production")
    store_url: str = Field("", description="artefact store: a folder (default <data_dir>/artefacts) or "
                                           "s3://bucket/prefix")
    s3_endpoint_url: str | None = Field(None, description="S3-compatible endpoint (MinIO), e.g. http://minio:9000")
    s3_region: str = "us-east-1"
    s3_access_key: str | None = None
    s3_secret_key: str | None = None
    work_dir: Path | None = Field(None, description="worker scratch space; default <data_dir>/work")

    # --- API ------------------------------------------------------------------------
    host: str = "127.0.0.1"
    port: int = Field(8000, ge=0, le=65535)
    auth: bool = Field(True, description="require API keys; may be false only when bound to loopback")
    max_upload_bytes: int = Field(64 * 1024 * 1024, gt=0, description="largest accepted request body")
    page_size_max: int = Field(200, ge=1)
    key_cache_seconds: float = Field(5.0, ge=0, description="how long a checked key is trusted in memory "
                                                             "(revocation takes effect within this time)")
    sse_poll_seconds: float = Field(0.5, gt=0)
    # --- quotas (per API key; admins are exempt; 0 turns a limit off) ---------------------
    api_threads: int = Field(40, ge=16, le=1000, description="request threads of the API process")
    intake_processes: int = Field(2, ge=0, le=64, description="child processes checking uploaded meshes "
                                  "(0: in the request thread, for one local user only)")
    intake_queue: int = Field(16, ge=1, description="uploads checked or waiting at once (503 intake_busy beyond); "
                              "at most api_threads - 8, so machine and status requests always find a thread")
    intake_memory_mb: int = Field(6144, ge=0, description="address-space cap of an intake child (0: none)")
    intake_recycle_mb: int = Field(512, gt=0, description="an intake child whose peak memory passed this is replaced")
    intake_max_tasks: int = Field(200, ge=1, description="meshes an intake child checks before it is replaced")
    intake_timeout: float = Field(300.0, gt=0, description="s: an upload check that takes longer is refused")
    submit_per_minute: int = Field(60, ge=0, description="submissions per key in any 60 s (429 beyond)")
    max_active_jobs: int = Field(50, ge=0, description="queued and running jobs per key (429 beyond)")
    max_job_layers: int = Field(20000, ge=1, description="the largest max_layers a submission may ask for")
    max_job_faces: int = Field(2_000_000, ge=1, description="the largest max_faces a submission may ask for")
    min_job_search_tolerance: float = Field(1e-5, gt=0, description="mm: the finest search_tolerance a submission may "
                                            "ask for (each halving adds a bisection step to every layer)")
    min_job_layer_thickness: float = Field(0.01, gt=0, description="mm: the thinnest layer_thickness_min a submission "
                                           "may ask for")
    max_job_extent: float = Field(1000.0, gt=0, description="mm: the largest build_volume extent a submission may ask for")

    # --- workers --------------------------------------------------------------------
    plan_soft_time_limit: int = Field(3600, gt=0, description="a plan is stopped (failed: time_limit) after this")
    plan_hard_time_limit: int = Field(3900, gt=0, description="the worker child is killed after this")
    visibility_timeout: int = Field(4 * 3600, gt=0, description="Redis broker: unacked messages return after this")
    lease_seconds: float = Field(30.0, gt=0, description="a running job's lease; renewed by its worker")
    plate_confirm: bool = Field(True, description="a machine takes a new job only after an operator has confirmed its "
                                                  "plate clear of the last job's part (POST /v1/machines/{id}/plate-cleared)")
    max_attempts: int = Field(3, ge=1, description="runs of one job (worker deaths included) before it fails")
    reconcile_seconds: float = Field(10.0, gt=0, description="period of the reconciler")
    requeue_after: float = Field(60.0, gt=0, description="re-send a queued job's message after this long unclaimed")
    worker_concurrency: int = Field(1, ge=1)
    fanout_min_layers: int = Field(120, ge=1, description="plans with at least this many layers fan out")
    fanout_chunk_layers: int = Field(40, ge=1, description="layers per fan-out chunk")
    progress_min_interval: float = Field(0.5, ge=0, description="seconds between progress writes of one job")

    # --- artefacts ------------------------------------------------------------------
    retention_days: float = Field(30.0, gt=0, description="artefacts of finished jobs are deleted after this")
    machine_config: Path | None = Field(None, description="default machine configuration (JSON) for plans")

    # --- MQTT (issue 18; docs/mes.md) -----------------------------------------------------
    mqtt_url: str = Field("", description="broker for job and machine state, mqtt://host:1883 or mqtts://host:8883; "
                                          "empty = no MQTT")
    mqtt_site: str = Field("default", pattern=r"^[A-Za-z0-9_.-]{1,64}$",
                           description="the {site} level of the topics hollowprint/{site}/...")
    mqtt_username: str | None = None
    mqtt_password: str | None = None
    mqtt_ca_file: Path | None = Field(None, description="CA bundle for mqtts:// (default: the system's)")
    mqtt_client_id: str = Field("", description="MQTT client id of the publisher; default hollowprint-<site>-<host>-<pid>")
    mqtt_interval: float = Field(0.5, gt=0, le=60, description="s between publishing rounds (state latency)")
    mqtt_progress_seconds: float = Field(2.0, ge=0, description="s: at most one progress message per job this often")
    mqtt_republish_hours: float = Field(24.0, ge=0, description="after a broker lost its retained messages, the "
                                                                 "state of jobs changed this recently is published again")
    mqtt_timeout: float = Field(10.0, gt=0, description="s to wait for the broker's acknowledgement of a message")

    # --- OPC UA (issue 18; docs/mes.md) --------------------------------------------------
    opcua_endpoint: str = Field("", description="OPC UA server endpoint, e.g. opc.tcp://0.0.0.0:4840; empty = none "
                                                "(hollowprint serve starts it when set)")
    opcua_security: Literal["basic256sha256", "none"] = Field(
        "basic256sha256", description="Basic256Sha256 SignAndEncrypt with user name (API key id) and password (the "
                                      "API key); none: no encryption, anonymous browsing, loopback endpoints only")
    opcua_refresh_seconds: float = Field(1.0, gt=0, le=60, description="s between updates of the job order lists")

    # --- webhooks -------------------------------------------------------------------
    webhook_allow_hosts: Annotated[list[str], NoDecode] = Field(default_factory=list,
                                           description="host names (or IPs) webhooks may call; empty = none")
    webhook_secret: str = Field("", description="HMAC-SHA256 key of webhook signatures")
    webhook_allow_http: bool = Field(False, description="allow plain http:// targets (tests only)")
    webhook_ca_file: Path | None = Field(None, description="extra CA bundle for webhook TLS (tests, private CAs)")
    webhook_max_attempts: int = Field(8, ge=1)
    webhook_timeout: float = Field(5.0, gt=0, description="s per network operation of a delivery")
    webhook_deadline: float = Field(15.0, gt=0, description="s: a delivery attempt ends this long after it starts, "
                                                            "whatever the receiver does")

    @field_validator("webhook_allow_hosts", mode="before")
    @classmethod
    def _split_hosts(cls, v):
        if isinstance(v, str):
            v = v.split(",")
        return [str(h).strip().lower() for h in v if str(h).strip()]

    @model_validator(mode="after")
    def _fill_defaults(self) -> Settings:
        d = self.data_dir
        if not self.database_url:
            self.database_url = f"sqlite:///{(d / 'hollowprint.db').resolve()}"
        if not self.broker_url:
            self.broker_url = "filesystem://"
        if not self.store_url:
            self.store_url = str((d / "artefacts").resolve())
        if self.work_dir is None:
            self.work_dir = (d / "work").resolve()
        if self.plan_hard_time_limit <= self.plan_soft_time_limit:
            raise ValueError("plan_hard_time_limit must exceed plan_soft_time_limit")
        if self.visibility_timeout <= self.plan_hard_time_limit:
            raise ValueError("visibility_timeout must exceed plan_hard_time_limit (else a long plan is redelivered)")
        if self.intake_queue > self.api_threads - 8:
            raise ValueError(f"intake_queue ({self.intake_queue}) must leave 8 of the api_threads "
                             f"({self.api_threads}) to machine and status requests")
        if not self.auth and not is_loopback(self.host):
            raise ValueError(f"auth may be disabled only when bound to loopback, not {self.host!r}")
        if self.mqtt_url and urlsplit(self.mqtt_url).scheme not in ("mqtt", "mqtts"):
            raise ValueError(f"mqtt_url must be mqtt://host[:port] or mqtts://host[:port], not {self.mqtt_url!r}")
        if self.opcua_endpoint:
            from .opcua import check_endpoint
            check_endpoint(self)
        if self.webhook_allow_hosts and not self.webhook_secret:
            raise ValueError("webhooks are allowed (webhook_allow_hosts) but webhook_secret is empty")
        return self

    @property
    def embedded_broker(self) -> bool:
        return self.broker_url.startswith("filesystem://")

    @property
    def broker_dir(self) -> Path:
        return (self.data_dir / "broker").resolve()

    @property
    def is_sqlite(self) -> bool:
        return self.database_url.startswith("sqlite")


def is_loopback(host: str) -> bool:
    if host in ("localhost", ""):
        return host == "localhost"
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    """The process-wide settings (read once from the environment)."""
    return Settings()
