#!/usr/bin/env bash
# Exactly what CI runs on the code: formatting, lints, all tests (unit, integration,
# doc tests), then one summary line "N passed, N failed" over every test binary.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=scripts/wasm_target.sh
. scripts/wasm_target.sh
ensure_wasm_target
# shellcheck source=scripts/lint_env.sh
. scripts/lint_env.sh
use_clippy_driver

# Property tests draw from a fixed seed so that a run is reproducible.
export PROPTEST_RNG_SEED=${PROPTEST_RNG_SEED:-20261213}

log=$(mktemp)
trap 'rm -f "$log"' EXIT

t0=$SECONDS
lap() { echo "== [$((SECONDS - t0)) s] $*"; }
lap "cargo fmt --check"
cargo fmt --all -- --check
# Every build below runs clippy-driver -D warnings on the workspace's crates
# (scripts/lint_env.sh): the lints of `cargo clippy --workspace --all-targets`, in the
# builds the tests then run.
lap "clippy + build, native: lib, bins, tests and examples, then the benches (-D warnings)"
# The default targets of `cargo test` (examples built as programs, as `cargo clippy`
# checks them; `--all-targets` would build them as test harnesses), then the benches.
cargo test --workspace --locked --no-run
cargo test --workspace --locked --benches --no-run
lap "clippy, wasm32: the core without threads"
cargo clippy --locked -p steradian --no-default-features --lib --target wasm32-unknown-unknown -- -D warnings
lap "clippy + web-profile build, wasm32: the web app (scripts/build_web.sh then finds it built)"
cargo build --profile web --locked --lib -p steradian-app --target wasm32-unknown-unknown
lap "cargo doc of the core and the CLI (-D warnings)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps -p steradian -p steradian-cli --locked
lap "the core packaged, and used from a crate outside the workspace (scripts/student_crate.sh)"
bash scripts/student_crate.sh
lap "cargo test (the core without default features: the web build's path)"
cargo test --locked -p steradian --no-default-features --lib
lap "cargo test --workspace (unit, integration, doc tests)"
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
