#!/usr/bin/env bash
# Sourced by check.sh and build_web.sh: installs the wasm32 target of the pinned toolchain
# when `rustup target list --installed` lacks it. rustup does not always install it from
# rust-toolchain.toml (e.g. with RUSTUP_AUTO_INSTALL=0), and clippy or the web build then
# fail with "can't find crate for core".
ensure_wasm_target() {
  local target=wasm32-unknown-unknown
  if ! command -v rustup >/dev/null 2>&1; then
    return 0 # a toolchain without rustup: cargo names what is missing
  fi
  if ! rustup target list --installed | grep -qx "$target"; then
    echo "== rustup target add $target (not installed)"
    rustup target add "$target"
  fi
}
