"""Issue 19: the whole UR5 in its cell — capsules, obstacles, swept motions, branch choice."""
from __future__ import annotations

import json

import numpy as np
import pytest
from arm_oracle import cell_clearance
from service_util import tiny_column

from machine_agent.program import load_program
from machine_agent.verify import Refused, check_approach, check_reach, plan_lift, verify_program
from planner import ur5
from planner.arm import Box, Cell, _segment_distance, _segment_sdf, sweep
from planner.arm_path import plan_joint_path
from planner.machine_config import MachineConfig, Ur5Calibration
from planner.params import PlanParams
from planner.pipeline import plan_file
from planner.ur5_program import PreflightFailed

RNG = np.random.default_rng(19)


# --- primitives against brute force ----------------------------------------------------------------

def _dense(a, b, m=4001):
    t = np.linspace(0.0, 1.0, m)
    return a[..., None, :] + t[:, None] * (b - a)[..., None, :]


def test_segment_distance_matches_dense_sampling():
    P0, P1, Q0, Q1 = (RNG.normal(scale=100.0, size=(300, 3)) for _ in range(4))
    Q1[:20] = Q0[:20] + 1e-9                                     # degenerate segments too
    d = _segment_distance(P0, P1, Q0, Q1)
    P, Q = _dense(P0, P1, 801), _dense(Q0, Q1, 801)
    brute = np.array([np.min(np.linalg.norm(P[i][:, None] - Q[i][None], axis=-1)) for i in range(len(P0))])
    assert np.all(d <= brute + 1e-9)
    assert np.allclose(d, brute, atol=0.6)                       # 801 samples of ~300 mm


def test_segment_box_distance_is_exact_where_it_matters():
    box = Box("b", np.array([10.0, -20.0, 30.0]), ur5.rotvec_to_matrix(np.array([0.3, -0.2, 0.5])),
              np.array([40.0, 25.0, 60.0]))
    A = RNG.normal(scale=150.0, size=(64, 3, 3))
    B = A + RNG.normal(scale=120.0, size=(64, 3, 3))
    r = np.array([20.0, 40.0, 5.0])
    d = _segment_sdf(A, B, box, r, 10.0)
    brute = box.sdf(_dense(A, B)).min(axis=-1)
    assert np.all(d <= brute + 1e-6)                            # never above the truth
    close = brute - r[None] < 10.0 + 1.0
    assert np.allclose(d[close], brute[close], atol=0.05)        # exact wherever a link may fail
    for j in range(3):                                           # and at each link's minimum (REPORT_TOL)
        assert brute[:, j].min() - 0.5 - 0.05 <= d[:, j].min() <= brute[:, j].min() + 1e-6


def test_a_hull_obstacle_is_a_conservative_box():
    """The convex hull of a box's corners: exact inside and on the faces, never above the box's
    distance outside (a lower bound near edges), and it refuses like the box."""
    from planner.arm import Hull
    R = ur5.rotvec_to_matrix(np.array([0.2, 0.4, -0.1]))
    box = Box("b", np.array([300.0, -200.0, 150.0]), R, np.array([40.0, 30.0, 150.0]))
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * box.half
    hull = Hull.of_points("h", box.centre + corners @ R.T)
    p = box.centre + RNG.normal(scale=120.0, size=(5000, 3))
    db, dh = box.sdf(p), hull.sdf(p)
    assert np.all(dh <= db + 1e-9)
    assert np.allclose(dh[db < 0], db[db < 0], atol=1e-9)
    cal = Ur5Calibration.model_validate({"cell": {"obstacles": [
        {"name": "fixture", "vertices": (box.centre + corners @ R.T).tolist()}]}})
    assert [s.name for s in Cell.from_calibration(cal).solids] == ["plate", "fixture"]
    with pytest.raises(ValueError):
        flat = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]
        Ur5Calibration.model_validate({"cell": {"obstacles": [{"name": "flat", "vertices": flat}]}})


def test_sweep_samples_joint_moves_and_keeps_the_waypoints():
    q = np.array([[0, 0, 0, 0, 0, 0], [0.01, 0, 0, 0, 0, 0], [0.5, 0, -0.2, 0, 0, 0]], float)
    Q, idx = sweep(q, q_before=np.full(6, -0.2))
    assert np.array_equal(Q[idx == 2][-1], q[2]) and np.array_equal(Q[idx == 0][-1], q[0])
    assert np.abs(np.diff(np.vstack([np.full((1, 6), -0.2), Q]), axis=0)).max() <= 0.05 + 1e-12
    assert np.all(np.diff(idx) >= 0)


# --- the cell ----------------------------------------------------------------------------------------

def _line_path(cal: Ur5Calibration, n: int = 200) -> np.ndarray:
    """Flange poses along a 300 mm line 150 mm below the start pose, nozzle down."""
    T = np.repeat(ur5.fk(np.asarray(cal.q_start))[None], n, axis=0)
    T[:, 0, 3] += np.linspace(-150.0, 150.0, n)
    T[:, 2, 3] -= 150.0
    return T


def test_elbow_down_configurations_hit_the_table():
    """The 2026-12-16 programs' branch (elbow below the base plane) fails the cell check, and the
    independent oracle agrees."""
    cal = Ur5Calibration()
    T = _line_path(cal)
    sols, valid = ur5.ik(T[100])
    cell = Cell.from_calibration(cal)
    calj = json.loads(cal.model_dump_json())
    for k in range(8):
        if not valid[k]:
            continue
        F = ur5.fk_all(sols[k])
        ours = bool(cell.clearance_of(sols[k][None]).ok[0])
        oracle = min(v[0] for v in cell_clearance(sols[k][None], calj).values()) >= calj["link_clearance"] - 1e-6
        assert ours == oracle, f"branch {k}"
        if F[2, 2, 3] < 0:                                       # the elbow under the table
            assert not ours


def test_clearance_is_the_same_whatever_the_self_pair_block(monkeypatch):
    """A chunk's self-pair distances are computed PAIR_ROWS rows at a time (its largest
    temporaries): distances and what they are to, bit for bit those of one block."""
    from planner import arm
    cal = Ur5Calibration()
    T = _line_path(cal)
    sols, valid = ur5.ik(T[100])
    rng = np.random.default_rng(2)
    q = sols[np.flatnonzero(valid)][:, None, :] + rng.normal(scale=0.3, size=(1, 700, 6))
    q = q.reshape(-1, 6)
    cell = Cell.from_calibration(cal)
    monkeypatch.setattr(arm, "PAIR_ROWS", 10 ** 9)
    one = cell.clearance_of(q)
    monkeypatch.setattr(arm, "PAIR_ROWS", 97)
    many = cell.clearance_of(q)
    assert np.array_equal(one.distance, many.distance) and np.array_equal(one.what, many.what)
    assert (~one.ok).any() and one.ok.any()


def test_an_obstacle_on_the_path_drops_the_branch_or_refuses_naming_it():
    cal = Ur5Calibration.model_validate({"cell": {"obstacles": [
        {"name": "camera", "center": [150, -120, 483], "size": [40, 40, 40]}]}})
    T = _line_path(cal)
    plain = plan_joint_path(T, cal.q_start, Ur5Calibration(), Cell.from_calibration(Ur5Calibration()), np.zeros(len(T), int))
    assert plain.ok
    res = plan_joint_path(T, cal.q_start, cal, Cell.from_calibration(cal), np.zeros(len(T), int))
    assert res.dropped and res.dropped[0]["what"] == "camera"
    if res.ok:                                                   # another branch clears: the oracle agrees
        assert min(v[0] for v in cell_clearance(res.q, json.loads(cal.model_dump_json())).values()) >= 10.0 - 0.5
    else:
        assert res.reason == "arm_collision" and res.what == "camera" and res.link
        assert "camera" in res.message and f"waypoint {res.waypoint}" in res.message


def test_a_link_that_moves_with_the_flange_is_refused_without_trying_other_branches():
    """An obstacle where the tool passes: at that pose of the path the tool (fixed to the flange)
    is in the same place in every IK branch, so the path is refused at once, saying so; the
    independent oracle agrees that the tool is within the clearance in every valid branch there."""
    cal0 = Ur5Calibration()
    T = _line_path(cal0)
    cell0 = Cell.from_calibration(cal0)
    tool = cell0.names.index("tool")
    assert cell0.flange_rigid[tool] and not cell0.flange_rigid[cell0.names.index("forearm")]
    # a box round the middle of the tool's capsule at waypoint 120
    sols, valid = ur5.ik(T[120])
    seg = cell0.segments(sols[np.flatnonzero(valid)[0]][None])[0, tool]
    centre = 0.5 * (seg[0] + seg[1])
    cal = Ur5Calibration.model_validate({"cell": {"obstacles": [
        {"name": "probe", "center": centre.tolist(), "size": [8, 8, 8]}]}})
    res = plan_joint_path(T, cal.q_start, cal, Cell.from_calibration(cal), np.zeros(len(T), int))
    assert not res.ok and res.reason == "arm_collision" and res.what == "probe"
    assert res.link.startswith("tool") or res.link == "wrist 3"
    assert "moves with the flange" in res.message and len(res.dropped) == 1
    # the oracle: every valid branch at the refused pose brings the tool within the clearance
    calj = json.loads(cal.model_dump_json())
    sols, valid = ur5.ik(T[res.waypoint])
    per_branch = [cell_clearance(sols[k][None], calj) for k in np.flatnonzero(valid)]
    assert len(per_branch) > 1
    assert all(min(v[0] for name, v in c.items() if name.startswith("tool") or name == "wrist 3")
               < calj["link_clearance"] for c in per_branch)


def test_a_start_pose_inside_an_obstacle_is_refused_first():
    q = np.asarray(Ur5Calibration().q_start)
    elbow = ur5.fk_all(q)[2, :3, 3]
    cal = Ur5Calibration.model_validate({"cell": {"obstacles": [
        {"name": "lamp", "center": elbow.tolist(), "size": [50, 50, 50]}]}})
    res = plan_joint_path(_line_path(cal), cal.q_start, cal, Cell.from_calibration(cal), np.zeros(200, int))
    assert not res.ok and "start configuration" in res.message and "lamp" in res.message


def test_a_part_near_the_edge_of_reach_is_refused_with_the_reason():
    cal = Ur5Calibration.model_validate({"plate_pose": [0.0, -790.0, 0.0, 0.0, 0.0, 0.0]})
    T = _line_path(Ur5Calibration())
    T[:, 1, 3] -= 420.0
    T[:, 2, 3] -= 200.0
    res = plan_joint_path(T, cal.q_start, cal, Cell.from_calibration(cal), np.zeros(len(T), int))
    assert not res.ok and res.reason in {"unreachable", "arm_collision", "joint_jump", "wrist_singularity",
                                         "elbow_singularity"}
    assert f"waypoint {res.waypoint}" in res.message


# --- a plan in a cell with an obstacle ---------------------------------------------------------------

@pytest.fixture(scope="module")
def small_plan(tmp_path_factory):
    d = tmp_path_factory.mktemp("armplan")
    mesh = tiny_column(d / "t.stl")
    return d, mesh


def test_a_plan_in_a_cell_with_an_obstacle_beside_the_plate(small_plan, tmp_path):
    """A box standing on the table beside the plate, where the forearm passes: the plan is
    refused naming the box, the link, the layer and the waypoint; moved away, the plan passes and
    the report names each link's nearest clearance."""
    d, mesh = small_plan
    q = np.asarray(Ur5Calibration().q_start)
    F = ur5.fk_all(q)
    forearm = 0.5 * (F[2, :3, 3] + F[3, :3, 3])
    top = forearm[2] - 46.0 - 30.0                     # 30 mm under the forearm at the start pose
    machine = {"ur5": {"cell": {"obstacles": [{"name": "fixture", "center": [forearm[0], forearm[1], top / 2],
                                                "size": [60, 60, top]}]}}}
    (tmp_path / "m.json").write_text(json.dumps(machine))
    with pytest.raises(PreflightFailed) as exc:
        plan_file(mesh, tmp_path / "out", PlanParams(skeleton_samples=300),
                  machine=MachineConfig.from_file(tmp_path / "m.json"))
    e = exc.value
    assert e.details["reason"] == "arm_collision" and e.details["obstacle"] == "fixture"
    assert e.details["link"] in e.message and "fixture" in e.message and "layer" in e.message
    machine["ur5"]["cell"]["obstacles"][0]["center"] = [500.0, 300.0, 200.0]
    (tmp_path / "m.json").write_text(json.dumps(machine))
    res = plan_file(mesh, tmp_path / "ok", PlanParams(skeleton_samples=300),
                    machine=MachineConfig.from_file(tmp_path / "m.json"))
    arm = json.loads(res.files["report"].read_text())["programs"]["ur5"]["arm"]
    assert "fixture" in arm["obstacles"] and set(arm["links"]) >= {"upper arm", "forearm", "wrist 3", "tool"}
    assert all(v["clearance_mm"] >= 10.0 - 1e-6 for v in arm["links"].values())


# --- the agent ---------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def program(tmp_path_factory):
    d = tmp_path_factory.mktemp("armagent")
    res = plan_file(tiny_column(d / "t.stl"), d / "out", PlanParams(skeleton_samples=300))
    return res.files["ur5_program"]


def _elbow_down(q: np.ndarray, tcp: np.ndarray, cal: Ur5Calibration) -> np.ndarray:
    """The same TCP poses on an IK branch whose elbow lies below the base plane."""
    T = ur5.flange_from_tcp(ur5.pose_to_matrix(tcp), ur5.pose_to_matrix(np.asarray(cal.tool_offset, float)))
    sols, valid = ur5.ik(T)
    elbow_z = np.where(valid, ur5.fk_all(np.nan_to_num(sols))[..., 2, 2, 3], np.inf)
    k = int(np.argmin(elbow_z[0]))
    assert elbow_z[0, k] < 0
    return ur5.wrap_to_pi(sols[:, k])


def test_the_agent_refuses_a_tampered_elbow_down_program(program, tmp_path):
    cal = Ur5Calibration()
    doc = json.loads(program.read_text())
    tcp = np.asarray(doc["waypoints"]["tcp"], float)
    doc["waypoints"]["q"] = _elbow_down(np.asarray(doc["waypoints"]["q"]), tcp, cal).round(6).tolist()
    (tmp_path / "bad.json").write_text(json.dumps(doc))
    p = load_program(tmp_path / "bad.json")
    with pytest.raises(Refused) as exc:
        verify_program(p, cal, np.array(cal.q_start), 0.25)
    assert exc.value.code == "arm_collision"
    assert "waypoint 0" in exc.value.message and "table" in exc.value.message
    assert "nothing has moved" in exc.value.message


def test_the_agent_refuses_to_start_from_an_elbow_down_pose(program):
    """Standing elbow-down (an operator left it so), the robot's own chain drops that branch, and
    the first motions — the retract, then the joint move up to the plan's branch — are swept for
    the whole arm: refused before any motion, naming the link and the table."""
    cal = Ur5Calibration()
    p = load_program(program)
    q_down = _elbow_down(p.q, p.tcp, cal)[0]
    with pytest.raises(Refused) as exc:                    # the agent's _prepare, step by step
        q = verify_program(p, cal, q_down, 0.25)
        lifted = plan_lift(cal, q_down, 20.0)
        check_approach(p, cal, q_down if lifted is None else lifted[1], q[0], 0)
    assert exc.value.code == "arm_collision"
    assert "table" in exc.value.message


def test_the_agent_refuses_an_approach_through_an_obstacle(program):
    """The joint move from the lifted pose to the first waypoint is swept for the whole arm."""
    cal0 = Ur5Calibration()
    p = load_program(program)
    q = check_reach(p, cal0, np.array(cal0.q_start), 0)
    far = np.array(cal0.q_start) + np.array([1.2, 0.0, 0.0, 0.0, 0.0, 0.0])   # swung 69° about the base
    mid = ur5.fk_all(0.5 * (far + q[0]))[3, :3, 3]
    cal = Ur5Calibration.model_validate({"cell": {"obstacles": [
        {"name": "light curtain post", "center": mid.tolist(), "size": [30, 30, 30]}]}})
    with pytest.raises(Refused) as exc:
        check_approach(p, cal, far, q[0], 0)
    assert exc.value.code == "arm_collision" and "light curtain post" in exc.value.message


def test_densify_keeps_the_waypoints_and_bounds_the_steps():
    from scipy.spatial.transform import Rotation

    from planner.arm_path import DENSE_DEG, DENSE_MM, densify
    T = _line_path(Ur5Calibration(), n=3)                       # two 150 mm moves
    T[2, :3, :3] = T[2, :3, :3] @ Rotation.from_euler("x", 9.0, degrees=True).as_matrix()
    dense, owner, at = densify(T)
    assert np.array_equal(dense[at], T) and np.array_equal(owner[at], np.arange(3))
    assert np.all(np.diff(owner) >= 0) and owner[0] == 0
    step = np.linalg.norm(np.diff(dense[:, :3, 3], axis=0), axis=1)
    assert step.max() <= DENSE_MM + 1e-9 and len(dense) >= 3 + 2 * (150 / DENSE_MM - 1)
    R = Rotation.from_matrix(dense[:, :3, :3])
    assert np.degrees((R[:-1].inv() * R[1:]).magnitude()).max() <= DENSE_DEG + 1e-9
    assert len(densify(T[:1])[0]) == 1


def test_a_dense_path_built_slice_by_slice_is_the_whole_path_bit_for_bit():
    """The IK reads the dense path in chunks (DensePath builds each on indexing, the whole is never
    held): any slice, index or chunking gives exactly the poses of the whole."""
    from scipy.spatial.transform import Rotation

    from planner.arm_path import DensePath
    T = _line_path(Ur5Calibration(), n=7)
    T[3:, :3, :3] = T[3:, :3, :3] @ Rotation.from_euler("y", 7.0, degrees=True).as_matrix()
    d = DensePath(T)
    whole = d[:]
    assert d.dense and len(whole) == len(d) > 7
    assert np.array_equal(np.concatenate([d[a:a + 13] for a in range(0, len(d), 13)]), whole)
    assert all(np.array_equal(d[j], whole[j]) for j in (0, 1, len(d) // 2, len(d) - 1))
    assert np.array_equal(whole[d.at], T)
    assert not DensePath(T[[0]]).dense and np.array_equal(DensePath(T[[0]])[:], T[[0]])


def test_a_long_straight_move_is_not_a_joint_jump():
    """branches_70 (2026-12-18) was refused at layer 0 for a 'joint jump' between the two ends of a
    long print move: the joints did change by more than max_joint_step, but continuously along
    the straight line the robot moves on. The path is now solved through the line's poses; the
    step reported for the far waypoint is the largest one on the way to it."""
    cal = Ur5Calibration()
    P = ur5.pose_to_matrix(np.asarray(cal.plate_pose, float))
    C = np.tile(np.eye(4), (2, 1, 1))
    C[:, :3, :3] = np.diag([1.0, -1.0, -1.0])
    C[:, :3, 3] = [[-100.0, -100.0, 0.3], [100.0, 100.0, 0.3]]
    T = ur5.flange_from_tcp(P @ C, ur5.pose_to_matrix(np.asarray(cal.tool_offset, float)))
    q = np.array([ur5.ik(t)[0][np.argmin(np.linalg.norm(ur5.wrap_to_pi(ur5.ik(t)[0] - cal.q_start), axis=1))]
                  for t in T])
    assert np.abs(ur5.wrap_to_pi(q[1] - q[0])).max() > cal.max_joint_step     # the old check's jump
    res = plan_joint_path(T, cal.q_start, cal, Cell.from_calibration(cal), np.zeros(2, int))
    assert res.ok, res.message
    assert res.q.shape == (2, 6) and 0 < res.joint_step[1] <= 0.05
    assert np.allclose(ur5.fk(res.q[1]), T[1], atol=1e-6)


def test_clearance_in_threads_is_the_sequential_one_bit_for_bit(monkeypatch):
    """``hollowprint plan -j N`` checks the arm's clearance chunk by chunk in N threads: the
    distances, what is nearest and where a stopping check stops are those of one thread."""
    from planner import arm, parallel
    from planner.arm import Printed
    monkeypatch.setattr(arm, "CHUNK", 400)
    cal = Ur5Calibration.model_validate({"cell": {"obstacles": [
        {"name": "camera", "center": [150, -120, 483], "size": [40, 40, 40]}]}})
    cell = Cell.from_calibration(cal)
    q = np.asarray(cal.q_start) + RNG.normal(0.0, 0.35, (3000, 6))
    layer = np.repeat(np.arange(30), 100)
    tcp = ur5.fk(q[::10])                                       # beads along some of the poses
    printed = Printed.from_tcp(tcp, np.ones(len(tcp), int), layer[::10], 1)
    one = cell.clearance_of(q, layer, printed)
    stop_one = cell.clearance_of(q, layer, printed, stop_at_failure=True)
    assert (~one.ok).any() and one.ok.any()                      # both outcomes occur
    with parallel.threads(3):
        many = cell.clearance_of(q, layer, printed)
        stop_many = cell.clearance_of(q, layer, printed, stop_at_failure=True)
    assert np.array_equal(one.distance, many.distance) and np.array_equal(one.what, many.what)
    assert len(stop_one.distance) < len(q)
    assert np.array_equal(stop_one.distance, stop_many.distance) and np.array_equal(stop_one.what, stop_many.what)


def test_thread_map_keeps_order_and_stops_early():
    from planner import parallel
    seen = []

    def f(x):
        seen.append(x)
        return x * x
    with parallel.threads(2):
        assert list(parallel.thread_map(f, range(50))) == [x * x for x in range(50)]
        g = parallel.thread_map(f, range(10_000))
        assert next(g) == 0 and next(g) == 1
        g.close()
    assert len(seen) <= 50 + 2 + 2 * 2                           # no more than the window ran
    assert list(parallel.thread_map(f, [])) == []
