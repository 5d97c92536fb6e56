#!/usr/bin/env bash
# The README's main job: install what is missing, build, then plan and drive
# the bundled meadow (data/meadow.geojson) and write everything to out/meadow.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh librsvg2-bin  # rsvg-convert: PNG copies of the SVG figures
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j 2
build/runtime/rumex run data/meadow.geojson --out out/meadow "$@"
