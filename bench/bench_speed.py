"""Benchmark: a full plan against PrusaSlicer's slice of the same mesh (issue #16). One command:

    python bench/bench_speed.py [--runs 3] [--only columns,corpus] [--match NAME,...] [--jobs N] [--write]

For every shared column and every corpus mesh, ``hollowprint plan`` (default parameters, all
stages and artefacts, a fresh process each time) and PrusaSlicer (3-axis, 0.2 mm layers,
supports at 45°, 20 % infill) run alternately ``--runs`` times on the same mesh in one run.
A mesh whose first plan is refused is listed with its refusal and not repeated. Per mesh: the
median wall time of each, the median of the per-run ratios (ours / PrusaSlicer's) for the whole
plan and for the planner core (intake, skeleton, sequence), the median seconds of every stage,
and the peak resident memory of the plan's process tree (``wait4``: the planning process and
its pool workers, the largest of them). ``--write`` appends the table, with the machine, its load
before and after, and the date, to ``bench/RESULTS.md``. Timings are measurements of this
machine at this load, nothing in the test suite asserts them.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_corpus import SCALE, UNITS, meshes  # noqa: E402
from bench_support import prusa  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
STAGES = ("intake", "skeleton", "sequence", "verify", "hollow", "toolpath", "programs", "previews")
CORE = ("intake", "skeleton", "sequence")


def plan_once(mesh: Path, out: Path, jobs: int | None, timeout: float) -> dict:
    """One ``hollowprint plan`` in a fresh process: wall, stage seconds, peak RSS of the tree."""
    args = [sys.executable, "-m", "service.cli", "plan", str(mesh), "--out", str(out), "-q"]
    if mesh.name in UNITS:
        args += ["--param", f"units={UNITS[mesh.name]}"]
    if jobs is not None:
        args += ["--jobs", str(jobs)]
    t = time.perf_counter()
    proc = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = t + timeout
    while True:
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid:
            break
        if time.perf_counter() > deadline:
            proc.kill()
            _, status, usage = os.wait4(proc.pid, 0)
            return {"error": f"timeout after {timeout:.0f} s"}
        time.sleep(0.05)
    wall = time.perf_counter() - t
    proc.returncode = os.waitstatus_to_exitcode(status)
    err = proc.stderr.read().decode(errors="replace") if proc.stderr else ""
    try:
        rep = json.loads((out / "report.json").read_text())
    except (OSError, ValueError):
        return {"error": f"exit {proc.returncode}: {err.strip()[-160:]}"}
    if not rep.get("ok"):
        return {"error": f"refused: {rep.get('error', {}).get('code')}"}
    stages = {k: v["seconds"] for k, v in rep["timings"].items() if k in STAGES}
    return {"wall": wall, "stages": stages, "core": sum(stages.get(k, 0.0) for k in CORE),
            "peak_mb": usage.ru_maxrss / 1024.0, "layers": rep["sequence"]["layers"],
            "faces": rep.get("mesh", {}).get("faces")}


def bench_mesh(mesh: Path, out: Path, runs: int, jobs: int | None, timeout: float) -> dict:
    ours, theirs = [], []
    for k in range(runs):
        r = plan_once(mesh, out / f"plan_{k}", jobs, timeout)
        if "error" in r:
            return {"error": r["error"]}
        ours.append(r)
        p = prusa(mesh, out, 20, SCALE.get(UNITS.get(mesh.name, ""), 1.0))
        if "error" in p:
            return {"error": "PrusaSlicer: " + p["error"][:120]}
        theirs.append(p["wall"])
        print(f"  run {k + 1}: ours {r['wall']:.1f} s, PrusaSlicer {p['wall']:.1f} s", file=sys.stderr, flush=True)
    med = statistics.median
    return {"faces": ours[0]["faces"], "layers": ours[0]["layers"],
            "ours": med(r["wall"] for r in ours), "prusa": med(theirs),
            "ratio": med(r["wall"] / p for r, p in zip(ours, theirs)),
            "core_ratio": med(r["core"] / p for r, p in zip(ours, theirs)),
            "stages": {s: med(r["stages"].get(s, 0.0) for r in ours) for s in STAGES},
            "peak_mb": max(r["peak_mb"] for r in ours)}


def table(rows: list[tuple[str, dict]]) -> str:
    head = ("| mesh | faces | layers | ours s | PrusaSlicer s | ratio | core ratio | "
            + " | ".join(STAGES) + " | peak MB |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for name, r in rows:
        if "error" in r:
            lines.append(f"| {name} | — | — | {r['error']} |" + " — |" * (len(STAGES) + 5))
            continue
        lines.append(f"| {name} | {r['faces']} | {r['layers']} | {r['ours']:.1f} | {r['prusa']:.2f} | "
                     f"{r['ratio']:.1f}× | {r['core_ratio']:.2f}× | "
                     + " | ".join(f"{r['stages'][s]:.2f}" for s in STAGES) + f" | {r['peak_mb']:.0f} |")
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", default="columns,corpus")
    ap.add_argument("--match", default="", help="only meshes whose file name contains one of these (comma-separated)")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=None, help="hollowprint plan --jobs (default: its own default)")
    ap.add_argument("--timeout", type=float, default=1800.0, help="seconds per plan")
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "speed"))
    ap.add_argument("--write", action="store_true", help="append the table to bench/RESULTS.md")
    a = ap.parse_args()
    match = [m for m in a.match.split(",") if m]
    load0 = os.getloadavg()
    t0 = time.time()
    rows = []
    for group, mesh in meshes(a.only.split(",")):
        if match and not any(m in mesh.name for m in match):
            continue
        name = f"{group}/{mesh.name}"
        print(name, file=sys.stderr, flush=True)
        out = Path(a.out) / group / mesh.stem
        out.mkdir(parents=True, exist_ok=True)
        rows.append((name, bench_mesh(mesh, out, a.runs, a.jobs, a.timeout)))
    load1 = os.getloadavg()
    md = table(rows)
    print(md)
    if a.write:
        when = time.strftime("%Y-%m-%d", time.gmtime(t0))
        head = (f"\n### {when} — full plan against PrusaSlicer, `bench/bench_speed.py --runs {a.runs}"
                + (f" --only {a.only}" if a.only != "columns,corpus" else "")
                + (f" --match {a.match}" if a.match else "") + (f" --jobs {a.jobs}" if a.jobs else "") + "`\n\n"
                f"Machine: {platform.node()} ({os.cpu_count()} cores, {platform.platform()}), Python "
                f"{platform.python_version()}; load average {load0[0]:.2f} before, {load1[0]:.2f} after; "
                f"{(time.time() - t0) / 60:.0f} min in all. Medians of {a.runs} alternated runs; the ratio is "
                "the median of the per-run ratios; peak MB is the plan's process tree.\n\n")
        with open(ROOT / "bench" / "RESULTS.md", "a") as f:
            f.write(head + md + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
