#!/usr/bin/env bash
# The README's test command: install, configure, build (release) and run the fast test suite.
# Tests tagged [slow] are excluded; run them with: ctest --test-dir build/release -L slow
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
ctest --preset release -j "$(nproc)"
