#!/usr/bin/env bash
# The core as a student's course uses it, from outside the workspace: `cargo package -p
# steradian` (which also builds the packaged crate on its own: presets inside, no file
# outside it), then a new crate in a temporary folder that depends on the packaged core
# by path runs the four homework examples against it.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

version=$(awk -F'"' '/^version = / { print $2; exit }' Cargo.toml)
echo "== cargo package -p steradian (builds the packaged crate on its own)"
# Offline first (everything is in the local registry cache after the workspace's build);
# online if the cache lacks something.
cargo package -p steradian --allow-dirty --offline || cargo package -p steradian --allow-dirty
pkg=$root/target/package/steradian-$version
test -f "$pkg/scenes/blocker.toml" || { echo "student_crate: presets missing from the package" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/src/bin"
cat >"$work/Cargo.toml" <<EOF
[package]
name = "homework"
version = "0.1.0"
edition = "2024"
publish = false

[dependencies]
steradian = { path = "$pkg" }

[workspace]
EOF
# The packaged crate's lock file: the same dependency versions, no registry lookup.
cp "$pkg/Cargo.lock" "$work/Cargo.lock"
for hw in crates/steradian/examples/hw*.rs; do
  cp "$hw" "$work/src/bin/$(basename "$hw")"
done
echo "fn main() {}" >"$work/src/main.rs"

export CARGO_TARGET_DIR=$root/target/student
for hw in "$work"/src/bin/hw*.rs; do
  name=$(basename "$hw" .rs)
  echo "== outside crate: cargo run --bin $name"
  cargo run --quiet --offline --manifest-path "$work/Cargo.toml" --bin "$name" ||
    cargo run --quiet --manifest-path "$work/Cargo.toml" --bin "$name"
done
echo "student_crate: the packaged core built on its own and ran 4 homeworks from outside the workspace"
