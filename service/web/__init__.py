"""The web UI, served by the service itself: ``/ui/`` (one page, hash routes) and its static
files under ``/ui/static/`` (three.js vendored from npm: works offline, no build step), and
the API docs at ``/docs`` (Swagger UI, vendored the same way).

The API key is kept in the browser's ``sessionStorage`` and sent as ``Authorization:
Bearer`` on every request (Server-Sent Events are read with ``fetch`` for that reason, not
``EventSource``): never in a URL. The page is served with a strict Content-Security-Policy
(scripts from this origin only, plus the one inline import map by its hash).
"""
from __future__ import annotations

import base64
import hashlib
import re
from functools import lru_cache
from pathlib import Path

from fastapi import APIRouter, FastAPI, Request
from fastapi.responses import HTMLResponse, JSONResponse, RedirectResponse
from fastapi.staticfiles import StaticFiles

HERE = Path(__file__).resolve().parent
STATIC = HERE / "static"

router = APIRouter(include_in_schema=False)


@lru_cache(maxsize=1)
def _page() -> tuple[str, str]:
    html = (HERE / "index.html").read_text(encoding="utf-8")
    hashes = [base64.b64encode(hashlib.sha256(m.encode()).digest()).decode()
              for m in re.findall(r'<script type="importmap">(.*?)</script>', html, flags=re.S)]
    script_src = " ".join(["'self'"] + [f"'sha256-{h}'" for h in hashes])
    csp = (f"default-src 'self'; script-src {script_src}; style-src 'self'; img-src 'self' data: blob:; "
           "connect-src 'self'; object-src 'none'; base-uri 'none'; frame-ancestors 'none'; form-action 'self'")
    return html, csp


#: /docs: Swagger UI from the vendored files; scripts and styles from this origin only, no inline
#: script (docs.js starts it). The browser test expands an operation with highlighted examples
#: and sees no CSP violation.
DOCS_CSP = ("default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
            "connect-src 'self'; object-src 'none'; base-uri 'none'; frame-ancestors 'none'; form-action 'none'")


@router.get("/docs", response_class=HTMLResponse)
def api_docs() -> HTMLResponse:
    return HTMLResponse((HERE / "docs.html").read_text(encoding="utf-8"),
                        headers={"Content-Security-Policy": DOCS_CSP, "Cache-Control": "no-cache",
                                 "X-Content-Type-Options": "nosniff", "Referrer-Policy": "no-referrer"})


@router.get("/")
def root() -> RedirectResponse:
    return RedirectResponse("/ui/", status_code=307)


@router.get("/ui")
def ui_redirect() -> RedirectResponse:
    return RedirectResponse("/ui/", status_code=307)


@router.get("/ui/", response_class=HTMLResponse)
def ui_page() -> HTMLResponse:
    html, csp = _page()
    return HTMLResponse(html, headers={"Content-Security-Policy": csp, "Cache-Control": "no-cache",
                                       "X-Content-Type-Options": "nosniff", "Referrer-Policy": "no-referrer"})


@router.get("/ui/config.json")
def ui_config(request: Request) -> JSONResponse:
    """What the page needs before sign-in: whether the service asks for a key at all."""
    return JSONResponse({"auth": bool(request.app.state.ctx.settings.auth)}, headers={"Cache-Control": "no-cache"})


def mount(app: FastAPI) -> None:
    app.include_router(router)
    app.mount("/ui/static", StaticFiles(directory=STATIC), name="ui-static")
