"""Operations: liveness, readiness, Prometheus metrics, and who the caller is."""
from __future__ import annotations

import asyncio

from fastapi import APIRouter, Response
from fastapi.responses import JSONResponse

from ..auth import require
from ..db import ping
from ..metrics import render_metrics
from ..models import Role
from ..schemas import ErrorBody, Health, WhoAmI
from .deps import Caller, Ctx

router = APIRouter(tags=["operations"])


@router.get("/healthz", response_model=Health, summary="Liveness: the process serves requests")
async def healthz() -> Health:
    return Health(status="ok")


@router.get("/readyz", response_model=Health, responses={503: {"model": Health, "description": "not ready"}},
            summary="Readiness: database, broker and artefact store reachable")
async def readyz(ctx: Ctx):
    checks: dict[str, str] = {}

    def run() -> None:
        for name, fn in (("database", lambda: ping(ctx.db)), ("store", ctx.store.ping),
                         ("broker", lambda: _broker_ping(ctx))):
            try:
                fn()
                checks[name] = "ok"
            except Exception as exc:
                checks[name] = f"error: {type(exc).__name__}: {exc}"[:300]

    await asyncio.to_thread(run)
    ok = all(v == "ok" for v in checks.values())
    return JSONResponse(Health(status="ok" if ok else "unavailable", checks=checks).model_dump(),
                        status_code=200 if ok else 503)


def _broker_ping(ctx) -> None:
    with ctx.celery.connection_for_write() as conn:
        conn.ensure_connection(max_retries=1, timeout=2)


@router.get("/metrics", response_class=Response, responses={200: {"content": {"text/plain": {}}},
                                                         401: {"model": ErrorBody}, 403: {"model": ErrorBody}},
            summary="Prometheus metrics (operators and admins; scrape with a bearer key)")
def metrics(ctx: Ctx, caller: Caller) -> Response:
    """Request counts and latencies per route, jobs per state. The job counts are one ``GROUP BY``
    at most every ``METRICS_TTL`` seconds, however often the route is called."""
    require(caller, Role.operator)
    body, ctype = render_metrics(ctx.db)
    return Response(body, media_type=ctype)


@router.get("/v1/whoami", response_model=WhoAmI, tags=["auth"], responses={401: {"model": ErrorBody}},
            summary="The caller's key id and role")
def whoami(caller: Caller) -> WhoAmI:
    return WhoAmI(key_id=caller.key_id, role=caller.role.value, name=caller.name)
