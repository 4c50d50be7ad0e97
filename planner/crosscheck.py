"""Independent volume routes kept as cross-checks of :mod:`planner.volume` (paper §4.2).

* :func:`slab_volume_manifold` — the part clipped by the two half-spaces with manifold3d.
* :func:`slab_volume_tetwild` — the paper's route: the closed slab surface tetrahedralised
  by fTetWild (pytetwild, optional dependency) and the tetrahedra summed.

Both take the part in the plate frame and planes as (origin, normal); mm³.
"""
from __future__ import annotations

import numpy as np

from .part import Part


def _manifold(part: Part):
    import manifold3d as mf
    return mf.Manifold(mf.Mesh(vert_properties=part.vertices.astype(np.float32),
                               tri_verts=part.faces.astype(np.uint32)))


def slab_mesh(part: Part, lower, upper) -> tuple[np.ndarray, np.ndarray]:
    """Vertices and faces of {x in part : above plane ``lower``, below plane ``upper``}."""
    (o0, n0), (o1, n1) = lower, upper
    n0, n1 = np.asarray(n0, float), np.asarray(n1, float)
    m = _manifold(part).trim_by_plane(list(n0), float(np.asarray(o0) @ n0))
    m = m.trim_by_plane(list(-n1), float(-(np.asarray(o1) @ n1)))
    mesh = m.to_mesh()
    return np.asarray(mesh.vert_properties, np.float64)[:, :3], np.asarray(mesh.tri_verts, np.int64)


def slab_volume_manifold(part: Part, lower, upper) -> float:
    v, f = slab_mesh(part, lower, upper)
    if len(f) == 0:
        return 0.0
    t = v[f]
    return float(np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])).sum() / 6.0)


def slab_volume_tetwild(part: Part, lower, upper, edge_length_fac: float = 0.2, opt_iterations: int = 10) -> float:
    """Tetrahedralise the slab with fTetWild and sum |tet| volumes.

    A few optimisation passes are needed: without them fTetWild's output for a slab one layer
    thick (0.04–0.36 mm) can be off by several per cent, with them it agrees within ~0.2 %.
    Seconds per slab on a 38k-face part.
    """
    import pytetwild
    v, f = slab_mesh(part, lower, upper)
    if len(f) == 0:
        return 0.0
    tv, tt = pytetwild.tetrahedralize(v, f.astype(np.int32), edge_length_fac=edge_length_fac, optimize=True,
                                      num_opt_iter=opt_iterations)
    t = tv[tt]
    return float(np.abs(np.einsum("ij,ij->i", t[:, 1] - t[:, 0],
                                  np.cross(t[:, 2] - t[:, 0], t[:, 3] - t[:, 0]))).sum() / 6.0)
