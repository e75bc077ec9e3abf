#!/usr/bin/env bash
# Runs the estimator race (lesson 9: 4 estimators × 3 point sets, N up to 10^6, 16 runs,
# on the unit-square light) in the release app in a real X window (Xvfb; software Vulkan
# via lavapipe), waits until the app prints that the race is done, captures the window
# and crops it to the speed-vs-accuracy chart.
# Usage: scripts/race_chart.sh [OUT.png] [PRESET]
#   (default crates/steradian-app/docs/speed_vs_accuracy.png, and the race's own unit-square
#   scene; PRESET is an assets/scenes name, e.g. blocker, loaded with --preset)
# Needs: xvfb, mesa-vulkan-drivers, libvulkan1, imagemagick (apt); builds the app in release.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-crates/steradian-app/docs/speed_vs_accuracy.png}
preset=()
[ -n "${2:-}" ] && preset=(--preset "$2")
mkdir -p "$(dirname "$out")"

cargo build --release -p steradian-app --bin steradian-app
bin=target/release/steradian-app

display=:$((90 + RANDOM % 9))
Xvfb "$display" -screen 0 1280x800x24 >/dev/null 2>&1 &
xvfb=$!
runtime=$(mktemp -d)
log=$(mktemp)
app=
cleanup() {
  [ -n "$app" ] && kill "$app" 2>/dev/null || true
  kill "$xvfb" 2>/dev/null || true
  rm -rf "$runtime" "$log"
}
trap cleanup EXIT
sleep 1

# Step 3 of the lesson (index 2): the estimate and error charts above, the
# speed-vs-accuracy chart below at its largest.
DISPLAY=$display XDG_RUNTIME_DIR=$runtime "$bin" --fresh --lang en --lesson estimator_race --step 2 \
  --run --size 1280x800 "${preset[@]}" >"$log" 2>/dev/null &
app=$!
line=
for _ in $(seq 1 1200); do
  line=$(grep -m1 '^estimator race: done' "$log" || true)
  [ -n "$line" ] && break
  kill -0 "$app" 2>/dev/null || break
  sleep 0.5
done
if [ -z "$line" ]; then
  echo "FAIL: the race did not finish"
  exit 1
fi
echo "$line"
# A few more frames so that the last rows are drawn.
sleep 2
full=$(mktemp --suffix=.png)
/usr/bin/import -display "$display" -window root "$full"
geometry=$(sed -n 's/.*speed chart \([0-9]*x[0-9]*+[0-9]*+[0-9]*\) px.*/\1/p' <<<"$line")
legend=$(sed -n 's/.*legend \([0-9]*x[0-9]*+[0-9]*+[0-9]*\) px.*/\1/p' <<<"$line")
if [ -n "$geometry" ] && [ -n "$legend" ]; then
  # The legend (drawn above the charts, never over them) stacked on the speed chart.
  /usr/bin/convert \( "$full" -crop "$legend" +repage \) \( "$full" -crop "$geometry" +repage \) \
    -background black -append "$out"
elif [ -n "$geometry" ]; then
  /usr/bin/convert "$full" -crop "$geometry" +repage "$out"
else
  cp "$full" "$out"
fi
rm -f "$full"
[ -s "$out" ] || { echo "FAIL: no image"; exit 1; }
echo "ok   $out"
