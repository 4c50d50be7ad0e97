"""``GET /v1/events``: one Server-Sent Events stream of every change to the jobs the caller
sees (the job list of the web UI stays live without one stream per job), and
``GET /v1/params``: the plan parameters' JSON schema (defaults, units, limits) for forms."""
from __future__ import annotations

import asyncio
from datetime import UTC, datetime, timedelta
from typing import Annotated, Any

from fastapi import APIRouter, Query, Request
from fastapi.responses import StreamingResponse

from planner.params import PlanParams

from .. import jobs as crud
from ..auth import require
from ..db import session_scope
from ..models import Role
from ..schemas import ErrorBody, JobPublic
from .deps import Caller, Ctx

router = APIRouter(tags=["jobs"])
E = {401: {"model": ErrorBody}, 403: {"model": ErrorBody}}

#: the parameters of spec §3a, shown first in forms; the rest are intake and search settings
SPEC_FIELDS = ("nozzle_diameter", "filament_diameter", "layer_thickness_min", "layer_thickness_max",
               "overhang_angle", "overhang_margin", "min_wall", "shell_thickness", "max_tilt", "clearance",
               "print_speed", "travel_speed")


@router.get("/v1/params", responses=E, summary="The plan parameters: JSON schema with defaults, units and limits")
def params_schema(caller: Caller) -> dict[str, Any]:
    """``schema`` is the JSON schema of the ``params`` form field of ``POST /v1/jobs`` (the
    same model validates the upload); ``spec_fields`` lists the parameters of spec §3a."""
    require(caller, Role.submitter, Role.operator, Role.machine)
    return {"schema": PlanParams.model_json_schema(), "spec_fields": list(SPEC_FIELDS)}


def _aware(t: datetime) -> datetime:
    """SQLite gives naive datetimes back (stored in UTC); PostgreSQL aware ones."""
    return t if t.tzinfo else t.replace(tzinfo=UTC)


@router.get("/v1/events", responses={200: {"content": {"text/event-stream": {}},
                                           "description": "Server-Sent Events: `job` (the job as in the list) on "
                                                          "every change of a job the caller sees"}, **E},
            response_class=StreamingResponse, summary="Live changes of all visible jobs as Server-Sent Events")
async def job_feed(ctx: Ctx, caller: Caller, request: Request,
                   max_seconds: Annotated[float, Query(gt=0, le=86400)] = 3600.0):
    """Starts with the changes of the last second; each event's ``id`` is ``<job id>:<version>``."""
    require(caller, Role.submitter, Role.operator, Role.machine)

    def changes(since: datetime) -> list[tuple[str, int, datetime, str]]:
        with session_scope(ctx.db, write=False) as s:
            return [(j.id, j.version, _aware(j.updated_at), JobPublic.of(j).model_dump_json())
                    for j in crud.changed_since(s, caller, since)]

    since = datetime.now(UTC) - timedelta(seconds=1)
    first = await asyncio.to_thread(changes, since)          # errors before the stream starts

    async def gen():
        nonlocal since
        seen: dict[str, int] = {}
        rows = first
        loop = asyncio.get_running_loop()
        t_end, last_beat = loop.time() + max_seconds, loop.time()
        yield "retry: 2000\n\n"
        while True:
            for jid, version, _updated, body in rows:
                if seen.get(jid) != version:
                    seen[jid] = version
                    yield f"id: {jid}:{version}\nevent: job\ndata: {body}\n\n"
                    last_beat = loop.time()
            if rows:
                since = max(since, rows[-1][2])
                seen = {jid: v for jid, v, u, _ in rows if u >= since}
            if loop.time() > t_end or await request.is_disconnected():
                return
            if loop.time() - last_beat > 15:
                last_beat = loop.time()
                yield ": keep-alive\n\n"
            await asyncio.sleep(ctx.settings.sse_poll_seconds)
            rows = await asyncio.to_thread(changes, since)

    return StreamingResponse(gen(), media_type="text/event-stream",
                             headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"})
