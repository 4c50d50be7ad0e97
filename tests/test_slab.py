"""The hollowing's slab band (:mod:`planner.slab`) against an independent oracle.

The oracle clips every real facet to the slab in 3-D (Sutherland–Hodgman against the two
half-spaces), projects the pieces along the layer's normal, unites them with GEOS and grows the
union by the wall: F ⊕ wall by definition, without the outline argument the planner uses. The
band must contain the oracle (but for the buffers' polygonal arcs) and exceed it by at most
``slab.NEAR`` (and the arcs).
"""
from __future__ import annotations

import functools
import math
from types import SimpleNamespace

import numpy as np
import pytest
import shapely
import trimesh

from planner import slab
from planner.frames import plane_frame
from planner.part import Part
from planner.unite import union_all

WALL = 0.4
#: the oracle's buffer is inscribed in the exact one too (16 chords a quarter, the input simplified
#: by 1 % of the distance): it may fall short of F ⊕ wall by this much
ARC = WALL * (1 - math.cos(math.pi / 64)) + 0.01 * WALL + 1e-6


def layer(origin, normal):
    n = np.asarray(normal, float)
    return SimpleNamespace(origin=np.asarray(origin, float), normal=n / np.linalg.norm(n))


def part_of(mesh: trimesh.Trimesh, virtual=None) -> Part:
    f = np.asarray(mesh.faces)
    return Part(np.asarray(mesh.vertices, float), f, np.zeros(len(f), bool) if virtual is None else virtual)


def clip_polygon(P: np.ndarray, s: np.ndarray) -> np.ndarray:
    """The polygon P (m, 3) where s ≥ 0 (s linear, given at the corners)."""
    out = []
    m = len(P)
    for k in range(m):
        a, b, sa, sb = P[k], P[(k + 1) % m], s[k], s[(k + 1) % m]
        if sa >= 0:
            out.append(a)
        if (sa >= 0) != (sb >= 0):
            out.append(a + sa / (sa - sb) * (b - a))
    return np.array(out).reshape(-1, 3)


def oracle_band(part: Part, layers, i: int, wall: float):
    L = layers[i]
    o0, n0 = (layers[i - 1].origin, layers[i - 1].normal) if i > 0 else (np.zeros(3), np.array([0.0, 0.0, 1.0]))
    u, v = plane_frame(L.normal)
    pieces = []
    for f in part.faces[~part.virtual]:
        P = part.vertices[f]
        if ((P - o0) @ n0).max() <= 0 or ((P - L.origin) @ L.normal).min() >= 0:
            continue                                 # touches the slab at most on a plane: not between
        P = clip_polygon(P, (P - o0) @ n0)
        if len(P) >= 2:
            P = clip_polygon(P, -((P - L.origin) @ L.normal))
        if len(P) < 2:
            continue
        xy = np.column_stack([(P - L.origin) @ u, (P - L.origin) @ v])
        g = shapely.Polygon(xy) if len(xy) >= 3 else shapely.LineString(xy)
        if g.geom_type == "Polygon" and g.area <= 1e-12:
            g = shapely.LineString(np.vstack([xy, xy[:1]]))
        pieces.append(g if g.is_valid else shapely.make_valid(g))
    if not pieces:
        return shapely.Polygon()
    # pairwise: GEOS's unary union can drop a narrow polygon (libgeos/geos#965)
    return functools.reduce(shapely.union, pieces).buffer(wall, quad_segs=16)


def assert_matches_oracle(part: Part, layers, which, wall=WALL):
    for i in which:
        got = slab.band(slab.outline(part, layers, i), wall)
        want = oracle_band(part, layers, i, wall)
        short = want.difference(got).area
        over = got.difference(want.buffer((slab.COVER - 1) * WALL + slab.COVER * slab.NEAR + ARC)).area
        assert short < 1e-9, f"layer {i}: the band misses {short:.2e} mm² of F ⊕ wall"
        assert over < 1e-9, f"layer {i}: the band exceeds F ⊕ (wall + NEAR)·COVER by {over:.2e} mm²"


def flat_layers(z_top, k=0.2):
    return [layer([0, 0, z], [0, 0, 1]) for z in np.arange(k, z_top + 1e-9, k)]


def test_a_box_seen_along_its_walls():
    """Vertical walls seen edge-on along n: the band is the walls' footprint grown, its inside
    open (no surface between the planes there) — until the slab holds the box's top."""
    box = trimesh.creation.box(extents=(10, 6, 3.9))
    box.apply_translation([0, 0, 1.95])
    part = part_of(box)
    layers = flat_layers(4.0)
    assert_matches_oracle(part, layers, [0, 3, 10, 19])
    mid = slab.band(slab.outline(part, layers, 10), WALL)
    assert mid.area < 0.5 * 60 and len(mid.interiors) == 1           # a ring: the inside stays open
    top = slab.band(slab.outline(part, layers, len(layers) - 1), WALL)
    assert top.area > 60 and len(top.interiors) == 0                 # the top face lies in the slab


def test_a_cylinder_whose_facets_come_in_rows():
    """A wall along n split into rows of facets (a subdivided cylinder): inside a row the lower cut
    and the row's edges are 1.5 times the layer's own cut, and lie on it: they are left to it (the
    outline is the section alone, as trimesh cuts it), and the band is still F ⊕ wall."""
    cyl = trimesh.creation.cylinder(radius=5.0, height=10.0, sections=64)
    cyl.apply_translation([0, 0, 5.0])
    cyl = cyl.subdivide().subdivide()
    part = part_of(cyl)
    layers = flat_layers(10.0, 0.1)
    assert_matches_oracle(part, layers, [5, 27])
    for i in (5, 27):
        section = trimesh.intersections.mesh_plane(cyl, [0, 0, 1], layers[i].origin)
        assert len(slab.outline(part, layers, i).segments) == len(section)


def test_a_tube_and_a_sphere_on_tilted_planes():
    tube = trimesh.creation.annulus(r_min=3, r_max=5, height=6, sections=48)
    tube.apply_translation([0, 0, 3])
    tilted = [layer([0, 0, 0.3 + 0.25 * j], [math.sin(0.15), 0, math.cos(0.15)]) for j in range(18)]
    assert_matches_oracle(part_of(tube), tilted, [1, 6, 12])
    ball = trimesh.creation.icosphere(subdivisions=3, radius=5)
    ball.apply_translation([0, 0, 5])
    assert_matches_oracle(part_of(ball), flat_layers(10.0, 0.3), [0, 4, 15, 30])


def test_a_ceiling_inside_the_slab_is_filled_and_a_fold_is_kept():
    """A closed part whose inner ceiling lies between two planes (a box with a box-shaped void):
    the band covers the ceiling's whole underside, not only its rim."""
    outer = trimesh.creation.box(extents=(12, 12, 6))
    outer.apply_translation([0, 0, 3])
    inner = trimesh.creation.box(extents=(6, 6, 2.1))
    inner.apply_translation([0, 0, 3])
    inner.invert()
    part = part_of(trimesh.util.concatenate([outer, inner]))
    layers = flat_layers(6.0, 0.25)
    ceiling = next(i for i, L in enumerate(layers) if L.origin[2] - 0.25 < 4.05 < L.origin[2])
    assert_matches_oracle(part, layers, [ceiling - 2, ceiling, ceiling + 1])
    band = slab.band(slab.outline(part, layers, ceiling), WALL)
    assert band.contains(shapely.Point(0, 0))                        # the ceiling's middle


def test_virtual_caps_are_not_surface():
    """An open cup (capped virtually): the cap faces leave the band, the rim is its edge."""
    cup = trimesh.creation.cylinder(radius=4, height=5, sections=40)
    cup.apply_translation([0, 0, 2.5])
    top = cup.face_normals[:, 2] > 0.99
    part = part_of(cup, virtual=top)
    layers = flat_layers(5.0, 0.25)
    assert_matches_oracle(part, layers, [len(layers) - 1, 8])
    rim = slab.band(slab.outline(part, layers, len(layers) - 1), WALL)
    assert not rim.contains(shapely.Point(0, 0))


@pytest.mark.parametrize("seed", [0, 1])
def test_a_bumpy_wall_with_folds(seed):
    """A surface that folds inside the slab (random radial bumps on a cylinder, seen along a
    tilted normal): the folds' edges are outline."""
    rng = np.random.default_rng(seed)
    cyl = trimesh.creation.cylinder(radius=5, height=4, sections=36)
    cyl = cyl.subdivide().subdivide()
    v = cyl.vertices.copy()
    side = np.abs(v[:, 2]) < 1.999
    bump = 1 + 0.06 * rng.standard_normal(len(v))
    v[side, :2] *= bump[side, None]                 # radial bumps: the wall folds seen along n
    v[:, 2] += 2.0
    part = Part(v, np.asarray(cyl.faces), np.zeros(len(cyl.faces), bool))
    tilted = [layer([0, 0, 0.2 + 0.2 * j], [0.1, 0.05, 1.0]) for j in range(19)]
    assert_matches_oracle(part, tilted, [2, 9, 17])


def test_union_keeps_every_polygon_where_geos_drops_one():
    """libgeos/geos#965 in GEOS 3.13.1: the unary union of these four valid polygons (projected
    pieces of a sphere's slab) loses the first; planner.unite.union_all does not."""
    wkt = ["POLYGON ((4.9814961189592974 0.1236067977499791, 4.953740297398244 0.3090169943749476, "
           "4.9418595539210175 0.4804378672720033, 4.948060467438993 0.6060318732917024, 4.9814961189592974 0.1236067977499791))",
           "POLYGON ((4.9814961189592974 -0.1236067977499791, 4.953740297398244 -0.3090169943749476, "
           "4.953740297398244 0.3090169943749476, 4.9814961189592974 0.1236067977499791, "
           "4.9814961189592974 -0.1236067977499791))",
           "POLYGON ((-3.925527246397001 3.046392305034197, -3.919215212099857 3.0782101043684036, "
           "-3.8219585069732047 3.1711172552761893, -3.925527246397001 3.046392305034197))",
           "POLYGON ((-4.072230312409739 2.8306264712750386, -3.919215212099857 3.0782101043684036, "
           "-3.925527246397001 3.046392305034197, -4.072230312409739 2.8306264712750386))"]
    polys = [shapely.from_wkt(w) for w in wkt]
    assert all(p.is_valid for p in polys)
    total = sum(p.area for p in polys) - polys[0].intersection(polys[1]).area
    got = union_all(polys)
    assert all(got.buffer(1e-9).covers(p) for p in polys)
    assert got.area == pytest.approx(total, rel=1e-9)


def test_bands_over_a_map_equal_the_direct_bands():
    ball = trimesh.creation.icosphere(subdivisions=2, radius=3)
    ball.apply_translation([0, 0, 3])
    part = part_of(ball)
    layers = flat_layers(6.0, 0.3)
    which = list(range(len(layers)))
    got = slab.bands(part, layers, which, WALL, map_fn=map)
    for i in which:
        want = slab.band(slab.outline(part, layers, i), WALL)
        assert got[i].equals_exact(want, 0.0), i


def test_a_real_sequence_of_a_bent_column():
    """The slabs of a planned sequence (variable directions, a leaning wall): the oracle holds."""
    from meshgen import bent_column

    from planner.intake import intake_raw
    from planner.mesh_io import RawMesh
    from planner.params import PlanParams
    from planner.pipeline import _orient_and_sequence
    m = bent_column(radius=5.0, lean_deg=40.0, segments=24, straight=6.0, bend_radius=14.0, tail=6.0)
    p = PlanParams()
    it = intake_raw(RawMesh(np.asarray(m.vertices), np.asarray(m.faces), "stl"), "bent", p)
    it, _, seq = _orient_and_sequence(it, p, lambda n: 0.0, lambda *a, **k: None, lambda *a: None, {})
    n = len(seq.layers)
    assert n > 20
    assert_matches_oracle(it.part, seq.layers, [1, n // 4, n // 2, 3 * n // 4, n - 2], wall=p.l_low)
