// The hollowprint web UI: sign-in, upload, job list, job page with the 3D viewer, machines.
// One page, hash routes (#/jobs, #/new, #/jobs/<id>, #/machines). The API key lives in
// sessionStorage and goes out as "Authorization: Bearer" only; Server-Sent Events are read
// with fetch() for that reason (EventSource cannot send headers).

const KEY = "hollowprint.key";
const FINAL = new Set(["succeeded", "failed", "cancelled", "done", "aborted"]);
const ACTIVE = new Set(["queued", "running"]);
// what an operator may also cancel: a released job, a print (the robot stops), a stopped print
const PRINT_CANCELLABLE = new Set(["released", "printing", "interrupted", "aborted"]);
const OPERATOR = new Set(["operator", "admin"]);
const main = document.getElementById("main");
let session = null;          // {key, role, name, key_id}
let pageAbort = null;        // aborts the current page's streams and requests
let viewerModule = null;

// ------------------------------------------------------------------ helpers
function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === null || v === undefined || v === false) continue;
    if (k === "class") el.className = v;
    else if (k === "text") el.textContent = v;
    else if (k.startsWith("on")) el.addEventListener(k.slice(2), v);
    else if (v === true) el.setAttribute(k, "");
    else el.setAttribute(k, v);
  }
  for (const c of children.flat()) {
    if (c === null || c === undefined || c === false) continue;
    el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return el;
}

function toast(msg, kind = "info") {
  const t = document.getElementById("toast");
  t.textContent = msg;
  t.className = `show ${kind}`;
  clearTimeout(toast.timer);
  toast.timer = setTimeout(() => { t.className = ""; }, 5000);
}

function fmt(n, digits = 1) {
  if (n === null || n === undefined || Number.isNaN(n)) return "–";
  return Number(n).toLocaleString(undefined, { maximumFractionDigits: digits });
}

function fmtTime(s) {
  if (s === null || s === undefined) return "–";
  const m = Math.floor(s / 60), hh = Math.floor(m / 60);
  return hh ? `${hh} h ${m % 60} min` : m ? `${m} min ${Math.round(s % 60)} s` : `${Math.round(s)} s`;
}

function fmtDate(iso) {
  return iso ? new Date(iso).toLocaleString() : "–";
}

function fmtBytes(b) {
  if (b < 1024) return `${b} B`;
  if (b < 1024 ** 2) return `${(b / 1024).toFixed(1)} KiB`;
  return `${(b / 1024 ** 2).toFixed(1)} MiB`;
}

class ApiError extends Error {
  constructor(status, body) {
    const e = (body && body.error) || {};
    super(e.message || `HTTP ${status}`);
    this.status = status;
    this.code = e.code || `http_${status}`;
    this.details = e.details || {};
  }
}

function authHeaders(extra = {}) {
  const hd = { ...extra };
  if (session && session.key) hd.Authorization = `Bearer ${session.key}`;
  return hd;
}

async function api(path, { method = "GET", json, body, headers, signal } = {}) {
  const init = { method, headers: authHeaders(headers), signal };
  if (json !== undefined) {
    init.body = JSON.stringify(json);
    init.headers["Content-Type"] = "application/json";
  } else if (body !== undefined) {
    init.body = body;
  }
  const r = await fetch(path, init);
  const text = await r.text();
  let data = null;
  try { data = text ? JSON.parse(text) : null; } catch { data = null; }
  if (r.status === 401 && session && path !== "/v1/whoami") { signOut("Your key was refused; sign in again."); }
  if (!r.ok) throw new ApiError(r.status, data);
  return data;
}

// Server-Sent Events over fetch (headers allowed); reconnects until the signal aborts.
async function sse(path, onEvent, signal) {
  let delay = 1000;
  while (!signal.aborted) {
    try {
      const r = await fetch(path, { headers: authHeaders({ Accept: "text/event-stream" }), signal });
      if (!r.ok) throw new ApiError(r.status, await r.json().catch(() => null));
      delay = 1000;
      const reader = r.body.pipeThrough(new TextDecoderStream()).getReader();
      let buf = "";
      for (;;) {
        const { value, done } = await reader.read();
        if (done) break;
        buf += value;
        let i;
        while ((i = buf.indexOf("\n\n")) >= 0) {
          const block = buf.slice(0, i);
          buf = buf.slice(i + 2);
          let event = "message", data = "";
          for (const line of block.split("\n")) {
            if (line.startsWith("event:")) event = line.slice(6).trim();
            else if (line.startsWith("data:")) data += line.slice(5).trim();
          }
          if (data) {
            let parsed = null;
            try { parsed = JSON.parse(data); } catch { continue; }
            if (onEvent(event, parsed) === false) return;
          }
        }
      }
    } catch (e) {
      if (signal.aborted) return;
      if (e instanceof ApiError && e.status >= 400 && e.status < 500) return;
    }
    await new Promise((res) => setTimeout(res, delay));
    delay = Math.min(delay * 2, 15000);
  }
}

async function download(art) {
  const r = await fetch(art.url, { headers: authHeaders() });
  if (!r.ok) { toast(`Download failed: HTTP ${r.status}`, "error"); return; }
  const blob = await r.blob();
  const a = h("a", { href: URL.createObjectURL(blob), download: art.filename });
  document.body.append(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}

function stateBadge(state) {
  return h("span", { class: `badge s-${state}`, "data-state": state }, state);
}

function progressBar(fraction, label) {
  const pct = Math.round((fraction || 0) * 100);
  const bar = h("div", { class: "bar" });
  bar.style.width = `${pct}%`;             // CSSOM, allowed by the page's CSP (style attributes are not)
  return h("div", { class: "progress", role: "progressbar", "aria-valuemin": "0", "aria-valuemax": "100",
                    "aria-valuenow": String(pct), "aria-label": label || "progress" },
           bar, h("span", { class: "pct" }, `${pct} %`));
}

// ------------------------------------------------------------------ session
async function signIn(key) {
  const prev = session;
  session = { key };
  try {
    const me = await api("/v1/whoami");
    session = { key, ...me };
    if (key) sessionStorage.setItem(KEY, key);
    return session;
  } catch (e) {
    session = prev;
    throw e;
  }
}

function signOut(msg) {
  sessionStorage.removeItem(KEY);
  session = null;
  if (pageAbort) pageAbort.abort();
  location.hash = "#/signin";
  if (msg) toast(msg, "error");
  render();
}

function signInPage() {
  const err = h("p", { class: "error", role: "alert", id: "signin-error" });
  const input = h("input", { id: "apikey", type: "password", autocomplete: "off", required: true,
                             "aria-describedby": "signin-error", spellcheck: "false" });
  const form = h("form", { class: "card narrow", id: "signin", onsubmit: async (ev) => {
    ev.preventDefault();
    err.textContent = "";
    try {
      await signIn(input.value.trim());
      location.hash = "#/jobs";
    } catch (e) {
      err.textContent = e.status === 401 ? `Key refused: ${e.message}` : `Sign-in failed: ${e.message}`;
    }
  } },
  h("h1", {}, "Sign in"),
  h("label", { for: "apikey" }, "API key"), input,
  h("p", { class: "hint" }, "Your key is kept in this browser tab only (session storage)."),
  err, h("button", { type: "submit" }, "Sign in"));
  main.replaceChildren(form);
  input.focus();
}

// ------------------------------------------------------------------ new job (upload)
let paramSchema = null;

function fieldMeta(name, prop, defs) {
  let p = prop;
  if (p.anyOf) p = { ...p, ...(p.anyOf.find((x) => x.type && x.type !== "null") || {}) };
  if (p.$ref) p = { ...p, ...defs[p.$ref.split("/").pop()] };
  const desc = prop.description || p.description || "";
  const unit = (desc.match(/\b(mm\/s|mm|degrees|s)\b/) || [])[1] || "";
  return { name, type: p.type, enum: p.enum, min: p.minimum, max: p.maximum, xmin: p.exclusiveMinimum,
           xmax: p.exclusiveMaximum, def: prop.default, desc, unit, nullable: !!prop.anyOf,
           title: prop.title || name, items: p.items };
}

function validateField(meta, raw) {
  if (raw === "" || raw === undefined) return { ok: true, value: undefined };
  if (meta.type === "number" || meta.type === "integer") {
    const v = Number(raw);
    if (!Number.isFinite(v)) return { ok: false, msg: "enter a number" };
    if (meta.type === "integer" && !Number.isInteger(v)) return { ok: false, msg: "enter a whole number" };
    if (meta.min !== undefined && v < meta.min) return { ok: false, msg: `must be ≥ ${meta.min}` };
    if (meta.max !== undefined && v > meta.max) return { ok: false, msg: `must be ≤ ${meta.max}` };
    if (meta.xmin !== undefined && v <= meta.xmin) return { ok: false, msg: `must be > ${meta.xmin}` };
    if (meta.xmax !== undefined && v >= meta.xmax) return { ok: false, msg: `must be < ${meta.xmax}` };
    return { ok: true, value: v };
  }
  if (meta.type === "boolean") return { ok: true, value: raw === true || raw === "true" };
  if (meta.type === "array") {
    const parts = String(raw).split(/[,\s]+/).filter(Boolean).map(Number);
    if (parts.some((x) => !Number.isFinite(x))) return { ok: false, msg: "numbers separated by commas" };
    return { ok: true, value: parts };
  }
  return { ok: true, value: raw };
}

function paramInput(meta) {
  const id = `p-${meta.name}`;
  const msg = h("span", { class: "field-error", id: `${id}-err`, "aria-live": "polite" });
  let input;
  if (meta.enum) {
    input = h("select", { id, name: meta.name }, meta.enum.map((v) => h("option", { value: v, selected: v === meta.def }, v)));
  } else if (meta.type === "boolean") {
    input = h("select", { id, name: meta.name }, h("option", { value: "true", selected: meta.def === true }, "yes"),
              h("option", { value: "false", selected: meta.def === false }, "no"));
  } else {
    const num = meta.type === "number" || meta.type === "integer";
    input = h("input", { id, name: meta.name, type: num ? "number" : "text", inputmode: num ? "decimal" : null,
                         step: num ? (meta.type === "integer" ? "1" : "any") : null,
                         min: meta.min ?? meta.xmin ?? null, max: meta.max ?? meta.xmax ?? null,
                         placeholder: meta.def === null || meta.def === undefined ? "auto" :
                           (Array.isArray(meta.def) ? meta.def.join(", ") : String(meta.def)),
                         "aria-describedby": `${id}-help ${id}-err` });
  }
  const check = () => {
    const res = validateField(meta, input.value);
    msg.textContent = res.ok ? "" : res.msg;
    input.setAttribute("aria-invalid", res.ok ? "false" : "true");
    return res;
  };
  input.addEventListener("input", check);
  input.addEventListener("change", check);
  const label = h("label", { for: id }, meta.name.replaceAll("_", " "), meta.unit ? h("span", { class: "unit" }, ` (${meta.unit})`) : null);
  const help = h("span", { class: "help", id: `${id}-help` }, meta.desc);
  const wrap = h("div", { class: "field", "data-field": meta.name }, label, input, help, msg);
  return { meta, input, wrap, check, setError: (m) => { msg.textContent = m; input.setAttribute("aria-invalid", "true"); } };
}

async function newJobPage(signal) {
  if (!paramSchema) paramSchema = await api("/v1/params", { signal });
  const { schema, spec_fields: specFields } = paramSchema;
  const defs = schema.$defs || {};
  const fields = Object.entries(schema.properties).map(([n, p]) => paramInput(fieldMeta(n, p, defs)));
  const byName = Object.fromEntries(fields.map((f) => [f.meta.name, f]));
  const specSet = new Set(specFields);
  let file = null;
  const fileInput = h("input", { id: "mesh", type: "file", accept: ".stl,.obj,.ply,.off,.3mf", class: "visually-hidden" });
  const fileLabel = h("span", { id: "file-name" }, "No file chosen");
  const drop = h("div", { class: "drop", id: "drop", tabindex: "0", role: "button",
                          "aria-label": "Choose a mesh file, or drop one here", "aria-describedby": "file-name" },
                 h("strong", {}, "Drop a mesh here"), " or ", h("span", { class: "link" }, "choose a file"),
                 h("div", { class: "hint" }, "STL, OBJ, PLY, OFF or 3MF"), fileLabel);
  const setFile = (f) => {
    file = f;
    fileLabel.textContent = f ? `${f.name} (${fmtBytes(f.size)})` : "No file chosen";
    drop.classList.toggle("has-file", !!f);
  };
  drop.addEventListener("click", () => fileInput.click());
  drop.addEventListener("keydown", (ev) => { if (ev.key === "Enter" || ev.key === " ") { ev.preventDefault(); fileInput.click(); } });
  drop.addEventListener("dragover", (ev) => { ev.preventDefault(); drop.classList.add("over"); });
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", (ev) => {
    ev.preventDefault();
    drop.classList.remove("over");
    if (ev.dataTransfer.files.length) setFile(ev.dataTransfer.files[0]);
  });
  fileInput.addEventListener("change", () => setFile(fileInput.files[0] || null));
  const nameInput = h("input", { id: "job-name", type: "text", maxlength: "200", placeholder: "the file name" });
  const formError = h("div", { class: "error", role: "alert", id: "form-error" });
  const bar = h("div", { id: "upload-progress" });
  const submit = h("button", { type: "submit", id: "submit" }, "Plan it");
  const form = h("form", { class: "card", id: "new-job", novalidate: true, onsubmit: async (ev) => {
    ev.preventDefault();
    formError.replaceChildren();
    if (!file) { formError.textContent = "Choose a mesh file first."; drop.focus(); return; }
    const params = {};
    let bad = null;
    for (const f of fields) {
      const res = f.check();
      if (!res.ok) { bad = bad || f; continue; }
      if (res.value !== undefined && JSON.stringify(res.value) !== JSON.stringify(f.meta.def)) params[f.meta.name] = res.value;
    }
    if (bad) { formError.textContent = "Fix the highlighted parameters."; bad.input.focus(); return; }
    const fd = new FormData();
    fd.append("file", file, file.name);
    fd.append("params", JSON.stringify(params));
    if (nameInput.value.trim()) fd.append("name", nameInput.value.trim());
    submit.disabled = true;
    try {
      const job = await uploadWithProgress(fd, (f) => bar.replaceChildren(progressBar(f, "upload")));
      toast(`Job ${job.id} queued`);
      location.hash = `#/jobs/${job.id}`;
    } catch (e) {
      showServerError(e, formError, byName);
    } finally {
      submit.disabled = false;
      bar.replaceChildren();
    }
  } },
  h("h1", {}, "New job"),
  drop, fileInput,
  h("div", { class: "field" }, h("label", { for: "job-name" }, "Job name"), nameInput),
  h("fieldset", {}, h("legend", {}, "Parameters (spec §3a)"),
    h("div", { class: "grid" }, specFields.filter((n) => byName[n]).map((n) => byName[n].wrap))),
  h("details", {}, h("summary", {}, "Intake and search settings"),
    h("div", { class: "grid" }, fields.filter((f) => !specSet.has(f.meta.name)).map((f) => f.wrap))),
  formError, bar, submit);
  main.replaceChildren(form);
}

function showServerError(e, box, byName) {
  box.replaceChildren(h("strong", {}, e.status ? `Rejected (${e.status}): ` : "Failed: "), e.message);
  const errs = (e.details && (e.details.errors || e.details.fields)) || [];
  for (const fe of Array.isArray(errs) ? errs : []) {
    const loc = Array.isArray(fe.loc) ? fe.loc[fe.loc.length - 1] : fe.field;
    if (byName && byName[loc]) byName[loc].setError(fe.msg || fe.message || "invalid");
    box.append(h("div", { class: "detail" }, `${loc ?? ""}: ${fe.msg || fe.message || ""}`));
  }
  if (e.code) box.append(h("div", { class: "code" }, `code: ${e.code}`));
}

function uploadWithProgress(fd, onProgress) {
  return new Promise((resolve, reject) => {
    const x = new XMLHttpRequest();
    x.open("POST", "/v1/jobs");
    for (const [k, v] of Object.entries(authHeaders())) x.setRequestHeader(k, v);
    x.upload.onprogress = (ev) => { if (ev.lengthComputable) onProgress(ev.loaded / ev.total); };
    x.onload = () => {
      let data = null;
      try { data = JSON.parse(x.responseText); } catch { data = null; }
      if (x.status >= 200 && x.status < 300) resolve(data); else reject(new ApiError(x.status, data));
    };
    x.onerror = () => reject(new Error("network error while uploading"));
    x.send(fd);
  });
}

// A Cancel button. Stopping a robot mid-print takes a second click within 5 s (the first
// one arms it and says so), so a stray tap on a tablet does not end a print.
function cancelButton(j, attrs, done) {
  const b = h("button", { type: "button", ...attrs }, "Cancel");
  const send = async () => {
    try { await api(`/v1/jobs/${j.id}/cancel`, { method: "POST" }); toast(done); } catch (e) { toast(e.message, "error"); }
  };
  b.addEventListener("click", async () => {
    if (j.state !== "printing" || b.dataset.armed === "1") return send();
    b.dataset.armed = "1";
    b.textContent = "Stop the print? Click again";
    setTimeout(() => { b.dataset.armed = ""; b.textContent = "Cancel"; }, 5000);
  });
  return b;
}

// ------------------------------------------------------------------ job list
async function jobsPage(signal) {
  const params = new URLSearchParams(location.hash.split("?")[1] || "");
  const stateSel = h("select", { id: "filter-state", "aria-label": "Filter by state" },
    h("option", { value: "" }, "all states"),
    ["queued", "running", "succeeded", "failed", "cancelled", "released", "printing", "done", "aborted", "interrupted"]
      .map((s) => h("option", { value: s, selected: params.get("state") === s }, s)));
  const search = h("input", { id: "filter-name", type: "search", placeholder: "name contains…", "aria-label": "Filter by name",
                              value: params.get("q") || "" });
  const tbody = h("tbody", { id: "jobs-body" });
  const more = h("button", { type: "button", id: "more", hidden: true }, "Load more");
  const table = h("table", { class: "jobs", "aria-label": "Jobs" },
    h("thead", {}, h("tr", {}, ["Name", "State", "Progress", "Created", "Layers", "Saved", ""].map((c) => h("th", { scope: "col" }, c)))),
    tbody);
  main.replaceChildren(h("section", { class: "card" },
    h("div", { class: "row" }, h("h1", {}, "Jobs"), h("a", { href: "#/new", class: "button" }, "New job")),
    h("div", { class: "filters" }, stateSel, search), table, more));
  const rows = new Map();
  const matches = (j) => (!stateSel.value || j.state === stateSel.value) &&
    (!search.value || j.name.toLowerCase().includes(search.value.toLowerCase()));
  const rowOf = (j) => {
    const cancel = ACTIVE.has(j.state) || (OPERATOR.has(session.role) && PRINT_CANCELLABLE.has(j.state))
      ? cancelButton(j, { class: "small", "aria-label": `Cancel ${j.name}` }, `Cancel requested for ${j.name}`) : null;
    const s = j.summary || {};
    return h("tr", { "data-job": j.id, "data-state": j.state },
      h("td", {}, h("a", { href: `#/jobs/${j.id}` }, j.name)),
      h("td", {}, stateBadge(j.state)),
      h("td", {}, progressBar(j.progress, `progress of ${j.name}`)),
      h("td", {}, fmtDate(j.created_at)),
      h("td", {}, s.layers ?? "–"),
      h("td", {}, s.material_saved !== undefined && s.material_saved !== null ? `${fmt(100 * s.material_saved)} %` : "–"),
      h("td", {}, cancel));
  };
  const upsert = (j, top = false) => {
    const old = rows.get(j.id);
    if (old && old.version > j.version) return;
    const tr = rowOf(j);
    tr.hidden = !matches(j);
    if (old) old.tr.replaceWith(tr); else if (top) tbody.prepend(tr); else tbody.append(tr);
    rows.set(j.id, { tr, version: j.version, job: j });
  };
  let cursor = null;
  const load = async () => {
    const q = new URLSearchParams({ limit: "50" });
    if (stateSel.value) q.set("state", stateSel.value);
    if (cursor) q.set("cursor", cursor);
    const page = await api(`/v1/jobs?${q}`, { signal });
    page.data.forEach((j) => upsert(j));
    cursor = page.next_cursor;
    more.hidden = !cursor;
    if (!rows.size) tbody.replaceChildren(h("tr", { class: "empty" }, h("td", { colspan: "7" }, "No jobs yet.")));
  };
  const refilter = () => {
    const q = new URLSearchParams();
    if (stateSel.value) q.set("state", stateSel.value);
    if (search.value) q.set("q", search.value);
    history.replaceState(null, "", `#/jobs${q.toString() ? "?" + q : ""}`);
    for (const r of rows.values()) r.tr.hidden = !matches(r.job);
  };
  stateSel.addEventListener("change", async () => { refilter(); rows.clear(); tbody.replaceChildren(); cursor = null; await load(); });
  search.addEventListener("input", refilter);
  more.addEventListener("click", load);
  await load();
  sse("/v1/events", (ev, j) => {
    if (ev === "job") {
      tbody.querySelector("tr.empty")?.remove();
      upsert(j, true);
    }
  }, signal);
}

// ------------------------------------------------------------------ job page
async function jobPage(id, signal) {
  let job = await api(`/v1/jobs/${encodeURIComponent(id)}`, { signal });
  const isOp = OPERATOR.has(session.role);
  const head = h("div", { class: "job-head" });
  const figures = h("dl", { class: "figures", id: "figures" });
  const stages = h("ol", { class: "stages", id: "stages" });
  const errorBox = h("div", { class: "error", role: "alert", id: "job-error" });
  const arts = h("tbody", { id: "artefacts" });
  const actions = h("section", { class: "card", id: "operator-actions", hidden: !isOp, "aria-label": "Operator actions" });
  const viewerBox = h("section", { class: "card viewer-card", "aria-label": "3D view" });
  main.replaceChildren(
    h("div", { class: "job-page" },
      h("section", { class: "card" }, head, errorBox, stages),
      viewerBox,
      h("section", { class: "card" }, h("h2", {}, "Figures"), figures),
      h("section", { class: "card" }, h("h2", {}, "Artefacts"),
        h("table", { class: "arts", "aria-label": "Artefacts" },
          h("thead", {}, h("tr", {}, ["Name", "File", "Size", ""].map((c) => h("th", { scope: "col" }, c)))), arts)),
      actions));
  let viewerLoaded = false;
  const paint = async (j) => {
    // (replaceChildren is the DOM's: unlike h() it would write a null child as the text "null")
    head.replaceChildren(...[h("h1", {}, j.name), stateBadge(j.state), progressBar(j.progress, "plan progress"),
      h("div", { class: "meta" }, `job ${j.id} · created ${fmtDate(j.created_at)}`,
        j.stage && !FINAL.has(j.state) ? ` · ${j.stage}` : "", j.machine_id ? ` · machine ${j.machine_id}` : "",
        j.layers_done ? ` · ${j.layers_done} layers printed` : ""),
      ACTIVE.has(j.state) || (isOp && PRINT_CANCELLABLE.has(j.state))
        ? cancelButton(j, { id: "cancel" }, "Cancel requested") : null].filter(Boolean));
    errorBox.replaceChildren();
    if (j.error) errorBox.append(h("strong", {}, `${j.error.code}: `), j.error.message);
    if (j.print_detail && j.print_detail.reason && ["aborted", "interrupted"].includes(j.state)) {
      errorBox.append(h("div", {}, `Print stopped at layer ${j.print_detail.layer ?? j.layers_done}: ${j.print_detail.reason}`));
    }
    stages.replaceChildren(...Object.entries(j.stages || {}).map(([name, st]) =>
      h("li", { class: st.fraction >= 1 ? "done" : "" }, h("span", { class: "stage-name" }, name), " ",
        `${Math.round(st.fraction * 100)} %`, st.seconds ? ` · ${fmt(st.seconds, 2)} s` : "")));
    const s = j.summary || {};
    const fig = [["Layers", s.layers], ["Material saved", s.material_saved != null ? `${fmt(100 * s.material_saved)} %` : null],
      ["Estimated print time", s.estimated_print_s != null ? fmtTime(s.estimated_print_s) : null],
      ["Filament", s.filament_length_mm != null ? `${fmt(s.filament_length_mm / 1000, 2)} m · ${fmt(s.filament_mass_g)} g` : null],
      ["Largest tilt", s.tilt_max_deg != null ? `${fmt(s.tilt_max_deg)}°` : null],
      ["Solid / printed volume", s.volume_solid != null ? `${fmt(s.volume_solid / 1000)} / ${fmt(s.volume_printed / 1000)} cm³` : null]];
    figures.replaceChildren(...fig.flatMap(([k, v]) => [h("dt", {}, k), h("dd", { "data-figure": k }, v ?? "–")]));
    if (s.warnings && s.warnings.length) figures.append(h("dt", {}, "Warnings"), h("dd", {}, s.warnings.join("; ")));
    if (isOp) paintActions(j);
  };
  const paintArtefacts = (list) => {
    arts.replaceChildren(...list.map((a) => h("tr", { "data-artefact": a.name },
      h("td", {}, a.name), h("td", {}, a.filename), h("td", {}, fmtBytes(a.size)),
      h("td", {}, h("button", { type: "button", class: "small", "aria-label": `Download ${a.filename}`,
                                onclick: () => download(a) }, "Download")))));
    if (!list.length) arts.append(h("tr", {}, h("td", { colspan: "4" }, "None yet.")));
  };
  const paintActions = async (j) => {
    const out = [h("h2", {}, "Operator actions")];
    if (j.state === "succeeded") {
      const machines = await api("/v1/machines", { signal }).catch(() => []);
      const sel = h("select", { id: "release-machine", "aria-label": "Machine" },
        machines.map((m) => h("option", { value: `machine:${m.id}` }, `${m.id} (${m.state})`)),
        [...new Set(machines.map((m) => m.pool).filter(Boolean))].map((p) => h("option", { value: `pool:${p}` }, `pool ${p}`)));
      out.push(h("form", { class: "inline", onsubmit: async (ev) => {
        ev.preventDefault();
        const [kind, name] = sel.value.split(/:(.*)/s);
        try { await api(`/v1/jobs/${j.id}/release`, { method: "POST", json: { [kind]: name } }); toast(`Released to ${name}`); refresh(); }
        catch (e) { toast(e.message, "error"); }
      } }, h("label", { for: "release-machine" }, "Release to "), sel,
        h("button", { type: "submit", id: "release", disabled: !machines.length }, "Release")));
      if (!machines.length) out.push(h("p", { class: "hint" }, "No machine has registered yet."));
    }
    if (["interrupted", "aborted"].includes(j.state)) {
      const unsure = (j.print_detail || {}).uncertain_layer;
      const from = h("input", { id: "resume-from", type: "number", min: "0", step: "1",
                                placeholder: Number.isInteger(unsure) ? "" : String(j.layers_done) });
      if (Number.isInteger(unsure)) {
        out.push(h("p", { class: "hint", id: "uncertain-layer" },
          `The robot stopped during the last motion of layer ${unsure}: it may be complete. Look at the part, then ` +
          `resume from layer ${unsure} to print it again or from ${unsure + 1} to skip it.`));
      }
      out.push(h("form", { class: "inline", onsubmit: async (ev) => {
        ev.preventDefault();
        const body = from.value === "" ? {} : { from_layer: Number(from.value) };
        try { await api(`/v1/jobs/${j.id}/resume`, { method: "POST", json: body }); toast("Resumed"); refresh(); }
        catch (e) { toast(e.message, "error"); }
      } }, h("label", { for: "resume-from" }, "Resume from layer "), from, h("button", { type: "submit", id: "resume" }, "Resume")));
    }
    if (j.state === "printing") {
      for (const cmd of ["pause", "resume"]) {
        out.push(h("button", { type: "button", id: `cmd-${cmd}`, onclick: async () => {
          try { await api(`/v1/jobs/${j.id}/command`, { method: "POST", json: { command: cmd } }); toast(`${cmd} sent`); }
          catch (e) { toast(e.message, "error"); }
        } }, cmd === "pause" ? "Pause" : "Continue"));
      }
    }
    if (out.length === 1) out.push(h("p", { class: "hint" }, "Nothing to do in this state."));
    actions.replaceChildren(...out);
  };
  const refresh = async () => {
    job = await api(`/v1/jobs/${encodeURIComponent(id)}`, { signal });
    await paint(job);
    paintArtefacts(job.artefacts || []);
    const v = (job.artefacts || []).find((a) => a.name === "viewer");
    if (v && !viewerLoaded) { viewerLoaded = true; loadViewer(viewerBox, v, signal); }
    else if (!v && !viewerLoaded) viewerBox.replaceChildren(h("h2", {}, "3D view"), h("p", { class: "hint", id: "viewer-wait" },
      FINAL.has(job.state) ? "No viewer data for this job." : "The view appears when the plan is ready."));
  };
  await refresh();
  if (!FINAL.has(job.state)) {
    sse(`/v1/jobs/${encodeURIComponent(id)}/events`, (ev, j) => {
      job = { ...job, ...j };
      paint(job);
      if (ev === "end" || j.state === "succeeded") { refresh(); }
    }, signal);
  }
}

async function loadViewer(box, art, signal) {
  const status = h("p", { class: "hint", id: "viewer-status", "aria-live": "polite" }, "Loading the 3D view…");
  const canvasBox = h("div", { class: "viewer", id: "viewer", tabindex: "0",
                               "aria-label": "3D view: drag to rotate, arrow keys rotate, + and - zoom, Page Up/Down change the layer" });
  box.replaceChildren(h("h2", {}, "3D view"), status, canvasBox);
  try {
    viewerModule = viewerModule || await import("/ui/static/viewer.js");
    const t0 = performance.now();
    const data = await viewerModule.fetchViewerData(art.url, { headers: authHeaders(), signal,
      onProgress: (loaded, total) => { status.textContent = total ? `Loading the 3D view… ${Math.round(100 * loaded / total)} %` : `Loading… ${fmtBytes(loaded)}`; } });
    const v = viewerModule.createViewer(canvasBox, { background: 0xf4f5f7 });
    v.setData(data);
    const layers = data.layers || data.header.layers;
    const L = layers.length;
    const slider = h("input", { type: "range", id: "layer-slider", min: "0", max: String(Math.max(0, L - 1)), step: "1",
                                value: String(Math.max(0, L - 1)), "aria-label": "Layer" });
    const label = h("output", { id: "layer-label", for: "layer-slider" });
    const showLayer = (k) => {
      v.setLayer(k);
      v.highlightLayer(k);
      const ly = layers[k] || {};
      label.textContent = `Layer ${k + 1} of ${L}` + (ly.tilt_deg !== undefined ? ` · tilt ${fmt(ly.tilt_deg)}°` : "") +
        (ly.thickness ? ` · ${fmt(ly.thickness[0], 2)}–${fmt(ly.thickness[1], 2)} mm` : "") +
        (v.segmentCount() > 1 ? ` · segment ${ly.segment ?? 0}` : "");
    };
    slider.addEventListener("input", () => showLayer(Number(slider.value)));
    canvasBox.addEventListener("layerchange", (ev) => { slider.value = String(ev.detail.layer ?? ev.detail); showLayer(Number(slider.value)); });
    const mode = h("select", { id: "color-mode", "aria-label": "Colour by" },
      h("option", { value: "direction" }, "colour: build direction"), h("option", { value: "thickness" }, "colour: thickness"),
      h("option", { value: "kind" }, "colour: move kind"),
      ...(v.segmentCount() > 1 ? [h("option", { value: "segment" }, "colour: segment")] : []));
    mode.addEventListener("change", () => v.setColorMode(mode.value));
    const hasArm = v.armInfo().available;
    const hasSupport = v.stats().supportSegments > 0;
    const vis = { mesh: true, paths: true, contours: true, hollow: true, travel: false,
                  ...(hasSupport ? { support: true } : {}), ...(hasArm ? { arm: false } : {}) };
    const armLabel = h("output", { id: "arm-label" });
    const armStep = h("input", { type: "range", id: "robot-step", min: "0", max: "0", step: "1", value: "0",
                                 "aria-label": "Robot at waypoint of the layer", hidden: true });
    const showArm = () => {
      const a = v.armInfo();
      armStep.hidden = !a.visible;
      armStep.max = String(Math.max(0, (a.layerSamples || 1) - 1));
      armLabel.textContent = a.visible ? `robot at waypoint ${a.waypoint} (layer ${a.layer + 1})` : "";
    };
    armStep.addEventListener("input", () => { v.setArmStep(Number(armStep.value)); showArm(); });
    const toggles = Object.keys(vis).map((k) => {
      const cb = h("input", { type: "checkbox", id: `show-${k}`, checked: vis[k] });
      cb.addEventListener("change", () => { vis[k] = cb.checked; v.setVisible({ ...vis }); showArm(); });
      return h("label", { class: "check", for: `show-${k}` }, cb, ` ${k === "arm" ? "robot" : k}`);
    });
    v.setVisible({ ...vis });
    showLayer(L - 1);
    // play the robot along the layers: every sampled waypoint of a layer, then the next layer
    let playing = 0;
    const play = h("button", { type: "button", class: "small", id: "play-robot", hidden: !hasArm }, "▶ Play robot");
    const stopPlay = () => { clearInterval(playing); playing = 0; play.textContent = "▶ Play robot"; };
    play.addEventListener("click", () => {
      if (playing) { stopPlay(); return; }
      if (!vis.arm) { vis.arm = true; document.getElementById("show-arm").checked = true; v.setVisible({ ...vis }); }
      let k = Number(slider.value) >= L - 1 ? 0 : Number(slider.value), step = 0;
      play.textContent = "❚❚ Pause";
      playing = setInterval(() => {
        slider.value = String(k);
        showLayer(k);
        const a = v.setArmStep(step);
        armStep.value = String(step);
        showArm();
        step += Math.max(1, Math.floor(a.layerSamples / 6));      // about six poses a layer
        if (step >= Math.max(1, a.layerSamples)) { step = 0; k += 1; }
        if (k >= L) stopPlay();
      }, 120);
    });
    slider.addEventListener("input", () => { v.setArmStep(0); armStep.value = "0"; showArm(); });
    signal.addEventListener("abort", stopPlay);
    const controls = h("div", { class: "viewer-controls" },
      h("div", { class: "slider" }, h("label", { for: "layer-slider" }, "Layer"), slider, label),
      mode, ...toggles, play, armStep, armLabel, h("button", { type: "button", class: "small", onclick: () => v.resetCamera() }, "Reset view"));
    box.append(controls);
    status.textContent = `${fmt(data.header.counts.path_points, 0)} path points, ${L} layers · loaded in ${fmt((performance.now() - t0) / 1000, 2)} s`;
    status.dataset.ready = "1";
    window.hollowprintViewer = v;              // for tests and the curious
    signal.addEventListener("abort", () => v.dispose());
  } catch (e) {
    if (signal.aborted) return;
    status.textContent = `The 3D view could not be loaded: ${e.message}`;
    status.className = "error";
  }
}

// ------------------------------------------------------------------ machines
async function machinesPage(signal) {
  const tbody = h("tbody", { id: "machines-body" });
  main.replaceChildren(h("section", { class: "card" }, h("h1", {}, "Machines"),
    h("table", { class: "machines", "aria-label": "Machines" },
      h("thead", {}, h("tr", {}, ["Machine", "Pool", "State", "Job", "Layer", "Plate", "Last seen"].map((c) => h("th", { scope: "col" }, c)))),
      tbody),
    h("p", { class: "hint" }, "A machine takes a new job only once its plate is confirmed clear of the last part."),
    h("div", { class: "error", role: "alert", id: "machines-error" })));
  const isOp = OPERATOR.has(session.role);
  // the plate: clear, or the job whose part may still be on it (operators confirm it removed)
  const plate = (m) => {
    if (!m.plate_job_id) return "clear";
    const link = h("a", { href: `#/jobs/${m.plate_job_id}` }, m.plate_job_id);
    if (!isOp || (m.job_id === m.plate_job_id && m.state === "printing")) return h("span", {}, "part of ", link);
    return h("span", {}, "part of ", link, " ", h("button", { type: "button", class: "small", "data-plate": m.id,
      "aria-label": `Confirm the plate of ${m.id} clear`, onclick: async (ev) => {
        ev.target.disabled = true;
        const box = document.getElementById("machines-error");
        try {
          await api(`/v1/machines/${encodeURIComponent(m.id)}/plate-cleared`, { method: "POST" });
          box.textContent = "";
        } catch (e) {
          box.textContent = e.message;
        }
        await load().catch(() => {});
      } }, "Plate cleared"));
  };
  const load = async () => {
    const list = await api("/v1/machines", { signal });
    tbody.replaceChildren(...list.map((m) => h("tr", { "data-machine": m.id },
      h("td", {}, m.id), h("td", {}, m.pool ?? "–"), h("td", {}, stateBadge(m.state)),
      h("td", {}, m.job_id ? h("a", { href: `#/jobs/${m.job_id}` }, m.job_id) : "–"),
      h("td", {}, m.layer ?? "–"), h("td", { class: "plate" }, plate(m)), h("td", {}, fmtDate(m.last_seen)))));
    if (!list.length) tbody.append(h("tr", {}, h("td", { colspan: "7" }, "No machine has registered yet.")));
  };
  await load();
  const timer = setInterval(() => load().catch(() => {}), 3000);
  signal.addEventListener("abort", () => clearInterval(timer));
}

// ------------------------------------------------------------------ router
async function render() {
  if (pageAbort) pageAbort.abort();
  pageAbort = new AbortController();
  const signal = pageAbort.signal;
  const route = (location.hash || "#/jobs").slice(1).split("?")[0];
  const signedIn = !!session;
  document.getElementById("nav").hidden = !signedIn;
  document.getElementById("signout").hidden = !signedIn || !session.key;
  document.getElementById("who").textContent = signedIn ? `${session.name || session.key_id} · ${session.role}` : "";
  document.body.dataset.role = signedIn ? session.role : "";
  for (const a of document.querySelectorAll("[data-nav]")) {
    a.toggleAttribute("aria-current", route.startsWith(`/${a.dataset.nav}`));
  }
  if (!signedIn) { signInPage(); return; }
  try {
    if (route === "/new") await newJobPage(signal);
    else if (route === "/machines") await machinesPage(signal);
    else if (route.startsWith("/jobs/")) await jobPage(decodeURIComponent(route.slice(6)), signal);
    else await jobsPage(signal);
    main.focus({ preventScroll: true });
  } catch (e) {
    if (signal.aborted) return;
    main.replaceChildren(h("section", { class: "card" }, h("h1", {}, "Something went wrong"),
      h("p", { class: "error", role: "alert" }, e.message)));
  }
}

async function start() {
  document.getElementById("signout").addEventListener("click", () => signOut());
  window.addEventListener("hashchange", render);
  const stored = sessionStorage.getItem(KEY);
  const config = await fetch("/ui/config.json").then((r) => r.json()).catch(() => ({ auth: true }));
  try {
    if (stored) await signIn(stored);
    else if (!config.auth) await signIn("");   // a service without auth (loopback only) needs no key
  } catch {
    session = null;
    if (stored) sessionStorage.removeItem(KEY);
  }
  render();
}

start();
