"""Bounded-time fuzz campaign: the mesh readers and intake, the parameter model, the API.

    .venv/bin/python bench/fuzz.py --seconds 600 --api-seconds 240 --out bench/out/fuzz

Targets (``--targets``, default all):

* ``stl_binary``, ``stl_ascii``, ``obj``, ``ply``, ``off``, ``3mf`` — structure-aware generators
  (valid headers with mutated counts, NaN/inf/huge coordinates, truncated bodies, degenerate
  and out-of-range faces, ZIP archives with odd members, sizes, methods, encodings and DTDs);
  ``mutate`` — raw-byte mutation of seeds (tests/data/bad/*, a tiny part in every format,
  ../shared/meshes/straight_cylinder.stl). Each input goes through
  :func:`planner.mesh_io.read_mesh_bytes`, then :func:`planner.intake.intake_raw` and the
  API's :func:`service.uploads.check_mesh_upload` (never the planner itself). Invariant: a
  mesh comes out, or a documented input error (``UnreadableMesh``/``EmptyMesh`` from the
  reader, any ``MeshError``/``ParameterError`` from intake, a 422 ``Unprocessable`` whose
  body renders as JSON) with a non-empty message; nothing else, within ``--call-timeout``
  seconds and ``--max-rss-mb`` of memory.
* ``params_api`` (JSON text into :func:`service.uploads.parse_params_field`),
  ``params_model`` (Python objects into ``PlanParams.model_validate``/``from_mapping``),
  ``params_cli`` (``k=v`` pairs into ``PlanParams.from_cli``). Invariant: valid parameters
  or the documented error, and valid ones satisfy the model's JSON schema (bounds, types,
  finite numbers), its cross-field rules, survive the API -> worker round trip
  (``model_dump(mode="json")`` -> ``model_validate``) and are usable as the planner uses
  them (``numpy.random.default_rng(seed)``).
* ``api`` — schemathesis against a real API process (auth on, PostgreSQL + Redis) with a key
  of each role in turn, for ``--api-seconds`` in total; the API log must hold no traceback.

The mesh and params targets share ``--seconds`` (``--mesh-share`` to the mesh ones), in
round-robin slices, in this one process (hypothesis driven programmatically, its example
database under the out dir). Every distinct failure (exception type and place, or the
invariant broken) is kept with its smallest reproducer under ``<out>/repro/``; known
failures are not re-reported, so the search goes on for new ones. Prints and writes
``<out>/summary.json`` and ``<out>/summary.md``; exits 1 if anything failed.
"""
from __future__ import annotations

import argparse
import dataclasses
import faulthandler
import io
import json
import logging
import math
import os
import random
import re
import resource
import shutil
import signal
import struct
import subprocess
import sys
import threading
import time
import traceback
import warnings
import zipfile
from collections import Counter
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import trimesh
from hypothesis import HealthCheck, Phase, Verbosity, given, seed, settings
from hypothesis import strategies as st
from hypothesis.database import DirectoryBasedExampleDatabase
from hypothesis.errors import HypothesisException
from starlette.responses import JSONResponse

from planner import errors as perr
from planner.intake import intake_raw
from planner.mesh_io import FORMATS, RawMesh, read_mesh_bytes
from planner.params import PlanParams
from service.errors import Unprocessable
from service.uploads import MeshUpload, check_mesh_upload, parse_params_field, sanitise_filename

ROOT = Path(__file__).resolve().parents[1]
BAD = ROOT / "tests" / "data" / "bad"
SHARED_MESH = ROOT.parent / "shared" / "meshes" / "straight_cylinder.stl"
MiB = 1024 * 1024

MESH_TARGETS = ("stl_binary", "stl_ascii", "obj", "ply", "off", "3mf", "mutate")
PARAM_TARGETS = ("params_api", "params_model", "params_cli")
ALL_TARGETS = (*MESH_TARGETS, *PARAM_TARGETS, "api")

#: the 422 codes check_mesh_upload documents (planner codes plus its own)
MESH_CODES = {cls.code for cls in vars(perr).values() if isinstance(cls, type) and issubclass(cls, perr.PlanError)
              and cls.user_error} | {"mesh_unknown_format"}
PARAM_CODES = {"params_invalid", "params_invalid_json"}



# =====================================================================================
# limits: per-call time, memory, a hard watchdog
# =====================================================================================

class CallTimeout(BaseException):
    """Raised by SIGALRM in a call that ran too long (a BaseException: ``except Exception``
    in the code under test must not swallow it)."""


class Violation(Exception):
    """An invariant of the oracle broken (the input was handled, but wrongly)."""

    def __init__(self, kind: str, detail: str = "") -> None:
        super().__init__(f"{kind}: {detail}" if detail else kind)
        self.kind = kind


@dataclass
class Limits:
    call_seconds: float = 5.0
    max_rss: int = 2048 * MiB


LIMITS = Limits()


def _rss() -> int:
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def _peak_rss() -> int:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


@contextmanager
def bounded():
    """Run the block under a SIGALRM timer and check memory afterwards."""
    def _alarm(_sig, _frame):
        raise CallTimeout(f"the call took longer than {LIMITS.call_seconds:g} s")

    peak0 = _peak_rss()
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, LIMITS.call_seconds)
    t0 = time.perf_counter()
    try:
        yield
    except CallTimeout as exc:
        raise Violation("timeout", str(exc)) from None
    except MemoryError as exc:
        raise Violation("memory", f"MemoryError: {exc}") from None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    took = time.perf_counter() - t0
    if took > LIMITS.call_seconds:          # the alarm fired inside C code and was lost
        raise Violation("timeout", f"the call took {took:.1f} s")
    rss, peak = _rss(), _peak_rss()
    if rss > LIMITS.max_rss or (peak > LIMITS.max_rss >= peak0):
        raise Violation("memory", f"RSS {rss / MiB:.0f} MiB, peak {peak / MiB:.0f} MiB "
                                  f"(limit {LIMITS.max_rss / MiB:.0f} MiB)")


class Watchdog(threading.Thread):
    """A call stuck in C code (SIGALRM only interrupts Python code) for ``hard`` seconds: the
    case is written out, the partial summary too, and the process exits 3."""

    def __init__(self, hard: float, on_hang: Callable[[str, Any], None]) -> None:
        super().__init__(daemon=True, name="fuzz-watchdog")
        self.hard, self.on_hang = hard, on_hang
        self.current: tuple[str, Any, float] | None = None
        self._lock = threading.Lock()

    def enter(self, target: str, case: Any) -> None:
        with self._lock:
            self.current = (target, case, time.monotonic())

    def leave(self) -> None:
        with self._lock:
            self.current = None

    def run(self) -> None:
        while True:
            time.sleep(1.0)
            with self._lock:
                cur = self.current
            if cur and time.monotonic() - cur[2] > self.hard:
                faulthandler.dump_traceback(all_threads=True)
                try:
                    self.on_hang(cur[0], cur[1])
                finally:
                    os._exit(3)


def render_json(body: Any) -> bytes:
    """What the API would send (Starlette's JSONResponse: allow_nan=False, UTF-8)."""
    try:
        return JSONResponse(body, status_code=422).body
    except Exception as exc:
        raise Violation("error body not renderable as JSON (a 500)", f"{type(exc).__name__}: {exc}"[:300]) from None


# =====================================================================================
# mesh inputs
# =====================================================================================

@dataclass(frozen=True)
class MeshCase:
    """One input: file name, bytes, parameters for intake, and what the generator knows."""

    name: str
    data: bytes
    params: tuple[tuple[str, Any], ...] = ()
    has_dtd: bool = False

    def __repr__(self) -> str:   # hypothesis prints this for failures
        head = self.data[:60]
        return (f"MeshCase(name={self.name!r}, {len(self.data)} bytes {head!r}..., params={dict(self.params)}, "
                f"has_dtd={self.has_dtd})")


def _tri(v, f):
    return (np.asarray(v, float), np.asarray(f, np.int64))


def _bases() -> list[tuple[np.ndarray, np.ndarray]]:
    box = trimesh.creation.box((10.0, 10.0, 10.0))
    b2 = box.copy()
    b2.apply_translation((30, 0, 0))
    two = trimesh.util.concatenate([box, b2])
    out = [
        _tri([[0, 0, 0], [10, 0, 0], [0, 10, 0]], [[0, 1, 2]]),
        _tri([[0, 0, 0], [10, 0, 0], [0, 10, 0], [0, 0, 10]], [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]),
        _tri(box.vertices, box.faces),
        _tri(box.vertices, box.faces[1:]),                                     # open box
        _tri([[0, 0, 0], [20, 0, 0], [20, 20, 0], [0, 20, 0]], [[0, 1, 2], [0, 2, 3]]),   # flat sheet
        _tri(trimesh.creation.icosphere(subdivisions=1, radius=5).vertices,
             trimesh.creation.icosphere(subdivisions=1, radius=5).faces),
        _tri(two.vertices, two.faces),
    ]
    cyl = trimesh.creation.cylinder(radius=3, height=8, sections=8)
    tor = trimesh.creation.torus(major_radius=6, minor_radius=2, major_sections=8, minor_sections=6)
    out += [_tri(cyl.vertices, cyl.faces), _tri(tor.vertices, tor.faces)]
    return out


BASES = _bases()

SPECIAL_FLOATS = [0.0, -0.0, 1.0, math.nan, math.inf, -math.inf, 5e-324, 1e-300, 1e-38, 3.4028235e38, 3.5e38,
                  1e155, 1e200, 1e300, 1.7976931348623157e308, -1e308, 2.0 ** 53 + 1, 65504.0]
SCALES = [1.0, -1.0, 1e-30, 1e-9, 1e3, 1e6, 1e30, 1e155, 1e300, 0.0]
FLOAT_TOKENS = ["nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e999", "-1e999", "1e-999", "0x1p3", "", "1.2.3",
                "1,5", "+", "-", ".", "e5", "1e", "1_000", "\u0661\u0662", "0" * 300, "9" * 400, "1e+308", "-0",
                "+.5", "5.", "nan(0x1)", "1e-400", "\x00", "1 2"]
INT_TOKENS = ["0", "-1", "-2", "1", "2147483647", "2147483648", "4294967295", "4294967296", "9223372036854775807",
              "18446744073709551616", "1e3", "3.0", "x", "", "-0", "1/2/3", "1//2", "1/", "99999999999999999999"]

floats = st.one_of(st.floats(-100, 100), st.sampled_from(SPECIAL_FLOATS), st.floats())


@st.composite
def meshes(draw) -> tuple[np.ndarray, np.ndarray]:
    """A small mesh from BASES, then transformed and mutated at vertex and face level."""
    v, f = draw(st.sampled_from(BASES))
    v = v.copy()
    f = f.copy()
    with np.errstate(all="ignore"):
        v = v * draw(st.sampled_from([1.0] * 6 + SCALES)) + draw(st.sampled_from([0.0] * 6 + [1e6, -1e300, 1e308]))
    for i, axis, x in draw(maybe(st.tuples(st.integers(0, 1000), st.integers(0, 2), floats), 4)):
        v[i % len(v), axis] = x
    for op, i, j in draw(maybe(st.tuples(st.sampled_from(["dup", "degenerate", "flip", "drop", "oob", "neg", "huge",
                                                          "weld"]), st.integers(0, 1000), st.integers(0, 1000)), 4)):
        if not len(f):
            break
        k = i % len(f)
        if op == "dup":
            f = np.vstack([f, f[k:k + 1]])
        elif op == "degenerate":
            f[k, 1] = f[k, 0]
        elif op == "flip":
            f[k] = f[k, ::-1]
        elif op == "drop":
            f = np.delete(f, k, axis=0)
        elif op == "oob":
            f[k, j % 3] = len(v) + j
        elif op == "neg":
            f[k, j % 3] = -1 - (j % 3)
        elif op == "huge":
            f[k, j % 3] = 2 ** 31 + j
        elif op == "weld":
            v[f[k, 0] % len(v)] = v[f[k, 1] % len(v)]
    if draw(st.booleans()) and len(v) > 1:
        extra = draw(st.integers(0, 3))          # unreferenced vertices
        v = np.vstack([v, v[:extra]])
    return v, f


def _fmt_float(x: float, style: str) -> str:
    if style == "repr":
        return repr(float(x))
    if style == "e":
        return f"{x:e}"
    if style == "g":
        return f"{x:.6g}"
    return f"{x:.3f}"


def _corners(v: np.ndarray, f: np.ndarray) -> np.ndarray:
    """(m, 3, 3) corners; out-of-range indices become NaN (STL stores no indices)."""
    ok = (f >= 0) & (f < len(v))
    out = np.full(f.shape + (3,), np.nan)
    out[ok] = v[f[ok]]
    return out


def maybe(elements, max_size: int):
    """Half the time no mutation at all (so that deep, valid inputs stay common), else 1..max_size."""
    return st.one_of(st.just([]), st.lists(elements, min_size=1, max_size=max_size))


line_ops = maybe(st.tuples(st.sampled_from(["del", "dup", "swap", "garbage", "cut", "upper", "crlf"]),
                           st.integers(0, 10 ** 6), st.binary(max_size=12)), 4)


def _mutate_lines(lines: list[bytes], ops) -> list[bytes]:
    lines = list(lines)
    for op, i, junk in ops:
        if not lines:
            break
        k = i % len(lines)
        if op == "del":
            del lines[k]
        elif op == "dup":
            lines.insert(k, lines[k])
        elif op == "swap":
            lines[k], lines[-1 - k] = lines[-1 - k], lines[k]
        elif op == "garbage":
            lines.insert(k, junk)
        elif op == "cut":
            lines[k] = lines[k][: len(junk)]
        elif op == "upper":
            lines[k] = lines[k].upper()
        elif op == "crlf":
            lines[k] = lines[k] + b"\r"
    return lines


tails = st.tuples(st.one_of(st.none(), st.none(), st.floats(0, 1)), st.binary(max_size=16), st.sampled_from([b"", b"", b"  \n",
                                                                                                 b"\xef\xbb\xbf"]))


def _tail(data: bytes, tail) -> bytes:
    cut, junk, prefix = tail
    if cut is not None:
        data = data[: int(len(data) * cut)]
    return prefix + data + junk


def _names(ext: str):
    return st.sampled_from([f"part.{ext}"] * 4 + [f"PART.{ext.upper()}", "part", f"part.{ext}.bin", "noext",
                                                  "../../etc/part." + ext, "part.stl", "part.3mf", "p\u00e9.\u0000" + ext])


PARAM_VARIANTS: list[tuple[tuple[str, Any], ...]] = [
    (), (), (), (("units", "m"),), (("units", "inch"),), (("repair", False),), (("rotation", [0.0, 90.0, 0.0]),),
    (("rotation", [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0]),), (("rotation", [0.0] * 9),),
    (("build_volume", (1.0, 1.0, 1.0)),), (("max_faces", 3),), (("rotation", [1e308, -1e308, 1e300]),),
]
param_variants = st.sampled_from(PARAM_VARIANTS)


@st.composite
def stl_binary(draw) -> MeshCase:
    v, f = draw(meshes())
    with np.errstate(all="ignore"):
        tri = _corners(v, f).astype("<f4")
    m = len(tri)
    header = draw(st.sampled_from([b"\0" * 80, b"solid fake header of a binary file".ljust(80, b" "),
                                   b"binary STL".ljust(80, b"\0"), bytes(range(80))]))
    count = draw(st.sampled_from(["exact"] * 6 + ["plus", "minus", "zero", "max", "big"]))
    n = {"exact": m, "plus": m + 1, "minus": max(m - 1, 0), "zero": 0, "max": 2 ** 32 - 1, "big": 2 ** 26}[count]
    rec = np.zeros(m, dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    rec["v"] = tri
    normals = draw(st.sampled_from(["zero", "nan", "computed"]))
    if normals == "nan":
        rec["n"] = np.nan
    elif normals == "computed":
        with np.errstate(all="ignore"):
            rec["n"] = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    rec["a"] = draw(st.sampled_from([0, 1, 0xFFFF]))
    data = header + struct.pack("<I", n) + rec.tobytes()
    return MeshCase(draw(_names("stl")), _tail(data, draw(tails)), draw(param_variants))


@st.composite
def stl_ascii(draw) -> MeshCase:
    v, f = draw(meshes())
    style = draw(st.sampled_from(["repr", "e", "g", "f"]))
    tri = _corners(v, f)
    name = draw(st.sampled_from(["part", "", "x" * 300, "with spaces \u00e9"]))
    lines = [f"solid {name}".encode()]
    for t in tri:
        lines += [b" facet normal 0 0 0", b"  outer loop"]
        lines += [("   vertex " + " ".join(_fmt_float(x, style) for x in p)).encode() for p in t]
        lines += [b"  endloop", b" endfacet"]
    lines.append(f"endsolid {name}".encode())
    for i, tok in draw(maybe(st.tuples(st.integers(0, 10 ** 6), st.sampled_from(FLOAT_TOKENS)), 3)):
        vlines = [k for k, ln in enumerate(lines) if ln.lstrip().startswith(b"vertex")]
        if vlines:
            k = vlines[i % len(vlines)]
            parts = lines[k].split()         # an earlier edit may have changed the count ("" or "1 2")
            if len(parts) > 1:
                parts[1 + i % (len(parts) - 1)] = tok.encode()
                lines[k] = b"   " + b" ".join(parts)
    lines = _mutate_lines(lines, draw(line_ops))
    sep = draw(st.sampled_from([b"\n", b"\r\n", b"\n\n", b" \t\n"]))
    return MeshCase(draw(_names("stl")), _tail(sep.join(lines) + sep, draw(tails)), draw(param_variants))


@st.composite
def obj(draw) -> MeshCase:
    v, f = draw(meshes())
    style = draw(st.sampled_from(["repr", "e", "g", "f"]))
    idx = draw(st.sampled_from(["plain", "slash", "double", "triple", "relative"]))
    lines = [b"# fuzz", draw(st.sampled_from([b"o part", b"g group", b"mtllib missing.mtl", b"usemtl x", b"s off"]))]
    for p in v:
        w = draw(st.sampled_from(["", "", " 1.0", " 0", " nan"]))
        lines.append(("v " + " ".join(_fmt_float(x, style) for x in p) + w).encode())
    if idx in ("slash", "triple"):
        lines += [b"vt 0 0", b"vt 1 0", b"vt 0 1"]
    if idx in ("double", "triple"):
        lines += [b"vn 0 0 1"]
    nv = len(v)
    for face in f:
        cells = []
        for a in face:
            a = int(a)
            k = a + 1 if idx != "relative" else a - nv
            cells.append({"plain": f"{k}", "slash": f"{k}/1", "double": f"{k}//1", "triple": f"{k}/1/1",
                          "relative": f"{k}"}[idx])
        lines.append(("f " + " ".join(cells)).encode())
    for i, tok in draw(maybe(st.tuples(st.integers(0, 10 ** 6), st.sampled_from(FLOAT_TOKENS + INT_TOKENS)), 3)):
        k = i % len(lines)
        parts = lines[k].split()
        if len(parts) > 1:
            parts[1 + i % (len(parts) - 1)] = tok.encode()
            lines[k] = b" ".join(parts)
    extra = draw(st.lists(st.sampled_from([b"f 1 2", b"f 1 2 3 4 5 6 7 8", b"f", b"l 1 2", b"p 1", b"v", b"v 1 2",
                                           b"vt", b"f 0 0 0", b"f -1 -2 -3", b"\\", b"v 1 2 3 \\", b"curv 0 1 1 2",
                                           b"f 1/2/3/4 1 1"]), max_size=3))
    lines = _mutate_lines(lines + extra, draw(line_ops))
    return MeshCase(draw(_names("obj")), _tail(b"\n".join(lines) + b"\n", draw(tails)), draw(param_variants))


PLY_TYPES = {"char": "i1", "uchar": "u1", "short": "i2", "ushort": "u2", "int": "i4", "uint": "u4",
             "float": "f4", "double": "f8", "int8": "i1", "uint8": "u1", "int32": "i4", "float32": "f4",
             "float64": "f8"}


@st.composite
def ply(draw) -> MeshCase:
    v, f = draw(meshes())
    fmt = draw(st.sampled_from(["ascii", "binary_little_endian", "binary_big_endian"]))
    vtype = draw(st.sampled_from(["float", "double", "float32", "int", "uchar"]))
    ctype = draw(st.sampled_from(["uchar", "uint8", "int", "ushort", "char"]))
    itype = draw(st.sampled_from(["int", "uint", "int32", "uchar", "short"]))
    colors = draw(st.booleans())
    nv_decl = draw(st.sampled_from(["exact"] * 5 + ["plus", "minus", "zero", "huge", "neg", "word"]))
    nf_decl = draw(st.sampled_from(["exact"] * 5 + ["plus", "minus", "zero", "huge", "neg"]))

    def decl(kind, n):
        return {"exact": str(n), "plus": str(n + 1), "minus": str(max(n - 1, 0)), "zero": "0",
                "huge": str(draw(st.sampled_from([2 ** 31 - 1, 2 ** 32, 10 ** 12, 2 ** 63]))), "neg": "-3",
                "word": "banana"}[kind]

    head = [b"ply", f"format {fmt} 1.0".encode(), b"comment fuzz", f"element vertex {decl(nv_decl, len(v))}".encode(),
            f"property {vtype} x".encode(), f"property {vtype} y".encode(), f"property {vtype} z".encode()]
    if colors:
        head += [b"property uchar red", b"property uchar green", b"property uchar blue"]
    head += [f"element face {decl(nf_decl, len(f))}".encode(),
             f"property list {ctype} {itype} vertex_indices".encode()]
    if draw(st.booleans()):
        head += [b"element edge 0", b"property int vertex1", b"property int vertex2"]
    head.append(b"end_header")
    head = _mutate_lines(head, draw(maybe(st.tuples(st.sampled_from(["del", "dup", "garbage", "cut"]),
                                                       st.integers(0, 10 ** 6), st.binary(max_size=12)),
                                             2)))
    counts = np.full(len(f), 3, np.int64)
    for i, c in draw(maybe(st.tuples(st.integers(0, 1000), st.sampled_from([0, 1, 2, 4, 255, -1, 65535])),
                              2)):
        if len(f):
            counts[i % len(f)] = c
    if fmt == "ascii":
        style = draw(st.sampled_from(["repr", "g", "e"]))
        body = []
        for p in v:
            cells = [_fmt_float(x, style) if vtype in ("float", "double", "float32") else str(int(np.nan_to_num(x)) % 256)
                     for x in p]
            body.append(" ".join(cells + (["255", "0", "0"] if colors else [])).encode())
        for c, face in zip(counts, f):
            idx = [str(int(a)) for a in face][: max(int(c), 0)] + ["0"] * max(int(c) - 3, 0)
            body.append(" ".join([str(int(c))] + idx).encode())
        for i, tok in draw(maybe(st.tuples(st.integers(0, 10 ** 6), st.sampled_from(FLOAT_TOKENS + INT_TOKENS)),
                                    3)):
            if body:
                k = i % len(body)
                parts = body[k].split() or [b""]
                parts[i % len(parts)] = tok.encode()
                body[k] = b" ".join(parts)
        payload = b"\n".join(body) + b"\n"
    else:
        end = "<" if fmt == "binary_little_endian" else ">"
        vdt = [("x", end + PLY_TYPES[vtype]), ("y", end + PLY_TYPES[vtype]), ("z", end + PLY_TYPES[vtype])]
        if colors:
            vdt += [("r", "u1"), ("g", "u1"), ("b", "u1")]
        arr = np.zeros(len(v), dtype=vdt)
        with np.errstate(all="ignore"):
            for k, ax in enumerate("xyz"):
                col = v[:, k]
                if PLY_TYPES[vtype][0] in "iu":
                    col = np.nan_to_num(col, posinf=0, neginf=0).clip(-1e9, 1e9)
                arr[ax] = col.astype(arr[ax].dtype)
        parts = [arr.tobytes()]
        ct, it = np.dtype(end + PLY_TYPES[ctype]), np.dtype(end + PLY_TYPES[itype])
        for c, face in zip(counts, f):
            n = max(int(c), 0)
            ids = (list(face) + [0] * n)[:n]
            with np.errstate(all="ignore"):
                parts.append(np.array([c], np.int64).astype(ct).tobytes() + np.array(ids, np.int64).astype(it).tobytes())
        payload = b"".join(parts)
    data = b"\n".join(head) + b"\n" + payload
    return MeshCase(draw(_names("ply")), _tail(data, draw(tails)), draw(param_variants))


@st.composite
def off(draw) -> MeshCase:
    v, f = draw(meshes())
    style = draw(st.sampled_from(["repr", "g", "e"]))
    magic = draw(st.sampled_from([b"OFF", b"OFF", b"COFF", b"NOFF", b"off", b"OFF BINARY", b"4OFF", b""]))
    nv, nf = len(v), len(f)
    counts = draw(st.sampled_from(["exact"] * 5 + ["plus", "minus", "zero", "huge", "neg", "missing"]))
    cnt = {"exact": f"{nv} {nf} 0", "plus": f"{nv + 1} {nf + 1} 0", "minus": f"{max(nv - 1, 0)} {max(nf - 1, 0)} 0",
           "zero": "0 0 0", "huge": f"{10 ** 12} {2 ** 31} 0", "neg": f"-1 {nf} 0", "missing": f"{nv}"}[counts]
    lines = [magic, cnt.encode()]
    lines += [" ".join(_fmt_float(x, style) for x in p).encode() for p in v]
    lines += [("3 " + " ".join(str(int(a)) for a in face)).encode() for face in f]
    for i, tok in draw(maybe(st.tuples(st.integers(0, 10 ** 6), st.sampled_from(FLOAT_TOKENS + INT_TOKENS)), 3)):
        k = i % len(lines)
        parts = lines[k].split() or [b""]
        parts[i % len(parts)] = tok.encode()
        lines[k] = b" ".join(parts)
    lines = _mutate_lines(lines, draw(line_ops))
    return MeshCase(draw(_names("off")), _tail(b"\n".join(lines) + b"\n", draw(tails)), draw(param_variants))


# --- 3MF ---------------------------------------------------------------------------------

_CT = (b'<?xml version="1.0" encoding="UTF-8"?>\n<Types xmlns="http://schemas.openxmlformats.org/package/2006/'
       b'content-types"><Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-'
       b'3dmodel+xml"/><Default Extension="rels" ContentType="application/vnd.openxmlformats-package.'
       b'relationships+xml"/></Types>')
_RELS = (b'<?xml version="1.0" encoding="UTF-8"?>\n<Relationships xmlns="http://schemas.openxmlformats.org/package/'
         b'2006/relationships"><Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/'
         b'3dmanufacturing/2013/01/3dmodel"/></Relationships>')
_NS = ["http://schemas.microsoft.com/3dmanufacturing/core/2015/02", "", "urn:bogus"]
_DTDS = [
    ('<!DOCTYPE model [<!ENTITY u "millimeter">]>', "&u;"),
    ('<!DOCTYPE model [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">'
     '<!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;"><!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">]>', "&d;"),
    ('<!DOCTYPE model [<!ENTITY x SYSTEM "file:///etc/hostname">]>', "&x;"),
    ('<!DOCTYPE model SYSTEM "http://127.0.0.1:9/model.dtd">', "millimeter"),
    ('<!DOCTYPE model [<!ENTITY % p "<!ENTITY q \'millimeter\'>"> %p;]>', "&q;"),
]
ENCODINGS = ["utf-8"] * 6 + ["utf-8-bom", "latin-1", "ascii", "utf-7", "utf-16", "utf-16-nobom", "cp037", "utf-32"]


def _encode_xml(text: str, enc: str, to_utf7: bool) -> bytes:
    decl = {"utf-8": "UTF-8", "utf-8-bom": "UTF-8", "latin-1": "ISO-8859-1", "ascii": "US-ASCII", "utf-7": "UTF-7",
            "utf-16": "UTF-16", "utf-16-nobom": "UTF-16", "cp037": "IBM037", "utf-32": "UTF-32"}[enc]
    text = text.replace('encoding="UTF-8"', f'encoding="{decl}"')
    if enc == "utf-8":
        return text.encode()
    if enc == "utf-8-bom":
        return b"\xef\xbb\xbf" + text.encode()
    if enc in ("latin-1", "ascii"):
        return text.encode(enc, errors="replace")
    if enc == "utf-7":
        # ASCII-compatible UTF-7: "+" is escaped, markup may be written as base64 (+ADwAIQ- is "<!")
        text = text.replace("+", "+-")
        if to_utf7:
            text = text.replace("<!", "+ADwAIQ-")
        return text.encode("ascii", errors="replace")
    if enc == "utf-16":
        return text.encode("utf-16")
    if enc == "utf-16-nobom":
        return text.encode("utf-16-le")
    if enc == "utf-32":
        return text.encode("utf-32")
    return text.encode("cp037", errors="replace")


@st.composite
def model_xml(draw, clean: bool = False) -> tuple[bytes, bool]:
    """A model part; ``clean``: no mutations of the mesh, the numbers or the text (XML-level
    variation only: declaration, DTD, unit, namespace, components, encoding)."""
    v, f = draw(st.sampled_from(BASES) if clean else meshes())
    style = draw(st.sampled_from(["repr", "g", "e"]))
    decl = draw(st.sampled_from(['<?xml version="1.0" encoding="UTF-8"?>\n'] * 3 + ['<?xml version="1.0"?>\n', "",
                                 '<?xml version="1.1" encoding="UTF-8" standalone="yes"?>\n']))
    dtd, unit_ref = draw(st.one_of(st.just(("", None)), st.just(("", None)), st.just(("", None)),
                                   st.sampled_from(_DTDS)))
    unit = unit_ref or draw(st.sampled_from(["millimeter", "millimeter", "micron", "centimeter", "inch", "foot",
                                             "meter", "", "bogus", "&amp;", "&bogus;"]))
    ns = draw(st.sampled_from(_NS))
    coords = [[_fmt_float(x, style) for x in p] for p in v]
    for i, axis, tok in [] if clean else draw(maybe(st.tuples(st.integers(0, 10 ** 6), st.integers(0, 2),
                                                              st.sampled_from(FLOAT_TOKENS)), 3)):
        coords[i % len(coords)][axis] = tok
    tris = [[str(int(a)) for a in t] for t in f]
    for i, axis, tok in [] if clean else draw(maybe(st.tuples(st.integers(0, 10 ** 6), st.integers(0, 2),
                                                              st.sampled_from(INT_TOKENS)), 3)):
        if tris:
            tris[i % len(tris)][axis] = tok
    esc = lambda s: s.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;")
    verts = "".join(f'<vertex x="{esc(x)}" y="{esc(y)}" z="{esc(z)}"/>' for x, y, z in coords)
    trs = "".join(f'<triangle v1="{esc(a)}" v2="{esc(b)}" v3="{esc(c)}"/>' for a, b, c in tris)
    obj_type = draw(st.sampled_from(["model", "model", "support", "other", "solidsupport"]))
    objects = f'<object id="1" type="{obj_type}"><mesh><vertices>{verts}</vertices><triangles>{trs}</triangles></mesh></object>'
    comp = draw(st.sampled_from(["", "", "", "self", "missing", "chain"]))
    build_id = "1"
    if comp == "self":
        objects += '<object id="2" type="model"><components><component objectid="2"/></components></object>'
        build_id = "2"
    elif comp == "missing":
        objects += '<object id="2" type="model"><components><component objectid="99"/></components></object>'
        build_id = "2"
    elif comp == "chain":
        objects += ('<object id="2" type="model"><components><component objectid="1" transform="2 0 0 0 2 0 0 0 2 '
                    '0 0 0"/><component objectid="1"/></components></object>')
        build_id = "2"
    transform = draw(st.sampled_from(["", "", ' transform="1 0 0 0 1 0 0 0 1 0 0 0"', ' transform="nan 0 0 0 1 0 0 0 1 0 0 0"',
                                      ' transform="1 0 0"', ' transform="1e308 0 0 0 1e308 0 0 0 1e308 0 0 0"',
                                      ' transform="0 0 0 0 0 0 0 0 0 0 0 0"']))
    build_id = draw(st.sampled_from([build_id, build_id, build_id, "99", "", "x"]))
    extras = draw(st.sampled_from(["", "", "<!-- c -->", "<![CDATA[x]]>", "<?pi x?>",
                                   '<metadata name="Title">&amp;&lt;</metadata>', "<unknown><deep/></unknown>"]))
    nsattr = f' xmlns="{ns}"' if ns else ""
    text = (f'{decl}{dtd + chr(10) if dtd else ""}<model unit="{unit}" xml:lang="en-US"{nsattr}>{extras}<resources>'
            f'{objects}</resources><build><item objectid="{build_id}"{transform}/></build></model>')
    ops = [] if clean else draw(maybe(st.tuples(st.sampled_from(["cut", "delete", "insert"]), st.integers(0, 10 ** 6),
                                  st.sampled_from(["<", ">", "&", "\"", "</model>", "\x00", "\u00e9", "<x", "]]>"])),
                        2))
    for op, i, s in ops:
        k = i % (len(text) + 1)
        if op == "cut":
            text = text[:k]
        elif op == "delete":
            text = text[:k] + text[k + len(s):]
        else:
            text = text[:k] + s + text[k:]
    enc = draw(st.sampled_from(ENCODINGS))
    return _encode_xml(text, enc, draw(st.booleans())), bool(dtd)


_ZDATE = (2024, 1, 1, 0, 0, 0)
_METHODS = [zipfile.ZIP_DEFLATED, zipfile.ZIP_DEFLATED, zipfile.ZIP_STORED, zipfile.ZIP_BZIP2, zipfile.ZIP_LZMA]
_MODEL_NAMES = ["3D/3dmodel.model"] * 6 + ["3D/3DModel.model", "3d/3dmodel.model", "/3D/3dmodel.model",
                                           "3D\\3dmodel.model", "3D/../3D/3dmodel.model", "x/3D/3dmodel.model",
                                           "3D/3dmodel.model.bak", "3D/3dmodel.MODEL", "3D/\u00e9.model",
                                           "C:3D/3dmodel.model", "3D/" + "a" * 300 + ".model"]
_EXTRA_MEMBERS = [("Metadata/thumbnail.png", b"\x89PNG\r\n"), ("3D/other.model", b"<model/>"),
                  ("3D/empty.model", b""), ("3D/", b""), ("Metadata/", b""), ("3D/3dmodel.model", b"<dup/>"),
                  ("3D/3DMODEL.MODEL", b"<dup/>"), ("../x.txt", b"x"), ("3D/Textures/t.bin", bytes(1000))]
_HEADER_FIELDS = {"flags": (6, 8, "<H"), "method": (8, 10, "<H"), "crc": (14, 16, "<I"), "csize": (18, 20, "<I"),
                  "usize": (22, 24, "<I"), "namelen": (26, 28, "<H"), "extralen": (28, 30, "<H")}


def _patch(buf: bytearray, which: str, index: int, fld: str, value: int) -> None:
    sig, base = (b"PK\x03\x04", 0) if which == "local" else (b"PK\x01\x02", 1)
    found = [m.start() for m in re.finditer(re.escape(sig), bytes(buf))]
    if not found:
        return
    pos = found[index % len(found)]
    off, fmt = _HEADER_FIELDS[fld][base], _HEADER_FIELDS[fld][2]
    if pos + off + struct.calcsize(fmt) <= len(buf):
        value &= (1 << (8 * struct.calcsize(fmt))) - 1
        struct.pack_into(fmt, buf, pos + off, value)


@st.composite
def threemf(draw) -> MeshCase:
    """Half the time a clean archive around a varied model part (so XML-level cases reach the
    parser), else everything may be odd: members, names, methods, headers, the bytes."""
    clean = draw(st.booleans())
    xml, has_dtd = draw(model_xml(clean))
    members: list[tuple[str, bytes]] = []
    if clean or draw(st.integers(0, 4)):
        members.append(("[Content_Types].xml", _CT))
    if draw(st.booleans()):
        members.append(("_rels/.rels", _RELS))
    members.append(("3D/3dmodel.model" if clean else draw(st.sampled_from(_MODEL_NAMES)), xml))
    if not clean:
        members += draw(st.lists(st.sampled_from(_EXTRA_MEMBERS), max_size=3))
        if draw(st.booleans()):
            members = draw(st.permutations(members))
    out = io.BytesIO()
    zip64 = not clean and draw(st.booleans()) and draw(st.booleans())
    method = draw(st.sampled_from([zipfile.ZIP_DEFLATED, zipfile.ZIP_STORED]))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")          # duplicate names are wanted here
        with zipfile.ZipFile(out, "w") as zf:
            for name, payload in members:
                info = zipfile.ZipInfo(name, _ZDATE)
                info.compress_type = method if clean else draw(st.sampled_from(_METHODS))
                if zip64:
                    with zf.open(info, "w", force_zip64=True) as fh:
                        fh.write(payload)
                else:
                    zf.writestr(info, payload)
            zf.comment = draw(st.sampled_from([b"", b"", b"comment", b"PK\x05\x06" + bytes(18)]))
    buf = bytearray(out.getvalue())
    for which, index, fld, value in [] if clean else draw(maybe(st.tuples(
            st.sampled_from(["local", "central"]), st.integers(0, 20), st.sampled_from(sorted(_HEADER_FIELDS)),
            st.one_of(st.sampled_from([0, 1, 8, 12, 14, 99, 0x41, 0xFFFF, 0xFFFFFFFF, 2 ** 31, 10 * MiB, 600 * MiB]),
                      st.integers(0, 2 ** 32 - 1))), 3)):
        _patch(buf, which, index, fld, value)
    data = bytes(buf)
    mode = "as_is" if clean else draw(st.sampled_from(["as_is"] * 6 + ["truncate", "prefix", "twice", "append"]))
    if mode == "truncate":
        data = data[: draw(st.integers(0, len(data)))]
    elif mode == "prefix":
        data = b"PK" + draw(st.binary(max_size=8)) + data
    elif mode == "twice":
        data = data + data
    elif mode == "append":
        data = data + draw(st.binary(max_size=64))
    return MeshCase(draw(_names("3mf")), data, draw(param_variants), has_dtd=has_dtd)


# --- raw-byte mutation of seeds ----------------------------------------------------------

def _tiny_seeds() -> list[tuple[str, bytes]]:
    box = trimesh.creation.box((10.0, 10.0, 10.0))
    out = [("cube.stl", box.export(file_type="stl")),
           ("cube_ascii.stl", trimesh.exchange.stl.export_stl_ascii(box).encode()),
           ("cube.obj", box.export(file_type="obj").encode() if isinstance(box.export(file_type="obj"), str)
            else box.export(file_type="obj")),
           ("cube.ply", box.export(file_type="ply", encoding="binary")),
           ("cube_ascii.ply", box.export(file_type="ply", encoding="ascii")),
           ("cube.off", box.export(file_type="off").encode() if isinstance(box.export(file_type="off"), str)
            else box.export(file_type="off"))]
    verts = "".join(f'<vertex x="{x:.6g}" y="{y:.6g}" z="{z:.6g}"/>' for x, y, z in box.vertices)
    tris = "".join(f'<triangle v1="{a}" v2="{b}" v3="{c}"/>' for a, b, c in box.faces)
    xml = ('<?xml version="1.0" encoding="UTF-8"?>\n<model unit="millimeter" xmlns="' + _NS[0] + '"><resources>'
           f'<object id="1" type="model"><mesh><vertices>{verts}</vertices><triangles>{tris}</triangles></mesh>'
           '</object></resources><build><item objectid="1"/></build></model>').encode()
    for method, name in ((zipfile.ZIP_DEFLATED, "cube.3mf"), (zipfile.ZIP_STORED, "cube_stored.3mf")):
        b = io.BytesIO()
        with zipfile.ZipFile(b, "w", method) as zf:
            zf.writestr(zipfile.ZipInfo("[Content_Types].xml", _ZDATE), _CT, compress_type=method)
            zf.writestr(zipfile.ZipInfo("3D/3dmodel.model", _ZDATE), xml, compress_type=method)
        out.append((name, b.getvalue()))
    return out


def mutation_seeds() -> list[tuple[str, bytes]]:
    seeds = _tiny_seeds()
    if BAD.is_dir():
        seeds += sorted((p.name, p.read_bytes()) for p in BAD.iterdir()
                        if p.is_file() and p.name not in ("expected.json", "make_corpus.py"))
    if SHARED_MESH.is_file():
        seeds.append((SHARED_MESH.name, SHARED_MESH.read_bytes()))
    return seeds


SEEDS = mutation_seeds()
INTERESTING_INTS = [0, 1, 0x7F, 0x80, 0xFF, 0x7FFF, 0xFFFF, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF, 3, 84, 50]
byte_ops = st.lists(st.tuples(
    st.sampled_from(["flip", "set", "insert", "delete", "dup", "int32", "int16", "truncate", "splice", "float"]),
    st.one_of(st.integers(0, 300), st.integers(0, 2 ** 31)), st.integers(0, 255), st.binary(max_size=16),
    st.sampled_from(INTERESTING_INTS)), min_size=1, max_size=6)


def _mutate_bytes(data: bytes, ops, donor: bytes) -> bytes:
    buf = bytearray(data)
    for op, pos, byte, blob, val in ops:
        n = len(buf)
        k = pos % (n + 1)
        if op == "flip" and n:
            buf[k % n] ^= 1 << (byte % 8)
        elif op == "set" and n:
            buf[k % n] = byte
        elif op == "insert":
            buf[k:k] = blob
        elif op == "delete":
            del buf[k:k + 1 + byte]
        elif op == "dup":
            buf[k:k] = buf[k:k + 1 + byte * 4]
        elif op == "int32" and n >= 4:
            struct.pack_into("<I", buf, min(k, n - 4), val & 0xFFFFFFFF)
        elif op == "int16" and n >= 2:
            struct.pack_into("<H", buf, min(k, n - 2), val & 0xFFFF)
        elif op == "float" and n >= 4:
            struct.pack_into("<f", buf, min(k, n - 4), [math.nan, math.inf, -math.inf, 3e38, 1e-45][val % 5])
        elif op == "truncate":
            del buf[k:]
        elif op == "splice" and donor:
            j = (pos * 7) % len(donor)
            buf[k:k + len(blob) + 1] = donor[j:j + 1 + byte * 8]
    return bytes(buf)


@st.composite
def mutated(draw) -> MeshCase:
    name, data = draw(st.sampled_from(SEEDS))
    donor = draw(st.sampled_from(SEEDS))[1]
    data = _mutate_bytes(data, draw(byte_ops), donor)
    ext = draw(st.sampled_from(["", "", "", "", ".stl", ".obj", ".ply", ".off", ".3mf", ".bin", "none"]))
    if ext == "none":
        name = Path(name).stem
    elif ext:
        name = Path(name).stem + ext
    return MeshCase(name, data, draw(param_variants))


MESH_STRATEGIES = {"stl_binary": stl_binary(), "stl_ascii": stl_ascii(), "obj": obj(), "ply": ply(), "off": off(),
                   "3mf": threemf(), "mutate": mutated()}


# --- the mesh oracle ---------------------------------------------------------------------

class _UploadLog(logging.Handler):
    """check_mesh_upload logs (log.exception) the unexpected errors it turns into 422s: those
    are crashes the API hides; this handler keeps them."""

    def __init__(self) -> None:
        super().__init__(logging.ERROR)
        self.records: list[logging.LogRecord] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.records.append(record)


_UPLOAD_LOG = _UploadLog()
_UPLOAD_LOGGER = logging.getLogger("hollowprint.service.uploads")


def quiet() -> None:
    """For the campaign (not on import: the tests load this module): no warnings and no
    logged tracebacks of check_mesh_upload on the console (the oracle records them)."""
    warnings.filterwarnings("ignore")
    logging.getLogger("trimesh").setLevel(logging.CRITICAL)
    _UPLOAD_LOGGER.propagate = False


def _check_raw(raw: RawMesh) -> None:
    if not isinstance(raw, RawMesh):
        raise Violation("reader returned no RawMesh", type(raw).__name__)
    v, f = raw.vertices, raw.faces
    if v.dtype != np.float64 or v.ndim != 2 or v.shape[1] != 3:
        raise Violation("RawMesh vertices not (n, 3) float64", f"{v.dtype} {v.shape}")
    if f.dtype != np.int64 or f.ndim != 2 or f.shape[1] != 3 or not len(f):
        raise Violation("RawMesh faces not (m, 3) int64", f"{f.dtype} {f.shape}")
    if f.min() < 0 or f.max() >= len(v):
        raise Violation("RawMesh faces index missing vertices")
    if raw.file_format not in FORMATS:
        raise Violation("RawMesh format unknown", raw.file_format)


def _check_message(exc: Exception, where: str) -> None:
    msg = getattr(exc, "message", str(exc))
    if not isinstance(msg, str) or not msg.strip():
        raise Violation(f"{where}: empty error message", type(exc).__name__)
    if "MemoryError" in msg:
        raise Violation("memory", f"{where}: {msg[:200]}")


def check_mesh(case: MeshCase) -> str:
    """The oracle; returns an outcome label, raises on a crash or a broken invariant."""
    _UPLOAD_LOGGER.addHandler(_UPLOAD_LOG)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return _check_mesh(case)
    finally:
        _UPLOAD_LOGGER.removeHandler(_UPLOAD_LOG)
        del _UPLOAD_LOG.records[:]


def _check_mesh(case: MeshCase) -> str:
    params = PlanParams(**dict(case.params))
    with np.errstate(all="ignore"):
        try:
            # the reader refuses a file declaring more than max_faces before parsing it (issue 17)
            raw = read_mesh_bytes(case.data, case.name, max_faces=params.max_faces)
        except (perr.UnreadableMesh, perr.EmptyMesh, perr.TooManyFaces) as exc:
            _check_message(exc, "reader")
            raw, read_code = None, exc.code
        else:
            _check_raw(raw)
            read_code = None
            if case.has_dtd:
                raise Violation("3MF model part with a DTD parsed (documented: refused)")
        intake_code = None
        if raw is not None:
            try:
                intake = intake_raw(raw, "0" * 64, params, source=case.name)
            except (perr.MeshError, perr.ParameterError) as exc:
                _check_message(exc, "intake")
                intake_code = exc.code
            else:
                part = intake.part
                if not np.isfinite(part.vertices).all():
                    raise Violation("intake accepted a part with non-finite vertices")
                vol = intake.report["volume"]
                if not (math.isfinite(vol) and vol > 0):
                    raise Violation("intake accepted a part without a finite positive volume", repr(vol))
                ext = np.ptp(part.vertices, axis=0)
                if np.any(ext > np.asarray(params.build_volume) + 1e-6):
                    raise Violation("intake accepted a part larger than the build volume")
                json.dumps(intake.report, allow_nan=False, default=str)
        # the API's path: the same bytes through check_mesh_upload (its 422 must render)
        n_logged = len(_UPLOAD_LOG.records)
        rejected: Unprocessable | None = None
        try:
            up = check_mesh_upload(case.data, case.name, params)
        except Unprocessable as exc:
            rejected, up = exc, None
        if len(_UPLOAD_LOG.records) > n_logged:
            rec = _UPLOAD_LOG.records[-1]
            if rec.exc_info and rec.exc_info[1] is not None:
                raise rec.exc_info[1]           # the crash check_mesh_upload hid as a 422: its type and place
            raise Violation("check_mesh_upload logged an unexpected error", rec.getMessage())
        # the reader saw the name as given, the upload its sanitised form: compare if the suffix agrees
        same_name = Path(sanitise_filename(case.name)).suffix.lower() == Path(case.name).suffix.lower()
        expected = read_code or intake_code
        if rejected is not None:
            _check_message(rejected, "upload")
            if rejected.status != 422 or rejected.code not in MESH_CODES:
                raise Violation("upload rejected with an undocumented status/code", f"{rejected.status} {rejected.code}")
            render_json(rejected.body())
            if same_name and expected and rejected.code not in (expected, "mesh_unknown_format"):
                raise Violation("upload code differs from the reader/intake", f"{rejected.code} != {expected}")
            if same_name and not expected:
                raise Violation("upload rejected what intake accepted", rejected.code)
            return f"rejected:{rejected.code}"
        if not isinstance(up, MeshUpload) or (same_name and expected):
            raise Violation("upload accepted what the reader/intake rejected", str(expected))
        if not (math.isfinite(up.volume) and up.volume > 0 and up.faces > 0):
            raise Violation("upload accepted with a bad volume/face count", f"{up.volume} {up.faces}")
        render_json(dataclasses.asdict(up))
        return "accepted"


# =====================================================================================
# parameters
# =====================================================================================

SCHEMA = PlanParams.model_json_schema()
FIELDS = list(PlanParams.model_fields)
_UNKNOWN_KEYS = ["bogus", "", "Nozzle_Diameter", "nozzle_diameter ", "__class__", "model_config", "k_min",
                 "\ud800", "\x00", "a" * 1000, "layer_thickness_min.x"]


def _number_props(prop: dict) -> dict:
    for alt in prop.get("anyOf", [prop]):
        if alt.get("type") in ("number", "integer"):
            return alt
    return {}


def _bound_values(name: str) -> list[Any]:
    """Values at and around the field's documented bounds (from the JSON schema)."""
    p = _number_props(SCHEMA["properties"][name])
    vals: list[Any] = []
    for key in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"):
        if key in p:
            b = p[key]
            vals += [b, math.nextafter(b, math.inf), math.nextafter(b, -math.inf), b + 1, b - 1]
            if p.get("type") == "integer":
                vals += [int(b), int(b) + 1, int(b) - 1]
    return vals


NUMERIC_STRINGS = ["1", "0.4", "1e3", "nan", "NaN", "inf", "-inf", "Infinity", "-Infinity", " 0.4 ", "0x10", "1_0",
                   "\u0663", "1e400", "-0", "0.3\x00", "true", "", "null", "4e-1", "+1", "0.0001"]

any_json = st.recursive(st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=10),
                        lambda kids: st.lists(kids, max_size=4) | st.dictionaries(st.text(max_size=8), kids, max_size=4),
                        max_leaves=12)


def _plausible(name: str):
    """Values of the field's documented domain (in bounds, at the bounds, enum members, None
    where optional): most examples should pass validation so the cross-field rules and the
    round trip get exercised."""
    p = SCHEMA["properties"][name]
    opts: list = []
    if "enum" in p:
        opts.append(st.sampled_from(p["enum"]))
    num = _number_props(p)
    if num:
        lo = num.get("minimum", num.get("exclusiveMinimum", -1e6))
        hi = num.get("maximum", num.get("exclusiveMaximum", 1e6))
        if num.get("type") == "integer":
            opts.append(st.integers(int(lo) + ("exclusiveMinimum" in num), int(hi) - ("exclusiveMaximum" in num)))
        else:
            opts.append(st.floats(lo, hi, exclude_min="exclusiveMinimum" in num, exclude_max="exclusiveMaximum" in num))
            opts.append(st.floats(lo, min(hi, lo + 2.0), exclude_min="exclusiveMinimum" in num))
        opts.append(st.sampled_from(_bound_values(name) or [0]))
    if any(alt.get("type") == "null" for alt in p.get("anyOf", [])):
        opts.append(st.none())
    if p.get("type") == "boolean":
        opts.append(st.booleans())
    if name == "rotation":
        opts.append(st.one_of(st.lists(st.floats(-360, 360), min_size=3, max_size=3),
                              st.sampled_from([[0, 0, 90], [1, 0, 0, 0, 1, 0, 0, 0, 1], [0, 1, 0, -1, 0, 0, 0, 0, 1]])))
    if name == "build_volume":
        opts.append(st.lists(st.floats(0.001, 5000), min_size=3, max_size=3))
    return st.one_of(*opts) if opts else any_json


def _weird(name: str):
    """Anything else: NaN/inf (as floats and as strings), huge and negative ints, bools,
    strings, nested JSON, wrong-length arrays."""
    p = SCHEMA["properties"][name]
    opts: list = [floats, st.integers(), st.booleans(), st.none(), st.sampled_from(NUMERIC_STRINGS),
                  st.text(max_size=6), any_json, _plausible(name).map(str)]
    if "enum" in p:
        opts.append(st.sampled_from([v.upper() for v in p["enum"]] + ["", "MM", "furlong", " mm"]))
    if name == "rotation":
        opts.append(st.lists(floats, max_size=10))
        opts.append(st.sampled_from([[0] * 9, [math.nan, 0, 0], ["nan", 0, 0], [math.inf] * 3, ["1e400", 0, 0],
                                     [0, 0], [1e308] * 3]))
    if name == "build_volume":
        opts.append(st.lists(floats, min_size=0, max_size=4))
        opts.append(st.sampled_from([["inf", 1, 1], ["nan", "nan", "nan"], [math.inf] * 3, [1e308, 1e308, 1e308],
                                     (1, 2, 3), {"x": 1}, [0, 1, 1], [-1, 1, 1]]))
    return st.one_of(*opts)


def _field_values(name: str):
    good = _plausible(name)
    return st.one_of(good, good, good, _weird(name))


_FIELD_VALUES = {name: _field_values(name) for name in FIELDS}


def field_values(name: str):
    """Three times in four a plausible value, else a weird one."""
    return _FIELD_VALUES[name]


@st.composite
def param_objects(draw) -> Any:
    """Mostly dicts of real field names with field-aware values; sometimes anything at all."""
    if draw(st.integers(0, 9)) == 0:
        return draw(st.one_of(any_json, st.binary(max_size=8), st.sampled_from([[], "x", 1, None, set()])))
    out: dict[Any, Any] = {}
    for name in draw(st.lists(st.sampled_from(FIELDS), max_size=4, unique=True)):
        out[name] = draw(field_values(name))
    if draw(st.integers(0, 4)) == 0:
        out[draw(st.one_of(st.sampled_from(_UNKNOWN_KEYS), st.text(max_size=5)))] = draw(any_json)
    return out


def _json_text(value: Any) -> str:
    try:
        return json.dumps(value, allow_nan=True, default=str)
    except (TypeError, ValueError):
        return json.dumps(str(value))


JSON_EDITS = ["1e400", "-1e400", "NaN", "Infinity", "-0", "01", "1.", ".5", "0x10", "[", "]", "{", "}", ",", ":",
              '"\\ud800"', '"\\u0000"', "\\", "\x00", "true", "null", '"a":1,"a":2', " " * 10, "\ufeff", "//c"]


@st.composite
def param_texts(draw) -> str:
    kind = draw(st.sampled_from(["fields"] * 5 + ["edited", "edited", "any", "deep", "long", "raw", "dupkeys"]))
    if kind in ("fields", "edited"):
        text = _json_text(draw(param_objects()))
        if kind == "edited":
            for op, i, s in draw(st.lists(st.tuples(st.sampled_from(["insert", "replace"]), st.integers(0, 10 ** 6),
                                                    st.sampled_from(JSON_EDITS)), min_size=1, max_size=3)):
                k = i % (len(text) + 1)
                text = text[:k] + s + text[k + (len(s) if op == "replace" else 0):]
        return text
    if kind == "any":
        return _json_text(draw(any_json))
    if kind == "deep":
        n = draw(st.sampled_from([100, 1000, 5000, 100000]))
        opener = draw(st.sampled_from(["[", '{"a":']))
        return '{"rotation":' + opener * n + "1" + ("]" if opener == "[" else "}") * n + "}"
    if kind == "long":
        return '{"seed": 1' + " " * draw(st.sampled_from([65000, 65536, 70000])) + "}"
    if kind == "dupkeys":
        name = draw(st.sampled_from(FIELDS))
        return f'{{"{name}": 0.3, "{name}": {_json_text(draw(field_values(name)))}}}'
    return draw(st.text(st.characters(codec=None, categories=None), max_size=40))


@st.composite
def cli_pairs(draw) -> list[str]:
    pairs = []
    for _ in range(draw(st.integers(0, 4))):
        key = draw(st.one_of(st.sampled_from(FIELDS), st.sampled_from(_UNKNOWN_KEYS), st.text(max_size=4)))
        if draw(st.booleans()):
            val = _json_text(draw(field_values(key))) if key in FIELDS else _json_text(draw(any_json))
        else:
            val = draw(st.one_of(st.sampled_from(NUMERIC_STRINGS), st.text(max_size=8)))
        pairs.append(draw(st.sampled_from([f"{key}={val}", f" {key} ={val}", f"{key}", f"{key}=={val}"])))
    return pairs


def _check_against_schema(name: str, prop: dict, value: Any) -> None:
    alts = prop.get("anyOf", [prop])
    problems = []
    for alt in alts:
        t = alt.get("type")
        if t == "null":
            if value is None:
                return
            problems.append("not null")
            continue
        if t == "number":
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                problems.append(f"not a number ({type(value).__name__})")
                continue
            if not math.isfinite(value):
                problems.append("not finite (JSON numbers are finite)")
                continue
        elif t == "integer":
            if type(value) is not int:
                problems.append(f"not an int ({type(value).__name__})")
                continue
        elif t == "boolean":
            if type(value) is not bool:
                problems.append("not a bool")
                continue
            return
        elif t == "string":
            if not isinstance(value, str) or ("enum" in alt and value not in alt["enum"]):
                problems.append(f"not one of {alt.get('enum')}")
                continue
            return
        elif t == "array":
            if not isinstance(value, (list, tuple)):
                problems.append("not an array")
                continue
            if not alt.get("minItems", 0) <= len(value) <= alt.get("maxItems", 10 ** 9):
                problems.append("wrong length")
                continue
            items = alt.get("prefixItems") or [alt.get("items", {})] * len(value)
            for k, (sub, x) in enumerate(zip(items, value)):
                _check_against_schema(f"{name}[{k}]", sub, x)
            return
        if t in ("number", "integer"):
            bad = [k for k, ok in (("minimum", lambda b: value >= b), ("maximum", lambda b: value <= b),
                                   ("exclusiveMinimum", lambda b: value > b), ("exclusiveMaximum", lambda b: value < b))
                   if k in alt and not ok(alt[k])]
            if bad:
                problems.append(f"outside {', '.join(f'{k}={alt[k]}' for k in bad)}")
                continue
            return
        return
    raise Violation(f"valid params break the schema of {name.split('[')[0]}", f"{name}={value!r}: {'; '.join(problems)}")


def check_valid_params(p: PlanParams) -> None:
    if not isinstance(p, PlanParams):
        raise Violation("not a PlanParams", type(p).__name__)
    for name, prop in SCHEMA["properties"].items():
        _check_against_schema(name, prop, getattr(p, name))
    if not (p.k_min < p.k_max < p.nozzle_diameter):
        raise Violation("valid params break k_min < k_max < nozzle_diameter", f"{p.k_min} {p.k_max} {p.nozzle_diameter}")
    if not p.overhang_margin < p.overhang_angle:
        raise Violation("valid params break overhang_margin < overhang_angle")
    if p.rotation is not None and len(p.rotation) not in (3, 9):
        raise Violation("valid params: rotation length not 3 or 9")
    if any(x <= 0 for x in p.build_volume):
        raise Violation("valid params: build_volume not positive")
    # the API stores model_dump(mode="json", exclude_defaults=True); the worker validates it again
    doc = p.model_dump(mode="json", exclude_defaults=True)
    try:
        json.dumps(doc, allow_nan=False)
        again = PlanParams.model_validate(doc)
    except Exception as exc:
        raise Violation("valid params do not survive the API -> worker round trip",
                        f"{type(exc).__name__}: {exc}"[:300]) from None
    if again != p:
        raise Violation("valid params change in the API -> worker round trip", f"{doc}"[:300])
    r = p.resolved()
    if not (r.layer_thickness_min > 0 and r.layer_thickness_max > 0 and r.min_wall > 0 and r.geodesic_threshold > 0):
        raise Violation("resolved params not positive")
    try:                                   # how the planner uses the seed (trimesh's surface sampling)
        np.random.default_rng(p.seed)
    except Exception as exc:
        raise Violation("valid params: seed unusable by the planner (numpy.random.default_rng)",
                        f"seed={p.seed!r}: {type(exc).__name__}: {exc}"[:300]) from None


def check_params_api(raw: str) -> str:
    try:
        p = parse_params_field(raw)
    except Unprocessable as exc:
        _check_message(exc, "params")
        if exc.status != 422 or exc.code not in PARAM_CODES:
            raise Violation("params rejected with an undocumented status/code", f"{exc.status} {exc.code}") from None
        render_json(exc.body())
        return f"rejected:{exc.code}"
    check_valid_params(p)
    return "accepted"


def check_params_model(obj: Any) -> str:
    from pydantic import ValidationError
    try:
        p = PlanParams.model_validate(obj)
    except ValidationError as exc:
        if not exc.errors():
            raise Violation("ValidationError without errors") from None
        outcome = "rejected:ValidationError"
        p = None
    else:
        check_valid_params(p)
        outcome = "accepted"
    if isinstance(obj, dict):           # from_mapping: the same verdict, as a ParameterError
        try:
            q = PlanParams.from_mapping(obj)
        except perr.ParameterError as exc:
            _check_message(exc, "from_mapping")
            if p is not None:
                raise Violation("from_mapping rejected what model_validate accepted") from None
            json.dumps(exc.to_dict(), default=str)
        else:
            if p is None or q != p:
                raise Violation("from_mapping and model_validate disagree")
    return outcome


def check_params_cli(pairs: list[str]) -> str:
    try:
        p = PlanParams.from_cli(pairs)
    except perr.ParameterError as exc:
        _check_message(exc, "from_cli")
        return "rejected:ParameterError"
    check_valid_params(p)
    return "accepted"


PARAM_STRATEGIES = {"params_api": param_texts(), "params_model": param_objects(), "params_cli": cli_pairs()}
CHECKS: dict[str, Callable[[Any], str]] = {**{t: check_mesh for t in MESH_TARGETS}, "params_api": check_params_api,
                                           "params_model": check_params_model, "params_cli": check_params_cli}
STRATEGIES = {**MESH_STRATEGIES, **PARAM_STRATEGIES}


# =====================================================================================
# the campaign
# =====================================================================================

def signature(exc: BaseException) -> str:
    if isinstance(exc, Violation):
        return f"Violation: {exc.kind}"
    tb = traceback.extract_tb(exc.__traceback__)
    frames = [f for f in tb if "/hypothesis/" not in f.filename and not f.filename.endswith("bench/fuzz.py")] or tb
    where = f"{Path(frames[-1].filename).name}:{frames[-1].lineno}" if frames else "?"
    return f"{type(exc).__name__} at {where}"


def case_size(case: Any) -> int:
    if isinstance(case, MeshCase):
        return len(case.data) + len(case.name)
    return len(repr(case))


@dataclass
class Failure:
    target: str
    signature: str
    exc_type: str
    message: str
    traceback: str
    case: Any
    count: int = 1
    first_seen_s: float = 0.0

    def reproducer(self, data_file: Path | None = None) -> str:
        c = self.case
        if isinstance(c, MeshCase):
            data = (f"Path({str(data_file)!r}).read_bytes()  # {len(c.data)} bytes" if data_file and len(c.data) > 4096
                    else repr(c.data))
            return (f"from pathlib import Path\n\nfrom planner.mesh_io import read_mesh_bytes\n"
                    f"from planner.params import PlanParams\nfrom service.uploads import check_mesh_upload\n\n"
                    f"data = {data}\nread_mesh_bytes(data, {c.name!r})\n"
                    f"check_mesh_upload(data, {c.name!r}, PlanParams(**{dict(c.params)!r}))\n")
        if self.signature.startswith("FuzzerError"):
            return "# raised while generating an input (a bug of bench/fuzz.py): see the .txt file\n"
        fn = {"params_api": "from service.uploads import parse_params_field\nparse_params_field",
              "params_model": "from planner.params import PlanParams\nPlanParams.model_validate",
              "params_cli": "from planner.params import PlanParams\nPlanParams.from_cli"}[self.target]
        return f"{fn}({c!r})\n"


@dataclass
class Target:
    name: str
    budget: float
    examples: int = 0
    seconds: float = 0.0
    rounds: int = 0
    outcomes: Counter = field(default_factory=Counter)
    failures: dict[str, Failure] = field(default_factory=dict)
    hypothesis_notes: Counter = field(default_factory=Counter)
    use_db: bool = True

    def record(self, exc: BaseException, case: Any, t0: float, prefix: str = "") -> str:
        sig = prefix + signature(exc)
        f = self.failures.get(sig)
        if f is None:
            self.failures[sig] = Failure(self.name, sig, type(exc).__name__, str(exc)[:500],
                                         "".join(traceback.format_exception(exc))[-4000:], case,
                                         first_seen_s=round(time.monotonic() - t0, 1))
        else:
            f.count += 1
            if case_size(case) < case_size(f.case):
                f.case = case
                f.message = str(exc)[:500]
                f.traceback = "".join(traceback.format_exception(exc))[-4000:]
        return sig


class Campaign:
    def __init__(self, out: Path, seed_: int, slice_seconds: float) -> None:
        self.out = out
        self.rng = random.Random(seed_)
        self.slice = slice_seconds
        self.db = DirectoryBasedExampleDatabase(str(out / "hypothesis-db"))
        self.t0 = time.monotonic()
        self.targets: dict[str, Target] = {}
        self.watchdog: Watchdog | None = None
        self.round_deadline = 0.0

    def _test(self, target: Target, known: set[str], state: dict):
        check = CHECKS[target.name]

        def body(case):
            now = time.monotonic()
            if now >= self.round_deadline + (state["grace"] if state["failing"] else 0.0):
                return
            target.examples += 1
            if self.watchdog:
                self.watchdog.enter(target.name, case)
            try:
                with bounded():
                    outcome = check(case)
                target.outcomes[outcome] += 1
            except Exception as exc:
                sig = target.record(exc, case, self.t0)
                target.outcomes["FAILURE"] += 1
                if sig in known:
                    return                 # already reported: keep searching for new ones
                state["failing"] = True
                raise
            finally:
                if self.watchdog:
                    self.watchdog.leave()

        body._hypothesis_internal_add_digest = target.name.encode()
        return given(STRATEGIES[target.name])(body)

    def run_slice(self, target: Target, seconds: float) -> None:
        rate = target.examples / target.seconds if target.seconds > 1 else 5.0
        n = int(min(max(rate * seconds * 1.2, 10), 20000))
        known = set(target.failures)
        state = {"failing": False, "grace": min(60.0, max(seconds, 10.0))}
        test = self._test(target, known, state)
        test = settings(max_examples=n, deadline=None, database=self.db if target.use_db else None, derandomize=False,
                        suppress_health_check=list(HealthCheck), verbosity=Verbosity.quiet,
                        phases=(Phase.reuse, Phase.generate, Phase.target, Phase.shrink),
                        report_multiple_bugs=True, print_blob=False)(seed(self.rng.getrandbits(64))(test))
        t = time.monotonic()
        self.round_deadline = t + seconds
        recorded = sum(f.count for f in target.failures.values())
        try:
            test()
        except KeyboardInterrupt:
            raise
        except BaseException as exc:           # the failures are recorded already; note what hypothesis said
            target.hypothesis_notes[type(exc).__name__] += 1
            if sum(f.count for f in target.failures.values()) == recorded and not isinstance(exc, HypothesisException):
                # raised outside the oracle: a bug of this fuzzer's generator; recorded (and the
                # example database, which would replay it first every round, is dropped)
                target.record(exc, "(generator)", self.t0, prefix="FuzzerError: ")
                target.use_db = False
        finally:
            dt = time.monotonic() - t
            target.seconds += dt
            target.rounds += 1

    def run(self, names: list[str], total: float, mesh_share: float) -> None:
        mesh = [n for n in names if n in MESH_TARGETS]
        prm = [n for n in names if n in PARAM_TARGETS]
        share = {n: (mesh_share if prm else 1.0) * total / len(mesh) for n in mesh}
        share.update({n: ((1 - mesh_share) if mesh else 1.0) * total / len(prm) for n in prm})
        self.targets = {n: Target(n, share[n]) for n in names}
        end = time.monotonic() + total
        while time.monotonic() < end - 1:
            pending = [t for t in self.targets.values() if t.seconds < t.budget - 1]
            if not pending:
                break
            for t in pending:
                left = min(t.budget - t.seconds, end - time.monotonic())
                if left < 1:
                    continue
                self.run_slice(t, min(self.slice, left))
                print(f"  [{time.monotonic() - self.t0:6.0f} s] {t.name:12s} {t.examples:7d} examples "
                      f"{len(t.failures)} failure(s)", flush=True)


# =====================================================================================
# schemathesis on the API
# =====================================================================================

API_CHECKS = ("not_a_server_error,status_code_conformance,content_type_conformance,response_schema_conformance,"
              "response_headers_conformance,use_after_free,ensure_resource_availability")


def _schemathesis_counts(report: Path, stdout: str) -> dict:
    """The run's numbers from schemathesis' JSON report (the stdout summary as a fallback)."""
    res: dict[str, Any] = {}
    try:
        doc = json.loads(report.read_text())
    except (OSError, ValueError):
        doc = None
    if isinstance(doc, dict):
        ops, cases = doc.get("operations") or {}, doc.get("test_cases") or {}
        res["operations"] = f"{ops.get('tested')} tested / {ops.get('selected')} selected / {ops.get('total')} total"
        res["test_cases"] = (f"{cases.get('generated')} generated, {cases.get('with_failures')} with failures, "
                             f"{cases.get('unique_failures')} unique failures, {cases.get('errored')} errored")
        res["generated"] = cases.get("generated")
        res["unique_failures"] = cases.get("unique_failures")
        res["running_time_s"] = round(float(doc.get("running_time") or 0), 1)
        res["stop_reason"] = doc.get("stop_reason")
        res["phases"] = {k: v.get("status") for k, v in (doc.get("phases") or {}).items()}
        res["failures"] = doc.get("failures") or []
        res["errors"] = doc.get("errors") or []
        res["warnings"] = {k: v for k, v in (doc.get("warnings") or {}).items() if v}
        return res
    for label, pat in (("operations", r"API Operations:\s*(.+)"), ("test_cases", r"Test cases:\s*(.+)")):
        m = re.search(pat, stdout, re.M)
        if m:
            res[label] = m.group(1).strip()
    return res


def _seed_api(su, env: dict, url: str, keys: dict[str, str], api_dir: Path) -> dict[str, list[str]]:
    """Real objects for schemathesis to find: two planned jobs (one released to a registered
    machine and claimed by it: a printing job with a claim token), a queued and a cancelled
    one. The planned ones are made by a worker started just for them."""
    import httpx

    mesh = su.tiny_column(api_dir / "tiny.stl").read_bytes()
    seeded: dict[str, list[str]] = {"job_ids": [], "machine_ids": [], "artefact_names": [], "tokens": []}
    auth = {role: {"Authorization": f"Bearer {key}"} for role, key in keys.items()}
    with httpx.Client(base_url=url, timeout=30) as c:
        def submit(name: str) -> str:
            r = c.post("/v1/jobs", files={"file": (name, mesh, "application/octet-stream")},
                       data={"params": su.FAST_PARAMS}, headers=auth["submitter"])
            r.raise_for_status()
            return r.json()["id"]

        planned, printing = submit("planned.stl"), submit("printing.stl")
        worker = su.start_worker(env, api_dir / "worker.log")
        try:
            viewer = httpx.Client(base_url=url, timeout=30, headers=auth["operator"])
            for job in (planned, printing):
                su.wait_state(viewer, job, {"succeeded", "failed"}, timeout=300, procs=(worker,))
            viewer.close()
        finally:
            worker.stop()
        queued, cancelled = submit("queued.stl"), submit("cancelled.stl")
        c.post(f"/v1/jobs/{cancelled}/cancel", headers=auth["operator"])
        seeded["job_ids"] = [planned, printing, queued, cancelled]
        r = c.post("/v1/machines", json={"machine_id": "fuzz-m1", "pool": "default", "info": {"agent": "fuzz"}},
                   headers=auth["machine"])
        if r.status_code == 200:
            seeded["machine_ids"] = ["fuzz-m1"]
            c.post(f"/v1/jobs/{printing}/release", json={"machine": "fuzz-m1"}, headers=auth["operator"])
            claim = c.post("/v1/machines/fuzz-m1/claim", headers=auth["machine"])
            if claim.status_code == 200:
                seeded["tokens"] = [claim.json()["token"]]
        arts = c.get(f"/v1/jobs/{planned}/artefacts", headers=auth["operator"])
        if arts.status_code == 200:
            body = arts.json()
            items = body.get("artefacts", []) if isinstance(body, dict) else body
            seeded["artefact_names"] = [a["name"] for a in items if isinstance(a, dict) and "name" in a][:20]
    return seeded


def _schemathesis_config(path: Path, seeded: dict[str, list[str]]) -> Path:
    """Parameters drawn half the time from the seeded objects (else generated)."""
    binds = {"job_ids": ["path.job_id"], "machine_ids": ["path.machine_id", "body.machine_id"],
             "artefact_names": ["path.name"], "tokens": ["body.token"]}
    params, dicts = [], []
    for name, values in seeded.items():
        if values:
            dicts += [f"[dictionaries.{name}]", "values = [" + ", ".join(json.dumps(v) for v in values) + "]", ""]
            params += [f'"{key}" = {{ dictionary = "{name}", probability = 0.5 }}' for key in binds[name]]
    text = ("[parameters]\n" + "\n".join(params) + "\n\n" if params else "") + "\n".join(dicts)
    path.write_text(text)
    return path


def run_api(seconds: float, out: Path, roles: list[str], seed_: int, db: str) -> dict:
    sys.path.insert(0, str(ROOT / "tests"))
    import service_util as su

    st_bin = Path(sys.executable).with_name("schemathesis")
    if not st_bin.exists():
        st_bin = Path(shutil.which("schemathesis") or "schemathesis")
    api_dir = out / "api"
    if api_dir.exists():
        shutil.rmtree(api_dir)
    api_dir.mkdir(parents=True)
    result: dict[str, Any] = {"roles": {}, "seconds": 0.0, "failures": [], "db": db}
    t0 = time.monotonic()
    ctx = su.pg_database() if db == "pg" else None
    db_url = ctx.__enter__() if ctx else None
    try:
        over: dict[str, str] = {}
        if db_url:
            import redis
            r = redis.Redis(su.REDIS_HOST, su.REDIS_PORT, db=9, socket_connect_timeout=2)
            r.flushdb()                          # Redis db 9: outside the test suite's 10..15
            over = {"database_url": db_url, "broker_url": f"redis://{su.REDIS_HOST}:{su.REDIS_PORT}/9"}
        env = su.service_env(api_dir / "data", **over)
        log = api_dir / "api.log"
        api, url = su.start_api(env, log)
        result["url"] = url
        try:
            keys = {role: su.create_key(env, role, f"fuzz-{role}",
                                        **({"machine": "fuzz-m1", "pools": ["default"]} if role == "machine" else {}))
                    for role in {*roles, "submitter", "operator", "machine"}}
            try:
                seeded = _seed_api(su, env, url, keys, api_dir)
            except Exception as exc:             # fuzz without seeds rather than not at all
                print(f"  [api] seeding failed: {type(exc).__name__}: {exc}", flush=True)
                seeded = {}
            result["seeded"] = seeded
            config = _schemathesis_config(api_dir / "schemathesis.toml", seeded)
            per = max(int(seconds / len(roles)), 5)
            for role in roles:
                rep = api_dir / f"schemathesis-{role}.json"
                cmd = [str(st_bin), "--config-file", str(config), "run", str(ROOT / "openapi" / "openapi.json"),
                       "-u", url, "-H", f"Authorization: Bearer {keys[role]}", "--checks", API_CHECKS,
                       "--phases", "examples,coverage,fuzzing,stateful", "--max-time", str(per), "-w", "1",
                       "--request-timeout", "15", "--seed", str(seed_), "--continue-on-failure",
                       "--suppress-health-check", "all", "--report", "json,junit", "--report-dir", str(api_dir),
                       "--report-json-path", str(rep), "--report-junit-path", str(api_dir / f"junit-{role}.xml"),
                       "--exclude-path", "/v1/jobs/{job_id}/events", "--exclude-path", "/v1/events"]
                t = time.monotonic()
                p = subprocess.run(cmd, capture_output=True, text=True, timeout=per + 300,
                                   env={**os.environ, "SCHEMATHESIS_TELEMETRY": "false", "NO_COLOR": "1"})
                (api_dir / f"schemathesis-{role}.out").write_text(p.stdout + "\n--- stderr ---\n" + p.stderr)
                info = {"exit": p.returncode, "seconds": round(time.monotonic() - t, 1),
                        **_schemathesis_counts(rep, p.stdout)}
                result["roles"][role] = info
                if p.returncode != 0:
                    result["failures"].append({"role": role, "exit": p.returncode,
                                               "unique_failures": info.get("unique_failures"),
                                               "output": f"api/schemathesis-{role}.out"})
                print(f"  [api] {role}: exit {p.returncode} in {info['seconds']} s; {info.get('test_cases', '')}",
                      flush=True)
        finally:
            api.stop()
        text = log.read_text(errors="replace")
        result["api_log_tracebacks"] = text.count("Traceback")
        if result["api_log_tracebacks"]:
            result["failures"].append({"role": "*", "api_log": "api/api.log", "tracebacks": result["api_log_tracebacks"]})
    finally:
        if ctx:
            ctx.__exit__(None, None, None)
    result["seconds"] = round(time.monotonic() - t0, 1)
    return result


# =====================================================================================
# reports
# =====================================================================================

def _slug(s: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "_", s).strip("_")[:80]


def save_failures(camp: Campaign, out: Path) -> list[dict]:
    rdir = out / "repro"
    if rdir.exists():
        shutil.rmtree(rdir)
    rows = []
    for t in camp.targets.values():
        for f in t.failures.values():
            d = rdir / t.name
            d.mkdir(parents=True, exist_ok=True)
            base = d / _slug(f.signature)
            files, data_file = [], None
            if isinstance(f.case, MeshCase):
                ext = Path(f.case.name).suffix if re.fullmatch(r"\.[A-Za-z0-9]{1,4}", Path(f.case.name).suffix) else ".bin"
                data_file = base.with_suffix(ext)
                data_file.write_bytes(f.case.data)
                files.append(str(data_file.relative_to(out)))
            base.with_suffix(".py").write_text(f"# {f.signature}\n# {f.message[:300]}\n" + f.reproducer(data_file))
            base.with_suffix(".txt").write_text(f"{f.signature}\n\n{f.message}\n\n{f.traceback}\ncase: {f.case!r}\n")
            files += [str(base.with_suffix(".py").relative_to(out)), str(base.with_suffix(".txt").relative_to(out))]
            rows.append({"target": t.name, "signature": f.signature, "exception": f.exc_type, "message": f.message,
                         "count": f.count, "first_seen_s": f.first_seen_s, "reproducer_bytes": case_size(f.case),
                         "files": files})
    return rows


def write_summary(camp: Campaign, out: Path, api: dict | None, args, started: float) -> dict:
    import hypothesis
    failures = save_failures(camp, out)
    try:
        sv = subprocess.run([str(Path(sys.executable).with_name("schemathesis")), "--version"], capture_output=True,
                            text=True, timeout=60).stdout.strip()
    except OSError:
        sv = "?"
    summary = {
        "command": " ".join([Path(sys.executable).name, *sys.argv]),
        "seconds_total": round(time.monotonic() - started, 1),
        "versions": {"hypothesis": hypothesis.__version__, "schemathesis": sv, "python": sys.version.split()[0],
                     "trimesh": trimesh.__version__, "numpy": np.__version__},
        "limits": {"call_seconds": LIMITS.call_seconds, "max_rss_mb": LIMITS.max_rss // MiB,
                   "peak_rss_mb": round(_peak_rss() / MiB)},
        "targets": {n: {"examples": t.examples, "seconds": round(t.seconds, 1), "budget_s": round(t.budget, 1),
                        "rounds": t.rounds, "examples_per_s": round(t.examples / t.seconds, 1) if t.seconds else 0,
                        "distinct_failures": len(t.failures), "outcomes": dict(t.outcomes.most_common(12)),
                        "hypothesis": dict(t.hypothesis_notes)} for n, t in camp.targets.items()},
        "failures": failures,
        "api": api,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=str) + "\n")
    md = [f"# Fuzz campaign ({summary['seconds_total']} s)", "", f"`{summary['command']}`", "",
          f"hypothesis {summary['versions']['hypothesis']}, {sv}; per call <= {LIMITS.call_seconds:g} s, "
          f"RSS <= {LIMITS.max_rss // MiB} MiB (peak {summary['limits']['peak_rss_mb']} MiB)", "",
          "| target | examples | seconds | ex/s | failures | top outcomes |", "|---|---:|---:|---:|---:|---|"]
    for n, t in summary["targets"].items():
        top = ", ".join(f"{k} {v}" for k, v in list(t["outcomes"].items())[:4])
        md.append(f"| {n} | {t['examples']} | {t['seconds']} | {t['examples_per_s']} | {t['distinct_failures']} | {top} |")
    if api:
        md += ["", f"## API (schemathesis, {api.get('seconds')} s with setup, database {api.get('db')})", "",
               "| role | exit | seconds | operations | test cases |", "|---|---:|---:|---|---|"]
        for role, info in api.get("roles", {}).items():
            md.append(f"| {role} | {info['exit']} | {info.get('running_time_s', info['seconds'])} | "
                      f"{info.get('operations', '')} | {info.get('test_cases', '')} |")
        md += ["", f"Seeded objects: {api.get('seeded')}", "", f"API log: {api.get('api_log_tracebacks')} traceback(s)"]
    md += ["", f"## Failures ({len(failures)})", ""]
    for f in failures:
        md.append(f"* **{f['target']}** `{f['signature']}` x{f['count']} (first after {f['first_seen_s']} s): "
                  f"{f['message'][:200]} — {', '.join(f['files'])}")
    if api:
        for f in api.get("failures", []):
            md.append(f"* **api** {f}")
    (out / "summary.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    return summary


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=600, help="time for the mesh + params targets together")
    ap.add_argument("--api-seconds", type=float, default=240, help="time for schemathesis (split over the roles)")
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "out" / "fuzz")
    ap.add_argument("--targets", default=",".join(ALL_TARGETS), help=f"comma-separated of {', '.join(ALL_TARGETS)}")
    ap.add_argument("--mesh-share", type=float, default=0.7, help="fraction of --seconds for the mesh targets")
    ap.add_argument("--slice", type=float, default=20.0, help="seconds per target per round")
    ap.add_argument("--call-timeout", type=float, default=5.0)
    ap.add_argument("--max-rss-mb", type=int, default=2048)
    ap.add_argument("--address-space-mb", type=int, default=8192,
                    help="RLIMIT_AS of this process (protects the machine; 0: none)")
    ap.add_argument("--roles", default="operator,submitter,machine")
    ap.add_argument("--api-db", choices=("pg", "sqlite"), default="pg")
    ap.add_argument("--seed", type=int, default=int(time.time()))
    args = ap.parse_args(argv)
    names = [n.strip() for n in args.targets.split(",") if n.strip()]
    unknown = set(names) - set(ALL_TARGETS)
    if unknown:
        ap.error(f"unknown targets: {', '.join(sorted(unknown))}")
    LIMITS.call_seconds, LIMITS.max_rss = args.call_timeout, args.max_rss_mb * MiB
    quiet()
    if args.address_space_mb:
        limit = args.address_space_mb * MiB
        resource.setrlimit(resource.RLIMIT_AS, (limit, resource.getrlimit(resource.RLIMIT_AS)[1]))
    args.out.mkdir(parents=True, exist_ok=True)
    started = time.monotonic()
    camp = Campaign(args.out, args.seed, args.slice)
    print(f"fuzz: seed {args.seed}, {len(SEEDS)} mutation seeds, out {args.out}", flush=True)

    def on_hang(target: str, case: Any) -> None:
        t = camp.targets.get(target)
        if t is not None:
            t.record(Violation("hang", f"stuck in C code > {camp.watchdog.hard:.0f} s"), case, camp.t0)
        write_summary(camp, args.out, None, args, started)

    camp.watchdog = Watchdog(max(30.0, 6 * LIMITS.call_seconds), on_hang)
    camp.watchdog.start()
    fuzz_names = [n for n in names if n != "api"]
    if fuzz_names and args.seconds > 0:
        camp.run(fuzz_names, args.seconds, args.mesh_share)
    api = None
    if args.address_space_mb:               # the API and schemathesis processes are not limited
        resource.setrlimit(resource.RLIMIT_AS, resource.getrlimit(resource.RLIMIT_AS)[1:] * 2)
    if "api" in names and args.api_seconds > 0:
        print("fuzz: schemathesis on the API", flush=True)
        api = run_api(args.api_seconds, args.out, [r.strip() for r in args.roles.split(",") if r.strip()],
                      args.seed % 2 ** 31, args.api_db)
    summary = write_summary(camp, args.out, api, args, started)
    failed = bool(summary["failures"]) or bool(api and api.get("failures"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
