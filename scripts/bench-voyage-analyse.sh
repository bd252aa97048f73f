#!/usr/bin/env bash
# Measures `voyage analyse` end to end (read, decode, tracks, encounters, outputs) on synthesised
# logs: one hour of the own ship at 1 Hz with N targets reporting every 10 s (voyage synth), for
# N = 50, 200, 500, six hours with 500, then the day issue 13 names (24 h, 500 targets, 4.3 million AIS reports, a
# 245 MB log; needs about 3 GB of memory and 1 GB of temporary disk), and reports wall time, lines
# per second and peak memory (GNU time's maximum resident set). Writes
# results/voyage-decode/voyage-analyse-bench-DATE.json.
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
"$bin/sim-los" --config "$tmp/hour.yaml" --csv "$tmp/own-3600.csv" --quiet --json /dev/null
# Six hours (memory against the log's length), then the day the issue names: the same ship on a
# 400 km and a 1000 km leg.
sed 's/horizon_s: 3600/horizon_s: 21600/; s/100000, 0/400000, 0/' "$tmp/hour.yaml" > "$tmp/six.yaml"
"$bin/sim-los" --config "$tmp/six.yaml" --csv "$tmp/own-21600.csv" --quiet --json /dev/null
sed 's/horizon_s: 3600/horizon_s: 86400/; s/100000, 0/1000000, 0/' "$tmp/hour.yaml" > "$tmp/day.yaml"
"$bin/sim-los" --config "$tmp/day.yaml" --csv "$tmp/own-86400.csv" --quiet --json /dev/null
out="$root/results/voyage-decode/voyage-analyse-bench-$(date -u +%F).json"
echo "[" > "$tmp/rows.json"
first=1
# bench_one N SECONDS: N targets over the own ship's SECONDS-long run; one JSON row.
bench_one() {
  local n=$1 secs=$2 north=$(( $2 * 8 + 10000 ))
  # Targets spread along the own ship's track (it makes about 7.7 m/s) and 10 km either side of it,
  # on random courses (seeded).
  mapfile -t targets < <(python3 - "$n" "$north" <<'PY'
import random, sys
rng = random.Random(42)
for i in range(int(sys.argv[1])):
    print(f"--target={300000000 + i},{rng.uniform(-10000, int(sys.argv[2])):.0f},{rng.uniform(-10000, 10000):.0f},{rng.uniform(0, 360):.1f},{rng.uniform(0, 9):.2f},{rng.uniform(20, 300):.0f}")
PY
  )
  local log="$tmp/log-$n-$secs.nmea"
  "$bin/voyage" synth --own-csv "$tmp/own-$secs.csv" "${targets[@]}" --out "$log" --quiet
  local lines bytes wall rss_kb encounters
  lines=$(wc -l < "$log")
  bytes=$(stat -c %s "$log")
  /usr/bin/time -f "%e %M" -o "$tmp/time" "$bin/voyage" analyse "$log" --own-length-m 161 \
    --out "$tmp/out-$n-$secs" --no-plots --no-replay --quiet
  read -r wall rss_kb < "$tmp/time"
  encounters=$(($(wc -l < "$tmp/out-$n-$secs/encounters.csv") - 1))
  [ $first = 1 ] || echo "," >> "$tmp/rows.json"
  first=0
  python3 - "$n" "$secs" "$lines" "$bytes" "$wall" "$rss_kb" "$encounters" >> "$tmp/rows.json" <<'PY'
import json, sys
n, secs, lines, size, wall, rss, enc = (int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]),
                                        float(sys.argv[5]), int(sys.argv[6]), int(sys.argv[7]))
print(json.dumps({"targets": n, "log_s": secs, "log_lines": lines, "log_bytes": size, "ais_reports": n * secs // 10,
                  "wall_s": wall, "lines_per_s": round(lines / wall), "peak_rss_mb": round(rss / 1024, 1),
                  "encounters": enc}))
PY
  echo "bench-voyage-analyse: $n targets, $secs s: $lines lines in ${wall} s, peak ${rss_kb} kB, $encounters encounters" >&2
  rm -rf "$log" "$tmp/out-$n-$secs"
}
for n in 50 200 500; do bench_one "$n" 3600; done
bench_one 500 21600
bench_one 500 86400
echo "]" >> "$tmp/rows.json"
python3 - "$tmp/rows.json" "$out" <<'PY'
import json, platform, sys
rows = json.load(open(sys.argv[1]))
doc = {"tool": "scripts/bench-voyage-analyse.sh", "machine": platform.processor() or platform.machine(),
       "cores_used": 2, "note": "own ship at 1 Hz for log_s seconds; targets report every 10 s", "runs": rows}
json.dump(doc, open(sys.argv[2], "w"), indent=1)
print(sys.argv[2])
PY
