"""Artefact documents: intake.json, skeleton.json, layers.json (spec §3b), report.json.

All coordinates are in the plate frame, millimetres. Documents are plain dicts (JSON-ready);
:func:`write_json` writes atomically (temporary file + rename), so no half file is visible.
"""
from __future__ import annotations

import json
import os
import tempfile
import zipfile
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from .constants import SCHEMA_INTAKE, SCHEMA_LAYERS, SCHEMA_LAYERS_2, SCHEMA_SKELETON
from .frames import plane_frame
from .intake import Intake
from .params import PlanParams
from .sequence import Layer
from .skeleton import Skeleton

DIGITS = 7
#: a segment's closed sub-mesh, a file of the plan folder (spec §3b, schema /2)
SEGMENT_MESH = "segment_{}.stl"
#: polygons are snapped to this grid (mm) before they are written
SNAP = 1e-6


def _r(a) -> Any:
    return np.round(np.asarray(a, float), DIGITS).tolist()


def intake_doc(intake: Intake) -> dict:
    return {"schema": SCHEMA_INTAKE, "sha256": intake.sha256, "transform": _r(intake.transform), **intake.report}


def skeleton_doc(sk: Skeleton) -> dict:
    tck = None
    if sk.tck is not None:
        knots, coeffs, degree = sk.tck
        tck = {"knots": _r(knots), "control_points": _r(np.array(coeffs).T), "degree": int(degree),
               "note": "cubic B-spline fitted to the smoothed contracted skeleton (before the end extensions), "
                       "parameter u in [0, 1] is not arc length"}
    return {"schema": SCHEMA_SKELETON, "units": "mm", "length": round(sk.length, 6),
            "t": _r(sk.t), "points": _r(sk.points), "bspline": tck, "info": sk.info,
            "parametrisation": "D(t) is the polyline through points at parameters t (uniform in arc length); "
                               "D(0) on the plate, D(1) at the last layer"}


def geometry_3d(geom, origin, normal) -> list[dict]:
    """A 2-D shapely (multi)polygon of a layer's plane frame as spec §3b loops in 3-D
    (outer counter-clockwise, holes clockwise seen from +normal, first point not repeated).

    The geometry is snapped to ``SNAP`` mm first, and every entry is one valid polygon even
    for a reader that rebuilds it with ``Polygon(outer, holes).buffer(0)``: a polygon whose
    holes touch its shell is written as the pieces that repair gives."""
    if geom is None or geom.is_empty:
        return []
    u, v = plane_frame(normal)
    o = np.asarray(origin, float)
    lift = lambda xy: _r(o + xy[:, :1] * u + xy[:, 1:2] * v)
    out = []
    polys = list(shapely.get_parts(shapely.set_precision(geom, SNAP)))
    while polys:
        poly = polys.pop(0)
        if poly.geom_type != "Polygon" or poly.area <= 0:
            continue
        poly = orient(poly, 1.0)
        rings = [np.asarray(poly.exterior.coords)[:-1]] + [np.asarray(h.coords)[:-1] for h in poly.interiors]
        rebuilt = Polygon(rings[0], rings[1:]).buffer(0)
        if rebuilt.geom_type != "Polygon":
            polys[:0] = [p for p in shapely.get_parts(rebuilt) if p.area > 0]
            continue
        out.append({"outer": lift(rings[0]), "holes": [lift(h) for h in rings[1:]]})
    return out


def layers_doc(intake: Intake, params: PlanParams, layers: list[Layer], materials: list | None = None,
               regions: list | None = None, support: list | None = None, segments: list[dict] | None = None) -> dict:
    """``materials[i]``: M(S) of layer i as a 2-D shapely geometry (None: solid, M = R);
    ``regions[i]``: R(S) as the valid 2-D geometry the hollowing used (None: the section's loops);
    ``support[i]``: the support material of layer i (2-D, spec §2c). A plan with support is written
    as schema ``hollowprint.layers/2`` (one segment on the plate, ``support_material`` on every
    layer); one without stays ``hollowprint.layers/1``. ``segments`` (spec §2b): the segments'
    entries (index, parent, base, mesh file name); the plan is then /2 and every layer names its
    segment (``Layer.extras["segment"]``)."""
    with_support = support is not None and any(g is not None and not g.is_empty for g in support)
    v2 = with_support or bool(segments)
    part = intake.part
    out = []
    for j, L in enumerate(layers):
        if regions is not None and regions[j] is not None:
            region = geometry_3d(regions[j], L.origin, L.normal)
        else:
            region = [{"outer": _r(p["outer"]), "holes": [_r(h) for h in p["holes"]]} for p in L.region_3d()]
        material = region if materials is None or materials[j] is None else geometry_3d(materials[j], L.origin, L.normal)
        out.append({
            "index": L.index,
            "t": round(L.t, 9),
            "origin": _r(L.origin),
            "normal": np.round(L.normal, 12).tolist(),
            "thickness": {"min": round(L.k_min, 7), "max": round(L.k_max, 7)},
            "region": region,
            "material": material,
            "volume": round(L.volume, 6),
        })
        if v2:
            out[-1]["segment"] = int(L.extras.get("segment", 0))
        if with_support:
            out[-1]["support_material"] = geometry_3d(support[j], L.origin, L.normal)
    doc = {
        "schema": SCHEMA_LAYERS_2 if v2 else SCHEMA_LAYERS,
        "units": "mm",
        "params": params.resolved().model_dump(mode="json"),
        "mesh": {"sha256": intake.sha256, "volume": round(part.volume, 6), "bounds": _r(part.bounds),
                 "transform": _r(intake.transform)},
        "layers": out,
    }
    if segments:
        doc["segments"] = [{"index": int(d["index"]), "parent": d["parent"],
                            "base": {"origin": _r(d["base"]["origin"]), "normal": np.round(d["base"]["normal"], 12).tolist()},
                            "mesh": d["mesh"], "layer_count": int(d["layer_count"])} for d in segments]
    elif with_support:
        doc["segments"] = [{"index": 0, "parent": None, "base": {"origin": [0.0, 0.0, 0.0], "normal": [0.0, 0.0, 1.0]},
                            "mesh": SEGMENT_MESH.format(0), "note": "one segment: the whole part, from the plate (spec §2b)"}]
    return doc


@contextmanager
def atomic_file(path: Path):
    """A binary file object whose content appears at ``path`` only when the block ends without
    an error (temporary file in the same folder, then rename); nothing is left otherwise."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            yield f
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


#: zlib level of the .npz artefacts: 1 writes the waypoint arrays several times faster than
#: NumPy's default (6) for a few per cent more bytes (bench/RESULTS.md, 2026-12-21 (session 3))
NPZ_LEVEL = 1


def write_npz(f, level: int = NPZ_LEVEL, **arrays: np.ndarray) -> None:
    """``np.savez_compressed(f, **arrays)`` at zlib ``level``: the same archive layout (one
    ``name.npy`` entry per array, read by ``np.load``), without pickles."""
    with zipfile.ZipFile(f, mode="w", compression=zipfile.ZIP_DEFLATED, compresslevel=level, allowZip64=True) as z:
        for name, a in arrays.items():
            with z.open(f"{name}.npy", "w", force_zip64=True) as entry:
                np.lib.format.write_array(entry, np.asanyarray(a), allow_pickle=False)


def write_segment_mesh(path: Path, part) -> Path:
    """A segment's sub-mesh (the part's real faces, or a closed trimesh; plate frame) as binary STL,
    atomically."""
    import trimesh
    if isinstance(part, trimesh.Trimesh):
        m = part
    else:
        real = ~np.asarray(part.virtual, bool)
        m = trimesh.Trimesh(part.vertices, part.faces[real], process=False)
    with atomic_file(path) as f:
        f.write(m.export(file_type="stl"))
    return Path(path)


def write_json(path: Path, doc: dict) -> None:
    with atomic_file(path) as f:
        f.write(json.dumps(doc, separators=(",", ":"), allow_nan=False).encode())
