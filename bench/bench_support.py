"""Benchmark: support material of a 3-axis print (PrusaSlicer, supports at 45°) against our
support-free plans (hollow_mode paper and maximal), on the same meshes, in one run.

usage: python bench/bench_support.py [--meshes bent_column,s_column,open_bent_column] [--out bench/out/support]

PrusaSlicer 2.5 slices each mesh at 0.2 mm with supports (threshold 45°), rectilinear infill, once with
20 % infill and once solid (100 %); the support share is the extrusion under
``;TYPE:Support material`` / ``Support material interface`` over all extrusion (E is
relative, M83). Our plans are run with ``hollowprint plan`` in fresh processes; filament and
per-stage times come from their report.json. Prints a Markdown table for bench/RESULTS.md.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("HOLLOWPRINT_SHARED", ROOT.parent / "shared"))
FILAMENT_AREA = 3.14159265 * (1.75 / 2) ** 2


def check_plan(mesh: Path, layers: Path) -> dict:
    """``../shared/tools/check_plan.py --support`` on a plan: its JSON summary (``ok``, ...)."""
    chk = subprocess.run([sys.executable, str(SHARED / "tools" / "check_plan.py"), str(mesh), str(layers), "--support"],
                         capture_output=True, text=True)
    try:
        return json.loads(chk.stdout.strip().splitlines()[-1])
    except (ValueError, IndexError):
        return {"ok": False, "violations": chk.stderr[-200:]}


def prusa(mesh: Path, out: Path, infill: int, scale: float = 1.0) -> dict:
    """PrusaSlicer's 3-axis slice (0.2 mm, supports at 45°): wall time and support share of the
    filament. ``scale`` multiplies the file's coordinates first (25.4 for a file in inches: the
    slicer reads millimetres, and a part 25 times too small needs no support at all)."""
    exe = shutil.which("prusa-slicer")
    if not exe:
        return {"error": "prusa-slicer not installed"}
    g = out / f"prusa_{infill}.gcode"
    args = [exe, "--export-gcode", "--layer-height", "0.2", "--support-material", "--support-material-threshold", "45",
            "--fill-density", f"{infill}%", "--fill-pattern", "rectilinear", "--use-relative-e-distances",
            "--center", "100,100", "--output", str(g), str(mesh)]
    if scale != 1.0:
        args[1:1] = ["--scale", f"{scale:g}"]
    t = time.perf_counter()
    r = subprocess.run(args, capture_output=True, text=True)
    wall = time.perf_counter() - t
    if r.returncode != 0:
        return {"error": (r.stderr or r.stdout)[-300:]}
    kind, total, support = "", 0.0, 0.0
    e_re = re.compile(r"\bE(-?[0-9.]+)")
    with open(g) as f:
        for line in f:
            if line.startswith(";TYPE:"):
                kind = line[6:].strip()
            elif line.startswith("G1") and " E" in line and (" X" in line or " Y" in line):
                m = e_re.search(line)
                if m:
                    e = float(m.group(1))
                    if e > 0:
                        total += e
                        if kind.startswith("Support material"):
                            support += e
    return {"wall": wall, "filament_mm": total, "support_mm": support,
            "support_fraction": support / total if total else 0.0}


def ours(mesh: Path, out: Path, mode: str) -> dict:
    t = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "service.cli", "plan", str(mesh), "--out", str(out), "-q",
                        "--param", f"hollow_mode={mode}"], capture_output=True, text=True, cwd=ROOT)
    wall = time.perf_counter() - t
    try:
        rep = json.loads((out / "report.json").read_text())
    except (OSError, ValueError):
        return {"error": r.stderr[-300:], "wall": wall}
    if not rep.get("ok"):
        return {"error": rep.get("error", {}).get("message", "failed"), "wall": wall}
    return {"wall": wall, "filament_mm": rep["material"]["filament_length_mm"],
            "saved": rep["volumes"]["material_saved"], "layers": rep["sequence"]["layers"],
            "stages": {k: v["seconds"] for k, v in rep["timings"].items()},
            "peak_mb": max(v["peak_rss_mb"] for v in rep["timings"].values())}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--meshes", default="bent_column,s_column,open_bent_column")
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "support"))
    a = ap.parse_args()
    out = Path(a.out)
    rows = []
    for name in a.meshes.split(","):
        mesh = SHARED / "meshes" / f"{name}.stl"
        d = out / name
        d.mkdir(parents=True, exist_ok=True)
        row = {"mesh": name, "prusa20": prusa(mesh, d, 20), "prusa100": prusa(mesh, d, 100)}
        for mode in ("paper", "maximal"):
            row[mode] = ours(mesh, d / mode, mode)
        rows.append(row)
        print(json.dumps(row), flush=True)
    ver = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "prusa-slicer"], capture_output=True, text=True).stdout
    print(f"\nPrusaSlicer {ver or 'n/a'}, {time.strftime('%Y-%m-%d')}, python {sys.version.split()[0]}\n")
    print("| mesh | PrusaSlicer 20 %: filament m / support % / s | PrusaSlicer 100 %: filament m / support % / s "
          "| ours paper: filament m / saved % / s | ours maximal: filament m / saved % / s |")
    print("|---|---|---|---|---|")
    f = lambda p: (f"{p['filament_mm'] / 1000:.2f} / {100 * p['support_fraction']:.1f} % / {p['wall']:.1f}"
                   if "error" not in p else p["error"][:40])
    g = lambda p: (f"{p['filament_mm'] / 1000:.2f} / {100 * p['saved']:.1f} % / {p['wall']:.1f}"
                   if "error" not in p else p["error"][:60])
    for r in rows:
        print(f"| {r['mesh']} | {f(r['prusa20'])} | {f(r['prusa100'])} | {g(r['paper'])} | {g(r['maximal'])} |")
    print("\nper-stage seconds (ours):")
    for r in rows:
        for mode in ("paper", "maximal"):
            if "stages" in r[mode]:
                print(f"- {r['mesh']} {mode}: " + ", ".join(f"{k} {v:.2f}" for k, v in r[mode]["stages"].items())
                      + f"; peak {r[mode]['peak_mb']:.0f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
