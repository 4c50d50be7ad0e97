"""Contract tests of UrRtdeDriver: the real ur_rtde client against tests/fake_ur_controller.py.

The fake runs as a subprocess (ur_rtde's constructors hold the GIL, an in-process fake would
deadlock) on the fixed UR ports of 127.0.0.1, so the module holds an inter-process lock
(``fcntl.flock`` on /tmp/hollowprint-fake-ur.lock) for as long as its fake runs: pytest-xdist
workers take turns. Every test is bounded by ``faulthandler.dump_traceback_later(exit=True)``,
the one watchdog that still fires while ur_rtde blocks with the GIL held; the driver's own
deadlines are what the tests check, the watchdog only turns a hang into a loud failure.

Set HOLLOWPRINT_UR_BENCH=1 to also run the moveL-path vs servoL measurement (prints a table).
"""
from __future__ import annotations

import faulthandler
import fcntl
import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

try:
    import dashboard_client  # noqa: F401
    import rtde_control  # noqa: F401
    import rtde_io  # noqa: F401
    import rtde_receive  # noqa: F401
except ImportError as exc:  # pragma: no cover - depends on the environment
    if os.environ.get("CI") == "true":
        pytest.fail(f"ur_rtde (ur-rtde==1.6.5) must be importable in CI: {exc}", pytrace=False)
    pytest.skip(f"ur_rtde is not installed ({exc}); pip install ur-rtde==1.6.5", allow_module_level=True)

from machine_agent.driver import DriverError, pose_error
from machine_agent.ur_driver import UrRtdeDriver

FAKE = Path(__file__).with_name("fake_ur_controller.py")
LOCK_PATH = "/tmp/hollowprint-fake-ur.lock"
UR_PORTS = (29999, 30002, 30003, 30004)
LOCK_WAIT_S = 900          # another worker may hold the ports for its whole share of this module
TEST_DEADLINE_S = 60       # hard per-test watchdog (process exit with tracebacks)
MOTION_CMDS = {"moveJ", "moveL", "moveJ_IK", "moveL_FK", "movePath", "servoL", "servoJ", "speedL", "speedJ"}


def _port_open(port: int) -> bool:
    try:
        socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
        return True
    except OSError:
        return False


def _wait(cond, timeout: float, what: str, step: float = 0.02) -> None:
    end = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > end:
            raise AssertionError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(step)


class FakeController:
    """Starts/stops the fake controller process and talks to its control channel and log."""

    def __init__(self, workdir: Path):
        self.workdir = workdir
        self.proc: subprocess.Popen | None = None
        self.log_path: Path | None = None
        self.control_port: int | None = None
        self.tainted = False
        self.n = 0
        self.since = 0          # events() only returns log lines from this index on

    def begin(self) -> None:
        """Start of a test: later events()/commands() calls ignore what was logged before."""
        self.since = len(self._lines())

    # -- process --------------------------------------------------------------------
    def start(self, faults: dict | None = None) -> None:
        assert self.proc is None
        _wait(lambda: not any(_port_open(p) for p in UR_PORTS), 15, "the UR ports to be free (a stale fake?)")
        self.n += 1
        self.since = 0
        self.log_path = self.workdir / f"fake-{self.n}.jsonl"
        err = open(self.workdir / f"fake-{self.n}.stderr", "w")
        self.proc = subprocess.Popen(
            [sys.executable, str(FAKE), "--log", str(self.log_path), "--faults", json.dumps(faults or {}),
             "--control-port", "0", "--parent-pid", str(os.getpid())],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=err)
        err.close()

        def ready() -> bool:
            if self.proc.poll() is not None:
                raise AssertionError(f"fake exited with {self.proc.returncode}: "
                                     f"{(self.workdir / f'fake-{self.n}.stderr').read_text()}")
            ev = self.events("ready")
            return bool(ev) and all(_port_open(p) for p in UR_PORTS)
        _wait(ready, 15, "the fake controller to listen")
        self.control_port = self.events("ready")[0]["ports"]["control"]
        self.tainted = bool(faults)

    def stop(self, sig: int = signal.SIGTERM) -> None:
        if self.proc is None:
            return
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
            try:
                self.proc.wait(5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(5)
        self.proc = None
        _wait(lambda: not any(_port_open(p) for p in UR_PORTS), 15, "the UR ports to be free")

    def kill(self) -> None:
        """SIGKILL, as a controller that vanishes (no goodbye on any socket)."""
        if self.proc is not None:
            self.proc.kill()

    def restart(self, faults: dict | None = None) -> None:
        self.stop()
        self.start(faults)

    def ensure_clean(self) -> None:
        if self.proc is None or self.proc.poll() is not None or self.tainted:
            self.restart()

    # -- control channel / log --------------------------------------------------------
    def control(self, line: str) -> dict:
        if line.split()[0] not in ("ping", "status", "mark"):
            self.tainted = True
        with socket.create_connection(("127.0.0.1", self.control_port), timeout=5) as s:
            s.sendall(line.encode() + b"\n")
            reply = json.loads(s.makefile().readline())
        assert reply.get("ok"), reply
        return reply

    def status(self) -> dict:
        return self.control("status")["status"]

    def _lines(self) -> list[str]:
        if self.log_path is None or not self.log_path.exists():
            return []
        return self.log_path.read_text().splitlines()

    def events(self, event: str | None = None) -> list[dict]:
        out = []
        for line in self._lines()[self.since:]:
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:      # a line being written
                continue
            if event is None or rec["event"] == event:
                out.append(rec)
        return out

    def commands(self, name: str | None = None) -> list[dict]:
        return [e for e in self.events("command") if name is None or e["cmd"] == name]


@pytest.fixture(scope="module")
def fake(tmp_path_factory):
    lock = open(LOCK_PATH, "a+")
    end = time.monotonic() + LOCK_WAIT_S
    while True:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
            break
        except BlockingIOError:
            if time.monotonic() > end:
                pytest.fail(f"could not get {LOCK_PATH} within {LOCK_WAIT_S} s (UR ports busy)")
            time.sleep(0.1)
    fc = FakeController(tmp_path_factory.mktemp("fake_ur"))
    try:
        fc.start()
        yield fc
    finally:
        try:
            fc.stop()
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)
            lock.close()


@pytest.fixture(autouse=True)
def hard_deadline():
    faulthandler.dump_traceback_later(TEST_DEADLINE_S, exit=True)
    yield
    faulthandler.cancel_dump_traceback_later()


def make_driver(**kw) -> UrRtdeDriver:
    kw.setdefault("stall_timeout", 1.0)       # CI machines are busy; the stall test sets its own
    kw.setdefault("verify_analog", True)
    return UrRtdeDriver("127.0.0.1", **kw)


@pytest.fixture
def driver(fake):
    fake.ensure_clean()
    fake.begin()
    d = make_driver()
    d.connect()
    yield d
    d.close()


def _offset(pose, dx=0.0, dy=0.0, dz=0.0):
    p = np.array(pose, dtype=float)
    p[:3] += (dx, dy, dz)
    return p


# ------------------------------------------------------------------------------ happy path

def test_connect_status_and_state(driver, fake):
    st = driver.status()
    assert st.connected and st.ok_to_move, st
    assert (st.robot_mode, st.safety_mode, st.runtime_state) == (7, 1, 2)
    fs = fake.status()
    np.testing.assert_allclose(driver.tcp_pose(), fs["tcp"], atol=1e-12)
    np.testing.assert_allclose(driver.joints(), fs["q"], atol=1e-12)
    assert driver.controller_version == (5, 11, 0, 108249)
    assert any(e["what"] == "script_started" for e in fake.events("state"))


def test_move_l_and_move_j_end_at_commanded_targets(driver, fake):
    start = driver.tcp_pose()
    target = _offset(start, dx=0.0312345678901, dz=-0.0123456789)
    t0 = time.monotonic()
    driver.move_l(target, 0.25, 1.2)
    elapsed = time.monotonic() - t0
    np.testing.assert_allclose(driver.tcp_pose(), target, atol=1e-12)
    (cmd,) = fake.commands("moveL")
    np.testing.assert_allclose(cmd["pose"], target, atol=1e-12)     # full doubles over RTDE
    assert (cmd["speed"], cmd["accel"]) == (0.25, 1.2)
    lin, _ = pose_error(start, target)
    assert lin / 0.25 < elapsed < lin / 0.25 + 1.0                   # the fake moves at the speed given

    q = driver.joints()
    q_target = q + np.array([0.1, -0.05, 0.05, 0.0, 0.0, 0.2])
    driver.move_j(q_target, 1.0, 3.0)
    np.testing.assert_allclose(driver.joints(), q_target, atol=1e-12)
    (jcmd,) = fake.commands("moveJ")
    np.testing.assert_allclose(jcmd["q"], q_target, atol=1e-12)
    assert (jcmd["speed"], jcmd["accel"]) == (1.0, 3.0)


def test_move_path_waypoints_speeds_and_blends_as_sent(driver, fake):
    start = driver.tcp_pose()
    n = 25
    k = np.arange(1, n + 1)
    poses = np.tile(start, (n, 1))
    poses[:, 0] += 0.004 * k + 1.234567891e-5
    poses[:, 1] += 0.01 * np.sin(k / 3.0)
    poses[:, 4] += 0.002 * np.cos(k / 5.0)
    sent = driver.move_path(poses, speed=0.2, accel=1.5, blend=0.0015)
    assert sent.shape == (n, 9)
    # what ur_rtde transmits: 6 significant digits (C++ stream defaults in the uploaded script)
    assert np.all(np.abs(sent[:, :6] - poses) <= 5e-6 * np.maximum(1.0, np.abs(poses)))
    np.testing.assert_array_equal(sent[:, 6], 0.2)
    np.testing.assert_array_equal(sent[:, 7], 1.5)
    np.testing.assert_array_equal(sent[:-1, 8], 0.0015)           # segments are long enough
    assert sent[-1, 8] == 0.0

    (cmd,) = fake.commands("movePath")
    wps = cmd["waypoints"]
    assert len(wps) == n
    got = np.array([w["pose"] for w in wps])
    np.testing.assert_allclose(got, sent[:, :6], rtol=0, atol=1e-9)
    np.testing.assert_allclose([w["speed"] for w in wps], sent[:, 6], rtol=0, atol=1e-9)
    np.testing.assert_allclose([w["accel"] for w in wps], sent[:, 7], rtol=0, atol=1e-9)
    np.testing.assert_allclose([w["blend"] for w in wps], sent[:, 8], rtol=0, atol=1e-9)
    assert all(w["move"] == "movel" and w["is_pose"] for w in wps)
    np.testing.assert_allclose(driver.tcp_pose(), sent[-1, :6], atol=1e-12)
    done = [e for e in fake.events("motion_done") if e["cmd"] == "movePath"]
    assert len(done) == 1


def test_move_path_calls_on_start_once_the_path_is_under_way(driver, fake):
    """The extruder's switches: on_start is called once, after the controller has the path and
    is moving it, before the motion ends (so the nozzle never dwells, extruding, during the
    path's upload); on_end once, after the motion has ended."""
    start = driver.tcp_pose()
    poses = np.array([_offset(start, dx=0.03), _offset(start, dx=0.06)])      # 0.6 s at 0.1 m/s
    seen = []

    def probe(what):
        paths = fake.commands("movePath")
        ended = [e for e in fake.events("motion_done") if e["cmd"] == "movePath"]
        seen.append((what, len(paths), len(ended), pose_error(driver.tcp_pose(), poses[-1])[0]))
    driver.move_path(poses, 0.1, 1.0, 0.0, on_start=lambda: probe("start"), on_end=lambda: probe("end"))
    assert [s[0] for s in seen] == ["start", "end"], seen
    (_, n_paths, n_ended, left), (_, _, n_ended_after, _) = seen
    assert n_paths == 1 and n_ended == 0, seen
    assert left > 0.005, f"the path was {left * 1000:.1f} mm from its end: on_start came late"
    assert n_ended_after == 1, "on_end came before the motion had ended"
    np.testing.assert_allclose(driver.tcp_pose(), poses[-1], atol=1e-9)


def test_a_failing_on_start_stops_the_path_and_propagates(driver, fake):
    start = driver.tcp_pose()
    poses = np.array([_offset(start, dx=0.05)])

    def on_start():
        raise RuntimeError("extruder jammed")
    with pytest.raises(RuntimeError, match="jammed"):
        driver.move_path(poses, 0.05, 1.0, 0.0, on_start=on_start)
    assert fake.commands("stopL"), "the robot was not told to stop"
    time.sleep(0.2)
    assert not [e for e in fake.events("motion_done") if e["cmd"] == "movePath"], "the path ran to its end"
    assert pose_error(driver.tcp_pose(), poses[0])[0] > 0.01


def test_move_path_per_waypoint_speeds_and_clamped_blends(driver, fake):
    start = driver.tcp_pose()
    poses = np.array([_offset(start, dx=0.001 * i) for i in (1, 2, 5)])
    sent = driver.move_path(poses, speed=[0.1, 0.05, 0.123456789], accel=1.0, blend=0.01)
    np.testing.assert_allclose(sent[:, 8], [0.0005, 0.0005, 0.0], atol=1e-12)
    np.testing.assert_array_equal(sent[:, 6], [0.1, 0.05, 0.123457])
    (cmd,) = fake.commands("movePath")
    np.testing.assert_allclose([w["blend"] for w in cmd["waypoints"]], sent[:, 8], atol=1e-12)
    np.testing.assert_allclose([w["speed"] for w in cmd["waypoints"]], sent[:, 6], atol=1e-12)


def test_io_digital_analog_and_speed_slider_recorded(driver, fake):
    driver.set_digital_out(3, True)
    driver.set_digital_out(5, True)
    driver.set_digital_out(3, False)
    driver.set_analog_out(0, 0.3)
    driver.set_analog_out(1, 0.75)
    driver.set_speed_slider(0.5)
    dig = [(e["pin"], e["value"]) for e in fake.commands("setStandardDigitalOut")]
    assert dig == [(3, True), (5, True), (3, False)]
    ana = [(e["pin"], e["value"], e["type"]) for e in fake.commands("setAnalogOutputVoltage")]
    assert ana == [(0, 0.3, "voltage"), (1, 0.75, "voltage")]
    assert [e["value"] for e in fake.commands("setSpeedSlider")] == [0.5]
    st = fake.status()
    assert st["digital_out"] == 1 << 5
    np.testing.assert_allclose(st["analog_out"], [3.0, 7.5])
    with pytest.raises(ValueError):
        driver.set_digital_out(8, True)
    with pytest.raises(ValueError):
        driver.set_analog_out(0, 1.5)


# ------------------------------------------------------------------------------ faults

def test_protective_stop_after_n_moves(fake):
    fake.restart({"protective_stop_after_moves": 2})
    d = make_driver()
    d.connect()
    try:
        p0 = d.tcp_pose()
        d.move_l(_offset(p0, dx=0.01), 0.5, 2.0)
        d.move_l(p0, 0.5, 2.0)
        with pytest.raises(DriverError) as ei:
            d.move_l(_offset(p0, dy=0.05), 0.25, 2.0)       # stopped half-way
        assert ei.value.kind == "protective_stop", ei.value
        st = d.status()
        assert st.connected and st.protective_stop and not st.ok_to_move
        for attempt in (lambda: d.move_l(p0, 0.25, 1.0),
                        lambda: d.move_j(d.joints() + 0.1, 1.0, 1.0),
                        lambda: d.move_path(np.array([_offset(p0, dz=0.01)]), 0.25, 1.0, 0.0)):
            with pytest.raises(DriverError) as ei:
                attempt()
            assert ei.value.kind == "protective_stop"
        time.sleep(0.1)
        log = fake.events()
        i_stop = next(i for i, e in enumerate(log) if e["event"] == "state" and e["what"] == "protective_stop")
        after = log[i_stop + 1:]
        assert not [e for e in after if e["event"] == "command" and e["cmd"] in MOTION_CMDS]
        assert not [e for e in after if e["event"] == "motion_done"]
        moves = [e for e in log[:i_stop] if e["event"] == "command" and e["cmd"] in MOTION_CMDS]
        assert len(moves) == 3
        # the arm stopped between start and target of the third move
        stop_pose = log[i_stop]["pose"]
        assert 0.01 < stop_pose[1] - p0[1] < 0.04
    finally:
        d.close()


@pytest.mark.parametrize("estop", ["robot", "system"])
def test_emergency_stop_is_reported(fake, estop):
    fake.ensure_clean()
    fake.begin()
    d = make_driver()
    d.connect()
    try:
        p0 = d.tcp_pose()
        fake.control(f"emergency_stop {estop}")
        with pytest.raises(DriverError) as ei:
            d.move_l(_offset(p0, dx=0.01), 0.25, 1.0)
        assert ei.value.kind == "emergency_stop"
        assert d.status().emergency_stop
        assert not fake.commands("moveL")
    finally:
        d.close()


def test_refused_script_fails_connect_clearly(fake):
    fake.restart({"refuse_script": True})
    d = make_driver()
    t0 = time.monotonic()
    with pytest.raises(DriverError) as ei:
        d.connect()
    assert time.monotonic() - t0 < 15
    assert ei.value.kind == "script_stopped"
    assert "control script" in ei.value.message
    assert not d.connected
    assert any(e["what"] == "script_refused" for e in fake.events("state"))
    assert d.status().connected is False


def test_stream_that_never_starts_fails_connect_without_hanging(fake):
    fake.restart({"stall_after_s": 0})
    d = make_driver()
    t0 = time.monotonic()
    with pytest.raises(DriverError) as ei:
        d.connect()
    assert ei.value.kind == "timeout"
    assert time.monotonic() - t0 < 5


def test_stream_stall_during_move_raises_within_bounded_time(fake):
    fake.ensure_clean()
    fake.begin()
    d = make_driver(stall_timeout=0.3)
    d.connect()
    p0 = d.tcp_pose()
    fake.control("stall 0.4")
    t0 = time.monotonic()
    with pytest.raises(DriverError) as ei:
        d.move_l(_offset(p0, dx=0.3), 0.1, 1.0)          # would take 3 s
    elapsed = time.monotonic() - t0
    assert ei.value.kind in ("timeout", "connection_lost"), ei.value
    assert elapsed < 0.4 + 0.3 + 3.5, elapsed              # stall + detection + dashboard stop
    assert not d.connected
    assert d.status().connected is False
    with pytest.raises(DriverError) as ei:
        d.move_l(p0, 0.1, 1.0)
    assert ei.value.kind == "connection_lost"
    states = [e["what"] for e in fake.events("state")]
    assert "stream_stall" in states
    # best-effort safety stop through the dashboard: the program was stopped mid-move
    assert any(e["event"] == "state" and e["what"] == "script_stopped" and e.get("reason") == "dashboard stop"
               for e in fake.events())
    d.close()
    fake.restart()


def test_killed_controller_mid_path_is_connection_lost(fake):
    fake.ensure_clean()
    fake.begin()
    d = make_driver()
    d.connect()
    p0 = d.tcp_pose()
    poses = np.array([_offset(p0, dx=0.02 * i) for i in range(1, 11)])    # 0.2 m at 0.1 m/s: 2 s
    killer = threading.Timer(0.6, fake.kill)
    killer.start()
    t0 = time.monotonic()
    try:
        with pytest.raises(DriverError) as ei:
            d.move_path(poses, 0.1, 1.0, 0.005)
    finally:
        killer.cancel()
    assert ei.value.kind == "connection_lost", ei.value
    assert time.monotonic() - t0 < 0.6 + 4.0
    assert not d.connected
    assert not d.status().connected
    d.close()
    fake.proc.wait(5)
    fake.proc = None
    fake.start()


def test_dropped_connection_after_n_commands(fake):
    fake.restart({"drop_after_commands": 2})
    d = make_driver()
    d.connect()
    p0 = d.tcp_pose()
    d.move_l(_offset(p0, dx=0.01), 0.5, 2.0)
    d.set_digital_out(1, True)
    with pytest.raises(DriverError) as ei:
        d.move_l(p0, 0.5, 2.0)
    assert ei.value.kind == "connection_lost", ei.value
    assert any(e["what"] == "connections_dropped" for e in fake.events("state"))
    d.close()
    with pytest.raises(DriverError) as ei:          # the fake refuses new connections now
        make_driver().connect()
    assert ei.value.kind == "connection_lost"
    fake.restart()


def test_connect_with_no_controller_is_connection_lost(fake):
    fake.stop()
    try:
        t0 = time.monotonic()
        with pytest.raises(DriverError) as ei:
            make_driver().connect()
        assert ei.value.kind == "connection_lost"
        assert time.monotonic() - t0 < 2
    finally:
        fake.start()


def test_program_already_running_is_replaced(fake):
    fake.restart({"start_program_running": True})
    d = make_driver()
    d.connect()
    try:
        assert d.status().ok_to_move
        d.move_l(_offset(d.tcp_pose(), dz=0.01), 0.5, 2.0)
        assert fake.commands("stopScript"), "ur_rtde should have stopped the running program first"
    finally:
        d.close()


def test_stop_interrupts_a_move_from_another_thread(driver, fake):
    p0 = driver.tcp_pose()
    threading.Timer(0.3, driver.stop).start()
    with pytest.raises(DriverError) as ei:
        driver.move_l(_offset(p0, dx=0.2), 0.1, 1.0)
    assert ei.value.kind == "refused"
    assert fake.commands("stopL")
    lin, _ = pose_error(driver.tcp_pose(), p0)
    assert 0.005 < lin < 0.1


# ------------------------------------------------------------------------------ measurement

@pytest.mark.skipif(not os.environ.get("HOLLOWPRINT_UR_BENCH"), reason="set HOLLOWPRINT_UR_BENCH=1 to measure")
def test_benchmark_path_vs_servo(fake):  # pragma: no cover - measurement only
    faulthandler.dump_traceback_later(600, exit=True)      # replaces the per-test deadline
    fake.restart({"time_scale": 1000.0})
    d = make_driver(stall_timeout=2.0)
    d.connect()
    rows = []
    try:
        p0 = d.tcp_pose()
        for n in (10, 100, 1000, 10000):
            poses = np.array([_offset(p0, dx=0.05 * np.sin(i / 50.0), dy=1e-5 * i) for i in range(1, n + 1)])
            t0 = time.perf_counter()
            d.move_path(poses, 0.1, 1.0, 0.0)
            dt = time.perf_counter() - t0
            ups = [e for e in fake.events("script_upload")]
            rows.append(("moveL path", n, dt, dt / n, ups[-1]["size"]))
        for label, move in (("moveL per waypoint (driver)", lambda p: d.move_l(p, 0.25, 1.2)),
                            ("moveL per waypoint (raw ur_rtde, sync)", lambda p: d._c.moveL(p.tolist(), 0.25, 1.2))):
            t0 = time.perf_counter()
            for i in range(50):
                move(_offset(p0, dx=0.001 * (i % 2)))
            dt = time.perf_counter() - t0
            rows.append((label, 50, dt, dt / 50, ""))
        n_servo = int(os.environ.get("HOLLOWPRINT_UR_BENCH_SERVO", "2000"))
        poses = np.array([_offset(p0, dx=1e-5 * i) for i in range(n_servo)])
        stats = d.servo_path(poses)
        summary = fake.events("servo_summary")[-1]
        rows.append(("servoL paced", n_servo, stats["seconds"], stats["per_point_s"], summary))
        c = d._c
        t0 = time.perf_counter()
        for p in poses[:500]:
            c.servoL(p.tolist(), 0.5, 0.5, 0.002, 0.1, 300)
        dt = time.perf_counter() - t0
        d.servo_stop()
        time.sleep(0.05)
        rows.append(("servoL unpaced", 500, dt, dt / 500, fake.events("servo_summary")[-1]))
    finally:
        d.close()
        fake.restart()
    for r in rows:
        print(" | ".join(str(x) for x in r))


@pytest.mark.skipif(not os.environ.get("HOLLOWPRINT_UR_BENCH"), reason="set HOLLOWPRINT_UR_BENCH=1 to measure")
def test_benchmark_extruder_dwell(fake):  # pragma: no cover - measurement only
    """Real-time loops (time_scale 1, 20 loops of 40 waypoints over 40 mm at 20 mm/s): how long
    the feed is on while the nozzle stands still, at the loop's start and end, with the enable
    switched before the path is sent (the agent's old order) and from move_path's on_start."""
    from machine_agent.extruder import UrIoExtruder
    faulthandler.dump_traceback_later(600, exit=True)
    fake.restart()
    d = make_driver(stall_timeout=2.0)
    d.connect()
    ex = UrIoExtruder(d, 2, 0, 12.0)
    out = {}
    try:
        p0 = d.tcp_pose()
        for mode in ("before upload", "on_start", "on_start + on_end"):
            fake.begin()
            for i in range(20):
                sign = 1 if i % 2 == 0 else -1
                start = d.tcp_pose()
                poses = np.array([_offset(start, dx=sign * 0.001 * k) for k in range(1, 41)])
                ex.prepare(3.0, 1.0)
                if mode == "before upload":
                    ex.start(3.0, 1.0)
                    d.move_path(poses, 0.02, 1.0, 0.0005)
                    ex.stop()
                elif mode == "on_start":
                    d.move_path(poses, 0.02, 1.0, 0.0005, on_start=lambda: ex.start(3.0, 1.0))
                    ex.stop()
                else:
                    d.move_path(poses, 0.02, 1.0, 0.0005, on_start=lambda: ex.start(3.0, 1.0), on_end=ex.stop)
            ev = fake.events()
            ons = [e["t"] for e in ev if e["event"] == "command" and e["cmd"] == "setStandardDigitalOut" and e["value"]]
            offs = [e["t"] for e in ev if e["event"] == "command" and e["cmd"] == "setStandardDigitalOut"
                    and not e["value"]]
            done = [e for e in ev if e["event"] == "motion_done" and e["cmd"] == "movePath"]
            begin = np.array([e["t"] - e["duration"] for e in done])
            end = np.array([e["t"] for e in done])
            out[mode] = (np.array(ons) - begin, np.array(offs) - end)
        d.move_l(p0, 0.1, 1.0)
    finally:
        d.close()
        fake.restart()
    for mode, (lead, lag) in out.items():
        print(f"{mode}: enable - motion start ms: median {np.median(lead) * 1e3:.1f} "
              f"[{lead.min() * 1e3:.1f}, {lead.max() * 1e3:.1f}]; "
              f"disable - motion end ms: median {np.median(lag) * 1e3:.1f} [{lag.min() * 1e3:.1f}, {lag.max() * 1e3:.1f}]")
