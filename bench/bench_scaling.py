"""Benchmark: how the planner scales with face count and with layer count, beside PrusaSlicer
(and compas_slicer where it is installed), with fitted growth exponents and PNG plots.

usage: python bench/bench_scaling.py [--faces 10000,100000,1000000]
           [--meshes bent_column,s_column,straight_cylinder,open_bent_column]
           [--layers 100,250,500,1000,2000] [--layer-meshes straight_cylinder,bent_column]
           [--compas-python PATH] [--out bench/out/scaling] [--skip-faces] [--skip-layers]

Face sweep: each shared column is brought to each face count (trimesh's 4-way subdivision up
to at least the target, then quadric decimation with fast-simplification down to it, checked
watertight) and planned with the default parameters; ``--only-subdivide`` keeps the exact
surface (4^k times the faces, the nearest to each target). Layer sweep: one mesh at its own
resolution, planned with k_max scaled so that the plan has about the requested number of
layers (k_min = k_max / 9, the default ratio). Every plan runs in a fresh ``hollowprint plan``
process and is checked by ``../shared/tools/check_plan.py --support``; the per-stage wall
time and the stage's own peak RSS come from report.json.
PrusaSlicer 2.5 slices the same STL (0.2 mm in the face sweep; the plan's mean layer height,
floored at 0.05 mm, in the layer sweep). compas_slicer's PlanarSlicer (its own virtualenv,
``--compas-python``) slices the same mesh at the same layer height where it is installed.

Writes ``results.json``, ``summary.md`` (tables, exponents) and ``scaling_*.png`` in --out.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_support import check_plan  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("HOLLOWPRINT_SHARED", ROOT.parent / "shared"))
STAGES = ("intake", "skeleton", "sequence", "verify", "hollow", "toolpath", "programs", "previews")

# a child process: the parent stays small (Linux keeps a process's peak RSS across exec)
RESIZE = r"""
import sys, trimesh
src, target, dst, only_subdivide = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4] == "1"
m = trimesh.load(src, force="mesh")
closed, euler = m.is_watertight, m.euler_number
while (len(m.faces) * 4 <= 1.5 * target) if only_subdivide else (len(m.faces) < target):
    m = m.subdivide()
    m.merge_vertices()
if len(m.faces) > 1.02 * target and not only_subdivide:
    # through binary STL first (float32, as the planner will read it): decimating the float64
    # subdivision directly opened the surface of the straight cylinder
    m = trimesh.load(trimesh.util.wrap_as_stream(m.export(file_type="stl")), file_type="stl")
    import fast_simplification
    for agg in (7, 3, 1):                  # less aggressive collapses when one opens the surface
        v, f = fast_simplification.simplify(m.vertices, m.faces, target_count=target, agg=agg)
        d = trimesh.Trimesh(v, f)
        if d.is_watertight == closed and d.is_winding_consistent and d.euler_number == euler:
            m = d
            break
    else:
        print(f"decimation to {target} broke the surface; kept {len(m.faces)} faces", file=sys.stderr)
m.export(dst)
print(len(m.faces))
"""

COMPAS = r"""
import json, sys, time
import compas_slicer
from compas.datastructures import Mesh
from compas_slicer.slicers import PlanarSlicer
path, h = sys.argv[1], float(sys.argv[2])
t = time.perf_counter()
mesh = Mesh.from_stl(path)
t_load = time.perf_counter() - t
t = time.perf_counter()
s = PlanarSlicer(mesh, slicer_type="default", layer_height=h)
s.slice_model()
t_slice = time.perf_counter() - t
print(json.dumps({"load": t_load, "slice": t_slice, "layers": len(s.layers),
                  "version": compas_slicer.__version__}))
"""


def resized(src: Path, faces: int, out: Path, only_subdivide: bool = False) -> tuple[Path, int]:
    dst = out / f"{src.stem}_{faces}{'_sub' if only_subdivide else ''}.stl"
    meta = dst.with_suffix(".faces")
    if not dst.exists() or not meta.exists():
        r = subprocess.run([sys.executable, "-c", RESIZE, str(src), str(faces), str(dst), str(int(only_subdivide))],
                           capture_output=True,
                           text=True, check=True)
        if r.stderr.strip():
            print(r.stderr.strip(), file=sys.stderr)
        meta.write_text(r.stdout.strip().splitlines()[-1])
    return dst, int(meta.read_text())


def run_plan(mesh: Path, out: Path, params: dict) -> dict:
    args = [sys.executable, "-m", "service.cli", "plan", str(mesh), "--out", str(out), "-q"]
    for k, v in params.items():
        args += ["--param", f"{k}={v}"]
    t = time.perf_counter()
    r = subprocess.run(args, capture_output=True, text=True, cwd=ROOT)
    wall = time.perf_counter() - t
    rep_path = out / "report.json"
    rep = json.loads(rep_path.read_text()) if rep_path.exists() else {}
    if r.returncode != 0:
        err = (r.stderr.strip().splitlines() or [f"exit {r.returncode}"])[-1]
        return {"error": err[:300], "wall": wall, "timings": rep.get("timings", {})}
    tp = rep.get("toolpath", {})
    verdict = check_plan(mesh, out / "layers.json")
    return {"wall": wall, "layers": rep["sequence"]["layers"], "timings": rep["timings"],
            "moves": tp.get("moves"), "loops": tp.get("loops"), "checker_ok": bool(verdict.get("ok")),
            "support_pct": (rep.get("support") or {}).get("filament_share_pct", 0.0)}


def run_prusa(mesh: Path, out: Path, layer_height: float) -> dict:
    exe = shutil.which("prusa-slicer")
    if not exe:
        return {"error": "prusa-slicer not installed"}
    g = out / "prusa.gcode"
    h = f"{layer_height:.4f}"
    t = time.perf_counter()
    r = subprocess.run([exe, "--export-gcode", "--layer-height", h, "--first-layer-height", h,
                        "--min-layer-height", "0.01", "--center", "100,100", "--output", str(g), str(mesh)],
                       capture_output=True, text=True, env=dict(os.environ, HOME=str(out)))
    wall = time.perf_counter() - t
    if r.returncode != 0:
        return {"error": (r.stderr or r.stdout).strip()[-300:], "wall": wall}
    layers = sum(1 for line in g.open(errors="replace") if line.startswith(";LAYER_CHANGE"))
    g.unlink()
    return {"wall": wall, "layers": layers, "layer_height": layer_height}


def run_compas(py: str | None, mesh: Path, layer_height: float, timeout: float) -> dict:
    if not py:
        return {"error": "not installed"}
    try:
        r = subprocess.run([py, "-c", COMPAS, str(mesh), str(layer_height)], capture_output=True, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"error": f"did not finish within {timeout:.0f} s"}
    if r.returncode != 0:
        return {"error": (r.stderr.strip().splitlines() or ["?"])[-1][:300]}
    return json.loads(r.stdout.strip().splitlines()[-1])


def mesh_height(mesh: Path) -> float:
    code = "import sys, trimesh; m = trimesh.load(sys.argv[1], force='mesh'); print(m.extents[2])"
    return float(subprocess.run([sys.executable, "-c", code, str(mesh)], capture_output=True, text=True,
                                check=True).stdout)


def fit(x, y) -> float | None:
    """Least-squares slope of log y on log x: the growth exponent (y ~ x^p)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = (x > 0) & (y > 0) & np.isfinite(y)
    if ok.sum() < 2:
        return None
    return float(np.polyfit(np.log(x[ok]), np.log(y[ok]), 1)[0])


def stage_s(plan: dict, k: str) -> float:
    return float(plan.get("timings", {}).get(k, {}).get("seconds", float("nan")))


def stage_mb(plan: dict, k: str) -> float:
    t = plan.get("timings", {}).get(k, {})
    return float(t.get("stage_peak_rss_mb", t.get("peak_rss_mb", float("nan"))))


def face_sweep(a, out: Path, compas_py: str | None) -> list[dict]:
    rows = []
    for name in a.meshes.split(","):
        src = SHARED / "meshes" / f"{name}.stl"
        for target in [int(s) for s in a.faces.split(",")]:
            mesh, faces = resized(src, target, out, a.only_subdivide)
            d = out / "faces" / mesh.stem
            d.mkdir(parents=True, exist_ok=True)
            params = {"max_faces": 3_000_000} if faces > 2_000_000 else {}
            row = {"sweep": "faces", "mesh": name, "target": target, "faces": faces,
                   "mode": "subdivided" if a.only_subdivide or faces != target else "decimated",
                   "plan": run_plan(mesh, d, params), "prusa": run_prusa(mesh, d, 0.2),
                   "compas": (run_compas(compas_py, mesh, 0.2, a.compas_timeout)
                              if faces <= a.compas_max_faces and name in a.compas_meshes.split(",")
                              else {"error": "not run (--compas-max-faces, --compas-meshes)"})}
            rows.append(row)
            print(json.dumps(row), flush=True)
    return rows


def layer_sweep(a, out: Path, compas_py: str | None) -> list[dict]:
    rows = []
    for name in a.layer_meshes.split(","):
        mesh = SHARED / "meshes" / f"{name}.stl"
        height = mesh_height(mesh)
        for n in [int(s) for s in a.layers.split(",")]:
            # k_max from the target count: the optimiser keeps most layers near k_max on these
            # columns (1.1: the measured mean thickness is about 0.9 k_max); below R0 = 0.4 mm
            kmax = min(0.39, 1.1 * height / n)
            d = out / "layers" / f"{name}_{n}"
            d.mkdir(parents=True, exist_ok=True)
            params = {"layer_thickness_max": round(kmax, 5), "layer_thickness_min": round(kmax / 9, 5)}
            plan = run_plan(mesh, d, params)
            got = plan.get("layers") or n
            h = max(0.05, height / got)
            row = {"sweep": "layers", "mesh": name, "target": n, "params": params, "plan": plan,
                   "prusa": run_prusa(mesh, d, h),
                   "compas": (run_compas(compas_py, mesh, h, a.compas_timeout)
                              if n <= a.compas_max_layers and name in a.compas_meshes.split(",")
                              else {"error": "not run (--compas-max-layers, --compas-meshes)"})}
            rows.append(row)
            print(json.dumps(row), flush=True)
    return rows


def versions(compas_py: str | None) -> str:
    v = subprocess.run([sys.executable, "-c", "import numpy, scipy, shapely, trimesh; print(numpy.__version__, "
                        "scipy.__version__, shapely.__version__, trimesh.__version__)"],
                       capture_output=True, text=True).stdout.split()
    prusa = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "prusa-slicer"], capture_output=True,
                           text=True).stdout
    cs = "not installed"
    if compas_py:
        cs = subprocess.run([compas_py, "-c", "import compas_slicer, compas; print(compas_slicer.__version__, "
                             "'(compas', compas.__version__ + ')')"], capture_output=True, text=True).stdout.strip()
    return (f"{time.strftime('%Y-%m-%d')}, {platform.machine()}, {os.cpu_count()} cores, "
            f"Python {platform.python_version()}, numpy/scipy/shapely/trimesh {'/'.join(v)}, "
            f"PrusaSlicer {prusa or 'n/a'}, compas_slicer {cs}")


def table(rows: list[dict], key: str) -> list[str]:
    head = ("| mesh | " + key + " | layers | moves | " + " | ".join(STAGES)
            + " | plan s | peak MB (stage) | checker | our support | PrusaSlicer s | compas_slicer s |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        p, pr, cs = r["plan"], r["prusa"], r["compas"]
        x = (f"{r['faces']} ({r.get('mode', '')})" if key == "faces"
             else f"{r['target']} (k_max {r['params']['layer_thickness_max']:g})")
        if "error" in p:
            lines.append(f"| {r['mesh']} | {x} | failed: {p['error'][:90]} |" + " |" * (len(STAGES) + 6))
            continue
        peak = max(stage_mb(p, k) for k in p["timings"])
        cells = " | ".join(f"{stage_s(p, k):.2f}" for k in STAGES)
        prs = f"{pr['wall']:.2f}" if "wall" in pr and "error" not in pr else pr.get("error", "")[:40]
        css = f"{cs['slice']:.2f}" if "slice" in cs else cs.get("error", "")[:40]
        chk = {True: "ok", False: "violations", None: "—"}[p.get("checker_ok")]
        lines.append(f"| {r['mesh']} | {x} | {p['layers']} | {p.get('moves')} | {cells} | {p['wall']:.1f} | "
                     f"{peak:.0f} | {chk} | {p.get('support_pct', 0.0):.2f} % | {prs} | {css} |")
    return lines


def exponents(rows: list[dict], xkey) -> list[str]:
    lines = ["| mesh | " + " | ".join(STAGES) + " | plan | peak MB | PrusaSlicer |", "|" + "---|" * (len(STAGES) + 4)]
    for name in dict.fromkeys(r["mesh"] for r in rows):
        rs = [r for r in rows if r["mesh"] == name and "error" not in r["plan"]]
        x = [xkey(r) for r in rs]
        cells = [fit(x, [stage_s(r["plan"], k) for r in rs]) for k in STAGES]
        cells.append(fit(x, [r["plan"]["wall"] for r in rs]))
        cells.append(fit(x, [max(stage_mb(r["plan"], k) for k in r["plan"]["timings"]) for r in rs]))
        cells.append(fit(x, [r["prusa"].get("wall", float("nan")) if "error" not in r["prusa"] else float("nan")
                             for r in rs]))
        lines.append(f"| {name} | " + " | ".join("" if c is None else f"{c:.2f}" for c in cells) + " |")
    return lines


def plot(rows: list[dict], xkey, xlabel: str, path: Path, title: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    meshes = list(dict.fromkeys(r["mesh"] for r in rows))
    fig, axes = plt.subplots(1, 3, figsize=(16, 5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for mi, name in enumerate(meshes):
        rs = sorted((r for r in rows if r["mesh"] == name and "error" not in r["plan"]), key=xkey)
        if not rs:
            continue
        x = [xkey(r) for r in rs]
        c = colours[mi % len(colours)]
        axes[0].loglog(x, [r["plan"]["wall"] for r in rs], "o-", color=c, label=f"{name}: hollowprint plan")
        pw = [r["prusa"].get("wall", np.nan) if "error" not in r["prusa"] else np.nan for r in rs]
        axes[0].loglog(x, pw, "s--", color=c, label=f"{name}: PrusaSlicer")
        cw = [r["compas"].get("slice", np.nan) for r in rs]
        if np.isfinite(cw).any():
            axes[0].loglog(x, cw, "^:", color=c, label=f"{name}: compas_slicer")
        axes[2].loglog(x, [max(stage_mb(r["plan"], k) for k in r["plan"]["timings"]) for r in rs], "o-", color=c,
                       label=name)
    # stages of the first mesh with data
    rs = sorted((r for r in rows if r["mesh"] == meshes[0] and "error" not in r["plan"]), key=xkey)
    for k in STAGES:
        y = [stage_s(r["plan"], k) for r in rs]
        if rs and max(y) > 0.05:
            axes[1].loglog([xkey(r) for r in rs], y, "o-", label=k)
    axes[0].set_title("wall time, s")
    axes[1].set_title(f"stages of {meshes[0]}, s")
    axes[2].set_title("largest stage peak RSS, MB")
    for ax in axes:
        ax.set_xlabel(xlabel)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--faces", default="10000,100000,1000000")
    ap.add_argument("--meshes", default="bent_column,s_column,straight_cylinder,open_bent_column")
    ap.add_argument("--layers", default="100,250,500,1000,2000")
    ap.add_argument("--layer-meshes", default="straight_cylinder,bent_column")
    ap.add_argument("--compas-python", default=os.environ.get("HOLLOWPRINT_COMPAS_PYTHON"),
                    help="the python of a virtualenv with compas_slicer (see bench/RESULTS.md)")
    ap.add_argument("--compas-timeout", type=float, default=600.0)
    # compas_slicer slices in pure Python (about 1 s a layer on a 10k-face column here)
    ap.add_argument("--compas-max-faces", type=int, default=10000)
    ap.add_argument("--compas-max-layers", type=int, default=0)
    ap.add_argument("--compas-meshes", default="straight_cylinder,bent_column")
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "scaling"))
    ap.add_argument("--skip-faces", action="store_true")
    ap.add_argument("--only-subdivide", action="store_true",
                    help="face counts by 4-way subdivision only (the exact surface: 4^k times the faces, the "
                         "nearest to each target), no decimation")
    ap.add_argument("--skip-layers", action="store_true")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    compas_py = a.compas_python if a.compas_python and Path(a.compas_python).exists() else None
    results = {"machine": versions(compas_py), "faces": [], "layers": []}
    if not a.skip_faces:
        results["faces"] = face_sweep(a, out, compas_py)
    if not a.skip_layers:
        results["layers"] = layer_sweep(a, out, compas_py)
    (out / "results.json").write_text(json.dumps(results, indent=1))
    md = [f"Machine and versions: {results['machine']}", ""]
    if results["faces"]:
        md += ["Face sweep (default parameters):", ""] + table(results["faces"], "faces")
        md += ["", "Growth exponents p (time or memory ~ faces^p):", ""]
        md += exponents(results["faces"], lambda r: r["faces"])
        plot(results["faces"], lambda r: r["faces"], "faces", out / "scaling_faces.png",
             "hollowprint plan against face count (default parameters)")
    if results["layers"]:
        md += ["", "Layer sweep:", ""] + table(results["layers"], "layers")
        md += ["", "Growth exponents p (time or memory ~ layers^p):", ""]
        md += exponents(results["layers"], lambda r: r["plan"]["layers"])
        plot(results["layers"], lambda r: r["plan"]["layers"], "layers", out / "scaling_layers.png",
             "hollowprint plan against layer count (thinner layers)")
    (out / "summary.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())
