#!/usr/bin/env bash
# Regenerates results/paper-reproduction/ (a few minutes on 2 cores).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target los-report >/dev/null
"$root/build/apps/los-report" --out "$root/results/paper-reproduction" "$@"
