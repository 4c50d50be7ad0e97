"""Service benchmark: job throughput with N workers, and status latency under load while
the workers plan.

    .venv/bin/python bench/bench_service.py [--workers 2] [--jobs 8] [--seconds 20]

Runs the real processes (``hollowprint serve --no-worker`` + N ``hollowprint worker``) on
the machine's PostgreSQL and Redis (``--db sqlite`` for the embedded database). The load
generator is ``wrk`` (Debian package) on loopback with an operator key (authentication on).
Memory: the summed proportional set size (PSS, so pages a worker shares with its forked
child count once) of the API's and each worker's process tree, sampled every 0.25 s: after
start, after a warm-up job, and the peak during the small jobs and during the big one.
Prints a JSON summary and writes ``bench/out/service-*.json``.
"""
from __future__ import annotations

import argparse
import json
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
import service_util as su  # noqa: E402


def wrk(url: str, key: str, seconds: int, connections: int) -> dict:
    out = subprocess.run(["wrk", "-t2", f"-c{connections}", f"-d{seconds}s", "--latency",
                          "-H", f"Authorization: Bearer {key}", url], capture_output=True, text=True, check=True).stdout
    res = {"rps": float(re.search(r"Requests/sec:\s+([\d.]+)", out).group(1))}
    for pct in ("50", "75", "90", "99"):
        m = re.search(rf"^\s+{pct}%\s+([\d.]+)(us|ms|s)\s*$", out, re.M)
        v = float(m.group(1)) * {"us": 1e-3, "ms": 1.0, "s": 1e3}[m.group(2)]
        res[f"p{pct}_ms"] = round(v, 2)
    bad = re.search(r"Non-2xx or 3xx responses: (\d+)", out)
    res["non_2xx"] = int(bad.group(1)) if bad else 0
    errs = re.search(r"Socket errors: (.*)", out)
    res["socket_errors"] = errs.group(1) if errs else ""
    return res


def _session_pids(sid: int) -> list[int]:
    pids = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                fields = (d / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[3]) == sid:             # field 6 of stat: the session id
                pids.append(int(d.name))
    return pids


def _pss_mb(pid: int) -> float:
    """Proportional set size (MiB): pages shared by a worker's forked children count once in total."""
    try:
        for line in Path(f"/proc/{pid}/smaps_rollup").read_text().splitlines():
            if line.startswith("Pss:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return 0.0


class MemSampler(threading.Thread):
    """Samples the summed PSS of each named process tree (a Proc is its own session) every 0.25 s."""

    def __init__(self, procs: dict[str, su.Proc]) -> None:
        super().__init__(daemon=True)
        self.procs = procs
        self.now = dict.fromkeys(procs, 0.0)
        self.peak = dict.fromkeys(procs, 0.0)
        self.stop_ev = threading.Event()

    def sample(self) -> dict[str, float]:
        for name, p in self.procs.items():
            v = sum(_pss_mb(pid) for pid in _session_pids(p.p.pid))
            self.now[name] = v
            self.peak[name] = max(self.peak[name], v)
        return dict(self.now)

    def reset_peak(self) -> None:
        self.peak = dict(self.now)

    def run(self) -> None:
        while not self.stop_ev.wait(0.25):
            self.sample()


def submit(c: httpx.Client, mesh: Path, seed: int) -> str:
    r = c.post("/v1/jobs", files={"file": (mesh.name, mesh.read_bytes())},
               data={"params": json.dumps({"skeleton_samples": 300, "seed": seed})})
    r.raise_for_status()
    return r.json()["id"]


def wait_all(c: httpx.Client, ids: list[str], timeout: float) -> dict[str, dict]:
    done: dict[str, dict] = {}
    deadline = time.monotonic() + timeout
    while len(done) < len(ids) and time.monotonic() < deadline:
        for jid in ids:
            if jid not in done:
                j = c.get(f"/v1/jobs/{jid}/status").json()
                if j["state"] in ("succeeded", "failed", "cancelled"):
                    done[jid] = c.get(f"/v1/jobs/{jid}").json()
        time.sleep(0.2)
    return done


def run(args) -> dict:
    if shutil.which("wrk") is None:
        raise SystemExit("wrk is needed: apt-get install wrk")
    tmp = Path(tempfile.mkdtemp(prefix="hp-bench-"))
    ctx = su.pg_database() if args.db == "pg" else None
    db_url = ctx.__enter__() if ctx else ""
    env = su.service_env(tmp / "data", **({"database_url": db_url, "broker_url": su.redis_url_for_test()}
                                           if args.db == "pg" else {}),
                         lease_seconds=30, progress_min_interval=0.5)
    api, url = su.start_api(env, tmp / "api.log", extra=("--api-processes", str(args.api_processes)))
    workers = []
    result: dict = {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "machine": platform.node(),
                    "cpus": __import__("os").cpu_count(), "python": platform.python_version(), "db": args.db,
                    "workers": args.workers, "nice": args.nice, "api_processes": args.api_processes,
                    "connections": args.connections}
    try:
        for i in range(args.workers):
            cmd = su.hollowprint("worker", "--concurrency", "1", "--log-level", "warning")
            if args.nice:
                cmd = ["nice", "-n", str(args.nice)] + cmd
            workers.append(su.Proc(cmd, env, tmp / f"w{i}.log"))
        key = su.create_key(env, "operator", "bench")
        small = su.tiny_column(tmp / "small.stl")
        big = su.tiny_column(tmp / "big.stl", height=30.0, radius=6.0)
        mem = MemSampler({"api": api, **{f"worker{i}": w for i, w in enumerate(workers)}})
        mem.start()
        with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {key}"}, timeout=60) as c:
            time.sleep(3.0)                        # the workers have started
            result["memory_started_mb"] = {k: round(v, 1) for k, v in mem.sample().items()}
            # warm-up: one job (imports, first plan) not counted
            wait_all(c, [submit(c, small, 999)], 300)
            result["memory_after_warmup_mb"] = {k: round(v, 1) for k, v in mem.sample().items()}
            mem.reset_peak()
            t0 = time.monotonic()
            ids = [submit(c, small, i) for i in range(args.jobs)]
            done = wait_all(c, ids, 900)
            wall = time.monotonic() - t0
            result["memory_peak_small_jobs_mb"] = {k: round(v, 1) for k, v in mem.peak.items()}
            ok = sum(1 for j in done.values() if j["state"] == "succeeded")
            result["throughput"] = {"jobs": args.jobs, "succeeded": ok, "wall_s": round(wall, 2),
                                    "jobs_per_min": round(60 * ok / wall, 2),
                                    "mesh": "5 mm straight column, 288 faces, 14 layers"}
            # latency while the workers plan bigger jobs
            busy = [submit(c, big, 100 + i) for i in range(args.workers * 8)]
            probe = busy[0]
            deadline = time.monotonic() + 120
            while c.get(f"/v1/jobs/{probe}/status").json()["state"] == "queued" and time.monotonic() < deadline:
                time.sleep(0.2)
            result["status_under_load"] = wrk(f"{url}/v1/jobs/{probe}/status", key, args.seconds, args.connections)
            result["detail_under_load"] = wrk(f"{url}/v1/jobs/{probe}", key, max(5, args.seconds // 2),
                                              args.connections)
            states = [c.get(f"/v1/jobs/{j}/status").json()["state"] for j in busy]
            result["busy_jobs_running_after"] = states.count("running")
            for j in busy:
                c.post(f"/v1/jobs/{j}/cancel")
        if args.big:
            # one big job (the bundled example column, 204 layers): its toolpath loops fan out
            with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {key}"}, timeout=60) as c:
                ex = ROOT / "planner" / "data" / "example_column.stl"
                mem.reset_peak()
                t0 = time.monotonic()
                r = c.post("/v1/jobs", files={"file": (ex.name, ex.read_bytes())})
                r.raise_for_status()
                job = wait_all(c, [r.json()["id"]], 900)[r.json()["id"]]
                result["big_job"] = {"mesh": "example_column.stl (12,480 faces)", "state": job["state"],
                                     "layers": (job.get("summary") or {}).get("layers"),
                                     "wall_s": round(time.monotonic() - t0, 2),
                                     "stage_seconds": {k: v.get("seconds") for k, v in job["stages"].items()},
                                     "memory_peak_mb": {k: round(v, 1) for k, v in mem.peak.items()}}
        if args.idle:
            for w in workers:
                w.stop()
            workers = []
            result["status_idle"] = wrk(f"{url}/v1/jobs/{probe}/status", key, args.seconds, args.connections)
    finally:
        if "mem" in locals():
            mem.stop_ev.set()
        for w in workers:
            w.stop()
        api.stop()
        if ctx:
            ctx.__exit__(None, None, None)
        shutil.rmtree(tmp, ignore_errors=True)
    return result


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--jobs", type=int, default=8)
    ap.add_argument("--seconds", type=int, default=20)
    ap.add_argument("--connections", type=int, default=16)
    ap.add_argument("--db", choices=["pg", "sqlite"], default="pg")
    ap.add_argument("--nice", type=int, default=0, help="nice level of the worker processes")
    ap.add_argument("--api-processes", type=int, default=1)
    ap.add_argument("--big", action="store_true", help="also plan the example column (fan-out of one job)")
    ap.add_argument("--idle", action="store_true", help="also measure status latency with no worker running")
    args = ap.parse_args()
    res = run(args)
    out = ROOT / "bench" / "out"
    out.mkdir(parents=True, exist_ok=True)
    (out / f"service-{args.db}-w{args.workers}-n{args.nice}-a{args.api_processes}.json").write_text(json.dumps(res, indent=2))
    print(json.dumps(res, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
