"""A joint path for a flange path that keeps the whole arm clear of its cell.

Used by the planner (:func:`planner.ur5_program.build_ur5_program`) and by the machine agent
before any motion (:mod:`machine_agent.verify`): one implementation.

Configuration choice: the IK chain (:func:`planner.ur5.preflight`) starts on the branch nearest
the start configuration (for table work the default start is elbow up), and follows it (a
branch change inside the path is a joint jump and fails). The chosen path, with every motion
between its configurations sampled (:func:`planner.arm.sweep`, the joint move from the start
included), is then checked link by link against the whole cell and the part printed so far
(:meth:`planner.arm.Cell.clearance_of`). When a link comes too near anything, the branch it
was on is dropped for the whole path and the chain is chosen again from the start; when no
branch is left, or the remaining ones fail the preflight, the path is refused with the
first collision found: its waypoint, layer, link and what it would hit.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial.transform import Rotation

from . import ur5
from .arm import Cell, Clearance, Printed, sweep
from .parallel import thread_count, thread_map

#: waypoints solved per inverse-kinematics batch
IK_CHUNK = 20_000
#: the robot moves between waypoints in straight lines (moveL, servoL), so the joints between two
#: waypoints are those of the poses along the line: a path is solved at least this densely (mm,
#: degrees). Two far-apart waypoints whose joints differ by more than ``max_joint_step`` are then
#: a configuration flip only when the poses between them show one
DENSE_MM = 5.0
DENSE_DEG = 2.0


def branch_name(k: int) -> str:
    """Words for IK solution index k (only the elbow word has a fixed meaning for table work)."""
    return f"branch {k} ({['q5 >= 0', 'q5 < 0'][(k >> 1) & 1]}, {['q3 >= 0', 'q3 < 0'][k & 1]})"


@dataclass
class JointPath:
    """Result of :func:`plan_joint_path`.

    ``ok``; ``q`` (n, 6) the joint path (rad) when ok; ``reason`` "" or a preflight reason or
    ``arm_collision``; ``message`` one sentence; ``waypoint``/``link``/``what`` of the failure;
    ``clearance`` of the checked (swept) configurations and ``index`` the waypoint each belongs
    to; ``dropped`` the branches given up and why; ``preflight`` the last preflight (None if
    the collision check failed it).
    """

    ok: bool
    q: np.ndarray | None = None
    reason: str = ""
    message: str = ""
    waypoint: int | None = None
    link: str | None = None
    what: str | None = None
    clearance: Clearance | None = None
    index: np.ndarray | None = None
    dropped: list[dict] = field(default_factory=list)
    preflight: ur5.Ur5Preflight | None = None
    measures: dict | None = None
    joint_step: np.ndarray | None = None

    def report(self, layer: np.ndarray | None = None) -> dict:
        """The report's ``arm`` object: the smallest clearance per link and where it occurs."""
        c = self.clearance
        out = {"clearance_mm": c.cell.clearance, "self_clearance_mm": c.cell.self_clearance,
               "table_z_mm": c.cell.table_z, "checked_configurations": int(len(c.distance)),
               "links": c.per_link(self.index, None if layer is None else layer[self.index]),
               "capsules": [{"name": k.name, "radius_mm": k.radius} for k in c.cell.links],
               "obstacles": [s.name for s in c.cell.solids],
               "branches_dropped": self.dropped}
        if self.q is not None and len(self.q):
            F = ur5.fk_all(self.q[[0]], c.cell.dh)[0]
            out["elbow_above_shoulder_mm"] = round(float(F[2, 2, 3] - F[1, 2, 3]), 1)
        return out


def branch_of(T_flange: np.ndarray, q: np.ndarray, dh: ur5.Ur5Dh = ur5.UR5) -> int:
    """The IK solution index of configuration q at flange pose T (nearest modulo 2 pi)."""
    sols, valid = ur5.ik(T_flange, dh, q6_ref=ur5.wrap_to_pi(q[5]))
    d = np.where(valid, np.linalg.norm(ur5.wrap_to_pi(sols - q), axis=1), np.inf)
    return int(np.argmin(d))


class DensePath:
    """The flange path (n, 4, 4) with poses inserted along every segment longer than DENSE_MM or
    turning by more than DENSE_DEG (positions linear, rotations slerped), built slice by slice
    when indexed (a million-waypoint path is not held twice). ``owner[j]`` is the waypoint whose
    incoming segment dense pose j lies on (a waypoint owns itself), ``at[i]`` is waypoint i's
    index in the dense path; its pose there is the original, bit for bit. ``dense`` tells whether
    any pose was inserted (else the path is ``flange`` itself)."""

    def __init__(self, flange: np.ndarray) -> None:
        self.flange = flange = np.asarray(flange, float)
        n = len(flange)
        ident = np.arange(n)
        self.owner, self.at, self.dense = ident, ident, False
        if n < 2:
            return
        pos = flange[:, :3, 3]
        dist = np.linalg.norm(np.diff(pos, axis=0), axis=1)
        rot = Rotation.from_matrix(flange[:, :3, :3])
        rel = (rot[:-1].inv() * rot[1:]).as_rotvec()
        turn = np.degrees(np.linalg.norm(rel, axis=1))
        steps = np.maximum(np.ceil(dist / DENSE_MM), np.ceil(turn / DENSE_DEG)).astype(np.int64).clip(min=1)
        if np.all(steps == 1):
            return
        self.dense = True
        self._counts = counts = np.r_[1, steps]      # dense poses per waypoint: its segment's, itself last
        self.owner = np.repeat(ident, counts)
        self.at = np.cumsum(counts) - 1
        self._rot = rot
        self._seg = np.r_[np.zeros((1, 3)), rel]     # the rotation into each waypoint from the one before

    def __len__(self) -> int:
        return len(self.owner)

    def __getitem__(self, key) -> np.ndarray:
        """Dense poses ``key`` (an index or a slice): (4, 4) or (k, 4, 4)."""
        if not self.dense:
            return self.flange[key]
        j = np.arange(len(self))[key]
        one = j.ndim == 0
        j = np.atleast_1d(j)
        owner, counts = self.owner[j], self._counts[self.owner[j]]
        f = (j - (self.at - self._counts + 1)[owner] + 1) / counts
        prev = np.maximum(owner - 1, 0)
        pos = self.flange[:, :3, 3]
        out = np.tile(np.eye(4), (len(j), 1, 1))
        out[:, :3, 3] = pos[prev] + f[:, None] * (pos[owner] - pos[prev])
        out[:, :3, :3] = (self._rot[prev] * Rotation.from_rotvec(f[:, None] * self._seg[owner])).as_matrix()
        own = self.at[owner] == j                    # the waypoints themselves: the originals
        out[own] = self.flange[owner[own]]
        return out[0] if one else out


def densify(flange: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:class:`DensePath` as arrays: ``(dense (m, 4, 4), owner (m,), at (n,))``."""
    d = DensePath(flange)
    return d[:], d.owner, d.at


def plan_joint_path(flange: np.ndarray, q_start, cal, cell: Cell, layer: np.ndarray,
                    printed: Printed | None = None, describe=None, start_move: bool = True) -> JointPath:
    """A joint path through ``flange`` (n, 4, 4) mm from ``q_start`` with ``cal``'s limits and
    thresholds, every link clear of ``cell`` and of ``printed`` (see the module docstring).
    ``layer`` (n,) is each waypoint's layer; ``describe(i)`` may name waypoint i in messages;
    ``start_move``: check the joint move from ``q_start`` to the first waypoint too (the agent
    checks its own first motions separately).

    The path is solved on its dense form (:func:`densify`: the poses the straight moves pass
    through); the result speaks of the given waypoints: ``q`` at them, ``joint_step`` the largest
    step on the way to each, ``measures`` the smallest along it, ``waypoint`` and ``index`` the
    waypoint moved to. ``preflight`` is the dense path's."""
    layer = np.asarray(layer)
    name = describe or (lambda i: f"waypoint {i} (layer {int(layer[i])})")
    dense = DensePath(flange)
    owner, at = dense.owner, dense.at
    if not dense.dense:
        return _plan_joint_path(dense.flange, q_start, cal, cell, layer, printed, name, start_move)

    between = np.ones(len(dense), bool)
    between[at] = False
    jp = _plan_joint_path(dense, q_start, cal, cell, layer[owner], printed, lambda j: name(int(owner[j])),
                          start_move, between)
    if jp.waypoint is not None:
        jp.waypoint = int(owner[jp.waypoint])
    if jp.index is not None:
        jp.index = owner[jp.index]
    for d in jp.dropped:
        d["waypoint"] = int(owner[d["waypoint"]])
    if jp.q is not None:
        first = at - np.r_[1, np.diff(at)] + 1
        jp.joint_step = np.maximum.reduceat(np.nan_to_num(jp.joint_step, nan=-np.inf), first)
        jp.joint_step[~np.isfinite(jp.joint_step)] = np.nan
        jp.measures = {k: np.minimum.reduceat(v, first) for k, v in jp.measures.items()}
        jp.q = jp.q[at]
    return jp


def _plan_joint_path(flange: np.ndarray, q_start, cal, cell: Cell, layer: np.ndarray,
                     printed: Printed | None, name, start_move: bool,
                     between: np.ndarray | None = None) -> JointPath:
    """:func:`plan_joint_path` on a path as given; ``between`` marks the poses that lie on the
    way to a waypoint (named "on the way to" it)."""
    on_way = (lambda i: False) if between is None else (lambda i: bool(between[i]))
    limits = None if cal.joint_limits is None else np.asarray(cal.joint_limits, float)
    q_start = np.asarray(q_start, float)
    if start_move:                                     # the start itself must be clear
        c0 = cell.clearance_of(q_start[None])
        if not c0.ok[0]:
            j = int(np.argmin(c0.distance[0]))
            return JointPath(False, reason="arm_collision", waypoint=0, link=cell.names[j],
                             what=cell.obstacle_names[int(c0.what[0, j])], clearance=c0, index=np.zeros(1, int),
                             message=f"the start configuration q_start {np.round(q_start, 4).tolist()} rad: "
                                     f"{c0.describe(0, j)}; give the cell a start pose clear of it")
    allowed = list(range(8))
    dropped: list[dict] = []
    first_hit: JointPath | None = None
    while True:
        qs, steps, meas = [], [], {"wrist": [], "elbow": [], "shoulder": []}
        q_prev = q_start
        failed = None
        starts = range(0, len(flange), IK_CHUNK)          # chunks bound the IK's temporaries
        # on threads (-j N) the chunks' IK is solved ahead, the chain through them stays in order
        # (a chunk's poses are built once: a DensePath makes them on indexing)
        ahead = (thread_map(lambda a: _solve_chunk(flange[a:a + IK_CHUNK], limits, q_start[5]), starts, ahead=1)
                 if thread_count() > 1 else ((flange[a:a + IK_CHUNK], None) for a in starts))
        for a, (T, solved) in zip(starts, ahead):
            pf = ur5.preflight(T, q_prev, limits=limits, min_wrist=cal.min_wrist,
                               min_elbow=cal.min_elbow, min_shoulder_mm=cal.min_shoulder_mm,
                               max_joint_step=cal.max_joint_step, branches=allowed, solved=solved)
            if not pf.all_ok:
                j = int(pf.first_failure)
                i = a + j
                # the preflight counts waypoints from its chunk's start: name the one before instead
                detail = re.sub(r"from waypoint \d+", "from the pose before", pf.describe(j).split(": ", 1)[-1])
                failed = JointPath(False, reason=str(pf.reason[j]), waypoint=i, preflight=pf,
                                   message=("on the way to " if on_way(i) else "") + f"{name(i)}: " + detail
                                           + _tail(pf),
                                   dropped=dropped)
                break
            qs.append(pf.q)
            steps.append(pf.joint_step)
            for k in meas:
                meas[k].append(pf.measures[k])
            q_prev = pf.q[-1]
        ahead.close()                                  # a failure stops what was solved ahead
        if failed is not None:
            if first_hit is not None:                  # the other branches fail the preflight
                first_hit.message += f"; without {', '.join(str(d['branch']) for d in dropped)} " \
                                     f"the preflight fails: {failed.message}"
                return first_hit
            return failed
        q = np.vstack(qs) if qs else np.zeros((0, 6))
        Q, I = sweep(q, q_start if start_move else None)
        cl = cell.clearance_of(Q, layer[I], printed, stop_at_failure=True)
        hit = cl.first_failure()
        if hit is None:
            return JointPath(True, q=q, clearance=cl, index=I, dropped=dropped,
                             measures={k: np.concatenate(v) for k, v in meas.items()},
                             joint_step=np.concatenate(steps))
        s, j = hit
        i = int(I[s])
        k = branch_of(flange[i], q[i], cell.dh)
        moving = "on the way to " if on_way(i) or not np.allclose(Q[s], q[i]) else "at "
        msg = f"{moving}{name(i)}: {cl.describe(s, j)}"
        dropped.append({"branch": k, "waypoint": i, "layer": int(layer[i]), "link": cell.names[j],
                        "what": cell.obstacle_names[int(cl.what[s, j])], "message": msg})
        if first_hit is None:
            first_hit = JointPath(False, reason="arm_collision", waypoint=i, link=cell.names[j],
                                  what=cell.obstacle_names[int(cl.what[s, j])], clearance=cl, index=I,
                                  message=msg + " (IK " + branch_name(k) + ")", dropped=dropped)
        allowed = [b for b in allowed if b != k]
        rigid = bool(cell.flange_rigid[j]) and np.array_equal(Q[s], q[i])
        if rigid and len(dropped) == 1:
            # at a pose of the path itself (not a joint-space blend between two) a link that moves
            # with the flange is where the pose puts it in every IK branch: none can keep it clear
            first_hit.message += (f"; the {cell.names[j]} moves with the flange, so every IK branch puts it "
                                  "in the same place there")
            return first_hit
        if rigid or not allowed:
            others = "; ".join(f"{branch_name(d['branch'])}: the {d['link']} at waypoint {d['waypoint']} "
                               f"(the {d['what']})" for d in dropped[1:])
            if rigid:
                others += (f", which moves with the flange: every IK branch puts it in the same place at "
                           f"waypoint {i}")
            first_hit.message += "; no IK branch keeps every link clear" + (f" ({others})" if others else "")
            return first_hit


def _solve_chunk(T: np.ndarray, limits, q6_ref: float):
    return T, ur5.solve_poses(T, limits, q6_ref=q6_ref)


def _tail(pf: ur5.Ur5Preflight) -> str:
    vals, cnt = np.unique(pf.reason[pf.reason != ""], return_counts=True)
    return ("; failing waypoints: " + ", ".join(f"{v} {c}" for v, c in zip(vals, cnt))) if len(vals) else ""


def check_configurations(q: np.ndarray, cell: Cell, layer: np.ndarray | None = None,
                         printed: Printed | None = None, q_before=None) -> tuple[Clearance, np.ndarray]:
    """Clearance of given configurations (e.g. a program's planned joints, or a joint move's
    samples) with the motions between them swept; returns (clearance, waypoint index)."""
    Q, I = sweep(np.asarray(q, float), q_before)
    return cell.clearance_of(Q, None if layer is None else np.asarray(layer)[I], printed), I
