"""N(S0) by graph-geodesic distance (Dijkstra) against exact MMP geodesics (pygeodesic)."""
from __future__ import annotations

import numpy as np
import pytest

from planner.cone import SupportCone
from planner.intake import intake_file
from planner.neighbourhood import neighbourhood
from tests.conftest import shared_mesh


def _exact_neighbourhood(part, p0, n0, thr):
    geo = pytest.importorskip("pygeodesic.geodesic")
    s = (part.vertices - p0) @ n0
    fa = (s > 0)[part.faces].sum(axis=1)
    cut = np.flatnonzero((fa > 0) & (fa < 3))
    src = np.unique(part.faces[cut])
    alg = geo.PyGeodesicAlgorithmExact(part.vertices, part.faces.astype(np.int32))
    d, _ = alg.geodesicDistances(src, np.arange(len(part.vertices)))
    corner = np.linalg.norm(part.triangles - part.centroids[:, None, :], axis=2)
    df = (d[part.faces] + corner).min(axis=1)
    ch = (part.centroids - p0) @ n0
    sel = (df <= thr) & (ch >= -1e-6)
    sel[cut] = True
    sel &= ~part.virtual
    plate = (part.triangles[:, :, 2].max(axis=1) <= 1e-6) & (part.face_normals[:, 2] < -0.99)
    return set(np.flatnonzero(sel & ~plate).tolist())


@pytest.mark.parametrize("name,z0,tilt", [("bent_column.stl", 10.0, 0.0), ("bent_column.stl", 40.0, 12.0),
                                          ("s_column.stl", 30.0, 5.0)])
def test_graph_geodesic_neighbourhood_agrees_with_exact(name, z0, tilt):
    part = intake_file(str(shared_mesh(name))).part
    t = np.radians(tilt)
    n0 = np.array([np.sin(t), 0.0, np.cos(t)])
    # the plane through the section centre at height z0
    ring = part.vertices[np.abs(part.vertices[:, 2] - z0) < 1.0]
    p0 = np.array([ring[:, 0].mean(), ring[:, 1].mean(), z0])
    thr = 0.36 * 3
    ours = set(neighbourhood(part, p0, n0, thr).tolist())
    exact = _exact_neighbourhood(part, p0, n0, thr)
    jac = len(ours & exact) / len(ours | exact)
    assert jac >= 0.95, (jac, len(ours), len(exact))
    # what matters downstream: the cone's direction closest to n0
    a = SupportCone.from_facets(part.face_normals[sorted(ours)], 45.0).closest(n0)
    b = SupportCone.from_facets(part.face_normals[sorted(exact)], 45.0).closest(n0)
    assert np.degrees(np.arccos(np.clip(a @ b, -1, 1))) <= 0.1
