#!/usr/bin/env bash
# Exactly what CI runs on the code: formatting, lints, all tests (unit, integration,
# doc tests), then one summary line "N passed, N failed" over every test binary.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=scripts/wasm_target.sh
. scripts/wasm_target.sh
ensure_wasm_target

# Property tests draw from a fixed seed so that a run is reproducible.
export PROPTEST_RNG_SEED=${PROPTEST_RNG_SEED:-20261213}

log=$(mktemp)
trap 'rm -f "$log"' EXIT

t0=$SECONDS
echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy (native, -D warnings)"
cargo clippy --workspace --all-targets --locked -- -D warnings
echo "== cargo clippy (wasm32: the core without threads, the web app)"
cargo clippy --locked -p steradian --no-default-features --lib --target wasm32-unknown-unknown -- -D warnings
cargo clippy --locked -p steradian-app --lib --target wasm32-unknown-unknown -- -D warnings
echo "== cargo doc (-D warnings)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --workspace --locked
echo "== cargo test (the core without default features: the web build's path)"
cargo test --locked -p steradian --no-default-features --lib
echo "== cargo test --workspace (unit, integration, doc tests)"
# Tests that skip (no GPU adapter, no Xvfb; never with CI=true) pass as far as cargo
# knows: each appends one line to this file, and the summary counts them as skipped.
skips="$log.skips"
: >"$skips"
export STERADIAN_SKIP_LOG=$skips
set +e
cargo test --workspace --locked 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
set -e
skipped_here=$(sort -u "$skips" | grep -c . || true)
rm -f "$skips"
summary=$(awk -v k="$skipped_here" '/^test result:/ {
    for (i = 1; i <= NF; i++) {
      if ($(i + 1) ~ /^passed/) p += $i
      if ($(i + 1) ~ /^failed/) f += $i
      if ($(i + 1) ~ /^ignored/) s += $i
    }
  } END { printf "%d passed, %d failed, %d skipped", p - k, f, s + k }' "$log")
echo "== checks took $((SECONDS - t0)) s"
echo "$summary"
exit "$status"
