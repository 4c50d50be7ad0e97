"""Benchmark: what abusive uploads cost the running service (issue 17, items 1 and 2). One command:

    .venv/bin/python bench/bench_abuse.py [--uploads 20] [--items 5000] [--rounds 3] [--big 3]

Starts the real API (``hollowprint serve --no-worker``, authentication on, the embedded database)
and measures, with a machine agent's heartbeat sent every 0.2 s throughout:

* **stall**: ``--uploads`` threads each upload a 3MF with ``--items`` build items ``--rounds``
  times at once; the heartbeat's latency (max, p99) and the uploads' answers;
* **memory**: ``--big`` uploads of a 1.31M-face STL (62.5 MiB, icosphere), one after another;
  the API process's resident memory (RSS) after each and its intake children's, and the
  heartbeat's latency meanwhile.

Prints a JSON summary (and ``--out`` writes it).
"""
from __future__ import annotations

import argparse
import io
import json
import os
import platform
import statistics
import sys
import tempfile
import threading
import time
import zipfile
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from service_util import create_key, service_env, start_api  # noqa: E402


def many_items_3mf(items: int) -> bytes:
    obj = ('<object id="1" type="model"><mesh><vertices><vertex x="0" y="0" z="0"/><vertex x="1" y="0" z="0"/>'
           '<vertex x="0" y="1" z="0"/></vertices><triangles><triangle v1="0" v2="1" v3="2"/></triangles>'
           '</mesh></object>')
    build = '<item objectid="1"/>' * items
    xml = ('<?xml version="1.0" encoding="UTF-8"?><model unit="millimeter" '
           'xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">'
           f'<resources>{obj}</resources><build>{build}</build></model>').encode()
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("3D/3dmodel.model", xml)
    return buf.getvalue()


def big_stl() -> bytes:
    import trimesh
    m = trimesh.creation.icosphere(subdivisions=8, radius=40)
    m.apply_translation([50, 50, 40])
    b = io.BytesIO()
    m.export(b, file_type="stl")
    return b.getvalue()


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return 0.0


def children(pid: int) -> list[int]:
    out = []
    for p in Path("/proc").iterdir():
        if p.name.isdigit():
            try:
                if int((p / "stat").read_text().rsplit(")", 1)[1].split()[1]) == pid:
                    out.append(int(p.name))
            except (OSError, IndexError, ValueError):
                pass
    return out


class Heartbeat(threading.Thread):
    def __init__(self, url: str, key: str, machine: str) -> None:
        super().__init__(daemon=True)
        self.url, self.key, self.machine = url, key, machine
        self.lat: list[float] = []
        self.errors = 0
        self.stop_ev = threading.Event()

    def run(self) -> None:
        with httpx.Client(base_url=self.url, headers={"Authorization": f"Bearer {self.key}"}, timeout=60) as c:
            c.post("/v1/machines", json={"machine_id": self.machine, "pool": "default"}).raise_for_status()
            while not self.stop_ev.is_set():
                t = time.perf_counter()
                try:
                    ok = c.post(f"/v1/machines/{self.machine}/heartbeat", json={"state": "idle"}).status_code == 200
                except httpx.HTTPError:
                    ok = False
                self.lat.append(time.perf_counter() - t)
                self.errors += not ok
                self.stop_ev.wait(0.2)

    def take(self) -> dict:
        lat, self.lat = sorted(self.lat), []
        if not lat:
            return {}
        return {"n": len(lat), "max_s": round(lat[-1], 3), "p99_s": round(lat[int(0.99 * (len(lat) - 1))], 3),
                "median_s": round(statistics.median(lat), 4), "errors": self.errors}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--uploads", type=int, default=20)
    ap.add_argument("--items", type=int, default=5000)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--big", type=int, default=3)
    ap.add_argument("--out")
    a = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="hp-abuse-"))
    env = service_env(tmp, submit_per_minute=100000, max_active_jobs=100000)
    api, url = start_api(env, tmp / "api.log")
    res: dict = {"machine": f"{platform.node()} {os.cpu_count()} cores", "load_at_start": os.getloadavg()[0],
                 "date": time.strftime("%Y-%m-%d %H:%M"), "settings": "defaults (intake_processes 2, intake_queue 16)"}
    try:
        sub = create_key(env, "submitter", "abuser")
        mach = create_key(env, "machine", "cell", machine="cell-1", pools=["default"])
        hb = Heartbeat(url, mach, "cell-1")
        hb.start()
        time.sleep(2)
        res["idle_heartbeat"] = hb.take()
        res["api_rss_mb_start"] = round(rss_mb(api.p.pid), 1)
        data = many_items_3mf(a.items)
        codes: dict[str, int] = {}
        lock = threading.Lock()

        def upload_loop() -> None:
            with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {sub}"}, timeout=600) as c:
                for _ in range(a.rounds):
                    r = c.post("/v1/jobs", files={"file": ("many.3mf", data, "application/octet-stream")})
                    key = f"{r.status_code} {r.json().get('error', {}).get('code', '') if r.status_code >= 400 else ''}"
                    with lock:
                        codes[key.strip()] = codes.get(key.strip(), 0) + 1

        t = time.perf_counter()
        threads = [threading.Thread(target=upload_loop) for _ in range(a.uploads)]
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        res["stall"] = {"uploads": a.uploads * a.rounds, "items": a.items, "bytes": len(data), "answers": codes,
                        "wall_s": round(time.perf_counter() - t, 2), "heartbeat": hb.take()}
        big = big_stl()
        mem = []
        with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {sub}"}, timeout=900) as c:
            for i in range(a.big):
                t = time.perf_counter()
                r = c.post("/v1/jobs", files={"file": ("sphere.stl", big, "application/octet-stream")})
                wall = time.perf_counter() - t
                kids = {k: round(rss_mb(k), 1) for k in children(api.p.pid)}
                mem.append({"upload": i + 1, "status": r.status_code,
                            "code": r.json().get("error", {}).get("code") if r.status_code >= 400 else None,
                            "wall_s": round(wall, 1), "api_rss_mb": round(rss_mb(api.p.pid), 1),
                            "intake_children_rss_mb": kids})
        time.sleep(3)
        res["memory"] = {"bytes": len(big), "uploads": mem, "api_rss_mb_after": round(rss_mb(api.p.pid), 1),
                         "children_rss_mb_after": {k: round(rss_mb(k), 1) for k in children(api.p.pid)},
                         "heartbeat": hb.take()}
        hb.stop_ev.set()
    finally:
        api.stop()
    text = json.dumps(res, indent=1)
    print(text)
    if a.out:
        Path(a.out).write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
