"""The deployment files: Dockerfile, .dockerignore and docker-compose.yml.

No Docker engine is needed: the compose file is read as YAML and checked against the
settings and the CLI it drives; the Dockerfile is read by a small parser. Where the
``docker compose`` plugin is installed, ``docker compose config -q`` validates the file
against the Compose specification too (it needs no engine).
"""
from __future__ import annotations

import json
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

yaml = pytest.importorskip("yaml", reason="PyYAML is needed to read docker-compose.yml")

from service.settings import Settings  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
COMPOSE_FILE = ROOT / "docker-compose.yml"
DOCKERFILE = ROOT / "Dockerfile"
DOCKERIGNORE = ROOT / ".dockerignore"

REQUIRED_SERVICES = {"api", "worker", "redis", "postgres", "minio", "minio-init", "agent"}
APP_SUBCOMMANDS = {"serve", "worker", "agent"}
FIELDS = set(Settings.model_fields)
SECRETISH = re.compile(r"(SECRET|PASSWORD|PASSWD|TOKEN|ACCESS_KEY|PRIVATE_KEY|API_KEY)", re.I)
# dummy values for the variables the compose file requires (${VAR:?...})
DUMMY_ENV = {"POSTGRES_PASSWORD": "pg-secret-123", "MINIO_ROOT_USER": "hpminio", "MINIO_ROOT_PASSWORD": "minio-secret-123",
             "WEBHOOK_SECRET": "whsec-123"}


# --- helpers ------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def compose() -> dict:
    doc = yaml.safe_load(COMPOSE_FILE.read_text())
    assert isinstance(doc, dict) and isinstance(doc.get("services"), dict)
    return doc


@pytest.fixture(scope="module")
def services(compose) -> dict:
    return compose["services"]


_VAR = re.compile(r"\$(?:\$|\{(?P<braced>[^}]*)\}|(?P<bare>[A-Za-z_][A-Za-z0-9_]*))")
_BRACED = re.compile(r"^(?P<name>[A-Za-z_][A-Za-z0-9_]*)(?:(?P<op>:?[-?+])(?P<arg>.*))?$", re.S)


class MissingVariable(KeyError):
    pass


def interpolate(value: str, env: dict[str, str]) -> str:
    """Compose's variable interpolation (``$$``, ``$VAR``, ``${VAR}``, ``:-``, ``-``, ``:?``, ``?``, ``:+``, ``+``)."""
    def sub(m: re.Match) -> str:
        if m.group(0) == "$$":
            return "$"
        if m.group("bare"):
            return env.get(m.group("bare"), "")
        b = _BRACED.match(m.group("braced"))
        assert b, f"bad interpolation {m.group(0)!r}"
        name, op, arg = b.group("name"), b.group("op"), b.group("arg")
        val = env.get(name)
        unset_or_empty = not val
        if op in (":-", "-"):
            return arg if (unset_or_empty if op == ":-" else val is None) else val
        if op in (":?", "?"):
            if unset_or_empty if op == ":?" else val is None:
                raise MissingVariable(f"{name}: {arg}")
            return val
        if op in (":+", "+"):
            return arg if (not unset_or_empty if op == ":+" else val is not None) else ""
        return val or ""
    return _VAR.sub(sub, value)


def variables(value: str) -> list[tuple[str, str | None]]:
    """The (name, operator) of every variable referenced in ``value``."""
    out = []
    for m in _VAR.finditer(value):
        if m.group("bare"):
            out.append((m.group("bare"), None))
        elif m.group("braced") is not None:
            b = _BRACED.match(m.group("braced"))
            assert b, f"bad interpolation {m.group(0)!r}"
            out.append((b.group("name"), b.group("op")))
    return out


def all_strings(node) -> list[str]:
    """Every string value of the parsed file (what Compose interpolates; comments are not)."""
    if isinstance(node, dict):
        return [s for v in node.values() for s in all_strings(v)]
    if isinstance(node, list):
        return [s for v in node for s in all_strings(v)]
    return [node] if isinstance(node, str) else []


def file_variables(compose: dict) -> list[tuple[str, str | None]]:
    return [v for s in all_strings(compose) for v in variables(s)]


def env_of(svc: dict) -> dict[str, str]:
    env = svc.get("environment") or {}
    if isinstance(env, list):
        env = dict(item.split("=", 1) if "=" in item else (item, "") for item in env)
    return {str(k): "" if v is None else str(v).lower() if isinstance(v, bool) else str(v) for k, v in env.items()}


def command_of(svc: dict) -> list[str]:
    cmd = svc.get("command")
    if cmd is None:
        return []
    return shlex.split(cmd) if isinstance(cmd, str) else [str(c) for c in cmd]


def app_image(services: dict) -> str:
    return services["api"]["image"]


def app_services(services: dict) -> dict[str, dict]:
    """The services that run the project's image (built here)."""
    img = app_image(services)
    return {n: s for n, s in services.items() if s.get("build") or s.get("image") == img}


def depends_on(svc: dict) -> dict[str, str]:
    deps = svc.get("depends_on") or {}
    if isinstance(deps, list):
        return {d: "service_started" for d in deps}
    return {d: (spec or {}).get("condition", "service_started") for d, spec in deps.items()}


def has_healthcheck(svc: dict) -> bool:
    hc = svc.get("healthcheck")
    return bool(hc) and not hc.get("disable") and bool(hc.get("test")) and hc.get("test") != ["NONE"]


def duration_s(value) -> float:
    if isinstance(value, int | float):
        return float(value)
    parts = re.fullmatch(r"(?:(\d+)h)?(?:(\d+)m(?!s))?(?:(\d+)s)?(?:(\d+)ms)?", str(value).strip())
    assert parts and any(parts.groups()), f"bad duration {value!r}"
    h, m, s, ms = (int(g or 0) for g in parts.groups())
    return 3600 * h + 60 * m + s + ms / 1000


def published_ports(svc: dict) -> list[tuple[str, str | None, str]]:
    """(host_ip, published, target) of every port of a service; host_ip "" = all interfaces."""
    out = []
    for p in svc.get("ports") or []:
        if isinstance(p, dict):
            out.append((p.get("host_ip", ""), None if p.get("published") is None else str(p["published"]),
                        str(p["target"])))
            continue
        s = str(p).split("/", 1)[0]
        if s.startswith("["):                                  # [::1]:5432:5432
            ip, rest = s[1:].split("]", 1)
            parts = [ip] + rest.lstrip(":").split(":")
        else:
            parts = s.split(":")
        if len(parts) == 1:
            out.append(("", None, parts[0]))                   # a random host port on all interfaces
        elif len(parts) == 2:
            out.append(("", parts[0], parts[1]))
        else:
            out.append((parts[0], parts[1], parts[2]))
    return out


def volume_sources(svc: dict) -> list[tuple[str, str, str, bool]]:
    """(type, source, target, read_only) of a service's volumes."""
    out = []
    for v in svc.get("volumes") or []:
        if isinstance(v, dict):
            out.append((v.get("type", "volume"), str(v.get("source", "")), str(v["target"]), bool(v.get("read_only"))))
            continue
        parts = str(v).split(":")
        if len(parts) == 1:
            out.append(("volume", "", parts[0], False))        # anonymous
            continue
        src, dst, mode = parts[0], parts[1], parts[2] if len(parts) > 2 else ""
        kind = "bind" if src.startswith((".", "/", "~", "$")) else "volume"
        out.append((kind, src, dst, "ro" in mode.split(",")))
    return out


# --- compose: structure ----------------------------------------------------------------------

def test_required_services_present(services):
    assert REQUIRED_SERVICES <= set(services), f"missing: {REQUIRED_SERVICES - set(services)}"
    assert "build" in services["api"], "the api service builds the image from the Dockerfile"
    assert set(app_services(services)) >= {"api", "worker", "agent"}


def test_app_services_run_hollowprint_subcommands(services):
    for name, svc in app_services(services).items():
        cmd = command_of(svc)
        assert cmd, f"{name}: no command (the image's CMD would run serve)"
        assert cmd[0] == "hollowprint", f"{name}: command {cmd} does not start with hollowprint"
        assert len(cmd) > 1 and cmd[1] in APP_SUBCOMMANDS, f"{name}: subcommand of {cmd} not in {APP_SUBCOMMANDS}"
        assert "entrypoint" not in svc, f"{name}: overrides the entrypoint"
    assert command_of(services["api"])[:2] == ["hollowprint", "serve"]
    assert "--no-worker" in command_of(services["api"])
    assert command_of(services["worker"]) == ["hollowprint", "worker", "--concurrency", "2"]
    assert command_of(services["agent"]) == ["hollowprint", "agent", "--config", "/etc/hollowprint/agent.toml"]


def test_hollowprint_env_names_are_settings_fields(compose, services):
    seen = set()
    for name, svc in services.items():
        for key in env_of(svc):
            if key.upper().startswith("HOLLOWPRINT_"):
                assert key == key.upper(), f"{name}: {key} is not upper case"
                field = key[len("HOLLOWPRINT_"):].lower()
                assert field in FIELDS, f"{name}: {key} is no field of service.settings.Settings"
                seen.add(key)
        assert not svc.get("env_file") or all(not str(f).endswith(".py") for f in svc["env_file"])
    # a ${HOLLOWPRINT_...} interpolation would look like a setting of the container: it must be one
    for var, _ in file_variables(compose):
        if var.startswith("HOLLOWPRINT_"):
            assert var[len("HOLLOWPRINT_"):].lower() in FIELDS, f"${{{var}}} is no field of Settings"
    assert {"HOLLOWPRINT_DATABASE_URL", "HOLLOWPRINT_BROKER_URL", "HOLLOWPRINT_STORE_URL",
            "HOLLOWPRINT_S3_ENDPOINT_URL", "HOLLOWPRINT_S3_ACCESS_KEY", "HOLLOWPRINT_S3_SECRET_KEY",
            "HOLLOWPRINT_AUTH", "HOLLOWPRINT_WEBHOOK_SECRET"} <= seen


@pytest.mark.parametrize("name", ["api", "worker"])
def test_service_environment_makes_valid_settings(services, monkeypatch, tmp_path, name):
    """The settings a server container gets (after interpolation) validate and point at the stack."""
    env = {k: interpolate(v, DUMMY_ENV) for k, v in env_of(services[name]).items()}
    for k in list(os.environ):
        if k.startswith("HOLLOWPRINT_"):
            monkeypatch.delenv(k)
    for k, v in env.items():
        monkeypatch.setenv(k, v)
    monkeypatch.chdir(tmp_path)                                  # no stray .env
    s = Settings()
    assert s.database_url.startswith("postgresql") and "@postgres:5432/hollowprint" in s.database_url
    assert DUMMY_ENV["POSTGRES_PASSWORD"] in s.database_url
    assert s.broker_url.startswith("redis://redis:6379")
    assert s.store_url.startswith("s3://") and s.s3_endpoint_url == "http://minio:9000"
    assert (s.s3_access_key, s.s3_secret_key) == (DUMMY_ENV["MINIO_ROOT_USER"], DUMMY_ENV["MINIO_ROOT_PASSWORD"])
    assert s.auth is True and s.webhook_secret == DUMMY_ENV["WEBHOOK_SECRET"]
    assert not s.is_sqlite and not s.embedded_broker


def test_secrets_come_from_required_variables(services):
    """No secret is written in the file, and none has a default: each is a ${VAR:?...}."""
    for name, svc in services.items():
        for key, value in env_of(svc).items():
            if not SECRETISH.search(key) and "_URL" not in key:
                continue
            refs = variables(value)
            if "_URL" in key:                                   # a URL may carry a password
                m = re.match(r"^[a-z0-9+]+://[^:/@]+:(?P<pw>[^@]+)@", value)
                if m:
                    assert re.fullmatch(r"\$\{[A-Za-z_][A-Za-z0-9_]*:\?[^}]*\}", m.group("pw")), \
                        f"{name}: the password in {key} is not a required variable"
                continue
            assert refs and all(op in (":?", "?") for _, op in refs), \
                f"{name}: {key} must be set from a required variable (${{VAR:?...}}), not {value!r}"
            with pytest.raises(MissingVariable):
                interpolate(value, {})
    # the must-set ones of the brief
    for name, key in [("api", "HOLLOWPRINT_WEBHOOK_SECRET"), ("worker", "HOLLOWPRINT_WEBHOOK_SECRET"),
                      ("api", "HOLLOWPRINT_S3_SECRET_KEY"), ("minio", "MINIO_ROOT_PASSWORD"),
                      ("minio", "MINIO_ROOT_USER"), ("postgres", "POSTGRES_PASSWORD")]:
        with pytest.raises(MissingVariable):
            interpolate(env_of(services[name])[key], {})


def test_required_variables_are_documented(compose):
    text = COMPOSE_FILE.read_text()
    header = "\n".join(line for line in text.splitlines() if line.startswith("#"))
    required = {v for v, op in file_variables(compose) if op in (":?", "?")}
    assert required >= set(DUMMY_ENV)
    for var in {v for v, _ in file_variables(compose)}:
        assert var in header, f"${{{var}}} is not documented in the comment block at the top"


def test_depends_on_conditions(services):
    for name, svc in services.items():
        for dep, cond in depends_on(svc).items():
            assert dep in services, f"{name} depends on unknown service {dep}"
            target = services[dep]
            assert cond in ("service_started", "service_healthy", "service_completed_successfully"), cond
            if cond == "service_healthy":
                assert has_healthcheck(target), f"{name} waits for {dep} to be healthy, but {dep} has no healthcheck"
            if cond == "service_completed_successfully":
                assert str(target.get("restart", "no")) in ("no", "on-failure") or target.get("restart") is False, \
                    f"{dep} is waited for to complete but restarts"
            if target.get("profiles"):
                assert set(target["profiles"]) & set(svc.get("profiles") or []), \
                    f"{name} depends on {dep}, which only runs with profile(s) {target['profiles']}"
    for name in ("api", "worker"):
        deps = depends_on(services[name])
        for infra in ("postgres", "redis", "minio"):
            assert deps.get(infra) == "service_healthy", f"{name} must wait for {infra} to be healthy"
        assert deps.get("minio-init") == "service_completed_successfully"


def test_healthchecks(services):
    assert "pg_isready" in " ".join(map(str, services["postgres"]["healthcheck"]["test"]))
    assert "redis-cli" in services["redis"]["healthcheck"]["test"] and "ping" in services["redis"]["healthcheck"]["test"]
    assert has_healthcheck(services["minio"]) and has_healthcheck(services["api"])
    api_test = " ".join(services["api"]["healthcheck"]["test"])
    port = command_of(services["api"])[command_of(services["api"]).index("--port") + 1]
    assert "urllib" in api_test and f"127.0.0.1:{port}/healthz" in api_test
    # the image's HEALTHCHECK probes the API port: any other service of the image replaces it
    for name, svc in app_services(services).items():
        if command_of(svc)[1] != "serve":
            assert "healthcheck" in svc, f"{name} would inherit the API's HEALTHCHECK of the image"


def test_worker_is_scale_friendly(services):
    w = services["worker"]
    assert "container_name" not in w, "a container_name prevents --scale"
    assert all(pub is None for _, pub, _ in published_ports(w)), "a fixed host port prevents --scale"
    assert duration_s(w.get("stop_grace_period", "10s")) >= 60, "the worker needs time to checkpoint a plan"
    assert w.get("init") is True or "init" in str(w.get("entrypoint", ""))


def test_backing_services(services, compose):
    r = services["redis"]
    assert str(r["image"]).split(":")[0] in ("redis", "docker.io/library/redis") and str(r["image"]).endswith(":7")
    rcmd = command_of(r)
    assert "--appendonly" in rcmd and rcmd[rcmd.index("--appendonly") + 1] == "yes"
    p = services["postgres"]
    assert str(p["image"]).endswith("postgres:15")
    assert env_of(p)["POSTGRES_DB"] == "hollowprint"
    assert any(kind == "volume" and tgt == "/var/lib/postgresql/data" for kind, _, tgt, _ in volume_sources(p))
    m = services["minio"]
    assert str(m["image"]).startswith("minio/minio") and command_of(m)[:2] == ["server", "/data"]
    assert "--console-address" in command_of(m)
    init = services["minio-init"]
    assert str(init["image"]).startswith("minio/mc")
    script = " ".join(command_of(init) + [str(x) for x in (init.get("entrypoint") or [])])
    assert "mc mb" in script and "--ignore-existing" in script
    # the bucket it creates is the one the store uses
    store_url = interpolate(env_of(services["api"])["HOLLOWPRINT_STORE_URL"], DUMMY_ENV)
    bucket = store_url[len("s3://"):].split("/", 1)[0]
    init_env = {k: interpolate(v, DUMMY_ENV) for k, v in env_of(init).items()}
    assert bucket in interpolate(script.replace("$$", "$"), init_env)


def test_agent_is_opt_in_and_config_read_only(services):
    a = services["agent"]
    assert a.get("profiles") == ["shopfloor"]
    cfg = command_of(a)[command_of(a).index("--config") + 1]
    mounts = [v for v in volume_sources(a) if v[2] == cfg]
    assert mounts and mounts[0][0] == "bind" and mounts[0][3], "the agent config is bind-mounted read-only"
    assert not any(k.startswith("HOLLOWPRINT_") and SECRETISH.search(k) for k in env_of(a)), \
        "the agent gets no database/store credentials"


def test_named_volumes_declared(compose, services):
    declared = set(compose.get("volumes") or {})
    used = set()
    for name, svc in services.items():
        for kind, src, _, _ in volume_sources(svc):
            if kind == "volume" and src:
                assert src in declared, f"{name} uses undeclared volume {src}"
                used.add(src)
    assert used == declared, f"declared but unused volumes: {declared - used}"
    assert {"postgres", "redis", "minio"} <= {n for n, s in services.items()
                                              if any(k == "volume" and src for k, src, _, _ in volume_sources(s))}


def test_database_and_broker_not_published_to_all_interfaces(services):
    for name, svc in services.items():
        image = str(svc.get("image", ""))
        for host_ip, _pub, target in published_ports(svc):
            internal = target in ("5432", "6379") or "postgres" in image or "redis" in image or name in ("postgres", "redis")
            if internal:
                assert host_ip in ("127.0.0.1", "::1", "localhost"), \
                    f"{name} publishes {target} on all interfaces; bind it to 127.0.0.1 or do not publish it"
        # and nothing in the file exposes the store's API port to the world either
        for host_ip, _pub, target in published_ports(svc):
            if name == "minio":
                assert host_ip == "127.0.0.1", f"minio port {target} must be loopback-only"


def test_compose_config_with_docker():
    docker = shutil.which("docker")
    if not docker:
        pytest.skip("the docker client is not installed: `docker compose config` not run")
    if subprocess.run([docker, "compose", "version"], capture_output=True, timeout=60).returncode != 0:
        pytest.skip("the docker client has no compose plugin: `docker compose config` not run")
    # --env-file: a developer's own .env beside the file must not decide the outcome
    base = [docker, "compose", "--env-file", os.devnull, "-f", str(COMPOSE_FILE)]
    env = {**os.environ, **DUMMY_ENV, "AGENT_CONFIG": str(COMPOSE_FILE)}
    res = subprocess.run(base + ["--profile", "shopfloor", "config", "-q"], capture_output=True, text=True, env=env,
                         cwd=ROOT, timeout=120)
    assert res.returncode == 0, res.stderr
    bare = {k: v for k, v in os.environ.items() if k not in DUMMY_ENV}
    res = subprocess.run(base + ["config", "-q"], capture_output=True, text=True, env=bare, cwd=ROOT, timeout=120)
    assert res.returncode != 0, "compose must refuse to start while a required secret is unset"


# --- Dockerfile ---------------------------------------------------------------------------------

def parse_dockerfile(text: str) -> list[list[tuple[str, str]]]:
    """Stages, each a list of (INSTRUCTION, arguments), continuation lines joined."""
    instructions: list[tuple[str, str]] = []
    buf = ""
    for raw in text.splitlines():
        line = raw.strip()
        if not buf and (not line or line.startswith("#")):
            continue
        if buf and line.startswith("#"):
            continue                                           # a comment inside a continued instruction
        if line.endswith("\\"):
            buf += line[:-1] + " "
            continue
        buf += line
        if buf.strip():
            word, _, rest = buf.strip().partition(" ")
            instructions.append((word.upper(), rest.strip()))
        buf = ""
    assert not buf, "the Dockerfile ends inside a continued line"
    stages: list[list[tuple[str, str]]] = []
    for ins in instructions:
        if ins[0] == "FROM":
            stages.append([])
        assert stages or ins[0] in ("ARG",), f"{ins[0]} before the first FROM"
        if stages:
            stages[-1].append(ins)
    return stages


def exec_form(args: str) -> list[str]:
    value = json.loads(args)
    assert isinstance(value, list) and all(isinstance(a, str) for a in value), args
    return value


@pytest.fixture(scope="module")
def stages() -> list[list[tuple[str, str]]]:
    return parse_dockerfile(DOCKERFILE.read_text())


def test_dockerfile_base_and_user(stages):
    assert stages, "no FROM"
    for st in stages:
        image = st[0][1].split()[0]
        assert image.startswith("python:3.11-slim") or any(image == s[0][1].split()[-1] for s in stages[:-1]), image
    final = stages[-1]
    users = [a for i, a in final if i == "USER"]
    assert users, "the final stage runs as root (no USER)"
    user = users[-1].split(":")[0]
    assert user not in ("root", "0", ""), f"USER {users[-1]} is root"
    assert [a for i, a in final if i == "WORKDIR"][-1] == "/app"
    assert any(i == "RUN" and "pip install" in a for st in stages for i, a in st), "the project is installed with pip"


def test_dockerfile_cmd_and_healthcheck(stages, services):
    final = stages[-1]
    cmds = [a for i, a in final if i == "CMD"]
    assert cmds, "no CMD"
    cmd = exec_form(cmds[-1])
    assert cmd == ["hollowprint", "serve", "--host", "0.0.0.0", "--port", "8000", "--no-worker"]
    assert not [a for i, a in final if i == "ENTRYPOINT"], "an ENTRYPOINT would prefix the compose commands"
    hcs = [a for i, a in final if i == "HEALTHCHECK"]
    assert hcs, "no HEALTHCHECK"
    hc = hcs[-1]
    m = re.match(r"^((?:--[a-z-]+=\S+\s+)*)CMD\s+(.*)$", hc, re.S)
    assert m, f"HEALTHCHECK {hc!r} has no CMD"
    for opt in re.findall(r"--([a-z-]+)=", m.group(1)):
        assert opt in ("interval", "timeout", "start-period", "start-interval", "retries"), opt
    probe = exec_form(m.group(2))
    assert probe[:2] == ["python", "-c"] and "urllib" in probe[2]
    assert f"127.0.0.1:{cmd[cmd.index('--port') + 1]}/healthz" in probe[2]
    compile(probe[2], "<healthcheck>", "exec")                 # the probe is valid Python
    # the compose api runs the same command as the image
    assert command_of(services["api"]) == cmd


def test_dockerfile_bakes_no_secret(stages):
    text = DOCKERFILE.read_text()
    for st in stages:
        for ins, args in st:
            if ins in ("ENV", "ARG"):
                for name, value in re.findall(r"([A-Za-z_][A-Za-z0-9_]*)(?:=(\"[^\"]*\"|\S*))?", args):
                    if SECRETISH.search(name):
                        assert not value.strip('"'), f"{ins} {name} bakes a secret into the image"
                    if ins == "ENV" and name.startswith("HOLLOWPRINT_"):
                        assert name[len("HOLLOWPRINT_"):].lower() in FIELDS, f"ENV {name} is no setting"
            if ins in ("COPY", "ADD"):
                assert ".env" not in args.split() and "agent.toml" not in args, f"{ins} {args} copies secrets"
    assert "--secret" not in text or "RUN --mount=type=secret" in text


def test_dockerignore():
    entries = {line.strip().rstrip("/") for line in DOCKERIGNORE.read_text().splitlines()
               if line.strip() and not line.startswith("#")}
    for must in (".venv", "out", "hollowprint-data", ".git", "tests/data", ".env"):
        assert must in entries or f"**/{must}" in entries, f".dockerignore does not exclude {must}"
    assert "__pycache__" in entries or "**/__pycache__" in entries
    # the build still has what it copies
    for _ins, args in (i for st in parse_dockerfile(DOCKERFILE.read_text()) for i in st if i[0] == "COPY"):
        if "--from=" in args:
            continue
        for src in args.split()[:-1]:
            assert src not in entries, f"COPY {src} but .dockerignore excludes it"
            assert (ROOT / src).exists(), f"COPY {src}: no such file"


# --- the commands the containers run --------------------------------------------------------

def _hollowprint() -> list[str]:
    exe = Path(sys.executable).parent / "hollowprint"
    if exe.exists():
        return [str(exe)]
    found = shutil.which("hollowprint")
    if found:
        return [found]
    pytest.fail(f"no hollowprint entry point beside {sys.executable}: install the project (pip install -e .)")


def _run(args: list[str], tmp_path: Path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if not k.startswith("HOLLOWPRINT_")}
    env["HOLLOWPRINT_DATA_DIR"] = str(tmp_path / "data")
    return subprocess.run(_hollowprint() + args, capture_output=True, text=True, cwd=tmp_path, env=env, timeout=120)


def _subcommands(tmp_path: Path) -> set[str]:
    res = _run(["--help"], tmp_path)
    assert res.returncode == 0, res.stderr
    found = set()
    for group in re.findall(r"\{([a-z0-9_,-]+)\}", res.stdout):    # argparse: {plan,inspect,serve,...}
        found |= set(group.split(","))
    found |= set(re.findall(r"(?m)^\s{2,}([a-z][a-z0-9-]*)\s", res.stdout))   # click/typer style listings
    return found


@pytest.mark.parametrize("service,options", [
    ("api", ["--host", "--port", "--no-worker"]),
    ("worker", ["--concurrency", "--queues"]),
    ("agent", ["--config"]),
])
def test_container_command_exists(services, tmp_path, service, options):
    """`hollowprint <subcommand> --help` works for the command each container runs."""
    cmd = command_of(services[service])
    sub = cmd[1]
    if sub not in _subcommands(tmp_path):
        pytest.fail(f"`hollowprint {sub}` does not exist (the {service} container runs {' '.join(cmd)})")
    res = _run([sub, "--help"], tmp_path)
    assert res.returncode == 0, res.stderr
    for opt in options:
        assert opt in res.stdout, f"`hollowprint {sub} --help` does not mention {opt}"
    # the container's exact argument list parses
    from service import cli
    if hasattr(cli, "build_parser"):
        args = cli.build_parser().parse_args(cmd[1:])
        if sub == "serve":
            assert args.no_worker is True and args.host == "0.0.0.0" and args.port == 8000
        if sub == "worker":
            assert args.concurrency == 2


def test_agent_example_config_is_valid_and_keeps_its_journal_on_a_volume(services):
    """The shipped agent.example.toml parses, and its journal lives on the agent's named volume
    (a recreated container must not forget which layers it printed)."""
    from machine_agent.config import AgentConfig
    cfg = AgentConfig.from_file(ROOT / "agent.example.toml")
    assert cfg.robot.driver == "ur_rtde" and cfg.extruder.driver == "ur_analog"
    targets = [dst for kind, _src, dst, _ro in volume_sources(services["agent"]) if kind == "volume"]
    for path in (cfg.agent.journal, cfg.agent.work_dir):
        assert any(str(path).startswith(t.rstrip("/") + "/") for t in targets), (path, targets)


def test_the_agent_needs_none_of_the_service_stack():
    """Issue 17 item 10: the robot PC installed FastAPI, Celery, boto3 and matplotlib. The agent
    (and ``hollowprint agent --help``) must import with every service dependency missing, and
    the distribution declares the service and the agent as extras."""
    import subprocess
    import sys
    import tomllib
    blocker = """
import sys, importlib.abc
BLOCK = {"fastapi", "starlette", "uvicorn", "matplotlib", "celery", "sqlalchemy", "alembic", "boto3", "psycopg",
         "redis", "prometheus_client", "pydantic_settings", "multipart", "kombu"}
class B(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        if name.split(".")[0] in BLOCK:
            raise ImportError("blocked: " + name)
sys.meta_path.insert(0, B())
import planner, planner.ur5, planner.ur5_program
import machine_agent.agent, machine_agent.verify, machine_agent.motion, machine_agent.ur_driver
from service.cli import main
main(["agent", "--help"])
"""
    out = subprocess.run([sys.executable, "-c", blocker], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert out.returncode == 0 and "--config" in out.stdout, out.stderr[-2000:]
    proj = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    core = " ".join(proj["dependencies"])
    for heavy in ("fastapi", "celery", "boto3", "matplotlib", "ur-rtde"):
        assert heavy not in core, heavy
    extras = proj["optional-dependencies"]
    assert any("ur-rtde" in d for d in extras["agent"]) and any("fastapi" in d for d in extras["service"])
    assert extras["all"] == ["hollowprint[service,agent]"]
