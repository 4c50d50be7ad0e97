"""The HTTP API in-process (SQLite, local store): auth, submission, errors, downloads.

Jobs are run in-process by the worker's own run function (the code a Celery worker runs),
so these tests need no server; the real-process flows are in test_service_e2e.py.
"""
from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from service_util import FAST_PARAMS, tiny_column

from service.app import create_app
from service.auth import create_key
from service.db import session_scope
from service.models import Job, JobEvent
from service.settings import Settings
from service.store import open_store
from worker.celery_app import make_celery
from worker.runner import run_plan

BAD = Path(__file__).parent / "data" / "bad"


@pytest.fixture(scope="module")
def env(tmp_path_factory):
    d = tmp_path_factory.mktemp("api")
    settings = Settings(data_dir=d, max_upload_bytes=2 * 1024 * 1024, lease_seconds=5)
    app = create_app(settings, celery_app=make_celery(settings))
    with TestClient(app) as client:
        keys = {r: create_key(settings.database_url, f"{r}-key", r)[0]
                for r in ("submitter", "operator", "machine", "admin")}
        keys["submitter2"] = create_key(settings.database_url, "other", "submitter")[0]
        mesh = tiny_column(d / "tiny.stl")
        yield {"client": client, "settings": settings, "keys": keys, "mesh": mesh, "dir": d}


def H(env, role):
    return {"Authorization": f"Bearer {env['keys'][role]}"}


def submit(env, role="submitter", data=None, name="tiny.stl", params=FAST_PARAMS, headers=None, **form):
    files = {"file": (name, data if data is not None else env["mesh"].read_bytes(), "application/octet-stream")}
    if params is not None:
        form["params"] = params
    return env["client"].post("/v1/jobs", files=files, data=form, headers={**H(env, role), **(headers or {})})


def err(r, status, code):
    assert r.status_code == status, r.text
    body = r.json()
    assert body["error"]["code"] == code, body
    assert body["error"]["message"]
    return body


@pytest.fixture(scope="module")
def done_job(env):
    r = submit(env)
    assert r.status_code == 201, r.text
    jid = r.json()["id"]
    s = env["settings"]
    assert run_plan(s, open_store(s), jid).status == "succeeded"
    return jid


def test_health_and_ready(env):
    c = env["client"]
    assert c.get("/healthz").json()["status"] == "ok"
    r = c.get("/readyz")
    assert r.status_code == 200, r.text
    assert set(r.json()["checks"]) == {"database", "store", "broker"}


def test_auth_401_vs_403(env):
    c = env["client"]
    err(c.get("/v1/jobs"), 401, "unauthorized")
    err(c.get("/v1/jobs", headers={"Authorization": "Bearer nonsense"}), 401, "key_invalid")
    err(c.get("/v1/jobs", headers={"Authorization": "Bearer hp_0123456789ab_" + "x" * 43}), 401, "key_invalid")
    assert c.get("/v1/jobs", headers={"X-API-Key": env["keys"]["submitter"]}).status_code == 200
    err(c.post("/v1/jobs/abc/release", json={"machine": "ur5-1"}, headers=H(env, "submitter")), 403, "role_forbidden")
    err(submit(env, role="machine"), 403, "role_forbidden")
    assert c.get("/v1/whoami", headers=H(env, "operator")).json()["role"] == "operator"


def test_revoked_key_is_refused(env):
    from service.auth import revoke_key
    s = env["settings"]
    key, rec = create_key(s.database_url, "short-lived", "submitter")
    c = env["client"]
    assert c.get("/v1/jobs", headers={"Authorization": f"Bearer {key}"}).status_code == 200
    revoke_key(s.database_url, rec.id)
    c.app.state.ctx.keys._cache.clear()          # the cache keeps a key for key_cache_seconds at most
    err(c.get("/v1/jobs", headers={"Authorization": f"Bearer {key}"}), 401, "key_revoked")


def test_submit_plan_and_download(env, done_job):
    c = env["client"]
    r = c.get(f"/v1/jobs/{done_job}", headers=H(env, "submitter"))
    job = r.json()
    assert job["state"] == "succeeded" and job["progress"] == 1.0
    assert set(job["stages"]) >= {"intake", "skeleton", "sequence", "verify", "hollow", "toolpath", "programs"}
    assert all(st["fraction"] == 1.0 and st["seconds"] is not None for st in job["stages"].values())
    assert job["summary"]["layers"] > 3
    names = {a["name"] for a in job["artefacts"]}
    assert {"mesh", "layers", "toolpath", "gcode", "ur5_program", "report", "intake", "skeleton"} <= names
    for a in job["artefacts"]:
        d = c.get(a["url"], headers=H(env, "submitter"))
        assert d.status_code == 200
        assert hashlib.sha256(d.content).hexdigest() == a["sha256"] == d.headers["etag"].strip('"')
        assert int(d.headers["content-length"]) == a["size"] == len(d.content)
        assert d.headers["content-type"].startswith(a["content_type"])
    rep = c.get(f"/v1/jobs/{done_job}/artefacts/report", headers=H(env, "submitter")).json()
    assert rep["ok"] is True
    tr = c.get(f"/v1/jobs/{done_job}/transitions", headers=H(env, "submitter")).json()
    assert [t["to_state"] for t in tr] == ["queued", "running", "succeeded"]


def test_conditional_and_range(env, done_job):
    c = env["client"]
    url = f"/v1/jobs/{done_job}/artefacts/gcode"
    full = c.get(url, headers=H(env, "submitter"))
    etag = full.headers["etag"]
    assert c.get(url, headers={**H(env, "submitter"), "If-None-Match": etag}).status_code == 304
    r = c.get(url, headers={**H(env, "submitter"), "Range": "bytes=10-99"})
    assert r.status_code == 206 and r.content == full.content[10:100]
    assert r.headers["content-range"] == f"bytes 10-99/{len(full.content)}"
    r = c.get(url, headers={**H(env, "submitter"), "Range": "bytes=-50"})
    assert r.status_code == 206 and r.content == full.content[-50:]
    r = c.get(url, headers={**H(env, "submitter"), "Range": "bytes=100-"})
    assert r.content == full.content[100:]
    r = c.get(url, headers={**H(env, "submitter"), "Range": "bytes=10-20", "If-Range": '"stale"'})
    assert r.status_code == 200 and r.content == full.content
    err(c.get(url, headers={**H(env, "submitter"), "Range": f"bytes={len(full.content)}-"}), 416,
        "range_not_satisfiable")
    err(c.get(url, headers={**H(env, "submitter"), "Range": "bytes=0-1,5-9"}), 416, "range_not_satisfiable")


@pytest.mark.parametrize("name", ["..%2F..%2Fetc%2Fpasswd", "%2e%2e", "..%5C..%5Cwin.ini", "REPORT", "report.json",
                                  "a" * 65, "layers%00"])
def test_artefact_names_never_touch_the_filesystem(env, done_job, name):
    r = env["client"].get(f"/v1/jobs/{done_job}/artefacts/{name}", headers=H(env, "submitter"))
    assert r.status_code == 404, r.text
    assert r.json()["error"]["code"] in ("artefact_not_found", "not_found")


def test_other_submitters_jobs_are_invisible(env, done_job):
    c = env["client"]
    err(c.get(f"/v1/jobs/{done_job}", headers=H(env, "submitter2")), 404, "job_not_found")
    assert all(j["id"] != done_job for j in c.get("/v1/jobs", headers=H(env, "submitter2")).json()["data"])
    assert c.get(f"/v1/jobs/{done_job}", headers=H(env, "operator")).status_code == 200


def test_unknown_job_404(env):
    err(env["client"].get("/v1/jobs/deadbeefdeadbeef", headers=H(env, "submitter")), 404, "job_not_found")
    err(env["client"].post("/v1/jobs/deadbeefdeadbeef/cancel", headers=H(env, "submitter")), 404, "job_not_found")
    err(env["client"].get("/v1/jobs/" + "x" * 300, headers=H(env, "submitter")), 404, "job_not_found")


def test_cancel_and_conflicts(env, done_job):
    c = env["client"]
    err(c.post(f"/v1/jobs/{done_job}/cancel", headers=H(env, "submitter")), 409, "invalid_state")
    r = submit(env)
    jid = r.json()["id"]
    r = c.post(f"/v1/jobs/{jid}/cancel", headers=H(env, "submitter"))
    assert r.status_code == 202 and r.json()["state"] == "cancelled"
    err(c.post(f"/v1/jobs/{jid}/cancel", headers=H(env, "submitter")), 409, "invalid_state")
    err(c.post(f"/v1/jobs/{jid}/release", json={"machine": "ur5-1"}, headers=H(env, "operator")), 409,
        "invalid_state")
    s = env["settings"]
    assert run_plan(s, open_store(s), jid).status == "skipped"      # a late message does nothing


def test_release_by_operator(env, tmp_path):
    s = env["settings"]
    jid = submit(env).json()["id"]
    assert run_plan(s, open_store(s), jid).status == "succeeded"
    c = env["client"]
    err(c.post(f"/v1/jobs/{jid}/release", json={}, headers=H(env, "operator")), 422, "invalid_request")
    err(c.post(f"/v1/jobs/{jid}/release", json={"machine": "../x"}, headers=H(env, "operator")), 422,
        "invalid_request")
    r = c.post(f"/v1/jobs/{jid}/release", json={"pool": "cell-a"}, headers=H(env, "operator"))
    assert r.status_code == 200 and r.json()["state"] == "released" and r.json()["released_to"] == "pool:cell-a"
    err(c.post(f"/v1/jobs/{jid}/release", json={"pool": "cell-a"}, headers=H(env, "operator")), 409, "invalid_state")
    tr = c.get(f"/v1/jobs/{jid}/transitions", headers=H(env, "operator")).json()
    assert tr[-1]["to_state"] == "released" and tr[-1]["actor"] != "worker"


def test_idempotency_key(env):
    r1 = submit(env, headers={"Idempotency-Key": "order-4711"})
    assert r1.status_code == 201
    r2 = submit(env, headers={"Idempotency-Key": "order-4711"})
    assert r2.status_code == 200 and r2.json()["id"] == r1.json()["id"]
    err(submit(env, headers={"Idempotency-Key": "order-4711"}, params='{"overhang_angle": 40}'), 422,
        "idempotency_key_reused")
    # the same key of another submitter is another job
    r3 = submit(env, role="submitter2", headers={"Idempotency-Key": "order-4711"})
    assert r3.status_code == 201 and r3.json()["id"] != r1.json()["id"]


def _job_count(env) -> int:
    with session_scope(env["settings"].database_url, write=False) as s:
        return s.query(Job).count()


def _blob_count(env) -> int:
    return sum(1 for _ in open_store(env["settings"]).blobs())


@pytest.mark.parametrize("case", json.loads((BAD / "expected.json").read_text()).items(), ids=lambda c: c[0])
def test_bad_meshes_are_422_and_store_nothing(env, case):
    fname, code = case
    before = (_job_count(env), _blob_count(env))
    r = submit(env, data=(BAD / fname).read_bytes(), name=fname)
    err(r, 422, code)
    assert (_job_count(env), _blob_count(env)) == before


@pytest.mark.parametrize("params,code", [
    ('{"overhang_angle": 95}', "params_invalid"), ('{"nozzle_diameter": -1}', "params_invalid"),
    ('{"no_such_param": 1}', "params_invalid"), ("{not json", "params_invalid_json"), ("[1,2]", "params_invalid"),
    ('{"layer_thickness_max": 0.5}', "params_invalid"), ('{"overhang_angle": NaN}', "params_invalid_json"),
])
def test_bad_params_are_422(env, params, code):
    before = _job_count(env)
    body = err(submit(env, params=params), 422, code)
    assert _job_count(env) == before
    if code == "params_invalid" and "no_such" in params:
        assert "no_such_param" in body["error"]["message"]


def test_other_bad_requests(env):
    c = env["client"]
    before = _job_count(env)
    err(c.post("/v1/jobs", headers=H(env, "submitter")), 422, "invalid_request")                  # no file
    err(submit(env, machine="{oops"), 422, "machine_invalid_json")
    err(submit(env, machine='{"nozzle": {"no_such": 1}}'), 422, "machine_invalid")
    err(submit(env, webhook_url="https://169.254.169.254/latest"), 422, "webhook_not_allowed")
    err(submit(env, headers={"Idempotency-Key": " "}), 422, "idempotency_key_invalid")
    err(c.get("/v1/jobs?limit=0", headers=H(env, "submitter")), 422, "invalid_request")
    err(c.get("/v1/jobs?state=bogus", headers=H(env, "submitter")), 422, "invalid_request")
    err(c.get("/v1/jobs?cursor=@@@", headers=H(env, "submitter")), 422, "cursor_invalid")
    assert _job_count(env) == before


def test_upload_over_the_cap_is_413(env):
    before = (_job_count(env), _blob_count(env))
    big = b"solid x\n" + b" " * (3 * 1024 * 1024)
    err(submit(env, data=big), 413, "payload_too_large")
    assert (_job_count(env), _blob_count(env)) == before


def test_list_filters_and_pagination(env, done_job):
    c = env["client"]
    seen = []
    cursor = None
    while True:
        q = "/v1/jobs?limit=2" + (f"&cursor={cursor}" if cursor else "")
        page = c.get(q, headers=H(env, "submitter")).json()
        seen += [j["id"] for j in page["data"]]
        cursor = page["next_cursor"]
        if not cursor:
            break
    assert len(seen) == len(set(seen)) and done_job in seen
    ok = c.get("/v1/jobs?state=succeeded", headers=H(env, "submitter")).json()["data"]
    assert ok and all(j["state"] == "succeeded" for j in ok)


def test_status_is_cheap_and_private(env, done_job):
    c = env["client"]
    st = c.get(f"/v1/jobs/{done_job}/status", headers=H(env, "submitter")).json()
    full = c.get(f"/v1/jobs/{done_job}", headers=H(env, "submitter")).json()
    assert st == {k: full[k] for k in st}
    err(c.get(f"/v1/jobs/{done_job}/status", headers=H(env, "submitter2")), 404, "job_not_found")
    err(c.get(f"/v1/jobs/{done_job}/status"), 401, "unauthorized")


def test_sse_stream_ends_with_the_final_state(env, done_job):
    with env["client"].stream("GET", f"/v1/jobs/{done_job}/events", headers=H(env, "submitter")) as r:
        assert r.status_code == 200 and r.headers["content-type"].startswith("text/event-stream")
        text = "".join(r.iter_text())
    events = [blk for blk in text.split("\n\n") if blk.strip()]
    assert events[-1].splitlines()[1] == "event: end"
    assert json.loads(events[-1].splitlines()[2][6:])["state"] == "succeeded"


def test_metrics(env, done_job):
    assert env["client"].get(f"/v1/jobs/{done_job}", headers=H(env, "submitter")).status_code == 200
    # issue 17 item 9: no key, or a submitter's, gets no metrics
    err(env["client"].get("/metrics"), 401, "unauthorized")
    err(env["client"].get("/metrics", headers=H(env, "submitter")), 403, "role_forbidden")
    from service import metrics as m
    m._counted["at"] = -1e9                       # the count is cached: read it afresh for this test
    r = env["client"].get("/metrics", headers=H(env, "operator"))
    assert r.status_code == 200
    assert 'hollowprint_jobs{state="succeeded"}' in r.text
    assert 'route="/v1/jobs/{job_id}",status="200"' in r.text
    # many scrapes, one GROUP BY (counted, not timed)
    from sqlalchemy import event

    from service.db import engine_for
    seen = []
    hook = lambda conn, cur, stmt, *a: seen.append(stmt) if "GROUP BY" in stmt.upper() else None  # noqa: E731
    eng = engine_for(env["settings"].database_url)
    event.listen(eng, "before_cursor_execute", hook)
    try:
        for _ in range(20):
            assert env["client"].get("/metrics", headers=H(env, "operator")).status_code == 200
    finally:
        event.remove(eng, "before_cursor_execute", hook)
    assert len(seen) <= 1, seen


def test_events_record_actor_and_time(env, done_job):
    with session_scope(env["settings"].database_url, write=False) as s:
        evs = s.query(JobEvent).filter_by(job_id=done_job).order_by(JobEvent.id).all()
    assert evs[0].actor == env["keys"]["submitter"].split("_")[1]
    assert all(e.at is not None and e.at.tzinfo is not None for e in evs)


def test_infrastructure_outages_are_503_not_500(tmp_path):
    """A database or store that is down is the service's problem, said as 503 + Retry-After."""
    settings = Settings(data_dir=tmp_path, auth=False)
    app = create_app(settings, celery_app=make_celery(settings))
    with TestClient(app, base_url="http://127.0.0.1") as c:                 # keyless: loopback hosts only
        store = c.app.state.ctx.store

        def down(*_a, **_k):
            from service.store import StoreError
            raise StoreError("disk gone")
        store.put_bytes = down
        mesh = tiny_column(tmp_path / "t.stl")
        r = c.post("/v1/jobs", files={"file": ("t.stl", mesh.read_bytes())}, data={"params": FAST_PARAMS})
        assert r.status_code == 503 and r.json()["error"]["code"] == "store_unavailable"
        assert r.headers["retry-after"] == "5"
        c.app.state.ctx.settings = settings.model_copy(update={"database_url": "postgresql+psycopg://nobody@127.0.0.1:1/x"})
        r = c.get("/v1/jobs")
        assert r.status_code == 503 and r.json()["error"]["code"] == "database_unavailable"


@pytest.mark.parametrize("machine,code", [
    ("[" * 50_000 + "]" * 50_000, "machine_invalid_json"),            # nesting the parser cannot take
    ('{"ur5": {"max_tcp_speed": 1e999}}', "machine_invalid_json"),    # an infinite speed
    ('{"ur5": {"max_tcp_speed": 1e300}}', "machine_invalid"),         # a finite absurd one
    ('{"ur5": {"max_tcp_speed": NaN}}', "machine_invalid_json"),
    ("[1, 2]", "machine_invalid"),
    ("x" * 300_000, "machine_invalid"),
])
def test_a_bad_machine_field_is_a_422_never_a_500(env, machine, code):
    """Issue 17 item 9: 50,000 nested '[' in the machine field gave a 500 (RecursionError), and
    1e999 was accepted as a speed."""
    err(submit(env, machine=machine), 422, code)


def test_the_sqlite_database_is_private(env):
    """Issue 17 item 9: the SQLite file (key hashes, every job) was world-readable."""
    import stat
    url = env["settings"].database_url
    assert url.startswith("sqlite")
    path = Path(url.split("///", 1)[-1])
    for p in (path, path.with_name(path.name + "-wal")):
        if p.exists():
            assert stat.S_IMODE(p.stat().st_mode) & 0o077 == 0, (p, oct(p.stat().st_mode))


def test_keyless_mode_refuses_dns_rebinding_and_cross_site_requests(tmp_path):
    """Issue 17 item 8: in keyless mode a ``Host: attacker.example`` request got the admin
    identity, and cross-site simple requests submitted and cancelled jobs."""
    settings = Settings(data_dir=tmp_path, auth=False)
    app = create_app(settings, celery_app=make_celery(settings))
    mesh = tiny_column(tmp_path / "t.stl")
    files = {"file": ("t.stl", mesh.read_bytes())}
    with TestClient(app, base_url="http://127.0.0.1:8000") as c:
        assert c.get("/v1/whoami").json()["role"] == "admin"                  # loopback: served
        assert c.get("/v1/whoami", headers={"Host": "localhost:8000"}).status_code == 200
        assert c.get("/v1/whoami", headers={"Host": "[::1]:8000"}).status_code == 200
        err(c.get("/v1/whoami", headers={"Host": "attacker.example"}), 421, "host_refused")
        err(c.get("/ui/", headers={"Host": "attacker.example:8000"}), 421, "host_refused")
        err(c.post("/v1/jobs", files=files, data={"params": FAST_PARAMS},
                   headers={"Origin": "https://attacker.example"}), 403, "cross_origin")
        err(c.post("/v1/jobs", files=files, data={"params": FAST_PARAMS}, headers={"Origin": "null"}), 403,
            "cross_origin")
        err(c.post("/v1/jobs", files=files, data={"params": FAST_PARAMS}, headers={"Sec-Fetch-Site": "cross-site"}),
            403, "cross_origin")
        r = c.post("/v1/jobs", files=files, data={"params": FAST_PARAMS}, headers={"Origin": "http://127.0.0.1:8000"})
        assert r.status_code == 201, r.text                                    # the web UI's own origin
        jid = r.json()["id"]
        err(c.post(f"/v1/jobs/{jid}/cancel", headers={"Origin": "http://evil.test"}), 403, "cross_origin")
        assert c.post(f"/v1/jobs/{jid}/cancel").status_code == 202               # no Origin: a script
    # with keys (the default) the host is not checked: a page cannot attach the key anyway
    s2 = Settings(data_dir=tmp_path / "k")
    with TestClient(create_app(s2, celery_app=make_celery(s2))) as c:
        assert c.get("/healthz", headers={"Host": "api.example"}).status_code == 200


def test_one_key_gets_429_before_its_100th_quick_submission(tmp_path):
    """Issue 17 item 3: 300 submissions from one key in 4 s all got 201. Now a key may submit
    ``submit_per_minute`` jobs in any minute and hold ``max_active_jobs`` queued or running; beyond,
    429 with Retry-After, and nothing is stored. Other keys are not affected; admins are exempt."""
    settings = Settings(data_dir=tmp_path, submit_per_minute=60, max_active_jobs=1000)
    app = create_app(settings, celery_app=make_celery(settings))
    with TestClient(app) as c:
        keys = {"a": create_key(settings.database_url, "a", "submitter")[0],
                "b": create_key(settings.database_url, "b", "submitter")[0],
                "admin": create_key(settings.database_url, "adm", "admin")[0]}
        mesh = tiny_column(tmp_path / "t.stl").read_bytes()
        e = {"client": c, "keys": keys, "mesh": tmp_path / "t.stl"}
        codes = []
        for _ in range(100):
            r = submit(e, role="a")
            codes.append(r.status_code)
            if r.status_code == 429:
                break
        assert codes.count(201) == 60 and codes[-1] == 429, codes
        body = r.json()
        assert body["error"]["code"] == "rate_limited" and 1 <= int(r.headers["retry-after"]) <= 60
        assert submit(e, role="b").status_code == 201                     # another key: its own quota
        assert submit(e, role="admin").status_code == 201                 # admins are exempt
        with session_scope(settings.database_url, write=False) as s:
            assert s.query(Job).count() == 62
        assert len(mesh) > 0
    # the active-job limit, and the service's caps on what one plan may ask for
    s2 = Settings(data_dir=tmp_path / "2", submit_per_minute=0, max_active_jobs=3)
    with TestClient(create_app(s2, celery_app=make_celery(s2))) as c:
        keys = {"a": create_key(s2.database_url, "a", "submitter")[0]}
        e = {"client": c, "keys": keys, "mesh": tmp_path / "t.stl"}
        assert [submit(e, role="a").status_code for _ in range(3)] == [201] * 3
        err(submit(e, role="a"), 429, "too_many_active_jobs")
        big = json.dumps({"max_layers": 50_000})
        err(submit(e, role="a", params=big), 422, "params_over_limit")
        err(submit(e, role="a", params=json.dumps({"build_volume": [5000, 10, 10]})), 422, "params_over_limit")
        for enormous in ({"search_tolerance": 1e-300}, {"layer_thickness_min": 1e-6}, {"geodesic_threshold": 1e6}):
            body = err(submit(e, role="a", params=json.dumps(enormous)), 422, "params_over_limit")
            assert next(iter(enormous)) in body["error"]["message"]
