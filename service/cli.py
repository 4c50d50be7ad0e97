"""The ``hollowprint`` command line: ``plan`` and ``inspect`` (service commands come later)."""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path


def _progress_printer(stream=sys.stderr):
    last = {"t": 0.0}

    def show(stage: str, frac: float, msg: str) -> None:
        now = time.monotonic()
        if stage == "sequence" and 0 < frac < 1 and now - last["t"] < 0.5:
            return
        last["t"] = now
        stream.write(f"[{stage:>9}] {100 * frac:5.1f}%  {msg}\n")
        stream.flush()
    return show


def cmd_plan(args) -> int:
    from planner.errors import PlanError
    from planner.machine_config import MachineConfig
    from planner.params import PlanParams
    from planner.pipeline import plan_file

    try:
        params = PlanParams.from_cli(args.param or [], args.params)
        machine = MachineConfig.from_file(args.machine)
        res = plan_file(args.mesh, args.out, params, progress=None if args.quiet else _progress_printer(),
                        machine=machine)
    except PlanError as exc:
        sys.stderr.write(f"hollowprint plan: error [{exc.code}]: {exc.message}\n")
        return 2 if exc.user_error else 3
    except KeyboardInterrupt:
        sys.stderr.write("hollowprint plan: interrupted\n")
        return 130
    except Exception as exc:          # a bug: say so plainly, keep the traceback for HOLLOWPRINT_DEBUG=1
        if os.environ.get("HOLLOWPRINT_DEBUG"):
            raise
        sys.stderr.write(f"hollowprint plan: internal error ({type(exc).__name__}: {exc}); "
                         "rerun with HOLLOWPRINT_DEBUG=1 for the traceback\n")
        return 3
    seq, vol = res.report["sequence"], res.report["volumes"]
    print(f"planned {len(res.layers)} layers (max tilt {seq['tilt_max_deg']:.2f}°) for {args.mesh}; "
          f"{res.report['hollowing']['mode']} hollowing saves {100 * vol['material_saved']:.1f} % of the material")
    print(f"artefacts in {Path(args.out).resolve()}:")
    for name, path in res.files.items():
        print(f"  {name:17s} {path.resolve()}")
    return 0


def cmd_inspect(args) -> int:
    d = Path(args.dir)
    try:
        report = json.loads((d / "report.json").read_text())
    except (OSError, ValueError) as exc:
        sys.stderr.write(f"hollowprint inspect: cannot read {d / 'report.json'}: {exc}\n")
        return 2
    print(f"plan in {d.resolve()}")
    if not report.get("ok", False):
        err = report.get("error", {})
        print(f"  FAILED    [{err.get('code')}] {err.get('message')}")
        for name, t in report.get("timings", {}).items():
            print(f"  time      {name:9s} {t['seconds']:.2f} s")
        return 1
    s, v, m = report["sequence"], report["volumes"], report.get("material", {})
    print(f"  mesh      sha256 {report['mesh']['sha256'][:16]}…  {report['mesh']['faces']} faces"
          f"{'  (open)' if report['mesh']['open'] else ''}")
    print(f"  layers    {s['layers']}  thickness {s['thickness_min']:.3f}–{s['thickness_max']:.3f} mm  "
          f"max tilt {s['tilt_max_deg']:.2f}°")
    print(f"  volume    solid {v['solid']:.1f} mm³  layers {v['layers_sum']:.1f} mm³ "
          f"({100 * v['relative_error']:.3f} % off)")
    if "hollowing" in report:
        h = report["hollowing"]
        print(f"  hollow    {h['mode']}: hollow {v['hollow']:.1f} mm³, printed {v['printed']:.1f} mm³, "
              f"saved {100 * v['material_saved']:.1f} %  (floor {h['floor_layers']}, roof {h['roof_layers']} layers)")
        print(f"  filament  {m['filament_length_mm'] / 1000:.2f} m, {m['filament_mass_g']:.1f} g; "
              f"beads {v['deposited_beads']:.1f} mm³ ({100 * v['deposited_rel_error']:+.2f} % of printed)")
        print(f"  time      estimated print {report['time']['estimated_print_s'] / 3600:.2f} h, "
              f"{report['toolpath']['moves']} moves")
        for name, info in report.get("programs", {}).items():
            desc = (f"{info['lines']} lines, A {info['a_range'][0]:.1f}…{info['a_range'][1]:.1f}°" if name == "gcode"
                    else f"{info['waypoints']} waypoints, preflight ok (min |sin q5| {info['min_wrist']:.2f}, "
                         f"max joint step {info['max_joint_step']:.3f} rad)")
            print(f"  program   {name}: {desc}")
    print(f"  check     {'ok' if report['ok'] else 'FAILED'}")
    for w in report.get("warnings", []):
        print(f"  warning   {w}")
    for name, t in report.get("timings", {}).items():
        print(f"  time      {name:9s} {t['seconds']:.2f} s  (peak {t['peak_rss_mb']:.0f} MB)")
    for name, f in report.get("files", {}).items():
        print(f"  file      {name:17s} {f}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="hollowprint", description="Support-free hollowed 3+2-axis print planning")
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("plan", help="plan a mesh and write the artefacts",
                       description="Plan MESH (STL, OBJ, PLY, OFF, 3MF) and write intake.json, skeleton.json, "
                                   "layers.json, the toolpath, program.gcode, the UR5 program, previews "
                                   "and report.json into --out.")
    p.add_argument("mesh")
    p.add_argument("--out", required=True, help="output folder (created)")
    p.add_argument("--param", action="append", metavar="NAME=VALUE",
                   help="a parameter of spec §3a, e.g. --param overhang_angle=40 (repeatable)")
    p.add_argument("--params", metavar="FILE", help="a JSON file of parameters (--param wins)")
    p.add_argument("--machine", metavar="FILE",
                   help="a JSON machine configuration (A/C machine, UR5 calibration, nozzle model); "
                        "see planner/machine_config.py for the fields")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(func=cmd_plan)
    i = sub.add_parser("inspect", help="summarise a plan folder")
    i.add_argument("dir")
    i.set_defaults(func=cmd_inspect)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
