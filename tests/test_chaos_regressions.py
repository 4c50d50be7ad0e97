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

import json
import threading
import time

import httpx
import pytest
from service_util import Proc, create_key, free_port, hollowprint, service_env
from test_agent_sim import _SlowSim, client, job, make_agent, planned_and_released, svc  # noqa: F401  (fixtures)

from machine_agent.client import ServiceUnavailable
from planner.machine_config import Ur5Calibration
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


def _real_api(tmp_path, **over):
    env = service_env(tmp_path / "data", **over)
    port = free_port()
    keys = {r: create_key(env, r, f"{r}-k") for r in ("submitter", "operator", "machine")}
    api = {"proc": _start_api(port, env, tmp_path / "api-1.log")}
    s = {"url": f"http://127.0.0.1:{port}", "keys": keys, "settings": Settings(data_dir=tmp_path / "data"),
         "dir": tmp_path}
    return env, port, api, s


def test_an_api_restart_shorter_than_the_lease_at_the_end_of_a_print_ends_done(tmp_path):
    """The chaos run's sequence with real processes: the API is killed (SIGKILL) while the agent
    prints its last layers and comes back on the same port. The agent's give-up point is its own
    lease clock (renewals fail, the robot prints on until ``lease - margin`` after the last
    renewal that succeeded); here the lease is 60 s and the robot waits at the layer boundary
    until the API is back, so the outage is shorter than the lease by construction, whatever
    the machine's speed: the print ends ``done`` and the job never goes ``interrupted``.
    (Before, the test asserted that its restart thread had finished when the agent returned,
    and the agent could report its end before that thread saw the API healthy.)"""
    env, port, api, s = _real_api(tmp_path, lease_seconds=60)
    restarted = threading.Event()
    outage = {}
    try:
        jid, n = planned_and_released(s, machine="chaos-2")
        agent = make_agent(s, tmp_path / "agent", machine="chaos-2")
        real = agent.client.progress

        def progress(job_id, token, layers_done, detail=None):
            out = real(job_id, token, layers_done, detail)
            if layers_done == n - 2:             # two layers to go: the API dies, the robot waits for it
                t0 = time.monotonic()
                api["proc"].kill9()
                api["proc"] = _start_api(port, env, tmp_path / "api-2.log")
                outage["s"] = time.monotonic() - t0
                restarted.set()
            return out
        agent.client.progress = progress
        try:
            out = agent.run_once()
        finally:
            agent.close()
        assert restarted.is_set() and outage["s"] < 60 * 0.8
        assert out.status == "done" and out.layers_done == n
        with client(s, "operator") as c:
            j = c.get(f"/v1/jobs/{jid}").json()
            moves = c.get(f"/v1/jobs/{jid}/transitions").json()
        assert j["state"] == "done" and j["layers_done"] == n, j
        assert moves and "interrupted" not in json.dumps(moves), moves          # the lease never lapsed
    finally:
        api["proc"].stop()


def test_an_api_outage_longer_than_the_lease_stops_the_print_and_is_reported_when_the_api_is_back(tmp_path):
    """The other side of the agent's give-up point: the API dies at layer 2 and stays down
    until the agent has given up (its lease clock ran out, 3 s less the margin: the robot
    stopped). Only then is it restarted; the agent reports the layers it really executed, and
    the job is ``interrupted`` there for an operator to resume."""
    env, port, api, s = _real_api(tmp_path)           # service_env: a 3 s lease
    gave_up = threading.Event()
    try:
        jid, n = planned_and_released(s, machine="chaos-3")
        agent = make_agent(s, tmp_path / "agent", _SlowSim(0.1, q0=Ur5Calibration().q_start), machine="chaos-3")
        real_progress, real_finish = agent.client.progress, agent.client.finish

        def progress(job_id, token, layers_done, detail=None):
            out = real_progress(job_id, token, layers_done, detail)
            if layers_done == 2:
                api["proc"].kill9()
            return out

        def finish(*a, **k):                 # the agent stopped and reports: now the API may come back
            if not gave_up.is_set():
                gave_up.set()
                threading.Thread(target=lambda: api.update(proc=_start_api(port, env, tmp_path / "api-2.log")),
                                 daemon=True).start()
            return real_finish(*a, **k)
        agent.client.progress, agent.client.finish = progress, finish
        try:
            out = agent.run_once()
        finally:
            agent.close()
        assert gave_up.is_set()
        assert out.reason == "lease_lost" and 2 <= out.layers_done < n, out
        with client(s, "operator") as c:
            j = c.get(f"/v1/jobs/{jid}").json()
        assert j["state"] == "interrupted" and j["layers_done"] == out.layers_done, j
    finally:
        end = time.monotonic() + 120
        while gave_up.is_set() and "api-2" not in str(api["proc"].log) and time.monotonic() < end:
            time.sleep(0.2)              # the restart thread is still bringing the API up
        api["proc"].stop()
