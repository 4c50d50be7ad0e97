"""The OPC UA server (issue 18, item 2) with an asyncua client on a loopback port: browse to a
machine's JobOrderControl, Store a planned job and see it released, Pause and Abort reach the
job, the JobOrderList follows; roles and security are enforced."""
from __future__ import annotations

import asyncio

import pytest
from asyncua import Client, ua
from service_util import free_port

from service import auth, jobs
from service import machines as mx
from service.db import migrate, session_scope
from service.models import Job, JobState
from service.opcua import NODESET_DIR, NODESETS, OpcUaServer, prepared_nodeset
from service.settings import Settings

MACHINE = "cell-7"
#: the methods' optional Comment argument, left empty
NO_COMMENT = ua.Variant([], ua.VariantType.LocalizedText)


def _settings(tmp, security="none", host="127.0.0.1") -> Settings:
    (tmp / "data").mkdir(parents=True, exist_ok=True)
    s = Settings(data_dir=tmp / "data", opcua_endpoint=f"opc.tcp://{host}:{free_port()}/hollowprint/",
                 opcua_security=security, opcua_refresh_seconds=0.2)
    migrate(s.database_url)
    return s


def _succeeded_job(s: Settings, name="bracket.stl") -> str:
    with session_scope(s.database_url) as ss:
        jid = jobs.create_job(ss, owner="k1", name=name, mesh_sha256="0" * 64, mesh_size=1, mesh_format="stl",
                              params={}).id
    for st in (JobState.running, JobState.succeeded):
        with session_scope(s.database_url) as ss:
            jobs.transition(ss, ss.get(Job, jid), st, "test")
    return jid


def _job(s: Settings, jid: str) -> Job:
    with session_scope(s.database_url, write=False) as ss:
        return ss.get(Job, jid)


@pytest.fixture(scope="module")
def cell(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("opcua")
    s = _settings(tmp)
    with session_scope(s.database_url) as ss:
        mx.register(ss, "local", MACHINE, None, {"material": "PLA 1.75 mm"}, admin=True)
    keys = {r: auth.create_key(s.database_url, f"{r}-k", r)[0] for r in ("operator", "submitter")}
    server = OpcUaServer(s).start_thread()
    yield {"settings": s, "keys": keys, "server": server}
    server.stop()


def run(coro):
    return asyncio.run(asyncio.wait_for(coro, 60))


async def _client(cell, role: str | None):
    c = Client(cell["settings"].opcua_endpoint, timeout=20)
    if role is not None:
        key = cell["keys"][role]
        c.set_user(key.split("_")[1])
        c.set_password(key)
    await c.connect()
    return c


async def _control(c: Client, machine: str = MACHINE):
    ns_jobs = await c.get_namespace_index("http://opcfoundation.org/UA/Machinery/Jobs/")
    ns_m = await c.get_namespace_index("http://opcfoundation.org/UA/Machinery/")
    ns_own = await c.get_namespace_index("urn:hollowprint:opcua")
    machine = await c.nodes.objects.get_child([f"{ns_m}:Machines", f"{ns_own}:{machine}"])
    control = await machine.get_child([f"{ns_jobs}:JobManagement", f"{ns_jobs}:JobOrderControl"])
    return machine, control


async def _method(control, name: str):
    for m in await control.get_methods():
        if (await m.read_browse_name()).Name == name:
            return m
    raise AssertionError(f"no method {name}")


async def _orders(c: Client, control) -> dict[str, str]:
    ns_isa = await c.get_namespace_index("http://opcfoundation.org/UA/ISA95-JOBCONTROL_V2/")
    await c.load_data_type_definitions()
    v = await (await control.get_child(f"{ns_isa}:JobOrderList")).read_value()
    return {o.JobOrder.JobOrderID: o.State[0].StateText.Text for o in (v or [])}


async def _wait_orders(c, control, pred, timeout=10.0):
    deadline = asyncio.get_running_loop().time() + timeout
    while True:
        got = await _orders(c, control)
        if pred(got):
            return got
        assert asyncio.get_running_loop().time() < deadline, got
        await asyncio.sleep(0.2)


def test_every_vendored_nodeset_loads_in_order():
    """The five NodeSets are in the package and the importer's adaptations keep every node of
    the address space (only DesignToolOnly nodes are left out)."""
    for f in NODESETS:
        x = prepared_nodeset(NODESET_DIR / f)
        assert "<UANodeSet" in x and 'DesignToolOnly="true"' not in x


def test_an_operator_stores_a_plan_and_it_is_released_to_that_machine(cell):
    s = cell["settings"]
    jid = _succeeded_job(s)

    async def go():
        c = await _client(cell, "operator")
        try:
            machine, control = await _control(c)
            names = {(await m.read_browse_name()).Name for m in await control.get_methods()}
            assert {"Store", "StoreAndStart", "Pause", "Resume", "Abort"} <= names
            ns_di = await c.get_namespace_index("http://opcfoundation.org/UA/DI/")
            ident = await machine.get_child(f"{ns_di}:Identification")
            assert (await (await ident.get_child(f"{ns_di}:SerialNumber")).read_value()) == MACHINE
            await c.load_data_type_definitions()
            order = ua.ISA95JobOrderDataType(JobOrderID=jid, Description=[ua.LocalizedText("from the MES")])
            out = await control.call_method(await _method(control, "Store"), order, [ua.LocalizedText("line 3")])
            assert out == 0
            await _wait_orders(c, control, lambda o: o.get(jid) == "AllowedToStart")
        finally:
            await c.disconnect()
    run(go())
    j = _job(s, jid)
    assert j.state == "released" and j.released_to == f"machine:{MACHINE}"


def test_pause_and_abort_reach_a_printing_job_and_the_list_follows(cell):
    s = cell["settings"]
    jid = _succeeded_job(s, "gear.stl")
    with session_scope(s.database_url) as ss:
        job = ss.get(Job, jid)
        jobs.release(ss, job, f"machine:{MACHINE}", "test")
    with session_scope(s.database_url) as ss:
        jobs.transition(ss, ss.get(Job, jid), JobState.printing, "test", machine_id=MACHINE)

    async def go():
        c = await _client(cell, "operator")
        try:
            _, control = await _control(c)
            await _wait_orders(c, control, lambda o: o.get(jid) == "Running")
            assert await control.call_method(await _method(control, "Pause"), jid, NO_COMMENT) == 0
            assert _job(s, jid).print_command == "pause"
            assert await control.call_method(await _method(control, "Resume"), jid, NO_COMMENT) == 0
            assert _job(s, jid).print_command == "resume"
            assert await control.call_method(await _method(control, "Abort"), jid, NO_COMMENT) == 0
            assert _job(s, jid).print_command == "cancel"       # the agent stops at the next renewal
            with pytest.raises(ua.UaStatusCodeError) as exc:    # a job that is not on this machine
                await control.call_method(await _method(control, "Pause"), _succeeded_job(s, "other.stl"), NO_COMMENT)
            assert exc.value.code == ua.StatusCodes.BadInvalidState
        finally:
            await c.disconnect()
    run(go())
    with session_scope(s.database_url) as ss:       # the agent reports the abort: the list shows it
        jobs.transition(ss, ss.get(Job, jid), JobState.aborted, f"machine:{MACHINE}")

    async def after():
        c = await _client(cell, "operator")
        try:
            _, control = await _control(c)
            await _wait_orders(c, control, lambda o: o.get(jid) == "Aborted")
        finally:
            await c.disconnect()
    run(after())


def test_without_operator_rights_the_methods_are_refused(cell):
    s = cell["settings"]
    jid = _succeeded_job(s, "no-rights.stl")

    async def go(role):
        c = await _client(cell, role)
        try:
            _, control = await _control(c)                       # browsing is allowed
            await c.load_data_type_definitions()
            order = ua.ISA95JobOrderDataType(JobOrderID=jid)
            with pytest.raises(ua.UaStatusCodeError) as exc:
                await control.call_method(await _method(control, "Store"), order, NO_COMMENT)
            return exc.value.code
        finally:
            await c.disconnect()
    assert run(go("submitter")) == ua.StatusCodes.BadUserAccessDenied
    assert run(go(None)) == ua.StatusCodes.BadUserAccessDenied        # anonymous (security none only)
    assert _job(s, jid).state == "succeeded"


def test_a_wrong_password_is_refused(cell):
    async def go():
        c = Client(cell["settings"].opcua_endpoint, timeout=20)
        c.set_user(cell["keys"]["operator"].split("_")[1])
        c.set_password("hp_000000000000_wrong")
        with pytest.raises(ua.UaStatusCodeError) as exc:
            await c.connect()
        assert exc.value.code == ua.StatusCodes.BadUserAccessDenied
    run(go())


def test_security_none_is_refused_off_loopback(tmp_path):
    with pytest.raises(ValueError, match="loopback"):
        Settings(data_dir=tmp_path, opcua_endpoint="opc.tcp://0.0.0.0:4840", opcua_security="none")
    with pytest.raises(ValueError, match="opc.tcp"):
        Settings(data_dir=tmp_path, opcua_endpoint="http://127.0.0.1:4840")


def test_with_security_an_unsigned_connection_is_refused_and_a_signed_one_works(tmp_path):
    from asyncua.crypto.cert_gen import generate_private_key, generate_self_signed_app_certificate
    from asyncua.crypto.security_policies import SecurityPolicyBasic256Sha256
    from cryptography import x509
    from cryptography.hazmat.primitives import serialization
    from cryptography.x509.oid import ExtendedKeyUsageOID

    s = _settings(tmp_path, security="basic256sha256")
    with session_scope(s.database_url) as ss:
        mx.register(ss, "local", MACHINE, None, {}, admin=True)
    key = auth.create_key(s.database_url, "op", "operator")[0]
    server = OpcUaServer(s).start_thread()
    pk = generate_private_key()
    cert = generate_self_signed_app_certificate(pk, "test client", {"organizationName": "test"},
                                                [x509.UniformResourceIdentifier("urn:test:client")],
                                                [ExtendedKeyUsageOID.CLIENT_AUTH])
    (tmp_path / "c.der").write_bytes(cert.public_bytes(serialization.Encoding.DER))
    (tmp_path / "c.pem").write_bytes(pk.private_bytes(serialization.Encoding.PEM,
                                                      serialization.PrivateFormat.TraditionalOpenSSL,
                                                      serialization.NoEncryption()))

    async def unsigned():
        c = Client(s.opcua_endpoint, timeout=10)
        c.set_user(key.split("_")[1])
        c.set_password(key)
        with pytest.raises(ua.UaError, match="No matching endpoints"):   # none is offered
            await c.connect()
        raw = Client(s.opcua_endpoint, timeout=10)          # and a channel without security is refused
        await raw.connect_socket()
        try:
            await raw.send_hello()
            await raw.open_secure_channel()                   # (discovery: GetEndpoints only)
            p = ua.CreateSessionParameters()
            p.ClientDescription = ua.ApplicationDescription(ApplicationUri="urn:test:raw",
                                                            ApplicationType=ua.ApplicationType.Client)
            p.EndpointUrl, p.SessionName, p.ClientNonce = s.opcua_endpoint, "raw", b"0" * 32
            p.RequestedSessionTimeout, p.MaxResponseMessageSize = 60000, 0
            await raw.uaclient.create_session(p)             # a session over it (asyncua allows that)...
            a = ua.ActivateSessionParameters()
            a.UserIdentityToken = ua.UserNameIdentityToken(UserName=key.split("_")[1], Password=key.encode(),
                                                           PolicyId="username")
            a.LocaleIds = ["en"]
            await raw.uaclient.activate_session(a)
            with pytest.raises(ua.UaStatusCodeError) as exc:  # ...but no request passes on it
                await raw.get_node(ua.ObjectIds.Server_NamespaceArray).read_value()
            assert exc.value.code == ua.StatusCodes.BadUserAccessDenied
        finally:
            raw.disconnect_socket()

    async def signed():
        c = Client(s.opcua_endpoint, timeout=20)
        c.application_uri = "urn:test:client"
        await c.set_security(SecurityPolicyBasic256Sha256, str(tmp_path / "c.der"), str(tmp_path / "c.pem"),
                             mode=ua.MessageSecurityMode.SignAndEncrypt)
        c.set_user(key.split("_")[1])
        c.set_password(key)
        await c.connect()
        try:
            _, control = await _control(c)
            assert {"Store", "Abort"} <= {(await m.read_browse_name()).Name for m in await control.get_methods()}
        finally:
            await c.disconnect()
    try:
        run(unsigned())
        run(signed())
    finally:
        server.stop()
    assert (s.data_dir / "opcua" / "server_cert.der").exists()


def test_serve_starts_the_opcua_server_beside_the_api(tmp_path):
    """``hollowprint serve`` with HOLLOWPRINT_OPCUA_ENDPOINT: the API and the OPC UA server in one
    process; a machine registered over REST appears under Objects/Machines."""
    import httpx
    from service_util import create_key, service_env, start_api

    endpoint = f"opc.tcp://127.0.0.1:{free_port()}/hollowprint/"
    env = service_env(tmp_path / "data", opcua_endpoint=endpoint, opcua_security="none", opcua_refresh_seconds="0.2")
    api, url = start_api(env, tmp_path / "api.log")
    try:
        key = create_key(env, "machine", "m", machine="cell-9")
        with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {key}"}, timeout=30) as c:
            assert c.post("/v1/machines", json={"machine_id": "cell-9", "info": {}}).status_code == 200

        async def go():
            c = Client(endpoint, timeout=20)
            await c.connect()                                # anonymous: browsing only
            try:
                ns_m = await c.get_namespace_index("http://opcfoundation.org/UA/Machinery/")
                ns_own = await c.get_namespace_index("urn:hollowprint:opcua")
                for _ in range(50):
                    names = [(await n.read_browse_name()).Name
                             for n in await (await c.nodes.objects.get_child(f"{ns_m}:Machines")).get_children()]
                    if "cell-9" in names:
                        break
                    await asyncio.sleep(0.2)
                assert "cell-9" in names
                await c.nodes.objects.get_child([f"{ns_m}:Machines", f"{ns_own}:cell-9"])
            finally:
                await c.disconnect()
        run(go())
    finally:
        api.stop()


def test_an_mes_stores_pauses_and_aborts_jobs_printed_by_the_simulated_robot(tmp_path):
    """The whole path: the service with its OPC UA server, a plan stored to a cell over OPC UA,
    the machine agent on the simulated robot printing it; Pause holds the robot at a layer
    boundary until Resume, Abort stops a second print; JobOrderList follows every step."""
    import threading
    import time

    import httpx
    from service_util import FAST_PARAMS, create_key, service_env, start_api, tiny_column

    from machine_agent.agent import Agent
    from machine_agent.config import AgentConfig
    from machine_agent.driver import SimDriver
    from machine_agent.extruder import SimExtruder
    from planner.machine_config import Ur5Calibration
    from service.store import open_store
    from worker.runner import run_plan

    class SlowSim(SimDriver):
        def move_path(self, *a, **k):
            time.sleep(0.05)
            return super().move_path(*a, **k)

    endpoint = f"opc.tcp://127.0.0.1:{free_port()}/hollowprint/"
    env = service_env(tmp_path / "data", opcua_endpoint=endpoint, opcua_security="none", opcua_refresh_seconds="0.2")
    api, url = start_api(env, tmp_path / "api.log")
    settings = Settings(data_dir=tmp_path / "data")
    try:
        keys = {r: create_key(env, r, r) for r in ("submitter", "operator")}
        keys["machine"] = create_key(env, "machine", "m", machine="sim-ua")
        cell = {"settings": Settings(data_dir=tmp_path / "data", opcua_endpoint=endpoint, opcua_security="none"),
                "keys": keys}
        mesh = tiny_column(tmp_path / "t.stl")

        def planned() -> str:
            with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {keys['submitter']}"}, timeout=30) as c:
                jid = c.post("/v1/jobs", files={"file": (mesh.name, mesh.read_bytes())},
                             data={"params": FAST_PARAMS}).json()["id"]
            assert run_plan(settings, open_store(settings), jid).status == "succeeded"
            return jid

        cfg = AgentConfig.from_mapping({
            "service": {"url": url, "machine_id": "sim-ua", "key": keys["machine"]},
            "robot": {"driver": "sim"}, "extruder": {"driver": "sim"},
            "agent": {"journal": str(tmp_path / "journal.db"), "work_dir": str(tmp_path / "work"),
                      "renew_seconds": 0.5}})
        drv = SlowSim(q0=Ur5Calibration().q_start)
        drv.connect()
        agent = Agent(cfg, drv, SimExtruder())
        agent.start()                                         # registers the machine: its OPC UA object
        try:
            async def call(name, arg, expect_state=None, job_id=None):
                c = await _client(cell, "operator")
                try:
                    for _ in range(50):
                        try:
                            _, control = await _control(c, "sim-ua")
                            break
                        except ua.UaStatusCodeError:
                            await asyncio.sleep(0.2)
                    await c.load_data_type_definitions()
                    if name is not None:
                        a = ua.ISA95JobOrderDataType(JobOrderID=arg) if name == "Store" else arg
                        assert await control.call_method(await _method(control, name), a, NO_COMMENT) == 0
                    if expect_state:
                        await _wait_orders(c, control, lambda o: o.get(job_id or arg) == expect_state, 30)
                finally:
                    await c.disconnect()

            def stored_and_printing(layers: int):
                """A plan stored over OPC UA, printing on a thread until ``layers`` are done."""
                jid = planned()
                run(call("Store", jid, "AllowedToStart"))
                box = {}
                t = threading.Thread(target=lambda: box.setdefault("out", agent.run_once()))
                t.start()
                end = time.monotonic() + 60
                while agent.journal.state(jid) is None or agent.journal.state(jid).layers_done < layers:
                    assert time.monotonic() < end and t.is_alive()
                    time.sleep(0.02)
                return jid, t, box

            # 1. Store, print, Pause at layer 2, Resume, done
            jid, t, box = stored_and_printing(2)
            run(call("Pause", jid, "Running"))
            assert _job(settings, jid).print_command == "pause"
            end, n_calls, still = time.monotonic() + 30, -1, 0.0
            while still < 2.0:                                    # paused: held at a layer boundary
                assert time.monotonic() < end and t.is_alive()
                if len(drv.calls) != n_calls:
                    n_calls, still = len(drv.calls), 0.0
                time.sleep(0.1)
                still += 0.1
            st = agent.journal.state(jid)
            assert st.open_layer is None and st.layers_done >= 2
            run(call("Resume", jid))
            t.join(120)
            assert box["out"].status == "done"
            run(call(None, jid, "Ended"))

            # 2. Store, Abort during the print: the robot stops, the order ends Aborted
            jid2, t2, box2 = stored_and_printing(1)
            run(call("Abort", jid2))
            t2.join(60)
            assert box2["out"].status == "aborted" and box2["out"].reason == "cancelled"
            assert drv.calls[-1]["method"] == "stop"
            run(call(None, jid2, "Aborted"))
        finally:
            agent.close()
    finally:
        api.stop()


def test_the_opcua_command_serves_until_sigterm(tmp_path):
    """``hollowprint opcua`` alone: listens, answers a client, stops cleanly on SIGTERM; without
    an endpoint it says how to give one."""
    import signal
    import subprocess

    from service_util import hollowprint, service_env
    env = service_env(tmp_path / "data", opcua_security="none")
    r = subprocess.run(hollowprint("opcua"), env=env, capture_output=True, text=True, timeout=60)
    assert r.returncode != 0 and "HOLLOWPRINT_OPCUA_ENDPOINT" in r.stderr
    endpoint = f"opc.tcp://127.0.0.1:{free_port()}/"
    p = subprocess.Popen(hollowprint("opcua", "--endpoint", endpoint), env=env, stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL, text=True)
    try:
        line = p.stdout.readline()
        assert "OPC UA server at " + endpoint in line, line

        async def go():
            c = Client(endpoint, timeout=20)
            await c.connect()
            try:
                ns = await c.get_namespace_array()
                assert "http://opcfoundation.org/UA/Machinery/Jobs/" in ns
            finally:
                await c.disconnect()
        run(go())
        p.send_signal(signal.SIGTERM)
        assert p.wait(30) == 0
    finally:
        if p.poll() is None:
            p.kill()
