"""Browser test of the 3D plan viewer (service/web/static/viewer.js) on a synthetic viewer.bin.

Headless Debian chromium through playwright, WebGL2 on SwiftShader. The static directory is
served under /ui/static/ (as the app serves it) by a thread-local http.server. Skipped when
/usr/bin/chromium or playwright is missing, unless CI=true (then it fails).
"""
from __future__ import annotations

import io
import os
import tempfile
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
STATIC = ROOT / "service" / "web" / "static"
CHROMIUM = Path("/usr/bin/chromium")
BACKGROUND = (0xF4, 0xF5, 0xF7)


def _unavailable(reason: str) -> None:
    if os.environ.get("CI", "").lower() == "true":
        pytest.fail(f"{reason} (required when CI=true)", pytrace=False)
    pytest.skip(reason, allow_module_level=True)


if not CHROMIUM.exists():
    _unavailable(f"{CHROMIUM} is missing: the viewer browser test needs Debian's chromium (apt-get install chromium)")
try:
    from playwright.sync_api import sync_playwright
except ImportError:  # pragma: no cover - depends on the environment
    _unavailable("python playwright is not installed in this environment")
try:
    from PIL import Image
except ImportError:  # pragma: no cover
    Image = None

from viewer_fixture import CHROMIUM_ARGS, serve_static, viewer_bin  # noqa: E402

LAYERS = 50


@pytest.fixture(scope="module")
def blob() -> bytes:
    return viewer_bin(layers=LAYERS)


def _segments_bin() -> bytes:
    """The small plan with its upper half a second segment (spec §2b)."""
    from viewer_fixture import encode_viewer_bin, synthetic_plan
    plan = synthetic_plan(layers=LAYERS)
    for k, ly in enumerate(plan["layers"]):
        ly["segment"] = 0 if k < LAYERS // 2 else 1
    return encode_viewer_bin(plan)


@pytest.fixture(scope="module")
def server(blob):
    files = {"plan.bin": blob, "arm.bin": viewer_bin(layers=LAYERS, arm=True),
             "support.bin": viewer_bin(layers=LAYERS, support_layers=10), "segments.bin": _segments_bin()}
    with tempfile.TemporaryDirectory() as tmp, serve_static(STATIC, Path(tmp), files) as base:
        yield base


@pytest.fixture(scope="module")
def browser():
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        try:
            yield b
        finally:
            b.close()


@pytest.fixture(scope="module")
def viewer_page(browser, server):
    """The demo page with the synthetic plan loaded; console errors collected in page.errors."""
    page = browser.new_page(viewport={"width": 900, "height": 650}, device_scale_factor=1)
    page.errors = []
    def on_console(m):
        if m.type == "error":
            page.errors.append(f"console.error: {m.text} ({m.location.get('url')})")
    page.on("console", on_console)
    page.on("pageerror", lambda e: page.errors.append(f"pageerror: {e}"))
    page.goto(f"{server}/ui/static/viewer-demo.html?src=/data/plan.bin")
    result = page.evaluate("window.viewerReady")
    assert result["ok"], result
    yield page
    page.close()


def settle(page) -> None:
    """Wait until the on-demand render of the last change has been presented."""
    page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")


def pixels(page) -> np.ndarray:
    """The viewer canvas as an (h, w, 3) uint8 array."""
    settle(page)
    if Image is not None:
        png = page.locator("#viewer canvas").screenshot()
        return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))
    # no Pillow: read the framebuffer right after a synchronous render
    w, h, flat = page.evaluate("""() => {
        const v = window.hp.viewer; v.render();
        const gl = v.renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
        const px = new Uint8Array(w * h * 4); gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
        return [w, h, Array.from(px)];
    }""")
    return np.asarray(flat, dtype=np.uint8).reshape(h, w, 4)[::-1, :, :3]


def foreground(img: np.ndarray) -> np.ndarray:
    return np.abs(img.astype(int) - BACKGROUND).sum(-1) > 24


def changed(a: np.ndarray, b: np.ndarray) -> float:
    """Fraction of pixels that differ noticeably."""
    return float((np.abs(a.astype(int) - b.astype(int)).sum(-1) > 30).mean())


def js(page, expr: str, arg=None):
    return page.evaluate(expr, arg)


def stats(page) -> dict:
    return js(page, "() => window.hp.viewer.stats()")


def test_loads_and_renders(viewer_page, blob):
    page = viewer_page
    assert page.errors == []
    s = stats(page)
    counts = js(page, "() => window.hp.data.counts")
    assert counts["layers"] == LAYERS and s["points"] == counts["path_points"] > 10_000
    assert s["layersShown"] == LAYERS and s["segmentsDrawn"] > 10_000
    assert js(page, "() => window.hp.data.byteLength") == len(blob)
    assert js(page, "() => window.hp.viewer.camera.up.toArray()") == [0, 0, 1]
    assert js(page, "() => document.getElementById('viewer').tabIndex") == 0
    img = pixels(page)
    fg = foreground(img)
    assert 0.03 < fg.mean() < 0.9, fg.mean()
    assert len(np.unique(img[fg].reshape(-1, 3), axis=0)) > 50  # lines in several colours, grid, mesh
    # the part is framed: foreground reaches neither edge band entirely, and spans the middle
    h, w = fg.shape
    assert fg[h // 4: 3 * h // 4, w // 4: 3 * w // 4].mean() > 0.1
    # on demand: nothing renders while nothing changes
    frames = stats(page)["frames"]
    page.wait_for_timeout(300)
    assert stats(page)["frames"] == frames


def test_set_layer_is_a_prefix_and_changes_the_image(viewer_page):
    page = viewer_page
    full = pixels(page)
    drawn = []
    for k in (0, 1, 5, 20, 35, LAYERS - 1):
        assert js(page, "k => window.hp.viewer.setLayer(k)", k) == k
        s = stats(page)
        assert s["layersShown"] == k + 1
        drawn.append(s["segmentsDrawn"])
        if k == 5:
            low = pixels(page)
    assert drawn == sorted(drawn) and len(set(drawn)) == len(drawn), drawn
    assert changed(low, full) > 0.02
    assert foreground(low).sum() < foreground(full).sum()
    # clamped, and back to everything
    assert js(page, "() => window.hp.viewer.setLayer(10_000)") == LAYERS - 1
    assert changed(pixels(page), full) < 0.002


def test_color_modes_change_colours(viewer_page):
    page = viewer_page
    js(page, "() => window.hp.viewer.setVisible({ mesh: false })")
    imgs = {}
    for mode in ("direction", "thickness", "kind"):
        js(page, "m => window.hp.viewer.setColorMode(m)", mode)
        imgs[mode] = pixels(page)
        assert js(page, "() => window.hp.viewer.legend().mode") == mode
    js(page, "() => { window.hp.viewer.setColorMode('direction'); window.hp.viewer.setVisible({ mesh: true }); }")
    assert changed(imgs["direction"], imgs["kind"]) > 0.01
    assert changed(imgs["direction"], imgs["thickness"]) > 0.01
    assert changed(imgs["thickness"], imgs["kind"]) > 0.01

    def warm(img):  # reddish/yellow pixels: the tilted layers in the direction ramp
        px = img[foreground(img)].astype(int)
        return float(((px[:, 0] > px[:, 2] + 60)).mean())
    assert warm(imgs["direction"]) > warm(imgs["kind"]) + 0.05  # kind: prints are all blue
    try:
        js(page, "() => window.hp.viewer.setColorMode('rainbow')")
    except Exception as e:  # playwright.Error
        assert "unknown colour mode" in str(e)
    else:
        raise AssertionError("setColorMode accepted an unknown mode")


def test_visibility_and_highlight(viewer_page):
    page = viewer_page
    base = stats(page)
    js(page, "() => window.hp.viewer.setVisible({ travel: true })")
    with_travel = stats(page)
    assert with_travel["pathSegmentsDrawn"] > base["pathSegmentsDrawn"]
    js(page, "() => window.hp.viewer.setVisible({ travel: false, hollow: false })")
    no_hollow = stats(page)
    assert no_hollow["contourSegmentsDrawn"] < base["contourSegmentsDrawn"]
    js(page, "() => window.hp.viewer.setVisible({ hollow: true })")
    now = stats(page)
    assert now == {**base, **{k: now[k] for k in ("frames", "lastFrameMs", "fullFrameMs")}}

    full = pixels(page)
    js(page, "() => window.hp.viewer.setVisible({ mesh: false })")
    no_mesh = pixels(page)
    assert changed(full, no_mesh) > 0.01
    js(page, "() => window.hp.viewer.setVisible({ mesh: true })")

    js(page, "() => window.hp.viewer.highlightLayer(30)")
    assert js(page, "() => window.hp.viewer.getState().highlight") == 30
    lit = pixels(page)
    assert changed(full, lit) > 0.01
    js(page, "() => window.hp.viewer.highlightLayer(null)")
    assert changed(pixels(page), full) < 0.002


def test_the_robot_is_shown_at_a_waypoint_of_each_layer(browser, server):
    """Issue 19: with ``arm`` visible the link capsules are drawn at any of the file's waypoints of
    the current layer, placed by the viewer's forward kinematics of the joint values — checked
    against the fixture's own FK — and follow the layer slider and the step within a layer."""
    from viewer_fixture import arm_capsules, synthetic_arm, synthetic_plan
    want = arm_capsules(synthetic_arm(synthetic_plan(layers=LAYERS))["q_float"])
    page = browser.new_page(viewport={"width": 900, "height": 650}, device_scale_factor=1)
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(f"{server}/ui/static/viewer-demo.html?src=/data/arm.bin")
    assert page.evaluate("window.viewerReady")["ok"]
    info = js(page, "() => window.hp.viewer.armInfo()")
    assert info["available"] and not info["visible"] and info["samples"] == 5 * LAYERS
    before = pixels(page)
    js(page, "() => window.hp.viewer.setVisible({ arm: true })")
    assert changed(before, pixels(page)) > 0.02
    for k in (0, 17, LAYERS - 1):
        js(page, "k => window.hp.viewer.setLayer(k)", k)
        for step in range(5):
            a = js(page, "i => window.hp.viewer.setArmStep(i)", step)
            assert a["layer"] == k and a["layerSamples"] == 5 and a["sample"] == 5 * k + step
            got = np.array([[x["a"], x["b"]] for x in a["links"]])
            assert np.abs(got - want[a["sample"]]).max() < 0.5       # uint16 joints: < 0.5 mm at the tool
        assert [x["name"] for x in a["links"]] == ["upper arm", "forearm", "tool"]
        assert a["obstacles"] == ["camera post"]
    shot = pixels(page)
    js(page, "() => window.hp.viewer.setArmStep(0)")
    assert changed(shot, pixels(page)) > 0.001                        # the arm moved along the layer
    js(page, "() => window.hp.viewer.setVisible({ arm: false })")
    assert not js(page, "() => window.hp.viewer.armInfo()")["visible"]
    assert errors == []
    page.close()


def test_support_is_drawn_apart_and_can_be_hidden(browser, server, viewer_page):
    """Support moves (kind 5, spec §2c) are their own group: counted, coloured and switchable."""
    assert stats(viewer_page)["supportSegments"] == 0
    page = browser.new_page(viewport={"width": 900, "height": 650}, device_scale_factor=1)
    try:
        page.goto(f"{server}/ui/static/viewer-demo.html?src=/data/support.bin")
        assert page.evaluate("window.viewerReady")["ok"]
        s = stats(page)
        assert s["supportSegments"] == 10 * 48
        shown = pixels(page)
        js(page, "() => window.hp.viewer.setVisible({ support: false })")
        hidden = stats(page)
        assert hidden["pathSegmentsDrawn"] == s["pathSegmentsDrawn"] - 10 * 48
        assert changed(shown, pixels(page)) > 0.001
        js(page, "() => window.hp.viewer.setVisible({ support: true })")
        js(page, "() => window.hp.viewer.setColorMode('kind')")
        names = [e["name"] for e in js(page, "() => window.hp.viewer.legend().entries")]
        assert "support" in names
    finally:
        page.close()


def test_keyboard(viewer_page):
    page = viewer_page
    js(page, """() => {
        window.layerEvents = [];
        document.getElementById('viewer').addEventListener('layerchange', e => window.layerEvents.push(e.detail.layer));
    }""")
    page.focus("#viewer")
    page.keyboard.press("PageDown")
    page.keyboard.press("PageDown")
    page.keyboard.press("PageUp")
    assert js(page, "() => window.layerEvents") == [LAYERS - 2, LAYERS - 3, LAYERS - 2]
    assert stats(page)["layersShown"] == LAYERS - 1
    assert js(page, "() => document.getElementById('layer').value") == str(LAYERS - 2)  # the demo's slider followed
    page.keyboard.press("PageUp")
    page.keyboard.press("PageUp")  # at the top already: no event
    assert js(page, "() => window.layerEvents.length") == 4

    cam = """() => {
        const v = window.hp.viewer;
        return [v.camera.position.toArray(), v.camera.position.distanceTo(v.controls.target)];
    }"""
    pos0, d0 = js(page, cam)
    page.keyboard.press("ArrowLeft")
    pos1, d1 = js(page, cam)
    assert pos1 != pos0 and d1 == pytest.approx(d0, rel=1e-6) and pos1[2] == pytest.approx(pos0[2], abs=1e-6)
    page.keyboard.press("+")
    _, d2 = js(page, cam)
    assert d2 < d1
    page.keyboard.press("-")
    page.keyboard.press("-")
    _, d3 = js(page, cam)
    assert d3 > d1
    js(page, "() => window.hp.viewer.resetCamera()")
    assert js(page, cam)[1] == pytest.approx(d0, rel=1e-6)


def test_resize_follows_the_container(viewer_page):
    page = viewer_page
    js(page, "() => { document.getElementById('viewer').style.flex = '0 0 300px'; }")
    settle(page)
    w, h = js(page, "() => { const c = window.hp.viewer.renderer.domElement; return [c.width, c.height]; }")
    assert h == 300 and w == 900
    assert js(page, "() => window.hp.viewer.camera.aspect") == pytest.approx(3.0)
    js(page, "() => { document.getElementById('viewer').style.flex = ''; }")
    settle(page)
    assert foreground(pixels(page)).mean() > 0.03
    assert page.errors == []


def test_corrupt_data_and_http_errors(browser, server):
    page = browser.new_page()
    page.goto(f"{server}/ui/static/viewer-demo.html")
    assert js(page, "window.viewerReady") == {"ok": False, "error": "no ?src=URL given"}
    reject = """async (kind) => {
        const m = window.hp.module;
        const good = new Uint8Array(await (await fetch('/data/plan.bin')).arrayBuffer());
        try {
            if (kind === 'magic') { const b = good.slice(); b[0] = 0x58; m.parseViewerData(b.buffer); }
            else if (kind === 'truncated') m.parseViewerData(good.slice(0, good.length - 1000).buffer);
            else if (kind === 'short') m.parseViewerData(new ArrayBuffer(5));
            else if (kind === 'schema') {
                const b = good.slice(); const i = new TextDecoder().decode(b.subarray(0, 200)).indexOf('viewer/1');
                b[i + 7] = 0x32; m.parseViewerData(b.buffer);
            }
            else if (kind === 'missing') await m.fetchViewerData('/data/missing.bin');
            else if (kind === 'unaligned') {
                const b = new Uint8Array(good.length + 1); b.set(good, 1);
                return m.parseViewerData(b.subarray(1)).counts.layers;
            }
            return 'accepted';
        } catch (e) { return `${e.name}: ${e.message}`; }
    }"""
    bad_magic = js(page, reject, "magic")
    assert bad_magic.startswith("ViewerDataError: viewer data is corrupt") and "bad magic" in bad_magic
    assert "truncated" in js(page, reject, "truncated")
    assert "shorter than its 12-byte preamble" in js(page, reject, "short")
    assert "this viewer reads hollowprint.viewer/1" in js(page, reject, "schema")
    assert js(page, reject, "unaligned") == LAYERS
    msg = js(page, reject, "missing")
    assert "HTTP 404" in msg and "/data/missing.bin" in msg
    page.close()


def test_pixel_ratio_and_dispose(browser, server):
    page = browser.new_page(viewport={"width": 640, "height": 480}, device_scale_factor=2)
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(f"{server}/ui/static/viewer-demo.html")
    js(page, "window.viewerReady")
    out = js(page, """async () => {
        const m = window.hp.module;
        const div = document.createElement('div');
        div.style.cssText = 'position:fixed;left:0;top:0;width:320px;height:200px';
        document.body.appendChild(div);
        const v = m.createViewer(div);
        v.setData(await (await fetch('/data/plan.bin')).arrayBuffer());  // an ArrayBuffer is parsed
        v.setLayer(3); v.highlightLayer(3); v.setColorMode('kind');
        v.render();
        const c = v.renderer.domElement, size = [c.width, c.height], s = v.stats();
        v.dispose(); v.dispose();
        return { size, layersShown: s.layersShown, canvasGone: !div.querySelector('canvas'), frames: s.frames };
    }""")
    assert out["size"] == [640, 400] and out["layersShown"] == 4 and out["canvasGone"] and out["frames"] >= 1
    assert errors == []
    page.close()


def test_segments_are_coloured_apart(browser, server, viewer_page):
    """A plan printed in segments (spec §2b) has a colour mode per segment, with a legend entry each."""
    assert js(viewer_page, "() => window.hp.viewer.segmentCount()") == 1
    page = browser.new_page(viewport={"width": 900, "height": 650}, device_scale_factor=1)
    try:
        page.goto(f"{server}/ui/static/viewer-demo.html?src=/data/segments.bin")
        assert page.evaluate("window.viewerReady")["ok"]
        assert js(page, "() => window.hp.viewer.segmentCount()") == 2
        js(page, "() => window.hp.viewer.setVisible({ mesh: false })")
        js(page, "() => window.hp.viewer.setColorMode('kind')")
        kind = pixels(page)
        js(page, "() => window.hp.viewer.setColorMode('segment')")
        seg = pixels(page)
        legend = js(page, "() => window.hp.viewer.legend()")
        assert legend["mode"] == "segment" and [e["segment"] for e in legend["entries"]] == [0, 1]
        assert legend["entries"][0]["color"] != legend["entries"][1]["color"]
        # kind mode draws every print move blue; segment mode draws the upper segment red
        assert changed(kind, seg) > 0.01

        def red(img):
            px = img[foreground(img)].astype(int)
            return float((px[:, 0] > px[:, 2] + 60).mean())
        assert red(seg) > red(kind) + 0.05
    finally:
        page.close()
