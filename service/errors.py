"""Service errors and their HTTP mapping — the one place where codes become statuses.

Every 4xx answer has the body ``{"error": {"code": str, "message": str, "details": {...}}}``;
``code`` is stable and machine-readable. Planner errors (:class:`planner.errors.PlanError`)
keep their own codes: user errors map to 422, the rest to 500 (a bug, logged).
"""
from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from planner.errors import PlanError

log = logging.getLogger("hollowprint.service")


class ServiceError(Exception):
    """An error with a stable code and an HTTP status."""

    status: int = 400
    code: str = "bad_request"

    def __init__(self, message: str, *, code: str | None = None, status: int | None = None,
                 headers: dict[str, str] | None = None, **details: Any) -> None:
        super().__init__(message)
        self.message = message
        if code:
            self.code = code
        if status:
            self.status = status
        self.headers = headers
        self.details = details

    def body(self) -> dict:
        return error_body(self.code, self.message, self.details)


class Unauthorized(ServiceError):
    status, code = 401, "unauthorized"

    def __init__(self, message: str = "a valid API key is required (header Authorization: Bearer <key>)", **kw):
        super().__init__(message, headers={"WWW-Authenticate": 'Bearer realm="hollowprint"'}, **kw)


class Forbidden(ServiceError):
    status, code = 403, "forbidden"


class NotFound(ServiceError):
    status, code = 404, "not_found"


class Conflict(ServiceError):
    status, code = 409, "invalid_state"


class PayloadTooLarge(ServiceError):
    status, code = 413, "payload_too_large"


class Unprocessable(ServiceError):
    status, code = 422, "invalid_input"


class RangeNotSatisfiable(ServiceError):
    status, code = 416, "range_not_satisfiable"


class TooManyRequests(ServiceError):
    """A key's quota is used up (``Retry-After`` says when to come back)."""

    status, code = 429, "rate_limited"

    def __init__(self, message: str, retry_after: float, **kw) -> None:
        super().__init__(message, headers={"Retry-After": str(max(1, int(retry_after + 0.999)))},
                         retry_after_s=round(float(retry_after), 1), **kw)


class Unavailable(ServiceError):
    status, code = 503, "unavailable"


def error_body(code: str, message: str, details: dict | None = None) -> dict:
    return {"error": {"code": code, "message": message, "details": details or {}}}


def _json(status: int, body: dict, headers: dict[str, str] | None = None) -> JSONResponse:
    return JSONResponse(body, status_code=status, headers=headers)


_HTTP_CODES = {400: "bad_request", 401: "unauthorized", 403: "forbidden", 404: "not_found",
               405: "method_not_allowed", 406: "not_acceptable", 409: "invalid_state", 413: "payload_too_large",
               415: "unsupported_media_type", 416: "range_not_satisfiable", 422: "invalid_input",
               429: "too_many_requests"}


def install_handlers(app: FastAPI) -> None:
    @app.exception_handler(ServiceError)
    async def _service(_req: Request, exc: ServiceError):
        return _json(exc.status, exc.body(), exc.headers)

    @app.exception_handler(PlanError)
    async def _plan(_req: Request, exc: PlanError):
        if exc.user_error:
            return _json(422, error_body(exc.code, exc.message, _jsonable(exc.details)))
        log.error("planner internal error: %s", exc)
        return _json(500, error_body(exc.code, exc.message))

    @app.exception_handler(RequestValidationError)
    async def _validation(_req: Request, exc: RequestValidationError):
        errs = [{"field": ".".join(str(p) for p in e.get("loc", ()) if p != "body") or "(request)",
                 "message": e.get("msg", "invalid")} for e in exc.errors()]
        msg = "; ".join(f"{e['field']}: {e['message']}" for e in errs[:5])
        return _json(422, error_body("invalid_request", f"invalid request: {msg}", {"errors": errs}))

    @app.exception_handler(StarletteHTTPException)
    async def _http(_req: Request, exc: StarletteHTTPException):
        code = _HTTP_CODES.get(exc.status_code, "http_error")
        return _json(exc.status_code, error_body(code, str(exc.detail)), getattr(exc, "headers", None))

    from sqlalchemy.exc import OperationalError

    from .store import StoreError

    @app.exception_handler(OperationalError)
    async def _db_down(_req: Request, exc: OperationalError):
        log.warning("database unavailable: %s", exc)
        return _json(503, error_body("database_unavailable", "the job database is unreachable; retry shortly"),
                     {"Retry-After": "5"})

    @app.exception_handler(StoreError)
    async def _store_down(_req: Request, exc: StoreError):
        log.warning("artefact store unavailable: %s", exc)
        return _json(503, error_body("store_unavailable", "the artefact store is unreachable; retry shortly"),
                     {"Retry-After": "5"})

    @app.exception_handler(Exception)
    async def _unexpected(_req: Request, exc: Exception):
        log.exception("unhandled error")
        return _json(500, error_body("internal_error", "internal server error (logged)"))


def _jsonable(d: dict) -> dict:
    out = {}
    for k, v in (d or {}).items():
        out[k] = v if isinstance(v, (str, int, float, bool, type(None), list, dict)) else str(v)
    return out
