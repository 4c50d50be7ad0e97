"""The toolpath of a plan as flat, typed arrays (one row per move), plate frame, millimetres.

A move goes from the previous row's ``pos`` to this row's ``pos`` (the first move starts at
the machine's home, which the program writers choose). Every move carries the nozzle axis
at its end; the axis is the build direction n of the layer (unit, pointing from the nozzle
tip up into the nozzle, away from the printed part).

Invariants (checked by :meth:`Toolpath.validate`):
- the axis changes only on ``ROTATE`` moves, and a ``ROTATE`` move starts and ends at least
  ``clearance`` above the planes of the layers it leaves and enters;
- ``e`` (filament length, mm, Eq. 14) is positive only on ``PRINT`` and ``SUPPORT`` moves;
- ``thickness`` (local build thickness k at the move's end, mm) is set on ``PRINT`` moves
  and the moves that link loops on the layer's plane;
- ``feed`` is the tool-tip speed relative to the part, mm/s.

Move kinds:
- ``PRINT``    deposit along a straight segment on the layer's plane;
- ``TRAVEL``   move without extrusion (seam jumps on the plane, hops, moves at clearance);
- ``RETRACT``  lift along +n (end of a layer, or before a long jump);
- ``ROTATE``   change of build direction, only at clearance (may also translate);
- ``APPROACH`` lower along −n onto the layer's plane;
- ``SUPPORT``  deposit support material along a straight segment on the layer's plane (spec §2c):
  extruded like ``PRINT`` but not part of the part (``DEPOSITS`` holds both kinds).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np


class Move(IntEnum):
    PRINT = 0
    TRAVEL = 1
    RETRACT = 2
    ROTATE = 3
    APPROACH = 4
    SUPPORT = 5


#: the move kinds that extrude: the part's beads and the support's
DEPOSITS = (int(Move.PRINT), int(Move.SUPPORT))


def deposits(kind) -> np.ndarray:
    """Mask of the moves (an array of kinds) that extrude: ``PRINT`` and ``SUPPORT``."""
    return np.isin(np.asarray(kind), DEPOSITS)


ARRAYS = ("pos", "axis", "layer", "kind", "thickness", "feed", "e", "width")


@dataclass
class Toolpath:
    """All moves of a plan, in order.

    pos       : (m, 3) float64, tool-tip position at the end of the move, plate frame, mm
    axis      : (m, 3) float64, unit nozzle axis (build direction n) at the end of the move
    layer     : (m,) int32, layer index the move belongs to
    kind      : (m,) int8, a :class:`Move`
    thickness : (m,) float64, local build thickness k at the move's end (0 where undefined), mm
    feed      : (m,) float64, tool-tip speed relative to the part, mm/s
    e         : (m,) float64, filament fed during the move, mm (Eq. 14; 0 unless PRINT)
    width     : (m,) float64, bead width at the move's end, mm: the nozzle diameter w1 on the
                contour-parallel loops; on gap-fill paths the width of the strip they fill, from
                (nearly) 0 up to 1.25·w1 (default: ``meta["bead_width"]``)
    """

    pos: np.ndarray
    axis: np.ndarray
    layer: np.ndarray
    kind: np.ndarray
    thickness: np.ndarray
    feed: np.ndarray
    e: np.ndarray
    width: np.ndarray | None = None
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.pos = np.ascontiguousarray(self.pos, dtype=np.float64).reshape(-1, 3)
        self.axis = np.ascontiguousarray(self.axis, dtype=np.float64).reshape(-1, 3)
        self.layer = np.ascontiguousarray(self.layer, dtype=np.int32).ravel()
        self.kind = np.ascontiguousarray(self.kind, dtype=np.int8).ravel()
        self.thickness = np.ascontiguousarray(self.thickness, dtype=np.float64).ravel()
        self.feed = np.ascontiguousarray(self.feed, dtype=np.float64).ravel()
        self.e = np.ascontiguousarray(self.e, dtype=np.float64).ravel()
        m = len(self.pos)
        if self.width is None:
            self.width = np.full(m, float(self.meta.get("bead_width", 0.0)))
        self.width = np.ascontiguousarray(self.width, dtype=np.float64).ravel()
        for name in ARRAYS:
            if len(getattr(self, name)) != m:
                raise ValueError(f"toolpath array {name!r} has {len(getattr(self, name))} rows, expected {m}")

    def __len__(self) -> int:
        return len(self.pos)

    @classmethod
    def empty(cls) -> Toolpath:
        z = np.zeros(0)
        return cls(np.zeros((0, 3)), np.zeros((0, 3)), z, z, z, z, z, z)

    @classmethod
    def concat(cls, parts: list[Toolpath], meta: dict | None = None) -> Toolpath:
        if not parts:
            return cls.empty()
        return cls(**{a: np.concatenate([getattr(p, a) for p in parts]) for a in ARRAYS}, meta=dict(meta or {}))

    def arrays(self) -> dict[str, np.ndarray]:
        return {a: getattr(self, a) for a in ARRAYS}

    def segment_lengths(self) -> np.ndarray:
        """(m,) float: length of each move (the first from its own position: 0)."""
        d = np.zeros(len(self))
        if len(self) > 1:
            d[1:] = np.linalg.norm(np.diff(self.pos, axis=0), axis=1)
        return d
