"""The machine agent end to end against the real service, on the simulated robot:
claim → verify → execute → done; faults abort with the layer; a crash is reported as
interrupted at the right layer and an operator resume finishes it; every layer runs once."""
from __future__ import annotations

import dataclasses
import threading
import time

import httpx
import numpy as np
import pytest
from service_util import FAST_PARAMS, create_key, service_env, start_api, tiny_column

from machine_agent.agent import Agent
from machine_agent.client import ServiceUnavailable
from machine_agent.config import AgentConfig
from machine_agent.driver import SimDriver
from machine_agent.extruder import SimExtruder
from machine_agent.journal import Journal
from machine_agent.program import load_program
from planner import ur5
from planner.machine_config import Ur5Calibration
from service.settings import Settings
from service.store import open_store
from worker.runner import run_plan


@pytest.fixture(scope="module")
def svc(tmp_path_factory):
    d = tmp_path_factory.mktemp("agent")
    env = service_env(d / "data")
    api, url = start_api(env, d / "api.log")
    keys = {r: create_key(env, r, f"{r}-k") for r in ("submitter", "operator", "machine")}
    keys["machine2"] = create_key(env, "machine", "machine2-k")        # a second robot's agent
    settings = Settings(data_dir=d / "data")
    yield {"url": url, "keys": keys, "settings": settings, "dir": d, "api": api}
    api.stop()


def client(svc, role) -> httpx.Client:
    return httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys'][role]}"}, timeout=30)


def planned_and_released(svc, machine="sim-1", pool=None, mesh=None) -> tuple[str, int]:
    mesh = mesh or tiny_column(svc["dir"] / "t.stl")
    with client(svc, "submitter") as c:
        jid = c.post("/v1/jobs", files={"file": (mesh.name, mesh.read_bytes())},
                     data={"params": FAST_PARAMS}).json()["id"]
    s = svc["settings"]
    assert run_plan(s, open_store(s), jid).status == "succeeded"
    with client(svc, "operator") as c:
        r = c.post(f"/v1/jobs/{jid}/release", json={"pool": pool} if pool else {"machine": machine})
        assert r.status_code == 200, r.text
        return jid, r.json()["summary"]["layers"]


def assign_machine(svc, key: str, machine: str, pool: str | None = None) -> None:
    """The operator assigns machine key ``key`` the machine id (and pool) its agent registers."""
    kid = svc["keys"][key].split("_")[1]
    with client(svc, "operator") as c:
        r = c.put(f"/v1/keys/{kid}/assignment", json={"machine_id": machine, "pools": [pool] if pool else []})
        assert r.status_code == 200, r.text


def make_agent(svc, tmp_path, driver=None, machine="sim-1", pool=None, key="machine") -> Agent:
    assign_machine(svc, key, machine, pool)
    cfg = AgentConfig.from_mapping({
        "service": {"url": svc["url"], "machine_id": machine, "key": svc["keys"][key], "pool": pool},
        "robot": {"driver": "sim"}, "extruder": {"driver": "sim"},
        "agent": {"journal": str(tmp_path / "journal.db"), "work_dir": str(tmp_path / "work"), "renew_seconds": 1.0}})
    drv = driver or sim()
    drv.connect()
    a = Agent(cfg, drv, SimExtruder())
    a.start()
    return a


def sim(**faults) -> SimDriver:
    """A simulated UR5 resting at the plan's start configuration."""
    return SimDriver(q0=Ur5Calibration().q_start, **faults)


def job(svc, jid) -> dict:
    with client(svc, "operator") as c:
        return c.get(f"/v1/jobs/{jid}").json()


def program_of(svc, jid, tmp_path):
    with client(svc, "operator") as c:
        art = [a for a in job(svc, jid)["artefacts"] if a["name"] == "ur5_program"][0]
        p = tmp_path / art["filename"]
        p.write_bytes(c.get(art["url"]).content)
    return load_program(p)


def test_a_released_job_is_printed_once(svc, tmp_path):
    jid, n = planned_and_released(svc)
    drv = sim()
    agent = make_agent(svc, tmp_path, drv)
    # the feed starts inside each loop's move_path, once it is under way (not before its upload)
    starts_in = []
    real_start = agent.extruder.start

    def start(rate, filament):
        call = drv.calls[-1]
        starts_in.append((call["method"], "started_at" in call, "result" in call))
        real_start(rate, filament)
    agent.extruder.start = start
    out = agent.run_once()
    assert out.status == "done" and out.layers_done == n
    j = job(svc, jid)
    assert j["state"] == "done" and j["layers_done"] == n
    assert agent.journal.times_done(jid) == {k: 1 for k in range(n)}
    # the executed path is the plan's waypoints (m), and the filament is the plan's E
    prog = program_of(svc, jid, tmp_path)
    # the run starts with the nozzle as the TCP, a straight 20 mm retract along it, then a joint
    # move to the plan's first waypoint (at clearance)
    names = [c["method"] for c in drv.calls if c["method"] in SimDriver.MOVES or c["method"] == "set_tcp"]
    assert names[:3] == ["set_tcp", "move_l", "move_j"]
    tcp_call = next(c for c in drv.calls if c["method"] == "set_tcp")
    cal = agent.cfg.calibration
    np.testing.assert_allclose(tcp_call["offset"], [*(np.array(cal.tool_offset[:3]) / 1000), *cal.tool_offset[3:]])
    lift = next(c for c in drv.calls if c["method"] == "move_l")
    T0 = ur5.fk(cal.q_start) @ ur5.pose_to_matrix(np.asarray(cal.tool_offset, float))
    np.testing.assert_allclose(np.asarray(lift["pose"][:3]) * 1000, T0[:3, 3] - 20.0 * T0[:3, 2], atol=1e-6)
    first_j = next(i for i, c in enumerate(drv.calls) if c["method"] == "move_j")
    sent = np.vstack([np.asarray(c["waypoints"])[:, :6] if c["method"] == "move_path" else np.asarray(c["pose"])[None]
                      for c in drv.calls[first_j:] if c["method"] in ("move_path", "move_l")])
    want = prog.tcp.copy()
    want[:, :3] /= 1000.0
    np.testing.assert_allclose(sent, want, atol=1e-9)
    fed = sum(f for _t, kind, _r, f in agent.extruder.commands if kind == "start")
    assert fed == pytest.approx(prog.e.sum(), rel=1e-9)
    kinds = [kind for _t, kind, _r, _f in agent.extruder.commands]
    loops = kinds.count("start")
    assert loops > 0 and kinds == ["prepare", "start", "stop"] * loops
    assert starts_in == [("move_path", True, False)] * loops
    assert agent.run_once() is None                                     # nothing more to do


def test_a_protective_stop_aborts_at_its_layer_and_nothing_moves_after(svc, tmp_path):
    jid, n = planned_and_released(svc, machine="sim-2")
    drv = sim(protective_stop_after=40)
    agent = make_agent(svc, tmp_path, drv, machine="sim-2")
    out = agent.run_once()
    assert out.status == "aborted" and out.reason == "protective_stop"
    j = job(svc, jid)
    assert j["state"] == "aborted" and j["print_detail"]["reason"] == "protective_stop"
    assert j["print_detail"]["layer"] == out.detail["layer"] and 0 < j["layers_done"] < n
    moves = [i for i, c in enumerate(drv.calls) if c["method"] in SimDriver.MOVES]
    failed = [i for i in moves if drv.calls[i]["result"] != "ok"]
    assert failed and failed[0] == moves[-1]                             # no motion after the fault
    assert not agent.extruder.on
    # where it stopped: the program's waypoint whose segment holds the TCP, in the right layer
    d, prog = j["print_detail"], program_of(svc, jid, tmp_path)
    assert prog.layer[d["segment"]] == d["layer"] and d["off_path_mm"] < 1e-6, d
    np.testing.assert_allclose(d["tcp_mm"], drv.tcp_pose()[:3] * 1000.0, atol=1e-3)


def _crashed_in(agent, jid: str, layer: int, last_motion: bool = False) -> None:
    """The journal a crashed agent leaves: claimed, layers before ``layer`` done (and reported),
    ``layer`` started (and its last motion sent, with ``last_motion``), nothing after."""
    claim = agent.client.claim()
    agent.journal.append(jid, "claimed", 0, token=claim.token)
    for k in range(layer):
        agent.journal.append(jid, "layer_started", k, token=claim.token)
        agent.journal.append(jid, "layer_done", k, token=claim.token)
    agent.client.progress(jid, claim.token, layer)
    agent.journal.append(jid, "layer_started", layer, token=claim.token)
    if last_motion:
        agent.journal.append(jid, "layer_started", layer, token=claim.token, last_motion=7)


def test_a_crash_is_reported_interrupted_and_resumes_without_repeating(svc, tmp_path):
    jid, n = planned_and_released(svc, machine="sim-3")
    agent = make_agent(svc, tmp_path, machine="sim-3")
    _crashed_in(agent, jid, 3)           # what a crashed agent leaves behind: layers 0..2 done, layer 3 started
    agent.close()
    agent2 = make_agent(svc, tmp_path, machine="sim-3")                 # restart: same journal
    j = job(svc, jid)
    assert j["state"] == "interrupted" and j["layers_done"] == 3
    assert agent2.run_once() is None                                     # never continues by itself
    with client(svc, "operator") as c:                                  # layers 1, 2 were done already
        r = c.post(f"/v1/jobs/{jid}/resume", json={"from_layer": 1})
        assert r.status_code == 409 and r.json()["error"]["code"] == "layers_already_executed"
    with client(svc, "operator") as c:
        assert c.post(f"/v1/jobs/{jid}/resume", json={}).status_code == 200     # from layer 3
    out = agent2.run_once()
    assert out.status == "done" and out.layers_done == n
    assert agent2.journal.times_done(jid) == {k: 1 for k in range(n)}
    assert job(svc, jid)["state"] == "done"


@pytest.mark.parametrize("skip", [False, True], ids=["print_it_again", "skip_it"])
def test_a_crash_during_a_layers_last_motion_asks_an_operator_which_layer_comes_next(svc, tmp_path, skip):
    """The robot finishes a path it was sent even when the agent dies (found by bench/chaos.py:
    a SIGKILL between the end of layer 4's last motion and its journal record, and layer 4 was
    printed twice). From the sending of a layer's last motion on, a crash leaves the layer
    *uncertain*: the agent says so, the default resume is refused (409 resume_layer_uncertain),
    and the operator, having looked at the part, names the layer; either choice then prints
    every other layer exactly once."""
    jid, n = planned_and_released(svc, machine="sim-9")
    agent = make_agent(svc, tmp_path, machine="sim-9")
    _crashed_in(agent, jid, 2, last_motion=True)
    assert agent.journal.state(jid).last_motion_sent
    agent.close()
    agent2 = make_agent(svc, tmp_path, machine="sim-9")                 # restart: same journal
    j = job(svc, jid)
    assert j["state"] == "interrupted" and j["layers_done"] == 2
    assert j["print_detail"]["uncertain_layer"] == 2 and "may be complete" in j["print_detail"]["reason"]
    with client(svc, "operator") as c:
        r = c.post(f"/v1/jobs/{jid}/resume", json={})
        assert r.status_code == 409 and r.json()["error"]["code"] == "resume_layer_uncertain"
        assert r.json()["error"]["details"]["uncertain_layer"] == 2
        assert c.post(f"/v1/jobs/{jid}/resume", json={"from_layer": 3 if skip else 2}).status_code == 200
    out = agent2.run_once()
    assert out.status == "done" and out.layers_done == n
    times = agent2.journal.times_done(jid)
    assert times == {k: 1 for k in range(n) if not (skip and k == 2)}
    assert job(svc, jid)["state"] == "done"


def test_the_last_motion_of_each_layer_is_journalled_before_it_is_sent(svc, tmp_path):
    jid, n = planned_and_released(svc, machine="sim-10")
    agent = make_agent(svc, tmp_path, machine="sim-10")
    assert agent.run_once().status == "done"
    kinds = [(e["kind"], e["layer"], "last_motion" in e["detail"]) for e in agent.journal.entries(jid)
             if e["kind"] in ("layer_started", "layer_done")]
    assert kinds == [x for k in range(n) for x in (("layer_started", k, False), ("layer_started", k, True),
                                                   ("layer_done", k, False))]


def test_a_tampered_program_is_refused_before_motion(svc, tmp_path):
    jid, _n = planned_and_released(svc, machine="sim-4")
    drv = sim()
    agent = make_agent(svc, tmp_path, drv, machine="sim-4")
    real = agent.client.download

    def tampered(art, dest):
        return real({**art, "sha256": "0" * 64}, dest)
    agent.client.download = tampered
    out = agent.run_once()
    assert out.status == "aborted" and out.reason == "checksum_mismatch"
    assert not [c for c in drv.calls if c["method"] in SimDriver.MOVES]
    assert job(svc, jid)["state"] == "aborted"


def _schema_v2(doc):
    doc["schema"] = "hollowprint.ur5_program/2"


def _far_waypoint(doc):
    doc["waypoints"]["tcp"][len(doc["waypoints"]["tcp"]) // 2][0] += 2000.0      # mm: out of the arm's reach


@pytest.mark.parametrize("edit,reason", [(_schema_v2, "ProgramRejected"), (_far_waypoint, "unreachable")],
                         ids=["wrong_schema_version", "unreachable_waypoint"])
def test_a_program_the_robot_cannot_execute_is_refused_before_motion(svc, tmp_path, edit, reason):
    """The service serves a program whose checksum matches (it was planned so) but that this
    agent must not run: refused after the download, with nothing moved and the job aborted."""
    import json
    jid, _n = planned_and_released(svc, machine="sim-8")
    drv = sim()
    agent = make_agent(svc, tmp_path, drv, machine="sim-8")
    real = agent.client.download

    def served(art, dest):
        path = real(art, dest)
        assert str(path).endswith(".json"), path
        doc = json.loads(path.read_text())
        edit(doc)
        path.write_text(json.dumps(doc))
        return path
    agent.client.download = served
    out = agent.run_once()
    assert out.status == "aborted" and out.reason == reason, out
    assert not [c for c in drv.calls if c["method"] in SimDriver.MOVES]
    j = job(svc, jid)
    assert j["state"] == "aborted" and j["print_detail"]["refused_before_motion"] is True
    assert reason in j["print_detail"]["reason"]


def test_the_journal_refuses_a_resume_into_executed_layers(svc, tmp_path):
    """Even if the service asked for it (another robot's record), this robot's journal refuses."""
    jid, _n = planned_and_released(svc, machine="sim-5")
    drv = sim()
    agent = make_agent(svc, tmp_path, drv, machine="sim-5")
    j = Journal(tmp_path / "journal.db")
    for k in range(4):
        j.append(jid, "layer_done", k, token="old")
    j.append(jid, "interrupted", 4, token="old")
    out = agent.run_once()                                          # the claim starts at layer 0
    assert out.status == "aborted" and out.reason == "JournalConflict" and out.detail["refused_before_motion"]
    assert not [c for c in drv.calls if c["method"] in SimDriver.MOVES]


def test_operator_pause_holds_at_a_layer_boundary_and_resume_continues(svc, tmp_path):
    """pause → the agent stops at the end of the current layer, at clearance, and moves nothing
    until resume; resume → it continues with the next layer; every layer runs once."""
    import threading
    import time
    jid, n = planned_and_released(svc, machine="sim-6")
    drv = sim()
    agent = make_agent(svc, tmp_path, drv, machine="sim-6")
    real = agent.client.progress

    def progress(job_id, token, layers_done, detail=None):
        if layers_done == 2:                       # the operator presses pause during layer 1
            with client(svc, "operator") as c:
                assert c.post(f"/v1/jobs/{jid}/command", json={"command": "pause"}).status_code == 200
        return real(job_id, token, layers_done, detail)
    agent.client.progress = progress
    box = {}
    t = threading.Thread(target=lambda: box.setdefault("out", agent.run_once()))
    t.start()
    try:
        end = time.monotonic() + 30
        while agent.journal.state(jid).layers_done < 2 and time.monotonic() < end:
            time.sleep(0.05)
        time.sleep(0.3)
        n_calls = len(drv.calls)
        time.sleep(2.5)                                 # two lease renewals: still paused
        assert len(drv.calls) == n_calls and t.is_alive()
        assert agent.journal.state(jid).layers_done == 2 and agent.journal.state(jid).open_layer is None
        assert job(svc, jid)["state"] == "printing"
        with client(svc, "operator") as c:                              # the machines page says so
            m = [m for m in c.get("/v1/machines").json() if m["id"] == "sim-6"][0]
            assert (m["state"], m["job_id"], m["layer"]) == ("paused", jid, 2), m
        with client(svc, "operator") as c:
            assert c.post(f"/v1/jobs/{jid}/command", json={"command": "resume"}).status_code == 200
        t.join(60)
        assert not t.is_alive()
    finally:
        agent.client.progress = real
    assert box["out"].status == "done" and box["out"].layers_done == n
    assert agent.journal.times_done(jid) == {k: 1 for k in range(n)}
    assert job(svc, jid)["state"] == "done"


def test_an_operator_cancel_stops_the_robot_and_ends_the_job(svc, tmp_path):
    """cancel while printing → the agent stops at the next motion with the extruder off, moves
    nothing after, and the job ends ``cancelled`` (final: it cannot be resumed)."""
    jid, n = planned_and_released(svc, machine="sim-9")
    drv = _SlowSim(0.05, q0=Ur5Calibration().q_start)
    agent = make_agent(svc, tmp_path, drv, machine="sim-9")
    real = agent.client.progress

    def progress(job_id, token, layers_done, detail=None):
        if layers_done == 2:
            with client(svc, "operator") as c:
                assert c.post(f"/v1/jobs/{jid}/cancel").status_code == 202
        return real(job_id, token, layers_done, detail)
    agent.client.progress = progress
    out = agent.run_once()
    assert out.status == "aborted" and out.reason == "cancelled" and 2 <= out.layers_done < n, out
    moves = [i for i, c in enumerate(drv.calls) if c["method"] in SimDriver.MOVES]
    assert drv.calls[-1]["method"] == "stop" and moves[-1] < len(drv.calls) - 1
    assert not agent.extruder.on and agent.extruder.commands[-1][1] == "stop"
    j = job(svc, jid)
    assert j["state"] == "cancelled" and j["layers_done"] == out.layers_done
    with client(svc, "operator") as c:
        assert c.post(f"/v1/jobs/{jid}/resume", json={}).status_code == 409
    assert agent.run_once() is None


def test_two_agents_racing_for_a_pool_job_exactly_one_prints_it(svc, tmp_path):
    """Two robots of one pool claim at the same moment: one prints the job, the other gets
    nothing and moves nothing."""
    import threading
    jid, n = planned_and_released(svc, pool="race")
    drivers = [sim(), sim()]
    agents = [make_agent(svc, tmp_path / f"a{i}", drivers[i], machine=f"race-{i}", pool="race",
                         key=("machine", "machine2")[i]) for i in range(2)]
    outs: list = [None, None]
    go = threading.Barrier(2)

    def run(i):
        go.wait()
        outs[i] = agents[i].run_once()
    ts = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join(60)
    winners = [i for i in range(2) if outs[i] is not None]
    assert len(winners) == 1, outs
    w, other = winners[0], 1 - winners[0]
    assert outs[w].status == "done" and outs[w].layers_done == n
    assert not [c for c in drivers[other].calls if c["method"] in SimDriver.MOVES]
    assert agents[w].journal.times_done(jid) == {k: 1 for k in range(n)}
    assert agents[other].journal.times_done(jid) == {}
    j = job(svc, jid)
    assert j["state"] == "done" and j["machine_id"] == f"race-{w}"


class _SlowSim(SimDriver):
    """A simulated robot whose moves take real time (so a run outlasts a short lease)."""

    def __init__(self, seconds: float, **kw) -> None:
        super().__init__(**kw)
        self.seconds = seconds

    def move_l(self, *a, **k):
        time.sleep(self.seconds)
        return super().move_l(*a, **k)

    def move_path(self, *a, **k):
        time.sleep(self.seconds)
        return super().move_path(*a, **k)


def test_an_unreachable_service_stops_the_print_once_the_lease_has_lapsed(svc, tmp_path):
    """The service stops answering after layer 2 is reported. The robot prints on while the
    lease lasts by the agent's own clock (1 s here), then stops; once the service answers again
    the agent reports the layers it really executed, and an operator's default resume
    continues from there: every layer printed once."""
    jid, n = planned_and_released(svc, machine="sim-7")
    drv = _SlowSim(0.1, q0=Ur5Calibration().q_start)
    agent = make_agent(svc, tmp_path, drv, machine="sim-7")
    real_claim, real_renew, real_progress, real_finish = (agent.client.claim, agent.client.renew,
                                                          agent.client.progress, agent.client.finish)
    down = threading.Event()

    def claim():
        c = real_claim()
        return None if c is None else dataclasses.replace(c, lease_seconds=1.0)

    def renew(job_id, token, timeout=None):
        if down.is_set():
            raise ServiceUnavailable("connection refused (test)")
        assert timeout is not None and 0.5 <= timeout <= 1.0             # bounded by the 1 s lease
        return real_renew(job_id, token, timeout=timeout)

    def progress(job_id, token, layers_done, detail=None):
        if layers_done >= 2:
            down.set()
        if down.is_set():
            raise ServiceUnavailable("connection refused (test)")
        return real_progress(job_id, token, layers_done, detail)

    tries = []

    def finish(*a, **k):                   # the service is back after two more attempts
        tries.append(k.get("outcome", a[2] if len(a) > 2 else None))
        if len(tries) <= 2:
            raise ServiceUnavailable("connection refused (test)")
        return real_finish(*a, **k)
    agent.client.claim, agent.client.renew, agent.client.progress, agent.client.finish = claim, renew, progress, finish
    out = agent.run_once()
    assert out.reason == "lease_lost" and 2 <= out.layers_done < n, out
    assert tries == ["interrupted"] * 3
    j = job(svc, jid)
    assert j["state"] == "interrupted" and j["layers_done"] == out.layers_done
    assert "lapsed" in j["print_detail"]["why"]
    assert drv.calls[-1]["method"] == "stop" and not agent.extruder.on
    with client(svc, "operator") as c:
        assert c.post(f"/v1/jobs/{jid}/resume", json={}).status_code == 200
    agent.client.claim, agent.client.renew, agent.client.progress, agent.client.finish = (
        real_claim, real_renew, real_progress, real_finish)
    drv.seconds = 0.0
    out2 = agent.run_once()
    assert out2.status == "done" and out2.layers_done == n
    assert agent.journal.times_done(jid) == {k: 1 for k in range(n)}
    assert job(svc, jid)["state"] == "done"
