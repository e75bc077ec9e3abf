#!/usr/bin/env bash
# Opens the desktop app in a real X window (Xvfb; software Vulkan via lavapipe) once per
# lesson, saves a PNG of each, and checks that each PNG exists and is not blank.
# Usage: scripts/screenshots.sh [OUT_DIR]   (default target/screenshots)
# Needs: xvfb, mesa-vulkan-drivers, libvulkan1 (apt); builds the app in release.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-target/screenshots}
mkdir -p "$out"
out=$(cd "$out" && pwd)

cargo build --release -p steradian-app --bin steradian-app
bin=target/release/steradian-app

display=:$((90 + RANDOM % 9))
Xvfb "$display" -screen 0 1280x800x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null || true' EXIT
sleep 1
runtime=$(mktemp -d)

lessons=(plane_angle solid_angle small_patch footprint spherical_patch irradiance theta_phi
  rectangle_light estimator_race failures)
status=0
for id in "${lessons[@]}"; do
  png="$out/$id.png"
  rm -f "$png"
  # Lessons that sample or compute are shown running (`--run`) after 90 frames, so that
  # the picture shows samples and curves, not the empty start state.
  extra=(--exit-after-frames 20)
  case $id in
    irradiance | rectangle_light | failures) extra=(--run --exit-after-frames 90) ;;
  esac
  DISPLAY=$display XDG_RUNTIME_DIR=$runtime "$bin" --fresh --lesson "$id" \
    --screenshot "$png" "${extra[@]}" --size 1280x800 >/dev/null 2>&1 &
  app=$!
  # The app exits by itself after the capture; under Xvfb + lavapipe the driver's
  # teardown can stall, so stop it once the PNG is there.
  for _ in $(seq 1 240); do
    [ -s "$png" ] && break
    kill -0 "$app" 2>/dev/null || break
    sleep 0.5
  done
  sleep 0.5
  kill "$app" 2>/dev/null || true
  wait "$app" 2>/dev/null || true
  if [ ! -s "$png" ]; then
    echo "FAIL $id: no screenshot"
    status=1
    continue
  fi
  echo "ok   $id -> $png"
done
rm -rf "$runtime"
exit "$status"
