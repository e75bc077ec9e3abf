#!/usr/bin/env bash
# Bounded fuzzing of the core: runs each cargo-fuzz target of fuzz/ for SECONDS (default
# 60) on a private copy of its committed seed corpus and fails on any crash, leak,
# timeout or out-of-memory (the input lands in fuzz/artifacts/<target>/). Prints the
# executions of every target and the time of each phase. Installs the nightly toolchain
# (minimal profile) and cargo-fuzz (pinned) when they are missing.
#
#   scripts/fuzz.sh [SECONDS [TARGET...]]   # e.g. scripts/fuzz.sh 45 geometry scene_parser
#
# With no TARGET every target runs.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
shift || true
only=("$@")
cargo_fuzz_version=0.13.2
t0=$SECONDS
phase() { echo "== fuzz [$((SECONDS - t0)) s] $*"; }

command -v rustup >/dev/null || { echo "rustup is required" >&2; exit 2; }
phase "nightly toolchain"
if ! rustup toolchain list | grep -q '^nightly'; then
  rustup toolchain install nightly --profile minimal
fi
rustup run nightly rustc --version
phase "cargo-fuzz $cargo_fuzz_version"
have=$(cargo fuzz --version 2>/dev/null | awk '{ print $2 }' || true)
if [ "$have" != "$cargo_fuzz_version" ]; then
  # A debug build of the driver: it only spawns cargo and libFuzzer, and it builds in
  # about half the time of a release one.
  cargo install --debug cargo-fuzz --version "$cargo_fuzz_version" --locked
fi
cd fuzz
phase "build (release with debug assertions, libFuzzer, no sanitizer: the core forbids unsafe code)"
cargo +nightly fuzz build -O -a -s none
status=0
targets=$(cargo +nightly fuzz list)
[ "${#only[@]}" -gt 0 ] && targets="${only[*]}"
for target in $targets; do
  mkdir -p "corpus/$target" "artifacts/$target"
  log=$(mktemp)
  # A private copy of the seed corpus, so that a run does not grow the committed one.
  work=$(mktemp -d)
  cp -r "corpus/$target/." "$work/"
  phase "run $target for $secs s"
  set +e
  cargo +nightly fuzz run -O -a -s none "$target" "$work" -- \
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
    grep -A3 'panicked at' "$log" | head -20 || true
    tail -40 "$log"
    status=1
  fi
  rm -rf "$log" "$work"
done
phase "done (exit $status)"
exit "$status"
