"""UR5 (CB3) kinematics: forward, analytic inverse (8 solutions) and a joint-space preflight.

Frames and units
----------------
* **Base frame** = Denavit-Hartenberg frame 0 of Universal Robots' published table, which is
  the controller's *Base* feature (z up along joint 1; at q = 0 the arm lies along -x). Note
  that ROS ``base_link`` of older ``ur_description`` packages is this frame rotated by pi about
  z; ROS ``base`` equals it.
* **Flange frame** = DH frame 6: origin on the tool flange face, z along the joint-6 axis out of
  the flange. It is the controller's TCP with an all-zero TCP offset. For a tool, convert the
  tool-centre poses first with :func:`flange_from_tcp`.
* Joint angles are radians. The DH arithmetic inside runs in metres; every **public pose is a
  4x4 homogeneous matrix whose translation is in millimetres** (the rest of the project works
  in mm). UR script poses ``p[x, y, z, rx, ry, rz]`` are in metres: use :func:`to_ur_pose_m`.

The nominal parameters are used; a real CB3 arm carries a per-robot kinematic calibration that
moves the flange by up to a few tenths of a millimetre.

Inverse kinematics follows the decomposition of K. P. Hawkins, "Analytic inverse kinematics for
the Universal Robots UR-5/UR-10 arms" (2013): joint 1 from the wrist centre (origin of frame 5),
joint 5 from the flange position, joint 6 from the flange orientation, then a planar 3R problem
for joints 2, 3, 4. Solution index ``k = 4*s + 2*w + e`` with bits shoulder ``s`` (branch of
q1), wrist ``w`` (sign of q5: 0 -> q5 >= 0) and elbow ``e`` (sign of q3: 0 -> q3 >= 0).
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np
from scipy.spatial.transform import Rotation

#: millimetres per metre (public poses are in mm, DH arithmetic in m)
MM_PER_M = 1000.0
TWO_PI = 2.0 * np.pi
#: default joint range of every UR5 joint (rad)
JOINT_LIMIT = TWO_PI
#: argument slack of arccos/arcsin in the IK before a pose counts as out of reach; 1e-9 of the
#: cosine is ~1e-7 mm at the flange, so only rounding noise is absorbed
REACH_SLACK = 1e-9
#: |sin q5| below which q6 is undetermined by the pose (axes 4 and 6 coincide) and is set to
#: the caller's reference value instead of being computed from a 0/0 ratio
WRIST_DEGENERATE = 1e-10
#: tolerated deviation of a pose's rotation block from orthonormality (max |R^T R - I|)
ROTATION_TOL = 1e-6
#: relative slack when comparing chain distances (keeps the current branch on exact ties)
TIE_TOL = 1e-12
#: first and largest window of the speculative (vectorised) nearest-solution chain
CHAIN_WINDOW_MIN = 8
CHAIN_WINDOW_MAX = 8192
#: preflight defaults
MIN_WRIST = 0.05
MIN_ELBOW = 0.05
MIN_SHOULDER_MM = 20.0
MAX_JOINT_STEP = 0.5

REASONS = (
    "unreachable", "joint_limit", "wrist_singularity", "elbow_singularity",
    "shoulder_singularity", "arm_below_table", "joint_jump",
)

@dataclass(frozen=True)
class Ur5Dh:
    """Standard DH parameters (metres, radians): T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i).

    Defaults are Universal Robots' published values for the UR5 (CB3). Parameters not listed
    (a1, a4, a5, a6, d2, d3, alpha2, alpha3, alpha6) are zero; the analytic IK relies on that
    structure and on alpha = (pi/2, 0, 0, pi/2, -pi/2, 0).
    """

    d1: float = 0.089159
    a2: float = -0.425
    a3: float = -0.39225
    d4: float = 0.10915
    d5: float = 0.09465
    d6: float = 0.0823
    alpha1: float = np.pi / 2
    alpha4: float = np.pi / 2
    alpha5: float = -np.pi / 2

    @property
    def a(self) -> np.ndarray:
        """(6,) float: link lengths a_i (m)."""
        return np.array([0.0, self.a2, self.a3, 0.0, 0.0, 0.0])

    @property
    def d(self) -> np.ndarray:
        """(6,) float: link offsets d_i (m)."""
        return np.array([self.d1, 0.0, 0.0, self.d4, self.d5, self.d6])

    @property
    def alpha(self) -> np.ndarray:
        """(6,) float: link twists alpha_i (rad)."""
        return np.array([self.alpha1, 0.0, 0.0, self.alpha4, self.alpha5, 0.0])


UR5 = Ur5Dh()
#: alias: the default DH table
DH = UR5


# --------------------------------------------------------------------------- helpers

def wrap_to_pi(q) -> np.ndarray:
    """Angles (any shape, rad) wrapped to (-pi, pi]."""
    q = np.asarray(q, dtype=np.float64)
    x = q - TWO_PI * np.rint(q / TWO_PI)          # [-pi, pi] up to rounding; rint beats mod
    x = np.where(x <= -np.pi, x + TWO_PI, x)
    return np.where(x > np.pi, x - TWO_PI, x)


def _as_joints(q) -> tuple[np.ndarray, tuple[int, ...]]:
    q = np.asarray(q, dtype=np.float64)
    if q.ndim < 1 or q.shape[-1] != 6:
        raise ValueError(f"joint vectors must have shape (6,) or (n, 6), got {q.shape}")
    if not np.all(np.isfinite(q)):
        raise ValueError("joint vectors must be finite")
    return q.reshape(-1, 6), q.shape[:-1]


def _as_poses(T) -> tuple[np.ndarray, tuple[int, ...]]:
    """Validated (m, 4, 4) poses and the original leading shape."""
    T = np.asarray(T, dtype=np.float64)
    if T.ndim < 2 or T.shape[-2:] != (4, 4):
        raise ValueError(f"poses must have shape (4, 4) or (n, 4, 4), got {T.shape}")
    lead = T.shape[:-2]
    T = T.reshape(-1, 4, 4)
    bad = ~np.all(np.isfinite(T), axis=(1, 2))
    if bad.any():
        raise ValueError(f"pose {int(np.argmax(bad))} is not finite")
    bad = np.any(np.abs(T[:, 3] - [0.0, 0.0, 0.0, 1.0]) > 1e-9, axis=1)
    if bad.any():
        raise ValueError(f"pose {int(np.argmax(bad))}: the last row must be [0, 0, 0, 1]")
    R = T[:, :3, :3]
    err = np.abs(np.swapaxes(R, 1, 2) @ R - np.eye(3)).max(axis=(1, 2))
    bad = (err > ROTATION_TOL) | (np.linalg.det(R) <= 0)
    if bad.any():
        raise ValueError(f"pose {int(np.argmax(bad))}: the rotation block is not a proper rotation")
    return T, lead


def _as_limits(limits) -> np.ndarray:
    """(6, 2) [lower, upper] joint limits (rad) from None, (2,) or (6, 2)."""
    if limits is None:
        return np.tile([-JOINT_LIMIT, JOINT_LIMIT], (6, 1))
    lim = np.asarray(limits, dtype=np.float64)
    if lim.shape == (2,):
        lim = np.tile(lim, (6, 1))
    if lim.shape != (6, 2):
        raise ValueError(f"limits must have shape (2,) or (6, 2) (rad), got {lim.shape}")
    if not np.all(np.isfinite(lim)) or np.any(lim[:, 0] >= lim[:, 1]):
        raise ValueError("limits must be finite with lower < upper for every joint")
    return lim


def _check_structure(dh: Ur5Dh) -> None:
    want = (np.pi / 2, np.pi / 2, -np.pi / 2)
    if not np.allclose((dh.alpha1, dh.alpha4, dh.alpha5), want, atol=1e-12):
        raise ValueError("the analytic IK needs alpha1 = pi/2, alpha4 = pi/2, alpha5 = -pi/2")
    if dh.d6 == 0 or dh.a2 == 0 or dh.a3 == 0:
        raise ValueError("the analytic IK needs non-zero a2, a3 and d6")


def _dh_matrices(theta: np.ndarray, d: float, a: float, alpha: float) -> np.ndarray:
    """(..., 4, 4) DH link transforms Rz(theta) Tz(d) Tx(a) Rx(alpha), metres."""
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = np.cos(alpha), np.sin(alpha)
    T = np.zeros(theta.shape + (4, 4))
    T[..., 0, 0], T[..., 0, 1], T[..., 0, 2], T[..., 0, 3] = ct, -st * ca, st * sa, a * ct
    T[..., 1, 0], T[..., 1, 1], T[..., 1, 2], T[..., 1, 3] = st, ct * ca, -ct * sa, a * st
    T[..., 2, 1], T[..., 2, 2], T[..., 2, 3] = sa, ca, d
    T[..., 3, 3] = 1.0
    return T


def _inv_h(T: np.ndarray) -> np.ndarray:
    """Inverse of (..., 4, 4) rigid transforms."""
    Rt = np.swapaxes(T[..., :3, :3], -1, -2)
    out = np.zeros_like(T)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -(Rt @ T[..., :3, 3:4])[..., 0]
    out[..., 3, 3] = 1.0
    return out


def _scale_translation(T: np.ndarray, s: float) -> np.ndarray:
    out = T.copy()
    out[..., :3, 3] *= s
    return out


# --------------------------------------------------------------------------- forward

def fk_all(q, dh: Ur5Dh = UR5) -> np.ndarray:
    """Poses of all DH frames 0..6 in the base frame.

    Parameters
    ----------
    q : (n, 6) or (6,) float
        Joint angles (rad).
    dh : Ur5Dh

    Returns
    -------
    frames : (n, 7, 4, 4) or (7, 4, 4) float
        ``frames[..., i, :, :]`` is the pose of DH frame i (frame 0 = base, 6 = flange);
        translations in mm. The origin of frame 5 is the wrist centre.
    """
    qq, lead = _as_joints(q)
    a, d, al = dh.a, dh.d, dh.alpha
    frames = np.empty((len(qq), 7, 4, 4))
    frames[:, 0] = np.eye(4)
    for i in range(6):                      # lengths in mm directly: no scaled copy
        frames[:, i + 1] = frames[:, i] @ _dh_matrices(qq[:, i], d[i] * MM_PER_M, a[i] * MM_PER_M, al[i])
    return frames.reshape(lead + (7, 4, 4))


def fk(q, dh: Ur5Dh = UR5) -> np.ndarray:
    """Flange pose(s) in the base frame.

    Parameters
    ----------
    q : (n, 6) or (6,) float
        Joint angles (rad).
    dh : Ur5Dh

    Returns
    -------
    T : (n, 4, 4) or (4, 4) float
        Flange poses (DH frame 6) in the base frame, translation in mm.
    """
    return fk_all(q, dh)[..., 6, :, :]


@lru_cache(maxsize=8)
def reach_mm(dh: Ur5Dh = UR5) -> float:
    """Largest possible distance (mm) from the shoulder to the flange origin.

    The shoulder is the origin of DH frame 1, on the joint-1 axis at height d1 where the
    joint-2 axis crosses it. In frame-1 coordinates the flange is the in-plane arm vector
    (length <= |a2| + |a3|) plus the wrist vector of in-plane length sqrt(d5^2 + d6^2 sin^2 q5),
    offset d4 + d6 cos q5 normal to the arm plane; the maximum over q5 is taken on a fine grid.
    About 949 mm for the UR5 (the nominal 850 mm "reach" of the datasheet is a different,
    workspace-radius figure).
    """
    q5 = np.linspace(0.0, np.pi, 200001)
    inplane = abs(dh.a2) + abs(dh.a3) + np.hypot(dh.d5, dh.d6 * np.sin(q5))
    normal = dh.d4 + dh.d6 * np.cos(q5)
    return float(np.max(np.hypot(inplane, normal)) * MM_PER_M)


def shoulder_distance_mm(T, dh: Ur5Dh = UR5) -> np.ndarray:
    """Distance (mm) of the flange origin from the shoulder (origin of frame 1).

    T : (n, 4, 4) or (4, 4) float, flange poses in the base frame (mm). Returns (n,) or ().
    """
    TT, lead = _as_poses(T)
    p = TT[:, :3, 3] - [0.0, 0.0, dh.d1 * MM_PER_M]
    return np.linalg.norm(p, axis=1).reshape(lead)


# --------------------------------------------------------------------------- inverse

def _ik_core(T: np.ndarray, dh: Ur5Dh, q6_ref: np.ndarray) -> dict[str, np.ndarray]:
    """Vectorised Hawkins IK on validated (m, 4, 4) poses in metres.

    Returns sols (m, 8, 6) wrapped (NaN where invalid), valid (m, 8), the wrist centre radius
    r (m,) and the planar arm span |p14| (m, 8) (NaN where an earlier stage already failed),
    both metres.
    """
    m = len(T)
    R, p = T[:, :3, :3], T[:, :3, 3]
    x6, y6, z6 = R[:, :, 0], R[:, :, 1], R[:, :, 2]
    p05 = p - dh.d6 * z6
    r = np.hypot(p05[:, 0], p05[:, 1])
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = dh.d4 / r
    ok1 = ratio <= 1.0 + REACH_SLACK                                     # (m,)
    gamma = np.arccos(np.clip(ratio, -1.0, 1.0))
    phi = np.arctan2(p05[:, 1], p05[:, 0])
    q1 = phi[:, None] + np.stack([gamma, -gamma], axis=1) + np.pi / 2    # (m, 2)
    s1, c1 = np.sin(q1), np.cos(q1)

    # joint 5: the flange's component along z1 (normal of the arm plane) is d4 + d6 cos q5
    c5 = (p[:, 0, None] * s1 - p[:, 1, None] * c1 - dh.d4) / dh.d6       # (m, 2)
    ok5 = np.abs(c5) <= 1.0 + REACH_SLACK
    a5 = np.arccos(np.clip(c5, -1.0, 1.0))
    q5 = np.stack([a5, -a5], axis=2)                                     # (m, 2, 2)
    s5 = np.sin(q5)

    # joint 6: x6·z1 = sin q5 cos q6, y6·z1 = -sin q5 sin q6
    xz = x6[:, 0, None] * s1 - x6[:, 1, None] * c1                       # (m, 2)
    yz = y6[:, 0, None] * s1 - y6[:, 1, None] * c1
    sgn = np.where(s5 < 0, -1.0, 1.0)
    q6 = np.arctan2(-yz[:, :, None] * sgn, xz[:, :, None] * sgn)
    degenerate = np.abs(s5) < WRIST_DEGENERATE
    q6 = np.where(degenerate, q6_ref[:, None, None], q6)                 # (m, 2, 2)
    wrist_ref_used = degenerate.any(axis=(1, 2))                          # (m,): q6_ref decided these

    # planar 3R problem for joints 2, 3, 4 in frame 1
    T01 = _dh_matrices(q1, dh.d1, 0.0, dh.alpha1)                        # (m, 2, 4, 4)
    T46 = _dh_matrices(q5, dh.d5, 0.0, dh.alpha5) @ _dh_matrices(q6, dh.d6, 0.0, 0.0)
    T14 = _inv_h(T01)[:, :, None] @ T[:, None, None] @ _inv_h(T46)       # (m, 2, 2, 4, 4)
    px, py = T14[..., 0, 3], T14[..., 1, 3]
    span = np.hypot(px, py)
    c3 = (span**2 - dh.a2**2 - dh.a3**2) / (2.0 * dh.a2 * dh.a3)
    ok3 = np.abs(c3) <= 1.0 + REACH_SLACK                                # (m, 2, 2)
    a3 = np.arccos(np.clip(c3, -1.0, 1.0))
    q3 = np.stack([a3, -a3], axis=3)                                     # (m, 2, 2, 2)
    q2 = np.arctan2(py, px)[..., None] - np.arctan2(dh.a3 * np.sin(q3), dh.a2 + dh.a3 * np.cos(q3))
    q234 = np.arctan2(T14[..., 1, 0], T14[..., 0, 0])[..., None]
    q4 = q234 - q2 - q3

    shape = (m, 2, 2, 2)
    sols = np.stack([
        np.broadcast_to(q1[:, :, None, None], shape), q2, q3, q4,
        np.broadcast_to(q5[:, :, :, None], shape), np.broadcast_to(q6[:, :, :, None], shape),
    ], axis=-1).reshape(m, 8, 6)
    valid = (ok1[:, None, None, None] & ok5[:, :, None, None] & ok3[..., None])
    valid = np.broadcast_to(valid, shape).reshape(m, 8) & np.all(np.isfinite(sols), axis=2)
    sols = np.where(valid[..., None], wrap_to_pi(sols), np.nan)
    span = np.where(ok1[:, None, None] & ok5[:, :, None], span, np.nan)
    return {
        "sols": sols, "valid": valid,
        "wrist_centre_radius": np.where(np.isfinite(r), r, np.nan),
        "arm_span": np.repeat(span.reshape(m, 4), 2, axis=1),
        "wrist_ref_used": wrist_ref_used,
    }


def ik(T, dh: Ur5Dh = UR5, q6_ref=0.0) -> tuple[np.ndarray, np.ndarray]:
    """All (up to 8) joint solutions of flange poses.

    Parameters
    ----------
    T : (n, 4, 4) or (4, 4) float
        Flange poses (DH frame 6) in the base frame, translation in mm. The rotation block must
        be orthonormal (within 1e-6) with det +1, else ValueError.
    dh : Ur5Dh
    q6_ref : float or (n,) float
        q6 (rad) used where the wrist is exactly singular (|sin q5| < ``WRIST_DEGENERATE``):
        the axes of joints 2, 3, 4 and 6 are then parallel and the pose fixes only
        q2 + q3 + q4 + q6 (and the wrist centre), so q6 takes this value and q2..q4 follow;
        the solution still reproduces the pose. Such solutions are found again by
        ``singularity_measures(sols)["wrist"]`` (and rejected by :func:`preflight`).

    Returns
    -------
    sols : (n, 8, 6) or (8, 6) float
        Joint angles (rad) wrapped to (-pi, pi]; index k = 4*shoulder + 2*wrist + elbow (see
        the module docstring). Rows that do not exist are NaN.
    valid : (n, 8) or (8,) bool
        False where the solution does not exist: wrist centre closer than d4 to the joint-1
        axis, flange too far off the arm plane for joint 5, or the wrist centre out of the
        upper-arm + forearm annulus for the elbow.
    """
    _check_structure(dh)
    TT, lead = _as_poses(T)
    ref = np.broadcast_to(np.asarray(q6_ref, dtype=np.float64), (len(TT),)) if TT.size else np.zeros(0)
    out = _ik_core(_scale_translation(TT, 1.0 / MM_PER_M), dh, ref)
    return out["sols"].reshape(lead + (8, 6)), out["valid"].reshape(lead + (8,))


# --------------------------------------------------------------------------- rotations & poses

def rotvec_to_matrix(rv) -> np.ndarray:
    """Rotation matrices (..., 3, 3) from UR axis-angle vectors (..., 3) (angle in rad times the
    unit axis, as in UR poses): scipy's :class:`~scipy.spatial.transform.Rotation`."""
    rv = np.asarray(rv, dtype=np.float64)
    if rv.ndim < 1 or rv.shape[-1] != 3:
        raise ValueError(f"rotation vectors must have shape (..., 3), got {rv.shape}")
    if rv.size == 0:
        return np.zeros(rv.shape[:-1] + (3, 3))
    return Rotation.from_rotvec(rv.reshape(-1, 3)).as_matrix().reshape(rv.shape[:-1] + (3, 3))


def matrix_to_rotvec(R) -> np.ndarray:
    """UR axis-angle vectors (..., 3), angle in [0, π], of rotation matrices (..., 3, 3): scipy's
    :class:`~scipy.spatial.transform.Rotation` (through the quaternion: well conditioned up to
    and at π, where the axis' sign is arbitrary and both give the same rotation)."""
    R = np.asarray(R, dtype=np.float64)
    if R.ndim < 2 or R.shape[-2:] != (3, 3):
        raise ValueError(f"rotation matrices must have shape (..., 3, 3), got {R.shape}")
    if R.size == 0:
        return np.zeros(R.shape[:-2] + (3,))
    return Rotation.from_matrix(R.reshape(-1, 3, 3)).as_rotvec().reshape(R.shape[:-2] + (3,))


def pose_to_matrix(p) -> np.ndarray:
    """4x4 poses from UR-style poses with millimetre translation.

    p : (..., 6) float, [x, y, z, rx, ry, rz]: position in **mm**, rotation vector in rad.
    Returns T : (..., 4, 4) float, translation in mm. (UR controllers use metres; for poses read
    from the robot multiply x, y, z by 1000 first.)
    """
    p = np.asarray(p, dtype=np.float64)
    if p.ndim < 1 or p.shape[-1] != 6:
        raise ValueError(f"poses must have shape (..., 6), got {p.shape}")
    T = np.zeros(p.shape[:-1] + (4, 4))
    T[..., :3, :3] = rotvec_to_matrix(p[..., 3:])
    T[..., :3, 3] = p[..., :3]
    T[..., 3, 3] = 1.0
    return T


def matrix_to_pose(T) -> np.ndarray:
    """UR-style poses [x, y, z (mm), rx, ry, rz (rad)] of 4x4 poses T : (..., 4, 4) (mm).

    Returns (..., 6) float. For the robot (metres) use :func:`to_ur_pose_m`.
    """
    T = np.asarray(T, dtype=np.float64)
    if T.ndim < 2 or T.shape[-2:] != (4, 4):
        raise ValueError(f"poses must have shape (..., 4, 4), got {T.shape}")
    return np.concatenate([T[..., :3, 3], matrix_to_rotvec(T[..., :3, :3])], axis=-1)


def to_ur_pose_m(T) -> np.ndarray:
    """UR script poses p[x, y, z, rx, ry, rz] in **metres** and rad from T : (..., 4, 4) (mm).

    Returns (..., 6) float, ready for ``movel(p[...])`` in the robot's base frame.
    """
    pose = matrix_to_pose(T)
    pose[..., :3] /= MM_PER_M
    return pose


def flange_from_tcp(T_tcp, T_tool) -> np.ndarray:
    """Flange poses from tool-centre poses: T_flange = T_tcp @ inv(T_tool).

    T_tcp : (..., 4, 4) float, TCP poses in the base frame (mm).
    T_tool : (4, 4) float, TCP pose in the flange frame (mm), i.e. the controller's TCP setting.
    Returns (..., 4, 4) float (mm).
    """
    T_tcp = np.asarray(T_tcp, dtype=np.float64)
    T_tool = np.asarray(T_tool, dtype=np.float64)
    if T_tcp.shape[-2:] != (4, 4) or T_tool.shape != (4, 4):
        raise ValueError("T_tcp must be (..., 4, 4) and T_tool (4, 4)")
    return T_tcp @ _inv_h(T_tool)


# --------------------------------------------------------------------------- singularities

def singularity_measures(q, dh: Ur5Dh = UR5) -> dict[str, np.ndarray]:
    """Distances from the three UR singularities (the factors of det J).

    Parameters
    ----------
    q : (..., 6) float
        Joint angles (rad); NaN rows give NaN measures.

    Returns
    -------
    dict of (...) float arrays
        ``wrist``: |sin q5|; 0 when the joint-4 and joint-6 axes are parallel (q5 = 0 or pi),
        then only q4 + q6 is determined and a small flange rotation needs fast q4/q6 motion.
        ``elbow``: |sin q3|; 0 with the arm fully stretched or folded (edge of the reach).
        ``shoulder`` (mm): distance of the wrist centre (origin of frame 5) from the joint-1
        axis, measured in the arm plane, |a2 cos q2 + a3 cos(q2+q3) + d5 sin(q2+q3+q4)|. The
        wrist centre always lies d4 off the arm plane, so its plain radius from the base z axis
        is sqrt(d4^2 + shoulder^2) >= d4; the singularity (joint 1 cannot move the wrist centre
        normal to the arm plane, the two q1 branches merge) is at shoulder = 0, i.e. at that
        radius equal to d4.
        ``wrist_centre_radius`` (mm): that plain radius, sqrt(d4^2 + shoulder^2).
    """
    q = np.asarray(q, dtype=np.float64)
    if q.ndim < 1 or q.shape[-1] != 6:
        raise ValueError(f"joint vectors must have shape (..., 6), got {q.shape}")
    q2, q3, q4, q5 = q[..., 1], q[..., 2], q[..., 3], q[..., 4]
    inplane = dh.a2 * np.cos(q2) + dh.a3 * np.cos(q2 + q3) + dh.d5 * np.sin(q2 + q3 + q4)
    return {
        "wrist": np.abs(np.sin(q5)),
        "elbow": np.abs(np.sin(q3)),
        "shoulder": np.abs(inplane) * MM_PER_M,
        "wrist_centre_radius": np.hypot(dh.d4, inplane) * MM_PER_M,
    }


# --------------------------------------------------------------------------- nearest chain

def _nearest_equiv(c: np.ndarray, p: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Per joint, the value c + 2 pi k in [lo, hi] nearest p (NaN if none); broadcasts."""
    k = np.round((p - c) / TWO_PI)
    x = c + TWO_PI * k
    k = np.where(x > hi, k - np.ceil((x - hi) / TWO_PI), k)
    x = c + TWO_PI * k
    k = np.where(x < lo, k + np.ceil((lo - x) / TWO_PI), k)
    x = c + TWO_PI * k                  # one shift from c: exactly c + 2 pi k
    return np.where((x >= lo) & (x <= hi), x, np.nan)


def _has_equiv(c: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """True where some c + 2 pi k lies in [lo, hi] (all joints); c (..., 6) -> (...)."""
    with np.errstate(invalid="ignore"):
        return np.all(lo + np.mod(c - lo, TWO_PI) <= hi, axis=-1)


def _distances(cands: np.ndarray, ok: np.ndarray, prev: np.ndarray, lo, hi):
    """Unwrapped candidates (..., m, 6) and their joint distances (..., m) to prev (..., 6)."""
    x = _nearest_equiv(cands, prev[..., None, :], lo, hi)
    d = np.linalg.norm(x - prev[..., None, :], axis=-1)
    return x, np.where(ok & np.isfinite(d), d, np.inf)


def _greedy_step(cands, ok, prev, lo, hi) -> tuple[int, np.ndarray | None]:
    x, d = _distances(cands, ok, prev, lo, hi)
    k = int(np.argmin(d))
    return (k, x[k]) if np.isfinite(d[k]) else (-1, None)


def _speculate(sols: np.ndarray, valid: np.ndarray, k: int, prev: np.ndarray, lo, hi):
    """Follow branch k from prev over a window of rows.

    Returns the unwrapped branch values q (m, 6), the number of leading rows where branch k
    is the greedy choice, and for the first other row (if any) the greedy decision there:
    its branch (-1 if no valid solution) and unwrapped value.
    """
    seg = sols[:, k]
    steps = wrap_to_pi(np.diff(np.vstack([prev, seg]), axis=0))
    q = prev + np.cumsum(steps, axis=0)
    q = seg + TWO_PI * np.round((q - seg) / TWO_PI)          # snap to exact 2 pi multiples
    prevs = np.vstack([prev, q[:-1]])
    x, d = _distances(sols, valid, prevs, lo, hi)
    with np.errstate(invalid="ignore"):
        good = (valid[:, k] & np.isfinite(d[:, k])
                & np.all(np.abs(x[:, k] - q) < 1e-9, axis=1)
                & (d[:, k] <= d.min(axis=1) * (1.0 + TIE_TOL) + TIE_TOL))
    if good.all():
        return q, len(good), (-1, None)
    b = int(np.argmin(good))
    kb = int(np.argmin(d[b]))
    return q, b, (kb, x[b, kb]) if np.isfinite(d[b, kb]) else (-1, None)


def choose_chain(sols, valid, q_start, limits=None) -> np.ndarray:
    """Greedy nearest-solution chain through per-waypoint IK solutions.

    At each waypoint the valid solution nearest (Euclidean joint distance, rad) to the previous
    chosen configuration is taken, each joint unwrapped to the 2 pi-equivalent within its
    limits that is nearest the previous value. The first waypoint is compared with
    ``q_start``; after a waypoint without a solution the last chosen configuration stays the
    reference. Exact ties keep the branch in use. Vectorised: the branch in use is followed
    over windows that double while it stays the nearest; only the rows where another solution
    becomes nearer cost an extra (small) step.

    Parameters
    ----------
    sols : (n, m, 6) float
        Candidate joint solutions (rad), e.g. from :func:`ik` (m = 8).
    valid : (n, m) bool
    q_start : (6,) float
        Current joint configuration (rad).
    limits : None, (2,) or (6, 2) float
        [lower, upper] joint limits (rad); default +-2 pi for every joint.

    Returns
    -------
    q : (n, 6) float
        Chosen unwrapped joint configurations (rad), NaN rows where no valid solution exists
        (or none has a 2 pi-equivalent within the limits).
    """
    sols = np.asarray(sols, dtype=np.float64)
    valid = np.asarray(valid, dtype=bool)
    if sols.ndim != 3 or sols.shape[2] != 6 or valid.shape != sols.shape[:2]:
        raise ValueError(f"sols must be (n, m, 6) and valid (n, m), got {sols.shape}, {valid.shape}")
    prev = np.asarray(q_start, dtype=np.float64)
    if prev.shape != (6,) or not np.all(np.isfinite(prev)):
        raise ValueError("q_start must be a finite (6,) joint vector (rad)")
    lim = _as_limits(limits)
    lo, hi = lim[:, 0], lim[:, 1]
    valid = valid & np.all(np.isfinite(sols), axis=2)
    n = len(sols)
    out = np.full((n, 6), np.nan)
    i, k, win = 0, -1, CHAIN_WINDOW_MIN
    while i < n:
        if k < 0:                               # no branch in use: one greedy step
            k, x = _greedy_step(sols[i], valid[i], prev, lo, hi)
            if k >= 0:
                out[i] = prev = x
            i += 1
            continue
        j = min(n, i + win)
        q, nacc, (k_next, x_next) = _speculate(sols[i:j], valid[i:j], k, prev, lo, hi)
        if nacc:
            out[i:i + nacc] = q[:nacc]
            prev = q[nacc - 1]
        i += nacc
        if i == j:
            win = min(2 * win, CHAIN_WINDOW_MAX)
            continue
        if k_next >= 0:                         # the greedy decision at the rejected row
            out[i] = prev = x_next
        k, i, win = k_next, i + 1, CHAIN_WINDOW_MIN
    return out


# --------------------------------------------------------------------------- preflight

@dataclass(frozen=True)
class Ur5Preflight:
    """Joint-space preflight of a flange path.

    Attributes
    ----------
    q : (n, 6) float
        Chosen joint configurations (rad, unwrapped within the limits), NaN where none passes.
    ok : (n,) bool
        Waypoint has a configuration passing all checks and no joint jump from its predecessor.
    reason : (n,) str
        "" where ok, else one of ``REASONS`` (the first that applies, in that order).
    first_failure : int or None
        Index of the first failing waypoint.
    message : str
        Human-readable account of the first failure plus a count per reason ("" when all ok).
    q_nearest : (n, 6) float
        q, except at failing waypoints with a root cause: there the natural continuation, i.e.
        the IK solution nearest the previous chosen configuration (unwrapped without limits)
        whose limit or singularity check failed; NaN if unreachable.
    measures : dict of (n,) float
        ``singularity_measures(q_nearest)``.
    joint_step : (n,) float
        Largest |delta q| (rad) from the previous chosen waypoint (0 for the first, NaN where
        not chosen); the step from ``q_start`` to waypoint 0 is not checked.
    prev_index : (n,) int
        That previous chosen waypoint (-1 if none).
    flange_distance_mm : (n,) float
        Flange distance from the shoulder (mm), see :func:`shoulder_distance_mm`.
    wrist_centre_radius_mm, arm_span_mm : (n,) float
        Unreachable diagnostics: wrist centre radius from the joint-1 axis, and the planar arm
        span the elbow would need (nearest to feasible over the branches; NaN if not reached).
    limits : (6, 2) float
    thresholds : dict
        min_wrist, min_elbow, min_shoulder_mm, max_joint_step as used.
    """

    q: np.ndarray
    ok: np.ndarray
    reason: np.ndarray
    first_failure: int | None
    message: str
    q_nearest: np.ndarray
    measures: dict[str, np.ndarray]
    joint_step: np.ndarray
    prev_index: np.ndarray
    flange_distance_mm: np.ndarray
    wrist_centre_radius_mm: np.ndarray
    arm_span_mm: np.ndarray
    limits: np.ndarray
    thresholds: dict[str, float] = field(default_factory=dict)
    dh: Ur5Dh = UR5
    arm: object = None

    @property
    def all_ok(self) -> bool:
        return bool(np.all(self.ok))

    def describe(self, i: int) -> str:
        """One line naming waypoint i, its reason and the values behind it."""
        i = int(i)
        why = str(self.reason[i])
        if not why:
            return f"waypoint {i}: ok"
        th, dh = self.thresholds, self.dh
        qn = self.q_nearest[i]
        if why == "unreachable":
            return f"waypoint {i}: out of reach ({self._unreachable_detail(i)})"
        if why == "joint_limit":
            lo, hi = self.limits[:, 0], self.limits[:, 1]
            bad = np.flatnonzero((qn < lo) | (qn > hi))
            jj = int(bad[0]) if bad.size else 0
            return (f"waypoint {i}: joint limit (nearest solution needs q{jj + 1} = "
                    f"{qn[jj]:.4f} rad = {np.degrees(qn[jj]):.2f}°, allowed "
                    f"[{np.degrees(lo[jj]):.2f}°, {np.degrees(hi[jj]):.2f}°])")
        m = {k: float(v[i]) for k, v in self.measures.items()}
        if why == "wrist_singularity":
            return (f"waypoint {i}: wrist singularity (|sin q5| = {m['wrist']:.4f} < "
                    f"{th['min_wrist']:g}, q5 = {np.degrees(qn[4]):.2f}°)")
        if why == "elbow_singularity":
            return (f"waypoint {i}: elbow singularity (|sin q3| = {m['elbow']:.4f} < "
                    f"{th['min_elbow']:g}, q3 = {np.degrees(qn[2]):.2f}°)")
        if why == "shoulder_singularity":
            return (f"waypoint {i}: shoulder singularity (wrist centre {m['shoulder']:.1f} mm "
                    f"from the joint-1 axis in the arm plane < {th['min_shoulder_mm']:g} mm; "
                    f"radius {m['wrist_centre_radius']:.1f} mm vs the {dh.d4 * MM_PER_M:.2f} mm "
                    f"shoulder offset)")
        if why == "arm_below_table":
            arm = self.arm
            S = arm.segments(qn[None])[0]
            low = S[:, :, 2].min(axis=1) - np.array([c.radius for c in arm.links])
            j = 1 + int(np.argmin(low[1:]))
            return (f"waypoint {i}: the arm would come down to the table (the {arm.names[j]}'s capsule reaches "
                    f"z = {low[j]:.1f} mm in the base frame, the table is at {arm.table_z:.1f} mm and the links keep "
                    f"{arm.clearance:g} mm from it; no IK branch keeps every link clear)")
        dq = np.abs(self.q[i] - self.q[self.prev_index[i]])
        jj = int(np.argmax(dq))
        return (f"waypoint {i}: joint jump (q{jj + 1} moves {dq[jj]:.3f} rad = "
                f"{np.degrees(dq[jj]):.1f}° from waypoint {int(self.prev_index[i])}, "
                f"> {th['max_joint_step']:g} rad: configuration flip or singularity crossing)")

    def _unreachable_detail(self, i: int) -> str:
        dh = self.dh
        text = (f"flange {self.flange_distance_mm[i]:.1f} mm from the shoulder, "
                f"reach ≈ {reach_mm(dh):.1f} mm")
        r, span = self.wrist_centre_radius_mm[i], self.arm_span_mm[i]
        d4 = dh.d4 * MM_PER_M
        outer = (abs(dh.a2) + abs(dh.a3)) * MM_PER_M
        inner = abs(abs(dh.a2) - abs(dh.a3)) * MM_PER_M
        if r < d4:
            return text + f"; wrist centre {r:.1f} mm from the joint-1 axis, inside the {d4:.1f} mm shoulder offset"
        if not np.isfinite(span):
            return text + "; the flange is too far off the arm plane for joint 5 at this orientation"
        if span > outer:
            return text + f"; the elbow would need an arm span of {span:.1f} mm > upper arm + forearm {outer:.1f} mm"
        return text + f"; the elbow would need an arm span of {span:.1f} mm < {inner:.1f} mm"


def _forward_fill_prev(q: np.ndarray, q_start: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each row the last chosen row strictly before it (index, -1 if none) and its q."""
    n = len(q)
    chosen = np.all(np.isfinite(q), axis=1)
    idx = np.where(chosen, np.arange(n), -1)
    last = np.maximum.accumulate(idx) if n else idx
    prev_index = np.concatenate([[-1], last[:-1]]) if n else idx
    prevs = np.where((prev_index >= 0)[:, None], q[np.maximum(prev_index, 0)], q_start)
    return prev_index, prevs


def _unrestricted_nearest(cands, ok, prev):
    """Candidates (n, m, 6) unwrapped nearest prev (n, 6) without limits; index of the nearest."""
    x = prev[:, None] + wrap_to_pi(cands - prev[:, None])
    d = np.where(ok, np.linalg.norm(x - prev[:, None], axis=-1), np.inf)
    return x, np.argmin(d, axis=1)


def _span_nearest_feasible(span: np.ndarray, dh: Ur5Dh) -> np.ndarray:
    """(n, 8) spans (m) -> (n,) span (mm) of the branch closest to the feasible annulus."""
    outer, inner = abs(dh.a2) + abs(dh.a3), abs(abs(dh.a2) - abs(dh.a3))
    excess = np.maximum(span - outer, inner - span)
    excess = np.where(np.isfinite(excess), excess, np.inf)
    j = np.argmin(excess, axis=1)
    return np.take_along_axis(span, j[:, None], axis=1)[:, 0] * MM_PER_M


#: poses solved at once inside :func:`_solve_poses` (the IK's temporaries are ~3.5 kB a pose)
SOLVE_BLOCK = 4096


def _solve_poses(TT: np.ndarray, dh: Ur5Dh, lo: np.ndarray, hi: np.ndarray, q6_ref: float) -> dict:
    if len(TT) > SOLVE_BLOCK:             # row by row closed form: blocks give the same values
        parts = [TT[a:a + SOLVE_BLOCK] for a in range(0, len(TT), SOLVE_BLOCK)]
        return _joined([_solve_block(T, dh, lo, hi, q6_ref) for T in parts], [len(T) for T in parts])
    return _solve_block(TT, dh, lo, hi, q6_ref)


def _joined(blocks: list, sizes: list[int]):
    """:func:`_solve_block` results of consecutive blocks of ``sizes`` poses as one: the per-pose
    arrays (one row per pose of their block) joined in order, other values the first block's."""
    first = blocks[0]
    if isinstance(first, dict):
        return {k: _joined([b[k] for b in blocks], sizes) for k in first}
    if all(isinstance(b, np.ndarray) and b.ndim and len(b) == m for b, m in zip(blocks, sizes)):
        return np.concatenate(blocks)
    return first


def _solve_block(TT: np.ndarray, dh: Ur5Dh, lo: np.ndarray, hi: np.ndarray, q6_ref: float) -> dict:
    core = _ik_core(_scale_translation(TT, 1.0 / MM_PER_M), dh, np.full(len(TT), q6_ref))
    core["meas"] = singularity_measures(core["sols"], dh)
    core["in_lim"] = core["valid"] & _has_equiv(core["sols"], lo, hi)
    core["q6_ref"] = q6_ref
    return core


def solve_poses(T, limits=None, dh: Ur5Dh = UR5, q6_ref: float = 0.0) -> dict:
    """The part of :func:`preflight` that needs no start configuration: the 8 IK solutions of the
    flange poses ``T`` (n, 4, 4) mm, their singularity measures and which fit ``limits``. The
    wrist reference ``q6_ref`` only decides rows where the wrist is degenerate
    (``wrist_ref_used``); preflight recomputes a block whose reference was not its start's there."""
    TT, _ = _as_poses(T)
    _check_structure(dh)
    lim = _as_limits(limits)
    return _solve_poses(TT, dh, lim[:, 0], lim[:, 1], float(wrap_to_pi(q6_ref)))


def preflight(T, q_start, limits=None, min_wrist: float = MIN_WRIST,
              min_elbow: float = MIN_ELBOW, min_shoulder_mm: float = MIN_SHOULDER_MM,
              max_joint_step: float = MAX_JOINT_STEP, dh: Ur5Dh = UR5,
              arm=None, branches=None, solved: dict | None = None) -> Ur5Preflight:
    """Check that a flange path can be followed in joint space.

    Every waypoint is solved (8 solutions); a solution passes when it has a 2 pi-equivalent
    within ``limits`` and keeps clear of the wrist, elbow and shoulder singularities (see
    :func:`singularity_measures`). :func:`choose_chain` then picks the nearest passing solution
    from ``q_start`` on; consecutive chosen waypoints further apart than ``max_joint_step`` in
    any joint are a joint jump (a configuration flip or a singularity crossing between them).

    Parameters
    ----------
    T : (n, 4, 4) float
        Flange poses in the base frame, translation in mm (see :func:`flange_from_tcp`).
    q_start : (6,) float
        Current joint configuration (rad).
    limits : None, (2,) or (6, 2) float
        [lower, upper] limits (rad) per joint; default +-2 pi.
    min_wrist : float
        Smallest |sin q5| allowed.
    min_elbow : float
        Smallest |sin q3| allowed.
    min_shoulder_mm : float
        Smallest in-arm-plane distance (mm) of the wrist centre from the joint-1 axis.
    max_joint_step : float
        Largest joint change (rad) between consecutive waypoints.
    dh : Ur5Dh
    arm : planner.arm.Cell or None
        The cell: solutions whose link capsules come nearer the table than its clearance fail
        (``arm_below_table``), so the chain takes a branch that keeps the arm over the table
        (the full cell check of the chosen path is :func:`planner.arm_path.plan_joint_path`).
    branches : iterable of int or None
        The IK solution indices (``k = 4*s + 2*w + e``) the chain may use; default all.
    solved : dict or None
        :func:`solve_poses` of ``T`` with the same ``limits`` (computed ahead, e.g. on another
        thread); used unless its wrist reference differs from ``q_start``'s q6 where it mattered.

    Returns
    -------
    Ur5Preflight
    """
    TT, _ = _as_poses(T)
    q_start = np.asarray(q_start, dtype=np.float64)
    if q_start.shape != (6,) or not np.all(np.isfinite(q_start)):
        raise ValueError("q_start must be a finite (6,) joint vector (rad)")
    for name, v in (("min_wrist", min_wrist), ("min_elbow", min_elbow),
                    ("min_shoulder_mm", min_shoulder_mm), ("max_joint_step", max_joint_step)):
        if not np.isfinite(v) or v < 0:
            raise ValueError(f"{name} must be a finite non-negative number, got {v!r}")
    _check_structure(dh)
    lim = _as_limits(limits)
    lo, hi = lim[:, 0], lim[:, 1]
    n = len(TT)

    ref = float(wrap_to_pi(q_start[5]))
    if solved is None or len(solved["sols"]) != n or (solved["q6_ref"] != ref and solved["wrist_ref_used"].any()):
        solved = _solve_poses(TT, dh, lo, hi, ref)
    core, meas, in_lim = solved, solved["meas"], solved["in_lim"]
    sols, valid = core["sols"], core["valid"]
    with np.errstate(invalid="ignore"):
        sing = [meas["wrist"] >= min_wrist, meas["elbow"] >= min_elbow,
                meas["shoulder"] >= min_shoulder_mm]
    above = np.ones_like(valid)
    if arm is not None:
        above = arm.table_clear(np.where(valid[..., None], sols, 0.0)) & valid
    allowed = np.ones(sols.shape[1], dtype=bool)
    if branches is not None:
        allowed[:] = False
        allowed[list(branches)] = True
    passing = in_lim & sing[0] & sing[1] & sing[2] & above & allowed[None, :]
    q = choose_chain(sols, passing, q_start, lim)
    chosen = np.all(np.isfinite(q), axis=1)
    prev_index, prevs = _forward_fill_prev(q, q_start)

    step = np.full(n, np.nan)
    has_prev = chosen & (prev_index >= 0)
    step[chosen] = 0.0
    step[has_prev] = np.abs(q[has_prev] - q[prev_index[has_prev]]).max(axis=1)
    jump = has_prev & (step > max_joint_step)
    ok = chosen & ~jump

    # root causes: waypoints without a passing solution, and jumps (the branch in use could
    # not be continued); q_nearest is that natural continuation where it exists
    reason = np.full(n, "", dtype="<U20")
    q_near = q.copy()
    rows = np.flatnonzero(~ok)
    if rows.size:
        x, k = _unrestricted_nearest(sols[rows], valid[rows], prevs[rows])
        xk = x[np.arange(rows.size), k]
        is_jump = jump[rows]
        # a missing row fails the limits only if no 2 pi-equivalent fits; a jump already
        # when the continuation itself leaves the range
        lim_ok = np.where(is_jump, np.all((xk >= lo) & (xk <= hi), axis=1), in_lim[rows, k])
        sw, se, ss = (c[rows, k] for c in sing)
        # below the table: the natural continuation puts a link under the table
        sa = above[rows, k]
        why = np.select(
            [~valid[rows].any(axis=1), ~lim_ok, ~sw, ~se, ~ss, ~sa],
            ["unreachable", "joint_limit", "wrist_singularity", "elbow_singularity",
             "shoulder_singularity", "arm_below_table"], default="joint_jump")
        reason[rows] = why
        explained = why != "joint_jump"
        q_near[rows[explained]] = np.where(valid[rows].any(axis=1)[:, None], xk, np.nan)[explained]

    result = Ur5Preflight(
        q=q, ok=ok, reason=reason, first_failure=None, message="", q_nearest=q_near,
        measures=singularity_measures(q_near, dh), joint_step=step, prev_index=prev_index,
        flange_distance_mm=shoulder_distance_mm(TT, dh).reshape(n),
        wrist_centre_radius_mm=core["wrist_centre_radius"] * MM_PER_M,
        arm_span_mm=_span_nearest_feasible(core["arm_span"], dh),
        limits=lim,
        thresholds={"min_wrist": float(min_wrist), "min_elbow": float(min_elbow),
                    "min_shoulder_mm": float(min_shoulder_mm),
                    "max_joint_step": float(max_joint_step)},
        dh=dh, arm=arm,
    )
    bad = np.flatnonzero(~ok)
    if not bad.size:
        return result
    first = int(bad[0])
    counts = ", ".join(f"{r}: {int(np.sum(reason == r))}" for r in REASONS if np.any(reason == r))
    message = f"{result.describe(first)}; {bad.size} of {n} waypoints fail ({counts})"
    return replace(result, first_failure=first, message=message)
