#!/usr/bin/env bash
# Sourced by check.sh, build_web.sh and desktop_smoke.sh: one build both lints and
# compiles. clippy-driver becomes the rustc wrapper of the workspace's own crates (cargo
# applies RUSTC_WORKSPACE_WRAPPER to local packages only, dependencies build with plain
# rustc), with `-D warnings`, exactly what `cargo clippy -- -D warnings` runs; but where
# `cargo clippy` type-checks every dependency a second time without code generation,
# here the lint pass runs inside the build whose binaries the tests and the web app use.
# On a fresh machine that saves the whole check-only build of the dependency tree
# (minutes per target).
#
# The wrapper and CLIPPY_ARGS are part of cargo's fingerprint of each crate: every script
# that builds the workspace sources this file, so a later script finds the earlier build
# up to date; a plain `cargo build` afterwards recompiles the workspace's crates (not the
# dependencies). STERADIAN_PLAIN_RUSTC=1 switches the wrapper off.
use_clippy_driver() {
  [ "${STERADIAN_PLAIN_RUSTC:-}" = 1 ] && return 0
  local driver=""
  if command -v rustup >/dev/null 2>&1; then
    driver=$(rustup which clippy-driver 2>/dev/null || true)
  fi
  [ -n "$driver" ] || driver=$(command -v clippy-driver || true)
  if [ -z "$driver" ]; then
    echo "clippy-driver not found: rustup component add clippy" >&2
    return 1
  fi
  export RUSTC_WORKSPACE_WRAPPER=$driver
  # clippy-driver splits CLIPPY_ARGS at __CLIPPY_HACKERY__; one flag needs no separator.
  export CLIPPY_ARGS="-Dwarnings"
}
