"""The service side of the machine agent's protocol: register, claim (one winner), lease,
progress, finish, operator commands and resume; a lapsed lease never moves a job to another
robot."""
from __future__ import annotations

import threading
from datetime import timedelta

import pytest
from fastapi.testclient import TestClient
from service_util import FAST_PARAMS, pg_database, tiny_column

from service.app import create_app
from service.auth import create_key
from service.db import session_scope
from service.machines import lapse_leases
from service.models import utcnow
from service.settings import Settings
from service.store import open_store
from worker.celery_app import make_celery
from worker.runner import run_plan


def _world(settings, tmp):
    app = create_app(settings, celery_app=make_celery(settings))
    client = TestClient(app)
    client.__enter__()
    keys = {n: create_key(settings.database_url, n, r)[0] for n, r in
            (("sub", "submitter"), ("op", "operator"), ("m1", "machine"), ("m2", "machine"), ("m3", "machine"))}
    return client, keys


@pytest.fixture(scope="module")
def w(tmp_path_factory):
    d = tmp_path_factory.mktemp("machines")
    settings = Settings(data_dir=d, plate_confirm=False)          # many jobs per machine here
    client, keys = _world(settings, d)
    mesh = tiny_column(d / "tiny.stl")
    yield {"c": client, "k": keys, "s": settings, "mesh": mesh}
    client.__exit__(None, None, None)


def H(w, who):
    return {"Authorization": f"Bearer {w['k'][who]}"}


def planned_job(w) -> str:
    r = w["c"].post("/v1/jobs", files={"file": ("t.stl", w["mesh"].read_bytes())}, data={"params": FAST_PARAMS},
                    headers=H(w, "sub"))
    jid = r.json()["id"]
    assert run_plan(w["s"], open_store(w["s"]), jid).status == "succeeded"
    return jid


def release(w, jid, **target):
    r = w["c"].post(f"/v1/jobs/{jid}/release", json=target, headers=H(w, "op"))
    assert r.status_code == 200, r.text


def assign(w, who, mid, pools=()):
    """The operator assigns machine key ``who`` machine ``mid`` and ``pools`` (issue 17 item 5)."""
    kid = w["k"][who].split("_")[1]
    r = w["c"].put(f"/v1/keys/{kid}/assignment", json={"machine_id": mid, "pools": list(pools)}, headers=H(w, "op"))
    assert r.status_code == 200, r.text
    return r.json()


def register(w, who, mid, pool=None):
    assign(w, who, mid, [pool] if pool else [])
    r = w["c"].post("/v1/machines", json={"machine_id": mid, "pool": pool, "info": {"agent": "test"}},
                    headers=H(w, who))
    assert r.status_code == 200, r.text


def claim(w, who, mid):
    return w["c"].post(f"/v1/machines/{mid}/claim", headers=H(w, who))


@pytest.fixture(scope="module")
def machines(w):
    register(w, "m1", "ur5-a", pool="cell")
    register(w, "m2", "ur5-b", pool="cell")
    register(w, "m3", "ur5-c")


def test_machine_keys_are_bound_to_their_machine(w, machines):
    c = w["c"]
    r = c.post("/v1/machines", json={"machine_id": "ur5-a"}, headers=H(w, "m2"))
    assert r.status_code == 403 and r.json()["error"]["code"] == "machine_key_mismatch"
    assert claim(w, "m2", "ur5-a").status_code == 403
    assert c.post("/v1/machines/ur5-a/heartbeat", json={"state": "idle"}, headers=H(w, "sub")).status_code == 403
    assert claim(w, "m1", "no-such").status_code == 404
    assert c.post("/v1/machines", json={"machine_id": "../x"}, headers=H(w, "m1")).status_code == 422
    ms = c.get("/v1/machines", headers=H(w, "op")).json()
    assert {m["id"] for m in ms} >= {"ur5-a", "ur5-b", "ur5-c"}
    assert {m["id"] for m in c.get("/v1/machines", headers=H(w, "m1")).json()} == {"ur5-a"}


def test_a_machine_key_registers_only_what_an_operator_assigned_it(tmp_path):
    """Issue 17 item 5: a machine key chose its own pool and id (and could claim any pool's jobs).
    Now an unassigned key registers nothing, an assigned one only its machine id, in its pools;
    only operators and admins assign, and only machine keys are assigned."""
    settings = Settings(data_dir=tmp_path, plate_confirm=False)
    client, keys = _world(settings, tmp_path)
    w2 = {"c": client, "k": keys, "s": settings}
    try:
        c = client
        r = c.post("/v1/machines", json={"machine_id": "ur5-x", "pool": "cell"}, headers=H(w2, "m1"))
        assert r.status_code == 403 and r.json()["error"]["code"] == "machine_not_assigned"
        kid = keys["m1"].split("_")[1]
        for who in ("sub", "m1"):                                       # not theirs to assign
            r = c.put(f"/v1/keys/{kid}/assignment", json={"machine_id": "ur5-x"}, headers=H(w2, who))
            assert r.status_code == 403 and r.json()["error"]["code"] == "role_forbidden"
        sub_id = keys["sub"].split("_")[1]
        r = c.put(f"/v1/keys/{sub_id}/assignment", json={"machine_id": "ur5-x"}, headers=H(w2, "op"))
        assert r.status_code == 422 and r.json()["error"]["code"] == "assignment_invalid"
        assert c.put("/v1/keys/000000000000/assignment", json={"machine_id": "x"}, headers=H(w2, "op")).status_code == 404
        got = assign(w2, "m1", "ur5-x", ["cell"])
        assert got["machine_id"] == "ur5-x" and got["pools"] == ["cell"] and got["role"] == "machine"
        r = c.post("/v1/machines", json={"machine_id": "ur5-y"}, headers=H(w2, "m1"))       # another id
        assert r.status_code == 403 and r.json()["error"]["code"] == "machine_key_mismatch"
        r = c.post("/v1/machines", json={"machine_id": "ur5-x", "pool": "other"}, headers=H(w2, "m1"))
        assert r.status_code == 403 and r.json()["error"]["code"] == "pool_not_assigned"
        r = c.post("/v1/machines", json={"machine_id": "ur5-x", "pool": "cell"}, headers=H(w2, "m1"))
        assert r.status_code == 200 and r.json()["pool"] == "cell"
        # a second key assigned the same id cannot take over the registered machine
        assign(w2, "m2", "ur5-x")
        r = c.post("/v1/machines", json={"machine_id": "ur5-x"}, headers=H(w2, "m2"))
        assert r.status_code == 403 and r.json()["error"]["code"] == "machine_key_mismatch"
        # heartbeats: bounded info, and a job the machine does not hold is not recorded
        r = c.post("/v1/machines/ur5-x/heartbeat", json={"state": "idle", "info": {"x": "y" * 5000}},
                   headers=H(w2, "m1"))
        assert r.status_code == 422
        r = c.post("/v1/machines/ur5-x/heartbeat", json={"state": "printing", "job_id": "j" * 20, "layer": 3},
                   headers=H(w2, "m1"))
        assert r.status_code == 200 and r.json()["job_id"] is None
    finally:
        client.__exit__(None, None, None)


def test_full_print_and_visibility(w, machines):
    c = w["c"]
    jid = planned_job(w)
    assert claim(w, "m3", "ur5-c").status_code == 204                      # nothing released yet
    assert c.get(f"/v1/jobs/{jid}", headers=H(w, "m3")).status_code == 404  # not released to it
    release(w, jid, machine="ur5-c")
    assert claim(w, "m1", "ur5-a").status_code == 204                      # released to another machine
    r = claim(w, "m3", "ur5-c")
    assert r.status_code == 200, r.text
    cl = r.json()
    tok, n = cl["token"], cl["job"]["summary"]["layers"]
    assert cl["resume_from"] == 0 and cl["job"]["state"] == "printing"
    art = [a for a in cl["job"]["artefacts"] if a["name"] == "ur5_program"][0]
    assert c.get(art["url"], headers=H(w, "m3")).status_code == 200        # the machine may download
    assert c.get(art["url"], headers=H(w, "m1")).status_code == 404        # another machine may not
    body = {"machine_id": "ur5-c", "token": tok}
    assert c.post(f"/v1/jobs/{jid}/progress", json={**body, "token": "bogus", "layers_done": 1},
                  headers=H(w, "m3")).json()["error"]["code"] == "lease_lost"
    for k in (3, 7):
        r = c.post(f"/v1/jobs/{jid}/progress", json={**body, "layers_done": k}, headers=H(w, "m3"))
        assert r.status_code == 200 and r.json()["command"] is None
    r = c.post(f"/v1/jobs/{jid}/progress", json={**body, "layers_done": 2}, headers=H(w, "m3"))
    assert r.status_code == 409 and r.json()["error"]["code"] == "progress_backwards"
    r = c.post(f"/v1/jobs/{jid}/finish", json={**body, "outcome": "done", "layers_done": n - 1}, headers=H(w, "m3"))
    assert r.status_code == 409 and r.json()["error"]["code"] == "incomplete"
    r = c.post(f"/v1/jobs/{jid}/finish", json={**body, "outcome": "done", "layers_done": n}, headers=H(w, "m3"))
    assert r.status_code == 200 and r.json()["state"] == "done" and r.json()["layers_done"] == n
    assert c.post(f"/v1/jobs/{jid}/lease", json=body, headers=H(w, "m3")).status_code == 409
    tr = [t["to_state"] for t in c.get(f"/v1/jobs/{jid}/transitions", headers=H(w, "op")).json()]
    assert tr[-3:] == ["released", "printing", "done"]


def test_operator_cancel_reaches_the_agent(w, machines):
    c = w["c"]
    jid = planned_job(w)
    release(w, jid, machine="ur5-c")
    tok = claim(w, "m3", "ur5-c").json()["token"]
    body = {"machine_id": "ur5-c", "token": tok}
    assert c.post(f"/v1/jobs/{jid}/command", json={"command": "pause"}, headers=H(w, "sub")).status_code == 403
    r = c.post(f"/v1/jobs/{jid}/cancel", headers=H(w, "op"))
    assert r.status_code == 202
    assert c.post(f"/v1/jobs/{jid}/lease", json=body, headers=H(w, "m3")).json()["command"] == "cancel"
    r = c.post(f"/v1/jobs/{jid}/finish", json={**body, "outcome": "aborted", "reason": "cancelled by operator",
                                              "layers_done": 4, "detail": {"segment": 17}}, headers=H(w, "m3"))
    job = r.json()
    assert job["state"] == "cancelled" and job["print_detail"]["segment"] == 17     # final: no resume
    assert job["print_detail"]["reason"] == "cancelled by operator" and job["layers_done"] == 4
    assert c.post(f"/v1/jobs/{jid}/resume", json={}, headers=H(w, "op")).status_code == 409


def test_a_submitter_cannot_stop_a_robot(w, machines):
    """Issue 17 item 4: from release on, cancel (like pause and resume) is an operator's action;
    the owning submitter gets 403 in every robot state, and the history names the real actor."""
    c = w["c"]
    jid = planned_job(w)
    release(w, jid, machine="ur5-c")
    r = c.post(f"/v1/jobs/{jid}/cancel", headers=H(w, "sub"))
    assert r.status_code == 403 and r.json()["error"]["code"] == "operator_required"
    tok = claim(w, "m3", "ur5-c").json()["token"]
    body = {"machine_id": "ur5-c", "token": tok}
    r = c.post(f"/v1/jobs/{jid}/cancel", headers=H(w, "sub"))                      # printing
    assert r.status_code == 403 and r.json()["error"]["code"] == "operator_required"
    assert c.post(f"/v1/jobs/{jid}/lease", json=body, headers=H(w, "m3")).json()["command"] is None
    assert c.get(f"/v1/jobs/{jid}", headers=H(w, "sub")).json()["state"] == "printing"
    r = c.post(f"/v1/jobs/{jid}/finish", json={**body, "outcome": "interrupted", "reason": "e-stop",
                                              "layers_done": 2}, headers=H(w, "m3"))
    assert r.json()["state"] == "interrupted"
    r = c.post(f"/v1/jobs/{jid}/cancel", headers=H(w, "sub"))                      # interrupted
    assert r.status_code == 403 and r.json()["error"]["code"] == "operator_required"
    # the operator may; the history names the operator's key, not "the operator"
    c.post(f"/v1/jobs/{jid}/resume", json={}, headers=H(w, "op"))
    tok = claim(w, "m3", "ur5-c").json()["token"]
    body = {"machine_id": "ur5-c", "token": tok}
    assert c.post(f"/v1/jobs/{jid}/cancel", headers=H(w, "op")).status_code == 202
    op_id = w["k"]["op"].split("_")[1]
    r = c.post(f"/v1/jobs/{jid}/finish", json={**body, "outcome": "aborted", "reason": "stopped for cancel",
                                              "layers_done": 3}, headers=H(w, "m3"))
    assert r.json()["state"] == "cancelled"
    tr = c.get(f"/v1/jobs/{jid}/transitions", headers=H(w, "op")).json()
    assert f"cancelled by operator {op_id}" in tr[-1]["detail"]
    assert any(t["actor"] == op_id and t["detail"] == "cancel requested" for t in tr)


def test_status_follows_the_same_access_rule_as_the_job(w, machines):
    """Issue 17 item 9: ``/status`` of a released job is not readable by any machine key, only by
    those of the machines it was released to (the job itself is a 404 to the others)."""
    c = w["c"]
    jid = planned_job(w)
    release(w, jid, machine="ur5-c")
    for who, code in (("m1", 404), ("m2", 404), ("m3", 200), ("op", 200), ("sub", 200)):
        assert c.get(f"/v1/jobs/{jid}/status", headers=H(w, who)).status_code == code, who
        assert c.get(f"/v1/jobs/{jid}", headers=H(w, who)).status_code == code, who
    pooled = planned_job(w)
    release(w, pooled, pool="cell")
    for who, code in (("m1", 200), ("m2", 200), ("m3", 404)):
        assert c.get(f"/v1/jobs/{pooled}/status", headers=H(w, who)).status_code == code, who
        assert c.get(f"/v1/jobs/{pooled}", headers=H(w, who)).status_code == code, who
    c.post(f"/v1/jobs/{jid}/cancel", headers=H(w, "op"))
    c.post(f"/v1/jobs/{pooled}/cancel", headers=H(w, "op"))


def test_a_lapsed_lease_goes_to_the_operator_not_to_another_robot(w, machines):
    c = w["c"]
    jid = planned_job(w)
    release(w, jid, pool="cell")
    r = claim(w, "m1", "ur5-a")
    tok = r.json()["token"]
    c.post(f"/v1/jobs/{jid}/progress", json={"machine_id": "ur5-a", "token": tok, "layers_done": 5}, headers=H(w, "m1"))
    with session_scope(w["s"].database_url) as s:                      # the agent died: no renewals
        assert lapse_leases(s, now=utcnow() + timedelta(seconds=120)) == [jid]
    job = c.get(f"/v1/jobs/{jid}", headers=H(w, "op")).json()
    assert job["state"] == "interrupted" and job["layers_done"] == 5
    assert claim(w, "m2", "ur5-b").status_code == 204                   # the pool's other robot gets nothing
    ma = [m for m in c.get("/v1/machines", headers=H(w, "op")).json() if m["id"] == "ur5-a"][0]
    assert ma["state"] == "offline" and ma["job_id"] is None             # not shown printing any more
    r = c.post(f"/v1/jobs/{jid}/progress", json={"machine_id": "ur5-a", "token": tok, "layers_done": 6},
               headers=H(w, "m1"))
    assert r.status_code == 409 and r.json()["error"]["code"] == "lease_lost"     # the old claim is dead
    assert c.post(f"/v1/jobs/{jid}/resume", json={"from_layer": 999}, headers=H(w, "op")).status_code == 422
    r = c.post(f"/v1/jobs/{jid}/resume", json={}, headers=H(w, "op"))
    assert r.status_code == 200 and r.json()["state"] == "released"
    cl = claim(w, "m2", "ur5-b").json()
    assert cl["resume_from"] == 5 and cl["job"]["machine_id"] == "ur5-b"


def _lapse_after_progress(w, who, mid, layers):
    c = w["c"]
    jid = planned_job(w)
    release(w, jid, machine=mid)
    tok = claim(w, who, mid).json()["token"]
    body = {"machine_id": mid, "token": tok}
    c.post(f"/v1/jobs/{jid}/progress", json={**body, "layers_done": layers}, headers=H(w, who))
    with session_scope(w["s"].database_url) as s:                      # the service heard nothing for long
        assert jid in lapse_leases(s, now=utcnow() + timedelta(seconds=120))
    return jid, body


def test_the_lapsed_claim_may_still_report_how_far_the_robot_got(w, machines):
    """The service was unreachable for longer than the lease: the robot printed on (until the
    lease lapsed by its own clock), so the job is interrupted at a stale layer. The agent's late
    end report, with the dead claim's token, moves layers_done to what the journal says and
    the default resume continues there; nothing else of the dead claim is accepted."""
    c = w["c"]
    jid, body = _lapse_after_progress(w, "m3", "ur5-c", 2)
    assert c.get(f"/v1/jobs/{jid}", headers=H(w, "op")).json()["layers_done"] == 2
    assert c.post(f"/v1/jobs/{jid}/lease", json=body, headers=H(w, "m3")).status_code == 409
    bad = {**body, "token": body["token"][:-2] + "xx"}
    r = c.post(f"/v1/jobs/{jid}/finish", json={**bad, "outcome": "interrupted", "layers_done": 4}, headers=H(w, "m3"))
    assert r.status_code == 409 and r.json()["error"]["code"] == "lease_lost"
    r = c.post(f"/v1/jobs/{jid}/finish", json={**body, "outcome": "interrupted", "layers_done": 4,
                                              "reason": "lease_lost"}, headers=H(w, "m3"))
    assert r.status_code == 200, r.text
    j = r.json()
    assert j["state"] == "interrupted" and j["layers_done"] == 4
    assert j["print_detail"]["late_report"]["outcome"] == "interrupted"
    assert "lapsed_claim" not in j["print_detail"]
    # issue 17 item 6: the dead claim reports once; every replay is refused, whatever it says
    for late in ({"outcome": "interrupted", "layers_done": 3}, {"outcome": "interrupted", "layers_done": 10},
                 {"outcome": "interrupted", "layers_done": 50}, {"outcome": "aborted", "layers_done": 60,
                                                                 "reason": "replayed"}):
        r = c.post(f"/v1/jobs/{jid}/finish", json={**body, **late}, headers=H(w, "m3"))
        assert r.status_code == 409 and r.json()["error"]["code"] == "lease_lost", (late, r.text)
    assert c.get(f"/v1/jobs/{jid}", headers=H(w, "op")).json()["layers_done"] == 4
    assert c.post(f"/v1/jobs/{jid}/resume", json={}, headers=H(w, "op")).status_code == 200
    cl = claim(w, "m3", "ur5-c").json()
    assert cl["resume_from"] == 4
    # once resumed, the old claim is dead for good
    r = c.post(f"/v1/jobs/{jid}/finish", json={**body, "outcome": "interrupted", "layers_done": 5}, headers=H(w, "m3"))
    assert r.status_code == 409 and r.json()["error"]["code"] == "lease_lost"
    new = {"machine_id": "ur5-c", "token": cl["token"]}
    n = cl["job"]["summary"]["layers"]
    assert c.post(f"/v1/jobs/{jid}/finish", json={**new, "outcome": "done", "layers_done": n},
                  headers=H(w, "m3")).json()["state"] == "done"


def test_a_print_completed_while_the_service_was_away_ends_done(w, machines):
    c = w["c"]
    jid, body = _lapse_after_progress(w, "m3", "ur5-c", 1)
    n = c.get(f"/v1/jobs/{jid}", headers=H(w, "op")).json()["summary"]["layers"]
    r = c.post(f"/v1/jobs/{jid}/finish", json={**body, "outcome": "done", "layers_done": n - 1}, headers=H(w, "m3"))
    assert r.status_code == 409 and r.json()["error"]["code"] == "incomplete"
    r = c.post(f"/v1/jobs/{jid}/finish", json={**body, "outcome": "done", "layers_done": n}, headers=H(w, "m3"))
    assert r.status_code == 200 and r.json()["state"] == "done" and r.json()["layers_done"] == n
    other = c.post(f"/v1/jobs/{jid}/finish", json={**body, "outcome": "done", "layers_done": n}, headers=H(w, "m1"))
    assert other.status_code in (403, 404, 409)


def test_resume_only_from_interrupted_or_aborted(w, machines):
    jid = planned_job(w)
    r = w["c"].post(f"/v1/jobs/{jid}/resume", json={}, headers=H(w, "op"))
    assert r.status_code == 409


def _race(base_client_factory, keys_and_machines, n_threads: int) -> list[int]:
    codes: list[int] = []
    lock = threading.Lock()
    barrier = threading.Barrier(n_threads)

    def go(i):
        key, mid = keys_and_machines[i % len(keys_and_machines)]
        c = base_client_factory()
        barrier.wait()
        r = c.post(f"/v1/machines/{mid}/claim", headers={"Authorization": f"Bearer {key}"})
        with lock:
            codes.append(r.status_code)
    ts = [threading.Thread(target=go, args=(i,)) for i in range(n_threads)]
    for t in ts:
        t.start()
    for t in ts:
        t.join(60)
    return codes


@pytest.mark.parametrize("db", ["sqlite", "postgresql"])
def test_agents_racing_for_one_job_exactly_one_wins(tmp_path, db):
    ctx = pg_database() if db == "postgresql" else None
    url = ctx.__enter__() if ctx else ""
    try:
        settings = Settings(data_dir=tmp_path, **({"database_url": url} if url else {}))
        client, keys = _world(settings, tmp_path)
        w = {"c": client, "k": keys, "s": settings, "mesh": tiny_column(tmp_path / "t.stl")}
        register(w, "m1", "r1", pool="p")
        register(w, "m2", "r2", pool="p")
        jid = planned_job(w)
        release(w, jid, pool="p")
        codes = _race(lambda: client, [(keys["m1"], "r1"), (keys["m2"], "r2")], 8)
        assert sorted(codes) == [200] + [204] * 7, codes
        tr = [t["to_state"] for t in client.get(f"/v1/jobs/{jid}/transitions", headers=H(w, "op")).json()]
        assert tr.count("printing") == 1
        client.__exit__(None, None, None)
    finally:
        if ctx:
            ctx.__exit__(None, None, None)


def test_a_machine_takes_a_new_job_only_after_its_plate_is_confirmed_clear(tmp_path):
    """The default: a finished part stays on the plate, so the machine's next claim gets only a
    resume of that job; another job waits (204) until an operator confirms the plate clear."""
    settings = Settings(data_dir=tmp_path)
    assert settings.plate_confirm
    client, keys = _world(settings, tmp_path)
    w = {"c": client, "k": keys, "s": settings, "mesh": tiny_column(tmp_path / "tiny.stl")}
    c = client
    try:
        register(w, "m1", "ur5-p")
        first, second = planned_job(w), planned_job(w)
        release(w, first, machine="ur5-p")
        release(w, second, machine="ur5-p")
        cl = claim(w, "m1", "ur5-p").json()
        assert cl["job"]["id"] == first
        body = {"machine_id": "ur5-p", "token": cl["token"]}
        ms = c.get("/v1/machines", headers=H(w, "op")).json()
        assert [m["plate_job_id"] for m in ms if m["id"] == "ur5-p"] == [first]
        r = c.post("/v1/machines/ur5-p/plate-cleared", headers=H(w, "op"))
        assert r.status_code == 409 and r.json()["error"]["code"] == "machine_printing"
        r = c.post(f"/v1/jobs/{first}/finish", json={**body, "outcome": "interrupted", "layers_done": 2,
                                                    "reason": "test"}, headers=H(w, "m1"))
        assert r.status_code == 200
        assert claim(w, "m1", "ur5-p").status_code == 204                # the second job waits for the plate
        r = c.post("/v1/machines/ur5-p/plate-cleared", headers=H(w, "op"))   # its part may still continue
        assert r.status_code == 409 and r.json()["error"]["code"] == "plate_job_resumable"
        assert c.post(f"/v1/jobs/{first}/resume", json={}, headers=H(w, "op")).status_code == 200
        cl = claim(w, "m1", "ur5-p").json()                              # the same part: no confirmation
        assert cl["job"]["id"] == first and cl["resume_from"] == 2
        n = cl["job"]["summary"]["layers"]
        r = c.post(f"/v1/jobs/{first}/finish", json={"machine_id": "ur5-p", "token": cl["token"], "outcome": "done",
                                                    "layers_done": n}, headers=H(w, "m1"))
        assert r.json()["state"] == "done"
        assert claim(w, "m1", "ur5-p").status_code == 204
        for who in ("sub", "m1"):
            assert c.post("/v1/machines/ur5-p/plate-cleared", headers=H(w, who)).status_code == 403
        assert c.post("/v1/machines/nope/plate-cleared", headers=H(w, "op")).status_code == 404
        r = c.post("/v1/machines/ur5-p/plate-cleared", headers=H(w, "op"))
        assert r.status_code == 200 and r.json()["plate_job_id"] is None
        from sqlalchemy import select

        from service.models import JobEvent
        with session_scope(settings.database_url) as s:
            notes = list(s.scalars(select(JobEvent.detail).where(JobEvent.job_id == first)))
        assert any("confirmed clear" in (d or "") for d in notes), notes
        cl = claim(w, "m1", "ur5-p").json()
        assert cl["job"]["id"] == second
    finally:
        client.__exit__(None, None, None)


def test_a_silent_machine_is_shown_offline(w, machines):
    from service.models import Machine
    c = w["c"]
    register(w, "m2", "ur5-b", pool="cell")
    c.post("/v1/machines/ur5-b/heartbeat", json={"state": "idle"}, headers=H(w, "m2"))
    state = {m["id"]: m["state"] for m in c.get("/v1/machines", headers=H(w, "op")).json()}
    assert state["ur5-b"] == "idle"
    with session_scope(w["s"].database_url) as s:
        s.get(Machine, "ur5-b").last_seen = utcnow() - timedelta(seconds=600)
    state = {m["id"]: m["state"] for m in c.get("/v1/machines", headers=H(w, "op")).json()}
    assert state["ur5-b"] == "offline"
    c.post("/v1/machines/ur5-b/heartbeat", json={"state": "idle"}, headers=H(w, "m2"))
    state = {m["id"]: m["state"] for m in c.get("/v1/machines", headers=H(w, "op")).json()}
    assert state["ur5-b"] == "idle"
