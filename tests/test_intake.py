"""Intake: formats, units, orientation, repairs and the typed rejections."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
import trimesh

from planner import errors
from planner.intake import intake_bytes, intake_file
from planner.params import PlanParams
from planner.skeleton import extract_skeleton
from tests.conftest import shared_mesh
from tests.meshgen import tapered_column


def _stl(mesh: trimesh.Trimesh) -> bytes:
    return mesh.export(file_type="stl")


@pytest.mark.parametrize("fmt", ["stl", "obj", "ply", "off", "3mf"])
def test_every_format_reads_the_same_part(fmt):
    m = trimesh.creation.box((10, 20, 30))
    data = m.export(file_type=fmt)
    if isinstance(data, str):
        data = data.encode()
    it = intake_bytes(data, f"box.{fmt}")
    assert it.report["volume"] == pytest.approx(6000.0, rel=1e-6)
    assert it.part.bounds[0, 2] == pytest.approx(0.0, abs=1e-9)


def test_ascii_stl():
    m = trimesh.creation.box((10, 10, 10))
    data = trimesh.exchange.stl.export_stl_ascii(m).encode()
    assert intake_bytes(data, "a.stl").report["volume"] == pytest.approx(1000.0)


def test_units_scale_and_warn():
    m = trimesh.creation.box((1, 2, 3))                    # 1 x 2 x 3 "mm": suspicious
    it = intake_bytes(_stl(m), "small.stl")
    assert any("units" in w for w in it.warnings)
    it = intake_bytes(_stl(m), "small.stl", PlanParams(units="cm"))
    assert it.report["volume"] == pytest.approx(6000.0)
    assert it.warnings == []


def test_default_orientation_puts_the_largest_flat_face_down():
    m = tapered_column()                                     # base r=8, cap r=4
    rot = trimesh.transformations.rotation_matrix(np.radians(120), [1, 0, 0])
    m2 = m.copy()
    m2.apply_transform(rot)
    it = intake_bytes(_stl(m2), "c.stl")
    assert it.part.bounds[1, 2] == pytest.approx(25.0, abs=1e-4)      # standing on its wide base again
    low = it.part.vertices[it.part.vertices[:, 2] < 1e-6]
    assert np.ptp(low[:, 0]) == pytest.approx(16.0, abs=0.1)
    # the transform maps the file's coordinates to the plate frame
    v = trimesh.transform_points(m2.vertices, it.transform)
    assert v[:, 2].min() == pytest.approx(0.0, abs=1e-4)


def test_explicit_rotation():
    m = trimesh.creation.box((10, 20, 30))
    it = intake_bytes(_stl(m), "b.stl", PlanParams(rotation=[90, 0, 0]))
    assert it.report["extents"] == pytest.approx([10, 30, 20], abs=1e-9)
    with pytest.raises(errors.PlanError):
        intake_bytes(_stl(m), "b.stl", PlanParams(rotation=[1, 0, 0, 0, 1, 0, 0, 0, -1]))


def test_rejects_empty_and_random_bytes_and_nan_and_flat():
    with pytest.raises(errors.EmptyMesh):
        intake_bytes(b"", "empty.stl")
    rng = np.random.default_rng(1)
    with pytest.raises(errors.UnreadableMesh) as e:
        intake_bytes(rng.bytes(5000), "junk.stl")
    assert "STL" in e.value.message
    with pytest.raises(errors.UnreadableMesh):
        intake_bytes(rng.bytes(5000), "junk.obj") if False else intake_bytes(b"PK\x03\x04garbage", "x.3mf")
    m = trimesh.creation.box((10, 10, 10))
    v = m.vertices.copy()
    v[3] = np.nan
    bad = trimesh.Trimesh(v, m.faces, process=False)
    with pytest.raises(errors.NonFiniteMesh):
        intake_bytes(bad.export(file_type="obj").encode(), "nan.obj")
    flat = trimesh.Trimesh([[0, 0, 0], [10, 0, 0], [0, 10, 0], [10, 10, 0]], [[0, 1, 2], [1, 3, 2], [0, 2, 1], [1, 2, 3]],
                           process=False)
    with pytest.raises((errors.ZeroVolumeMesh, errors.MeshError)):
        intake_bytes(_stl(flat), "flat.stl")


def test_limits():
    m = trimesh.creation.box((10, 10, 10))
    with pytest.raises(errors.TooManyFaces):
        intake_bytes(_stl(m), "b.stl", PlanParams(max_faces=6))
    with pytest.raises(errors.TooLarge) as e:
        intake_bytes(_stl(m), "b.stl", PlanParams(units="m"))
    assert "build volume" in e.value.message


def test_repairs_are_reported():
    m = trimesh.creation.box((10, 10, 10))
    f = m.faces.copy()
    f[0] = f[0][::-1]                                            # one face wound the wrong way
    f = np.vstack([f, f[1:2]])                                   # and a duplicate face
    bad = trimesh.Trimesh(m.vertices, f, process=False)
    it = intake_bytes(bad.export(file_type="obj").encode(), "b.obj")
    kinds = {r["repair"] for r in it.report["repairs"]}
    assert "removed_duplicate_faces" in kinds and "fixed_winding" in kinds
    assert it.report["volume"] == pytest.approx(1000.0)


def test_shared_rejections_and_genus_reported():
    # genus > 0 is no reason to refuse (spec §2): intake reports it
    it = intake_file(str(shared_mesh("public/torus.STL")), PlanParams(units="inch"))
    assert it.report["genus"] == 1 and it.part.meta["genus"] == 1
    assert intake_file(str(shared_mesh("public/featuretype.STL"))).report["genus"] > 0
    with pytest.raises(errors.SeveralBodies) as e:
        intake_file(str(shared_mesh("public/teapot.stl")))
    assert "4 separate bodies" in e.value.message
    # every body is named with its size
    assert len(e.value.details["body_list"]) == 4 and all(b["volume_mm3"] > 0 for b in e.value.details["body_list"])
    assert "mm³" in e.value.message


def test_multi_branch_is_guided_by_volume_fraction():
    it = intake_file(str(shared_mesh("peer/branches_70_closed_low_res.stl")))
    sk = extract_skeleton(it.part)
    assert sk.guide == "volume" and sk.info["branches"] > 1
    assert f"{sk.info['branches']} branches" in sk.info["guide_reason"]


def test_genus_part_gets_volume_guide():
    ring = trimesh.creation.annulus(r_min=6.0, r_max=10.0, height=12.0, sections=48)
    it = intake_bytes(_stl(ring), "ring.stl")
    assert it.report["genus"] == 1
    sk = extract_skeleton(it.part)
    assert sk.guide == "volume" and "genus 1" in sk.info["guide_reason"]


def test_debris_bodies_dropped_with_a_warning_real_bodies_refused():
    col = trimesh.creation.cylinder(radius=8.0, height=30.0, sections=48)
    sliver = trimesh.Trimesh([[40, 0, 0], [41, 0, 0], [40, 1, 0], [40.5, 0.5, 0.01]], [[0, 1, 2], [0, 2, 1]],
                             process=False)                        # an open 2-face sliver: no volume
    crumb = trimesh.creation.box((0.3, 0.3, 0.3))                  # 0.027 mm³ of 6 000: debris
    crumb.apply_translation([-30, 0, 0])
    it = intake_bytes(_stl(trimesh.util.concatenate([col, sliver, crumb])), "c.stl")
    assert it.report["volume"] == pytest.approx(col.volume, rel=1e-6)
    rep = [r for r in it.report["repairs"] if r["repair"] == "dropped_debris"][0]
    assert rep["count"] == 2 and len(rep["bodies"]) == 2
    assert any("debris" in w for w in it.warnings)
    second = trimesh.creation.box((5, 5, 5))
    second.apply_translation([30, 0, 0])
    with pytest.raises(errors.SeveralBodies) as e:
        intake_bytes(_stl(trimesh.util.concatenate([col, second])), "two.stl")
    assert e.value.details["bodies"] == 2 and "125 mm³" in e.value.message


@pytest.mark.parametrize("content,name,code", [
    (b"", "empty.stl", "mesh_empty"),
    (os.urandom(3000), "random.stl", "mesh_unreadable"),
    (b"solid x\nfacet normal 0 0 1\nouter loop\nvertex nan 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
     b"endsolid x\n", "nan.stl", None),
])
def test_cli_bad_input_has_no_traceback(tmp_path, content, name, code):
    p = tmp_path / name
    p.write_bytes(content)
    r = subprocess.run([sys.executable, "-m", "service.cli", "plan", str(p), "--out", str(tmp_path / "o")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    assert "error [" in r.stderr
    if code:
        assert code in r.stderr


@pytest.mark.parametrize("name,code,words", [
    ("public/teapot.stl", "mesh_several_bodies", "bodies"),
])
def test_cli_shared_rejections_have_no_traceback(tmp_path, name, code, words):
    r = subprocess.run([sys.executable, "-m", "service.cli", "plan", str(shared_mesh(name)), "--out",
                        str(tmp_path / "o"), "-q"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and code in r.stderr and words in r.stderr and "Traceback" not in r.stderr


def test_cli_bad_parameter(tmp_path):
    r = subprocess.run([sys.executable, "-m", "service.cli", "plan", "x.stl", "--out", str(tmp_path),
                        "--param", "layer_thickness_max=0.5"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "layer_thickness_max" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.parametrize("open_top", [False, True])
def test_inward_normals_are_refused_not_flipped(tmp_path, open_top):
    """The spec's checker reads a file's normals as given: a flipped plan would fail it, so a
    mesh (closed, or open like a vase) whose normals point into the part is refused, saying how
    to fix the file (issue 14: the planner and the checker agree on every plan)."""
    m = trimesh.creation.cylinder(radius=8.0, height=20.0, sections=48)
    if open_top:
        top = m.face_normals[:, 2] > 0.99
        m.update_faces(~top)
        m.remove_unreferenced_vertices()
    m.invert()
    p = tmp_path / "inv.stl"
    m.export(p)
    with pytest.raises(errors.InwardNormals) as exc:
        intake_file(str(p), PlanParams())
    assert exc.value.code == "mesh_normals_inward" and exc.value.user_error
    assert "outward normals" in exc.value.message
    assert ("open surface" in exc.value.message) == open_top
    m.invert()                                              # the same file with outward normals plans
    m.export(p)
    assert intake_file(str(p), PlanParams()).part.volume > 0


def test_identical_copies_of_one_body_are_refused_not_merged(tmp_path):
    """Issue 17 item 9: 2,000 identical bodies were merged into one part by the duplicate-face
    repair. A file whose faces (nearly) all repeat holds copies: refused as several bodies,
    while a few repeated faces are still repaired."""
    box = trimesh.creation.box((10, 10, 10))
    copies = trimesh.util.concatenate([box] * 50)
    p = tmp_path / "copies.stl"
    copies.export(p)
    with pytest.raises(errors.SeveralBodies, match="50 identical copies"):
        intake_file(str(p), PlanParams())
    # one repeated face: a repair, reported
    v, f = box.vertices, np.vstack([box.faces, box.faces[:1]])
    q = tmp_path / "one_dup.stl"
    trimesh.Trimesh(v, f, process=False).export(q)
    it = intake_file(str(q), PlanParams())
    assert any(r["repair"] == "removed_duplicate_faces" for r in it.report["repairs"])


def _trimesh_poses(mesh: trimesh.Trimesh) -> dict[tuple, float]:
    """The oracle: trimesh's own stable poses (topple graph) and the area each rests on."""
    v, f = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    poses, _ = trimesh.poses.compute_stable_poses(mesh, n_samples=1, sigma=0.0)
    out = {}
    for T in poses:
        r = np.asarray(T)[:3, :3]
        z = v @ r[2]
        low = np.abs(z - z.min()) <= 1e-6 * max(float(np.ptp(z)), 1e-9) + 1e-9
        out[tuple(np.round(-r[2], 3) + 0.0)] = float(mesh.area_faces[low[f].all(axis=1)].sum())
    return out


@pytest.mark.parametrize("make", [
    lambda: trimesh.creation.box([30, 20, 10]),
    lambda: trimesh.creation.cylinder(radius=8, height=30, sections=24),
    lambda: trimesh.creation.icosphere(subdivisions=2, radius=10),
    lambda: trimesh.boolean.union(
        [trimesh.creation.box([40, 10, 10]),
         trimesh.creation.box([10, 10, 30], transform=trimesh.transformations.translation_matrix([15, 0, 10]))],
        engine="manifold"),
    lambda: tapered_column(),
], ids=["box", "cylinder", "sphere", "L_block", "tapered"])
def test_stable_rests_agree_with_trimeshs_topple_graph(make):
    from planner.poses import stable_rests
    mesh = make()
    ours = stable_rests(np.asarray(mesh.vertices), np.asarray(mesh.faces), np.ones(len(mesh.faces), bool))
    theirs = _trimesh_poses(mesh)
    got = {tuple(np.round(-r[2], 3) + 0.0): a for a, r in ours}
    assert got.keys() == theirs.keys()
    assert all(abs(got[k] - theirs[k]) <= 1e-6 * max(1.0, theirs[k]) for k in got)
    assert [a for a, _ in ours] == sorted((a for a, _ in ours), reverse=True)
    for _, r in ours:
        assert np.allclose(r @ r.T, np.eye(3)) and np.linalg.det(r) > 0


def test_auto_orientation_of_a_fine_round_part_does_not_walk_trimeshs_topple_graph(monkeypatch):
    """An 82k-face sphere has thousands of resting triangles; trimesh's compute_stable_poses
    copied the hull once per pose (more than ten minutes of upload check). The intake no
    longer calls it."""
    def refuse(*a, **k):
        raise AssertionError("compute_stable_poses called")
    monkeypatch.setattr(trimesh.poses, "compute_stable_poses", refuse)
    m = trimesh.creation.icosphere(subdivisions=6, radius=20)
    m.apply_translation([30, 30, 20])
    it = intake_bytes(_stl(m), "sphere.stl", PlanParams())
    assert it.report["faces"] == 81920
    assert len(it.candidates) >= 2


@pytest.mark.parametrize("seed", range(3))
def test_orientation_screen_equals_the_screen_of_the_rotated_part(seed):
    """The screen turns the file-frame normals instead of rebuilding the part per candidate: it
    must find what a rotated copy of the part, its own normals and corners, shows (recomputed
    here from the rotated corners, independently of the planner's Part)."""
    from scipy.spatial.transform import Rotation

    from planner.intake import _screen
    from planner.part import Part
    rng = np.random.default_rng(seed)
    mesh = trimesh.creation.icosphere(subdivisions=3, radius=10.0)
    mesh.vertices *= [3.0, 1.0, 0.5]                 # an ellipsoid: the underside's area depends on the direction
    mesh.vertices += rng.normal(scale=0.002, size=mesh.vertices.shape)
    v, f = np.asarray(mesh.vertices, float), np.asarray(mesh.faces, np.int64)
    p = PlanParams()
    rot = Rotation.random(random_state=seed).as_matrix()
    got = _screen(Part(vertices=v, faces=f, virtual=np.zeros(len(f), bool)), rot, p)
    vr = v @ rot.T
    vr[:, 2] -= vr[:, 2].min()
    tri = vr[f]
    cr = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    nz = cr[:, 2] / np.linalg.norm(cr, axis=1)
    bad = (nz < -np.sin(np.radians(p.overhang_angle)) - 1e-6) & (tri[:, :, 2].max(axis=1) > p.plate_contact)
    area = 0.5 * np.linalg.norm(cr, axis=1)
    assert bad.any()
    # the ellipsoid's underside off the plate is one wide patch: all of it counts (rounded to 1e-6 mm²)
    assert got["patches"] == 1
    assert abs(got["area_mm2"] - area[bad].sum()) <= 1e-6
