"""Test meshes built in code: columns swept along centrelines (parallel-transport frames, so no
twist or folds), with a flat base on z = 0 and a flat cap; optionally open at the top.

All lengths in millimetres.
"""
from __future__ import annotations

import math

import numpy as np
import trimesh


def sweep(centre: np.ndarray, radius, segments: int = 48, cap_top: bool = True,
          scale_xy=None) -> trimesh.Trimesh:
    """Sweep a circle of ``radius`` (scalar or per-ring array) along ``centre`` (m, 3).

    The first ring lies in z = 0 (the centreline must start vertical), cross-sections are
    perpendicular to the tangent, frames by parallel transport.
    """
    c = np.asarray(centre, float)
    m = len(c)
    r = np.broadcast_to(np.asarray(radius, float), (m,))
    tan = np.gradient(c, axis=0, edge_order=2)
    tan /= np.linalg.norm(tan, axis=1, keepdims=True)
    tan[0] = [0.0, 0.0, 1.0]                       # the base ring lies flat on the plate
    ref = np.array([1.0, 0.0, 0.0])
    u = ref - (ref @ tan[0]) * tan[0]
    u /= np.linalg.norm(u)
    us = [u]
    for i in range(1, m):
        v = us[-1] - (us[-1] @ tan[i]) * tan[i]
        us.append(v / np.linalg.norm(v))
    us = np.array(us)
    vs = np.cross(tan, us)
    ang = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    sx = np.ones(m) if scale_xy is None else np.asarray(scale_xy, float)
    ring = (c[:, None, :] + r[:, None, None] * (np.cos(ang)[None, :, None] * us[:, None, :] * sx[:, None, None]
                                                 + np.sin(ang)[None, :, None] * vs[:, None, :]))
    verts = ring.reshape(-1, 3)
    faces = []
    for i in range(m - 1):
        a = i * segments + np.arange(segments)
        b = i * segments + (np.arange(segments) + 1) % segments
        faces.append(np.stack([a, b, b + segments], 1))
        faces.append(np.stack([a, b + segments, a + segments], 1))
    faces = [np.vstack(faces)]
    bottom = len(verts)
    verts = np.vstack([verts, c[0], c[-1]])
    k = np.arange(segments)
    faces.append(np.stack([np.full(segments, bottom), (k + 1) % segments, k], 1))
    if cap_top:
        top0 = (m - 1) * segments
        faces.append(np.stack([np.full(segments, bottom + 1), top0 + k, top0 + (k + 1) % segments], 1))
    mesh = trimesh.Trimesh(verts, np.vstack(faces), process=True)
    if mesh.volume < 0:
        mesh.invert()
    return mesh


def bent_centreline(straight: float = 20.0, bend_radius: float = 30.0, lean_deg: float = 60.0,
                    tail: float = 15.0, step: float = 0.5) -> np.ndarray:
    """Vertical for ``straight`` mm, then an arc turning to ``lean_deg`` from vertical, then straight."""
    z1 = np.arange(0.0, straight, step)
    pts = [np.column_stack([np.zeros_like(z1), np.zeros_like(z1), z1])]
    lean = np.radians(lean_deg)
    th = np.arange(0.0, lean, step / bend_radius)
    pts.append(np.column_stack([bend_radius * (1 - np.cos(th)), np.zeros_like(th), straight + bend_radius * np.sin(th)]))
    e = np.array([bend_radius * (1 - np.cos(lean)), 0.0, straight + bend_radius * np.sin(lean)])
    d = np.array([np.sin(lean), 0.0, np.cos(lean)])
    s = np.arange(0.0, tail + 1e-9, step)
    pts.append(e + s[:, None] * d)
    return np.vstack(pts)


def straight_centreline(height: float, step: float = 0.5, tilt_deg: float = 0.0) -> np.ndarray:
    z = np.arange(0.0, height + 1e-9, step)
    t = np.radians(tilt_deg)
    return np.column_stack([z * np.tan(t), np.zeros_like(z), z])


def bent_column(radius: float = 6.0, lean_deg: float = 50.0, segments: int = 40, **kw) -> trimesh.Trimesh:
    return sweep(bent_centreline(lean_deg=lean_deg, **kw), radius, segments)


def tapered_column(height: float = 25.0, r0: float = 8.0, r1: float = 4.0, segments: int = 48) -> trimesh.Trimesh:
    c = straight_centreline(height)
    return sweep(c, np.linspace(r0, r1, len(c)), segments)


def leaning_from_base(height: float = 20.0, tilt_deg: float = 60.0, radius: float = 5.0) -> trimesh.Trimesh:
    """A straight prism leaning ``tilt_deg`` from a horizontal base: overhangs at layer one."""
    z = np.arange(0.0, height + 1e-9, 0.5)
    t = np.radians(tilt_deg)
    ang = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    base = np.column_stack([radius * np.cos(ang), radius * np.sin(ang), np.zeros_like(ang)])
    rings = np.array([base + np.array([zz * np.tan(t), 0, zz]) for zz in z])
    verts = rings.reshape(-1, 3)
    n = len(ang)
    faces = []
    for i in range(len(z) - 1):
        a = i * n + np.arange(n)
        b = i * n + (np.arange(n) + 1) % n
        faces += [np.stack([a, b, b + n], 1), np.stack([a, b + n, a + n], 1)]
    c0, c1 = len(verts), len(verts) + 1
    verts = np.vstack([verts, rings[0].mean(0), rings[-1].mean(0)])
    k = np.arange(n)
    top0 = (len(z) - 1) * n
    faces += [np.stack([np.full(n, c0), (k + 1) % n, k], 1), np.stack([np.full(n, c1), top0 + k, top0 + (k + 1) % n], 1)]
    m = trimesh.Trimesh(verts, np.vstack(faces), process=True)
    if m.volume < 0:
        m.invert()
    return m


def _manifold_to_trimesh(m) -> trimesh.Trimesh:
    mesh = m.to_mesh()
    return trimesh.Trimesh(np.asarray(mesh.vert_properties)[:, :3], np.asarray(mesh.tri_verts), process=True)


def y_shape(lean_deg: float = 30.0, trunk_r: float = 5.0, branch_r: float = 4.0) -> trimesh.Trimesh:
    """A trunk (r 5, 20 mm) with two branches (r 4, 22 mm) leaning ±lean_deg from its top (manifold3d union)."""
    import manifold3d as mf
    trunk = mf.Manifold.cylinder(20.0, trunk_r, trunk_r, 48)
    top = [0.0, 0.0, 19.0]
    b1 = mf.Manifold.cylinder(22.0, branch_r, branch_r, 48).rotate([0, lean_deg, 0]).translate(top)
    b2 = mf.Manifold.cylinder(22.0, branch_r, branch_r, 48).rotate([0, -lean_deg, 0]).translate(top)
    return _manifold_to_trimesh(trunk + b1 + b2)


def fin_block() -> trimesh.Trimesh:
    """A 20 mm cube with a horizontal 1 mm fin sticking 30 mm out of one side at mid height: on its
    own base (the largest flat face, tied with the others, closest to the file's down) the fin is
    a 30 × 10 mm overhang; resting on the opposite side of the cube the fin points up."""
    import manifold3d as mf
    block = mf.Manifold.cube([20.0, 20.0, 20.0])
    fin = mf.Manifold.cube([31.0, 10.0, 1.0]).translate([19.0, 5.0, 9.5])
    return _manifold_to_trimesh(block + fin)


def ledge_column(step: float = 0.02, slivers: bool = True, radius: float = 8.0) -> trimesh.Trimesh:
    """A column (r 8, 20 mm) whose wall steps out by ``step`` at z = 10 over 2 µm (a downward
    ledge ``step`` wide), and, with ``slivers``, a few wall vertices at z = 5 pushed 0.02 mm out
    (sliver facets facing down, as a decimated or scanned mesh has)."""
    zs = list(np.arange(0.0, 10.0 + 1e-9, 1.0)) + [10.002] + list(np.arange(11.0, 20.0 + 1e-9, 1.0))
    rs = [radius] * 11 + [radius + step] * 11
    c = np.column_stack([np.zeros(len(zs)), np.zeros(len(zs)), zs])
    m = sweep(c, np.array(rs), 64)
    if slivers:
        v = m.vertices.copy()
        ring = np.flatnonzero(np.isclose(v[:, 2], 5.0))
        for k in ring[::16]:
            rr = np.hypot(v[k, 0], v[k, 1])
            v[k, :2] *= (rr + 0.02) / rr
        m.vertices = v
    return m


def spool(flange_r: float = 8.0, core_r: float = 3.5, flange_h: float = 2.0, core_h: float = 6.0,
          segments: int = 40) -> trimesh.Trimesh:
    """A spool: two flanges (r 8, 2 mm) joined by a core (r 3.5, 6 mm). Standing on a flange, the
    upper flange's underside is a flat ceiling; lying on its side, the core spans a gap under it:
    no orientation and no build direction prints it without support (spec §2c)."""
    import manifold3d as mf
    lower = mf.Manifold.cylinder(flange_h, flange_r, flange_r, segments)
    core = mf.Manifold.cylinder(core_h + 0.2, core_r, core_r, segments).translate([0.0, 0.0, flange_h - 0.1])
    upper = mf.Manifold.cylinder(flange_h, flange_r, flange_r, segments).translate([0.0, 0.0, flange_h + core_h])
    return _manifold_to_trimesh(lower + core + upper)


def tee(post_r: float = 3.0, post_h: float = 15.0, bar: tuple = (30.0, 6.0, 4.0)) -> trimesh.Trimesh:
    """A T: a round post (r 3, 15 mm) carrying a bar (30 × 6 × 4 mm) centred on its top; the bar's
    underside either side of the post is a flat ceiling 13.5 mm long."""
    import manifold3d as mf
    post = mf.Manifold.cylinder(post_h + 0.5, post_r, post_r, 32)
    b = mf.Manifold.cube(list(bar)).translate([-bar[0] / 2, -bar[1] / 2, post_h])
    return _manifold_to_trimesh(post + b)


def mushroom(stem_r: float = 2.5, stem_h: float = 12.0, cap_r: float = 6.0, offset: float = 3.5,
             flare_deg: float = 35.0) -> trimesh.Trimesh:
    """A mushroom whose cap leans to one side: a thin stem (r 2.5, 12 mm), then a cap (r 6, 3 mm,
    centred 3.5 mm off the stem's axis towards +x) carried by a flare whose underside rises at
    ``flare_deg`` above the horizontal (beyond α = 45° from the vertical) on the +x side and is
    flush with the stem on the other. It prints support-free only if the layers tilt towards +x
    early enough, while still in the stem."""
    import manifold3d as mf
    stem = mf.Manifold.cylinder(stem_h + 0.2, stem_r, stem_r, 48)
    reach = offset + cap_r - stem_r
    rise = reach * math.tan(math.radians(flare_deg))
    ring = lambda r, x, z: mf.Manifold.cylinder(0.01, r, r, 48).translate([x, 0.0, z])
    flare = mf.Manifold.batch_hull([ring(stem_r, 0.0, stem_h), ring(cap_r, offset, stem_h + rise)])
    cap = mf.Manifold.cylinder(3.0, cap_r, cap_r, 48).translate([offset, 0.0, stem_h + rise])
    return _manifold_to_trimesh(stem + flare + cap)


def egg(rx: float = 10.0, rz: float = 14.0, flat: float = 2.0, rings: int = 48) -> trimesh.Trimesh:
    """An egg (ellipsoid 20 × 20 × 28 mm) standing on a small flat base: its bottom cut off by
    ``flat`` mm leaves a disc (r ≈ 5.2 mm) to stand on, and the band just above it faces down
    beyond any α. Rings of vertices lie at fixed heights (as a CAD export tessellates a solid of
    revolution), the first one on the plate."""
    zc = rz - flat
    z = np.linspace(0.0, 2 * rz - flat - 0.05, rings)
    r = rx * np.sqrt(np.clip(1.0 - ((z - zc) / rz) ** 2, 0.0, None))
    return sweep(np.column_stack([np.zeros(rings), np.zeros(rings), z]), r, 64)
