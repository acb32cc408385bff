// The page of `ccrobot view` in a real browser: Debian's headless Chromium driven by
// playwright-core (which never downloads a browser). For three layouts (the paper robot,
// the Snake, the LWR4 arm carrying a TDCR) it checks the page's generated kinematics against
// the library (`ccrobot fk`, `jacobian`, `tendons`, `frames` at random configurations, 1e-9
// mm), moves a slider, drags the IK target to a reachable point, plays a plan and a
// simulation (`ccrobot simulate --json`, its tips frame by frame), and saves a screenshot
// that must not be blank; the page must log no error.
//
// Run: CCROBOT=target/debug/ccrobot node --test planners/cli/tests/browser/view.test.mjs
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdirSync, writeFileSync, statSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { chromium } from "playwright-core";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../../../..");
const ccrobot = process.env.CCROBOT ? resolve(process.env.CCROBOT) : join(root, "target/debug/ccrobot");
const out = join(root, "target/view-test");
mkdirSync(out, { recursive: true });

const ROBOTS = [
  { name: "paper", robot: [] },
  { name: "snake", robot: ["--robot", join(root, "cc-robot/robots/snake.toml")] },
  { name: "lwr4_tdcr", robot: ["--robot", "lwr4_tdcr"] },
];
const RANDOM_CONFIGURATIONS = 12;

function run(args) {
  return execFileSync(ccrobot, args, { encoding: "utf8" });
}
const json = (args) => JSON.parse(run([...args, "--json"]));
const csv = (q) => q.map((v) => v.toPrecision(17)).join(",");

function close(a, b, tol, what) {
  assert.equal(a.length, b.length, `${what}: ${a.length} numbers, expected ${b.length}`);
  for (let i = 0; i < a.length; i++) {
    const err = Math.abs(a[i] - b[i]);
    assert.ok(err <= tol * (1 + Math.abs(b[i])), `${what}[${i}]: page ${a[i]}, library ${b[i]} (off by ${err})`);
  }
}

let browser;
before(async () => {
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run"],
  });
});
after(async () => {
  await browser?.close();
});

// opens a page written by `ccrobot view`, recording everything it logs as an error
async function open(file) {
  const page = await browser.newPage({ viewport: { width: 1200, height: 760 } });
  const errors = [];
  page.on("console", (m) => {
    if (m.type() === "error" || m.type() === "warning") errors.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
  page.on("request", (r) => {
    if (!r.url().startsWith("file:")) errors.push(`network request: ${r.url()}`);
  });
  // a seeded Math.random (mulberry32): the random configurations the test asks for are the
  // same in every run, so a result does not depend on the draw
  await page.addInitScript(() => {
    let state = 0x9e3779b9;
    Math.random = () => {
      state = (state + 0x6d2b79f5) | 0;
      let t = Math.imul(state ^ (state >>> 15), 1 | state);
      t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
      return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
    };
  });
  const started = performance.now();
  await page.goto(pathToFileURL(file).href);
  await page.waitForFunction(() => window.ccrobot !== undefined);
  const loadMs = performance.now() - started;
  return { page, errors, loadMs };
}

// how many pixels of the 3-D canvas differ from its background, and in how many colours
async function canvasInk(page, id) {
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const [r0, g0, b0] = [d[0], d[1], d[2]];
    let ink = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - r0) + Math.abs(d[i + 1] - g0) + Math.abs(d[i + 2] - b0) > 30) {
        ink++;
        colours.add((d[i] >> 4) * 256 + (d[i + 1] >> 4) * 16 + (d[i + 2] >> 4));
      }
    }
    return { fraction: ink / (d.length / 4), colours: colours.size };
  }, id);
}

const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

for (const { name, robot } of ROBOTS) {
  test(`the page of ${name}`, async () => {
    const file = join(out, `${name}.html`);
    run(["view", ...robot, "--out", file]);
    const size = statSync(file).size;
    const { page, errors, loadMs } = await open(file);
    console.log(`${name}: page ${(size / 1000).toFixed(0)} kB, ready in ${loadMs.toFixed(0)} ms`);
    assert.ok(loadMs < 1000, `the page took ${loadMs} ms to load`);

    // the generated kinematics against the library at random configurations
    for (let k = 0; k < RANDOM_CONFIGURATIONS; k++) {
      const q = k === 0 ? await page.evaluate(() => ccrobot.straight()) : await page.evaluate(() => ccrobot.randomConfiguration());
      const got = await page.evaluate((q) => {
        const g = ccrobot.generated;
        return { fk: g.fk(q), tendons: g.tendons(q), backbone: g.backbone(q) };
      }, q);
      const fk = json(["fk", ...robot, "--q", csv(q)]);
      close(got.fk, fk.dual_quaternion, 1e-12, `${name} fk at ${q}`);
      const tendons = json(["tendons", ...robot, "--q", csv(q)]).shortening.flat();
      close(got.tendons, tendons, 1e-12, `${name} tendons`);
      // the frames the page draws on the sections: 25 evenly spaced per section, s = 0 dropped
      const frames = json(["frames", ...robot, "--q", csv(q), "--points", "25"]).frames.filter((f) => f.s > 0);
      const drawn = await page.evaluate(
        ({ b }) => {
          const layout = JSON.parse(document.getElementById("robot-data").textContent).layout;
          const p = [];
          layout.forEach((l, k) => {
            if (l.kind !== "section") return;
            const o = 8 * k, [w, x, y, z, dw, dx, dy, dz] = b.slice(o, o + 8);
            p.push([2 * (-dw * x + dx * w - dy * z + dz * y), 2 * (-dw * y + dy * w - dz * x + dx * z), 2 * (-dw * z + dz * w - dx * y + dy * x)]);
          });
          return p;
        },
        { b: got.backbone },
      );
      assert.equal(drawn.length, frames.length);
      drawn.forEach((p, i) => close(p, frames[i].position, 1e-12, `${name} backbone point ${i}`));
      // the Jacobian of the page's IK: every section in bending vectors
      const z = await page.evaluate((q) => {
        const R = JSON.parse(document.getElementById("robot-data").textContent);
        const z = q.slice();
        for (const s of R.sections) {
          if (s.polar) [z[s.bend[0]], z[s.bend[1]]] = [q[s.bend[0]] * Math.cos(q[s.bend[1]]), q[s.bend[0]] * Math.sin(q[s.bend[1]])];
        }
        return z;
      }, q);
      const jac = json(["jacobian", ...robot, "--coords", "uv", "--q", csv(z)]).jacobian.flat();
      const pageJac = await page.evaluate((z) => ccrobot.generated.ikJacobian(z), z);
      close(pageJac, jac, 1e-12, `${name} IK Jacobian`);
    }

    // a slider moves the robot, and the tip the page shows is the library's
    const slider = page.locator("#sliders input[type=range]").first();
    const [lo, hi] = (await page.evaluate(() => ccrobot.limits))[0];
    await slider.fill(String(lo + 0.7 * (hi - lo)));
    const q = await page.evaluate(() => ccrobot.configuration());
    assert.ok(Math.abs(q[0] - (lo + 0.7 * (hi - lo))) < 1e-9 * (1 + Math.abs(hi)), `the slider set q[0] = ${q[0]}`);
    const tip = await page.evaluate(() => ccrobot.tipPosition());
    close(tip, json(["fk", ...robot, "--q", csv(q)]).position, 1e-12, `${name} tip after the slider`);
    const shown = (await page.locator("#tip").textContent()).split(",").map(Number);
    shown.forEach((v, i) => assert.ok(Math.abs(v - tip[i]) < 1e-3, `the page shows ${shown}, the tip is ${tip}`));

    // drag the target to a reachable point: first at the tip of a configuration 60% of the
    // way from straight to a random one, then dragged on the screen
    const goal = await page.evaluate(() => {
      const s = ccrobot.straight(), r = ccrobot.randomConfiguration();
      return s.map((v, i) => v + 0.6 * (r[i] - v));
    });
    const first = json(["fk", ...robot, "--q", csv(goal)]).position;
    await page.evaluate((p) => ccrobot.setTarget(p), first);
    await page.waitForFunction(() => !ccrobot.moving(), null, { timeout: 20000 });
    assert.ok(await page.evaluate(() => ccrobot.reached()), `${name}: the IK did not reach ${first}`);
    // 20 pixels towards the middle of the straight robot, so that the point stays reachable
    const [sx, sy] = await page.evaluate((p) => ccrobot.screenPosition(p), first);
    const [cx, cy] = await page.evaluate(() => ccrobot.screenPosition(ccrobot.center));
    const [ux, uy] = [(cx - sx) / Math.hypot(cx - sx, cy - sy), (cy - sy) / Math.hypot(cx - sx, cy - sy)];
    await page.mouse.move(sx, sy);
    await page.mouse.down();
    for (let k = 1; k <= 5; k++) await page.mouse.move(sx + 4 * k * ux, sy + 4 * k * uy);
    await page.mouse.up();
    const dragged = await page.evaluate(() => ccrobot.target());
    assert.ok(distance(dragged, first) > 1, `${name}: dragging did not move the target (${dragged})`);
    await page.waitForFunction(() => !ccrobot.moving(), null, { timeout: 20000 });
    const end = await page.evaluate(() => ({ tip: ccrobot.tipPosition(), reached: ccrobot.reached(), within: ccrobot.withinLimits(), q: ccrobot.configuration() }));
    assert.ok(end.reached, `${name}: the dragged target ${dragged} was not reached (tip ${end.tip})`);
    assert.ok(distance(end.tip, dragged) < 0.1, `${name}: the tip ends ${distance(end.tip, dragged)} mm from the target`);
    assert.ok(end.within, `${name}: the IK left the limits: ${end.q}`);
    close(end.tip, json(["fk", ...robot, "--q", csv(end.q)]).position, 1e-12, `${name} tip after the IK`);

    // the book's picture (UPDATE_GENERATED=1 rewrites it): a fixed bend, the target reached
    if (name === "paper" && process.env.UPDATE_GENERATED) {
      await page.evaluate(() => ccrobot.setConfiguration([0.9, 0.7, 1.1, -1.6]));
      await page.evaluate((p) => ccrobot.setTarget(p), json(["fk", "--q", "0.8,0.9,1.3,-1.2"]).position);
      await page.waitForFunction(() => !ccrobot.moving(), null, { timeout: 20000 });
      await page.screenshot({ path: join(root, "book/src/images/view-paper.png") });
    }

    // not blank
    const ink = await canvasInk(page, "view");
    assert.ok(ink.fraction > 0.01 && ink.colours > 20, `${name}: the picture looks blank (${JSON.stringify(ink)})`);
    const shot = join(out, `${name}.png`);
    await page.screenshot({ path: shot });
    assert.ok(statSync(shot).size > 20000, "the screenshot is too small to show a robot");
    assert.deepEqual(errors, [], `${name}: the page logged errors`);
    await page.close();
  });
}

test("plan playback, with a scene", async () => {
  const plan = json(["plan", "--target", "300,100,800", "--steps", "40", "--out", join(out, "plan")]);
  const planFile = join(out, "plan.json");
  writeFileSync(planFile, JSON.stringify(plan));
  const file = join(out, "paper-plan.html");
  run(["view", "--plan", planFile, "--scene", join(root, "cc-robot/scenes/ball.toml"), "--out", file]);
  const { page, errors } = await open(file);
  assert.ok(await page.locator("#playback").isVisible(), "the playback controls are hidden");
  const T = plan.t[plan.t.length - 1];
  await page.locator("#time").fill(String(T));
  close(await page.evaluate(() => ccrobot.configuration()), plan.q[plan.q.length - 1], 1e-12, "the configuration at the end of the plan");
  await page.locator("#time").fill("0");
  await page.click("#play");
  await page.waitForFunction(() => ccrobot.time() > 0, null, { timeout: 5000 });
  const plot = await canvasInk(page, "plot");
  assert.ok(plot.fraction > 0.005, `the tendon plot looks blank (${JSON.stringify(plot)})`);
  await page.waitForFunction(() => !ccrobot.playing(), null, { timeout: 10000 });
  assert.equal(await page.evaluate(() => ccrobot.time()), T, "playing stopped before the end");
  close(await page.evaluate(() => ccrobot.configuration()), plan.q[plan.q.length - 1], 1e-9, "the configuration after playing");
  await page.screenshot({ path: join(out, "paper-plan.png") });
  assert.deepEqual(errors, [], "the page logged errors");
  await page.close();
});

test("simulation playback", async () => {
  // the steel rod bent by a tip force and let go: 0.3 s in steps of 5 ms, 61 frames
  const dir = join(out, "simulation");
  mkdirSync(dir, { recursive: true });
  const robot = join(root, "cc-robot/robots/sorosim_steel.toml");
  const scenario = join(dir, "scenario.toml");
  writeFileSync(
    scenario,
    `robot = ${JSON.stringify(robot)}\nduration = 0.3\ndt = 0.005\nnodes = 11\ngravity = [-9.81, 0, 0]\n` +
      "damping = { ratio = 0.004 }\n[[loads]]\nat = 600\nforce = [0.1, 0, 0]\nuntil = 0.0\n",
  );
  const sim = json(["simulate", scenario, "--out", dir]);
  assert.equal(sim.converged, true);
  const simFile = join(dir, "simulation.json");
  writeFileSync(simFile, JSON.stringify(sim));
  const file = join(dir, "rod-simulation.html");
  run(["view", "--robot", robot, "--simulation", simFile, "--out", file]);
  const { page, errors } = await open(file);
  assert.ok(await page.locator("#playback").isVisible(), "the playback controls are hidden");
  assert.ok(await page.evaluate(() => ccrobot.simulation), "the page is not in simulation mode");
  assert.ok(!(await page.locator("aside").isVisible()), "the constant-curvature panel is shown");
  const frames = sim.playback.t.length;
  assert.equal(frames, 61);
  // the frame shown is the last at or before the slider's time (the slider rounds to its
  // step), its tip the simulation's own tip at that frame's time
  for (const k of [0, 17, frames - 1]) {
    await page.locator("#time").fill(String(sim.playback.t[k]));
    const t = await page.evaluate(() => ccrobot.time());
    const shown = sim.playback.t.findLastIndex((f) => f <= t);
    assert.ok(Math.abs(shown - k) <= 1, `time ${t}: frame ${shown} shown for frame ${k}`);
    const tip = sim.tip[sim.t.indexOf(sim.playback.t[shown])];
    close(await page.evaluate(() => ccrobot.simulationTip()), tip, 1e-12, `the tip at frame ${shown}`);
  }
  await page.locator("#time").fill("0");
  await page.click("#play");
  await page.waitForFunction(() => ccrobot.time() > 0, null, { timeout: 5000 });
  const plot = await canvasInk(page, "plot");
  assert.ok(plot.fraction > 0.005, `the tip plot looks blank (${JSON.stringify(plot)})`);
  await page.waitForFunction(() => !ccrobot.playing(), null, { timeout: 10000 });
  const shot = join(dir, "rod-simulation.png");
  await page.screenshot({ path: shot });
  assert.ok(statSync(shot).size > 20000, "the screenshot is too small to show a rod");
  assert.deepEqual(errors, [], "the page logged errors");
  await page.close();
});
