#!/usr/bin/env bash
# Regenerates results/routes/: the KVLCC2 tanker on a four-leg route with speed changes
# (configs/kvlcc2-route.yaml), the paper's look-ahead time (Delta = K2*u/K1) against a fixed
# look-ahead distance, and ILOS against ALOS, each law tuned by the GA on the route itself, then
# replayed on the same route sailed at the design speed throughout. About 3 minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target tune-los sim-los >/dev/null
bin="$root/build/apps"
cfg="$root/configs/kvlcc2-route.yaml"
out="$root/results/routes"
raw="$out/raw"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rm -rf "$raw" && mkdir -p "$raw"

for law in paper lookahead ilos alos; do
  "$bin/tune-los" --config "$cfg" --law "$law" --seed 1 --quiet --json "$raw/tune-$law.json"
done
# Replays: every tuned law, plus the fixed distance equal to the tuned look-ahead time's Delta at
# the design speed (the two laws agree there and differ only where the ship is slower), on the
# route as configured (speeds per leg) and on the same route at the design speed throughout.
python3 "$root/scripts/route_report.py" configs "$cfg" "$raw" "$tmp"
for f in "$tmp"/*.yaml; do
  name=$(basename "$f" .yaml)
  "$bin/sim-los" --config "$f" --quiet --json "$raw/run-$name.json" --csv "$tmp/run-$name.csv" 2>/dev/null || true
done
python3 "$root/scripts/route_report.py" report "$cfg" "$raw" "$tmp" "$out"
python3 -c "import yaml, sys; [print(f'{p[0]},{p[1]}') for p in yaml.safe_load(open(sys.argv[1]))['route']['waypoints_m']]" "$cfg" > "$tmp/wp.dat"
plot() {  # out title f1 l1 f2 l2 f3 l3
  gnuplot -e "out='$1'; title='$2'; wp='$tmp/wp.dat'; f1='$tmp/plot-$3.dat'; l1='$4'; f2='$tmp/plot-$5.dat'; l2='$6'; f3='$tmp/plot-$7.dat'; l3='$8'" \
    "$root/plots/route-compare.gp"
}
plot "$out/route-lookahead.png" 'KVLCC2 route: look-ahead time against distance' paper 'time (paper law, tuned)' \
  distance-eq 'distance equal at design speed' lookahead 'distance (tuned)'
plot "$out/route-ilos-alos.png" 'KVLCC2 route: ILOS against ALOS' ilos 'ILOS (tuned)' alos 'ALOS (tuned)' lookahead 'fixed distance (tuned)'
echo "route-report: wrote $out/README.md" >&2
