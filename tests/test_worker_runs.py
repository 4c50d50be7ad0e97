"""A worker's run of a job, in-process: cancellation, lost leases, transient failures,
attempt limits, retention, webhooks over the lifecycle, migrations against the models."""
from __future__ import annotations

import threading
import time
from datetime import timedelta

import pytest
from service_util import FAST_PARAMS, pg_database, tiny_column

from service import jobs as crud
from service.db import engine_for, migrate, session_scope
from service.models import Artefact, Base, Job, JobEvent, utcnow
from service.settings import Settings
from service.store import StoreError, open_store
from service.uploads import check_mesh_upload, parse_params_field
from worker import reconciler
from worker.runner import run_plan


@pytest.fixture
def env(tmp_path):
    s = Settings(data_dir=tmp_path / "data", lease_seconds=2.0, max_attempts=2, progress_min_interval=0.0)
    migrate(s.database_url)
    mesh = tiny_column(tmp_path / "tiny.stl")
    return {"s": s, "store": open_store(s), "mesh": mesh}


def new_job(env, params=FAST_PARAMS, **fields) -> str:
    data = env["mesh"].read_bytes()
    p = parse_params_field(params)
    up = check_mesh_upload(data, "tiny.stl", p)
    env["store"].put_bytes(data)
    with session_scope(env["s"].database_url) as s:
        job = crud.create_job(s, owner="tester", name="tiny", mesh_sha256=up.sha256, mesh_size=up.size,
                              mesh_format=up.format, params=p.model_dump(mode="json", exclude_defaults=True), **fields)
        return job.id


def get(env, jid) -> Job:
    with session_scope(env["s"].database_url, write=False) as s:
        return s.get(Job, jid)


def events(env, jid) -> list[tuple[str | None, str, str]]:
    with session_scope(env["s"].database_url, write=False) as s:
        return [(e.from_state, e.to_state, e.actor) for e in
                s.query(JobEvent).filter_by(job_id=jid).order_by(JobEvent.id)]


def run_in_thread(env, jid):
    box = {}
    t = threading.Thread(target=lambda: box.setdefault("out", run_plan(env["s"], env["store"], jid)))
    t.start()
    return t, box


def wait_running(env, jid, stage_not=(None, "intake")):
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        j = get(env, jid)
        if j.state == "running" and j.stage not in stage_not:
            return j
        time.sleep(0.01)
    raise AssertionError(f"never running: {j.state} {j.stage}")


def test_cancel_while_running_stops_the_plan(env):
    jid = new_job(env)
    t, box = run_in_thread(env, jid)
    wait_running(env, jid)
    with session_scope(env["s"].database_url) as s:
        crud.request_cancel(s, s.get(Job, jid), "operator-x")
    t.join(60)
    assert box["out"].status == "cancelled"
    j = get(env, jid)
    assert j.state == "cancelled" and j.finished_at is not None and j.run_token is None
    ev = events(env, jid)
    assert ev[-1][1] == "cancelled"
    assert any(a == "operator-x" for _f, _t, a in ev)                   # who asked is recorded
    with session_scope(env["s"].database_url, write=False) as s:
        assert s.query(Artefact).filter_by(job_id=jid).count() == 0      # nothing half-stored


def test_a_run_that_lost_its_lease_writes_nothing(env):
    jid = new_job(env)
    t, box = run_in_thread(env, jid)
    wait_running(env, jid)
    with session_scope(env["s"].database_url) as s:             # another run took the job over
        job = s.get(Job, jid)
        job.run_token = "someoneelse00000"
    t.join(60)
    assert box["out"].status == "lease_lost"
    j = get(env, jid)
    assert j.state == "running" and j.run_token == "someoneelse00000"    # untouched by the lost run
    with session_scope(env["s"].database_url, write=False) as s:
        assert s.query(Artefact).filter_by(job_id=jid).count() == 0


def test_transient_store_failure_requeues(env, monkeypatch):
    jid = new_job(env)
    store = env["store"]

    def broken(*_a, **_k):
        raise StoreError("store unreachable")
    monkeypatch.setattr(store, "get_to_file", broken)
    out = run_plan(env["s"], store, jid)
    assert out.status == "requeued"
    j = get(env, jid)
    assert j.state == "queued" and j.attempts == 1 and j.run_token is None
    monkeypatch.undo()
    assert run_plan(env["s"], store, jid).status == "succeeded"
    assert get(env, jid).attempts == 2


def test_expired_leases_are_requeued_then_fail_after_max_attempts(env):
    jid = new_job(env)
    s = env["s"]
    for attempt in (1, 2):
        with session_scope(s.database_url) as db:
            c = crud.claim(db, jid, f"doomed-{attempt}", lease_s=0.01, max_attempts=s.max_attempts)
            assert c is not None and c.attempt == attempt
        time.sleep(0.05)
        with session_scope(s.database_url) as db:
            assert crud.requeue_lost(db) == [jid]
        assert get(env, jid).state == "queued"
    assert run_plan(s, env["store"], jid).status == "skipped"
    j = get(env, jid)
    assert j.state == "failed" and j.error_code == "too_many_attempts"
    assert [t for _f, t, _a in events(env, jid)] == ["queued", "running", "queued", "running", "queued", "failed"]


def test_duplicate_messages_run_a_job_once(env):
    jid = new_job(env)
    outs = []
    ts = [threading.Thread(target=lambda: outs.append(run_plan(env["s"], env["store"], jid).status)) for _ in range(3)]
    for t in ts:
        t.start()
    for t in ts:
        t.join(120)
    assert sorted(outs) == ["skipped", "skipped", "succeeded"]
    assert [t for _f, t, _a in events(env, jid)].count("succeeded") == 1


def test_plan_errors_fail_the_job_with_the_planner_code(env):
    jid = new_job(env, params='{"skeleton_samples": 300, "max_layers": 3}')
    out = run_plan(env["s"], env["store"], jid)
    assert out.status == "failed"
    j = get(env, jid)
    assert j.state == "failed" and j.error_code and j.error_message
    with session_scope(env["s"].database_url, write=False) as s:     # the failed plan's report is kept
        names = {a.name for a in s.query(Artefact).filter_by(job_id=jid)}
    assert names <= {"report"}


def test_retention_removes_old_artefacts_and_orphans(env):
    s, store = env["s"], env["store"]
    jid = new_job(env)
    assert run_plan(s, store, jid).status == "succeeded"
    orphan = store.put_bytes(b"left behind by a crashed worker").sha256
    assert reconciler.apply_retention(s, store)["jobs_purged"] == 0
    assert store.exists(orphan)                                 # too young to be taken
    later = utcnow() + timedelta(days=s.retention_days + 1)
    import os
    old = time.time() - 2 * reconciler.ORPHAN_GRACE
    p = store._path(orphan)
    os.utime(p, (old, old))
    res = reconciler.apply_retention(s, store, now=later)
    assert res["jobs_purged"] == 1 and res["blobs_removed"] >= 1
    assert not store.exists(orphan)
    j = get(env, jid)
    assert j.purged_at is not None
    with session_scope(s.database_url, write=False) as db:
        assert db.query(Artefact).filter_by(job_id=jid).count() == 0
    # the mesh of a job still within retention is never removed
    jid2 = new_job(env)
    assert store.exists(get(env, jid2).mesh_sha256)


def test_webhooks_follow_the_lifecycle(env, tmp_path):
    from service import webhooks
    from tests.tls_util import make_ca_and_server_cert, start_receiver

    tls = make_ca_and_server_cert(tmp_path / "tls")
    rec, server, thread = start_receiver(tls)
    try:
        s = env["s"].model_copy(update={"webhook_allow_hosts": ["127.0.0.1"], "webhook_secret": "k3y",
                                        "webhook_ca_file": tls.ca_cert})
        url = webhooks.check_webhook_url(rec.url(), s)
        jid = new_job(env, webhook_url=url)
        assert run_plan(s, env["store"], jid).status == "succeeded"
        reconciler.reconcile_once(s, app=_NoBroker())
        assert not rec.requests                  # the reconciler's round sends no webhook (issue 17 item 7)
        webhooks.deliver_due(s)                  # what its WebhookSender thread does
        got = [r.json() for r in rec.requests]
        assert [g["event"] for g in got] == ["job.queued", "job.running", "job.succeeded"]
        assert all(g["job_id"] == jid for g in got)
        for r in rec.requests:
            assert webhooks.verify_signature("k3y", r.headers["x-hollowprint-signature"], r.body)
    finally:
        server.shutdown()
        server.server_close()
        thread.join(5)


class _NoBroker:
    def send_task(self, *a, **k):
        raise ConnectionError("no broker in this test")


def _schema_diff(url: str) -> list:
    from alembic.autogenerate import compare_metadata
    from alembic.migration import MigrationContext

    migrate(url)
    with engine_for(url).connect() as conn:
        return compare_metadata(MigrationContext.configure(conn), Base.metadata)


def test_migrations_match_the_models_on_sqlite(tmp_path):
    assert _schema_diff(f"sqlite:///{tmp_path / 'm.db'}") == []


def test_migrations_match_the_models_on_postgresql():
    with pg_database() as url:
        assert _schema_diff(url) == []
        migrate(url)                                              # idempotent


def _child_queries(url: str, q) -> None:
    from sqlalchemy import text

    from service.db import session_scope as scope
    try:
        for _ in range(200):
            with scope(url, write=False) as s:
                s.execute(text("SELECT 1"))
        q.put("ok")
    except Exception as exc:          # pragma: no cover - the failure is reported to the parent
        q.put(repr(exc))


def test_a_forked_worker_child_never_shares_the_parents_connections():
    """Celery's prefork pool forks after the main process has used the database (migrations,
    reconciler): the child must open its own connections."""
    import multiprocessing as mp

    from sqlalchemy import text
    with pg_database() as url:
        with session_scope(url, write=False) as s:
            s.execute(text("SELECT 1"))                 # the parent's pool now holds a connection
        ctx = mp.get_context("fork")
        q = ctx.Queue()
        kids = [ctx.Process(target=_child_queries, args=(url, q)) for _ in range(2)]
        for k in kids:
            k.start()
        for _ in range(200):
            with session_scope(url, write=False) as s:
                s.execute(text("SELECT 1"))
        results = [q.get(timeout=60) for _ in kids]
        for k in kids:
            k.join(30)
        assert results == ["ok", "ok"]


def test_the_time_limit_holds_inside_a_stage_that_reports_no_progress(env, monkeypatch):
    """Issue 17 item 3: the limit was checked only at progress steps, so a long stage without
    them ran past it (a 60 s limit let a job run 71 s). A stage that would sit silent for 30 s
    under a 1 s limit is cut off: the job fails with time_limit and the stage never finishes."""
    import planner.pipeline as pl
    finished = []

    def silent_previews(*a, **k):
        time.sleep(30)                       # no progress call: only the alarm can stop it
        finished.append(True)
        return {}
    monkeypatch.setattr(pl, "render_previews", silent_previews)
    s = env["s"].model_copy(update={"plan_soft_time_limit": 1, "plan_hard_time_limit": 60})
    jid = new_job(env)
    out = run_plan(s, env["store"], jid)
    assert out.status == "failed" and out.detail == "time_limit", out
    assert not finished
    j = get(env, jid)
    assert j.state == "failed" and j.error_code == "time_limit"
