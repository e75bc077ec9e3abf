#!/usr/bin/env bash
# Bounded fuzzing of the core: runs each libFuzzer target of fuzz/ for SECONDS (default
# 60) on a private copy of its committed seed corpus and fails on any crash, leak,
# timeout or out-of-memory (the input lands in fuzz/artifacts/<target>/). Prints the
# executions of every target and the time of each phase.
#
# The targets are built by cargo itself on the project's pinned stable toolchain, with
# the coverage instrumentation flags that `cargo fuzz build -O -a -s none` passes
# (SanitizerCoverage: 8-bit counters, PC table, compare tracing, stack depth; debug
# assertions on). No sanitizer is needed — the core forbids unsafe code — so neither a
# nightly toolchain nor cargo-fuzz has to be installed; `cargo +nightly fuzz run` works
# on the same fuzz/ crate for interactive use.
#
#   scripts/fuzz.sh [SECONDS [TARGET...]]   # e.g. scripts/fuzz.sh 45 geometry scene_parser
#
# With no TARGET every target runs.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
shift || true
only=("$@")
t0=$SECONDS
phase() { echo "== fuzz [$((SECONDS - t0)) s] $*"; }

host=$(rustc -vV | awk '/^host:/ { print $2 }')
cd fuzz
phase "build (release with debug assertions, libFuzzer, no sanitizer: the core forbids unsafe code)"
# --target keeps the flags off build scripts and proc macros, as cargo-fuzz does.
RUSTFLAGS="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
-Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
-Cllvm-args=-sanitizer-coverage-trace-compares -Cllvm-args=-sanitizer-coverage-stack-depth \
--cfg fuzzing -Cdebug-assertions -Coverflow-checks" \
  cargo build --release --locked --bins --target "$host"
bin_dir="${CARGO_TARGET_DIR:-target}/$host/release"
status=0
targets=$(awk -F'"' '/^\[\[bin\]\]/ { getline; print $2 }' Cargo.toml)
[ "${#only[@]}" -gt 0 ] && targets="${only[*]}"
for target in $targets; do
  mkdir -p "corpus/$target" "artifacts/$target"
  log=$(mktemp)
  # A private copy of the seed corpus, so that a run does not grow the committed one.
  work=$(mktemp -d)
  cp -r "corpus/$target/." "$work/"
  phase "run $target for $secs s"
  set +e
  "$bin_dir/$target" "$work" \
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
