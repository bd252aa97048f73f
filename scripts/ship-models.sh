#!/usr/bin/env bash
# Regenerates results/ship-models/: IMO manoeuvres of every 3-DOF ship (turning circles to both
# sides, 10/10 and 20/20 zig-zags), a time-step convergence study, Nomoto K and T fitted to rudder
# steps of the nonlinear Mariner, and tune-los on the fitted ship. A few minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target maneuver tune-los sim-los fit-nomoto >/dev/null
bin="$root/build/apps"
out="$root/results/ship-models"
raw="$out/raw"
rm -rf "$raw" && mkdir -p "$raw"

ships=(mariner-nonlinear kvlcc2-l7 kvlcc2)
if "$bin/maneuver" turning-circle --ship yang-container --rudder-deg 35 --duration-s 1 --quiet > /dev/null 2>&1; then
  ships+=(yang-container)
fi
for s in "${ships[@]}"; do
  "$bin/maneuver" turning-circle --ship "$s" --rudder-deg 35 --json "$raw/$s-tc-stbd.json" --csv "$raw/$s-tc-stbd.csv" \
    --plot "$out/$s-turning-35.png" --quiet
  "$bin/maneuver" turning-circle --ship "$s" --rudder-deg -35 --json "$raw/$s-tc-port.json" --quiet
  "$bin/maneuver" zigzag --ship "$s" --rudder-deg 10 --switch-deg 10 --json "$raw/$s-zz10.json" --quiet
  "$bin/maneuver" zigzag --ship "$s" --rudder-deg 20 --switch-deg 20 --json "$raw/$s-zz20.json" \
    --plot "$out/$s-zigzag-20.png" --quiet
  # Convergence in dt: the default step (min(0.1 s, L/U/100)) times 4, 2, 1, 1/2, 1/4.
  for f in 4 2 1 0.5 0.25; do
    dt=$(python3 -c "import json; d = json.load(open('$raw/$s-tc-stbd.json')); print(d['dt_s'] * $f)")
    "$bin/maneuver" turning-circle --ship "$s" --rudder-deg 35 --dt-s "$dt" --json "$raw/$s-dt-$f.json" --quiet
  done
done

# Nomoto K and T of the nonlinear Mariner: first-order fits to rudder steps from its trim.
for d in 0.5 1 2 5 10 20 35; do
  cmd=$(python3 -c "import json; t = json.load(open('$raw/mariner-nonlinear-tc-stbd.json'))['trim']['delta_deg']; print(t + $d)")
  "$bin/maneuver" turning-circle --ship mariner-nonlinear --rudder-deg "$cmd" --duration-s 600 --csv "$raw/mariner-step-$d.csv" \
    --json "$raw/mariner-step-$d-tc.json" --quiet
  # One rudder level: K and the bias are not separable, so the bias is held at minus the trim rudder.
  "$bin/fit-nomoto" "$raw/mariner-step-$d.csv" --delta-bias-deg "$(python3 -c "print(-($cmd - $d))")" \
    --json "$raw/mariner-step-$d-fit.json" --quiet
done
# Tune on the ship fitted to the 5 deg step, and on the nonlinear Mariner itself.
"$bin/fit-nomoto" "$raw/mariner-step-5.csv" --delta-bias-deg "$(python3 -c "import json; print(-json.load(open('$raw/mariner-nonlinear-tc-stbd.json'))['trim']['delta_deg'])")" --length-m 160.93 --speed-mps 7.7175 --ship-out "$raw/mariner-fitted-5deg.yaml" \
  --json /dev/null --quiet
"$bin/tune-los" --ship "$raw/mariner-fitted-5deg.yaml" --quiet --json "$raw/tune-fitted.json"
"$bin/tune-los" --ship mariner-nonlinear --quiet --json "$raw/tune-nonlinear.json"
"$bin/tune-los" --quiet --json "$raw/tune-nomoto.json"
# Gains tuned on each model, tried on the nonlinear Mariner.
for m in fitted nonlinear nomoto; do
  read -r k1 k2 < <(python3 -c "import json; d = json.load(open('$raw/tune-$m.json')); print(repr(d['K1']), repr(d['K2']))")
  "$bin/sim-los" --ship mariner-nonlinear --K1 "$k1" --K2 "$k2" --quiet --json "$raw/tuned-$m-on-nonlinear.json"
done
# The MMG ships: gains tuned on the Nomoto Mariner (as K1, K2: Delta = K2*u/K1 moves with the
# ship's speed) and tuned on each ship directly, both run on that ship, with the limit-cycle check.
read -r nk1 nk2 < <(python3 -c "import json; d = json.load(open('$raw/tune-nomoto.json')); print(repr(d['K1']), repr(d['K2']))")
# The middle way: a Nomoto ship fitted by fit-nomoto to a 5 deg rudder step of the MMG ship
# (from its trim, 600 s), tuned on, then replayed on the ship.
for s in kvlcc2 yang-container; do
  read -r len spd trim < <(python3 -c "import json; d = json.load(open('$raw/$s-tc-stbd.json')); print(d['ship']['length_m'], d['approach_speed_mps'], d['trim']['delta_deg'])")
  cmd=$(python3 -c "print($trim + 5)")
  "$bin/maneuver" turning-circle --ship "$s" --rudder-deg "$cmd" --duration-s 600 --csv "$raw/$s-step-5.csv" \
    --json "$raw/$s-step-5-tc.json" --quiet 2>/dev/null
  "$bin/fit-nomoto" "$raw/$s-step-5.csv" --delta-bias-deg "$(python3 -c "print(-($trim))")" --length-m "$len" --speed-mps "$spd" \
    --ship-out "$raw/$s-fitted-5deg.yaml" --json "$raw/$s-step-5-fit.json" --quiet 2>/dev/null
  "$bin/tune-los" --ship "$raw/$s-fitted-5deg.yaml" --quiet --json "$raw/tune-$s-fitted.json"
  read -r k1 k2 < <(python3 -c "import json; d = json.load(open('$raw/tune-$s-fitted.json')); print(repr(d['K1']), repr(d['K2']))")
  "$bin/sim-los" --ship "$s" --K1 "$k1" --K2 "$k2" --quiet --json "$raw/fitted-gains-on-$s.json" 2>/dev/null
done
for s in kvlcc2 yang-container; do
  "$bin/tune-los" --ship "$s" --quiet --json "$raw/tune-$s.json"
  "$bin/sim-los" --ship "$s" --K1 "$nk1" --K2 "$nk2" --quiet --json "$raw/nomoto-gains-on-$s.json" 2>/dev/null
  read -r k1 k2 < <(python3 -c "import json; d = json.load(open('$raw/tune-$s.json')); print(repr(d['K1']), repr(d['K2']))")
  "$bin/sim-los" --ship "$s" --K1 "$k1" --K2 "$k2" --quiet --json "$raw/own-gains-on-$s.json" 2>/dev/null
done
rm -f "$raw"/*.csv  # the time series served the fits; the JSON results stay
python3 "$root/scripts/ship_models_report.py" "$out" "${ships[@]}"
echo "ship-models: wrote $out/README.md" >&2
