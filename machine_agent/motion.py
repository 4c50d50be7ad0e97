"""A layer of the UR5 program as robot motions: travels, and printed loops whose every segment
gets exactly the plan's filament.

**Extrusion model (the choice, and why it is exact).** A printed loop is sent as one blended
``moveL`` path. The extruder runs at one constant filament rate ``R`` (mm/s) for the loop,
and the TCP speed of each segment is set to ``v_i = L_i · R / E_i`` so that the segment takes
``t_i = L_i / v_i = E_i / R`` and receives ``R · t_i = E_i`` — the plan's E of that segment,
whatever the layer thickness and bead width do along the loop (variable extrusion becomes
variable speed). ``R`` is the loop's planned mean rate ``ΣE / Σ(L/feed)``, lowered when a
segment would need more than the robot's speed limit. The loop's total time is the plan's
(for the unclamped rate). Segments without filament end a loop and are travelled with the
extruder off. What is not modelled: accelerations and blends at corners (the TCP slows
there while the filament rate does not); blends are kept small (``motion.blend``).

Units: input TCP poses in mm / rad (the program), output poses in m / rad, speeds in m/s,
filament in mm and mm/s.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.toolpath_model import Move, deposits

from .program import UrProgram

MIN_SEG_MM = 1e-6


@dataclass
class Travel:
    poses: np.ndarray          # (k, 6) m / rad
    speed: float               # m/s
    first: int                 # index of the first waypoint reached
    kind: str                  # travel, retract, rotate, approach


@dataclass
class PrintLoop:
    poses: np.ndarray          # (k, 6) m / rad
    speeds: np.ndarray         # (k,) m/s, per segment (to each pose)
    rate: float                # filament mm/s, constant over the loop
    filament: float            # mm of filament over the loop (= Σ E of its segments)
    first: int
    e: np.ndarray              # (k,) the plan's E per segment (mm), for the record

    @property
    def seconds(self) -> float:
        return self.filament / self.rate if self.rate > 0 else 0.0


def to_m(tcp_mm: np.ndarray) -> np.ndarray:
    out = np.array(tcp_mm, dtype=np.float64, copy=True)
    out[..., :3] /= 1000.0
    return out


def layer_motions(prog: UrProgram, layer: int, max_speed: float, travel_speed: float | None = None
                  ) -> list[Travel | PrintLoop]:
    """The motions of ``layer`` (see the module docstring); ``max_speed`` in m/s."""
    sl = prog.layer_slice(layer)
    idx = np.arange(sl.start, sl.stop)
    if not len(idx):
        return []
    out: list[Travel | PrintLoop] = []
    kinds = prog.kind[idx]
    printing = deposits(kinds) & (prog.e[idx] > 0)
    i = 0
    while i < len(idx):
        j = i
        while j < len(idx) and printing[j] == printing[i] and (printing[i] or kinds[j] == kinds[i]):
            j += 1
        run = idx[i:j]
        if printing[i] and run[0] > 0:
            out.append(_loop(prog, run, max_speed))
        else:
            v = min(float(prog.speed[run].max()) / 1000.0, max_speed) if travel_speed is None else travel_speed
            out.append(Travel(to_m(prog.tcp[run]), min(v, max_speed), int(run[0]), Move(int(kinds[i])).name.lower()))
        i = j
    return out


def _loop(prog: UrProgram, run: np.ndarray, vmax: float) -> PrintLoop:
    p = prog.tcp[np.concatenate([[run[0] - 1], run]), :3]
    L = np.linalg.norm(np.diff(p, axis=0), axis=1)                  # mm
    e = prog.e[run].astype(float)
    feed = prog.speed[run].astype(float)                              # mm/s planned
    L = np.maximum(L, MIN_SEG_MM)
    planned_t = float(np.sum(L / feed))
    total = float(e.sum())
    rate = total / planned_t
    # the speed limit: v_i = L_i R / E_i <= vmax  =>  R <= vmax E_i / L_i
    rate = min(rate, float(np.min(vmax * 1000.0 * e / L)))
    speeds = (L * rate / e) / 1000.0                                  # m/s
    return PrintLoop(to_m(prog.tcp[run]), speeds, rate, total, int(run[0]), e)


def deposited(loop: PrintLoop, start_mm: np.ndarray) -> np.ndarray:
    """Filament each segment receives when executed at ``loop.speeds`` with ``loop.rate``
    (mm) — the proof that the model reproduces the plan's E (used by the tests on the
    fake controller's record)."""
    p = np.vstack([start_mm[None, :3] / 1000.0, loop.poses[:, :3]])
    L = np.maximum(np.linalg.norm(np.diff(p, axis=0), axis=1), MIN_SEG_MM / 1000.0)
    return loop.rate * L / loop.speeds
