// What the browser test and the browser measurements share: Debian's chromium (never a
// downloaded browser) and a static server of web/ on 127.0.0.1.
import { spawn, execSync } from "node:child_process";
import path from "node:path";
import { fileURLToPath } from "node:url";

/** The repository root. */
export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");

/** The path of Debian's chromium. */
export function chromiumPath() {
  for (const name of ["chromium", "chromium-browser"]) {
    try {
      return execSync(`command -v ${name}`, { encoding: "utf8" }).trim();
    } catch {}
  }
  throw new Error("Debian's chromium is not installed (apt-get install chromium)");
}

/** Serves web/ on 127.0.0.1:`port`; resolves to the server process once it answers. */
export async function serve(port) {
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

/** Headless chromium drawing WebGL2 with SwiftShader (no GPU), with `extra` flags. */
export function launchChromium(chromium, extra = []) {
  return chromium.launch({
    executablePath: chromiumPath(),
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--use-gl=swiftshader",
      "--enable-unsafe-swiftshader", "--no-first-run", ...extra],
  });
}
