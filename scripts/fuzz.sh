#!/usr/bin/env bash
# Bounded fuzzing of the core: runs each cargo-fuzz target of fuzz/ for SECONDS (default
# 60) and fails on the first crash; prints the executions of every target. Installs the
# nightly toolchain and cargo-fuzz when they are missing.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
command -v rustup >/dev/null || { echo "rustup is required" >&2; exit 2; }
rustup toolchain list | grep -q '^nightly' || rustup toolchain install nightly --profile minimal
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked
cd fuzz
cargo +nightly fuzz build -O
status=0
for target in scene_parser geometry sampling; do
  mkdir -p "corpus/$target" "artifacts/$target"
  log=$(mktemp)
  # A private copy of the seed corpus, so that a run does not grow the committed one.
  work=$(mktemp -d)
  cp -r "corpus/$target/." "$work/"
  set +e
  cargo +nightly fuzz run -O "$target" "$work" -- \
    -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="artifacts/$target/" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | awk '{print $2}' || true)
  if [ -z "$execs" ]; then
    execs=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#' || true)
  fi
  echo "fuzz $target: ${execs:-?} executions in ${secs} s, exit $rc"
  if [ "$rc" -ne 0 ]; then
    tail -40 "$log"
    status=1
  fi
  rm -rf "$log" "$work"
done
exit "$status"
