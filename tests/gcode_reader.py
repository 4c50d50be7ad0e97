"""An independent reader for ``hollowprint.gcode/1`` programs (test helper).

It deliberately imports nothing from :mod:`planner`: the G-code is parsed with its own
modal state machine, and the forward kinematics are rebuilt from the formula and the
machine configuration recorded in the program's header, using 3×3 matrices (the module
under test uses component formulas).

Supported: ``G0``/``G1`` with modal ``X Y Z A C E F`` (and modal motion: axis words without a
G code), ``G20``/``G21``, ``G90``/``G91``, ``M82``/``M83``, ``G92`` (axis/E reset), ``;`` and
``( … )`` comments, ``; layer N`` comments and ``; key: value`` header comments.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

AXES = "XYZAC"
_WORD = re.compile(r"([A-Za-z])\s*([-+]?(?:\d+\.?\d*|\.\d+))")
_LAYER = re.compile(r"^\s*layer\s+(-?\d+)\s*$")
_HEADER = re.compile(r"^\s*([A-Za-z_][\w ]*?)\s*:\s*(.*)$")


@dataclass
class ParsedGcode:
    """One row per ``G0``/``G1`` line.

    xyz : (n, 3) machine tool tip after the move, mm (NaN until first set)
    a, c : (n,) rotary axes after the move, degrees (NaN until first set)
    e : (n,) filament fed by the move, mm
    f : (n,) modal feed, mm/min
    words : (n,) str, the letters written on the line (e.g. ``"XYZACF"``)
    layer : (n,) int, from the last ``; layer N`` comment (-1 before any)
    line_no : (n,) int, 1-based source line
    header : ``; key: value`` comments before the first command
    commands : every non-motion command seen, in order (``"G21"``, ``"M83"``, ...)
    """

    xyz: np.ndarray
    a: np.ndarray
    c: np.ndarray
    e: np.ndarray
    f: np.ndarray
    words: list[str]
    layer: np.ndarray
    line_no: np.ndarray
    header: dict[str, str] = field(default_factory=dict)
    commands: list[str] = field(default_factory=list)
    n_lines: int = 0
    n_bytes: int = 0

    @property
    def machine(self) -> dict[str, Any]:
        return json.loads(self.header["machine"])

    def has(self, letter: str) -> np.ndarray:
        """(n,) bool: lines carrying the word ``letter``."""
        return np.array([letter in w for w in self.words], dtype=bool)


def _split_comment(line: str) -> tuple[str, str]:
    code, _, comment = line.partition(";")
    code = re.sub(r"\([^)]*\)", " ", code)
    return code.strip(), comment.strip()


def parse_gcode(source: str | Path) -> ParsedGcode:
    """Parse program text (or a path to a program file)."""
    text = Path(source).read_text() if isinstance(source, Path) else source
    pos = {k: np.nan for k in AXES}
    feed, e_abs, scale = np.nan, 0.0, 1.0
    absolute, relative_e, motion = True, False, None
    layer, started = -1, False
    rows: dict[str, list] = {k: [] for k in ("xyz", "a", "c", "e", "f", "words", "layer", "line")}
    header: dict[str, str] = {}
    commands: list[str] = []
    lines = text.splitlines()
    for no, raw in enumerate(lines, start=1):
        code, comment = _split_comment(raw)
        if comment:
            m = _LAYER.match(comment)
            if m:
                layer = int(m.group(1))
            elif not started and not code:
                h = _HEADER.match(comment)
                if h:
                    header[h.group(1).strip()] = h.group(2).strip()
        if not code:
            continue
        started = True
        words = [(k.upper(), float(v)) for k, v in _WORD.findall(code)]
        gs = [v for k, v in words if k == "G"]
        ms = [v for k, v in words if k == "M"]
        args = {k: v for k, v in words if k not in "GMNT"}
        for g in gs:
            if g in (0, 1):
                motion = int(g)
            else:
                commands.append(f"G{g:g}")
                absolute = {90: True, 91: False}.get(g, absolute)
                scale = {20: 25.4, 21: 1.0}.get(g, scale)
        for mcode in ms:
            commands.append(f"M{mcode:g}")
            relative_e = {82: False, 83: True}.get(mcode, relative_e)
        if 92 in gs:
            for k, v in args.items():
                if k in AXES:
                    pos[k] = v * (scale if k in "XYZ" else 1.0)
                elif k == "E":
                    e_abs = v * scale
            continue
        moving = any(g in (0, 1) for g in gs) or (motion is not None and not gs and not ms
                                                   and any(k in args for k in AXES + "E"))
        if not moving:
            continue
        for k in AXES:
            if k in args:
                v = args[k] * (scale if k in "XYZ" else 1.0)
                pos[k] = v if absolute or np.isnan(pos[k]) else pos[k] + v
        de = 0.0
        if "E" in args:
            v = args["E"] * scale
            de = v if relative_e else v - e_abs
            e_abs = e_abs + v if relative_e else v
        if "F" in args:
            feed = args["F"] * scale
        rows["xyz"].append((pos["X"], pos["Y"], pos["Z"]))
        rows["a"].append(pos["A"])
        rows["c"].append(pos["C"])
        rows["e"].append(de)
        rows["f"].append(feed)
        rows["words"].append("".join(k for k, _ in words if k not in "GMN"))
        rows["layer"].append(layer)
        rows["line"].append(no)
    return ParsedGcode(
        xyz=np.array(rows["xyz"], dtype=float).reshape(-1, 3), a=np.array(rows["a"], dtype=float),
        c=np.array(rows["c"], dtype=float), e=np.array(rows["e"], dtype=float),
        f=np.array(rows["f"], dtype=float), words=rows["words"],
        layer=np.array(rows["layer"], dtype=int), line_no=np.array(rows["line"], dtype=int),
        header=header, commands=commands, n_lines=len(lines), n_bytes=len(text.encode()))


def _rx(a_deg: np.ndarray) -> np.ndarray:
    """(n, 3, 3) rotation matrices about +X."""
    t = np.radians(a_deg)
    c, s, o, z = np.cos(t), np.sin(t), np.ones_like(t), np.zeros_like(t)
    return np.stack([np.stack([o, z, z], -1), np.stack([z, c, -s], -1), np.stack([z, s, c], -1)], -2)


def _rz(c_deg: np.ndarray) -> np.ndarray:
    """(n, 3, 3) rotation matrices about +Z."""
    t = np.radians(c_deg)
    c, s, o, z = np.cos(t), np.sin(t), np.ones_like(t), np.zeros_like(t)
    return np.stack([np.stack([c, -s, z], -1), np.stack([s, c, z], -1), np.stack([z, z, o], -1)], -2)


def forward_kinematics(machine: dict[str, Any], xyz: np.ndarray, a_deg: np.ndarray,
                       c_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Plate-frame tool tip and tool axis from machine axes.

    The header documents ``M(q) = Rx(A)(Rz(C)(q + p0 − cc) + cc − ac) + ac`` with the tool tip
    at ``XYZ`` and the tool axis along machine +Z; solve for ``q`` with the matrix transposes.

    Returns
    -------
    tip : (n, 3) mm, axis : (n, 3) unit
    """
    ac = np.asarray(machine["a_center"], float)
    cc = np.asarray(machine["c_center"], float)
    p0 = np.asarray(machine["plate_origin"], float)
    rx, rz = _rx(np.asarray(a_deg, float)), _rz(np.asarray(c_deg, float))
    inner = np.einsum("nji,nj->ni", rx, np.asarray(xyz, float) - ac) - (cc - ac)   # Rz(C)(q + p0 - cc)
    tip = np.einsum("nji,nj->ni", rz, inner) - p0 + cc
    ez = np.broadcast_to([0.0, 0.0, 1.0], tip.shape)
    axis = np.einsum("nji,nj->ni", rz, np.einsum("nji,nj->ni", rx, ez))
    return tip, axis
