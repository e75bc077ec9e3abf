#!/usr/bin/env bash
# Builds the web app into web/pkg (ignored by git): a wasm32 build (profile `web`) of
# crates/steradian-app, wasm-bindgen for the browser, then wasm-opt -Oz from npm's
# binaryen (Debian's binaryen 108 breaks the module; npm's >= 132 works).
# With --serve, serves web/ on http://127.0.0.1:${PORT:-8080}/ afterwards.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=scripts/wasm_target.sh
. scripts/wasm_target.sh
ensure_wasm_target
# The same clippy-driver wrapper as scripts/check.sh, so that its build is reused.
# shellcheck source=scripts/lint_env.sh
. scripts/lint_env.sh
use_clippy_driver

want=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/"/, "", $3); print $3; exit }' Cargo.lock)
have=$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }' || true)
if [ "$have" != "$want" ]; then
  echo "== installing wasm-bindgen-cli $want (found '${have:-none}')"
  # Not --locked: the CLI's own lock file names a crate version the registry lacks.
  cargo install wasm-bindgen-cli --version "$want"
fi

echo "== cargo build --profile web --lib -p steradian-app --target wasm32-unknown-unknown"
# The `web` profile: release with fat LTO and one codegen unit (Cargo.toml says why).
cargo build --profile web --locked --lib -p steradian-app --target wasm32-unknown-unknown

echo "== wasm-bindgen"
rm -rf web/pkg
wasm-bindgen --target web --no-typescript --out-dir web/pkg \
  target/wasm32-unknown-unknown/web/steradian_app.wasm

if [ ! -x tests/web/node_modules/.bin/wasm-opt ]; then
  echo "== npm ci (binaryen, playwright-core)"
  (cd tests/web && npm ci --no-audit --no-fund)
fi
echo "== wasm-opt -Oz"
before=$(stat -c %s web/pkg/steradian_app_bg.wasm)
tests/web/node_modules/.bin/wasm-opt -Oz \
  --enable-bulk-memory --enable-multivalue --enable-mutable-globals \
  --enable-nontrapping-float-to-int --enable-reference-types --enable-sign-ext \
  web/pkg/steradian_app_bg.wasm -o web/pkg/steradian_app_bg.opt.wasm
mv web/pkg/steradian_app_bg.opt.wasm web/pkg/steradian_app_bg.wasm
after=$(stat -c %s web/pkg/steradian_app_bg.wasm)
echo "wasm size: $before bytes before wasm-opt, $after bytes after ($(awk "BEGIN { printf \"%.2f\", $after / 1048576 }") MiB)"

if [ "${1:-}" = "--serve" ]; then
  port=${PORT:-8080}
  echo "== serving web/ on http://127.0.0.1:$port/"
  exec python3 -m http.server --bind 127.0.0.1 --directory web "$port"
fi
