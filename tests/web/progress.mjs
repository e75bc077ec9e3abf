// Measurement, not a test: how far a lesson's long run gets in the browser in a given
// time. Serves web/ (built by scripts/build_web.sh), opens `index.html?run#HASH` in
// Debian's headless chromium (SwiftShader, as the browser test), and prints the run's
// progress (`window.steradian.run_progress_json()`, the open lesson's fraction done)
// every 10 s, with the app's frames in those 10 s and the longest frame's own work.
//
//   node tests/web/progress.mjs [HASH] [SECONDS]     (default: estimator-race 60)
import { spawn, execSync } from "node:child_process";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, "../..");
const hash = process.argv[2] ?? "estimator-race";
const seconds = Number(process.argv[3] ?? 60);

function chromiumPath() {
  for (const name of ["chromium", "chromium-browser"]) {
    try {
      return execSync(`command -v ${name}`, { encoding: "utf8" }).trim();
    } catch {}
  }
  throw new Error("Debian's chromium is not installed (apt-get install chromium)");
}

const port = 8000 + Math.floor(Math.random() * 900);
const server = spawn("python3", ["-m", "http.server", "--bind", "127.0.0.1", "--directory",
  path.join(root, "web"), String(port)], { stdio: "ignore" });
for (let i = 0; i < 50; i++) {
  try {
    if ((await fetch(`http://127.0.0.1:${port}/index.html`)).ok) break;
  } catch {}
  await new Promise((r) => setTimeout(r, 100));
}
const browser = await chromium.launch({
  executablePath: chromiumPath(),
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--use-gl=swiftshader",
    "--enable-unsafe-swiftshader", "--no-first-run"],
});
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(`http://127.0.0.1:${port}/index.html?run#${hash}`);
  await page.waitForFunction(() => window.steradian && window.steradian.run_progress_json,
    null, { timeout: 60000 });
  await page.evaluate(() => window.steradian.frame_work_reset());
  const t0 = Date.now();
  let last = null;
  for (let t = 10; t <= seconds; t += 10) {
    await page.waitForTimeout(Math.max(0, t0 + t * 1000 - Date.now()));
    last = JSON.parse(await page.evaluate(() => window.steradian.run_progress_json()));
    const work = JSON.parse(await page.evaluate(() => window.steradian.frame_work_json()));
    const pct = last.progress === null ? "no run" : `${(100 * last.progress).toFixed(1)} %`;
    await page.evaluate(() => window.steradian.frame_work_reset());
    console.log(`${hash}: ${t} s: ${pct}; in the last 10 s ${work.frames} app frames, ` +
      `the longest frame's own work ${work.max_ms.toFixed(1)} ms`);
    if (last.progress !== null && last.progress >= 1) break;
  }
} finally {
  await browser.close();
  server.kill();
}
