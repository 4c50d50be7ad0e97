"""Artefact documents: intake.json, skeleton.json, layers.json (spec §3b), report.json.

All coordinates are in the plate frame, millimetres. Documents are plain dicts (JSON-ready);
:func:`write_json` writes atomically (temporary file + rename), so no half file is visible.
"""
from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from shapely.geometry.polygon import orient

from .constants import SCHEMA_INTAKE, SCHEMA_LAYERS, SCHEMA_SKELETON
from .frames import plane_frame
from .intake import Intake
from .params import PlanParams
from .sequence import Layer
from .skeleton import Skeleton

DIGITS = 7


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
    (outer counter-clockwise, holes clockwise seen from +normal, first point not repeated)."""
    if geom is None or geom.is_empty:
        return []
    u, v = plane_frame(normal)
    o = np.asarray(origin, float)
    out = []
    for poly in shapely.get_parts(geom):
        if poly.geom_type != "Polygon" or poly.area <= 0:
            continue
        poly = orient(poly, 1.0)
        lift = lambda ring: _r(o + np.asarray(ring.coords)[:-1, :1] * u + np.asarray(ring.coords)[:-1, 1:2] * v)
        out.append({"outer": lift(poly.exterior), "holes": [lift(h) for h in poly.interiors]})
    return out


def layers_doc(intake: Intake, params: PlanParams, layers: list[Layer], materials: list | None = None) -> dict:
    """``materials[i]``: M(S) of layer i as a 2-D shapely geometry (None: solid, M = R)."""
    part = intake.part
    out = []
    for j, L in enumerate(layers):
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
    return {
        "schema": SCHEMA_LAYERS,
        "units": "mm",
        "params": params.resolved().model_dump(mode="json"),
        "mesh": {"sha256": intake.sha256, "volume": round(part.volume, 6), "bounds": _r(part.bounds),
                 "transform": _r(intake.transform)},
        "layers": out,
    }


def write_json(path: Path, doc: dict) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(doc, f, separators=(",", ":"), allow_nan=False)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
