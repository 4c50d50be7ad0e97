"""The web UI in a real headless browser (Debian chromium driven by playwright) against the
service in embedded mode (SQLite, local store, embedded worker, auth on): sign in, upload the
example column, watch the progress reach 100 %, open the job, move the layer slider, see the
viewer render (a non-blank screenshot), download an artefact; junk is rejected with the
server's message; a submitter sees no operator actions, an operator does."""
from __future__ import annotations

import hashlib
import io
import json
import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from service_util import ROOT, create_key, service_env, start_api
from viewer_fixture import CHROMIUM_ARGS

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
try:
    from playwright.sync_api import expect, sync_playwright
except ImportError as exc:  # pragma: no cover - depends on the environment
    if os.environ.get("CI") == "true":
        pytest.fail(f"playwright must be installed in CI: {exc}", pytrace=False)
    pytest.skip(f"playwright is not installed ({exc})", allow_module_level=True)
if CHROMIUM is None:  # pragma: no cover
    if os.environ.get("CI") == "true":
        pytest.fail("chromium is missing: apt-get install chromium (scripts/test.sh does this)", pytrace=False)
    pytest.skip("chromium is not installed (apt-get install chromium)", allow_module_level=True)

pytestmark = pytest.mark.slow
EXAMPLE = ROOT / "planner" / "data" / "example_column.stl"


@pytest.fixture(scope="module")
def svc(tmp_path_factory):
    d = tmp_path_factory.mktemp("webui")
    env = service_env(d / "data", plate_confirm="true")          # the default: the machines page shows the plate
    keys = {r: create_key(env, r, f"{r}-ui") for r in ("submitter", "operator")}
    keys["machine"] = create_key(env, "machine", "machine-ui", machine="ur5-ui", pools=["cell-ui"])
    keys["machine2"] = create_key(env, "machine", "machine-list", machine="ur5-list")
    api, url = start_api(env, d / "api.log", worker=True)
    yield {"url": url, "keys": keys, "dir": d, "api": api}
    api.stop()


@pytest.fixture(scope="module")
def browser():
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.fixture
def page(browser, svc):
    ctx = browser.new_context(viewport={"width": 1280, "height": 900}, accept_downloads=True)
    pg = ctx.new_page()
    pg.errors = []
    pg.on("pageerror", lambda e: pg.errors.append(str(e)))
    pg.on("console", lambda m: pg.errors.append(m.text) if m.type == "error"
          and not m.text.startswith("Failed to load resource") else None)       # those come with their URL:
    pg.on("response", lambda r: pg.errors.append(f"{r.status} {r.url}") if r.status >= 400 else None)
    pg.set_default_timeout(20_000)
    yield pg
    ctx.close()


def sign_in(pg, svc, role: str) -> None:
    pg.goto(svc["url"] + "/ui/")
    pg.get_by_label("API key").fill(svc["keys"][role])
    pg.get_by_role("button", name="Sign in").click()
    expect(pg.locator("#who")).to_contain_text(role)


def non_blank(png: bytes) -> tuple[int, float]:
    """(distinct colours, fraction of pixels unlike the most common colour) of a PNG."""
    from PIL import Image
    a = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).reshape(-1, 3)
    colours, counts = np.unique(a, axis=0, return_counts=True)
    return len(colours), 1.0 - counts.max() / counts.sum()


def test_a_wrong_key_is_refused_with_the_reason(page, svc):
    page.goto(svc["url"] + "/ui/")
    page.get_by_label("API key").fill("hp_nope_nope")
    page.get_by_role("button", name="Sign in").click()
    expect(page.locator("#signin-error")).to_contain_text("Key refused")
    assert svc["keys"]["submitter"] not in page.url


def test_upload_watch_progress_open_the_job_view_it_and_download(page, svc, tmp_path):
    sign_in(page, svc, "submitter")
    assert "hp_" not in page.url                                        # the key never goes in a URL
    page.locator("#nav").get_by_role("link", name="New job").click()
    page.locator("#mesh").set_input_files(str(EXAMPLE))
    expect(page.locator("#file-name")).to_contain_text("example_column.stl")
    page.locator("summary", has_text="Intake and search settings").click()
    page.get_by_label("skeleton samples").fill("300")                   # a quicker skeleton
    page.get_by_role("button", name="Plan it").click()
    page.wait_for_url("**/ui/#/jobs/*")
    job_id = page.url.rsplit("/", 1)[1]
    # live progress over SSE up to 100 %, then the figures and the viewer
    expect(page.locator(".job-head .badge")).to_have_text("succeeded", timeout=240_000)
    expect(page.locator(".job-head [role=progressbar]")).to_have_attribute("aria-valuenow", "100")
    assert "null" not in page.locator(".job-head").inner_text()     # issue 17 item 9: a literal null was shown
    expect(page.locator('[data-figure="Material saved"]')).to_contain_text("%")
    expect(page.locator('[data-figure="Estimated print time"]')).to_contain_text(re.compile(r"\d"))
    expect(page.locator('[data-figure="Filament"]')).to_contain_text(re.compile(r"\d+(\.\d+)? m · \d+(\.\d+)? g"))
    expect(page.locator("#viewer-status")).to_have_attribute("data-ready", "1", timeout=60_000)
    page.wait_for_timeout(300)
    colours, frac = non_blank(page.locator("#viewer").screenshot())
    assert colours > 50 and frac > 0.02, (colours, frac)
    # the layer slider: keyboard and value changes move the view and its label
    slider = page.locator("#layer-slider")
    n_layers = int(slider.get_attribute("max")) + 1
    assert n_layers > 100
    full = page.evaluate("window.hollowprintViewer.stats()")
    slider.focus()
    page.keyboard.press("Home")
    expect(page.locator("#layer-label")).to_contain_text(f"Layer 1 of {n_layers}")
    low = page.evaluate("window.hollowprintViewer.stats()")
    assert low["segmentsDrawn"] < full["segmentsDrawn"]
    shot_low = page.locator("#viewer").screenshot()
    slider.fill(str(n_layers // 2))
    expect(page.locator("#layer-label")).to_contain_text(f"Layer {n_layers // 2 + 1} of {n_layers}")
    mid = page.evaluate("window.hollowprintViewer.stats()")
    assert low["segmentsDrawn"] < mid["segmentsDrawn"] < full["segmentsDrawn"]
    assert page.locator("#viewer").screenshot() != shot_low
    shot_mid = page.locator("#viewer").screenshot()
    page.select_option("#color-mode", "thickness")
    page.wait_for_timeout(200)
    assert page.locator("#viewer").screenshot() != shot_mid                 # recoloured
    page.locator("#show-mesh").uncheck()
    page.wait_for_timeout(200)
    assert non_blank(page.locator("#viewer").screenshot())[1] > 0.01       # paths alone still draw
    # the robot (issue 19): shown at a waypoint of the layer, and played along the layers
    shot_paths = page.locator("#viewer").screenshot()
    page.locator("#show-arm").check()
    expect(page.locator("#arm-label")).to_contain_text(re.compile(r"robot at waypoint \d+ \(layer \d+\)"))
    page.wait_for_timeout(200)
    assert page.locator("#viewer").screenshot() != shot_paths
    arm = page.evaluate("window.hollowprintViewer.armInfo()")
    assert arm["visible"] and "upper arm" in [x["name"] for x in arm["links"]]
    step = page.locator("#robot-step")                                      # any waypoint of the layer
    assert int(step.get_attribute("max")) + 1 == arm["layerSamples"] > 1
    step.fill(str(arm["layerSamples"] - 1))
    expect(page.locator("#arm-label")).not_to_have_text(f"robot at waypoint {arm['waypoint']} (layer {arm['layer'] + 1})")
    slider.fill("0")
    page.locator("#play-robot").click()
    page.wait_for_function("() => window.hollowprintViewer.armInfo().layer >= 2", timeout=10_000)
    page.locator("#play-robot").click()                                      # pause
    expect(page.locator("#play-robot")).to_contain_text("Play")
    later = page.evaluate("window.hollowprintViewer.armInfo()")
    assert later["waypoint"] > arm["waypoint"] or later["layer"] != arm["layer"]
    # a download, byte-identical to the stored artefact
    with page.expect_download() as dl:
        page.locator('[data-artefact="report"] button').click()
    path = tmp_path / "report.json"
    dl.value.save_as(path)
    report = json.loads(path.read_text())
    assert report["ok"] is True
    import httpx
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['submitter']}"}) as c:
        art = [a for a in c.get(f"/v1/jobs/{job_id}").json()["artefacts"] if a["name"] == "report"][0]
    assert hashlib.sha256(path.read_bytes()).hexdigest() == art["sha256"]
    # a submitter sees no operator actions
    assert page.locator("#operator-actions").is_hidden()
    assert page.locator("#release").count() == 0
    # the job list shows it, live
    page.locator("#nav").get_by_role("link", name="Jobs").click()
    expect(page.locator(f'tr[data-job="{job_id}"] .badge')).to_have_text("succeeded")
    assert not page.errors, page.errors
    svc["job_id"] = job_id


def test_junk_is_rejected_with_the_servers_message(page, svc, tmp_path):
    sign_in(page, svc, "submitter")
    junk = tmp_path / "junk.stl"
    junk.write_bytes(b"solid junk\n this is not a mesh at all \x00\x01\x02" * 10)
    page.goto(svc["url"] + "/ui/#/new")
    page.locator("#mesh").set_input_files(str(junk))
    page.get_by_role("button", name="Plan it").click()
    err = page.locator("#form-error")
    expect(err).to_contain_text("Rejected (4")
    import httpx
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['submitter']}"}) as c:
        r = c.post("/v1/jobs", files={"file": ("junk.stl", junk.read_bytes())})
    assert 400 <= r.status_code < 500
    expect(err).to_contain_text(r.json()["error"]["message"][:60])
    assert page.url.endswith("#/new")                                   # nothing was created


def test_inline_validation_blocks_a_bad_parameter_before_upload(page, svc):
    sign_in(page, svc, "submitter")
    page.goto(svc["url"] + "/ui/#/new")
    sent = []
    page.on("request", lambda r: sent.append(r.url) if r.method == "POST" else None)
    page.locator("#mesh").set_input_files(str(EXAMPLE))
    field = page.get_by_label("nozzle diameter")
    field.fill("-1")
    expect(page.locator("#p-nozzle_diameter-err")).to_contain_text("must be > 0")
    assert field.get_attribute("aria-invalid") == "true"
    page.get_by_role("button", name="Plan it").click()
    expect(page.locator("#form-error")).to_contain_text("Fix the highlighted parameters")
    assert not sent
    field.fill("0.4")
    expect(page.locator("#p-nozzle_diameter-err")).to_have_text("")


def test_an_operator_sees_actions_and_the_machines(page, svc):
    import httpx
    job_id = svc.get("job_id")
    if job_id is None:
        pytest.skip("needs the job of the upload test")
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['machine']}"}) as c:
        assert c.post("/v1/machines", json={"machine_id": "ur5-ui", "pool": "cell-ui",
                                            "info": {"agent": "test"}}).status_code in (200, 201)
        c.post("/v1/machines/ur5-ui/heartbeat", json={"state": "idle"})
    sign_in(page, svc, "operator")
    page.goto(svc["url"] + f"/ui/#/jobs/{job_id}")
    actions = page.locator("#operator-actions")
    expect(actions).to_be_visible()
    page.select_option("#release-machine", "machine:ur5-ui")
    page.locator("#release").click()
    expect(page.locator(".job-head .badge")).to_have_text("released")
    page.locator("#nav").get_by_role("link", name="Machines").click()
    row = page.locator('tr[data-machine="ur5-ui"]')
    expect(row).to_contain_text("cell-ui")
    expect(row.locator(".badge")).to_have_text("idle")
    # the robot prints 3 layers and is interrupted: the machines page follows, and the operator
    # resumes the job from its page
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['machine']}"}) as c:
        tok = c.post("/v1/machines/ur5-ui/claim").json()["token"]
        body = {"machine_id": "ur5-ui", "token": tok}
        assert c.post(f"/v1/jobs/{job_id}/progress", json={**body, "layers_done": 3}).status_code == 200
        c.post("/v1/machines/ur5-ui/heartbeat", json={"state": "printing", "job_id": job_id, "layer": 3})
        expect(row.locator(".badge")).to_have_text("printing", timeout=10_000)
        expect(row).to_contain_text(job_id)
        # stopping a print takes two clicks: one arms the button, and nothing is sent yet
        page.goto(svc["url"] + f"/ui/#/jobs/{job_id}")
        expect(page.locator(".job-head .badge")).to_have_text("printing")
        page.locator("#cancel").click()
        expect(page.locator("#cancel")).to_have_text("Stop the print? Click again")
        with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['operator']}"}) as o:
            assert o.get(f"/v1/jobs/{job_id}").json()["state"] == "printing"
            assert c.post(f"/v1/jobs/{job_id}/lease", json=body).json()["command"] is None
        r = c.post(f"/v1/jobs/{job_id}/finish", json={**body, "outcome": "interrupted", "layers_done": 3,
                                                       "reason": "agent restarted"})
        assert r.status_code == 200, r.text
    page.goto(svc["url"] + f"/ui/#/jobs/{job_id}")
    expect(page.locator(".job-head .badge")).to_have_text("interrupted")
    expect(page.locator("#job-error")).to_contain_text("agent restarted")
    expect(page.locator("#cancel")).to_be_visible()                      # an operator may also end it here
    page.locator("#resume").click()                                     # from the first layer not done
    expect(page.locator(".job-head .badge")).to_have_text("released")
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['operator']}"}) as c:
        assert c.get(f"/v1/jobs/{job_id}").json()["state"] == "released"
    # the part printed so far is on ur5-ui's plate: not clearable while the job may continue
    # there; once the operator has cancelled it, the plate is confirmed clear from the page
    page.locator("#nav").get_by_role("link", name="Machines").click()
    cell = page.locator('tr[data-machine="ur5-ui"] td.plate')
    expect(cell).to_contain_text(job_id)
    button = cell.get_by_role("button", name="Confirm the plate of ur5-ui clear")
    button.click()
    expect(page.locator("#machines-error")).to_contain_text("cancel it first")
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['operator']}"}) as c:
        assert c.post(f"/v1/jobs/{job_id}/cancel").json()["state"] == "cancelled"
    cell.get_by_role("button", name="Confirm the plate of ur5-ui clear").click()
    expect(cell).to_have_text("clear")
    expect(page.locator("#machines-error")).to_have_text("")
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['operator']}"}) as c:
        assert [m["plate_job_id"] for m in c.get("/v1/machines").json() if m["id"] == "ur5-ui"] == [None]


def test_the_job_list_is_live(page, svc):
    """A job submitted elsewhere appears in an open job list and its state follows, without a
    reload (the page's one event stream)."""
    import httpx
    sign_in(page, svc, "submitter")
    expect(page.locator("#jobs-body")).to_be_visible()
    from service_util import FAST_PARAMS, tiny_column
    mesh = tiny_column(svc["dir"] / "live.stl")
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['submitter']}"}) as c:
        jid = c.post("/v1/jobs", files={"file": ("live.stl", mesh.read_bytes())},
                     data={"params": FAST_PARAMS, "name": "live-one"}).json()["id"]
    row = page.locator(f'tr[data-job="{jid}"]')
    expect(row).to_contain_text("live-one", timeout=10_000)
    expect(row.locator(".badge")).to_have_text("succeeded", timeout=120_000)
    expect(row.locator("[role=progressbar]")).to_have_attribute("aria-valuenow", "100")
    page.select_option("#filter-state", "failed")                       # a filter hides it
    expect(page.locator(f'tr[data-job="{jid}"]')).to_have_count(0)


def test_the_name_filter_and_cancel_from_the_job_list(page, svc):
    """Two jobs planned and released elsewhere: the name filter keeps the one that matches; an
    operator cancels a released job from its row and the row follows (live)."""
    import httpx
    from service_util import FAST_PARAMS, tiny_column
    mesh = tiny_column(svc["dir"] / "two.stl")
    ids = {}
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['submitter']}"}) as c:
        for name in ("alpha-bracket", "beta-column"):
            ids[name] = c.post("/v1/jobs", files={"file": ("two.stl", mesh.read_bytes())},
                               data={"params": FAST_PARAMS, "name": name}).json()["id"]
    sign_in(page, svc, "operator")
    rows = {n: page.locator(f'tr[data-job="{j}"]') for n, j in ids.items()}
    for r in rows.values():
        expect(r.locator(".badge")).to_have_text("succeeded", timeout=120_000)
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['operator']}"}) as c:
        assert c.post(f"/v1/jobs/{ids['beta-column']}/release", json={"pool": "cell-nobody"}).status_code == 200
    expect(rows["beta-column"].locator(".badge")).to_have_text("released", timeout=10_000)
    page.fill("#filter-name", "ALPHA")                                  # case-insensitive
    expect(rows["beta-column"]).to_be_hidden()
    expect(rows["alpha-bracket"]).to_be_visible()
    assert "q=ALPHA" in page.url                                        # the filter is in the address
    page.fill("#filter-name", "beta")
    expect(rows["alpha-bracket"]).to_be_hidden()
    expect(rows["beta-column"]).to_be_visible()
    rows["beta-column"].get_by_role("button", name="Cancel beta-column").click()
    expect(rows["beta-column"].locator(".badge")).to_have_text("cancelled", timeout=10_000)
    expect(rows["beta-column"].get_by_role("button", name="Cancel beta-column")).to_have_count(0)
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['operator']}"}) as c:
        assert c.get(f"/v1/jobs/{ids['beta-column']}").json()["state"] == "cancelled"
        assert c.post(f"/v1/jobs/{ids['alpha-bracket']}/release", json={"machine": "ur5-list"}).status_code == 200
    # a print is stopped from the list with two clicks; the robot gets the cancel with its lease
    with httpx.Client(base_url=svc["url"], headers={"Authorization": f"Bearer {svc['keys']['machine2']}"}) as m:
        assert m.post("/v1/machines", json={"machine_id": "ur5-list", "info": {}}).status_code in (200, 201)
        tok = m.post("/v1/machines/ur5-list/claim").json()["token"]
        lease = {"machine_id": "ur5-list", "token": tok}
        page.fill("#filter-name", "alpha")
        expect(rows["alpha-bracket"].locator(".badge")).to_have_text("printing", timeout=10_000)
        button = rows["alpha-bracket"].get_by_role("button", name="Cancel alpha-bracket")
        button.click()
        expect(button).to_have_text("Stop the print? Click again")
        assert m.post(f"/v1/jobs/{ids['alpha-bracket']}/lease", json=lease).json()["command"] is None
        button.click()
        expect(page.locator("#toast")).to_contain_text("Cancel requested for alpha-bracket")
        assert m.post(f"/v1/jobs/{ids['alpha-bracket']}/lease", json=lease).json()["command"] == "cancel"
    assert not page.errors, page.errors


def test_the_page_is_usable_on_a_tablet_with_the_keyboard(browser, svc):
    ctx = browser.new_context(viewport={"width": 800, "height": 1180}, has_touch=True, is_mobile=True)
    pg = ctx.new_page()
    try:
        pg.goto(svc["url"] + "/ui/")
        expect(pg.locator("#apikey")).to_be_focused()                   # ready to type
        first = pg.evaluate("[...document.querySelectorAll('a[href],button,input,select,[tabindex]')]"
                            ".find(e => e.tabIndex >= 0 && !e.closest('[hidden]')).className")
        assert first == "skip"                                          # a skip link comes first
        pg.keyboard.type(svc["keys"]["submitter"])
        pg.keyboard.press("Enter")
        expect(pg.locator("#who")).to_contain_text("submitter")
        width = pg.evaluate("document.documentElement.scrollWidth")
        assert width <= 800, f"horizontal scrolling on a tablet: {width}px"
        pg.goto(svc["url"] + "/ui/#/new")
        drop = pg.locator("#drop")
        drop.focus()
        assert pg.evaluate("document.activeElement.id") == "drop"
        for inp in pg.locator("form#new-job input:not([type=file]), form#new-job select").all():
            iid = inp.get_attribute("id")
            assert iid and pg.locator(f'label[for="{iid}"]').count() == 1, f"input {iid} has no label"
    finally:
        ctx.close()


def test_the_ui_is_served_with_a_strict_content_security_policy(svc):
    import httpx
    r = httpx.get(svc["url"] + "/ui/")
    csp = r.headers["content-security-policy"]
    assert "script-src 'self' 'sha256-" in csp and "unsafe" not in csp
    assert httpx.get(svc["url"] + "/", follow_redirects=False).headers["location"] == "/ui/"
    assert httpx.get(svc["url"] + "/ui/static/vendor/three/three.module.min.js").status_code == 200
    assert httpx.get(svc["url"] + "/ui/static/../../v1/jobs").status_code in (401, 404)


def test_no_request_leaves_the_loopback(svc):
    """Everything the page loads comes from the service itself (vendored, offline)."""
    html = Path(ROOT / "service" / "web" / "index.html").read_text()
    assert "http://" not in html and "https://" not in html
    for f in (ROOT / "service" / "web" / "static").glob("*.js"):
        assert "https://" not in f.read_text().replace("https://threejs.org", ""), f


def test_the_api_docs_work_offline_under_a_content_security_policy(page, svc):
    """Issue 17 item 9: /docs loaded Swagger UI from a CDN with no CSP. Now it is vendored, the
    page runs no inline script, and every request it makes stays on this origin."""
    import httpx
    r = httpx.get(svc["url"] + "/docs")
    csp = r.headers["content-security-policy"]
    assert "script-src 'self';" in csp and "cdn" not in r.text and "https://" not in r.text
    origins = set()
    page.on("request", lambda q: origins.add(q.url.split("/")[2]))
    violations = []
    page.on("console", lambda m: violations.append(m.text) if "Content Security Policy" in m.text else None)
    page.goto(svc["url"] + "/docs")
    expect(page.locator(".swagger-ui .info .title")).to_contain_text("hollowprint")
    expect(page.locator(".opblock-summary-path", has_text="/v1/jobs").first).to_be_visible()
    page.locator(".opblock-summary-path", has_text="/v1/jobs").first.click()      # highlighted examples
    expect(page.locator(".opblock-body .responses-wrapper").first).to_be_visible()
    expect(page.locator(".opblock-body .highlight-code").first).to_be_visible()
    assert origins == {svc["url"].split("/")[2]}, origins
    assert not violations, violations
    assert not page.errors, page.errors
