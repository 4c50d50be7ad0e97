// hollowprint plan viewer: renders a `hollowprint.viewer/1` file (viewer.bin) with three.js.
//
//   import { createViewer, parseViewerData, fetchViewerData } from "./viewer.js";
//   const data = await fetchViewerData(url, { headers, onProgress: (loaded, total) => {} });
//   const v = createViewer(container, { background: 0xf4f5f7 });
//   v.setData(data); v.setLayer(k); v.setColorMode("direction" | "thickness" | "kind");
//   v.setVisible({ mesh, paths, contours, hollow, travel, support, arm }); v.highlightLayer(k);
//   v.setArmStep(i); v.armInfo(); v.resetCamera(); v.resize(); v.dispose(); v.stats(); v.segmentCount();
//
// The robot (files with arm_* arrays): with `arm` visible the UR5's link capsules are drawn at a
// waypoint of the current layer (setArmStep picks which of the layer's waypoints), placed by
// forward kinematics of the file's joint values with its DH table, with the table and the cell's
// obstacle boxes; the camera then frames the robot and the part.
//
// ES module, no build step, no network: the page must map the bare specifier "three" with an
// import map, e.g. <script type="importmap">{"imports":{"three":"/ui/static/vendor/three/three.module.min.js"}}</script>
// (OrbitControls is imported relative to this file and itself imports "three").
//
// Rendering: the quantized uint16 positions are uploaded as they are and dequantized on the GPU
// by the plan group's model matrix (translation = quant.origin, uniform scale = quant.scale), so
// nothing is converted on the CPU. Paths and contours are LineSegments with index buffers of
// segment pairs sorted by layer, one buffer per kind group (print / non-print moves, region /
// hollow contours); "layers 0..k" is a prefix of each, so setLayer() only changes draw ranges.
// Path colours are a per-point uint8 RGB attribute read as a `flat` varying: with the last-vertex
// provoking convention of WebGL2 the segment i-1 -> i gets the colour of point i, i.e. of the move
// ending at i (path_kind[i]), exactly as the format defines it. Frames are rendered on demand.
import * as THREE from "three";
import { OrbitControls } from "./vendor/three/OrbitControls.js";

export const SCHEMA = "hollowprint.viewer/1";
const MAGIC = "HPVIEW01";
const DTYPES = { uint8: Uint8Array, uint16: Uint16Array, uint32: Uint32Array, float32: Float32Array };
const ARM_COLOR = 0xf59e0b;
const TOOL_COLOR = 0x64748b;
const OBSTACLE_COLOR = 0xdc2626;
const TABLE_COLOR = 0xcbd5e1;
export const KIND_NAMES = ["print", "travel", "retract", "rotate", "approach", "support"];
export const COLOR_MODES = ["direction", "thickness", "kind", "segment"];

// sRGB colours (written to the framebuffer as they are).
const KIND_COLORS = [0x2563eb, 0x94a3b8, 0xdc2626, 0x9333ea, 0x16a34a, 0xf59e0b];
/** Move kind of support material (spec §2c): drawn in its own group, in its own colour. */
const SUPPORT_KIND = 5;
const UNKNOWN_KIND_COLOR = 0x111827;
const NON_PRINT_COLOR = 0xa3acb9; // non-print moves in the direction/thickness modes
/** Segments (spec §2b) in print order: one colour each, repeating after eight. */
export const SEGMENT_COLORS = [0x2563eb, 0xdc2626, 0x16a34a, 0x9333ea, 0xea580c, 0x0891b2, 0xdb2777, 0x65a30d];
const DIRECTION_RAMP = [0x2b59c3, 0x2fa4d8, 0x6cc35a, 0xf2c230, 0xd7301f]; // blue -> red over 0..max tilt
const THICKNESS_RAMP = [0x440154, 0x3b528b, 0x21918c, 0x5ec962, 0xfde725]; // viridis over the thickness range
const REGION_COLOR = 0x475569;
const HOLLOW_COLOR = 0xc026d3;
const REGION_HIGHLIGHT = 0xf97316;
const HOLLOW_HIGHLIGHT = 0xe11d48;
const MESH_COLOR = 0x8da2c0;
const DIM_OPACITY = 0.3;

export class ViewerDataError extends Error {
  constructor(message) {
    super(message);
    this.name = "ViewerDataError";
  }
}

/** Print segments drawn while the view is being moved when a full frame is slow (software
 *  rendering, weak GPUs); the full plan is drawn again once the interaction pauses. */
const COARSE_BUDGET = 80000;
const INTERACTIVE_MS = 50;          // a full frame slower than this switches interaction to coarse
const REFINE_AFTER_MS = 250;

function corrupt(msg) {
  throw new ViewerDataError(`viewer data is corrupt or unsupported: ${msg}`);
}

const isInt = (x) => Number.isInteger(x) && x >= 0;
const isVec3 = (a) => Array.isArray(a) && a.length === 3 && a.every(Number.isFinite);

// ---------------------------------------------------------------------------------------------
// Parsing

/** Parse a viewer.bin (ArrayBuffer or typed array). Arrays are zero-copy views on the buffer. */
export function parseViewerData(input) {
  let buffer;
  let base = 0;
  let len;
  if (input instanceof ArrayBuffer) {
    buffer = input;
    len = input.byteLength;
  } else if (ArrayBuffer.isView(input)) {
    len = input.byteLength;
    if (input.byteOffset % 8 === 0) {
      buffer = input.buffer;
      base = input.byteOffset;
    } else {
      const copy = new Uint8Array(len);
      copy.set(new Uint8Array(input.buffer, input.byteOffset, len));
      buffer = copy.buffer;
    }
  } else {
    throw new TypeError("parseViewerData expects an ArrayBuffer or a typed array");
  }
  if (len < 12) corrupt(`the file is ${len} bytes, shorter than its 12-byte preamble`);
  const bytes = new Uint8Array(buffer, base, len);
  const magic = String.fromCharCode(...bytes.subarray(0, 8));
  if (magic !== MAGIC) corrupt(`bad magic ${JSON.stringify(magic)} (expected "${MAGIC}"): not a hollowprint viewer.bin file`);
  const H = new DataView(buffer, base, len).getUint32(8, true);
  if (12 + H > len) corrupt(`header length ${H} runs past the end of the ${len}-byte file (truncated?)`);
  if ((12 + H) % 8 !== 0) corrupt(`header length ${H} is not padded so that the data section starts at a multiple of 8`);
  let header;
  try {
    header = JSON.parse(new TextDecoder("utf-8", { fatal: true }).decode(bytes.subarray(12, 12 + H)));
  } catch (e) {
    corrupt(`the header is not valid UTF-8 JSON (${e.message})`);
  }
  if (!header || typeof header !== "object" || Array.isArray(header)) corrupt("the header is not a JSON object");
  if (header.schema !== SCHEMA) corrupt(`schema ${JSON.stringify(header.schema)}; this viewer reads ${SCHEMA}`);

  const counts = header.counts;
  if (!counts || typeof counts !== "object") corrupt("header.counts is missing");
  for (const key of ["mesh_vertices", "mesh_triangles", "path_points", "layers", "contours"]) {
    if (!isInt(counts[key])) corrupt(`header.counts.${key} is ${JSON.stringify(counts[key])}, expected a non-negative integer`);
  }
  const q = header.quant;
  if (!q || !isVec3(q.origin) || !(Number.isFinite(q.scale) && q.scale > 0)) corrupt("header.quant needs origin [x,y,z] and a positive scale");
  if (!(Number.isFinite(header.thickness_scale) && header.thickness_scale > 0)) corrupt("header.thickness_scale must be a positive number");
  const bb = header.bbox;
  if (!Array.isArray(bb) || bb.length !== 2 || !isVec3(bb[0]) || !isVec3(bb[1])) corrupt("header.bbox must be [[x,y,z],[x,y,z]]");
  if (!header.arrays || typeof header.arrays !== "object") corrupt("header.arrays is missing");
  if (!Array.isArray(header.layers) || header.layers.length !== counts.layers) {
    corrupt(`header.layers has ${Array.isArray(header.layers) ? header.layers.length : "no"} entries, counts.layers is ${counts.layers}`);
  }

  const V = counts.mesh_vertices, T = counts.mesh_triangles, P = counts.path_points, L = counts.layers, C = counts.contours;
  const expected = {
    mesh_position: ["uint16", [V, 3]],
    mesh_index: ["uint32", [T, 3]],
    path_position: ["uint16", [P, 3]],
    path_kind: ["uint8", [P]],
    path_layer: ["uint16", [P]],
    path_thickness: ["uint16", [P]],
    contour_position: ["uint16", [null, 3]],
    contour_offsets: ["uint32", [C + 1]],
    contour_layer: ["uint16", [C]],
    contour_kind: ["uint8", [C]],
  };
  // the robot's joints at waypoints: optional (absent in files without a UR5 program)
  const A = counts.arm_samples ?? 0;
  if (!isInt(A)) corrupt(`header.counts.arm_samples is ${JSON.stringify(A)}, expected a non-negative integer`);
  expected.arm_q = ["uint16", [A, 6]];
  expected.arm_sample_layer = ["uint16", [A]];
  expected.arm_sample_waypoint = ["uint32", [A]];
  const dataStart = base + 12 + H;
  const dataLen = len - 12 - H;
  const arrays = {};
  for (const [name, [dtype, shape]] of Object.entries(expected)) {
    const spec = header.arrays[name];
    if (spec === undefined) {
      // An empty array may be left out; contour_offsets of zero contours is [0].
      const empty = name === "contour_offsets" ? C === 0 : shape[0] === 0 || (name === "contour_position" && C === 0);
      if (!empty) corrupt(`array ${name} is missing`);
      arrays[name] = name === "contour_offsets" ? new Uint32Array(1) : new DTYPES[dtype](0);
      continue;
    }
    if (spec.dtype !== dtype) corrupt(`array ${name} has dtype ${JSON.stringify(spec.dtype)}, expected ${dtype}`);
    const got = spec.shape;
    if (!Array.isArray(got) || got.length !== shape.length || !got.every(isInt) || shape.some((s, i) => s !== null && s !== got[i])) {
      corrupt(`array ${name} has shape ${JSON.stringify(got)}, expected [${shape.map((s) => (s === null ? "N" : s)).join(",")}]`);
    }
    const n = got.reduce((a, b) => a * b, 1);
    const Ctor = DTYPES[dtype];
    if (!isInt(spec.offset) || spec.offset % 8 !== 0) corrupt(`array ${name} offset ${spec.offset} is not a multiple of 8`);
    if (spec.length !== n * Ctor.BYTES_PER_ELEMENT) corrupt(`array ${name} length ${spec.length} does not match shape ${JSON.stringify(got)} of ${dtype}`);
    if (spec.offset + spec.length > dataLen) {
      corrupt(`array ${name} (offset ${spec.offset}, ${spec.length} bytes) runs past the end of the ${dataLen}-byte data section (truncated?)`);
    }
    arrays[name] = new Ctor(buffer, dataStart + spec.offset, n);
  }

  // Cross-checks that keep the GPU from reading out of range.
  const off = arrays.contour_offsets;
  if (off[0] !== 0) corrupt("contour_offsets[0] is not 0");
  for (let c = 0; c < C; c++) if (off[c + 1] < off[c]) corrupt(`contour_offsets decreases at contour ${c}`);
  if (off[C] * 3 !== arrays.contour_position.length) corrupt(`contour_offsets ends at ${off[C]} but contour_position has ${arrays.contour_position.length / 3} points`);
  const maxOf = (a) => {
    let m = 0;
    for (let i = 0; i < a.length; i++) if (a[i] > m) m = a[i];
    return m;
  };
  if (T > 0 && maxOf(arrays.mesh_index) >= V) corrupt(`mesh_index refers to a vertex beyond mesh_vertices = ${V}`);
  if (P > 0 && maxOf(arrays.path_layer) >= L) corrupt(`path_layer refers to a layer beyond counts.layers = ${L}`);
  if (A > 0) {
    if (maxOf(arrays.arm_sample_layer) >= L) corrupt(`arm_sample_layer refers to a layer beyond counts.layers = ${L}`);
    const arm = header.arm;
    const vec = (v) => Array.isArray(v) && v.length === 3 && v.every(Number.isFinite);
    const six = (v) => Array.isArray(v) && v.length === 6 && v.every(Number.isFinite);
    if (!arm || !arm.dh || !six(arm.dh.d) || !six(arm.dh.a) || !six(arm.dh.alpha)) corrupt("header.arm.dh must hold d, a and alpha (6 numbers each)");
    if (!Array.isArray(arm.to_plate) || arm.to_plate.length !== 16 || !arm.to_plate.every(Number.isFinite)) corrupt("header.arm.to_plate must be 16 numbers");
    if (!arm.q || !Number.isFinite(arm.q.offset) || !(Number.isFinite(arm.q.scale) && arm.q.scale > 0)) corrupt("header.arm.q needs offset and a positive scale");
    const frameOk = (f) => Number.isInteger(f) && f >= 0 && f <= 6;
    if (!Array.isArray(arm.links) || !arm.links.length ||
        !arm.links.every((l) => Number.isFinite(l?.radius) && l.radius > 0 && frameOk(l.fa) && frameOk(l.fb) && vec(l.a) && vec(l.b))) {
      corrupt("header.arm.links must list capsules (radius > 0, frames fa/fb in 0..6, ends a/b)");
    }
  }
  header.layers.forEach((ly, k) => {
    if (!ly || !isInt(ly.path_start) || !isInt(ly.path_end) || ly.path_start > ly.path_end || ly.path_end > P) {
      corrupt(`layer ${k} has a bad path range ${JSON.stringify([ly?.path_start, ly?.path_end])}`);
    }
    if (!isInt(ly.contour_start) || !isInt(ly.contour_end) || ly.contour_start > ly.contour_end || ly.contour_end > C) {
      corrupt(`layer ${k} has a bad contour range ${JSON.stringify([ly.contour_start, ly.contour_end])}`);
    }
  });

  return { header, arrays, layers: header.layers, counts: { ...counts }, byteLength: len };
}

/**
 * Fetch and parse a viewer.bin, streaming it with progress (onProgress(loaded, total); total is 0
 * when the size is unknown, e.g. for compressed responses). Throws an Error with the HTTP status
 * (err.status) and the server's detail on HTTP errors, or a ViewerDataError on corrupt data.
 */
export async function fetchViewerData(url, { headers, onProgress, signal, credentials } = {}) {
  let res;
  try {
    res = await fetch(url, { headers, signal, credentials });
  } catch (e) {
    if (e?.name === "AbortError") throw e;
    throw new Error(`could not load viewer data from ${url}: ${e?.message || e}`);
  }
  if (!res.ok) {
    let detail = "";
    try {
      const text = (await res.text()).slice(0, 400);
      try {
        const j = JSON.parse(text);
        detail = j?.detail ?? j?.message ?? j?.error ?? text;
      } catch {
        detail = text;
      }
      if (typeof detail !== "string") detail = JSON.stringify(detail);
    } catch {
      // ignore: the status is the message
    }
    const err = new Error(`could not load viewer data from ${url}: HTTP ${res.status} ${res.statusText}`.trim() + (detail ? ` (${detail.trim()})` : ""));
    err.status = res.status;
    throw err;
  }
  const encoding = res.headers.get("Content-Encoding");
  const declared = Number(res.headers.get("Content-Length")) || 0;
  const total = encoding && encoding !== "identity" ? 0 : declared;
  if (!res.body) {
    const buf = await res.arrayBuffer();
    onProgress?.(buf.byteLength, total || buf.byteLength);
    return parseViewerData(buf);
  }
  const reader = res.body.getReader();
  let buf = new Uint8Array(total > 0 ? total : 1 << 20);
  let loaded = 0;
  for (;;) {
    let chunk;
    try {
      chunk = await reader.read();
    } catch (e) {
      if (e?.name === "AbortError") throw e;
      throw new Error(`connection lost while loading viewer data from ${url} after ${loaded} bytes: ${e?.message || e}`);
    }
    if (chunk.done) break;
    const value = chunk.value;
    if (loaded + value.byteLength > buf.byteLength) {
      const grown = new Uint8Array(Math.max(buf.byteLength * 2, loaded + value.byteLength));
      grown.set(buf.subarray(0, loaded));
      buf = grown;
    }
    buf.set(value, loaded);
    loaded += value.byteLength;
    onProgress?.(loaded, total);
  }
  if (total > 0 && loaded < total) throw new Error(`viewer data from ${url} is truncated: received ${loaded} of ${total} bytes`);
  return parseViewerData(loaded === buf.byteLength ? buf : buf.subarray(0, loaded));
}

// ---------------------------------------------------------------------------------------------
// Geometry helpers

/** Index pairs (i-1, i) of the path segments, counting-sorted by layer, split print / support /
 *  the other (non-depositing) moves. */
function buildPathIndex(layer, kind, L) {
  const P = layer.length;
  const group = (k) => (k === 0 ? 0 : k === SUPPORT_KIND ? 2 : 1);
  const counts = [0, 1, 2].map(() => new Uint32Array(L + 1));
  for (let i = 1; i < P; i++) counts[group(kind[i])][layer[i] + 1]++;
  for (const c of counts) for (let k = 0; k < L; k++) c[k + 1] += c[k];
  const index = counts.map((c) => new Uint32Array(c[L] * 2));
  const fill = counts.map((c) => c.slice(0, Math.max(L, 1)));
  for (let i = 1; i < P; i++) {
    const g = group(kind[i]);
    const s = fill[g][layer[i]]++ * 2;
    index[g][s] = i - 1;
    index[g][s + 1] = i;
  }
  const [cp, ct, cs] = counts;
  return { print: { index: index[0], ends: cp }, travel: { index: index[1], ends: ct },
           support: { index: index[2], ends: cs }, coarse: coarsePrintIndex(index[0], cp, L) };
}

/** A coarse copy of the print segments for frames during interaction on slow renderers: each
 *  run of consecutive print segments of a layer becomes chords over every `stride` points
 *  (continuous lines, not dashes); null when the plan is small enough to draw in full. */
function coarsePrintIndex(ip, ends, L) {
  const n = ip.length / 2;
  const stride = Math.ceil(n / COARSE_BUDGET);
  if (stride <= 1) return null;
  const out = new Uint32Array(2 * n);                 // at most one chord per segment
  const cends = new Uint32Array(L + 1);
  let m = 0;
  for (let k = 0; k < L; k++) {
    let start = -1, last = -1, count = 0;
    for (let s = ends[k]; s < ends[k + 1]; s++) {
      const a = ip[2 * s], b = ip[2 * s + 1];
      if (a !== last) {                              // a new run
        if (start >= 0 && last !== start) { out[2 * m] = start; out[2 * m + 1] = last; m++; }
        start = a;
        count = 0;
      }
      last = b;
      if (++count === stride) { out[2 * m] = start; out[2 * m + 1] = b; m++; start = b; count = 0; }
    }
    if (start >= 0 && last !== start) { out[2 * m] = start; out[2 * m + 1] = last; m++; }
    cends[k + 1] = m;
  }
  return { index: out.slice(0, 2 * m), ends: cends, stride };
}

/** Closed-loop segment pairs of the contours, sorted by layer, split region (0) / hollow (1). */
function buildContourIndex(offsets, clayer, ckind, L) {
  const C = clayer.length;
  const cr = new Uint32Array(L + 1);
  const ch = new Uint32Array(L + 1);
  for (let c = 0; c < C; c++) {
    const n = offsets[c + 1] - offsets[c];
    const segs = n >= 2 ? n : 0;
    if (ckind[c] === 1) ch[clayer[c] + 1] += segs;
    else cr[clayer[c] + 1] += segs;
  }
  for (let k = 0; k < L; k++) {
    cr[k + 1] += cr[k];
    ch[k + 1] += ch[k];
  }
  const ir = new Uint32Array(cr[L] * 2);
  const ih = new Uint32Array(ch[L] * 2);
  const fr = cr.slice(0, Math.max(L, 1));
  const fh = ch.slice(0, Math.max(L, 1));
  for (let c = 0; c < C; c++) {
    const a = offsets[c];
    const n = offsets[c + 1] - a;
    if (n < 2) continue;
    const hollow = ckind[c] === 1;
    const target = hollow ? ih : ir;
    const cursor = hollow ? fh : fr;
    let s = cursor[clayer[c]] * 2;
    cursor[clayer[c]] += n;
    for (let j = 0; j < n; j++) {
      target[s++] = a + j;
      target[s++] = a + ((j + 1) % n);
    }
  }
  return { region: { index: ir, ends: cr }, hollow: { index: ih, ends: ch } };
}

function rampLut(stops, n) {
  const lut = new Uint8Array(n * 3);
  const m = stops.length - 1;
  for (let i = 0; i < n; i++) {
    const t = (i / (n - 1)) * m;
    const j = Math.min(Math.floor(t), m - 1);
    const f = t - j;
    const a = stops[j];
    const b = stops[j + 1];
    for (let c = 0; c < 3; c++) {
      const sh = 16 - 8 * c;
      lut[i * 3 + c] = Math.round(((a >> sh) & 255) * (1 - f) + ((b >> sh) & 255) * f);
    }
  }
  return lut;
}

const hex = (c) => `#${c.toString(16).padStart(6, "0")}`;

function layerTilts(layers) {
  return layers.map((ly) => {
    if (Number.isFinite(ly.tilt_deg)) return Math.abs(ly.tilt_deg);
    const n = ly.normal;
    if (isVec3(n)) {
      const len = Math.hypot(n[0], n[1], n[2]) || 1;
      return (Math.acos(Math.min(1, Math.max(-1, n[2] / len))) * 180) / Math.PI;
    }
    return 0;
  });
}

function thicknessRange(kind, thick, scale) {
  let lo = Infinity;
  let hi = -Infinity;
  for (let pass = 0; pass < 2 && lo > hi; pass++) {
    for (let i = 0; i < thick.length; i++) {
      if (pass === 0 && kind[i] !== 0) continue;
      const t = thick[i];
      if (t < lo) lo = t;
      if (t > hi) hi = t;
    }
  }
  if (lo > hi) return [0, 0];
  return [lo * scale, hi * scale];
}

/** Per-point sRGB colours (uint8 RGB) of the move ending at each point, for a colour mode. */
function pathColors(data, mode, info) {
  const { path_kind: kind, path_layer: layer, path_thickness: thick } = data.arrays;
  const P = kind.length;
  const out = new Uint8Array(P * 3);
  const nonPrint = [(NON_PRINT_COLOR >> 16) & 255, (NON_PRINT_COLOR >> 8) & 255, NON_PRINT_COLOR & 255];
  const sc = KIND_COLORS[SUPPORT_KIND];
  const supportRgb = [(sc >> 16) & 255, (sc >> 8) & 255, sc & 255];
  if (mode === "kind") {
    const lut = new Uint8Array(256 * 3);
    for (let k = 0; k < 256; k++) {
      const c = k < KIND_COLORS.length ? KIND_COLORS[k] : UNKNOWN_KIND_COLOR;
      lut.set([(c >> 16) & 255, (c >> 8) & 255, c & 255], k * 3);
    }
    for (let i = 0; i < P; i++) {
      const j = kind[i] * 3;
      out[i * 3] = lut[j];
      out[i * 3 + 1] = lut[j + 1];
      out[i * 3 + 2] = lut[j + 2];
    }
  } else if (mode === "segment") {
    const segs = data.header.layers.map((ly) => ly.segment ?? 0);
    for (let i = 0; i < P; i++) {
      const o = i * 3;
      if (kind[i] === 0) {
        const c = SEGMENT_COLORS[segs[layer[i]] % SEGMENT_COLORS.length];
        out[o] = (c >> 16) & 255;
        out[o + 1] = (c >> 8) & 255;
        out[o + 2] = c & 255;
      } else if (kind[i] === SUPPORT_KIND) {
        out.set(supportRgb, o);
      } else {
        out.set(nonPrint, o);
      }
    }
  } else if (mode === "direction") {
    const ramp = rampLut(DIRECTION_RAMP, 256);
    const span = info.maxTilt > 0 ? info.maxTilt : 1;
    const lut = new Uint8Array(info.tilts.length * 3);
    info.tilts.forEach((a, k) => {
      const j = Math.min(255, Math.round((a / span) * 255)) * 3;
      lut.set(ramp.subarray(j, j + 3), k * 3);
    });
    for (let i = 0; i < P; i++) {
      const j = layer[i] * 3;
      const o = i * 3;
      if (kind[i] === 0) {
        out[o] = lut[j];
        out[o + 1] = lut[j + 1];
        out[o + 2] = lut[j + 2];
      } else if (kind[i] === SUPPORT_KIND) {
        out.set(supportRgb, o);
      } else {
        out[o] = nonPrint[0];
        out[o + 1] = nonPrint[1];
        out[o + 2] = nonPrint[2];
      }
    }
  } else {
    const ramp = rampLut(THICKNESS_RAMP, 256);
    const ts = data.header.thickness_scale;
    const lo = info.thickness[0] / ts;
    const span = (info.thickness[1] - info.thickness[0]) / ts;
    const f = span > 0 ? 255 / span : 0;
    for (let i = 0; i < P; i++) {
      const o = i * 3;
      if (kind[i] === 0) {
        const j = Math.min(255, Math.max(0, Math.round((thick[i] - lo) * f))) * 3;
        out[o] = ramp[j];
        out[o + 1] = ramp[j + 1];
        out[o + 2] = ramp[j + 2];
      } else if (kind[i] === SUPPORT_KIND) {
        out.set(supportRgb, o);
      } else {
        out[o] = nonPrint[0];
        out[o + 1] = nonPrint[1];
        out[o + 2] = nonPrint[2];
      }
    }
  }
  return out;
}

const PATH_VS = `precision highp float;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
in vec3 position;
in vec3 color;
flat out vec3 vColor;
void main() {
  vColor = color;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
const PATH_FS = `precision highp float;
uniform float uOpacity;
flat in vec3 vColor;
out vec4 outColor;
void main() { outColor = vec4(vColor, uOpacity); }`;

function pathMaterial(opacity) {
  return new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: { uOpacity: { value: opacity } },
    vertexShader: PATH_VS,
    fragmentShader: PATH_FS,
    transparent: true,
  });
}

// ---------------------------------------------------------------------------------------------
// Viewer

export function createViewer(container, options = {}) {
  if (!(container instanceof HTMLElement)) throw new TypeError("createViewer needs a container element");
  const opts = { background: 0xf4f5f7, maxPixelRatio: 2, antialias: true, preserveDrawingBuffer: false, ...options };

  const renderer = new THREE.WebGLRenderer({ antialias: opts.antialias, preserveDrawingBuffer: opts.preserveDrawingBuffer });
  renderer.setClearColor(opts.background, 1);
  const canvas = renderer.domElement;
  canvas.style.display = "block";
  canvas.style.width = "100%";
  canvas.style.height = "100%";
  container.appendChild(canvas);
  if (!container.hasAttribute("tabindex")) container.tabIndex = 0;
  if (!container.hasAttribute("role")) container.setAttribute("role", "application");
  if (!container.hasAttribute("aria-label")) {
    container.setAttribute("aria-label", "3D plan viewer: arrow keys rotate, shift+arrows pan, + and - zoom, Page Up and Page Down change the layer");
  }

  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 2000);
  camera.up.set(0, 0, 1); // before OrbitControls, which takes its orbit axis from camera.up
  camera.position.set(150, -220, 160);
  scene.add(camera);
  const hemi = new THREE.HemisphereLight(0xffffff, 0x8a94a6, 1.6);
  hemi.position.set(0, 0, 1);
  scene.add(hemi);
  const sun = new THREE.DirectionalLight(0xffffff, 1.4);
  scene.add(sun, sun.target);

  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false;
  controls.addEventListener("change", () => { if (!interacting()) requestRender(); });

  const meshMaterial = new THREE.MeshPhongMaterial({
    color: MESH_COLOR, transparent: true, opacity: 0.22, depthWrite: false, side: THREE.DoubleSide, flatShading: true, shininess: 10,
  });
  const materials = {
    path: pathMaterial(1),
    pathHighlight: pathMaterial(1),
    region: new THREE.LineBasicMaterial({ color: REGION_COLOR, transparent: true }),
    hollow: new THREE.LineBasicMaterial({ color: HOLLOW_COLOR, transparent: true }),
    regionHighlight: new THREE.LineBasicMaterial({ color: REGION_HIGHLIGHT, transparent: true, depthTest: false }),
    hollowHighlight: new THREE.LineBasicMaterial({ color: HOLLOW_HIGHLIGHT, transparent: true, depthTest: false }),
  };

  const state = {
    layer: -1,
    highlight: null,
    colorMode: "direction",
    coarse: false,
    visible: { mesh: true, paths: true, contours: true, hollow: true, travel: false, support: true, arm: false },
    armStep: 0,
  };
  let data = null;
  let plan = null; // built scene objects of the current data
  let grid = null;
  let frameRequest = 0;
  let lastFrameMs = 0;
  let fullFrameMs = 0;
  let frames = 0;
  let disposed = false;
  let refineTimer = 0;
  const syncPixel = new Uint8Array(4);

  /** An interaction frame: on a slow renderer draw the coarse paths until it pauses. Returns
   *  true when it (re)applied the state itself. */
  function interacting() {
    if (!plan || !plan.printCoarse || fullFrameMs < INTERACTIVE_MS) return false;
    clearTimeout(refineTimer);
    refineTimer = setTimeout(() => { state.coarse = false; apply(); }, REFINE_AFTER_MS);
    if (state.coarse) return false;
    state.coarse = true;
    apply();
    return true;
  }

  function requestRender() {
    if (!frameRequest && !disposed) {
      frameRequest = requestAnimationFrame(() => {
        frameRequest = 0;
        render();
      });
    }
  }

  function render() {
    if (disposed) return;
    if (frameRequest) {
      cancelAnimationFrame(frameRequest);
      frameRequest = 0;
    }
    const t0 = performance.now();
    renderer.render(scene, camera);
    if (!state.coarse && plan && plan.printCoarse) {
      // the GPU's share of a full frame shows only when it is waited for: a 1-pixel read does
      // that, so the decision to draw coarse frames during interaction sees the real cost
      const gl = renderer.getContext();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, syncPixel);
    }
    lastFrameMs = performance.now() - t0;
    if (!state.coarse) fullFrameMs = lastFrameMs;
    frames++;
  }

  function resize() {
    if (disposed) return;
    const w = Math.max(1, container.clientWidth);
    const h = Math.max(1, container.clientHeight);
    const dpr = Math.min(window.devicePixelRatio || 1, opts.maxPixelRatio);
    if (renderer.getPixelRatio() !== dpr) renderer.setPixelRatio(dpr);
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render(); // synchronously: a resized canvas is cleared
  }

  const resizeObserver = new ResizeObserver(() => resize());
  resizeObserver.observe(container);
  let dprQuery = null;
  const onDprChange = () => {
    resize();
    watchDpr();
  };
  function watchDpr() {
    dprQuery?.removeEventListener("change", onDprChange);
    dprQuery = window.matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    dprQuery.addEventListener("change", onDprChange);
  }
  watchDpr();

  // -- building --------------------------------------------------------------------------------

  function lineGroup(position, color, built, material, hlMaterial, order) {
    const index = new THREE.BufferAttribute(built.index, 1);
    const make = (mat, ro) => {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", position);
      if (color) g.setAttribute("color", color);
      g.setIndex(index);
      g.boundingSphere = plan.sphere.clone();
      const obj = new THREE.LineSegments(g, mat);
      obj.renderOrder = ro;
      obj.frustumCulled = false;
      plan.group.add(obj);
      return obj;
    };
    return { ends: built.ends, base: make(material, order), overlay: make(hlMaterial, order + 10) };
  }

  function disposePlan() {
    if (!plan) return;
    if (plan.arm) {
      plan.arm.group.traverse((o) => { o.geometry?.dispose(); o.material?.dispose(); });
      scene.remove(plan.arm.group);
    }
    plan.group.traverse((o) => o.geometry?.dispose());
    scene.remove(plan.group);
    plan = null;
  }

  function buildPlan(d) {
    const { header, arrays, counts } = d;
    const q = header.quant;
    const group = new THREE.Group();
    group.position.fromArray(q.origin);
    group.scale.setScalar(q.scale);
    const lo = new THREE.Vector3().fromArray(header.bbox[0]);
    const hi = new THREE.Vector3().fromArray(header.bbox[1]);
    const center = lo.clone().add(hi).multiplyScalar(0.5);
    const radius = Math.max(hi.distanceTo(lo) / 2, 1e-3);
    const sphere = new THREE.Sphere(center.clone().sub(group.position).divideScalar(q.scale), radius / q.scale);
    const L = counts.layers;
    const tilts = layerTilts(d.layers);
    plan = {
      group, sphere, center, radius, lo, hi, L,
      info: { tilts, maxTilt: tilts.reduce((a, b) => Math.max(a, b), 0), thickness: thicknessRange(arrays.path_kind, arrays.path_thickness, header.thickness_scale) },
      colors: new Map(),
      mesh: null,
    };
    if (counts.mesh_vertices > 0 && counts.mesh_triangles > 0) {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.BufferAttribute(arrays.mesh_position, 3));
      g.setIndex(new THREE.BufferAttribute(arrays.mesh_index, 1));
      g.boundingSphere = sphere.clone();
      plan.mesh = new THREE.Mesh(g, meshMaterial);
      plan.mesh.renderOrder = 3;
      group.add(plan.mesh);
    }
    const pathPos = new THREE.BufferAttribute(arrays.path_position, 3);
    const color = colorAttribute(state.colorMode, d);
    const paths = buildPathIndex(arrays.path_layer, arrays.path_kind, L);
    plan.print = lineGroup(pathPos, color, paths.print, materials.path, materials.pathHighlight, 1);
    plan.travel = lineGroup(pathPos, color, paths.travel, materials.path, materials.pathHighlight, 1);
    plan.support = lineGroup(pathPos, color, paths.support, materials.path, materials.pathHighlight, 1);
    plan.printCoarse = paths.coarse ? lineGroup(pathPos, color, paths.coarse, materials.path, materials.pathHighlight, 1) : null;
    if (plan.printCoarse) plan.printCoarse.stride = paths.coarse.stride;
    const contourPos = new THREE.BufferAttribute(arrays.contour_position, 3);
    const contours = buildContourIndex(arrays.contour_offsets, arrays.contour_layer, arrays.contour_kind, L);
    plan.region = lineGroup(contourPos, null, contours.region, materials.region, materials.regionHighlight, 2);
    plan.hollow = lineGroup(contourPos, null, contours.hollow, materials.hollow, materials.hollowHighlight, 2);
    scene.add(group);
    plan.arm = buildArm(d);

    sun.position.set(center.x + radius * 2, center.y - radius * 3, center.z + radius * 4);
    sun.target.position.copy(center);
    buildGrid(lo, hi);
  }

  /** The robot (plate frame, mm, world units): one capsule mesh per link, placed per waypoint by
   *  forward kinematics; the table plane and the obstacle boxes; waypoints indexed by layer. */
  function buildArm(d) {
    const A = d.counts.arm_samples ?? 0;
    if (!A) return null;
    const hdr = d.header.arm;
    const links = hdr.links;
    const K = links.length;
    const group = new THREE.Group();
    group.visible = false;
    const mats = links.map((l) => new THREE.MeshPhongMaterial({ color: l.name.startsWith("tool") ? TOOL_COLOR : ARM_COLOR, shininess: 30 }));
    const meshes = links.map((l, j) => {
      const m = new THREE.Mesh(new THREE.CapsuleGeometry(l.radius, 1, 4, 16), mats[j]);
      m.name = l.name;
      m.userData.length = 1;
      group.add(m);
      return m;
    });
    for (const ob of hdr.obstacles || []) {
      const box = new THREE.Mesh(new THREE.BoxGeometry(...ob.size), new THREE.MeshPhongMaterial({ color: OBSTACLE_COLOR, transparent: true, opacity: 0.35 }));
      const ax = ob.axes.map((r) => new THREE.Vector3().fromArray(r));
      box.matrixAutoUpdate = false;
      box.matrix.makeBasis(ax[0], ax[1], ax[2]).setPosition(...ob.center);
      box.name = ob.name;
      group.add(box);
    }
    // first waypoint of each layer (the waypoints are in layer order)
    const layer = d.arrays.arm_sample_layer;
    const first = new Int32Array(d.counts.layers + 1).fill(-1);
    for (let i = A - 1; i >= 0; i--) first[layer[i]] = i;
    let next = A;
    for (let k = d.counts.layers; k >= 0; k--) { if (first[k] < 0) first[k] = next; else next = first[k]; }
    const arm = { group, meshes, mats, A, K, first, sample: -1, toPlate: new THREE.Matrix4().fromArray(hdr.to_plate).transpose() };
    // frame the robot by its reach over a few waypoints
    const lo = new THREE.Vector3(Infinity, Infinity, Infinity), hi = new THREE.Vector3(-Infinity, -Infinity, -Infinity);
    for (let s = 0; s < 16; s++) {
      for (const c of capsulesAt(arm, Math.floor((s * (A - 1)) / 15), d)) { lo.min(c.a).min(c.b); hi.max(c.a).max(c.b); }
    }
    const rmax = links.reduce((a, l) => Math.max(a, l.radius), 0);
    lo.subScalar(rmax);
    hi.addScalar(rmax);
    const t = hdr.table;
    if (t && Array.isArray(t.point) && Array.isArray(t.normal)) {
      const size = Math.max(hi.x - lo.x, hi.y - lo.y, 400) * 1.6;
      const table = new THREE.Mesh(new THREE.PlaneGeometry(size, size), new THREE.MeshBasicMaterial({ color: TABLE_COLOR, transparent: true, opacity: 0.35, side: THREE.DoubleSide, depthWrite: false }));
      const nrm = new THREE.Vector3().fromArray(t.normal).normalize();
      table.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), nrm);
      table.position.fromArray(t.point).add(new THREE.Vector3((lo.x + hi.x) / 2, (lo.y + hi.y) / 2, 0).projectOnPlane(nrm));
      table.name = "table";
      group.add(table);
    }
    scene.add(group);
    return Object.assign(arm, { lo, hi, center: lo.clone().add(hi).multiplyScalar(0.5), radius: Math.max(hi.distanceTo(lo) / 2, 1) });
  }

  /** The link capsules at waypoint sample i: forward kinematics of its joints (DH, mm), the ends
   *  taken to the plate frame. */
  function capsulesAt(arm, i, d = data) {
    const hdr = d.header.arm;
    const uq = d.arrays.arm_q;
    const { d: D, a: Aa, alpha } = hdr.dh;
    const frames = [new THREE.Matrix4()];
    const T = new THREE.Matrix4();
    const step = new THREE.Matrix4();
    for (let j = 0; j < 6; j++) {
      const q = hdr.q.offset + uq[i * 6 + j] * hdr.q.scale;
      const ct = Math.cos(q), st = Math.sin(q), ca = Math.cos(alpha[j]), sa = Math.sin(alpha[j]);
      step.set(ct, -st * ca, st * sa, Aa[j] * ct,
               st, ct * ca, -ct * sa, Aa[j] * st,
               0, sa, ca, D[j],
               0, 0, 0, 1);
      T.multiply(step);
      frames.push(T.clone());
    }
    return hdr.links.map((l) => ({
      a: new THREE.Vector3().fromArray(l.a).applyMatrix4(frames[l.fa]).applyMatrix4(arm.toPlate),
      b: new THREE.Vector3().fromArray(l.b).applyMatrix4(frames[l.fb]).applyMatrix4(arm.toPlate),
    }));
  }

  function armSample(k) {
    const arm = plan.arm;
    const a = arm.first[k], b = arm.first[k + 1];
    if (a >= arm.A || b <= a) return Math.min(Math.max(a, 0), arm.A - 1);
    const n = b - a;
    return a + (((state.armStep % n) + n) % n);
  }

  const Y = new THREE.Vector3(0, 1, 0);
  function placeArm(i) {
    const arm = plan.arm;
    if (arm.sample === i) return;
    const caps = capsulesAt(arm, i);
    arm.meshes.forEach((m, j) => {
      const { a, b } = caps[j];
      const len = a.distanceTo(b);
      if (Math.abs(len - m.userData.length) > 1e-3) {
        m.geometry.dispose();
        m.geometry = new THREE.CapsuleGeometry(data.header.arm.links[j].radius, Math.max(len, 1e-3), 4, 16);
        m.userData.length = len;
      }
      m.position.copy(a).add(b).multiplyScalar(0.5);
      if (len > 1e-9) m.quaternion.setFromUnitVectors(Y, b.clone().sub(a).divideScalar(len));
    });
    arm.sample = i;
  }

  function colorAttribute(mode, d = data) {
    let attr = plan.colors.get(mode);
    if (!attr) {
      attr = new THREE.BufferAttribute(pathColors(d, mode, plan.info), 3, true);
      plan.colors.set(mode, attr);
    }
    return attr;
  }

  function buildGrid(lo, hi) {
    if (grid) {
      scene.remove(grid);
      grid.geometry.dispose();
      grid.material.dispose();
    }
    const extent = Math.max(hi.x - lo.x, hi.y - lo.y, 1);
    const cell = extent > 400 ? 50 : extent > 80 ? 10 : extent > 16 ? 5 : 1;
    const divisions = Math.min(200, Math.ceil((extent * 1.6) / cell / 2) * 2);
    grid = new THREE.GridHelper(divisions * cell, divisions, 0xb4bbc6, 0xdde1e7);
    grid.rotation.x = Math.PI / 2;
    const cx = Math.round((lo.x + hi.x) / 2 / cell) * cell;
    const cy = Math.round((lo.y + hi.y) / 2 / cell) * cell;
    grid.position.set(cx, cy, Math.min(0, lo.z) - 1e-3 * extent);
    grid.renderOrder = 0;
    scene.add(grid);
  }

  // -- state -> scene --------------------------------------------------------------------------

  function apply() {
    if (!plan) return;
    const k = state.layer;
    const h = state.highlight !== null && state.highlight <= k ? state.highlight : null;
    const vis = state.visible;
    const set = (grp, on) => {
      grp.base.visible = on;
      grp.base.geometry.setDrawRange(0, 2 * grp.ends[k + 1]);
      grp.overlay.visible = on && h !== null;
      if (h !== null) grp.overlay.geometry.setDrawRange(2 * grp.ends[h], 2 * (grp.ends[h + 1] - grp.ends[h]));
    };
    const coarse = state.coarse && !!plan.printCoarse;
    set(plan.print, vis.paths && !coarse);
    if (plan.printCoarse) set(plan.printCoarse, vis.paths && coarse);
    set(plan.travel, vis.paths && vis.travel);
    set(plan.support, vis.paths && vis.support);
    set(plan.region, vis.contours);
    set(plan.hollow, vis.hollow);
    if (plan.mesh) plan.mesh.visible = vis.mesh;
    if (plan.arm) {
      plan.arm.group.visible = vis.arm;
      if (vis.arm) placeArm(armSample(k));
    }
    const dim = h !== null ? DIM_OPACITY : 1;
    materials.path.uniforms.uOpacity.value = dim;
    materials.region.opacity = dim;
    materials.hollow.opacity = dim;
    requestRender();
  }

  function setData(d) {
    if (disposed) throw new Error("viewer is disposed");
    if (d instanceof ArrayBuffer || ArrayBuffer.isView(d)) d = parseViewerData(d);
    if (!d?.header || !d?.arrays) throw new TypeError("setData expects the result of parseViewerData / fetchViewerData");
    disposePlan();
    data = d;
    buildPlan(d);
    state.layer = plan.L - 1;
    state.highlight = null;
    resetCamera();
    apply();
  }

  function layerCount() {
    return plan ? plan.L : 0;
  }

  function setLayer(k) {
    if (!plan) return -1;
    const n = Math.round(Number(k));
    state.layer = Number.isFinite(n) ? Math.min(Math.max(n, 0), plan.L - 1) : plan.L - 1;
    if (!interacting()) apply();
    return state.layer;
  }

  function highlightLayer(k) {
    if (k === null || k === undefined || k < 0 || !plan) state.highlight = null;
    else state.highlight = Math.min(Math.round(Number(k)), plan.L - 1);
    apply();
  }

  function setColorMode(mode) {
    if (!COLOR_MODES.includes(mode)) throw new Error(`unknown colour mode ${JSON.stringify(mode)}; use one of ${COLOR_MODES.join(", ")}`);
    state.colorMode = mode;
    if (!plan) return;
    const attr = colorAttribute(mode);
    for (const grp of [plan.print, plan.travel, plan.support, plan.printCoarse].filter(Boolean)) {
      grp.base.geometry.setAttribute("color", attr);
      grp.overlay.geometry.setAttribute("color", attr);
    }
    requestRender();
  }

  function setVisible(flags = {}) {
    const armBefore = state.visible.arm;
    for (const key of Object.keys(state.visible)) if (key in flags) state.visible[key] = Boolean(flags[key]);
    apply();
    if (plan?.arm && state.visible.arm !== armBefore) resetCamera(); // frame the robot, or the part again
  }

  /** Which of the current layer's sampled waypoints the robot is shown at (wraps around). */
  function setArmStep(i) {
    state.armStep = Math.round(Number(i)) || 0;
    apply();
    return armInfo();
  }

  /** The robot as drawn: sample, layer, program waypoint and each link's capsule (plate frame, mm). */
  function armInfo() {
    if (!plan?.arm) return { available: false, visible: false };
    const arm = plan.arm;
    const i = armSample(state.layer);
    if (state.visible.arm) placeArm(i);
    const caps = capsulesAt(arm, i);
    return {
      available: true, visible: state.visible.arm, samples: arm.A, sample: i,
      layer: data.arrays.arm_sample_layer[i], waypoint: data.arrays.arm_sample_waypoint[i],
      layerSamples: Math.max(0, arm.first[state.layer + 1] - arm.first[state.layer]),
      links: data.header.arm.links.map((l, j) => ({ name: l.name, radius: l.radius, a: caps[j].a.toArray(), b: caps[j].b.toArray() })),
      obstacles: (data.header.arm.obstacles || []).map((o) => o.name),
    };
  }

  function resetCamera() {
    const withArm = plan?.arm && state.visible.arm;
    const center = plan ? (withArm ? plan.arm.center : plan.center) : new THREE.Vector3(0, 0, 0);
    const radius = plan ? (withArm ? plan.arm.radius : plan.radius) : 100;
    const fov = THREE.MathUtils.degToRad(camera.fov);
    const fit = Math.min(fov, 2 * Math.atan(Math.tan(fov / 2) * camera.aspect));
    const dist = (radius / Math.sin(fit / 2)) * 1.05;
    const dir = new THREE.Vector3(0.85, -1.3, 0.95).normalize();
    camera.position.copy(center).addScaledVector(dir, dist);
    camera.near = dist / 200;
    camera.far = dist * 20;
    camera.updateProjectionMatrix();
    controls.target.copy(center);
    controls.minDistance = radius * 0.02;
    controls.maxDistance = dist * 8;
    controls.update(); // emits "change" -> render
    requestRender();
  }

  // -- keyboard --------------------------------------------------------------------------------

  function orbit(dTheta, dPhi) {
    const off = camera.position.clone().sub(controls.target);
    const r = off.length();
    const theta = Math.atan2(off.y, off.x) + dTheta;
    const phi = Math.min(Math.PI - 1e-3, Math.max(1e-3, Math.acos(Math.min(1, Math.max(-1, off.z / r))) + dPhi));
    off.set(r * Math.sin(phi) * Math.cos(theta), r * Math.sin(phi) * Math.sin(theta), r * Math.cos(phi));
    camera.position.copy(controls.target).add(off);
    controls.update();
  }

  function zoom(factor) {
    const off = camera.position.clone().sub(controls.target);
    const r = Math.min(controls.maxDistance, Math.max(controls.minDistance, off.length() * factor));
    camera.position.copy(controls.target).add(off.setLength(r));
    controls.update();
  }

  function pan(dx, dy) {
    const dist = camera.position.distanceTo(controls.target);
    const right = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 0);
    const up = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 1);
    const move = right.multiplyScalar(dx * dist * 0.05).addScaledVector(up, dy * dist * 0.05);
    camera.position.add(move);
    controls.target.add(move);
    controls.update();
  }

  function stepLayer(k) {
    if (!plan) return;
    const next = Math.min(Math.max(k, 0), plan.L - 1);
    if (next === state.layer) return;
    const follow = state.highlight !== null;
    setLayer(next);
    if (follow) highlightLayer(next);
    container.dispatchEvent(new CustomEvent("layerchange", { detail: { layer: next, layers: plan.L, source: "keyboard" }, bubbles: true }));
  }

  const STEP = THREE.MathUtils.degToRad(7.5);
  function onKeyDown(e) {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    switch (e.key) {
      case "ArrowLeft": e.shiftKey ? pan(-1, 0) : orbit(-STEP, 0); break;
      case "ArrowRight": e.shiftKey ? pan(1, 0) : orbit(STEP, 0); break;
      case "ArrowUp": e.shiftKey ? pan(0, 1) : orbit(0, -STEP); break;
      case "ArrowDown": e.shiftKey ? pan(0, -1) : orbit(0, STEP); break;
      case "+": case "=": zoom(1 / 1.2); break;
      case "-": case "_": zoom(1.2); break;
      case "PageUp": stepLayer(state.layer + 1); break;
      case "PageDown": stepLayer(state.layer - 1); break;
      case "Home": stepLayer(0); break;
      case "End": stepLayer(layerCount() - 1); break;
      default: return;
    }
    e.preventDefault();
  }
  const onPointerDown = () => container.focus({ preventScroll: true });
  container.addEventListener("keydown", onKeyDown);
  canvas.addEventListener("pointerdown", onPointerDown);

  // -- introspection ---------------------------------------------------------------------------

  /** Number of segments (spec §2b) of the plan shown: 1 for a plan printed in one piece. */
  function segmentCount() {
    return data ? Math.max(0, ...data.header.layers.map((ly) => ly.segment ?? 0)) + 1 : 0;
  }

  function stats() {
    // counts at full detail (what the layer range covers), whether or not a coarse frame is up
    const drawn = (grp, on = grp.base.visible) => (on ? grp.base.geometry.drawRange.count / 2 : 0);
    const printOn = plan && (plan.print.base.visible || (plan.printCoarse && plan.printCoarse.base.visible));
    const paths = plan ? drawn(plan.print, printOn) + drawn(plan.travel) + drawn(plan.support) : 0;
    const contours = plan ? drawn(plan.region) + drawn(plan.hollow) : 0;
    return {
      points: data ? data.counts.path_points : 0,
      segmentsDrawn: paths + contours,
      pathSegmentsDrawn: paths,
      contourSegmentsDrawn: contours,
      layersShown: plan ? state.layer + 1 : 0,
      layers: layerCount(),
      lastFrameMs,
      fullFrameMs,
      coarse: !!(plan && state.coarse && plan.printCoarse),
      coarseStride: plan && plan.printCoarse ? plan.printCoarse.stride : 1,
      supportSegments: plan ? plan.support.ends[plan.support.ends.length - 1] : 0,
      frames,
    };
  }

  function legend() {
    if (state.colorMode === "kind") {
      return { mode: "kind", entries: KIND_NAMES.map((name, kind) => ({ kind, name, color: hex(KIND_COLORS[kind]) })) };
    }
    if (state.colorMode === "segment") {
      const n = Math.max(1, segmentCount());
      return { mode: "segment", entries: Array.from({ length: n }, (_, s) => ({ segment: s, name: `segment ${s}`,
        color: hex(SEGMENT_COLORS[s % SEGMENT_COLORS.length]) })), nonPrint: hex(NON_PRINT_COLOR) };
    }
    const info = plan?.info;
    if (state.colorMode === "direction") {
      return { mode: "direction", units: "deg", min: 0, max: info ? info.maxTilt : 0, stops: DIRECTION_RAMP.map(hex), nonPrint: hex(NON_PRINT_COLOR) };
    }
    return { mode: "thickness", units: "mm", min: info ? info.thickness[0] : 0, max: info ? info.thickness[1] : 0, stops: THICKNESS_RAMP.map(hex), nonPrint: hex(NON_PRINT_COLOR) };
  }

  function getState() {
    return { layer: state.layer, highlight: state.highlight, colorMode: state.colorMode, visible: { ...state.visible }, layers: layerCount() };
  }

  function dispose() {
    if (disposed) return;
    disposed = true;
    clearTimeout(refineTimer);
    if (frameRequest) cancelAnimationFrame(frameRequest);
    resizeObserver.disconnect();
    dprQuery?.removeEventListener("change", onDprChange);
    container.removeEventListener("keydown", onKeyDown);
    canvas.removeEventListener("pointerdown", onPointerDown);
    controls.dispose();
    disposePlan();
    if (grid) {
      grid.geometry.dispose();
      grid.material.dispose();
    }
    meshMaterial.dispose();
    Object.values(materials).forEach((m) => m.dispose());
    renderer.dispose();
    renderer.forceContextLoss();
    canvas.remove();
    data = null;
  }

  resize();
  return {
    renderer, scene, camera, controls, container,
    get data() { return data; },
    setData, setLayer, setColorMode, setVisible, setArmStep, armInfo, highlightLayer, resetCamera, resize, render, stats, legend, getState, dispose,
    segmentCount,
  };
}
