"""The planner run stage by stage: intake → skeleton → sequence → verification → artefacts.

``plan_file`` is what ``hollowprint plan`` and the workers call. ``progress(stage, fraction,
message)`` is called often enough to drive a progress bar; every stage's wall time and the
process's peak memory are recorded in the report.
"""
from __future__ import annotations

import math
import os
import resource
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import numpy as np
from shapely.geometry.base import BaseGeometry

from . import artefacts
from .constants import SCHEMA_REPORT
from .errors import InfeasibleSequence, PlanError, TooLarge
from .gcode import write_gcode
from .hollow import APEX_AREA, HollowResult, hollow_layers
from .intake import Intake, intake_file
from .machine_config import MachineConfig
from .parallel import background
from .params import PlanParams
from .segments import SegmentPlan, assemble, layer_to, plan_segments, verify_segments
from .self_check import check_toolpath, verify_hollow
from .sequence import Layer, SequenceResult, plan_sequence
from .skeleton import Skeleton, extract_skeleton
from .support import INTERFACE_LAYERS, SupportPlan, first_layer_patches, plan_support, support_paths, verify_support
from .toolpath import LOOPS_SHARE, LayerLoops, filament_mass, plan_toolpath, print_time
from .toolpath_io import write_toolpath
from .toolpath_model import Move
from .ur5_program import build_ur5_program, nozzle_preflight, viewer_arm, write_ur5_program
from .verify import verify_layers
from .viewer_data import FILE_NAME as VIEWER_FILE
from .viewer_data import build_viewer_data, write_viewer_data

StageProgress = Callable[[str, float, str], None]
#: ``loops_mapper(materials, w1, progress) -> loops``: see :func:`plan_file`
LoopsMapper = Callable[[list[BaseGeometry], float, Callable[[float, str], None]], list[LayerLoops]]
STAGES = ("intake", "skeleton", "sequence", "verify", "hollow", "toolpath", "programs", "previews")


@dataclass
class PlanResult:
    intake: Intake
    skeleton: Skeleton
    layers: list[Layer]
    hollow: HollowResult
    report: dict
    files: dict[str, Path]


def _peak_mb() -> float:
    """The process's peak resident set size so far, MiB (never reset)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _reset_stage_peak() -> bool:
    """Reset the kernel's resident-set high-water mark (VmHWM) so that a stage's own peak can
    be read at its end. Linux only (``/proc/self/clear_refs`` value 5 touches nothing but the
    counter); False where that is not possible."""
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def _stage_peak_mb() -> float | None:
    """VmHWM in MiB: the peak resident set since the last :func:`_reset_stage_peak`."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024.0
    except (OSError, ValueError, IndexError):
        pass
    return None


def plan_file(mesh_path: str | Path, out_dir: str | Path, params: PlanParams | None = None,
              progress: StageProgress | None = None, machine: MachineConfig | None = None,
              loops_mapper: LoopsMapper | None = None, pool_map: Callable | None = None,
              loops_stream: Callable | None = None, preview_submit: Callable | None = None) -> PlanResult:
    """Plan a mesh file and write every artefact into ``out_dir``.

    On a planning error (bad input, infeasible sequence, failed preflight) ``report.json`` is
    still written, with ``ok: false`` and the error, before the error is raised.

    ``loops_mapper(materials, w1, progress) -> list[LayerLoops]``, if given, computes the toolpath
    stage's per-layer loops instead of the sequential :func:`planner.toolpath.layer_loops`:
    ``materials`` are the layers' materials (2-D shapely geometries in each layer's plane frame,
    mm), ``w1`` the bead width (mm), ``progress(fraction, message)`` drives the first part of the
    toolpath stage's bar; it must return one :class:`~planner.toolpath.LayerLoops` per material, in
    order, equal to ``layer_loops(materials, w1)``. The loops are independent per layer, so this is
    how the service fans the stage out: it sends layer ranges' WKB materials to workers that run
    :func:`planner.fanout.compute_chunk` and decodes their replies
    (:func:`planner.fanout.chunked_mapper` does this over any ``map``). The ordering and the moves
    are then assembled here, sequentially; the artefacts are byte-identical to a plan without it.

    ``pool_map(fn, *iterables)``, if given (an executor's ``map``, e.g.
    :class:`planner.parallel.LocalPool`), runs per-layer work of the hollowing on its workers
    (:func:`planner.hollow.slab_bands`); again the artefacts are the same as without it.

    ``loops_stream(n_layers, w1)``, if given (e.g. :meth:`planner.parallel.LocalPool.loops_stream`),
    returns an object whose ``add(i, material)`` the hollowing calls with each layer's final
    material and whose ``loops(materials, progress)`` then replaces ``loops_mapper`` (or None, to
    use it): the loops of finished layers are computed while the hollowing goes on. The same
    loops, so the same artefacts.

    ``preview_submit(fn, *args)``, if given (an executor's ``submit``, e.g. a
    :class:`planner.parallel.LocalPool`'s), draws the preview images on that executor as soon as the
    toolpath is done, while the programs are computed here (they need only the layers and the
    toolpath); the same images. If the plan fails before they are collected, they are waited
    for and removed.
    """
    params = params or PlanParams()
    machine = machine or MachineConfig()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    say = progress or (lambda stage, frac, msg: None)
    timings: dict[str, dict] = {}
    files: dict[str, Path] = {}

    stage_peaks = {"on": False}

    def stage(name):
        stage_peaks["on"] = _reset_stage_peak()
        t = time.perf_counter()
        say(name, 0.0, "started")
        return t

    def done(name, t0, msg="done"):
        timings[name] = {"seconds": round(time.perf_counter() - t0, 4), "peak_rss_mb": round(_peak_mb(), 1)}
        own = _stage_peak_mb() if stage_peaks["on"] else None
        if own is not None:
            timings[name]["stage_peak_rss_mb"] = round(own, 1)
        say(name, 1.0, msg)

    early_shots = None                 # the previews drawn by preview_submit, until collected
    try:
        t = stage("intake")
        intake = intake_file(str(mesh_path), params)
        done("intake", t, f"{intake.report['faces']} faces, volume {intake.report['volume']:.1f} mm³"
                          + ("; " + "; ".join(intake.warnings) if intake.warnings else ""))
        files["intake"] = _write(out, "intake", artefacts.intake_doc(intake))
        intake, sk, seq = _orient_and_sequence(intake, params, stage, done, say, timings)
        files["intake"] = _write(out, "intake", artefacts.intake_doc(intake))
        segplan: SegmentPlan | None = seq.stats.pop("segment_plan", None)
        layers = seq.layers
        if segplan is None:
            sk = _normalise_t(sk, layers)
        files["skeleton"] = _write(out, "skeleton", artefacts.skeleton_doc(sk))

        t = stage("verify")
        sp, scheck = SupportPlan.none(len(layers)), None
        if segplan is not None:
            seg_checks = verify_segments(segplan, params)
        else:
            supported = seq.stats.get("supported_layers", 0) > 0
            check = verify_layers(intake.part, layers, params, support=supported)
            overhang = check.pop("_overhang", None)
            if overhang is not None and overhang[0]:
                say("verify", 0.5, f"support under {len(overhang[0])} overhang patches")
                sp = plan_support(intake.part, layers, *overhang, params)
                scheck = verify_support(intake.part, layers, sp, *overhang, params)
        done("verify", t, "no violation" + (f"; support on {sp.stats['layers']} layers, "
                                            f"{sp.stats['volume_mm3']:.1f} mm³" if sp.any else "")
             + (f" in {len(segplan.segments)} segments" if segplan is not None else ""))

        t = stage("hollow")
        seg_meshes, stream = None, None
        if segplan is not None:
            asm = assemble(segplan, intake.part, params, seg_checks)
            layers, hol, hcheck, check = asm.layers, asm.hollow, asm.hcheck, asm.check
            seq.layers = layers
            seg_meshes = [(s.mesh, np.asarray(a["layers"], np.int64)) for s, a in zip(segplan.segments, asm.docs)]
        else:
            stream = None if loops_stream is None else loops_stream(len(layers), params.nozzle_diameter)
            hol = hollow_layers(intake.part, layers, params, map_fn=pool_map,
                                on_material=None if stream is None else stream.add)
            hcheck = verify_hollow(layers, hol, params)
        done("hollow", t, f"{params.hollow_mode}: {100 * hcheck['hollow_volume'] / intake.part.volume:.1f} % hollow, "
                          f"floor {hol.floor_layers}, roof {hol.roof_layers} layers")
        seg_docs = None if segplan is None else _write_segment_meshes(out, segplan, asm.docs, files)
        layers_doc = artefacts.layers_doc(intake, params, layers, [h.material for h in hol.layers],
                                          [h.region for h in hol.layers], support=sp.polygons if sp.any else None,
                                          segments=seg_docs)
        if sp.any:
            files["segment_0"] = artefacts.write_segment_mesh(out / artefacts.SEGMENT_MESH.format(0), intake.part)
        files["layers"] = _write(out, "layers", layers_doc)

        t = stage("toolpath")
        materials = [h.material for h in hol.layers]
        loops, share = None, 0.0
        if stream is not None:
            loops = stream.loops(materials, lambda f, m: say("toolpath", LOOPS_SHARE * f, m))
            share = LOOPS_SHARE
        elif loops_mapper is not None:
            loops = loops_mapper(materials, params.nozzle_diameter, lambda f, m: say("toolpath", LOOPS_SHARE * f, m))
            share = LOOPS_SHARE
        tp = plan_toolpath(layers, materials, params, loops=loops,
                           progress=lambda f, m: say("toolpath", share + (1.0 - share) * f, m),
                           support=[support_paths(sp, j, params) for j in range(len(layers))] if sp.any else None)
        tcheck = check_toolpath(tp, layers, hol, params, support=sp.polygons if sp.any else None)
        # the large artefacts are compressed on threads (-j N) while the next stage computes; their
        # errors still come in the order of a sequential run (_settle)
        tp_written = background(write_toolpath, tp, out)
        if preview_submit is not None:
            early_shots = preview_submit(partial(render_previews, toolpath=tp), layers_doc, out)
        done("toolpath", t, f"{len(tp)} moves, {tp.meta['loops']} loops, filament {tp.e.sum() / 1000:.2f} m")

        t = stage("programs")
        files["toolpath"] = None                       # its place in the report's list, filled below
        try:
            programs, prog = _programs(tp, layers, intake, machine, params, seg_meshes, files, out)
        finally:                                       # the write's failure comes first, as in one thread
            _settle(files, "toolpath", tp_written)
        done("programs", t, ", ".join(programs) or "none")

        t = stage("previews")
        ur5_written = None if prog is None else background(write_ur5_program, prog, out)
        shots = None
        try:
            shots = early_shots if early_shots is not None else \
                background(partial(render_previews, layers_doc, out, toolpath=tp))
            early_shots = None
            viewer_stats = {"material_saved_pct": 100 * hcheck["hollow_volume"] / intake.part.volume,
                            "print_time_s": print_time(tp), "filament_mm": float(tp.e.sum())}
            viewer = write_viewer_data(out / VIEWER_FILE,
                                       build_viewer_data(intake.part, layers, hol, tp, viewer_stats,
                                                         arm=None if prog is None else viewer_arm(prog)))
        finally:                                       # in the order of one thread: UR5 program, previews
            if ur5_written is not None:
                _settle(files, "ur5_program", ur5_written)
            if shots is not None:
                files.update({f"preview_{k}": v for k, v in shots.result().items()})
        files["viewer"] = viewer
        done("previews", t, "3 images, viewer data")
    except PlanError as exc:
        _write(out, "report", {"schema": SCHEMA_REPORT, "ok": False, "error": exc.to_dict(), "timings": timings,
                               "files": {k: v.name for k, v in files.items()}})
        raise
    finally:
        _discard(early_shots)          # drawn for a plan that failed after all (None once collected)

    report = build_report(intake, sk, layers, params, seq.stats, check, timings, hol=hol, hcheck=hcheck,
                          tp=tp, tcheck=tcheck, programs=programs, files=files, support=(sp, scheck),
                          segments=None if segplan is None else _segments_report(segplan, seg_docs))
    files["report"] = _write(out, "report", report)
    say("artefacts", 1.0, f"written to {out}")
    return PlanResult(intake, sk, layers, hol, report, files)


def render_previews(layers_doc: dict, out: Path, **kw) -> dict:
    """:func:`planner.previews.render_previews`, imported on first use: matplotlib is 0.8 s of a
    plan's start-up, which this moves onto the previews' own thread (``-j N``)."""
    from .previews import render_previews as render
    return render(layers_doc, out, **kw)


def _discard(shots) -> None:
    """Wait for previews drawn elsewhere for a plan that failed after all, and remove them (the
    report lists no images for it)."""
    if shots is None or shots.cancel():
        return
    try:
        paths = shots.result()
    except Exception:              # the plan's own error is the one reported
        return
    for p in paths.values():
        Path(p).unlink(missing_ok=True)


def _settle(files: dict, key: str, written) -> None:
    """``files[key]`` = the artefact a :func:`~planner.parallel.background` write returned, or its
    error raised (and no entry listed)."""
    try:
        files[key] = written.result()
    except BaseException:
        files.pop(key, None)
        raise


def _programs(tp, layers: list[Layer], intake: Intake, machine: MachineConfig, params: PlanParams,
              seg_meshes, files: dict, out: Path):
    """The programs stage: the A/C G-code (its nozzle preflight unless the UR5 runs it) and the
    UR5 program with its preflight. Returns (the report's ``programs``, the UR5 program or None);
    the UR5 program is written by the caller."""
    programs: dict = {}
    prog = gcode = col = None
    if "gcode" in machine.programs:
        # the nozzle against the plate and the part printed so far (every segment before): a
        # plate-frame check, the same for the A/C machine as for the UR5 (which runs it itself)
        col = None if "ur5" in machine.programs else nozzle_preflight(tp, layers, intake.part, machine.nozzle,
                                                                      segments=seg_meshes)
        files["gcode"] = out / "program.gcode"
        # formatted on a thread of its own (-j N) while the UR5 program is built
        gcode = background(write_gcode_atomic, tp, machine, params, files["gcode"])
        programs["gcode"] = {}
    if "ur5" in machine.programs:
        try:
            prog = build_ur5_program(tp, layers, intake.part, machine, segments=seg_meshes)
        except BaseException:
            if gcode is not None:
                gcode.result()                         # the G-code's failure comes first, as in one thread
            raise
        programs["ur5"] = prog.checks
    if gcode is not None:
        programs["gcode"] = gcode.result()
        if col is not None:
            programs["gcode"]["collision"] = col
    return programs, prog


#: orientation = auto tries at most this many candidates (each a skeleton and a sequence)
MAX_ORIENTATION_TRIES = 4
#: share of the sequence's search budget an orientation candidate after the first gets
LATER_EFFORT = 0.05
#: the run with support (spec §2c) does not re-plan earlier layers (no look-ahead, no steering):
#: it comes after the support-free runs failed, and tilting layers early for an overhang that
#: support will hold anyway would tilt the planes the support has to stand on
SUPPORT_EFFORT = 0.0
#: spec §2b: a closed part no orientation plans as one sequence is split into segments before any
#: support is considered
SEGMENTS = True


def _orient_and_sequence(intake: Intake, params: PlanParams, stage, done, say, timings: dict):
    """Skeleton and sequence in the first orientation candidate that plans (spec §2 "Orientation").

    Candidates come from intake in their order (the planar ones first); each gets a skeleton and
    a support-free sequence; an infeasible sequence moves on to the next. When none plans and
    ``support = minimal`` (spec §2c), the candidate tried whose vertical build overhangs least
    (intake's screen) is planned once more with support allowed where no direction is
    support-free. The candidates tried, and why each was kept or dropped, go into the intake
    report (``orientation_candidates``). When nothing plans, the first candidate's refusal is
    raised, naming the others' outcomes."""
    tried: list[dict] = []
    first_exc: PlanError | None = None
    first_k = 0
    n = len(intake.candidates) or 1
    clock = {"skeleton": 0.0, "sequence": 0.0}
    skeletons: dict[int, tuple] = {}

    def attempt(k: int, it: Intake, entry: dict, effort: float, support: bool, thin_first: bool = False):
        label = f"orientation {k + 1}/{n} ({entry['mode']})" if n > 1 else ""
        if support:
            label = (label + " with support").strip()
        t = time.perf_counter()
        if k not in skeletons:
            say("skeleton", 0.0, f"started {label}".strip())
            skeletons[k] = (it, extract_skeleton(it.part, samples=params.skeleton_samples, seed=params.seed))
        it, sk = skeletons[k]
        clock["skeleton"] += time.perf_counter() - t
        t = time.perf_counter()
        say("sequence", 0.0, f"started {label}".strip())
        try:
            return it, sk, label, plan_sequence(it.part, sk, params, effort=effort, support=support,
                                                thin_first=thin_first,
                                                progress=lambda f, m: say("sequence", f, f"{label}: {m}" if label else m))
        finally:
            clock["sequence"] += time.perf_counter() - t

    def keep(k, entry, it, sk, label, seq):
        tilt = max((math.degrees(math.acos(float(np.clip(L.normal[2], -1, 1)))) for L in seq.layers), default=0.0)
        sup = seq.stats.get("supported_layers", 0)
        entry.update(outcome="kept", layers=len(seq.layers), tilt_max_deg=round(tilt, 4),
                     reason=("no orientation tried plans as one sequence; in this one the part plans support-free "
                             f"in {seq.stats['segments']} segments" if seq.stats.get("segments") else
                             "no orientation tried plans support-free; this one overhangs least under a vertical "
                             f"build and plans with support under {sup} layers" if sup else
                             "the first candidate that plans" + (" (planar layers, no tilt)" if tilt < 1e-6 else "")))
        if sup:
            entry["supported_layers"] = sup
        it.report["orientation_candidates"] = tried
        timings["skeleton"] = {"seconds": round(clock["skeleton"], 4), "peak_rss_mb": round(_peak_mb(), 1)}
        say("skeleton", 1.0, f"single branch, length {sk.length:.1f} mm" if sk.guide == "curve" else
            f"no single-branch skeleton ({sk.info['guide_reason']}): t is the volume fraction")
        timings["sequence"] = {"seconds": round(clock["sequence"], 4), "peak_rss_mb": round(_peak_mb(), 1),
                               "orientations_tried": sum(e["outcome"] in ("kept", "refused") for e in tried)}
        say("sequence", 1.0, f"{len(seq.layers)} layers" + (f", {label}" if label else ""))
        return it, sk, seq

    for k in range(n):
        entry = {"candidate": k, **_cand_summary(intake.candidates[k] if intake.candidates else None)}
        if len([e for e in tried if e["outcome"] != "does_not_fit"]) >= MAX_ORIENTATION_TRIES:
            entry.update(outcome="not_tried", reason=f"only {MAX_ORIENTATION_TRIES} orientations are tried")
            tried.append(entry)
            continue
        try:
            it = intake.oriented(k)
        except TooLarge as exc:
            entry.update(outcome="does_not_fit", reason=exc.message)
            tried.append(entry)
            continue
        # the first candidate gets the whole search budget, the others a twentieth each
        effort = 1.0 if all(e["outcome"] == "does_not_fit" for e in tried) else LATER_EFFORT
        try:
            it, sk, label, seq = attempt(k, it, entry, effort, support=False)
        except InfeasibleSequence as exc:
            entry.update(outcome="refused", code=exc.code, reason=exc.message, layer=exc.details.get("layer"))
            tried.append(entry)
            if first_exc is None:
                first_exc, first_k = exc, k
            continue
        tried.append(entry)
        for j in range(k + 1, n):
            tried.append({"candidate": j, **_cand_summary(intake.candidates[j]), "outcome": "not_tried",
                          "reason": "an earlier candidate planned"})
        return keep(k, entry, it, sk, label, seq)
    if first_exc is None:
        raise TooLarge("the part fits the build volume in no orientation tried",
                       candidates=tried) from None
    it0 = skeletons[first_k][0]
    if SEGMENTS and not it0.part.virtual.any() and getattr(first_exc, "partial_layers", None):
        # spec §2b: no single sequence covers the part: split it into segments, in the first candidate
        entry = {**{key: e[key] for e in tried if e["candidate"] == first_k
                    for key in ("candidate", "mode", "down_in_file", "overhang_area_mm2") if key in e},
                 "segments": True}
        t = time.perf_counter()
        say("sequence", 0.0, "no single sequence: searching segments")
        try:
            segplan = plan_segments(it0.part, params, refusal=first_exc,
                                    progress=lambda f, m: say("sequence", f, f"segments: {m}"))
        except InfeasibleSequence as exc:
            entry.update(outcome="refused", code=exc.code, reason="segments: " + exc.message,
                         layer=exc.details.get("layer"))
            tried.append(entry)
        else:
            tried.append(entry)
            flat = [layer_to(L, sg.to_plate) for sg in segplan.segments for L in sg.layers]
            seq = SequenceResult(layers=flat, stats={"segment_plan": segplan, "segments": len(segplan.segments)})
            entry["segment_count"] = len(segplan.segments)
            _, sk0 = skeletons[first_k]
            return keep(first_k, entry, it0, sk0, f"{len(segplan.segments)} segments", seq)
        finally:
            clock["sequence"] += time.perf_counter() - t
    if params.support == "minimal":
        # spec §2c: support only where no direction is support-free, in the orientation that needs least
        refused = [e for e in tried if e["outcome"] == "refused"]
        best = min(refused, key=lambda e: (e.get("overhang_area_mm2", 0.0), e["candidate"]))
        entry = {**{key: best[key] for key in ("candidate", "mode", "down_in_file", "overhang_area_mm2") if key in best},
                 "support": True}
        try:
            it, sk, label, seq = attempt(best["candidate"], skeletons[best["candidate"]][0], entry, SUPPORT_EFFORT,
                                         support=True)
            if _round_bottom(it.part, seq.layers, params):
                # the first layer deposits overhangs support cannot stand under: lay it k_min thin
                entry["thin_first_layer"] = True
                it, sk, label, seq = attempt(best["candidate"], it, entry, SUPPORT_EFFORT, support=True,
                                             thin_first=True)
        except InfeasibleSequence as exc:
            entry.update(outcome="refused", code=exc.code, reason=exc.message, layer=exc.details.get("layer"))
            tried.append(entry)
        else:
            tried.append(entry)
            return keep(best["candidate"], entry, it, sk, label, seq)
    others = "; ".join(f"orientation {e['candidate'] + 1} ({e['mode']}){' with support' if e.get('support') else ''}: "
                       f"{e['outcome']}" + (f" at layer {e['layer']}" if e.get("layer") is not None else "")
                       for e in tried[1:])
    msg = first_exc.message + (f" [{len(tried)} orientations considered; {others}]" if len(tried) > 1 else "")
    err = InfeasibleSequence(msg, **first_exc.details, orientation_candidates=tried)
    raise err


def _write_segment_meshes(out: Path, segplan: SegmentPlan, docs: list[dict], files: dict) -> list[dict]:
    """Each segment's closed sub-mesh as a plan file (spec §3b); its ``segments`` entries."""
    seg_docs = []
    for s, a in zip(segplan.segments, docs):
        name = artefacts.SEGMENT_MESH.format(s.index)
        files[f"segment_{s.index}"] = artefacts.write_segment_mesh(out / name, s.mesh)
        seg_docs.append({**a, "mesh": name})
    return seg_docs


def _segments_report(segplan: SegmentPlan, docs: list[dict]) -> dict:
    """report.json's ``segments`` (spec §2b): each segment's base, layers and volume, and the search."""
    return {"count": len(segplan.segments),
            "list": [{"index": d["index"], "parent": d["parent"], "layers": d["layer_count"],
                      "first_layer": d["layers"][0], "last_layer": d["layers"][-1], "volume_mm3": d["volume"],
                      "base": {"origin": np.round(d["base"]["origin"], 6).tolist(),
                               "normal": np.round(d["base"]["normal"], 9).tolist()}, "mesh": d["mesh"]}
                     for d in docs],
            "search": segplan.stats,
            "note": "no single support-free sequence covers the part: it is printed in segments one after "
                    "another, each from a plane of the segment before (spec §2b)"}


def _round_bottom(part, layers: list[Layer], params: PlanParams) -> bool:
    """True when the first layer deposits too much of an overhang patch for support to hold it."""
    try:
        check = verify_layers(part, layers, params, support=True)
    except PlanError:
        return False
    patches, _, over_layer = check["_overhang"]
    return bool(first_layer_patches(patches, over_layer))


def _cand_summary(c: dict | None) -> dict:
    if c is None:
        return {"mode": "given"}
    out = {"mode": c["how"]["mode"], "down_in_file": (np.asarray(c["rotation"]).T @ [0.0, 0.0, -1.0]).round(6).tolist()}
    if "screen" in c:
        out["overhang_area_mm2"] = c["screen"]["area_mm2"]
    return out


def _write(out: Path, name: str, doc: dict) -> Path:
    path = out / f"{name}.json"
    artefacts.write_json(path, doc)
    return path


def write_gcode_atomic(tp, machine: MachineConfig, params: PlanParams, path: Path) -> dict:
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        st = write_gcode(tp, machine.ac.build(), params, tmp)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return st.to_dict()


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
    return Skeleton(points=pts, t=tt, length=sk.length * t_last, tck=sk.tck, info=info, guide=sk.guide)


def _support_report(sp: SupportPlan, scheck: dict | None, tp, tcheck: dict, params: PlanParams) -> dict:
    """report.json's ``support`` (spec §2c): volume and share of the filament, 0 when support-free."""
    e_all = float(tp.e.sum())
    e_sup = float(tp.e[tp.kind == int(Move.SUPPORT)].sum())
    doc = {"mode": params.support, "used": sp.any, "volume_mm3": tcheck.get("support_deposited_volume", 0.0),
           "envelope_mm3": float(sp.stats.get("volume_mm3", 0.0)),
           "filament_mm": e_sup, "filament_share_pct": 100.0 * e_sup / e_all if e_all > 0 else 0.0,
           "layers": sp.stats.get("layers", 0), "patches": sp.stats.get("patches", 0)}
    if sp.any:
        doc.update(density=params.support_density, interface_layers=INTERFACE_LAYERS,
                   thickness_min=sp.stats.get("thickness_min"), thickness_max=sp.stats.get("thickness_max"),
                   overhangs=sp.stats.get("overhangs", []), verification=scheck,
                   note="support only under the overhang patches no orientation tried and no direction prints "
                        "support-free; the rest of the part is support-free. volume_mm3: the support material "
                        "deposited (Eq. 14 beads); envelope_mm3: the space it fills at support_density")
    return doc


def build_report(intake, sk, layers, params, seq_stats, check, timings, *, hol, hcheck, tp, tcheck,
                 programs, files, support=None, segments: dict | None = None) -> dict:
    tilt = [math.degrees(math.acos(float(np.clip(L.normal[2], -1, 1)))) for L in layers]
    kmins = [L.k_min for L in layers]
    kmaxs = [L.k_max for L in layers]
    solid = intake.part.volume
    printed = hcheck["printed_volume"]
    e_total = float(tp.e.sum())
    hl = hcheck["per_layer"]
    tl = tcheck["per_layer"]
    warnings = list(intake.warnings) + tcheck.get("warnings", [])
    if hol.stats.get("solid_reason"):
        warnings.append(hol.stats["solid_reason"])
    return {
        "schema": SCHEMA_REPORT,
        "ok": True,
        "mesh": {"sha256": intake.sha256, "faces": intake.report["faces"], "volume": solid,
                 "open": intake.report["open"]},
        "warnings": warnings,
        "repairs": intake.report["repairs"],
        "skeleton": {"length": sk.length, "iterations": sk.info.get("iterations"), "guide": sk.guide,
                     **({"guide_reason": sk.info["guide_reason"]} if "guide_reason" in sk.info else {})},
        "orientation": {**intake.report.get("orientation", {}),
                        "candidates": intake.report.get("orientation_candidates", [])},
        "genus": intake.report.get("genus", 0),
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
        "hollowing": {"mode": hol.mode, "closed": hol.closed, "floor_layers": hol.floor_layers,
                      "roof_layers": hol.roof_layers, "apex_area_fraction": APEX_AREA, **hol.stats},
        "volumes": {"solid": solid, "layers_sum": check["volume_sum"], "relative_error": check["volume_rel_error"],
                    "hollow": hcheck["hollow_volume"], "printed": printed,
                    "material_saved": hcheck["hollow_volume"] / solid if solid > 0 else 0.0,
                    "deposited_beads": tcheck["deposited_volume"],
                    "deposited_rel_error": tcheck["deposited_rel_error"]},
        "material": {"filament_length_mm": e_total,
                     "filament_mass_g": filament_mass(e_total, params.filament_diameter),
                     "density_g_cm3": 1.24, "note": "mass for PLA; the solid print would need "
                     f"{filament_mass(e_total * solid / max(printed, 1e-9), params.filament_diameter):.1f} g"},
        "time": {"estimated_print_s": print_time(tp), "note": "move lengths over feeds, no acceleration"},
        "toolpath": {"moves": len(tp), **{k: v for k, v in tp.meta.items() if isinstance(v, (int, float, str))}},
        "programs": programs,
        "support": _support_report(*(support or (SupportPlan.none(len(layers)), None)), tp, tcheck, params),
        "segments": segments or {"count": 1},
        "verification": {"sequence": check, "hollow": {k: v for k, v in hcheck.items() if k != "per_layer"},
                         "toolpath": {k: v for k, v in tcheck.items() if k != "per_layer"}},
        "timings": timings,
        "files": {k: v.name for k, v in files.items()},
        "per_layer": [{"index": L.index, "t": L.t, "tilt_deg": tilt[j], "k_min": L.k_min, "k_max": L.k_max,
                       "volume": L.volume, "in_cone": L.cone_ok, "overhang_beyond_alpha_deg": L.overhang_worst_deg,
                       "supported": hl[j]["supported"], "support_overlap": hl[j]["support_overlap"],
                       "hollow_volume": hl[j]["hollow_volume"], "offset": hl[j]["offset"], "solid": hl[j]["solid"],
                       "r": hl[j]["r"], "moves": tl[j]["moves"], "bead_area_ratio": tl[j]["bead_area_ratio"]}
                      for j, L in enumerate(layers)],
    }
