"""service.uploads: the bad-input corpus, mesh checks, the params field, the body size limit."""
from __future__ import annotations

import asyncio
import io
import json
import time
import tracemalloc
import zipfile
from pathlib import Path
from typing import Annotated

import httpx
import numpy as np
import pytest
import trimesh
from fastapi import FastAPI, File, Form, UploadFile
from starlette.applications import Starlette
from starlette.middleware import Middleware
from starlette.requests import ClientDisconnect, Request
from starlette.responses import JSONResponse
from starlette.routing import Route

from planner import errors, mesh_io
from planner.params import PlanParams
from service.errors import Unprocessable
from service.uploads import (
    MAX_FILENAME_CHARS,
    BodySizeLimit,
    MeshUpload,
    check_mesh_upload,
    parse_params_field,
    sanitise_filename,
)

ROOT = Path(__file__).resolve().parents[1]
BAD = ROOT / "tests" / "data" / "bad"
EXPECTED: dict[str, str] = json.loads((BAD / "expected.json").read_text())
EXAMPLE = ROOT / "planner" / "data" / "example_column.stl"


# --- the corpus ---------------------------------------------------------------------------

def test_corpus_is_complete_and_small():
    files = {p.name for p in BAD.iterdir() if p.name not in ("expected.json", "make_corpus.py", "__pycache__")}
    assert files == set(EXPECTED)
    assert all((BAD / n).stat().st_size < 200_000 for n in EXPECTED)


def test_corpus_generator_is_deterministic(tmp_path):
    import importlib.util
    spec = importlib.util.spec_from_file_location("make_corpus", BAD / "make_corpus.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert mod.main(tmp_path) == 0
    assert json.loads((tmp_path / "expected.json").read_text()) == EXPECTED
    for name in EXPECTED:
        assert (tmp_path / name).read_bytes() == (BAD / name).read_bytes(), name


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_corpus_file_is_rejected_with_its_code(name):
    with pytest.raises(Unprocessable) as e:
        check_mesh_upload((BAD / name).read_bytes(), name, PlanParams())
    assert e.value.status == 422
    assert e.value.code == EXPECTED[name]
    assert e.value.message.strip()
    body = e.value.body()["error"]
    assert body["code"] == EXPECTED[name] and body["message"] == e.value.message
    json.dumps(body)                                        # details are JSON-serialisable


@pytest.mark.parametrize("name", ["zip_bomb.3mf", "zip_declares_1gib.3mf", "zip_lying_size.3mf"])
def test_zip_bombs_are_refused_without_inflating(name):
    data = (BAD / name).read_bytes()
    tracemalloc.start()
    try:
        with pytest.raises(Unprocessable):
            check_mesh_upload(data, name, PlanParams())
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    # what keeps a bomb cheap is that it is never inflated: the memory bound says so (the suite
    # times nothing; test_zip_bomb_is_refused_before_decompression checks no member is read)
    assert peak < 50 * 1024 * 1024


def test_zip_bomb_is_refused_before_decompression(monkeypatch):
    def no_read(*_a, **_k):
        raise AssertionError("a member was decompressed")
    monkeypatch.setattr(mesh_io, "_read_member", no_read)
    with pytest.raises(errors.ArchiveRejected, match="zip bomb"):
        mesh_io.read_mesh_bytes((BAD / "zip_bomb.3mf").read_bytes(), "zip_bomb.3mf")


def _zip(members, method=zipfile.ZIP_DEFLATED) -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", method) as zf:
        for name, payload in members:
            zf.writestr(name, payload)
    return out.getvalue()


def _box_3mf() -> bytes:
    return trimesh.creation.box((10, 20, 30)).export(file_type="3mf")


def test_total_declared_size_caps(monkeypatch):
    model = zipfile.ZipFile(io.BytesIO(_box_3mf())).read("3D/3dmodel.model")
    noise = np.random.default_rng(3).bytes(2 * 1024 * 1024)           # incompressible
    data = _zip([("3D/3dmodel.model", model), ("Metadata/noise.bin", noise)], zipfile.ZIP_STORED)
    assert check_mesh_upload(data, "ok.3mf", PlanParams()).faces == 12
    monkeypatch.setattr(mesh_io, "MAX_3MF_UNCOMPRESSED", 1024 * 1024)
    with pytest.raises(errors.ArchiveRejected, match="more than the limit of 1 MiB"):
        mesh_io.verified_3mf(data)


def test_total_ratio_cap():
    # a member declaring 20 MiB at ~140:1 (under the member rule) in a 150 kB archive: > 100x overall
    payload = np.random.default_rng(4).bytes(150_000)
    data = bytearray(_zip([("3D/3dmodel.model", payload)], zipfile.ZIP_STORED))
    declared = 20 * 1024 * 1024
    for sig, at in ((b"PK\x03\x04", 22), (b"PK\x01\x02", 24)):
        pos = data.find(sig)
        data[pos + at:pos + at + 4] = declared.to_bytes(4, "little")
    with pytest.raises(errors.ArchiveRejected, match="times the archive's size"):
        mesh_io.verified_3mf(bytes(data))


def test_streaming_counter_stops_a_member_beyond_its_budget(monkeypatch):
    # defence in depth: even if the header checks were fooled, reads stop at the budget
    monkeypatch.setattr(mesh_io, "_check_entries", lambda *a: None)
    monkeypatch.setattr(mesh_io, "_allowed_total", lambda size: 100)
    with pytest.raises(errors.ArchiveRejected, match="more than its declared size"):
        mesh_io.verified_3mf(_box_3mf())


def test_central_directory_limit(monkeypatch):
    monkeypatch.setattr(mesh_io, "MAX_3MF_CENTRAL_DIRECTORY", 100)
    with pytest.raises(errors.ArchiveRejected, match="directory"):
        mesh_io.verified_3mf(_box_3mf())


@pytest.mark.parametrize("member", ["..\\evil.model", "C:/x/evil.model", "\\abs.model", "a/../../b.model"])
def test_unsafe_member_names(member):
    data = _zip([("3D/3dmodel.model", b"<model/>"), (member, b"<x/>")])
    with pytest.raises(errors.ArchiveRejected):
        mesh_io.verified_3mf(data)


def test_duplicate_members_rejected():
    data = _zip([("3D/3dmodel.model", b"<a/>"), ("3D/3DModel.model", b"<b/>")])        # differ only in case
    with pytest.raises(errors.ArchiveRejected, match="twice"):
        mesh_io.verified_3mf(data)


def test_archive_rejected_is_an_unreadable_mesh():
    assert issubclass(errors.ArchiveRejected, errors.UnreadableMesh)
    assert errors.ArchiveRejected.code == "mesh_archive_rejected"


# --- valid meshes ---------------------------------------------------------------------------

def test_valid_mesh_passes_and_reports():
    import hashlib
    data = EXAMPLE.read_bytes()
    up = check_mesh_upload(data, "/home/u/parts/example_column.stl", PlanParams())
    assert isinstance(up, MeshUpload)
    assert up.filename == "example_column.stl" and up.format == "stl" and up.size == len(data)
    assert up.sha256 == hashlib.sha256(data).hexdigest()
    assert up.faces > 1000 and up.volume > 0 and isinstance(up.warnings, list)


@pytest.mark.parametrize("fmt", ["stl", "obj", "ply", "off", "3mf"])
def test_every_format_passes(fmt):
    data = trimesh.creation.box((10, 20, 30)).export(file_type=fmt)
    data = data.encode() if isinstance(data, str) else data
    up = check_mesh_upload(data, f"box.{fmt}", PlanParams())
    assert up.format == fmt and up.faces == 12 and up.volume == pytest.approx(6000.0)


def test_format_sniffed_without_a_name():
    up = check_mesh_upload(EXAMPLE.read_bytes(), None, PlanParams())
    assert up.format == "stl" and up.filename == "mesh"


def test_params_limits_apply_to_uploads():
    with pytest.raises(Unprocessable) as e:
        check_mesh_upload(EXAMPLE.read_bytes(), "c.stl", PlanParams(max_faces=100))
    assert e.value.code == "mesh_too_many_faces" and e.value.details["limit"] == 100
    with pytest.raises(Unprocessable) as e:
        check_mesh_upload(EXAMPLE.read_bytes(), "c.stl", PlanParams(units="m"))
    assert e.value.code == "mesh_too_large"


def test_whitespace_upload_is_empty():
    with pytest.raises(Unprocessable) as e:
        check_mesh_upload(b" \n\t ", "x.stl", PlanParams())
    assert e.value.code == "mesh_empty"


def test_unexpected_parser_failure_is_a_422(monkeypatch, caplog):
    import planner.intake

    def boom(*_a, **_k):
        raise RuntimeError("parser bug")
    monkeypatch.setattr(planner.intake, "read_mesh_bytes", boom)
    with pytest.raises(Unprocessable) as e:
        check_mesh_upload(EXAMPLE.read_bytes(), "c.stl", PlanParams())
    assert e.value.code == "mesh_unreadable" and e.value.status == 422
    assert any("unexpected error" in r.message for r in caplog.records)


@pytest.mark.parametrize("raw,expected", [
    ("part.stl", "part.stl"),
    ("../../etc/passwd", "passwd"),
    ("C:\\Users\\me\\Desktop\\part.STL", "part.STL"),
    ("bad\x00na\x1bme\r\n.stl", "badname.stl"),
    ("\u202egnp.stl", "gnp.stl"),                       # right-to-left override removed
    ("  spaced   out  .obj ", "spaced out .obj"),
    ("", "mesh"),
    (None, "mesh"),
    ("..", "mesh"),
    ("/", "mesh"),
])
def test_sanitise_filename(raw, expected):
    assert sanitise_filename(raw) == expected


def test_sanitise_filename_truncates_keeping_the_extension():
    name = sanitise_filename("x" * 500 + ".3mf")
    assert len(name) == MAX_FILENAME_CHARS and name.endswith(".3mf")


# --- the params field ---------------------------------------------------------------------

@pytest.mark.parametrize("raw", [None, "", "   ", "{}"])
def test_params_defaults(raw):
    assert parse_params_field(raw) == PlanParams()


def test_params_values():
    p = parse_params_field('{"units": "cm", "nozzle_diameter": 0.6, "rotation": [0, 0, 90]}')
    assert p.units == "cm" and p.nozzle_diameter == 0.6 and p.rotation == [0, 0, 90]


@pytest.mark.parametrize("raw", ["{", "units=cm", '{"a": 1,}', '{"nozzle_diameter": NaN}',
                                 '{"nozzle_diameter": Infinity}', '{"nozzle_diameter": 1e999}',
                                 "[" * 10_000])
def test_params_invalid_json(raw):
    with pytest.raises(Unprocessable) as e:
        parse_params_field(raw)
    assert e.value.code == "params_invalid_json" and e.value.status == 422 and e.value.message


@pytest.mark.parametrize("raw", ["[]", '"cm"', "3", "null", "true"])
def test_params_not_an_object(raw):
    with pytest.raises(Unprocessable) as e:
        parse_params_field(raw)
    assert e.value.code == "params_invalid" and "object" in e.value.message


def test_params_validation_errors():
    with pytest.raises(Unprocessable) as e:
        parse_params_field('{"units": "furlong", "nozzle_diameter": -1, "bogus": 1}')
    assert e.value.code == "params_invalid"
    fields = {err["field"] for err in e.value.details["errors"]}
    assert {"units", "nozzle_diameter", "bogus"} <= fields
    assert all(err["message"] for err in e.value.details["errors"])
    with pytest.raises(Unprocessable) as e:
        parse_params_field('{"layer_thickness_max": 0.5}')
    assert e.value.code == "params_invalid" and "layer_thickness_max" in e.value.message


def test_params_too_long():
    with pytest.raises(Unprocessable) as e:
        parse_params_field('{"seed": 1' + " " * 70_000 + "}")
    assert e.value.code == "params_invalid"


# --- the body size limit ------------------------------------------------------------------

CAP = 1000
seen: list[str] = []


async def _echo(request: Request):
    try:
        body = await request.body()
    except ClientDisconnect:
        seen.append("disconnect")
        raise
    seen.append(f"body {len(body)}")
    return JSONResponse({"received": len(body)})


async def _get(_request: Request):
    return JSONResponse({"ok": True})


def _starlette(**kw) -> Starlette:
    return Starlette(routes=[Route("/up", _echo, methods=["POST", "PUT"]), Route("/open", _echo, methods=["POST"]),
                             Route("/get", _get, methods=["GET"])],
                     middleware=[Middleware(BodySizeLimit, max_bytes=CAP, **kw)])


def _fastapi() -> FastAPI:
    app = FastAPI()
    app.add_middleware(BodySizeLimit, max_bytes=CAP)

    @app.post("/upload")
    async def upload(file: Annotated[UploadFile, File()], params: Annotated[str, Form()] = ""):
        data = await file.read()
        seen.append(f"upload {len(data)}")
        return {"size": len(data)}
    return app


def _run(app, method, url, **kw) -> httpx.Response:
    async def go():
        async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://t") as client:
            return await client.request(method, url, **kw)
    return asyncio.run(go())


async def _chunks(total: int, size: int = 100):
    for i in range(0, total, size):
        yield b"x" * min(size, total - i)


@pytest.fixture(autouse=False)
def clear_seen():
    seen.clear()
    yield


def _assert_413(r: httpx.Response):
    assert r.status_code == 413
    err = r.json()["error"]
    assert err["code"] == "payload_too_large"
    assert "MiB" in err["message"] and err["details"]["limit_bytes"] == CAP


def test_content_length_over_the_cap_is_413_without_calling_the_app(clear_seen):
    r = _run(_starlette(), "POST", "/up", content=b"x" * (CAP + 1))
    _assert_413(r)
    assert r.json()["error"]["details"]["content_length"] == CAP + 1
    assert seen == []


def test_chunked_body_over_the_cap_is_413_and_the_app_sees_a_disconnect(clear_seen):
    r = _run(_starlette(), "POST", "/up", content=_chunks(5 * CAP))
    _assert_413(r)
    assert "content_length" not in r.json()["error"]["details"]     # caught by counting, not by the header
    assert seen == ["disconnect"]                         # never a truncated body accepted


def test_under_the_cap_passes(clear_seen):
    assert _run(_starlette(), "POST", "/up", content=b"x" * CAP).json() == {"received": CAP}
    assert _run(_starlette(), "PUT", "/up", content=_chunks(CAP)).json() == {"received": CAP}
    assert seen == [f"body {CAP}", f"body {CAP}"]


def test_get_is_untouched(clear_seen):
    r = _run(_starlette(), "GET", "/get", content=b"x" * (10 * CAP))
    assert r.status_code == 200 and r.json() == {"ok": True}


def test_get_gets_the_servers_own_receive():
    got = {}

    async def inner(scope, receive, send):
        got["receive"] = receive
        await send({"type": "http.response.start", "status": 204, "headers": []})
        await send({"type": "http.response.body", "body": b""})

    mw = BodySizeLimit(inner, max_bytes=CAP)

    async def receive():
        return {"type": "http.request", "body": b"", "more_body": False}

    async def send(_msg):
        pass

    asyncio.run(mw({"type": "http", "method": "GET", "path": "/x", "headers": []}, receive, send))
    assert got["receive"] is receive


def test_path_predicate_limits_only_selected_paths(clear_seen):
    app = _starlette(applies_to=lambda path: path.startswith("/up"))
    _assert_413(_run(app, "POST", "/up", content=_chunks(2 * CAP)))
    assert _run(app, "POST", "/open", content=_chunks(2 * CAP)).json() == {"received": 2 * CAP}


def test_fastapi_multipart_upload_over_the_cap(clear_seen):
    app = _fastapi()
    files = {"file": ("big.stl", b"x" * (3 * CAP), "application/octet-stream")}
    _assert_413(_run(app, "POST", "/upload", files=files))
    # the same multipart body streamed without a length
    req = httpx.Request("POST", "http://t/upload", files=files)
    body = req.read()
    headers = {"content-type": req.headers["content-type"]}

    async def stream():
        for i in range(0, len(body), 256):
            yield body[i:i + 256]
    _assert_413(_run(app, "POST", "/upload", content=stream(), headers=headers))
    assert seen == []
    small = {"file": ("s.stl", b"x" * 100, "application/octet-stream")}
    assert _run(app, "POST", "/upload", files=small).json() == {"size": 100}


def test_response_already_started_is_not_replaced(clear_seen):
    async def streaming_reader(scope, receive, send):
        await send({"type": "http.response.start", "status": 200, "headers": []})
        while True:
            msg = await receive()
            if msg["type"] == "http.disconnect":
                seen.append("disconnect")
                break
            if not msg.get("more_body"):
                break
        await send({"type": "http.response.body", "body": b"done"})

    r = _run(BodySizeLimit(streaming_reader, max_bytes=CAP), "POST", "/", content=_chunks(3 * CAP))
    assert r.status_code == 200 and seen == ["disconnect"]


def test_invalid_cap():
    with pytest.raises(ValueError):
        BodySizeLimit(_get, max_bytes=0)


def test_genus_and_debris_uploads_are_accepted():
    """Spec §2: a torus (genus 1) is a part, not bad input; a crumb beside the part is dropped
    with a warning that reaches the submitter."""
    import trimesh
    torus = trimesh.creation.torus(major_radius=20, minor_radius=5, major_sections=32, minor_sections=16)
    up = check_mesh_upload(torus.export(file_type="stl"), "torus.stl", PlanParams())
    assert up.faces == len(torus.faces) and up.volume == pytest.approx(torus.volume, rel=1e-6)
    crumb = trimesh.creation.box((0.2, 0.2, 0.2))
    crumb.apply_translation([40, 0, 0])
    up = check_mesh_upload(trimesh.util.concatenate([torus, crumb]).export(file_type="stl"), "t.stl", PlanParams())
    assert any("debris" in w for w in up.warnings)


def _many_items_3mf(items: int) -> bytes:
    """One small object placed ``items`` times (trimesh's loader is quadratic in build items)."""
    tri = "".join(f'<triangle v1="0" v2="{i}" v3="{i + 1}"/>' for i in (1,))
    obj = ('<object id="1" type="model"><mesh><vertices><vertex x="0" y="0" z="0"/><vertex x="1" y="0" z="0"/>'
           f'<vertex x="0" y="1" z="0"/></vertices><triangles>{tri}</triangles></mesh></object>')
    build = "".join('<item objectid="1"/>' for _ in range(items))
    xml = ('<?xml version="1.0" encoding="UTF-8"?><model unit="millimeter" '
           'xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">'
           f'<resources>{obj}</resources><build>{build}</build></model>').encode()
    return _zip([("3D/3dmodel.model", xml)])


def test_a_3mf_with_thousands_of_build_items_is_refused_before_parsing(monkeypatch):
    """Issue 17 item 1: a 56 KB 3MF with 20,000 items cost 64 s of API CPU in trimesh's loader.
    The items and objects are counted in the XML bytes first: refused, trimesh never called."""
    monkeypatch.setattr(mesh_io.trimesh, "load", lambda *a, **k: pytest.fail("trimesh parsed the file"))
    data = _many_items_3mf(20_000)
    assert len(data) < 200_000
    t0 = time.process_time()
    with pytest.raises(errors.ArchiveRejected, match="20000 build items, more than the limit of 1000"):
        mesh_io.read_mesh_bytes(data, "many.3mf")
    assert time.process_time() - t0 < 5.0      # a bound on work (not a timing test): no parse happened


@pytest.mark.parametrize("fmt", ["stl", "obj", "ply", "off", "3mf", "ascii.stl"])
def test_face_counts_are_checked_before_any_array_is_built(monkeypatch, fmt):
    """Issue 17 item 2: a file over max_faces was parsed in full (1.5 GB for a 1.3M-face 3MF) before
    ``mesh_too_many_faces``. The count is read from the bytes; trimesh is never called."""
    mesh = trimesh.creation.icosphere(subdivisions=2)                  # 320 faces
    if fmt == "ascii.stl":
        data, name = trimesh.exchange.stl.export_stl_ascii(mesh).encode(), "m.stl"
    else:
        data, name = mesh.export(file_type=fmt), f"m.{fmt}"
        data = data.encode() if isinstance(data, str) else data
    assert mesh_io.count_faces(mesh_io.detect_format(name, data),
                               mesh_io.verified_3mf(data) if fmt == "3mf" else data) == 320
    monkeypatch.setattr(mesh_io.trimesh, "load", lambda *a, **k: pytest.fail("trimesh parsed the file"))
    with pytest.raises(errors.TooManyFaces, match="declares 320 faces, more than the limit of 100"):
        mesh_io.read_mesh_bytes(data, name, max_faces=100)
