"""Slicer, volumes and the support-free cone against independent references."""
from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
import trimesh

from planner.cone import SupportCone
from planner.intake import intake_bytes
from planner.section import FaceSpans, section_area_moments, section_polygons, section_segments
from planner.volume import volume_below


def _part(mesh):
    return intake_bytes(mesh.export(file_type="stl"), "m.stl").part


def _tube():
    import manifold3d as mf
    outer = mf.Manifold.cylinder(20.0, 10.0, 10.0, 64, True)
    inner = mf.Manifold.cylinder(30.0, 5.0, 5.0, 64, True)
    m = (outer - inner).to_mesh()
    return trimesh.Trimesh(np.asarray(m.vert_properties)[:, :3], np.asarray(m.tri_verts), process=True)


def test_section_of_a_tube_has_an_outer_ccw_and_a_hole_cw():
    tube = _tube()
    from planner.part import Part
    part = Part(tube.vertices.astype(float), tube.faces.astype(np.int64), np.zeros(len(tube.faces), bool))
    n = np.array([0.2, -0.1, 1.0])
    n /= np.linalg.norm(n)
    o = np.array([0.0, 0.0, 1.0])
    polys, loops = section_polygons(part, o, n)
    assert len(polys) == 1 and len(polys[0].holes) == 1
    sp = polys[0].to_shapely()
    assert shapely.is_ccw(sp.exterior) and not shapely.is_ccw(sp.interiors[0])
    # a prism's section by a tilted plane is the horizontal section stretched by 1/cos(tilt)
    ref = 32 * (10.0 ** 2 - 5.0 ** 2) * np.sin(2 * np.pi / 64) / n[2]
    assert sp.area == pytest.approx(ref, rel=1e-6)
    area, _ = section_area_moments(section_segments(part, o, n), o, n)
    assert area == pytest.approx(ref, rel=1e-6)
    # the 3-D loops lie on the plane
    for lp in loops:
        assert np.abs((lp - o) @ n).max() < 1e-9


def test_section_through_vertices_is_well_formed():
    box = trimesh.creation.box((10, 10, 10))
    part = _part(box)
    polys, loops = section_polygons(part, [0, 0, 5.0], [0, 0, 1])      # exactly through the top face
    assert len(polys) <= 1
    polys, loops = section_polygons(part, [0, 0, 2.0], [0, 0, 1])
    assert len(polys) == 1 and polys[0].area() == pytest.approx(100.0)


@pytest.mark.parametrize("seed", range(3))
def test_face_spans_give_the_same_section_as_every_face(seed):
    """An offset scan's planes share a normal: the faces FaceSpans offers for a plane must hold every
    face the plane crosses, so the section is the very same, also for planes exactly through
    vertices and for a mesh with a few long slivers (tested on every plane)."""
    rng = np.random.default_rng(seed)
    mesh = trimesh.creation.icosphere(subdivisions=4, radius=10.0)
    mesh.vertices += rng.normal(scale=0.05, size=mesh.vertices.shape)
    part = _part(mesh)
    if seed == 2:                                    # a fan of slivers: faces much longer than the rest
        tube = _tube()
        from planner.part import Part
        part = Part(tube.vertices.astype(float), tube.faces.astype(np.int64), np.zeros(len(tube.faces), bool))
    n = rng.normal(size=3)
    n[2] = abs(n[2]) + 1.0
    n /= np.linalg.norm(n)
    spans = FaceSpans(part, n)
    h = part.vertices @ n
    offsets = np.concatenate([np.linspace(h.min() - 1, h.max() + 1, 60), rng.choice(h, 40)])
    for off in offsets:
        q = off * n
        s = (part.vertices - q) @ n
        full = section_segments(part, q, n, s=s)
        fast = section_segments(part, q, n, s=s, faces=spans.crossing(float(q @ n)))
        for a, b in zip((full.edge_ids, full.edge_points, full.start, full.end, full.faces),
                        (fast.edge_ids, fast.edge_points, fast.start, fast.end, fast.faces)):
            assert np.array_equal(a, b)
        # and it is a narrow window, not every face
        assert len(spans.crossing(float(q @ n))) <= max(4 * len(full.faces), 0.2 * len(part.faces))


@pytest.mark.parametrize("seed", range(4))
def test_points_along_is_geos_line_interpolate_point(seed):
    """The gap fill samples strip boundaries with toolpath.points_along instead of GEOS's
    line_interpolate_point (quadratic in the ring's length): the very same doubles, on rings
    of offsets (arcs, near-collinear runs), with repeated vertices, at lengths 0, beyond the
    end, between and exactly at vertices."""
    from planner.toolpath import points_along
    rng = np.random.default_rng(seed)
    c = rng.normal(size=2) * 100
    disc = shapely.Point(c).buffer(5 + 20 * rng.random(), quad_segs=16 + seed)
    if seed % 2:                                      # an offset of a cut disc: arcs and straight runs
        cut = disc.difference(shapely.box(-1e3, -1e3, 1e3, c[1] + rng.normal())).buffer(-0.3, quad_segs=4)
        disc = max(shapely.get_parts(cut), key=lambda p: p.area)
    ring = disc.exterior
    xy = np.asarray(ring.coords)
    if seed == 3:                                     # repeated vertices: zero-length segments
        xy = np.insert(xy, [3, 3, 10], xy[[3, 3, 10]], axis=0)
        ring = shapely.LinearRing(xy)
    L = ring.length
    seg = np.r_[0.0, np.cumsum(np.hypot(*np.diff(xy, axis=0).T))]
    at = np.concatenate([np.linspace(0.0, L, 997, endpoint=False), rng.random(200) * L, seg,
                         [0.0, -1.0, L, L + 1.0, np.nextafter(L, 0)]])
    ours = points_along(xy, at)
    geos = shapely.get_coordinates(shapely.line_interpolate_point(shapely.LineString(xy), at))
    assert np.array_equal(ours, geos)


@pytest.mark.parametrize("seed", range(5))
def test_volume_below_matches_manifold3d(seed):
    rng = np.random.default_rng(seed)
    from tests.meshgen import bent_column
    mesh = bent_column(radius=5.0, lean_deg=40)
    part = _part(mesh)
    n = rng.normal(size=3)
    n[2] = abs(n[2]) + 1.0
    n /= np.linalg.norm(n)
    o = part.vertices.mean(axis=0) + rng.normal(size=3)
    import manifold3d as mf
    man = mf.Manifold(mf.Mesh(vert_properties=part.vertices.astype(np.float32), tri_verts=part.faces.astype(np.uint32)))
    ref = man.trim_by_plane(list(-n), float(-(o @ n))).volume()
    assert volume_below(part, o, n) == pytest.approx(ref, rel=1e-5)


def test_cone_membership_and_closest_direction():
    # one facet whose normal points 80° below the horizontal, towards +x: with alpha = 45° the
    # build direction must tilt by exactly 80 - 45 = 35° from +Z towards the overhang (+x)
    m = np.array([math.cos(math.radians(-80)), 0.0, math.sin(math.radians(-80))])
    cone = SupportCone.from_facets(m[None, :], 45.0)
    z = np.array([0.0, 0.0, 1.0])
    assert not cone.contains(z)
    b = cone.closest(z)
    assert b is not None and cone.contains(b, tol=1e-9)
    # the boundary: m·b = -sin 45°, and b is the nearest such direction: angle(z, b) = 80 - 45 = 35°
    assert m @ b == pytest.approx(-math.sin(math.radians(45)), abs=1e-7)
    ang = math.degrees(math.acos(b @ z))
    assert ang == pytest.approx(35.0, abs=1e-4)
    assert b[0] > 0 and abs(b[1]) < 1e-9
    # two opposite overhangs that no direction can satisfy
    m2 = np.array([[0.0, 0.0, -1.0]])
    empty = SupportCone.from_facets(np.vstack([m2, [[0, 0.999, -0.04]], [[0, -0.999, -0.04]]]), 10.0)
    assert empty.closest(z) is None or not empty.contains(empty.closest(z))


@pytest.mark.parametrize("case", ["random", "grid", "ring", "strip"])
def test_voronoi_of_samples_is_scipys_voronoi(case):
    """The gap fill's Voronoi diagram (circumcentres of the Delaunay triangles, their radii, the
    edges between neighbouring triangles) is SciPy's ``Voronoi`` of the same points: the same
    finite vertices and ridges, each vertex as far from its nearest input point as its radius
    says (a KD-tree, not the triangulation). On a grid or a round strip (cocircular and collinear
    points) SciPy merges the centres of cocircular triangles: ours are coincident there, joined by
    edges of length ~0; the joggled triangulation's slivers along the straight hull have their centres far outside
    (or none): compared inside the points' bounding box, where the gap fill looks."""
    from scipy.spatial import Voronoi, cKDTree

    from planner.toolpath import voronoi_of_samples
    rng = np.random.default_rng(7)
    if case == "random":
        pts = rng.uniform(-5, 5, (400, 2))
    elif case == "grid":
        pts = np.stack(np.meshgrid(np.arange(12.0), np.arange(9.0)), axis=-1).reshape(-1, 2) * 0.3
    elif case == "ring":                  # a round strip: two concentric circles, each sampled evenly
        a = np.linspace(0, 2 * np.pi, 300, endpoint=False)
        pts = np.vstack([np.c_[np.cos(a), np.sin(a)] * 5.0, np.c_[np.cos(a), np.sin(a)][::2] * 5.4]) + [3.0, -1.0]
    else:                                 # a gap-fill strip's two sampled sides, slightly apart
        x = np.linspace(0, 10, 200)
        pts = np.vstack([np.c_[x, 0.02 * np.sin(x)], np.c_[x[::-1] + 0.013, 0.37 + 0.05 * np.cos(x)]])
    V, rad, edges = voronoi_of_samples(pts)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    box = lambda X: np.isfinite(X).all(axis=1) & np.all((X > lo) & (X < hi), axis=1)
    mine = box(V)
    near, _ = cKDTree(pts).query(V[mine])
    assert np.allclose(rad[mine], near, rtol=1e-9, atol=1e-12)
    vor = Voronoi(pts)
    theirs = box(vor.vertices)
    tol = 1e-7 * np.ptp(pts)
    to_scipy, i_s = cKDTree(vor.vertices).query(np.where(mine[:, None], V, 0.0))
    assert to_scipy[mine].max() <= tol, "a circumcentre that is no Voronoi vertex"
    from_scipy, _ = cKDTree(V[mine]).query(vor.vertices[theirs])
    assert from_scipy.max() <= tol, "a Voronoi vertex that no triangle has"
    ridges = {tuple(sorted(r)) for r in vor.ridge_vertices if min(r) >= 0 and theirs[r].all()}
    inner = edges[mine[edges].all(axis=1)]
    ours = {tuple(sorted(e)) for e in i_s[inner] if e[0] != e[1]}
    assert ours == ridges
    if case in ("grid", "ring"):
        assert mine.sum() > theirs.sum() and np.any(i_s[inner][:, 0] == i_s[inner][:, 1])
    else:                                 # in general position: one to one, hull included
        assert len(V) == len(vor.vertices)
        assert len(edges) == sum(1 for r in vor.ridge_vertices if min(r) >= 0)


def test_boundary_distance_through_the_segment_tree_equals_geos():
    """The gap fill's distances to a long boundary (STR-tree of its segments) are GEOS's own."""
    from shapely.geometry import Polygon

    from planner.toolpath import TREE_SEGMENTS, boundary_distance
    t = np.linspace(0, 12 * np.pi, 1500)
    poly = Polygon(np.vstack([np.c_[t, np.sin(t) * 3 + 0.3], np.c_[t[::-1], np.sin(t[::-1]) * 3 - 0.3]])).buffer(0)
    poly = poly.difference(shapely.Point(5.0, np.sin(5.0) * 3).buffer(0.1))
    assert len(poly.exterior.coords) > TREE_SEGMENTS
    pts = np.random.default_rng(3).uniform([0, -3], [38, 3], (3000, 2))
    assert np.array_equal(boundary_distance(poly, pts), shapely.distance(shapely.points(pts), poly.boundary))


def _order_loops_reference(loops, start_xy):
    """The nearest-first search loop by loop (what planner.toolpath.order_loops did before it was
    vectorised): the oracle of the test below."""
    todo = list(range(len(loops)))
    closed = [len(lp) > 2 and np.array_equal(lp[0], lp[-1]) for lp in loops]
    here = np.asarray(start_xy, float)
    order, flipped, shifts = [], [], []
    while todo:
        best = None
        for j in todo:
            cand = loops[j][:-1] if closed[j] else loops[j][[0, -1]]
            d2 = np.einsum("ij,ij->i", cand - here, cand - here)
            k = int(np.argmin(d2))
            if best is None or d2[k] < best[0]:
                best = (d2[k], j, k)
        _, j, k = best
        if closed[j]:
            ring = loops[j][:-1]
            here, rev = ring[k], False
        else:
            rev = k == 1
            here, k = (loops[j][0] if rev else loops[j][-1]), 0
        order.append(j)
        flipped.append(rev)
        shifts.append(k)
        todo.remove(j)
    return order, flipped, shifts


@pytest.mark.parametrize("seed", range(6))
def test_order_loops_is_the_nearest_first_search(seed):
    """Vectorised over all loops at once, the order (ties included) is the loop-by-loop search's."""
    from planner.toolpath import order_loops
    rng = np.random.default_rng(seed)
    loops = []
    for _ in range(int(rng.integers(1, 300))):
        c, m = rng.uniform(0, 50, 2), int(rng.integers(2, 25))
        if rng.random() < 0.6:
            a = np.linspace(0, 2 * np.pi, m + 1)[:-1]
            ring = np.round(c + rng.uniform(0.2, 3) * np.c_[np.cos(a), np.sin(a)], 1 if seed % 2 else 6)
            loops.append(np.vstack([ring, ring[:1]]))
        else:
            loops.append(np.round(c + np.cumsum(rng.normal(0, 1, (m, 2)), axis=0), 1 if seed % 2 else 6))
    start = rng.uniform(0, 50, 2)
    out, order, flipped, shifts = order_loops(loops, start)
    assert (order, flipped, shifts) == _order_loops_reference(loops, start)
    for path, j, rev, k in zip(out, order, flipped, shifts):
        lp = loops[j]
        if len(lp) > 2 and np.array_equal(lp[0], lp[-1]):
            assert np.array_equal(path[0], lp[k]) and np.array_equal(path[0], path[-1])
        else:
            assert np.array_equal(path, lp[::-1] if rev else lp)


def _full_union_narrow(tri, normals, feature):
    """The feature rule as tools/check_plan.py applies it: every projected facet united."""
    from planner.frames import plane_frame
    ref = normals[0] / np.linalg.norm(normals[0])
    u, v = plane_frame(ref)
    h = ((tri - tri[0, 0]) @ ref) / (normals @ ref)[:, None]
    p = tri - h[:, :, None] * normals[:, None, :]
    xy = np.stack([p @ u, p @ v], axis=-1)
    polys = shapely.polygons(np.concatenate([xy, xy[:, :1]], axis=1))
    polys = polys[shapely.area(polys) > 0]
    return bool(shapely.union_all(shapely.make_valid(polys)).buffer(-0.5 * feature).is_empty)


@pytest.mark.parametrize("seed", range(3))
def test_patch_is_narrow_decides_like_the_full_union(seed):
    """The windows and the incircle test only ever answer "not narrow" early; on strips of
    every width around the feature, fine and coarse, tilted and not, the verdict is the full
    union's (the checker's)."""
    from planner.tolerance import WINDOW, patch_is_narrow
    rng = np.random.default_rng(seed)
    feature = 0.1
    for width in (0.04, 0.09, 0.11, 0.3, 2.0):
        for cells in (3, 40):                          # coarse facets, then far more than a window
            xs = np.linspace(0.0, 12.0, 4 * cells + 1)
            ys = np.linspace(0.0, width, cells // 3 + 2)
            gx, gy = np.meshgrid(xs, ys, indexing="ij")
            pts = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)])
            pts[:, :2] += rng.normal(0, 1e-4, (len(pts), 2)) * [1, 0]
            if cells == 40:
                # bent into three quarters of a ring: no bounding-box shortcut decides it
                th, rad = pts[:, 0] / 12.0 * 1.5 * math.pi, 3.0 + pts[:, 1]
                pts[:, 0], pts[:, 1] = rad * np.cos(th), rad * np.sin(th)
            ny = len(ys)
            q = np.arange(len(xs) - 1)[:, None] * ny + np.arange(ny - 1)[None, :]
            q = q.ravel()
            faces = np.r_[np.column_stack([q, q + ny, q + 1]), np.column_stack([q + 1, q + ny, q + ny + 1])]
            tri = pts[faces]
            tilt = rng.uniform(0, 0.4)
            n = np.array([math.sin(tilt), 0.0, -math.cos(tilt)])
            normals = np.repeat(n[None, :], len(tri), axis=0)
            if cells == 40:
                assert len(tri) > WINDOW
            assert patch_is_narrow(tri, normals, feature) == _full_union_narrow(tri, normals, feature), (width, cells)


@pytest.mark.parametrize("seed", range(3))
def test_overhang_patches_screen_agrees_with_each_patch_on_its_own(seed):
    """overhang_patches screens every patch at once (extent, incircle) and unites only the
    undecided ones: the patches and verdicts are those of patch_is_narrow on each patch alone,
    on a fine sphere's random facet sets (many patches, many sizes) under tilted normals."""
    from scipy.sparse.csgraph import connected_components

    from planner.tolerance import face_adjacency, overhang_patches, patch_is_narrow
    rng = np.random.default_rng(seed)
    part = _part(trimesh.creation.icosphere(subdivisions=4, radius=6.0))
    seen = set()
    for share, feature in ((0.05, 0.4), (0.3, 0.4), (0.6, 1.5), (0.6, 0.2)):
        faces = np.flatnonzero(rng.random(len(part.faces)) < share)
        n = rng.normal(size=3) * 0.2 + [0, 0, 1.0]
        normals = np.repeat((n / np.linalg.norm(n))[None, :], len(faces), axis=0)
        normals[::3] = [0.0, 0.0, 1.0]                       # two layer normals in some patches
        got = overhang_patches(part, faces, normals, np.zeros(len(faces), np.int64), feature)
        _, label = connected_components(face_adjacency(part)[faces][:, faces], directed=False)
        want = []
        for c in np.unique(label):
            sel = np.flatnonzero(label == c)
            want.append((faces[sel].tolist(), patch_is_narrow(part.triangles[faces[sel]], normals[sel], feature)))
        assert [(p.faces.tolist(), p.narrow) for p in got] == want
        seen |= {w for _, w in want}
    assert seen == {True, False}
