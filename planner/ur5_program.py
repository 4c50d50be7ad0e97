"""The UR5 program artefact (schema ``hollowprint.ur5_program/1``) and its preflight.

Every toolpath move ends at a waypoint. For waypoint i the *contact frame* C_i in the plate
frame has its origin at the tool tip, its z axis along the material flow (−n) and its x
axis the plate's x axis projected perpendicular to z (the plate's y axis where x is nearly
parallel to n). With the calibration of :class:`planner.machine_config.Ur5Calibration`:

- ``nozzle_on_robot``: TCP_i = T_base←plate · C_i, flange_i = TCP_i · T_tool⁻¹;
- ``part_on_robot``:  plate_i = T_base←nozzle · C_i⁻¹ (the part brought to the fixed nozzle),
  TCP_i = plate_i, flange_i = plate_i · T_tool⁻¹.

The preflight fails the plan (:class:`PreflightFailed`, naming the layer and the reason) when
a waypoint cannot be reached by the UR5 inside its joint limits and clear of singularities
(:func:`planner.ur5.preflight`), when a commanded speed exceeds the cell's limit, or when the
nozzle model (cone + cylinder, :class:`planner.machine_config.NozzleModel`) would touch the
plate or the part printed so far (see :func:`collision_check`).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from . import ur5
from .arm import Cell, Printed
from .arm_path import plan_joint_path
from .artefacts import atomic_file, write_npz
from .errors import PlanError
from .frames import plane_frame
from .machine_config import MachineConfig, NozzleModel, Ur5Calibration
from .part import Part
from .sequence import Layer
from .toolpath_model import DEPOSITS, Move, Toolpath, deposits

SCHEMA_UR5 = "hollowprint.ur5_program/1"
JSON_MAX_WAYPOINTS = 100_000
#: samples closer than this (mm) above the current plane count as the layer itself
COLLISION_TOL = 1e-3
#: the nozzle may come this close (mm) to the plate
PLATE_TOL = 1e-6
#: entries of the (samples × layers) height table computed at once by :func:`collision_check`
#: (1M float64 = 8 MB and its comparisons; 256 layers at a time of 200k samples took 400 MB)
COLLISION_BLOCK = 1_000_000


class PreflightFailed(PlanError):
    """The machine program cannot be executed safely as planned (reach, singularity, limits,
    speed or collision): the calibration or the plan must change."""

    code = "preflight_failed"


@dataclass
class Ur5Program:
    tcp: np.ndarray          # (m, 6) TCP poses [x, y, z (mm), rx, ry, rz (rad)] in the base frame
    q: np.ndarray            # (m, 6) joint values, rad
    toolpath: Toolpath
    calibration: Ur5Calibration
    checks: dict
    #: spec §2b: the segment of each layer (index = layer), None for a one-segment plan
    layer_segments: list[int] | None = None
    #: layers of the plan, with those that print nothing (a pointed top's last layers have no
    #: waypoints: the program's last layer index is not the plan's)
    layer_count: int | None = None


def contact_frames(tp: Toolpath) -> np.ndarray:
    """(m, 4, 4) contact frames C_i in the plate frame (see the module docstring)."""
    z = -tp.axis
    ref = np.tile([1.0, 0.0, 0.0], (len(tp), 1))
    near = np.abs(z[:, 0]) > 0.9
    ref[near] = [0.0, 1.0, 0.0]
    x = ref - np.einsum("ij,ij->i", ref, z)[:, None] * z
    x /= np.linalg.norm(x, axis=1)[:, None]
    y = np.cross(z, x)
    C = np.zeros((len(tp), 4, 4))
    C[:, :3, 0], C[:, :3, 1], C[:, :3, 2], C[:, :3, 3] = x, y, z, tp.pos
    C[:, 3, 3] = 1.0
    return C


def _inv(T: np.ndarray) -> np.ndarray:
    R = T[..., :3, :3]
    out = np.zeros_like(T)
    Rt = np.swapaxes(R, -1, -2)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, T[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def waypoint_poses(tp: Toolpath, cal: Ur5Calibration) -> tuple[np.ndarray, np.ndarray]:
    """(TCP, flange) poses (m, 4, 4) in the robot base frame, mm."""
    C = contact_frames(tp)
    T_tool = ur5.pose_to_matrix(np.asarray(cal.tool_offset, float))
    if cal.mount == "nozzle_on_robot":
        tcp = ur5.pose_to_matrix(np.asarray(cal.plate_pose, float)) @ C
    else:
        tcp = ur5.pose_to_matrix(np.asarray(cal.nozzle_pose, float)) @ _inv(C)
    return tcp, ur5.flange_from_tcp(tcp, T_tool)


def collision_check(tp: Toolpath, layers: list[Layer], part: Part, nozzle: NozzleModel,
                    max_samples: int = 200_000, segments: list | None = None) -> dict:
    """Nozzle model against the plate and the part printed so far, at every print waypoint.

    The printed part at layer i is sampled by the mesh's vertices and face centroids and by
    the section vertices of the earlier layers (the tops of what is printed); a sample is
    printed by layer i when it lies below one of the planes 0..i. A sample at height h above
    plane i (along n_i, h > 0) collides with the nozzle at waypoint w of that layer when its
    distance from w across n_i is below h·tan β (cone, h ≤ cone height) or the cylinder
    radius (above the cone, within the cylinder height). The plate (z = 0) collides when
    the lowest rim of the cone or the cylinder at a waypoint dips below it.
    With ``segments`` (spec §2b: a list of ``(mesh, layer_indices)``, each segment's closed
    sub-mesh in the plate frame and the indices of its layers in print order), a segment's
    samples are printed by its own planes only, so that every segment printed before (or, where
    segments interleave, printed so far) is part of the printed part.
    Returns {"ok", "first": {layer, waypoint, what, distance} or None, ...}.
    """
    tanb = math.tan(math.radians(nozzle.cone_half_angle))
    Hc, R, Hz = nozzle.cone_height, nozzle.cylinder_radius, nozzle.cylinder_height
    pr = np.flatnonzero(deposits(tp.kind))
    res = {"ok": True, "first": None, "samples": 0, "model": nozzle.model_dump()}
    if len(pr) == 0:
        return res
    # plate: lowest point of the cone rim and of the cylinder's bottom and top rims
    n = tp.axis[pr]
    sin_t = np.sqrt(np.clip(1.0 - n[:, 2] ** 2, 0.0, 1.0))
    low = tp.pos[pr, 2] + np.minimum.reduce([Hc * n[:, 2] - Hc * tanb * sin_t,
                                             Hc * n[:, 2] - R * sin_t,
                                             (Hc + Hz) * n[:, 2] - R * sin_t])
    if np.any(low < -PLATE_TOL):
        j = int(np.argmax(low < -PLATE_TOL))
        res.update(ok=False, first={"layer": int(tp.layer[pr[j]]), "waypoint": int(pr[j]), "what": "plate",
                                    "distance": float(low[j])})
        return res
    # samples of the part, each with the layer range whose planes print it
    groups = []
    if segments:
        for mesh, idx in segments:
            pts = [np.asarray(mesh.vertices, float), np.asarray(mesh.triangles_center, float)]
            pts += [p["outer"] for i in idx for p in layers[i].region_3d()]
            groups.append((np.vstack(pts), np.asarray(idx, np.int64)))
    else:
        real = part.real_faces
        pts = [part.vertices, part.centroids[real]] + [p["outer"] for L in layers for p in L.region_3d()]
        groups.append((np.vstack(pts), np.arange(len(layers))))
    total = sum(len(g[0]) for g in groups)
    if total > max_samples:
        groups = [(g[np.linspace(0, len(g) - 1, max(1, len(g) * max_samples // total)).astype(int)], idx)
                  for g, idx in groups]
    S = np.vstack([g[0] for g in groups])
    group = np.concatenate([np.full(len(g[0]), k, np.int64) for k, g in enumerate(groups)])
    res["samples"] = int(len(S))
    O = np.array([L.origin for L in layers])
    N = np.array([L.normal for L in layers])
    # first layer (of the sample's own range) whose plane has the sample on or below it
    first = np.full(len(S), len(layers), dtype=np.int64)
    start = 0
    for Sg, idx in groups:
        fg = np.full(len(Sg), len(layers), dtype=np.int64)
        block = max(1, min(256, COLLISION_BLOCK // max(len(Sg), 1)))   # (samples, block) temporaries stay small
        for a in range(0, len(idx), block):
            ib = idx[a:a + block]
            d = np.einsum("ij,kj->ik", Sg, N[ib]) - np.einsum("kj,kj->k", O[ib], N[ib])[None]
            below = d <= COLLISION_TOL
            hit = below.any(axis=1)
            sel = hit & (fg == len(layers))
            fg[sel] = ib[np.argmax(below[sel], axis=1)]
        first[start:start + len(Sg)] = fg
        start += len(Sg)
    order = np.argsort(first, kind="stable")
    counts = np.searchsorted(first[order], np.arange(len(layers) + 1))
    # the print waypoints of each layer, grouped once (not one pass over all of them per layer)
    by_layer = pr[np.argsort(tp.layer[pr], kind="stable")]
    bounds = np.searchsorted(tp.layer[by_layer], np.arange(len(layers) + 1))
    for i, L in enumerate(layers):
        w = by_layer[bounds[i]:bounds[i + 1]]
        if len(w) == 0:
            continue
        printed = S[order[:counts[i + 1]]]
        h = (printed - L.origin) @ L.normal
        near = (h > COLLISION_TOL) & (h <= Hc + Hz)
        cand = printed[near]
        if len(cand) == 0:
            continue
        hc = (cand - L.origin) @ L.normal
        u, v = plane_frame(L.normal)
        W2 = np.column_stack([(tp.pos[w] - L.origin) @ u, (tp.pos[w] - L.origin) @ v])
        C2 = np.column_stack([(cand - L.origin) @ u, (cand - L.origin) @ v])
        dist, idx = cKDTree(W2).query(C2)
        allowed = np.where(hc <= Hc, hc * tanb, R)
        bad = dist < allowed
        if bad.any():
            j = int(np.argmax(bad))
            res.update(ok=False, first={"layer": i, "waypoint": int(w[idx[j]]), "what": "part",
                                        "distance": float(dist[j]), "height": float(hc[j]),
                                        "point": cand[j].round(3).tolist()})
            if segments:
                own = int(group[order[:counts[i + 1]]][near][j])
                res["first"].update(segment=int(L.extras.get("segment", 0)), hit_segment=own)
            return res
    return res


def nozzle_preflight(tp: Toolpath, layers: list[Layer], part: Part, nozzle: NozzleModel,
                     segments: list | None = None) -> dict:
    """:func:`collision_check`, raising :class:`PreflightFailed` with the layer, the waypoint, the
    place and (spec §2b) the earlier segment the nozzle would touch. The check is in the plate
    frame, so it holds for every machine: the UR5 program and the A/C G-code both run it."""
    col = collision_check(tp, layers, part, nozzle, segments=segments)
    if not col["ok"]:
        f = col["first"]
        what = ("the plate" if f["what"] == "plate" else
                f"the printed part at {f['point']} ({f['height']:.2f} mm above the layer, {f['distance']:.2f} mm "
                f"from the nozzle axis)")
        if f.get("hit_segment") is not None and f["hit_segment"] != f["segment"]:
            what += (f", which segment {f['hit_segment']} printed before segment {f['segment']}: this segment "
                     "order brings the nozzle into an earlier segment")
        raise PreflightFailed(f"collision at layer {f['layer']}, waypoint {f['waypoint']}: the nozzle model touches {what}",
                              layer=f["layer"], waypoint=f["waypoint"], reason=f"collision_{f['what']}",
                              **({"point": f["point"]} if "point" in f else {}),
                              **({"segment": f["segment"], "hit_segment": f["hit_segment"]}
                                 if "hit_segment" in f else {}))
    return col


def build_ur5_program(tp: Toolpath, layers: list[Layer], part: Part, cfg: MachineConfig,
                      segments: list | None = None) -> Ur5Program:
    """Waypoints, IK preflight, speed and collision checks; raises :class:`PreflightFailed`."""
    cal = cfg.ur5
    if len(tp) == 0:
        raise PreflightFailed("the toolpath is empty: nothing to program")
    tcp, flange = waypoint_poses(tp, cal)
    cell = Cell.from_calibration(cal)
    printed = Printed.from_tcp(tcp, tp.kind, tp.layer, DEPOSITS) if cal.mount == "nozzle_on_robot" else None
    tcp = ur5.matrix_to_pose(tcp)          # the program's form; the (m, 4, 4) poses are not held through the path
    path = plan_joint_path(flange, cal.q_start, cal, cell, tp.layer, printed,
                           describe=lambda i: f"waypoint {i} (layer {int(tp.layer[i])}, "
                                              f"{Move(int(tp.kind[i])).name.lower()} move)")
    if not path.ok:
        i = int(path.waypoint)
        seg = layers[int(tp.layer[i])].extras.get("segment") if segments else None
        raise PreflightFailed(f"UR5 preflight failed at layer {int(tp.layer[i])}"
                              + (f" (segment {seg})" if seg is not None else "")
                              + f", nozzle at {tp.pos[i].round(2).tolist()} mm: {path.message}",
                              layer=int(tp.layer[i]), waypoint=i, reason=path.reason, point=tp.pos[i].round(3).tolist(),
                              **({"segment": int(seg)} if seg is not None else {}),
                              **({"link": path.link, "obstacle": path.what} if path.link else {}))
    fast = np.flatnonzero(tp.feed > cal.max_tcp_speed)
    if len(fast):
        i = int(fast[0])
        raise PreflightFailed(f"UR5 preflight failed at layer {int(tp.layer[i])}: speed {tp.feed[i]:g} mm/s exceeds "
                              f"the cell's max_tcp_speed {cal.max_tcp_speed:g} mm/s", layer=int(tp.layer[i]),
                              waypoint=i, reason="speed")
    col = nozzle_preflight(tp, layers, part, cfg.nozzle, segments=segments)
    meas = path.measures
    checks = {"waypoints": len(tp), "ik_ok": True, "collision": col, "max_joint_step": float(np.nanmax(path.joint_step)),
              "min_wrist": float(np.nanmin(meas["wrist"])), "min_elbow": float(np.nanmin(meas["elbow"])),
              "min_shoulder_mm": float(np.nanmin(meas["shoulder"])), "max_speed": float(tp.feed.max()),
              "arm": path.report(tp.layer)}
    segs = [int(L.extras.get("segment", 0)) for L in layers] if segments else None
    return Ur5Program(tcp=tcp, q=path.q, toolpath=tp, calibration=cal, checks=checks,
                      layer_segments=segs, layer_count=len(layers))


#: the viewer gets every waypoint's joints up to this many waypoints (else evenly spaced ones)
VIEWER_ARM_MAX = 120_000


def viewer_arm(prog: Ur5Program):
    """The robot for ``viewer.bin`` (:class:`planner.viewer_data.ArmView`): the joints at every
    waypoint (at most VIEWER_ARM_MAX, then evenly spaced ones and each layer's first), the DH
    table, the link capsules in their DH frames, the base→plate transform, the table and the
    cell's boxes (plate frame); None for a robot that carries the part (its plate frame moves)."""
    from .viewer_data import ArmView
    cal = prog.calibration
    if cal.mount != "nozzle_on_robot" or not len(prog.q):
        return None
    layer = prog.toolpath.layer
    n = len(layer)
    sel = np.arange(n)
    if n > VIEWER_ARM_MAX:
        starts = np.flatnonzero(np.r_[True, np.diff(layer) != 0])
        sel = np.unique(np.concatenate([np.linspace(0, n - 1, VIEWER_ARM_MAX).astype(int), starts]))
    cell = Cell.from_calibration(cal)
    Pi = _inv(ur5.pose_to_matrix(np.asarray(cal.plate_pose, float)))
    dh = cell.dh
    boxes = [{"name": b.name, "center": (Pi[:3, :3] @ b.centre + Pi[:3, 3]).tolist(),
              "axes": (Pi[:3, :3] @ b.R).T.tolist(), "size": (2 * b.half).tolist()}
             for b in cell.solids if hasattr(b, "half")]
    up = Pi[:3, :3] @ np.array([0.0, 0.0, 1.0])
    table_point = Pi[:3, :3] @ np.array([0.0, 0.0, cell.table_z]) + Pi[:3, 3]
    header = {"frame": "plate", "base": Pi[:3, 3].tolist(), "to_plate": Pi.ravel().tolist(),
              "dh": {"d": (dh.d * ur5.MM_PER_M).tolist(), "a": (dh.a * ur5.MM_PER_M).tolist(),
                     "alpha": dh.alpha.tolist()},
              "links": [{"name": c.name, "radius": c.radius, "fa": c.fa, "a": list(map(float, c.a)),
                         "fb": c.fb, "b": list(map(float, c.b))} for c in cell.links],
              "table": {"point": table_point.tolist(), "normal": up.tolist()},
              "obstacles": boxes, "clearance_mm": cell.clearance}
    return ArmView(q=prog.q[sel], layer=layer[sel], waypoint=sel, header=header)


def write_ur5_program(prog: Ur5Program, out_dir: Path) -> Path:
    """``ur5_program.json`` (or ``.npz`` above JSON_MAX_WAYPOINTS), columnar like the toolpath.

    Columns: ``tcp`` [x, y, z (mm), rx, ry, rz (rad)] in the base frame, ``q`` (rad),
    ``speed`` (mm/s, tool tip relative to the part), ``e`` (mm of filament fed on the move to
    this waypoint), ``extrude_rate`` (mm/s of filament), ``kind``, ``layer``.
    """
    tp = prog.toolpath
    L = tp.segment_lengths()
    with np.errstate(divide="ignore", invalid="ignore"):
        rate = np.where((tp.e > 0) & (L > 0), tp.e * tp.feed / np.where(L > 0, L, 1.0), 0.0)
    cols = {"tcp": prog.tcp, "q": prog.q, "speed": tp.feed, "e": tp.e,
            "extrude_rate": rate, "kind": tp.kind, "layer": tp.layer}
    head = {"schema": SCHEMA_UR5, "units": {"length": "mm", "angle": "rad", "speed": "mm/s", "e": "mm of filament"},
            "frame": "robot base", "calibration": prog.calibration.model_dump(mode="json"),
            "kinds": {str(int(k)): k.name.lower() for k in Move}, "count": len(tp), "checks": prog.checks,
            "note": "UR script poses are in metres: divide tcp[:3] by 1000 for movel/servol"}
    if prog.layer_segments is not None:
        head["layer_segments"] = list(prog.layer_segments)
    if prog.layer_count is not None:
        head["layer_count"] = int(prog.layer_count)
    out_dir = Path(out_dir)
    fmt = "json" if len(tp) <= JSON_MAX_WAYPOINTS else "npz"
    path = out_dir / f"ur5_program.{fmt}"
    with atomic_file(path) as f:
        if fmt == "json":
            head["waypoints"] = {k: (np.round(v, 6).tolist() if v.dtype.kind == "f" else v.tolist())
                                 for k, v in cols.items()}
            f.write(json.dumps(head, separators=(",", ":"), allow_nan=False).encode())
        else:
            write_npz(f, header=np.array(json.dumps(head)), **cols)
    return path
