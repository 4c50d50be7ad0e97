"""Job and machine state over MQTT (issue 18), against real Mosquitto brokers: the machine's
(127.0.0.1:1883) and, where a test restarts its broker, one started here on a free port."""
from __future__ import annotations

import getpass
import json
import secrets
import shutil
import subprocess
import threading
import time
from pathlib import Path

import httpx
import paho.mqtt.client as paho
import pytest
from paho.mqtt.enums import CallbackAPIVersion
from service_util import FAST_PARAMS, create_key, free_port, service_env, start_api, tiny_column

from service import jobs, mqtt
from service.db import migrate, session_scope
from service.models import JobState, MqttCursor
from service.settings import Settings

MACHINE_BROKER = ("127.0.0.1", 1883)


def _reachable(host: str, port: int) -> bool:
    import socket
    try:
        socket.create_connection((host, port), timeout=2).close()
        return True
    except OSError:
        return False


class Subscriber:
    """A subscriber to ``hollowprint/<site>/#`` that records every message in arrival order and
    subscribes again after its broker came back."""

    def __init__(self, port: int, site: str) -> None:
        self.site, self.msgs, self.cv = site, [], threading.Condition()
        self.subscribed = threading.Event()
        c = paho.Client(CallbackAPIVersion.VERSION2, client_id=f"test-sub-{secrets.token_hex(4)}")
        c.on_connect = lambda cl, u, f, rc, p: (self.subscribed.clear(), cl.subscribe(f"hollowprint/{site}/#", qos=1))
        c.on_subscribe = lambda *a: self.subscribed.set()
        c.on_disconnect = lambda *a: self.subscribed.clear()
        c.on_message = self._on_message
        c.reconnect_delay_set(0.2, 1)
        c.connect("127.0.0.1", port, keepalive=10)
        c.loop_start()
        self.client = c
        assert self.subscribed.wait(10), "the test subscriber could not subscribe"

    def _on_message(self, client, userdata, msg) -> None:
        with self.cv:
            self.msgs.append((msg.topic, json.loads(msg.payload), bool(msg.retain)))
            self.cv.notify_all()

    def states(self, job_id: str) -> list[str]:
        with self.cv:
            return [p["state"] for t, p, _ in self.msgs if t == f"hollowprint/{self.site}/jobs/{job_id}/state"]

    def wait(self, pred, timeout: float = 60.0):
        deadline = time.monotonic() + timeout
        with self.cv:
            while not pred():
                left = deadline - time.monotonic()
                if left <= 0:
                    raise AssertionError(f"not seen in {timeout:.0f} s; messages: "
                                         f"{[(t, p.get('state')) for t, p, _ in self.msgs]}")
                self.cv.wait(min(left, 0.5))

    def close(self) -> None:
        self.client.loop_stop()
        self.client.disconnect()


class Broker:
    """A Mosquitto of our own (no persistence) that a test may stop and start again."""

    def __init__(self, tmp: Path) -> None:
        self.port, self.proc = free_port(), None
        self.conf = tmp / "mosquitto.conf"
        self.conf.write_text(f"listener {self.port} 127.0.0.1\nallow_anonymous true\npersistence false\n")
        self.start()

    def start(self) -> None:
        self.proc = subprocess.Popen([shutil.which("mosquitto") or "/usr/sbin/mosquitto", "-c", str(self.conf)],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 10
        while not _reachable("127.0.0.1", self.port):
            assert time.monotonic() < deadline and self.proc.poll() is None, "mosquitto did not start"
            time.sleep(0.05)

    def stop(self) -> None:
        self.proc.kill()
        self.proc.wait(10)


def _settings(tmp: Path, port: int, **over) -> Settings:
    over = {"mqtt_interval": 0.1, "mqtt_progress_seconds": 0.0, **over}
    s = Settings(data_dir=tmp / "data", mqtt_url=f"mqtt://127.0.0.1:{port}", mqtt_site=over.pop("site"), **over)
    (tmp / "data").mkdir(parents=True, exist_ok=True)
    migrate(s.database_url)
    return s


def _job(s: Settings) -> str:
    with session_scope(s.database_url) as ss:
        return jobs.create_job(ss, owner="k1", name="part.stl", mesh_sha256="0" * 64, mesh_size=1, mesh_format="stl",
                               params={}).id


def _to(s: Settings, jid: str, *states: JobState) -> None:
    for st in states:
        with session_scope(s.database_url) as ss:
            jobs.transition(ss, ss.get(jobs.Job, jid), st, "test")


def _round(s: Settings, conn, state, owner="test-owner") -> dict:
    assert mqtt.take_lease(s.database_url, owner)
    return mqtt.publish_round(s, conn, state, owner)


@pytest.fixture()
def own_broker(tmp_path):
    if not shutil.which("mosquitto") and not Path("/usr/sbin/mosquitto").exists():
        pytest.skip("no mosquitto binary")
    b = Broker(tmp_path)
    yield b
    if b.proc.poll() is None:
        b.stop()


def test_a_broker_restart_loses_no_state_message(tmp_path, own_broker):
    """The broker dies while a job moves on: its transitions wait in the event log, and once the
    broker is back (without its retained messages) the publisher sends them in order, then the
    subscriber's retained state is the job's last."""
    site = f"t{secrets.token_hex(4)}"
    s = _settings(tmp_path, own_broker.port, site=site)
    jid = _job(s)
    sub = Subscriber(own_broker.port, site)
    conn, state = mqtt.Connection(s, "test-owner"), mqtt.PublisherState()
    conn.open()
    _round(s, conn, state)                                  # the first connection republishes: queued
    sub.wait(lambda: sub.states(jid) == ["queued"])
    own_broker.stop()
    _to(s, jid, JobState.running, JobState.succeeded)        # the requests do not wait for the broker
    with pytest.raises(mqtt.BrokerUnavailable):
        _round(s, conn, state)
    with session_scope(s.database_url, write=False) as ss:
        kept = ss.get(MqttCursor, mqtt.CURSOR).event_id
    conn.close(clean=False)
    own_broker.start()
    assert sub.subscribed.wait(20), "the subscriber did not come back"
    conn, state.fresh = mqtt.Connection(s, "test-owner"), True
    conn.open()
    out = _round(s, conn, state)
    assert out["state"] == 2
    sub.wait(lambda: sub.states(jid) == ["queued", "running", "succeeded"])
    with session_scope(s.database_url, write=False) as ss:
        assert ss.get(MqttCursor, mqtt.CURSOR).event_id == kept + 2
    seqs = [p["seq"] for t, p, _ in sub.msgs if t.endswith(f"{jid}/state")]
    assert seqs == sorted(seqs) and len(set(seqs)) == 3
    late = Subscriber(own_broker.port, site)                # a late subscriber: the retained last state
    late.wait(lambda: late.states(jid) == ["succeeded"], 10)
    assert [r for t, p, r in late.msgs if t.endswith(f"{jid}/state")] == [True]
    assert any(t.endswith("service/status") and p["state"] == "online" for t, p, _ in late.msgs)
    conn.close()
    late.wait(lambda: any(t.endswith("service/status") and p["state"] == "offline" for t, p, _ in late.msgs), 10)
    for x in (sub, late):
        x.close()


def test_the_last_will_marks_the_service_offline_when_the_publisher_dies(tmp_path, own_broker):
    """A publisher process killed with SIGKILL sends no DISCONNECT: the broker publishes its will."""
    import os
    import signal
    import sys
    site = f"t{secrets.token_hex(4)}"
    s = _settings(tmp_path, own_broker.port, site=site)
    sub = Subscriber(own_broker.port, site)
    code = ("import sys, time; from service import mqtt; from service.settings import Settings; "
            f"s = Settings(data_dir={str(tmp_path / 'data')!r}, mqtt_url={s.mqtt_url!r}, mqtt_site={site!r}); "
            "c = mqtt.Connection(s, 'doomed'); c.open(); assert mqtt.take_lease(s.database_url, 'doomed'); "
            "mqtt.publish_round(s, c, mqtt.PublisherState(), 'doomed'); print('up', flush=True); time.sleep(600)")
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "up"
        sub.wait(lambda: any(t.endswith("service/status") and p["state"] == "online" for t, p, _ in sub.msgs), 10)
        os.kill(child.pid, signal.SIGKILL)
        sub.wait(lambda: any(t.endswith("service/status") and p["state"] == "offline" and p["client_id"] == "doomed"
                             for t, p, _ in sub.msgs), 60)
    finally:
        child.kill()
        child.wait()
        sub.close()


def test_one_publisher_at_a_time_and_a_dead_ones_lease_passes(tmp_path, own_broker):
    s = _settings(tmp_path, own_broker.port, site="lease")
    assert mqtt.take_lease(s.database_url, "a")
    assert not mqtt.take_lease(s.database_url, "b")
    assert mqtt.take_lease(s.database_url, "a")                         # renewed
    later = mqtt.utcnow() + __import__("datetime").timedelta(seconds=mqtt.LEASE_S + 1)
    assert mqtt.take_lease(s.database_url, "b", now=later)              # a's lease ran out
    mqtt.release_lease(s.database_url, "b")
    assert mqtt.take_lease(s.database_url, "a")


def test_progress_is_rate_limited_and_not_retained(tmp_path, own_broker):
    site = f"t{secrets.token_hex(4)}"
    s = _settings(tmp_path, own_broker.port, site=site, mqtt_progress_seconds=3600.0)
    jid = _job(s)
    _to(s, jid, JobState.running)
    sub = Subscriber(own_broker.port, site)
    conn, state = mqtt.Connection(s, "test-owner"), mqtt.PublisherState()
    conn.open()
    assert _round(s, conn, state)["progress"] == 1
    with session_scope(s.database_url) as ss:
        j = ss.get(jobs.Job, jid)
        j.progress, j.version = 0.5, j.version + 1
    assert _round(s, conn, state)["progress"] == 0                     # within the hour: held back
    state.progress[jid] = (state.progress[jid][0], time.monotonic() - 7200)
    assert _round(s, conn, state)["progress"] == 1
    topic = f"hollowprint/{site}/jobs/{jid}/progress"
    sub.wait(lambda: [p["progress"] for t, p, _ in sub.msgs if t == topic] == [0.0, 0.5], 10)
    assert not any(r for t, p, r in sub.msgs if t == topic)
    conn.close()
    sub.close()


def test_mqtts_with_a_private_ca_and_credentials(tmp_path):
    """mqtts:// against a TLS listener that wants a user: the CA file and the credentials come
    from the settings; a wrong password or no CA file is refused (BrokerUnavailable)."""
    from tls_util import make_ca_and_server_cert
    mosquitto = shutil.which("mosquitto") or "/usr/sbin/mosquitto"
    if not Path(mosquitto).exists() or not shutil.which("mosquitto_passwd"):
        pytest.skip("no mosquitto / mosquitto_passwd")
    tls = make_ca_and_server_cert(tmp_path / "tls")
    pw = tmp_path / "passwd"
    subprocess.run(["mosquitto_passwd", "-b", "-c", str(pw), "hollowprint", "s3cret"], check=True)
    pw.chmod(0o600)
    port = free_port()
    conf = tmp_path / "tls.conf"
    # (mosquitto started by root drops to the user "mosquitto", who cannot read this test's files)
    conf.write_text(f"user {getpass.getuser()}\nlistener {port} 127.0.0.1\ncafile {tls.ca_cert}\ncertfile {tls.server_cert}\n"
                    f"keyfile {tls.server_key}\nallow_anonymous false\npassword_file {pw}\npersistence false\n")
    proc = subprocess.Popen([mosquitto, "-c", str(conf)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 10
        while not _reachable("127.0.0.1", port):
            assert time.monotonic() < deadline and proc.poll() is None, "mosquitto (TLS) did not start"
            time.sleep(0.05)
        site = f"t{secrets.token_hex(4)}"
        (tmp_path / "data").mkdir()
        base = dict(data_dir=tmp_path / "data", mqtt_url=f"mqtts://localhost:{port}", mqtt_site=site, mqtt_timeout=5.0)
        good = Settings(**base, mqtt_ca_file=tls.ca_cert, mqtt_username="hollowprint", mqtt_password="s3cret")
        migrate(good.database_url)
        jid = _job(good)
        conn = mqtt.Connection(good, "tls-owner")
        conn.open()
        try:
            out = _round(good, conn, mqtt.PublisherState(), "tls-owner")
            assert out["republished"] >= 2                      # online + the queued job
        finally:
            conn.close()
        for bad in (Settings(**base, mqtt_ca_file=tls.ca_cert, mqtt_username="hollowprint", mqtt_password="nope"),
                    Settings(**base, mqtt_username="hollowprint", mqtt_password="s3cret")):      # no CA: untrusted
            with pytest.raises(mqtt.BrokerUnavailable):
                mqtt.Connection(bad, "tls-bad").open()
        assert jid
    finally:
        proc.kill()
        proc.wait(10)


def test_mqtt_url_must_be_mqtt_or_mqtts(tmp_path):
    with pytest.raises(ValueError, match="mqtt_url"):
        Settings(data_dir=tmp_path, mqtt_url="http://127.0.0.1:1883")
    with pytest.raises(ValueError):
        Settings(data_dir=tmp_path, mqtt_site="a/b")                    # a topic level, no wildcards or slashes


# ------------------------------------------------------------------ the whole service


@pytest.fixture(scope="module")
def svc(tmp_path_factory):
    if not _reachable(*MACHINE_BROKER):
        pytest.skip("no MQTT broker on 127.0.0.1:1883")
    d = tmp_path_factory.mktemp("mqtt")
    site = f"e2e{secrets.token_hex(4)}"
    env = service_env(d / "data", mqtt_url="mqtt://127.0.0.1:1883", mqtt_site=site, mqtt_interval="0.2",
                      mqtt_progress_seconds="0.5")
    sub = Subscriber(1883, site)
    api, url = start_api(env, d / "api.log", worker=True)
    keys = {r: create_key(env, r, f"{r}-k") for r in ("submitter", "operator", "machine")}
    yield {"url": url, "keys": keys, "dir": d, "sub": sub, "site": site, "env": env, "api": api}
    api.stop()
    sub.close()


def _client(svc, role) -> httpx.Client:
    return httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys'][role]}"}, timeout=30)


def test_a_subscriber_sees_a_plan_and_its_print_in_order(svc, tmp_path):
    """queued → running → succeeded from the service's own worker, then released → printing →
    done with the simulated robot; machine status and progress on their topics."""
    from machine_agent.agent import Agent
    from machine_agent.config import AgentConfig
    from machine_agent.driver import SimDriver
    from machine_agent.extruder import SimExtruder
    from planner.machine_config import Ur5Calibration

    sub = svc["sub"]
    mesh = tiny_column(tmp_path / "t.stl")
    with _client(svc, "submitter") as c:
        r = c.post("/v1/jobs", files={"file": (mesh.name, mesh.read_bytes())}, data={"params": FAST_PARAMS})
        assert r.status_code == 201, r.text
        jid = r.json()["id"]
    sub.wait(lambda: sub.states(jid)[-1:] == ["succeeded"], 180)
    assert sub.states(jid) == ["queued", "running", "succeeded"]
    last = [p for t, p, _ in sub.msgs if t.endswith(f"/jobs/{jid}/state")][-1]
    with _client(svc, "submitter") as c:
        rest = c.get(f"/v1/jobs/{jid}").json()
    assert {k: last[k] for k in ("id", "name", "owner", "summary", "mesh", "params")} == \
        {k: rest[k] for k in ("id", "name", "owner", "summary", "mesh", "params")}
    assert last["event"]["from"] == "running" and last["event"]["to"] == "succeeded"

    kid = svc["keys"]["machine"].split("_")[1]
    with _client(svc, "operator") as c:
        assert c.put(f"/v1/keys/{kid}/assignment", json={"machine_id": "sim-mq", "pools": []}).status_code == 200
        assert c.post(f"/v1/jobs/{jid}/release", json={"machine": "sim-mq"}).status_code == 200
    cfg = AgentConfig.from_mapping({
        "service": {"url": svc["url"], "machine_id": "sim-mq", "key": svc["keys"]["machine"]},
        "robot": {"driver": "sim"}, "extruder": {"driver": "sim"},
        "agent": {"journal": str(tmp_path / "journal.db"), "work_dir": str(tmp_path / "work"), "renew_seconds": 1.0}})
    drv = SimDriver(q0=Ur5Calibration().q_start)
    drv.connect()
    agent = Agent(cfg, drv, SimExtruder())
    agent.start()
    try:
        assert agent.run_once().status == "done"
    finally:
        agent.close()
    sub.wait(lambda: sub.states(jid)[-1:] == ["done"], 60)
    assert sub.states(jid) == ["queued", "running", "succeeded", "released", "printing", "done"]
    seqs = [p["seq"] for t, p, _ in sub.msgs if t.endswith(f"/jobs/{jid}/state")]
    assert seqs == sorted(seqs)
    machine = f"hollowprint/{svc['site']}/machines/sim-mq/status"
    sub.wait(lambda: any(t == machine for t, _, _ in sub.msgs), 30)
    progress = [p for t, p, _ in sub.msgs if t.endswith(f"/jobs/{jid}/progress")]
    assert progress and all(p["id"] == jid for p in progress)

    late = Subscriber(1883, svc["site"])                 # a late subscriber reads the retained state
    late.wait(lambda: late.states(jid) == ["done"], 10)
    late.wait(lambda: any(t == machine for t, _, _ in late.msgs), 10)
    for topic in (machine, f"hollowprint/{svc['site']}/jobs/{jid}/state"):   # read on subscribing: retained
        assert [r for t, _, r in late.msgs if t == topic][0] is True       # (a live change may follow)
    assert [p for t, p, _ in late.msgs if t == machine][-1]["state"] in ("idle", "printing")
    late.close()


def test_rest_does_not_depend_on_the_broker(tmp_path):
    """With the broker unreachable, submitting and reading a job work as ever; the publisher only
    reports the broker missing and keeps its cursor."""
    port = free_port()                                   # nothing listens there
    s = _settings(tmp_path, port, site="down")
    env = service_env(tmp_path / "data", mqtt_url=f"mqtt://127.0.0.1:{port}", mqtt_site="down")
    api, url = start_api(env, tmp_path / "api.log", worker=False)
    try:
        key = create_key(env, "submitter", "s")
        mesh = tiny_column(tmp_path / "t.stl")
        with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {key}"}, timeout=30) as c:
            r = c.post("/v1/jobs", files={"file": (mesh.name, mesh.read_bytes())}, data={"params": FAST_PARAMS})
            assert r.status_code == 201, r.text
            assert c.get(f"/v1/jobs/{r.json()['id']}").status_code == 200
    finally:
        api.stop()
    stop = threading.Event()
    sender = mqtt.MqttSender(s, stop)
    sender.start()
    deadline = time.monotonic() + 10
    while sender.last_error is None and time.monotonic() < deadline:
        time.sleep(0.05)
    stop.set()
    sender.join(10)
    assert sender.last_error and "cannot connect" in sender.last_error and sender.rounds == 0
    with session_scope(s.database_url, write=False) as ss:
        cur = ss.get(MqttCursor, mqtt.CURSOR)
        assert cur is not None and cur.owner is None                     # released on stop
