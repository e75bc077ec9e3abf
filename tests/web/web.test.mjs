// Headless-browser test of the web build: Debian's chromium (never a downloaded
// browser) driven by playwright-core, SwiftShader for WebGL2. Serves web/ on
// 127.0.0.1, opens a lesson by its hash link, asserts that the canvas drew real
// (non-blank) pixels, follows a hash link to another lesson and asserts the view
// changed, and that Ctrl+= scales the app's UI rather than the page. Screenshots are
// kept under target/web-test/. A second test runs convergence
// studies inside the page's wasm module and compares every number, bit for bit, with the
// native CLI (`steradian converge --json --no-timing`) for the same inputs and seed. A
// third starts the estimator race (`?run`) and checks that the page keeps drawing frames
// while the race runs in time slices; a fourth does the same with the picture lesson
// (`#picture`), whose exact and Monte Carlo images are computed in time slices, and a
// fifth with the visibility lesson (`#visibility`), which samples a few directions a frame.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execSync } from "node:child_process";
import { mkdirSync, existsSync, readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { inflateSync } from "node:zlib";
import { chromium } from "playwright-core";
import { serve, launchChromium } from "./browser.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, "../..");
const out = path.join(root, "target", "web-test");
mkdirSync(out, { recursive: true });

/** Decodes an 8-bit RGB or RGBA PNG (what Chromium's screenshots are) into pixels. */
function decodePng(buf) {
  let pos = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString("ascii", pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === "IHDR") {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      assert.equal(data[8], 8, "8-bit PNG");
      channels = { 2: 3, 6: 4 }[data[9]];
      assert.ok(channels, `colour type ${data[9]}`);
    } else if (type === "IDAT") {
      idat.push(data);
    }
    pos += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const px = Buffer.alloc(stride * height);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? px[y * stride + x - channels] : 0;
      const b = y > 0 ? px[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? px[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (f === 1) v += a;
      else if (f === 2) v += b;
      else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      px[y * stride + x] = v & 255;
    }
  }
  return { width, height, channels, px };
}

/** Colour statistics of a screenshot: distinct colours and the share of pixels that
 *  differ from the most common one (a blank page has 1 colour and share 0). */
function stats(png) {
  const { width, height, channels, px } = decodePng(png);
  const counts = new Map();
  for (let i = 0; i < width * height; i += 3) {
    const o = i * channels;
    const k = (px[o] << 16) | (px[o + 1] << 8) | px[o + 2];
    counts.set(k, (counts.get(k) || 0) + 1);
  }
  let top = 0;
  for (const v of counts.values()) top = Math.max(top, v);
  const total = Math.ceil((width * height) / 3);
  return { colours: counts.size, nonBackground: 1 - top / total, pixels: px };
}

async function canvasStats(page) {
  return stats(await page.screenshot());
}

/** Screenshots every 250 ms (at most 10 s) until more than 1 % of a sample of the bytes
 * differ from `before`; returns the last stats and how many bytes differ in all. */
async function waitForChange(page, before) {
  let after;
  for (let i = 0; i < 40; i++) {
    await page.waitForTimeout(250);
    after = await canvasStats(page);
    let diff = 0;
    for (let k = 0; k < before.pixels.length; k += 97) if (before.pixels[k] !== after.pixels[k]) diff++;
    if (diff > before.pixels.length / 97 * 0.01) break;
  }
  let changed = 0;
  for (let i = 0; i < before.pixels.length; i++) if (before.pixels[i] !== after.pixels[i]) changed++;
  return { after, changed };
}

test("the web app draws, follows hash links and changes the view", { timeout: 180_000 }, async () => {
  assert.ok(existsSync(path.join(root, "web", "pkg", "steradian_app_bg.wasm")),
    "web/pkg is missing: run scripts/build_web.sh first");
  const port = 8000 + Math.floor(Math.random() * 900);
  const server = await serve(port);
  const browser = await launchChromium(chromium, ["--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--disable-quic"]);
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    const logs = [];
    page.on("console", (m) => logs.push(`${m.type()}: ${m.text()}`));
    page.on("pageerror", (e) => logs.push(`pageerror: ${e}`));
    const t0 = Date.now();
    await page.goto(`http://127.0.0.1:${port}/index.html#plane-angle`);
    // Wait until the canvas shows more than a background colour.
    let first;
    for (let i = 0; i < 120; i++) {
      first = await canvasStats(page);
      if (first.nonBackground > 0.02 && first.colours > 20) break;
      await page.waitForTimeout(250);
    }
    const firstFrameMs = Date.now() - t0;
    await page.screenshot({ path: path.join(out, "web-plane-angle.png") });
    assert.ok(first.nonBackground > 0.02 && first.colours > 20,
      `the canvas stayed blank: ${first.colours} colours, ${first.nonBackground} non-background\n${logs.join("\n")}`);
    console.log(`first non-blank frame after ${firstFrameMs} ms`);

    // Follow a hash link to the solid-angle lesson, as a student's bookmark would.
    await page.evaluate(() => {
      const a = document.createElement("a");
      a.href = "#solid-angle";
      a.id = "test-link";
      a.textContent = "solid angle";
      a.style.position = "absolute";
      a.style.left = "0"; a.style.top = "0"; a.style.zIndex = "10";
      document.body.appendChild(a);
    });
    await page.click("#test-link");
    const { after: second, changed } = await waitForChange(page, first);
    await page.screenshot({ path: path.join(out, "web-solid-angle.png") });
    assert.equal(await page.evaluate(() => location.hash), "#solid-angle", "hash kept");
    assert.ok(changed > first.pixels.length * 0.01,
      `the view did not change: ${changed} of ${first.pixels.length} bytes differ`);

    // Lesson 11 by its hash: the visibility lesson opens and draws its own view.
    await page.evaluate(() => { location.hash = "#visibility"; });
    const { changed: moved } = await waitForChange(page, second);
    await page.screenshot({ path: path.join(out, "web-visibility.png") });
    assert.ok(moved > second.pixels.length * 0.01,
      `#visibility did not change the view: ${moved} of ${second.pixels.length} bytes differ`);

    // Ctrl+= scales the app's UI (egui's zoom), not the page: the view changes while the
    // page's devicePixelRatio (which the browser's own zoom would change) stays.
    const dpr = await page.evaluate(() => window.devicePixelRatio);
    await page.mouse.click(640, 795); // the status line: focuses the canvas, clicks nothing
    await page.waitForTimeout(500);
    const before = await canvasStats(page);
    for (let i = 0; i < 3; i++) await page.keyboard.press("Control+Equal");
    const { changed: scaled } = await waitForChange(page, before);
    await page.screenshot({ path: path.join(out, "web-zoomed.png") });
    assert.ok(scaled > before.pixels.length * 0.01,
      `Ctrl+= did not change the view: ${scaled} of ${before.pixels.length} bytes differ`);
    assert.equal(await page.evaluate(() => window.devicePixelRatio), dpr,
      "the page itself was not zoomed");
    assert.ok(!logs.some((l) => l.startsWith("pageerror")), `no page errors\n${logs.join("\n")}`);
  } finally {
    await browser.close();
    server.kill();
  }
});

function cliPath() {
  for (const p of ["target/debug/steradian", "target/release/steradian"]) {
    const full = path.join(root, p);
    if (existsSync(full)) return full;
  }
  throw new Error("the native CLI is not built: run cargo build -p steradian-cli first");
}

/** Studies run both natively and in the browser: (scene, estimator, point set, N, runs, seed). */
const DETERMINISM_CASES = [
  ["rectangle_light.toml", "cosine-hemisphere", "random", 4096, 4, 1],
  ["rectangle_light.toml", "solid-angle", "sobol", 4096, 4, 2],
  ["rectangle_light.toml", "area", "jittered", 4096, 4, 3],
  ["rectangle_light.toml", "projected-solid-angle", "random", 1024, 2, 4],
  ["sphere_light.toml", "solid-angle", "random", 2048, 3, 5],
  ["disk_light.toml", "mis", "sobol", 2048, 3, 6],
  ["uniform_sky.toml", "theta-phi", "jittered", 2048, 3, 7],
  ["mixed.toml", "uniform-hemisphere", "random", 2048, 3, 8],
  ["small_triangle.toml", "spherical-triangle-arvo", "sobol", 2048, 3, 9],
  ["rectangle_light.toml", "quadrature-gauss", "grid", 4096, 1, 1],
  // Occlusion: shadow rays against the blocker, the nearest hit, overlapping lamps.
  ["blocker.toml", "area", "random", 2048, 3, 10],
  ["blocker.toml", "cosine-hemisphere", "sobol", 2048, 3, 11],
  ["blocker.toml", "projected-solid-angle", "random", 1024, 2, 12],
  ["two_lamps.toml", "solid-angle", "jittered", 1024, 2, 13],
  ["lamp_under_sky.toml", "mis", "random", 1024, 2, 14],
];

test("wasm and native give bit-identical convergence studies", { timeout: 180_000 }, async () => {
  const cli = cliPath();
  const port = 8000 + Math.floor(Math.random() * 900);
  const server = await serve(port);
  const browser = await launchChromium(chromium);
  try {
    const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
    await page.goto(`http://127.0.0.1:${port}/index.html`);
    await page.waitForFunction(() => window.steradian && window.steradian.converge_json,
      null, { timeout: 60_000 });
    let compared = 0;
    const mismatches = [];
    for (const [file, estimator, points, samples, runs, seed] of DETERMINISM_CASES) {
      const scenePath = path.join(root, "assets", "scenes", file);
      const native = JSON.parse(execSync(
        `"${cli}" converge "${scenePath}" --estimator ${estimator} ` +
        (points === "grid" ? "" : `--points ${points} `) +
        `--samples ${samples} --runs ${runs} --seed ${seed} --json --no-timing`,
        { encoding: "utf8" }));
      const text = readFileSync(scenePath, "utf8");
      const web = JSON.parse(await page.evaluate(
        (a) => window.steradian.converge_json(...a),
        [text, estimator, points === "grid" ? "random" : points, samples, runs, seed]));
      const what = `${file} ${estimator} ${points} N=${samples} runs=${runs} seed=${seed}`;
      assert.equal(web.estimator, native.estimator, what);
      assert.equal(web.points, native.points, what);
      const check = (where, a, b) => {
        compared++;
        if (!Object.is(a, b)) mismatches.push(`${what}: ${where} = ${a} (wasm) vs ${b} (native)`);
      };
      check("reference", web.reference, native.reference);
      check("slope", web.slope, native.slope);
      assert.equal(web.rows.length, native.rows.length, `${what}: rows`);
      for (let i = 0; i < native.rows.length; i++) {
        for (const key of ["samples", "mean", "std_error", "rmse", "rel_rmse", "nonfinite"]) {
          check(`rows[${i}].${key}`, web.rows[i][key], native.rows[i][key]);
        }
      }
    }
    assert.deepEqual(mismatches, [], `${mismatches.length} of ${compared} numbers differ`);
    console.log(`wasm = native, bit for bit: ${compared} numbers in ${DETERMINISM_CASES.length} studies`);
  } finally {
    await browser.close();
    server.kill();
  }
});

/** Opens `hash` with `?run` (the desktop's --run) and checks that the page keeps drawing
 * frames while the lesson's run goes on in time slices, and that its view changes;
 * `prepare(page)`, if given, acts on the page once it draws (e.g. to go to a later step). */
async function runsInSlices(hash, what, prepare) {
  const port = 8000 + Math.floor(Math.random() * 900);
  const server = await serve(port);
  const browser = await launchChromium(chromium);
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    const logs = [];
    page.on("pageerror", (e) => logs.push(`pageerror: ${e}`));
    await page.goto(`http://127.0.0.1:${port}/index.html?run#${hash}`);
    let first;
    for (let i = 0; i < 120; i++) {
      first = await canvasStats(page);
      if (first.nonBackground > 0.02 && first.colours > 20) break;
      await page.waitForTimeout(250);
    }
    assert.ok(first.nonBackground > 0.02, `the ${what} lesson stayed blank\n${logs.join("\n")}`);
    if (prepare) {
      await prepare(page);
      await page.waitForTimeout(1500);
      first = await canvasStats(page);
    }
    // While the run goes on, the page keeps answering: animation frames keep coming, and
    // no frame's own work (the app's ui pass: the run's time slice and the layout) waits
    // on the computation. The browser's drawing is left out of the work figure:
    // SwiftShader draws a 1280×800 frame of any lesson in 0.3–0.7 s on two cores.
    await page.evaluate(() => window.steradian.frame_work_reset());
    const gaps = await page.evaluate(() => new Promise((done) => {
      const t = [];
      const tick = (now) => {
        t.push(now);
        if (now - t[0] < 4000) requestAnimationFrame(tick);
        else done(t.slice(1).map((x, i) => x - t[i]));
      };
      requestAnimationFrame(tick);
    }));
    const work = JSON.parse(await page.evaluate(() => window.steradian.frame_work_json()));
    gaps.sort((a, b) => a - b);
    const median = gaps[Math.floor(gaps.length / 2)];
    const max = gaps[gaps.length - 1];
    console.log(`${what} running: ${gaps.length} animation frames in 4 s, median gap ${median.toFixed(1)} ms, max ${max.toFixed(1)} ms; ` +
      `the app's own work: ${work.frames} frames, longest ${work.max_ms.toFixed(1)} ms`);
    await page.screenshot({ path: path.join(out, `web-${hash}.png`) });
    const later = await canvasStats(page);
    let changed = 0;
    for (let i = 0; i < first.pixels.length; i++) if (first.pixels[i] !== later.pixels[i]) changed++;
    assert.ok(changed > 0, `the ${what}'s view did not change while it ran`);
    // The race (12 studies of 10^6 samples) and the picture (4 estimators over 256²
    // pixels) take minutes in wasm; each slice is 8 ms. A frame that waited on the run
    // would show seconds of work, and a frozen page no frames.
    assert.ok(work.frames >= 3, `only ${work.frames} app frames in 4 s: the page froze\n${logs.join("\n")}`);
    assert.ok(work.max_ms < 250, `a frame's own work took ${work.max_ms} ms: it waited on the ${what}`);
    assert.ok(max < 4000, `no animation frame for ${max} ms: the page froze`);
    assert.deepEqual(logs, [], "no page errors");
  } finally {
    await browser.close();
    server.kill();
  }
}

test("the race runs in time slices without freezing the page", { timeout: 180_000 }, async () => {
  await runsInSlices("estimator-race", "race");
});

test("the picture lesson computes its images in time slices without freezing the page", { timeout: 180_000 }, async () => {
  await runsInSlices("picture", "picture");
});

test("the visibility lesson samples with ?run without freezing the page", { timeout: 180_000 }, async () => {
  // Its first step shows the lamp only; step 4 (three PageDowns on) draws the sampled
  // directions, stopping at the nearest surface, and the points on the lamp with their
  // shadow rays, as the run takes them.
  await runsInSlices("visibility", "visibility lesson", async (page) => {
    await page.focus("#steradian_canvas");
    for (let i = 0; i < 3; i++) {
      await page.keyboard.press("PageDown");
      await page.waitForTimeout(300);
    }
  });
});
