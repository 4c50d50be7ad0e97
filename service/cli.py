"""The ``hollowprint`` command line: ``plan``, ``inspect``, ``serve``, ``worker``, ``agent``, ``keys``."""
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
    from planner.parallel import default_jobs, local_pool, threads
    from planner.params import PlanParams
    from planner.pipeline import plan_file

    try:
        jobs = args.jobs if args.jobs is not None else default_jobs()
    except ValueError as exc:
        jobs, why = 0, str(exc)
    else:
        why = f"--jobs must be at least 1, got {jobs}"
    if jobs < 1:
        sys.stderr.write(f"hollowprint plan: error [bad_option]: {why}\n")
        return 2
    try:
        params = PlanParams.from_cli(args.param or [], args.params)
        machine = MachineConfig.from_file(args.machine)
        with local_pool(jobs) as pool, threads(jobs):
            res = plan_file(args.mesh, args.out, params, progress=None if args.quiet else _progress_printer(),
                            machine=machine, loops_mapper=None if pool is None else pool.loops_mapper,
                            pool_map=None if pool is None else pool.map,
                            loops_stream=None if pool is None else pool.loops_stream,
                            preview_submit=None if pool is None else pool.submit)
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
    sup = res.report.get("support", {})
    print(f"planned {len(res.layers)} layers (max tilt {seq['tilt_max_deg']:.2f}°) for {args.mesh}; "
          f"{res.report['hollowing']['mode']} hollowing saves {100 * vol['material_saved']:.1f} % of the material"
          + (f"; support under {sup['patches']} overhang patches no direction prints support-free, "
             f"{sup['filament_share_pct']:.1f} % of the filament" if sup.get("used") else "; support-free")
          + _segments_line(res.report))
    print(f"artefacts in {Path(args.out).resolve()}:")
    for name, path in res.files.items():
        print(f"  {name:17s} {path.resolve()}")
    return 0


def _segments_line(report: dict) -> str:
    seg = report.get("segments") or {}
    if seg.get("count", 1) <= 1:
        return ""
    return (f"; printed in {seg['count']} segments (" + ", ".join(
        f"{d['index']}: {d['layers']} layers" + (f" on segment {d['parent']}" if d["parent"] is not None else "")
        for d in seg["list"]) + ")")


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
        sup = report.get("support", {})
        print(f"  support   {'none: support-free' if not sup.get('used') else ''}"
              + (f"{sup['volume_mm3']:.1f} mm³ on {sup['layers']} layers under {sup['patches']} overhang patches, "
                 f"{sup['filament_share_pct']:.1f} % of the filament" if sup.get("used") else ""))
        seg = report.get("segments") or {}
        if seg.get("count", 1) > 1:
            for d in seg["list"]:
                base = d["base"]
                print(f"  segment   {d['index']}: {d['layers']} layers, {d['volume_mm3']:.1f} mm³, "
                      + ("on the plate" if d["parent"] is None else
                         f"on segment {d['parent']} at {base['origin']} (normal {base['normal']})") + f"  {d['mesh']}")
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
        own = f"stage peak {t['stage_peak_rss_mb']:.0f} MB, " if "stage_peak_rss_mb" in t else ""
        print(f"  time      {name:9s} {t['seconds']:.2f} s  ({own}process peak {t['peak_rss_mb']:.0f} MB)")
    for name, f in report.get("files", {}).items():
        print(f"  file      {name:17s} {f}")
    return 0


def _settings(args=None, **over):
    from pydantic import ValidationError

    from .settings import Settings
    try:
        return Settings(**{k: v for k, v in over.items() if v is not None})
    except ValidationError as exc:
        msgs = "; ".join(f"{'.'.join(map(str, e['loc'])) or 'settings'}: {e['msg']}" for e in exc.errors())
        raise SystemExit(f"hollowprint: invalid settings (HOLLOWPRINT_* environment): {msgs}") from None


def cmd_serve(args) -> int:
    from .serve import serve

    auth = False if args.no_auth else None
    settings = _settings(host=args.host, port=args.port, auth=auth, data_dir=args.data_dir)
    return serve(settings, worker=not args.no_worker, concurrency=args.concurrency, log_level=args.log_level,
                 api_processes=args.api_processes)


def cmd_worker(args) -> int:
    import logging

    from .db import migrate
    settings = _settings()
    logging.basicConfig(level=getattr(logging, args.log_level.upper(), logging.INFO),
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    migrate(settings.database_url)
    from worker.celery_app import app
    argv = ["worker", "-Q", args.queues, "-c", str(args.concurrency), "--loglevel", args.log_level.upper(),
            "-n", f"hollowprint-{os.getpid()}@%h", "--pool", args.pool]
    if settings.embedded_broker:
        argv += ["--without-gossip", "--without-mingle", "--without-heartbeat"]
    app.worker_main(argv)
    return 0


def cmd_opcua(args) -> int:
    import logging
    import signal
    import threading

    from .db import migrate
    from .opcua import OpcUaServer
    settings = _settings(**({"opcua_endpoint": args.endpoint} if args.endpoint else {}))
    if not settings.opcua_endpoint:
        raise SystemExit("hollowprint opcua: no endpoint: give --endpoint or set HOLLOWPRINT_OPCUA_ENDPOINT "
                         "(e.g. opc.tcp://0.0.0.0:4840)")
    logging.basicConfig(level=getattr(logging, args.log_level.upper(), logging.INFO),
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    for noisy in ("asyncua", "asyncua.common.xmlimporter"):
        logging.getLogger(noisy).setLevel(logging.ERROR)
    migrate(settings.database_url)
    server = OpcUaServer(settings).start_thread()
    print(f"hollowprint: OPC UA server at {settings.opcua_endpoint} (security {settings.opcua_security}), "
          f"{len(server.cells)} machines", flush=True)
    done = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: done.set())
    done.wait()
    server.stop()
    return 0


def cmd_keys(args) -> int:
    from .auth import assign_key, create_key, list_keys, revoke_key
    from .db import migrate
    from .errors import ServiceError
    settings = _settings()
    migrate(settings.database_url)
    try:
        if args.action == "create":
            key, rec = create_key(settings.database_url, args.name, args.role, machine_id=args.machine,
                                  pools=args.pool)
            print(key)
            bound = f", machine {rec.machine_id}" + (f" in {', '.join(rec.pools)}" if rec.pools else "") \
                if rec.machine_id else ""
            sys.stderr.write(f"created key {rec.id} ({rec.role}, {rec.name!r}{bound}); the key above is shown only once\n")
            if rec.role == "machine" and not rec.machine_id:
                sys.stderr.write("note: this machine key registers no machine until it is assigned one "
                                 f"(hollowprint keys assign {rec.id} --machine ID [--pool POOL])\n")
        elif args.action == "assign":
            rec = assign_key(settings.database_url, args.key_id, args.machine, args.pool)
            print(f"assigned {rec.id} ({rec.name!r}) machine {rec.machine_id}"
                  + (f" in pools {', '.join(rec.pools)}" if rec.pools else " (no pool)"))
        elif args.action == "revoke":
            rec = revoke_key(settings.database_url, args.key_id)
            print(f"revoked {rec.id} ({rec.role}, {rec.name!r}) at {rec.revoked_at.isoformat()}")
        else:
            for rec in list_keys(settings.database_url):
                state = f"revoked {rec.revoked_at:%Y-%m-%d %H:%M}" if rec.revoked_at else "active"
                bound = f"  [machine {rec.machine_id}{' in ' + ','.join(rec.pools) if rec.pools else ''}]" \
                    if rec.machine_id else ""
                print(f"{rec.id}  {rec.role:9s}  {state:24s}  {rec.created_at:%Y-%m-%d %H:%M}  {rec.name}{bound}")
    except ServiceError as exc:
        sys.stderr.write(f"hollowprint keys: error [{exc.code}]: {exc.message}\n")
        return 2
    return 0


def cmd_agent(args) -> int:
    import logging

    from machine_agent.config import AgentConfig, ConfigError
    logging.basicConfig(level=getattr(logging, args.log_level.upper(), logging.INFO),
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    try:
        cfg = AgentConfig.from_file(args.config)
        cfg.service.api_key()
    except ConfigError as exc:
        sys.stderr.write(f"hollowprint agent: {exc}\n")
        return 2
    if args.check:
        print(f"configuration ok: machine {cfg.service.machine_id} on {cfg.service.url}, robot {cfg.robot.host} "
              f"({cfg.robot.driver}), extruder {cfg.extruder.driver}")
        return 0
    from machine_agent.agent import NeedsRestart
    from machine_agent.runtime import build_agent
    agent = build_agent(cfg)
    try:
        agent.run_forever()
    except KeyboardInterrupt:
        agent.stop.set()
    except NeedsRestart as exc:
        logging.getLogger("hollowprint.agent").error("%s", exc)
        agent.journal.close()
        logging.shutdown()
        os._exit(75)            # EX_TEMPFAIL; skip interpreter teardown (ur_rtde threads of the old session)
    finally:
        agent.close()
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
    p.add_argument("-j", "--jobs", type=int, metavar="N",
                   help="processes for the per-layer work of the hollowing and the toolpath (default: "
                        "HOLLOWPRINT_PLAN_JOBS, else the cores available, at most 4; 1 keeps it all in this "
                        "process). The plan is the same byte for byte whatever N")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(func=cmd_plan)
    i = sub.add_parser("inspect", help="summarise a plan folder")
    i.add_argument("dir")
    i.set_defaults(func=cmd_inspect)

    sv = sub.add_parser("serve", help="run the HTTP API (and an embedded worker)",
                        description="Run the API. With no settings it needs no server: SQLite, a local artefact "
                                    "folder and a filesystem broker under HOLLOWPRINT_DATA_DIR (./hollowprint-data), "
                                    "with an embedded worker process. HOLLOWPRINT_DATABASE_URL, _BROKER_URL and "
                                    "_STORE_URL select PostgreSQL, Redis and S3; HOLLOWPRINT_OPCUA_ENDPOINT starts "
                                    "the OPC UA server beside the API, HOLLOWPRINT_MQTT_URL makes the workers "
                                    "publish job and machine state (docs/mes.md).")
    sv.add_argument("--host", help="bind address (default 127.0.0.1)")
    sv.add_argument("--port", type=int, help="port (default 8000)")
    sv.add_argument("--data-dir", help="root of the embedded defaults")
    sv.add_argument("--no-auth", action="store_true", help="keyless mode (refused unless bound to loopback)")
    sv.add_argument("--no-worker", action="store_true", help="do not start an embedded worker")
    sv.add_argument("--concurrency", type=int, default=1, help="plans at once in the embedded worker")
    sv.add_argument("--api-processes", type=int, default=1, help="HTTP server processes (default 1)")
    sv.add_argument("--log-level", default="info", choices=["debug", "info", "warning", "error"])
    sv.set_defaults(func=cmd_serve)

    w = sub.add_parser("worker", help="run a Celery worker that plans jobs",
                       description="Run a planning worker (Celery) with the settings of HOLLOWPRINT_* variables. "
                                   "Each worker also runs the reconciler (lost jobs, lost messages, webhooks, MQTT "
                                   "publishing, retention).")
    w.add_argument("--concurrency", type=int, default=1, help="worker processes (plans at once)")
    w.add_argument("--queues", default="plan,chunks", help="queues to consume (default plan,chunks)")
    w.add_argument("--pool", default="prefork", choices=["prefork", "solo", "threads"])
    w.add_argument("--log-level", default="info", choices=["debug", "info", "warning", "error"])
    w.set_defaults(func=cmd_worker)

    u = sub.add_parser("opcua", help="run the OPC UA server (OPC 40001-3 job orders) on its own",
                       description="Serve the registered robot cells as OPC 40001-3 machines: Store / StoreAndStart "
                                   "release a planned job to a cell, Pause / Resume / Abort command its print, "
                                   "JobOrderList mirrors its jobs (docs/mes.md). Security Basic256Sha256 with the "
                                   "API keys as users; HOLLOWPRINT_OPCUA_SECURITY=none on loopback only. "
                                   "hollowprint serve starts the same server when HOLLOWPRINT_OPCUA_ENDPOINT is set.")
    u.add_argument("--endpoint", help="opc.tcp://host:port[/path] (default HOLLOWPRINT_OPCUA_ENDPOINT)")
    u.add_argument("--log-level", default="info", choices=["debug", "info", "warning", "error"])
    u.set_defaults(func=cmd_opcua)

    a = sub.add_parser("agent", help="run the machine agent beside a UR5",
                       description="Claim jobs released to this machine from the service, verify them (sha256, "
                                   "schema, calibration, reach, speed, robot state) and execute them through "
                                   "ur_rtde, journalling every layer. See machine_agent/config.py for agent.toml.")
    a.add_argument("--config", required=True, help="agent.toml")
    a.add_argument("--check", action="store_true", help="validate the configuration and exit")
    a.add_argument("--log-level", default="info", choices=["debug", "info", "warning", "error"])
    a.set_defaults(func=cmd_agent)

    k = sub.add_parser("keys", help="create, list and revoke API keys",
                       description="Manage API keys in the database of HOLLOWPRINT_DATABASE_URL. Roles: submitter, "
                                   "operator, machine, admin.")
    ks = k.add_subparsers(dest="action", required=True)
    kc = ks.add_parser("create", help="create a key and print it (shown once)")
    kc.add_argument("--role", required=True, choices=["submitter", "operator", "machine", "admin"])
    kc.add_argument("--name", required=True, help="who or what uses the key")
    kc.add_argument("--machine", help="machine keys: the one machine id the key may register")
    kc.add_argument("--pool", action="append", help="machine keys: a pool it may register in (repeatable)")
    ka = ks.add_parser("assign", help="assign a machine key its machine id and pools (it registers only those)")
    ka.add_argument("key_id")
    ka.add_argument("--machine", required=True)
    ka.add_argument("--pool", action="append")
    ks.add_parser("list", help="list keys (ids, roles, state; never secrets)")
    kr = ks.add_parser("revoke", help="revoke a key by id")
    kr.add_argument("key_id")
    k.set_defaults(func=cmd_keys)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except BrokenPipeError:
        # the reader went away (``hollowprint inspect DIR | head``): stop quietly, as Unix tools do;
        # point stdout at /dev/null so the interpreter's final flush does not raise again
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141


if __name__ == "__main__":
    sys.exit(main())
