"""The machine agent: register, recover, claim, verify, execute, report — and never print twice.

Start-up: the journal is read first. A job whose last run never recorded an end was cut
short by a crash; it is reported ``interrupted`` at its last completed layer and never
continued by itself. Then, in a loop: heartbeat, claim the next released job, download and
check its program (sha256, schema, calibration, reach, speed, robot state), execute it under
a renewed lease, and report ``done`` or ``aborted`` with the layer and the reason.
"""
from __future__ import annotations

import logging
import threading
import time
from pathlib import Path

from .client import ChecksumMismatch, ClaimedJob, LeaseLost, ServiceClient, ServiceError, ServiceUnavailable
from .config import AgentConfig
from .driver import DriverError
from .executor import Executor, Outcome
from .journal import Journal, JournalConflict
from .program import ProgramRejected, load_program
from .verify import Refused, check_approach, plan_lift, printed_of, verify_program

log = logging.getLogger("hollowprint.agent")
VERSION = "1.0"


class NeedsRestart(Exception):
    """The robot link can only be rebuilt by a new agent process (``hollowprint agent`` exits
    with status 75, EX_TEMPFAIL; its supervisor starts it again, and the journal carries over)."""


class _LeaseKeeper(threading.Thread):
    """Renews the claim every ``period`` s. While the service cannot be reached the robot keeps
    printing, but only as long as the lease lasts by the agent's own clock (counted from the
    *sending* of the last renewal that succeeded, less a margin): after that the service has
    made the job ``interrupted`` and it is no longer this robot's to print, so the run stops."""

    def __init__(self, client: ServiceClient, claim: ClaimedJob, period: float, ex: Executor) -> None:
        super().__init__(daemon=True, name="lease")
        self.client, self.claim, self.period, self.ex = client, claim, period, ex
        self.done = threading.Event()
        lease = float(claim.lease_seconds)
        self.lease_s = lease
        self.margin = min(5.0, 0.2 * lease)
        self.expires = time.monotonic() + lease - self.margin

    def run(self) -> None:
        while not self.done.wait(min(self.period, max(0.05, self.expires - time.monotonic()))):
            sent = time.monotonic()
            try:
                # a hanging call must not carry the robot past the lease: bound it by what is left
                left = max(0.5, min(10.0, self.expires - sent))
                self.ex.controls.command(self.client.renew(self.claim.id, self.claim.token, timeout=left))
                self.expires = sent + self.lease_s - self.margin
            except LeaseLost as exc:
                self.ex.controls.why = str(exc)
                self.ex.controls.lost.set()
                return
            except ServiceUnavailable as exc:        # keep printing while the lease lasts; retry
                if time.monotonic() >= self.expires:
                    self.ex.controls.why = (f"the service has not answered a renewal for {self.lease_s - self.margin:.0f} s "
                                            f"({exc}): the {self.lease_s:.0f} s lease has lapsed")
                    self.ex.controls.lost.set()
                    log.error("job %s: %s; stopping", self.claim.id, self.ex.controls.why)
                    return
                log.warning("lease renewal failed (%s); retrying", exc)


class Agent:
    def __init__(self, cfg: AgentConfig, driver, extruder, client: ServiceClient | None = None,
                 journal: Journal | None = None) -> None:
        self.cfg, self.driver, self.extruder = cfg, driver, extruder
        self.client = client or ServiceClient(cfg.service.url, cfg.service.api_key(), cfg.service.machine_id,
                                              cfg.service.timeout)
        self.journal = journal or Journal(cfg.agent.journal)
        self.stop = threading.Event()
        self._robot_problem: tuple[str, str] | None = None

    def close(self) -> None:
        for part in (self.extruder, self.driver, self.client, self.journal):
            try:
                part.close()
            except Exception as exc:                    # closing is best effort
                log.warning("closing %s: %s", type(part).__name__, exc)

    # ----------------------------------------------------------------- start-up
    def start(self) -> None:
        self.client.register(self.cfg.service.pool, {"agent": VERSION, "robot": self.cfg.robot.host,
                                                     "driver": self.cfg.robot.driver})
        self.recover()

    def recover(self) -> list[str]:
        """Report every job the journal shows cut short (the agent crashed mid-print)."""
        out = []
        for st in self.journal.unfinished():
            extra = {}
            where = "" if st.open_segment is None else f" (segment {st.open_segment})"
            if st.open_segment is not None:
                extra["segment"] = st.open_segment
            if st.last_motion_sent:
                k = st.open_layer
                reason = (f"agent restarted during the last motion of layer {k}{where}: the layer may be complete; "
                          f"look at the part and resume from layer {k} to print it again or from {k + 1} to skip it")
                extra["uncertain_layer"] = k
            elif st.open_layer is not None:
                reason = f"agent restarted; layer {st.open_layer}{where} was cut short"
            else:
                reason = "agent restarted"
            self.journal.append(st.job_id, "interrupted", st.layers_done, token=st.token, reason=reason,
                                open_layer=st.open_layer, **extra)
            out.append(st.job_id)
            log.warning("job %s: interrupted at layer %s (%s)", st.job_id, st.layers_done, reason)
        # every end journalled here and not yet acknowledged: the interruptions just found, and a
        # run whose end was journalled just before the agent stopped (it would otherwise stay
        # ``printing`` until its lease lapsed, then ``interrupted`` at a stale layer)
        for st in self.journal.unreported():
            end = st.end or {}
            detail = dict(end.get("detail") or {})
            outcome = {"finished": "done", "aborted": "aborted"}.get(end.get("kind"), "interrupted")
            reason = detail.pop("reason", None)
            if outcome == "aborted" and end.get("layer") is not None:
                detail.setdefault("layer", end["layer"])
            try:
                self.client.finish(st.job_id, st.token or "", outcome, layers_done=st.layers_done,
                                   reason=None if reason is None else str(reason)[:2000], detail=detail)
            except LeaseLost:
                pass                                  # the claim is gone (lease lapsed, or reported before)
            except ServiceError as exc:
                if isinstance(exc, ServiceUnavailable):
                    raise
                log.warning("could not report the end (%s) of job %s: %s", outcome, st.job_id, exc)
            self.journal.append(st.job_id, "reported", st.layers_done, token=st.token, outcome=outcome)
            if st.job_id not in out and outcome != "interrupted":
                log.warning("job %s: its end (%s) is reported after a restart", st.job_id, outcome)
        return out

    # ----------------------------------------------------------------- the robot
    def robot_ready(self) -> tuple[str, str] | None:
        """None when the robot may take a job; else ``(kind, message)`` of what forbids it.

        A lost link or a stopped control program is re-established here (connecting moves
        nothing). A protective or emergency stop, or an arm not powered, waits for the operator
        on the robot: the agent claims nothing until the robot reports itself ready again."""
        try:
            problem = self.driver.status().blocking_reason()
            if problem is not None and problem[0] in ("connection_lost", "script_stopped"):
                if getattr(self.driver, "needs_restart", False):
                    self.client.heartbeat("fault", info={"robot": problem[0], "message": "agent restarting"})
                    raise NeedsRestart(f"robot: {problem[1]}; this process abandoned a robot session and "
                                       "cannot connect again: exiting for a restart")
                log.warning("robot: %s; reconnecting", problem[1])
                self.driver.close()
                self.driver.connect()
                problem = self.driver.status().blocking_reason()
        except DriverError as exc:
            problem = (exc.kind, exc.message)
        if problem != self._robot_problem:
            if problem is None:
                log.info("robot ready")
            else:
                log.error("robot not ready (%s): %s; no job is claimed until it is", *problem)
        self._robot_problem = problem
        return problem

    # ----------------------------------------------------------------- one claim
    def run_once(self) -> Outcome | None:
        problem = self.robot_ready()
        if problem is not None:
            self.client.heartbeat("fault", info={"robot": problem[0], "message": problem[1][:500]})
            return None
        self.client.heartbeat("idle")
        claim = self.client.claim()
        if claim is None:
            return None
        jid, token = claim.id, claim.token
        self.journal.append(jid, "claimed", claim.resume_from, token=token)
        try:
            prog, q, lift = self._prepare(claim)
        except (Refused, ProgramRejected, ChecksumMismatch, JournalConflict) as exc:
            code = getattr(exc, "code", None) or type(exc).__name__
            msg = getattr(exc, "message", None) or str(exc)
            self.journal.append(jid, "aborted", claim.resume_from, token=token, reason=code, message=msg)
            self.client.finish(jid, token, "aborted", reason=f"{code}: {msg}"[:2000],
                               detail={"refused_before_motion": True, "code": code})
            self.journal.append(jid, "reported", claim.resume_from, token=token, outcome="aborted")
            log.error("job %s refused before any motion: %s: %s", jid, code, msg)
            return Outcome("aborted", claim.resume_from, code, {"refused_before_motion": True})
        ex = Executor(self.driver, self.extruder, self.journal, self.cfg,
                      progress=lambda n, d: self._progress(claim, n, d),
                      paused=lambda held, layer: self._beat("paused" if held else "printing", jid, layer))
        keeper = _LeaseKeeper(self.client, claim, self.cfg.agent.renew_seconds, ex)
        keeper.start()
        try:
            self.client.heartbeat("printing", jid, claim.resume_from)
            seg = prog.segment_of(claim.resume_from)
            if seg is not None:
                log.info("job %s: printing from layer %s, in segment %s of %s", jid, claim.resume_from, seg,
                         max(prog.header["layer_segments"]) + 1)
            out = ex.run(jid, token, prog, q, claim.resume_from, lift)
            if out.reason == "lease_lost":
                # not ours any more; the service accepts this claim's late report of how far the
                # robot got (layers executed while it could not hear us), else answers lease_lost
                keeper.done.set()
                self._report_end(jid, token, Outcome("interrupted", out.layers_done, "lease_lost",
                                                     {**(out.detail or {}), "why": ex.controls.why[:500]}))
                return out
            self._report_end(jid, token, out)         # the lease keeper keeps the claim alive meanwhile
        finally:
            keeper.done.set()
        self.client.heartbeat("idle" if out.status == "done" else "fault")
        return out

    def _report_end(self, jid: str, token: str, out: Outcome) -> None:
        """Report how the run ended, waiting for an unreachable service (the robot has stopped and
        the journal holds the truth). Giving up would leave a printed job ``printing`` until its
        lease lapsed and then ``interrupted`` at a stale layer, which the journal refuses to print
        again: the job could never become ``done``."""
        delay = 0.5
        while True:
            try:
                self.client.finish(jid, token, out.status, layers_done=out.layers_done,
                                   reason=out.reason, detail=out.detail)
            except LeaseLost:
                log.error("job %s: the lease was lost before the end could be reported", jid)
            except ServiceUnavailable as exc:
                if self.stop.is_set():
                    raise
                log.warning("job %s: the end (%s) could not be reported (%s); retrying", jid, out.status, exc)
                self.stop.wait(delay)
                delay = min(2 * delay, 5.0)
                continue
            self.journal.append(jid, "reported", out.layers_done, token=token, outcome=out.status)
            return

    def _beat(self, state: str, job_id: str, layer: int) -> None:
        """A heartbeat that may fail (the lease keeper deals with an unreachable service)."""
        try:
            self.client.heartbeat(state, job_id, layer)
        except ServiceError as exc:
            log.warning("heartbeat (%s) not sent: %s", state, exc)

    def _progress(self, claim: ClaimedJob, layers_done: int, detail: dict) -> str | None:
        try:
            return self.client.progress(claim.id, claim.token, layers_done, detail)
        except ServiceUnavailable as exc:
            log.warning("progress not reported (%s); the lease keeper retries", exc)
            return None

    def _prepare(self, claim: ClaimedJob):
        art = claim.artefact("ur5_program")
        if art is None:
            raise Refused("no_program", "the job has no ur5_program artefact")
        path = self.client.download(art, Path(self.cfg.agent.work_dir) / claim.id / art["filename"])
        prog = load_program(path)
        self.journal.check_start(claim.id, claim.resume_from)
        st = self.driver.status()
        if not st.ok_to_move:
            raise Refused("robot_not_ready", f"robot mode {st.robot_mode}, safety mode {st.safety_mode}, "
                                             f"program running {st.program_running}")
        q_now = self.driver.joints()
        printed = printed_of(prog)
        q = verify_program(prog, self.cfg.calibration, q_now, self.cfg.motion.max_speed, claim.resume_from, printed)
        lifted = plan_lift(self.cfg.calibration, q_now, self.cfg.motion.approach_lift * 1000.0)
        lift, q_lift = (None, q_now) if lifted is None else lifted
        check_approach(prog, self.cfg.calibration, q_lift, q[0], claim.resume_from, printed=printed)
        return prog, q, lift

    def run_forever(self) -> None:
        while not self.stop.is_set():                 # the service may not be up yet
            try:
                self.start()
                break
            except ServiceUnavailable as exc:
                log.warning("service unavailable at start-up (%s); retrying", exc)
                self.stop.wait(self.cfg.agent.poll_seconds)
        while not self.stop.is_set():
            try:
                out = self.run_once()
            except ServiceUnavailable as exc:
                log.warning("service unavailable: %s", exc)
                out = None
            if out is not None and out.status == "aborted":
                # the job waits for an operator (resume through the service); a robot fault must be
                # cleared on the robot: no motion happens before both (status is checked first)
                log.error("job aborted (%s) at layer %s; waiting for an operator", out.reason, out.detail.get("layer"))
            self.stop.wait(self.cfg.agent.poll_seconds)
