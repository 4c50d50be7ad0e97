"""Browser viewer load and interaction timings on a big synthetic viewer.bin (a measurement, not a test).

    .venv/bin/python bench/bench_viewer.py [--layers 400] [--loops 20] [--points-per-loop 124]

Generates ~1M path points in 400 layers (tests/viewer_fixture.py), serves it with the static
directory under /ui/static/ on loopback, opens the demo page in headless Debian chromium
(WebGL2 on SwiftShader, i.e. a CPU rasterizer: GPU numbers on a real machine are far lower) and
prints: file size, fetch+parse ms (and parse alone), setData ms, first frame ms (render + GPU
upload, synchronised by a 1-pixel readPixels), a steady frame, and the median of 50 setLayer
moves (the call alone, and call + synchronised frame).
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from viewer_fixture import BIG, CHROMIUM_ARGS, serve_static, viewer_bin  # noqa: E402

CHROMIUM = "/usr/bin/chromium"

MEASURE = """async (url) => {
    const { module, viewer } = window.hp;
    const gl = viewer.renderer.getContext();
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    const px = new Uint8Array(4);
    const sync = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const median = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.floor(s.length / 2)]; };
    const t0 = performance.now();
    const data = await module.fetchViewerData(url);
    const t1 = performance.now();
    const buf = await (await fetch(url)).arrayBuffer();
    const p0 = performance.now();
    module.parseViewerData(buf);
    const p1 = performance.now();
    viewer.setData(data);
    const t2 = performance.now();
    viewer.render(); sync();
    const t3 = performance.now();
    viewer.render(); sync();
    const t4 = performance.now();
    const L = data.counts.layers, calls = [], frames = [];
    for (let i = 0; i < 50; i++) {           // a slider drag: frames while interacting
        const k = Math.floor((((i * 37) % 50) + 0.5) / 50 * L);
        const a = performance.now();
        viewer.setLayer(k);
        const b = performance.now();
        viewer.render(); sync();
        frames.push(performance.now() - b);
        calls.push(b - a);
    }
    const coarse = viewer.stats().coarse, stride = viewer.stats().coarseStride;
    await new Promise((r) => setTimeout(r, 400));     // the drag pauses: full detail again
    const r0 = performance.now();
    viewer.render(); sync();
    const refine = performance.now() - r0;
    const refined = !viewer.stats().coarse;
    const modes = {};
    for (const m of ["thickness", "kind", "direction"]) {
        const a = performance.now(); viewer.setColorMode(m); viewer.render(); sync(); modes[m] = performance.now() - a;
    }
    return { points: data.counts.path_points, layers: L, bytes: data.byteLength, fetchParse: t1 - t0, parse: p1 - p0,
             setData: t2 - t1, firstFrame: t3 - t2, steadyFrame: t4 - t3,
             setLayerCall: median(calls), setLayerFrame: median(frames), colorMode: modes,
             coarse, stride, refine, refined,
             webgl: gl.getParameter(gl.VERSION), gpu: info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : "?" };
}"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--layers", type=int, default=BIG["layers"])
    ap.add_argument("--loops", type=int, default=BIG["loops"])
    ap.add_argument("--points-per-loop", type=int, default=BIG["points_per_loop"])
    ap.add_argument("--file", type=Path, help="a real viewer.bin (e.g. from hollowprint plan) instead of the "
                                              "synthetic one")
    args = ap.parse_args()
    from playwright.sync_api import sync_playwright

    t = time.perf_counter()
    blob = (args.file.read_bytes() if args.file else
            viewer_bin(layers=args.layers, loops=args.loops, points_per_loop=args.points_per_loop))
    gen_s = time.perf_counter() - t
    with tempfile.TemporaryDirectory() as tmp, serve_static(ROOT / "service/web/static", Path(tmp), {"big.bin": blob}) as base, \
            sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": 1280, "height": 800}, device_scale_factor=1)
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.goto(f"{base}/ui/static/viewer-demo.html")
        r = page.evaluate(MEASURE, "/data/big.bin")
        browser.close()
    if errors:
        raise SystemExit(f"page errors: {errors}")
    print(f"viewer bench ({r['webgl']}; {r['gpu']}), canvas 1280x800 @1x")
    print(f"  file             {len(blob) / 1e6:.1f} MB, {r['points']:,} path points, {r['layers']} layers"
          f" (generated in {gen_s:.1f} s)")
    print(f"  fetch+parse      {r['fetchParse']:.0f} ms   (parse alone {r['parse']:.1f} ms)")
    print(f"  setData          {r['setData']:.0f} ms")
    print(f"  first frame      {r['firstFrame']:.0f} ms   (steady frame {r['steadyFrame']:.0f} ms)")
    print(f"  setLayer median  {r['setLayerCall']:.3f} ms call, {r['setLayerFrame']:.0f} ms call+frame (50 moves; "
          f"{'coarse, every ' + str(r['stride']) + ' points' if r['coarse'] else 'full detail'})")
    print(f"  after the drag   {r['refine']:.0f} ms full-detail frame ({'refined' if r['refined'] else 'still coarse'})")
    print("  setColorMode     " + ", ".join(f"{m} {ms:.0f} ms" for m, ms in r["colorMode"].items()) + " (incl. frame)")


if __name__ == "__main__":
    main()
