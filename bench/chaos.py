#!/usr/bin/env python3
"""Chaos run of the whole service: jobs flow in while its processes are killed, and at the end
nothing is lost, nothing is corrupt and no layer was printed twice.

    .venv/bin/python bench/chaos.py --minutes 10 --out bench/out/chaos

The run builds its own world and tears it down afterwards: a fresh PostgreSQL database, its
own ``redis-server`` (no persistence) on a free port, a data directory, API keys per role, the
API (``hollowprint serve --no-worker``), two Celery workers (``hollowprint worker``), the fake
UR controller (tests/fake_ur_controller.py, ``time_scale`` 200, under the inter-process lock
``/tmp/hollowprint-fake-ur.lock`` for the whole run: its ports are fixed) and one machine agent
(``hollowprint agent``, the real ``UrRtdeDriver``). Every process runs in its own session, so
SIGKILL takes its children too.

Until the time budget is spent, three threads act:

* a **submitter** posts a small, distinct mesh (a column of unique radius) every
  ``--submit-every`` s, each with its own ``Idempotency-Key`` (a retry after a connection error
  returns the first job), and now and then a bad upload that must get a 4xx;
* an **operator** releases every planned job to the machine (at most ``--backlog`` released or
  printing at a time) and resumes every interrupted job from its default layer, like a person
  at the web UI would;
* a **fault injector** waits a random ``--fault-min``..``--fault-max`` s and injects one fault,
  cycling through the kinds in shuffled rounds: SIGKILL a worker (the one running a plan when
  there is one) and start a new one; SIGKILL Redis and start it again on the same port (the
  queued messages are gone: the reconciler must re-send them); SIGKILL the API and start it
  again on the same port; SIGKILL the agent while it prints and start it again (the job must
  become ``interrupted``, the operator resumes it); pause a printing job and resume it.

A supervisor restarts any process that exits on its own (the agent exits with 75 when it
needs a fresh ur_rtde session) and records it. After the budget: a drain phase without faults
and without new releases (bounded by ``--drain-minutes``) and then the checks.

Definitions (states from service/models.py, transitions from service/jobs.py ALLOWED):

* **final** - a job never released: ``succeeded``, ``failed`` or ``cancelled`` (the planning
  finals, FINAL_PLANNING). A job released at least once: ``done``, ``cancelled``, or
  ``aborted`` with a reason in ``print_detail`` (a fault that waits for an operator; it is not
  resumed automatically). Everything else (queued, running, released, printing, interrupted)
  is not final.
* **lost** - an accepted submission (201/200 with a job id) whose job is missing from the
  final listing or not final after the drain; also reported: jobs in the listing that no
  accepted submission returned.
* **corrupt** - an artefact whose bytes, downloaded through the API, do not have the sha256
  (or size) the API lists; and a mesh artefact that is not the bytes uploaded.
* **double execution (journal)** - a layer with more than one ``layer_done`` in the agent's
  journal; for ``done`` jobs every layer must be done exactly once.
* **double execution (fake log)** - the fake controller logs every command. Its log is cut
  into *runs* (an agent run starts with ``setTcp``, the retract ``moveL`` and a ``moveJ``);
  each run's ``movePath``/``moveL`` commands are matched, in order, to the motions
  (machine_agent.motion.layer_motions of the job's ur5_program artefact, waypoints as ur_rtde
  sends them) of exactly one job, starting at the first motion of some layer. A layer counts
  as *executed* in a run when every one of its motions was completed (``motion_done``). A
  layer executed in two runs, or any motion repeated in a later run outside the layer where
  the earlier run stopped, is a double execution; a ``done`` job must show every layer
  executed exactly once. Motions repeated inside the cut layer are expected (a resume
  restarts the layer that was cut short) and are counted separately. A run that matches no
  job (or more than one) is reported.

* **aborted** - no robot fault is injected, so a job ending ``aborted`` is a finding too.
* **checkers** - both double-execution checks are run once more on a planted repeat (a second
  ``layer_done`` in a copy of the journal; a synthetic extra run of one layer in the fake's
  log) and must report it, so a pass is not a checker that sees nothing.

Also reported: every HTTP status the script received (any 5xx is a finding; connection errors
while the API is deliberately down are retried and counted apart, one while it is up is a
finding), tracebacks in the logs (a connection error logged by a worker during a Redis restart
or by the agent during an API restart is *explained*; any other one is a finding), unplanned
process exits, and the outcome of every agent kill (the job must become ``interrupted``).
Writes ``<out>/summary.json`` and ``<out>/summary.md``, keeps the process logs in
``<out>/logs`` and exits 1 when an invariant fails.
"""
from __future__ import annotations

import argparse
import collections
import fcntl
import gzip
import hashlib
import json
import os
import random
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import traceback
import uuid
from dataclasses import dataclass, field
from pathlib import Path

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT))

import meshgen  # noqa: E402
from service_util import (  # noqa: E402
    Proc,
    create_key,
    fake_ur_agent_toml,
    free_port,
    hollowprint,
    pg_database,
    service_env,
)

from machine_agent.config import AgentConfig  # noqa: E402
from machine_agent.driver import quantize_like_ur_rtde  # noqa: E402
from machine_agent.journal import Journal  # noqa: E402
from machine_agent.motion import PrintLoop, Travel, layer_motions  # noqa: E402
from machine_agent.program import load_program  # noqa: E402

FAKE = ROOT / "tests" / "fake_ur_controller.py"
LOCK_PATH = "/tmp/hollowprint-fake-ur.lock"
UR_PORTS = (29999, 30002, 30003, 30004)
MACHINE = "ur5-chaos"
PARAMS = {"skeleton_samples": 300}
UPLOAD_CAP = 4 * 1024 * 1024
EXPECTED_ARTEFACTS = {"mesh", "layers", "toolpath", "gcode", "ur5_program", "report"}
FAULT_KINDS = ("kill_worker", "restart_redis", "restart_api", "kill_agent", "pause")
PRINT_STATES = {"released", "printing", "done", "aborted", "interrupted"}
T0 = time.monotonic()


def now() -> float:
    return round(time.monotonic() - T0, 3)


def say(msg: str) -> None:
    print(f"[{now():8.1f}] {msg}", flush=True)


def port_open(port: int) -> bool:
    try:
        socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
        return True
    except OSError:
        return False


def wait_for(cond, timeout: float, what: str, step: float = 0.1) -> None:
    end = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > end:
            raise RuntimeError(f"timed out after {timeout:.0f} s waiting for {what}")
        time.sleep(step)


# ================================================================================ the world

class FakeUr:
    """The fake controller process (one per run; restarted only if it dies)."""

    def __init__(self, logs: Path, time_scale: float) -> None:
        self.logs, self.time_scale = logs, time_scale
        self.n = 0
        self.proc: subprocess.Popen | None = None
        self.log_paths: list[Path] = []

    def start(self) -> None:
        wait_for(lambda: not any(port_open(p) for p in UR_PORTS), 30, "the UR ports to be free")
        self.n += 1
        log = self.logs / f"fake-{self.n}.jsonl"
        self.log_paths.append(log)
        err = open(self.logs / f"fake-{self.n}.stderr", "w")
        self.proc = subprocess.Popen(
            [sys.executable, str(FAKE), "--log", str(log), "--faults", json.dumps({"time_scale": self.time_scale}),
             "--control-port", "0", "--parent-pid", str(os.getpid())],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=err, cwd=ROOT)
        err.close()

        def ready() -> bool:
            if self.proc.poll() is not None:
                raise RuntimeError(f"the fake controller exited with {self.proc.returncode}")
            return log.exists() and '"ready"' in log.read_text()[:4000] and all(port_open(p) for p in UR_PORTS)
        wait_for(ready, 30, "the fake controller to listen")

    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)


class World:
    """Every process of the run, started, killed and restarted under one lock."""

    def __init__(self, args, out: Path, tmp: Path, pg_url: str) -> None:
        self.args, self.out, self.tmp = args, out, tmp
        self.logs = out / "logs"
        self.redis_port = free_port()
        self.api_port = free_port()
        self.url = f"http://127.0.0.1:{self.api_port}"
        self.env = service_env(tmp / "data", database_url=pg_url, broker_url=f"redis://127.0.0.1:{self.redis_port}/0",
                               max_upload_bytes=UPLOAD_CAP)
        self.pg_url = pg_url
        self.lock = threading.RLock()
        self.api_down = threading.Event()          # set while the API is deliberately down
        self.incarnation: collections.Counter = collections.Counter()
        self.redis: Proc | None = None
        self.api: Proc | None = None
        self.workers: list[Proc | None] = [None, None]
        self.agent: Proc | None = None
        self.fake = FakeUr(self.logs, args.time_scale)
        self.keys: dict[str, str] = {}
        self.journal_path = tmp / "agent" / "journal.db"
        self.agent_cfg_path = tmp / "agent" / "agent.toml"
        self.unplanned: list[dict] = []
        self.stopping = False

    def _log(self, name: str) -> Path:
        self.incarnation[name] += 1
        return self.logs / f"{name}-{self.incarnation[name]}.log"

    # -- redis
    def start_redis(self) -> None:
        cmd = ["redis-server", "--port", str(self.redis_port), "--bind", "127.0.0.1", "--save", "",
               "--appendonly", "no", "--dir", str(self.tmp)]
        self.redis = Proc(cmd, self.env, self._log("redis"))

        def pong() -> bool:
            try:
                with socket.create_connection(("127.0.0.1", self.redis_port), timeout=0.5) as s:
                    s.sendall(b"PING\r\n")
                    return s.recv(64).startswith(b"+PONG")
            except OSError:
                return False
        wait_for(pong, 20, "redis-server")

    # -- API
    def start_api(self) -> None:
        self.api = Proc(hollowprint("serve", "--port", str(self.api_port), "--no-worker"), self.env, self._log("api"))

        def healthy() -> bool:
            if not self.api.alive():
                raise RuntimeError(f"the API exited:\n{self.api.tail()}")
            try:
                return httpx.get(self.url + "/healthz", timeout=1).status_code == 200
            except httpx.HTTPError:
                return False
        wait_for(healthy, 90, "the API", step=0.2)

    # -- workers
    def start_worker(self, i: int) -> None:
        self.workers[i] = Proc(hollowprint("worker", "--concurrency", "1", "--log-level", "info"), self.env,
                               self._log(f"worker{i}"))

    # -- agent
    def write_agent_config(self) -> None:
        d = self.agent_cfg_path.parent
        d.mkdir(parents=True, exist_ok=True)
        self.agent_cfg_path.write_text(fake_ur_agent_toml(self.url, MACHINE, self.keys["machine"],
                                                          self.journal_path, d / "work"))

    def start_agent(self) -> None:
        env = dict(os.environ)
        env["PYTHONUNBUFFERED"] = "1"
        self.agent = Proc([sys.executable, "-m", "service.cli", "agent", "--config", str(self.agent_cfg_path)], env,
                          self._log("agent"))

    # -- all of it
    def start_all(self) -> None:
        self.logs.mkdir(parents=True, exist_ok=True)
        self.start_redis()
        say(f"redis-server on port {self.redis_port}")
        for role in ("submitter", "operator", "machine"):      # the first one migrates the database
            self.keys[role] = create_key(self.env, role, f"chaos-{role}",
                                         **({"machine": MACHINE} if role == "machine" else {}))
        self.start_api()
        say(f"API on {self.url}")
        for i in range(2):
            self.start_worker(i)
        self.fake.start()
        say("fake UR controller ready")
        self.write_agent_config()
        self.start_agent()
        say("2 workers and the agent started")

    def procs(self) -> dict[str, Proc | None]:
        return {"redis": self.redis, "api": self.api, "worker0": self.workers[0], "worker1": self.workers[1],
                "agent": self.agent}

    def supervise_once(self) -> None:
        """Restart whatever died on its own (a supervisor's job), and record it."""
        with self.lock:
            if self.stopping:
                return
            for name, p in self.procs().items():
                if p is not None and not p.alive():
                    rc = p.p.returncode
                    self.unplanned.append({"t": now(), "process": name, "returncode": rc, "log": p.log.name,
                                           "tail": p.tail(15)})
                    say(f"supervisor: {name} exited on its own (rc {rc}); restarting")
                    p.stop()
                    if name == "redis":
                        self.start_redis()
                    elif name == "api":
                        self.api_down.set()
                        try:
                            self.start_api()
                        finally:
                            self.api_down.clear()
                    elif name.startswith("worker"):
                        self.start_worker(int(name[-1]))
                    else:
                        self.start_agent()
            if not self.fake.alive():
                self.unplanned.append({"t": now(), "process": "fake", "returncode": self.fake.proc.returncode})
                say("supervisor: the fake controller died; restarting it")
                self.fake.start()

    def stop_all(self) -> None:
        with self.lock:
            self.stopping = True
            for p in (self.agent, *self.workers, self.api, self.redis):
                if p is not None:
                    p.stop()
            self.fake.stop()


# ================================================================================ HTTP

class Recorder:
    """Every HTTP call's outcome, thread-safe."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.by_status: collections.Counter = collections.Counter()
        self.by_label: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
        self.server_errors: list[dict] = []
        self.conn_expected = 0
        self.conn_unexpected: list[dict] = []
        self.requests = 0

    def status(self, label: str, status: int, body: str) -> None:
        with self.lock:
            self.requests += 1
            self.by_status[str(status)] += 1
            self.by_label[label][str(status)] += 1
            if status >= 500:
                self.server_errors.append({"t": now(), "request": label, "status": status, "body": body[:800]})
                say(f"!! {status} on {label}: {body[:200]}")

    def conn_error(self, label: str, exc: Exception, expected: bool) -> None:
        with self.lock:
            if expected:
                self.conn_expected += 1
            else:
                self.conn_unexpected.append({"t": now(), "request": label, "error": f"{type(exc).__name__}: {exc}"[:300]})


class Api:
    """One thread's HTTP client for one role; retries connection errors (the API may be down)."""

    def __init__(self, world: World, rec: Recorder, role: str) -> None:
        self.world, self.rec, self.role = world, rec, role
        self.http = httpx.Client(base_url=world.url, timeout=60, trust_env=False,
                                 headers={"Authorization": f"Bearer {world.keys[role]}"} if role in world.keys else {})

    def close(self) -> None:
        self.http.close()

    def call(self, method: str, path: str, label: str | None = None, give_up_after: float = 180.0,
             **kw) -> httpx.Response:
        label = label or f"{method} {path}"
        end = time.monotonic() + give_up_after
        while True:
            down_before = self.world.api_down.is_set()
            try:
                r = self.http.request(method, path, **kw)
            except httpx.HTTPError as exc:
                expected = down_before or self.world.api_down.is_set()
                self.rec.conn_error(label, exc, expected)
                if time.monotonic() > end:
                    raise
                time.sleep(0.25 if expected else 1.0)
                continue
            self.rec.status(label, r.status_code, r.text if r.status_code >= 500 else "")
            return r

    def jobs(self) -> dict[str, dict]:
        out, cursor = {}, None
        while True:
            r = self.call("GET", "/v1/jobs", "GET /v1/jobs", params={"limit": 200, **({"cursor": cursor} if cursor else {})})
            if r.status_code != 200:
                raise RuntimeError(f"listing jobs: {r.status_code} {r.text[:300]}")
            d = r.json()
            out.update({j["id"]: j for j in d["data"]})
            cursor = d.get("next_cursor")
            if not cursor:
                return out


# ================================================================================ the actors

def column_stl(i: int) -> tuple[bytes, float, float]:
    """A distinct short column per job: the radius is unique (so its waypoints are), the
    height varies (9..12 layers); ~290 faces, plans in a few seconds."""
    r = 3.0 + 0.025 * (i % 60) + 0.0125 * (i // 60 % 2)
    h = 3.0 + 0.3 * (i % 5)
    m = meshgen.sweep(meshgen.straight_centreline(h, step=1.0), r, segments=24)
    return m.export(file_type="stl"), h, r


def bad_uploads(good: bytes) -> list[tuple[str, dict, str | None]]:
    """(what, request kwargs, role) of requests that must be refused with a 4xx."""
    rnd = random.Random(7)
    junk = bytes(rnd.getrandbits(8) for _ in range(3000))
    return [
        ("random bytes as STL", {"files": {"file": ("junk.stl", junk)}, "data": {"params": json.dumps(PARAMS)}},
         "submitter"),
        ("empty file", {"files": {"file": ("empty.stl", b"")}}, "submitter"),
        ("truncated STL", {"files": {"file": ("cut.stl", good[: len(good) // 2])}}, "submitter"),
        ("params not JSON", {"files": {"file": ("ok.stl", good)}, "data": {"params": "{skeleton_samples: 300"}},
         "submitter"),
        ("params of the wrong type", {"files": {"file": ("ok.stl", good)},
                                      "data": {"params": '{"skeleton_samples": "many"}'}}, "submitter"),
        ("unknown parameter", {"files": {"file": ("ok.stl", good)}, "data": {"params": '{"no_such_param": 1}'}},
         "submitter"),
        ("no file field", {"data": {"params": json.dumps(PARAMS)}}, "submitter"),
        ("upload over the cap", {"files": {"file": ("big.stl", b"\0" * (UPLOAD_CAP + 4096))}}, "submitter"),
        ("a machine key submitting", {"files": {"file": ("ok.stl", good)}}, "machine"),
        ("no API key", {"files": {"file": ("ok.stl", good)}}, None),
        ("machine JSON not an object", {"files": {"file": ("ok.stl", good)}, "data": {"machine": "[1, 2"}},
         "submitter"),
    ]


@dataclass
class Submission:
    n: int
    kind: str                     # good / bad
    what: str
    t: float
    key: str | None = None
    status: int | None = None
    job_id: str | None = None
    mesh_sha256: str | None = None
    error: str | None = None
    attempts: int = 0


class Run:
    """The shared state of the actors."""

    def __init__(self, args, world: World) -> None:
        self.args, self.world = args, world
        self.rec = Recorder()
        self.rnd = random.Random(args.seed)
        self.subs: list[Submission] = []
        self.subs_lock = threading.Lock()
        self.stop_submit = threading.Event()
        self.stop_faults = threading.Event()
        self.stop_operator = threading.Event()
        self.release_enabled = threading.Event()
        self.release_enabled.set()
        self.faults: list[dict] = []
        self.released: dict[str, float] = {}
        self.resumes: list[dict] = []
        self.unresumable: dict[str, str] = {}
        self.release_conflicts: list[dict] = []
        self.errors: list[str] = []
        self.latest: dict[str, dict] = {}

    # -- submitter
    def submitter(self) -> None:
        api = {role: Api(self.world, self.rec, role) for role in ("submitter", "machine")}
        api[None] = Api(self.world, self.rec, "anonymous")
        good_i = 0
        n = 0
        probe_stl = column_stl(0)[0]
        bads = bad_uploads(probe_stl)
        try:
            while not self.stop_submit.is_set():
                n += 1
                if self.args.bad_every and n % self.args.bad_every == 0:
                    what, kw, role = bads[(n // self.args.bad_every - 1) % len(bads)]
                    s = Submission(n, "bad", what, now())
                    try:
                        r = api[role].call("POST", "/v1/jobs", "POST /v1/jobs (bad)", **kw)
                        s.status = r.status_code
                        if r.status_code < 400:
                            s.job_id = r.json().get("id")
                            s.error = "a bad upload was accepted"
                    except httpx.HTTPError as exc:
                        s.error = f"gave up: {exc}"
                else:
                    stl, h, r_ = column_stl(good_i)
                    good_i += 1
                    s = Submission(n, "good", f"column h={h:.2f} r={r_:.4f}", now(), key=uuid.uuid4().hex,
                                   mesh_sha256=hashlib.sha256(stl).hexdigest())
                    try:
                        r = api["submitter"].call("POST", "/v1/jobs", "POST /v1/jobs",
                                                  files={"file": (f"col{good_i}.stl", stl)},
                                                  data={"params": json.dumps(PARAMS), "name": s.what},
                                                  headers={"Idempotency-Key": s.key})
                        s.status = r.status_code
                        if r.status_code in (200, 201):
                            s.job_id = r.json()["id"]
                        else:
                            s.error = r.text[:300]
                    except httpx.HTTPError as exc:
                        s.error = f"gave up: {exc}"
                with self.subs_lock:
                    self.subs.append(s)
                jitter = self.rnd.uniform(0.8, 1.2)
                self.stop_submit.wait(self.args.submit_every * jitter)
        except Exception:
            self.errors.append("submitter: " + traceback.format_exc())
            say("submitter crashed:\n" + traceback.format_exc())
        finally:
            for a in api.values():
                a.close()

    # -- operator
    def operator(self) -> None:
        api = Api(self.world, self.rec, "operator")
        try:
            while not self.stop_operator.is_set():
                try:
                    self.operate_once(api)
                except Exception:
                    self.errors.append("operator: " + traceback.format_exc())
                    say("operator round failed:\n" + traceback.format_exc())
                self.stop_operator.wait(1.0)
        finally:
            api.close()

    def operate_once(self, api: Api) -> None:
        jobs = api.jobs()
        self.latest = jobs
        backlog = sum(1 for j in jobs.values() if j["state"] in ("released", "printing", "interrupted"))
        if self.release_enabled.is_set():
            for j in sorted(jobs.values(), key=lambda j: j["created_at"]):
                if backlog >= self.args.backlog:
                    break
                if j["state"] != "succeeded" or j["id"] in self.released:
                    continue
                r = api.call("POST", f"/v1/jobs/{j['id']}/release", "POST /v1/jobs/{id}/release",
                             json={"machine": MACHINE})
                if r.status_code == 200:
                    self.released[j["id"]] = now()
                    backlog += 1
                elif r.status_code == 409 and r.json().get("error", {}).get("details", {}).get("state") == "released":
                    self.released[j["id"]] = now()       # a retry after the API died mid-request
                    backlog += 1
                else:
                    self.release_conflicts.append({"t": now(), "job": j["id"], "status": r.status_code,
                                                   "body": r.text[:300]})
        for j in jobs.values():
            if j["state"] != "interrupted" or j["id"] in self.unresumable:
                continue
            r = api.call("POST", f"/v1/jobs/{j['id']}/resume", "POST /v1/jobs/{id}/resume", json={})
            entry = {"t": now(), "job": j["id"], "layers_done": j["layers_done"], "status": r.status_code,
                     "reason": (j.get("print_detail") or {}).get("reason")}
            err = r.json().get("error", {}) if r.status_code == 409 else {}
            if err.get("code") == "resume_layer_uncertain":
                # the agent stopped during a layer's last motion: a person looks at the part; here
                # the fake controller's log stands for the look (did every motion of it complete?)
                k = int(err["details"]["uncertain_layer"])
                complete = self.robot_completed_layer(api, j["id"], k)
                entry.update(uncertain_layer=k, looked_complete=complete)
                r = api.call("POST", f"/v1/jobs/{j['id']}/resume", "POST /v1/jobs/{id}/resume",
                             json={"from_layer": k + 1 if complete else k})
                entry["status"] = r.status_code
                j = {**j, "layers_done": k + 1 if complete else k}
            if r.status_code == 200:
                self.resumes.append(entry)
                say(f"operator: resumed {j['id']} from layer {j['layers_done']} ({entry['reason']})")
            elif r.status_code == 409 and r.json().get("error", {}).get("details", {}).get("state") == "released":
                self.resumes.append(entry)
            else:
                entry["body"] = r.text[:400]
                self.unresumable[j["id"]] = r.text[:400]
                self.resumes.append(entry)
                say(f"!! operator: cannot resume {j['id']}: {r.status_code} {r.text[:200]}")

    def robot_completed_layer(self, api: Api, jid: str, layer: int) -> bool:
        """Whether the fake controller executed every motion of ``layer`` of ``jid`` to the end
        (the operator's look at the part after an uncertain stop)."""
        arts = api.call("GET", f"/v1/jobs/{jid}", "GET /v1/jobs/{id}").json()["artefacts"]
        art = next(a for a in arts if a["name"] == "ur5_program")
        prog = self.world.tmp / f"inspect-{jid}-{art['filename']}"
        prog.write_bytes(api.call("GET", art["url"], "GET /v1/jobs/{id}/artefacts/{name}").content)
        max_speed = AgentConfig.from_file(self.world.agent_cfg_path).motion.max_speed
        plans = {jid: job_motions(prog, max_speed)}
        per_job, _ = match_runs(self.world.fake.log_paths, plans)
        return completed_layers(per_job.get(jid, []), plans[jid])[layer] >= 1

    # -- faults
    def fault_injector(self) -> None:
        api = Api(self.world, self.rec, "operator")
        kinds: list[str] = []
        try:
            while not self.stop_faults.wait(self.rnd.uniform(self.args.fault_min, self.args.fault_max)):
                if not kinds:
                    kinds = list(FAULT_KINDS)
                    self.rnd.shuffle(kinds)
                kind = kinds.pop()
                t0, wall0 = now(), time.time()
                try:
                    detail = getattr(self, f"fault_{kind}")(api)
                except Exception:
                    detail = {"error": traceback.format_exc()[-1500:]}
                    self.errors.append(f"fault {kind}: " + traceback.format_exc())
                    say(f"fault {kind} failed:\n" + traceback.format_exc())
                if detail is None:                          # not applicable now (nothing printing): try later
                    kinds.insert(0, kind)
                    continue
                self.faults.append({"t": t0, "t_end": now(), "wall": wall0, "wall_end": time.time(), "kind": kind,
                                    **detail})
        finally:
            api.close()

    def _printing_job(self, api: Api, wait: float, min_layers: int = 1) -> dict | None:
        end = time.monotonic() + wait
        while time.monotonic() < end and not self.stop_faults.is_set():
            r = api.call("GET", "/v1/jobs", "GET /v1/jobs", params={"state": "printing"})
            if r.status_code == 200:
                js = [j for j in r.json()["data"] if j["layers_done"] >= min_layers]
                if js:
                    return js[0]
            time.sleep(0.3)
        return None

    def fault_kill_worker(self, api: Api) -> dict:
        """SIGKILL the worker running a plan (waits up to 30 s for one, else an idle one)."""
        w = self.world
        end = time.monotonic() + 30
        while time.monotonic() < end and not self.stop_faults.is_set() and not self._busy_workers():
            time.sleep(0.3)
        time.sleep(self.rnd.uniform(0.0, 2.0))              # somewhere inside the plan
        with w.lock:
            busy = self._busy_workers()
            i = busy[0] if busy else self.rnd.randrange(2)
            old = w.workers[i]
            say(f"FAULT kill_worker: worker{i} (pid {old.p.pid}{', running a plan' if busy else ', idle'})")
            old.kill9()
            old.stop()
            time.sleep(self.rnd.uniform(0.5, 3.0))
            w.start_worker(i)
        return {"worker": i, "was_busy": bool(busy)}

    def _busy_workers(self) -> list[int]:
        """Workers whose pool child runs a plan now (jobs.worker is host:pid of the child)."""
        import psycopg
        try:
            with psycopg.connect(self.world.pg_url.replace("postgresql+psycopg://", "postgresql://"),
                                 connect_timeout=3) as c:
                names = [r[0] for r in c.execute("SELECT worker FROM jobs WHERE state = 'running'")]
        except Exception as exc:
            say(f"could not read the running jobs' workers: {exc}")
            return []
        out = []
        for name in names:
            try:
                pid = int(str(name).rsplit(":", 1)[1])
                ppid = int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])
            except (ValueError, IndexError, OSError):
                continue
            out += [i for i, p in enumerate(self.world.workers) if p is not None and p.p.pid in (pid, ppid)]
        if names and not out:
            say(f"running jobs' workers {names} are not children of {[p.p.pid for p in self.world.workers if p]}")
        return out

    def fault_restart_redis(self, api: Api) -> dict:
        w = self.world
        with w.lock:
            down = self.rnd.uniform(1.0, 4.0)
            say(f"FAULT restart_redis: kill -9, down {down:.1f} s")
            w.redis.kill9()
            w.redis.stop()
            time.sleep(down)
            w.start_redis()
        return {"down_s": round(down, 2)}

    def fault_restart_api(self, api: Api) -> dict:
        w = self.world
        with w.lock:
            down = self.rnd.uniform(0.5, 3.0)
            say(f"FAULT restart_api: kill -9, down {down:.1f} s + start-up")
            w.api_down.set()
            t = time.monotonic()
            try:
                w.api.kill9()
                w.api.stop()
                time.sleep(down)
                w.start_api()
            finally:
                w.api_down.clear()
        return {"down_s": round(time.monotonic() - t, 2)}

    def fault_kill_agent(self, api: Api) -> dict | None:
        job = self._printing_job(api, wait=45.0)
        if job is None:
            return None
        w = self.world
        with w.lock:
            time.sleep(self.rnd.uniform(0.0, 1.5))
            say(f"FAULT kill_agent: while printing {job['id']} (layers_done {job['layers_done']} at the poll)")
            w.agent.kill9()
            w.agent.stop()
            time.sleep(self.rnd.uniform(0.5, 2.0))
            w.start_agent()
        # the restarted agent must report the job interrupted (the operator thread resumes it)
        t = time.monotonic()
        seen = None
        while time.monotonic() - t < 60:
            r = api.call("GET", f"/v1/jobs/{job['id']}", "GET /v1/jobs/{id}")
            if r.status_code == 200:
                st = r.json()["state"]
                if st != "printing":
                    seen = st
                    break
            time.sleep(0.2)
        tr = api.call("GET", f"/v1/jobs/{job['id']}/transitions", "GET /v1/jobs/{id}/transitions")
        became = [e for e in (tr.json() if tr.status_code == 200 else []) if e["to_state"] == "interrupted"]
        return {"job": job["id"], "layers_done_at_poll": job["layers_done"], "next_state": seen,
                "interrupted_after_s": round(time.monotonic() - t, 2) if seen else None,
                "interrupted_by": became[-1]["actor"] if became else None}

    def fault_pause(self, api: Api) -> dict | None:
        job = self._printing_job(api, wait=45.0, min_layers=0)
        if job is None:
            return None
        hold = self.rnd.uniform(2.0, 6.0)
        say(f"FAULT pause: {job['id']} for {hold:.1f} s")
        r1 = api.call("POST", f"/v1/jobs/{job['id']}/command", "POST /v1/jobs/{id}/command", json={"command": "pause"})
        time.sleep(hold)
        r2 = api.call("POST", f"/v1/jobs/{job['id']}/command", "POST /v1/jobs/{id}/command", json={"command": "resume"})
        return {"job": job["id"], "pause_status": r1.status_code, "resume_status": r2.status_code,
                "hold_s": round(hold, 2)}

    # -- supervisor
    def supervisor(self, stop: threading.Event) -> None:
        while not stop.wait(1.0):
            try:
                self.world.supervise_once()
            except Exception:
                self.errors.append("supervisor: " + traceback.format_exc())
                say("supervisor round failed:\n" + traceback.format_exc())


# ================================================================================ checks

def is_final(job: dict, released: bool) -> bool:
    st = job["state"]
    if not released and st not in PRINT_STATES:
        return st in ("succeeded", "failed", "cancelled")
    if st in ("done", "cancelled"):
        return True
    return st == "aborted" and bool((job.get("print_detail") or {}).get("reason"))


def check_artefacts(api: Api, jobs: dict[str, dict], subs: list[Submission], programs_dir: Path) -> dict:
    """Download every artefact of every job through the API and compare it with the listing."""
    by_job = {s.job_id: s for s in subs if s.job_id}
    checked, corrupt, missing, bytes_total = 0, [], [], 0
    programs: dict[str, Path] = {}
    for jid, j in sorted(jobs.items()):
        r = api.call("GET", f"/v1/jobs/{jid}", "GET /v1/jobs/{id}")
        if r.status_code != 200:
            corrupt.append({"job": jid, "what": f"detail {r.status_code}"})
            continue
        arts = r.json()["artefacts"]
        names = [a["name"] for a in arts]
        if len(names) != len(set(names)):
            corrupt.append({"job": jid, "what": f"duplicate artefact names {names}"})
        planned = j["state"] not in ("queued", "running", "failed", "cancelled") or j.get("summary")
        if planned and not EXPECTED_ARTEFACTS <= set(names):
            missing.append({"job": jid, "state": j["state"], "missing": sorted(EXPECTED_ARTEFACTS - set(names))})
        for a in arts:
            d = api.call("GET", a["url"], "GET /v1/jobs/{id}/artefacts/{name}")
            checked += 1
            if d.status_code != 200:
                corrupt.append({"job": jid, "artefact": a["name"], "what": f"download {d.status_code}"})
                continue
            sha = hashlib.sha256(d.content).hexdigest()
            bytes_total += len(d.content)
            if sha != a["sha256"] or len(d.content) != a["size"]:
                corrupt.append({"job": jid, "artefact": a["name"], "what": "sha256/size mismatch",
                                "listed": a["sha256"], "got": sha, "size": [a["size"], len(d.content)]})
            if a["name"] == "mesh" and jid in by_job and by_job[jid].mesh_sha256 not in (None, sha):
                corrupt.append({"job": jid, "artefact": "mesh", "what": "not the bytes uploaded"})
            if a["name"] == "ur5_program":
                p = programs_dir / f"{jid}-{a['filename']}"
                p.write_bytes(d.content)
                programs[jid] = p
    return {"checked": checked, "bytes": bytes_total, "corrupt": corrupt, "missing_expected": missing,
            "programs": programs}


def check_journal(journal_path: Path, jobs: dict[str, dict]) -> dict:
    if not journal_path.exists():
        return {"present": False, "double": [], "incomplete_done": [], "mismatch": [], "layers_done_total": 0}
    jn = Journal(journal_path)
    try:
        double, incomplete, mismatch, total, per_job = [], [], [], 0, {}
        for jid in sorted({e["job_id"] for e in jn.entries()}):
            times = jn.times_done(jid)
            per_job[jid] = times
            total += sum(times.values())
            twice = {k: v for k, v in times.items() if v > 1}
            if twice:
                double.append({"job": jid, "layers": twice})
            j = jobs.get(jid)
            if j is None:
                mismatch.append({"job": jid, "what": "in the journal but not in the service"})
                continue
            n = (j.get("summary") or {}).get("layers")
            if j["state"] == "done" and times != {k: 1 for k in range(n or 0)}:
                incomplete.append({"job": jid, "layers": n, "times_done": times})
            st = jn.state(jid)
            if j["state"] in ("done", "aborted") and st.layers_done != j["layers_done"]:
                mismatch.append({"job": jid, "what": f"service layers_done {j['layers_done']}, journal {st.layers_done}"})
        claims = collections.Counter(e["job_id"] for e in jn.entries() if e["kind"] == "claimed")
        return {"present": True, "double": double, "incomplete_done": incomplete, "mismatch": mismatch,
                "layers_done_total": total, "jobs": len(per_job), "claims": sum(claims.values()),
                "jobs_claimed_more_than_once": sum(1 for v in claims.values() if v > 1)}
    finally:
        jn.close()


@dataclass
class PlannedMotion:
    layer: int
    index: int                    # within the layer
    cmd: str                      # movePath / moveL
    poses: np.ndarray             # (k, 6) m / rad, as the controller receives them


@dataclass
class FakeRun:
    start_event: int
    motions: list[dict] = field(default_factory=list)      # {"cmd", "poses", "outcome"}
    preamble: list[str] = field(default_factory=list)


def job_motions(prog_path: Path, max_speed: float) -> list[PlannedMotion]:
    prog = load_program(prog_path)
    out = []
    for k in prog.layers:
        for i, m in enumerate(layer_motions(prog, int(k), max_speed)):
            if isinstance(m, Travel) and len(m.poses) == 1:
                out.append(PlannedMotion(int(k), i, "moveL", np.asarray(m.poses, float)))
            elif isinstance(m, (Travel, PrintLoop)):
                out.append(PlannedMotion(int(k), i, "movePath", quantize_like_ur_rtde(np.asarray(m.poses, float))))
    return out


def fake_runs(log_paths: list[Path]) -> tuple[list[FakeRun], dict]:
    """The agent runs in the fake's logs: setTcp, [moveL lift], moveJ, then the job's motions."""
    runs: list[FakeRun] = []
    stray = collections.Counter()
    n_events = 0
    for path in log_paths:
        cur: FakeRun | None = None
        in_preamble = False
        pending: dict | None = None
        with open(path) as f:
            for line in f:
                try:
                    e = json.loads(line)
                except json.JSONDecodeError:
                    continue
                n_events += 1
                ev = e.get("event")
                if ev in ("motion_done", "motion_stopped") and pending is not None and e.get("cmd") == pending["cmd"]:
                    pending["outcome"] = "done" if ev == "motion_done" else "stopped"
                    pending = None
                    continue
                if ev != "command" or e.get("source") != "rtde_control":
                    continue
                cmd = e.get("cmd")
                if cmd == "setTcp":
                    cur = FakeRun(n_events)
                    runs.append(cur)
                    in_preamble = True
                    pending = None
                    continue
                if cmd not in ("moveL", "moveJ", "movePath", "moveJ_IK", "moveL_FK", "servoL", "servoJ",
                               "speedL", "speedJ"):
                    continue
                if cur is None:
                    stray[cmd] += 1
                    continue
                if in_preamble:
                    cur.preamble.append(cmd)
                    if cmd == "moveJ":
                        in_preamble = False
                    pending = {"cmd": cmd, "outcome": None}     # the preamble's own completion is not tracked
                    continue
                if cmd == "movePath":
                    poses = np.array([w["pose"] for w in e["waypoints"]], float)
                elif cmd == "moveL":
                    poses = np.array([e["pose"]], float)
                else:
                    stray[cmd] += 1
                    continue
                pending = {"cmd": cmd, "poses": poses, "outcome": None}
                cur.motions.append(pending)
    return runs, {"events": n_events, "stray_motion_commands": dict(stray)}


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and np.allclose(a, b, rtol=1e-9, atol=1e-9)


def match_runs(log_paths: list[Path], plans: dict[str, list[PlannedMotion]]) -> tuple[dict, dict]:
    """The fake's runs matched to the jobs' planned motions: ``per_job`` (a job's runs in order,
    each with the (layer, motion, outcome) it executed) and what could not be matched."""
    runs, info = fake_runs(log_paths)
    starts = {jid: [i for i, m in enumerate(ms) if m.index == 0] for jid, ms in plans.items()}
    unmatched, ambiguous, diverged = [], [], []
    per_job: dict[str, list[dict]] = collections.defaultdict(list)     # runs of a job, in order
    for ri, run in enumerate(runs):
        if not run.motions:
            continue
        first = run.motions[0]
        cands = []
        for jid, ms in plans.items():
            for s in starts[jid]:
                m = ms[s]
                if m.cmd == first["cmd"] and _same(m.poses, first["poses"]):
                    cands.append((jid, s))
        full = []
        for jid, s in cands:
            ms = plans[jid]
            k = 0
            while k < len(run.motions) and s + k < len(ms) and ms[s + k].cmd == run.motions[k]["cmd"] \
                    and _same(ms[s + k].poses, run.motions[k]["poses"]):
                k += 1
            if k == len(run.motions):
                full.append((jid, s))
            else:
                diverged.append({"run": ri, "job": jid, "matched_motions": k, "run_motions": len(run.motions)})
        if not full:
            unmatched.append({"run": ri, "motions": len(run.motions), "first_cmd": first["cmd"],
                              "first_pose": first["poses"][0].tolist()})
            continue
        if len(full) > 1:
            ambiguous.append({"run": ri, "candidates": full})
            continue
        jid, s = full[0]
        ms = plans[jid]
        executed = [(ms[s + k].layer, ms[s + k].index, run.motions[k]["outcome"]) for k in range(len(run.motions))]
        per_job[jid].append({"run": ri, "start_layer": ms[s].layer, "executed": executed})
    return per_job, {**info, "runs": len(runs), "unmatched": unmatched, "ambiguous": ambiguous, "diverged": diverged}


def completed_layers(jruns: list[dict], ms: list[PlannedMotion]) -> collections.Counter:
    """layer -> how many of the job's runs executed every motion of it to the end."""
    n_in_layer = collections.Counter(m.layer for m in ms)
    done_layers: collections.Counter = collections.Counter()
    for jr in jruns:
        per_layer_done = collections.Counter(layer for layer, _i, out in jr["executed"] if out == "done")
        for layer, cnt in per_layer_done.items():
            if cnt == n_in_layer[layer]:
                done_layers[layer] += 1
    return done_layers


def check_fake_log(log_paths: list[Path], programs: dict[str, Path], jobs: dict[str, dict], max_speed: float) -> dict:
    plans = {jid: job_motions(p, max_speed) for jid, p in programs.items()}
    per_job, m = match_runs(log_paths, plans)
    info = {k: v for k, v in m.items() if k not in ("runs", "unmatched", "ambiguous", "diverged")}
    runs, unmatched, ambiguous, diverged = m["runs"], m["unmatched"], m["ambiguous"], m["diverged"]

    double, done_incomplete, partial_repeats, layers_executed = [], [], 0, 0
    for jid, jruns in per_job.items():
        done_layers = completed_layers(jruns, plans[jid])               # layer -> runs that completed all of it
        seen: dict[tuple[int, int], int] = {}                           # (layer, motion) -> last run index
        prev_last_layer = None
        for jr in jruns:
            for layer, i, _out in jr["executed"]:
                if (layer, i) in seen:
                    if layer == prev_last_layer:
                        partial_repeats += 1
                    else:
                        double.append({"job": jid, "layer": layer, "motion": i, "runs": [seen[(layer, i)], jr["run"]]})
                seen[(layer, i)] = jr["run"]
            prev_last_layer = jr["executed"][-1][0] if jr["executed"] else prev_last_layer
        layers_executed += len(done_layers)
        for layer, c in done_layers.items():
            if c > 1:
                double.append({"job": jid, "layer": layer, "what": f"layer executed completely in {c} runs"})
        j = jobs.get(jid, {})
        if j.get("state") == "done":
            n = (j.get("summary") or {}).get("layers") or 0
            if {k: done_layers.get(k, 0) for k in range(n)} != {k: 1 for k in range(n)}:
                done_incomplete.append({"job": jid, "layers": n,
                                        "not_once": {k: done_layers.get(k, 0) for k in range(n) if done_layers.get(k, 0) != 1}})
    printed_jobs = {jid for jid, j in jobs.items() if j["state"] == "done"}
    return {"log_files": [p.name for p in log_paths], **info, "runs": runs,
            "runs_matched": sum(len(v) for v in per_job.values()), "runs_unmatched": unmatched,
            "runs_ambiguous": ambiguous, "divergences": diverged[:20], "double": double,
            "done_not_exactly_once": done_incomplete, "motions_repeated_in_cut_layers": partial_repeats,
            "layers_executed": layers_executed, "jobs_with_runs": len(per_job),
            "printed_jobs_without_runs": sorted(printed_jobs - set(per_job))}


_TS = re.compile(r"^(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d),(\d{3}) ")
#: what a broker or API outage legitimately makes a process log with a traceback
_OUTAGE_EXC = re.compile(r"ConnectionError|ConnectionRefusedError|ConnectionResetError|OperationalError|"
                         r"TimeoutError|Connection closed by server|has no attribute 'connection_errors'|"
                         r"BrokenPipeError|ConnectError|ReadError|RemoteProtocolError")


def checker_self_test(tmp: Path, journal_path: Path, programs: dict[str, Path], jobs: dict[str, dict],
                      max_speed: float) -> dict:
    """Both double-execution checks must see a planted repeat: a second ``layer_done`` in a copy
    of the journal, and a synthetic extra run of one layer of a printed job in the fake's log."""
    out = {"journal_detects_a_repeated_layer": None, "fake_log_detects_a_repeated_layer": None}
    done = sorted(jid for jid, j in jobs.items() if j["state"] == "done" and jid in programs)
    if not done:
        return out
    jid = done[0]
    if journal_path.exists():
        copy = tmp / "journal-selftest.db"
        shutil.copy(journal_path, copy)
        for ext in ("-wal", "-shm"):
            if Path(str(journal_path) + ext).exists():
                shutil.copy(str(journal_path) + ext, str(copy) + ext)
        jn = Journal(copy)
        jn.append(jid, "layer_done", 1, token="planted")
        jn.close()
        r = check_journal(copy, jobs)
        out["journal_detects_a_repeated_layer"] = any(d["job"] == jid and 1 in d["layers"] for d in r["double"])
    ms = [m for m in job_motions(programs[jid], max_speed) if m.layer == 1]
    synth = tmp / "fake-selftest.jsonl"
    with open(synth, "w") as f:
        for rec in [{"event": "command", "source": "rtde_control", "cmd": "setTcp"},
                    {"event": "command", "source": "rtde_control", "cmd": "moveJ"}, {"event": "motion_done", "cmd": "moveJ"}]:
            f.write(json.dumps(rec) + "\n")
        for m in ms:
            rec = {"event": "command", "source": "rtde_control", "cmd": m.cmd}
            if m.cmd == "movePath":
                rec["waypoints"] = [{"pose": p.tolist()} for p in m.poses]
            else:
                rec["pose"] = m.poses[0].tolist()
            f.write(json.dumps(rec) + "\n" + json.dumps({"event": "motion_done", "cmd": m.cmd}) + "\n")
    return out | {"_synthetic_log": synth}


def tracebacks(logs: Path, faults: list[dict]) -> dict:
    """Every 'Traceback' in the process logs, with the exception line that ends it. A traceback
    is *explained* when it is a connection error logged by a worker during (or within 60 s
    after) a Redis restart, or by the agent during an API restart - Celery/kombu and httpx log
    those with a traceback and reconnect; every other one is *unexplained*."""
    windows = {"worker": [(f["wall"] - 2, f["wall_end"] + 60) for f in faults if f["kind"] == "restart_redis"],
               "agent": [(f["wall"] - 2, f["wall_end"] + 60) for f in faults if f["kind"] == "restart_api"]}
    out: dict[str, dict] = {}
    for p in sorted(logs.glob("*.log")):
        kind = re.sub(r"\d*-\d+\.log$", "", p.name)
        lines = p.read_text(errors="replace").splitlines()
        last_ts = None
        for i, line in enumerate(lines):
            m = _TS.match(line)
            if m:
                last_ts = time.mktime(time.strptime(m.group(1), "%Y-%m-%d %H:%M:%S")) + int(m.group(2)) / 1000
            if not line.startswith("Traceback (most recent call last)"):
                continue
            exc = ""
            for nxt in lines[i + 1:i + 400]:
                if nxt and not nxt.startswith((" ", "\t", "Traceback", "During handling", "The above exception")):
                    exc = nxt.strip()
                    break
            explained = bool(last_ts is not None and _OUTAGE_EXC.search(exc)
                             and any(a <= last_ts <= b for a, b in windows.get(kind, [])))
            k = out.setdefault(kind, {"count": 0, "explained": 0, "exceptions": collections.Counter(),
                                      "unexplained": [], "files": set()})
            k["count"] += 1
            k["explained"] += explained
            k["exceptions"][exc[:240]] += 1
            k["files"].add(p.name)
            if not explained:
                k["unexplained"].append({"file": p.name, "line": i + 1, "exception": exc[:400],
                                         "logged_at": time.strftime("%H:%M:%S", time.localtime(last_ts))
                                         if last_ts else None, "context": lines[max(0, i - 2):i + 1]})
    return {k: {"count": v["count"], "explained": v["explained"], "unexplained": v["unexplained"],
                "exceptions": dict(v["exceptions"].most_common()), "files": sorted(v["files"])}
            for k, v in out.items()}


def agent_log_stats(logs: Path) -> dict:
    pats = {"end_report_retried": "could not be reported; retrying", "lease_renewal_failed": "lease renewal failed",
            "progress_not_reported": "progress not reported", "service_unavailable": "service unavailable",
            "lease_lost_before_end": "the lease was lost before the end could be reported",
            "robot_reconnect": "reconnecting", "interrupted_at_start_up": ": interrupted at layer"}
    out = collections.Counter()
    for p in sorted(logs.glob("agent-*.log")):
        for line in p.read_text(errors="replace").splitlines():
            for k, pat in pats.items():
                if pat in line:
                    out[k] += 1
    return {k: out.get(k, 0) for k in pats}


# ================================================================================ report

def markdown(s: dict) -> str:
    j, p, h, inv = s["jobs"], s["printing"], s["http"], s["invariants"]
    tb_counts = ", ".join(f"{k}: {v['count']} ({v['explained']} explained by an outage)"
                          for k, v in s["tracebacks"].items()) or "none"
    lines = [
        f"# Chaos run {s['started']}", "",
        f"Command: `{s['command']}`", "",
        f"Duration: chaos {s['duration_s']:.0f} s, drain {s['drain_s']:.0f} s, total {s['total_s']:.0f} s "
        f"(seed {s['config']['seed']}, fault every {s['config']['fault_min']:g}–{s['config']['fault_max']:g} s, "
        f"submit every {s['config']['submit_every']:g} s, fake time_scale {s['config']['time_scale']:g})", "",
        "| jobs | count |", "|---|---|",
        f"| submissions (good + bad) | {j['submissions']} |",
        f"| good submissions | {j['good_submitted']} |",
        f"| accepted (201/200) | {j['accepted']} |",
        f"| bad uploads rejected 4xx | {j['rejected_4xx']} of {j['bad_submitted']} |",
        f"| done (printed) | {j['states'].get('done', 0)} |",
        f"| failed (planning) | {j['states'].get('failed', 0)} |",
        f"| aborted | {j['states'].get('aborted', 0)} |",
        f"| cancelled | {j['states'].get('cancelled', 0)} |",
        f"| planned, not released (backlog cap) | {j['succeeded_not_released']} |",
        f"| not final | {len(j['not_final'])} |",
        f"| lost | {len(s['lost_jobs'])} |", "",
        "| printing | count |", "|---|---|",
        f"| printed jobs (done) | {p['printed_jobs']} |",
        f"| layers printed (journal layer_done) | {p['layers_printed']} |",
        f"| layers executed (fake log: every motion of the layer completed) | {p['layers_executed_fake']} |",
        f"| agent runs on the controller | {p['runs']} |",
        f"| interrupted and resumed (jobs / resumes) | {p['interrupted_jobs']} / {p['resumes']} |",
        f"| motions repeated inside a cut layer (by design) | {p['motions_repeated_in_cut_layers']} |",
        f"| interrupt reasons | {', '.join(f'{k}: {v}' for k, v in p['interrupt_reasons'].items()) or '-'} |",
        f"| agent: end of a run re-reported after a failure | {s['agent_log']['end_report_retried']} |", "",
        "| faults | count |", "|---|---|",
        *[f"| {k} | {v} |" for k, v in s["faults"]["counts"].items()],
        f"| unplanned process exits | {len(s['unplanned_exits'])} |", "",
        "| checks | result |", "|---|---|",
        f"| HTTP requests | {h['requests']} ({', '.join(f'{k}: {v}' for k, v in sorted(h['by_status'].items()))}) |",
        f"| 5xx responses | {len(h['server_errors'])} |",
        f"| connection errors: API deliberately down (retried) / while up | {h['conn_errors_expected']} / "
        f"{len(h['conn_errors_unexpected'])} |",
        f"| artefacts downloaded and checked | {s['artefacts']['checked']} ({s['artefacts']['bytes'] / 2**20:.1f} MiB) |",
        f"| corrupt artefacts | {len(s['artefacts']['corrupt'])} |",
        f"| missing expected artefacts | {len(s['artefacts']['missing_expected'])} |",
        f"| double executions: journal | {len(s['journal']['double']) + len(s['journal']['incomplete_done'])} |",
        f"| double executions: fake log | {len(s['fake_log']['double']) + len(s['fake_log']['done_not_exactly_once'])} |",
        f"| fake-log runs unmatched / ambiguous | {len(s['fake_log']['runs_unmatched'])} / "
        f"{len(s['fake_log']['runs_ambiguous'])} |",
        f"| tracebacks in logs | {tb_counts} |", "",
        "Invariants: " + ", ".join(f"{k} {'ok' if v else 'FAILED'}" for k, v in inv.items()), "",
        f"**{'PASS' if s['ok'] else 'FAIL'}**",
    ]
    if s["tracebacks"]:
        lines += ["", "Tracebacks (exception lines; explained = a connection error during a Redis/API restart):"]
        for k, v in s["tracebacks"].items():
            for exc, n in v["exceptions"].items():
                lines.append(f"- {k}: {n}× `{exc}`")
            for u in v["unexplained"]:
                lines.append(f"- **unexplained** {u['file']}:{u['line']} at {u['logged_at']}: `{u['exception']}`")
    if s["http"]["server_errors"]:
        lines += ["", "5xx responses:"] + [f"- t={e['t']} {e['request']}: {e['status']} `{e['body'][:200]}`"
                                           for e in s["http"]["server_errors"]]
    if s["lost_jobs"]:
        lines += ["", "Lost jobs: " + ", ".join(f"{x['job']} ({x['why']})" for x in s["lost_jobs"])]
    fl, jr = s["fake_log"], s["journal"]
    problems = fl["double"] + fl["done_not_exactly_once"] + fl["runs_unmatched"] + fl["runs_ambiguous"] \
        + jr["double"] + jr["incomplete_done"] + jr["mismatch"] + s["artefacts"]["corrupt"] \
        + s["artefacts"]["missing_expected"]
    if problems:
        lines += ["", "Findings of the checks:"] + [f"- `{json.dumps(x, default=str)[:400]}`" for x in problems[:40]]
    lines += ["", "Faults (t = seconds since the start of the run):"]
    for f in s["faults"]["log"]:
        extra = {k: v for k, v in f.items() if k not in ("t", "t_end", "wall", "wall_end", "kind")}
        lines.append(f"- t={f['t']:.0f}–{f['t_end']:.0f} s {f['kind']} {json.dumps(extra, default=str)[:200]}")
    if j["not_final"]:
        lines += ["", "Not final: " + ", ".join(f"{x['job']} ({x['state']})" for x in j["not_final"])]
    if j["failed_codes"]:
        lines += ["", "Failed plans by code: " + ", ".join(f"{k}: {v}" for k, v in j["failed_codes"].items())]
    if j["aborted_reasons"]:
        lines += ["", "Aborted by reason: " + ", ".join(f"{k}: {v}" for k, v in j["aborted_reasons"].items())]
    return "\n".join(lines) + "\n"


# ================================================================================ main

def take_lock(wait_s: float):
    lock = open(LOCK_PATH, "a+")
    end = time.monotonic() + wait_s
    told = False
    while True:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return lock
        except BlockingIOError:
            if not told:
                say(f"waiting for {LOCK_PATH} (the test suite's fake controller holds the UR ports)")
                told = True
            if time.monotonic() > end:
                raise SystemExit(f"could not get {LOCK_PATH} within {wait_s:.0f} s") from None
            time.sleep(0.5)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--minutes", type=float, default=10.0, help="chaos phase length")
    ap.add_argument("--drain-minutes", type=float, default=6.0, help="bound of the drain phase after it")
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "chaos"))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--submit-every", type=float, default=10.0, help="s between submissions (±20 %%)")
    ap.add_argument("--bad-every", type=int, default=4, help="every n-th submission is a bad upload (0: none)")
    ap.add_argument("--fault-min", type=float, default=8.0)
    ap.add_argument("--fault-max", type=float, default=25.0)
    ap.add_argument("--backlog", type=int, default=3, help="jobs released/printing at a time")
    ap.add_argument("--time-scale", type=float, default=200.0, help="the fake controller's motion speed-up")
    ap.add_argument("--lock-wait", type=float, default=1800.0, help="s to wait for the fake controller's lock")
    ap.add_argument("--keep-world", action="store_true", help="keep the temporary data directory")
    args = ap.parse_args(argv)
    out = Path(args.out).resolve()
    if (out / "logs").exists():
        shutil.rmtree(out / "logs")
    (out / "logs").mkdir(parents=True, exist_ok=True)
    cmdline = " ".join([".venv/bin/python", "bench/chaos.py", *(argv if argv is not None else sys.argv[1:])])
    started = time.strftime("%Y-%m-%d %H:%M:%S")
    lock = take_lock(args.lock_wait)
    tmp = Path(tempfile.mkdtemp(prefix="hp-chaos-"))
    say(f"world in {tmp}, logs in {out / 'logs'}")
    try:
        with pg_database() as pg_url:
            world = World(args, out, tmp, pg_url)
            try:
                world.start_all()
                summary = run_and_check(args, world, out, tmp, cmdline, started)
            finally:
                world.stop_all()
    finally:
        fcntl.flock(lock, fcntl.LOCK_UN)
        lock.close()
        if not args.keep_world:
            shutil.rmtree(tmp, ignore_errors=True)
    md = markdown(summary)
    (out / "summary.md").write_text(md)
    print()
    print(md)
    return 0 if summary["ok"] else 1


def run_and_check(args, world: World, out: Path, tmp: Path, cmdline: str, started: str) -> dict:
    run = Run(args, world)
    sup_stop = threading.Event()
    threads = {"submitter": threading.Thread(target=run.submitter, name="submitter", daemon=True),
               "operator": threading.Thread(target=run.operator, name="operator", daemon=True),
               "faults": threading.Thread(target=run.fault_injector, name="faults", daemon=True),
               "supervisor": threading.Thread(target=run.supervisor, args=(sup_stop,), name="supervisor", daemon=True)}
    t_start = time.monotonic()
    for t in threads.values():
        t.start()
    budget = args.minutes * 60
    while time.monotonic() - t_start < budget:
        time.sleep(min(10.0, max(0.1, budget - (time.monotonic() - t_start))))
        states = collections.Counter(j["state"] for j in run.latest.values())
        say(f"status: {dict(states)}; faults {len(run.faults)}; 5xx {len(run.rec.server_errors)}")
    say("time budget spent: no more submissions and faults; draining")
    run.stop_submit.set()
    run.stop_faults.set()
    threads["submitter"].join(300)
    threads["faults"].join(300)
    run.release_enabled.clear()
    t_chaos = time.monotonic() - t_start

    # drain: no faults, no new releases; wait for every job to be final
    drain_end = time.monotonic() + args.drain_minutes * 60
    api = Api(world, run.rec, "operator")
    jobs: dict[str, dict] = {}
    while time.monotonic() < drain_end:
        jobs = api.jobs()
        pending = [jid for jid, j in jobs.items() if not is_final(j, jid in run.released)]
        if not pending:
            break
        time.sleep(2.0)
        if int(time.monotonic()) % 20 < 2:
            say(f"drain: {len(pending)} not final: " + ", ".join(f"{jid[:6]}:{jobs[jid]['state']}" for jid in pending[:8]))
    run.stop_operator.set()
    threads["operator"].join(60)
    t_drain = time.monotonic() - t_start - t_chaos
    say(f"drain over after {t_drain:.0f} s; checking")
    sup_stop.set()
    threads["supervisor"].join(30)

    jobs = api.jobs()
    subs = list(run.subs)
    accepted = {s.job_id for s in subs if s.kind == "good" and s.job_id}
    states = collections.Counter(j["state"] for j in jobs.values())
    not_final = [{"job": jid, "state": j["state"], "layers_done": j["layers_done"],
                  "print_detail": j.get("print_detail")} for jid, j in sorted(jobs.items())
                 if not is_final(j, jid in run.released)]
    lost = [{"job": jid, "why": "missing from the listing"} for jid in sorted(accepted - set(jobs))]
    lost += [{"job": x["job"], "why": f"not final ({x['state']})"} for x in not_final if x["job"] in accepted]
    phantom = sorted(set(jobs) - accepted - {s.job_id for s in subs if s.job_id})

    progs_dir = tmp / "programs"
    progs_dir.mkdir(exist_ok=True)
    say("downloading and checking every artefact")
    arts = check_artefacts(api, jobs, subs, progs_dir)
    transitions = {}
    for jid in sorted(run.released):
        r = api.call("GET", f"/v1/jobs/{jid}/transitions", "GET /v1/jobs/{id}/transitions")
        transitions[jid] = [t["to_state"] for t in r.json()] if r.status_code == 200 else []
    api.close()

    # the agent's journal and the controller's log (the agent is stopped first: nothing moves)
    with world.lock:
        world.stopping = True
        if world.agent is not None:
            world.agent.stop()
    say("checking the journal and the fake controller's log")
    jr = check_journal(world.journal_path, jobs)
    max_speed = AgentConfig.from_file(world.agent_cfg_path).motion.max_speed
    released_progs = {jid: p for jid, p in arts.pop("programs").items() if jid in run.released}
    fk = check_fake_log(world.fake.log_paths, released_progs, jobs, max_speed)
    selftest = checker_self_test(tmp, world.journal_path, released_progs, jobs, max_speed)
    synth = selftest.pop("_synthetic_log", None)
    if synth is not None:
        r = check_fake_log([*world.fake.log_paths, synth], released_progs, jobs, max_speed)
        selftest["fake_log_detects_a_repeated_layer"] = any(
            d.get("layer") == 1 and "what" in d for d in r["double"]) and len(r["double"]) > len(fk["double"])
    world.stop_all()
    tbs = tracebacks(world.logs, run.faults)
    agent_stats = agent_log_stats(world.logs)
    if world.journal_path.exists():
        shutil.copy(world.journal_path, world.logs / "journal.db")
    for p in world.fake.log_paths:
        if p.exists():
            with open(p, "rb") as src, gzip.open(str(p) + ".gz", "wb") as dst:
                shutil.copyfileobj(src, dst)
            p.unlink()

    fault_counts = collections.Counter(f["kind"] for f in run.faults)
    interrupted_jobs = sorted({jid for jid, tr in transitions.items() if "interrupted" in tr})
    failed_codes = collections.Counter((j.get("error") or {}).get("code") for j in jobs.values() if j["state"] == "failed")
    aborted_reasons = collections.Counter((j.get("print_detail") or {}).get("reason") for j in jobs.values()
                                          if j["state"] == "aborted")
    bad = [s for s in subs if s.kind == "bad"]
    bad_not_4xx = [{"what": s.what, "status": s.status, "error": s.error} for s in bad
                   if s.status is None or not 400 <= s.status < 500]
    good_refused = [{"n": s.n, "what": s.what, "status": s.status, "error": s.error} for s in subs
                    if s.kind == "good" and not s.job_id]
    invariants = {
        "all_final": not not_final,
        "no_aborted_jobs": not states.get("aborted"),       # no robot faults are injected: an abort is a finding
        "no_lost_jobs": not lost,
        "no_5xx": not run.rec.server_errors,
        "bad_uploads_4xx": not bad_not_4xx,
        "good_uploads_accepted": not good_refused,
        "artefacts_intact": not arts["corrupt"] and not arts["missing_expected"],
        "journal_once": jr["present"] and not jr["double"] and not jr["incomplete_done"] and not jr["mismatch"],
        "fake_log_once": not fk["double"] and not fk["done_not_exactly_once"] and not fk["runs_unmatched"]
        and not fk["runs_ambiguous"] and not fk["printed_jobs_without_runs"],
        "api_reachable_while_up": not run.rec.conn_unexpected,
        "no_script_errors": not run.errors,
        "checkers_see_a_planted_repeat": all(v is True for v in selftest.values()),
        "agent_kills_end_interrupted": all(f.get("next_state") in ("interrupted", "released", "done")
                                           for f in run.faults if f["kind"] == "kill_agent"),
        "no_unexplained_tracebacks": not any(v["unexplained"] for v in tbs.values()),
    }
    summary = {
        "started": started, "command": cmdline,
        "duration_s": round(t_chaos, 1), "drain_s": round(t_drain, 1), "total_s": round(time.monotonic() - T0, 1),
        "config": {k: getattr(args, k) for k in ("minutes", "drain_minutes", "seed", "submit_every", "bad_every",
                                                 "fault_min", "fault_max", "backlog", "time_scale")},
        "jobs": {"submissions": len(subs), "good_submitted": sum(s.kind == "good" for s in subs),
                 "bad_submitted": len(bad), "accepted": len(accepted),
                 "rejected_4xx": sum(1 for s in bad if s.status is not None and 400 <= s.status < 500),
                 "bad_by_status": dict(collections.Counter(f"{s.what}: {s.status}" for s in bad)),
                 "good_refused": good_refused, "bad_not_4xx": bad_not_4xx,
                 "states": dict(states), "released": len(run.released),
                 "succeeded_not_released": sum(1 for jid, j in jobs.items()
                                               if j["state"] == "succeeded" and jid not in run.released),
                 "failed_codes": dict(failed_codes), "aborted_reasons": dict(aborted_reasons),
                 "not_final": not_final, "phantom": phantom,
                 "attempts_histogram": dict(collections.Counter(str(j["attempts"]) for j in jobs.values()))},
        "printing": {"printed_jobs": states.get("done", 0), "layers_printed": jr.get("layers_done_total", 0),
                     "layers_executed_fake": fk["layers_executed"], "runs": fk["runs"],
                     "interrupted_jobs": len(interrupted_jobs), "resumes": sum(r["status"] == 200 for r in run.resumes),
                     "resume_log": run.resumes, "unresumable": run.unresumable,
                     "interrupt_reasons": dict(collections.Counter(
                         re.sub(r"layer \d+", "layer N", str(r["reason"])) for r in run.resumes if r["status"] == 200)),
                     "motions_repeated_in_cut_layers": fk["motions_repeated_in_cut_layers"],
                     "release_conflicts": run.release_conflicts},
        "faults": {"counts": {k: fault_counts.get(k, 0) for k in FAULT_KINDS}, "log": run.faults},
        "unplanned_exits": world.unplanned,
        "http": {"requests": run.rec.requests, "by_status": dict(run.rec.by_status),
                 "by_request": {k: dict(v) for k, v in sorted(run.rec.by_label.items())},
                 "server_errors": run.rec.server_errors, "conn_errors_expected": run.rec.conn_expected,
                 "conn_errors_unexpected": run.rec.conn_unexpected},
        "lost_jobs": lost,
        "artefacts": arts,
        "journal": jr,
        "fake_log": fk,
        "tracebacks": tbs,
        "checker_self_test": selftest,
        "agent_log": agent_stats,
        "script_errors": run.errors,
        "invariants": invariants,
        "ok": all(invariants.values()),
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=str))
    return summary


if __name__ == "__main__":
    sys.exit(main())
