"""Executing a verified program on the robot, layer by layer, with the journal as the record.

For each layer: journal ``layer_started`` → its motions (travels with the extruder off;
each printed loop as one blended path at per-segment speeds with the extruder at a constant
rate, see :mod:`machine_agent.motion`) → journal ``layer_done`` → progress to the service.
A layer ends at clearance (the plan's retract), so pauses and resumes happen there.

On any driver fault (protective or emergency stop, lost connection, script stopped, a
refused command) the extruder is stopped, the journal records where (layer and motion
index), and the run ends ``aborted``: nothing moves again until an operator acts. A lost
lease or an operator's cancel stops the run at the next motion boundary the same way.
"""
from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .config import AgentConfig
from .driver import DriverError
from .journal import Journal
from .motion import PrintLoop, Travel, layer_motions
from .program import UrProgram

log = logging.getLogger("hollowprint.agent")


@dataclass
class Outcome:
    status: str                       # done, aborted, interrupted
    layers_done: int
    reason: str | None = None
    detail: dict = field(default_factory=dict)


class Controls:
    """Flags set from the lease thread (operator commands, a lost lease), read between motions."""

    def __init__(self) -> None:
        self.cancel = threading.Event()
        self.paused = threading.Event()
        self.lost = threading.Event()
        self.why = ""

    def command(self, cmd: str | None) -> None:
        if cmd == "cancel":
            self.why = "cancelled by an operator"
            self.cancel.set()
        elif cmd == "pause":
            self.paused.set()
        elif cmd == "resume":
            self.paused.clear()


class Executor:
    def __init__(self, driver, extruder, journal: Journal, cfg: AgentConfig,
                 progress: Callable[[int, dict], str | None],
                 paused: Callable[[bool, int], None] | None = None) -> None:
        self.driver, self.extruder, self.journal, self.cfg = driver, extruder, journal, cfg
        self.progress = progress
        self.paused = paused                       # told (True, layer) on holding, (False, layer) on going on
        self.controls = Controls()

    def _stop_everything(self) -> None:
        try:
            self.extruder.stop()
        except Exception as exc:                       # keep going: the robot must stop too
            log.error("extruder stop failed: %s", exc)
        try:
            self.driver.stop()
        except Exception as exc:
            log.error("robot stop failed: %s", exc)

    def run(self, job_id: str, token: str, prog: UrProgram, q: np.ndarray, from_layer: int,
            lift: np.ndarray | None = None) -> Outcome:
        """``q``: the verified joint solutions of the waypoints from ``from_layer`` on; ``lift``:
        the verified retract pose (m) that starts the run (see :func:`verify.plan_lift`)."""
        m = self.cfg.motion
        layers = [int(k) for k in prog.layers if k >= from_layer]
        done = from_layer
        where = {"layer": from_layer, "motion": -1}
        current = None                              # the motion under way (to locate a fault)
        try:
            st = self.driver.status()
            if not st.ok_to_move:
                return Outcome("aborted", done, "robot_not_ready", {"status": st.__dict__})
            # a safe start: the nozzle is the controller's TCP; it retracts straight along its own
            # axis (it may be resting on the part after a stop), then a joint move takes it to the
            # first waypoint of the first layer, which lies at clearance (the plan's
            # rotate/travel point above both planes)
            tool = np.asarray(self.cfg.calibration.tool_offset, float)
            self.driver.set_tcp(np.concatenate([tool[:3] / 1000.0, tool[3:]]))
            if lift is not None:
                self.driver.move_l(lift, m.approach_speed, m.acceleration)
            self.driver.move_j(q[0], m.joint_speed, 1.0)
            for k in layers:
                where = {"layer": k, "motion": -1}
                seg = prog.segment_of(k)
                tag = {} if seg is None else {"segment": seg}
                self.journal.append(job_id, "layer_started", k, token=token, **tag)
                motions = list(layer_motions(prog, k, m.max_speed))
                for i, mot in enumerate(motions):
                    where["motion"] = i
                    current = mot
                    self._check()
                    if i == len(motions) - 1:
                        # from here the layer may end complete without the journal hearing of it
                        # (the robot finishes a sent path by itself): a crash from now on leaves
                        # the layer uncertain, and the resume asks an operator (never repeats it)
                        self.journal.append(job_id, "layer_started", k, token=token, last_motion=i, **tag)
                    if isinstance(mot, Travel) and len(mot.poses) == 1:
                        self.driver.move_l(mot.poses[0], min(mot.speed, m.max_speed), m.acceleration)
                    elif isinstance(mot, Travel):
                        self.driver.move_path(mot.poses, min(mot.speed, m.max_speed), m.acceleration, 0.0)
                    elif isinstance(mot, PrintLoop):
                        # the rate is set while the nozzle stands still; the feed starts once the
                        # controller has the path under way (no dwell during its upload) and stops
                        # as soon as the motion is seen ended (before the arrival checks)
                        self.extruder.prepare(mot.rate, mot.filament)
                        self.driver.move_path(mot.poses, mot.speeds, m.acceleration, m.blend,
                                              on_start=lambda mot=mot: self.extruder.start(mot.rate, mot.filament),
                                              on_end=self.extruder.stop)
                self.journal.append(job_id, "layer_done", k, token=token)
                done = k + 1
                self.controls.command(self.progress(done, {"layer": k, **tag}))
                self._pause_point(done)
            # layers after the last one with waypoints print nothing (a pointed top): the plan is done
            done = max(done, int(prog.header.get("layer_count") or done))
            self.journal.append(job_id, "finished", done, token=token)
            return Outcome("done", done)
        except _Stop as s:
            self._stop_everything()
            self.journal.append(job_id, "aborted", where["layer"], token=token, reason=s.reason, motion=where["motion"])
            return Outcome("aborted", done, s.reason, dict(where))
        except DriverError as exc:
            self._stop_everything()
            where.update(self._locate(prog, current))
            self.journal.append(job_id, "aborted", where["layer"], token=token, reason=exc.kind,
                                message=str(exc), motion=where["motion"], segment=where.get("segment"))
            log.error("job %s aborted at layer %s motion %s: %s (%s)", job_id, where["layer"], where["motion"],
                      exc.kind, exc)
            return Outcome("aborted", done, exc.kind, {**where, "message": str(exc)})
        except Exception as exc:                      # extruder, a bug: stop first, then report
            self._stop_everything()
            self.journal.append(job_id, "aborted", where["layer"], token=token, reason="agent_error",
                                message=repr(exc), motion=where["motion"])
            log.exception("job %s aborted by an agent error", job_id)
            return Outcome("aborted", done, "agent_error", {**where, "message": repr(exc)})

    def _locate(self, prog: UrProgram, mot) -> dict:
        """Where the robot stopped within the motion under way: the program's waypoint index
        ``segment`` of the segment (previous waypoint → it) nearest the TCP, and the TCP (mm,
        base frame). Best effort: empty when the robot cannot be read (a lost link)."""
        if mot is None:
            return {}
        try:
            tcp = np.asarray(self.driver.tcp_pose(), float)[:3] * 1000.0
        except Exception:                              # noqa: BLE001 - the link may be gone
            return {}
        first = int(mot.first)
        pts = prog.tcp[max(first - 1, 0):first + len(mot.poses), :3]
        if len(pts) < 2:
            return {"segment": first, "tcp_mm": np.round(tcp, 3).tolist()}
        a, b = pts[:-1], pts[1:]
        ab = b - a
        t = np.clip(np.einsum("ij,ij->i", tcp - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-18), 0.0, 1.0)
        dist = np.linalg.norm(a + t[:, None] * ab - tcp, axis=1)
        j = int(np.argmin(dist))
        return {"segment": max(first - 1, 0) + j + 1, "off_path_mm": round(float(dist[j]), 3),
                "tcp_mm": np.round(tcp, 3).tolist()}

    def _check(self) -> None:
        c = self.controls
        if c.lost.is_set():
            raise _Stop("lease_lost")
        if c.cancel.is_set():
            raise _Stop("cancelled")

    def _pause_point(self, layer: int) -> None:
        held = False
        while self.controls.paused.is_set():
            if not held and self.paused is not None:
                held = True
                self.paused(True, layer)
            self._check()
            time.sleep(0.2)
        if held and self.paused is not None:
            self.paused(False, layer)
        self._check()


class _Stop(Exception):
    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason
