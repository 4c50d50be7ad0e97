"""The agent end to end with the real ur_rtde client against the fake UR controller:
submit → plan → release → claim → verify → execute → done; the fake's record of motions
and extruder IO is compared with the plan."""
from __future__ import annotations

import faulthandler
import re

import numpy as np
import pytest
from test_agent_sim import assign_machine, client, job, planned_and_released, program_of, svc  # noqa: F401  (fixtures)
from test_ur_driver import fake  # noqa: F401  (fixture: the fake controller under its inter-process lock)

from machine_agent.agent import Agent
from machine_agent.config import AgentConfig
from machine_agent.extruder import UrIoExtruder
from machine_agent.motion import MIN_SEG_MM, PrintLoop, layer_motions
from machine_agent.ur_driver import UrRtdeDriver

pytestmark = pytest.mark.slow


@pytest.fixture(autouse=True)
def hard_deadline():
    """ur_rtde can block holding the GIL: a whole-process watchdog bounds every test."""
    faulthandler.dump_traceback_later(400, exit=True)
    yield
    faulthandler.cancel_dump_traceback_later()


def test_a_job_printed_on_the_fake_controller(svc, fake, tmp_path):  # noqa: F811
    fake.restart({"time_scale": 200.0})
    jid, n = planned_and_released(svc, machine="ur5-fake")
    assign_machine(svc, "machine", "ur5-fake")
    cfg = AgentConfig.from_mapping({
        "service": {"url": svc["url"], "machine_id": "ur5-fake", "key": svc["keys"]["machine"]},
        "robot": {"host": "127.0.0.1", "driver": "ur_rtde"},
        "extruder": {"driver": "ur_analog", "digital_pin": 2, "analog_pin": 0, "max_rate": 12.0},
        "agent": {"journal": str(tmp_path / "journal.db"), "work_dir": str(tmp_path / "work"), "renew_seconds": 1.0}})
    # the fake shares 2 loaded cores with the rest of the suite: generous timeouts
    drv = UrRtdeDriver("127.0.0.1", stall_timeout=3.0, command_timeout=30.0, path_upload_timeout=60.0)
    drv.connect()
    agent = Agent(cfg, drv, UrIoExtruder(drv, 2, 0, 12.0))
    try:
        agent.start()
        fake.begin()
        out = agent.run_once()
        assert out.status == "done", out
        assert job(svc, jid)["state"] == "done"
        assert agent.journal.times_done(jid) == {k: 1 for k in range(n)}
        prog = program_of(svc, jid, tmp_path)
        # every waypoint of the plan reached the controller, in order (6 significant digits)
        cmds = fake.commands()
        names = [c["cmd"] for c in cmds if c["cmd"] in ("setTcp", "moveL", "moveJ", "movePath")]
        assert names[:3] == ["setTcp", "moveL", "moveJ"]          # nozzle as TCP, retract, go to clearance
        tool = np.asarray(cfg.calibration.tool_offset, float)
        np.testing.assert_allclose(fake.commands("setTcp")[0]["pose"], [*(tool[:3] / 1000), *tool[3:]], atol=1e-9)
        first_j = next(i for i, c in enumerate(cmds) if c["cmd"] == "moveJ")
        got = np.array([w["pose"] for c in cmds[first_j:] if c["cmd"] in ("movePath", "moveL")
                        for w in (c["waypoints"] if c["cmd"] == "movePath" else [c])])
        want = prog.tcp.copy()
        want[:, :3] /= 1000.0
        assert got.shape == want.shape
        np.testing.assert_allclose(got, want, atol=5e-6 * max(1.0, np.abs(want).max()))
        # one extruder start (analog rate, then enable) per printed loop, rates as planned
        loops = [m for k in prog.layers for m in layer_motions(prog, int(k), cfg.motion.max_speed)
                 if isinstance(m, PrintLoop)]
        fractions = [e["value"] for e in fake.commands("setAnalogOutputVoltage") if e["value"] > 0]
        assert len(fractions) == len(loops)
        np.testing.assert_allclose(np.array(fractions) * 12.0, [m.rate for m in loops], rtol=1e-5)   # mm/s
        on = [e for e in fake.commands("setStandardDigitalOut") if e["pin"] == 2]
        assert [e["value"] for e in on] == [True, False] * len(loops)
        # timing, from the controller's own log: each loop's rate is set before its path arrives,
        # the feed is enabled only after the path has arrived (the nozzle does not stand extruding
        # while the script restarts) and disabled only after that path's motion has ended
        ev = [e for e in fake.events() if (e["event"] == "motion_done" and e["cmd"] == "movePath")
              or (e["event"] == "command" and (e["cmd"] == "movePath" or (e["cmd"] == "setStandardDigitalOut"
                                                                          and e["pin"] == 2)
                                               or (e["cmd"] == "setAnalogOutputVoltage" and e["value"] > 0)))]
        seq = ["rate" if e["event"] == "command" and e["cmd"] == "setAnalogOutputVoltage" else
               "path" if e["event"] == "command" and e["cmd"] == "movePath" else
               "end" if e["event"] == "motion_done" else ("on" if e["value"] else "off") for e in ev]
        printed = "".join({"rate": "r", "path": "p", "on": "1", "end": "e", "off": "0"}[x] for x in seq)
        # (motions run 200× fast here, so a loop may end before its enable arrives: "e1")
        assert re.fullmatch(r"(?:pe)*(?:rp(?:1e|e1)0(?:pe)*)+", printed), printed[:200]
        # the filament each segment received, from what the controller was sent: the loop's
        # analog rate R (mm/s) times the segment's duration L_i / v_i at the speed the
        # controller got, against the plan's E per segment
        loop_paths = [ev[i + 1] for i, x in enumerate(seq) if x == "rate"]
        loop_rates = [e["value"] * 12.0 for e in ev if e["event"] == "command" and e["cmd"] == "setAnalogOutputVoltage"]
        assert len(loop_paths) == len(loops) == len(loop_rates)
        fed, planned = [], []
        for m, cmd, rate in zip(loops, loop_paths, loop_rates):
            wps = cmd["waypoints"]
            assert len(wps) == len(m.poses)
            pts = prog.tcp[m.first - 1:m.first + len(wps), :3]                       # mm, as sent (checked above)
            L = np.maximum(np.linalg.norm(np.diff(pts, axis=0), axis=1), MIN_SEG_MM)
            v = np.array([w["speed"] for w in wps]) * 1000.0                          # mm/s, as the controller got it
            fed.append(rate * L / v)
            planned.append(prog.e[m.first:m.first + len(wps)])
        fed, planned = np.concatenate(fed), np.concatenate(planned)
        np.testing.assert_allclose(fed, planned, rtol=2e-5)         # 6 significant digits of speed and rate
        assert fed.sum() == pytest.approx(prog.e[prog.kind == 0].sum(), rel=1e-5)
    finally:
        agent.close()


def _agent_proc(svc, tmp_path, log_name, machine="ur5-kill"):  # noqa: F811
    import sys

    from service_util import ROOT, Proc, fake_ur_agent_toml
    assign_machine(svc, "machine", machine)          # the operator assigns the key its machine
    cfg = tmp_path / "agent.toml"
    cfg.write_text(fake_ur_agent_toml(svc["url"], machine, svc["keys"]["machine"], tmp_path / "journal.db",
                                      tmp_path / "work"))
    import os
    return Proc([sys.executable, "-m", "service.cli", "agent", "--config", str(cfg)], dict(os.environ),
                tmp_path / log_name) if ROOT else None


def _wait_job(svc, jid, cond, timeout, procs=()):  # noqa: F811
    import time
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        j = job(svc, jid)
        if cond(j):
            return j
        time.sleep(0.1)
    raise AssertionError(f"job {jid}: {j['state']} layers_done {j['layers_done']}\n" +
                         "\n".join(p.tail() for p in procs))


def test_agent_killed_mid_job_never_repeats_a_layer(svc, fake, tmp_path):  # noqa: F811
    from machine_agent.journal import Journal
    fake.restart({"time_scale": 25.0})
    jid, n = planned_and_released(svc, machine="ur5-kill")
    a1 = _agent_proc(svc, tmp_path, "a1.log")
    a2 = None
    try:
        _wait_job(svc, jid, lambda j: j["state"] == "printing" and j["layers_done"] >= 3, 120, (a1,))
        a1.kill9()                                       # SIGKILL mid-job: the journal holds the truth
        fake.restart({"time_scale": 25.0})               # the controller stopped with its client
        a2 = _agent_proc(svc, tmp_path, "a2.log")
        j = _wait_job(svc, jid, lambda j: j["state"] == "interrupted", 60, (a2,))
        st = Journal(tmp_path / "journal.db").state(jid)
        assert j["layers_done"] == st.layers_done >= 3
        cut = j["layers_done"]
        with client(svc, "operator") as c:
            r = c.post(f"/v1/jobs/{jid}/resume", json={})             # from the cut layer
            assert r.status_code == 200 and r.json()["state"] == "released"
        j = _wait_job(svc, jid, lambda j: j["state"] in ("done", "aborted"), 240, (a2,))
        assert j["state"] == "done", a2.tail()
        times = Journal(tmp_path / "journal.db").times_done(jid)
        assert times == {k: 1 for k in range(n)}                 # every layer completed exactly once
        with client(svc, "operator") as c:
            tr = [t["to_state"] for t in c.get(f"/v1/jobs/{jid}/transitions").json()]
        assert tr[-5:] == ["printing", "interrupted", "released", "printing", "done"], tr
        assert 3 <= cut < n
        # the resumed run started at the cut layer: its claim says so, and the journal's second
        # claim entry records it
        claims = [e for e in Journal(tmp_path / "journal.db").entries(jid) if e["kind"] == "claimed"]
        assert [e["layer"] for e in claims] == [0, cut]
    finally:
        for p in (a1, a2):
            if p is not None:
                p.stop()


def test_a_plan_in_segments_printed_and_resumed_in_its_second_segment(svc, fake, tmp_path):  # noqa: F811
    """Spec §2b end to end: a small Y (trunk and two branch pieces, printed interleaved) on the fake
    controller through the real ur_rtde; a SIGKILL once the branches are under way; the restarted
    agent reports the interruption with the segment, and the resume prints every layer once."""
    import json

    from meshgen import y_shape

    from machine_agent.journal import Journal
    faulthandler.dump_traceback_later(900, exit=True)       # a plan and two runs of a 60-layer print
    mesh = y_shape(60.0)
    mesh.apply_scale(0.3)
    path = tmp_path / "y_small.stl"
    mesh.export(path)
    fake.restart({"time_scale": 50.0})
    jid, n = planned_and_released(svc, machine="ur5-seg", mesh=path)
    prog = program_of(svc, jid, tmp_path)
    segs = prog.header["layer_segments"]
    assert len(segs) == n and sorted(set(segs)) == [0, 1, 2]
    first_branch = segs.index(1)
    a1 = _agent_proc(svc, tmp_path, "a1.log", machine="ur5-seg")
    a2 = None
    try:
        _wait_job(svc, jid, lambda j: j["state"] == "printing" and j["layers_done"] >= first_branch + 3, 300, (a1,))
        a1.kill9()
        fake.restart({"time_scale": 50.0})
        a2 = _agent_proc(svc, tmp_path, "a2.log", machine="ur5-seg")
        j = _wait_job(svc, jid, lambda j: j["state"] == "interrupted", 60, (a2,))
        journal = Journal(tmp_path / "journal.db")
        cut = j["layers_done"]
        assert cut >= first_branch + 3 and segs[cut] in (1, 2)
        ends = [e for e in journal.entries(jid) if e["kind"] == "interrupted"]
        if ends[-1]["detail"].get("open_layer") is not None:      # killed inside a layer
            assert ends[-1]["detail"]["segment"] == segs[ends[-1]["detail"]["open_layer"]]
            assert f"(segment {ends[-1]['detail']['segment']})" in ends[-1]["detail"]["reason"]
        # every layer journalled as started names its segment
        started = [e for e in journal.entries(jid) if e["kind"] == "layer_started"]
        assert started and all(e["detail"]["segment"] == segs[e["layer"]] for e in started)
        uncertain = None
        with client(svc, "operator") as c:
            r = c.post(f"/v1/jobs/{jid}/resume", json={})
            if r.status_code == 409 and r.json()["error"]["code"] == "resume_layer_uncertain":
                # killed during a layer's last motion: the operator has it printed again
                uncertain = r.json()["error"]["details"]["uncertain_layer"]
                r = c.post(f"/v1/jobs/{jid}/resume", json={"from_layer": uncertain})
                cut = uncertain
            assert r.status_code == 200, r.text
        j = _wait_job(svc, jid, lambda j: j["state"] in ("done", "aborted"), 400, (a2,))
        assert j["state"] == "done", a2.tail()
        # every layer that prints something completed exactly once (the branches' pointed tops end in
        # layers without waypoints; the job is done with all n layers all the same)
        assert j["layers_done"] == n == prog.header["layer_count"]
        times = Journal(tmp_path / "journal.db").times_done(jid)
        printing = [int(k) for k in prog.layers]
        assert {k: v for k, v in times.items() if k != uncertain} == {k: 1 for k in printing if k != uncertain}
        claims = [e for e in Journal(tmp_path / "journal.db").entries(jid) if e["kind"] == "claimed"]
        assert [e["layer"] for e in claims] == [0, cut]
        assert "in segment" in a2.tail(200) and json.dumps(segs[cut]) in a2.tail(200)
    finally:
        for p in (a1, a2):
            if p is not None:
                p.stop()


FAULTS = {
    # fault name: (control-channel line that arms it, the fake's state event, accepted abort reasons)
    "protective_stop": ('faults {"protective_stop_after_moves": 1}', "protective_stop", {"protective_stop"}),
    "stream_stall": ("stall 0", "stream_stall", {"timeout", "connection_lost"}),
    "refused_script": ('faults {"refuse_script_after_uploads": 0}', "script_refused", {"script_stopped"}),
}


@pytest.mark.parametrize("fault", sorted(FAULTS))
def test_a_fault_mid_print_aborts_with_its_reason_and_nothing_moves_after(svc, fake, tmp_path, fault):  # noqa: F811
    """A fault injected in the fake while the agent prints: the job ends ``aborted`` with the
    reason and the layer, the extruder is switched off, and the controller receives no motion
    command after the fault. A protective stop leaves the session intact and the agent waits; a
    stall or a refused script abandons the ur_rtde session and the agent exits (status 75) for
    its supervisor to start a fresh process. Once the operator clears the robot the agent is
    ready again without moving; an operator resume then finishes the job, no layer done twice."""
    import time

    from test_ur_driver import MOTION_CMDS

    from machine_agent.journal import Journal
    arm, state_event, reasons = FAULTS[fault]
    fake.restart({"time_scale": 200.0})
    machine = f"ur5-{fault.replace('_', '-')}"
    jid, n = planned_and_released(svc, machine=machine)
    a = _agent_proc(svc, tmp_path, "agent.log", machine=machine)
    try:
        _wait_job(svc, jid, lambda j: j["state"] == "printing" and j["layers_done"] >= 2, 120, (a,))
        fake.control(arm)
        j = _wait_job(svc, jid, lambda j: j["state"] in ("aborted", "done"), 120, (a,))
        assert j["state"] == "aborted", a.tail()
        d = j["print_detail"]
        assert d["reason"] in reasons, d
        assert 2 <= d["layer"] < n and d["layer"] >= j["layers_done"] and d["motion"] >= 0, d
        if fault == "protective_stop":                   # the robot can be read: where it stopped
            prog = program_of(svc, jid, tmp_path)
            assert prog.layer[d["segment"]] == d["layer"] and d["off_path_mm"] < 1.0, d
        st = Journal(tmp_path / "journal.db").state(jid)
        assert st.layers_done == j["layers_done"]
        time.sleep(2.0)
        if fault == "protective_stop":                   # the session is intact: the agent waits
            assert a.alive(), a.tail()
        else:                                            # an abandoned ur_rtde session: a new process
            a.p.wait(60)                                 # is needed, the agent exits for its supervisor
            assert a.p.returncode == 75, a.tail()
            a.stop()
            a = _agent_proc(svc, tmp_path, "agent2.log", machine=machine)
            time.sleep(3.0)
        log = fake.events()
        i_fault = next(i for i, e in enumerate(log) if e["event"] == "state" and e["what"] == state_event)
        if fault == "stream_stall":
            # a stall is only seen after stall_timeout: count from the program's stop, whichever
            # came first - the driver's dashboard stop (logged as the dashboard line, whether or
            # not the stalled script was still there to stop), or the controller's own stop when
            # ur_rtde dropped the stalled connections
            stops = [i for i, e in enumerate(log) if i > i_fault and (
                (e["event"] == "state" and e["what"] == "script_stopped")
                or (e["event"] == "dashboard" and e.get("line") == "stop"))]
            assert stops, (log[i_fault:][:20], a.tail())
            i_fault = stops[0]
        after = [e for e in log[i_fault + 1:] if e["event"] == "command" and e["cmd"] in MOTION_CMDS]
        assert not after, after[:3]
        # the extruder was switched off (by the agent, or by the driver as it gave the session up)
        pin = [e["value"] for e in log if e["event"] == "command" and e["cmd"] == "setStandardDigitalOut"
               and e["pin"] == 1]
        assert pin and pin[-1] is False
        with client(svc, "operator") as c:
            m = [m for m in c.get("/v1/machines").json() if m["id"] == machine][0]
        assert m["state"] == "fault", m
        assert job(svc, jid)["state"] == "aborted"       # nothing resumed it by itself
        # the operator clears the robot, and the agent is ready again, still without moving
        fake.control("clear_faults")
        fake.control('faults {"time_scale": 200.0}')
        fake.control("unstall")
        fake.control("unlock")
        _wait_machine(svc, machine, "idle", 60, a)
        assert job(svc, jid)["state"] == "aborted"
        assert not [e for e in fake.events()[i_fault + 1:] if e["event"] == "command" and e["cmd"] in MOTION_CMDS]
        # an operator resume continues from the cut layer and finishes; no layer done twice
        with client(svc, "operator") as c:
            r = c.post(f"/v1/jobs/{jid}/resume", json={})
            assert r.status_code == 200, r.text
        j = _wait_job(svc, jid, lambda j: j["state"] in ("done", "aborted"), 240, (a,))
        assert j["state"] == "done", a.tail()
        assert Journal(tmp_path / "journal.db").times_done(jid) == {k: 1 for k in range(n)}
    finally:
        a.stop()


def _wait_machine(svc, machine, state, timeout, proc):  # noqa: F811
    import time
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        with client(svc, "operator") as c:
            m = [m for m in c.get("/v1/machines").json() if m["id"] == machine][0]
        if m["state"] == state:
            return m
        time.sleep(0.2)
    raise AssertionError(f"machine {machine} is {m['state']}, not {state}\n{proc.tail()}")
