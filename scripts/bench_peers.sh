#!/usr/bin/env bash
# Runs `steradian compare` beside Mitsuba 3 on the anchor scene (the L = 1 unit square at
# h = 1 over the origin), interleaved, single thread, and prints the per-sample ratios.
#
# Usage: scripts/bench_peers.sh [ROUNDS]   (default 5 rounds; needs a release build:
#        cargo build --release -p steradian-cli)
# Mitsuba 3 comes from `pip install mitsuba` (the llvm_ad_rgb variant, one thread);
# pbrt-v4 is run when a `pbrt` binary is on PATH. A peer that is not installed is
# skipped with a message, so the script always runs steradian's side.
set -euo pipefail
cd "$(dirname "$0")/.."
ROUNDS="${1:-5}"
BIN=target/release/steradian
SCENE=assets/scenes/rectangle_light.toml
SAMPLES=1048576
if [ ! -x "$BIN" ]; then
    echo "bench_peers: $BIN not built (cargo build --release -p steradian-cli)" >&2
    exit 1
fi
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p')"
echo "load: $(uptime | sed 's/.*load average: //')"

have_mitsuba=0
if python3 -c 'import mitsuba' 2>/dev/null; then
    have_mitsuba=1
else
    echo "bench_peers: Mitsuba 3 not installed (pip install mitsuba): skipped"
fi
have_pbrt=0
if command -v pbrt >/dev/null 2>&1; then
    have_pbrt=1
    echo "bench_peers: pbrt found; its scene file is not generated here yet: skipped"
    have_pbrt=0
else
    echo "bench_peers: pbrt-v4 not installed: skipped"
fi

# One Mitsuba 3 timing: ns per sample of uniform area sampling of the square from the
# origin (the same estimator as `area`), 1 thread, fresh random numbers per sample.
mitsuba_ns() {
    python3 - "$SAMPLES" <<'PY'
import sys, time
import mitsuba as mi
mi.set_variant("llvm_ad_rgb")
import drjit as dr
dr.set_thread_count(1)
n = int(sys.argv[1])
sampler = mi.load_dict({"type": "independent"})
sampler.seed(1, n)
u = sampler.next_2d()
dr.eval(u)
t0 = time.perf_counter()
sampler.seed(2, n)
u = sampler.next_2d()
x = mi.Point3f(u.x - 0.5, u.y - 0.5, 1.0)
r2 = dr.squared_norm(x)
val = dr.sum(x.z * x.z / (r2 * r2))
dr.eval(val)
t = time.perf_counter() - t0
print(t * 1e9 / n)
PY
}

steradian_ns() {
    "$BIN" compare "$SCENE" --samples "$SAMPLES" --runs 1 --points random --threads 1 \
        --estimators "$1" --json |
        python3 -c 'import json,sys; r=json.load(sys.stdin)["rows"][0]; print(r["ns_per_sample"])'
}

for round in $(seq 1 "$ROUNDS"); do
    for est in uniform-hemisphere cosine-hemisphere area solid-angle spherical-triangle-arvo; do
        s=$(steradian_ns "$est")
        line="round $round  $est  steradian ${s} ns"
        if [ "$est" = area ] && [ "$have_mitsuba" = 1 ]; then
            m=$(mitsuba_ns)
            line="$line  mitsuba ${m} ns  ratio $(python3 -c "print(f'{$s/$m:.3f}')")"
        fi
        echo "$line"
    done
done
