"""/v1/jobs/{id}/artefacts: list and download (sha256 ETag, conditional and range requests).

Artefact names are looked up in the database; no part of a URL ever becomes a path.
"""
from __future__ import annotations

import re

from fastapi import APIRouter, Request, Response
from fastapi.responses import StreamingResponse
from sqlalchemy import select

from .. import jobs as crud
from ..auth import require
from ..db import session_scope
from ..errors import NotFound, RangeNotSatisfiable
from ..models import Artefact, Role
from ..schemas import ArtefactPublic, ErrorBody
from .deps import Caller, Ctx

router = APIRouter(prefix="/jobs", tags=["artefacts"])
_NAME = re.compile(r"^[a-z0-9_]{1,64}$")
_RANGE = re.compile(r"^bytes=(\d*)-(\d*)$")
E = {401: {"model": ErrorBody, "description": "missing or invalid API key"},
     403: {"model": ErrorBody, "description": "the key's role may not do this"},
     404: {"model": ErrorBody, "description": "no such job or artefact"}}


@router.get("/{job_id}/artefacts", response_model=list[ArtefactPublic], responses=E, summary="List a job's artefacts")
def list_artefacts(ctx: Ctx, caller: Caller, job_id: str) -> list[ArtefactPublic]:
    require(caller, Role.submitter, Role.operator, Role.machine)
    with session_scope(ctx.db, write=False) as s:
        crud.get_visible(s, job_id, caller)
        return [ArtefactPublic.of(a) for a in s.scalars(select(Artefact).where(Artefact.job_id == job_id)
                                                          .order_by(Artefact.id))]


def _etag_match(header: str | None, etag: str) -> bool:
    if not header:
        return False
    tags = [t.strip().removeprefix("W/") for t in header.split(",")]
    return "*" in tags or etag in tags


#: the media types artefacts are served with (the values of worker.runner.CONTENT_TYPES)
MEDIA_TYPES = ("application/octet-stream", "application/json", "text/x-gcode", "image/png", "model/stl", "model/obj",
               "model/3mf")


@router.get("/{job_id}/artefacts/{name}", responses={
    200: {"content": {m: {} for m in MEDIA_TYPES}, "description": "the artefact's bytes (its own media type)"},
    206: {"content": {m: {} for m in MEDIA_TYPES}, "description": "the requested byte range"},
    304: {"description": "not modified (If-None-Match matched the sha256 ETag)"},
    416: {"model": ErrorBody, "description": "the range lies outside the artefact"}, **E},
    response_class=Response, summary="Download an artefact")
def download_artefact(ctx: Ctx, caller: Caller, request: Request, job_id: str, name: str):
    """ETag is the quoted sha256 of the bytes. Supports ``If-None-Match`` (304), ``Range:
    bytes=a-b`` (one range, 206) and ``If-Range``."""
    require(caller, Role.submitter, Role.operator, Role.machine)
    if not _NAME.match(name):
        raise NotFound(f"no artefact {name[:64]!r} (names are lower-case letters, digits and _)",
                       code="artefact_not_found")
    with session_scope(ctx.db, write=False) as s:
        job = crud.get_visible(s, job_id, caller)
        art = s.scalar(select(Artefact).where(Artefact.job_id == job_id, Artefact.name == name))
        if art is None and job.purged_at is not None:
            raise NotFound(f"the artefacts of job {job_id} were removed by the retention policy",
                           code="artefact_purged")
        if art is None:
            raise NotFound(f"job {job_id} has no artefact {name!r}", code="artefact_not_found")
        sha, size, ctype, fname = art.sha256, art.size, art.content_type, art.filename
    etag = f'"{sha}"'
    headers = {"ETag": etag, "Accept-Ranges": "bytes", "Cache-Control": "private, max-age=0, must-revalidate",
               "Content-Disposition": f'attachment; filename="{fname}"', "X-Content-SHA256": sha}
    if _etag_match(request.headers.get("if-none-match"), etag):
        return Response(status_code=304, headers=headers)
    start, end, status = 0, size - 1, 200
    rng = request.headers.get("range")
    if rng and (request.headers.get("if-range") in (None, etag)):
        m = _RANGE.match(rng.strip())
        if m is None or (not m.group(1) and not m.group(2)):
            raise RangeNotSatisfiable("only one range of the form bytes=a-b is supported",
                                      headers={"Content-Range": f"bytes */{size}"})
        a, b = m.group(1), m.group(2)
        if a:
            start = int(a)
            end = min(int(b), size - 1) if b else size - 1
        else:                                    # suffix range: the last b bytes
            start = max(size - int(b), 0)
        if start >= size or start > end:
            raise RangeNotSatisfiable(f"range {rng[:40]} outside the artefact's {size} bytes",
                                      headers={"Content-Range": f"bytes */{size}"})
        status = 206
        headers["Content-Range"] = f"bytes {start}-{end}/{size}"
    headers["Content-Length"] = str(end - start + 1 if size else 0)
    if size == 0:
        return Response(b"", status_code=200, headers=headers, media_type=ctype)
    try:
        body = ctx.store.open_range(sha, start, end)
    except Exception as exc:
        from ..store import BlobMissing
        if isinstance(exc, BlobMissing):
            raise NotFound(f"the artefact {name!r} is no longer stored (retention)", code="artefact_purged") from None
        raise
    return StreamingResponse(body, status_code=status, headers=headers, media_type=ctype)
