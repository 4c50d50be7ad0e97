"""Prometheus metrics: request counts and latencies per route, jobs per state.

The middleware is plain ASGI (no per-request objects beyond two clock reads) so that it
costs microseconds on the hot status endpoint.
"""
from __future__ import annotations

import threading
import time

from prometheus_client import CONTENT_TYPE_LATEST, CollectorRegistry, Counter, Gauge, Histogram, generate_latest
from sqlalchemy import func, select

REGISTRY = CollectorRegistry(auto_describe=True)
REQUESTS = Counter("hollowprint_http_requests_total", "HTTP requests", ["method", "route", "status"],
                   registry=REGISTRY)
LATENCY = Histogram("hollowprint_http_request_seconds", "HTTP request latency", ["route"], registry=REGISTRY,
                    buckets=(0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 10))
JOBS = Gauge("hollowprint_jobs", "jobs per state", ["state"], registry=REGISTRY)


class MetricsMiddleware:
    def __init__(self, app) -> None:
        self.app = app

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        t0 = time.perf_counter()
        status = {"code": 500}

        async def _send(msg):
            if msg["type"] == "http.response.start":
                status["code"] = msg["status"]
            await send(msg)
        try:
            await self.app(scope, receive, _send)
        finally:
            route = scope.get("route")
            path = getattr(route, "path", None) or "unmatched"
            if path != "unmatched" and scope["path"].startswith("/v1/") and not path.startswith("/v1"):
                path = "/v1" + path          # routes of an included router carry their own path only
            REQUESTS.labels(scope["method"], path, str(status["code"])).inc()
            LATENCY.labels(path).observe(time.perf_counter() - t0)


#: the jobs-per-state gauge is read from the database at most this often (s)
METRICS_TTL = 10.0
_counted = {"at": -1e9, "db": None}
_count_lock = threading.Lock()


def render_metrics(db_url: str) -> tuple[bytes, str]:
    from .db import session_scope
    from .models import Job, JobState

    with _count_lock:
        if _counted["db"] != db_url or time.monotonic() - _counted["at"] > METRICS_TTL:
            with session_scope(db_url, write=False) as s:
                counts = dict(s.execute(select(Job.state, func.count()).group_by(Job.state)).all())
            for st in JobState:
                JOBS.labels(st.value).set(counts.get(st.value, 0))
            _counted.update(at=time.monotonic(), db=db_url)
    return generate_latest(REGISTRY), CONTENT_TYPE_LATEST
