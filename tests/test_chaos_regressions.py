"""Regressions found by the chaos run (bench/chaos.py): each test reproduces what the run hit.

* The API was down (restarted) while a print ended: the agent's ``finish`` call failed with
  a connection error and the agent gave up on it. The service kept the job ``printing`` until
  its lease lapsed, then made it ``interrupted`` at the last layer it had heard of (0); the
  operator's resume from there was refused by the journal (every layer had been executed), so
  a completely printed job ended ``aborted`` and could never become ``done``. The agent now
  waits for the service (the lease keeper renews the claim meanwhile) and reports the end.
* The same when the agent dies between journalling the end and reporting it: the journal now
  records the service's acknowledgement (``reported``) and a restart re-sends an end without one.
"""
from __future__ import annotations

import threading
import time

import httpx
import pytest
from service_util import Proc, create_key, free_port, hollowprint, service_env
from test_agent_sim import client, job, make_agent, planned_and_released, svc  # noqa: F401  (fixtures)

from machine_agent.client import ServiceUnavailable
from service.settings import Settings

pytestmark = pytest.mark.slow


def test_the_end_of_a_print_is_reported_once_the_service_answers_again(svc, tmp_path):  # noqa: F811
    jid, n = planned_and_released(svc, machine="chaos-1")
    agent = make_agent(svc, tmp_path, machine="chaos-1")
    real = agent.client.finish
    calls = []

    def finish(*a, **kw):
        calls.append(a)
        if len(calls) <= 3:                   # the API is restarting
            raise ServiceUnavailable(f"POST /v1/jobs/{jid}/finish: ConnectError: [Errno 111] Connection refused")
        return real(*a, **kw)
    agent.client.finish = finish
    try:
        out = agent.run_once()
    finally:
        agent.close()
    assert out.status == "done" and out.layers_done == n
    assert len(calls) == 4
    j = job(svc, jid)
    assert j["state"] == "done" and j["layers_done"] == n


class _Crash(BaseException):
    """The agent process dying (SIGKILL) at a chosen instant."""


def test_an_end_journalled_but_never_reported_is_reported_after_a_restart(svc, tmp_path):  # noqa: F811
    """The agent dies between journalling a run's end and reporting it: the restarted agent
    sends the journalled end (the job becomes ``done``, not ``interrupted`` at a stale layer
    that the journal would then refuse to print again) and records that it did, once."""
    from machine_agent.journal import Journal

    jid, n = planned_and_released(svc, machine="chaos-2")
    agent = make_agent(svc, tmp_path, machine="chaos-2")

    def finish(*a, **kw):
        raise _Crash()
    agent.client.finish = finish
    try:
        with pytest.raises(_Crash):
            agent.run_once()
    finally:
        agent.close()
    st = Journal(tmp_path / "journal.db").state(jid)
    assert st.finished and not st.reported and st.layers_done == n
    assert job(svc, jid)["state"] == "printing"
    again = make_agent(svc, tmp_path, machine="chaos-2")      # start() runs the recovery
    try:
        j = job(svc, jid)
        assert j["state"] == "done" and j["layers_done"] == n, j
        journal = Journal(tmp_path / "journal.db")
        assert journal.state(jid).reported and journal.unreported() == []
        assert journal.times_done(jid) == {k: 1 for k in range(n)}
        again.recover()                                         # a second start sends nothing more
        assert [e["kind"] for e in journal.entries(jid)].count("reported") == 1
    finally:
        again.close()


def _start_api(port: int, env: dict, log) -> Proc:
    proc = Proc(hollowprint("serve", "--port", str(port), "--no-worker"), env, log)
    end = time.monotonic() + 90
    while time.monotonic() < end:
        assert proc.alive(), proc.tail()
        try:
            if httpx.get(f"http://127.0.0.1:{port}/healthz", timeout=1).status_code == 200:
                return proc
        except httpx.HTTPError:
            pass
        time.sleep(0.2)
    proc.stop()
    raise AssertionError(f"the API did not start:\n{proc.tail()}")


def test_an_api_restart_at_the_end_of_a_print_still_ends_done(tmp_path):
    """The chaos run's sequence with real processes: the API is killed (SIGKILL) while the
    agent prints the last layers, and comes back on the same port some seconds later."""
    env = service_env(tmp_path / "data")
    port = free_port()
    keys = {r: create_key(env, r, f"{r}-k") for r in ("submitter", "operator", "machine")}
    api = {"proc": _start_api(port, env, tmp_path / "api-1.log")}
    s = {"url": f"http://127.0.0.1:{port}", "keys": keys, "settings": Settings(data_dir=tmp_path / "data"),
         "dir": tmp_path}
    restarted = threading.Event()
    try:
        jid, n = planned_and_released(s, machine="chaos-2")
        agent = make_agent(s, tmp_path / "agent", machine="chaos-2")
        real = agent.client.progress

        def restart() -> None:
            time.sleep(1.0)
            api["proc"] = _start_api(port, env, tmp_path / "api-2.log")
            restarted.set()

        def progress(job_id, token, layers_done, detail=None):
            out = real(job_id, token, layers_done, detail)
            if layers_done == n - 2:             # two layers to go: the API dies
                api["proc"].kill9()
                threading.Thread(target=restart, daemon=True).start()
            return out
        agent.client.progress = progress
        try:
            out = agent.run_once()
        finally:
            agent.close()
        assert restarted.is_set()
        assert out.status == "done" and out.layers_done == n
        with client(s, "operator") as c:
            j = c.get(f"/v1/jobs/{jid}").json()
        assert j["state"] == "done" and j["layers_done"] == n, j
    finally:
        restarted.wait(120)
        api["proc"].stop()
