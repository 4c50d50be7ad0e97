"""The ``toolpath`` artefact (schema ``hollowprint.toolpath/1``): JSON for small plans, a
compact binary ``.npz`` for large ones, with the same content.

JSON layout (columnar, one list per column, row i is move i)::

    {"schema": "hollowprint.toolpath/1", "units": {"length": "mm", "speed": "mm/s"},
     "frame": "plate", "kinds": {"0": "print", "1": "travel", ...},
     "columns": {"pos": "(m,3) tool-tip position at the end of the move", ...},
     "meta": {...}, "count": m,
     "moves": {"pos": [[x, y, z], ...], "axis": [...], "layer": [...], "kind": [...],
               "thickness": [...], "feed": [...], "e": [...], "width": [...]}}

The ``.npz`` holds one array per column under the same names (float64 / int32 / int8) and a
``header`` entry: the JSON document above without ``moves``. :func:`load_toolpath` reads both.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .artefacts import atomic_file, write_npz
from .toolpath_model import ARRAYS, Move, Toolpath

SCHEMA_TOOLPATH = "hollowprint.toolpath/1"
#: plans with more moves than this are written as .npz
JSON_MAX_MOVES = 100_000
DIGITS = 6

COLUMNS = {
    "pos": "(m, 3) tool-tip position at the end of the move, plate frame, mm",
    "axis": "(m, 3) unit nozzle axis (build direction n, tip -> nozzle) at the end of the move",
    "layer": "(m,) layer index",
    "kind": "(m,) move kind, see kinds",
    "thickness": "(m,) local build thickness k at the end of the move, mm (0 off the layer)",
    "feed": "(m,) tool-tip speed relative to the part, mm/s",
    "e": "(m,) filament fed during the move, mm (Eq. 14); 0 unless print",
    "width": "(m,) bead width at the end of the move, mm (w1 on loops; gap fill: the strip's width, up to 1.25 w1)",
}


def header(tp: Toolpath) -> dict:
    return {"schema": SCHEMA_TOOLPATH, "units": {"length": "mm", "speed": "mm/s", "e": "mm of filament"},
            "frame": "plate", "kinds": {str(int(k)): k.name.lower() for k in Move}, "columns": COLUMNS,
            "meta": tp.meta, "count": len(tp)}


def write_toolpath(tp: Toolpath, out_dir: Path, force: str | None = None) -> Path:
    """Write ``toolpath.json`` or ``toolpath.npz`` (``force`` = "json"/"npz") atomically."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    fmt = force or ("json" if len(tp) <= JSON_MAX_MOVES else "npz")
    path = out_dir / f"toolpath.{fmt}"
    with atomic_file(path) as f:
        if fmt == "json":
            doc = header(tp)
            doc["moves"] = {a: (np.round(getattr(tp, a), DIGITS).tolist() if getattr(tp, a).dtype.kind == "f"
                                else getattr(tp, a).tolist()) for a in ARRAYS}
            f.write(json.dumps(doc, separators=(",", ":"), allow_nan=False).encode())
        else:
            write_npz(f, header=np.array(json.dumps(header(tp))), **tp.arrays())
    for other in ("json", "npz"):
        stale = out_dir / f"toolpath.{other}"
        if other != fmt and stale.exists():
            stale.unlink()
    return path


def load_toolpath(path: Path) -> Toolpath:
    """Read a toolpath artefact written by :func:`write_toolpath` (either format)."""
    path = Path(path)
    if path.suffix == ".npz":
        with np.load(path, allow_pickle=False) as z:
            head = json.loads(str(z["header"]))
            cols = {a: z[a] for a in ARRAYS}
    else:
        head = json.loads(path.read_text())
        cols = {a: np.asarray(head["moves"][a]) for a in ARRAYS}
    if head.get("schema") != SCHEMA_TOOLPATH:
        raise ValueError(f"{path}: schema {head.get('schema')!r}, expected {SCHEMA_TOOLPATH}")
    return Toolpath(**cols, meta=head.get("meta", {}))
