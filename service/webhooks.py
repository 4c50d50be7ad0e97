"""Job webhooks: target checks, signing and the outbox delivery loop.

A job submitted with a ``webhook_url`` gets one HTTP ``POST`` per state change. The call is
written to the ``webhook_deliveries`` outbox (:func:`enqueue`) in the same transaction as the
state change, and sent later by :func:`deliver_due` — so a change is never notified without
having happened, and a notification survives a crash (delivery is *at least once*: a receiver
should de-duplicate by the delivery id).

Targets
    :func:`check_webhook_url` runs at submission: ``https://`` only (``http://`` only when
    ``webhook_allow_http``), no user info, and the host — lower-cased, IDNA-encoded, an IP
    literal normalised — must equal an entry of ``webhook_allow_hosts``. At delivery the URL
    is checked again (the allow-list may have changed), a host name is resolved and the
    delivery is refused when any resolved address is not public (private, loopback,
    link-local, multicast, reserved, unspecified, shared, or such an IPv4 address embedded in
    IPv6) unless that address literal is itself allow-listed. The connection then goes to
    the vetted address (TLS server name and ``Host`` stay the host name, so the certificate
    is still checked against the name): a second DNS answer cannot move it elsewhere.
    Redirects are never followed; proxies from the environment are never used.

Request
    ``POST`` of a JSON object: the event's payload plus ``"event"`` and ``"delivery_id"``
    (a string). Headers: ``Content-Type: application/json``, ``User-Agent:
    hollowprint-webhook/1``, ``X-Hollowprint-Event``, ``X-Hollowprint-Delivery`` (the same
    delivery id; identical on every retry) and ``X-Hollowprint-Signature``.

Signature
    ``X-Hollowprint-Signature: t=<unix time, seconds>,v1=<hex>`` where ``<hex>`` is
    ``HMAC-SHA256(key=webhook_secret, msg=b"<t>." + body)`` over the exact body bytes. A
    receiver recomputes it, compares in constant time and rejects a ``t`` more than a few
    minutes (default 300 s) from its clock; :func:`verify_signature` does all of that.

Outcome
    2xx: delivered. A network error, a timeout, 408, 429 or 5xx: retried after an
    exponential backoff with jitter (:func:`backoff_seconds`: base 2 s, factor 2, cap 600 s,
    minus up to 25 % jitter) until ``webhook_max_attempts`` attempts, then failed. Any other
    status (3xx included: redirects are not followed, other 4xx) or a refused target: failed
    at once. ``last_error`` keeps the reason. All durations are in seconds.
"""
from __future__ import annotations

import hashlib
import hmac
import ipaddress
import json
import logging
import random
import re
import socket
import ssl
import time
from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta
from typing import Any
from urllib.parse import urlsplit, urlunsplit

import httpcore
import httpx
import idna
from sqlalchemy import select, update
from sqlalchemy.orm import Session

from .db import session_scope
from .errors import Unprocessable
from .models import Job, WebhookDelivery, utcnow

log = logging.getLogger("hollowprint.webhooks")

MAX_URL_LENGTH = 2000
USER_AGENT = "hollowprint-webhook/1"
SIGNATURE_HEADER = "X-Hollowprint-Signature"
EVENT_HEADER = "X-Hollowprint-Event"
DELIVERY_HEADER = "X-Hollowprint-Delivery"

BACKOFF_BASE = 2.0          # seconds before the 2nd attempt
BACKOFF_FACTOR = 2.0
BACKOFF_CAP = 600.0         # seconds (10 min)
BACKOFF_JITTER = 0.25       # a delay is shortened by a random share of up to this
MAX_ADDRESSES = 3           # resolved addresses tried in turn when a connection fails
MAX_ERROR_CHARS = 1000

_RETRY_STATUSES = {408, 429}
_BAD_CHARS = re.compile(r"[\x00-\x20\x7f\\]")
_LABEL = re.compile(r"^[a-z0-9](?:[a-z0-9-]{0,61}[a-z0-9])?$")
_NUMERIC_LABEL = re.compile(r"^(?:0x[0-9a-f]*|[0-9]+)$")
_NAT64 = ipaddress.ip_network("64:ff9b::/96")

# resolver used at delivery (a module attribute so tests can substitute it)
_getaddrinfo = socket.getaddrinfo


# ------------------------------------------------------------------------ target checks
def _not_allowed(reason: str, message: str) -> Unprocessable:
    return Unprocessable(f"webhook_url is not allowed: {message}", code="webhook_not_allowed", reason=reason)


def _normalize_host(host: str, *, bracketed: bool = False) -> str:
    """Canonical form of a URL host: an IP literal compressed, a name lower-case IDNA (ASCII).

    Raises ``ValueError`` for anything that is neither.
    """
    if bracketed or ":" in host:
        if "%" in host:
            raise ValueError("IPv6 zone identifiers are not allowed")
        return ipaddress.IPv6Address(host).compressed
    if host.endswith("."):
        host = host[:-1]
    if not host:
        raise ValueError("empty host")
    try:
        return str(ipaddress.IPv4Address(host))
    except ValueError:
        pass
    try:
        name = idna.encode(host, uts46=True).decode("ascii").lower()
    except (idna.IDNAError, UnicodeError) as e:
        raise ValueError(f"invalid host name ({e})") from None
    labels = name.split(".")
    if len(name) > 253 or not all(_LABEL.match(label) for label in labels):
        raise ValueError("invalid host name")
    if _NUMERIC_LABEL.match(labels[-1]):
        # "2130706433", "0x7f.1", "127.1": resolvers read these as IPv4 addresses
        raise ValueError("numeric host that is not a dotted-quad IPv4 address")
    return name


def _allowed_hosts(settings) -> set[str]:
    out = set()
    for entry in settings.webhook_allow_hosts or ():
        e = entry.strip()
        bracketed = e.startswith("[") and e.endswith("]")
        if bracketed:
            e = e[1:-1]
        try:
            out.add(_normalize_host(e, bracketed=bracketed))
        except ValueError:
            log.warning("ignoring invalid webhook_allow_hosts entry %r", entry)
    return out


@dataclass(frozen=True)
class _Target:
    url: str            # normalised URL
    scheme: str
    host: str           # normalised host (no brackets)
    port: int
    is_ip: bool


def _parse_target(url: str, settings) -> _Target:
    if not isinstance(url, str) or not url:
        raise _not_allowed("invalid", "it must be a non-empty string")
    if len(url) > MAX_URL_LENGTH:
        raise _not_allowed("too_long", f"it is longer than {MAX_URL_LENGTH} characters")
    if _BAD_CHARS.search(url):
        raise _not_allowed("invalid", "it contains whitespace, control characters or a backslash")
    try:
        parts = urlsplit(url)
    except ValueError as e:
        raise _not_allowed("invalid", f"it is not a valid URL ({e})") from None
    scheme = parts.scheme.lower()
    allowed_schemes = ("https", "http") if settings.webhook_allow_http else ("https",)
    if scheme not in allowed_schemes:
        only = "https:// or http://" if settings.webhook_allow_http else "https:// only"
        raise _not_allowed("scheme", f"scheme {scheme + ':' if scheme else '(none)'} is not accepted ({only})")
    netloc = parts.netloc
    if "@" in netloc:
        raise _not_allowed("userinfo", "it must not contain user info (user:password@)")
    if not netloc:
        raise _not_allowed("no_host", "it has no host")
    if parts.fragment or url.endswith("#"):
        raise _not_allowed("fragment", "it must not contain a fragment (#...)")

    if netloc.startswith("["):
        end = netloc.find("]")
        if end < 0:
            raise _not_allowed("invalid", "unterminated IPv6 literal")
        raw_host, rest, bracketed = netloc[1:end], netloc[end + 1:], True
        if rest and not rest.startswith(":"):
            raise _not_allowed("invalid", "junk after the IPv6 literal")
        port_s = rest[1:] if rest else None
    else:
        raw_host, sep, port_s = netloc.partition(":")
        bracketed = False
        if not sep:
            port_s = None
    if port_s is not None:
        if not port_s.isdigit() or not port_s.isascii() or not 0 < int(port_s) < 65536:
            raise _not_allowed("port", f"port {port_s!r} is not a number from 1 to 65535")
        port = int(port_s)
    else:
        port = 443 if scheme == "https" else 80
    try:
        host = _normalize_host(raw_host, bracketed=bracketed)
    except ValueError as e:
        raise _not_allowed("host", f"host {raw_host!r} is not valid: {e}") from None
    is_ip = _is_ip(host)
    allowed = _allowed_hosts(settings)
    if not allowed:
        raise _not_allowed("not_allow_listed", "no webhook hosts are allow-listed (webhook_allow_hosts is empty)")
    if host not in allowed:
        raise _not_allowed("not_allow_listed", f"host {host!r} is not in the allow-list (webhook_allow_hosts)")

    shown = f"[{host}]" if ":" in host else host
    if port_s is not None:
        shown = f"{shown}:{port}"
    norm = urlunsplit((scheme, shown, parts.path or "/", parts.query, ""))
    return _Target(url=norm, scheme=scheme, host=host, port=port, is_ip=is_ip)


def check_webhook_url(url: str, settings) -> str:
    """Validate a job's ``webhook_url`` at submission and return it normalised.

    Accepted: ``https://host[:port]/path?query`` (``http://`` too when
    ``settings.webhook_allow_http``), at most 2000 characters, no user info, no fragment, and
    the host (lower-cased, IDNA, IP literals normalised, a trailing dot dropped) equal to an
    entry of ``settings.webhook_allow_hosts`` — an exact match, no sub-domains. Anything else
    raises :class:`~service.errors.Unprocessable` with code ``webhook_not_allowed``, a message
    saying why and ``details.reason`` (``scheme``, ``userinfo``, ``not_allow_listed``, ...).
    """
    return _parse_target(url, settings).url


def _is_ip(host: str) -> bool:
    try:
        ipaddress.ip_address(host)
        return True
    except ValueError:
        return False


def _embedded_v4(ip: ipaddress.IPv6Address) -> ipaddress.IPv4Address | None:
    if ip.ipv4_mapped is not None:
        return ip.ipv4_mapped
    if ip.sixtofour is not None:
        return ip.sixtofour
    if ip.teredo is not None:
        return ip.teredo[1]
    if ip in _NAT64:
        return ipaddress.IPv4Address(int(ip) & 0xFFFFFFFF)
    return None


def is_public_address(ip: ipaddress.IPv4Address | ipaddress.IPv6Address) -> bool:
    """True for a globally routable unicast address (and any IPv4 address it embeds)."""
    if (ip.is_private or ip.is_loopback or ip.is_link_local or ip.is_multicast or ip.is_reserved
            or ip.is_unspecified or not ip.is_global):
        return False
    if isinstance(ip, ipaddress.IPv6Address):
        if ip.is_site_local:
            return False
        v4 = _embedded_v4(ip)
        if v4 is not None:
            return is_public_address(v4)
    return True


class TargetRefused(Exception):
    """The target may not be called (policy); the delivery fails without retry."""


def resolve_target(host: str, port: int, settings) -> list[str]:
    """The addresses a delivery to ``host`` may connect to, in resolver order.

    An allow-listed IP literal is returned as is. A name is resolved with
    ``socket.getaddrinfo``; :class:`TargetRefused` is raised when any address it resolves to
    is not public and not itself allow-listed. ``socket.gaierror`` (a transient failure) is
    passed on.
    """
    if _is_ip(host):
        return [host]
    allowed = _allowed_hosts(settings)
    infos = _getaddrinfo(host, port, type=socket.SOCK_STREAM, proto=socket.IPPROTO_TCP)
    addrs: list[str] = []
    for family, _type, _proto, _canon, sockaddr in infos:
        if family not in (socket.AF_INET, socket.AF_INET6):
            continue
        raw = str(sockaddr[0])
        ip = ipaddress.ip_address(raw.split("%", 1)[0])
        literal = ip.compressed
        if not is_public_address(ip) and literal not in allowed:
            raise TargetRefused(f"host {host!r} resolves to the non-public address {literal}, "
                                "which is not itself in the allow-list")
        if literal not in addrs:
            addrs.append(literal)
    if not addrs:
        raise socket.gaierror(f"no IPv4/IPv6 address for {host!r}")
    return addrs


# ------------------------------------------------------------------------------ signing
def sign(secret: str, timestamp: int, body: bytes) -> str:
    """``"t=<timestamp>,v1=<hex HMAC-SHA256(secret, b'<timestamp>.' + body)>"``.

    ``timestamp`` is Unix time in whole seconds; ``body`` the exact bytes sent.
    """
    ts = int(timestamp)
    mac = hmac.new(secret.encode("utf-8"), f"{ts}.".encode("ascii") + body, hashlib.sha256).hexdigest()
    return f"t={ts},v1={mac}"


def verify_signature(secret: str, header: str, body: bytes, tolerance: float = 300, now: float | None = None) -> bool:
    """Check an ``X-Hollowprint-Signature`` header against the received ``body`` bytes.

    True when some ``v1`` value equals the HMAC of ``b"<t>." + body`` (constant-time compare)
    and ``t`` is within ``tolerance`` seconds of ``now`` (Unix seconds, default the clock).
    Malformed headers give False.
    """
    if not secret or not header:
        return False
    ts: int | None = None
    sigs: list[str] = []
    for item in header.split(","):
        key, sep, value = item.strip().partition("=")
        if not sep:
            return False
        if key == "t":
            if ts is not None or not value.isascii() or not value.isdigit():
                return False
            ts = int(value)
        elif key == "v1":
            sigs.append(value)
    if ts is None or not sigs:
        return False
    if abs((time.time() if now is None else now) - ts) > tolerance:
        return False
    expected = sign(secret, ts, body).split(",v1=", 1)[1]
    ok = False
    for s in sigs:
        ok |= hmac.compare_digest(expected.encode("ascii"), s.encode("utf-8", "replace"))
    return ok


# ------------------------------------------------------------------------------ outbox
def enqueue(session: Session, job: Job, event: str, payload: dict[str, Any]) -> None:
    """Add an outbox row for ``job``'s ``event`` (no-op when the job has no webhook_url).

    Call it in the transaction that makes the change being notified. ``payload`` must be
    JSON-serialisable (checked here, so a bad payload fails the transaction, not the sender).
    """
    if not job.webhook_url:
        return
    if not event or len(event) > 32:
        raise ValueError(f"webhook event name must be 1..32 characters, not {event!r}")
    clean = json.loads(json.dumps(payload))
    session.add(WebhookDelivery(job_id=job.id, url=job.webhook_url, event=event, payload=clean,
                                state="pending", attempts=0, next_at=utcnow(), created_at=utcnow()))


def backoff_seconds(attempts: int, rng: Callable[[], float] = random.random) -> float:
    """Delay in seconds before the next try after ``attempts`` failed attempts (>= 1).

    ``min(600, 2 * 2 ** (attempts - 1))`` shortened by a random 0..25 % (jitter): about 2, 4,
    8, ... seconds, never more than 600.
    """
    n = max(1, attempts)
    delay = min(BACKOFF_CAP, BACKOFF_BASE * BACKOFF_FACTOR ** min(n - 1, 30))
    return delay * (1.0 - BACKOFF_JITTER * rng())


def lease_seconds(settings) -> float:
    """How long a claimed delivery is reserved for its sender (seconds) before others may retry it."""
    return 60.0 + min(2 * MAX_ADDRESSES * settings.webhook_timeout, settings.webhook_deadline)


def _utc(t: datetime | None) -> datetime:
    if t is None:
        return utcnow()
    if t.tzinfo is None:
        return t.replace(tzinfo=UTC)
    return t.astimezone(UTC)


def _trim(msg: str) -> str:
    return msg if len(msg) <= MAX_ERROR_CHARS else msg[:MAX_ERROR_CHARS - 3] + "..."


@dataclass
class _Claim:
    id: int
    url: str
    event: str
    payload: dict[str, Any]
    attempts: int          # including this one
    lease_until: datetime


def _claim(db_url: str, delivery_id: int, now: datetime, settings) -> _Claim | None | str:
    """Reserve one due row atomically; None when another sender got it, "failed" when it gave up."""
    lease_until = now + timedelta(seconds=lease_seconds(settings))
    W = WebhookDelivery
    with session_scope(db_url) as s:
        res = s.execute(update(W)
                        .where(W.id == delivery_id, W.state == "pending", W.next_at <= now)
                        .values(next_at=lease_until, attempts=W.attempts + 1)
                        .execution_options(synchronize_session=False))
        if res.rowcount != 1:
            return None
        row = s.execute(select(W.url, W.event, W.payload, W.attempts).where(W.id == delivery_id)).one()
        if row.attempts > settings.webhook_max_attempts:
            # an earlier sender claimed the last attempt and never reported back (crashed)
            s.execute(update(W).where(W.id == delivery_id)
                      .values(state="failed", attempts=row.attempts - 1,
                              last_error=f"gave up after {row.attempts - 1} attempts (the last one did not finish)")
                      .execution_options(synchronize_session=False))
            return "failed"
        return _Claim(delivery_id, row.url, row.event, dict(row.payload or {}), row.attempts, lease_until)


def _finish(db_url: str, c: _Claim, **values: Any) -> bool:
    W = WebhookDelivery
    with session_scope(db_url) as s:
        res = s.execute(update(W)
                        .where(W.id == c.id, W.state == "pending", W.next_at == c.lease_until)
                        .values(**values)
                        .execution_options(synchronize_session=False))
        if res.rowcount != 1:
            log.warning("webhook delivery %s: claim expired before its result was recorded (%s)", c.id, values)
            return False
        return True


def _ssl_context(settings) -> ssl.SSLContext:
    ctx = ssl.create_default_context()
    if settings.webhook_ca_file:
        ctx.load_verify_locations(cafile=str(settings.webhook_ca_file))
    return ctx


class _DeadlineStream(httpcore.NetworkStream):
    """A network stream whose every read and write waits at most until a fixed deadline: a
    receiver trickling one byte at a time cannot hold a delivery past it (httpx's timeouts are
    per network operation, so a byte every 1.5 s kept a 5 s timeout alive for 39 s)."""

    def __init__(self, inner: httpcore.NetworkStream, deadline: float) -> None:
        self._inner, self._deadline = inner, deadline

    def _left(self, timeout: float | None, what: str) -> float:
        left = self._deadline - time.monotonic()
        if left <= 0:
            raise (httpcore.ReadTimeout if what == "read" else httpcore.WriteTimeout)(
                "the delivery's total deadline passed")
        return left if timeout is None else min(timeout, left)

    def read(self, max_bytes: int, timeout: float | None = None) -> bytes:
        return self._inner.read(max_bytes, self._left(timeout, "read"))

    def write(self, buffer: bytes, timeout: float | None = None) -> None:
        self._inner.write(buffer, self._left(timeout, "write"))

    def close(self) -> None:
        self._inner.close()

    def start_tls(self, ssl_context, server_hostname=None, timeout=None) -> httpcore.NetworkStream:
        return _DeadlineStream(self._inner.start_tls(ssl_context, server_hostname, self._left(timeout, "read")),
                               self._deadline)

    def get_extra_info(self, info: str):
        return self._inner.get_extra_info(info)


class _DeadlineBackend(httpcore.SyncBackend):
    def __init__(self, deadline: float) -> None:
        self._deadline = deadline

    def connect_tcp(self, host, port, timeout=None, local_address=None, socket_options=None):
        left = self._deadline - time.monotonic()
        if left <= 0:
            raise httpcore.ConnectTimeout("the delivery's total deadline passed")
        stream = super().connect_tcp(host, port, left if timeout is None else min(timeout, left),
                                     local_address, socket_options)
        return _DeadlineStream(stream, self._deadline)


def _deadline_client(ssl_context: ssl.SSLContext, timeout: httpx.Timeout, deadline: float) -> httpx.Client:
    """An httpx client whose connections end at ``deadline`` (time.monotonic) whatever the peer does."""
    transport = httpx.HTTPTransport(verify=ssl_context, trust_env=False, retries=0)
    pool = transport._pool                       # httpx 0.27-0.29 (pinned): the httpcore pool it wraps
    assert isinstance(pool, httpcore.ConnectionPool) and hasattr(pool, "_network_backend")
    pool._network_backend = _DeadlineBackend(deadline)
    return httpx.Client(transport=transport, trust_env=False, follow_redirects=False, timeout=timeout)


def _send(c: _Claim, settings, client: httpx.Client | None, ssl_ctx: Callable[[], ssl.SSLContext]) -> tuple[str, str | None]:
    """One attempt: ("delivered", None), ("retry", reason) or ("failed", reason). The attempt,
    over every address, ends ``settings.webhook_deadline`` seconds after it starts."""
    deadline = time.monotonic() + settings.webhook_deadline
    try:
        target = _parse_target(c.url, settings)
    except Unprocessable as e:
        return "failed", f"target refused: {e.message}"
    if not settings.webhook_secret:
        return "failed", "webhook_secret is empty"
    try:
        addrs = resolve_target(target.host, target.port, settings)
    except TargetRefused as e:
        return "failed", f"target refused: {e}"
    except (OSError, UnicodeError) as e:
        return "retry", f"name resolution failed: {e}"

    payload = dict(c.payload)
    payload["event"] = c.event
    payload["delivery_id"] = str(c.id)
    body = json.dumps(payload, separators=(",", ":"), sort_keys=True).encode("utf-8")
    headers = {"Content-Type": "application/json", "User-Agent": USER_AGENT, EVENT_HEADER: c.event,
               DELIVERY_HEADER: str(c.id), SIGNATURE_HEADER: sign(settings.webhook_secret, int(time.time()), body)}
    url = httpx.URL(target.url)
    extensions: dict[str, Any] = {}
    if not target.is_ip:
        headers["Host"] = url.netloc.decode("ascii")
        extensions["sni_hostname"] = target.host
    timeout = httpx.Timeout(settings.webhook_timeout)

    last = "no address tried"
    for addr in addrs[:MAX_ADDRESSES]:
        if time.monotonic() >= deadline:
            return "retry", f"no answer within the delivery's deadline of {settings.webhook_deadline:g} s ({last})"
        pinned = url if target.is_ip else url.copy_with(host=addr)
        own = None
        try:
            if client is None:
                # a client per attempt: no pooled connection is reused under another host name
                own = _deadline_client(ssl_ctx(), timeout, deadline)
            cl = client or own
            req = cl.build_request("POST", pinned, content=body, headers=headers, timeout=timeout, extensions=extensions)
            resp = cl.send(req, follow_redirects=False, stream=True)
            try:
                status = resp.status_code
            finally:
                resp.close()
        except (httpx.ConnectError, httpx.ConnectTimeout) as e:
            last = f"connection to {addr} port {target.port} failed: {e or type(e).__name__}"
            continue
        except httpx.TimeoutException as e:
            if time.monotonic() >= deadline:
                return "retry", f"no answer within the delivery's deadline of {settings.webhook_deadline:g} s"
            return "retry", f"timeout after {settings.webhook_timeout:g} s: {e or type(e).__name__}"
        except (httpx.HTTPError, OSError, ssl.SSLError) as e:
            return "retry", f"{type(e).__name__}: {e}"
        finally:
            if own is not None:
                own.close()
        if 200 <= status < 300:
            return "delivered", None
        if status in _RETRY_STATUSES or 500 <= status < 600:
            return "retry", f"HTTP {status}"
        if 300 <= status < 400:
            return "failed", f"HTTP {status}: redirects are not followed"
        return "failed", f"HTTP {status} (permanent)"
    return "retry", last


def deliver_due(settings, *, now: datetime | None = None, limit: int = 50,
                client: httpx.Client | None = None) -> dict[str, int]:
    """Send up to ``limit`` due deliveries; returns ``{"delivered": n, "retried": n, "failed": n}``.

    Due means ``state = 'pending' and next_at <= now`` (``now``: aware UTC datetime, default
    the clock; tests pass a later one instead of sleeping). Safe to run in several workers
    at once: each row is claimed by a conditional ``UPDATE`` (``next_at`` moved
    :func:`lease_seconds` ahead, ``attempts`` + 1) before it is sent, and a row claimed by
    another worker is skipped; a sender that dies leaves the row to be retried once its
    lease ends. No database transaction is open while sending. Each attempt uses
    ``settings.webhook_timeout`` seconds per network phase (connect, write, read), verifies TLS
    against the system CAs plus ``settings.webhook_ca_file`` and never follows redirects.
    ``client`` (an ``httpx.Client``) replaces the per-attempt client built here; it must verify
    TLS itself.
    """
    counts = {"delivered": 0, "retried": 0, "failed": 0}
    db_url = settings.database_url
    W = WebhookDelivery
    due_at = _utc(now)
    with session_scope(db_url) as s:
        ids = s.scalars(select(W.id).where(W.state == "pending", W.next_at <= due_at)
                        .order_by(W.next_at, W.id).limit(limit)).all()

    ctx: list[ssl.SSLContext] = []

    def ssl_ctx() -> ssl.SSLContext:
        if not ctx:
            ctx.append(_ssl_context(settings))
        return ctx[0]

    for delivery_id in ids:
        t = _utc(now)
        c = _claim(db_url, delivery_id, t, settings)
        if c is None:
            continue
        if c == "failed":
            counts["failed"] += 1
            continue
        try:
            outcome, reason = _send(c, settings, client, ssl_ctx)
        except Exception as e:           # a bug must not leave the row leased
            log.exception("webhook delivery %s: unexpected error", c.id)
            outcome, reason = "retry", f"internal error: {type(e).__name__}: {e}"
        done = _utc(now)
        if outcome == "delivered":
            if _finish(db_url, c, state="delivered", delivered_at=done, last_error=None):
                counts["delivered"] += 1
        elif outcome == "retry" and c.attempts < settings.webhook_max_attempts:
            next_at = done + timedelta(seconds=backoff_seconds(c.attempts))
            if _finish(db_url, c, next_at=next_at, last_error=_trim(f"attempt {c.attempts}: {reason}")):
                counts["retried"] += 1
            log.info("webhook delivery %s: attempt %d failed (%s); retry at %s", c.id, c.attempts, reason, next_at)
        else:
            if outcome == "retry":
                reason = f"gave up after {c.attempts} attempts; last: {reason}"
            if _finish(db_url, c, state="failed", last_error=_trim(reason or "failed")):
                counts["failed"] += 1
            log.warning("webhook delivery %s failed: %s", c.id, reason)
    return counts
