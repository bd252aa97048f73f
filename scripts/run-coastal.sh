#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the main job on the embedded
# defaults. Extra arguments go to the program.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DGUIDANCE_BUILD_TESTS=OFF >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target sim-los >/dev/null
mkdir -p "$root/out"
exec "$root/build/apps/sim-los" --mode coastal --csv "$root/out/coastal.csv" --json "$root/out/coastal.json" \
  --plot "$root/out/coastal.png" "$@"
