// The whole lift as a canvas animation: the articulated robot of the paper's Fig. 3 drawn from
// `dynlift simulate`'s samples (torso pose and joint angles q1..q7, forward kinematics with the
// scenario's link lengths), the box, the ZMP and foot-CoP markers on the floor, and the hand and
// foot force arrows. One source for `dynlift serve`'s page and the static report.html: it uses
// no network, no eval and no inline style, so it runs under "default-src 'self'".
//
// Conventions (the project's sign conventions): x forward, z up, B (the foot centre) at the origin; link
// angles absolute, counter-clockwise from +x; the torso's lean is clockwise positive, so the
// torso body turns by psi = -lean and a torso-frame point (p_x, p_z) sits at
// D + p_x (cos lean, -sin lean) + p_z (sin lean, cos lean).
(function (global) {
  "use strict";

  // The scenario values the drawing needs, from a flat {"legs.shank_length": 0.3, ...} map.
  function geometryFrom(values) {
    const v = (k) => values[k];
    return {
      ankle_height: v("legs.ankle_height"),
      shank: v("legs.shank_length"),
      thigh: v("legs.thigh_length"),
      hip: v("torso.hip"),
      shoulder: v("torso.shoulder"),
      upper_arm: v("arms.upper_arm_length"),
      forearm: v("arms.forearm_length"),
      hand: v("arms.hand_length"),
      wrist_deg: v("arms.wrist_angle_deg"),
      heel: v("robot.heel"),
      toe: v("robot.toe"),
      base_length: v("object.base_length"),
      handle: v("object.handle") || [v("object.com_from_edge"), 0.1],
    };
  }

  function add(a, b) { return [a[0] + b[0], a[1] + b[1]]; }
  function polar(len, ang) { return [len * Math.cos(ang), len * Math.sin(ang)]; }
  function rot(ang, p) {
    const c = Math.cos(ang), s = Math.sin(ang);
    return [c * p[0] - s * p[1], s * p[0] + c * p[1]];
  }

  // Joint positions of one sample (an object keyed by column name), by forward kinematics.
  function pose(g, s) {
    const psi = -s.torso_pitch;
    const D = [s.torso_x, s.torso_z];
    const ankle = [0, g.ankle_height];
    const a1 = s.q1 + Math.PI / 2;            // shank, q1 from the vertical
    const knee = add(ankle, polar(g.shank, a1));
    const a2 = a1 + s.q2;                      // thigh
    const hipLegs = add(knee, polar(g.thigh, a2));
    const hip = add(D, rot(psi, g.hip));
    const shoulder = add(D, rot(psi, g.shoulder));
    const a5 = psi - Math.PI / 2 + s.q5;       // upper arm from the torso axis pointing down
    const elbow = add(shoulder, polar(g.upper_arm, a5));
    const a6 = a5 + s.q6;                      // forearm
    const wrist = add(elbow, polar(g.forearm, a6));
    const hand = add(wrist, polar(g.hand, a6 + (g.wrist_deg * Math.PI) / 180));
    const axis = [-Math.sin(psi), Math.cos(psi)];
    const head = add(shoulder, [0.18 * axis[0], 0.18 * axis[1]]);
    return { D, ankle, knee, hip, hipLegs, shoulder, elbow, wrist, hand, head };
  }

  // Rows of {"columns": [...], "rows": [[...]]} as objects.
  function samplesOf(samples) {
    const cols = samples.columns;
    return samples.rows.map((r) => {
      const o = {};
      for (let i = 0; i < cols.length; ++i) o[cols[i]] = r[i];
      return o;
    });
  }

  function el(tag, cls, text) {
    const e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    return e;
  }

  // The animation in `container`: a canvas and its controls (play/pause, time scrubber, speed).
  // data = {values: flat scenario values, samples: {columns, rows}}.
  function LiftAnimation(container, data) {
    this.container = container;
    this.canvas = el("canvas", "lift-canvas");
    this.canvas.width = 720;
    this.canvas.height = 420;
    const bar = el("div", "lift-controls");
    this.button = el("button", "lift-play", "Play");
    this.button.type = "button";
    this.scrubber = el("input", "lift-scrubber");
    this.scrubber.type = "range";
    this.scrubber.min = "0";
    this.scrubber.step = "1";
    this.scrubber.setAttribute("aria-label", "time");
    this.speed = el("select", "lift-speed");
    this.speed.setAttribute("aria-label", "speed");
    for (const s of [0.1, 0.25, 0.5, 1, 2]) {
      const o = el("option", "", s + "x");
      o.value = String(s);
      if (s === 0.5) o.selected = true;
      this.speed.appendChild(o);
    }
    this.clock = el("span", "lift-time", "");
    bar.append(this.button, this.scrubber, this.speed, this.clock);
    container.append(this.canvas, bar);
    this.frame = 0;         // index of the sample drawn
    this.framesDrawn = 0;   // how many frames were painted (the browser test watches it)
    this.playing = false;
    this.button.addEventListener("click", () => (this.playing ? this.pause() : this.play()));
    this.scrubber.addEventListener("input", () => { this.pause(); this.seek(Number(this.scrubber.value)); });
    this.tick = this.tick.bind(this);
    this.setData(data);
  }

  LiftAnimation.prototype.setData = function (data) {
    this.g = geometryFrom(data.values);
    this.samples = samplesOf(data.samples);
    const n = this.samples.length;
    this.poses = this.samples.map((s) => pose(this.g, s));
    // The box turns with the pendulum from the impact on: by lean(t_impact) - lean(t).
    const firstLifted = this.samples.findIndex((s) => s.phase !== "preliminary");
    this.leanImpact = firstLifted >= 0 ? this.samples[firstLifted].torso_pitch : 0;
    // Fixed world bounds over the whole lift, so that the view does not jump.
    let xs = [this.g.heel, this.g.toe], zs = [0];
    for (const p of this.poses) for (const k of ["hand", "head", "knee", "elbow", "hip"]) { xs.push(p[k][0]); zs.push(p[k][1]); }
    for (const s of this.samples) xs.push(s.object_x + this.g.base_length, s.zmp_x);
    xs = xs.filter(Number.isFinite);
    zs = zs.filter(Number.isFinite);
    this.bounds = { x0: Math.min(...xs) - 0.15, x1: Math.max(...xs) + 0.15, z0: -0.05, z1: Math.max(...zs) + 0.12 };
    let fmax = 1;
    for (const s of this.samples) fmax = Math.max(fmax, Math.hypot(s.f_foot_x, s.f_foot_z), Math.hypot(s.f_hand_x, s.f_hand_z));
    this.forceScale = 0.35 * (this.bounds.z1 - this.bounds.z0) / fmax;  // metres per newton
    this.scrubber.max = String(Math.max(0, n - 1));
    this.frame = Math.min(this.frame, Math.max(0, n - 1));
    this.draw();
  };

  LiftAnimation.prototype.play = function () {
    if (this.playing || this.samples.length < 2) return;
    if (this.frame >= this.samples.length - 1) this.frame = 0;
    this.playing = true;
    this.button.textContent = "Pause";
    this.wall = null;
    this.simTime = this.samples[this.frame].t;
    global.requestAnimationFrame(this.tick);
  };

  LiftAnimation.prototype.pause = function () {
    this.playing = false;
    this.button.textContent = "Play";
  };

  LiftAnimation.prototype.seek = function (i) {
    this.frame = Math.max(0, Math.min(this.samples.length - 1, i | 0));
    this.draw();
  };

  LiftAnimation.prototype.tick = function (now) {
    if (!this.playing) return;
    if (this.wall !== null) this.simTime += ((now - this.wall) / 1000) * Number(this.speed.value);
    this.wall = now;
    const s = this.samples;
    let i = this.frame;
    while (i + 1 < s.length && s[i + 1].t <= this.simTime) ++i;
    this.frame = i;
    this.draw();
    if (i >= s.length - 1) { this.pause(); return; }
    global.requestAnimationFrame(this.tick);
  };

  LiftAnimation.prototype.draw = function () {
    const ctx = this.canvas.getContext("2d");
    const W = this.canvas.width, H = this.canvas.height, b = this.bounds;
    ctx.clearRect(0, 0, W, H);
    if (!this.samples.length) return;
    const k = Math.min(W / (b.x1 - b.x0), H / (b.z1 - b.z0));
    const X = (x) => (x - b.x0) * k, Z = (z) => H - (z - b.z0) * k;
    const s = this.samples[this.frame], p = this.poses[this.frame], g = this.g;
    const line = (a, c, colour, width) => {
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      ctx.beginPath();
      ctx.moveTo(X(a[0]), Z(a[1]));
      ctx.lineTo(X(c[0]), Z(c[1]));
      ctx.stroke();
    };
    // Floor and the support: the foot [S_h, S_t].
    line([b.x0, 0], [b.x1, 0], "#888", 1);
    line([g.heel, 0], [g.toe, 0], "#333", 4);
    // The box: base d_obj, height 2 z_h, its grasp point at the sample's object point.
    const angle = s.phase === "preliminary" ? 0 : this.leanImpact - s.torso_pitch;
    const Hb = 2 * g.handle[1], d = g.base_length, h = g.handle, grasp = [s.object_x, s.object_z];
    const corners = [[0, 0], [d, 0], [d, Hb], [0, Hb]].map((c) => add(grasp, rot(angle, [c[0] - h[0], c[1] - h[1]])));
    ctx.fillStyle = "rgba(190, 140, 60, 0.45)";
    ctx.strokeStyle = "#8a5a1a";
    ctx.lineWidth = 2;
    ctx.beginPath();
    corners.forEach((c, i) => (i ? ctx.lineTo(X(c[0]), Z(c[1])) : ctx.moveTo(X(c[0]), Z(c[1]))));
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
    // The robot.
    const body = "#1f4e79";
    line([g.heel, 0], p.ankle, body, 3);
    line([g.toe, 0], p.ankle, body, 3);
    line(p.ankle, p.knee, body, 5);
    line(p.knee, p.hipLegs, body, 5);
    line(p.hip, p.shoulder, body, 7);
    line(p.shoulder, p.head, body, 7);
    line(p.shoulder, p.elbow, "#2e75b6", 4);
    line(p.elbow, p.wrist, "#2e75b6", 4);
    line(p.wrist, p.hand, "#2e75b6", 4);
    ctx.fillStyle = body;
    ctx.beginPath();
    ctx.arc(X(p.D[0]), Z(p.D[1]), 5, 0, 2 * Math.PI);
    ctx.fill();
    // Force arrows: the floor's on the foot at its CoP, the hand's force.
    const arrow = (at, f, colour) => {
      if (!Number.isFinite(f[0]) || !Number.isFinite(f[1]) || Math.hypot(f[0], f[1]) < 1e-9) return;
      const tip = [at[0] + f[0] * this.forceScale, at[1] + f[1] * this.forceScale];
      line(at, tip, colour, 2);
      const a = Math.atan2(Z(tip[1]) - Z(at[1]), X(tip[0]) - X(at[0]));
      ctx.fillStyle = colour;
      ctx.beginPath();
      ctx.moveTo(X(tip[0]), Z(tip[1]));
      ctx.lineTo(X(tip[0]) - 10 * Math.cos(a - 0.4), Z(tip[1]) - 10 * Math.sin(a - 0.4));
      ctx.lineTo(X(tip[0]) - 10 * Math.cos(a + 0.4), Z(tip[1]) - 10 * Math.sin(a + 0.4));
      ctx.closePath();
      ctx.fill();
    };
    arrow([s.foot_cop_x, 0], [s.f_foot_x, s.f_foot_z], "#2a9d4a");
    arrow(p.hand, [s.f_hand_x, s.f_hand_z], "#c05000");
    // Floor markers: ZMP (red, below the floor) and the foot's CoP (green, above).
    const marker = (x, colour, up) => {
      if (!Number.isFinite(x)) return;
      ctx.fillStyle = colour;
      ctx.beginPath();
      const y = Z(0), dy = up ? -9 : 9;
      ctx.moveTo(X(x), y);
      ctx.lineTo(X(x) - 6, y + dy);
      ctx.lineTo(X(x) + 6, y + dy);
      ctx.closePath();
      ctx.fill();
    };
    marker(s.zmp_x, "#d62728", false);
    marker(s.foot_cop_x, "#2a9d4a", true);
    ctx.fillStyle = "#222";
    ctx.font = "13px sans-serif";
    ctx.fillText("t = " + s.t.toFixed(3) + " s   " + s.phase, 10, 18);
    ctx.fillStyle = "#d62728";
    ctx.fillText("\u25BC ZMP", 10, 36);
    ctx.fillStyle = "#2a9d4a";
    ctx.fillText("\u25B2 foot CoP, floor force", 70, 36);
    ctx.fillStyle = "#c05000";
    ctx.fillText("\u2192 hand force", 230, 36);
    this.scrubber.value = String(this.frame);
    this.clock.textContent = "t = " + s.t.toFixed(3) + " s";
    this.framesDrawn += 1;
  };

  global.DynliftLift = { LiftAnimation, pose, geometryFrom, samplesOf };

  // A static page (report.html) marks its container with data-lift-animation="ID", ID naming a
  // script element of type application/json that holds {values, samples}. (This file is inlined
  // into that page's own script element, so it never spells an HTML tag.)
  function mountStatic() {
    for (const c of document.querySelectorAll("[data-lift-animation]")) {
      const src = document.getElementById(c.dataset.liftAnimation);
      if (src && !c.liftAnimation) c.liftAnimation = new LiftAnimation(c, JSON.parse(src.textContent));
    }
  }
  if (typeof document !== "undefined") {
    if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", mountStatic);
    else mountStatic();
  }
})(typeof window !== "undefined" ? window : this);
