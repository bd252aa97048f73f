#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the main job on the embedded
# defaults: tune-los --mode coastal, writing everything to out/coastal/. Extra
# arguments go to tune-los (e.g. --seed 3 --optimizer nlopt:LN_BOBYQA).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target tune-los sim-los >/dev/null
exec "$root/build/apps/tune-los" --mode coastal --out "$root/out/coastal" "$@"
