"""G-code for an A/C table-table machine (:mod:`planner.machine_ac`), schema ``hollowprint.gcode/1``.

Layout of a program
-------------------
1. Header comments (``; key: value``): schema, generator, units, the kinematic model formula,
   ``; machine: {JSON}`` (:meth:`AcMachine.to_dict`), ``; params: {JSON}``, counts and the
   number formats. All ASCII.
2. Modes: ``G21`` (mm), ``G90`` (absolute X Y Z A C), ``M83`` (relative E: each ``E`` word is
   the filament fed by that move, ``toolpath.e``), ``G94`` (F in mm/min).
3. One ``G1`` line per toolpath move, in order, words in the order ``X Y Z A C E F``:

   - ``X Y Z`` — machine tool-tip position from :func:`planner.machine_ac.inverse`; a word is
     left out when its value (as written) equals the previous line's (modal);
   - ``A C`` — written on the first move and afterwards only on ``ROTATE`` moves (where they
     change); the axis of a toolpath changes only on ``ROTATE`` moves, at clearance;
   - ``E`` — on every ``PRINT`` move and only there;
   - ``F`` — ``feed · 60`` (mm/min), written when it changes. F is the tool-tip speed relative
     to the part; on moves that turn A/C (``G94`` feeds combine the axes) the real tip speed
     differs, so F is approximate there;
   - a comment line ``; layer N`` precedes the first move of each layer.
4. A closing comment ``; end: …``.

Number formats: X Y Z 4 decimals (mm), A C 5 decimals (degrees), E 5 decimals (mm), F 1
decimal (mm/min). E carries its rounding residual forward: each ``E`` is within 1e-5 mm of
``toolpath.e`` and their running sum within 0.5e-5 mm of the exact total. A tip rebuilt from
the written numbers lies within ~1e-4 mm of ``toolpath.pos`` for parts within a few hundred
mm of the rotary axes (angle rounding 0.5e-5 deg ≈ 8.7e-8 rad).

Controllers interpolate X Y Z A C linearly in machine space, so during a ``ROTATE`` move
the tip's path relative to the part is not a straight line; only its ends are controlled.

Programs are written in chunks (``chunk_moves`` lines at a time), so a million moves never
build one giant string.
"""
from __future__ import annotations

import dataclasses
import io
import json
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import numpy as np

from .errors import PlanError
from .machine_ac import AcMachine, inverse
from .toolpath_model import Move, Toolpath, deposits

SCHEMA_GCODE = "hollowprint.gcode/1"
XYZ_DECIMALS = 4
ANGLE_DECIMALS = 5
E_DECIMALS = 5
F_DECIMALS = 1
#: moves formatted per write
DEFAULT_CHUNK = 65536
#: largest deviation of a move's axis from the axis set by the last ROTATE move
AXIS_TOL = 1e-8

MODEL_FORMULA = ("M(q; A, C) = Rx(A)*(Rz(C)*(q + plate_origin - c_center) + c_center - a_center) + a_center; "
                 "Rx(A) = [[1,0,0],[0,cosA,-sinA],[0,sinA,cosA]], Rz(C) = [[cosC,-sinC,0],[sinC,cosC,0],[0,0,1]]; "
                 "q plate frame, M machine frame, tool tip = XYZ, tool axis = machine +Z")


class GcodeError(PlanError):
    """The toolpath breaks an invariant the writer relies on (a planner bug)."""

    code = "gcode_invalid_toolpath"
    user_error = False


@dataclass(frozen=True)
class GcodeStats:
    """Summary of a written program.

    lines, bytes : int — text lines and bytes written (ASCII, ``\\n`` line ends)
    moves : int — ``G1`` lines (= toolpath moves); layers, rotations : int
    total_e : float — sum of the written E words, mm
    xyz_min, xyz_max : (3,) float — machine travel used, mm; a_range, c_range : degrees
    """

    lines: int
    bytes: int
    moves: int
    layers: int
    rotations: int
    total_e: float
    xyz_min: tuple[float, float, float]
    xyz_max: tuple[float, float, float]
    a_range: tuple[float, float]
    c_range: tuple[float, float]

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


@dataclass
class MachineProgram:
    """The quantised words of every move (integers in units of the last written decimal).

    xyz : (m, 3) int64 (1e-4 mm); a, c : (m,) int64 (1e-5 deg); e : (m,) int64 (1e-5 mm);
    f : (m,) int64 (0.1 mm/min); has_x, has_y, has_z, has_a, has_c, has_e, has_f : (m,) bool,
    which words each line carries; layer_start : (m,) bool; layer : (m,) int32.
    """

    xyz: np.ndarray
    a: np.ndarray
    c: np.ndarray
    e: np.ndarray
    f: np.ndarray
    has_x: np.ndarray
    has_y: np.ndarray
    has_z: np.ndarray
    has_a: np.ndarray
    has_c: np.ndarray
    has_e: np.ndarray
    has_f: np.ndarray
    layer_start: np.ndarray
    layer: np.ndarray
    #: (m,) bool: the first support move after a non-support deposit or layer start, and the first
    #: part move after support (comment lines ``; support`` / ``; part`` before them, as slicers' ;TYPE:)
    type_start: np.ndarray | None = None
    support: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.a)


# --- preparation ------------------------------------------------------------------------------

def held_axes(toolpath: Toolpath) -> np.ndarray:
    """(m, 3) float: at each move the axis set by the last ``ROTATE`` move (or the first move).

    Raises
    ------
    GcodeError
        When a non-``ROTATE`` move changes the axis by more than :data:`AXIS_TOL`.
    """
    m = len(toolpath)
    sets = toolpath.kind == Move.ROTATE
    if m:
        sets[0] = True
    src = np.maximum.accumulate(np.where(sets, np.arange(m), 0)) if m else np.zeros(0, dtype=np.int64)
    held = toolpath.axis[src]
    dev = np.linalg.norm(toolpath.axis - held, axis=1) if m else np.zeros(0)
    if m and dev.max() > AXIS_TOL:
        i = int(np.argmax(dev > AXIS_TOL))
        raise GcodeError(f"move {i} (layer {int(toolpath.layer[i])}, kind {Move(int(toolpath.kind[i])).name}) "
                         f"changes the nozzle axis by {dev[i]:.3g} without a ROTATE move",
                         move=i, layer=int(toolpath.layer[i]))
    return held


def _quantise(x: np.ndarray, decimals: int) -> np.ndarray:
    return np.rint(np.asarray(x, dtype=np.float64) * 10.0 ** decimals).astype(np.int64)


def _changed(q: np.ndarray) -> np.ndarray:
    out = np.ones(len(q), dtype=bool)
    out[1:] = q[1:] != q[:-1]
    return out


def machine_program(toolpath: Toolpath, machine: AcMachine, a_prev: float = 0.0,
                    c_prev: float = 0.0) -> MachineProgram:
    """Inverse kinematics, quantisation and modal word selection for every move.

    Parameters
    ----------
    toolpath : Toolpath
    machine : AcMachine
    a_prev, c_prev : float, degrees — rotary angles before the program

    Returns
    -------
    MachineProgram

    Raises
    ------
    planner.machine_ac.AxisLimitError
        A layer's build direction is outside the machine's A (or C) limits.
    GcodeError
        The axis changes on a move that is not ``ROTATE``.
    """
    if not np.all(np.isfinite(toolpath.pos)) or not np.all(np.isfinite(toolpath.feed)) \
            or not np.all(np.isfinite(toolpath.e)):
        raise GcodeError("toolpath holds non-finite positions, feeds or E values")
    held = held_axes(toolpath)
    xyz, a, c = inverse(machine, toolpath.pos, held, a_prev, c_prev, layer=toolpath.layer)
    m = len(toolpath)
    printing = deposits(toolpath.kind)
    e_cum = _quantise(np.cumsum(np.where(printing, toolpath.e, 0.0)), E_DECIMALS)
    e_q = np.diff(e_cum, prepend=np.int64(0))
    qxyz = _quantise(xyz, XYZ_DECIMALS)
    qa, qc = _quantise(a, ANGLE_DECIMALS), _quantise(c, ANGLE_DECIMALS)
    qf = _quantise(toolpath.feed * 60.0, F_DECIMALS)
    first = np.zeros(m, dtype=bool)
    if m:
        first[0] = True
    may_rotate = first | (toolpath.kind == Move.ROTATE)
    return MachineProgram(
        xyz=qxyz, a=qa, c=qc, e=e_q, f=qf,
        has_x=_changed(qxyz[:, 0]), has_y=_changed(qxyz[:, 1]), has_z=_changed(qxyz[:, 2]),
        has_a=_changed(qa) & may_rotate, has_c=_changed(qc) & may_rotate,
        has_e=printing, has_f=_changed(qf),
        layer_start=_changed(toolpath.layer), layer=toolpath.layer, **_types(toolpath))


def _types(toolpath: Toolpath) -> dict:
    """Where the deposit type changes between part and support (only in plans with support)."""
    sup = toolpath.kind == Move.SUPPORT
    if not sup.any():
        return {}
    dep = np.flatnonzero(deposits(toolpath.kind))
    start = np.zeros(len(toolpath), bool)
    if len(dep):
        prev = np.r_[False, sup[dep][:-1]]
        new_layer = np.r_[True, toolpath.layer[dep][1:] != toolpath.layer[dep][:-1]]
        start[dep] = (sup[dep] != prev) | (new_layer & sup[dep])
    return {"type_start": start, "support": sup}


# --- formatting ---------------------------------------------------------------------------------

def _words(letter: str, q: np.ndarray, mask: np.ndarray, decimals: int) -> list[str]:
    """``" X1.2345"``-style words where ``mask``, ``""`` elsewhere; q in units of 10**-decimals."""
    out = [""] * len(q)
    idx = np.flatnonzero(mask)
    vals = (q[idx] / 10.0 ** decimals).tolist()
    for i, v in zip(idx.tolist(), vals):
        out[i] = f" {letter}{v:.{decimals}f}"
    return out


def format_moves(prog: MachineProgram, start: int, stop: int) -> str:
    """The text of moves ``start:stop`` (with their layer comments), ``\\n``-terminated lines."""
    sl = slice(start, stop)
    cols = (
        _words("X", prog.xyz[sl, 0], prog.has_x[sl], XYZ_DECIMALS),
        _words("Y", prog.xyz[sl, 1], prog.has_y[sl], XYZ_DECIMALS),
        _words("Z", prog.xyz[sl, 2], prog.has_z[sl], XYZ_DECIMALS),
        _words("A", prog.a[sl], prog.has_a[sl], ANGLE_DECIMALS),
        _words("C", prog.c[sl], prog.has_c[sl], ANGLE_DECIMALS),
        _words("E", prog.e[sl], prog.has_e[sl], E_DECIMALS),
        _words("F", prog.f[sl], prog.has_f[sl], F_DECIMALS),
    )
    prefix = [""] * (stop - start)
    for i, layer in zip(np.flatnonzero(prog.layer_start[sl]).tolist(), prog.layer[sl][prog.layer_start[sl]].tolist()):
        prefix[i] = f"; layer {layer}\n"
    if prog.type_start is not None:
        for i in np.flatnonzero(prog.type_start[sl]).tolist():
            prefix[i] += "; support\n" if prog.support[start + i] else "; part\n"
    lines = [p + "G1" + x + y + z + a + c + e + f for p, x, y, z, a, c, e, f in zip(prefix, *cols)]
    return "\n".join(lines) + "\n" if lines else ""


def _params_dict(params: Any) -> dict[str, Any]:
    if params is None:
        return {}
    if hasattr(params, "model_dump"):
        return params.model_dump(mode="json")
    if isinstance(params, Mapping):
        return dict(params)
    if dataclasses.is_dataclass(params) and not isinstance(params, type):
        return dataclasses.asdict(params)
    return dict(vars(params))


def _stats_values(prog: MachineProgram, toolpath: Toolpath) -> dict[str, Any]:
    """Counts and ranges of the written numbers (the :class:`GcodeStats` fields but lines/bytes)."""
    m = len(prog)
    xyz = prog.xyz / 10.0 ** XYZ_DECIMALS if m else np.zeros((1, 3))
    a = prog.a / 10.0 ** ANGLE_DECIMALS if m else np.zeros(1)
    c = prog.c / 10.0 ** ANGLE_DECIMALS if m else np.zeros(1)
    return {
        "moves": m,
        "layers": int(prog.layer_start.sum()),
        "rotations": int(np.count_nonzero(toolpath.kind == Move.ROTATE)),
        "total_e": float(prog.e.sum()) / 10.0 ** E_DECIMALS,
        "xyz_min": tuple(float(v) for v in xyz.min(axis=0)),
        "xyz_max": tuple(float(v) for v in xyz.max(axis=0)),
        "a_range": (float(a.min()), float(a.max())),
        "c_range": (float(c.min()), float(c.max())),
    }


def _json(value: Any) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"), default=str, ensure_ascii=True)


def header_lines(machine: AcMachine, params: Any, values: dict[str, Any]) -> list[str]:
    """The header comments and mode lines (no line ends); ``values`` from the program's stats."""
    lo, hi = values["xyz_min"], values["xyz_max"]
    a_lo, a_hi = values["a_range"]
    c_lo, c_hi = values["c_range"]
    formats = (f"X Y Z {XYZ_DECIMALS} decimals, A C {ANGLE_DECIMALS} decimals, "
               f"E {E_DECIMALS} decimals, F {F_DECIMALS} decimal")
    counts = (f"{values['moves']}, layers: {values['layers']}, rotations: {values['rotations']}, "
              f"total_e: {values['total_e']:.5f}")
    travel = (f"X [{lo[0]:.4f}, {hi[0]:.4f}] Y [{lo[1]:.4f}, {hi[1]:.4f}] Z [{lo[2]:.4f}, {hi[2]:.4f}] "
              f"A [{a_lo:.5f}, {a_hi:.5f}] C [{c_lo:.5f}, {c_hi:.5f}]")
    return [
        f"; schema: {SCHEMA_GCODE}",
        "; generator: hollowprint planner.gcode",
        "; units: mm (X Y Z E), degrees (A C), mm/min (F); E relative (M83), filament length per move",
        f"; model: {MODEL_FORMULA}",
        f"; machine: {_json(machine.to_dict())}",
        f"; params: {_json(_params_dict(params))}",
        f"; formats: {formats}",
        "; feed: F = tool-tip speed relative to the part * 60 (approximate on moves turning A/C)",
        f"; moves: {counts}",
        f"; travel: {travel}",
        "G21 ; millimetres",
        "G90 ; absolute X Y Z A C",
        "M83 ; relative E",
        "G94 ; feed per minute",
    ]


def _chunks(prog: MachineProgram, values: dict[str, Any], machine: AcMachine, params: Any,
            chunk_moves: int) -> Iterator[str]:
    if chunk_moves < 1:
        raise ValueError("chunk_moves must be positive")
    yield "\n".join(header_lines(machine, params, values)) + "\n"
    for start in range(0, len(prog), chunk_moves):
        yield format_moves(prog, start, min(start + chunk_moves, len(prog)))
    yield f"; end: {values['moves']} moves, total_e {values['total_e']:.5f}\n"


def iter_gcode(toolpath: Toolpath, machine: AcMachine, params: Any = None, *,
               chunk_moves: int = DEFAULT_CHUNK, a_prev: float = 0.0, c_prev: float = 0.0
               ) -> Iterator[str]:
    """The program as text chunks (each a run of whole ``\\n``-terminated lines).

    The kinematics are solved for the whole toolpath when this is called, so an
    :class:`~planner.machine_ac.AxisLimitError` is raised before any text is produced.
    Arguments as :func:`write_gcode`.
    """
    prog = machine_program(toolpath, machine, a_prev, c_prev)
    return _chunks(prog, _stats_values(prog, toolpath), machine, params, chunk_moves)


def gcode_string(toolpath: Toolpath, machine: AcMachine, params: Any = None, **kwargs: Any) -> str:
    """The whole program as one string (for small toolpaths and tests)."""
    return "".join(iter_gcode(toolpath, machine, params, **kwargs))


PathOrStream = str | Path | IO[str] | IO[bytes]


def _is_binary(stream: Any) -> bool:
    return isinstance(stream, (io.RawIOBase, io.BufferedIOBase)) or "b" in str(getattr(stream, "mode", ""))


def write_gcode(toolpath: Toolpath, machine: AcMachine, params: Any, out: PathOrStream, *, chunk_moves: int = DEFAULT_CHUNK,
                a_prev: float = 0.0, c_prev: float = 0.0) -> GcodeStats:
    """Write the program of ``toolpath`` for ``machine``, chunk by chunk.

    Parameters
    ----------
    toolpath : Toolpath
        Moves in the plate frame (mm), axes = build directions.
    machine : AcMachine
    params : PlanParams, mapping, dataclass or None
        Recorded in the header (``; params: {JSON}``); not otherwise used.
    out : str, Path or stream
        A file path (written, then closed) or an open text or binary stream (left open).
    chunk_moves : int
        Moves formatted per write.
    a_prev, c_prev : float, degrees
        Rotary angles before the program (the first move's solution is chosen nearest).

    Returns
    -------
    GcodeStats

    Raises
    ------
    planner.machine_ac.AxisLimitError
        Before anything is written, when a build direction is out of the machine's limits.
    GcodeError
        Before anything is written, when the axis changes on a move that is not ``ROTATE``.
    """
    if chunk_moves < 1:
        raise ValueError("chunk_moves must be positive")
    prog = machine_program(toolpath, machine, a_prev, c_prev)
    values = _stats_values(prog, toolpath)
    chunks = _chunks(prog, values, machine, params, chunk_moves)
    if isinstance(out, (str, Path)):
        with open(out, "w", encoding="ascii", newline="\n") as fh:
            lines, size = _write_chunks(fh, chunks, binary=False)
    else:
        lines, size = _write_chunks(out, chunks, binary=_is_binary(out))
    return GcodeStats(lines=lines, bytes=size, **values)


def _write_chunks(stream: Any, chunks: Iterator[str], binary: bool) -> tuple[int, int]:
    """Write every chunk; returns (lines, bytes). The text is ASCII: one byte per character."""
    n_lines = n_bytes = 0
    for text in chunks:
        stream.write(text.encode("ascii") if binary else text)
        n_lines += text.count("\n")
        n_bytes += len(text)
    return n_lines, n_bytes


def gcode_stats(source: str | Path | IO[str]) -> dict[str, int]:
    """Count lines, bytes, ``G1`` moves and layer comments of a written program (streamed)."""
    counts = {"lines": 0, "bytes": 0, "moves": 0, "layers": 0}

    def consume(fh: IO[str]) -> None:
        for line in fh:
            counts["lines"] += 1
            counts["bytes"] += len(line.encode("ascii", errors="replace"))
            if line.startswith("G1"):
                counts["moves"] += 1
            elif line.startswith("; layer "):
                counts["layers"] += 1

    if isinstance(source, (str, Path)):
        with open(source, encoding="ascii", newline="") as fh:
            consume(fh)
    else:
        consume(source)
    return counts
