"""API keys with roles.

A key reads ``hp_<id>_<secret>``: ``id`` (12 hex digits) is public and names the key in
logs and job records; only sha256(secret) is stored. Secrets carry 256 random bits, so a
plain hash is as strong as a slow KDF here and keeps a check to microseconds. A checked
key is remembered in memory for ``settings.key_cache_seconds`` (revocation takes effect
within that time). Roles: ``submitter`` < ``operator`` < ``admin``; ``machine`` stands apart
(agents), and ``admin`` may do everything.
"""
from __future__ import annotations

import hashlib
import hmac
import re
import secrets
import threading
import time
from dataclasses import dataclass

from sqlalchemy import select

from .db import session_scope
from .errors import Forbidden, NotFound, Unauthorized, Unprocessable
from .models import ApiKey, Role, utcnow

_KEY = re.compile(r"^hp_([0-9a-f]{12})_([A-Za-z0-9_\-]{20,100})$")
LOCAL = "local"      # the identity of keyless loopback mode


@dataclass(frozen=True)
class Principal:
    key_id: str
    role: Role
    name: str = ""

    def has(self, *roles: Role) -> bool:
        return self.role == Role.admin or self.role in roles

    @property
    def sees_all_jobs(self) -> bool:
        return self.role in (Role.admin, Role.operator)


LOCAL_ADMIN = Principal(LOCAL, Role.admin, "keyless loopback")


def _hash(secret: str) -> str:
    return hashlib.sha256(secret.encode()).hexdigest()


_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.\-]{0,63}$")


def _check_assignment(role: Role, machine_id: str | None, pools: list[str] | None) -> None:
    if machine_id is None and not pools:
        return
    if role != Role.machine:
        raise Unprocessable("only a machine key is assigned a machine id and pools", code="assignment_invalid")
    for v in [machine_id, *(pools or [])]:
        if v is None or not _ID.match(v):
            raise Unprocessable(f"machine ids and pools are 1-64 letters, digits, '_', '-' or '.', not {v!r}",
                                code="assignment_invalid")


def create_key(db_url: str, name: str, role: str, machine_id: str | None = None,
               pools: list[str] | None = None) -> tuple[str, ApiKey]:
    """Create a key; returns the full key (shown once) and its record. A machine key may be
    assigned its machine id and pools at once (or later, :func:`assign_key`): it can register
    only that machine, in those pools."""
    try:
        r = Role(role)
    except ValueError:
        raise Unprocessable(f"unknown role {role!r}; use one of {', '.join(x.value for x in Role)}",
                            code="role_invalid") from None
    if not name or len(name) > 100:
        raise Unprocessable("a key needs a name of 1 to 100 characters", code="name_invalid")
    _check_assignment(r, machine_id, pools)
    kid = secrets.token_hex(6)
    secret = secrets.token_urlsafe(32)
    rec = ApiKey(id=kid, name=name, role=r.value, secret_hash=_hash(secret), created_at=utcnow(),
                 machine_id=machine_id, pools=sorted(set(pools)) if pools else None)
    with session_scope(db_url) as s:
        s.add(rec)
    return f"hp_{kid}_{secret}", rec


def assign(s, key_id: str, machine_id: str, pools: list[str] | None) -> ApiKey:
    """Assign machine key ``key_id`` its machine id and pools (in session ``s``): an operator's or
    an admin's act; the key can then register only that machine, in those pools."""
    rec = s.get(ApiKey, key_id) if len(key_id) <= 16 else None
    if rec is None:
        raise NotFound(f"no key {key_id[:20]!r}", code="key_not_found")
    _check_assignment(Role(rec.role), machine_id, pools)
    if machine_id is None:
        raise Unprocessable("an assignment names the machine id", code="assignment_invalid")
    rec.machine_id, rec.pools = machine_id, sorted(set(pools)) if pools else None
    return rec


def assign_key(db_url: str, key_id: str, machine_id: str, pools: list[str] | None) -> ApiKey:
    with session_scope(db_url) as s:
        return assign(s, key_id, machine_id, pools)


def revoke_key(db_url: str, key_id: str) -> ApiKey:
    with session_scope(db_url) as s:
        rec = s.get(ApiKey, key_id)
        if rec is None:
            raise NotFound(f"no key {key_id!r}", code="key_not_found")
        if rec.revoked_at is None:
            rec.revoked_at = utcnow()
        return rec


def list_keys(db_url: str) -> list[ApiKey]:
    with session_scope(db_url) as s:
        return list(s.scalars(select(ApiKey).order_by(ApiKey.created_at)))


class KeyChecker:
    """Resolves ``Authorization: Bearer`` (or ``X-API-Key``) to a :class:`Principal`."""

    def __init__(self, db_url: str, cache_seconds: float = 5.0) -> None:
        self.db_url = db_url
        self.ttl = cache_seconds
        self._cache: dict[str, tuple[float, Principal]] = {}
        self._lock = threading.Lock()

    def cached(self, token: str | None) -> Principal | None:
        hit = self._cache.get(token) if token else None
        if hit is not None and hit[0] > time.monotonic():
            return hit[1]
        return None

    def check(self, token: str | None) -> Principal:
        if not token:
            raise Unauthorized()
        now = time.monotonic()
        hit = self._cache.get(token)
        if hit is not None and hit[0] > now:
            return hit[1]
        m = _KEY.match(token)
        if m is None:
            raise Unauthorized("malformed API key", code="key_invalid")
        kid, secret = m.groups()
        with session_scope(self.db_url) as s:
            rec = s.get(ApiKey, kid)
            ok = rec is not None and hmac.compare_digest(rec.secret_hash, _hash(secret))
            if not ok:
                raise Unauthorized("unknown API key", code="key_invalid")
            if rec.revoked_at is not None:
                raise Unauthorized("this API key has been revoked", code="key_revoked")
            p = Principal(rec.id, Role(rec.role), rec.name)
        with self._lock:
            if len(self._cache) > 10_000:
                self._cache.clear()
            self._cache[token] = (now + self.ttl, p)
        return p


def require(p: Principal, *roles: Role) -> Principal:
    if not p.has(*roles):
        need = " or ".join(r.value for r in roles)
        raise Forbidden(f"this action needs the role {need}; your key has {p.role.value}",
                        code="role_forbidden", required=[r.value for r in roles], role=p.role.value)
    return p
