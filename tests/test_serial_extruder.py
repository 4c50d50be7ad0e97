"""The serial (Marlin-style) extruder through pyserial on a pseudo-terminal: a fake firmware on
the master side records the lines and answers as Marlin does."""
from __future__ import annotations

import os
import pty
import threading
import time

import numpy as np
import pytest

from machine_agent.extruder import ExtruderError, SerialExtruder


class FakeMarlin(threading.Thread):
    """Reads G-code lines from the pty master; answers ``ok`` (after ``echo:`` noise), or an
    ``Error:`` for lines listed in ``errors``, or nothing for lines in ``silent``."""

    def __init__(self, errors=(), silent=()) -> None:
        super().__init__(daemon=True)
        self.master, slave = pty.openpty()
        self.port = os.ttyname(slave)
        self._slave = slave
        self.lines: list[str] = []
        self.errors, self.silent = set(errors), set(silent)
        self.stop = threading.Event()

    def run(self) -> None:
        buf = b""
        while not self.stop.is_set():
            try:
                chunk = os.read(self.master, 1024)
            except OSError:
                return
            buf += chunk
            while b"\n" in buf:
                raw, buf = buf.split(b"\n", 1)
                line = raw.decode().strip()
                self.lines.append(line)
                word = line.split()[0]
                if word in self.silent:
                    continue
                os.write(self.master, b"echo:busy processing\n")
                os.write(self.master, b"Error:unknown command\n" if word in self.errors else b"ok\n")

    def close(self) -> None:
        self.stop.set()
        for fd in (self._slave, self.master):
            try:
                os.close(fd)
            except OSError:
                pass


@pytest.fixture
def marlin():
    created = []

    def make(**kw) -> FakeMarlin:
        m = FakeMarlin(**kw)
        m.start()
        created.append(m)
        return m
    yield make
    for m in created:
        m.close()


def test_loops_are_fed_as_relative_moves_at_the_planned_rate(marlin):
    m = marlin()
    ex = SerialExtruder(m.port, 115200, timeout=2.0)
    plan = [(1.25, 3.5), (0.8, 12.0625)]                      # (rate mm/s, filament mm) per loop
    for rate, filament in plan:
        ex.start(rate, filament)
        ex.stop()
    ex.close()
    assert m.lines[0] == "M83"                                # relative extrusion first
    feeds = [ln for ln in m.lines if ln.startswith("G1")]
    got = [(float(ln.split()[2][1:]) / 60.0, float(ln.split()[1][1:])) for ln in feeds]
    np.testing.assert_allclose(got, plan, rtol=1e-6)
    assert m.lines.count("M410") == len(plan)                # a quick stop after every loop


def test_an_error_reply_is_an_extruder_error(marlin):
    m = marlin(errors={"G1"})
    ex = SerialExtruder(m.port, 115200, timeout=2.0)
    with pytest.raises(ExtruderError, match="Error:unknown command"):
        ex.start(1.0, 2.0)
    ex.close()


def test_a_silent_controller_times_out(marlin):
    m = marlin(silent={"G1"})
    ex = SerialExtruder(m.port, 115200, timeout=0.6)
    t0 = time.monotonic()
    with pytest.raises(ExtruderError, match="no 'ok'"):
        ex.start(1.0, 2.0)
    assert time.monotonic() - t0 < 3.0
    ex.close()


def test_a_missing_port_is_a_clear_error(tmp_path):
    with pytest.raises(ExtruderError, match="cannot open the extruder's serial port"):
        SerialExtruder(str(tmp_path / "ttyNOPE"), 115200)
