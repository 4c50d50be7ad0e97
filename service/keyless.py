"""Keyless loopback mode (``hollowprint serve --no-auth``) without the browser's holes.

With no keys every caller is the admin, so whoever can make a browser on this host send a
request could act as admin. Two browser tricks would let any web page do that:

* **DNS rebinding:** a page on ``attacker.example`` re-points its name at 127.0.0.1 and reads
  the API as a same-origin page. Its requests carry ``Host: attacker.example``: in keyless
  mode only a loopback host name (``localhost``, ``127.0.0.1``, ``[::1]``, or the address the
  service is bound to) is served; anything else is ``421 host_refused``.
* **Cross-site requests:** a form or ``fetch`` from another site may POST (submit, cancel,
  release) without reading the answer. A state-changing request whose ``Origin`` is not this
  service's own loopback origin, or that the browser marks ``Sec-Fetch-Site: cross-site``, is
  ``403 cross_origin``. Requests without ``Origin`` (curl, scripts, the MES) pass.

With keys (the default) neither check applies: a page cannot attach the key.
"""
from __future__ import annotations

import json
from urllib.parse import urlsplit

from .errors import error_body

SAFE = frozenset({"GET", "HEAD", "OPTIONS"})
LOOPBACK_NAMES = frozenset({"localhost", "127.0.0.1", "::1"})


def _hostname(value: str) -> str:
    """The host name of a ``Host`` header or an origin's netloc, lower case, without port or brackets."""
    v = value.strip().lower()
    if v.startswith("["):
        return v[1:v.find("]")] if "]" in v else v
    return v.rsplit(":", 1)[0] if v.count(":") == 1 else v


class KeylessGuard:
    """ASGI middleware of the module docstring; ``bound``: the address the service listens on."""

    def __init__(self, app, bound: str = "127.0.0.1") -> None:
        self.app = app
        self.allowed = LOOPBACK_NAMES | {_hostname(bound)}

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope.get("headers", [])}
        host = _hostname(headers.get("host", ""))
        if host not in self.allowed:
            return await _refuse(send, 421, "host_refused",
                                 f"keyless mode serves loopback host names only, not {host[:80]!r} (DNS rebinding)")
        if scope["method"] not in SAFE:
            origin = headers.get("origin")
            if origin is not None and (origin == "null" or _hostname(urlsplit(origin).netloc) not in self.allowed):
                return await _refuse(send, 403, "cross_origin",
                                     f"keyless mode refuses state changes from another origin ({origin[:80]!r})")
            if headers.get("sec-fetch-site") == "cross-site":
                return await _refuse(send, 403, "cross_origin", "keyless mode refuses cross-site state changes")
        return await self.app(scope, receive, send)


async def _refuse(send, status: int, code: str, message: str) -> None:
    body = json.dumps(error_body(code, message, {})).encode()
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())]})
    await send({"type": "http.response.body", "body": body})
