"""Checks before any motion: the plan fits this robot, its limits and its state.

* the program was planned for this robot's calibration (mount, plate pose, tool offset);
* every waypoint (from ``from_layer`` on) has an inverse-kinematics solution inside this
  robot's joint limits, clear of singularities, with no joint jump, and the whole arm — every
  link's capsule, the motions between waypoints swept — keeps clear of this robot's cell and of
  the part printed so far (:func:`planner.arm_path.plan_joint_path`, run again here on the
  agent's own calibration and cell: the same code as the planner's);
* the program's own joint values (what the plan was checked with) keep the arm clear too and
  lie on the branch the robot will follow from where it stands: a tampered program, or one
  planned for another arm configuration, is refused;
* the first motions — the retract along the nozzle and the joint move to the first waypoint —
  keep the nozzle above the print and every link clear of the cell;
* every commanded TCP speed is within the agent's ``motion.max_speed``;
* the robot's mode and safety status allow motion (checked by the executor right before it
  moves, through the driver).

Each failure raises :class:`Refused` with a stable ``code`` that the agent reports as the
abort reason; nothing has moved at that point.
"""
from __future__ import annotations

import numpy as np

from planner import ur5
from planner.arm import Cell, Printed
from planner.arm_path import check_configurations, plan_joint_path
from planner.machine_config import Ur5Calibration
from planner.toolpath_model import DEPOSITS, deposits

from .program import UrProgram

CAL_TOL_MM, CAL_TOL_RAD = 1e-3, 1e-6
#: the robot's own joint path and the program's planned joints may differ this much (rad) per joint
BRANCH_TOL_RAD = 0.05


class Refused(Exception):
    def __init__(self, code: str, message: str) -> None:
        super().__init__(message)
        self.code, self.message = code, message


def check_calibration(prog: UrProgram, cal: Ur5Calibration) -> None:
    planned = prog.header.get("calibration") or {}
    if planned.get("mount") != cal.mount:
        raise Refused("calibration_mismatch", f"the plan is for mount {planned.get('mount')!r}, this robot is "
                                              f"{cal.mount!r}: re-plan with this machine's configuration")
    for name in ("plate_pose", "tool_offset") + (("nozzle_pose",) if cal.mount == "part_on_robot" else ()):
        a = np.asarray(planned.get(name, [np.nan] * 6), float)
        b = np.asarray(getattr(cal, name), float)
        if a.shape != (6,) or np.any(np.abs(a[:3] - b[:3]) > CAL_TOL_MM) or np.any(np.abs(a[3:] - b[3:]) > CAL_TOL_RAD):
            raise Refused("calibration_mismatch", f"the plan's {name} {a.tolist()} differs from this robot's "
                                                  f"{b.tolist()}: re-plan with this machine's configuration")


def cell_of(cal: Ur5Calibration) -> Cell:
    return Cell.from_calibration(cal)


def printed_of(prog: UrProgram) -> Printed:
    """The part a program deposits, from its print moves (see :class:`planner.arm.Printed`)."""
    return Printed.from_tcp(ur5.pose_to_matrix(prog.tcp), prog.kind, prog.layer, DEPOSITS)


def _refuse_clearance(prog: UrProgram, cl, index, what: str, offset: int = 0) -> None:
    hit = cl.first_failure()
    if hit is None:
        return
    s, j = hit
    i = int(index[s]) + offset
    raise Refused("arm_collision", f"{what}: at waypoint {i} (layer {int(prog.layer[min(i, len(prog) - 1)])}) "
                                   f"{cl.describe(s, j)}; nothing has moved")


def check_reach(prog: UrProgram, cal: Ur5Calibration, q_now: np.ndarray, from_layer: int = 0,
                printed: Printed | None = None) -> np.ndarray:
    """Plan this robot's joint path for every waypoint from ``from_layer`` on, on the plan's IK
    branch, the whole arm checked against the cell; returns the joint solutions (rad).
    ``q_now`` is where the robot stands (used as the branch reference only if the program's
    joint values are unusable)."""
    start = int(np.searchsorted(prog.layer, from_layer, side="left"))
    if start >= len(prog):
        raise Refused("nothing_to_do", f"the program has no waypoint at or after layer {from_layer}")
    if cal.mount != "nozzle_on_robot":
        raise Refused("mount_unsupported", "the agent executes nozzle_on_robot programs only")
    T_tcp = ur5.pose_to_matrix(prog.tcp[start:])
    T_tool = ur5.pose_to_matrix(np.asarray(cal.tool_offset, float))
    flange = ur5.flange_from_tcp(T_tcp, T_tool)
    cell = cell_of(cal)
    printed = printed_of(prog) if printed is None else printed
    layer = prog.layer[start:]
    # the chain follows the plan's own branch (its joint values at the first waypoint), whatever
    # the robot's pose now: the move from there is check_approach's (after the lift)
    ref = prog.q[start] if np.all(np.isfinite(prog.q[start])) else q_now
    path = plan_joint_path(flange, ref, cal, cell, layer, printed,
                           describe=lambda i: f"waypoint {i + start} (layer {int(layer[i])})", start_move=False)
    if not path.ok:
        code = "arm_collision" if path.reason == "arm_collision" else "unreachable"
        raise Refused(code, f"the robot-side check fails at {path.message}")
    return path.q


def check_planned_arm(prog: UrProgram, cal: Ur5Calibration, q: np.ndarray, from_layer: int = 0,
                      printed: Printed | None = None) -> None:
    """The program's own joint values from ``from_layer`` on keep every link clear of this cell
    (motions between them swept), and the robot's joint path ``q`` (from :func:`check_reach`)
    follows the same IK branch: otherwise the plan's checks describe another motion."""
    start = int(np.searchsorted(prog.layer, from_layer, side="left"))
    planned = prog.q[start:]
    cl, index = check_configurations(planned, cell_of(cal), prog.layer[start:],
                                     printed_of(prog) if printed is None else printed)
    _refuse_clearance(prog, cl, index, "the program's own joint values would hit the cell", start)
    dev = np.abs(ur5.wrap_to_pi(np.asarray(q, float) - planned)).max(axis=1)
    if len(dev) and dev.max() > BRANCH_TOL_RAD:
        i = int(np.argmax(dev > BRANCH_TOL_RAD))
        raise Refused("configuration_mismatch",
                      f"from where the robot stands it would reach waypoint {i + start} (layer "
                      f"{int(prog.layer[i + start])}) in another arm configuration than the plan's (joints differ by up "
                      f"to {np.degrees(dev[i]):.1f}°): jog the robot to the plan's start configuration "
                      f"{np.round(planned[0], 4).tolist()} rad and resume")


def check_speeds(prog: UrProgram, max_speed_m_s: float) -> None:
    worst = float(prog.speed.max()) / 1000.0
    if worst > max_speed_m_s + 1e-12:
        i = int(np.argmax(prog.speed))
        raise Refused("speed_limit", f"waypoint {i} asks for {worst:.3f} m/s; this robot allows {max_speed_m_s} m/s")


def plan_lift(cal: Ur5Calibration, q_now: np.ndarray, lift_mm: float,
              steps: int = 8) -> tuple[np.ndarray, np.ndarray] | None:
    """The first motion of every run: a straight retract of the nozzle by ``lift_mm`` along its
    own axis (the TCP's -z, away from the part it may be touching after a stop), checked with
    the robot-side preflight at ``steps`` points along the way. Returns the lifted TCP pose
    (m, rad, base frame) for a linear move and the joints there (rad), or None when
    ``lift_mm`` is 0."""
    if lift_mm <= 0:
        return None
    T_tool = ur5.pose_to_matrix(np.asarray(cal.tool_offset, float))
    T_tcp = ur5.fk(np.asarray(q_now, float)) @ T_tool
    along = np.linspace(0.0, lift_mm, steps + 1)[1:]
    T_path = np.repeat(T_tcp[None], steps, axis=0)
    T_path[:, :3, 3] -= along[:, None] * T_tcp[:3, 2]
    pf = ur5.preflight(ur5.flange_from_tcp(T_path, T_tool), q_now, cal.joint_limits, min_wrist=cal.min_wrist,
                       min_elbow=cal.min_elbow, min_shoulder_mm=cal.min_shoulder_mm,
                       max_joint_step=cal.max_joint_step)
    if not np.all(pf.ok):
        raise Refused("unreachable", f"the {lift_mm:g} mm retract along the nozzle from the robot's current pose "
                                     f"fails the preflight: {pf.message}; jog the robot clear and resume")
    cl, _ = check_configurations(pf.q, cell_of(cal), q_before=np.asarray(q_now, float))
    hit = cl.first_failure()
    if hit is not None:
        raise Refused("arm_collision", f"the {lift_mm:g} mm retract along the nozzle from the robot's current pose: "
                                       f"{cl.describe(*hit)}; jog the robot clear and resume")
    return ur5.to_ur_pose_m(T_path[-1]), np.asarray(pf.q[-1], float)


def printed_top_plane(prog: UrProgram, cal: Ur5Calibration, from_layer: int) -> tuple[np.ndarray, float]:
    """``(n, d)``: the plane (base frame, mm) that everything printed before ``from_layer`` lies
    below, ``n·x <= d``. It is the plane of layer ``from_layer - 1``, whose print waypoints lie
    on it with the nozzle along -n (the planes never cross inside the part, so the part printed
    so far is the part below it); ``d`` is taken at its highest print waypoint. Before layer 0
    it is the plate (its +z)."""
    if from_layer <= 0:
        T = ur5.pose_to_matrix(np.asarray(cal.plate_pose, float))
        n = T[:3, 2]
        return n, float(n @ T[:3, 3])
    sel = np.flatnonzero((prog.layer == from_layer - 1) & deposits(prog.kind))
    if len(sel) == 0:
        sel = np.flatnonzero(prog.layer == from_layer - 1)
    if len(sel) == 0:
        raise Refused("program_invalid", f"layer {from_layer - 1} has no waypoints")
    n = -ur5.pose_to_matrix(prog.tcp[sel[0]])[:3, 2]
    return n, float(np.max(prog.tcp[sel, :3] @ n))


def check_approach(prog: UrProgram, cal: Ur5Calibration, q_from: np.ndarray, q_to: np.ndarray, from_layer: int,
                   margin_mm: float = 1.0, steps: int = 64, printed: Printed | None = None) -> float:
    """The joint move (UR ``moveJ``: linear in joint space) that takes the nozzle from the
    retracted pose to the first waypoint of ``from_layer`` must keep the nozzle tip above
    everything printed: at ``steps`` points of the joint path (forward kinematics with the tool
    offset), at least ``margin_mm`` above :func:`printed_top_plane`. Returns the smallest height
    (mm) found; raises :class:`Refused` (``unsafe_approach``) with where it dips. This guards a
    resume after an operator jogged the robot, a restart from anywhere, or a resume at a later
    layer than the one that was cut short. The same joint move keeps every link clear of the cell
    and of the part printed before ``from_layer`` (``arm_collision``)."""
    n, d = printed_top_plane(prog, cal, from_layer)
    T_tool = ur5.pose_to_matrix(np.asarray(cal.tool_offset, float))
    a = np.asarray(q_from, float)
    b = np.asarray(q_to, float)
    f = np.linspace(0.0, 1.0, steps + 1)
    tips = (ur5.fk(a[None] + f[:, None] * (b - a)[None]) @ T_tool)[:, :3, 3]
    h = tips @ n - d
    i = int(np.argmin(h))
    if h[i] < margin_mm:
        where = "where the nozzle is now" if i == 0 else f"{100 * f[i]:.0f} % along the joint move"
        raise Refused("unsafe_approach", f"the approach to layer {from_layer} would take the nozzle tip "
                                         f"{h[i]:.1f} mm from the top of the part printed so far ({where}; at least "
                                         f"{margin_mm:g} mm needed): jog the robot above the part and resume")
    samples = a[None] + f[:, None] * (b - a)[None]
    cl, _ = check_configurations(samples, cell_of(cal), np.full(len(samples), from_layer - 1),
                                 printed_of(prog) if printed is None else printed)
    hit = cl.first_failure()
    if hit is not None:
        s, j = hit
        raise Refused("arm_collision", f"the joint move to layer {from_layer}'s first waypoint, {100 * f[s]:.0f} % "
                                       f"along: {cl.describe(s, j)}; jog the robot clear and resume")
    return float(h[i])


def verify_program(prog: UrProgram, cal: Ur5Calibration, q_now: np.ndarray, max_speed_m_s: float,
                   from_layer: int = 0, printed: Printed | None = None) -> np.ndarray:
    check_calibration(prog, cal)
    check_speeds(prog, max_speed_m_s)
    printed = printed_of(prog) if printed is None else printed
    q = check_reach(prog, cal, np.asarray(q_now, float), from_layer, printed)
    check_planned_arm(prog, cal, q, from_layer, printed)
    return q
