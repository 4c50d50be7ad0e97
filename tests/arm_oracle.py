"""An independent whole-arm check of a UR5 program (issue 19), written apart from planner.arm.

Forward kinematics from Universal Robots' published UR5 DH table; the links as capsules placed
from UR's published link offsets (shoulder 135.85 mm, elbow −119.7 mm along the joint axes,
d4 = 109.15 mm); clearances by dense sampling of each capsule's axis (every SAMPLE_MM) against
the table plane, the plate box, obstacle boxes, the other links' samples and the beads of the
print moves — a different method from the planner's (closed forms, golden section, bounds).
Sampling can only over-estimate a distance, by at most SAMPLE_MM / 2, which the tolerance of the
assertions allows for.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

DH_D = (89.159, 0.0, 0.0, 109.15, 94.65, 82.3)
DH_A = (0.0, -425.0, -392.25, 0.0, 0.0, 0.0)
DH_ALPHA = (math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0)
SHOULDER_OFFSET, ELBOW_OFFSET = 135.85, 119.7
RADII = {"base": 76.0, "shoulder": 62.0, "upper arm": 60.0, "elbow": 56.0, "forearm": 46.0,
         "wrist 1": 46.0, "wrist 2": 46.0, "wrist 3": 46.0}
SAMPLE_MM = 2.0
SELF = [("forearm", "base"), ("forearm", "shoulder"), ("wrist 1", "base"), ("wrist 1", "shoulder"),
        ("wrist 2", "base"), ("wrist 2", "shoulder"), ("wrist 2", "upper arm"), ("wrist 3", "base"),
        ("wrist 3", "shoulder"), ("wrist 3", "upper arm"), ("wrist 3", "elbow"), ("tool", "base"),
        ("tool", "shoulder"), ("tool", "upper arm"), ("tool", "elbow"), ("tool", "forearm")]


def frames(q: np.ndarray) -> np.ndarray:
    """(n, 7, 4, 4) DH frames 0..6 (mm)."""
    q = np.asarray(q, float).reshape(-1, 6)
    T = np.broadcast_to(np.eye(4), (len(q), 4, 4)).copy()
    out = [T.copy()]
    for j in range(6):
        ct, st = np.cos(q[:, j]), np.sin(q[:, j])
        ca, sa = math.cos(DH_ALPHA[j]), math.sin(DH_ALPHA[j])
        A = np.zeros((len(q), 4, 4))
        A[:, 0, 0], A[:, 0, 1], A[:, 0, 2], A[:, 0, 3] = ct, -st * ca, st * sa, DH_A[j] * ct
        A[:, 1, 0], A[:, 1, 1], A[:, 1, 2], A[:, 1, 3] = st, ct * ca, -ct * sa, DH_A[j] * st
        A[:, 2, 1], A[:, 2, 2], A[:, 2, 3] = sa, ca, DH_D[j]
        A[:, 3, 3] = 1.0
        T = T @ A
        out.append(T.copy())
    return np.stack(out, axis=1)


def rotvec(r) -> np.ndarray:
    r = np.asarray(r, float)
    th = np.linalg.norm(r)
    if th < 1e-12:
        return np.eye(3)
    k = r / th
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(th) * K + (1 - math.cos(th)) * K @ K


def capsules(F: np.ndarray, cal: dict) -> dict[str, tuple[np.ndarray, np.ndarray, float]]:
    """{link: (a (n, 3), b (n, 3), radius)} from frames F (n, 7, 4, 4)."""
    o = F[:, :, :3, 3]
    z = F[:, :, :3, 2]
    cell = cal.get("cell") or {}
    r = {**RADII, **(cell.get("link_radii") or {})}
    ua, fo = SHOULDER_OFFSET, SHOULDER_OFFSET - ELBOW_OFFSET
    caps = {
        "base": (o[:, 0], o[:, 0] + DH_D[0] * z[:, 0], r["base"]),
        "shoulder": (o[:, 1], o[:, 1] + ua * z[:, 1], r["shoulder"]),
        "upper arm": (o[:, 1] + ua * z[:, 1], o[:, 2] + ua * z[:, 2], r["upper arm"]),
        "elbow": (o[:, 2] + ua * z[:, 2], o[:, 2] + fo * z[:, 2], r["elbow"]),
        "forearm": (o[:, 2] + fo * z[:, 2], o[:, 3] + fo * z[:, 3], r["forearm"]),
        "wrist 1": (o[:, 3] + fo * z[:, 3], o[:, 4], r["wrist 1"]),
        "wrist 2": (o[:, 4], o[:, 5], r["wrist 2"]),
        "wrist 3": (o[:, 5], o[:, 6], r["wrist 3"]),
    }
    R6, p6 = F[:, 6, :3, :3], o[:, 6]
    if cell.get("tool"):
        for i, t in enumerate(cell["tool"]):
            caps["tool" if i == 0 else f"tool {i + 1}"] = (p6 + R6 @ np.asarray(t["a"], float),
                                                           p6 + R6 @ np.asarray(t["b"], float), t["radius"])
    else:
        tool = np.asarray(cal["tool_offset"], float)
        axis = rotvec(tool[3:])[:, 2]
        top = tool[:3] - cell.get("nozzle_length", 56.0) * axis
        caps["tool"] = (p6, p6 + R6 @ top, cell.get("tool_radius", 30.0))
    return caps


def _samples(a, b):
    m = int(np.ceil(np.max(np.linalg.norm(b - a, axis=1)) / SAMPLE_MM)) + 1
    t = np.linspace(0.0, 1.0, m)
    return a[:, None] + t[None, :, None] * (b - a)[:, None]          # (n, m, 3)


def _box_sdf(p, centre, R, half):
    q = np.abs((p - centre) @ R) - half
    return np.linalg.norm(np.maximum(q, 0.0), axis=-1) + np.minimum(q.max(axis=-1), 0.0)


def solids(cal: dict) -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]:
    cell = cal.get("cell") or {}
    out = []
    if cal.get("mount", "nozzle_on_robot") == "nozzle_on_robot":
        pp = np.asarray(cal["plate_pose"], float)
        R = rotvec(pp[3:])
        sx, sy = cell.get("plate_size", (300.0, 300.0))
        t = cell.get("plate_thickness", 10.0)
        out.append(("plate", pp[:3] + R @ np.array([0.0, 0.0, -t / 2]), R, np.array([sx / 2, sy / 2, t / 2])))
    for ob in cell.get("obstacles", []):
        if "vertices" in ob:
            raise NotImplementedError("the oracle models box obstacles only")
        out.append((ob["name"], np.asarray(ob["center"], float), rotvec(ob.get("rotation", (0, 0, 0))),
                    np.asarray(ob["size"], float) / 2))
    return out


def table_z(cal: dict) -> float:
    t = cal.get("table_z")
    if t is None:
        t = min(0.0, cal["plate_pose"][2]) if cal.get("mount", "nozzle_on_robot") == "nozzle_on_robot" else 0.0
    return float(t)


def cell_clearance(q: np.ndarray, cal: dict) -> dict[str, tuple[float, str, int]]:
    """{link: (smallest clearance mm, to what, row)} against the table, the plate and the
    obstacles (every link but the base) and between the non-adjacent links (self pairs, as
    distance − self_clearance + clearance, so one threshold holds)."""
    F = frames(q)
    caps = capsules(F, cal)
    tz = table_z(cal)
    sol = solids(cal)
    cell = cal.get("cell") or {}
    shift = cal.get("link_clearance", 10.0) - cell.get("self_clearance", 5.0)
    best = {k: (np.inf, "", -1) for k in caps}

    def keep(link, d, what):
        i = int(np.argmin(d))
        if d[i] < best[link][0]:
            best[link] = (float(d[i]), what, i)

    S = {k: _samples(a, b) for k, (a, b, _r) in caps.items()}
    for k, (_a, _b, r) in caps.items():
        if k == "base":
            continue
        keep(k, S[k][:, :, 2].min(axis=1) - r - tz, "table")
        for name, c, R, h in sol:
            keep(k, _box_sdf(S[k], c, R, h).min(axis=1) - r, name)
    for x, y in SELF:
        for kx in [k for k in caps if k == x or (x == "tool" and k.startswith("tool"))]:
            if y not in caps:
                continue
            d = np.concatenate([np.linalg.norm(S[kx][c:c + 100, :, None] - S[y][c:c + 100, None], axis=-1)
                                .min(axis=(1, 2)) for c in range(0, len(q), 100)])
            d = d - caps[kx][2] - caps[y][2] + shift
            keep(kx, d, f"the {y}")
            keep(y, d, f"the {kx}")
    return best


def printed_clearance(q: np.ndarray, rows: np.ndarray, cols: dict, cal: dict, bead_mm: float = 1.0) -> float:
    """Smallest clearance (mm) of any link at waypoints ``rows`` from the beads of the print moves
    of layers up to the waypoint's (print kind 1), beads sampled every 1 mm."""
    tcp = np.asarray(cols["tcp"], float)[:, :3]
    kind, layer = np.asarray(cols["kind"]), np.asarray(cols["layer"])
    pr = np.flatnonzero(kind == 1)
    pr = pr[pr > 0]
    a, b = tcp[pr - 1], tcp[pr]
    n = np.maximum(1, np.ceil(np.linalg.norm(b - a, axis=1)).astype(int))
    rep = np.repeat(np.arange(len(pr)), n)
    t = (np.arange(len(rep)) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n, n)
    pts = a[rep] + t[:, None] * (b - a)[rep]
    pl = layer[pr][rep]
    tree = cKDTree(pts)
    F = frames(q[rows])
    caps = capsules(F, cal)
    worst = np.inf
    for _k, (ca, cb, r) in caps.items():
        S = _samples(ca, cb)
        for i in range(len(rows)):
            d, idx = tree.query(S[i], k=256, distance_upper_bound=r + 60.0)
            ok = np.isfinite(d)
            ok[ok] &= pl[idx[ok]] <= layer[rows[i]]
            if ok.any():
                worst = min(worst, float(d[ok].min()) - r - bead_mm)
    return worst
