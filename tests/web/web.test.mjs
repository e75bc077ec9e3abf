// Headless-browser test of the web build: Debian's chromium (never a downloaded
// browser) driven by playwright-core, SwiftShader for WebGL2. Serves web/ on
// 127.0.0.1, opens a lesson by its hash link, asserts that the canvas drew real
// (non-blank) pixels, follows a hash link to another lesson and asserts the view
// changed. Screenshots are kept under target/web-test/.
import { test } from "node:test";
import assert from "node:assert/strict";
import { spawn, execSync } from "node:child_process";
import { mkdirSync, existsSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, "../..");
const out = path.join(root, "target", "web-test");
mkdirSync(out, { recursive: true });

function chromiumPath() {
  for (const name of ["chromium", "chromium-browser"]) {
    try {
      return execSync(`command -v ${name}`, { encoding: "utf8" }).trim();
    } catch {}
  }
  throw new Error("Debian's chromium is not installed (apt-get install chromium)");
}

async function serve(port) {
  const server = spawn("python3", ["-m", "http.server", "--bind", "127.0.0.1", "--directory",
    path.join(root, "web"), String(port)], { stdio: "ignore" });
  for (let i = 0; i < 50; i++) {
    try {
      const r = await fetch(`http://127.0.0.1:${port}/index.html`);
      if (r.ok) return server;
    } catch {}
    await new Promise((r) => setTimeout(r, 100));
  }
  server.kill();
  throw new Error("http.server did not start");
}

/** Fraction of pixels that differ from the most common colour, and the PNG itself. */
async function canvasStats(page) {
  return await page.evaluate(() => {
    const c = document.getElementById("steradian_canvas");
    const off = document.createElement("canvas");
    off.width = c.width; off.height = c.height;
    const g = off.getContext("2d");
    g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, off.width, off.height).data;
    const counts = new Map();
    for (let i = 0; i < d.length; i += 16) {
      const k = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
      counts.set(k, (counts.get(k) || 0) + 1);
    }
    let top = 0;
    for (const v of counts.values()) top = Math.max(top, v);
    const total = d.length / 16;
    return { colours: counts.size, nonBackground: 1 - top / total, width: off.width, height: off.height };
  });
}

test("the web app draws, follows hash links and changes the view", { timeout: 180_000 }, async () => {
  assert.ok(existsSync(path.join(root, "web", "pkg", "steradian_app_bg.wasm")),
    "web/pkg is missing: run scripts/build_web.sh first");
  const port = 8000 + Math.floor(Math.random() * 900);
  const server = await serve(port);
  const browser = await chromium.launch({
    executablePath: chromiumPath(),
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--use-gl=swiftshader",
      "--enable-unsafe-swiftshader", "--disable-background-networking",
      "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic"],
  });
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
      `the canvas stayed blank: ${JSON.stringify(first)}\n${logs.join("\n")}`);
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
    let second;
    for (let i = 0; i < 40; i++) {
      await page.waitForTimeout(250);
      second = await canvasStats(page);
      if (Math.abs(second.nonBackground - first.nonBackground) > 0.005 ||
          Math.abs(second.colours - first.colours) > 20) break;
    }
    await page.screenshot({ path: path.join(out, "web-solid-angle.png") });
    assert.equal(await page.evaluate(() => location.hash), "#solid-angle", "hash kept");
    assert.ok(Math.abs(second.nonBackground - first.nonBackground) > 0.005 ||
      Math.abs(second.colours - first.colours) > 20,
      `the view did not change: ${JSON.stringify(first)} vs ${JSON.stringify(second)}`);
  } finally {
    await browser.close();
    server.kill();
  }
});
