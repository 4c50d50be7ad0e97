#!/usr/bin/env python3
"""A fake Universal Robots controller for contract tests of the real ``ur_rtde`` client.

Standard library only. Run it as its own process (``ur_rtde`` holds the GIL while its
constructors block, so the fake can never share a Python process with the client)::

    python tests/fake_ur_controller.py --log /tmp/fake.jsonl [--faults '{"refuse_script": true}']
                                       [--control-port 0] [--version 5.11.0.108249]

Every server binds 127.0.0.1 only:

* **29999 dashboard** - line based; answers ``PolyscopeVersion``, ``get serial number``,
  ``robotmode``, ``safetymode``, ``safetystatus``, ``programState``, ``running``,
  ``is in remote control``, ``stop``, ``play``, ``pause``, ``unlock protective stop``,
  ``close safety popup``, ``power on/off``, ``brake release``, ``quit``...
* **30004 RTDE** - protocol version 2: ``V``, ``v``, ``O`` (output recipe, ids 1.. per
  connection), ``I`` (input recipe, ids 1.. per connection, ``IN_USE`` if another connection
  holds a register, ``NOT_FOUND`` for unknown names), ``S``/``P``, ``U`` both ways. Output
  values are packed by their UR type (the client decodes with its own fixed table, which agrees
  with these types). The stream runs at the requested frequency (at most 500 Hz).
* **30003 script server** - receives ``def rtde_control(): ... end`` and emulates that script:
  the register handshake (``output_int_register_0`` 1 = ready, 2 = done with cmd), the
  commands moveJ/moveL/moveJ_IK/moveL_FK (sync and async), movePath (the path that
  ``RTDEControlInterface.moveL(path)`` injects into the uploaded script as ``movel(p[..])``
  lines), servoL/servoJ, servoStop, stopL/stopJ, speedL/speedJ/speedStop, setTcp,
  triggerProtectiveStop, stopScript (255) and, as no-ops, the rest.
* **30002** - accepted and ignored (text received is logged as ``secondary_script``).

Simulation: joint moves interpolate q linearly and set the TCP by the nominal UR5 (CB3)
forward kinematics; linear moves interpolate the position linearly and the orientation by
slerp, with a trapezoidal speed profile (speed x speed slider, accel); a path is a chain of
constant-speed segments (blend radii are recorded but not simulated). The end pose of a move
is the commanded pose, bit for bit. No inverse kinematics: q does not change during a moveL.
servoL jumps to each set point at the next 2 ms tick. ``time_scale`` in the faults divides
every motion duration (benchmarks).

Log (``--log``), one JSON object a line, flushed per line; ``t`` = seconds since start:

* ``{"event": "ready", "ports": {...}, "pid": N}`` once every port listens;
* ``{"event": "command", "source": "rtde_control"|"rtde_io", "cmd": NAME, ...params}`` for
  every command (poses/q in m/rad; ``speed``/``accel``/``async``; movePath has ``waypoints``:
  a list of ``{"move", "pose", "accel", "speed", "blend"}``; IO has ``pin``/``value``);
* ``{"event": "motion_done"|"motion_stopped", "cmd": ..., "pose": [...], "q": [...]}``;
* ``{"event": "ignored", ...}`` for a command the (paused/stopped) script never executed;
* ``{"event": "state", "what": ...}`` for script_started / script_stopped / script_refused /
  protective_stop / emergency_stop / safety_cleared / stream_stall / stream_resumed /
  connections_dropped / connections_restored;
* ``{"event": "connection", "port": P, "what": "open"|"close"}``, ``{"event": "dashboard",
  "line": ...}``, ``{"event": "servo_summary", ...}``, ``{"event": "mark", "text": ...}``.

Faults (``--faults`` JSON object, and at run time through the control channel):

* ``protective_stop_after_moves: N`` - motion commands 1..N run normally; the (N+1)-th is
  started and stopped at ``stop_fraction`` (default 0.5) of its duration by a protective stop:
  ``safety_status_bits`` bit 2, ``safety_mode`` 3, the program pauses (runtime_state 4), so the
  client's call returns False and later commands are refused (never executed);
* ``emergency_stop_after_moves: N`` - the same with an emergency stop: ``safety_status_bits``
  bit 7 ("emergency stopped", the bit ur_rtde tests) plus bit 6 and ``safety_mode`` 7 (robot
  e-stop, default) or, with ``estop_kind: "system"``, bit 5 and ``safety_mode`` 6 (external
  e-stop input); robot_mode 3, the program stops (runtime_state 1);
* ``stall_after_s: T`` - T seconds after the fault is set, stop sending ``U`` packets on every
  RTDE connection (sockets stay open, other requests are still answered);
* ``refuse_script: true`` - an uploaded script never runs (runtime_state stays 1);
  ``refuse_script_after_uploads: N`` - uploads 1..N run, later ones are refused;
* ``drop_after_commands: N`` - commands 1..N are processed; on receiving the (N+1)-th, every
  client socket is closed and new connections are accepted and closed at once (for
  ``drop_refuse_s`` seconds, default until ``restore``); the program stops;
* ``start_program_running: true`` - start with a program PLAYING (exercises the client's
  stopScript + dashboard stop + re-upload path);
* ``compile_delay_s`` - delay between a script upload and PLAYING (default 0.004 s);
* ``time_scale`` - divide every motion duration by this (default 1).
"After N" counters count from the moment the fault is set.

Control channel (``--control-port P``, 0 = any free port, see the ready event): a line-based
TCP server on 127.0.0.1; one command a line, one JSON reply a line:
``ping``, ``status``, ``faults {json}`` (merge and arm), ``clear_faults``, ``protective_stop``,
``emergency_stop [robot|system]``, ``unlock`` (clear safety stops), ``stall [after_s]``,
``unstall``, ``drop``, ``restore``, ``mark TEXT``, ``quit``. Example::

    printf 'faults {"protective_stop_after_moves": 2}\n' | nc 127.0.0.1 PORT

The fake exits when its parent process dies (``--parent-pid``, default: the parent at start),
on SIGTERM/SIGINT and on ``quit``.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import signal
import socket
import struct
import sys
import threading
import time

HOST = "127.0.0.1"
DASHBOARD_PORT = 29999
SECONDARY_PORT = 30002
SCRIPT_PORT = 30003
RTDE_PORT = 30004

TICK_S = 0.002          # the "controller" cycle (UR e-series 500 Hz)
MAX_STREAM_HZ = 500.0

# ------------------------------------------------------------------------------ RTDE types

_DOUBLE6 = "VECTOR6D"
OUTPUT_TYPES: dict[str, str] = {
    "timestamp": "DOUBLE",
    "target_q": _DOUBLE6, "target_qd": _DOUBLE6, "target_qdd": _DOUBLE6,
    "target_current": _DOUBLE6, "target_moment": _DOUBLE6,
    "actual_q": _DOUBLE6, "actual_qd": _DOUBLE6, "actual_qdd": _DOUBLE6, "actual_current": _DOUBLE6,
    "actual_moment": _DOUBLE6, "joint_control_output": _DOUBLE6,
    "actual_TCP_pose": _DOUBLE6, "actual_TCP_speed": _DOUBLE6, "actual_TCP_force": _DOUBLE6,
    "target_TCP_pose": _DOUBLE6, "target_TCP_speed": _DOUBLE6,
    "actual_digital_input_bits": "UINT64", "joint_temperatures": _DOUBLE6,
    "actual_execution_time": "DOUBLE", "robot_mode": "INT32", "joint_mode": "VECTOR6INT32",
    "safety_mode": "INT32", "safety_status": "INT32", "actual_tool_accelerometer": "VECTOR3D",
    "speed_scaling": "DOUBLE", "target_speed_fraction": "DOUBLE", "actual_momentum": "DOUBLE",
    "actual_main_voltage": "DOUBLE", "actual_robot_voltage": "DOUBLE", "actual_robot_current": "DOUBLE",
    "actual_joint_voltage": _DOUBLE6, "actual_digital_output_bits": "UINT64",
    "runtime_state": "UINT32", "robot_status_bits": "UINT32", "safety_status_bits": "UINT32",
    "analog_io_types": "UINT32", "standard_analog_input0": "DOUBLE", "standard_analog_input1": "DOUBLE",
    "standard_analog_output0": "DOUBLE", "standard_analog_output1": "DOUBLE",
    "io_current": "DOUBLE", "euromap67_input_bits": "UINT32", "euromap67_output_bits": "UINT32",
    "tool_mode": "UINT32", "tool_analog_input_types": "UINT32", "tool_analog_input0": "DOUBLE",
    "tool_analog_input1": "DOUBLE", "tool_output_voltage": "INT32", "tool_output_current": "DOUBLE",
    "tool_temperature": "DOUBLE", "tcp_force_scalar": "DOUBLE",
    "output_bit_registers0_to_31": "UINT32", "output_bit_registers32_to_63": "UINT32",
    "ft_raw_wrench": _DOUBLE6, "payload": "DOUBLE", "payload_cog": "VECTOR3D",
    "payload_inertia": _DOUBLE6, "elbow_position": "VECTOR3D", "elbow_velocity": "VECTOR3D",
    "script_control_line": "UINT32",
}
INPUT_TYPES: dict[str, str] = {
    "speed_slider_mask": "UINT32", "speed_slider_fraction": "DOUBLE",
    "standard_digital_output_mask": "UINT8", "standard_digital_output": "UINT8",
    "configurable_digital_output_mask": "UINT8", "configurable_digital_output": "UINT8",
    "tool_digital_output_mask": "UINT8", "tool_digital_output": "UINT8",
    "standard_analog_output_mask": "UINT8", "standard_analog_output_type": "UINT8",
    "standard_analog_output_0": "DOUBLE", "standard_analog_output_1": "DOUBLE",
    "input_bit_registers0_to_31": "UINT32", "input_bit_registers32_to_63": "UINT32",
    "external_force_torque": _DOUBLE6,
}
STRUCT_CODE = {"DOUBLE": "d", "UINT32": "I", "INT32": "i", "UINT64": "Q", "UINT8": "B", "BOOL": "?",
               "VECTOR6D": "6d", "VECTOR3D": "3d", "VECTOR6INT32": "6i", "VECTOR6UINT32": "6I"}
_REG = re.compile(r"^(input|output)_(int|double|bit)_register_(\d+)$")


def output_type(name: str) -> str:
    m = _REG.match(name)
    if m and m.group(1) == "output":
        n = int(m.group(3))
        if m.group(2) == "int" and n < 48:
            return "INT32"
        if m.group(2) == "double" and n < 48:
            return "DOUBLE"
        if m.group(2) == "bit" and 64 <= n < 128:
            return "BOOL"
        return "NOT_FOUND"
    return OUTPUT_TYPES.get(name, "NOT_FOUND")


def input_type(name: str) -> str:
    m = _REG.match(name)
    if m and m.group(1) == "input":
        n = int(m.group(3))
        if m.group(2) == "int" and n < 48:
            return "INT32"
        if m.group(2) == "double" and n < 48:
            return "DOUBLE"
        if m.group(2) == "bit" and 64 <= n < 128:
            return "BOOL"
        return "NOT_FOUND"
    return INPUT_TYPES.get(name, "NOT_FOUND")


# RTDE package types
P_VERSION, P_URCONTROL, P_TEXT, P_DATA, P_OUTPUTS, P_INPUTS, P_START, P_PAUSE = (
    ord("V"), ord("v"), ord("M"), ord("U"), ord("O"), ord("I"), ord("S"), ord("P"))

# ur_rtde command codes (rtde.h) -> names used in the log
CMD_NAMES = {
    1: "moveJ", 2: "moveJ_IK", 3: "moveL", 4: "moveL_FK", 6: "forceMode", 7: "forceModeStop",
    8: "zeroFtSensor", 9: "speedJ", 10: "speedL", 11: "servoJ", 12: "servoC", 13: "setStandardDigitalOut",
    14: "setToolDigitalOut", 15: "speedStop", 16: "servoStop", 17: "setPayload", 18: "teachMode",
    19: "endTeachMode", 20: "forceModeSetDamping", 21: "forceModeSetGainScaling", 22: "setSpeedSlider",
    23: "setStandardAnalogOut", 24: "servoL", 25: "toolContact", 26: "getStepTime",
    27: "getActualJointPositionsHistory", 28: "getTargetWaypoint", 29: "setTcp", 30: "getInverseKinematics",
    31: "triggerProtectiveStop", 33: "stopL", 34: "stopJ", 35: "setWatchdog", 36: "isPoseWithinSafetyLimits",
    37: "isJointsWithinSafetyLimits", 38: "getJointTorques", 39: "poseTrans", 40: "getTCPOffset",
    41: "jogStart", 42: "jogStop", 43: "getForwardKinematics", 44: "getForwardKinematics", 45: "movePath",
    46: "getInverseKinematics", 47: "isSteady", 48: "setConfigurableDigitalOut", 49: "setInputIntRegister",
    50: "setInputDoubleRegister", 51: "moveUntilContact", 52: "freedriveMode", 53: "endFreedriveMode",
    54: "getFreedriveStatus", 55: "setExternalForceTorque", 56: "ftRtdeInputEnable",
    57: "enableExternalFtSensor", 58: "getActualToolFlangePose", 59: "setGravity", 99: "watchdog",
    255: "stopScript",
}
#: commands the script executes without a "done" handshake (rtde_control.script main loop)
REALTIME_CMDS = {24, 11, 9, 10, 6, 25, 26, 27, 38, 58}
#: commands that start a motion (counted by the *_after_moves faults)
MOTION_CMDS = {1, 2, 3, 4, 45}

RUNTIME_STOPPED, RUNTIME_PLAYING, RUNTIME_PAUSED = 1, 2, 4
ROBOT_MODE_POWER_OFF, ROBOT_MODE_RUNNING = 3, 7
SAFETY_NORMAL, SAFETY_PROTECTIVE_STOP, SAFETY_SYSTEM_EMERGENCY_STOP, SAFETY_ROBOT_EMERGENCY_STOP = 1, 3, 6, 7
BIT_NORMAL, BIT_PSTOP, BIT_SYS_ESTOP, BIT_ROBOT_ESTOP, BIT_ESTOP = 0, 2, 5, 6, 7

# ------------------------------------------------------------------------------ geometry

UR5_DH = ((0.089159, 0.0, math.pi / 2), (0.0, -0.425, 0.0), (0.0, -0.39225, 0.0),
          (0.10915, 0.0, math.pi / 2), (0.09465, 0.0, -math.pi / 2), (0.0823, 0.0, 0.0))
#: where the robot stands when the controller starts: the cell's start pose (elbow up over the plate,
#: planner.machine_config.Q_START_ELBOW_UP), as an operator leaves it before a job
HOME_Q = [-1.2944, -1.7858, -1.4889, 1.7039, -1.5708, 0.2764]


def _matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def rotvec_to_matrix(r):
    th = math.sqrt(r[0] ** 2 + r[1] ** 2 + r[2] ** 2)
    if th < 1e-15:
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    x, y, z = (c / th for c in r)
    c, s, v = math.cos(th), math.sin(th), 1.0 - math.cos(th)
    return [[c + x * x * v, x * y * v - z * s, x * z * v + y * s],
            [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
            [z * x * v - y * s, z * y * v + x * s, c + z * z * v]]


def matrix_to_rotvec(m):
    tr = m[0][0] + m[1][1] + m[2][2]
    cos_th = max(-1.0, min(1.0, (tr - 1.0) / 2.0))
    th = math.acos(cos_th)
    if th < 1e-12:
        return [0.0, 0.0, 0.0]
    if math.pi - th > 1e-6:
        s = 2.0 * math.sin(th)
        return [(m[2][1] - m[1][2]) / s * th, (m[0][2] - m[2][0]) / s * th, (m[1][0] - m[0][1]) / s * th]
    # near pi: axis from the symmetric part
    xx, yy, zz = (max(0.0, (m[i][i] + 1.0) / 2.0) for i in range(3))
    x, y, z = math.sqrt(xx), math.sqrt(yy), math.sqrt(zz)
    if x >= y and x >= z:
        y = math.copysign(y, m[0][1] + m[1][0])
        z = math.copysign(z, m[0][2] + m[2][0])
    elif y >= z:
        x = math.copysign(x, m[0][1] + m[1][0])
        z = math.copysign(z, m[1][2] + m[2][1])
    else:
        x = math.copysign(x, m[0][2] + m[2][0])
        y = math.copysign(y, m[1][2] + m[2][1])
    n = math.sqrt(x * x + y * y + z * z) or 1.0
    return [x / n * th, y / n * th, z / n * th]


def fk_ur5(q):
    t = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    for qi, (d, a, al) in zip(q, UR5_DH):
        ct, st, ca, sa = math.cos(qi), math.sin(qi), math.cos(al), math.sin(al)
        t = _matmul(t, [[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                        [0.0, sa, ca, d], [0.0, 0.0, 0.0, 1.0]])
    rot = [row[:3] for row in t[:3]]
    return [t[0][3], t[1][3], t[2][3]] + matrix_to_rotvec(rot)


def pose_compose(p, o):
    """Pose ``p`` followed by the offset ``o`` (both [x, y, z, rx, ry, rz], m / rad)."""
    r = rotvec_to_matrix(p[3:])
    pos = [p[i] + sum(r[i][k] * o[k] for k in range(3)) for i in range(3)]
    return pos + matrix_to_rotvec(_mat3_mul(r, rotvec_to_matrix(o[3:])))


def _mat3_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def _transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def pose_interp(p0, p1, s):
    """Position lerp, orientation slerp (R0 exp(s log(R0^T R1)))."""
    if s >= 1.0:
        return list(p1)
    pos = [p0[i] + (p1[i] - p0[i]) * s for i in range(3)]
    r0, r1 = rotvec_to_matrix(p0[3:]), rotvec_to_matrix(p1[3:])
    rel = matrix_to_rotvec(_mat3_mul(_transpose(r0), r1))
    rot = _mat3_mul(r0, rotvec_to_matrix([c * s for c in rel]))
    return pos + matrix_to_rotvec(rot)


def pose_distance(p0, p1):
    lin = math.dist(p0[:3], p1[:3])
    rel = matrix_to_rotvec(_mat3_mul(_transpose(rotvec_to_matrix(p0[3:])), rotvec_to_matrix(p1[3:])))
    return lin, math.sqrt(sum(c * c for c in rel))


def trapezoid(length, v, a):
    """(duration, s(t) -> fraction) for a move of ``length`` at speed v, accel a."""
    v = max(v, 1e-9)
    if a <= 0:
        a = 1e9
    if length <= 0:
        return 0.0, lambda t: 1.0
    if length >= v * v / a:
        ta = v / a
        total = length / v + ta

        def frac(t):
            if t <= ta:
                d = 0.5 * a * t * t
            elif t <= total - ta:
                d = 0.5 * a * ta * ta + v * (t - ta)
            else:
                r = max(0.0, total - t)
                d = length - 0.5 * a * r * r
            return min(1.0, d / length)
        return total, frac
    ta = math.sqrt(length / a)
    total = 2 * ta

    def frac2(t):
        if t <= ta:
            d = 0.5 * a * t * t
        else:
            r = max(0.0, total - t)
            d = length - 0.5 * a * r * r
        return min(1.0, d / length)
    return total, frac2


# ------------------------------------------------------------------------------ log


class JsonLog:
    def __init__(self, path: str | None, t0: float):
        self._f = open(path, "a", buffering=1, encoding="utf-8") if path else None
        self._lock = threading.Lock()
        self._t0 = t0

    def write(self, event: str, **fields) -> None:
        if self._f is None:
            return
        rec = {"t": round(time.monotonic() - self._t0, 6), "event": event}
        rec.update(fields)
        line = json.dumps(rec, separators=(",", ":"))
        with self._lock:
            try:
                self._f.write(line + "\n")
            except ValueError:     # closed at shutdown
                pass


# ------------------------------------------------------------------------------ motion


class Motion:
    """A running move: a chain of segments, each ('l', p0, p1, duration, frac) or ('j', q0, q1, ...)."""

    def __init__(self, cmd: str, segments, sync: bool, t_start: float, progress_cb=None):
        self.cmd = cmd
        self.segments = segments
        self.sync = sync
        self.t_start = t_start
        self.total = sum(s[3] for s in segments)
        self.progress_cb = progress_cb
        self.last_index = -1
        self.stop_at: float | None = None        # absolute time of an injected safety stop
        self.stop_kind: str | None = None
        self._cursor = 0                          # current segment
        self._cursor_t0 = 0.0                     # its start, relative to t_start

    def sample(self, now: float):
        """(index, kind, value, done); time only moves forward, so a cursor walks the segments."""
        t = now - self.t_start - self._cursor_t0
        last = len(self.segments) - 1
        i = self._cursor
        while i < last and t >= self.segments[i][3]:
            t -= self.segments[i][3]
            self._cursor_t0 += self.segments[i][3]
            i += 1
        self._cursor = i
        kind, a, b, dur, frac = self.segments[i]
        s = 1.0 if dur <= 0 or t >= dur else frac(t)
        done = i == last and t >= dur
        if done:
            return i, kind, b, True
        value = pose_interp(a, b, s) if kind == "l" else [a[k] + (b[k] - a[k]) * s for k in range(6)]
        return i, kind, value, False


# ------------------------------------------------------------------------------ the robot


class FakeUR:
    def __init__(self, log: JsonLog, faults: dict, version: tuple[int, int, int, int]):
        self.log = log
        self.lock = threading.RLock()
        self.t0 = time.monotonic()
        self.version = version
        self.q = list(HOME_Q)
        self.tcp_offset = [0.0] * 6
        self.stale_cmd: int | None = None
        self.tcp = fk_ur5(self.q)
        self.tcp_speed = [0.0] * 6
        self.qd = [0.0] * 6
        self.robot_mode = ROBOT_MODE_RUNNING
        self.safety_mode = SAFETY_NORMAL
        self.safety_bits = 1 << BIT_NORMAL
        self.runtime_state = RUNTIME_STOPPED
        self.out_int = [0] * 48
        self.out_double = [0.0] * 48
        self.in_int = [0] * 48
        self.in_double = [0.0] * 48
        self.digital_out = 0
        self.analog_out = [0.0, 0.0]        # in the output's domain: A (current) or V (voltage)
        self.analog_type = [0, 0]           # 0 current, 1 voltage
        self.speed_slider = 1.0
        # script emulation
        self.program: str | None = None
        self.reg_off = 0
        self.executing = False
        self.blocked = False                # a synchronous move is in progress
        self.pending_cmd = 0
        self.path: list[dict] = []
        self.path_geometry: list = []      # (linear, angular) length of each path segment after the first
        self.motion: Motion | None = None
        self.servo_target = None
        self.servo_packets = 0
        self.servo_applied = 0
        self.servo_seen_seq = 0
        self.servo_seq = 0
        self.async_wr_count = 0
        self.async_op_id = 0
        self.uploads = 0
        self.start_at: float | None = None  # pending program start (compile delay)
        # faults
        self.faults: dict = {}
        self.moves_since_arm = 0
        self.cmds_since_arm = 0
        self.stall_at: float | None = None
        self.stalled_logged = False
        self.dropped = False
        self.drop_until: float | None = None
        self.conns: set = set()
        self.claims: dict[str, object] = {}
        self.stop_event = threading.Event()
        self.set_faults(faults, initial=True)
        if self.faults.get("start_program_running"):
            self._start_program("def rtde_control():\n  # preloaded\nend\n", preloaded=True)

    # -- faults ----------------------------------------------------------------------
    def set_faults(self, faults: dict, initial: bool = False) -> None:
        with self.lock:
            self.faults.update(faults or {})
            self.moves_since_arm = 0
            self.cmds_since_arm = 0
            if "stall_after_s" in (faults or {}):
                t = faults["stall_after_s"]
                self.stall_at = None if t is None else time.monotonic() + float(t)
            self.log.write("state", what="faults_set", faults=self.faults, initial=initial)

    def clear_faults(self) -> None:
        with self.lock:
            self.faults = {}
            self.stall_at = None
            if self.stalled_logged:
                self.stalled_logged = False
                self.log.write("state", what="stream_resumed")
            self.log.write("state", what="faults_cleared")

    def time_scale(self) -> float:
        return float(self.faults.get("time_scale", 1.0) or 1.0)

    def stalled(self) -> bool:
        if self.stall_at is None or time.monotonic() < self.stall_at:
            return False
        if not self.stalled_logged:
            self.stalled_logged = True
            self.log.write("state", what="stream_stall")
        return True

    # -- safety ----------------------------------------------------------------------
    def protective_stop(self, reason: str) -> None:
        with self.lock:
            if self.safety_bits & (1 << BIT_PSTOP):
                return
            self._halt_motion("protective_stop")
            self.safety_bits = 1 << BIT_PSTOP
            self.safety_mode = SAFETY_PROTECTIVE_STOP
            if self.runtime_state == RUNTIME_PLAYING:
                self.runtime_state = RUNTIME_PAUSED
            self.log.write("state", what="protective_stop", reason=reason, pose=self.tcp, q=self.q,
                           runtime_state=self.runtime_state)

    def emergency_stop(self, reason: str, kind: str | None = None) -> None:
        kind = kind or self.faults.get("estop_kind", "robot")
        with self.lock:
            self._halt_motion("emergency_stop")
            if kind == "system":        # an external e-stop input
                self.safety_bits = (1 << BIT_SYS_ESTOP) | (1 << BIT_ESTOP)
                self.safety_mode = SAFETY_SYSTEM_EMERGENCY_STOP
            else:                       # the teach pendant's / robot's e-stop button
                self.safety_bits = (1 << BIT_ROBOT_ESTOP) | (1 << BIT_ESTOP)
                self.safety_mode = SAFETY_ROBOT_EMERGENCY_STOP
            self.robot_mode = ROBOT_MODE_POWER_OFF
            self._stop_program("emergency_stop")
            self.log.write("state", what="emergency_stop", reason=reason, kind=kind, pose=self.tcp, q=self.q)

    def unlock(self) -> None:
        with self.lock:
            self.safety_bits = 1 << BIT_NORMAL
            self.safety_mode = SAFETY_NORMAL
            self.robot_mode = ROBOT_MODE_RUNNING
            self.log.write("state", what="safety_cleared", runtime_state=self.runtime_state)

    def _halt_motion(self, why: str) -> None:
        m = self.motion
        if m is not None:
            self.motion = None
            self.log.write("motion_stopped", cmd=m.cmd, reason=why, pose=self.tcp, q=self.q)
            if not m.sync:
                self._async_progress(-1)
        self.blocked = False
        self.servo_target = None
        self.tcp_speed = [0.0] * 6
        self.qd = [0.0] * 6

    # -- program ---------------------------------------------------------------------
    def receive_program(self, text: str) -> None:
        # "compile" outside the state lock (the stream must not stall while a big path parses)
        name = re.match(r"\s*def\s+(\w+)\s*\(", text)
        name = name.group(1) if name else None
        waypoints = parse_path(text)
        geometry = path_geometry(waypoints)
        exp_literals = count_exponent_literals(text) if waypoints else 0
        with self.lock:
            self.uploads += 1
            refuse = bool(self.faults.get("refuse_script"))
            n_ok = self.faults.get("refuse_script_after_uploads")
            if n_ok is not None and self.uploads > int(n_ok):
                refuse = True
            self.log.write("script_upload", name=name, size=len(text), upload=self.uploads,
                           path_waypoints=len(waypoints), exponent_literals=exp_literals)
            if DUMP_DIR:
                with open(os.path.join(DUMP_DIR, f"script_{self.uploads:04d}.script"), "w") as f:
                    f.write(text)
            if self.runtime_state in (RUNTIME_PLAYING, RUNTIME_PAUSED):
                self._stop_program("replaced by a new program")
            if self.dropped:
                return
            if refuse:
                self.log.write("state", what="script_refused", name=name, upload=self.uploads)
                return
            if name != "rtde_control":
                self.log.write("custom_script", name=name, text=text[:2000])
                return
            m = re.search(r"reg_offset_int\s*=\s*(\d+)", text)
            self.reg_off = int(m.group(1)) if m else 0
            self.path = waypoints
            self.path_geometry = geometry
            self.program = text
            delay = float(self.faults.get("compile_delay_s", 0.004))
            self.start_at = time.monotonic() + delay

    def _start_program(self, text: str, preloaded: bool = False) -> None:
        self.program = text
        self.runtime_state = RUNTIME_PLAYING
        self.executing = False
        self.blocked = False
        self.async_wr_count = self.async_op_id = 0   # the script's globals start afresh
        self._async_progress(-1)                      # reset_async_progress()
        self.out_int[self.reg_off + 0] = 1            # signal_ready()
        # a command left in the register by the previous script instance (ur_rtde's stopScript,
        # whose clear command travels on the RTDE socket while the new script arrives on 30003)
        # is not for this one: a real controller compiles for long enough that the clear always
        # lands first; here it is ignored until the register changes
        self.stale_cmd = self._reg_i(0) or None
        self.log.write("state", what="script_started", preloaded=preloaded, path_waypoints=len(self.path))

    def _stop_program(self, why: str) -> None:
        if self.runtime_state == RUNTIME_STOPPED and self.start_at is None:
            return
        self.start_at = None
        self._halt_motion(why)
        self.runtime_state = RUNTIME_STOPPED
        self.executing = False
        self.log.write("state", what="script_stopped", reason=why)

    def _async_progress(self, value: int) -> None:
        self.async_wr_count = (self.async_wr_count + 1) % 128
        if value == 0:
            self.async_op_id = (self.async_op_id + 1) % 128
        reg = self.async_wr_count * 65536 + self.async_op_id * 16777216
        if value >= 0:
            reg += min(value, 32767) + 32768
        self.out_int[self.reg_off + 2] = reg

    # -- inputs from RTDE ------------------------------------------------------------
    def apply_inputs(self, names, values, source: str) -> None:
        with self.lock:
            io_cmd = None
            fields = dict(zip(names, values))
            for name, val in fields.items():
                m = _REG.match(name)
                if m and m.group(1) == "input":
                    n = int(m.group(3))
                    if m.group(2) == "int":
                        self.in_int[n] = val
                    elif m.group(2) == "double":
                        self.in_double[n] = val
            if "standard_digital_output_mask" in fields:
                io_cmd = self._apply_digital(fields, "standard", 0, "setStandardDigitalOut")
            elif "configurable_digital_output_mask" in fields:
                io_cmd = self._apply_digital(fields, "configurable", 8, "setConfigurableDigitalOut")
            elif "tool_digital_output_mask" in fields:
                io_cmd = self._apply_digital(fields, "tool", 16, "setToolDigitalOut")
            elif "standard_analog_output_mask" in fields:
                mask = fields["standard_analog_output_mask"]
                typ = fields.get("standard_analog_output_type", 0)   # bit n set: output n in volts
                for pin in (0, 1):
                    if mask & (1 << pin):
                        volts = bool(typ & (1 << pin))
                        ratio = fields.get(f"standard_analog_output_{pin}", 0.0)
                        self.analog_type[pin] = int(volts)
                        self.analog_out[pin] = ratio * 10.0 if volts else 0.004 + ratio * 0.016
                        io_cmd = {"cmd": "setAnalogOutputVoltage" if volts else "setAnalogOutputCurrent",
                                  "pin": pin, "value": ratio, "type": "voltage" if volts else "current",
                                  "output": self.analog_out[pin]}
            elif "speed_slider_mask" in fields:
                if fields["speed_slider_mask"] & 1:
                    self.speed_slider = max(0.0, min(1.0, fields.get("speed_slider_fraction", 1.0)))
                io_cmd = {"cmd": "setSpeedSlider", "value": fields.get("speed_slider_fraction")}
            if io_cmd is not None:
                self._count_command()
                self.log.write("command", source=source, **io_cmd)
                return
            cmd_reg = f"input_int_register_{self.reg_off}"
            if source == "rtde_control" and cmd_reg in fields:
                cmd = fields[cmd_reg]
                if cmd in REALTIME_CMDS:
                    if self.runtime_state == RUNTIME_PLAYING:
                        self._log_command(cmd, realtime=True)
                    else:
                        self.log.write("ignored", cmd=CMD_NAMES.get(cmd, f"cmd_{cmd}"),
                                       runtime_state=self.runtime_state)
                elif cmd != 0 and cmd != self.pending_cmd and self.runtime_state != RUNTIME_PLAYING:
                    self.log.write("ignored", cmd=CMD_NAMES.get(cmd, f"cmd_{cmd}"), runtime_state=self.runtime_state)
                self.pending_cmd = cmd

    def _apply_digital(self, fields, kind, offset, name):
        mask = fields[f"{kind}_digital_output_mask"]
        val = fields[f"{kind}_digital_output"]
        pins = []
        for pin in range(8):
            if mask & (1 << pin):
                bit = 1 << (pin + offset)
                if val & (1 << pin):
                    self.digital_out |= bit
                else:
                    self.digital_out &= ~bit
                pins.append(pin)
        pin = pins[0] if len(pins) == 1 else pins
        return {"cmd": name, "pin": pin, "value": bool(val & mask), "mask": mask}

    def _count_command(self) -> None:
        self.cmds_since_arm += 1
        n = self.faults.get("drop_after_commands")
        if n is not None and self.cmds_since_arm > int(n) and not self.dropped:
            threading.Thread(target=self.drop, args=("drop_after_commands",), daemon=True).start()

    def _reg_d(self, i):
        return self.in_double[self.reg_off + i]

    def _reg_i(self, i):
        return self.in_int[self.reg_off + i]

    def _log_command(self, cmd: int, realtime: bool = False) -> dict:
        name = CMD_NAMES.get(cmd, f"cmd_{cmd}")
        d = [self._reg_d(i) for i in range(12)]
        rec: dict = {"cmd": name, "code": cmd}
        if cmd in (1, 4):
            rec.update(q=d[0:6], speed=d[6], accel=d[7], **{"async": bool(self._reg_i(1))})
        elif cmd in (2, 3):
            rec.update(pose=d[0:6], speed=d[6], accel=d[7], **{"async": bool(self._reg_i(1))})
        elif cmd in (11, 24):
            self.servo_packets += 1
            self.servo_seq += 1
            key = "q" if cmd == 11 else "pose"
            rec.update({key: d[0:6], "speed": d[6], "accel": d[7], "time": d[8], "lookahead_time": d[9],
                        "gain": d[10], "seq": self.servo_seq})
        elif cmd in (9, 10):
            rec.update(speed_vector=d[0:6], accel=d[6], time=d[7])
        elif cmd in (15, 16):
            rec.update(decel=d[0])
        elif cmd in (33, 34):
            rec.update(decel=d[0], **{"async": bool(self._reg_i(1))})
        elif cmd == 45:
            rec.update(waypoints=self.path, **{"async": bool(self._reg_i(1))})
        elif cmd == 29:
            rec.update(pose=d[0:6])
        elif cmd == 17:
            rec.update(mass=d[0], cog=d[1:4])
        self._count_command()
        self.log.write("command", source="rtde_control", **rec)
        return rec

    # -- the script main loop (one tick) --------------------------------------------------
    def tick(self) -> None:
        now = time.monotonic()
        with self.lock:
            if self.drop_until is not None and now >= self.drop_until:
                self.restore()
            if self.start_at is not None and now >= self.start_at:
                self.start_at = None
                self._start_program(self.program or "")
            self._advance_motion(now)
            if self.runtime_state != RUNTIME_PLAYING or self.blocked:
                return
            cmd = self._reg_i(0)
            if self.stale_cmd is not None:
                if cmd == self.stale_cmd:
                    return
                self.stale_cmd = None
            if cmd in REALTIME_CMDS:
                self._process(cmd)
                self.out_int[self.reg_off] = 1
            elif cmd == 0:
                self.executing = False
                self.out_int[self.reg_off] = 1
            elif not self.executing:
                self.executing = True
                self._log_command(cmd)
                if self._process(cmd) and not self.blocked:
                    self.out_int[self.reg_off] = 2

    def _advance_motion(self, now: float) -> None:
        m = self.motion
        if m is None:
            return
        if m.stop_at is not None and now >= m.stop_at:
            kind = m.stop_kind
            self._sample_into(m, m.stop_at)
            if kind == "emergency_stop":
                self.emergency_stop("emergency_stop_after_moves")
            else:
                self.protective_stop("protective_stop_after_moves")
            return
        done = self._sample_into(m, now)
        if done:
            self.motion = None
            self.tcp_speed = [0.0] * 6
            self.qd = [0.0] * 6
            self.log.write("motion_done", cmd=m.cmd, pose=self.tcp, q=self.q, duration=round(now - m.t_start, 6))
            if m.sync:
                self.blocked = False
                self.out_int[self.reg_off] = 2     # signal_done_with_cmd()
            else:
                self._async_progress(-1)

    def _sample_into(self, m: Motion, now: float) -> bool:
        idx, kind, value, done = m.sample(now)
        if kind == "l":
            self.tcp = list(value)
        else:
            self.q = list(value)
            self.tcp = pose_compose(fk_ur5(self.q), self.tcp_offset)
        if idx != m.last_index:
            m.last_index = idx
            if m.progress_cb:
                m.progress_cb(idx)
        return done

    def _start_motion(self, name: str, segments, sync: bool, progress=None) -> None:
        self.servo_target = None
        m = Motion(name, segments, sync, time.monotonic(), progress)
        self.moves_since_arm += 1
        for key, kind in (("protective_stop_after_moves", "protective_stop"),
                          ("emergency_stop_after_moves", "emergency_stop")):
            n = self.faults.get(key)
            if n is not None and self.moves_since_arm == int(n) + 1:
                frac = float(self.faults.get("stop_fraction", 0.5))
                m.stop_at = m.t_start + frac * m.total
                m.stop_kind = kind
        self.motion = m
        if sync:
            self.blocked = True
        else:
            self._async_progress(0)

    def _linear_segment(self, p0, p1, v, a, accel_profile=True, geometry=None):
        lin, ang = geometry if geometry is not None else pose_distance(p0, p1)
        v_eff = max(v, 1e-6) * max(self.speed_slider, 1e-3) * self.time_scale()
        a_eff = max(a, 1e-6) * self.time_scale() ** 2
        length = lin if lin > 1e-9 else ang
        if accel_profile:
            dur, frac = trapezoid(length, v_eff, a_eff)
        else:
            dur = length / v_eff
            frac = (lambda t, d=dur: min(1.0, t / d)) if dur > 0 else (lambda t: 1.0)
        return ("l", list(p0), list(p1), dur, frac)

    def _joint_segment(self, q0, q1, v, a):
        length = max(abs(q1[i] - q0[i]) for i in range(6))
        v_eff = max(v, 1e-6) * max(self.speed_slider, 1e-3) * self.time_scale()
        dur, frac = trapezoid(length, v_eff, max(a, 1e-6) * self.time_scale() ** 2)
        return ("j", list(q0), list(q1), dur, frac)

    def _process(self, cmd: int) -> bool:
        """Execute one command of the emulated script; False if it ends the program."""
        d = [self._reg_d(i) for i in range(12)]
        asynchronous = bool(self._reg_i(1))
        if cmd in (1, 4):                       # moveJ / moveL_FK (q target)
            seg = (self._joint_segment(self.q, d[0:6], d[6], d[7]) if cmd == 1
                   else self._linear_segment(self.tcp, pose_compose(fk_ur5(d[0:6]), self.tcp_offset), d[6], d[7]))
            self._halt_async()
            self._start_motion(CMD_NAMES[cmd], [seg], not asynchronous)
        elif cmd in (2, 3):                     # moveJ_IK / moveL (pose target)
            self._halt_async()
            self._start_motion(CMD_NAMES[cmd], [self._linear_segment(self.tcp, d[0:6], d[6], d[7])],
                               not asynchronous)
        elif cmd == 45:                         # movePath
            self._halt_async()
            segs, cur, qcur = [], list(self.tcp), list(self.q)
            for i, w in enumerate(self.path):
                if w["move"] == "movej" and not w["is_pose"]:
                    segs.append(self._joint_segment(qcur, w["pose"], w["speed"], w["accel"]))
                    qcur = list(w["pose"])
                    cur = fk_ur5(qcur)
                else:
                    geo = self.path_geometry[i] if i < len(self.path_geometry) and cur is self.path[i - 1]["pose"] \
                        else None
                    segs.append(self._linear_segment(cur, w["pose"], w["speed"], w["accel"], accel_profile=False,
                                                     geometry=geo))
                    cur = w["pose"]
            if not segs:
                return True

            def progress(i):
                self._async_progress(i)
            self._start_motion("movePath", segs, not asynchronous, progress)
        elif cmd in (24, 11):                   # servoL / servoJ
            if self.motion is not None:
                self._halt_motion("servo")
            if self.servo_target is None:
                self.moves_since_arm += 1
            if self.servo_seen_seq != self.servo_seq:      # a new set point since the last tick
                self.servo_seen_seq = self.servo_seq
                self.servo_applied += 1
                target = d[0:6] if cmd == 24 else fk_ur5(d[0:6])
                prev = self.tcp
                self.tcp = list(target)
                self.tcp_speed = [(self.tcp[i] - prev[i]) / TICK_S for i in range(6)]
                if cmd == 11:
                    self.q = list(d[0:6])
            self.servo_target = list(self.tcp)
        elif cmd in (16, 15):                   # servoStop / speedStop
            if self.servo_target is not None or self.servo_packets:
                self.log.write("servo_summary", packets=self.servo_packets, applied=self.servo_applied,
                               dropped=self.servo_packets - self.servo_applied)
            self.servo_target = None
            self.servo_packets = self.servo_applied = 0
            self._halt_motion(CMD_NAMES[cmd])
        elif cmd in (33, 34):                   # stopL / stopJ
            self._halt_motion(CMD_NAMES[cmd])
        elif cmd == 29:                         # setTcp: the reported pose is the new TCP's
            self.tcp_offset = [self._reg_d(i) for i in range(6)]
            self.tcp = pose_compose(fk_ur5(self.q), self.tcp_offset)
        elif cmd == 31:
            self.protective_stop("triggerProtectiveStop")
        elif cmd == 255:                        # stopScript
            self._stop_program("stopScript")
            return False
        return True

    def _halt_async(self) -> None:
        if self.motion is not None:
            self._halt_motion("replaced by a new move")

    # -- connections -----------------------------------------------------------------
    def register(self, conn) -> None:
        with self.lock:
            self.conns.add(conn)

    def unregister(self, conn) -> None:
        with self.lock:
            self.conns.discard(conn)
            for k in [k for k, v in self.claims.items() if v is conn]:
                del self.claims[k]

    def drop(self, reason: str) -> None:
        with self.lock:
            if self.dropped:
                return
            self.dropped = True
            t = self.faults.get("drop_refuse_s")
            self.drop_until = None if t is None else time.monotonic() + float(t)
            conns = list(self.conns)
            self._stop_program("connections dropped")
            self.log.write("state", what="connections_dropped", reason=reason, n=len(conns))
        for c in conns:
            try:
                c.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
            try:
                c.close()
            except OSError:
                pass

    def restore(self) -> None:
        with self.lock:
            if self.dropped:
                self.dropped = False
                self.drop_until = None
                self.log.write("state", what="connections_restored")

    def status(self) -> dict:
        with self.lock:
            return {"runtime_state": self.runtime_state, "safety_mode": self.safety_mode,
                    "safety_status_bits": self.safety_bits, "robot_mode": self.robot_mode,
                    "tcp": self.tcp, "q": self.q, "digital_out": self.digital_out,
                    "analog_out": self.analog_out, "speed_slider": self.speed_slider,
                    "stalled": self.stall_at is not None and time.monotonic() >= self.stall_at,
                    "dropped": self.dropped, "faults": self.faults, "uploads": self.uploads,
                    "out_int0": self.out_int[self.reg_off], "moving": self.motion is not None}

    # -- output values -----------------------------------------------------------------
    def output_value(self, name: str):
        if name == "timestamp":
            return time.monotonic() - self.t0
        if name in ("actual_q", "target_q"):
            return self.q
        if name in ("actual_qd", "target_qd"):
            return self.qd
        if name in ("actual_TCP_pose", "target_TCP_pose"):
            return self.tcp
        if name in ("actual_TCP_speed", "target_TCP_speed"):
            return self.tcp_speed
        if name == "robot_mode":
            return self.robot_mode
        if name in ("safety_mode", "safety_status"):
            return self.safety_mode
        if name == "safety_status_bits":
            return self.safety_bits
        if name == "runtime_state":
            return self.runtime_state
        if name == "robot_status_bits":
            bits = 1 if self.robot_mode != ROBOT_MODE_POWER_OFF else 0
            return bits | (2 if self.runtime_state == RUNTIME_PLAYING else 0)
        if name == "actual_digital_output_bits":
            return self.digital_out
        if name == "standard_analog_output0":
            return self.analog_out[0]
        if name == "standard_analog_output1":
            return self.analog_out[1]
        if name == "analog_io_types":
            return (self.analog_type[0] << 2) | (self.analog_type[1] << 3)
        if name == "target_speed_fraction":
            return self.speed_slider
        if name == "speed_scaling":
            return 1.0
        if name == "joint_mode":
            return [253] * 6
        if name == "joint_temperatures":
            return [30.0] * 6
        if name == "actual_tool_accelerometer":
            return [0.0, 0.0, 9.81]
        if name in ("actual_main_voltage", "actual_robot_voltage"):
            return 48.0
        if name == "actual_joint_voltage":
            return [48.0] * 6
        if name == "actual_execution_time":
            return 0.3
        m = _REG.match(name)
        if m and m.group(1) == "output":
            n = int(m.group(3))
            if m.group(2) == "int":
                return self.out_int[n]
            if m.group(2) == "double":
                return self.out_double[n]
            return False
        typ = output_type(name)
        code = STRUCT_CODE.get(typ, "d")
        n = int(code[0]) if code[0].isdigit() else 1
        zero = 0.0 if code[-1] == "d" else (False if code[-1] == "?" else 0)
        return [zero] * n if n > 1 else zero


_PATH_LINE = re.compile(
    r"^\s*(movel|movej|movep)\((p?)\[([^\]]*)\]\s*,\s*a=([^,]+),\s*v=([^,]+),\s*r=([^)]+)\)\s*$", re.M)


def parse_path(text: str) -> list[dict]:
    """The waypoints ur_rtde's moveL(path)/moveJ(path)/movePath inject into the control script."""
    out = []
    for m in _PATH_LINE.finditer(text):
        vals = [float(x) for x in m.group(3).split(",")]
        out.append({"move": m.group(1), "is_pose": m.group(2) == "p", "pose": vals,
                    "accel": float(m.group(4)), "speed": float(m.group(5)), "blend": float(m.group(6))})
    return out


def path_geometry(waypoints: list[dict]) -> list:
    """[None, (lin, ang) of segment 0->1, 1->2, ...] (numpy when available: 10k points in ms)."""
    if len(waypoints) < 2:
        return [None] * len(waypoints)
    try:
        import numpy as np
    except ImportError:
        np = None
    if np is None or not all(w["is_pose"] for w in waypoints):
        return [None] + [pose_distance(a["pose"], b["pose"]) if a["is_pose"] and b["is_pose"] else None
                         for a, b in zip(waypoints, waypoints[1:])]
    pts = np.array([w["pose"] for w in waypoints], dtype=float)
    lin = np.linalg.norm(np.diff(pts[:, :3], axis=0), axis=1)
    r = pts[:, 3:]
    th = np.linalg.norm(r, axis=1)
    k = np.divide(r, th[:, None], out=np.zeros_like(r), where=th[:, None] > 1e-15)
    kx = np.zeros((len(r), 3, 3))
    kx[:, 0, 1], kx[:, 0, 2], kx[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
    kx[:, 1, 0], kx[:, 2, 0], kx[:, 2, 1] = k[:, 2], -k[:, 1], k[:, 0]
    rot = np.eye(3)[None] + np.sin(th)[:, None, None] * kx + (1 - np.cos(th))[:, None, None] * (kx @ kx)
    ang = np.arccos(np.clip((np.einsum("nij,nij->n", rot[:-1], rot[1:]) - 1.0) / 2.0, -1.0, 1.0))
    return [None] + list(zip(lin.tolist(), ang.tolist()))


def count_exponent_literals(text: str) -> int:
    """Numbers written like 1.5e-05 in the injected path lines (URScript acceptance unverified)."""
    return sum(len(re.findall(r"\de[-+]\d", m.group(0))) for m in _PATH_LINE.finditer(text))


# ------------------------------------------------------------------------------ servers


def _recv_exact(sock: socket.socket, n: int) -> bytes | None:
    buf = bytearray()
    while len(buf) < n:
        chunk = sock.recv(n - len(buf))
        if not chunk:
            return None
        buf += chunk
    return bytes(buf)


class RtdeConnection:
    def __init__(self, robot: FakeUR, sock: socket.socket, log: JsonLog):
        self.robot, self.sock, self.log = robot, sock, log
        self.send_lock = threading.Lock()
        self.out_recipes: dict[int, tuple[list[str], struct.Struct, float]] = {}
        self.in_recipes: dict[int, tuple[list[str], struct.Struct]] = {}
        self.next_out = 1
        self.next_in = 1
        self.streaming = threading.Event()
        self.closed = False
        self.source = "rtde"          # becomes rtde_control / rtde_io / rtde_receive by its recipes

    def send(self, ptype: int, payload: bytes = b"") -> None:
        data = struct.pack(">HB", 3 + len(payload), ptype) + payload
        with self.send_lock:
            self.sock.sendall(data)

    def run(self) -> None:
        try:
            while not self.robot.stop_event.is_set():
                hdr = _recv_exact(self.sock, 3)
                if hdr is None:
                    break
                size, ptype = struct.unpack(">HB", hdr)
                body = _recv_exact(self.sock, size - 3) if size > 3 else b""
                if body is None:
                    break
                self.handle(ptype, body)
        except OSError:
            pass
        finally:
            self.closed = True
            self.streaming.clear()

    def handle(self, ptype: int, body: bytes) -> None:
        r = self.robot
        if ptype == P_VERSION:
            (ver,) = struct.unpack(">H", body[:2])
            self.send(P_VERSION, struct.pack(">B", 1 if ver in (1, 2) else 0))
        elif ptype == P_URCONTROL:
            self.send(P_URCONTROL, struct.pack(">IIII", *r.version))
        elif ptype == P_OUTPUTS:
            (freq,) = struct.unpack(">d", body[:8])
            names = [n for n in body[8:].decode().split(",") if n]
            types = [output_type(n) for n in names]
            rid = 0
            if "NOT_FOUND" not in types:
                rid = self.next_out
                self.next_out += 1
                fmt = ">B" + "".join(STRUCT_CODE[t] for t in types)
                self.out_recipes[rid] = (names, struct.Struct(fmt), float(freq))
            self.log.write("rtde_setup", kind="output", recipe=rid, names=names, frequency=freq)
            self.send(P_OUTPUTS, struct.pack(">B", rid) + ",".join(types).encode())
        elif ptype == P_INPUTS:
            names = [n for n in body.decode().split(",") if n]
            types = [input_type(n) for n in names]
            with r.lock:
                for i, n in enumerate(names):
                    holder = r.claims.get(n)
                    if types[i] != "NOT_FOUND" and holder is not None and holder is not self.sock:
                        types[i] = "IN_USE"
                rid = 0
                if "NOT_FOUND" not in types and "IN_USE" not in types:
                    rid = self.next_in
                    self.next_in += 1
                    fmt = ">B" + "".join(STRUCT_CODE[t] for t in types)
                    self.in_recipes[rid] = (names, struct.Struct(fmt))
                    for n in names:
                        r.claims[n] = self.sock
                    if "input_int_register_23" in names or any(n.startswith("standard_") for n in names):
                        self.source = "rtde_io"
                    elif "input_int_register_0" in names or "input_int_register_24" in names:
                        self.source = "rtde_control"
            self.log.write("rtde_setup", kind="input", recipe=rid, names=names, types=types)
            self.send(P_INPUTS, struct.pack(">B", rid) + ",".join(types).encode())
        elif ptype == P_START:
            self.send(P_START, struct.pack(">B", 1 if self.out_recipes else 0))
            if self.out_recipes and not self.streaming.is_set():
                self.streaming.set()
                threading.Thread(target=self.stream, daemon=True).start()
        elif ptype == P_PAUSE:
            self.streaming.clear()
            self.send(P_PAUSE, struct.pack(">B", 1))
        elif ptype == P_DATA:
            rid = body[0]
            rec = self.in_recipes.get(rid)
            if rec is None:
                self.log.write("rtde_error", what="data for unknown input recipe", recipe=rid)
                return
            names, st = rec
            if len(body) != st.size:
                self.log.write("rtde_error", what="bad data size", recipe=rid, size=len(body), expected=st.size)
                return
            r.apply_inputs(names, _regroup(st.unpack(body), st.format), self.source)
        elif ptype == P_TEXT:
            pass

    def stream(self) -> None:
        rid = max(self.out_recipes)
        names, st, freq = self.out_recipes[rid]
        period = 1.0 / min(MAX_STREAM_HZ, freq if freq > 0 else 125.0)
        nxt = time.monotonic()
        r = self.robot
        try:
            while self.streaming.is_set() and not self.closed and not r.stop_event.is_set():
                nxt += period
                now = time.monotonic()
                if nxt < now - period:        # fell behind: do not burst
                    nxt = now
                if nxt > now:
                    time.sleep(nxt - now)
                if r.stalled():
                    continue
                with r.lock:
                    vals = []
                    for n in names:
                        v = r.output_value(n)
                        if isinstance(v, list):
                            vals.extend(v)
                        else:
                            vals.append(v)
                payload = st.pack(rid, *vals)
                self.send(P_DATA, payload)
        except OSError:
            pass


def _regroup(vals, fmt: str):
    """Unflatten struct values into per-field values (vectors become lists)."""
    out, i = [], 0
    for code in re.findall(r"(\d*)([a-zA-Z?])", fmt.lstrip(">")):
        n = int(code[0]) if code[0] else 1
        out.append(list(vals[i:i + n]) if code[0] else vals[i])
        i += n
    return out[1:]      # drop the recipe id


class Servers:
    def __init__(self, robot: FakeUR, log: JsonLog, control_port: int | None):
        self.robot, self.log = robot, log
        self.listeners: dict[str, socket.socket] = {}
        ports = {"dashboard": DASHBOARD_PORT, "secondary": SECONDARY_PORT, "script": SCRIPT_PORT, "rtde": RTDE_PORT}
        if control_port is not None:
            ports["control"] = control_port
        for name, port in ports.items():
            s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            s.bind((HOST, port))
            s.listen(16)
            self.listeners[name] = s
        self.ports = {k: v.getsockname()[1] for k, v in self.listeners.items()}
        handlers = {"dashboard": self.dashboard, "secondary": self.secondary, "script": self.script,
                    "rtde": self.rtde, "control": self.control}
        for name, s in self.listeners.items():
            threading.Thread(target=self.accept_loop, args=(name, s, handlers[name]), daemon=True).start()

    def accept_loop(self, name: str, lsock: socket.socket, handler) -> None:
        while not self.robot.stop_event.is_set():
            try:
                sock, _ = lsock.accept()
            except OSError:
                return
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            if name != "control" and self.robot.dropped:
                self.log.write("connection", port=self.ports[name], what="refused_while_dropped")
                sock.close()
                continue
            threading.Thread(target=self._serve, args=(name, sock, handler), daemon=True).start()

    def _serve(self, name: str, sock: socket.socket, handler) -> None:
        port = self.ports[name]
        if name != "control":
            self.robot.register(sock)
            self.log.write("connection", port=port, what="open")
        try:
            handler(sock)
        except OSError:
            pass
        finally:
            if name != "control":
                self.robot.unregister(sock)
                self.log.write("connection", port=port, what="close")
            try:
                sock.close()
            except OSError:
                pass

    # 30004
    def rtde(self, sock: socket.socket) -> None:
        conn = RtdeConnection(self.robot, sock, self.log)
        conn.run()

    # 29999
    def dashboard(self, sock: socket.socket) -> None:
        r = self.robot
        sock.sendall(b"Connected: Universal Robots Dashboard Server\n")
        buf = b""
        while not r.stop_event.is_set():
            chunk = sock.recv(4096)
            if not chunk:
                return
            buf += chunk
            while b"\n" in buf:
                raw, buf = buf.split(b"\n", 1)
                line = raw.decode(errors="replace").strip()
                self.log.write("dashboard", line=line)
                reply = self.dashboard_reply(line)
                if reply is None:
                    sock.sendall(b"Disconnected\n")
                    return
                sock.sendall(reply.encode() + b"\n")

    def dashboard_reply(self, line: str) -> str | None:
        r = self.robot
        low = line.lower()
        v = ".".join(str(x) for x in r.version)
        with r.lock:
            running = r.runtime_state == RUNTIME_PLAYING
            if low == "polyscopeversion":
                return f"URSoftware {v} (Jan 01 2024)"
            if low == "get serial number":
                return "20235500001"
            if low == "get robot model":
                return "UR5"
            if low == "robotmode":
                names = {3: "POWER_OFF", 5: "IDLE", 7: "RUNNING"}
                return f"Robotmode: {names.get(r.robot_mode, str(r.robot_mode))}"
            if low in ("safetymode", "safetystatus"):
                names = {1: "NORMAL", 3: "PROTECTIVE_STOP", 6: "SYSTEM_EMERGENCY_STOP", 7: "ROBOT_EMERGENCY_STOP"}
                return f"{'Safetymode' if low == 'safetymode' else 'Safetystatus'}: {names.get(r.safety_mode)}"
            if low == "programstate":
                st = {1: "STOPPED", 2: "PLAYING", 4: "PAUSED"}.get(r.runtime_state, "STOPPED")
                return f"{st} <unnamed>"
            if low == "running":
                return f"Program running: {'true' if running else 'false'}"
            if low == "is in remote control":
                return "true"
            if low == "isprogramsaved":
                return "true <unnamed>"
            if low == "get loaded program":
                return "No program loaded"
            if low == "stop":      # ur_rtde throws unless the reply is exactly "Stopped"
                r._stop_program("dashboard stop")
                return "Stopped"
            if low == "pause":
                if running:
                    r._halt_motion("dashboard pause")
                    r.runtime_state = RUNTIME_PAUSED
                    r.log.write("state", what="script_paused")
                return "Pausing program"
            if low == "play":
                if r.runtime_state == RUNTIME_PAUSED and not r.safety_bits & ~1:
                    r.runtime_state = RUNTIME_PLAYING
                    r.executing = True
                    r.out_int[r.reg_off] = 2
                    r.log.write("state", what="script_resumed")
                    return "Starting program"
                return "Failed to execute: play"
            if low == "unlock protective stop":
                if r.safety_bits & (1 << BIT_PSTOP):
                    r.unlock()
                    return "Protective stop releasing"
                return ("Cannot unlock protective stop until 5s after occurrence. "
                        "Always inspect cause of protective stop before unlocking")
            if low == "close safety popup":
                return "closing safety popup"
            if low == "close popup":
                return "closing popup"
            if low == "power on":
                r.robot_mode = 5 if r.robot_mode == ROBOT_MODE_POWER_OFF else r.robot_mode
                return "Powering on"
            if low == "power off":
                r.robot_mode = ROBOT_MODE_POWER_OFF
                return "Powering off"
            if low == "brake release":
                r.robot_mode = ROBOT_MODE_RUNNING
                return "Brake releasing"
            if low == "restart safety":
                r.unlock()
                return "Restarting safety"
            if low == "quit":
                return None
            if low.startswith("popup") or low.startswith("addtolog") or low.startswith("setuserrole"):
                return "ok"
            if low.startswith("load"):
                return f"File not found: {line[4:].strip()}"
        return f"could not understand: '{line}'"

    # 30003
    def script(self, sock: socket.socket) -> None:
        """Programs (``def name():`` .. a top-level ``end``) and stand-alone script lines, linear time."""
        r = self.robot
        pending = ""
        prog: list[str] | None = None
        header = re.compile(r"\s*(def|sec)\s+\w+\s*\(\s*\)\s*:")
        while not r.stop_event.is_set():
            chunk = sock.recv(1 << 20)
            if not chunk:
                break
            lines = (pending + chunk.decode(errors="replace")).split("\n")
            pending = lines.pop()
            for line in lines:
                if prog is None:
                    if header.match(line):
                        prog = [line]
                    elif line.strip():
                        self.log.write("script_line", text=line.strip()[:2000])
                    continue
                prog.append(line)
                if line.rstrip() == "end":              # "end" at column 0 closes the program
                    r.receive_program("\n".join(prog) + "\n")
                    prog = None
        if prog or pending.strip():
            self.log.write("script_line", text=("\n".join(prog or []) + pending).strip()[:2000], incomplete=True)

    # 30002
    def secondary(self, sock: socket.socket) -> None:
        while not self.robot.stop_event.is_set():
            chunk = sock.recv(65536)
            if not chunk:
                return
            self.log.write("secondary_script", size=len(chunk), text=chunk[:500].decode(errors="replace"))

    # control channel
    def control(self, sock: socket.socket) -> None:
        r = self.robot
        f = sock.makefile("rwb", buffering=0)
        for raw in f:
            line = raw.decode(errors="replace").strip()
            if not line:
                continue
            cmd, _, arg = line.partition(" ")
            reply: dict = {"ok": True}
            try:
                if cmd == "ping":
                    pass
                elif cmd == "status":
                    reply["status"] = r.status()
                elif cmd == "faults":
                    r.set_faults(json.loads(arg) if arg else {})
                elif cmd == "clear_faults":
                    r.clear_faults()
                elif cmd == "protective_stop":
                    r.protective_stop("control channel")
                elif cmd == "emergency_stop":
                    r.emergency_stop("control channel", arg or None)
                elif cmd == "unlock":
                    r.unlock()
                elif cmd == "stall":
                    with r.lock:
                        r.stall_at = time.monotonic() + (float(arg) if arg else 0.0)
                elif cmd == "unstall":
                    with r.lock:
                        r.stall_at = None
                        if r.stalled_logged:
                            r.stalled_logged = False
                            r.log.write("state", what="stream_resumed")
                elif cmd == "drop":
                    r.drop("control channel")
                elif cmd == "restore":
                    r.restore()
                elif cmd == "mark":
                    r.log.write("mark", text=arg)
                elif cmd == "quit":
                    f.write(b'{"ok": true}\n')
                    r.stop_event.set()
                    return
                else:
                    reply = {"ok": False, "error": f"unknown command {cmd!r}"}
            except Exception as e:  # noqa: BLE001 - report any error to the caller
                reply = {"ok": False, "error": repr(e)}
            f.write(json.dumps(reply).encode() + b"\n")

    def close(self) -> None:
        for s in self.listeners.values():
            try:
                s.close()
            except OSError:
                pass


def tick_loop(robot: FakeUR) -> None:
    nxt = time.monotonic()
    while not robot.stop_event.is_set():
        nxt += TICK_S
        now = time.monotonic()
        if nxt < now - TICK_S:
            nxt = now
        if nxt > now:
            time.sleep(nxt - now)
        try:
            robot.tick()
        except Exception as e:  # noqa: BLE001 - keep the controller alive, but say why
            robot.log.write("internal_error", error=repr(e))


def parent_watch(robot: FakeUR, ppid: int) -> None:
    while not robot.stop_event.wait(0.25):
        try:
            os.kill(ppid, 0)
        except ProcessLookupError:
            robot.log.write("state", what="parent_gone", ppid=ppid)
            robot.stop_event.set()
            return
        except PermissionError:
            pass
        if os.getppid() != ppid and ppid == ORIGINAL_PPID:
            robot.log.write("state", what="parent_gone", ppid=ppid)
            robot.stop_event.set()
            return


ORIGINAL_PPID = os.getppid()
DUMP_DIR: str | None = None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Fake UR controller for ur_rtde contract tests (127.0.0.1 only).")
    ap.add_argument("--log", required=True, help="JSON-lines log of commands and state transitions")
    ap.add_argument("--faults", default="{}", help="JSON object of fault switches (see the module doc)")
    ap.add_argument("--control-port", type=int, default=None, help="line-based control channel port (0 = any)")
    ap.add_argument("--version", default="5.11.0.108249", help="controller (PolyScope) version a.b.c.d")
    ap.add_argument("--parent-pid", type=int, default=ORIGINAL_PPID, help="exit when this process is gone")
    ap.add_argument("--dump-scripts", default=None, help="directory to save every uploaded script in")
    args = ap.parse_args(argv)
    global DUMP_DIR
    DUMP_DIR = args.dump_scripts
    faults = json.loads(args.faults) if args.faults else {}
    if not isinstance(faults, dict):
        ap.error("--faults must be a JSON object")
    version = tuple(int(x) for x in args.version.split("."))
    if len(version) != 4:
        ap.error("--version must be a.b.c.d")
    log = JsonLog(args.log, time.monotonic())
    robot = FakeUR(log, faults, version)
    log._t0 = robot.t0
    servers = Servers(robot, log, args.control_port)

    def on_signal(signum, frame):
        robot.stop_event.set()
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    threading.Thread(target=tick_loop, args=(robot,), daemon=True).start()
    threading.Thread(target=parent_watch, args=(robot, args.parent_pid), daemon=True).start()
    log.write("ready", pid=os.getpid(), ports=servers.ports, version=args.version, faults=faults)
    while not robot.stop_event.wait(0.2):
        pass
    servers.close()
    robot.drop("shutdown")
    log.write("state", what="exit")
    return 0


if __name__ == "__main__":
    sys.exit(main())
