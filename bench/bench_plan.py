"""Benchmark: plan the shared columns and subdivided copies; time PrusaSlicer on the same meshes.

usage: python bench/bench_plan.py [--sizes 0,100000,1000000] [--meshes bent_column,...] [--out bench/out]

For each mesh and face count it runs ``hollowprint plan`` in a fresh process (so peak RSS is
per run), reads the per-stage wall time and peak memory from report.json, and times
``prusa-slicer --export-gcode`` at 0.2 mm on the same STL. Prints a Markdown table.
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

ROOT = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("HOLLOWPRINT_SHARED", ROOT.parent / "shared"))


# The parent stays small (stdlib only): Linux keeps a process's peak RSS across exec, so a
# parent that had loaded a big mesh would inflate every child's reported peak memory.
SUBDIVIDE = """
import sys, trimesh
src, faces, dst = sys.argv[1], int(sys.argv[2]), sys.argv[3]
m = trimesh.load(src, force="mesh")
while len(m.faces) * 4 <= faces * 1.5:
    m = m.subdivide()
if len(m.faces) < 0.6 * faces:
    m = m.subdivide()
m.export(dst)
"""


def subdivided(src: Path, faces: int, out: Path) -> Path:
    if faces <= 0:
        return src
    dst = out / f"{src.stem}_{faces // 1000}k.stl"
    if not dst.exists():
        subprocess.run([sys.executable, "-c", SUBDIVIDE, str(src), str(faces), str(dst)], check=True)
    return dst


def stl_faces(path: Path) -> int:
    with open(path, "rb") as f:
        head = f.read(84)
    if not head[:5].lower() == b"solid" and len(head) == 84:
        return int.from_bytes(head[80:84], "little")
    return -1


def run_plan(mesh: Path, out: Path) -> dict:
    t = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "service.cli", "plan", str(mesh), "--out", str(out), "-q"],
                       capture_output=True, text=True, cwd=ROOT)
    wall = time.perf_counter() - t
    if r.returncode != 0:
        return {"error": r.stderr.strip().splitlines()[-1] if r.stderr else f"exit {r.returncode}", "wall": wall}
    rep = json.loads((out / "report.json").read_text())
    return {"wall": wall, "layers": rep["sequence"]["layers"], "timings": rep["timings"]}


def run_prusa(mesh: Path, out: Path) -> dict:
    exe = shutil.which("prusa-slicer")
    if not exe:
        return {"error": "prusa-slicer not installed"}
    g = out / "prusa.gcode"
    t = time.perf_counter()
    r = subprocess.run([exe, "--export-gcode", "--layer-height", "0.2", "--first-layer-height", "0.2",
                        "--center", "100,100", "--output", str(g), str(mesh)], capture_output=True, text=True,
                       env=dict(os.environ, HOME=str(out)))
    wall = time.perf_counter() - t
    if r.returncode != 0:
        return {"error": (r.stderr or r.stdout).strip()[-300:], "wall": wall}
    return {"wall": wall}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="0,100000,1000000")
    ap.add_argument("--meshes", default="bent_column,s_column,straight_cylinder,open_bent_column")
    ap.add_argument("--out", default=str(ROOT / "bench" / "out"))
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for name in a.meshes.split(","):
        src = SHARED / "meshes" / f"{name}.stl"
        for size in [int(s) for s in a.sizes.split(",")]:
            mesh = subdivided(src, size, out)
            faces = stl_faces(mesh)
            d = out / f"{mesh.stem}"
            d.mkdir(exist_ok=True)
            plan = run_plan(mesh, d)
            prusa = run_prusa(mesh, d)
            rows.append((name, faces, plan, prusa))
            print(json.dumps({"mesh": name, "faces": faces, "plan": plan, "prusa": prusa}), flush=True)
    print()
    vers = subprocess.run([sys.executable, "-c", "import numpy, scipy, trimesh; print(numpy.__version__, "
                           "scipy.__version__, trimesh.__version__)"], capture_output=True, text=True).stdout.split()
    prusa = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "prusa-slicer"], capture_output=True, text=True).stdout
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
          f"numpy/scipy/trimesh {'/'.join(vers)}, PrusaSlicer {prusa or 'n/a'}, date {time.strftime('%Y-%m-%d')}")
    print()
    stages = ("intake", "skeleton", "sequence", "verify", "hollow", "toolpath", "programs", "previews")
    print("| mesh | faces | layers | " + " | ".join(f"{k} s" for k in stages)
          + " | plan total s | peak RSS MB | PrusaSlicer s | ratio |")
    print("|---|---|---|" + "---|" * len(stages) + "---|---|---|---|")
    for name, faces, plan, prusa in rows:
        if "error" in plan:
            print(f"| {name} | {faces} | failed: {plan['error'][:80]} |" + " |" * len(stages)
                  + f" {plan['wall']:.1f} | | {prusa.get('wall', float('nan')):.1f} | |")
            continue
        t = plan["timings"]
        core = sum(t[k]["seconds"] for k in ("intake", "skeleton", "sequence"))
        pw = prusa.get("wall")
        ratio = f"{core / pw:.2f}" if pw else "n/a"       # planner core (to layers) against PrusaSlicer slicing
        cells = " | ".join(f"{t[k]['seconds']:.2f}" if k in t else "" for k in stages)
        print(f"| {name} | {faces} | {plan['layers']} | {cells} | {plan['wall']:.2f} | "
              f"{max(v['peak_rss_mb'] for v in t.values()):.0f} | {pw if pw is None else round(pw, 2)} | {ratio} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
