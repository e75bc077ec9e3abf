#!/usr/bin/env bash
# Starts the desktop app under Xvfb (software Vulkan: lavapipe), takes a screenshot of
# the real X screen with ImageMagick, asserts it is not blank, and exits.
# Usage: scripts/desktop_smoke.sh [OUT_DIR]   (default target/ci)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-target/ci}
mkdir -p "$out"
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
DISPLAY=$display XDG_RUNTIME_DIR=$runtime target/debug/steradian-app --fresh --lesson solid_angle \
  --size 1280x800 >"$out/desktop-app.log" 2>&1 &
app=$!
shot="$out/desktop-window.png"
for _ in $(seq 1 60); do
  sleep 1
  kill -0 "$app" 2>/dev/null || { echo "the app exited early:"; cat "$out/desktop-app.log"; exit 1; }
  DISPLAY=$display /usr/bin/import -window root "$shot" 2>/dev/null || continue
  colours=$(/usr/bin/convert "$shot" -format %k info:)
  if [ "$colours" -gt 50 ]; then
    echo "desktop window screenshot: $shot ($colours colours)"
    exit 0
  fi
done
echo "the desktop window stayed blank (last screenshot $shot)"
exit 1
