"""The agent refuses, before any motion, programs it cannot execute safely."""
from __future__ import annotations

import json

import numpy as np
import pytest
from service_util import tiny_column

from machine_agent.program import ProgramRejected, load_program
from machine_agent.verify import Refused, verify_program
from planner.machine_config import Ur5Calibration
from planner.params import PlanParams
from planner.pipeline import plan_file


@pytest.fixture(scope="module")
def plan(tmp_path_factory):
    d = tmp_path_factory.mktemp("agentplan")
    res = plan_file(tiny_column(d / "t.stl"), d / "out", PlanParams(skeleton_samples=300))
    return res.files["ur5_program"]


def _rewrite(src, dst, fn):
    doc = json.loads(src.read_text())
    fn(doc)
    dst.write_text(json.dumps(doc))
    return dst


def test_a_good_program_passes(plan):
    p = load_program(plan)
    cal = Ur5Calibration()
    q = verify_program(p, cal, np.array(cal.q_start), 0.25)
    assert q.shape == (len(p), 6) and np.all(np.isfinite(q))
    assert np.all(np.diff(p.layer) >= 0) and p.layer_slice(int(p.layers[-1])).stop == len(p)


@pytest.mark.parametrize("edit,match", [
    (lambda d: d.__setitem__("schema", "hollowprint.ur5_program/2"), "version"),
    (lambda d: d.__setitem__("schema", "someone.else/1"), "unknown program schema"),
    (lambda d: d.__setitem__("frame", "plate"), "base frame"),
    (lambda d: d["waypoints"]["tcp"].pop(), "disagree in length"),
    (lambda d: d["waypoints"]["speed"].__setitem__(3, -1.0), "positive"),
    (lambda d: d["waypoints"]["layer"].__setitem__(5, 0) or d["waypoints"]["layer"].__setitem__(4, 3), "ascending"),
    (lambda d: d["waypoints"]["kind"].__setitem__(0, 99), "unknown move kinds"),
])
def test_malformed_programs_are_rejected(plan, tmp_path, edit, match):
    bad = _rewrite(plan, tmp_path / "bad.json", edit)
    with pytest.raises(ProgramRejected, match=match):
        load_program(bad)


def test_junk_is_rejected(tmp_path):
    (tmp_path / "j.json").write_bytes(b"\x00garbage{")
    with pytest.raises(ProgramRejected):
        load_program(tmp_path / "j.json")


def test_unreachable_waypoint_is_refused(plan, tmp_path):
    def far(d):
        d["waypoints"]["tcp"][10][0] = 5000.0          # 5 m away: out of the UR5's reach
    p = load_program(_rewrite(plan, tmp_path / "far.json", far))
    cal = Ur5Calibration()
    with pytest.raises(Refused) as e:
        verify_program(p, cal, np.array(cal.q_start), 0.25)
    assert e.value.code == "unreachable" and "waypoint 10" in e.value.message


def test_other_calibration_or_speed_is_refused(plan):
    p = load_program(plan)
    cal = Ur5Calibration(tool_offset=(0.0, 0.0, 150.0, 0.0, 0.0, 0.0))
    with pytest.raises(Refused) as e:
        verify_program(p, cal, np.array(cal.q_start), 0.25)
    assert e.value.code == "calibration_mismatch"
    cal = Ur5Calibration()
    with pytest.raises(Refused) as e:
        verify_program(p, cal, np.array(cal.q_start), 0.001)
    assert e.value.code == "speed_limit"


def _joints_at(p, cal, i):
    from machine_agent.verify import check_reach
    return check_reach(p, cal, np.array(cal.q_start), 0)[i]


def test_the_approach_from_the_start_pose_and_after_a_fault_is_accepted(plan):
    from machine_agent.verify import check_approach, check_reach, plan_lift
    p = load_program(plan)
    cal = Ur5Calibration()
    q = check_reach(p, cal, np.array(cal.q_start), 0)
    assert check_approach(p, cal, np.array(cal.q_start), q[0], 0) > 1.0          # a fresh start
    k = int(p.layers[len(p.layers) // 2])
    i = int(np.flatnonzero((p.layer == k) & (p.kind == 0))[3])                    # stopped mid-layer k
    _pose, q_lift = plan_lift(cal, q[i], 20.0)
    q_k = check_reach(p, cal, q_lift, k)
    assert check_approach(p, cal, q_lift, q_k[0], k) > 1.0                        # resume at layer k


def test_an_approach_through_the_printed_part_is_refused_before_motion(plan):
    """The nozzle rests at layer 0 (jogged there, say) and the job resumes at its last layer:
    without a retract, the joint move would start inside the part printed so far."""
    from machine_agent.verify import check_approach, check_reach, printed_top_plane
    p = load_program(plan)
    cal = Ur5Calibration()
    last = int(p.layers[-1])
    i0 = int(np.flatnonzero((p.layer == 0) & (p.kind == 0))[0])
    q0 = _joints_at(p, cal, i0)
    q_last = check_reach(p, cal, q0, last)
    n, d = printed_top_plane(p, cal, last)
    assert p.tcp[i0, :3] @ n < d - 1.0                                            # layer 0 lies below it
    with pytest.raises(Refused, match="jog the robot above the part") as ei:
        check_approach(p, cal, q0, q_last[0], last)
    assert ei.value.code == "unsafe_approach"
