"""The robot driver interface of the machine agent, independent of ur_rtde.

Units and frames: a *pose* is ``[x, y, z, rx, ry, rz]`` - metres and a rotation vector
(axis * angle, rad) of the TCP in the robot *base* frame, as UR script's ``p[...]``; joint
vectors are 6 angles in rad. Speeds are m/s (tool) or rad/s (joints), accelerations m/s^2 or
rad/s^2, blend radii m.

Error contract: every method of a :class:`RobotDriver` either succeeds or raises
:class:`DriverError` (it never returns False). Its ``kind`` says what went wrong:

* ``protective_stop`` - the controller is (or went) in a protective stop;
* ``emergency_stop`` - an emergency stop is active;
* ``connection_lost`` - no connection to the controller (or it broke during the call);
* ``script_stopped`` - the control program is not running (stopped, paused, never started);
* ``refused`` - the controller did not do what was asked although it is connected, safe and
  running (e.g. a move that ended away from its target, a register already in use);
* ``timeout`` - no answer / no fresh robot state within the driver's deadline.

Arguments that are malformed (wrong shape, NaN, negative speed, pin out of range) raise
``ValueError`` instead: they are bugs of the caller, not robot failures.

:class:`SimDriver` is an exact, pure-Python stand-in with fault injection for unit tests of the
agent; ``machine_agent.ur_driver.UrRtdeDriver`` drives a real controller through ur_rtde.
"""
from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from planner.ur5 import matrix_to_rotvec, rotvec_to_matrix

# --------------------------------------------------------------------------- controller codes
# UR RTDE robot_mode
ROBOT_MODE_NO_CONTROLLER = -1
ROBOT_MODE_POWER_OFF = 3
ROBOT_MODE_IDLE = 5
ROBOT_MODE_RUNNING = 7
# UR RTDE safety_mode
SAFETY_MODE_NORMAL = 1
SAFETY_MODE_REDUCED = 2
SAFETY_MODE_PROTECTIVE_STOP = 3
SAFETY_MODE_ROBOT_EMERGENCY_STOP = 7
# UR RTDE runtime_state
RUNTIME_STOPPING = 0
RUNTIME_STOPPED = 1
RUNTIME_PLAYING = 2
RUNTIME_PAUSED = 4
# safety_status_bits
SAFETY_BIT_PROTECTIVE_STOP = 2
#: system e-stop (5), robot e-stop (6) and "emergency stopped" (7, the bit ur_rtde tests)
SAFETY_BITS_EMERGENCY = (1 << 5) | (1 << 6) | (1 << 7)

DRIVER_ERROR_KINDS = frozenset({"protective_stop", "emergency_stop", "connection_lost", "script_stopped",
                                "refused", "timeout"})

#: ur_rtde's argument limits (rtde_control_interface.h); the driver checks them up front
TOOL_SPEED_MAX = 3.0        # m/s
TOOL_ACCEL_MAX = 150.0      # m/s^2
JOINT_SPEED_MAX = 3.14      # rad/s
JOINT_ACCEL_MAX = 40.0      # rad/s^2
BLEND_MAX = 2.0             # m
STANDARD_DIGITAL_OUTPUTS = 8
ANALOG_OUTPUTS = 2


@dataclass(frozen=True)
class RobotStatus:
    """A snapshot of the controller state (RTDE codes)."""

    connected: bool
    robot_mode: int
    safety_mode: int
    runtime_state: int
    program_running: bool
    protective_stop: bool
    emergency_stop: bool

    @property
    def ok_to_move(self) -> bool:
        """Connected, arm running, safety normal/reduced, control program playing, no stop active."""
        return (self.connected and self.robot_mode == ROBOT_MODE_RUNNING
                and self.safety_mode in (SAFETY_MODE_NORMAL, SAFETY_MODE_REDUCED)
                and self.program_running and not self.protective_stop and not self.emergency_stop)

    @classmethod
    def disconnected(cls) -> RobotStatus:
        return cls(False, ROBOT_MODE_NO_CONTROLLER, 0, RUNTIME_STOPPED, False, False, False)

    def blocking_reason(self) -> tuple[str, str] | None:
        """``(kind, message)`` of the first reason that forbids motion, or None if ok_to_move."""
        if not self.connected:
            return "connection_lost", "not connected to the controller"
        if self.emergency_stop or self.safety_mode in (6, SAFETY_MODE_ROBOT_EMERGENCY_STOP):
            return "emergency_stop", f"emergency stop active (safety_mode {self.safety_mode})"
        if self.protective_stop or self.safety_mode == SAFETY_MODE_PROTECTIVE_STOP:
            return "protective_stop", f"protective stop active (safety_mode {self.safety_mode})"
        if self.safety_mode not in (SAFETY_MODE_NORMAL, SAFETY_MODE_REDUCED):
            return "refused", f"safety mode {self.safety_mode} does not allow motion"
        if self.robot_mode != ROBOT_MODE_RUNNING:
            return "refused", f"robot mode {self.robot_mode} is not RUNNING (7): power on / release the brakes"
        if not self.program_running:
            return "script_stopped", f"control program not running (runtime_state {self.runtime_state})"
        return None


class DriverError(Exception):
    """A robot-side failure; ``kind`` is one of :data:`DRIVER_ERROR_KINDS`."""

    def __init__(self, kind: str, message: str):
        if kind not in DRIVER_ERROR_KINDS:
            raise ValueError(f"unknown DriverError kind {kind!r}")
        super().__init__(f"{kind}: {message}")
        self.kind = kind
        self.message = message


# --------------------------------------------------------------------------- argument checks

def as_vector6(x, what: str = "pose") -> np.ndarray:
    v = np.asarray(x, dtype=np.float64)
    if v.shape != (6,):
        raise ValueError(f"{what} must have shape (6,), got {v.shape}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{what} must be finite, got {v.tolist()}")
    return v


def as_path(poses) -> np.ndarray:
    p = np.asarray(poses, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 6 or len(p) == 0:
        raise ValueError(f"a path must have shape (n, 6) with n >= 1, got {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ValueError("path poses must be finite")
    return p


def check_range(value: float, lo: float, hi: float, what: str, *, open_low: bool = False) -> float:
    v = float(value)
    if not math.isfinite(v) or v < lo or v > hi or (open_low and v <= lo):
        bound = f"({lo}, {hi}]" if open_low else f"[{lo}, {hi}]"
        raise ValueError(f"{what} must be in {bound}, got {value!r}")
    return v


def as_speeds(speed, n: int, hi: float, what: str = "tool speed") -> np.ndarray:
    """A scalar speed or one per waypoint (the speed *to* that waypoint): (n,) in (0, hi]."""
    v = np.asarray(speed, dtype=np.float64)
    if v.ndim == 0:
        v = np.full(n, float(v))
    if v.shape != (n,):
        raise ValueError(f"{what} must be a scalar or have shape ({n},), got {v.shape}")
    if not np.all(np.isfinite(v)) or np.any(v <= 0) or np.any(v > hi):
        raise ValueError(f"{what} must be in (0, {hi}], got min {v.min()!r}, max {v.max()!r}")
    return v


def check_pin(pin: int, n: int, what: str) -> int:
    if isinstance(pin, bool) or not isinstance(pin, int | np.integer) or not 0 <= int(pin) < n:
        raise ValueError(f"{what} pin must be an int in [0, {n - 1}], got {pin!r}")
    return int(pin)


def rotation_angle_between(r0, r1) -> float:
    """Angle (rad) of the rotation taking rotation vector r0 to r1."""
    return float(np.linalg.norm(matrix_to_rotvec(rotvec_to_matrix(r0).T @ rotvec_to_matrix(r1))))


def run_motion_callback(callback: Callable[[], None], stop: Callable[[], None]) -> None:
    """Call a move's ``on_start`` / ``on_end``; when it raises, stop the robot (best effort)
    and re-raise."""
    try:
        callback()
    except BaseException:
        try:
            stop()
        except DriverError:
            pass
        raise


def pose_error(a, b) -> tuple[float, float]:
    """(position distance m, rotation angle rad) between two poses."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return float(np.linalg.norm(a[:3] - b[:3])), rotation_angle_between(a[3:], b[3:])


def clamp_blends(start_pose, poses: np.ndarray, blend: float) -> np.ndarray:
    """Per-waypoint blend radii: ``blend`` limited to half of each adjacent segment, last one 0.

    URScript stops a program whose consecutive blend radii overlap; half of the shorter
    neighbouring segment can never overlap.
    """
    pts = np.vstack([np.asarray(start_pose, dtype=np.float64)[None, :3], poses[:, :3]])
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)       # seg[i]: into waypoint i
    out = np.full(len(poses), float(blend))
    out[:-1] = np.minimum(out[:-1], 0.5 * np.minimum(seg[:-1], seg[1:]))
    out[-1] = 0.0
    return out


def quantize_like_ur_rtde(values: np.ndarray) -> np.ndarray:
    """The doubles ur_rtde's ``moveL(path)`` really transmits: it writes each number into the
    uploaded URScript with C++ ``operator<<`` defaults, i.e. ``%g`` with 6 significant digits
    (e.g. 0.4567891 -> 0.456789, 2.2214415 -> 2.22144)."""
    flat = [float(f"{v:.6g}") for v in np.asarray(values, dtype=np.float64).ravel()]
    return np.asarray(flat, dtype=np.float64).reshape(np.shape(values))


def segment_lengths(start_pose, poses: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Linear (m) and angular (rad) length of each segment start -> poses[0] -> poses[1] ..."""
    pts = np.vstack([np.asarray(start_pose, dtype=np.float64)[None], np.asarray(poses, dtype=np.float64)])
    lin = np.linalg.norm(np.diff(pts[:, :3], axis=0), axis=1)
    rot = rotvec_to_matrix(pts[:, 3:])
    cos = (np.einsum("nij,nij->n", rot[:-1], rot[1:]) - 1.0) / 2.0       # trace(Ra^T Rb)
    return lin, np.arccos(np.clip(cos, -1.0, 1.0))


def estimate_linear_duration(start_pose, poses: np.ndarray, speed, accel: float) -> float:
    """Rough duration (s) of moveL through ``poses`` at ``speed`` (scalar or per waypoint): length
    / speed plus the ramps; rotation-only segments count 1 rad/s."""
    speeds = np.broadcast_to(np.asarray(speed, dtype=np.float64), (len(poses),))
    lin, ang = segment_lengths(start_pose, poses)
    return float(np.sum(np.maximum(lin / speeds, ang))) + 2.0 * float(np.max(speeds)) / accel


# --------------------------------------------------------------------------- interface


class RobotDriver(ABC):
    """What the machine agent needs from a robot. All methods raise :class:`DriverError`."""

    @abstractmethod
    def connect(self) -> None:
        """Connect and get the robot ready to take motion commands (idempotent)."""

    @abstractmethod
    def close(self) -> None:
        """Release every connection (idempotent, never raises for an already-dead link)."""

    @abstractmethod
    def status(self) -> RobotStatus:
        """Current status; ``connected`` is False (and nothing raises) when there is no link."""

    @abstractmethod
    def tcp_pose(self) -> np.ndarray:
        """(6,) actual TCP pose [x, y, z m, rx, ry, rz rad] in the base frame."""

    @abstractmethod
    def joints(self) -> np.ndarray:
        """(6,) actual joint angles (rad)."""

    @abstractmethod
    def move_j(self, q, speed: float, accel: float) -> None:
        """Joint move to ``q``; returns when the robot is there."""

    @abstractmethod
    def move_l(self, pose, speed: float, accel: float) -> None:
        """Linear tool move to ``pose``; returns when the robot is there."""

    @abstractmethod
    def move_path(self, poses, speed, accel: float, blend: float,
                  on_start: Callable[[], None] | None = None,
                  on_end: Callable[[], None] | None = None) -> np.ndarray:
        """One blended moveL path through ``poses`` (n, 6); returns when the last pose is reached.

        ``speed`` is one tool speed (m/s) or one per waypoint, (n,): the speed of the segment
        that ends at that waypoint. Returns the waypoints as the controller received them, shape (n, 9): pose, speed,
        accel, blend (blend limited to half of the adjacent segments, 0 at the last point).

        ``on_start`` (the extruder's switch) is called once, as soon as the controller reports
        the path's motion under way, and before this returns; never when the path is refused
        before it starts. ``on_end`` (the extruder's off) is called once, as soon as the motion
        is seen ended, before the arrival checks. What either raises propagates after the robot
        has been told to stop.
        """

    def servo_l(self, pose, dt: float = 0.002, lookahead_time: float = 0.1, gain: float = 300.0) -> None:
        """One servoL set point (real time: call every ``dt``). Optional capability."""
        raise NotImplementedError(f"{type(self).__name__} does not stream servoL")

    def servo_stop(self, decel: float = 10.0) -> None:
        """End a servoL stream."""
        raise NotImplementedError(f"{type(self).__name__} does not stream servoL")

    @abstractmethod
    def stop(self, decel: float = 10.0) -> None:
        """Stop any motion (decelerating at ``decel`` m/s^2)."""

    @abstractmethod
    def set_tcp(self, offset) -> None:
        """Make ``offset`` (the TCP in the flange frame: m, rotation vector in rad) the
        controller's active TCP, so that commanded and reported poses are of the nozzle tip."""

    @abstractmethod
    def set_digital_out(self, pin: int, value: bool) -> None:
        """Set standard digital output ``pin`` (0..7)."""

    @abstractmethod
    def set_analog_out(self, pin: int, value: float) -> None:
        """Set standard analog output ``pin`` (0..1) to a relative level ``value`` in [0, 1]."""

    def __enter__(self):
        self.connect()
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# --------------------------------------------------------------------------- simulation

#: UR5 "home" joints used by the simulators (rad)
HOME_Q = (0.0, -math.pi / 2, math.pi / 2, -math.pi / 2, -math.pi / 2, 0.0)


class SimDriver(RobotDriver):
    """Exact, instantaneous, pure-Python robot for unit tests of the agent.

    Moves set the state exactly to the target (``move_l``/``move_path`` set the TCP,
    ``move_j`` the joints and, if an ``fk`` callable is given, the TCP too; there is no inverse
    kinematics, so the joints do not follow a linear move). ``sim_time`` accumulates the
    estimated motion time. Every call is appended to ``calls`` as a dict with ``method``, the
    arguments (lists of floats) and ``result`` ("ok" or the DriverError kind).

    Fault injection, counted from construction (or :meth:`reset_faults`):

    * ``protective_stop_after=N`` / ``emergency_stop_after=N`` / ``script_stop_after=N`` /
      ``timeout_after=N``: moves 1..N succeed, move N+1 stops at ``stop_fraction`` of its way
      (position interpolated, orientation kept for linear moves; the last reached waypoint of a
      path) and raises; the stop persists (``unlock()`` clears a protective stop,
      ``connect()`` restarts a stopped script);
    * ``connection_loss_after=N``: commands 1..N (moves, stop, IO) succeed, command N+1 raises
      ``connection_lost`` and the link stays down until ``connect()``;
    * ``fail_connect=KIND``: ``connect()`` raises that kind;
    * ``path_precision=6``: waypoints go through :func:`quantize_like_ur_rtde` as ur_rtde does.
    Faults can also be raised at any time with :meth:`trigger`.
    """

    MOVES = ("move_j", "move_l", "move_path", "servo_l")

    def __init__(self, *, q0=HOME_Q, tcp0=(-0.4869, -0.10915, 0.431859, 2.2214415, 2.2214415, 0.0),
                 fk: Callable[[np.ndarray], np.ndarray] | None = None,
                 protective_stop_after: int | None = None, emergency_stop_after: int | None = None,
                 script_stop_after: int | None = None, timeout_after: int | None = None,
                 connection_loss_after: int | None = None, fail_connect: str | None = None,
                 stop_fraction: float = 0.5, path_precision: int | None = None):
        if fail_connect is not None and fail_connect not in DRIVER_ERROR_KINDS:
            raise ValueError(f"fail_connect must be a DriverError kind, got {fail_connect!r}")
        self.calls: list[dict[str, Any]] = []
        self.sim_time = 0.0
        self._q = as_vector6(q0, "q0").copy()
        self._fk = fk
        self._tcp = as_vector6(fk(self._q) if fk is not None else tcp0, "tcp0").copy()
        self.digital_out = [False] * STANDARD_DIGITAL_OUTPUTS
        self.tcp_offset: np.ndarray | None = None
        self.analog_out = [0.0] * ANALOG_OUTPUTS
        self.stop_fraction = float(stop_fraction)
        self.path_precision = path_precision
        self.fail_connect = fail_connect
        self.faults = {"protective_stop": protective_stop_after, "emergency_stop": emergency_stop_after,
                       "script_stopped": script_stop_after, "timeout": timeout_after}
        self.connection_loss_after = connection_loss_after
        self._connected = False
        self._link_lost = False
        self._pstop = self._estop = False
        self._program = False
        self._servoing = False
        self.reset_faults()

    # -- fault control ------------------------------------------------------------------
    def reset_faults(self) -> None:
        self.moves = 0
        self.commands = 0

    def trigger(self, kind: str) -> None:
        """Put the simulated robot into a fault state now (as the fake controller's control port)."""
        if kind == "protective_stop":
            self._pstop = True
        elif kind == "emergency_stop":
            self._estop = True
            self._program = False
        elif kind == "script_stopped":
            self._program = False
        elif kind == "connection_lost":
            self._link_lost = True
        else:
            raise ValueError(f"cannot trigger {kind!r}")
        self._servoing = False

    def unlock(self) -> None:
        """Clear a protective stop (the dashboard's "unlock protective stop" + "play")."""
        self._pstop = False

    # -- bookkeeping ----------------------------------------------------------------------
    def _record(self, method: str, **args) -> dict[str, Any]:
        rec = {"method": method, "t": self.sim_time,
               **{k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in args.items()}}
        self.calls.append(rec)
        return rec

    def _fail(self, rec: dict[str, Any], kind: str, message: str):
        rec["result"] = kind
        raise DriverError(kind, message)

    def _check_link(self, rec: dict[str, Any], command: bool) -> None:
        if not self._connected or self._link_lost:
            self._fail(rec, "connection_lost", "not connected")
        if command:
            self.commands += 1
            n = self.connection_loss_after
            if n is not None and self.commands > n:
                self._link_lost = True
                self._servoing = False
                self._fail(rec, "connection_lost", f"connection lost at command {self.commands} (injected)")

    def _begin_move(self, rec: dict[str, Any]) -> str | None:
        """Checks before a move; returns the injected fault kind that interrupts it, if any."""
        self._check_link(rec, command=True)
        reason = self.status().blocking_reason()
        if reason is not None:
            self._fail(rec, *reason)
        self.moves += 1
        for kind, n in self.faults.items():
            if n is not None and self.moves == n + 1:
                return kind
        return None

    def _interrupt(self, rec: dict[str, Any], kind: str) -> None:
        if kind == "protective_stop":
            self._pstop = True
        elif kind == "emergency_stop":
            self._estop = True
            self._program = False
        elif kind == "script_stopped":
            self._program = False
        self._servoing = False
        self._fail(rec, kind, f"{rec['method']} interrupted by an injected {kind} (move {self.moves})")

    # -- RobotDriver ----------------------------------------------------------------------
    def connect(self) -> None:
        rec = self._record("connect")
        if self.fail_connect is not None:
            self._fail(rec, self.fail_connect, "connect refused (injected)")
        if self._estop:
            self._fail(rec, "emergency_stop", "emergency stop active")
        self._connected = True
        self._link_lost = False
        self._program = True
        rec["result"] = "ok"

    def close(self) -> None:
        self._record("close", result="ok")
        self._connected = False
        self._program = False
        self._servoing = False

    def status(self) -> RobotStatus:
        if not self._connected or self._link_lost:
            return RobotStatus.disconnected()
        safety = (SAFETY_MODE_ROBOT_EMERGENCY_STOP if self._estop else
                  SAFETY_MODE_PROTECTIVE_STOP if self._pstop else SAFETY_MODE_NORMAL)
        runtime = RUNTIME_PLAYING if self._program and not self._pstop else (
            RUNTIME_PAUSED if self._program else RUNTIME_STOPPED)
        return RobotStatus(True, ROBOT_MODE_POWER_OFF if self._estop else ROBOT_MODE_RUNNING, safety, runtime,
                           runtime == RUNTIME_PLAYING, self._pstop, self._estop)

    def tcp_pose(self) -> np.ndarray:
        if not self._connected or self._link_lost:
            raise DriverError("connection_lost", "not connected")
        return self._tcp.copy()

    def joints(self) -> np.ndarray:
        if not self._connected or self._link_lost:
            raise DriverError("connection_lost", "not connected")
        return self._q.copy()

    def move_j(self, q, speed: float, accel: float) -> None:
        q = as_vector6(q, "q")
        speed = check_range(speed, 0.0, JOINT_SPEED_MAX, "joint speed", open_low=True)
        accel = check_range(accel, 0.0, JOINT_ACCEL_MAX, "joint acceleration", open_low=True)
        rec = self._record("move_j", q=q, speed=speed, accel=accel)
        fault = self._begin_move(rec)
        self._servoing = False
        f = self.stop_fraction if fault else 1.0
        target = self._q + f * (q - self._q)
        self.sim_time += f * (float(np.max(np.abs(q - self._q))) / speed + 2 * speed / accel)
        self._q = q.copy() if fault is None else target
        if self._fk is not None:
            self._tcp = as_vector6(self._fk(self._q), "fk(q)")
        if fault:
            self._interrupt(rec, fault)
        rec["result"] = "ok"

    def move_l(self, pose, speed: float, accel: float) -> None:
        pose = as_vector6(pose, "pose")
        speed = check_range(speed, 0.0, TOOL_SPEED_MAX, "tool speed", open_low=True)
        accel = check_range(accel, 0.0, TOOL_ACCEL_MAX, "tool acceleration", open_low=True)
        rec = self._record("move_l", pose=pose, speed=speed, accel=accel)
        fault = self._begin_move(rec)
        self._servoing = False
        self.sim_time += estimate_linear_duration(self._tcp, pose[None], speed, accel) * (
            self.stop_fraction if fault else 1.0)
        if fault:
            self._tcp[:3] += self.stop_fraction * (pose[:3] - self._tcp[:3])
            self._interrupt(rec, fault)
        self._tcp = pose.copy()
        rec["result"] = "ok"

    def move_path(self, poses, speed, accel: float, blend: float,
                  on_start: Callable[[], None] | None = None,
                  on_end: Callable[[], None] | None = None) -> np.ndarray:
        poses = as_path(poses)
        speeds = as_speeds(speed, len(poses), TOOL_SPEED_MAX)
        accel = check_range(accel, 0.0, TOOL_ACCEL_MAX, "tool acceleration", open_low=True)
        blend = check_range(blend, 0.0, BLEND_MAX, "blend radius")
        sent = np.empty((len(poses), 9))
        sent[:, :6] = poses
        sent[:, 6], sent[:, 7] = speeds, accel
        sent[:, 8] = clamp_blends(self._tcp, poses, blend)
        if self.path_precision is not None:
            sent = np.asarray([[float(f"{v:.{self.path_precision}g}") for v in row] for row in sent])
        speed = float(speeds[0]) if np.ndim(speed) == 0 else speeds
        rec = self._record("move_path", waypoints=sent, speed=speed, accel=accel, blend=blend)
        fault = self._begin_move(rec)
        self._servoing = False
        if on_start is not None:
            rec["started_at"] = self.sim_time
            run_motion_callback(on_start, self.stop)
        self.sim_time += estimate_linear_duration(self._tcp, sent[:, :6], sent[:, 6], accel) * (
            self.stop_fraction if fault else 1.0)
        if fault:
            reached = int(math.floor(self.stop_fraction * len(sent))) - 1
            if reached >= 0:
                self._tcp = sent[reached, :6].copy()
            rec["reached"] = reached
            self._interrupt(rec, fault)
        self._tcp = sent[-1, :6].copy()
        if on_end is not None:
            rec["ended_at"] = self.sim_time
            run_motion_callback(on_end, self.stop)
        rec["result"] = "ok"
        return sent

    def servo_l(self, pose, dt: float = 0.002, lookahead_time: float = 0.1, gain: float = 300.0) -> None:
        pose = as_vector6(pose, "pose")
        rec = self._record("servo_l", pose=pose, dt=dt, lookahead_time=lookahead_time, gain=gain)
        if not self._servoing:
            fault = self._begin_move(rec)
            if fault:
                self._interrupt(rec, fault)
            self._servoing = True
        else:
            self._check_link(rec, command=True)
            reason = self.status().blocking_reason()
            if reason is not None:
                self._servoing = False
                self._fail(rec, *reason)
        self._tcp = pose.copy()
        self.sim_time += dt
        rec["result"] = "ok"

    def servo_stop(self, decel: float = 10.0) -> None:
        rec = self._record("servo_stop", decel=decel)
        self._check_link(rec, command=True)
        self._servoing = False
        rec["result"] = "ok"

    def stop(self, decel: float = 10.0) -> None:
        rec = self._record("stop", decel=decel)
        self._check_link(rec, command=True)
        self._servoing = False
        rec["result"] = "ok"

    def set_tcp(self, offset) -> None:
        offset = as_vector6(offset, "TCP offset")
        rec = self._record("set_tcp", offset=offset)
        self._check_link(rec, command=True)
        self.tcp_offset = offset.copy()
        rec["result"] = "ok"

    def set_digital_out(self, pin: int, value: bool) -> None:
        pin = check_pin(pin, STANDARD_DIGITAL_OUTPUTS, "digital output")
        rec = self._record("set_digital_out", pin=pin, value=bool(value))
        self._check_link(rec, command=True)
        self.digital_out[pin] = bool(value)
        rec["result"] = "ok"

    def set_analog_out(self, pin: int, value: float) -> None:
        pin = check_pin(pin, ANALOG_OUTPUTS, "analog output")
        value = check_range(value, 0.0, 1.0, "analog output level")
        rec = self._record("set_analog_out", pin=pin, value=value)
        self._check_link(rec, command=True)
        self.analog_out[pin] = value
        rec["result"] = "ok"
