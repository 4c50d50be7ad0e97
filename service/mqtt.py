"""Job and machine state over MQTT (issue 18; topic reference and examples in ``docs/mes.md``).

With ``HOLLOWPRINT_MQTT_URL`` set, the reconciler of every worker runs a :class:`MqttSender`;
one of them at a time (a lease in the ``mqtt_cursor`` row) publishes, QoS 1:

``hollowprint/{site}/jobs/{job_id}/state`` (retained)
    one message per state transition, in the order of the transitions: the job's REST resource
    (``GET /v1/jobs/{id}``'s fields) with ``state`` the state it entered, an ``event`` object
    (from, to, at, actor, detail) and ``seq``, the transition's id in the job event log
    (increasing; a message published again carries the same ``seq``).
``hollowprint/{site}/jobs/{job_id}/progress`` (not retained)
    while a job plans or prints, at most one per ``mqtt_progress_seconds``: ``GET
    /v1/jobs/{id}/status``'s fields and ``layers_done``; ``seq`` is the job's ``version``.
``hollowprint/{site}/machines/{machine_id}/status`` (retained)
    when a machine's reported state, job, layer or plate changes, or it falls silent (``offline``):
    ``GET /v1/machines``' fields for it; ``seq`` is the publication time in milliseconds.
``hollowprint/{site}/service/status`` (retained)
    ``{"state": "online"}`` from the publisher when it connects, ``{"state": "offline"}`` when it
    stops, and the same as its last will when its connection dies.

The outbox is the job event log itself: every transition writes its ``job_events`` row in the
transaction that changes the job (as the webhooks' outbox rows are), so a state change is never
published without having happened and nothing a request does waits for the broker or fails with
it. The publisher reads the log from its cursor, publishes, and moves the cursor past what the
broker acknowledged; after an outage it resumes where it stopped (at least once, in order per
job: a receiver de-duplicates by ``seq``). Because a broker may come back without its retained
messages, after every connection the current state of each job changed in the last
``mqtt_republish_hours`` and of each machine is published again.

Commands over MQTT are not taken: they would bypass the API's roles (operator rights for release,
pause, abort). Use the REST API or the OPC UA server for those.
"""
from __future__ import annotations

import json
import logging
import os
import socket
import ssl
import threading
import time
from dataclasses import dataclass, field
from datetime import UTC, datetime, timedelta
from typing import Any
from urllib.parse import unquote, urlsplit

from sqlalchemy import func, select, update
from sqlalchemy.exc import IntegrityError

from .db import session_scope
from .models import Job, JobEvent, JobState, Machine, MqttCursor, utcnow
from .schemas import JobPublic, JobStatus, MachinePublic

log = logging.getLogger("hollowprint.mqtt")

ROOT = "hollowprint"
CURSOR = "jobs"
#: s a publisher's lease lasts; another process takes over this long after it died
LEASE_S = 15.0
#: events read per round
BATCH = 500
#: s to wait for a transaction that took an earlier event id to commit before passing its gap
GAP_WAIT_S = 10.0
#: the states during which progress messages are sent
ACTIVE = (JobState.running.value, JobState.printing.value)


def job_topic(site: str, job_id: str, leaf: str) -> str:
    return f"{ROOT}/{site}/jobs/{job_id}/{leaf}"


def machine_topic(site: str, machine_id: str) -> str:
    return f"{ROOT}/{site}/machines/{machine_id}/status"


def service_topic(site: str) -> str:
    return f"{ROOT}/{site}/service/status"


@dataclass(frozen=True)
class Message:
    topic: str
    payload: dict[str, Any]
    retain: bool

    def body(self) -> bytes:
        return json.dumps(self.payload, separators=(",", ":"), default=str).encode()


def state_message(site: str, job: Job, ev: JobEvent) -> Message:
    doc = JobPublic.of(job).model_dump(mode="json")
    doc.update(state=ev.to_state, seq=int(ev.id), site=site,
               event={"from": ev.from_state, "to": ev.to_state, "at": _iso(ev.at), "actor": ev.actor,
                      "detail": ev.detail})
    return Message(job_topic(site, job.id, "state"), doc, retain=True)


def progress_message(site: str, job: Job) -> Message:
    doc = JobStatus(id=job.id, state=job.state, progress=min(max(job.progress or 0.0, 0.0), 1.0), stage=job.stage,
                    version=job.version, updated_at=job.updated_at,
                    cancel_requested=job.cancel_requested).model_dump(mode="json")
    doc.update(layers_done=job.layers_done or 0, seq=int(job.version), site=site)
    return Message(job_topic(site, job.id, "progress"), doc, retain=False)


def machine_message(site: str, m: Machine) -> Message:
    doc = MachinePublic.of(m).model_dump(mode="json")
    doc.update(seq=time.time_ns() // 1_000_000, site=site)
    return Message(machine_topic(site, m.id), doc, retain=True)


def _iso(t: datetime) -> str:
    return (t if t.tzinfo else t.replace(tzinfo=UTC)).isoformat()


def _machine_key(doc: dict) -> tuple:
    """What makes a machine's status worth a message (not its heartbeat's time)."""
    return doc["state"], doc["job_id"], doc["layer"], doc["plate_job_id"], doc["pool"]


# ----------------------------------------------------------------------------- broker

class BrokerUnavailable(Exception):
    """The broker cannot be reached or did not acknowledge in time."""


class Connection:
    """One MQTT connection of the publisher (paho-mqtt), with the service's last will."""

    def __init__(self, settings, client_id: str) -> None:
        import paho.mqtt.client as paho
        from paho.mqtt.enums import CallbackAPIVersion

        u = urlsplit(settings.mqtt_url)
        self.site, self.timeout = settings.mqtt_site, settings.mqtt_timeout
        self.host, self.port = u.hostname or "127.0.0.1", u.port or (8883 if u.scheme == "mqtts" else 1883)
        self._connected = threading.Event()
        self._refused: str | None = None
        c = paho.Client(CallbackAPIVersion.VERSION2, client_id=client_id, clean_session=True,
                        protocol=paho.MQTTv311)
        user = settings.mqtt_username or (unquote(u.username) if u.username else None)
        password = settings.mqtt_password or (unquote(u.password) if u.password else None)
        if user:
            c.username_pw_set(user, password)
        if u.scheme == "mqtts":
            c.tls_set(ca_certs=str(settings.mqtt_ca_file) if settings.mqtt_ca_file else None,
                      cert_reqs=ssl.CERT_REQUIRED, tls_version=ssl.PROTOCOL_TLS_CLIENT)
        c.will_set(service_topic(self.site), json.dumps({"state": "offline", "client_id": client_id, "seq": 0}),
                   qos=1, retain=True)
        c.on_connect = self._on_connect
        c.on_disconnect = self._on_disconnect
        c.reconnect_delay_set(1, 30)
        self.client, self.client_id = c, client_id

    def _on_connect(self, client, userdata, flags, reason_code, properties) -> None:
        if reason_code.is_failure:
            self._refused = str(reason_code)
        self._connected.set()

    def _on_disconnect(self, client, userdata, flags, reason_code, properties) -> None:
        self._connected.clear()

    @property
    def connected(self) -> bool:
        return self._connected.is_set() and self._refused is None and self.client.is_connected()

    def open(self) -> None:
        try:
            self.client.connect(self.host, self.port, keepalive=30)
        except (OSError, ValueError) as exc:
            raise BrokerUnavailable(f"cannot connect to the MQTT broker {self.host}:{self.port}: {exc}") from None
        self.client.loop_start()
        if not self._connected.wait(self.timeout) or self._refused:
            self.close(clean=False)
            raise BrokerUnavailable(f"the MQTT broker {self.host}:{self.port} refused the connection"
                                    + (f" ({self._refused})" if self._refused else " (no answer)"))

    def publish(self, msgs: list[Message]) -> int:
        """Publish ``msgs`` in order, QoS 1; returns how many leading ones the broker acknowledged."""
        infos = []
        for m in msgs:
            info = self.client.publish(m.topic, m.body(), qos=1, retain=m.retain)
            if info.rc != 0:
                break
            infos.append(info)
        done = 0
        deadline = time.monotonic() + self.timeout
        for info in infos:
            try:
                info.wait_for_publish(max(0.0, deadline - time.monotonic()))
            except (RuntimeError, ValueError):
                break
            if not info.is_published():
                break
            done += 1
        return done

    def close(self, clean: bool = True) -> None:
        try:
            if clean and self.connected:
                info = self.client.publish(service_topic(self.site),
                                           json.dumps({"state": "offline", "client_id": self.client_id,
                                                       "seq": time.time_ns() // 1_000_000}), qos=1, retain=True)
                info.wait_for_publish(self.timeout)
            self.client.disconnect()
        except Exception:                                  # a dead connection: nothing left to close cleanly
            pass
        finally:
            self.client.loop_stop()


# ----------------------------------------------------------------------------- publisher

@dataclass
class PublisherState:
    """What the publishing process remembers between rounds (nothing that must survive it)."""

    machines: dict[str, tuple] = field(default_factory=dict)     # machine id -> last published key
    progress: dict[str, tuple[int, float]] = field(default_factory=dict)   # job id -> (version, monotonic)
    gaps: dict[int, float] = field(default_factory=dict)          # missing event id -> monotonic first seen
    fresh: bool = True                                            # connected since the last republish?


def take_lease(url: str, owner: str, now: datetime | None = None) -> bool:
    """Become (or stay) the one publisher for LEASE_S; False while another process holds it."""
    now = now or utcnow()
    try:
        with session_scope(url) as s:
            if s.get(MqttCursor, CURSOR) is None:
                # first start: the log so far is history; the republish publishes the current states
                last = s.scalar(select(func.max(JobEvent.id))) or 0
                s.add(MqttCursor(name=CURSOR, event_id=int(last), owner=None, lease_until=None, updated_at=now))
                s.flush()
            r = s.execute(update(MqttCursor).where(
                MqttCursor.name == CURSOR,
                (MqttCursor.owner == owner) | MqttCursor.lease_until.is_(None) | (MqttCursor.lease_until < now))
                .values(owner=owner, lease_until=now + timedelta(seconds=LEASE_S), updated_at=now))
            return r.rowcount == 1
    except IntegrityError:                                         # two first starts at once: the other won
        return False


def release_lease(url: str, owner: str) -> None:
    with session_scope(url) as s:
        s.execute(update(MqttCursor).where(MqttCursor.name == CURSOR, MqttCursor.owner == owner)
                  .values(owner=None, lease_until=None, updated_at=utcnow()))


def publish_round(settings, conn: Connection, state: PublisherState, owner: str) -> dict[str, int]:
    """One round of the publisher (the lease held): republish after a new connection, the job
    events since the cursor, machine status changes, due progress. Raises BrokerUnavailable when
    the broker stops acknowledging (what was acknowledged is kept)."""
    site, url = settings.mqtt_site, settings.database_url
    counts = {"state": 0, "machines": 0, "progress": 0, "republished": 0}
    if state.fresh:
        counts["republished"] = _republish(settings, conn, state)
        state.fresh = False
    # --- the event log from the cursor (an event's job row always exists: jobs are not deleted,
    # and their events would go with them)
    with session_scope(url, write=False) as s:
        cursor = s.get(MqttCursor, CURSOR)
        start = int(cursor.event_id) if cursor is not None else 0
        rows = s.execute(select(JobEvent, Job).join(Job, Job.id == JobEvent.job_id).where(JobEvent.id > start)
                         .order_by(JobEvent.id).limit(BATCH)).all()
    msgs, ids = [], []
    expected, now = start + 1, time.monotonic()
    for e, job in rows:
        if e.id != expected:                  # an earlier id not (yet) committed: wait for it a while
            first = state.gaps.setdefault(expected, now)
            if now - first < GAP_WAIT_S:
                break
            state.gaps.pop(expected, None)
        msgs.append(state_message(site, job, e))
        ids.append(e.id)
        expected = e.id + 1
    acked = conn.publish(msgs) if msgs else 0
    if acked:                                 # the cursor moves past what the broker acknowledged
        with session_scope(url) as s:
            s.execute(update(MqttCursor).where(MqttCursor.name == CURSOR, MqttCursor.owner == owner)
                      .values(event_id=ids[acked - 1], updated_at=utcnow()))
    counts["state"] = acked
    if acked < len(msgs):
        raise BrokerUnavailable("the broker stopped acknowledging job state messages")
    counts["machines"] = _machines(settings, conn, state)
    counts["progress"] = _progress(settings, conn, state)
    return counts


def _machines(settings, conn: Connection, state: PublisherState, force: bool = False) -> int:
    with session_scope(settings.database_url, write=False) as s:
        msgs = [machine_message(settings.mqtt_site, m) for m in s.scalars(select(Machine))]
    due = [m for m in msgs if force or state.machines.get(m.payload["id"]) != _machine_key(m.payload)]
    acked = conn.publish(due)
    for m in due[:acked]:
        state.machines[m.payload["id"]] = _machine_key(m.payload)
    if acked < len(due):
        raise BrokerUnavailable("the broker stopped acknowledging machine status messages")
    return acked


def _progress(settings, conn: Connection, state: PublisherState) -> int:
    now = time.monotonic()
    with session_scope(settings.database_url, write=False) as s:
        active = list(s.scalars(select(Job).where(Job.state.in_(ACTIVE))))
    due = []
    for j in active:
        last = state.progress.get(j.id)
        if last is not None and (last[0] == j.version or now - last[1] < settings.mqtt_progress_seconds):
            continue
        due.append((j, progress_message(settings.mqtt_site, j)))
    live = {j.id for j in active}
    for jid in [k for k in state.progress if k not in live]:
        del state.progress[jid]
    acked = conn.publish([m for _, m in due])
    for j, _ in due[:acked]:
        state.progress[j.id] = (j.version, now)
    return acked


def _republish(settings, conn: Connection, state: PublisherState) -> int:
    """After a (re)connection: the service online, then every machine and the current state of the
    jobs changed within ``mqtt_republish_hours`` whose events are all published (the others get
    theirs from the log, in order)."""
    site = settings.mqtt_site
    online = Message(service_topic(site), {"state": "online", "client_id": conn.client_id, "host": socket.gethostname(),
                                           "since": _iso(utcnow()), "seq": time.time_ns() // 1_000_000}, retain=True)
    if conn.publish([online]) != 1:
        raise BrokerUnavailable("the broker did not acknowledge the online status")
    n = _machines(settings, conn, state, force=True)
    since = utcnow() - timedelta(hours=settings.mqtt_republish_hours)
    with session_scope(settings.database_url, write=False) as s:
        cursor = s.get(MqttCursor, CURSOR)
        upto = int(cursor.event_id) if cursor is not None else 0
        last = (select(JobEvent.job_id, func.max(JobEvent.id).label("last")).group_by(JobEvent.job_id).subquery())
        rows = s.execute(select(Job, JobEvent).join(last, last.c.job_id == Job.id)
                         .join(JobEvent, JobEvent.id == last.c.last)
                         .where(Job.updated_at >= since, last.c.last <= upto).order_by(last.c.last)).all()
        msgs = [state_message(site, job, ev) for job, ev in rows]
    for a in range(0, len(msgs), BATCH):
        chunk = msgs[a:a + BATCH]
        if conn.publish(chunk) < len(chunk):
            raise BrokerUnavailable("the broker stopped acknowledging the republished job states")
    return 1 + n + len(msgs)


def default_client_id(settings) -> str:
    return settings.mqtt_client_id or f"hollowprint-{settings.mqtt_site}-{socket.gethostname()}-{os.getpid()}"[:128]


class MqttSender(threading.Thread):
    """The reconciler's MQTT publisher: takes the lease, keeps a connection, publishes every
    ``mqtt_interval`` s; a broker outage only delays (the next rounds reconnect and resume)."""

    def __init__(self, settings, stop: threading.Event) -> None:
        super().__init__(daemon=True, name="mqtt")
        self.settings, self.stop = settings, stop
        self.owner = default_client_id(settings)
        self.conn: Connection | None = None
        self.state = PublisherState()
        self.rounds = 0
        self.last_error: str | None = None

    def run(self) -> None:
        backoff = self.settings.mqtt_interval
        renew_at = 0.0
        try:
            while not self.stop.is_set():
                wait = self.settings.mqtt_interval
                try:
                    if time.monotonic() >= renew_at:          # the lease is renewed well before it ends
                        if take_lease(self.settings.database_url, self.owner):
                            renew_at = time.monotonic() + LEASE_S / 3
                        else:
                            renew_at = 0.0
                    if not renew_at:                          # another process publishes: stand by
                        self._drop(clean=False)
                        wait = LEASE_S / 3
                    else:
                        if self.conn is None or not self.conn.connected:
                            self._drop(clean=False)
                            conn = Connection(self.settings, self.owner)
                            conn.open()
                            self.conn, self.state.fresh = conn, True
                            log.info("MQTT: connected to %s:%s as %s", conn.host, conn.port, self.owner)
                        publish_round(self.settings, self.conn, self.state, self.owner)
                        self.rounds += 1
                        self.last_error, backoff = None, self.settings.mqtt_interval
                except BrokerUnavailable as exc:
                    if self.last_error != str(exc):
                        log.warning("MQTT: %s; retrying", exc)
                    self.last_error = str(exc)
                    self._drop(clean=False)
                    backoff = wait = min(2 * backoff, 30.0)
                except Exception as exc:                      # the database away: the next round retries
                    log.warning("MQTT publishing round failed: %s", exc)
                    self.last_error = str(exc)
                    wait = min(5.0, 10 * self.settings.mqtt_interval)
                self.stop.wait(wait)
        finally:
            self._drop(clean=True)
            try:
                release_lease(self.settings.database_url, self.owner)
            except Exception:
                pass

    def _drop(self, clean: bool) -> None:
        if self.conn is not None:
            self.conn.close(clean=clean)
            self.conn = None
