"""OPC UA server: the robot cells as OPC 40001-3 machines an MES hands job orders to (issue 18).

With ``HOLLOWPRINT_OPCUA_ENDPOINT`` (e.g. ``opc.tcp://0.0.0.0:4840``) ``hollowprint serve`` starts
it beside the API, and ``hollowprint opcua`` runs it alone. It loads the published NodeSets
(OPC 10000-100 DI, 10000-200 IA, 40001-1 Machinery, 10031-4 ISA-95 Job Control, 40001-3 Machinery
Job Management; vendored in ``service/opcua_nodesets``) and shows, under ``Objects/Machines``,
one object per registered robot cell:

``<machine id>``
    ``Identification`` (``MachineIdentificationType``): manufacturer, model, serial number (the
    machine id), product instance URI; ``AdditiveManufacturing``: the current job, its layers
    done and the material (modelled on OPC 40540, in this server's namespace: 40540's NodeSet is
    not published with the others).
``<machine id>/JobManagement`` (``JobManagementType``)
    ``JobOrderControl`` (``ISA95JobOrderReceiverObjectType``): ``Store`` and ``StoreAndStart``
    release a succeeded plan (the job order's ``JobOrderID`` is the plan's job id) to this
    machine; ``Pause``, ``Resume``, ``Abort`` are the operator's commands to its print;
    ``JobOrderList`` mirrors the jobs released to, printing on, done or aborted on this machine
    with the standard states (``AllowedToStart``, ``Running``, ``Interrupted``, ``Ended``,
    ``Aborted``). ``JobOrderResults`` (``ISA95JobResponseProviderObjectType``):
    ``JobOrderResponseList`` for the ended and aborted ones.

Security: ``Basic256Sha256`` SignAndEncrypt with an application certificate generated on first
start (``<data_dir>/opcua``), and user name / password users: the user name is the API key's id,
the password the API key, and the key's role decides: operators and admins may call the methods,
other roles only browse and read. ``HOLLOWPRINT_OPCUA_SECURITY=none`` (no encryption, anonymous
browsing) is accepted only on a loopback endpoint. The method calls run the same functions as
the REST API's (``service.jobs``), so the same rules hold: a job must have succeeded to be
released, and a command must suit the job's state.
"""
from __future__ import annotations

import asyncio
import contextvars
import logging
import re
import threading
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import urlsplit

from sqlalchemy import or_, select

from .db import session_scope
from .models import Job, JobState, Machine, Role
from .settings import Settings, is_loopback

log = logging.getLogger("hollowprint.opcua")

NODESET_DIR = Path(__file__).parent / "opcua_nodesets"
NODESETS = ("Opc.Ua.Di.NodeSet2.xml", "Opc.Ua.IA.NodeSet2.xml", "Opc.Ua.Machinery.NodeSet2.xml",
            "opc.ua.isa95-jobcontrol.nodeset2.xml", "Opc.Ua.Machinery.Jobs.Nodeset2.xml")
URI_MACHINERY = "http://opcfoundation.org/UA/Machinery/"
URI_ISA95 = "http://opcfoundation.org/UA/ISA95-JOBCONTROL_V2/"
URI_JOBS = "http://opcfoundation.org/UA/Machinery/Jobs/"
URI_DI = "http://opcfoundation.org/UA/DI/"
URI_OWN = "urn:hollowprint:opcua"
#: the job states an OPC UA job order mirrors, and its ISA-95 job order state for each
ORDER_STATE = {JobState.released.value: "AllowedToStart", JobState.printing.value: "Running",
               JobState.interrupted.value: "Interrupted", JobState.done.value: "Ended",
               JobState.aborted.value: "Aborted", JobState.cancelled.value: "Aborted"}
METHODS = ("Store", "StoreAndStart", "Pause", "Resume", "Abort")
#: ReturnStatus of a method (OPC 10031-4): 0 is success; failures are reported as a Bad status
#: code with the reason in the server's log and the job event log's detail
OK = 0

#: the user of the request being processed (set by the permission check, read by the methods)
_CALLER: contextvars.ContextVar = contextvars.ContextVar("hollowprint_opcua_caller", default=None)


def prepared_nodeset(path: Path) -> str:
    """A NodeSet file as asyncua 2.1's importer can take it (the file itself is unchanged): nodes
    marked ``DesignToolOnly`` (not part of an address space, and parentless) are left out, and a
    structure field typed with an OptionSet of an integer base is typed with that base (its
    encoding), which asyncua's structure generator otherwise rejects."""
    x = path.read_text(encoding="utf-8")
    x = re.sub(r'<UA(\w+) [^>]*DesignToolOnly="true"[^>]*>.*?</UA\1>', "", x, flags=re.S)
    for block in re.findall(r"<UADataType .*?</UADataType>", x, flags=re.S):
        base = re.search(r'ReferenceType="HasSubtype" IsForward="false">(i=(?:3|5|7|9))<', block)
        if base is None:
            continue
        nid = re.search(r'NodeId="([^"]+)"', block).group(1)
        for name in [nid] + re.findall(r'<Alias Alias="([^"]+)">' + re.escape(nid) + "<", x):
            x = re.sub(r'(<Field [^>]*DataType=")' + re.escape(name) + '"', lambda m: m.group(1) + base.group(1) + '"', x)
    return x


def check_endpoint(settings: Settings) -> None:
    """Refuse a setting that would expose an unencrypted server (raises ValueError)."""
    u = urlsplit(settings.opcua_endpoint)
    if u.scheme != "opc.tcp" or not u.hostname:
        raise ValueError(f"opcua_endpoint must be opc.tcp://host:port[/path], not {settings.opcua_endpoint!r}")
    if settings.opcua_security == "none" and not (is_loopback(u.hostname) or u.hostname == "localhost"):
        raise ValueError(f"HOLLOWPRINT_OPCUA_SECURITY=none is only allowed on a loopback endpoint, not {u.hostname!r}")


@dataclass
class _Cell:
    """One machine's nodes."""

    machine_id: str
    control: object                  # JobOrderControl
    order_list: object               # JobOrderControl/JobOrderList
    response_list: object | None     # JobOrderResults/JobOrderResponseList
    current_job: object
    layers_done: object
    material: object


class OpcUaServer:
    """The server, on an asyncio loop of its own (:meth:`run`, or :meth:`start_thread`)."""

    def __init__(self, settings: Settings) -> None:
        check_endpoint(settings)
        self.settings = settings
        self.cells: dict[str, _Cell] = {}
        self._by_control: dict = {}
        self.ready = threading.Event()
        self.error: BaseException | None = None
        self._stop: asyncio.Event | None = None
        self._wake: asyncio.Event | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._thread: threading.Thread | None = None

    # ------------------------------------------------------------------ set-up
    async def _build(self):
        from asyncua import Server, ua
        from asyncua.server.user_managers import UserManager

        from .auth import KeyChecker

        keys = KeyChecker(self.settings.database_url, self.settings.key_cache_seconds)

        class KeyUsers(UserManager):
            """User name = API key id, password = the API key; anonymous only without security."""

            def __init__(self, anonymous: bool) -> None:
                self.anonymous = anonymous

            def get_user(self, iserver, username=None, password=None, certificate=None):
                from asyncua.crypto.permission_rules import User, UserRole
                if username is None and password is None:   # anonymous, or a certificate user (not mapped)
                    return User(role=UserRole.Anonymous, name="anonymous") if self.anonymous else None
                if username is None or password is None:
                    return None
                try:
                    p = keys.check(password if isinstance(password, str) else password.decode())
                except Exception:
                    return None
                if p.key_id != username:
                    return None
                return User(role=UserRole.User, name=f"{p.role.value}:{p.key_id}")

        _guard_unencrypted_channels()
        server = Server(user_manager=KeyUsers(self.settings.opcua_security == "none"))
        await server.init()
        server.iserver.hollowprint_encrypted_only = self.settings.opcua_security != "none"
        server.set_endpoint(self.settings.opcua_endpoint)
        server.set_server_name("hollowprint")
        await server.set_application_uri(URI_OWN)
        ruleset = _Roles()
        if self.settings.opcua_security == "none":
            server.set_security_policy([ua.SecurityPolicyType.NoSecurity], permission_ruleset=ruleset)
            server.set_security_IDs(["Anonymous", "Username"])
        else:
            cert, key = await _certificate(self.settings)
            await server.load_certificate(str(cert))
            await server.load_private_key(str(key))
            server.set_security_policy([ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt], permission_ruleset=ruleset)
            server.set_security_IDs(["Username"])
        for f in NODESETS:
            await server.import_xml(xmlstring=prepared_nodeset(NODESET_DIR / f))
        await server.load_data_type_definitions()
        self.ns = {u: await server.get_namespace_index(u) for u in (URI_MACHINERY, URI_ISA95, URI_JOBS, URI_DI)}
        self.own = await server.register_namespace(URI_OWN)
        self.server, self.ua = server, ua
        self.machines = server.get_node(ua.NodeId(1001, self.ns[URI_MACHINERY]))      # Objects/Machines
        self.state_numbers = await self._state_numbers()
        self.method_args = await self._method_args()
        return server

    async def _method_args(self) -> dict[str, tuple[list, list]]:
        """The Input/OutputArguments of the receiver type's methods (the standard's signatures)."""
        ua = self.ua
        t = self.server.get_node(ua.NodeId(1002, self.ns[URI_ISA95]))
        out = {}
        for name in METHODS:
            m = await t.get_child(f"{self.ns[URI_ISA95]}:{name}")
            args = []
            for leaf in ("InputArguments", "OutputArguments"):
                try:
                    args.append(list(await (await m.get_child(f"0:{leaf}")).read_value()))
                except Exception:
                    args.append([])
            out[name] = (args[0], args[1])
        return out

    async def _state_numbers(self) -> dict[str, int]:
        """StateNumber of each state of the ISA-95 job order state machine, from the NodeSet."""
        ua = self.ua
        t = self.server.get_node(ua.NodeId(1002, self.ns[URI_ISA95]))         # ISA95JobOrderReceiverObjectType
        out = {}
        for name in ("NotAllowedToStart", "AllowedToStart", "Running", "Interrupted", "Ended", "Aborted"):
            try:
                st = await t.get_child(f"{self.ns[URI_ISA95]}:{name}")
                out[name] = int(await (await st.get_child("0:StateNumber")).read_value())
            except Exception:                                # a NodeSet without it: keep the name only
                out[name] = 0
        return out

    async def _add_cell(self, m: Machine) -> _Cell:
        from asyncua.common.instantiate_util import instantiate
        ua, ns = self.ua, self.ns
        obj = await self.machines.add_object(ua.NodeId(f"machine:{m.id}", self.own), f"{self.own}:{m.id}")
        ident = (await instantiate(obj, self.server.get_node(ua.NodeId(1012, ns[URI_MACHINERY])),
                                   bname=ua.QualifiedName("Identification", ns[URI_DI]), dname=ua.LocalizedText("Identification"),
                                   instantiate_optional=True))[0]
        for name, value in (("Manufacturer", ua.LocalizedText("hollowprint")),
                            ("Model", ua.LocalizedText("UR5 3+2-axis FDM cell")),
                            ("SerialNumber", m.id), ("ProductInstanceUri", f"urn:hollowprint:machine:{m.id}")):
            await _set_property(ident, (ns[URI_DI], ns[URI_MACHINERY]), name, value)
        jm = (await instantiate(obj, self.server.get_node(ua.NodeId(1003, ns[URI_JOBS])),
                                bname=ua.QualifiedName("JobManagement", ns[URI_JOBS]), dname=ua.LocalizedText("JobManagement"),
                                instantiate_optional=True))[0]
        control = await jm.get_child(f"{ns[URI_JOBS]}:JobOrderControl")
        # the receiver type's methods are optional: this server offers these, with the standard's
        # arguments (the others, e.g. Start, Stop, Clear, Update, are not offered)
        for name in METHODS:
            inargs, outargs = self.method_args[name]
            await control.add_method(ua.NodeId(f"machine:{m.id}:{name}", self.own), ua.QualifiedName(name, ns[URI_ISA95]),
                                     getattr(self, f"_m_{name}"), inargs, outargs)
        order_list = await control.get_child(f"{ns[URI_ISA95]}:JobOrderList")
        try:
            results = await jm.get_child(f"{ns[URI_JOBS]}:JobOrderResults")
            response_list = await results.get_child(f"{ns[URI_ISA95]}:JobOrderResponseList")
        except Exception:
            response_list = None
        am = await obj.add_object(ua.NodeId(f"machine:{m.id}:am", self.own), f"{self.own}:AdditiveManufacturing")
        current = await am.add_variable(ua.NodeId(f"machine:{m.id}:am:job", self.own), f"{self.own}:CurrentJobOrderID", "")
        layers = await am.add_variable(ua.NodeId(f"machine:{m.id}:am:layers", self.own), f"{self.own}:LayersDone",
                                       ua.Variant(0, ua.VariantType.UInt32))
        material = await am.add_variable(ua.NodeId(f"machine:{m.id}:am:material", self.own), f"{self.own}:Material",
                                         str((m.info or {}).get("material", "")))
        cell = _Cell(m.id, control, order_list, response_list, current, layers, material)
        self.cells[m.id] = cell
        self._by_control[control.nodeid] = m.id
        return cell

    # ------------------------------------------------------------------ refresh
    async def refresh(self) -> None:
        """New machines get their objects; every cell's job order list and current job follow."""
        with session_scope(self.settings.database_url, write=False) as s:
            machines = list(s.scalars(select(Machine)))
            targets = {f"machine:{m.id}": m.id for m in machines}
            rows = list(s.scalars(select(Job).where(Job.state.in_(list(ORDER_STATE)),
                                                    or_(Job.machine_id.in_([m.id for m in machines]),
                                                        Job.released_to.in_(list(targets))))
                                  .order_by(Job.updated_at.desc()).limit(2000)))
        for m in machines:
            if m.id not in self.cells:
                await self._add_cell(m)
        per: dict[str, list[Job]] = {mid: [] for mid in self.cells}
        for j in rows:
            to = targets.get(j.released_to or "")          # released to one machine (not a pool)
            mid = to if j.state == JobState.released.value and j.released_to else (j.machine_id or to)
            if mid in per:
                per[mid].append(j)
        for m in machines:
            cell, jobs = self.cells[m.id], per.get(m.id, [])
            await cell.order_list.write_value(self._orders(jobs))
            if cell.response_list is not None:
                await _try_write(cell.response_list, self._responses([j for j in jobs if j.state in
                                                                         (JobState.done.value, JobState.aborted.value,
                                                                          JobState.cancelled.value)]))
            printing = next((j for j in jobs if j.state == JobState.printing.value), None)
            await cell.current_job.write_value(printing.id if printing else "")
            await cell.layers_done.write_value(self.ua.Variant(int(printing.layers_done or 0) if printing else 0,
                                                               self.ua.VariantType.UInt32))
            await cell.material.write_value(str((m.info or {}).get("material", "")))

    def _order(self, j: Job):
        ua = self.ua
        return ua.ISA95JobOrderDataType(JobOrderID=j.id, Description=[ua.LocalizedText(j.name)])

    def _state(self, j: Job):
        """The ISA-95 state of a job order for job ``j``."""
        ua, name = self.ua, ORDER_STATE[j.state]
        return ua.ISA95StateDataType(BrowsePath=ua.RelativePath(), StateText=ua.LocalizedText(name),
                                     StateNumber=self.state_numbers.get(name, 0))

    def _orders(self, jobs: list[Job]):
        ua = self.ua
        out = [ua.ISA95JobOrderAndStateDataType(JobOrder=self._order(j), State=[self._state(j)]) for j in jobs]
        return ua.Variant(out, ua.VariantType.ExtensionObject)

    def _responses(self, jobs: list[Job]):
        ua = self.ua
        out = [ua.ISA95JobResponseDataType(JobResponseID=f"{j.id}:{j.version}", JobOrderID=j.id,
                                           Description=ua.LocalizedText(j.name), JobState=[self._state(j)])
               for j in jobs]
        return ua.Variant(out, ua.VariantType.ExtensionObject)

    # ------------------------------------------------------------------ methods
    def _call(self, parent, what, job_id: str):
        """Run ``what(session, job, actor)`` for the caller (operator rights checked again here)."""
        from . import jobs as crud
        from .errors import ServiceError
        ua = self.ua
        user = _CALLER.get()
        role, _, key_id = (getattr(user, "name", None) or "").partition(":")
        if role not in (Role.operator.value, Role.admin.value):
            return ua.StatusCode(ua.StatusCodes.BadUserAccessDenied)
        machine_id = self._by_control.get(parent)
        if machine_id is None:
            return ua.StatusCode(ua.StatusCodes.BadNodeIdUnknown)
        try:
            with session_scope(self.settings.database_url) as s:
                job = s.get(Job, str(job_id)) if job_id and len(str(job_id)) <= 32 else None
                if job is None:
                    return ua.StatusCode(ua.StatusCodes.BadInvalidArgument)
                what(s, crud, job, machine_id, f"{key_id} (opcua)")
        except ServiceError as exc:
            log.info("OPC UA call on %s refused: %s", machine_id, exc)
            return ua.StatusCode(ua.StatusCodes.BadInvalidState)
        self._poke()
        return [ua.Variant(OK, ua.VariantType.UInt64)]

    def _poke(self) -> None:
        if self._wake is not None:
            self._wake.set()

    async def _m_Store(self, parent, job_order, *comment):
        return self._call(parent, _release, _order_id(job_order))

    async def _m_StoreAndStart(self, parent, job_order, *comment):
        return self._call(parent, _release, _order_id(job_order))

    async def _m_Pause(self, parent, job_order_id, *comment):
        return self._call(parent, lambda s, crud, job, mid, actor: _command(s, crud, job, mid, "pause", actor),
                          _order_id(job_order_id))

    async def _m_Resume(self, parent, job_order_id, *comment):
        return self._call(parent, lambda s, crud, job, mid, actor: _command(s, crud, job, mid, "resume", actor),
                          _order_id(job_order_id))

    async def _m_Abort(self, parent, job_order_id, *comment):
        return self._call(parent, _abort, _order_id(job_order_id))

    # ------------------------------------------------------------------ running
    async def run(self) -> None:
        self._stop, self._wake = asyncio.Event(), asyncio.Event()
        try:
            server = await self._build()
            async with server:
                await self.refresh()
                self.ready.set()
                log.info("OPC UA server at %s (security %s), %d machines", self.settings.opcua_endpoint,
                         self.settings.opcua_security, len(self.cells))
                while not self._stop.is_set():
                    try:
                        await asyncio.wait_for(self._wake.wait(), self.settings.opcua_refresh_seconds)
                    except TimeoutError:
                        pass
                    self._wake.clear()
                    try:
                        await self.refresh()
                    except Exception as exc:            # the database away: the next round retries
                        log.warning("OPC UA refresh failed: %s", exc)
        except BaseException as exc:
            self.error = exc
            self.ready.set()
            raise

    def start_thread(self, timeout: float = 60.0) -> OpcUaServer:
        """Run the server on a thread with its own event loop; returns once it listens (raises its
        start-up error otherwise)."""
        def main():
            self._loop = asyncio.new_event_loop()
            try:
                self._loop.run_until_complete(self.run())
            except BaseException:
                pass
            finally:
                self._loop.close()
        self._thread = threading.Thread(target=main, daemon=True, name="opcua")
        self._thread.start()
        if not self.ready.wait(timeout):
            raise RuntimeError("the OPC UA server did not start in time")
        if self.error is not None:
            raise self.error
        return self

    def stop(self) -> None:
        if self._loop is not None and self._stop is not None and not self._loop.is_closed():
            self._loop.call_soon_threadsafe(self._stop.set)
        if self._thread is not None:
            self._thread.join(15)


class _Roles:
    """Who may do what: reading, browsing and subscribing for every user (and for anonymous ones
    where security is off), calls for users only (the methods check for operator rights), no
    writes or node management for anybody."""

    def __init__(self) -> None:
        from asyncua import ua
        from asyncua.crypto.permission_rules import USER_TYPES
        self._read = {ua.NodeId(t) for t in USER_TYPES} - {ua.NodeId(ua.ObjectIds.WriteRequest_Encoding_DefaultBinary),
                                                          ua.NodeId(ua.ObjectIds.CallRequest_Encoding_DefaultBinary)}
        self._call = ua.NodeId(ua.ObjectIds.CallRequest_Encoding_DefaultBinary)

    def check_validity(self, user, action_type_id, body) -> bool:
        from asyncua.crypto.permission_rules import UserRole
        _CALLER.set(user)
        if action_type_id == self._call:
            return user.role == UserRole.User
        ok = action_type_id in self._read
        return ok


class _Refuse:
    """The permissions of an unencrypted channel on a server with security: nothing."""

    def check_validity(self, user, action_type_id, body) -> bool:
        return False


def _guard_unencrypted_channels() -> None:
    """asyncua 2.1.0 leaves a connection's initial (unencrypted) channel without any permission
    check: a client could open and activate a session over it, and read, even where only
    Basic256Sha256 endpoints are offered. On the servers of this module that have security, such
    a channel gets :class:`_Refuse`: every request after the session's creation is answered
    with BadUserAccessDenied (discovery, GetEndpoints, still works)."""
    from asyncua.server import uaprocessor
    if getattr(uaprocessor.UaProcessor, "_hollowprint_guard", False):
        return
    original = uaprocessor.UaProcessor.__init__

    def init(self, internal_server, transport, limits):
        original(self, internal_server, transport, limits)
        if getattr(internal_server, "hollowprint_encrypted_only", False):
            self._connection.security_policy.permissions = _Refuse()
    uaprocessor.UaProcessor.__init__ = init
    uaprocessor.UaProcessor._hollowprint_guard = True


def _order_id(arg) -> str:
    """The job id in a method argument: a JobOrderID string, or an ISA95JobOrderDataType's (the
    server receives either as a Variant)."""
    v = getattr(arg, "Value", arg)
    v = getattr(v, "JobOrderID", v)
    return v if isinstance(v, str) else ""


def _release(s, crud, job: Job, machine_id: str, actor: str) -> None:
    crud.release(s, job, f"machine:{machine_id}", actor)


def _on_machine(job: Job, machine_id: str) -> bool:
    return job.machine_id == machine_id or job.released_to == f"machine:{machine_id}"


def _command(s, crud, job: Job, machine_id: str, cmd: str, actor: str) -> None:
    from .errors import Conflict
    if not _on_machine(job, machine_id):
        raise Conflict(f"job {job.id} is not on machine {machine_id}")
    crud.command(s, job, cmd, actor)


def _abort(s, crud, job: Job, machine_id: str, actor: str) -> None:
    from .errors import Conflict
    if not _on_machine(job, machine_id):
        raise Conflict(f"job {job.id} is not on machine {machine_id}")
    crud.request_cancel(s, job, actor, operator=True)


async def _set_property(node, namespaces: tuple[int, ...], name: str, value) -> None:
    """Write the property ``name`` of ``node``, found in the first of ``namespaces`` that has it."""
    for ns in namespaces:
        try:
            child = await node.get_child(f"{ns}:{name}")
        except Exception:
            continue
        await _try_write(child, value)
        return


async def _try_write(node, value) -> None:
    try:
        await node.write_value(value)
    except Exception as exc:                                  # a type the NodeSet declares otherwise
        log.debug("OPC UA: cannot write %s: %s", node, exc)


async def _certificate(settings: Settings) -> tuple[Path, Path]:
    """The server's application certificate and key under ``<data_dir>/opcua`` (made once)."""
    import socket

    from asyncua.crypto.cert_gen import generate_private_key, generate_self_signed_app_certificate
    from cryptography import x509
    from cryptography.hazmat.primitives import serialization
    from cryptography.x509.oid import ExtendedKeyUsageOID

    d = Path(settings.data_dir).resolve() / "opcua"
    cert, key = d / "server_cert.der", d / "server_key.pem"
    if cert.exists() and key.exists():
        return cert, key
    d.mkdir(parents=True, exist_ok=True)
    pk = generate_private_key()
    host = socket.gethostname()
    c = generate_self_signed_app_certificate(
        pk, "hollowprint OPC UA server", {"organizationName": "hollowprint"},
        [x509.UniformResourceIdentifier(URI_OWN), x509.DNSName(host), x509.DNSName("localhost")],
        [ExtendedKeyUsageOID.SERVER_AUTH, ExtendedKeyUsageOID.CLIENT_AUTH], days=3650)
    key.write_bytes(pk.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.TraditionalOpenSSL,
                                     serialization.NoEncryption()))
    key.chmod(0o600)
    cert.write_bytes(c.public_bytes(serialization.Encoding.DER))
    return cert, key
