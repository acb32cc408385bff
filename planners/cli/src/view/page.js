// The page of `ccrobot view`: a canvas drawing of the robot, sliders, a draggable IK target
// and plan playback. Every kinematic number comes from the generated functions (robot_fk,
// robot_ik_jacobian, robot_tendons, robot_backbone, robot_disks); this file only projects,
// draws and keeps the limits. A simulation (`ccrobot simulate --json`) is played back from
// the backbones it computed: nothing of the constant-curvature model is drawn then.
"use strict";

(function () {
  const R = JSON.parse(document.getElementById("robot-data").textContent);
  const dof = R.dof;
  const TAU = 2 * Math.PI;

  // ---------- dual quaternions: rotation matrix and translation of eight numbers ----------
  function frameOf(x, k) {
    const o = 8 * (k || 0);
    const [w, a, b, c] = [x[o], x[o + 1], x[o + 2], x[o + 3]];
    const [dw, da, db, dc] = [x[o + 4], x[o + 5], x[o + 6], x[o + 7]];
    // p = 2 d r*, vector part
    const p = [
      2 * (-dw * a + da * w - db * c + dc * b),
      2 * (-dw * b + db * w - dc * a + da * c),
      2 * (-dw * c + dc * w - da * b + db * a),
    ];
    const m = [
      [1 - 2 * (b * b + c * c), 2 * (a * b - w * c), 2 * (a * c + w * b)],
      [2 * (a * b + w * c), 1 - 2 * (a * a + c * c), 2 * (b * c - w * a)],
      [2 * (a * c - w * b), 2 * (b * c + w * a), 1 - 2 * (a * a + b * b)],
    ];
    return { m, p, q: [w, a, b, c] };
  }
  const apply = (f, v) => [0, 1, 2].map((i) => f.p[i] + f.m[i][0] * v[0] + f.m[i][1] * v[1] + f.m[i][2] * v[2]);
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => Math.sqrt(dot(a, a));

  // ---------- coordinates, limits and the bending discs ----------
  const limits = R.limits;
  const full = (d) => d[1] - d[0] >= TAU - 1e-9;
  function wrapInto(x, lo) {
    return lo + (((x - lo) % TAU) + TAU) % TAU;
  }
  // the chain's coordinates -> bending vectors (u, v) for the IK, and back
  function toUv(q) {
    const z = q.slice();
    for (const s of R.sections) {
      if (s.polar) {
        const [i, j] = s.bend;
        z[i] = q[i] * Math.cos(q[j]);
        z[j] = q[i] * Math.sin(q[j]);
      }
    }
    return z;
  }
  function fromUv(z) {
    const q = z.slice();
    for (const s of R.sections) {
      if (s.polar) {
        const [i, j] = s.bend;
        q[i] = Math.hypot(z[i], z[j]);
        q[j] = q[i] === 0 ? clampDelta(s, 0) : clampDelta(s, Math.atan2(z[j], z[i]));
      }
    }
    return q;
  }
  function clampDelta(s, d) {
    if (full(s.delta)) return wrapInto(d, s.delta[0]);
    const w = wrapInto(d, s.delta[0]);
    return w <= s.delta[1] ? w : (w - s.delta[1] < s.delta[0] + TAU - w ? s.delta[1] : s.delta[0]);
  }
  // the nearest configuration within every limit: the box of each coordinate, each
  // section's bending disc (phi <= max_bending, or |(u, v)| <= max_bending) and delta range
  function project(q) {
    const out = q.map((v, i) => Math.min(Math.max(v, limits[i][0]), limits[i][1]));
    for (const s of R.sections) {
      const [i, j] = s.bend;
      if (s.polar) {
        out[i] = Math.min(Math.max(q[i], 0), s.max);
        out[j] = clampDelta(s, q[j]);
      } else {
        let [u, v] = [q[i], q[j]];
        const r = Math.hypot(u, v);
        if (r > s.max) [u, v] = [(u * s.max) / r, (v * s.max) / r];
        if (!full(s.delta) && r > 0) {
          const d = clampDelta(s, Math.atan2(v, u));
          const rr = Math.hypot(u, v);
          [u, v] = [rr * Math.cos(d), rr * Math.sin(d)];
        }
        out[i] = u;
        out[j] = v;
      }
    }
    return out;
  }
  function withinLimits(q, tol) {
    const t = tol === undefined ? 1e-9 : tol;
    for (let i = 0; i < dof; i++) if (!(q[i] >= limits[i][0] - t && q[i] <= limits[i][1] + t)) return false;
    for (const s of R.sections) {
      const [i, j] = s.bend;
      const r = s.polar ? q[i] : Math.hypot(q[i], q[j]);
      if (r > s.max + t) return false;
    }
    return true;
  }

  // ---------- state ----------
  const sim = R.simulation; // a simulation's frames, or null
  let simFrame = 0;
  let q = R.straight.slice();
  let target = null; // [x, y, z] mm
  let ik = { running: false, reached: false, error: NaN, iterations: 0, best: Infinity, stall: 0, lambda: 1 };
  let cache = null;
  let pending = false; // a frame is requested
  function evaluate() {
    if (cache && cache.q === q) return cache;
    const fk = robot_fk(q);
    cache = { q, fk, tip: frameOf(fk), backbone: robot_backbone(q), disks: robot_disks(q), tendons: robot_tendons(q) };
    return cache;
  }

  // ---------- camera ----------
  const canvas = document.getElementById("view");
  const ctx = canvas.getContext("2d");
  const cam = { yaw: -0.9, pitch: 0.3, dist: 1.65 * R.extent, center: R.center.slice(), fov: 0.9 };
  function basis() {
    const cp = Math.cos(cam.pitch);
    const back = [cp * Math.cos(cam.yaw), cp * Math.sin(cam.yaw), Math.sin(cam.pitch)];
    const right = [-Math.sin(cam.yaw), Math.cos(cam.yaw), 0];
    const up = cross(back, right);
    return { back, right, up, eye: add(cam.center, scale(back, cam.dist)) };
  }
  let B = basis();
  function toCamera(p) {
    const d = sub(p, B.eye);
    return [dot(d, B.right), dot(d, B.up), -dot(d, B.back)]; // depth > 0 in front
  }
  function focal() {
    return Math.min(canvas.width, canvas.height) / (2 * Math.tan(cam.fov / 2));
  }
  function screen(p) {
    const c = toCamera(p);
    const z = Math.max(c[2], 1e-6);
    const f = focal();
    return { x: canvas.width / 2 + (f * c[0]) / z, y: canvas.height / 2 - (f * c[1]) / z, z, f };
  }
  // the point at depth `z` under the screen point (sx, sy)
  function unproject(sx, sy, z) {
    const f = focal();
    const cx = ((sx - canvas.width / 2) * z) / f;
    const cy = (-(sy - canvas.height / 2) * z) / f;
    return add(add(add(B.eye, scale(B.right, cx)), scale(B.up, cy)), scale(B.back, -z));
  }

  // ---------- drawing: primitives sorted back to front ----------
  const PALETTE = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf", "#e377c2"];
  function sectionColour(k) {
    return PALETTE[k % PALETTE.length];
  }
  function draw() {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.round(canvas.clientWidth * dpr), h = Math.round(canvas.clientHeight * dpr);
    if (canvas.width !== w || canvas.height !== h) [canvas.width, canvas.height] = [w, h];
    B = basis();
    const E = evaluate();
    const items = [];
    // a width in mm (`mm`: a tube, drawn in perspective) or in CSS pixels
    const line = (a, b, colour, width, alpha, mm) => items.push({ kind: "line", a, b, colour, width, alpha: alpha || 1, mm });
    const ball = (c, r, colour, alpha) => items.push({ kind: "ball", c, r, colour, alpha: alpha || 1 });
    const ring = (pts, colour, width, fill) => items.push({ kind: "ring", pts, colour, width, fill });
    // ground grid in the base plane z = 0
    const g = 0.6 * R.extent, step = niceStep(g / 3);
    for (let v = -Math.ceil(g / step) * step; v <= g + 1e-9; v += step) {
      line([v, -g, 0], [v, g, 0], "#d0d4da", 1, 1);
      line([-g, v, 0], [g, v, 0], "#d0d4da", 1, 1);
    }
    if (sim) {
      // the simulated backbone, as computed (base to tip), the base's axes, the tip
      const pts = sim.backbone[simFrame];
      for (let k = 1; k < pts.length; k++) line(pts[k - 1], pts[k], sectionColour(0), R.tube, 1, true);
      const len = R.extent * 0.1;
      line([0, 0, 0], [len, 0, 0], "#e41a1c", 2, 1);
      line([0, 0, 0], [0, len, 0], "#4daf4a", 2, 1);
      line([0, 0, 0], [0, 0, len], "#377eb8", 2, 1);
      ball(pts[pts.length - 1], R.tube * 0.9, "#222", 1);
    } else {
      // backbone as a tube: segments coloured by section
      const n = R.layout.length;
      const frames = [];
      for (let k = 0; k < n; k++) frames.push(frameOf(E.backbone, k));
      for (let k = 1; k < n; k++) {
        const L = R.layout[k];
        const colour = L.kind === "section" ? sectionColour(L.section) : "#7f7f7f";
        // a rigid link (an arm's, between its joint frames) as a thicker tube than a section
        line(frames[k - 1].p, frames[k].p, colour, L.kind === "section" ? R.tube : 2.5 * R.tube, 1, true);
      }
      // tool: from the last backbone frame to the tip
      const tip = E.tip;
      line(frames[n - 1].p, tip.p, "#7f7f7f", R.tube * 0.6, 1, true);
      // disks
      for (let k = 0; k < R.disks.length; k++) {
        const f = frameOf(E.disks, k);
        const r = R.disks[k].radius;
        const pts = [];
        for (let a = 0; a < 24; a++) pts.push(apply(f, [r * Math.cos((a * TAU) / 24), r * Math.sin((a * TAU) / 24), 0]));
        ring(pts, "#555", 1.2, "rgba(120,120,120,0.18)");
      }
      // tendons: through the section frames they pass (the disks when the section has them)
      for (const t of R.tendons) {
        let prev = null;
        for (const seg of t.route) {
          for (const k of seg.frames) {
            const f = k.disk ? frameOf(E.disks, k.index) : frames[k.index];
            const p = apply(f, [seg.x, seg.y, 0]);
            if (prev) line(prev, p, t.colour, 1.6, 0.9);
            prev = p;
          }
        }
      }
      // frames as small axes: base, offsets, joints, section ends, tool
      const axis = R.extent * 0.06;
      const axes = (f, len) => {
        line(f.p, apply(f, [len, 0, 0]), "#e41a1c", 2, 1);
        line(f.p, apply(f, [0, len, 0]), "#4daf4a", 2, 1);
        line(f.p, apply(f, [0, 0, len]), "#377eb8", 2, 1);
      };
      for (let k = 0; k < n; k++) {
        const L = R.layout[k];
        if (L.kind !== "section" || L.s === 1) axes(frames[k], axis * (k === 0 ? 1.6 : 1));
      }
      axes(tip, axis * 1.3);
      for (let k = 0; k < n; k++) if (R.layout[k].kind === "joint") ball(frames[k].p, R.tube * 3.2, "#888", 1);
      ball(tip.p, R.tube * 0.9, "#222", 1);
    }
    // obstacles
    for (const o of R.obstacles) {
      if (o.kind === "sphere") ball(o.center, o.radius, "#e6a23c", 0.55);
      else if (o.kind === "capsule") items.push({ kind: "capsule", a: o.from, b: o.to, r: o.radius });
      else if (o.kind === "port" || o.kind === "half_space") {
        const c = o.kind === "port" ? o.center : o.point;
        const nrm = o.normal;
        const t1 = norm(cross(nrm, [1, 0, 0])) > 0.1 ? cross(nrm, [1, 0, 0]) : cross(nrm, [0, 1, 0]);
        const e1 = scale(t1, 1 / norm(t1)), e2 = cross(nrm, e1);
        const circle = (r) => {
          const pts = [];
          for (let a = 0; a < 36; a++) {
            const ang = (a * TAU) / 36;
            pts.push(add(c, add(scale(e1, r * Math.cos(ang)), scale(e2, r * Math.sin(ang)))));
          }
          return pts;
        };
        const wall = o.kind === "port" ? o.radius * 3 : R.extent * 0.6;
        const sq = [[1, 1], [-1, 1], [-1, -1], [1, -1]].map(([a, b]) => add(c, add(scale(e1, a * wall), scale(e2, b * wall))));
        ring(sq, "#b07a2a", 1, "rgba(230,162,60,0.18)");
        if (o.kind === "port") ring(circle(o.radius), "#b07a2a", 2.5, null);
      }
    }
    // the IK target
    if (target && !sim) ball(target, R.tube * 2.4, ik.reached ? "#2ca02c" : "#ff7f0e", 0.6);

    // depth of each item, far first
    for (const it of items) {
      const ps = it.kind === "line" || it.kind === "capsule" ? [it.a, it.b] : it.kind === "ball" ? [it.c] : it.pts;
      it.depth = ps.reduce((s, p) => s + toCamera(p)[2], 0) / ps.length;
    }
    items.sort((a, b) => b.depth - a.depth);
    ctx.fillStyle = "#f7f8fa";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.lineCap = "round";
    for (const it of items) {
      if (it.depth <= 0) continue;
      ctx.globalAlpha = it.alpha || 1;
      if (it.kind === "line") {
        const a = screen(it.a), b = screen(it.b);
        ctx.strokeStyle = it.colour;
        ctx.lineWidth = it.mm ? Math.max(2, (2 * it.width * a.f) / it.depth) : it.width * dpr;
        ctx.beginPath();
        ctx.moveTo(a.x, a.y);
        ctx.lineTo(b.x, b.y);
        ctx.stroke();
      } else if (it.kind === "ball") {
        const c = screen(it.c);
        const r = Math.max(2, (it.r * c.f) / c.z);
        const grad = ctx.createRadialGradient(c.x - r / 3, c.y - r / 3, r / 8, c.x, c.y, r);
        grad.addColorStop(0, "#fff");
        grad.addColorStop(1, it.colour);
        ctx.fillStyle = grad;
        ctx.beginPath();
        ctx.arc(c.x, c.y, r, 0, TAU);
        ctx.fill();
      } else if (it.kind === "capsule") {
        const a = screen(it.a), b = screen(it.b);
        ctx.strokeStyle = "#e6a23c";
        ctx.globalAlpha = 0.55;
        ctx.lineWidth = Math.max(2, (2 * it.r * a.f) / it.depth);
        ctx.beginPath();
        ctx.moveTo(a.x, a.y);
        ctx.lineTo(b.x, b.y);
        ctx.stroke();
      } else if (it.kind === "ring") {
        ctx.beginPath();
        it.pts.forEach((p, k) => {
          const s = screen(p);
          if (k === 0) ctx.moveTo(s.x, s.y);
          else ctx.lineTo(s.x, s.y);
        });
        ctx.closePath();
        if (it.fill) {
          ctx.fillStyle = it.fill;
          ctx.fill();
        }
        ctx.strokeStyle = it.colour;
        ctx.lineWidth = it.width * dpr;
        ctx.stroke();
      }
    }
    ctx.globalAlpha = 1;
    readouts(E);
  }
  function niceStep(x) {
    const p = Math.pow(10, Math.floor(Math.log10(x)));
    return [1, 2, 5, 10].map((m) => m * p).find((s) => s >= x);
  }

  // ---------- legend: what the colours are ----------
  const frameLegend = 'frames: <span style="color:#e41a1c">x</span> <span style="color:#4daf4a">y</span> <span style="color:#377eb8">z</span>';
  document.getElementById("legend").innerHTML = sim
    ? `<span style="color:${sectionColour(0)}">&#9632;</span> the simulated backbone &nbsp; base ${frameLegend}`
    : R.sections.map((s, k) => `<span style="color:${sectionColour(k)}">&#9632;</span> ${s.name.replace(/[<>&]/g, "")}`).join(" &nbsp; ") +
    ' &nbsp; <span style="color:#7f7f7f">&#9632;</span> offsets, joints, tool &nbsp; frames: <span style="color:#e41a1c">x</span> <span style="color:#4daf4a">y</span> <span style="color:#377eb8">z</span>' +
    (R.tendons.length ? " &nbsp; thin lines: tendons" : "");

  // ---------- panel: sliders and readouts ----------
  const fmt = (v, d) => (Math.abs(v) < 0.5 * Math.pow(10, -d) ? 0 : v).toFixed(d);
  const sliders = [];
  const panel = document.getElementById("sliders");
  // the names' column as wide as the longest name (a URDF's `panda_joint1`), within reason
  const longest = Math.max(...R.labels.map((l) => l.length));
  panel.style.setProperty("--label-width", `${Math.min(140, Math.max(62, 8 + 7.3 * longest))}px`);
  R.labels.forEach((label, i) => {
    const row = document.createElement("label");
    row.className = "slider";
    const name = document.createElement("span");
    name.textContent = label;
    name.title = label;
    const input = document.createElement("input");
    input.type = "range";
    input.min = limits[i][0];
    input.max = limits[i][1];
    input.step = (limits[i][1] - limits[i][0]) / 2000 || 1e-3;
    input.dataset.index = i;
    input.setAttribute("aria-label", label);
    const value = document.createElement("output");
    row.append(name, input, value);
    panel.append(row);
    input.addEventListener("input", () => {
      const z = q.slice();
      z[i] = Number(input.value);
      keepDisc(z, i);
      stopIk();
      setQ(z);
    });
    sliders.push({ input, value, unit: R.units[i] });
  });
  // a moved u (or v) stays in its section's disc: it is clamped, the other one kept
  function keepDisc(z, i) {
    for (const s of R.sections) {
      const [a, b] = s.bend;
      if (!s.polar && (i === a || i === b)) {
        const other = i === a ? b : a;
        const room = Math.sqrt(Math.max(s.max * s.max - z[other] * z[other], 0));
        z[i] = Math.min(Math.max(z[i], -room), room);
      }
    }
  }
  function setQ(z) {
    q = project(z);
    for (let i = 0; i < dof; i++) {
      sliders[i].input.value = q[i];
      sliders[i].value.textContent = `${fmt(q[i], 4)} ${sliders[i].unit}`;
    }
    scheduleDraw();
  }
  function readouts(E) {
    const t = E.tip;
    document.getElementById("tip").textContent = t.p.map((v) => fmt(v, 3)).join(", ");
    document.getElementById("rotation").textContent = t.q.map((v) => fmt(v, 5)).join(", ");
    const rows = R.tendonLabels.map((l, k) => `<tr><td>${l}</td><td>${fmt(E.tendons[k], 3)}</td></tr>`);
    document.getElementById("tendons").innerHTML = rows.join("");
    const status = document.getElementById("ik-status");
    if (!target) status.textContent = "no target: type one and press go, or press target at tip";
    else {
      const e = norm(sub(target, t.p));
      status.textContent = `${ik.reached ? "reached" : ik.running ? "moving" : "not reached"}: error ${fmt(e, 4)} mm`;
      status.className = ik.reached ? "ok" : ik.running ? "" : "bad";
    }
  }
  document.getElementById("straight").addEventListener("click", () => {
    stopIk();
    setQ(R.straight);
  });
  document.getElementById("random").addEventListener("click", () => {
    stopIk();
    setQ(randomInLimits());
  });
  function randomInLimits() {
    const z = limits.map(([lo, hi]) => lo + Math.random() * (hi - lo));
    for (const s of R.sections) {
      const [i, j] = s.bend;
      const r = s.max * Math.sqrt(Math.random());
      const d = s.delta[0] + Math.random() * (Math.min(s.delta[1], s.delta[0] + TAU) - s.delta[0]);
      if (s.polar) [z[i], z[j]] = [r, d];
      else [z[i], z[j]] = [r * Math.cos(d), r * Math.sin(d)];
    }
    return z;
  }

  // ---------- IK: damped least squares on the tip position, in bending vectors ----------
  const TOLERANCE = R.tolerance; // mm
  const MAX_ITERATIONS = 3000;
  function stopIk() {
    ik.running = false;
  }
  function setTarget(p) {
    if (!Array.isArray(p) || p.length !== 3 || !p.every(Number.isFinite)) {
      throw new TypeError("setTarget takes [x, y, z] in mm, three finite numbers");
    }
    target = p.slice();
    ["tx", "ty", "tz"].forEach((id, k) => (document.getElementById(id).value = fmt(target[k], 3)));
    ik = { running: true, reached: false, error: NaN, iterations: 0, best: Infinity, stall: 0, lambda: R.extent * 1e-3 };
    scheduleDraw();
  }
  // one DLS step: dz = J^T (J J^T + lambda^2 I)^-1 e, with the coordinates scaled so that
  // lengths (mm) and angles (rad) are comparable, then projected onto the limits
  function ikStep() {
    const p = frameOf(robot_fk(q)).p;
    let e = sub(target, p);
    const err = norm(e);
    ik.error = err;
    if (err < TOLERANCE) {
      ik.reached = true;
      ik.running = false;
      return;
    }
    // stuck (at a limit, or out of reach): no real progress in 60 steps, or too many steps
    if (err < ik.best * (1 - 1e-4)) {
      ik.best = err;
      ik.stall = 0;
    } else if (++ik.stall > 60 || ik.iterations > MAX_ITERATIONS) {
      ik.running = false;
      return;
    }
    const maxStep = R.extent * 0.05;
    if (err > maxStep) e = scale(e, maxStep / err);
    const z = toUv(q);
    const J = robot_ik_jacobian(z);
    const sc = R.scales;
    const A = [0, 1, 2].map((r) => [0, 1, 2].map((c) => {
      let s = 0;
      for (let k = 0; k < dof; k++) s += J[r * dof + k] * J[c * dof + k] * sc[k] * sc[k];
      return s;
    }));
    const l2 = ik.lambda * ik.lambda;
    for (let r = 0; r < 3; r++) A[r][r] += l2;
    const y = solve3(A, e);
    const dz = [];
    for (let k = 0; k < dof; k++) dz.push(sc[k] * sc[k] * (J[k] * y[0] + J[dof + k] * y[1] + J[2 * dof + k] * y[2]));
    const next = project(fromUv(z.map((v, k) => v + dz[k])));
    const after = norm(sub(target, frameOf(robot_fk(next)).p));
    if (after < err) {
      q = next;
      ik.lambda = Math.max(ik.lambda * 0.5, 1e-6);
    } else {
      ik.lambda = Math.min(ik.lambda * 4, R.extent * 10);
    }
    ik.iterations++;
  }
  // the 3 x 3 system A y = b by Cramer's rule (A is symmetric positive definite here)
  function solve3(A, b) {
    const det = (m) =>
      m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    const d = det(A);
    return [0, 1, 2].map((k) => det(A.map((row, r) => row.map((v, j) => (j === k ? b[r] : v)))) / d);
  }

  // ---------- target: typed or dragged ----------
  document.getElementById("go").addEventListener("click", () => {
    const p = ["tx", "ty", "tz"].map((id) => Number(document.getElementById(id).value));
    if (p.every(Number.isFinite)) setTarget(p);
  });
  document.getElementById("target-at-tip").addEventListener("click", () => setTarget(evaluate().tip.p));
  let drag = null;
  canvas.addEventListener("pointerdown", (ev) => {
    const dpr = window.devicePixelRatio || 1;
    const [sx, sy] = [ev.offsetX * dpr, ev.offsetY * dpr];
    if (target) {
      const s = screen(target);
      if (Math.hypot(s.x - sx, s.y - sy) < Math.max(14 * dpr, (R.tube * 2.4 * s.f) / s.z)) {
        drag = { kind: "target", z: s.z, dx: s.x - sx, dy: s.y - sy };
      }
    }
    if (!drag) drag = { kind: ev.shiftKey || ev.button === 2 ? "pan" : "orbit", x: sx, y: sy };
    canvas.setPointerCapture(ev.pointerId);
  });
  canvas.addEventListener("pointermove", (ev) => {
    if (!drag) return;
    const dpr = window.devicePixelRatio || 1;
    const [sx, sy] = [ev.offsetX * dpr, ev.offsetY * dpr];
    if (drag.kind === "target") setTarget(unproject(sx + drag.dx, sy + drag.dy, drag.z));
    else if (drag.kind === "orbit") {
      cam.yaw -= (sx - drag.x) * 0.006;
      cam.pitch = Math.min(Math.max(cam.pitch + (sy - drag.y) * 0.006, -1.5), 1.5);
      [drag.x, drag.y] = [sx, sy];
    } else {
      const k = cam.dist / focal();
      cam.center = add(cam.center, add(scale(B.right, -(sx - drag.x) * k), scale(B.up, (sy - drag.y) * k)));
      [drag.x, drag.y] = [sx, sy];
    }
    scheduleDraw();
  });
  canvas.addEventListener("pointerup", () => (drag = null));
  canvas.addEventListener("contextmenu", (ev) => ev.preventDefault());
  canvas.addEventListener("wheel", (ev) => {
    ev.preventDefault();
    cam.dist = Math.min(Math.max(cam.dist * Math.exp(ev.deltaY * 0.001), R.extent * 0.2), R.extent * 20);
    scheduleDraw();
  }, { passive: false });

  // ---------- plan and simulation playback ----------
  const plan = R.plan;
  const track = plan || sim;
  let playing = false, planTime = 0, lastFrame = null;
  // the last simulation frame at or before `t`
  function simAt(t) {
    let k = 0;
    while (k < sim.t.length - 1 && sim.t[k + 1] <= t) k++;
    return k;
  }
  const TIP_COLOURS = ["#e41a1c", "#4daf4a", "#377eb8"];
  function planAt(t) {
    const ts = plan.t;
    let k = 0;
    while (k < ts.length - 2 && ts[k + 1] < t) k++;
    const a = ts[k], b = ts[Math.min(k + 1, ts.length - 1)];
    const w = b > a ? Math.min(Math.max((t - a) / (b - a), 0), 1) : 0;
    const qa = plan.q[k], qb = plan.q[Math.min(k + 1, ts.length - 1)];
    return qa.map((v, i) => v + w * (qb[i] - v));
  }
  function drawPlot() {
    const c = document.getElementById("plot");
    const g = c.getContext("2d");
    const dpr = window.devicePixelRatio || 1;
    [c.width, c.height] = [Math.round(c.clientWidth * dpr), Math.round(c.clientHeight * dpr)];
    const [W, H] = [c.width, c.height];
    const pad = { l: 48 * dpr, r: 8 * dpr, t: 8 * dpr, b: 26 * dpr };
    const T = track.t[track.t.length - 1] || 1;
    // a plan's tendon shortenings, or a simulation's tip x, y, z (mm)
    const rows = plan ? plan.tendons : sim.tip;
    const series = plan ? R.tendons.map((t) => t.colour) : TIP_COLOURS;
    let lo = Infinity, hi = -Infinity;
    for (const row of rows) for (const v of row) [lo, hi] = [Math.min(lo, v), Math.max(hi, v)];
    if (!(hi > lo)) [lo, hi] = [lo - 1, hi + 1];
    const X = (t) => pad.l + ((W - pad.l - pad.r) * t) / T;
    const Y = (v) => H - pad.b - ((H - pad.t - pad.b) * (v - lo)) / (hi - lo);
    g.fillStyle = "#fff";
    g.fillRect(0, 0, W, H);
    g.strokeStyle = "#999";
    g.strokeRect(pad.l, pad.t, W - pad.l - pad.r, H - pad.t - pad.b);
    g.fillStyle = "#333";
    g.font = `${11 * dpr}px sans-serif`;
    g.fillText(`${fmt(hi, 2)} mm`, 2, pad.t + 10 * dpr);
    g.fillText(`${fmt(lo, 2)} mm`, 2, H - pad.b);
    g.fillText("0 s", pad.l, H - 8 * dpr);
    g.fillText(`time (s): ${fmt(T, 2)}`, W - pad.r - 90 * dpr, H - 8 * dpr);
    series.forEach((colour, k) => {
      g.strokeStyle = colour;
      g.lineWidth = 1.5 * dpr;
      g.setLineDash(k % 2 ? [5 * dpr, 3 * dpr] : []);
      g.beginPath();
      track.t.forEach((t, i) => (i ? g.lineTo(X(t), Y(rows[i][k])) : g.moveTo(X(t), Y(rows[i][k]))));
      g.stroke();
    });
    g.setLineDash([]);
    g.strokeStyle = "#000";
    g.beginPath();
    g.moveTo(X(planTime), pad.t);
    g.lineTo(X(planTime), H - pad.b);
    g.stroke();
  }
  if (sim) {
    // the sliders, the tendons and the IK belong to the constant-curvature model: hidden
    document.querySelector("aside").hidden = true;
    document.body.classList.add("simulation");
    document.getElementById("hint").firstElementChild.nextSibling.textContent =
      "a simulation, played back from the backbones it computed \u00b7 drag: orbit \u00b7 shift-drag: pan \u00b7 wheel: zoom";
    document.getElementById("plot").setAttribute("aria-label", "tip position over time");
  }
  if (track) {
    document.getElementById("playback").hidden = false;
    const slider = document.getElementById("time");
    slider.max = track.t[track.t.length - 1];
    slider.step = slider.max / 1000 || 1e-3;
    const legend = document.getElementById("plot-legend");
    legend.innerHTML = plan
      ? R.tendons.map((t) => `<span style="color:${t.colour}">&#9632; ${t.label}</span>`).join(" ")
      : ["x", "y", "z"].map((c, k) => `<span style="color:${TIP_COLOURS[k]}">&#9632; tip ${c} (mm)</span>`).join(" ");
    const show = (t) => {
      planTime = t;
      slider.value = t;
      let readout = `${fmt(t, 3)} s`;
      if (plan) setQ(planAt(t));
      else {
        simFrame = simAt(t);
        readout += ` \u00b7 tip ${sim.tip[simFrame].map((v) => fmt(v, 1)).join(", ")} mm`;
        scheduleDraw();
      }
      document.getElementById("time-value").textContent = readout;
      drawPlot();
    };
    slider.addEventListener("input", () => {
      playing = false;
      stopIk();
      show(Number(slider.value));
    });
    document.getElementById("play").addEventListener("click", () => {
      stopIk();
      playing = !playing;
      if (playing && planTime >= Number(slider.max)) planTime = 0;
      lastFrame = null;
      scheduleDraw();
    });
    show(0);
    window.__showPlan = show;
  }

  // ---------- the loop ----------
  function scheduleDraw() {
    if (!pending) {
      pending = true;
      requestAnimationFrame(frame);
    }
  }
  function frame(now) {
    pending = false;
    if (ik.running && target) {
      for (let k = 0; k < 8 && ik.running; k++) ikStep();
      setQ(q);
    }
    if (playing && track) {
      const dt = lastFrame === null ? 0 : (now - lastFrame) / 1000;
      lastFrame = now;
      const T = track.t[track.t.length - 1];
      const t = Math.min(planTime + dt, T);
      if (t >= T) playing = false;
      window.__showPlan(t);
    }
    draw();
    if (ik.running || playing) scheduleDraw();
  }
  window.addEventListener("resize", scheduleDraw);

  // ---------- the scripting interface ----------
  window.ccrobot = {
    robot: R.name,
    labels: R.labels.slice(),
    tendonLabels: R.tendonLabels.slice(),
    tolerance: TOLERANCE,
    limits: limits.map((l) => l.slice()),
    center: R.center.slice(),
    straight: () => R.straight.slice(),
    randomConfiguration: randomInLimits,
    setConfiguration(z) {
      if (!Array.isArray(z) || z.length !== dof || !z.every(Number.isFinite)) {
        throw new TypeError(`setConfiguration takes ${dof} finite numbers (${R.labels.join(", ")})`);
      }
      stopIk();
      setQ(z);
      return q.slice();
    },
    configuration: () => q.slice(),
    tipPosition: () => evaluate().tip.p.slice(),
    tipRotation: () => evaluate().tip.q.slice(),
    tendonShortenings: () => evaluate().tendons.slice(),
    setTarget,
    target: () => (target ? target.slice() : null),
    reached: () => Boolean(target) && ik.reached && !ik.running,
    moving: () => ik.running,
    playing: () => playing,
    time: () => planTime,
    simulation: Boolean(sim),
    simulationTip: () => (sim ? sim.tip[simFrame].slice() : null),
    withinLimits: () => withinLimits(q),
    screenPosition(p) {
      const s = screen(p), dpr = window.devicePixelRatio || 1;
      const r = canvas.getBoundingClientRect();
      return [r.left + s.x / dpr, r.top + s.y / dpr];
    },
    generated: { fk: robot_fk, ikJacobian: robot_ik_jacobian, tendons: robot_tendons, backbone: robot_backbone, disks: robot_disks },
  };
  setQ(q);
  // without a plan, the target starts at the tip, ready to be dragged
  if (!track) setTarget(evaluate().tip.p);
})();
