"""Kinematics of a table-table 5-axis machine: an A tilt axis carrying a C rotary table.

Machine
-------
- The linear axes X, Y, Z move the tool (nozzle) tip in the machine frame, mm. The tool is
  fixed in orientation and points along machine −Z; its axis (tip → nozzle) is machine +Z.
- **Tool length:** the commanded ``XYZ`` *is* the tool-tip position. The controller's tool
  length compensation (e.g. ``G43 H…``) is assumed active, so no tool length appears here.
- ``A`` rotates the tilting cradle about the machine X axis, through the point ``a_center``.
- ``C`` rotates the table about its own axis; at ``A = 0`` that axis is parallel to machine
  Z and passes through ``c_center``. The C axis is carried by A.
- The plate (part) frame is fixed to the table. At ``A = C = 0`` its axes are parallel to the
  machine axes and its origin sits at ``plate_origin`` (machine coordinates).

Forward model (exact)
---------------------
A plate-frame point ``q`` (mm) sits at the machine point::

    M(q; A, C) = Rx(A)·( Rz(C)·(q + plate_origin − c_center) + c_center − a_center ) + a_center

with right-handed rotations (angles in degrees, positive counter-clockwise seen from +axis)::

    Rx(A) = [[1, 0, 0], [0, cos A, −sin A], [0, sin A, cos A]]
    Rz(C) = [[cos C, −sin C, 0], [sin C, cos C, 0], [0, 0, 1]]

Hence the tool tip at machine point ``xyz`` is at the plate point
``q = Rz(C)ᵀ·( Rx(A)ᵀ·(xyz − a_center) + a_center − c_center ) + c_center − plate_origin``
and the tool axis (machine +Z) is, in the plate frame,
``n = Rz(C)ᵀ·Rx(A)ᵀ·ez = (sin A·sin C, sin A·cos C, cos A)``.

Inverse
-------
A build direction ``n`` is brought to machine +Z by ``A = ±atan2(|n_xy|, n_z)`` and
``C = atan2(n_x, n_y)`` (for ``+A``) or ``C + 180°`` (for ``−A``): the two solutions
``(A, C)`` and ``(−A, C + 180°)``. :func:`inverse` takes, row after row, the solution
within the limits nearest (Euclidean distance in (A, C), degrees) to the previous row's
angles, with C unwrapped continuously (no 360° jumps; a continuous C axis may run past
±360°). Where ``n`` is (nearly) +Z the C angle is singular and keeps its previous value.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import PlanError

#: slack on the angle limits, degrees
LIMIT_SLACK = 1e-9
#: |n_xy| below this makes C singular: C keeps its previous value
SINGULAR_TOL = 1e-9


class MachineError(PlanError):
    """The machine cannot execute the plan (kinematics or configuration)."""

    code = "machine_error"
    user_error = True


class MachineConfigError(MachineError):
    code = "machine_config_invalid"


class AxisLimitError(MachineError):
    """A build direction needs a rotary angle outside the machine's limits."""

    code = "machine_axis_limit"


def _vec3(value: Any, name: str) -> tuple[float, float, float]:
    arr = np.asarray(value, dtype=np.float64).ravel()
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise MachineConfigError(f"machine {name} must be 3 finite numbers (mm), got {value!r}", field=name)
    return (float(arr[0]), float(arr[1]), float(arr[2]))


def _limits(value: Any, name: str) -> tuple[float, float]:
    arr = np.asarray(value, dtype=np.float64).ravel()
    if arr.shape != (2,) or np.any(np.isnan(arr)) or not arr[0] < arr[1]:
        raise MachineConfigError(f"machine {name} must be (low, high) degrees with low < high, got {value!r}",
                                 field=name)
    return (float(arr[0]), float(arr[1]))


@dataclass(frozen=True)
class AcMachine:
    """Configuration of an A/C table-table machine (see the module docstring for the model).

    Parameters
    ----------
    name : str
        Label written into programs and error messages.
    a_center : (3,) float, mm
        A point on the A axis (parallel to machine X), machine coordinates.
    c_center : (3,) float, mm
        A point on the C axis at ``A = 0`` (parallel to machine Z), machine coordinates.
    plate_origin : (3,) float, mm
        Machine coordinates of the plate frame's origin at ``A = C = 0``.
    a_limits : (2,) float, degrees
        Travel of A, ``(low, high)``; default ``(-120, 120)``.
    c_limits : (2,) float or None, degrees
        Travel of C, ``(low, high)``; ``None`` (default) is a continuous, unbounded C.

    Notes
    -----
    The tool tip is the commanded XYZ (tool length compensation active on the controller).
    """

    name: str = "ac-table-table"
    a_center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    c_center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    plate_origin: tuple[float, float, float] = (0.0, 0.0, 0.0)
    a_limits: tuple[float, float] = (-120.0, 120.0)
    c_limits: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise MachineConfigError("machine name must be a non-empty string", field="name")
        for f in ("a_center", "c_center", "plate_origin"):
            object.__setattr__(self, f, _vec3(getattr(self, f), f))
        a_lim = _limits(self.a_limits, "a_limits")
        if not (np.isfinite(a_lim[0]) and np.isfinite(a_lim[1])) or a_lim[0] < -180.0 or a_lim[1] > 180.0:
            raise MachineConfigError(f"machine a_limits must lie within [-180, 180] degrees, got {self.a_limits!r}",
                                     field="a_limits")
        object.__setattr__(self, "a_limits", a_lim)
        if self.c_limits is not None:
            object.__setattr__(self, "c_limits", _limits(self.c_limits, "c_limits"))

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready description (what the G-code header records)."""
        return {"name": self.name, "kinematics": "table-table A(X) C(table)",
                "a_center": list(self.a_center), "c_center": list(self.c_center),
                "plate_origin": list(self.plate_origin), "a_limits": list(self.a_limits),
                "c_limits": None if self.c_limits is None else list(self.c_limits),
                "tool": "tip = XYZ (tool length compensation active), axis = machine +Z"}

    @classmethod
    def from_dict(cls, values: dict[str, Any]) -> AcMachine:
        """Inverse of :meth:`to_dict` (extra keys are ignored)."""
        keys = ("name", "a_center", "c_center", "plate_origin", "a_limits", "c_limits")
        return cls(**{k: values[k] for k in keys if k in values})


# --- small vector helpers ------------------------------------------------------------------

def _rows3(x: Any, name: str) -> np.ndarray:
    arr = np.asarray(x, dtype=np.float64)
    if arr.ndim == 1 and arr.shape == (3,):
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"{name} must have shape (n, 3), got {arr.shape}")
    return arr


def _angles(x: Any, n: int, name: str) -> np.ndarray:
    arr = np.asarray(x, dtype=np.float64)
    try:
        return np.broadcast_to(arr, (n,)).astype(np.float64)
    except ValueError:
        raise ValueError(f"{name} must be a scalar or have shape ({n},), got {arr.shape}") from None


def _rot_x(v: np.ndarray, ang: np.ndarray) -> np.ndarray:
    """Rotate rows ``v`` (n, 3) about +X by ``ang`` (n,) radians."""
    c, s = np.cos(ang), np.sin(ang)
    return np.column_stack((v[:, 0], c * v[:, 1] - s * v[:, 2], s * v[:, 1] + c * v[:, 2]))


def _rot_z(v: np.ndarray, ang: np.ndarray) -> np.ndarray:
    """Rotate rows ``v`` (n, 3) about +Z by ``ang`` (n,) radians."""
    c, s = np.cos(ang), np.sin(ang)
    return np.column_stack((c * v[:, 0] - s * v[:, 1], s * v[:, 0] + c * v[:, 1], v[:, 2]))


# --- forward --------------------------------------------------------------------------------

def machine_point(machine: AcMachine, q: Any, a_deg: Any, c_deg: Any) -> np.ndarray:
    """Machine coordinates of plate points: ``M(q; A, C)`` of the module docstring.

    Parameters
    ----------
    machine : AcMachine
    q : (n, 3) float, mm, plate frame
    a_deg, c_deg : (n,) float or scalar, degrees

    Returns
    -------
    (n, 3) float, mm, machine frame
    """
    q = _rows3(q, "q")
    a = np.radians(_angles(a_deg, len(q), "a_deg"))
    c = np.radians(_angles(c_deg, len(q), "c_deg"))
    ac, cc, p0 = (np.asarray(v) for v in (machine.a_center, machine.c_center, machine.plate_origin))
    return _rot_x(_rot_z(q + (p0 - cc), c) + (cc - ac), a) + ac


def forward(machine: AcMachine, xyz: Any, a_deg: Any, c_deg: Any) -> tuple[np.ndarray, np.ndarray]:
    """Tool tip and tool axis in the plate (part) frame for given machine axes.

    Parameters
    ----------
    machine : AcMachine
    xyz : (n, 3) float, mm
        Commanded linear axes = tool-tip position in the machine frame.
    a_deg, c_deg : (n,) float or scalar, degrees
        Rotary axes.

    Returns
    -------
    tip : (n, 3) float, mm, plate frame
    axis : (n, 3) float, unit nozzle axis (tip → nozzle) in the plate frame
    """
    xyz = _rows3(xyz, "xyz")
    a = np.radians(_angles(a_deg, len(xyz), "a_deg"))
    c = np.radians(_angles(c_deg, len(xyz), "c_deg"))
    ac, cc, p0 = (np.asarray(v) for v in (machine.a_center, machine.c_center, machine.plate_origin))
    tip = _rot_z(_rot_x(xyz - ac, -a) + (ac - cc), -c) + (cc - p0)
    sa = np.sin(a)
    axis = np.column_stack((sa * np.sin(c), sa * np.cos(c), np.cos(a)))
    return tip, axis


# --- inverse --------------------------------------------------------------------------------

def _c_near(c: float, c_ref: float, c_limits: tuple[float, float] | None) -> float | None:
    """The representative ``c + 360·k`` nearest ``c_ref`` within ``c_limits`` (None: none fits)."""
    k = round((c_ref - c) / 360.0)
    if c_limits is None:
        return c + 360.0 * k
    lo, hi = c_limits
    k_lo = math.ceil((lo - LIMIT_SLACK - c) / 360.0)
    k_hi = math.floor((hi + LIMIT_SLACK - c) / 360.0)
    if k_lo > k_hi:
        return None
    return c + 360.0 * min(max(k, k_lo), k_hi)


def _within(v: float, limits: tuple[float, float]) -> bool:
    return limits[0] - LIMIT_SLACK <= v <= limits[1] + LIMIT_SLACK


def _limit_error(machine: AcMachine, row: int, layer: int | None, n: np.ndarray,
                 candidates: Sequence[tuple[float, float]]) -> AxisLimitError:
    where = f"move {row}" + ("" if layer is None else f" (layer {layer})")
    tilt = math.degrees(math.atan2(math.hypot(n[0], n[1]), n[2]))
    options = " or ".join(f"A = {a:+.3f} deg, C = {c % 360.0:.3f} deg" for a, c in candidates)
    c_lim = "continuous" if machine.c_limits is None else f"[{machine.c_limits[0]:g}, {machine.c_limits[1]:g}] deg"
    msg = (f"{where}: build direction n = ({n[0]:.4f}, {n[1]:.4f}, {n[2]:.4f}) is tilted {tilt:.3f} deg "
           f"from +Z and needs {options}; machine {machine.name!r} allows A in "
           f"[{machine.a_limits[0]:g}, {machine.a_limits[1]:g}] deg, C {c_lim}")
    return AxisLimitError(msg, move=row, layer=layer, tilt_deg=tilt,
                          a_deg=[a for a, _ in candidates], c_deg=[c for _, c in candidates],
                          a_limits=list(machine.a_limits),
                          c_limits=None if machine.c_limits is None else list(machine.c_limits))


def _solve_row(machine: AcMachine, n: np.ndarray, a_ref: float, c_ref: float,
               singular_tol: float, row: int, layer: int | None) -> tuple[float, float]:
    """(A, C) degrees for one unit axis ``n`` (3,), nearest ``(a_ref, c_ref)`` within limits."""
    horiz = math.hypot(n[0], n[1])
    if horiz <= singular_tol:
        c = c_ref if machine.c_limits is None else min(max(c_ref, machine.c_limits[0]), machine.c_limits[1])
        cr = math.radians(c)
        a = math.degrees(math.atan2(math.sin(cr) * n[0] + math.cos(cr) * n[1], n[2]))
        if not _within(a, machine.a_limits):
            raise _limit_error(machine, row, layer, n, [(a, c)])
        return a, c
    a1 = math.degrees(math.atan2(horiz, n[2]))
    c1 = math.degrees(math.atan2(n[0], n[1]))
    candidates = ((a1, c1), (-a1, c1 + 180.0))
    best: tuple[float, float, float] | None = None
    for a, c in candidates:
        if not _within(a, machine.a_limits):
            continue
        cu = _c_near(c, c_ref, machine.c_limits)
        if cu is None:
            continue
        d = math.hypot(a - a_ref, cu - c_ref)
        if best is None or d < best[0] - 1e-12:
            best = (d, a, cu)
    if best is None:
        raise _limit_error(machine, row, layer, n, candidates)
    return best[1], best[2]


def _layer_of(layer: Any, row: int) -> int | None:
    if layer is None:
        return None
    arr = np.asarray(layer)
    return int(arr) if arr.ndim == 0 else int(arr[row])


def rotary_angles(machine: AcMachine, axis: Any, a_prev: float = 0.0, c_prev: float = 0.0, *,
                  layer: Any = None, singular_tol: float = SINGULAR_TOL) -> tuple[np.ndarray, np.ndarray]:
    """A and C (degrees) that bring each plate-frame axis to machine +Z.

    Parameters
    ----------
    machine : AcMachine
    axis : (n, 3) float
        Nozzle axes (build directions) in the plate frame; normalised here.
    a_prev, c_prev : float, degrees
        The angles before the first row (the first row is chosen nearest to them).
    layer : (n,) int or int, optional
        Layer of each row, only used in error messages.
    singular_tol : float
        Rows with ``|n_xy| <= singular_tol`` keep the previous C.

    Returns
    -------
    a_deg, c_deg : (n,) float, degrees; C unwrapped continuously.

    Raises
    ------
    AxisLimitError
        When no solution of a row lies within the limits.

    Notes
    -----
    Rows equal to their predecessor reuse its angles, so the sequential loop runs only over
    the rows where the axis changes (layer changes in a toolpath).
    """
    axis = _rows3(axis, "axis")
    norm = np.linalg.norm(axis, axis=1)
    if np.any(~np.isfinite(norm)) or np.any(norm < 1e-12):
        bad = int(np.flatnonzero(~np.isfinite(norm) | (norm < 1e-12))[0])
        raise ValueError(f"axis of row {bad} is zero or not finite: {axis[bad]}")
    m = len(axis)
    if m == 0:
        return np.zeros(0), np.zeros(0)
    change = np.ones(m, dtype=bool)
    change[1:] = np.any(axis[1:] != axis[:-1], axis=1)
    rows = np.flatnonzero(change)
    units = axis[rows] / norm[rows, None]
    a_seg = np.empty(len(rows))
    c_seg = np.empty(len(rows))
    a_ref, c_ref = float(a_prev), float(c_prev)
    for j, row in enumerate(rows.tolist()):
        a_ref, c_ref = _solve_row(machine, units[j], a_ref, c_ref, singular_tol, row, _layer_of(layer, row))
        a_seg[j], c_seg[j] = a_ref, c_ref
    seg = np.cumsum(change) - 1
    return a_seg[seg], c_seg[seg]


def inverse(machine: AcMachine, pos: Any, axis: Any, a_prev: float = 0.0, c_prev: float = 0.0, *,
            layer: Any = None, singular_tol: float = SINGULAR_TOL
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Machine axes that put the tool tip at ``pos`` with the nozzle along ``axis`` (plate frame).

    Parameters
    ----------
    machine : AcMachine
    pos : (n, 3) float, mm
        Tool-tip positions, plate frame.
    axis : (n, 3) float
        Nozzle axes (tip → nozzle), plate frame; need not be exactly unit.
    a_prev, c_prev : float, degrees
        Rotary angles before the first row.
    layer : (n,) int or int, optional
        Layers, named in error messages.
    singular_tol : float
        See :func:`rotary_angles`.

    Returns
    -------
    xyz : (n, 3) float, mm, machine frame (commanded tool tip)
    a_deg : (n,) float, degrees
    c_deg : (n,) float, degrees, continuous (no 360° jumps)

    Raises
    ------
    AxisLimitError
        An axis needs A (or C) outside the machine's limits; the message names the move
        index, the layer and the needed angles.
    """
    pos = _rows3(pos, "pos")
    axis = _rows3(axis, "axis")
    if len(pos) != len(axis):
        raise ValueError(f"pos has {len(pos)} rows but axis has {len(axis)}")
    a, c = rotary_angles(machine, axis, a_prev, c_prev, layer=layer, singular_tol=singular_tol)
    return machine_point(machine, pos, a, c), a, c
