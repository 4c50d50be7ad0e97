"""Reading a UR5 program artefact (``ur5_program.json`` / ``.npz``) with schema checks.

Nothing here trusts the file: the schema name and version, every column's shape and dtype,
finiteness, the kinds and the layer order are checked before the agent plans any motion.
Units as written by :mod:`planner.ur5_program`: TCP poses in the robot base frame,
[x, y, z (mm), rx, ry, rz (rad)]; speed in mm/s; e in mm of filament.
"""
from __future__ import annotations

import io
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from planner.toolpath_model import Move, deposits
from planner.ur5_program import SCHEMA_UR5

MAX_BYTES = 2 * 1024**3


class ProgramRejected(Exception):
    """The program file is not one this agent can execute safely (schema, version, content)."""


@dataclass
class UrProgram:
    tcp: np.ndarray            # (n, 6) mm / rad, base frame
    q: np.ndarray              # (n, 6) rad, as planned
    speed: np.ndarray          # (n,) mm/s
    e: np.ndarray              # (n,) mm of filament fed on the move to this waypoint
    rate: np.ndarray           # (n,) mm/s of filament
    kind: np.ndarray           # (n,) int (planner.toolpath_model.Move)
    layer: np.ndarray          # (n,) int
    header: dict

    def __len__(self) -> int:
        return len(self.tcp)

    @property
    def layers(self) -> np.ndarray:
        return np.unique(self.layer)

    def segment_of(self, k: int) -> int | None:
        """The segment (spec §2b) layer ``k`` belongs to; None for a one-segment plan."""
        segs = self.header.get("layer_segments")
        return int(segs[k]) if segs is not None and 0 <= k < len(segs) else None

    def layer_slice(self, k: int) -> slice:
        """The waypoints of layer ``k`` (contiguous: checked on load)."""
        idx = np.flatnonzero(self.layer == k)
        return slice(int(idx[0]), int(idx[-1]) + 1) if len(idx) else slice(0, 0)


def load_program(path: str | Path) -> UrProgram:
    p = Path(path)
    if p.stat().st_size > MAX_BYTES:
        raise ProgramRejected(f"{p.name} is larger than {MAX_BYTES} bytes")
    raw = p.read_bytes()
    try:
        if raw[:2] == b"PK":
            with np.load(io.BytesIO(raw), allow_pickle=False) as z:
                header = json.loads(str(z["header"]))
                cols = {k: z[k] for k in ("tcp", "q", "speed", "e", "extrude_rate", "kind", "layer")}
        else:
            doc = json.loads(raw)
            header = {k: v for k, v in doc.items() if k != "waypoints"}
            cols = {k: np.asarray(v) for k, v in doc["waypoints"].items()}
    except (ValueError, KeyError, TypeError, OSError) as exc:
        raise ProgramRejected(f"{p.name} is not a readable UR5 program: {type(exc).__name__}: {exc}"[:400]) from None
    return _validate(header, cols)


def _validate(header: dict, cols: dict) -> UrProgram:
    schema = header.get("schema")
    if not isinstance(schema, str) or schema.rsplit("/", 1)[0] != SCHEMA_UR5.rsplit("/", 1)[0]:
        raise ProgramRejected(f"unknown program schema {schema!r} (this agent reads {SCHEMA_UR5})")
    if schema != SCHEMA_UR5:
        raise ProgramRejected(f"program schema version {schema!r} is not supported (this agent reads {SCHEMA_UR5})")
    if header.get("frame") != "robot base" or header.get("units", {}).get("length") != "mm":
        raise ProgramRejected("the program is not in the robot base frame in mm")
    n = header.get("count")
    try:
        tcp = np.asarray(cols["tcp"], np.float64).reshape(-1, 6)
        q = np.asarray(cols["q"], np.float64).reshape(-1, 6)
        speed = np.asarray(cols["speed"], np.float64).reshape(-1)
        e = np.asarray(cols["e"], np.float64).reshape(-1)
        rate = np.asarray(cols["extrude_rate"], np.float64).reshape(-1)
        kind = np.asarray(cols["kind"]).astype(np.int64).reshape(-1)
        layer = np.asarray(cols["layer"]).astype(np.int64).reshape(-1)
    except (KeyError, ValueError, TypeError) as exc:
        raise ProgramRejected(f"malformed program columns: {exc}") from None
    lengths = {len(tcp), len(q), len(speed), len(e), len(rate), len(kind), len(layer)}
    if len(lengths) != 1 or (n is not None and lengths != {n}) or not len(tcp):
        raise ProgramRejected(f"program columns disagree in length ({sorted(lengths)}, header count {n})")
    for name, a in (("tcp", tcp), ("q", q), ("speed", speed), ("e", e), ("extrude_rate", rate)):
        if not np.all(np.isfinite(a)):
            raise ProgramRejected(f"program column {name} holds non-finite values")
    if np.any(speed <= 0) or np.any(e < 0) or np.any(rate < 0):
        raise ProgramRejected("program speeds must be positive and E, extrusion rates non-negative")
    if not np.isin(kind, [int(m) for m in Move]).all():
        raise ProgramRejected("program holds unknown move kinds")
    if np.any(np.diff(layer) < 0) or layer.min() < 0:
        raise ProgramRejected("program layers are not in ascending order")
    if np.any(e[~deposits(kind)] > 0):
        raise ProgramRejected("program extrudes on a non-printing move")
    count = header.get("layer_count")
    if count is not None and (not isinstance(count, int) or isinstance(count, bool) or count <= int(layer.max())):
        raise ProgramRejected("layer_count must be an integer above every layer index of the program")
    segs = header.get("layer_segments")
    if segs is not None:
        if (not isinstance(segs, list) or len(segs) <= int(layer.max())
                or not all(isinstance(x, int) and not isinstance(x, bool) and x >= 0 for x in segs)):
            raise ProgramRejected("layer_segments must list a non-negative segment index for every layer")
    return UrProgram(tcp, q, speed, e, rate, kind, layer, header)
