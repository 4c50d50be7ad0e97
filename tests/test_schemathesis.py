"""schemathesis against openapi/openapi.json on a running app (auth on): no server error,
no response outside the documented statuses, schemas and content types."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from service_util import ROOT, create_key, service_env, start_api

pytestmark = pytest.mark.slow


def test_schemathesis_finds_no_server_error(tmp_path):
    st = Path(sys.executable).with_name("schemathesis")
    if not st.exists():
        st = shutil.which("schemathesis")
    assert st, "schemathesis is a test dependency"
    env = service_env(tmp_path / "data")
    api, url = start_api(env, tmp_path / "api.log")
    try:
        key = create_key(env, "operator", "schemathesis")
        budget = os.environ.get("HOLLOWPRINT_SCHEMATHESIS_SECONDS", "30")
        cmd = [str(st), "run", str(ROOT / "openapi" / "openapi.json"), "-u", url, "-H", f"Authorization: Bearer {key}",
               "--checks", "not_a_server_error,response_schema_conformance,content_type_conformance,"
                           "status_code_conformance",
               "-n", "25", "--max-time", budget, "--request-timeout", "15", "--seed", "20261214",
               # the SSE stream stays open until a job ends; it is tested in test_service_api.py
               "--exclude-path", "/v1/jobs/{job_id}/events", "--exclude-path", "/v1/events"]
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=int(budget) + 120,
                             env={**os.environ, "SCHEMATHESIS_TELEMETRY": "false"})
        tail = "\n".join(out.stdout.splitlines()[-60:])
        assert out.returncode == 0, f"schemathesis failed:\n{tail}\n--- api log ---\n{api.tail()}"
        assert "Traceback" not in api.log.read_text(errors="replace"), api.tail(200)
    finally:
        api.stop()
