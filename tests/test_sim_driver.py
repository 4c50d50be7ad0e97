"""Unit tests of machine_agent.driver: RobotStatus, DriverError, the helpers and SimDriver."""
from __future__ import annotations

import numpy as np
import pytest

from machine_agent.driver import (
    DRIVER_ERROR_KINDS,
    DriverError,
    RobotDriver,
    RobotStatus,
    SimDriver,
    clamp_blends,
    estimate_linear_duration,
    pose_error,
    quantize_like_ur_rtde,
)

P0 = np.array([-0.4869, -0.10915, 0.431859, 2.2214415, 2.2214415, 0.0])


def _p(dx=0.0, dy=0.0, dz=0.0):
    p = P0.copy()
    p[:3] += (dx, dy, dz)
    return p


@pytest.fixture
def sim():
    d = SimDriver()
    d.connect()
    return d


# ------------------------------------------------------------------------------ types

def test_robot_status_ok_to_move_and_reasons():
    ok = RobotStatus(True, 7, 1, 2, True, False, False)
    assert ok.ok_to_move and ok.blocking_reason() is None
    assert RobotStatus(True, 7, 2, 2, True, False, False).ok_to_move         # reduced mode moves
    cases = {
        RobotStatus(False, 7, 1, 2, True, False, False): "connection_lost",
        RobotStatus(True, 7, 3, 4, False, True, False): "protective_stop",
        RobotStatus(True, 3, 7, 1, False, False, True): "emergency_stop",
        RobotStatus(True, 7, 1, 1, False, False, False): "script_stopped",
        RobotStatus(True, 5, 1, 2, True, False, False): "refused",            # brakes not released
    }
    for st, kind in cases.items():
        assert not st.ok_to_move
        assert st.blocking_reason()[0] == kind
    assert not RobotStatus.disconnected().ok_to_move


def test_driver_error_kinds():
    e = DriverError("timeout", "no data")
    assert e.kind == "timeout" and e.message == "no data" and "timeout" in str(e)
    assert DRIVER_ERROR_KINDS == {"protective_stop", "emergency_stop", "connection_lost", "script_stopped",
                                  "refused", "timeout"}
    with pytest.raises(ValueError):
        DriverError("oops", "x")


def test_sim_driver_is_a_robot_driver():
    assert isinstance(SimDriver(), RobotDriver)
    with SimDriver() as d:
        assert d.status().ok_to_move
    assert not d.status().connected


# ------------------------------------------------------------------------------ helpers

def test_quantize_like_ur_rtde_is_six_significant_digits():
    v = np.array([0.123456789, -0.4867765, 2.221441469079183, 1.234567e-5, 0.0, -0.0, 3.0])
    np.testing.assert_array_equal(quantize_like_ur_rtde(v), [0.123457, -0.486777, 2.22144, 1.23457e-5, 0, 0, 3])
    twice = quantize_like_ur_rtde(quantize_like_ur_rtde(v))
    np.testing.assert_array_equal(twice, quantize_like_ur_rtde(v))           # idempotent


def test_clamp_blends_limits_to_half_segments_and_zeroes_the_last():
    poses = np.array([_p(dx=0.01), _p(dx=0.011), _p(dx=0.05)])
    np.testing.assert_allclose(clamp_blends(P0, poses, 0.004), [0.0005, 0.0005, 0.0])
    np.testing.assert_allclose(clamp_blends(P0, poses, 0.0001), [0.0001, 0.0001, 0.0])


def test_pose_error_and_duration_estimate():
    lin, ang = pose_error(_p(dx=0.3, dy=0.4), P0)
    assert lin == pytest.approx(0.5) and ang == pytest.approx(0.0, abs=1e-9)
    rot = P0.copy()
    rot[3:] = [0.0, 0.0, 0.5]
    _, ang = pose_error(np.r_[P0[:3], 0.0, 0.0, 0.2], rot)
    assert ang == pytest.approx(0.3)
    assert estimate_linear_duration(P0, _p(dx=0.1)[None], 0.1, 1.0) == pytest.approx(1.2)


# ------------------------------------------------------------------------------ exact motion

def test_moves_are_exact_and_recorded(sim):
    target = _p(dx=0.0123456789)
    sim.move_l(target, 0.25, 1.2)
    np.testing.assert_array_equal(sim.tcp_pose(), target)
    q = sim.joints() + 0.1
    sim.move_j(q, 1.0, 2.0)
    np.testing.assert_array_equal(sim.joints(), q)
    path = np.array([_p(dx=0.03 + 0.01 * i) for i in range(1, 6)])
    sent = sim.move_path(path, 0.2, 1.0, 0.002)
    np.testing.assert_array_equal(sent[:, :6], path)
    np.testing.assert_array_equal(sent[:, 8], [0.002] * 4 + [0.0])
    np.testing.assert_array_equal(sim.tcp_pose(), path[-1])
    sim.set_digital_out(4, True)
    sim.set_analog_out(1, 0.4)
    sim.stop()
    assert sim.digital_out[4] and sim.analog_out[1] == 0.4
    methods = [c["method"] for c in sim.calls]
    assert methods == ["connect", "move_l", "move_j", "move_path", "set_digital_out", "set_analog_out", "stop"]
    assert all(c["result"] == "ok" for c in sim.calls)
    assert sim.calls[1]["pose"] == target.tolist() and sim.calls[1]["speed"] == 0.25
    assert sim.calls[3]["waypoints"] == sent.tolist()
    assert sim.sim_time > 0


def test_move_path_on_start_is_called_once_unless_the_path_is_refused(sim):
    path = np.array([_p(dx=0.01 * i) for i in range(1, 4)])
    calls = []
    sim.move_path(path, 0.1, 1.0, 0.0, on_start=lambda: calls.append(sim.calls[-1]["method"]),
                  on_end=lambda: calls.append(sim.tcp_pose().tolist() == path[-1].tolist()))
    assert calls == ["move_path", True]
    calls.clear()
    sim.move_path(path, 0.1, 1.0, 0.0, on_start=lambda: calls.append(sim.calls[-1]["method"]))
    assert calls == ["move_path"]
    sim.trigger("protective_stop")
    with pytest.raises(DriverError):
        sim.move_path(path, 0.1, 1.0, 0.0, on_start=lambda: calls.append("late"))
    assert calls == ["move_path"], "on_start ran for a path the robot refused"


def test_a_failing_on_start_stops_the_robot_and_propagates(sim):
    start = sim.tcp_pose()

    def jam():
        raise RuntimeError("extruder jammed")
    with pytest.raises(RuntimeError, match="jammed"):
        sim.move_path(np.array([_p(dx=0.05)]), 0.1, 1.0, 0.0, on_start=jam)
    assert sim.calls[-1]["method"] == "stop"
    np.testing.assert_array_equal(sim.tcp_pose(), start)


def test_path_with_per_waypoint_speeds(sim):
    path = np.array([_p(dx=0.01 * i) for i in range(1, 4)])
    sent = sim.move_path(path, [0.1, 0.2, 0.05], 1.0, 0.0)
    np.testing.assert_array_equal(sent[:, 6], [0.1, 0.2, 0.05])
    assert sim.calls[-1]["speed"] == [0.1, 0.2, 0.05]
    with pytest.raises(ValueError):
        sim.move_path(path, [0.1, 0.2], 1.0, 0.0)
    with pytest.raises(ValueError):
        sim.move_path(path, [0.1, 0.0, 0.1], 1.0, 0.0)


def test_sim_path_precision_matches_ur_rtde(sim):
    sim.path_precision = 6
    path = np.array([_p(dx=0.0123456789)])
    sent = sim.move_path(path, 0.2, 1.0, 0.0)
    np.testing.assert_array_equal(sent[:, :6], quantize_like_ur_rtde(path))


def test_fk_callable_updates_the_tcp_on_joint_moves():
    d = SimDriver(fk=lambda q: np.r_[q[:3], 0.0, 0.0, 0.0])
    d.connect()
    d.move_j([0.1, 0.2, 0.3, 0, 0, 0], 1.0, 1.0)
    np.testing.assert_array_equal(d.tcp_pose(), [0.1, 0.2, 0.3, 0, 0, 0])


def test_servo_stream(sim):
    for i in range(5):
        sim.servo_l(_p(dx=0.001 * i))
    sim.servo_stop()
    np.testing.assert_array_equal(sim.tcp_pose(), _p(dx=0.004))
    assert sim.moves == 1                      # a servo stream counts as one move


def test_invalid_arguments_are_value_errors(sim):
    with pytest.raises(ValueError):
        sim.move_l([0, 0, 0], 0.1, 1.0)
    with pytest.raises(ValueError):
        sim.move_l(_p(), 0.0, 1.0)
    with pytest.raises(ValueError):
        sim.move_l(_p(), 5.0, 1.0)
    with pytest.raises(ValueError):
        sim.move_j([np.nan] * 6, 1.0, 1.0)
    with pytest.raises(ValueError):
        sim.move_path(np.zeros((0, 6)), 0.1, 1.0, 0.0)
    with pytest.raises(ValueError):
        sim.move_path([_p()], 0.1, 1.0, -0.1)
    with pytest.raises(ValueError):
        sim.set_digital_out(8, True)
    with pytest.raises(ValueError):
        sim.set_digital_out(True, True)
    with pytest.raises(ValueError):
        sim.set_analog_out(0, 1.01)
    assert [c["method"] for c in sim.calls] == ["connect"]        # nothing reached the "robot"


# ------------------------------------------------------------------------------ faults

@pytest.mark.parametrize("kind", ["protective_stop", "emergency_stop", "script_stopped", "timeout"])
def test_fault_after_n_moves(kind):
    arg = {"protective_stop": "protective_stop_after", "emergency_stop": "emergency_stop_after",
           "script_stopped": "script_stop_after", "timeout": "timeout_after"}[kind]
    d = SimDriver(**{arg: 2})
    d.connect()
    d.move_l(_p(dx=0.01), 0.1, 1.0)
    d.move_l(_p(), 0.1, 1.0)
    with pytest.raises(DriverError) as ei:
        d.move_l(_p(dx=0.1), 0.1, 1.0)
    assert ei.value.kind == kind
    np.testing.assert_allclose(d.tcp_pose(), _p(dx=0.05))        # stopped half-way
    assert d.calls[-1]["result"] == kind
    if kind == "timeout":
        d.move_l(_p(), 0.1, 1.0)                                  # a timeout leaves the robot usable
        return
    with pytest.raises(DriverError) as ei:
        d.move_l(_p(), 0.1, 1.0)
    assert ei.value.kind == kind
    assert not d.status().ok_to_move


def test_protective_stop_status_and_unlock():
    d = SimDriver(protective_stop_after=0)
    d.connect()
    with pytest.raises(DriverError):
        d.move_j(np.zeros(6), 1.0, 1.0)
    st = d.status()
    assert st.protective_stop and st.safety_mode == 3 and not st.program_running
    d.set_digital_out(0, True)                  # IO still works in a protective stop
    d.unlock()
    d.move_j(np.zeros(6), 1.0, 1.0)
    np.testing.assert_array_equal(d.joints(), np.zeros(6))


def test_interrupted_path_stops_at_a_reached_waypoint():
    d = SimDriver(protective_stop_after=0)
    d.connect()
    path = np.array([_p(dx=0.01 * i) for i in range(1, 11)])
    with pytest.raises(DriverError):
        d.move_path(path, 0.1, 1.0, 0.0)
    np.testing.assert_array_equal(d.tcp_pose(), path[4])
    assert d.calls[-1]["reached"] == 4


def test_connection_loss_after_n_commands_and_reconnect():
    d = SimDriver(connection_loss_after=2)
    d.connect()
    d.move_l(_p(dx=0.01), 0.1, 1.0)
    d.set_digital_out(1, True)
    with pytest.raises(DriverError) as ei:
        d.set_digital_out(1, False)
    assert ei.value.kind == "connection_lost"
    assert not d.status().connected
    with pytest.raises(DriverError) as ei:
        d.tcp_pose()
    assert ei.value.kind == "connection_lost"
    d.connect()
    d.connection_loss_after = None
    d.move_l(_p(), 0.1, 1.0)
    assert [c["result"] for c in d.calls if c["method"] == "set_digital_out"] == ["ok", "connection_lost"]


def test_fail_connect_and_trigger():
    d = SimDriver(fail_connect="script_stopped")
    with pytest.raises(DriverError) as ei:
        d.connect()
    assert ei.value.kind == "script_stopped"
    d = SimDriver()
    d.connect()
    d.trigger("emergency_stop")
    with pytest.raises(DriverError) as ei:
        d.move_l(_p(), 0.1, 1.0)
    assert ei.value.kind == "emergency_stop"
    with pytest.raises(DriverError) as ei:
        d.connect()                              # an e-stop survives reconnecting
    assert ei.value.kind == "emergency_stop"
    d = SimDriver()
    d.connect()
    d.trigger("script_stopped")
    with pytest.raises(DriverError) as ei:
        d.move_l(_p(), 0.1, 1.0)
    assert ei.value.kind == "script_stopped"
    d.connect()                                  # re-uploads the program
    d.move_l(_p(), 0.1, 1.0)
    with pytest.raises(ValueError):
        SimDriver(fail_connect="nope")
