#!/usr/bin/env bash
# The committed route report (results/routes/, written by scripts/route-report.sh) still matches the
# current build: every replay it ran (the gains tune-los found, on configs/kvlcc2-route.yaml, with the
# leg speeds and at the design speed throughout) is run again with sim-los and its J, max |Pe| after
# settling and time inside the corridor compared with the committed raw/run-*.json to 1e-9 relative.
# The tunes themselves (1.5 minutes) are not repeated: their gains are the committed raw/tune-*.json.
# Usage: routes_fresh_test.sh PATH/TO/sim-los SOURCE_DIR
set -u
here=$(dirname "$(realpath "${BASH_SOURCE[0]}")")
if [ $# -ne 2 ]; then echo "usage: $0 PATH/TO/sim-los SOURCE_DIR" >&2; exit 2; fi
sim=$(realpath "$1")
src=$(realpath "$2")
raw="$src/results/routes/raw"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
# shellcheck source=cli_lib.sh
source "$here/cli_lib.sh"
tool=routes-fresh

python3 "$src/scripts/route_report.py" configs "$src/configs/kvlcc2-route.yaml" "$raw" "$work" || {
  echo "FAIL: route_report.py could not write the replay configs from $raw (stale: bash scripts/route-report.sh)" >&2
  exit 1
}
count=0
for f in "$work"/*.yaml; do
  name=$(basename "$f" .yaml)
  committed="$raw/run-$name.json"
  check "results/routes/raw/run-$name.json is committed" [ -s "$committed" ]
  [ -s "$committed" ] || continue
  "$sim" --config "$f" --quiet --json "now-$name.json" 2>/dev/null
  check "run $name: J, max |Pe| after settling, time inside corridor as committed (else: bash scripts/route-report.sh)" \
    python3 - "$committed" "now-$name.json" <<'PY'
import json, math, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for k in ("J", "max_abs_cross_track_after_settling_m", "time_inside_corridor_s"):
    x, y = float(a[k]), float(b[k])
    if not math.isclose(x, y, rel_tol=1e-9, abs_tol=1e-9):
        print(f"{k}: committed {x!r}, now {y!r}", file=sys.stderr)
        sys.exit(1)
PY
  count=$((count + 1))
done
check "ten replays compared" [ "$count" -eq 10 ]
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
