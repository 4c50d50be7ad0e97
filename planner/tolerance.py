"""The feature-size tolerance of the facet rule (spec §2 "Tolerances", rule 2).

The facets that break the facet rule for the layer that deposits them are grouped into
edge-connected patches, over all layers; a patch is an overhang only when its projection
along the depositing layers' normals contains a disc of diameter ``overhang_feature``.
Narrower patches (sliver facets of a decimated mesh, a 0.02 mm ledge, scan noise) are
tessellation noise. ``tools/check_plan.py`` applies the same rule; the planner applies it
twice: incrementally while it builds the sequence (:class:`OverhangLedger`, so a layer may
deposit noise but never a real overhang) and over the finished plan (:func:`overhang_patches`,
in :mod:`planner.verify`).

The projection of a patch: every facet's corners are moved along its layer's normal onto
the plane through the first corner of the patch's lowest-numbered facet, normal to that
facet's layer normal; the triangles are united (shapely) and shrunk by half the feature size:
an empty result means no disc of that diameter fits.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass

import numpy as np
import shapely
from scipy.sparse import coo_matrix, csr_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from .frames import plane_frame
from .part import Part
from .unite import union_all


def face_adjacency(part: Part) -> csr_matrix:
    """(m, m) CSR: real faces sharing an edge (virtual cap faces are not surface)."""
    adj = part.meta.get("_face_adj")
    if adj is None:
        fe = part.face_edges.ravel()
        owner = np.repeat(np.arange(len(part.faces)), 3)
        real = ~part.virtual[owner]
        fe, owner = fe[real], owner[real]
        order = np.argsort(fe, kind="stable")
        fe, owner = fe[order], owner[order]
        pair = np.flatnonzero(fe[1:] == fe[:-1])        # manifold: an edge has at most two faces
        a, b = owner[pair], owner[pair + 1]
        m = len(part.faces)
        adj = coo_matrix((np.ones(2 * len(a), bool), (np.r_[a, b], np.r_[b, a])), shape=(m, m)).tocsr()
        part.meta["_face_adj"] = adj
    return adj


def grow(part: Part, seeds: np.ndarray, member: np.ndarray, limit: int | None = None) -> np.ndarray:
    """(m,) bool: the faces reachable from ``seeds`` through edge-adjacent faces of ``member``
    (the seeds count as members), breadth first; stops growing once ``limit`` faces are reached."""
    adj = face_adjacency(part)
    seen = np.zeros(len(member), bool)
    seeds = np.atleast_1d(np.asarray(seeds, np.int64))
    seen[seeds] = True
    front = seeds
    while len(front) and (limit is None or seen.sum() < limit):
        nb = np.unique(adj[front].indices)
        nb = nb[member[nb] & ~seen[nb]]
        seen[nb] = True
        front = nb
    return seen


#: a patch of more facets than this is first tested on windows of this many neighbouring facets
WINDOW = 384
#: how many windows (spread over the patch) are tried before the whole patch is united
WINDOWS = 8


def patch_is_narrow(tri: np.ndarray, normals: np.ndarray, feature: float) -> bool:
    """True when the patch ``tri`` (k, 3, 3), deposited under layer normals ``normals`` (k, 3),
    holds no disc of diameter ``feature`` in its projection (see the module's docstring).

    Uniting every projected facet costs O(k log k) in GEOS and dominated whole plans when a
    patch held tens of thousands of facets (the underside of a lying column). Erosion is
    monotone, so a part of the patch that holds the disc decides "not narrow" for the whole
    patch: one facet whose incircle is wider than the disc, then windows of the facets nearest
    a few spread seeds, all in the whole patch's projection. A large patch none of these decides
    is then tested cell by cell (:func:`_disc_in_cells`, exact), a small one united in full."""
    if feature <= 0:
        return False
    ref = normals[0] / np.linalg.norm(normals[0])
    u, v = plane_frame(ref)
    h = ((tri - tri[0, 0]) @ ref) / (normals @ ref)[:, None]
    p = tri - h[:, :, None] * normals[:, None, :]
    xy = np.stack([p @ u, p @ v], axis=-1)
    # a quick bound first: a patch whose projected extent is below the feature cannot hold it
    ext = xy.reshape(-1, 2)
    if np.ptp(ext, axis=0).min() < feature:
        return True
    # one facet holds the disc when its incircle (radius 2·area / perimeter) is wider, with a
    # margin that keeps GEOS's eroded triangle clear of round-off
    e = xy[:, [1, 2, 0]] - xy
    per = np.linalg.norm(e, axis=2).sum(axis=1)
    area2 = np.abs(e[:, 0, 0] * e[:, 2, 1] - e[:, 0, 1] * e[:, 2, 0])
    if (area2 > 0.5 * feature * (1 + 1e-6) * per + 1e-12).any():
        return False
    rings = np.concatenate([xy, xy[:, :1]], axis=1)
    if len(xy) > WINDOW:
        # windows first, each built from its own facets only (building every facet's polygon of a
        # patch of 10⁵ facets, on each plane check, was itself the cost)
        cen = xy.mean(axis=1)
        seeds = np.unique(np.linspace(0, len(cen) - 1, WINDOWS).round().astype(np.int64))
        _, near = cKDTree(cen).query(cen[seeds], k=WINDOW)
        for idx in near:
            win = shapely.polygons(rings[idx])
            win = win[shapely.area(win) > 0]
            if len(win) and not union_all(shapely.make_valid(win)).buffer(-0.5 * feature).is_empty:
                return False
    polys = shapely.polygons(rings)
    keep = shapely.area(polys) > 0
    polys = polys[keep]
    if not len(polys):
        return True
    if len(xy) > WINDOW:
        return not _disc_in_cells(polys, xy[keep], feature)
    region = union_all(shapely.make_valid(polys))
    return bool(region.buffer(-0.5 * feature).is_empty)


#: cells of the local test are this many times the median facet's extent (and at least the feature)
CELL_FACETS = 8.0


def _disc_in_cells(polys: np.ndarray, xy: np.ndarray, feature: float) -> bool:
    """Whether the union of ``polys`` (their corners ``xy`` (k, 3, 2)) holds a disc of diameter
    ``feature``, decided cell by cell: a disc centred in a cell lies within the cell grown by its
    radius r, so it fits in the union exactly when it fits in the union of the facets that reach
    into that grown cell. Each cell's union is small; the whole patch is never united (a narrow
    band of a million-face mesh held tens of thousands of facets)."""
    r = 0.5 * feature
    lo, hi = xy.min(axis=1), xy.max(axis=1)
    size = max(2.0 * feature, CELL_FACETS * float(np.median((hi - lo).max(axis=1))))
    origin = lo.min(axis=0)
    c0 = np.floor((lo - r - origin) / size).astype(np.int64)
    c1 = np.floor((hi + r - origin) / size).astype(np.int64)
    nx, ny = c1[:, 0] - c0[:, 0] + 1, c1[:, 1] - c0[:, 1] + 1
    count = nx * ny
    tri = np.repeat(np.arange(len(xy)), count)
    k = np.arange(len(tri)) - np.repeat(np.cumsum(count) - count, count)
    cx = c0[tri, 0] + k % nx[tri]
    cy = c0[tri, 1] + k // nx[tri]
    width = int(cy.max() - cy.min() + 1)
    key = (cx - cx.min()) * width + (cy - cy.min())
    order = np.argsort(key, kind="stable")
    key, tri, cx, cy = key[order], tri[order], cx[order], cy[order]
    starts = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    for a, b in zip(starts, np.r_[starts[1:], len(key)]):
        x0, y0 = origin + size * np.array([cx[a], cy[a]], float)
        core = union_all(shapely.make_valid(polys[tri[a:b]])).buffer(-r)
        if not core.is_empty and core.intersects(shapely.box(x0, y0, x0 + size, y0 + size)):
            return True
    return False


@dataclass
class Patch:
    faces: np.ndarray            # global face indices
    layers: np.ndarray           # depositing layer of each face
    narrow: bool

    def describe(self, part: Part) -> dict:
        tri = part.triangles[self.faces]
        lo, hi = tri.reshape(-1, 3).min(axis=0), tri.reshape(-1, 3).max(axis=0)
        return {"faces": int(len(self.faces)), "centre": (0.5 * (lo + hi)).round(3).tolist(),
                "extents": (hi - lo).round(3).tolist(), "area_mm2": float(part.face_areas[self.faces].sum()),
                "layers": [int(self.layers.min()), int(self.layers.max())]}


def overhang_patches(part: Part, faces: np.ndarray, normals: np.ndarray, layers: np.ndarray,
                     feature: float) -> list[Patch]:
    """Group the overhanging ``faces`` (with their layers' ``normals`` and ``layers``) into
    edge-connected patches and classify each as narrow (noise) or a real overhang."""
    g = _PatchGroups(part, faces, normals, feature)
    layers = np.asarray(layers)[g.order] if len(g.faces) else np.zeros(0, np.int64)
    return [Patch(faces=g.faces[sel], layers=layers[sel], narrow=g.narrow(k)) for k, sel in enumerate(g.members)]


#: at most this many patch verdicts are kept by a ledger (then forgotten at once)
PATCH_VERDICTS = 20_000


def _digest(*arrays: np.ndarray) -> bytes:
    """A 160-bit digest of the arrays' bytes: the key of a cached verdict (a patch of 10⁵ facets
    would otherwise be a 3 MB key)."""
    h = hashlib.blake2b(digest_size=20)
    for a in arrays:
        h.update(np.ascontiguousarray(a).tobytes())
        h.update(b"|")
    return h.digest()


class _PatchGroups:
    """The patches of a facet set (each's faces ascending: its lowest-numbered face first), with
    the screen's verdicts (:func:`_screen`); :meth:`narrow` decides one patch."""

    def __init__(self, part: Part, faces: np.ndarray, normals: np.ndarray, feature: float,
                 known: dict | None = None) -> None:
        faces = np.asarray(faces, np.int64)
        self.known = known                # verdicts of patches met before, by (faces, normals)
        self.order = np.argsort(faces)
        self.faces, self.normals = faces[self.order], np.asarray(normals)[self.order]
        self.feature = feature
        self.members: list[np.ndarray] = []
        if not len(faces):
            return
        sub = face_adjacency(part)[self.faces][:, self.faces]
        _, label = connected_components(sub, directed=False)
        # the patches in label order, each's faces ascending
        by = np.argsort(label, kind="stable")
        starts = np.flatnonzero(np.r_[True, label[by][1:] != label[by][:-1]])
        ends = np.r_[starts[1:], len(by)]
        self.tri = part.triangles[self.faces[by]]
        self.spans = list(zip(starts, ends))
        self.members = [by[a:b] for a, b in self.spans]
        self.verdict = _screen(self.tri, self.normals[by], starts, feature)

    def narrow(self, k: int) -> bool:
        if self.verdict[k] >= 0:
            return bool(self.verdict[k])
        a, b = self.spans[k]
        normals = self.normals[self.members[k]]
        if self.known is None:
            return patch_is_narrow(self.tri[a:b], normals, self.feature)
        # a patch is its faces and their normals: the same patch, the same verdict (the offset
        # scan meets one wide patch in the facet sets of many neighbouring planes)
        key = _digest(self.faces[self.members[k]], normals)
        got = self.known.get(key)
        if got is None:
            if len(self.known) >= PATCH_VERDICTS:
                self.known.clear()
            got = self.known[key] = patch_is_narrow(self.tri[a:b], normals, self.feature)
        return got


def _screen(tri: np.ndarray, normals: np.ndarray, starts: np.ndarray, feature: float) -> np.ndarray:
    """The two quick tests of :func:`patch_is_narrow` for every patch at once (patch k is
    ``tri[starts[k]:starts[k + 1]]``, projected as there): 1 where narrow by its extent, 0 where one
    facet's incircle holds the disc, -1 where only the union can tell. A plane check of a
    million-face part met thousands of small patches; one Python call each was the cost."""
    m = len(starts)
    if feature <= 0:
        return np.zeros(m, np.int64)
    count = np.diff(np.r_[starts, len(tri)])
    ref = normals[starts] / np.linalg.norm(normals[starts], axis=1)[:, None]
    a = np.where((np.abs(ref[:, 0]) < 0.9)[:, None], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    u = np.cross(ref, a)
    u /= np.linalg.norm(u, axis=1)[:, None]
    v = np.cross(ref, u)
    R, U, V = (np.repeat(x, count, axis=0) for x in (ref, u, v))
    t0 = np.repeat(tri[starts, 0], count, axis=0)
    h = np.einsum("fkj,fj->fk", tri - t0[:, None, :], R) / np.einsum("fj,fj->f", normals, R)[:, None]
    p = tri - h[:, :, None] * normals[:, None, :]
    xy = np.stack([np.einsum("fkj,fj->fk", p, U), np.einsum("fkj,fj->fk", p, V)], axis=-1)
    lo = np.minimum.reduceat(xy.min(axis=1), starts, axis=0)
    hi = np.maximum.reduceat(xy.max(axis=1), starts, axis=0)
    e = xy[:, [1, 2, 0]] - xy
    per = np.linalg.norm(e, axis=2).sum(axis=1)
    area2 = np.abs(e[:, 0, 0] * e[:, 2, 1] - e[:, 0, 1] * e[:, 2, 0])
    wide = np.maximum.reduceat((area2 > 0.5 * feature * (1 + 1e-6) * per + 1e-12).astype(np.int8), starts) > 0
    out = np.full(m, -1, np.int64)
    out[wide] = 0
    out[(hi - lo).min(axis=1) < feature] = 1
    return out


class OverhangLedger:
    """The facets that broke the facet rule in the layers emitted so far, with their layers'
    normals: a new layer may deposit overhanging facets only where, together with these, they
    form patches too narrow for ``feature`` (spec §2 rule 2, taken over all layers)."""

    def __init__(self, part: Part, feature: float) -> None:
        self.part = part
        self.feature = float(feature)
        self.normal = np.zeros((len(part.faces), 3))
        self.layer = np.full(len(part.faces), -1, np.int64)
        self.has = np.zeros(len(part.faces), bool)
        self.count = 0
        # all_narrow's verdicts by (normal, faces), for the ledger as it is: the offset scan and
        # its tolerant retry ask about the same facet sets under the same normal many times
        self._verdicts: dict[bytes, bool] = {}
        self._patches: dict[bytes, bool] = {}     # and each patch's (it does not depend on the ledger)

    def _groups(self, fids: np.ndarray, n: np.ndarray) -> _PatchGroups:
        # the ledger's faces reachable from the new ones through overhanging faces
        allf = np.flatnonzero(grow(self.part, fids, self.has))
        normals = np.where(np.isin(allf, fids)[:, None], n[None, :], self.normal[allf])
        return _PatchGroups(self.part, allf, normals, self.feature, known=self._patches)

    def narrow(self, fids: np.ndarray, n: np.ndarray) -> np.ndarray:
        """(k,) bool for the global faces ``fids`` deposited under ``n``: True where the patch
        each belongs to (with the ledger's faces) is narrow, i.e. tessellation noise."""
        orig = np.asarray(fids, np.int64)
        fids = np.unique(orig)
        if not len(fids) or self.feature <= 0:
            return np.zeros(len(orig), bool)
        g = self._groups(fids, n)
        narrow_face = np.zeros(len(self.has), bool)
        for k, sel in enumerate(g.members):
            if g.narrow(k):
                narrow_face[g.faces[sel]] = True
        return narrow_face[orig]

    def all_narrow(self, fids: np.ndarray, n: np.ndarray) -> bool:
        """``narrow(fids, n).all()``, stopping at the first real overhang (the patches the screen
        decides first, then the largest): a plane check that only needs the verdict."""
        fids = np.unique(np.asarray(fids, np.int64))
        if not len(fids):
            return True
        if self.feature <= 0:
            return False
        key = _digest(np.asarray(n, float), fids)
        seen = self._verdicts.get(key)
        if seen is None:
            seen = self._verdicts[key] = self._all_narrow(fids, n)
        return seen

    def _all_narrow(self, fids: np.ndarray, n: np.ndarray) -> bool:
        g = self._groups(fids, n)
        if (g.verdict == 0).any():
            return False
        undecided = [k for k in range(len(g.members)) if g.verdict[k] < 0]
        for k in sorted(undecided, key=lambda k: -len(g.members[k])):
            if not g.narrow(k):
                return False
        return True

    def commit(self, fids: np.ndarray, n: np.ndarray, layer: int) -> None:
        fids = np.asarray(fids, np.int64)
        if len(fids):
            self.has[fids] = True
            self.normal[fids] = n
            self.layer[fids] = layer
            self.count = int(self.has.sum())
            self._verdicts.clear()

    def truncate(self, n_layers: int) -> None:
        """Forget the faces of layers ``>= n_layers`` (the sequence stepped back)."""
        drop = self.layer >= n_layers
        self.has[drop] = False
        self.layer[drop] = -1
        self.count = int(self.has.sum())
        if drop.any():
            self._verdicts.clear()
