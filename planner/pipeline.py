"""The planner run stage by stage: intake → skeleton → sequence → verification → artefacts.

``plan_file`` is what ``hollowprint plan`` and the workers call. ``progress(stage, fraction,
message)`` is called often enough to drive a progress bar; every stage's wall time and the
process's peak memory are recorded in the report.
"""
from __future__ import annotations

import math
import resource
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from . import artefacts
from .constants import SCHEMA_REPORT
from .intake import Intake, intake_file
from .params import PlanParams
from .sequence import Layer, plan_sequence
from .skeleton import Skeleton, extract_skeleton
from .verify import verify_layers

StageProgress = Callable[[str, float, str], None]
STAGES = ("intake", "skeleton", "sequence", "verify", "artefacts")


@dataclass
class PlanResult:
    intake: Intake
    skeleton: Skeleton
    layers: list[Layer]
    report: dict
    files: dict[str, Path]


def _peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def plan_file(mesh_path: str | Path, out_dir: str | Path, params: Optional[PlanParams] = None,
              progress: Optional[StageProgress] = None) -> PlanResult:
    params = params or PlanParams()
    out = Path(out_dir)
    say = progress or (lambda stage, frac, msg: None)
    timings: dict[str, dict] = {}

    def stage(name):
        t = time.perf_counter()
        say(name, 0.0, "started")
        return t

    def done(name, t0, msg="done"):
        timings[name] = {"seconds": round(time.perf_counter() - t0, 4), "peak_rss_mb": round(_peak_mb(), 1)}
        say(name, 1.0, msg)

    t = stage("intake")
    intake = intake_file(str(mesh_path), params)
    done("intake", t, f"{intake.report['faces']} faces, volume {intake.report['volume']:.1f} mm³"
                      + ("; " + "; ".join(intake.warnings) if intake.warnings else ""))

    t = stage("skeleton")
    sk = extract_skeleton(intake.part, samples=params.skeleton_samples, seed=params.seed)
    done("skeleton", t, f"single branch, length {sk.length:.1f} mm")

    t = stage("sequence")
    seq = plan_sequence(intake.part, sk, params, progress=lambda f, m: say("sequence", f, m))
    layers = seq.layers
    sk = _normalise_t(sk, layers)
    done("sequence", t, f"{len(layers)} layers")

    t = stage("verify")
    check = verify_layers(intake.part, layers, params)
    done("verify", t, "no violation")

    t = stage("artefacts")
    out.mkdir(parents=True, exist_ok=True)
    files = {name: out / f"{name}.json" for name in ("intake", "skeleton", "layers", "report")}
    artefacts.write_json(files["intake"], artefacts.intake_doc(intake))
    artefacts.write_json(files["skeleton"], artefacts.skeleton_doc(sk))
    artefacts.write_json(files["layers"], artefacts.layers_doc(intake, params, layers))
    report = build_report(intake, sk, layers, params, seq.stats, check, timings)
    timings["artefacts"] = {"seconds": round(time.perf_counter() - t, 4), "peak_rss_mb": round(_peak_mb(), 1)}
    artefacts.write_json(files["report"], report)
    say("artefacts", 1.0, f"written to {out}")
    return PlanResult(intake, sk, layers, report, files)


def _normalise_t(sk: Skeleton, layers: list[Layer]) -> Skeleton:
    """Make D(1) the last layer's crossing: include the tip extension the last layers used."""
    if not layers:
        return sk
    t_last = layers[-1].t
    if abs(t_last - 1.0) < 1e-12 or t_last <= 0:
        return sk
    tt = np.linspace(0.0, 1.0, len(sk.t))
    pts = sk(tt * t_last)
    for L in layers:
        L.t = L.t / t_last
    info = dict(sk.info, tip_t=float(1.0 / t_last) if t_last > 1 else 1.0,
                note="t in (tip_t, 1] lies on the straight extension of the skeleton past the part's tip"
                if t_last > 1 else "the last layer crosses the skeleton before its tip")
    return Skeleton(points=pts, t=tt, length=sk.length * t_last, tck=sk.tck, info=info)


def build_report(intake, sk, layers, params, seq_stats, check, timings) -> dict:
    tilt = [math.degrees(math.acos(float(np.clip(L.normal[2], -1, 1)))) for L in layers]
    kmins = [L.k_min for L in layers]
    kmaxs = [L.k_max for L in layers]
    return {
        "schema": SCHEMA_REPORT,
        "ok": True,
        "mesh": {"sha256": intake.sha256, "faces": intake.report["faces"], "volume": intake.part.volume,
                 "open": intake.report["open"]},
        "warnings": intake.warnings,
        "repairs": intake.report["repairs"],
        "skeleton": {"length": sk.length, "iterations": sk.info.get("iterations")},
        "sequence": {
            "layers": len(layers),
            "tilt_max_deg": max(tilt) if tilt else 0.0,
            "tilt_last_deg": tilt[-1] if tilt else 0.0,
            "thickness_min": min(kmins) if kmins else None,
            "thickness_max": max(kmaxs) if kmaxs else None,
            "overhang_worst_beyond_alpha_deg": max((L.overhang_worst_deg for L in layers), default=-90.0),
            "lp_solves": seq_stats.get("lp_solves"),
            "backtracks": seq_stats.get("backtracks", 0),
        },
        "volumes": {"solid": intake.part.volume, "layers_sum": check["volume_sum"],
                    "relative_error": check["volume_rel_error"],
                    "printed": check["volume_sum"], "hollow": 0.0, "material_saved": 0.0,
                    "note": "hollowing is not computed yet: the printed volume is the solid volume"},
        "verification": check,
        "timings": timings,
        "per_layer": [{"index": L.index, "t": L.t, "tilt_deg": tilt[j], "k_min": L.k_min, "k_max": L.k_max,
                       "volume": L.volume, "in_cone": L.cone_ok, "overhang_beyond_alpha_deg": L.overhang_worst_deg}
                      for j, L in enumerate(layers)],
    }
