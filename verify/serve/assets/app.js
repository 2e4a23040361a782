// dynlift serve: the page. Controls for every scenario key (from GET /api/keys), and after each
// change the server's design, verify and simulate for that scenario, drawn as the walk-through,
// the checks, the lift animation and the charts. Plain modern JavaScript, no build step; it runs
// under the server's Content-Security-Policy "default-src 'self'" (no inline code, no eval, no
// inline style attributes, nothing from outside the server).
(function () {
  "use strict";

  const DEBOUNCE_MS = 100;      // coalesce a slider drag into one request per ~100 ms
  const RETRY_503_MS = 400;     // the server sheds load with 503: try again after this
  const MAX_503_RETRIES = 8;
  const COPN_PHIS = [95, 105, 115, 125, 135, 145, 155, 165, 175];  // deg, the CoPn sweep, with φ* added

  const PRESETS = [
    { name: "The paper's default", mode: "paper", set: {} },
    { name: "The exact design", mode: "exact", set: {} },
    { name: "Eq. (6) as printed", mode: "printed", set: {} },
    { name: "A 6 kg box", mode: "paper", set: { "object.mass": 6 } },
    { name: "A slippery floor (mu_foot = 0.1)", mode: "paper", set: { "robot.mu_foot": 0.1 } },
    { name: "A box too far away to lift", mode: "paper", set: { "object.grasp": [0.55, 0.495] } },
  ];

  const $ = (id) => document.getElementById(id);
  const page = {           // state, and what the browser test reads
    keys: [], byKey: {}, mode: "paper", set: {},
    generation: 0,         // bumps each time the main views are redrawn
    lastRedrawMs: null,    // change (input event) to redrawn main views
    changeAt: null,
    anim: null, charts: {}, exercises: [], copnKey: null,
    idle() { return !running && !timer && !dirty; },  // the shown scenario is the last one asked
    quiet() { return page.idle() && !slowTimer && !slowAbort; },  // and every slow view is drawn too
  };
  window.dynliftPage = page;

  // ------------------------------------------------------------------------------------------
  // Numbers and the URL

  // The number policy (docs/README.md#numbers): a physical quantity at 4 significant digits, a
  // residual as a bound ("< 1e-12"), a length below the models' resolution as 0.
  const LENGTH_RESOLUTION_M = 1e-6;  // 1 µm: below the contact models' and the integrators' resolution
  function fmt(v, digits) {
    if (typeof v !== "number" || !Number.isFinite(v)) return String(v);
    return Number(v.toPrecision(digits || 4)).toString();
  }
  function fmtBound(r) {  // a residual: the smallest power of ten above it
    if (typeof r !== "number" || !Number.isFinite(r)) return String(r);
    const a = Math.abs(r);
    if (a < 1e-12) return "< 1e-12";
    return "< 1e" + Math.ceil(Math.log10(a * (1 + 1e-12)));
  }
  function fmtLengthMm(metres) {  // a length in mm, 0 below the resolution
    if (typeof metres !== "number" || !Number.isFinite(metres)) return String(metres);
    return Math.abs(metres) < LENGTH_RESOLUTION_M ? "0" : fmt(1e3 * metres, 3);
  }
  function sameValue(a, b) { return JSON.stringify(a) === JSON.stringify(b); }

  function encodeHash() {
    const p = new URLSearchParams();
    if (page.mode !== "paper") p.set("mode", page.mode);
    for (const [k, v] of Object.entries(page.set)) p.set(k, Array.isArray(v) ? v.join(",") : String(v));
    return p.toString();
  }
  function decodeHash() {
    const p = new URLSearchParams(location.hash.replace(/^#/, ""));
    const out = { mode: "paper", set: {} };
    for (const [k, v] of p) {
      if (k === "mode") { if (["paper", "printed", "exact"].includes(v)) out.mode = v; continue; }
      const key = page.byKey[k];
      if (!key) continue;
      const nums = v.split(",").map(Number);
      if (nums.length !== key.count || !nums.every(Number.isFinite)) continue;
      out.set[k] = key.count === 1 ? nums[0] : nums;
    }
    return out;
  }

  // ------------------------------------------------------------------------------------------
  // The controls: one per scenario key, grouped by table, each with its unit and range

  function sliderWindow(k, d) {
    // The slider spans the valid range near the default; the number box takes the whole range.
    const lo = k.min === null ? -Infinity : k.min, hi = k.max === null ? Infinity : k.max;
    const span = Math.max(Math.abs(d), 0.1);
    let a = Math.max(lo, d - span), b = Math.min(hi, d + span);
    if (k.min_open && a === lo) a = lo + (b - lo) * 1e-3;
    if (k.max_open && b === hi) b = hi - (hi - a) * 1e-3;
    return [a, b];
  }

  function rangeText(k) {
    const end = (v) => (v === null ? "∞" : fmt(v));
    return (k.min_open ? "(" : "[") + (k.min === null ? "−∞" : end(k.min)) + ", " + end(k.max) + (k.max_open ? ")" : "]") +
      (k.unit ? " " + k.unit : "");
  }

  function currentValue(key) {
    return key in page.set ? page.set[key] : page.byKey[key].default;
  }

  function buildControls() {
    const root = $("controls");
    root.textContent = "";
    const groups = new Map();
    for (const k of page.keys) {
      const table = k.key.split(".")[0];
      if (!groups.has(table)) groups.set(table, []);
      groups.get(table).push(k);
    }
    for (const [table, keys] of groups) {
      const det = document.createElement("details");
      det.open = ["object", "impact", "preliminary", "robot"].includes(table);
      const sum = document.createElement("summary");
      sum.textContent = "[" + table + "]";
      det.appendChild(sum);
      for (const k of keys) det.appendChild(buildControl(k));
      root.appendChild(det);
    }
  }

  function buildControl(k) {
    const box = document.createElement("div");
    box.className = "control";
    box.dataset.key = k.key;
    const name = document.createElement("span");
    name.className = "name";
    name.textContent = k.key.split(".").slice(1).join(".");
    name.title = k.rule;
    const range = document.createElement("span");
    range.className = "range";
    range.textContent = rangeText(k) + (k.optional ? ", optional" : "");
    box.append(name, range);
    const parts = k.count === 2 ? ["x", "z"] : [""];
    k.inputs = parts.map((label, i) => {
      const d = k.count === 2 ? k.default[i] : k.default;
      const [a, b] = sliderWindow(k, d);
      const row = document.createElement("div");
      row.className = "inputs";
      const slider = document.createElement("input");
      slider.type = "range";
      slider.min = String(a);
      slider.max = String(b);
      slider.step = String((b - a) / 400 || 0.001);
      slider.setAttribute("aria-label", k.key + (label ? " " + label : ""));
      slider.dataset.key = k.key;
      const num = document.createElement("input");
      num.type = "number";
      num.step = "any";
      if (k.min !== null) num.min = String(k.min);
      if (k.max !== null) num.max = String(k.max);
      num.dataset.key = k.key;
      const onInput = (src) => {
        // An empty box reads as Number("") = 0 and a typed "1e" as NaN (the browser then
        // reports value ""): both are refused beside the field, and nothing is sent.
        const text = src.value.trim();
        const v = Number(text);
        if (text === "" || !Number.isFinite(v) || (src === num && num.validity && num.validity.badInput)) {
          fieldError(k, (label ? label + ": " : "") + "enter a number (nothing was sent)");
          return;
        }
        fieldError(k, "");
        (src === slider ? num : slider).value = String(v);
        setKeyPart(k, i, v);
      };
      slider.addEventListener("input", () => onInput(slider));
      num.addEventListener("change", () => onInput(num));
      const unit = document.createElement("span");
      unit.className = "unit";
      unit.textContent = (label ? label + " " : "") + (k.unit || "");
      row.append(slider, num, unit);
      box.appendChild(row);
      return { slider, num };
    });
    const err = document.createElement("div");
    err.className = "field-error";
    err.setAttribute("role", "alert");
    box.appendChild(err);
    k.errorBox = err;
    return box;
  }

  // The message beside a control ("" clears it).
  function fieldError(k, text) {
    if (!k || !k.errorBox) return;
    k.errorBox.textContent = text;
    k.errorBox.closest(".control").classList.toggle("invalid", text !== "");
  }
  // After a drawn scenario: the server's rejections are over, but a box still empty keeps its error.
  function clearFieldErrors() {
    for (const k of page.keys) {
      if (!k.inputs.some((inp) => inp.num.value.trim() === "" || (inp.num.validity && inp.num.validity.badInput))) fieldError(k, "");
    }
  }

  function showValues() {
    for (const k of page.keys) {
      const v = currentValue(k.key);
      k.inputs.forEach((inp, i) => {
        const x = k.count === 2 ? v[i] : v;
        inp.slider.value = String(x);
        inp.num.value = String(x);
      });
      const box = k.inputs[0].slider.closest(".control");
      box.classList.toggle("changed", k.key in page.set);
    }
    $("mode").value = page.mode;
  }

  function setKeyPart(k, i, v) {
    let value;
    if (k.count === 2) {
      value = currentValue(k.key).slice();
      value[i] = v;
    } else {
      value = v;
    }
    if (sameValue(value, k.default)) delete page.set[k.key];
    else page.set[k.key] = value;
    k.inputs[0].slider.closest(".control").classList.toggle("changed", k.key in page.set);
    changed();
  }

  function setLiftAngle(phi) {
    const k = page.byKey["impact.lift_angle_deg"];
    const v = Math.round(phi * 2) / 2;
    k.inputs[0].slider.value = String(v);
    k.inputs[0].num.value = String(v);
    setKeyPart(k, 0, v);
  }

  // ------------------------------------------------------------------------------------------
  // Requests. The server has a few workers and finishes a request even when the page stops
  // waiting for it, so the page keeps it busy with one scenario at a time: a change is
  // debounced, then design + verify + simulate run together and are drawn; the walk-through
  // text follows; forward dynamics and the CoPn sweep (the slow ones) start only once the
  // scenario has stayed put for QUIET_MS, and a newer change cancels them (their replies are
  // dropped). A stale reply is never drawn over a newer one. 400: the line is shown and the last
  // good view stays; 503: retried after a pause.

  const TEXT_QUIET_MS = 200;  // the walk-through text (~0.3 s on the server) once the scenario rests
  const QUIET_MS = 700;       // forward dynamics (~1-2 s) and the CoPn sweep after a longer rest
  let timer = null, lastFire = 0, running = false, dirty = false, slowTimer = null, slowAbort = null;

  function changed() {
    page.changeAt = performance.now();
    history.replaceState(null, "", "#" + encodeHash());
    $("share").href = location.href;
    dirty = true;
    cancelSlow();
    // At once when idle (one change redraws fast); a drag is coalesced to one run per ~100 ms.
    clearTimeout(timer);
    timer = null;
    if (!running && performance.now() - lastFire > DEBOUNCE_MS) pump();
    else timer = setTimeout(() => { timer = null; pump(); }, DEBOUNCE_MS);
  }

  function status(text, cls) {
    const s = $("status");
    s.textContent = text;
    s.className = "status" + (cls ? " " + cls : "");
  }

  class HttpError extends Error {
    constructor(code, message) { super(message); this.code = code; }
  }

  async function post(route, body, signal) {
    for (let attempt = 0; ; ++attempt) {
      const r = await fetch("/api/" + route, {
        method: "POST", body: JSON.stringify(body), signal,
        headers: { "Content-Type": "application/json" },
      });
      if (r.status === 503 && attempt < MAX_503_RETRIES) {
        status("The server is busy (503): trying again…", "shed");
        await new Promise((res) => setTimeout(res, RETRY_503_MS * (attempt + 1)));
        if (signal && signal.aborted) throw new DOMException("aborted", "AbortError");
        continue;
      }
      let j = null;
      try { j = await r.json(); } catch (e) {
        if (e.name === "AbortError") throw e;  // a newer change cancelled this request mid-body
        j = null;
      }
      if (!r.ok) throw new HttpError(r.status, (j && j.error) || "HTTP " + r.status + " from /api/" + route);
      if (j === null) throw new HttpError(r.status, "/api/" + route + " sent no JSON");
      return j;
    }
  }

  function body(extra) { return Object.assign({ mode: page.mode, set: page.set }, extra || {}); }

  async function pump() {
    if (running) return;
    running = true;
    document.body.classList.add("computing");
    try {
      while (dirty) {
        dirty = false;
        lastFire = performance.now();
        const changeAt = page.changeAt, b = JSON.parse(JSON.stringify(body()));
        status("computing…", "busy");
        try {
          const [design, verify, simulate] = await Promise.all([
            post("design", b), post("verify", b), post("simulate", b)]);
          renderMain(design, verify, simulate);
          page.generation += 1;
          if (changeAt !== null) page.lastRedrawMs = performance.now() - changeAt;
          document.body.dataset.generation = String(page.generation);
          page.shown = b;
          clearFieldErrors();
          status("");
        } catch (e) {
          // A rejected scenario (4xx) keeps the last good view, and the controls and the URL
          // go back to it too, so that what is shown is what the controls say; the status line
          // and the field the server names say why.
          status(e.message, "error");
          if (e.code >= 400 && e.code < 500 && !dirty) revertToShown(b, e.message);
          continue;
        }
      }
    } finally {
      running = false;
      document.body.classList.remove("computing");
    }
    if (page.shown) slowTimer = setTimeout(runSlow, TEXT_QUIET_MS);
  }

  function revertToShown(rejected, message) {
    const good = page.shown || { mode: "paper", set: {} };
    for (const key of Object.keys(rejected.set)) {
      if (!sameValue(rejected.set[key], good.set[key]) && message.includes(key)) {
        fieldError(page.byKey[key], "rejected: " + message.replace(/^dynlift: error: /, ""));
      }
    }
    page.mode = good.mode;
    page.set = JSON.parse(JSON.stringify(good.set));
    showValues();
    history.replaceState(null, "", "#" + encodeHash());
    $("share").href = location.href;
    page.reverted = (page.reverted || 0) + 1;
    // Nothing good yet (a link with a rejected value): show the base scenario, once.
    if (!page.shown && (rejected.mode !== "paper" || Object.keys(rejected.set).length)) dirty = true;
  }

  function cancelSlow() {
    clearTimeout(slowTimer);
    slowTimer = null;
    if (slowAbort) slowAbort.abort();
    slowAbort = null;
  }

  async function runSlow() {
    slowTimer = null;
    const ctl = new AbortController();
    slowAbort = ctl;
    const b = page.shown;
    try {
      renderText(await post("text", b, ctl.signal));
      await new Promise((res) => setTimeout(res, QUIET_MS - TEXT_QUIET_MS));
      if (!ctl.signal.aborted) await refreshForward(b, ctl.signal);
      if (!ctl.signal.aborted) await refreshCopn(b, ctl.signal);
    } catch (e) {
      if (e.name !== "AbortError") status(e.message, "error");
    } finally {
      if (slowAbort === ctl) slowAbort = null;
    }
  }

  // ------------------------------------------------------------------------------------------
  // The views

  function values() {
    const v = {};
    for (const k of page.keys) v[k.key] = currentValue(k.key);
    return v;
  }

  function renderMain(design, verify, sim) {
    const lb = $("L_B");
    lb.textContent = fmt(design.L_B);
    lb.dataset.value = String(design.L_B);
    $("L_B_pre").textContent = fmt(verify.pinned_impact.L_B_pre);
    $("phi").textContent = fmt(design.lift_angle_deg, 5);
    $("t_f").textContent = fmt(design.finish_time, 5);
    const verdict = sim.summary.verdict || {};
    $("lift-verdict").textContent = (verdict.class || sim.summary.outcome) + (verdict.success ? " ✓" : "");
    $("lift-verdict").dataset.value = verdict.class || "";
    showHeadline(sim);
    const t = [performance.now()];
    renderChecks(verify.checks);
    const data = { values: values(), samples: sim.samples };
    if (!page.anim) page.anim = new window.DynliftLift.LiftAnimation($("animation"), data);
    else page.anim.setData(data);
    t.push(performance.now());
    page.design = design;
    page.verify = verify;
    page.sim = sim;
    drawPhase(design, sim);
    t.push(performance.now());
    drawZmp(design, sim);
    t.push(performance.now());
    drawForces(sim);
    t.push(performance.now());
    drawCopn(design);
    t.push(performance.now());
    page.renderMs = { animation: t[1] - t[0], phase: t[2] - t[1], zmp: t[3] - t[2], forces: t[4] - t[3], copn: t[5] - t[4] };
    $("forward-section").classList.add("stale");
  }

  // The headline: the reply's verdict sentence when it has one ({class, sentence, shortfalls},
  // at the top level or in its summary), else the articulated lift's class.
  function showHeadline(reply) {
    const v = (reply && (reply.verdict || (reply.summary && reply.summary.verdict))) || {};
    const h = $("headline");
    if (typeof v.sentence === "string" && v.sentence !== "") {
      h.textContent = v.sentence;
      h.dataset.source = "verdict";
    } else {
      const cls = v.class || (reply && reply.summary && reply.summary.outcome) || "?";
      h.textContent = "The whole lift (articulated model, mode " + page.mode + "): " + cls + ".";
      h.dataset.source = "class";
    }
    h.dataset.verdict = v.class || "";
  }

  function renderChecks(checks) {
    const root = $("checks");
    root.textContent = "";
    for (const c of checks) {
      const row = document.createElement("div");
      row.className = "badge-row";
      const badge = document.createElement("span");
      const approx = c.kind === "approximation";
      badge.className = "badge " + (!c.pass ? "fail" : approx ? "approx" : "pass");
      badge.textContent = !c.pass ? "FAIL" : approx ? "approx." : "pass";
      badge.title = c.kind;
      const what = document.createElement("span");
      what.textContent = (c.equation ? c.equation + " " : "") + c.quantity;
      const res = document.createElement("span");
      res.className = "residual";
      // An identity's residual is a bound; an approximation's size is a quantity (3 digits).
      res.textContent = approx ? "size " + fmt(c.residual, 3) : "residual " + fmtBound(c.residual) +
        " (tolerance " + fmt(c.tolerance, 2) + ")";
      row.append(badge, what, res);
      root.appendChild(row);
    }
  }

  function renderText(t) {
    // One source: the report's own formatters wrote this HTML on the server.
    if (typeof t.walkthrough === "string") $("walkthrough").innerHTML = t.walkthrough;
    if (typeof t.verdict === "string") $("verdict").innerHTML = t.verdict;
    if (typeof t.glossary === "string" && !page.glossaryShown) { $("glossary").innerHTML = t.glossary; page.glossaryShown = true; }
    if (Array.isArray(t.exercises)) {
      const ids = (list) => list.map((e) => e.id).join(" ");
      if (ids(t.exercises) !== ids(page.exercises)) buildExercises(t.exercises);
      else t.exercises.forEach((ex) => setQuestion(document.querySelector('.exercise[data-id="' + ex.id + '"] .question'), ex));
      page.exercises = t.exercises;
    }
  }

  // ------------------------------------------------------------------------------------------
  // Charts (Chart.js, embedded by the server)

  function chart(id, config) {
    if (page.charts[id]) return page.charts[id];
    config.options = Object.assign({
      animation: false, responsive: true, maintainAspectRatio: false, parsing: false, normalized: true,
      elements: { point: { radius: 0 }, line: { borderWidth: 2 } },
      plugins: { legend: { labels: { boxWidth: 14 } } },
    }, config.options || {});
    page.charts[id] = new window.Chart($(id), config);
    return page.charts[id];
  }

  function series(label, points, colour, extra) {
    return Object.assign({ label, data: points, borderColor: colour, backgroundColor: colour, showLine: true }, extra || {});
  }
  function column(sim, name) { return sim.samples.columns.indexOf(name); }
  const CHART_POINTS = 400;  // a chart draws at most this many samples per curve (evenly thinned)
  function xy(sim, xName, yName, filter) {
    const ix = column(sim, xName), iy = column(sim, yName), out = [];
    const rows = filter ? sim.samples.rows.filter(filter) : sim.samples.rows;
    const step = Math.max(1, Math.ceil(rows.length / CHART_POINTS));
    for (let i = 0; i < rows.length; i += step) out.push({ x: rows[i][ix], y: rows[i][iy] });
    if (rows.length && (rows.length - 1) % step) out.push({ x: rows[rows.length - 1][ix], y: rows[rows.length - 1][iy] });
    return out;
  }
  function hline(y, x0, x1) { return [{ x: x0, y }, { x: x1, y }]; }

  const DEG = 180 / Math.PI;
  // The phase portrait after the impact, in deg and deg/s as in the report: the motion's own
  // (θ_A, θ̇_A) from the simulate samples (the rigid upper body about B), eq. (1)'s separatrix
  // and the level set of the motion's energy, both drawn only over the angles the motion
  // spans (from upright, or from where it turns back, to past its start): no mirrored branch.
  function drawPhase(design, sim) {
    const ith = column(sim, "theta_A"), ird = column(sim, "theta_A_rate");
    const rows = ith < 0 ? [] : sim.samples.rows.filter((r) => r[ith] !== null && Number.isFinite(r[ith]));
    const traj = [];
    const step = Math.max(1, Math.ceil(rows.length / CHART_POINTS));
    for (let i = 0; i < rows.length; i += step) traj.push({ x: DEG * rows[i][ith], y: DEG * rows[i][ird] });
    if (rows.length && (rows.length - 1) % step) {
      const r = rows[rows.length - 1];
      traj.push({ x: DEG * r[ith], y: DEG * r[ird] });
    }
    const sets = [];
    if (rows.length) {
      // The pendulum of the samples: I_uB θ'' = m_u g |r_AB| sin θ, k = 2 m_u g |r_AB| / I_uB.
      const imp = sim.summary.impact || {};
      const g = currentValue("world.gravity");
      const A = imp.upper_body_com || [0, 1];
      const k = (2 * imp.upper_body_mass * g * Math.hypot(A[0], A[1])) / imp.upper_body_I_B;
      const th0 = rows[0][ith], w0 = rows[0][ird];
      const thMin = Math.min(...rows.map((r) => r[ith])), thMax = Math.max(...rows.map((r) => r[ith]));
      const hi = thMax + 0.15 * Math.max(thMax - Math.min(0, thMin), 1e-3);
      const lo = Math.min(0, thMin);
      const e0 = w0 * w0 - k * (1 - Math.cos(th0));  // θ̇² − k(1 − cos θ): 0 on the separatrix
      const separatrix = [], level = [];
      const n = 240;
      for (let i = 0; i <= n; ++i) {
        const th = lo + ((hi - lo) * i) / n;
        // Both approach upright with θ̇ < 0 (θ > 0 leans forward); past upright θ̇ keeps its sign.
        if (Number.isFinite(k)) separatrix.push({ x: DEG * th, y: -DEG * Math.sqrt(k * (1 - Math.cos(th))) });
        const w2 = e0 + k * (1 - Math.cos(th));
        if (Number.isFinite(w2) && w2 >= 0 && th >= thMin - 1e-12) level.push({ x: DEG * th, y: -DEG * Math.sqrt(w2) });
      }
      sets.push(series("separatrix, eq. (1)", separatrix, "#999"));
      sets.push(series("level set of the motion's energy", level, "#9ecae1", { borderDash: [5, 4], borderWidth: 1.5 }));
      sets.push(series("the motion (simulate's samples)", traj, "#1f77b4"));
      sets.push(series("start (φ_A, −ω)", [{ x: DEG * th0, y: DEG * w0 }], "#d62728", { showLine: false, pointRadius: 5 }));
    }
    const c = chart("phase-chart", {
      type: "scatter", data: { datasets: [] },
      options: { scales: { x: { title: { display: true, text: "θ_A [deg] (0: upright)" } },
        y: { title: { display: true, text: "dθ_A/dt [deg/s]" } } } },
    });
    c.data.datasets = sets;
    c.update("none");
  }

  function drawZmp(design, sim) {
    const v = values();
    const t0 = sim.samples.rows[0][0], t1 = sim.samples.rows[sim.samples.rows.length - 1][0];
    const gx = column(sim, "object_x");
    const Sb = sim.samples.rows[0][gx] - (v["object.handle"] ? v["object.handle"][0] : v["object.com_from_edge"]) + v["object.base_length"];
    const tImpact = design.finish_time / 2;
    const all = xy(sim, "t", "zmp_x").concat(xy(sim, "t", "foot_cop_x"));
    const lo = Math.min(v["robot.heel"], ...all.map((p) => p.y).filter(Number.isFinite)) - 0.05;
    const hi = Math.max(Sb, ...all.map((p) => p.y).filter(Number.isFinite)) + 0.05;
    const c = chart("zmp-chart", {
      type: "scatter", data: { datasets: [] },
      options: { scales: { x: { title: { display: true, text: "t [s]" } }, y: { title: { display: true, text: "x [m]" } } } },
    });
    c.data.datasets = [
      series("ZMP (whole system)", xy(sim, "t", "zmp_x"), "#d62728"),
      series("foot CoP", xy(sim, "t", "foot_cop_x"), "#2a9d4a"),
      series("S_h (heel)", hline(v["robot.heel"], t0, t1), "#555", { borderDash: [6, 4], borderWidth: 1 }),
      series("S_t (toe)", hline(v["robot.toe"], t0, t1), "#555", { borderDash: [2, 3], borderWidth: 1 }),
      series("S_b (box, until the impact)", hline(Sb, t0, tImpact), "#8a5a1a", { borderDash: [6, 4], borderWidth: 1 }),
      series("impact t_f/2", [{ x: tImpact, y: lo }, { x: tImpact, y: hi }], "#999", { borderWidth: 1 }),
    ];
    c.update("none");
  }

  function drawForces(sim) {
    const phase = column(sim, "phase");
    const prelim = (r) => r[phase] === "preliminary" || r[phase] === 0;
    const f = chart("force-chart", {
      type: "scatter", data: { datasets: [] },
      options: { scales: { x: { title: { display: true, text: "t [s] (preliminary motion)" } }, y: { title: { display: true, text: "hand force on the box [N]" } } } },
    });
    f.data.datasets = [
      series("f_hx", xy(sim, "t", "f_hand_x", prelim), "#c05000"),
      series("f_hz", xy(sim, "t", "f_hand_z", prelim), "#1f4e79"),
    ];
    f.update("none");
    const colours = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"];
    const rows = sim.samples.rows, t0 = rows[0][0], t1 = rows[rows.length - 1][0];
    let top = 0;
    const sets = [15, 16, 17, 18, 19, 20].map((n, i) => {
      const pts = xy(sim, "t", "margin_" + n).filter((p) => Number.isFinite(p.y));
      for (const p of pts) top = Math.max(top, p.y);
      return series("(" + n + ")", pts, colours[i], { borderWidth: 1.5 });
    });
    const m = chart("margin-chart", {
      type: "scatter", data: { datasets: [] },
      options: { scales: { x: { title: { display: true, text: "t [s]" } }, y: { title: { display: true, text: "margin of (15)–(20), ≥ 0 holds" } } } },
    });
    m.data.datasets = [series("feasible region", hline(top || 1, t0, t1), "rgba(42,157,74,0.12)",
      { fill: "origin", borderWidth: 0, backgroundColor: "rgba(42,157,74,0.12)" })].concat(sets);
    m.update("none");
  }

  // The CoPn sweep, as the report's CoPn figure and as the exact design does it: at each φ of
  // COPN_PHIS and at φ* itself, the paper design with that φ and its own momentum-consistent
  // finish time t_f*(φ) (from /api/design), measured by /api/verify; so only the direction is
  // off, and both curves reach zero at φ*. Redone only when something other than φ changed.
  async function refreshCopn(b, signal) {
    const rest = Object.assign({}, b.set);
    delete rest["impact.lift_angle_deg"];
    delete rest["preliminary.finish_time"];  // each φ takes its own t_f*(φ)
    const key = JSON.stringify(rest);
    if (page.copnKey === key) return;
    const base = await post("design", { mode: "paper", set: rest }, signal);
    const phiStar = base.lift_angle_exact_deg;
    const phis = COPN_PHIS.concat(Number.isFinite(phiStar) ? [phiStar] : []).sort((a, c) => a - c);
    const pts = [];
    for (const phi of phis) {
      if (signal.aborted) return;
      const at = Object.assign({}, rest, { "impact.lift_angle_deg": phi });
      try {
        const d = await post("design", { mode: "paper", set: at }, signal);
        const set = Object.assign({}, at, { "preliminary.finish_time": d.finish_time_consistent });
        const v = await post("verify", { mode: "paper", set }, signal);
        pts.push({ phi, tf: d.finish_time_consistent, vB: Math.hypot(...v.free_impact.v_B),
          JB: Math.hypot(...v.pinned_impact.foot_impulse), star: phi === phiStar });
      } catch (e) {
        if (e.name === "AbortError") return;  // a φ with no CoPn design (|r_BF| ≤ 0), or a t_f*(φ) out of range, is left out
      }
    }
    page.copn = pts;
    page.copnPhiStar = phiStar;
    page.copnKey = key;
    drawCopn(page.design);
  }

  function drawCopn(design) {
    const pts = page.copn || [];
    const c = chart("copn-chart", {
      type: "scatter", data: { datasets: [] },
      options: {
        scales: { x: { min: 90, max: 180, title: { display: true, text: "φ [deg]" } },
          y: { title: { display: true, text: "|v_B| [m/s]" }, position: "left", min: 0 },
          y2: { title: { display: true, text: "|J_B| [N s]" }, position: "right", min: 0, grid: { drawOnChartArea: false } } },
      },
      plugins: [phiMarker],
    });
    c.data.datasets = [
      series("|v_B|, free impact (t_f*(φ))", pts.map((p) => ({ x: p.phi, y: p.vB })), "#1f77b4", { pointRadius: 3 }),
      series("|J_B|, pinned impact (t_f*(φ))", pts.map((p) => ({ x: p.phi, y: p.JB })), "#d62728", { pointRadius: 3, yAxisID: "y2" }),
    ];
    c.$phi = design ? design.lift_angle_deg : null;
    c.$phiStar = design ? design.lift_angle_exact_deg : null;
    c.update("none");
    if (!c.$dragging) attachDrag(c);
  }

  const phiMarker = {
    id: "phiMarker",
    afterDraw(c) {
      const ctx = c.ctx, a = c.chartArea, x = c.scales.x;
      const line = (phi, dash, colour, label) => {
        if (typeof phi !== "number") return;
        const px = x.getPixelForValue(phi);
        ctx.save();
        ctx.strokeStyle = colour;
        ctx.setLineDash(dash);
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.moveTo(px, a.top);
        ctx.lineTo(px, a.bottom);
        ctx.stroke();
        ctx.fillStyle = colour;
        ctx.font = "12px sans-serif";
        ctx.fillText(label, px + 4, a.top + 12);
        ctx.restore();
      };
      line(c.$phiStar, [2, 3], "#2ca02c", "φ* = " + fmt(c.$phiStar, 4));
      line(c.$phi, [8, 4], "#333", "φ = " + fmt(c.$phi, 4));
    },
  };

  function attachDrag(c) {
    c.$dragging = { on: false };
    const canvas = c.canvas;
    const phiAt = (ev) => {
      const r = canvas.getBoundingClientRect();
      const px = ((ev.clientX - r.left) * canvas.width) / r.width / (window.devicePixelRatio || 1);
      return Math.min(179.5, Math.max(90.5, c.scales.x.getValueForPixel(px)));
    };
    canvas.addEventListener("pointerdown", (ev) => {
      c.$dragging.on = true;
      canvas.setPointerCapture(ev.pointerId);
      c.$phi = phiAt(ev);
      c.draw();
      setLiftAngle(c.$phi);
    });
    canvas.addEventListener("pointermove", (ev) => {
      if (!c.$dragging.on) return;
      c.$phi = phiAt(ev);
      c.draw();
      setLiftAngle(c.$phi);
    });
    const up = () => { c.$dragging.on = false; };
    canvas.addEventListener("pointerup", up);
    canvas.addEventListener("pointercancel", up);
  }

  // Forward dynamics, after the main views (it takes ~1 s): its outcome and its measured ZMP.
  async function refreshForward(b, signal) {
    try {
      const r = await post("forward", b, signal);
      const s = r.summary || r;
      const fv = s.verdict || r.verdict || {};
      $("forward-outcome").textContent = (fv.sentence ? fv.sentence + " " : "") +
        "Events: " + (s.outcomes || []).join(", ") + "; foot lift " +
        fmtLengthMm(s.foot_lift_max) + " mm (airborne " + fmt(1e3 * s.foot_airborne_time, 3) + " ms), slip " +
        fmtLengthMm(s.foot_slip_max) + " mm; box rise " + fmt(100 * s.box_rise, 3) + " cm (" + s.contact + " contact)";
      const sim = { samples: r.samples };
      const c = chart("forward-chart", {
        type: "scatter", data: { datasets: [] },
        options: { scales: { x: { title: { display: true, text: "t [s]" } }, y: { title: { display: true, text: "x [m]" } } } },
      });
      const v = values(), t0 = r.samples.rows[0][0], t1 = r.samples.rows[r.samples.rows.length - 1][0];
      c.data.datasets = [
        series("measured ZMP", xy(sim, "t", "zmp_x"), "#d62728", { borderWidth: 1.5 }),
        series("foot ZMP", xy(sim, "t", "foot_zmp_x"), "#2a9d4a", { borderWidth: 1.5 }),
        series("S_h", hline(v["robot.heel"], t0, t1), "#555", { borderDash: [6, 4], borderWidth: 1 }),
        series("S_t", hline(v["robot.toe"], t0, t1), "#555", { borderDash: [2, 3], borderWidth: 1 }),
      ];
      c.update("none");
      $("forward-section").classList.remove("stale");
    } catch (e) {
      if (e.name === "AbortError") return;
      $("forward-outcome").textContent = "Forward dynamics: " + e.message;
    }
  }

  // ------------------------------------------------------------------------------------------
  // Exercises: the server checks the answer

  // The question as the report writes it (the server's HTML of the report's markup).
  function setQuestion(q, ex) {
    if (!q) return;
    if (/[<&]/.test(ex.question)) q.innerHTML = ex.question; else q.textContent = ex.question;
  }

  function buildExercises(list) {
    page.exercises = list;
    const root = $("exercises");
    root.textContent = "";
    for (const ex of list) {
      const box = document.createElement("div");
      box.className = "exercise";
      box.dataset.id = ex.id;
      box.dataset.title = ex.title || "";
      const h = document.createElement("h3");
      h.textContent = (ex.title || ex.id).replace(/_\{([^}]*)\}/g, "$1");
      const q = document.createElement("div");
      q.className = "question";
      setQuestion(q, ex);
      const row = document.createElement("div");
      row.className = "answer";
      const input = document.createElement("input");
      input.type = "number";
      input.step = "any";
      input.setAttribute("aria-label", "answer to " + ex.id);
      const unit = document.createElement("span");
      unit.className = "unit";
      unit.textContent = ex.unit || "";
      const btn = document.createElement("button");
      btn.type = "button";
      btn.textContent = "Check";
      const result = document.createElement("span");
      result.className = "result";
      result.setAttribute("role", "status");
      const check = async () => {
        const answer = Number(input.value);
        if (input.value === "" || !Number.isFinite(answer)) { result.textContent = "Enter a number."; result.className = "result"; return; }
        result.textContent = "checking…";
        result.className = "result";
        try {
          const r = await post("exercise", { id: ex.id, answer, mode: page.mode, set: page.set }, new AbortController().signal);
          // The server's message may itself open with its verdict ("Right: ...", "Not yet: ...").
          result.textContent = (r.correct ? "Right. " : "Wrong. ") +
            (r.message || "").replace(/^(Right|Wrong|Not yet)[:.!]?\s*/, "");
          result.className = "result " + (r.correct ? "right" : "wrong");
        } catch (e) {
          result.textContent = e.message;
          result.className = "result wrong";
        }
      };
      btn.addEventListener("click", check);
      input.addEventListener("keydown", (ev) => { if (ev.key === "Enter") check(); });
      row.append(input, unit, btn, result);
      box.append(h, q, row);
      root.appendChild(box);
    }
  }

  // ------------------------------------------------------------------------------------------
  // Start

  function applyCase(c) {
    page.mode = c.mode;
    page.set = JSON.parse(JSON.stringify(c.set));
    showValues();
    changed();
  }

  async function start() {
    const r = await fetch("/api/keys");
    page.keys = await r.json();
    for (const k of page.keys) page.byKey[k.key] = k;
    buildControls();
    const sel = $("preset");
    PRESETS.forEach((p, i) => {
      const o = document.createElement("option");
      o.value = String(i);
      o.textContent = p.name;
      sel.appendChild(o);
    });
    sel.addEventListener("change", () => applyCase(PRESETS[Number(sel.value)]));
    $("mode").addEventListener("change", () => { page.mode = $("mode").value; changed(); });
    $("reset").addEventListener("click", () => { sel.value = "0"; applyCase(PRESETS[0]); });
    window.addEventListener("hashchange", () => {
      const c = decodeHash();
      if (c.mode !== page.mode || !sameValue(c.set, page.set)) applyCase(c);
    });
    applyCase(decodeHash());
  }

  document.addEventListener("DOMContentLoaded", () => {
    start().catch((e) => status("The page could not start: " + e.message, "error"));
  });
})();
