"""The Celery application, configured from :func:`service.settings.get_settings`.

Reliability settings (see docs/architecture in the README):

* ``task_acks_late`` + ``task_reject_on_worker_lost``: a message is acknowledged only after
  its task returns; a killed child puts it back on the queue.
* the Redis ``visibility_timeout`` exceeds the hard time limit, so a long plan is never
  redelivered while it still runs;
* ``worker_prefetch_multiplier = 1``: a worker holds one message per free slot;
* no result backend: the database is the source of truth for jobs, not the broker.

The embedded default is Kombu's filesystem transport under ``<data_dir>/broker``, so
``hollowprint serve`` runs the same task code with no server.
"""
from __future__ import annotations

from celery import Celery

from service.settings import Settings, get_settings

QUEUE_PLAN = "plan"
QUEUE_CHUNKS = "chunks"
TASK_PLAN = "hollowprint.plan"
TASK_CHUNK = "hollowprint.chunk"


def make_celery(settings: Settings) -> Celery:
    app = Celery("hollowprint", broker=settings.broker_url, include=["worker.tasks"])
    opts: dict = {}
    if settings.embedded_broker:
        d = settings.broker_dir
        for sub in ("queue", "control"):
            (d / sub).mkdir(parents=True, exist_ok=True)
        opts = {"data_folder_in": str(d / "queue"), "data_folder_out": str(d / "queue"),
                "control_folder": str(d / "control"), "store_processed": False}
    else:
        # health checks and keepalive: a connection that died while the consumer was not
        # polling it (prefetch 1, a task running) fails its next command instead of hanging
        opts = {"visibility_timeout": settings.visibility_timeout, "socket_timeout": 10,
                "socket_connect_timeout": 5, "retry_on_timeout": True, "health_check_interval": 5,
                "socket_keepalive": True}
    app.conf.update(
        task_acks_late=True,
        task_reject_on_worker_lost=True,
        task_acks_on_failure_or_timeout=True,
        worker_prefetch_multiplier=1,
        task_ignore_result=True,
        task_store_errors_even_if_ignored=False,
        # the runner stops a plan at plan_soft_time_limit itself; Celery's soft limit is a backstop
        task_soft_time_limit=min(settings.plan_soft_time_limit + 30,
                                 (settings.plan_soft_time_limit + settings.plan_hard_time_limit) / 2),
        task_time_limit=settings.plan_hard_time_limit,
        task_default_queue=QUEUE_PLAN,
        task_routes={TASK_PLAN: {"queue": QUEUE_PLAN}, TASK_CHUNK: {"queue": QUEUE_CHUNKS}},
        task_serializer="json",
        accept_content=["json"],
        broker_transport_options=opts,
        broker_connection_retry_on_startup=True,
        broker_connection_max_retries=None,
        broker_channel_error_retry=True,
        worker_enable_remote_control=not settings.embedded_broker,
        worker_send_task_events=False,
        worker_hijack_root_logger=False,
        worker_cancel_long_running_tasks_on_connection_loss=False,
    )
    return app


app = make_celery(get_settings())
