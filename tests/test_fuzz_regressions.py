"""Regressions of what the fuzz campaign (bench/fuzz.py) found, and a small fuzz budget for CI.

Each regression names the failure as the campaign reported it. The short hypothesis tests
at the end run the campaign's own generators and oracles (mesh readers + intake + the
upload check; the parameter model through the API, the model and the CLI) for a few
hundred deterministic examples.
"""
from __future__ import annotations

import importlib.util
import json
import logging
import math
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from pydantic import ValidationError
from starlette.responses import JSONResponse

from planner import errors
from planner.intake import intake_bytes
from planner.mesh_io import read_mesh_bytes
from planner.params import PlanParams
from service.errors import Unprocessable
from service.uploads import check_mesh_upload, parse_params_field

ROOT = Path(__file__).resolve().parents[1]


def _load_fuzz():
    spec = importlib.util.spec_from_file_location("hollowprint_bench_fuzz", ROOT / "bench" / "fuzz.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod            # dataclasses resolve their module by name
    spec.loader.exec_module(mod)
    return mod


fuzz = _load_fuzz()


def _render(exc: Unprocessable) -> dict:
    """What the API sends for the 422 (Starlette's JSONResponse: strict JSON)."""
    return json.loads(JSONResponse(exc.body(), status_code=exc.status).body)


def _off(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    lines = ["OFF", f"{len(vertices)} {len(faces)} 0"] + [" ".join(repr(float(x)) for x in v) for v in vertices]
    return ("\n".join(lines + [f"3 {a} {b} {c}" for a, b, c in faces]) + "\n").encode()


# --- regressions: meshes --------------------------------------------------------------------

def test_ragged_obj_vertex_is_an_unreadable_mesh(caplog):
    """Found: ``ValueError at mesh_io.py:109`` (obj) — "cannot reshape array of size 8 into
    shape (3)": an OBJ line ``v 1 2`` made trimesh return a ragged vertex array and the
    reshape escaped ``read_mesh_bytes`` (the upload check hid it as a logged 422)."""
    data = (b"o part\nv 0.0 0.0 0.0\nv 10.0 0.0 0.0\nv 0.0 10.0 0.0\nv 0.0 0.0 10.0\n"
            b"f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nv 1 2\n")
    with pytest.raises(errors.UnreadableMesh) as e:
        read_mesh_bytes(data, "part.obj")
    assert "malformed vertices" in e.value.message
    with caplog.at_level(logging.ERROR, logger="hollowprint.service.uploads"):
        with pytest.raises(Unprocessable) as u:
            check_mesh_upload(data, "part.obj", PlanParams())
    assert u.value.code == "mesh_unreadable"
    assert not [r for r in caplog.records if r.name == "hollowprint.service.uploads"], "logged as unexpected"


#: the campaign's minimized reproducers (a cube with corners near ±1e300: the volume overflows to NaN)
NAN_VOLUME = {
    "cube.obj": (b"# fuzz\no part\nv -5e+300 0.0 -5e+300\nv -5e+300 -5e+300 5e+300\nv -5e+300 5e+300 -5e+300\n"
                 b"v -5e+300 5e+300 5e+300\nv 5e+300 -5e+300 -5e+300\nv 5e+300 -5e+300 5e+300\nv 5e+300 5e+300 -5e+300\n"
                 b"v 0.0 5e+300 5e+300\nf 2 4 1\nf 5 2 1\nf 1 4 3\nf 3 5 1\nf 2 8 4\nf 6 2 5\nf 6 8 2\nf 4 8 3\n"
                 b"f 7 5 3\nf 3 8 7\nf 7 6 5\nf 8 6 7\n"),
    "cube.off": (b"OFF\n8 12 0\n-1e+300 -1e+300 -1e+300\n-1e+300 -1e+300 -1e+300\n-1e+300 5.01622 -1e+300\n"
                 b"-1e+300 1e+200 -1e+300\n-1e+300 -1e+300 -1e+300\n-1e+300 -1e+300 -1e+300\n-1e+300 -1e+300 12\n"
                 b"-1e+300 -1e+300 12\n3 4 1 0\n3 4 1 0\n3 0 3 2\n3 2 4 0\n3 2 4 0\n3 1 7 3\n3 5 1 4\n3 5 7 1\n"
                 b"3 3 7 2\n3 6 4 2\n3 2 7 6\n3 6 5 4\n3 7 5 6\ns off"),
}


@pytest.mark.parametrize("name", sorted(NAN_VOLUME))
def test_nan_volume_error_body_is_strict_json(name):
    """Found: ``Violation: error body not renderable as JSON (a 500)`` (obj, off, 3mf,
    stl_ascii) — ZeroVolumeMesh carried ``volume=nan`` into the 422's details; Starlette's
    JSONResponse (allow_nan=False) raised, so POST /v1/jobs answered 500."""
    with np.errstate(all="ignore"), pytest.raises(Unprocessable) as e:
        check_mesh_upload(NAN_VOLUME[name], name, PlanParams())
    assert e.value.code == "mesh_zero_volume"
    body = _render(e.value)["error"]
    assert body["code"] == "mesh_zero_volume" and body["details"]["volume"] is None


def test_utf7_model_part_with_a_dtd_is_refused():
    """Found: ``Violation: 3MF model part with a DTD parsed (documented: refused)`` (3mf) —
    a model part declaring ``encoding="UTF-7"`` writes "<!" as "+ADwAIQ-", so the byte search
    for ``<!DOCTYPE``/``<!ENTITY`` missed the DTD and libxml2 expanded the entity."""
    xml = (b'<?xml version="1.0" encoding="UTF-7"?>\n+ADwAIQ-DOCTYPE model [+ADwAIQ-ENTITY u "millimeter">]>\n'
           b'<model unit="&u;" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"><resources>'
           b'<object id="1" type="model"><mesh><vertices><vertex x="0" y="0" z="0"/><vertex x="1" y="0" z="0"/>'
           b'<vertex x="0" y="1" z="0"/><vertex x="0" y="0" z="1"/></vertices><triangles>'
           b'<triangle v1="0" v2="2" v3="1"/><triangle v1="0" v2="1" v3="3"/><triangle v1="0" v2="3" v3="2"/>'
           b'<triangle v1="1" v2="2" v3="3"/></triangles></mesh></object></resources><build><item objectid="1"/>'
           b'</build></model>')
    import io
    import zipfile
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        zf.writestr("[Content_Types].xml", fuzz._CT)
        zf.writestr("3D/3dmodel.model", xml)
    with pytest.raises(errors.ArchiveRejected):
        read_mesh_bytes(buf.getvalue(), "part.3mf")


def test_huge_flat_mesh_is_zero_volume_not_an_overflow(caplog):
    """Found: ``OverflowError at intake.py:137`` (stl_ascii, the run after the first fixes) —
    one triangle spanning 3.7e139 mm: the zero-volume test computed ``scale ** 3`` with
    Python floats, which raise OverflowError instead of giving inf (the upload check hid
    it as a logged 422 mesh_unreadable)."""
    data = (b"solid part\n facet normal 0 0 0\n  outer loop\n   vertex 0.0 0.0 -3.723782842866881e+139\n"
            b"   vertex 552360997885280.0 0.0 0.0\n   vertex 0.0 10.0 0.0\n  endloop\n endfacet\nendsolid part\n")
    with np.errstate(all="ignore"):
        with pytest.raises(errors.ZeroVolumeMesh):
            intake_bytes(data, "part.stl")
        with caplog.at_level(logging.ERROR, logger="hollowprint.service.uploads"), pytest.raises(Unprocessable) as e:
            check_mesh_upload(data, "part.stl", PlanParams())
    assert e.value.code == "mesh_zero_volume"
    assert not [r for r in caplog.records if r.name == "hollowprint.service.uploads"], "logged as unexpected"


def test_non_finite_details_become_null_at_any_depth():
    from service.uploads import _details
    d = _details({"volume": math.nan, "extents": [1.0, math.inf, -math.inf], "nested": {"x": [math.nan]}}, "m", "stl")
    assert json.dumps(d, allow_nan=False)
    assert d["volume"] is None and d["extents"] == [1.0, None, None] and d["nested"] == {"x": [None]}


# --- regressions: parameters ----------------------------------------------------------------

FLOAT_FIELDS = sorted(n for n, p in PlanParams.model_json_schema()["properties"].items()
                      if "number" in json.dumps(p) and n not in ("rotation", "build_volume"))


@pytest.mark.parametrize("value", [math.inf, -math.inf, math.nan, "inf", "Infinity", "-inf", "NaN", "nan"])
@pytest.mark.parametrize("field", FLOAT_FIELDS)
def test_non_finite_numbers_are_refused(field, value):
    """Found: ``Violation: valid params break the schema of shell_thickness/min_wall/
    build_volume`` (params_model, params_cli) — inf (from Python, from the CLI's JSON
    ``Infinity``, or from the strings "inf"/"NaN" pydantic coerces, also through the API's
    JSON field) passed the ``gt=0`` bounds; the API stores params as JSON, where inf is
    null, and the worker could not read them back."""
    with pytest.raises(ValidationError):
        PlanParams.model_validate({field: value})


@pytest.mark.parametrize("raw", ['{"clearance": "Infinity"}', '{"rotation": ["nan", 0, 0]}',
                                 '{"build_volume": ["inf", 1, 1]}', '{"shell_thickness": "inf"}'])
def test_non_finite_strings_through_the_api_field(raw):
    with pytest.raises(Unprocessable) as e:
        parse_params_field(raw)
    assert e.value.code == "params_invalid" and "finite" in e.value.message
    _render(e.value)


@pytest.mark.parametrize("pair", ["shell_thickness=Infinity", "build_volume=[Infinity, 1, 1]", "rotation=[NaN, 0, 0]"])
def test_non_finite_numbers_through_the_cli(pair):
    with pytest.raises(errors.ParameterError):
        PlanParams.from_cli([pair])


def test_negative_seed_is_refused():
    """Found: ``Violation: valid params: seed unusable by the planner`` (params_model) —
    ``seed=-304462`` validated, but the planner's surface sampling
    (numpy.random.default_rng) raises ValueError on a negative seed: the job would fail."""
    with pytest.raises(ValidationError):
        PlanParams(seed=-1)
    with pytest.raises(Unprocessable) as e:
        parse_params_field('{"seed": -1}')
    assert e.value.code == "params_invalid"
    big = PlanParams(seed=10 ** 30)
    np.random.default_rng(big.seed)
    assert PlanParams.model_validate(big.model_dump(mode="json")) == big


def test_valid_params_survive_the_api_worker_round_trip():
    p = parse_params_field('{"shell_thickness": 1e300, "rotation": [0, 0, 90], "build_volume": [1e308, 1, 1]}')
    fuzz.check_valid_params(p)


# --- regressions: API -----------------------------------------------------------------------

def test_artefact_media_types_are_documented():
    """Found by schemathesis (``ST105 Undocumented Content-Type`` on GET
    /v1/jobs/{job_id}/artefacts/{name}): artefacts are served with their own media type
    (application/json, image/png, text/x-gcode; charset=utf-8) but only
    application/octet-stream was documented."""
    from service.api.artefacts import MEDIA_TYPES
    from worker.runner import CONTENT_TYPES

    assert set(CONTENT_TYPES.values()) <= set(MEDIA_TYPES)
    doc = json.loads((ROOT / "openapi" / "openapi.json").read_text())
    op = doc["paths"]["/v1/jobs/{job_id}/artefacts/{name}"]["get"]
    for status in ("200", "206"):
        assert set(CONTENT_TYPES.values()) <= set(op["responses"][status]["content"]), status


@pytest.fixture(scope="module")
def api(tmp_path_factory):
    """The app in-process on a real PostgreSQL database (the 500 was PostgreSQL's INTEGER)."""
    from fastapi.testclient import TestClient
    from service_util import pg_database

    from service.app import create_app
    from service.auth import create_key
    from service.settings import Settings
    from worker.celery_app import make_celery

    d = tmp_path_factory.mktemp("fuzz_api")
    with pg_database() as url:
        s = Settings(data_dir=d, database_url=url)
        with TestClient(create_app(s, celery_app=make_celery(s)), raise_server_exceptions=False) as client:
            keys = {"submitter": create_key(url, "fuzz-submitter", "submitter")[0],
                    "machine": create_key(url, "fuzz-machine", "machine", machine_id="fuzz-hb")[0]}
            yield client, {r: {"Authorization": f"Bearer {k}"} for r, k in keys.items()}


@pytest.mark.xdist_group("test_fuzz_regressions_api")
@pytest.mark.parametrize("layer", [2 ** 31, 33323221782, 10 ** 30])
def test_heartbeat_with_a_huge_layer_is_a_422(api, layer):
    """Found by schemathesis (``ST101 Server error``, and 8 tracebacks in the API log:
    psycopg NumericValueOutOfRange "integer out of range"): POST
    /v1/machines/{id}/heartbeat with ``layer`` 33323221782 reached the INTEGER column."""
    c, h = api
    r = c.post("/v1/machines", json={"machine_id": "fuzz-hb"}, headers=h["machine"])
    assert r.status_code == 200, r.text
    r = c.post("/v1/machines/fuzz-hb/heartbeat", json={"state": "idle", "layer": layer}, headers=h["machine"])
    assert r.status_code == 422, r.text
    r = c.post("/v1/machines/fuzz-hb/heartbeat", json={"state": "idle", "layer": 2 ** 31 - 1}, headers=h["machine"])
    assert r.status_code == 200, r.text


def test_layer_bounds_on_every_layer_field():
    from service.schemas import MAX_LAYER, MachineHeartbeat, PrintFinish, PrintProgress, ResumeRequest

    lease = {"machine_id": "m", "token": "t"}
    for model, kw in ((MachineHeartbeat, {"state": "idle", "layer": MAX_LAYER + 1}),
                      (PrintProgress, {**lease, "layers_done": MAX_LAYER + 1}),
                      (PrintFinish, {**lease, "outcome": "aborted", "layers_done": MAX_LAYER + 1}),
                      (ResumeRequest, {"from_layer": MAX_LAYER + 1})):
        with pytest.raises(ValidationError):
            model(**kw)


@pytest.mark.xdist_group("test_fuzz_regressions_api")
def test_nan_volume_upload_is_a_422_not_a_500(api):
    c, h = api
    r = c.post("/v1/jobs", files={"file": ("cube.off", NAN_VOLUME["cube.off"])}, headers=h["submitter"])
    assert r.status_code == 422, r.text
    assert r.json()["error"]["code"] == "mesh_zero_volume"
    box = trimesh.creation.box((20.0, 20.0, 20.0))
    r = c.post("/v1/jobs", files={"file": ("cube.off", _off(box.vertices, box.faces))},
               data={"params": '{"clearance": "Infinity"}'}, headers=h["submitter"])
    assert r.status_code == 422 and r.json()["error"]["code"] == "params_invalid", r.text


# --- a small fuzz budget for CI ---------------------------------------------------------------

CI = settings(deadline=None, derandomize=True, database=None, suppress_health_check=list(HealthCheck))


def _guarded(check, case):
    limits = fuzz.LIMITS
    old = limits.max_rss
    limits.max_rss = max(old, 4096 * fuzz.MiB)      # a pytest worker holds more than the campaign
    try:
        with fuzz.bounded():
            return check(case)
    finally:
        limits.max_rss = old


@pytest.mark.parametrize("target", fuzz.MESH_TARGETS)
def test_fuzz_mesh_readers(target):
    """Every mesh target: a mesh or a documented input error, within 5 s each."""
    @settings(CI, max_examples=50)
    @given(fuzz.MESH_STRATEGIES[target])
    def run(case):
        _guarded(fuzz.check_mesh, case)

    run()


@pytest.mark.parametrize("target", fuzz.PARAM_TARGETS)
def test_fuzz_params(target):
    """Valid parameters satisfy the schema, the cross-field rules and the round trip;
    everything else is the documented error."""
    @settings(CI, max_examples=150)
    @given(fuzz.PARAM_STRATEGIES[target])
    def run(case):
        _guarded(fuzz.CHECKS[target], case)

    run()
