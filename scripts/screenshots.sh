#!/usr/bin/env bash
# Opens the desktop app in a real X window (Xvfb; software Vulkan via lavapipe) once per
# lesson, saves a PNG of each, and checks that each PNG exists and is not blank. The
# window is 1920x1080 at UI scale 1.6 (a hall's projector; SCALE and SIZE override).
# Usage: scripts/screenshots.sh [OUT_DIR]   (default target/screenshots; STERADIAN_APP_BIN
# names a binary to use instead of building the release one)
# Needs: xvfb, mesa-vulkan-drivers, libvulkan1 (apt); builds the app in release.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-target/screenshots}
mkdir -p "$out"
out=$(cd "$out" && pwd)

# STERADIAN_APP_BIN: a binary built already (e.g. target/debug/steradian-app, which
# `cargo test` leaves), instead of the release build.
if [ -n "${STERADIAN_APP_BIN:-}" ]; then
  bin=$STERADIAN_APP_BIN
else
  cargo build --release -p steradian-app --bin steradian-app
  bin=target/release/steradian-app
fi

display=:$((90 + RANDOM % 9))
size=${SIZE:-1920x1080}
scale=${SCALE:-1.6}
Xvfb "$display" -screen 0 "${size}x24" >/dev/null 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null || true' EXIT
sleep 1
runtime=$(mktemp -d)

lessons=(plane_angle solid_angle small_patch footprint spherical_patch irradiance theta_phi
  rectangle_light estimator_race failures visibility picture)
status=0
for id in "${lessons[@]}"; do
  png="$out/$id.png"
  rm -f "$png"
  # Lessons that sample or compute are shown running (`--run`) after 90 frames, so that
  # the picture shows samples and curves, not the empty start state.
  extra=(--exit-after-frames 20)
  case $id in
    irradiance | rectangle_light | failures | visibility) extra=(--run --exit-after-frames 90) ;;
    # The picture's images take a few seconds: its run is shown after more frames.
    picture) extra=(--run --step 2 --exit-after-frames 400) ;;
    estimator_race) extra=(--run --exit-after-frames 400) ;;
  esac
  # `--export-dir exports`: the export rows show that folder, never this machine's paths.
  # The app exits by itself once the PNG is written (status 0) or cannot be (status 1,
  # one line on stderr); the timeout is only a safety net.
  log="$runtime/$id.log"
  rc=0
  DISPLAY=$display XDG_RUNTIME_DIR=$runtime timeout 300 "$bin" --fresh --lesson "$id" \
    --screenshot "$png" "${extra[@]}" --size "$size" --scale "$scale" --lang en \
    --export-dir exports \
    >"$log" 2>&1 || rc=$?
  if [ "$rc" -ne 0 ] || [ ! -s "$png" ]; then
    echo "FAIL $id: exit status $rc$([ "$rc" -eq 124 ] && echo ' (timed out)'): $(tail -n 1 "$log")"
    status=1
    continue
  fi
  echo "ok   $id -> $png"
done
rm -rf "$runtime"
exit "$status"
