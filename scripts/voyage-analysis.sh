#!/usr/bin/env bash
# Regenerates results/voyage-analysis/: `voyage analyse` on the real logs of ../shared/corpus/voyages
# (the Hakefjord yacht log with its AIS targets; the NBP1406 icebreaker's INS and gyro logs, which
# have no AIS). A few seconds once built.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target voyage >/dev/null
bin="$root/build/apps/voyage"
corpus=$(realpath -m "$root/../shared/corpus/voyages")
out="$root/results/voyage-analysis"
rm -rf "$out/hakefjord" "$out/nbp1406"
mkdir -p "$out"
# Paths relative to the corpus folder, so the committed JSON does not carry this machine's paths.
cd "$corpus"
"$bin" analyse vdrplayer_Hakefjord.txt --out "$out/hakefjord"
"$bin" analyse openrvdas_NBP1406_s330-2014-08-01.log openrvdas_NBP1406_gyr1-2014-08-01.log --out "$out/nbp1406" 2>&1 | sed 's/^/  /' >&2
echo "voyage-analysis: wrote $out" >&2
