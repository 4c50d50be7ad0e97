"""Synthetic ``hollowprint.viewer/1`` files (viewer.bin) for the browser viewer's tests and bench,
written independently of ``planner/viewer_data.py`` straight from the format description, plus a
tiny static file server that mimics the app's ``/ui/static/`` prefix.

The part is a hollow cylinder whose upper layers tilt progressively (3+2-axis style): layer
planes rotate about the x axis from 0 deg to ``max_tilt`` deg, each layer is a set of
concentric print loops between the outer wall and the hollow, with an approach, travels between
loops, a retract at the end and a rotate move to the next layer. Contours: the outer circle
(kind 0, region boundary) and the hollow circle (kind 1) of every layer. The mesh is the tube
through the layer contours, closed by annular caps.

    .venv/bin/python tests/viewer_fixture.py out.bin [--big]
"""
from __future__ import annotations

import argparse
import contextlib
import json
import threading
from collections.abc import Iterator
from functools import partial
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import numpy as np

MAGIC = b"HPVIEW01"
SCHEMA = "hollowprint.viewer/1"
PRINT, TRAVEL, RETRACT, ROTATE, APPROACH, SUPPORT = range(6)
#: headless Debian chromium with WebGL 2 on SwiftShader (no GPU here); --no-sandbox as root
CHROMIUM_ARGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox"]
BIG = {"layers": 400, "loops": 20, "points_per_loop": 124}  # 400 * (2 + 20 * 125) = 1,000,800 points


def _ring(o: np.ndarray, u: np.ndarray, v: np.ndarray, radius: float, angles: np.ndarray) -> np.ndarray:
    return o + radius * (np.cos(angles)[:, None] * u + np.sin(angles)[:, None] * v)


def synthetic_plan(layers: int = 50, loops: int = 10, points_per_loop: int = 48, *, outer: float = 15.0, hollow: float = 6.0,
                   height: float = 0.6, max_tilt: float = 35.0, flat_fraction: float = 0.3, contour_points: int = 64,
                   mesh_segments: int = 64, center: tuple[float, float] = (110.0, 90.0), support_layers: int = 0) -> dict:
    """Geometry of the tilted hollow cylinder in plate coordinates (mm, z up), unquantized; with
    ``support_layers`` the first that many layers also print a ring of support (move kind 5)
    2 mm outside the part."""
    cx, cy = center
    u = np.array([1.0, 0.0, 0.0])
    n_flat = max(1, int(round(layers * flat_fraction)))
    tilts = np.array([0.0 if k < n_flat else max_tilt * (k - n_flat + 1) / max(1, layers - n_flat) for k in range(layers)])
    radii = np.linspace(outer - 0.4, hollow + 0.4, loops)
    loop_angles = np.linspace(0.0, 2 * np.pi, points_per_loop + 1)  # closed: the last point repeats the first
    contour_angles = np.linspace(0.0, 2 * np.pi, contour_points, endpoint=False)

    planes = []  # (origin, normal, v)
    o = np.array([cx, cy, 0.0])
    n = np.array([0.0, 0.0, 1.0])
    prev = (o.copy(), n.copy())
    pos, kind, lay, thick, meta = [], [], [], [], []
    cpos, coff, clay, ckind = [], [0], [], []
    for k in range(layers):
        a = np.radians(tilts[k])
        n = np.array([0.0, -np.sin(a), np.cos(a)])
        v = np.array([0.0, np.cos(a), np.sin(a)])
        o = o + n * height
        planes.append((o.copy(), n.copy(), v.copy()))
        start = sum(len(p) for p in pos)
        pts = []
        kinds = []
        first = _ring(o, u, v, radii[0], loop_angles[:1])[0]
        pts.append(first + 3.0 * n)
        kinds.append(ROTATE)
        for j, r in enumerate(radii):
            ring = _ring(o, u, v, r, loop_angles + 0.3 * j)
            pts.extend(ring)
            kinds.extend([APPROACH if j == 0 else TRAVEL] + [PRINT] * points_per_loop)
        if k < support_layers:
            ring = _ring(o, u, v, outer + 2.0, loop_angles)
            pts.extend(ring)
            kinds.extend([TRAVEL] + [SUPPORT] * points_per_loop)
        pts.append(pts[-1] + 0.5 * n)
        kinds.append(RETRACT)
        pts = np.asarray(pts)
        kinds = np.asarray(kinds, dtype=np.uint8)
        # layer thickness: distance to the previous layer's plane (the plate for layer 0)
        t = (pts - prev[0]) @ prev[1]
        t[kinds != PRINT] = height
        pos.append(pts)
        kind.append(kinds)
        lay.append(np.full(len(pts), k))
        thick.append(t)
        tp = t[kinds == PRINT]
        c0 = len(clay)
        for radius, ck in ((outer, 0), (hollow, 1)):
            cpos.append(_ring(o, u, v, radius, contour_angles))
            coff.append(coff[-1] + contour_points)
            clay.append(k)
            ckind.append(ck)
        meta.append({"index": k, "origin": o.round(4).tolist(), "normal": n.round(6).tolist(),
                     "tilt_deg": round(float(tilts[k]), 4),
                     "thickness": [round(float(tp.min()), 4), round(float(tp.max()), 4)],
                     "path_start": start, "path_end": start + len(pts), "contour_start": c0, "contour_end": len(clay)})
        prev = (o.copy(), n.copy())

    # mesh: tube through the plate circle and every few layer planes, annular caps
    ring_layers = sorted(set(range(0, layers, 5)) | {layers - 1})
    rings = [(np.array([cx, cy, 0.0]), u, np.array([0.0, 1.0, 0.0]))] + [planes[k] for k in ring_layers]
    ang = np.linspace(0.0, 2 * np.pi, mesh_segments, endpoint=False)
    verts = []
    for ro, _rn, rv in rings:
        verts.append(_ring(ro, u, rv, outer, ang))
        verts.append(_ring(ro, u, rv, hollow, ang))
    verts = np.concatenate(verts)
    M = mesh_segments
    m = np.arange(M)
    m1 = (m + 1) % M
    tris = []
    for i in range(len(rings) - 1):
        oa, ia, ob, ib = 2 * i * M, (2 * i + 1) * M, 2 * (i + 1) * M, (2 * (i + 1) + 1) * M
        tris += [np.stack([oa + m, oa + m1, ob + m1], 1), np.stack([oa + m, ob + m1, ob + m], 1)]  # outer wall
        tris += [np.stack([ia + m, ib + m1, ia + m1], 1), np.stack([ia + m, ib + m, ib + m1], 1)]  # hollow wall
    last = len(rings) - 1
    for i, flip in ((0, True), (last, False)):
        o_, i_ = 2 * i * M, (2 * i + 1) * M
        a = [np.stack([o_ + m, o_ + m1, i_ + m1], 1), np.stack([o_ + m, i_ + m1, i_ + m], 1)]
        tris += [t[:, ::-1] for t in a] if flip else a
    return {
        "mesh_position": verts, "mesh_index": np.concatenate(tris).astype(np.uint32),
        "path_position": np.concatenate(pos), "path_kind": np.concatenate(kind), "path_layer": np.concatenate(lay),
        "path_thickness": np.concatenate(thick), "contour_position": np.concatenate(cpos),
        "contour_offsets": np.asarray(coff, dtype=np.uint32), "contour_layer": np.asarray(clay),
        "contour_kind": np.asarray(ckind),
        "layers": meta,
    }


#: the stand-in robot: UR5 DH (mm, rad) and three capsules (frame, end, frame, end, radius)
ARM_DH = {"d": [89.159, 0.0, 0.0, 109.15, 94.65, 82.3], "a": [0.0, -425.0, -392.25, 0.0, 0.0, 0.0],
          "alpha": [np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0]}
ARM_LINKS = [{"name": "upper arm", "radius": 60.0, "fa": 1, "a": [0.0, 0.0, 135.85], "fb": 2, "b": [0.0, 0.0, 135.85]},
             {"name": "forearm", "radius": 46.0, "fa": 2, "a": [0.0, 0.0, 16.15], "fb": 3, "b": [0.0, 0.0, 16.15]},
             {"name": "tool", "radius": 30.0, "fa": 6, "a": [0.0, 0.0, 0.0], "fb": 6, "b": [0.0, 0.0, 64.0]}]
#: base -> plate: the plate 400 mm in front of the base (a pure translation)
ARM_TO_PLATE = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 400.0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]])


def arm_fk(q: np.ndarray) -> np.ndarray:
    """(n, 7, 4, 4) DH frames of joint values (n, 6), mm: the tests' own forward kinematics
    (tests/arm_oracle.py, the same UR5 table as ARM_DH), independent of the viewer's."""
    from arm_oracle import frames
    return frames(q)


def arm_capsules(q: np.ndarray) -> np.ndarray:
    """(n, K, 2, 3) capsule ends in the plate frame for joint values (n, 6)."""
    F = ARM_TO_PLATE @ arm_fk(q)
    ends = []
    for link in ARM_LINKS:
        a = F[:, link["fa"]] @ np.append(link["a"], 1.0)
        b = F[:, link["fb"]] @ np.append(link["b"], 1.0)
        ends.append(np.stack([a[:, :3], b[:, :3]], axis=1))
    return np.stack(ends, axis=1)


def synthetic_arm(plan: dict, per_layer: int = 5) -> dict:
    """A stand-in robot for the viewer: ``per_layer`` waypoints of every layer with joint values
    that sweep the arm a little along the layer and from layer to layer."""
    kind, lay = plan["path_kind"], plan["path_layer"]
    q0 = np.array([-1.2944, -1.7858, -1.4889, 1.7039, -1.5708, 0.2764])
    qs, layer, wp = [], [], []
    L = len(plan["layers"])
    for k in range(L):
        idx = np.flatnonzero((lay == k) & (kind == PRINT))
        for s, j in enumerate(np.linspace(0, len(idx) - 1, per_layer).round().astype(int)):
            qs.append(q0 + np.array([0.3 * s / per_layer, 0.2 * k / L, -0.1 * k / L, 0.0, 0.4 * s / per_layer, 0.0]))
            layer.append(k)
            wp.append(int(idx[j]))
    q = np.asarray(qs)
    lo, hi = float(q.min()), float(q.max())
    scale = (hi - lo) / 65535.0
    return {"q": np.clip(np.rint((q - lo) / scale), 0, 65535).astype("<u2"), "q_float": q,
            "layer": np.asarray(layer), "waypoint": np.asarray(wp),
            "header": {"dh": ARM_DH, "links": ARM_LINKS, "to_plate": ARM_TO_PLATE.ravel().tolist(),
                       "q": {"offset": lo, "scale": scale}, "frame": "plate",
                       "table": {"point": [0.0, 0.0, -5.0], "normal": [0.0, 0.0, 1.0]},
                       "obstacles": [{"name": "camera post", "center": [60.0, 60.0, 40.0],
                                      "axes": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "size": [20.0, 20.0, 80.0]}]}}


def encode_viewer_bin(plan: dict, *, thickness_scale: float = 0.001, stats: dict | None = None,
                      arm: dict | None = None) -> bytes:
    """Quantize and pack a plan (``synthetic_plan`` output, with ``synthetic_arm`` output as
    ``arm``) as ``hollowprint.viewer/1``."""
    pts = np.concatenate([plan["mesh_position"], plan["path_position"], plan["contour_position"]])
    lo, hi = pts.min(0), pts.max(0)
    scale = float((hi - lo).max()) / 65535.0 or 1.0
    quant = lambda p: np.clip(np.rint((np.asarray(p) - lo) / scale), 0, 65535).astype("<u2")
    arrays = {
        "mesh_position": quant(plan["mesh_position"]),
        "mesh_index": plan["mesh_index"].astype("<u4"),
        "path_position": quant(plan["path_position"]),
        "path_kind": plan["path_kind"].astype("u1"),
        "path_layer": plan["path_layer"].astype("<u2"),
        "path_thickness": np.clip(np.rint(plan["path_thickness"] / thickness_scale), 0, 65535).astype("<u2"),
        "contour_position": quant(plan["contour_position"]),
        "contour_offsets": plan["contour_offsets"].astype("<u4"),
        "contour_layer": plan["contour_layer"].astype("<u2"),
        "contour_kind": plan["contour_kind"].astype("u1"),
    }
    if arm is not None:
        arrays["arm_q"] = arm["q"]
        arrays["arm_sample_layer"] = arm["layer"].astype("<u2")
        arrays["arm_sample_waypoint"] = arm["waypoint"].astype("<u4")
    dtypes = {"<u2": "uint16", "<u4": "uint32", "|u1": "uint8"}
    specs, chunks, offset = {}, [], 0
    for name, arr in arrays.items():
        raw = np.ascontiguousarray(arr).tobytes()
        specs[name] = {"dtype": dtypes[arr.dtype.str], "shape": list(arr.shape), "offset": offset, "length": len(raw)}
        pad = (-len(raw)) % 8
        chunks.append(raw + b"\0" * pad)
        offset += len(raw) + pad
    header = {
        "schema": SCHEMA, "units": "mm", "frame": "plate",
        "bbox": [lo.round(4).tolist(), hi.round(4).tolist()],
        "quant": {"origin": lo.tolist(), "scale": scale},
        "thickness_scale": thickness_scale,
        "counts": {"mesh_vertices": len(arrays["mesh_position"]), "mesh_triangles": len(arrays["mesh_index"]),
                   "path_points": len(arrays["path_position"]), "layers": len(plan["layers"]),
                   "contours": len(arrays["contour_layer"]),
                   **({"arm_samples": len(arm["layer"])} if arm else {})},
        "arrays": specs,
        "layers": plan["layers"],
        "stats": stats if stats is not None else {"material_saved_pct": 41.5, "print_time_s": 3600.0, "filament_mm": 12345.0},
    }
    if arm is not None:
        header["arm"] = arm["header"]
    text = json.dumps(header, separators=(",", ":")).encode()
    text += b" " * ((-(12 + len(text))) % 8)
    return MAGIC + len(text).to_bytes(4, "little") + text + b"".join(chunks)


def viewer_bin(big: bool = False, arm: bool = False, **kwargs) -> bytes:
    """The small test file (~25k points, 50 layers) or, with big=True, ~1M points in 400 layers;
    with ``arm`` a stand-in robot (:func:`synthetic_arm`)."""
    plan = synthetic_plan(**({**BIG, **kwargs} if big else kwargs))
    return encode_viewer_bin(plan, arm=synthetic_arm(plan) if arm else None)


class _QuietHandler(SimpleHTTPRequestHandler):
    extensions_map = {**SimpleHTTPRequestHandler.extensions_map, ".js": "text/javascript", ".bin": "application/octet-stream",
                      ".html": "text/html"}

    def log_message(self, format, *args):
        pass


@contextlib.contextmanager
def serve_static(static_dir: Path, root: Path, files: dict[str, bytes] | None = None) -> Iterator[str]:
    """Serve ``static_dir`` under ``/ui/static/`` and ``files`` under ``/data/`` from ``root`` (a temp
    dir) on 127.0.0.1 with a free port, in a thread. Yields the base URL."""
    (root / "ui").mkdir(parents=True, exist_ok=True)
    link = root / "ui" / "static"
    if not link.exists():
        link.symlink_to(Path(static_dir).resolve(), target_is_directory=True)
    (root / "data").mkdir(exist_ok=True)
    for name, content in (files or {}).items():
        (root / "data" / name).write_bytes(content)
    httpd = ThreadingHTTPServer(("127.0.0.1", 0), partial(_QuietHandler, directory=str(root)))
    thread = threading.Thread(target=httpd.serve_forever, name="viewer-static", daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_port}"
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(5)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--big", action="store_true", help="~1M path points, 400 layers")
    args = ap.parse_args()
    blob = viewer_bin(big=args.big)
    args.out.write_bytes(blob)
    print(f"{args.out}: {len(blob)} bytes")


if __name__ == "__main__":
    main()
