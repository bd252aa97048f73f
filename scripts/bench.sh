#!/usr/bin/env bash
# Runs the benchmarks and writes results/benchmarks/: bench-los (ship-steps/s,
# GA wall time, scaling, memory) and the paper GA as a whole tune-los process
# against the Python peer's vectorised variant, alternated in one session.
# Needs Debian's python3-numpy and python3-deap for the peer (installed here).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
for p in python3-numpy python3-deap bc; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="${missing:-} $p"
done
if [ -n "${missing:-}" ]; then
  [ "$(id -u)" -eq 0 ] && sudo_cmd="" || sudo_cmd=sudo
  $sudo_cmd apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq $missing >/dev/null
fi
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target bench-los tune-los landscape-los >/dev/null
out="$root/results/benchmarks"
mkdir -p "$out"
stamp=$(date -u +%Y-%m-%d)
"$root/build/apps/bench-los" --json "$out/bench-los-$stamp.json"

# Whole-process GA on the peer scenario vs the peer's vec variant, alternated.
peer="$root/../shared/peers/python_los_ga.py"
cfg="$root/configs/peer-benchmark.yaml"
runs=${RUNS:-7}
: > "$out/ga-vs-peer-$stamp.csv"
echo "run,cpp_wall_s,python_vec_wall_s,python_vec_ga_wall_s" >> "$out/ga-vs-peer-$stamp.csv"
# One untimed run of each first, so neither side pays for a cold page cache.
"$root/build/apps/tune-los" --config "$cfg" --quiet --json /tmp/guidance-bench-cpp.json
/usr/bin/python3 "$peer" --mode coastal --variant vec --json /tmp/guidance-bench-py.json >/dev/null
for i in $(seq 1 "$runs"); do
  t0=$(date +%s.%N)
  "$root/build/apps/tune-los" --config "$cfg" --seed "$i" --quiet --json /tmp/guidance-bench-cpp.json
  t1=$(date +%s.%N)
  /usr/bin/python3 "$peer" --mode coastal --variant vec --seed "$i" --json /tmp/guidance-bench-py.json >/dev/null
  t2=$(date +%s.%N)
  py_ga=$(/usr/bin/python3 -c "import json; print(json.load(open('/tmp/guidance-bench-py.json'))['results'][0]['wall_s'])")
  echo "$i,$(echo "$t1 - $t0" | bc -l),$(echo "$t2 - $t1" | bc -l),$py_ga" >> "$out/ga-vs-peer-$stamp.csv"
done
cat "$out/ga-vs-peer-$stamp.csv"
"$root/build/apps/landscape-los" --config "$cfg" --grid 500 --out "$out/landscape-$stamp" > /dev/null
/usr/bin/python3 "$root/scripts/bench_report.py" "$out" "$stamp"
echo "bench: wrote $out/README.md" >&2
