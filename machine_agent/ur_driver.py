"""``UrRtdeDriver``: the :class:`~machine_agent.driver.RobotDriver` on a real UR controller via ur_rtde.

It wraps ``rtde_control.RTDEControlInterface``, ``rtde_receive.RTDEReceiveInterface``,
``rtde_io.RTDEIOInterface`` and ``dashboard_client.DashboardClient`` (ur-rtde 1.6.5) and turns
every silent failure of ur_rtde (a ``False`` return, a ``RuntimeError``, a call that never
returns) into a :class:`~machine_agent.driver.DriverError` of the right kind.

How the calls are bounded
-------------------------
* **connect()** first checks that the dashboard (29999), RTDE (30004) and script (30003)
  ports accept, then runs a tiny pure-Python RTDE session (version, one output recipe,
  start, wait for the first data package, pause) with a deadline. Only when the controller
  streams does it build the ur_rtde objects. This matters because the ur_rtde constructors run
  **with the GIL held** (the pybind11 constructors do not release it): a Python thread or
  ``signal.alarm`` cannot interrupt them, and ``RTDEControlInterface``'s constructor waits with
  no deadline for its first data package. *Residual risk*: a stream that stops between the probe
  and the constructor (a window of a few ms) still hangs the process. ``abort_on_hang=True``
  arms ``faulthandler.dump_traceback_later(..., exit=True)`` (a C-level watchdog thread that
  needs no GIL) around the constructors, so such a hang kills the process - with tracebacks -
  after ``connect_timeout + 20`` s instead of blocking forever; a supervisor should then restart
  the agent. It is off by default because it ends the whole process.
  A refused control script makes the constructor raise after ur_rtde's own 5 s.
* **Commands** release the GIL, so each ur_rtde call runs in a worker thread while the caller
  watches it: the call's deadline, both RTDE connections (``isConnected``) and the freshness of
  the RTDE stream (the controller ``timestamp`` must keep pace with the local clock within
  ``stall_timeout``). Without that watch ``moveL`` blocks up to 300 s after a lost connection
  (ur_rtde spins on its last, stale state) and ``moveL(path)`` forever if the re-uploaded script
  never runs.
* **Motion** is always commanded *asynchronously* and awaited here (async operation register,
  safety bits, runtime state, stream freshness, a duration-based deadline), so ``stop()`` from
  another thread can interrupt it, and the arrival pose is checked against the target.

When a watch fires (stream stall, lost link, stuck call) the driver asks the dashboard to
``stop`` the program (``stop_on_abort``, best effort: the robot must not run on unsupervised),
abandons the ur_rtde session and raises; the next ``connect()`` builds a new one. Abandoned
ur_rtde objects are deliberately **leaked** (their reference count is raised): their internal
reconnect threads may never end and ur_rtde's destructor joins them, which would hang at the
latest at interpreter exit. A process that hit such an error should be restarted when
convenient.

Other facts of ur_rtde 1.6.5 that shape this driver
---------------------------------------------------
* ``moveL(path)`` stops the control script, injects the path into the script text as
  ``movel(p[...],a=..,v=..,r=..)`` lines written with C++ stream defaults - **6 significant
  digits** (0.5 um on metre coordinates, ~5 urad on rotation vectors) - and re-uploads it.
  :meth:`UrRtdeDriver.move_path` therefore rounds the waypoints the same way itself and returns
  exactly what the controller receives. Values below 1e-4 are written in exponent notation
  (``1.5e-05``), which URScript's parser has not been checked to accept here.
* ``RTDEIOInterface`` is fire-and-forget (its setters return True whenever the bytes were
  written); :meth:`set_digital_out` reads the output back from the RTDE stream, and
  :meth:`set_analog_out` does so too when ``verify_analog`` is on (assumes the controller reports
  standard_analog_output in V, 0..10 V, or A, 4..20 mA - unverified on hardware).
* The ports 29999/30002/30003/30004 are fixed by ur_rtde: one controller per host address.
"""
from __future__ import annotations

import ctypes
import faulthandler
import logging
import math
import socket
import struct
import threading
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from .driver import (
    ANALOG_OUTPUTS,
    BLEND_MAX,
    JOINT_ACCEL_MAX,
    JOINT_SPEED_MAX,
    RUNTIME_PLAYING,
    SAFETY_BIT_PROTECTIVE_STOP,
    SAFETY_BITS_EMERGENCY,
    STANDARD_DIGITAL_OUTPUTS,
    TOOL_ACCEL_MAX,
    TOOL_SPEED_MAX,
    DriverError,
    RobotDriver,
    RobotStatus,
    as_path,
    as_speeds,
    as_vector6,
    check_pin,
    check_range,
    clamp_blends,
    estimate_linear_duration,
    pose_error,
    quantize_like_ur_rtde,
    run_motion_callback,
)

DASHBOARD_PORT = 29999
SCRIPT_PORT = 30003
RTDE_PORT = 30004

#: ur_rtde objects of abandoned sessions, kept alive on purpose (see the module doc)
_LEAKED: list[Any] = []

log = logging.getLogger(__name__)


def _leak(*objs) -> None:
    for o in objs:
        if o is not None:
            ctypes.pythonapi.Py_IncRef(ctypes.py_object(o))
            _LEAKED.append(o)


def _recv_exact(sock: socket.socket, n: int) -> bytes:
    buf = bytearray()
    while len(buf) < n:
        chunk = sock.recv(n - len(buf))
        if not chunk:
            raise ConnectionError("connection closed by the controller")
        buf += chunk
    return bytes(buf)


_RTDE_CODES = {"DOUBLE": "d", "UINT32": "I", "INT32": "i", "UINT64": "Q", "UINT8": "B"}


def probe_rtde(host: str, timeout: float = 2.0, port: int = RTDE_PORT) -> dict[str, Any]:
    """A minimal, bounded RTDE session: returns the controller version and a first state sample.

    Raises ``DriverError`` ("connection_lost" if nothing listens or the link breaks,
    "timeout" if no data package arrives within ``timeout``, "refused" for a protocol refusal).
    """
    deadline = time.monotonic() + timeout

    def remaining() -> float:
        r = deadline - time.monotonic()
        if r <= 0:
            raise TimeoutError
        return r

    names = ["timestamp", "runtime_state", "safety_status_bits", "robot_mode", "safety_mode"]
    try:
        with socket.create_connection((host, port), timeout=timeout) as s:
            s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

            def send(ptype: str, payload: bytes = b"") -> None:
                s.sendall(struct.pack(">HB", 3 + len(payload), ord(ptype)) + payload)

            def recv() -> tuple[str, bytes]:
                s.settimeout(remaining())
                size, ptype = struct.unpack(">HB", _recv_exact(s, 3))
                return chr(ptype), _recv_exact(s, size - 3) if size > 3 else b""

            send("V", struct.pack(">H", 2))
            t, body = recv()
            if t != "V" or not body or body[0] != 1:
                raise DriverError("refused", "the controller refused RTDE protocol version 2")
            send("v")
            t, body = recv()
            version = struct.unpack(">IIII", body[:16]) if t == "v" and len(body) >= 16 else (0, 0, 0, 0)
            send("O", struct.pack(">d", 125.0) + ",".join(names).encode())
            t, body = recv()
            types = body[1:].decode(errors="replace").split(",") if t == "O" and body else []
            if t != "O" or body[0] == 0 or any(x not in _RTDE_CODES for x in types) or len(types) != len(names):
                raise DriverError("refused", f"the controller refused the RTDE output recipe: {types}")
            rid = body[0]
            fmt = struct.Struct(">B" + "".join(_RTDE_CODES[x] for x in types))
            send("S")
            t, body = recv()
            while t == "U":          # a stale package ahead of the reply
                t, body = recv()
            if t != "S" or not body or body[0] != 1:
                raise DriverError("refused", "the controller refused to start RTDE synchronisation")
            while True:
                t, body = recv()
                if t == "U" and body and body[0] == rid and len(body) == fmt.size:
                    vals = fmt.unpack(body)[1:]
                    break
            try:
                send("P")
            except OSError:
                pass
    except TimeoutError:
        raise DriverError("timeout", f"no RTDE data from {host}:{port} within {timeout:.1f} s: the controller "
                          "accepts connections but does not stream (ur_rtde would block forever)") from None
    except (OSError, ConnectionError, struct.error) as e:
        raise DriverError("connection_lost", f"RTDE probe of {host}:{port} failed: {e}") from None
    state = dict(zip(names, vals))
    state["version"] = version
    return state


def _map_runtime_error(e: BaseException, what: str) -> DriverError:
    msg = str(e)
    low = msg.lower()
    if "failed to start control script" in low or "not running on controller" in low:
        kind = "script_stopped"
    elif "already in use" in low or "remote control" in low or "not found by the controller" in low:
        kind = "refused"
    elif "synchronization" in low:
        kind = "timeout"
    else:
        kind = "connection_lost"
    return DriverError(kind, f"{what}: ur_rtde raised {type(e).__name__}: {msg}")


class UrRtdeDriver(RobotDriver):
    """:class:`RobotDriver` on ur_rtde; see the module documentation for the failure handling.

    Parameters (seconds unless noted): ``frequency`` RTDE Hz (-1: ur_rtde's default, 500 on
    e-Series, 125 on CB3); ``connect_timeout``; ``probe_timeout`` per pre-connection probe;
    ``stall_timeout`` - the longest the RTDE stream may lag before calls fail with "timeout";
    ``command_timeout`` for a non-motion command; ``path_upload_timeout`` +
    ``path_upload_timeout_per_waypoint`` x n for ``moveL(path)``'s stop/upload/restart;
    ``motion_timeout_factor`` x estimated duration + ``motion_timeout_margin`` for a move;
    ``arrival_tolerance`` (m, rad); ``io_verify_timeout``; ``analog_mode`` "voltage"/"current".
    """

    def __init__(self, host: str = "127.0.0.1", *, frequency: float = -1.0, connect_timeout: float = 15.0,
                 probe_timeout: float = 2.0, stall_timeout: float = 0.5, command_timeout: float = 5.0,
                 path_upload_timeout: float = 10.0, path_upload_timeout_per_waypoint: float = 0.002,
                 motion_timeout_factor: float = 2.0, motion_timeout_margin: float = 5.0,
                 arrival_tolerance: tuple[float, float] = (1e-3, 1e-2), io_verify_timeout: float = 0.5,
                 verify_analog: bool = False, analog_mode: str = "voltage", stop_on_abort: bool = True,
                 abort_on_hang: bool = False, poll_interval: float = 0.004, script_restart_timeout: float = 5.0):
        if analog_mode not in ("voltage", "current"):
            raise ValueError("analog_mode must be 'voltage' or 'current'")
        self.host = host
        self.frequency = float(frequency)
        self.connect_timeout = float(connect_timeout)
        self.probe_timeout = float(probe_timeout)
        self.stall_timeout = float(stall_timeout)
        self.command_timeout = float(command_timeout)
        self.path_upload_timeout = float(path_upload_timeout)
        self.path_upload_timeout_per_waypoint = float(path_upload_timeout_per_waypoint)
        self.motion_timeout_factor = float(motion_timeout_factor)
        self.motion_timeout_margin = float(motion_timeout_margin)
        self.arrival_tolerance = (float(arrival_tolerance[0]), float(arrival_tolerance[1]))
        self.io_verify_timeout = float(io_verify_timeout)
        self.verify_analog = bool(verify_analog)
        self.analog_mode = analog_mode
        self.stop_on_abort = bool(stop_on_abort)
        self.abort_on_hang = bool(abort_on_hang)
        self.poll_interval = float(poll_interval)
        self.script_restart_timeout = float(script_restart_timeout)
        self.controller_version: tuple[int, int, int, int] | None = None
        self._c = self._r = self._io = self._db = None
        self._lock = threading.RLock()          # connect/close and every ur_rtde command
        self._servoing = False
        self._digital_on: set[int] = set()      # outputs to switch off if a session is abandoned
        self._analog_on: set[int] = set()
        self._min_offset = math.inf
        self.last_error: DriverError | None = None

    # ------------------------------------------------------------------ connection
    @property
    def connected(self) -> bool:
        return self._c is not None

    def connect(self) -> None:
        with self._lock:
            if self._c is not None:
                return
            for port in (DASHBOARD_PORT, RTDE_PORT, SCRIPT_PORT):
                try:
                    socket.create_connection((self.host, port), timeout=self.probe_timeout).close()
                except OSError as e:
                    raise DriverError("connection_lost", f"cannot reach {self.host}:{port}: {e}") from None
            probe = probe_rtde(self.host, self.probe_timeout)
            bits = int(probe["safety_status_bits"])
            if bits & SAFETY_BITS_EMERGENCY:
                raise DriverError("emergency_stop", f"emergency stop active (safety_status_bits {bits:#x})")
            if bits & (1 << SAFETY_BIT_PROTECTIVE_STOP):
                raise DriverError("protective_stop", f"protective stop active (safety_status_bits {bits:#x})")
            self.controller_version = tuple(int(x) for x in probe["version"])
            import dashboard_client
            import rtde_control
            import rtde_io
            import rtde_receive

            made: list[Any] = []
            if self.abort_on_hang:
                faulthandler.dump_traceback_later(self.connect_timeout + 20.0, exit=True)
            try:
                db = dashboard_client.DashboardClient(self.host)
                made.append(db)
                self._bounded(lambda: db.connect(int(self.probe_timeout * 1000)), self.probe_timeout + 3.0,
                              "dashboard connect", watch=False)
                if not db.isConnected():
                    raise DriverError("connection_lost", f"dashboard server at {self.host}:{DASHBOARD_PORT} "
                                      "did not answer")
                r = rtde_receive.RTDEReceiveInterface(self.host, self.frequency)      # holds the GIL
                made.append(r)
                if not r.isConnected():
                    raise DriverError("timeout", "RTDEReceiveInterface connected but received no data")
                c = rtde_control.RTDEControlInterface(self.host, self.frequency)      # holds the GIL
                made.append(c)
                io = rtde_io.RTDEIOInterface(self.host)
                made.append(io)
            except RuntimeError as e:
                self._discard(made)
                raise _map_runtime_error(e, "connect") from None
            except DriverError:
                self._discard(made)
                raise
            finally:
                if self.abort_on_hang:
                    faulthandler.cancel_dump_traceback_later()
            self._db, self._r, self._c, self._io = db, r, c, io
            self._min_offset = math.inf
            self._servoing = False
            problem = self._health()
            if problem is None and not c.isProgramRunning():
                problem = ("script_stopped", "the control script is not running after the upload")
            if problem is not None:
                self._abandon()
                raise DriverError(*problem)

    def close(self) -> None:
        with self._lock:
            handles = [h for h in (self._c, self._io, self._r, self._db) if h is not None]
            c = self._c
            self._c = self._r = self._io = self._db = None
            if not handles:
                return

            if c is not None:
                def stop_script() -> None:
                    if c.isConnected() and c.isProgramRunning():
                        c.stopScript()
                self._run_thread(lambda: _ignore_errors(stop_script), 5.0)
            # each disconnect() of ur_rtde sleeps 0.5 s: run them side by side
            threads = [threading.Thread(target=_ignore_errors, args=(h.disconnect,), daemon=True) for h in handles]
            for t in threads:
                t.start()
            end = time.monotonic() + 5.0
            for t in threads:
                t.join(max(0.0, end - time.monotonic()))
            if any(t.is_alive() for t in threads):
                _leak(*handles)

    def _discard(self, made: list[Any]) -> None:
        """Disconnect half-built objects (bounded); leak what does not let go."""
        def shut() -> None:
            for h in reversed(made):
                try:
                    h.disconnect()
                except RuntimeError:
                    pass
        if made and not self._run_thread(shut, 5.0):
            _leak(*made)

    def _outputs_off(self) -> None:
        """Best effort, bounded: switch off every output this driver switched on (an extruder must
        not feed on while the session is given up); RTDE IO is separate from the stuck script."""
        io, on, analog = self._io, sorted(self._digital_on), sorted(self._analog_on)
        if io is None or not (on or analog):
            return

        failed: list[str] = []

        def attempt(what: str, fn: Callable[[], Any]) -> None:
            try:
                ok = fn()
            except Exception as exc:  # noqa: BLE001 - best effort; reported below
                failed.append(f"{what}: {exc}")
                return
            if ok is False:
                failed.append(f"{what} returned False")

        def off() -> None:
            for pin in on:
                attempt(f"digital output {pin} off", lambda pin=pin: io.setStandardDigitalOut(pin, False))
            for pin in analog:
                setter = io.setAnalogOutputVoltage if self.analog_mode == "voltage" else io.setAnalogOutputCurrent
                attempt(f"analog output {pin} to 0", lambda pin=pin, setter=setter: setter(pin, 0.0))
        if self._run_thread(off, 2.0) and not failed:
            self._digital_on.clear()
            self._analog_on.clear()
        else:
            log.error("switching the outputs off while giving up the robot session failed (%s): check the "
                      "extruder on the robot", "; ".join(failed) or "no answer within 2 s")

    def _abandon(self) -> None:
        """Give up the session without touching ur_rtde (its threads may be stuck): leak it."""
        handles = [h for h in (self._c, self._io, self._r, self._db) if h is not None]
        self._c = self._r = self._io = self._db = None
        self._servoing = False
        _leak(*handles)

    @staticmethod
    def _run_thread(fn: Callable[[], None], timeout: float) -> bool:
        th = threading.Thread(target=fn, name="ur_rtde-shutdown", daemon=True)
        th.start()
        th.join(timeout)
        return not th.is_alive()

    # ------------------------------------------------------------------ health / status
    def _stream_lag(self) -> float:
        """How far the RTDE stream lags behind the local clock (s), relative to the best seen."""
        offset = time.monotonic() - float(self._r.getTimestamp())
        if offset < self._min_offset:
            self._min_offset = offset
        return offset - self._min_offset

    def _health(self) -> tuple[str, str] | None:
        c, r = self._c, self._r
        if c is None or r is None:
            return "connection_lost", "not connected (call connect())"
        if not r.isConnected() or not c.isConnected():
            return "connection_lost", "the RTDE connection to the controller is down"
        lag = self._stream_lag()
        if lag > self.stall_timeout:
            return "timeout", f"no fresh robot state for {lag:.2f} s (RTDE stream stalled)"
        return None

    def _fail(self, kind: str, message: str, *, abandon: bool = False):
        """Raise DriverError; for a broken session first stop the robot (best effort) and abandon it."""
        if abandon:
            if self.stop_on_abort and self._db is not None:
                db = self._db
                self._run_thread(lambda: _ignore_errors(db.stop), 3.0)
            self._outputs_off()
            message += "; the ur_rtde session was abandoned (the program was asked to stop): call connect()"
            self._abandon()
        err = DriverError(kind, message)
        self.last_error = err
        raise err

    def status(self) -> RobotStatus:
        r, c = self._r, self._c
        if r is None or c is None:
            return RobotStatus.disconnected()
        try:
            connected = self._health() is None
            bits = int(r.getSafetyStatusBits())
            runtime = int(r.getRuntimeState())
            return RobotStatus(connected=connected, robot_mode=int(r.getRobotMode()), safety_mode=int(r.getSafetyMode()),
                               runtime_state=runtime, program_running=runtime == RUNTIME_PLAYING,
                               protective_stop=bool(bits & (1 << SAFETY_BIT_PROTECTIVE_STOP)),
                               emergency_stop=bool(bits & SAFETY_BITS_EMERGENCY))
        except RuntimeError:
            return RobotStatus.disconnected()

    def _require(self, motion: bool) -> None:
        problem = self._health()
        if problem is not None:
            self._fail(*problem, abandon=True)
        if motion:
            reason = self.status().blocking_reason()
            if reason is not None:
                self._fail(*reason)

    def _read(self, getter: str) -> np.ndarray:
        problem = self._health()
        if problem is not None:
            self._fail(*problem)
        try:
            return np.asarray(getattr(self._r, getter)(), dtype=np.float64)
        except RuntimeError as e:
            raise _map_runtime_error(e, getter) from None

    def tcp_pose(self) -> np.ndarray:
        return self._read("getActualTCPPose")

    def joints(self) -> np.ndarray:
        return self._read("getActualQ")

    # ------------------------------------------------------------------ calling ur_rtde
    @property
    def needs_restart(self) -> bool:
        """True once a session was abandoned in this process: its leaked ur_rtde client still
        holds the controller's RTDE input registers, so only a new process can connect again."""
        return bool(_LEAKED)

    def _bounded(self, fn: Callable[[], Any], timeout: float, what: str, *, watch: bool = True,
                 script_restart: bool = False) -> Any:
        """Run a GIL-releasing ur_rtde call in a worker thread, watching deadline and link health.

        ``script_restart``: the call stops and re-uploads the control script (``moveL(path)``);
        a script that is not running again within ``script_restart_timeout`` is a refused
        script (``script_stopped``), found in seconds instead of at the call's deadline."""
        box: dict[str, Any] = {}
        not_running_since: float | None = None

        def target() -> None:
            try:
                box["value"] = fn()
            except BaseException as e:  # noqa: BLE001 - handed to the caller
                box["error"] = e
        th = threading.Thread(target=target, name=f"ur_rtde:{what}", daemon=True)
        deadline = time.monotonic() + timeout
        th.start()
        while True:
            th.join(self.poll_interval)
            if not th.is_alive():
                break
            if watch:
                problem = self._health()
                if problem is not None:
                    self._fail(problem[0], f"{what}: {problem[1]}", abandon=True)
            if script_restart:
                now = time.monotonic()
                if int(self._r.getRuntimeState()) == RUNTIME_PLAYING:
                    not_running_since = None
                elif not_running_since is None:
                    not_running_since = now
                elif now - not_running_since > self.script_restart_timeout:
                    self._fail("script_stopped", f"{what}: the controller did not run the re-uploaded control "
                                                 f"script within {self.script_restart_timeout:g} s (refused?)",
                               abandon=True)
            if time.monotonic() > deadline:
                if watch:
                    self._fail("timeout", f"{what} did not return within {timeout:.1f} s", abandon=True)
                raise DriverError("timeout", f"{what} did not return within {timeout:.1f} s")
        if "error" in box:
            e = box["error"]
            if isinstance(e, ValueError | TypeError):
                raise e
            if isinstance(e, RuntimeError):
                err = _map_runtime_error(e, what)
                if watch:
                    self._fail(err.kind, err.message, abandon=True)
                raise err
            raise e
        return box.get("value")

    def _command(self, what: str, fn: Callable[[], Any], timeout: float | None = None,
                 script_restart: bool = False) -> None:
        with self._lock:
            if self._c is None:
                self._fail("connection_lost", f"{what}: not connected (call connect())")
            ok = self._bounded(fn, self.command_timeout if timeout is None else timeout, what,
                               script_restart=script_restart)
        if ok is False:
            self._explain_failure(what, f"{what} returned False although the controller is connected, "
                                        "safe and running")

    def _explain_failure(self, what: str, default: str) -> None:
        """Raise the DriverError that explains a failed command (settling up to ~60 ms)."""
        if self._r is not None:
            self._wait_new_samples(2)       # the receive stream must be as new as what the command saw
        for _ in range(15):
            problem = self._health()
            if problem is not None:
                self._fail(problem[0], f"{what}: {problem[1]}", abandon=True)
            c = self._c
            try:
                st = self.status()
                if st.emergency_stop:
                    self._fail("emergency_stop", f"{what}: emergency stop active")
                if st.protective_stop:
                    self._fail("protective_stop", f"{what}: protective stop active")
                reason = st.blocking_reason()
                if reason is not None:
                    self._fail(reason[0], f"{what}: {reason[1]}")
                if not c.isProgramRunning():
                    self._fail("script_stopped", f"{what}: the control script is not running")
            except RuntimeError as e:
                err = _map_runtime_error(e, what)
                self._fail(err.kind, err.message, abandon=True)
            time.sleep(self.poll_interval)
        self._fail("refused", default)

    def _op_status(self) -> tuple[int, bool]:
        s = self._c.getAsyncOperationProgressEx()
        return int(s.operationId()), bool(s.isAsyncOperationRunning())

    def _speed_fraction(self) -> float:
        try:
            return max(0.01, float(self._r.getTargetSpeedFraction()))
        except RuntimeError:
            return 1.0

    def _await_motion(self, what: str, done: Callable[[int, bool], bool], duration_estimate: float,
                      target_pose=None, target_q=None,
                      on_running: tuple[Callable[[int, bool], bool], Callable[[], None]] | None = None,
                      on_done: Callable[[], None] | None = None) -> None:
        """Poll until ``done(op, running)``; ``on_running = (started, callback)`` calls
        ``callback`` once, at the first poll where ``started(op, running)`` holds (at the
        latest, at the poll that sees the motion done); ``on_done`` is called at that poll,
        before the arrival checks."""
        timeout = self.motion_timeout_factor * duration_estimate / self._speed_fraction() + self.motion_timeout_margin
        deadline = time.monotonic() + timeout
        while True:
            problem = self._health()
            if problem is not None:
                self._fail(problem[0], f"{what}: {problem[1]}", abandon=True)
            c, r = self._c, self._r
            try:
                bits = int(r.getSafetyStatusBits())
                if bits & SAFETY_BITS_EMERGENCY:
                    self._fail("emergency_stop", f"{what}: emergency stop during the motion")
                if bits & (1 << SAFETY_BIT_PROTECTIVE_STOP):
                    self._fail("protective_stop", f"{what}: protective stop during the motion")
                if not c.isProgramRunning():
                    self._explain_failure(what, f"{what}: the control script stopped during the motion")
                op, running = self._op_status()
            except RuntimeError as e:
                err = _map_runtime_error(e, what)
                self._fail(err.kind, err.message, abandon=True)
            if on_running is not None and on_running[0](op, running):
                callback, on_running = on_running[1], None
                run_motion_callback(callback, self.stop)
            if done(op, running):
                if on_done is not None:
                    run_motion_callback(on_done, self.stop)
                break
            if time.monotonic() > deadline:
                try:
                    self.stop()
                except DriverError:
                    pass
                self._fail("timeout", f"{what} did not finish within {timeout:.1f} s (stopped)")
            time.sleep(self.poll_interval)
        self._wait_new_samples(2)
        if target_pose is not None:
            lin, ang = pose_error(self.tcp_pose(), target_pose)
            if lin > self.arrival_tolerance[0] or ang > self.arrival_tolerance[1]:
                self._explain_failure(what, f"{what} ended {lin * 1000:.3f} mm / {ang:.4f} rad away from its "
                                            "target (stopped?)")
        if target_q is not None:
            err = float(np.max(np.abs(self.joints() - np.asarray(target_q))))
            if err > self.arrival_tolerance[1]:
                self._explain_failure(what, f"{what} ended {err:.4f} rad away from its target (stopped?)")

    def _wait_new_samples(self, n: int) -> None:
        r = self._r
        end = time.monotonic() + self.stall_timeout
        last = r.getTimestamp()
        seen = 0
        while seen < n and time.monotonic() < end:
            time.sleep(0.001)
            ts = r.getTimestamp()
            if ts != last:
                last = ts
                seen += 1

    # ------------------------------------------------------------------ motion
    def move_j(self, q, speed: float, accel: float) -> None:
        q = as_vector6(q, "q")
        speed = check_range(speed, 0.0, JOINT_SPEED_MAX, "joint speed", open_low=True)
        accel = check_range(accel, 0.0, JOINT_ACCEL_MAX, "joint acceleration", open_low=True)
        self._require(motion=True)
        q0 = self.joints()
        est = float(np.max(np.abs(q - q0))) / speed + 2.0 * speed / accel
        op0, _ = self._op_status()
        c = self._c
        self._command("moveJ", lambda: c.moveJ(q.tolist(), speed, accel, True))
        self._servoing = False
        self._await_motion("moveJ", lambda op, running: op != op0 and not running, est, target_q=q)

    def move_l(self, pose, speed: float, accel: float) -> None:
        pose = as_vector6(pose, "pose")
        speed = check_range(speed, 0.0, TOOL_SPEED_MAX, "tool speed", open_low=True)
        accel = check_range(accel, 0.0, TOOL_ACCEL_MAX, "tool acceleration", open_low=True)
        self._require(motion=True)
        est = estimate_linear_duration(self.tcp_pose(), pose[None], speed, accel)
        op0, _ = self._op_status()
        c = self._c
        self._command("moveL", lambda: c.moveL(pose.tolist(), speed, accel, True))
        self._servoing = False
        self._await_motion("moveL", lambda op, running: op != op0 and not running, est, target_pose=pose)

    def move_path(self, poses, speed, accel: float, blend: float,
                  on_start: Callable[[], None] | None = None,
                  on_end: Callable[[], None] | None = None) -> np.ndarray:
        poses = as_path(poses)
        speeds = as_speeds(speed, len(poses), TOOL_SPEED_MAX)
        accel = check_range(accel, 0.0, TOOL_ACCEL_MAX, "tool acceleration", open_low=True)
        blend = check_range(blend, 0.0, BLEND_MAX, "blend radius")
        self._require(motion=True)
        start = self.tcp_pose()
        rows = np.column_stack([poses, speeds, np.full(len(poses), accel), clamp_blends(start, poses, blend)])
        sent = quantize_like_ur_rtde(rows)
        if np.any(sent[:, 6] <= 0) or np.any(sent[:, 7] <= 0):
            raise ValueError("speed and acceleration must stay > 0 at 6 significant digits")
        est = estimate_linear_duration(start, sent[:, :6], sent[:, 6], accel)
        c = self._c
        payload = sent.tolist()
        # moveL(path) restarts the control script: its async operation id starts again at 0, so
        # the path is the first async operation (id 1) of the new script instance.
        self._command("moveL(path)", lambda: c.moveL(payload, True),
                      self.path_upload_timeout + self.path_upload_timeout_per_waypoint * len(sent),
                      script_restart=True)
        self._servoing = False
        # the path is under way once the new script instance reports its first async operation
        self._await_motion(f"moveL(path of {len(sent)})", lambda op, running: op != 0 and not running, est,
                           target_pose=sent[-1, :6],
                           on_running=None if on_start is None else (lambda op, running: op != 0, on_start),
                           on_done=on_end)
        return sent

    def servo_l(self, pose, dt: float = 0.002, lookahead_time: float = 0.1, gain: float = 300.0) -> None:
        """One servoL set point; no handshake (ur_rtde sends it and returns). Pace the calls at
        the RTDE frequency (see :meth:`servo_path`)."""
        pose = as_vector6(pose, "pose")
        check_range(lookahead_time, 0.03, 0.2, "lookahead_time")
        check_range(gain, 100.0, 2000.0, "gain")
        if not self._servoing:
            self._require(motion=True)
        else:
            problem = self._health()
            if problem is not None:
                self._fail(problem[0], f"servoL: {problem[1]}", abandon=True)
        c = self._c
        with self._lock:
            try:
                ok = c.servoL(pose.tolist(), 0.5, 0.5, float(dt), float(lookahead_time), float(gain))
            except RuntimeError as e:
                err = _map_runtime_error(e, "servoL")
                self._fail(err.kind, err.message, abandon=True)
        if not ok:
            self._servoing = False
            self._explain_failure("servoL", "servoL returned False")
        self._servoing = True

    def servo_path(self, poses, dt: float = 0.002, lookahead_time: float = 0.1, gain: float = 300.0,
                   check_every: int = 25) -> dict[str, float]:
        """Stream ``poses`` as servoL set points paced by ur_rtde's initPeriod/waitPeriod (the RTDE
        frequency, not ``dt``), then servoStop. Returns timing statistics."""
        poses = as_path(poses)
        self._require(motion=True)
        c = self._c
        t0 = time.perf_counter()
        worst = 0.0
        for i, p in enumerate(poses):
            t_start = c.initPeriod()
            t = time.perf_counter()
            if i % check_every == 0:
                problem = self._health()
                if problem is not None:
                    self._fail(problem[0], f"servoL stream at set point {i}: {problem[1]}", abandon=True)
            ok = c.servoL(p.tolist(), 0.5, 0.5, float(dt), float(lookahead_time), float(gain))
            worst = max(worst, time.perf_counter() - t)
            if not ok:
                self._explain_failure("servoL", f"servoL set point {i} returned False")
            self._servoing = True
            c.waitPeriod(t_start)
        total = time.perf_counter() - t0
        self.servo_stop()
        return {"n": float(len(poses)), "seconds": total, "per_point_s": total / len(poses),
                "worst_call_s": worst}

    def servo_stop(self, decel: float = 10.0) -> None:
        c = self._c
        self._command("servoStop", lambda: c.servoStop(float(decel)))
        self._servoing = False

    def stop(self, decel: float = 10.0) -> None:
        """Stop the arm: servoStop while servoing, else stopL (kills an async move/path)."""
        c = self._c
        if self._servoing:
            self.servo_stop(decel)
        else:
            self._command("stopL", lambda: c.stopL(float(decel), False))

    def set_speed_slider(self, fraction: float) -> None:
        """Set the speed slider (0..1) through RTDEIOInterface, verified on target_speed_fraction."""
        fraction = check_range(fraction, 0.0, 1.0, "speed fraction")
        self._require(motion=False)
        io = self._io
        self._command("setSpeedSlider", lambda: io.setSpeedSlider(fraction))
        self._verify_io("speed slider", lambda: abs(self._r.getTargetSpeedFraction() - fraction) < 1e-6)

    # ------------------------------------------------------------------ IO
    def _verify_io(self, what: str, ok: Callable[[], bool]) -> None:
        end = time.monotonic() + self.io_verify_timeout
        while True:
            problem = self._health()
            if problem is not None:
                self._fail(problem[0], f"{what}: {problem[1]}", abandon=True)
            try:
                if ok():
                    return
            except RuntimeError as e:
                err = _map_runtime_error(e, what)
                self._fail(err.kind, err.message, abandon=True)
            if time.monotonic() > end:
                if self._stream_lag() > 0.1 and time.monotonic() < end + self.stall_timeout:
                    time.sleep(0.002)            # no fresh state to read back: a stall, which the
                    continue                     # health check reports once it lasts stall_timeout
                self._fail("refused", f"{what} was not applied within {self.io_verify_timeout:.2f} s "
                                      "(read back through RTDE)")
            time.sleep(0.002)

    def set_tcp(self, offset) -> None:
        offset = as_vector6(offset, "TCP offset")
        if np.linalg.norm(offset[:3]) > 0.5:
            raise ValueError(f"a TCP offset of {np.linalg.norm(offset[:3]):.3f} m is not a tool")
        self._require(motion=False)
        c = self._c
        self._command("setTcp", lambda: c.setTcp(offset.tolist()))

    def set_digital_out(self, pin: int, value: bool) -> None:
        pin = check_pin(pin, STANDARD_DIGITAL_OUTPUTS, "digital output")
        value = bool(value)
        self._require(motion=False)
        io = self._io
        if value:
            self._digital_on.add(pin)
        self._command(f"setStandardDigitalOut({pin})", lambda: io.setStandardDigitalOut(pin, value))
        if not value:
            self._digital_on.discard(pin)
        self._verify_io(f"digital output {pin} := {value}",
                        lambda: bool(int(self._r.getActualDigitalOutputBits()) >> pin & 1) == value)

    def set_analog_out(self, pin: int, value: float) -> None:
        pin = check_pin(pin, ANALOG_OUTPUTS, "analog output")
        value = check_range(value, 0.0, 1.0, "analog output level")
        self._require(motion=False)
        io = self._io
        if value > 0:
            self._analog_on.add(pin)
        else:
            self._analog_on.discard(pin)
        if self.analog_mode == "voltage":
            self._command(f"setAnalogOutputVoltage({pin})", lambda: io.setAnalogOutputVoltage(pin, value))
            expected, tol = 10.0 * value, 0.02
        else:
            self._command(f"setAnalogOutputCurrent({pin})", lambda: io.setAnalogOutputCurrent(pin, value))
            expected, tol = 0.004 + 0.016 * value, 4e-5
        if self.verify_analog:
            getter = self._r.getStandardAnalogOutput0 if pin == 0 else self._r.getStandardAnalogOutput1
            self._verify_io(f"analog output {pin} := {value}", lambda: abs(getter() - expected) <= tol)


def _ignore_errors(fn: Callable[[], Any]) -> None:
    try:
        fn()
    except Exception:  # noqa: BLE001 - best effort only
        pass
