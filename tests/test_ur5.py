"""UR5 kinematics: FK against published values, IK round trips, chain and preflight."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from planner import ur5

# UR5 CB3 DH table (m, rad), written out again so the reference FK is independent of ur5.py
A = [0.0, -0.425, -0.39225, 0.0, 0.0, 0.0]
D = [0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823]
ALPHA = [np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0]
POS_TOL_MM = 0.01
ROT_TOL = 1e-6


def ref_frames(q) -> np.ndarray:
    """Reference FK: (n, 7, 4, 4) DH frame poses (mm), plain matrix products per joint."""
    q = np.atleast_2d(np.asarray(q, dtype=float))
    frames = np.zeros((len(q), 7, 4, 4))
    for n, qn in enumerate(q):
        T = np.eye(4)
        frames[n, 0] = T
        for i in range(6):
            ct, st, ca, sa = np.cos(qn[i]), np.sin(qn[i]), np.cos(ALPHA[i]), np.sin(ALPHA[i])
            rz = np.array([[ct, -st, 0, 0], [st, ct, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
            tz = np.eye(4)
            tz[2, 3] = D[i]
            tx = np.eye(4)
            tx[0, 3] = A[i]
            rx = np.array([[1, 0, 0, 0], [0, ca, -sa, 0], [0, sa, ca, 0], [0, 0, 0, 1]])
            T = T @ rz @ tz @ tx @ rx
            frames[n, i + 1] = T
    frames[..., :3, 3] *= 1000.0
    return frames


def ref_fk(q) -> np.ndarray:
    return ref_frames(q)[:, 6]


def pose_errors(Ta, Tb):
    """(position error mm, max rotation-entry error) between pose arrays."""
    return (np.linalg.norm(Ta[..., :3, 3] - Tb[..., :3, 3], axis=-1),
            np.abs(Ta[..., :3, :3] - Tb[..., :3, :3]).max(axis=(-1, -2)))


def down_pose(x, y, z, spin=0.0):
    """Flange pose (mm) at (x, y, z) with its z axis pointing down, spun about it by `spin`."""
    T = np.eye(4)
    T[:3, :3] = Rotation.from_euler("xz", [np.pi, spin]).as_matrix()
    T[:3, 3] = (x, y, z)
    return T


# ------------------------------------------------------------------------ forward kinematics

def test_fk_zero_matches_published_flange_position():
    T = ur5.fk(np.zeros(6))
    assert T.shape == (4, 4)
    np.testing.assert_allclose(T[:3, 3], [-817.25, -191.45, -5.491], atol=1e-9)
    np.testing.assert_allclose(T[:3, :3], [[1, 0, 0], [0, 0, -1], [0, 1, 0]], atol=1e-12)
    np.testing.assert_allclose(T, ref_fk(np.zeros(6))[0], atol=1e-9)


def test_fk_upright_configuration_by_hand():
    # q2 = q4 = -pi/2: upper arm and forearm straight up, wrist-2 axis vertical; by hand the
    # flange sits at y = -(d4 + d6), z = d1 + |a2| + |a3| + d5 with its z axis along -y
    q = np.array([0.0, -np.pi / 2, 0.0, -np.pi / 2, 0.0, 0.0])
    T = ur5.fk(q)
    np.testing.assert_allclose(T[:3, 3], [0.0, -191.45, 89.159 + 817.25 + 94.65], atol=1e-9)
    np.testing.assert_allclose(T[:3, 2], [0.0, -1.0, 0.0], atol=1e-12)
    # joint 1 turns the whole arm about the base z axis
    T1 = ur5.fk(q + [np.pi / 2, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(T1[:3, 3], [191.45, 0.0, 1001.059], atol=1e-9)


def test_fk_matches_reference_and_shapes():
    q = np.random.default_rng(1).uniform(-2 * np.pi, 2 * np.pi, (50, 6))
    T = ur5.fk(q)
    assert T.shape == (50, 4, 4)
    np.testing.assert_allclose(T, ref_fk(q), atol=1e-9)
    np.testing.assert_allclose(ur5.fk_all(q), ref_frames(q), atol=1e-9)
    with pytest.raises(ValueError):
        ur5.fk(np.zeros(5))
    with pytest.raises(ValueError):
        ur5.fk([np.nan] * 6)


# ------------------------------------------------------------------------ inverse kinematics

def test_ik_of_fk_reproduces_random_configurations():
    rng = np.random.default_rng(12345)
    q = rng.uniform(-np.pi, np.pi, (2500, 6))
    T = ur5.fk(q)
    sols, valid = ur5.ik(T)
    assert sols.shape == (2500, 8, 6) and valid.shape == (2500, 8)
    assert valid.any(axis=1).all()
    assert np.all(np.isnan(sols[~valid])) and np.all(np.isfinite(sols[valid]))
    assert np.all((sols[valid] > -np.pi) & (sols[valid] <= np.pi))

    # every valid solution reproduces its pose (module FK, all 8 x 2500)
    Ts = ur5.fk(np.where(valid[..., None], sols, 0.0).reshape(-1, 6)).reshape(-1, 8, 4, 4)
    perr, rerr = pose_errors(Ts, T[:, None])
    assert perr[valid].max() < POS_TOL_MM and rerr[valid].max() < ROT_TOL

    # ... and against the independent reference FK for a subset
    idx = np.flatnonzero(valid[:200].reshape(-1))
    Tr = ref_fk(sols[:200].reshape(-1, 6)[idx])
    perr, rerr = pose_errors(Tr, T[:200][idx // 8])
    assert perr.max() < POS_TOL_MM and rerr.max() < ROT_TOL

    # the generating configuration is one of the 8 (mod 2 pi) away from singularities
    m = ur5.singularity_measures(q)
    away = (m["wrist"] > 1e-3) & (m["elbow"] > 1e-3) & (m["shoulder"] > 1.0)
    assert away.mean() > 0.95
    dist = np.abs(ur5.wrap_to_pi(sols - q[:, None])).max(axis=2)
    best = np.nanmin(dist, axis=1)
    assert best[away].max() < 1e-7


def test_ik_unreachable_pose_is_invalid_everywhere():
    far = down_pose(1500.0, 0.0, 300.0)
    sols, valid = ur5.ik(far)
    assert sols.shape == (8, 6) and not valid.any() and np.isnan(sols).all()
    # wrist centre on the joint-1 axis (inside the d4 shoulder offset): no solution either
    _, valid = ur5.ik(down_pose(0.0, 0.0, 400.0))
    assert not valid.any()


def test_ik_rejects_bad_input():
    with pytest.raises(ValueError):
        ur5.ik(np.eye(3))
    bad = np.eye(4)
    bad[0, 0] = 2.0
    with pytest.raises(ValueError):
        ur5.ik(bad)
    mirrored = np.diag([1.0, 1.0, -1.0, 1.0])
    with pytest.raises(ValueError):
        ur5.ik(mirrored)


def test_ik_at_wrist_singularity_uses_reference_q6():
    q = np.array([0.4, -1.3, 1.6, -1.9, 0.0, 0.7])
    T = ur5.fk(q)
    sols, valid = ur5.ik(T, q6_ref=0.25)
    wrist = ur5.singularity_measures(sols)["wrist"]
    singular = valid & (wrist < 1e-8)
    assert singular.sum() >= 2
    np.testing.assert_allclose(sols[singular, 5], 0.25)
    # q4 absorbs the rest: still the same pose
    perr, rerr = pose_errors(ref_fk(sols[valid]), T[None])
    assert perr.max() < POS_TOL_MM and rerr.max() < ROT_TOL
    # joints 2, 3, 4 and 6 are parallel there: only q2 + q3 + q4 + q6 is fixed (per q1 branch)
    k = np.flatnonzero(singular & np.isclose(sols[:, 0], q[0]))
    assert k.size == 4                        # both elbows, q5 = +0 and -0
    total = ur5.wrap_to_pi(sols[k, 1:4].sum(axis=1) + sols[k, 5] - q[1:4].sum() - q[5])
    np.testing.assert_allclose(total, 0.0, atol=1e-7)
    # with q6_ref = q6 the generating configuration itself is among the solutions
    sols, valid = ur5.ik(T, q6_ref=q[5])
    assert np.nanmin(np.abs(ur5.wrap_to_pi(sols - q)).max(axis=1)) < 1e-7


# ------------------------------------------------------------------------ singularity measures

def test_singularity_measures_match_reference_geometry():
    q = np.random.default_rng(7).uniform(-np.pi, np.pi, (300, 6))
    m = ur5.singularity_measures(q)
    wc = ref_frames(q)[:, 5, :3, 3]            # origin of frame 5 = wrist centre (mm)
    radius = np.hypot(wc[:, 0], wc[:, 1])
    np.testing.assert_allclose(m["wrist_centre_radius"], radius, atol=1e-9)
    np.testing.assert_allclose(m["shoulder"], np.sqrt(np.maximum(radius**2 - 109.15**2, 0)), atol=1e-6)
    np.testing.assert_allclose(m["wrist"], np.abs(np.sin(q[:, 4])))
    np.testing.assert_allclose(m["elbow"], np.abs(np.sin(q[:, 2])))


def test_reach_bounds_all_configurations():
    reach = ur5.reach_mm()
    assert 940.0 < reach < 960.0
    q = np.random.default_rng(3).uniform(-np.pi, np.pi, (5000, 6))
    assert ur5.shoulder_distance_mm(ur5.fk(q)).max() <= reach + 1e-6
    # stretched arm (q2 = q3 = 0, arm along -x) with q4 turning the in-plane wrist offset
    # Rot(q4) (-d6 sin q5, -d5) onto -x as well: the distance approaches the bound
    q5 = np.linspace(0.0, np.pi, 1441)
    q = np.zeros((q5.size, 6))
    q[:, 3] = np.pi - np.arctan2(-0.09465, -0.0823 * np.sin(q5))
    q[:, 4] = q5
    dist = ur5.shoulder_distance_mm(ur5.fk(q))
    assert reach - 0.01 < dist.max() <= reach + 1e-9
    best = q[np.argmax(dist)]
    assert abs(float(ur5.shoulder_distance_mm(ref_fk(best)[0])) - dist.max()) < 1e-9


# ------------------------------------------------------------------------ rotation vectors

def test_rotvec_round_trip_including_zero_and_pi():
    rng = np.random.default_rng(5)
    axes = rng.normal(size=(12, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.array([0.0, 1e-12, 1e-8, 1e-4, 0.3, np.pi / 2, 2.0, 3.0,
                       np.pi - 1e-4, np.pi - 1e-7, np.pi - 1e-10, np.pi])
    rv = axes * angles[:, None]
    R = ur5.rotvec_to_matrix(rv)
    np.testing.assert_allclose(R, Rotation.from_rotvec(rv).as_matrix(), atol=1e-14)
    back = ur5.matrix_to_rotvec(R)
    np.testing.assert_allclose(ur5.rotvec_to_matrix(back), R, atol=1e-13)
    # unique below pi; at pi the axis sign is free
    np.testing.assert_allclose(back[:-1], rv[:-1], atol=1e-9)
    assert min(np.abs(back[-1] - rv[-1]).max(), np.abs(back[-1] + rv[-1]).max()) < 1e-12
    np.testing.assert_allclose(np.linalg.norm(back, axis=1), angles, atol=1e-9)
    # random rotations against scipy
    Rr = Rotation.random(500, random_state=9)
    np.testing.assert_allclose(ur5.rotvec_to_matrix(ur5.matrix_to_rotvec(Rr.as_matrix())),
                               Rr.as_matrix(), atol=1e-12)


def test_pose_conversions_and_metres():
    p = np.array([[-400.0, 120.0, 250.0, 0.1, -2.9, 0.4], [1.0, 2.0, 3.0, 0.0, 0.0, 0.0]])
    T = ur5.pose_to_matrix(p)
    assert T.shape == (2, 4, 4)
    np.testing.assert_allclose(ur5.matrix_to_pose(T), p, atol=1e-12)
    m = ur5.to_ur_pose_m(T)
    np.testing.assert_allclose(m[:, :3], p[:, :3] / 1000.0)
    np.testing.assert_allclose(m[:, 3:], p[:, 3:], atol=1e-12)
    # tool offset: the TCP 100 mm along flange z
    tool = np.eye(4)
    tool[2, 3] = 100.0
    flange = ur5.fk(np.zeros(6))
    np.testing.assert_allclose(ur5.flange_from_tcp(flange @ tool, tool), flange, atol=1e-12)


# ------------------------------------------------------------------------ nearest chain

def reference_chain(sols, valid, q_start, lo=-2 * np.pi, hi=2 * np.pi):
    """Plain per-waypoint loop: nearest valid solution with per-joint unwrapping."""
    lo, hi = np.broadcast_to(lo, 6), np.broadcast_to(hi, 6)
    out = np.full((len(sols), 6), np.nan)
    prev = np.asarray(q_start, float)
    for i in range(len(sols)):
        best, best_d = None, np.inf
        for k in range(sols.shape[1]):
            if not valid[i, k]:
                continue
            cand = np.empty(6)
            for j in range(6):
                options = sols[i, k, j] + 2 * np.pi * np.arange(-3, 4)
                options = options[(options >= lo[j]) & (options <= hi[j])]
                if not options.size:
                    break
                cand[j] = options[np.argmin(np.abs(options - prev[j]))]
            else:
                d = np.linalg.norm(cand - prev)
                if d < best_d:
                    best, best_d = cand, d
        if best is not None:
            out[i] = prev = best
    return out


def test_chain_on_cartesian_line_has_small_steps():
    n = 400
    ys = np.linspace(-300.0, 300.0, n)
    T = np.stack([down_pose(-450.0, y, 150.0, spin=0.002 * i) for i, y in enumerate(ys)])
    sols, valid = ur5.ik(T)
    assert valid.all()
    q_start = sols[0, 0] + [0.0, 0.0, 0.0, 0.0, 0.0, 2 * np.pi]   # q6 one turn up
    q = ur5.choose_chain(sols, valid, q_start)
    assert np.isfinite(q).all()
    steps = np.abs(np.diff(q, axis=0)).max(axis=1)
    assert steps.max() < 0.02                   # 1.5 mm / waypoint on a smooth path
    assert q[0, 5] > np.pi                      # stayed on the unwrapped turn of q6
    perr, rerr = pose_errors(ref_fk(q), T)
    assert perr.max() < POS_TOL_MM and rerr.max() < ROT_TOL
    np.testing.assert_array_equal(q, reference_chain(sols, valid, q_start))


def test_chain_unwraps_a_spinning_flange_and_respects_limits():
    n = 300
    spin = np.linspace(0.0, 3.0 * np.pi, n)
    T = np.stack([down_pose(-450.0, 0.0, 200.0, spin=s) for s in spin])
    sols, valid = ur5.ik(T)
    q0 = sols[0, 0] + [0.0, 0.0, 0.0, 0.0, 0.0, 2 * np.pi]        # q6 decreases by 3 pi
    q = ur5.choose_chain(sols, valid, q0)
    assert np.isfinite(q).all()
    assert np.abs(np.diff(q, axis=0)).max() < 0.05
    assert abs(abs(q[-1, 5] - q[0, 5]) - 3.0 * np.pi) < 1e-6       # one and a half turns
    # with q6 confined to [-pi, pi] the chain must wrap once and stay in range
    lim = np.tile([-2 * np.pi, 2 * np.pi], (6, 1))
    lim[5] = (-np.pi, np.pi)
    q0 = sols[0, 0]
    ql = ur5.choose_chain(sols, valid, q0, limits=lim)
    assert np.isfinite(ql).all() and np.all((ql[:, 5] >= -np.pi) & (ql[:, 5] <= np.pi))
    np.testing.assert_array_equal(ql[0], q0)
    # it had to reconfigure (flipping the wrist is nearer than a 2 pi turn of q6)
    assert np.sum(np.abs(np.diff(ql, axis=0)).max(axis=1) > 1.0) >= 1
    np.testing.assert_array_equal(ql, reference_chain(sols, valid, q0, lim[:, 0], lim[:, 1]))


def test_chain_matches_reference_loop_on_random_candidates():
    rng = np.random.default_rng(11)
    n = 300
    # a slowly drifting branch 0 plus random other candidates that sometimes come closer
    base = np.cumsum(rng.normal(scale=0.05, size=(n, 6)), axis=0)
    sols = rng.uniform(-np.pi, np.pi, (n, 8, 6))
    sols[:, 0] = ur5.wrap_to_pi(base)
    sols[::7, 3] = ur5.wrap_to_pi(base[::7] + 0.01)
    valid = rng.random((n, 8)) > 0.2
    valid[50:53] = False                      # a gap with no solution at all
    sols[~valid] = np.nan
    q = ur5.choose_chain(sols, valid, base[0])
    np.testing.assert_array_equal(q, reference_chain(sols, valid, base[0]))
    assert np.isnan(q[50:53]).all() and np.isfinite(q[53:]).any()


# ------------------------------------------------------------------------ preflight

def line_path(n=200, x=-450.0, z=150.0):
    return np.stack([down_pose(x, y, z) for y in np.linspace(-200.0, 200.0, n)])


def test_preflight_clean_line_is_ok():
    T = line_path()
    sols, valid = ur5.ik(T[0])
    pre = ur5.preflight(T, sols[np.flatnonzero(valid)[0]])
    assert pre.all_ok and pre.first_failure is None and pre.message == ""
    assert pre.q.shape == (200, 6) and np.isfinite(pre.q).all()
    assert np.nanmax(pre.joint_step) < 0.05
    perr, _ = pose_errors(ref_fk(pre.q), T)
    assert perr.max() < POS_TOL_MM


def test_preflight_reports_unreachable_waypoint():
    T = line_path(n=10)
    T[4] = down_pose(-1500.0, 0.0, 150.0)
    pre = ur5.preflight(T, np.array([0.0, -1.5, 1.5, -1.5, -1.5, 0.0]))
    assert not pre.ok[4] and pre.ok[[0, 1, 2, 3, 5]].all()
    assert pre.reason[4] == "unreachable" and pre.first_failure == 4
    assert np.isnan(pre.q[4]).all()
    assert pre.message.startswith("waypoint 4: out of reach")
    assert "mm from the shoulder" in pre.message and "1 of 10 waypoints fail" in pre.message
    assert "arm span" in pre.message


def test_preflight_flags_wrist_singularity_on_a_path_through_it():
    # q5 sweeps through 0 with the other joints fixed: the flange moves smoothly in Cartesian
    # space but the elbow/shoulder branch in use hits |sin q5| = 0
    n = 61
    q5 = np.linspace(0.3, -0.3, n)
    q = np.tile([0.4, -1.3, 1.6, -1.9, 0.0, 0.7], (n, 1))
    q[:, 4] = q5
    pre = ur5.preflight(ur5.fk(q), q[0])
    inside = np.abs(np.sin(q5)) < ur5.MIN_WRIST
    first = int(np.flatnonzero(inside)[0])
    assert pre.ok[:first].all() and not pre.ok[first]
    assert np.abs(pre.q[:first] - q[:first]).max() < 1e-9          # followed the branch of q
    # the branch runs into the singularity; the chain can only flip to another configuration,
    # which is reported as the wrist singularity it avoids
    assert pre.first_failure == first and pre.reason[first] == "wrist_singularity"
    assert pre.joint_step[first] > ur5.MAX_JOINT_STEP
    assert pre.message.startswith(f"waypoint {first}: wrist singularity (|sin q5| = ")
    assert pre.measures["wrist"][first] < ur5.MIN_WRIST


def test_preflight_single_singular_pose_and_relaxed_threshold():
    q = np.array([0.4, -1.3, 1.6, -1.9, 0.0, 0.7])
    T = ur5.fk(q)[None]
    pre = ur5.preflight(T, q, min_wrist=0.0)
    assert pre.ok[0]
    lim = np.tile([-2 * np.pi, 2 * np.pi], (6, 1))
    lim[0] = (0.3, 0.5)                        # pins the shoulder branch of q
    pre = ur5.preflight(T, q, limits=lim)
    assert pre.reason[0] == "wrist_singularity" and not pre.ok[0]
    assert "waypoint 0: wrist singularity" in pre.message


def test_preflight_joint_limit_and_jump():
    T = line_path(n=20)
    sols, valid = ur5.ik(T[0])
    q0 = sols[np.flatnonzero(valid)[0]]
    lim = np.tile([-2 * np.pi, 2 * np.pi], (6, 1))
    lim[0] = (1.0, 1.2)                      # no branch of q1 on this path comes here
    all_q1 = ur5.ik(T)[0][..., 0]
    assert not np.any((all_q1 > 0.9) & (all_q1 < 1.3))
    pre = ur5.preflight(T, q0, limits=lim)
    assert (pre.reason == "joint_limit").all() and pre.first_failure == 0
    assert "joint limit (nearest solution needs q1" in pre.message

    # a jump: two far-apart poses in a row
    T2 = np.stack([down_pose(-450.0, -200.0, 150.0), down_pose(-450.0, 200.0, 150.0)])
    pre = ur5.preflight(T2, q0)
    assert pre.reason[1] == "joint_jump" and pre.first_failure == 1
    assert "waypoint 1: joint jump" in pre.message and "from waypoint 0" in pre.message


def test_preflight_shoulder_singularity():
    # q234 = 0 and a2 cos q2 + a3 cos(q2 + q3) = 0: wrist centre above the base at the d4
    # offset from the joint-1 axis
    a2, a3, q3 = -0.425, -0.39225, 1.2
    q2 = np.arctan2(a2 + a3 * np.cos(q3), a3 * np.sin(q3))
    q = np.array([0.3, q2, q3, -q2 - q3, -np.pi / 2, 0.0])
    m = ur5.singularity_measures(q)
    assert m["shoulder"] < 1e-9
    np.testing.assert_allclose(m["wrist_centre_radius"], 109.15, atol=1e-9)
    q[1] += 0.01
    m = ur5.singularity_measures(q)
    assert 1.0 < m["shoulder"] < ur5.MIN_SHOULDER_MM
    # the measure depends on the wrist centre only, so every solution of the pose shares it
    pre = ur5.preflight(ur5.fk(q)[None], q)
    assert pre.reason[0] == "shoulder_singularity" and pre.first_failure == 0
    assert pre.message.startswith("waypoint 0: shoulder singularity (wrist centre")
    pre = ur5.preflight(ur5.fk(q)[None], q, min_shoulder_mm=0.5)
    assert pre.all_ok


def _same_preflight(a, b):
    for f in ("q", "ok", "reason", "q_nearest", "joint_step", "prev_index", "flange_distance_mm",
              "wrist_centre_radius_mm", "arm_span_mm"):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f)
    for k in a.measures:
        np.testing.assert_array_equal(a.measures[k], b.measures[k], err_msg=k)
    assert a.message == b.message and a.first_failure == b.first_failure


def test_preflight_on_poses_solved_ahead_is_the_same():
    """``hollowprint plan -j N`` solves the IK of later chunks on threads before the chain reaches
    them, with a guessed wrist reference: where the wrist is degenerate that guess would decide
    q6, so preflight solves such a chunk again with its own start; elsewhere the result is the
    same bit for bit."""
    clean = line_path()
    sols, valid = ur5.ik(clean[0])
    q0 = sols[np.flatnonzero(valid)[0]]
    for guess in (0.0, 1.3):
        ahead = ur5.solve_poses(clean, q6_ref=guess)
        assert not ahead["wrist_ref_used"].any()
        _same_preflight(ur5.preflight(clean, q0, solved=ahead), ur5.preflight(clean, q0))
    # through the wrist singularity (q5 = 0 exactly at one pose): the guess matters there
    q = np.tile([0.4, -1.3, 1.6, -1.9, 0.0, 0.7], (21, 1))
    q[:, 4] = np.linspace(0.2, -0.2, 21)
    T = ur5.fk(q)
    ahead = ur5.solve_poses(T, q6_ref=-2.0)
    assert ahead["wrist_ref_used"].any()
    _same_preflight(ur5.preflight(T, q[0], solved=ahead), ur5.preflight(T, q[0]))
    assert ur5.preflight(T, q[0], solved=ahead).q_nearest[10, 5] != -2.0


def test_poses_solved_in_blocks_equal_one_solve(monkeypatch):
    """solve_poses works through SOLVE_BLOCK poses at a time (it bounds the IK's temporaries):
    every array, the nested singularity measures too, equals the solve of all poses at once,
    the degenerate wrist included."""
    rng = np.random.default_rng(4)
    q = rng.uniform(-3, 3, size=(997, 6))
    q[::50, 4] = 0.0                                       # wrist singular rows
    T = ur5.fk(q)
    monkeypatch.setattr(ur5, "SOLVE_BLOCK", 10 ** 9)
    whole = ur5.solve_poses(T, q6_ref=0.3)
    monkeypatch.setattr(ur5, "SOLVE_BLOCK", 128)
    blocks = ur5.solve_poses(T, q6_ref=0.3)

    def same(a, b, key=""):
        if isinstance(a, dict):
            assert a.keys() == b.keys(), key
            for k in a:
                same(a[k], b[k], f"{key}.{k}")
        elif isinstance(a, np.ndarray):
            assert a.shape == b.shape and a.dtype == b.dtype and np.array_equal(a, b, equal_nan=True), key
        else:
            assert a == b, key
    same(whole, blocks)
    assert whole["wrist_ref_used"].any()
