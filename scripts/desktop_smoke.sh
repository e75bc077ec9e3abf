#!/usr/bin/env bash
# Starts the desktop app under Xvfb (software Vulkan: lavapipe), takes a screenshot of
# the real X screen with ImageMagick while it runs, asserts it is not blank, and checks
# that the app then exits by itself with status 0 after writing its own PNG.
# Usage: scripts/desktop_smoke.sh [OUT_DIR]   (default target/ci)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-target/ci}
mkdir -p "$out"
# The same clippy-driver wrapper as scripts/check.sh, so that its build is reused.
# shellcheck source=scripts/lint_env.sh
. scripts/lint_env.sh
use_clippy_driver
# `cargo test --workspace` builds the app's binary for its integration tests, with the
# same features and profile: after scripts/check.sh this is a no-op, and a separate
# `cargo build` would rebuild much of the dependency tree with other features.
cargo test -q --workspace --locked --no-run
display=:$((90 + RANDOM % 9))
Xvfb "$display" -screen 0 1280x800x24 >/dev/null 2>&1 &
xvfb=$!
runtime=$(mktemp -d)
app=""
cleanup() {
  [ -n "$app" ] && kill "$app" 2>/dev/null || true
  kill "$xvfb" 2>/dev/null || true
  rm -rf "$runtime"
}
trap cleanup EXIT
sleep 1
# The app runs a fixed number of frames and exits by itself (status 0 once its own PNG
# of the window is written); the timeout is only a safety net.
DISPLAY=$display XDG_RUNTIME_DIR=$runtime timeout 300 target/debug/steradian-app --fresh \
  --lesson solid_angle --size 1280x800 --screenshot "$out/desktop-app.png" \
  --exit-after-frames 60 >"$out/desktop-app.log" 2>&1 &
app=$!
shot="$out/desktop-window.png"
colours=0
for _ in $(seq 1 240); do
  sleep 0.5
  kill -0 "$app" 2>/dev/null || break
  DISPLAY=$display /usr/bin/import -window root "$shot" 2>/dev/null || continue
  colours=$(/usr/bin/convert "$shot" -format %k info:)
  [ "$colours" -gt 50 ] && break
done
rc=0
wait "$app" || rc=$?
app=""
if [ "$rc" -ne 0 ]; then
  echo "the app exited with status $rc$([ "$rc" -eq 124 ] && echo ' (timed out)'):"
  cat "$out/desktop-app.log"
  exit 1
fi
if [ "$colours" -le 50 ]; then
  echo "no non-blank screenshot of the X screen while the app ran (last: $shot)"
  exit 1
fi
own=$(/usr/bin/convert "$out/desktop-app.png" -format %k info:)
if [ "$own" -le 50 ]; then
  echo "the app's own PNG is blank ($out/desktop-app.png, $own colours)"
  exit 1
fi
echo "desktop window screenshot: $shot ($colours colours); the app's PNG: $own colours; exit 0"
