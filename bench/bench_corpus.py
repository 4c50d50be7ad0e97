"""Benchmark: which parts get a plan (issue #14). One command:

    python bench/bench_corpus.py [--only corpus,peer,public,columns] [--match NAME,...] [--timeout 900] [--write]

Plans every mesh under ``../shared/meshes/`` (corpus, peer, public and the shared columns) with
default parameters in a fresh ``hollowprint plan`` process each, checks every plan with
``../shared/tools/check_plan.py --support``, slices the same mesh with PrusaSlicer (3-axis,
0.2 mm layers, supports at 45°, the file's orientation) in the same run, and prints a Markdown
table: mesh, faces, genus, outcome (planned / refused with the code), layers, segments (spec §2b), max tilt,
material saved, our support's share of the filament (spec §2c), plan seconds, checker,
PrusaSlicer's support share and seconds. ``--write``
appends the table, with the machine, its load and the date, to ``bench/RESULTS.md``.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_support import check_plan, prusa  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("HOLLOWPRINT_SHARED", ROOT.parent / "shared"))
#: files whose coordinates are not millimetres (the mesh READMEs say so), and the factor to mm
UNITS = {"torus.STL": "inch"}
SCALE = {"inch": 25.4}


def meshes(groups: list[str]) -> list[tuple[str, Path]]:
    base = SHARED / "meshes"
    out = []
    for g in groups:
        folder = base if g == "columns" else base / g
        for p in sorted(folder.iterdir()):
            if p.suffix.lower() in (".stl", ".obj", ".ply", ".off", ".3mf") and p.is_file():
                out.append((g, p))
    return out


def plan(mesh: Path, out: Path, timeout: float) -> dict:
    args = [sys.executable, "-m", "service.cli", "plan", str(mesh), "--out", str(out), "-q"]
    if mesh.name in UNITS:
        args += ["--param", f"units={UNITS[mesh.name]}"]
    t = time.perf_counter()
    try:
        r = subprocess.run(args, capture_output=True, text=True, cwd=ROOT, timeout=timeout)
        rc = r.returncode
        err_text = r.stderr
    except subprocess.TimeoutExpired:
        return {"outcome": f"timeout after {timeout:.0f} s", "wall": timeout}
    wall = time.perf_counter() - t
    try:
        rep = json.loads((out / "report.json").read_text())
    except (OSError, ValueError):
        return {"outcome": f"failed (exit {rc}): {err_text.strip()[-120:]}", "wall": wall}
    intake = {}
    try:
        intake = json.loads((out / "intake.json").read_text())
    except (OSError, ValueError):
        pass
    res = {"wall": wall, "rc": rc, "genus": intake.get("genus"), "faces": intake.get("faces")}
    if not rep.get("ok"):
        e = rep.get("error", {})
        res["outcome"] = f"refused: `{e.get('code')}`" if rc == 2 else f"internal failure (exit {rc}): `{e.get('code')}`"
        res["message"] = e.get("message", "")[:300]
        return res
    summary = check_plan(mesh, out / "layers.json")
    res.update(outcome="planned", layers=rep["sequence"]["layers"], tilt=rep["sequence"]["tilt_max_deg"],
               saved=100 * rep["volumes"]["material_saved"], checker=summary,
               orientation=rep.get("orientation", {}).get("mode"),
               noise=summary.get("overhang_noise_facets"),
               support=(rep.get("support") or {}).get("filament_share_pct", 0.0),
               segments=(rep.get("segments") or {}).get("count", 1))
    return res


def row(group: str, mesh: Path, r: dict, p: dict) -> str:
    chk = r.get("checker")
    chk_s = ("ok" if chk.get("ok") else "**violations** " + json.dumps({k: v for k, v in chk["violations"].items()
                                                                        if v})) if chk else "—"
    ps = (f"{100 * p['support_fraction']:.1f} % | {p['wall']:.1f}" if "error" not in p else f"{p['error'][:30]} | —")
    planned = r["outcome"] == "planned"
    tilt = f"{r['tilt']:.1f}°" if planned else "—"
    saved = f"{r['saved']:.1f} %" if planned else "—"
    ours = f"{r.get('support', 0.0):.2f} %" if planned else "—"
    segs = r.get("segments", 1) if planned else "—"
    return (f"| {group}/{mesh.name} | {r.get('faces', '—')} | {r.get('genus', '—')} | {r['outcome']} | "
            f"{r.get('layers', '—')} | {segs} | {tilt} | {saved} | {ours} | {r['wall']:.1f} | {chk_s} | {ps} |")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", default="corpus,peer,public,columns")
    ap.add_argument("--timeout", type=float, default=900.0, help="seconds per plan")
    ap.add_argument("--match", default="", help="only meshes whose file name contains one of these (comma-separated)")
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "corpus"))
    ap.add_argument("--no-prusa", action="store_true")
    ap.add_argument("--write", action="store_true", help="append the table to bench/RESULTS.md")
    a = ap.parse_args()
    out = Path(a.out)
    lines, results = [], []
    load0 = os.getloadavg()
    t0 = time.time()
    match = [m for m in a.match.split(",") if m]
    for group, mesh in meshes(a.only.split(",")):
        if match and not any(m in mesh.name for m in match):
            continue
        d = out / group / mesh.stem
        d.mkdir(parents=True, exist_ok=True)
        r = plan(mesh, d / "plan", a.timeout)
        p = {"error": "not run"} if a.no_prusa else prusa(mesh, d, 20, SCALE.get(UNITS.get(mesh.name, ""), 1.0))
        results.append({"mesh": f"{group}/{mesh.name}", **{k: v for k, v in r.items() if k != "checker"},
                        "checker_ok": (r.get("checker") or {}).get("ok"), "prusa": p})
        lines.append(row(group, mesh, r, p))
        print(lines[-1], flush=True)
    corpus = [x for x in results if x["mesh"].startswith("corpus/")]
    ok = [x for x in corpus if x["outcome"] == "planned" and x["checker_ok"]]
    head = ["| mesh | faces | genus | outcome | layers | segments | max tilt | material saved | our support | plan s "
            "| checker | PrusaSlicer support | PrusaSlicer s |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    ver = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "prusa-slicer"], capture_output=True, text=True).stdout
    title = (f"\n## {time.strftime('%Y-%m-%d')} — which parts get a plan: the corpus (issues #14, #15)\n\n"
             f"`python bench/bench_corpus.py {' '.join(sys.argv[1:])}` on {platform.node()} ({os.cpu_count()} cores, "
             f"{platform.platform()}), load {load0[0]:.2f} at the start, {time.time() - t0:.0f} s in all; "
             f"default parameters; PrusaSlicer {ver or 'n/a'} (0.2 mm, supports at 45°, 20 % infill).\n\n"
             f"**Corpus: {len(ok)} of {len(corpus)} plan with the checker's ok.**\n\n")
    text = title + "\n".join(head + lines) + "\n"
    print(text)
    (out / "results.json").write_text(json.dumps(results, indent=1))
    if a.write:
        with open(ROOT / "bench" / "RESULTS.md", "a") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
