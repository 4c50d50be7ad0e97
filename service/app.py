"""The FastAPI application: routes under /v1, errors mapped in service.errors, metrics."""
from __future__ import annotations

import gc
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi

from . import web
from .api import artefacts, feed, jobs, keys, machines, ops
from .auth import KeyChecker
from .db import migrate
from .errors import install_handlers
from .keyless import KeylessGuard
from .metrics import MetricsMiddleware
from .settings import Settings, get_settings
from .store import open_store
from .uploads import BodySizeLimit

API_VERSION = "1.0.0"
DESCRIPTION = """Planning service for support-free, hollowed 3+2-axis FDM prints (Chen & Liu).

Authenticate with `Authorization: Bearer <key>` (or `X-API-Key`). Keys have roles:
`submitter` (submit and follow own jobs), `operator` (all jobs, release to machines),
`machine` (machine agents), `admin` (everything). Every error answers with
`{"error": {"code", "message", "details"}}`; see docs/api.md.
"""


def create_app(settings: Settings | None = None, celery_app=None) -> FastAPI:
    settings = settings or get_settings()
    if celery_app is None:
        from worker.celery_app import make_celery
        celery_app = make_celery(settings)

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        migrate(settings.database_url)
        import anyio.to_thread
        anyio.to_thread.current_default_thread_limiter().total_tokens = settings.api_threads
        # The planner's libraries (numpy, scipy, shapely, trimesh) leave ~10^6 long-lived
        # objects in this process; a full collection over them stalls every request for
        # 90-170 ms (measured). Freezing them out of the collector after start-up and
        # collecting the young generation less often keeps status p99 below 10 ms.
        gc.collect()
        gc.freeze()
        gc.set_threshold(20_000, 50, 100)
        yield

    app = FastAPI(title="hollowprint", version=API_VERSION, description=DESCRIPTION, lifespan=lifespan,
                  docs_url=None, redoc_url=None)   # /docs: service.web (offline)
    from .api.deps import Context
    app.state.ctx = Context(settings=settings, store=open_store(settings),
                            keys=KeyChecker(settings.database_url, settings.key_cache_seconds), celery=celery_app)
    install_handlers(app)
    app.include_router(jobs.router, prefix="/v1")
    app.include_router(artefacts.router, prefix="/v1")
    app.include_router(machines.router, prefix="/v1")
    app.include_router(keys.router, prefix="/v1")
    app.include_router(feed.router)
    app.include_router(ops.router)
    web.mount(app)                       # the web UI at /ui/ (no separate server)
    app.add_middleware(BodySizeLimit, max_bytes=settings.max_upload_bytes + 64 * 1024,
                       applies_to=lambda path: path.startswith("/v1/"))
    app.add_middleware(MetricsMiddleware)
    if not settings.auth:
        app.add_middleware(KeylessGuard, bound=settings.host)       # DNS rebinding and cross-site requests
    app.openapi = lambda: openapi_schema(app)
    return app


def openapi_schema(app: FastAPI) -> dict:
    """The OpenAPI document, with FastAPI's default 422 body replaced by ours."""
    if app.openapi_schema:
        return app.openapi_schema
    doc = get_openapi(title=app.title, version=app.version, description=app.description, routes=app.routes)
    for route, path in doc.get("paths", {}).items():
        for op in path.values():
            if not route.startswith("/v1/") and route != "/metrics":
                op["security"] = []                 # health needs no key
            resp = op.get("responses", {})
            if "422" in resp:
                resp["422"] = {"description": "invalid input (code says what)",
                               "content": {"application/json": {"schema": {"$ref": "#/components/schemas/ErrorBody"}}}}
            if route.startswith("/v1/"):
                op["responses"].setdefault("400", {
                    "description": "malformed request (unparsable body or multipart data)",
                    "content": {"application/json": {"schema": {"$ref": "#/components/schemas/ErrorBody"}}}})
                op["responses"].setdefault("503", {
                    "description": "database or artefact store unreachable (retry after Retry-After seconds)",
                    "content": {"application/json": {"schema": {"$ref": "#/components/schemas/ErrorBody"}}}})
            op.setdefault("responses", {}).setdefault("500", {
                "description": "internal error (a bug; logged)",
                "content": {"application/json": {"schema": {"$ref": "#/components/schemas/ErrorBody"}}}})
    comps = doc.get("components", {}).get("schemas", {})
    comps.pop("HTTPValidationError", None)
    comps.pop("ValidationError", None)
    doc.setdefault("components", {})["securitySchemes"] = {
        "bearer": {"type": "http", "scheme": "bearer", "description": "API key hp_<id>_<secret>"}}
    doc["security"] = [{"bearer": []}]
    app.openapi_schema = doc
    return doc
