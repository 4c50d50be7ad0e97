"""A unary union that does not lose polygons.

GEOS's unary union (``shapely.union_all``) can drop a whole input polygon among narrow ones:
libgeos/geos#965, open, and still in GEOS 3.13.1 — four valid polygons of a sphere's slab
(projected facet pieces) came back as the union of three (``tests/test_slab.py``). The planner
unites exactly such slivers (projected facets for the slab bands, the overhang noise rule and
the support footprints), so :func:`union_all` checks the result: every input's interior point
must lie in it, else the union is taken again on a ``GRID`` snapping grid (snap rounding, which
is robust). The check costs a point per input; the result is GEOS's own wherever it is right.
"""
from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.base import BaseGeometry

#: the snapping grid (mm) of the second union
GRID = 1e-9


def union_all(parts) -> BaseGeometry:
    """The union of ``parts`` (geometries), checked (see the module docstring)."""
    parts = np.asarray(list(parts) if not isinstance(parts, np.ndarray) else parts, dtype=object).ravel()
    if not len(parts):
        return Polygon()
    if len(parts) == 1:
        return shapely.union_all(parts)
    g = shapely.union_all(parts)
    live = parts[~shapely.is_empty(parts)]
    if not len(live):
        return g
    shapely.prepare(g)
    if not shapely.covers(g, shapely.point_on_surface(live)).all():
        g = shapely.union_all(parts, grid_size=GRID)
    return g
