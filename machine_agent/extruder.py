"""Extruder drivers: a constant filament rate per printed loop, switched on and off.

The executor keeps each loop's filament rate ``R`` constant and modulates the TCP speed per
segment so that every segment receives exactly the plan's E (see :mod:`machine_agent.motion`).
An extruder therefore only needs ``prepare(rate)``, ``start(rate)`` and ``stop()``. Rates are
in mm/s of filament.

Timing: ``prepare`` runs while the nozzle stands at the loop's first point, before the path is
sent; it does everything that feeds no filament (the analog rate). ``start`` is the robot
driver's ``on_start`` callback: it runs once the controller reports the loop's motion under
way, so the nozzle never dwells with the extruder on while the path is uploaded (a UR restarts
its control script for every ``moveL`` path: 15-150 ms, see ``bench/RESULTS.md``). ``stop``
is the driver's ``on_end``: it runs as soon as the motion is seen ended.

* :class:`SimExtruder` records the commands (dry runs, tests).
* :class:`UrIoExtruder` drives a stepper controller from the UR's outputs through RTDE IO:
  a digital enable, and (``analog=True``) an analog rate ``rate / max_rate`` in 0..1.
* :class:`SerialExtruder` talks to a Marlin-style controller: ``G1 E<mm> F<mm/min>`` per loop,
  relative extrusion (``M83``), ``M400``-free (the robot paces the loop).
"""
from __future__ import annotations

import time
from typing import Protocol


class ExtruderError(Exception):
    pass


class Extruder(Protocol):
    def prepare(self, rate: float, filament: float) -> None: ...
    def start(self, rate: float, filament: float) -> None: ...
    def stop(self) -> None: ...
    def close(self) -> None: ...


class SimExtruder:
    def __init__(self) -> None:
        self.commands: list[tuple[float, str, float, float]] = []
        self.on = False

    def prepare(self, rate: float, filament: float) -> None:
        self.commands.append((time.monotonic(), "prepare", float(rate), float(filament)))

    def start(self, rate: float, filament: float) -> None:
        self.commands.append((time.monotonic(), "start", float(rate), float(filament)))
        self.on = True

    def stop(self) -> None:
        self.commands.append((time.monotonic(), "stop", 0.0, 0.0))
        self.on = False

    def close(self) -> None:
        if self.on:
            self.stop()


class UrIoExtruder:
    """Enable on a digital output; the rate on an analog output as a fraction of ``max_rate``."""

    def __init__(self, driver, digital_pin: int, analog_pin: int | None, max_rate: float) -> None:
        self.driver, self.dpin, self.apin, self.max_rate = driver, digital_pin, analog_pin, max_rate
        self.on = False
        self._level: float | None = None          # the analog level set by prepare()

    def prepare(self, rate: float, filament: float) -> None:
        """Set the analog rate while the enable is off (the motor does not turn)."""
        if rate > self.max_rate * (1 + 1e-9):
            raise ExtruderError(f"filament rate {rate:.3f} mm/s exceeds the extruder's {self.max_rate} mm/s")
        if self.apin is not None:
            level = rate / self.max_rate
            self.driver.set_analog_out(self.apin, level)
            self._level = level

    def start(self, rate: float, filament: float) -> None:
        """Switch the enable on (prepare() first, unless it already set this rate)."""
        if self._level != rate / self.max_rate:
            self.prepare(rate, filament)
        self.driver.set_digital_out(self.dpin, True)
        self.on = True

    def stop(self) -> None:
        self.driver.set_digital_out(self.dpin, False)
        self.on = False
        if self.apin is not None:
            self._level = None
            self.driver.set_analog_out(self.apin, 0.0)

    def close(self) -> None:
        if self.on:
            self.stop()


class SerialExtruder:
    """A Marlin-style controller on a serial line (``port`` opened with pyserial), or any
    file-like ``stream`` with ``write``/``readline`` (tests use a pseudo-terminal)."""

    def __init__(self, port: str | None = None, baud: int = 115200, stream=None, timeout: float = 2.0) -> None:
        if stream is None:
            try:
                import serial  # pyserial, only for this driver
            except ImportError as exc:
                raise ExtruderError("the serial extruder needs pyserial (pip install pyserial)") from exc
            try:
                stream = serial.Serial(port, baud, timeout=min(timeout, 0.5))
            except serial.SerialException as exc:
                raise ExtruderError(f"cannot open the extruder's serial port {port}: {exc}") from exc
        self.s, self.timeout = stream, float(timeout)
        self._cmd("M83")                                   # relative extrusion

    def _cmd(self, line: str) -> None:
        """Send one line and wait for its ``ok`` (``echo:``/``busy:`` lines in between are
        progress; ``Error:``/``!!``, silence for ``timeout`` or an unknown reply is an error)."""
        self.s.write((line + "\n").encode())
        if hasattr(self.s, "flush"):
            self.s.flush()
        end = time.monotonic() + self.timeout
        while True:
            raw = self.s.readline()
            reply = raw.decode(errors="replace").strip() if raw else ""
            if reply.startswith("ok"):
                return
            if reply.startswith(("Error", "error", "!!")):
                raise ExtruderError(f"extruder answered {reply!r} to {line!r}")
            if reply and not reply.startswith(("echo:", "busy:", "//")):
                raise ExtruderError(f"unexpected extruder reply {reply!r} to {line!r}")
            if time.monotonic() > end:
                raise ExtruderError(f"no 'ok' from the extruder within {self.timeout:g} s for {line!r}")

    def prepare(self, rate: float, filament: float) -> None:
        """Nothing to set up: one ``G1`` both sets the rate and feeds."""

    def start(self, rate: float, filament: float) -> None:
        self._cmd(f"G1 E{filament:.5f} F{rate * 60.0:.3f}")

    def stop(self) -> None:
        self._cmd("M410")                                  # quick stop (no-op when idle)

    def close(self) -> None:
        try:
            self.s.close()
        except Exception:
            pass
