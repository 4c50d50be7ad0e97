"""Webhooks: URL checks, signatures and outbox delivery against a local HTTPS receiver.

Every connection goes to 127.0.0.1; names that would resolve elsewhere are answered by a
substituted resolver, and refused targets are refused before any connection.
"""
from __future__ import annotations

import socket
import threading
import time
from datetime import timedelta

import pytest
from sqlalchemy import select

from service import webhooks
from service.db import engine_for, migrate, session_scope
from service.errors import Unprocessable
from service.models import Job, WebhookDelivery, utcnow
from service.settings import Settings
from tests.tls_util import make_ca_and_server_cert, start_receiver

SECRET = "s3cret"


@pytest.fixture(scope="module")
def tls(tmp_path_factory):
    return make_ca_and_server_cert(tmp_path_factory.mktemp("tls"), dns_names=("localhost", "hooks.test"),
                                   ips=("127.0.0.1",))


@pytest.fixture
def receiver(tls):
    rec, server, thread = start_receiver(tls)
    yield rec
    server.shutdown()
    server.server_close()
    thread.join(5)


@pytest.fixture
def make_settings(tmp_path, tls):
    def make(**kw) -> Settings:
        base = dict(data_dir=tmp_path, database_url=f"sqlite:///{tmp_path / 'x.db'}",
                    webhook_allow_hosts=["127.0.0.1"], webhook_secret=SECRET, webhook_ca_file=tls.ca_cert,
                    webhook_max_attempts=5, webhook_timeout=3.0)
        base.update(kw)
        return Settings(_env_file=None, **base)
    return make


@pytest.fixture
def settings(make_settings):
    st = make_settings()
    migrate(st.database_url)
    yield st
    engine_for(st.database_url).dispose()


_n = iter(range(10**6))


def add_job(st: Settings, url: str, events: int = 1) -> list[int]:
    """A job with ``webhook_url`` and ``events`` enqueued events; returns the delivery ids."""
    job_id = f"job{next(_n):05d}"
    with session_scope(st.database_url) as s:
        job = Job(id=job_id, state="succeeded", owner="local", name="part.stl", mesh_sha256="0" * 64,
                  mesh_size=123, mesh_format="stl", params={"layer_height": 0.2}, webhook_url=url)
        s.add(job)
        s.flush()
        for i in range(events):
            webhooks.enqueue(s, job, "job.succeeded", {"job_id": job_id, "state": "succeeded", "n": i})
    with session_scope(st.database_url) as s:
        return list(s.scalars(select(WebhookDelivery.id).where(WebhookDelivery.job_id == job_id)
                              .order_by(WebhookDelivery.id)))


def row(st: Settings, delivery_id: int) -> WebhookDelivery:
    with session_scope(st.database_url) as s:
        return s.get(WebhookDelivery, delivery_id)


def later(st: Settings, delivery_id: int, by: float = 0.0):
    return row(st, delivery_id).next_at + timedelta(seconds=by)


def fake_resolver(table: dict[str, list[str]]):
    def getaddrinfo(host, port, *args, **kw):
        if host not in table:
            raise socket.gaierror(socket.EAI_NONAME, f"{host} not in the test resolver")
        out = []
        for a in table[host]:
            if ":" in a:
                out.append((socket.AF_INET6, socket.SOCK_STREAM, 6, "", (a, port, 0, 0)))
            else:
                out.append((socket.AF_INET, socket.SOCK_STREAM, 6, "", (a, port)))
        return out
    return getaddrinfo


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# ------------------------------------------------------------------------------ signing
def test_sign_and_verify():
    body = b'{"a":1}'
    ts = int(time.time())
    header = webhooks.sign(SECRET, ts, body)
    assert header.startswith(f"t={ts},v1=") and len(header.split("v1=")[1]) == 64
    assert webhooks.verify_signature(SECRET, header, body)
    assert not webhooks.verify_signature("wrong", header, body)
    assert not webhooks.verify_signature(SECRET, header, body + b" ")
    assert not webhooks.verify_signature(SECRET, header, body, now=ts + 301)
    assert webhooks.verify_signature(SECRET, header, body, now=ts + 299)
    assert webhooks.verify_signature(SECRET, header, body, tolerance=10**10, now=0)
    for bad in ("", "garbage", f"t={ts}", "v1=" + "0" * 64, f"t=x,v1={header.split('v1=')[1]}",
                header.replace("v1=", "v1=0"), f"t={ts},t={ts},v1={header.split('v1=')[1]}"):
        assert not webhooks.verify_signature(SECRET, bad, body), bad
    # several v1 values (secret rotation): one matching suffices
    assert webhooks.verify_signature(SECRET, f"t={ts},v1={'0' * 64},v1={header.split('v1=')[1]}", body)


def test_backoff_grows_with_jitter_and_cap():
    lo = [webhooks.backoff_seconds(n, rng=lambda: 0.999999) for n in range(1, 15)]
    hi = [webhooks.backoff_seconds(n, rng=lambda: 0.0) for n in range(1, 15)]
    assert hi[:4] == [2.0, 4.0, 8.0, 16.0]
    assert max(hi) == 600.0 and hi[-1] == 600.0
    assert all(a < b for a, b in zip(hi[:8], lo[1:9]))        # jitter never reorders successive delays
    assert all(0.75 * h <= x <= h for x, h in zip(lo, hi))


# ------------------------------------------------------------------------- URL checks
@pytest.mark.parametrize("url, why", [
    ("http://127.0.0.1/hook", "scheme"),
    ("file:///etc/passwd", "scheme"),
    ("gopher://127.0.0.1:70/_x", "scheme"),
    ("ftp://127.0.0.1/x", "scheme"),
    ("127.0.0.1/hook", "scheme"),
    ("https://example.com/hook", "allow-list"),
    ("https://127.0.0.1.evil.com/", "allow-list"),
    ("https://evil.com#@127.0.0.1/", "fragment"),
    ("https://user:pw@127.0.0.1/hook", "user info"),
    ("https://127.0.0.1@evil.com/", "user info"),
    ("https://evil.com\\@127.0.0.1/", "backslash"),
    ("https://[::1]/hook", "allow-list"),
    ("https://2130706433/", "numeric"),
    ("https://0x7f.1/", "numeric"),
    ("https://127.1/", "numeric"),
    ("https://127.0.0.1:0/", "port"),
    ("https://127.0.0.1:99999/", "port"),
    ("https://127.0.0.1:x/", "port"),
    ("https://127.0.0.1/hook#frag", "fragment"),
    ("https:// 127.0.0.1/", "whitespace"),
    ("https:///hook", "no host"),
    ("https://127.0.0.1/" + "a" * 2000, "2000"),
])
def test_check_webhook_url_rejects(make_settings, url, why):
    st = make_settings()
    with pytest.raises(Unprocessable) as ei:
        webhooks.check_webhook_url(url, st)
    err = ei.value
    assert err.code == "webhook_not_allowed" and err.status == 422
    assert why in err.message, err.message
    assert "pw" not in err.message
    assert err.body()["error"]["code"] == "webhook_not_allowed"


def test_check_webhook_url_accepts_and_normalises(make_settings):
    st = make_settings(webhook_allow_hosts=["127.0.0.1", "[::1]", "Hooks.Example.COM", "bücher.example"])
    check = webhooks.check_webhook_url
    assert check("https://127.0.0.1/hook?x=1", st) == "https://127.0.0.1/hook?x=1"
    assert check("HTTPS://127.0.0.1:8443", st) == "https://127.0.0.1:8443/"
    assert check("https://[::1]:9000/h", st) == "https://[::1]:9000/h"
    assert check("https://[0:0:0:0:0:0:0:1]/h", st) == "https://[::1]/h"
    assert check("https://HOOKS.example.com./a", st) == "https://hooks.example.com/a"
    assert check("https://BÜCHER.example/a", st) == "https://xn--bcher-kva.example/a"
    assert check("https://xn--bcher-kva.example/a", st) == "https://xn--bcher-kva.example/a"
    # exact host match: no sub-domains, no parent domains
    for url in ("https://a.hooks.example.com/", "https://example.com/"):
        with pytest.raises(Unprocessable):
            check(url, st)


def test_check_webhook_url_http_only_when_allowed(make_settings):
    assert webhooks.check_webhook_url("http://127.0.0.1:8080/h", make_settings(webhook_allow_http=True)) \
        == "http://127.0.0.1:8080/h"
    with pytest.raises(Unprocessable, match="https:// only"):
        webhooks.check_webhook_url("http://127.0.0.1:8080/h", make_settings())


def test_check_webhook_url_empty_allow_list(make_settings):
    with pytest.raises(Unprocessable, match="no webhook hosts are allow-listed"):
        webhooks.check_webhook_url("https://127.0.0.1/", make_settings(webhook_allow_hosts=[], webhook_secret=""))


def test_resolve_target_guards(make_settings, monkeypatch):
    monkeypatch.setattr(webhooks, "_getaddrinfo", fake_resolver({
        "public.test": ["93.184.216.34", "2606:2800:220:1:248:1893:25c8:1946"],
        "mixed.test": ["93.184.216.34", "10.0.0.7"],
        "mapped.test": ["::ffff:127.0.0.1"],
        "sixtofour.test": ["2002:7f00:1::1"],
        "meta.test": ["169.254.169.254"],
        "cgnat.test": ["100.64.1.1"],
        "multicast.test": ["224.0.1.1"],
        "zero.test": ["0.0.0.0"],
        "loop.test": ["127.0.0.1"],
    }))
    st = make_settings(webhook_allow_hosts=["public.test", "mixed.test", "loop.test", "127.0.0.1"])
    assert webhooks.resolve_target("public.test", 443, st) == ["93.184.216.34", "2606:2800:220:1:248:1893:25c8:1946"]
    assert webhooks.resolve_target("loop.test", 443, st) == ["127.0.0.1"]      # literal is allow-listed too
    assert webhooks.resolve_target("127.0.0.1", 443, st) == ["127.0.0.1"]
    for host in ("mixed.test", "mapped.test", "sixtofour.test", "meta.test", "cgnat.test", "multicast.test",
                 "zero.test"):
        with pytest.raises(webhooks.TargetRefused, match="non-public"):
            webhooks.resolve_target(host, 443, st)


# ----------------------------------------------------------------------------- delivery
def test_delivery_is_signed_and_marked(settings, receiver):
    (did,) = add_job(settings, receiver.url("/hook"))
    assert row(settings, did).state == "pending"
    counts = webhooks.deliver_due(settings)
    assert counts == {"delivered": 1, "retried": 0, "failed": 0}
    r = row(settings, did)
    assert (r.state, r.attempts, r.last_error) == ("delivered", 1, None) and r.delivered_at is not None

    (req,) = receiver.requests
    assert req.path == "/hook"
    h = req.headers
    assert h["content-type"] == "application/json"
    assert h["user-agent"] == "hollowprint-webhook/1"
    assert h["x-hollowprint-event"] == "job.succeeded"
    assert h["x-hollowprint-delivery"] == str(did)
    body = req.json()
    assert body["delivery_id"] == str(did) and body["event"] == "job.succeeded"
    assert body["state"] == "succeeded" and body["n"] == 0
    sig = h["x-hollowprint-signature"]
    assert webhooks.verify_signature(SECRET, sig, req.body)
    assert not webhooks.verify_signature("wrong-secret", sig, req.body)
    assert not webhooks.verify_signature(SECRET, sig, req.body.replace(b"succeeded", b"failed"))

    # nothing is due any more
    assert webhooks.deliver_due(settings, now=utcnow() + timedelta(hours=1)) == {"delivered": 0, "retried": 0,
                                                                                 "failed": 0}
    assert len(receiver.requests) == 1


def test_no_webhook_url_no_row(settings):
    with session_scope(settings.database_url) as s:
        job = Job(id="nohook", state="queued", owner="local", name="p.stl", mesh_sha256="0" * 64, mesh_size=1,
                  mesh_format="stl", params={})
        s.add(job)
        s.flush()
        webhooks.enqueue(s, job, "job.queued", {"job_id": "nohook"})
    with session_scope(settings.database_url) as s:
        assert s.scalars(select(WebhookDelivery)).all() == []


def test_503_twice_then_delivered(settings, receiver):
    receiver.fail_next = 2
    (did,) = add_job(settings, receiver.url())
    t0 = utcnow()
    assert webhooks.deliver_due(settings, now=t0)["retried"] == 1
    r1 = row(settings, did)
    assert (r1.state, r1.attempts) == ("pending", 1) and "HTTP 503" in r1.last_error
    d1 = (r1.next_at - t0).total_seconds()
    assert 1.5 <= d1 <= 2.0

    # not due yet just before next_at
    assert webhooks.deliver_due(settings, now=r1.next_at - timedelta(milliseconds=1))["retried"] == 0
    assert len(receiver.requests) == 1

    t1 = r1.next_at
    assert webhooks.deliver_due(settings, now=t1)["retried"] == 1
    r2 = row(settings, did)
    d2 = (r2.next_at - t1).total_seconds()
    assert r2.attempts == 2 and r2.next_at > r1.next_at and 3.0 <= d2 <= 4.0 and d2 > d1

    assert webhooks.deliver_due(settings, now=r2.next_at) == {"delivered": 1, "retried": 0, "failed": 0}
    r3 = row(settings, did)
    assert (r3.state, r3.attempts, r3.last_error) == ("delivered", 3, None)
    assert r3.delivered_at == r2.next_at
    assert len(receiver.requests) == 3
    assert len({q.headers["x-hollowprint-delivery"] for q in receiver.requests}) == 1
    assert len({q.body for q in receiver.requests}) == 1
    assert all(webhooks.verify_signature(SECRET, q.headers["x-hollowprint-signature"], q.body)
               for q in receiver.requests)


def test_404_fails_at_once(settings, receiver):
    (did,) = add_job(settings, receiver.url("/missing"))
    assert webhooks.deliver_due(settings) == {"delivered": 0, "retried": 0, "failed": 1}
    r = row(settings, did)
    assert (r.state, r.attempts) == ("failed", 1) and "HTTP 404" in r.last_error
    assert webhooks.deliver_due(settings, now=utcnow() + timedelta(days=1))["failed"] == 0
    assert len(receiver.requests) == 1


def test_redirect_not_followed(settings, receiver):
    (did,) = add_job(settings, receiver.url("/redirect"))
    assert webhooks.deliver_due(settings)["failed"] == 1
    r = row(settings, did)
    assert r.state == "failed" and "redirect" in r.last_error
    assert [q.path for q in receiver.requests] == ["/redirect"]


def test_unreachable_retried_then_failed(make_settings):
    st = make_settings(webhook_max_attempts=3)
    migrate(st.database_url)
    (did,) = add_job(st, f"https://127.0.0.1:{free_port()}/hook")
    now = utcnow()
    for attempt in (1, 2):
        assert webhooks.deliver_due(st, now=now) == {"delivered": 0, "retried": 1, "failed": 0}
        r = row(st, did)
        assert (r.state, r.attempts) == ("pending", attempt) and "connection" in r.last_error
        now = r.next_at
    assert webhooks.deliver_due(st, now=now) == {"delivered": 0, "retried": 0, "failed": 1}
    r = row(st, did)
    assert (r.state, r.attempts) == ("failed", 3) and "gave up after 3 attempts" in r.last_error
    assert webhooks.deliver_due(st, now=now + timedelta(days=1))["failed"] == 0


def test_untrusted_certificate_is_not_delivered(make_settings, receiver):
    st = make_settings(webhook_ca_file=None)            # the test CA is unknown: TLS must fail
    migrate(st.database_url)
    (did,) = add_job(st, receiver.url())
    assert webhooks.deliver_due(st)["retried"] == 1
    assert "CERTIFICATE_VERIFY_FAILED" in row(st, did).last_error
    assert receiver.requests == []


def test_name_resolving_to_loopback_is_refused(make_settings, receiver):
    # "localhost" is listed but 127.0.0.1 is not: the real resolver gives a loopback address
    st = make_settings(webhook_allow_hosts=["localhost"])
    migrate(st.database_url)
    url = receiver.url(host="localhost")
    assert webhooks.check_webhook_url(url, st) == url               # fine at submission ...
    (did,) = add_job(st, url)
    assert webhooks.deliver_due(st) == {"delivered": 0, "retried": 0, "failed": 1}   # ... refused at delivery
    r = row(st, did)
    assert r.state == "failed" and "non-public address" in r.last_error
    assert receiver.requests == []


def test_rebinding_name_is_refused_before_connecting(make_settings, receiver, monkeypatch):
    monkeypatch.setattr(webhooks, "_getaddrinfo", fake_resolver({"rebind.test": ["93.184.216.34", "10.0.0.7"]}))
    st = make_settings(webhook_allow_hosts=["rebind.test", "127.0.0.1"])
    migrate(st.database_url)
    (did,) = add_job(st, f"https://rebind.test:{receiver.port}/hook")
    assert webhooks.deliver_due(st)["failed"] == 1
    assert "10.0.0.7" in row(st, did).last_error
    assert receiver.requests == []


def test_allow_listed_name_is_pinned_to_vetted_address(make_settings, receiver, monkeypatch):
    calls = []
    resolver = fake_resolver({"hooks.test": ["127.0.0.1"]})
    monkeypatch.setattr(webhooks, "_getaddrinfo", lambda *a, **k: calls.append(a[0]) or resolver(*a, **k))
    st = make_settings(webhook_allow_hosts=["hooks.test", "127.0.0.1"])
    migrate(st.database_url)
    (did,) = add_job(st, f"https://hooks.test:{receiver.port}/hook")
    assert webhooks.deliver_due(st)["delivered"] == 1
    (req,) = receiver.requests
    assert req.headers["host"] == f"hooks.test:{receiver.port}"
    assert receiver.sni == ["hooks.test"]               # TLS checked against the name, not the IP
    assert calls == ["hooks.test"]                      # resolved once, by the guard


def test_dns_failure_is_retried(make_settings, monkeypatch):
    monkeypatch.setattr(webhooks, "_getaddrinfo", fake_resolver({}))
    st = make_settings(webhook_allow_hosts=["gone.test"])
    migrate(st.database_url)
    (did,) = add_job(st, "https://gone.test/hook")
    assert webhooks.deliver_due(st)["retried"] == 1
    assert "name resolution failed" in row(st, did).last_error


def test_allow_list_change_fails_queued_delivery(make_settings, receiver):
    st = make_settings()
    migrate(st.database_url)
    (did,) = add_job(st, receiver.url())
    st2 = make_settings(webhook_allow_hosts=["other.example"])
    assert webhooks.deliver_due(st2)["failed"] == 1
    assert "not in the allow-list" in row(st, did).last_error
    assert receiver.requests == []


def test_concurrent_workers_send_each_delivery_once(settings, receiver):
    receiver.delay = 0.03
    ids = add_job(settings, receiver.url(), events=8) + add_job(settings, receiver.url(), events=4)
    start = threading.Barrier(3)
    results, errors = [], []

    def work():
        try:
            start.wait(5)
            results.append(webhooks.deliver_due(settings))
        except Exception as e:          # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=work) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    assert not errors
    assert sum(r["delivered"] for r in results) == len(ids)
    assert sum(r["retried"] + r["failed"] for r in results) == 0
    sent = [q.headers["x-hollowprint-delivery"] for q in receiver.requests]
    assert sorted(sent) == sorted(str(i) for i in ids)              # each exactly once
    assert all(row(settings, i).state == "delivered" and row(settings, i).attempts == 1 for i in ids)
    assert sum(1 for r in results if r["delivered"]) >= 2           # the work was actually shared


def test_crashed_sender_lease_expires_and_last_attempt_gives_up(make_settings, receiver):
    st = make_settings(webhook_max_attempts=2)
    migrate(st.database_url)
    (did,) = add_job(st, receiver.url())
    now = utcnow()
    # two senders claim and "die" without reporting back
    for _ in range(2):
        c = webhooks._claim(st.database_url, did, now, st)
        assert c is not None and c != "failed"
        assert webhooks._claim(st.database_url, did, now, st) is None       # leased: nobody else gets it
        now = c.lease_until
    assert webhooks.deliver_due(st, now=now) == {"delivered": 0, "retried": 0, "failed": 1}
    r = row(st, did)
    assert r.state == "failed" and "did not finish" in r.last_error
    assert receiver.requests == []


def test_limit(settings, receiver):
    ids = add_job(settings, receiver.url(), events=3)
    assert webhooks.deliver_due(settings, limit=2)["delivered"] == 2
    assert webhooks.deliver_due(settings, limit=2)["delivered"] == 1
    assert len(receiver.requests) == len(ids)


def test_a_trickling_receiver_cannot_hold_a_delivery_past_its_deadline(make_settings):
    """Issue 17 item 7: a receiver trickling one header byte every 1.5 s held a delivery (and the
    reconciler) 39 s, since httpx's timeouts are per network operation. Here the bytes come every
    0.3 s, well inside the 1 s per-operation timeout: without a total deadline the delivery would
    complete (its 2xx line arrives after ~6 s); with a 2 s deadline it is cut off and retried."""
    import threading
    stop = threading.Event()
    sent = []
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(4)
    port = srv.getsockname()[1]

    def serve():
        srv.settimeout(0.2)
        while not stop.is_set():
            try:
                conn, _ = srv.accept()
            except OSError:
                continue
            with conn:
                conn.settimeout(0.2)
                try:
                    conn.recv(65536)
                except OSError:
                    pass
                for b in b"HTTP/1.1 200 OK\r\nContent-Length: 0\r\n\r\n":
                    if stop.wait(0.3):
                        return
                    try:
                        conn.sendall(bytes([b]))
                        sent.append(b)
                    except OSError:
                        break
    t = threading.Thread(target=serve, daemon=True)
    t.start()
    try:
        st = make_settings(webhook_allow_http=True, webhook_timeout=1.0, webhook_deadline=2.0)
        migrate(st.database_url)
        (d,) = add_job(st, f"http://127.0.0.1:{port}/hook")
        counts = webhooks.deliver_due(st)
        assert counts["retried"] == 1 and counts["delivered"] == 0, counts
        r = row(st, d)
        assert r.state == "pending" and "deadline of 2 s" in r.last_error, r.last_error
        assert len(sent) < len(b"HTTP/1.1 200 OK\r\nContent-Length: 0\r\n\r\n")     # cut off mid-answer
    finally:
        stop.set()
        t.join(5)
        srv.close()


def test_webhooks_are_sent_off_the_reconcilers_thread(make_settings):
    """A delivery may take up to its deadline: it runs on its own thread, never in the round that
    lapses leases and re-queues jobs."""
    from worker import reconciler
    st = make_settings()
    migrate(st.database_url)
    rc = reconciler.Reconciler(st, app=None)
    assert isinstance(rc.webhooks, reconciler.WebhookSender) and rc.webhooks.name == "webhooks"
    import inspect
    assert "deliver_due" not in inspect.getsource(reconciler.reconcile_once)
    assert reconciler.Reconciler(make_settings(webhook_allow_hosts=[]), app=None).webhooks is None
