#!/usr/bin/env bash
# How far the estimator race (or another lesson's run: HASH) gets in the browser in
# SECONDS (default 60): builds the web app (scripts/build_web.sh) unless --no-build, then
# runs tests/web/progress.mjs in Debian's headless chromium, which prints the run's
# progress every 10 s. A measurement for BENCHMARKS.md, not part of CI.
#   scripts/web_progress.sh [--no-build] [HASH] [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--no-build" ]; then
  shift
else
  bash scripts/build_web.sh
fi
if [ ! -d tests/web/node_modules/playwright-core ]; then
  (cd tests/web && npm ci --no-audit --no-fund)
fi
node tests/web/progress.mjs "${1:-estimator-race}" "${2:-60}"
