"""The agent's side of the service protocol (see docs/api.md, "Machine agents").

Every call has a timeout; network failures raise :class:`ServiceUnavailable` (the agent
keeps the robot stopped and retries), and answers that mean "this claim is no longer yours"
raise :class:`LeaseLost` (the agent must stop and never move again on its own).
Downloads are streamed to a file and checked against the sha256 the service lists.
"""
from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx


class ServiceError(Exception):
    def __init__(self, message: str, status: int | None = None, code: str | None = None) -> None:
        super().__init__(message)
        self.status, self.code = status, code


class ServiceUnavailable(ServiceError):
    """The service could not be reached (or answered 5xx): retry later, do not move."""


class LeaseLost(ServiceError):
    """The claim is gone (the lease lapsed, an operator took the job back)."""


class ChecksumMismatch(ServiceError):
    """A downloaded artefact's bytes do not match the sha256 the service lists."""


@dataclass
class ClaimedJob:
    job: dict[str, Any]
    token: str
    lease_seconds: float
    resume_from: int

    @property
    def id(self) -> str:
        return self.job["id"]

    def artefact(self, name: str) -> dict[str, Any] | None:
        return next((a for a in self.job.get("artefacts", []) if a["name"] == name), None)


class ServiceClient:
    def __init__(self, base_url: str, key: str, machine_id: str, timeout: float = 10.0,
                 transport: httpx.BaseTransport | None = None) -> None:
        self.machine_id = machine_id
        self.http = httpx.Client(base_url=base_url.rstrip("/"), timeout=timeout, transport=transport,
                                 headers={"Authorization": f"Bearer {key}", "User-Agent": "hollowprint-agent/1"},
                                 trust_env=False, follow_redirects=False)

    def close(self) -> None:
        self.http.close()

    # ------------------------------------------------------------------ plumbing
    def _call(self, method: str, path: str, **kw) -> httpx.Response:
        try:
            r = self.http.request(method, path, **kw)
        except httpx.HTTPError as exc:
            raise ServiceUnavailable(f"{method} {path}: {type(exc).__name__}: {exc}") from exc
        if r.status_code >= 500:
            raise ServiceUnavailable(f"{method} {path}: HTTP {r.status_code}", r.status_code)
        if r.status_code >= 400:
            try:
                err = r.json()["error"]
                code, msg = err["code"], err["message"]
            except Exception:
                code, msg = None, r.text[:300]
            cls = LeaseLost if code in ("lease_lost",) or (r.status_code == 409 and path.endswith(
                ("/lease", "/progress", "/finish"))) else ServiceError
            raise cls(f"{method} {path}: {r.status_code} {code}: {msg}", r.status_code, code)
        return r

    def _body(self, token: str, **extra) -> dict:
        return {"machine_id": self.machine_id, "token": token, **extra}

    # ------------------------------------------------------------------ protocol
    def register(self, pool: str | None, info: dict[str, Any]) -> dict:
        return self._call("POST", "/v1/machines", json={"machine_id": self.machine_id, "pool": pool,
                                                        "info": info}).json()

    def heartbeat(self, state: str, job_id: str | None = None, layer: int | None = None,
                  info: dict | None = None) -> dict:
        return self._call("POST", f"/v1/machines/{self.machine_id}/heartbeat",
                          json={"state": state, "job_id": job_id, "layer": layer, "info": info or {}}).json()

    def claim(self) -> ClaimedJob | None:
        r = self._call("POST", f"/v1/machines/{self.machine_id}/claim")
        if r.status_code == 204:
            return None
        d = r.json()
        return ClaimedJob(d["job"], d["token"], float(d["lease_seconds"]), int(d["resume_from"]))

    def renew(self, job_id: str, token: str, timeout: float | None = None) -> str | None:
        """Renew the lease; returns an operator's pending command (pause/resume/cancel) or None.
        ``timeout`` (s) bounds this call below the client's default."""
        kw = {} if timeout is None else {"timeout": timeout}
        return self._call("POST", f"/v1/jobs/{job_id}/lease", json=self._body(token), **kw).json().get("command")

    def progress(self, job_id: str, token: str, layers_done: int, detail: dict | None = None) -> str | None:
        return self._call("POST", f"/v1/jobs/{job_id}/progress",
                          json=self._body(token, layers_done=layers_done, detail=detail)).json().get("command")

    def finish(self, job_id: str, token: str, outcome: str, layers_done: int | None = None,
               reason: str | None = None, detail: dict | None = None) -> dict:
        return self._call("POST", f"/v1/jobs/{job_id}/finish",
                          json=self._body(token, outcome=outcome, layers_done=layers_done, reason=reason,
                                          detail=detail)).json()

    def job(self, job_id: str) -> dict:
        return self._call("GET", f"/v1/jobs/{job_id}").json()

    def download(self, artefact: dict[str, Any], dest: Path) -> Path:
        """Stream an artefact to ``dest`` (atomically) and check its sha256."""
        dest = Path(dest)
        dest.parent.mkdir(parents=True, exist_ok=True)
        tmp = dest.with_name(f".{dest.name}.part")
        h = hashlib.sha256()
        try:
            with self.http.stream("GET", artefact["url"]) as r:
                if r.status_code != 200:
                    raise ServiceError(f"download of {artefact['name']}: HTTP {r.status_code}", r.status_code)
                with open(tmp, "wb") as f:
                    for chunk in r.iter_bytes(1 << 20):
                        h.update(chunk)
                        f.write(chunk)
        except httpx.HTTPError as exc:
            tmp.unlink(missing_ok=True)
            raise ServiceUnavailable(f"download of {artefact['name']}: {exc}") from exc
        if h.hexdigest() != artefact["sha256"]:
            tmp.unlink(missing_ok=True)
            raise ChecksumMismatch(f"artefact {artefact['name']}: sha256 {h.hexdigest()[:16]}… does not match the "
                                   f"listed {artefact['sha256'][:16]}…", code="checksum_mismatch")
        os.replace(tmp, dest)
        return dest
