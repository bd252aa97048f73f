#!/usr/bin/env bash
# Command-line contract of `colav imazu`: --help, one case (every file, unit-suffixed CSV headers,
# summary keys, a self-contained replay page), all 22 cases in under 10 s with the head-on case
# turned to starboard, a PNG per case where gnuplot exists, bad --case (usage 105) and bad configs
# (exit 2 naming the key) with nothing written, no --out (usage).
# Usage: colav_imazu_cli_test.sh PATH/TO/colav
set -u
here=$(dirname "$(realpath "${BASH_SOURCE[0]}")")
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
tool="colav imazu"
# shellcheck source=cli_lib.sh
source "$here/cli_lib.sh"
# csvc FILE EXPR: asserts EXPR with rows = the CSV's rows as dicts.
# imazu_case OUT CASE [YAML]: one case, no pictures, into OUT; with YAML, the body of an imazu: block.
imazu_case() {
  local out="$1" case="$2"
  if [ $# -ge 3 ]; then
    printf 'imazu:\n%b' "$3" > "$out.yaml"
    run 0 imazu --case "$case" --config "$out.yaml" --no-plots --no-replay --out "$out"
  else
    run 0 imazu --case "$case" --no-plots --no-replay --out "$out"
  fi
}
csvc() { python3 -c "import csv, sys; rows = list(csv.DictReader(open(sys.argv[1]))); assert $2, rows" "$1"; }

run 0 imazu --help
check "help names --out, --case, --config, --no-plots, --no-replay, --ship" sh -c \
  'for f in --out --case --config --no-plots --no-replay --ship; do grep -q -- "$f" out.txt || exit 1; done'

# One case, no plots: every file, the replay page.
run 0 imazu --case 1 --no-plots --out one
check_files_written "case 1" one cases.csv targets.csv summary.json report.md replay/case01.html
check_no_png one
check "cases.csv header is unit-suffixed" sh -c \
  'head -1 one/cases.csv | grep -q "^case,targets,encounters,passed,failures,min_distance_m,domain_violations,turn_side,colreg_side_ok,t_first_action_s,"'
check "targets.csv header is unit-suffixed" sh -c \
  'head -1 one/targets.csv | grep -q "^case,target,target_course_deg,target_speed_mps,target_start_north_m,target_start_east_m,"'
check "cases.csv has one row (case 1)" csvc one/cases.csv "len(rows) == 1 and rows[0]['case'] == '1'"
check "case 1 is head-on and turned to starboard" csvc one/cases.csv \
  "rows[0]['encounters'] == 'HO' and rows[0]['turn_side'] == 'starboard' and rows[0]['colreg_side_ok'] == '1'"
check "case 1 passes the target beyond 0.5 NM" csvc one/cases.csv "float(rows[0]['min_distance_m']) > 926"
check "summary has tool, version, command, config, imazu options" pyc one/summary.json \
  "d['tool'] == 'colav' and d['version'] and d['command'] == 'imazu' and d['config'] is None and d['imazu']['cases'] == [1]"
check "summary: one run, the multi-target rule named" pyc one/summary.json \
  "d['cases'] == 1 and len(d['runs']) == 1 and d['multi_target'] == 'all constraints at once' and d['replays'] == ['replay/case01.html']"
check_no_nan "summary: no NaN" one/summary.json
check_self_contained_page one/replay/case01.html
check "report states the table's source and the least certain cases" sh -c \
  'grep -q "Sawada" one/report.md && grep -q "Least certain: cases 8, 12, 16, 22" one/report.md'
check "report has the pass/fail table" grep -q "## Pass/fail" one/report.md

# All 22 cases: under 10 s, batched.
start=$(date +%s.%N)
run 0 imazu --no-plots --out all
end=$(date +%s.%N)
check "all 22 cases in under 10 s (wall clock)" python3 -c "import sys; assert float(sys.argv[2]) - float(sys.argv[1]) < 10" "$start" "$end"
check "summary: 22 cases, elapsed below 10 s" pyc all/summary.json "d['cases'] == 22 and d['elapsed_s'] < 10"
check "cases.csv has 22 rows, cases 1..22" csvc all/cases.csv "[int(r['case']) for r in rows] == list(range(1, 23))"
check "targets.csv has 1x4 + 2x7 + 3x11 = 51 rows" csvc all/targets.csv "len(rows) == 51"
check "one replay page per case" sh -c 'test "$(ls all/replay/*.html | wc -l)" -eq 22'
check "every case with an HO or GW target turned to starboard" csvc all/cases.csv \
  "all(r['turn_side'] == 'starboard' and r['colreg_side_ok'] == '1' for r in rows if {'HO', 'GW'} & set(r['encounters'].split()))"
check "no case turned to port first" csvc all/cases.csv "all(r['turn_side'] != 'port' for r in rows)"
check "failures are named: a failed case says why" csvc all/cases.csv "all(r['failures'] for r in rows if r['passed'] == '0')"
check "no passing case weaves: one manoeuvre, at most one resume" csvc all/cases.csv \
  "all(int(r['resumes']) <= 1 for r in rows if r['passed'] == '1')"
check "no passing case comes within 0.4 NM of a target" csvc all/cases.csv \
  "all(float(r['min_distance_m']) > 0.4 * 1852 for r in rows if r['passed'] == '1')"

# PNGs where gnuplot exists.
if command -v gnuplot >/dev/null 2>&1; then
  run 0 imazu --case 2 --no-replay --out png
  check "case 2 wrote its PNG" test -s png/case02.png
  check "--no-replay wrote no replay directory" test ! -e png/replay
fi

# Bad --case: a usage error naming it, nothing written.
for bad in 0 23 abc 1.5 ''; do
  run 105 imazu --case "$bad" --no-plots --out badcase
  check "--case '$bad' is named" grep -q -- "--case" err.txt
  check "--case '$bad': nothing written" test ! -e badcase
done

# Bad configs: exit 2, message names the key, nothing written.
printf 'imazu:\n  cases: []\n' > empty.yaml
check_bad_config "empty case list" imazu.cases bad1 imazu --config empty.yaml --no-plots
printf 'imazu:\n  cases: {from: 5, to: 1, step: 1}\n' > inverted.yaml
check_bad_config "empty range" imazu.cases bad2 imazu --config inverted.yaml --no-plots
check "empty range: says so" grep -q "empty range" err.txt
printf 'imazu:\n  rudder_deg: 40\n' > toolarge.yaml
check_bad_config "unreachable rudder" imazu.rudder_deg bad3 imazu --config toolarge.yaml --no-plots
check "unreachable rudder: the ship cannot reach it" grep -q "cannot reach" err.txt
printf 'imazu:\n  cases: [1, 30]\n' > beyond.yaml
check_bad_config "case 30" imazu.cases bad4 imazu --config beyond.yaml --no-plots
printf 'imazu:\n  passing_distance: 900\n' > typo.yaml
check_bad_config "unknown key" imazu.passing_distance bad5 imazu --config typo.yaml --no-plots
# The config's case list, when --case is not given.
printf 'imazu:\n  cases: {from: 3, to: 4, step: 1}\n' > two.yaml
run 0 imazu --config two.yaml --no-plots --no-replay --out two
check "config cases 3..4 run" csvc two/cases.csv "[r['case'] for r in rows] == ['3', '4']"
check "summary names the config" pyc two/summary.json "d['config'] == 'two.yaml'"

# The way back: case 4 (an overtaking) is one manoeuvre with the default (the path LOS guidance
# takes back, tested stretch by stretch); testing the LOS course of the moment as a straight line
# (the first version, imazu.way_back: los-course without return steps) resumes too early, meets
# the target again and weaves.
imazu_case resume-default 4
check "case 4 passes with the defaults" csvc resume-default/cases.csv "rows[0]['passed'] == '1'"
check "case 4 resumes once with the defaults" csvc resume-default/cases.csv "rows[0]['resumes'] == '1'"
check "summary names the resume rule and the way back" pyc resume-default/summary.json \
  "d['imazu']['resume'] == 'clear-return' and d['imazu']['way_back'] == 'los-path' and abs(d['imazu']['return_step_deg'] - 30) < 1e-9"
imazu_case resume-first 4 '  way_back: los-course\n  return_step_deg: 0\n'
check "case 4 with the straight-line way back resumes more than once" csvc resume-first/cases.csv \
  "int(rows[0]['resumes']) > 1 and rows[0]['return_steps'] == '0'"
# The steps back: in case 3 (a slow overtaking) the ship steps back to the route course once it
# passes the target at D, overtakes and returns; holding the Yang course (return_step_deg: 0) it
# diverges until the goal.
imazu_case steps-default 3
check "case 3 passes with a step back to the route course" csvc steps-default/cases.csv \
  "rows[0]['passed'] == '1' and int(rows[0]['return_steps']) >= 1 and rows[0]['resumes'] == '1'"
imazu_case steps-hold 3 '  return_step_deg: 0\n'
check "case 3 holding the avoidance course ends far off the route" csvc steps-hold/cases.csv \
  "rows[0]['passed'] == '0' and float(rows[0]['final_cross_track_m']) > 1852"
# Converging steps: in case 7 (an overtaking at 0.7 of the own speed and a crossing ship) the ship
# returns at 30 degrees once that passes everyone at D; without them it runs parallel until the
# LOS way back clears, which comes after the goal. With the goal 12 NM past the meeting point,
# every case is back on the route.
imazu_case conv-default 7
imazu_case conv-off 7 '  converging_steps: false\n'
check "case 7: converging steps end nearer the route (< 500 m) than none (> 2 km)" python3 - <<'PY'
import csv
a = list(csv.DictReader(open("conv-default/cases.csv")))[0]
b = list(csv.DictReader(open("conv-off/cases.csv")))[0]
assert abs(float(a["final_cross_track_m"])) < 500 < 2000 < abs(float(b["final_cross_track_m"])), (a, b)
assert float(a["min_distance_m"]) > 1852 * 0.9, a  # still passing everyone at about D
PY
check "summary names converging_steps" pyc conv-default/summary.json "d['imazu']['converging_steps'] is True"
printf 'imazu:\n  route_beyond_m: 22224\n' > goal12.yaml
run 0 imazu --config goal12.yaml --no-plots --no-replay --out goal12
check "goal 12 NM past the meeting point: all 22 pass" csvc goal12/cases.csv \
  "len(rows) == 22 and all(r['passed'] == '1' for r in rows)"
printf 'imazu:\n  converging_steps: sometimes\n' > badconv.yaml
check_bad_config "bad converging_steps" imazu.converging_steps bad9 imazu --config badconv.yaml --no-plots
imazu_case resume-past 4 '  resume: past-cpa\n'
check "past-cpa resumes later, or never" python3 - <<'PY'
import csv
a = list(csv.DictReader(open("resume-default/cases.csv")))[0]["t_resumed_s"]
b = list(csv.DictReader(open("resume-past/cases.csv")))[0]["t_resumed_s"]
assert a and (not b or float(b) > float(a)), (a, b)
PY
printf 'imazu:\n  way_back: straight\n' > badway.yaml
check_bad_config "bad way back" imazu.way_back bad7 imazu --config badway.yaml --no-plots
printf 'imazu:\n  return_step_deg: 120\n' > badstep.yaml
check_bad_config "return step out of range" imazu.return_step_deg bad8 imazu --config badstep.yaml --no-plots
printf 'imazu:\n  resume: later\n' > badresume.yaml
check_bad_config "bad resume rule" imazu.resume bad6 imazu --config badresume.yaml --no-plots

# Missing --out: a usage error (CLI11, >= 100), nothing written.
check_missing_out imazu --no-plots

echo "$tool: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
