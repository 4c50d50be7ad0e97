"""Uploads: a request-body size limit, the full check of an uploaded mesh, the ``params`` field.

* :class:`BodySizeLimit` — pure ASGI middleware answering 413 (``payload_too_large``) for
  bodies over a cap, by ``Content-Length`` up front and by counting streamed (chunked) bytes.
* :func:`check_mesh_upload` — runs the planner's intake on the uploaded bytes, so a mesh is
  accepted only if a plan could start from it; every rejection is a 422 with the planner's code.
* :func:`parse_params_field` — the multipart field ``params`` (a JSON object) as
  :class:`~planner.params.PlanParams`.
"""
from __future__ import annotations

import json
import logging
import math
import re
import unicodedata
from collections.abc import Awaitable, Callable, MutableMapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from planner.errors import MeshError, ParameterError, PlanError
from planner.intake import intake_bytes
from planner.mesh_io import detect_format
from planner.params import PlanParams

from .errors import Unprocessable, error_body

log = logging.getLogger("hollowprint.service.uploads")

MiB = 1024 * 1024

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]

#: methods whose requests carry no body worth counting: passed through untouched
_BODYLESS = frozenset({"GET", "HEAD", "OPTIONS", "TRACE"})


# --- body size limit --------------------------------------------------------------------

class BodySizeLimit:
    """Refuse request bodies larger than ``max_bytes`` with 413 and the JSON error body.

    ``applies_to(path) -> bool`` selects the paths checked (default: every path). Requests
    with a ``Content-Length`` over the cap are answered at once, the app is not called.
    Otherwise the body is counted as it streams (chunked uploads have no length): when the
    count passes the cap, the chunk is withheld, the app's ``receive`` yields
    ``http.disconnect`` from then on (Starlette raises ``ClientDisconnect``; a truncated
    body is never handed over as complete), the 413 is sent if the response has not started,
    and whatever the app then sends or raises is dropped. GET/HEAD/OPTIONS/TRACE and
    non-HTTP scopes pass straight through.
    """

    def __init__(self, app: ASGIApp, max_bytes: int, applies_to: Callable[[str], bool] | None = None) -> None:
        if max_bytes <= 0:
            raise ValueError("max_bytes must be positive")
        self.app = app
        self.max_bytes = int(max_bytes)
        self.applies_to = applies_to

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope.get("method") in _BODYLESS or (
                self.applies_to is not None and not self.applies_to(scope.get("path", ""))):
            await self.app(scope, receive, send)
            return
        declared = _content_length(scope)
        if declared is not None and declared > self.max_bytes:
            await self._reject(send, content_length=declared)
            return

        received = 0
        exceeded = False
        started = False                     # a response (ours or the app's) has begun
        rejected = False                    # we sent the 413

        async def limited_receive() -> Message:
            nonlocal received, exceeded, rejected
            if exceeded:
                return {"type": "http.disconnect"}
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.max_bytes:
                    exceeded = True
                    if not started:
                        rejected = True
                        await self._reject(send)
                    return {"type": "http.disconnect"}
            return message

        async def guarded_send(message: Message) -> None:
            nonlocal started
            if rejected:
                return                      # the 413 is the answer; drop the app's
            if message["type"] == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, limited_receive, guarded_send)
        except Exception:
            if not exceeded:
                raise
            # the app failed because we cut its body off (ClientDisconnect or the like)
            log.debug("request body over %d bytes: the app's error after the cut-off is dropped", self.max_bytes)

    def message(self) -> str:
        return f"the request body is larger than the limit of {_mib(self.max_bytes)} MiB"

    async def _reject(self, send: Send, **details: Any) -> None:
        body = json.dumps(error_body("payload_too_large", self.message(),
                                     {"limit_bytes": self.max_bytes, **details})).encode()
        await send({"type": "http.response.start", "status": 413,
                    "headers": [(b"content-type", b"application/json"),
                                (b"content-length", str(len(body)).encode()),
                                (b"connection", b"close")]})
        await send({"type": "http.response.body", "body": body, "more_body": False})


def _content_length(scope: Scope) -> int | None:
    for key, value in scope.get("headers") or ():
        if key.lower() == b"content-length":
            try:
                return int(value)
            except ValueError:
                return None                 # malformed: the server answers that itself
    return None


def _mib(n: int) -> str:
    return f"{n / MiB:.3g}"


# --- mesh uploads ---------------------------------------------------------------------

#: longest display name kept (the extension survives truncation)
MAX_FILENAME_CHARS = 120
_EXT = re.compile(r"(\.[A-Za-z0-9]{1,8})$")


@dataclass
class MeshUpload:
    """An uploaded mesh that passed the planner's intake."""

    filename: str                   # sanitised display name (basename, no control characters, <= 120 chars)
    format: str                     # stl | obj | ply | off | 3mf
    size: int                       # bytes
    sha256: str                     # of the uploaded bytes
    faces: int                      # after intake repairs (real faces, no virtual caps)
    volume: float                   # mm³, after unit scaling
    warnings: list[str] = field(default_factory=list)


def sanitise_filename(name: str | None, default: str = "mesh") -> str:
    """A display name: the last path part only, control/format characters removed,
    whitespace collapsed, at most :data:`MAX_FILENAME_CHARS` characters (extension kept)."""
    raw = unicodedata.normalize("NFC", name or "")
    raw = re.split(r"[/\\]", raw)[-1]
    cleaned = "".join(" " if unicodedata.category(ch)[0] == "Z" else ch for ch in raw
                      if unicodedata.category(ch)[0] != "C")
    cleaned = " ".join(cleaned.split()).strip(" .")
    if not cleaned:
        cleaned = default
    if len(cleaned) > MAX_FILENAME_CHARS:
        m = _EXT.search(cleaned)
        ext = m.group(1) if m else ""
        cleaned = cleaned[:MAX_FILENAME_CHARS - len(ext)].rstrip(" .") + ext
    return cleaned


def check_mesh_upload(data: bytes, filename: str | None, params: PlanParams) -> MeshUpload:
    """Validate ``data`` fully (parse, repair, topology, orientation, build volume) with the
    planner's intake. Raises :class:`~service.errors.Unprocessable` (422) whose ``code`` is
    the planner's (``mesh_unreadable``, ``mesh_empty``, ``mesh_non_finite``, ``mesh_several_bodies``,
    ``mesh_archive_rejected``, ``mesh_too_many_faces``, ...), ``mesh_unknown_format`` when
    neither the name nor the bytes tell the format, and ``mesh_unreadable`` for any
    unexpected parser failure (logged: never a 500)."""
    display = sanitise_filename(filename)
    if not data or not data.strip():
        raise Unprocessable(f"the uploaded file {display!r} is empty", code="mesh_empty", filename=display)
    try:
        fmt = detect_format(display, data)
    except MeshError as exc:
        raise Unprocessable(exc.message, code="mesh_unknown_format", filename=display) from None
    try:
        with np.errstate(all="ignore"):     # NaN/inf inputs make trimesh's normals warn; intake rejects them
            intake = intake_bytes(data, display, params)
    except MeshError as exc:
        raise Unprocessable(exc.message, code=exc.code, **_details(exc.details, display, fmt)) from None
    except PlanError as exc:        # e.g. ParameterError (an improper rotation matrix)
        if not exc.user_error:
            raise
        raise Unprocessable(exc.message, code=exc.code, **_details(exc.details, display, fmt)) from None
    except MemoryError:             # the intake child's address-space cap: service.intake_pool answers it
        raise
    except Exception as exc:        # a parser bug or an input it chokes on: the file's fault for the user
        log.exception("unexpected error checking the upload %r (%s, %d bytes)", display, fmt, len(data))
        raise Unprocessable(f"cannot read the file as {fmt.upper()} ({type(exc).__name__})",
                            code="mesh_unreadable", filename=display, format=fmt) from None
    report = intake.report
    return MeshUpload(filename=display, format=str(report.get("input", {}).get("format", fmt)), size=len(data),
                      sha256=intake.sha256, faces=int(report["faces"]), volume=float(report["volume"]),
                      warnings=list(intake.warnings))


_RESERVED = frozenset({"message", "code", "status", "headers"})


def _details(details: dict[str, Any], display: str, fmt: str) -> dict[str, Any]:
    out: dict[str, Any] = {"filename": display, "format": fmt}
    for key, value in (details or {}).items():
        if key in _RESERVED or key in out:
            continue
        out[key] = _finite(value) if isinstance(value, (str, int, float, bool, type(None), list, dict)) else str(value)
    return out


def _finite(value: Any) -> Any:
    """NaN/inf as null: the error body is strict JSON (a mesh at ~1e300 has a NaN volume)."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    return value


# --- the params field -----------------------------------------------------------------

#: the ``params`` field is a small JSON object; anything longer is refused unparsed
MAX_PARAMS_CHARS = 64 * 1024


def _no_constant(name: str) -> float:
    raise ValueError(f"{name} is not valid JSON (numbers must be finite)")


def _finite_float(text: str) -> float:
    value = float(text)
    if value in (float("inf"), float("-inf")):
        raise ValueError(f"the number {text[:40]} is out of range")
    return value


def parse_params_field(raw: str | None) -> PlanParams:
    """The multipart field ``params``: a JSON object of :class:`PlanParams` fields.

    Empty or absent → the defaults. Not JSON (NaN/Infinity included) → 422
    ``params_invalid_json``; JSON but not an object, or too long → 422 ``params_invalid``;
    fields failing validation → 422 ``params_invalid`` with ``details.errors``
    (``[{"field", "message"}]``)."""
    if raw is None or not raw.strip():
        return PlanParams()
    values = _json_object_field(raw, "params", MAX_PARAMS_CHARS)
    try:
        return PlanParams.from_mapping(values)
    except ParameterError as exc:
        raise Unprocessable(exc.message, code="params_invalid", errors=exc.details.get("errors", [])) from None


#: the multipart field ``machine`` (a machine configuration) is at most this long
MAX_MACHINE_CHARS = 256 * 1024


def parse_machine_field(raw: str | None) -> dict | None:
    """The multipart field ``machine``: a JSON object of :class:`planner.machine_config.MachineConfig`
    fields, validated; returns the document (None when absent). Not JSON, non-finite numbers or
    nesting too deep for the parser → 422 ``machine_invalid_json``; too long or invalid → 422
    ``machine_invalid``."""
    from planner.errors import PlanError
    from planner.machine_config import MachineConfig
    if raw is None or not raw.strip():
        return None
    doc = _json_object_field(raw, "machine", MAX_MACHINE_CHARS)
    try:
        MachineConfig.from_mapping(doc)
    except PlanError as exc:
        raise Unprocessable(exc.message, code="machine_invalid", **exc.details) from None
    except RecursionError:
        raise Unprocessable("the machine field nests too deeply", code="machine_invalid") from None
    return doc


def _json_object_field(raw: str, field: str, max_chars: int) -> dict:
    """A multipart field holding a JSON object: too long or not an object → 422 ``<field>_invalid``;
    not JSON, non-finite numbers or nesting too deep for the parser → 422 ``<field>_invalid_json``."""
    if len(raw) > max_chars:
        raise Unprocessable(f"the {field} field is longer than {max_chars} characters", code=f"{field}_invalid")
    try:
        values = json.loads(raw, parse_constant=_no_constant, parse_float=_finite_float)
    except json.JSONDecodeError as exc:
        raise Unprocessable(f"the {field} field is not valid JSON: {exc.msg} (line {exc.lineno}, column {exc.colno})",
                            code=f"{field}_invalid_json") from None
    except (ValueError, RecursionError) as exc:
        raise Unprocessable(f"the {field} field is not valid JSON: {exc}"[:300], code=f"{field}_invalid_json") from None
    if not isinstance(values, dict):
        raise Unprocessable(f"the {field} field must be a JSON object, not {_json_kind(values)}", code=f"{field}_invalid")
    return values


def _json_kind(value: Any) -> str:
    return {list: "an array", str: "a string", bool: "a boolean", type(None): "null"}.get(
        type(value), "a number")
