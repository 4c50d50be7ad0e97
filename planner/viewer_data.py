"""``viewer.bin`` (schema ``hollowprint.viewer/1``): a plan packed for a browser 3-D viewer.

The file is read without parsing, through typed-array views::

    bytes 0..7       magic b"HPVIEW01"
    bytes 8..11      uint32 LE  H, the header length in bytes (ASCII-space padded so (12 + H) % 8 == 0)
    bytes 12..12+H   UTF-8 JSON header (schema, bbox, quantisation, counts, array table, layers, stats)
    then             the data section: little-endian C-order arrays, each at an offset (relative to
                     file offset 12 + H) that is a multiple of 8, zero padding between them

Every coordinate is in millimetres in the planner's build frame, the *plate* frame (z up from
the build plate, the part resting on it at z = 0; see SPEC §3b). Every ``*_position`` array is
uint16, quantised over the bounding box of mesh, paths and contours: p = origin + q · scale
with scale = (largest bbox extent) / 65535, so a point is off by at most scale / 2 per axis.
``path_thickness`` is uint16 with mm = q · thickness_scale.

Arrays (all present, possibly with 0 rows):

=================== ======= ======== ===========================================================
name                dtype   shape    meaning
=================== ======= ======== ===========================================================
mesh_position       uint16  (V, 3)   the part mesh as planned (intake's part, plate frame)
mesh_index          uint32  (T, 3)   its triangles (the virtual caps of an open rim left out)
path_position       uint16  (P, 3)   every toolpath point, in toolpath (= layer) order
path_kind           uint8   (P,)     :class:`~planner.toolpath_model.Move` of the move ending here
path_layer          uint16  (P,)     layer index of that move
path_thickness      uint16  (P,)     local build thickness k at the point (0 where undefined)
contour_position    uint16  (N, 3)   closed loops (first point not repeated), on their layer's plane
contour_offsets     uint32  (C + 1,) loop j is contour_position[offsets[j]:offsets[j + 1]]
contour_layer       uint16  (C,)     layer of each loop
contour_kind        uint8   (C,)     0: boundary of the region R(S); 1: boundary of the hollow H(S)
arm_q               uint16  (A, 6)   the robot's joint values at A waypoints: q = offset + u · scale (rad)
arm_sample_layer    uint16  (A,)     layer of each of those waypoints (non-decreasing)
arm_sample_waypoint uint32  (A,)     its index in the UR5 program (increasing)
=================== ======= ======== ===========================================================

The three ``arm_*`` arrays are present when the plan has a UR5 program with the nozzle on the
robot: every waypoint's joints up to 120,000 waypoints, else evenly spaced ones plus each
layer's first. Header ``arm`` holds what a viewer needs to draw the links: ``dh`` (the DH table,
``d`` and ``a`` in mm, ``alpha`` in rad: T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)), ``links``
(name, radius, and the capsule's ends ``a`` in DH frame ``fa`` and ``b`` in frame ``fb``, mm;
frame 0 = the robot base, 6 = the flange), ``to_plate`` (the 4×4 base→plate transform, row
major), ``q`` (``offset``, ``scale``), the table's plane (``table``: point, normal) and the
cell's boxes (``obstacles``: centre, axes as rows, size), all in the plate frame, and ``base``.
Files without them (``counts.arm_samples`` 0 or absent) are valid.

Header ``layers[k]`` holds the plane (origin, unit normal = build direction, tilt from +Z in
degrees), the thickness range [k_min, k_max] (mm) and the half-open ranges
``path_start:path_end`` and ``contour_start:contour_end`` of the layer's points and loops.

:func:`build_viewer_data` packs a plan from the planner's objects, :func:`pack_viewer_data`
from plain arrays, :func:`read_viewer_data` decodes and validates (zero-copy views).
"""
from __future__ import annotations

import json
import math
import struct
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from .artefacts import atomic_file
from .frames import plane_frame

__all__ = ["FILE_NAME", "MAGIC", "SCHEMA_VIEWER", "LayerOutline", "ViewerDataError", "build_viewer_data",
           "dequantize", "layer_outlines", "pack_viewer_data", "read_viewer_data", "write_viewer_data"]

SCHEMA_VIEWER = "hollowprint.viewer/1"
MAGIC = b"HPVIEW01"
FILE_NAME = "viewer.bin"
#: quantisation levels of a uint16
Q_MAX = 65535
ALIGN = 8
#: name -> (dtype, number of columns or None for 1-D, count the rows must equal)
ARRAYS: dict[str, tuple[str, int | None, str]] = {
    "mesh_position": ("uint16", 3, "mesh_vertices"),
    "mesh_index": ("uint32", 3, "mesh_triangles"),
    "path_position": ("uint16", 3, "path_points"),
    "path_kind": ("uint8", None, "path_points"),
    "path_layer": ("uint16", None, "path_points"),
    "path_thickness": ("uint16", None, "path_points"),
    "contour_position": ("uint16", 3, ""),
    "contour_offsets": ("uint32", None, "contours+1"),
    "contour_layer": ("uint16", None, "contours"),
    "contour_kind": ("uint8", None, "contours"),
    "arm_q": ("uint16", 6, "arm_samples"),
    "arm_sample_layer": ("uint16", None, "arm_samples"),
    "arm_sample_waypoint": ("uint32", None, "arm_samples"),
}
#: arrays that may be left out (files without the robot arm)
OPTIONAL = ("arm_q", "arm_sample_layer", "arm_sample_waypoint")
KIND_REGION, KIND_HOLLOW = 0, 1


class ViewerDataError(ValueError):
    """A ``viewer.bin`` buffer is corrupt, truncated or not of schema ``hollowprint.viewer/1``."""


@dataclass
class LayerOutline:
    """One layer as the viewer draws it (plate frame, mm).

    origin    : (3,) a point of the layer's plane
    normal    : (3,) the layer's build direction n (normalised here)
    thickness : (k_min, k_max), the layer's local build thickness range (mm)
    region    : closed loops (m, 3), first point not repeated: boundary of R(S) (contour kind 0)
    segment   : the segment (spec §2b) of the layer; header ``layers[k].segment``
    hollow    : closed loops (m, 3): boundary of the hollow H(S), i.e. the inner boundary of the
                printed material M(S) facing the hollow (contour kind 1)
    """

    origin: np.ndarray
    normal: np.ndarray
    thickness: tuple[float, float]
    region: list[np.ndarray] = field(default_factory=list)
    #: the segment (spec §2b) the layer belongs to (0 for a one-segment plan)
    segment: int = 0
    hollow: list[np.ndarray] = field(default_factory=list)


def rings_3d(geom: BaseGeometry | None, origin, normal) -> list[np.ndarray]:
    """Every ring (exteriors and holes) of a 2-D polygonal shapely geometry given in the layer's
    plane frame (:func:`planner.frames.plane_frame`), lifted to plate-frame loops (m, 3), mm,
    the closing point dropped; rings of fewer than 3 points are skipped."""
    if geom is None or geom.is_empty:
        return []
    u, v = plane_frame(normal)
    o = np.asarray(origin, dtype=np.float64)
    out = []
    for poly in shapely.get_parts(geom):
        if poly.geom_type == "MultiPolygon" or poly.geom_type == "GeometryCollection":
            out.extend(rings_3d(poly, o, normal))
            continue
        if poly.geom_type != "Polygon" or poly.is_empty:
            continue
        for ring in [poly.exterior, *poly.interiors]:
            xy = np.asarray(ring.coords, dtype=np.float64)[:-1, :2]
            if len(xy) >= 3:
                out.append(o + xy[:, :1] * u + xy[:, 1:2] * v)
    return out


def layer_outlines(layers: Sequence, hollow) -> list[LayerOutline]:
    """Viewer layers from the sequence's :class:`~planner.sequence.Layer` list and the
    :class:`~planner.hollow.HollowResult` (its per-layer 2-D ``region`` and ``hollow``)."""
    if len(hollow.layers) != len(layers):
        raise ValueError(f"{len(layers)} layers but {len(hollow.layers)} hollowing layers")
    return [LayerOutline(origin=np.asarray(L.origin, float), normal=np.asarray(L.normal, float),
                         thickness=(float(L.k_min), float(L.k_max)),
                         region=rings_3d(h.region, L.origin, L.normal), hollow=rings_3d(h.hollow, L.origin, L.normal),
                         segment=int(L.extras.get("segment", 0)))
            for L, h in zip(layers, hollow.layers)]


@dataclass
class ArmView:
    """The robot for the viewer: joint values ``q`` (A, 6) rad at A waypoints, their ``layer``
    (A,) and ``waypoint`` (A,) indices, and ``header`` (the header's ``arm`` object without
    ``q``: dh, links, to_plate, table, obstacles, base; see the module docstring)."""

    q: np.ndarray
    layer: np.ndarray
    waypoint: np.ndarray
    header: dict = field(default_factory=dict)


def build_viewer_data(part, layers: Sequence, hollow, toolpath, stats: Mapping[str, float] | None = None,
                      arm: ArmView | None = None) -> bytes:
    """``viewer.bin`` of a plan: ``part`` (:class:`~planner.part.Part`, plate frame, mm; its virtual
    cap faces are left out), the sequence's layers, the :class:`~planner.hollow.HollowResult` and the
    :class:`~planner.toolpath_model.Toolpath`; ``stats`` goes to the header as is (numbers);
    ``arm`` the robot at sampled waypoints (:func:`planner.ur5_program.viewer_arm`)."""
    faces = np.asarray(part.faces)
    virtual = np.asarray(getattr(part, "virtual", np.zeros(len(faces), bool)), bool)
    return pack_viewer_data(part.vertices, faces[~virtual] if virtual.any() else faces,
                            toolpath.pos, toolpath.kind, toolpath.layer, toolpath.thickness,
                            layer_outlines(layers, hollow), stats, arm=arm)


def write_viewer_data(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (nothing appears at ``path`` on an error)."""
    path = Path(path)
    with atomic_file(path) as f:
        f.write(data)
    return path


def _quantise(p: np.ndarray, origin: np.ndarray, scale: float) -> np.ndarray:
    q = np.rint((p - origin) / scale)
    return np.clip(q, 0, Q_MAX).astype("<u2")


def _finite(name: str, a: np.ndarray) -> None:
    if not np.isfinite(a).all():
        raise ValueError(f"{name} holds non-finite values")


def pack_viewer_data(mesh_vertices, mesh_faces, path_pos, path_kind, path_layer, path_thickness,
                     layers: Sequence[LayerOutline], stats: Mapping[str, float] | None = None,
                     arm: ArmView | None = None) -> bytes:
    """Pack plain arrays into ``viewer.bin`` bytes (plate frame, mm; see the module docstring).

    mesh_vertices (V, 3) float, mesh_faces (T, 3) int; path_pos (P, 3) float, path_kind (P,)
    Move codes, path_layer (P,) int non-decreasing in [0, len(layers)), path_thickness (P,) mm.
    Raises ValueError on inconsistent input (more than 65535 layers, layers out of order, ...).
    """
    mv = np.asarray(mesh_vertices, dtype=np.float64).reshape(-1, 3)
    mf = np.asarray(mesh_faces).reshape(-1, 3)
    pos = np.asarray(path_pos, dtype=np.float64).reshape(-1, 3)
    kind = np.asarray(path_kind).ravel()
    lay = np.asarray(path_layer).ravel()
    thick = np.asarray(path_thickness, dtype=np.float64).ravel()
    P, L = len(pos), len(layers)
    if not (len(kind) == len(lay) == len(thick) == P):
        raise ValueError(f"path arrays differ in length: pos {P}, kind {len(kind)}, layer {len(lay)}, thickness {len(thick)}")
    if L > Q_MAX:
        raise ValueError(f"{L} layers: the viewer format holds at most {Q_MAX} (uint16 layer indices)")
    for name, a in (("mesh_vertices", mv), ("path_pos", pos), ("path_thickness", thick)):
        _finite(name, a)
    if len(mf) and (mf.min() < 0 or mf.max() >= len(mv)):
        raise ValueError(f"mesh_faces index outside 0..{len(mv) - 1}")
    if P and (lay.min() < 0 or lay.max() >= L):
        raise ValueError(f"path_layer outside 0..{L - 1}")
    if P > 1 and (np.diff(lay) < 0).any():
        raise ValueError("path_layer must be non-decreasing (the toolpath goes layer by layer)")
    if P and (kind.min() < 0 or kind.max() > 255):
        raise ValueError("path_kind outside 0..255")

    # contours, grouped by layer, region loops before hollow loops
    loops, c_layer, c_kind, c_start = [], [], [], [0]
    for k, lo in enumerate(layers):
        for kd, group in ((KIND_REGION, lo.region), (KIND_HOLLOW, lo.hollow)):
            for loop in group:
                a = np.asarray(loop, dtype=np.float64).reshape(-1, 3)
                loops.append(a)
                c_layer.append(k)
                c_kind.append(kd)
        c_start.append(len(loops))
    cpos = np.concatenate(loops) if loops else np.zeros((0, 3))
    _finite("contours", cpos)
    counts = np.fromiter((len(a) for a in loops), dtype=np.int64, count=len(loops))
    offsets = np.concatenate([[0], np.cumsum(counts)])
    if offsets[-1] > np.iinfo(np.uint32).max:
        raise ValueError("too many contour points for uint32 offsets")

    # quantisation over the bbox of everything drawn
    mins = [a.min(axis=0) for a in (mv, pos, cpos) if len(a)]
    maxs = [a.max(axis=0) for a in (mv, pos, cpos) if len(a)]
    lo3 = np.min(mins, axis=0) if mins else np.zeros(3)
    hi3 = np.max(maxs, axis=0) if maxs else np.zeros(3)
    extent = float((hi3 - lo3).max())
    scale = extent / Q_MAX if extent > 0 else 1.0
    tmax = float(thick.max()) if P else 0.0
    tscale = tmax / Q_MAX if tmax > 0 else 1e-3

    starts = np.searchsorted(lay, np.arange(L), side="left") if P else np.zeros(L, np.int64)
    ends = np.searchsorted(lay, np.arange(L), side="right") if P else np.zeros(L, np.int64)
    hdr_layers = []
    for k, lo in enumerate(layers):
        n = np.asarray(lo.normal, dtype=np.float64).reshape(3)
        nn = float(np.linalg.norm(n))
        if not (math.isfinite(nn) and nn > 0):
            raise ValueError(f"layer {k}: the normal must be a finite non-zero vector")
        n = n / nn
        o = np.asarray(lo.origin, dtype=np.float64).reshape(3)
        hdr_layers.append({"index": k, "origin": o.tolist(), "normal": n.tolist(),
                           "tilt_deg": math.degrees(math.acos(float(np.clip(n[2], -1.0, 1.0)))),
                           "thickness": [float(lo.thickness[0]), float(lo.thickness[1])],
                           "path_start": int(starts[k]), "path_end": int(ends[k]),
                           "contour_start": c_start[k], "contour_end": c_start[k + 1],
                           "segment": int(getattr(lo, "segment", 0))})

    arrays = {
        "mesh_position": _quantise(mv, lo3, scale),
        "mesh_index": mf.astype("<u4"),
        "path_position": _quantise(pos, lo3, scale),
        "path_kind": kind.astype("u1"),
        "path_layer": lay.astype("<u2"),
        "path_thickness": np.clip(np.rint(np.maximum(thick, 0.0) / tscale), 0, Q_MAX).astype("<u2"),
        "contour_position": _quantise(cpos, lo3, scale),
        "contour_offsets": offsets.astype("<u4"),
        "contour_layer": np.asarray(c_layer, dtype="<u2"),
        "contour_kind": np.asarray(c_kind, dtype="u1"),
    }
    arm_header = None
    if arm is not None and len(arm.layer):
        q = np.asarray(arm.q, dtype=np.float64).reshape(-1, 6)
        _finite("arm joints", q)
        al = np.asarray(arm.layer).ravel()
        wp = np.asarray(arm.waypoint).ravel()
        if len(al) != len(q) or len(wp) != len(q):
            raise ValueError("arm: q (A, 6), layer (A,) and waypoint (A,) expected")
        if al.min() < 0 or al.max() >= L or (np.diff(al) < 0).any() or (np.diff(wp) <= 0).any():
            raise ValueError("arm: sample layers must be non-decreasing in 0..layers-1, waypoints increasing")
        lo_q, hi_q = float(q.min()), float(q.max())
        qs = (hi_q - lo_q) / Q_MAX if hi_q > lo_q else 1.0
        arrays["arm_q"] = np.clip(np.rint((q - lo_q) / qs), 0, Q_MAX).astype("<u2")
        arrays["arm_sample_layer"] = al.astype("<u2")
        arrays["arm_sample_waypoint"] = wp.astype("<u4")
        arm_header = {**arm.header, "q": {"offset": lo_q, "scale": qs}}
    table, chunks, off = {}, [], 0
    for name, a in arrays.items():
        a = np.ascontiguousarray(a)
        pad = -off % ALIGN
        if pad:
            chunks.append(bytes(pad))
            off += pad
        table[name] = {"dtype": ARRAYS[name][0], "shape": list(a.shape), "offset": off, "length": a.nbytes}
        chunks.append(a.reshape(-1).view(np.uint8))
        off += a.nbytes
    header = {
        "schema": SCHEMA_VIEWER, "units": "mm", "frame": "plate",
        "bbox": [lo3.tolist(), hi3.tolist()],
        "quant": {"origin": lo3.tolist(), "scale": scale},
        "thickness_scale": tscale,
        "counts": {"mesh_vertices": len(mv), "mesh_triangles": len(mf), "path_points": P, "layers": L,
                   "contours": len(loops), "arm_samples": len(arrays.get("arm_sample_layer", ()))},
        "arrays": table,
        "layers": hdr_layers,
        "stats": {str(k): float(v) for k, v in (stats or {}).items()
                  if isinstance(v, (int, float, np.number)) and math.isfinite(float(v))},
    }
    if arm_header is not None:
        header["arm"] = arm_header
    hj = json.dumps(header, separators=(",", ":"), allow_nan=False).encode()
    hj += b" " * (-(12 + len(hj)) % ALIGN)
    return b"".join([MAGIC, struct.pack("<I", len(hj)), hj, *chunks])


def dequantize(header: Mapping, q: np.ndarray) -> np.ndarray:
    """Plate-frame positions (…, 3) float64, mm, of a quantised ``*_position`` array."""
    qt = header["quant"]
    return np.asarray(qt["origin"], dtype=np.float64) + np.asarray(q, dtype=np.float64) * float(qt["scale"])


def _fail(msg: str):
    raise ViewerDataError(f"viewer data: {msg}")


def _int(x) -> bool:
    return isinstance(x, int) and not isinstance(x, bool) and x >= 0


def _ranges(layers: list, key: str, total: int) -> None:
    """Layer ranges ``key_start:key_end`` must tile 0..total in order."""
    at = 0
    for k, L in enumerate(layers):
        s, e = L.get(f"{key}_start"), L.get(f"{key}_end")
        if not (_int(s) and _int(e)) or s != at or e < s:
            _fail(f"layer {k}: {key}_start/{key}_end ({s}, {e}) do not continue the previous range at {at}")
        at = e
    if at != total:
        _fail(f"the layers' {key} ranges end at {at}, expected {total}")


def read_viewer_data(buf) -> tuple[dict, dict[str, np.ndarray]]:
    """Decode ``viewer.bin`` bytes into (header, arrays); arrays are read-only zero-copy views.

    Raises :class:`ViewerDataError` on a bad magic, a truncated buffer, a header that is not
    ``hollowprint.viewer/1`` JSON, misaligned or out-of-range arrays, or inconsistent counts.
    """
    mv = memoryview(buf)
    if mv.ndim != 1 or mv.format != "B":
        mv = mv.cast("B")
    n = len(mv)
    if n < 12:
        _fail(f"truncated: {n} bytes, the fixed preamble needs 12")
    if bytes(mv[:8]) != MAGIC:
        _fail(f"bad magic {bytes(mv[:8])!r}, expected {MAGIC!r}")
    (h,) = struct.unpack_from("<I", mv, 8)
    if (12 + h) % ALIGN:
        _fail(f"header length {h} does not align the data section to {ALIGN} bytes")
    if 12 + h > n:
        _fail(f"truncated: header of {h} bytes, but only {n - 12} follow the preamble")
    try:
        header = json.loads(bytes(mv[12:12 + h]).decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ViewerDataError(f"viewer data: header is not UTF-8 JSON ({exc})") from None
    if not isinstance(header, dict):
        _fail("header is not a JSON object")
    if header.get("schema") != SCHEMA_VIEWER:
        _fail(f"schema is {header.get('schema')!r}, expected {SCHEMA_VIEWER!r}")
    try:
        counts = {k: header["counts"][k] for k in ("mesh_vertices", "mesh_triangles", "path_points", "layers", "contours")}
        counts["arm_samples"] = header["counts"].get("arm_samples", 0)
        table, layers = header["arrays"], header["layers"]
        origin = [float(x) for x in header["quant"]["origin"]]
        scale, tscale = float(header["quant"]["scale"]), float(header["thickness_scale"])
    except (KeyError, TypeError, ValueError) as exc:
        raise ViewerDataError(f"viewer data: header lacks or garbles {exc}") from None
    if not all(_int(c) for c in counts.values()):
        _fail(f"counts must be non-negative integers: {counts}")
    if len(origin) != 3 or not all(map(math.isfinite, [*origin, scale, tscale])) or scale <= 0 or tscale <= 0:
        _fail("quantisation origin/scale or thickness_scale invalid")
    if not isinstance(table, dict) or not isinstance(layers, list) or len(layers) != counts["layers"]:
        _fail(f"header 'layers' must list {counts['layers']} layers")
    rows = dict(counts, **{"contours+1": counts["contours"] + 1})
    data0, arrays = 12 + h, {}
    for name, (dtype, cols, count) in ARRAYS.items():
        e = table.get(name)
        if e is None and name in OPTIONAL and rows[count] == 0:
            arrays[name] = np.zeros((0,) if cols is None else (0, cols), dtype=np.dtype(dtype).newbyteorder("<"))
            continue
        if not isinstance(e, dict):
            _fail(f"array {name!r} missing from the header")
        shape, off, length = e.get("shape"), e.get("offset"), e.get("length")
        if e.get("dtype") != dtype:
            _fail(f"array {name!r} has dtype {e.get('dtype')!r}, expected {dtype!r}")
        want_rank = 1 if cols is None else 2
        if not (isinstance(shape, list) and len(shape) == want_rank and all(_int(s) for s in shape)
                and (cols is None or shape[1] == cols)):
            _fail(f"array {name!r} has shape {shape!r}")
        if count and shape[0] != rows[count]:
            _fail(f"array {name!r} has {shape[0]} rows, expected {rows[count]} ({count})")
        if not (_int(off) and _int(length)) or off % ALIGN:
            _fail(f"array {name!r}: offset {off!r} is not a non-negative multiple of {ALIGN}")
        itemsize = np.dtype(dtype).itemsize
        if length != math.prod(shape) * itemsize:
            _fail(f"array {name!r}: length {length} does not match shape {shape} of {dtype}")
        if data0 + off + length > n:
            _fail(f"array {name!r} (offset {off}, {length} bytes) runs past the end of the {n}-byte buffer")
        arrays[name] = np.frombuffer(mv, dtype=np.dtype(dtype).newbyteorder("<"), count=math.prod(shape),
                                     offset=data0 + off).reshape(shape)
    co = arrays["contour_offsets"]
    if co[0] != 0 or co[-1] != len(arrays["contour_position"]) or (np.diff(co.astype(np.int64)) < 0).any():
        _fail("contour_offsets must rise from 0 to the number of contour points")
    if counts["mesh_triangles"] and arrays["mesh_index"].max() >= counts["mesh_vertices"]:
        _fail("mesh_index refers past the last vertex")
    if counts["arm_samples"] and not isinstance(header.get("arm"), dict):
        _fail("arm samples without a header 'arm' object")
    for name in ("path_layer", "contour_layer", "arm_sample_layer"):
        if len(arrays[name]) and arrays[name].max() >= counts["layers"]:
            _fail(f"{name} refers past the last layer")
    if not all(isinstance(L, dict) and L.get("index") == k for k, L in enumerate(layers)):
        _fail("header layers must be objects with index 0, 1, … in order")
    _ranges(layers, "path", counts["path_points"])
    _ranges(layers, "contour", counts["contours"])
    return header, arrays
