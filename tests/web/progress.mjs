// Measurement, not a test: how far a lesson's long run gets in the browser in a given
// time. Serves web/ (built by scripts/build_web.sh), opens `index.html?run#HASH` in
// Debian's headless chromium (SwiftShader, as the browser test), and prints the run's
// progress (`window.steradian.run_progress_json()`, the open lesson's fraction done)
// every 10 s, with the app's frames in those 10 s and the longest frame's own work.
//
//   node tests/web/progress.mjs [HASH] [SECONDS]     (default: estimator-race 60)
import { chromium } from "playwright-core";
import { serve, launchChromium } from "./browser.mjs";

const hash = process.argv[2] ?? "estimator-race";
const seconds = Number(process.argv[3] ?? 60);

const port = 8000 + Math.floor(Math.random() * 900);
const server = await serve(port);
const browser = await launchChromium(chromium);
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
