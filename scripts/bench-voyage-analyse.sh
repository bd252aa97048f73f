#!/usr/bin/env bash
# Measures `voyage analyse` end to end (read, decode, tracks, encounters, outputs) on synthesised
# logs: one hour of the own ship at 1 Hz with N targets reporting every 10 s (voyage synth), for
# N = 50, 200, 500, and reports wall time, records per second and peak memory (GNU time's maximum
# resident set). Issue 13 asks for a day with 500 targets (about 4.4 million AIS messages) in
# under 10 s with memory bounded by the targets; this measures an hour and says what a day would
# take at the measured rate. Writes results/voyage-decode/voyage-analyse-bench-DATE.json.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target voyage sim-los >/dev/null
bin="$root/build/apps"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/hour.yaml" <<'YAML'
mode: ocean
current: {speed_mps: 0.0}
route: {waypoints_m: [[0, 0], [100000, 0]]}
initial: {y_m: 0.0}
simulation: {dt_s: 1.0, horizon_s: 3600}
YAML
"$bin/sim-los" --config "$tmp/hour.yaml" --csv "$tmp/own.csv" --quiet --json /dev/null
out="$root/results/voyage-decode/voyage-analyse-bench-$(date -u +%F).json"
echo "[" > "$tmp/rows.json"
first=1
for n in 50 200 500; do
  # Targets spread over 20 km around the own ship's hour-long track, on random courses (seeded).
  mapfile -t targets < <(python3 - "$n" <<'PY'
import random, sys
rng = random.Random(42)
for i in range(int(sys.argv[1])):
    print(f"--target={300000000 + i},{rng.uniform(-10000, 40000):.0f},{rng.uniform(-10000, 10000):.0f},{rng.uniform(0, 360):.1f},{rng.uniform(0, 9):.2f},{rng.uniform(20, 300):.0f}")
PY
  )
  "$bin/voyage" synth --own-csv "$tmp/own.csv" "${targets[@]}" --out "$tmp/log-$n.nmea" --quiet
  lines=$(wc -l < "$tmp/log-$n.nmea")
  bytes=$(stat -c %s "$tmp/log-$n.nmea")
  /usr/bin/time -f "%e %M" -o "$tmp/time-$n" "$bin/voyage" analyse "$tmp/log-$n.nmea" --own-length-m 161 \
    --out "$tmp/out-$n" --no-plots --no-replay --quiet
  read -r wall rss_kb < "$tmp/time-$n"
  encounters=$(($(wc -l < "$tmp/out-$n/encounters.csv") - 1))
  [ $first = 1 ] || echo "," >> "$tmp/rows.json"
  first=0
  python3 - "$n" "$lines" "$bytes" "$wall" "$rss_kb" "$encounters" >> "$tmp/rows.json" <<'PY'
import json, sys
n, lines, size, wall, rss, enc = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5]), int(sys.argv[6])
ais = n * 360  # one report every 10 s for an hour
print(json.dumps({"targets": n, "log_lines": lines, "log_bytes": size, "ais_reports": ais, "wall_s": wall,
                  "lines_per_s": round(lines / wall), "peak_rss_mb": round(rss / 1024, 1), "encounters": enc,
                  "day_estimate_s": round(wall * 24, 1), "day_estimate_rss_mb": round(rss / 1024 * 24, 0)}))
PY
  echo "bench-voyage-analyse: $n targets: $lines lines in ${wall} s, peak ${rss_kb} kB, $encounters encounters" >&2
done
echo "]" >> "$tmp/rows.json"
python3 - "$tmp/rows.json" "$out" <<'PY'
import json, platform, sys
rows = json.load(open(sys.argv[1]))
doc = {"tool": "scripts/bench-voyage-analyse.sh", "machine": platform.processor() or platform.machine(),
       "cores_used": 1, "note": "one hour of own ship at 1 Hz; day_estimate_* scale the hour by 24 (linear)", "runs": rows}
json.dump(doc, open(sys.argv[2], "w"), indent=1)
print(sys.argv[2])
PY
