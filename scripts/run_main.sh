#!/usr/bin/env bash
# The README's main job: install, build, then render the project's own default generated dataset
# with the tiled sweep and write an image plus a JSON report under reports/out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
mkdir -p reports/out
./build/release/bin/zsweep render gaussians:32 --size 512 --rot-y 30 --rot-x 20 --threads "$(nproc)" \
  --out reports/out/default.png --stats reports/out/default.json "$@" > reports/out/default-summary.json
echo "wrote reports/out/default.png, reports/out/default.json (per-tile stats), reports/out/default-summary.json"
