#!/usr/bin/env bash
# Command-line contract of `colav`: CPA and encounter class of textbook geometries, Yang's course
# change against its closed form, nulls with a reason where no course exists, strict --own/--target
# parsing (usage exit 105 naming the flag), checked output (exit 4), --json equal to stdout.
# Usage: colav_cli_test.sh PATH/TO/colav
set -u
here=$(dirname "$(realpath "${BASH_SOURCE[0]}")")
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
tool=colav
# shellcheck source=cli_lib.sh
source "$here/cli_lib.sh"

headon=(--own 0,0,0,5 --target 2000,0,180,5)

# Head-on: TCPA 200 s, DCPA 0, HO, own ship give-way.
run 0 cpa "${headon[@]}"
cp out.txt ho.json
check "head-on JSON has every key" pyc ho.json \
  "all(k in d for k in ['tcpa_s', 'dcpa_m', 'range_m', 'relative_bearing_deg', 'relative_heading_deg', 'past', 'status', 'encounter', 'own_role', 'version', 'tool'])"
check "head-on: tcpa 200 s" pyc ho.json "abs(d['tcpa_s'] - 200) < 1e-9"
check "head-on: dcpa 0" pyc ho.json "abs(d['dcpa_m']) < 1e-9"
check "head-on: range 2000 m" pyc ho.json "abs(d['range_m'] - 2000) < 1e-9"
check "head-on: bearing 0, relative heading 180" pyc ho.json \
  "abs(d['relative_bearing_deg']) < 1e-9 and abs(d['relative_heading_deg'] - 180) < 1e-9"
check "head-on: HO, give-way, not past" pyc ho.json "d['encounter'] == 'HO' and d['own_role'] == 'give-way' and d['past'] is False"
check "head-on: tool and version" pyc ho.json "d['tool'] == 'colav' and isinstance(d['version'], str) and d['version']"

# Crossing from starboard (target on the starboard bow heading west, same meeting point): GW.
run 0 cpa --own 0,0,0,5 --target 1000,1000,270,5
cp out.txt gw.json
check "crossing from starboard: GW, give-way" pyc gw.json "d['encounter'] == 'GW' and d['own_role'] == 'give-way'"
check "crossing from starboard: bearing 45, relative heading 270" pyc gw.json \
  "abs(d['relative_bearing_deg'] - 45) < 1e-9 and abs(d['relative_heading_deg'] - 270) < 1e-9"
# ... and from port: the own ship stands on.
run 0 cpa --own 0,0,0,5 --target 1000,-1000,90,5
check "crossing from port: SO, stand-on" pyc out.txt "d['encounter'] == 'SO' and d['own_role'] == 'stand-on'"
# Bearing in [0, 360): a target on the port bow reads 315, not -45.
check "port bow bearing is 315" pyc out.txt "abs(d['relative_bearing_deg'] - 315) < 1e-9"

# Same course and speed: no relative motion, tcpa null (never NaN), dcpa = range.
run 0 cpa --own 0,0,90,5 --target 1000,0,90,5
check "no relative motion: tcpa null, dcpa = range" pyc out.txt \
  "d['tcpa_s'] is None and d['status'] == 'no-relative-motion' and abs(d['dcpa_m'] - 1000) < 1e-9 and d['own_role'] == 'none'"
# A target already past: negative TCPA kept and flagged.
run 0 cpa --own 0,0,0,5 --target -1000,100,180,5
check "past target: tcpa < 0, past true, role none" pyc out.txt "d['tcpa_s'] < 0 and d['past'] is True and d['own_role'] == 'none'"

# Course change on the head-on case, D = 500: alpha = 2 asin(500/2000) to starboard, DCPA after = D.
run 0 course-change "${headon[@]}" --passing-distance-m 500 --side starboard
cp out.txt cc.json
check "course change: starboard alpha = 2 asin(D/R) within 1e-6 deg" pyc cc.json \
  "abs(d['starboard']['alpha_deg'] - math.degrees(2 * math.asin(500 / 2000))) < 1e-6"
check "course change: dcpa_after_m = D within 1e-6 m" pyc cc.json "abs(d['starboard']['dcpa_after_m'] - 500) < 1e-6"
check "course change: every per-side key" pyc cc.json \
  "all(k in d['starboard'] for k in ['alpha_deg', 'new_course_deg', 'dcpa_after_m', 'tcpa_after_s', 'passing', 'beta_deg', 'rd_m', 'reason'])"
check "course change: new course = alpha, passing named, rd >= 400" pyc cc.json \
  "abs(d['starboard']['new_course_deg'] - d['starboard']['alpha_deg']) < 1e-9 and d['starboard']['passing'] in ('ahead', 'astern', 'abeam') and d['starboard']['rd_m'] >= 400"
check "course change: reason null when alpha exists" pyc cc.json "d['starboard']['reason'] is None"
check "course change: before is the head-on CPA" pyc cc.json "abs(d['before']['tcpa_s'] - 200) < 1e-9 and d['before']['encounter'] == 'HO'"
check "course change --side starboard: no port block" pyc cc.json "'port' not in d"
run 0 course-change "${headon[@]}" --passing-distance-m 500
check "course change, both sides: port alpha mirrors starboard" pyc out.txt \
  "d['port']['alpha_deg'] < 0 and abs(d['port']['alpha_deg'] + d['starboard']['alpha_deg']) < 1e-6 and abs(d['port']['new_course_deg'] - (360 + d['port']['alpha_deg'])) < 1e-9"

# D larger than the range: alpha null with a reason, exit 0.
run 0 course-change "${headon[@]}" --passing-distance-m 3000
cp out.txt far.json
check "D > range: alpha null with a non-empty reason" pyc far.json \
  "all(d[s]['alpha_deg'] is None and isinstance(d[s]['reason'], str) and d[s]['reason'] for s in ('port', 'starboard'))"
check "D > range: every value null, none NaN" pyc far.json \
  "all(d['starboard'][k] is None for k in ['new_course_deg', 'dcpa_after_m', 'tcpa_after_s', 'passing', 'beta_deg', 'rd_m'])"
check_no_nan "no NaN anywhere in the output" far.json cc.json ho.json

# Malformed --own: usage exit 105 and a message naming --own and the value.
for bad in '0,0,5' 'nan,0,0,5' '0,0,0,-5' '0,0,0,5,1' '0,,0,5' '0,0,abc,5' '0,0,0,inf' '0,0,360,5' '1e999,0,0,5'; do
  run 105 cpa --own "$bad" --target 2000,0,180,5
  check "malformed --own '$bad' is named" grep -q -- "--own" err.txt
  check "... with its value" grep -q -F -- "$bad" err.txt
  check "... and nothing on stdout" [ ! -s out.txt ]
done
run 105 course-change --own 0,0,0,5 --target 2000,0,180,-1 --passing-distance-m 500
check "negative target speed names --target" grep -q -- "--target" err.txt
for bad in 0 -5 nan inf x; do
  run 105 course-change "${headon[@]}" --passing-distance-m "$bad"
  check "--passing-distance-m '$bad' is refused by name" grep -q -- "--passing-distance-m" err.txt
done
run 105 course-change "${headon[@]}" --passing-distance-m 500 --side up
run 105 course-change "${headon[@]}" --passing-distance-m 500 --own-length-m -1
check "--own-length-m -1 is refused by name" grep -q -- "--own-length-m" err.txt
# A negative position is a value, not a flag.
run 0 cpa --own -500,0,0,5 --target 2000,0,180,5
check "negative north accepted: tcpa 250 s" pyc out.txt "abs(d['tcpa_s'] - 250) < 1e-9"

# Every write checked: /dev/full and a full stdout exit 4 with the reason.
run 4 cpa "${headon[@]}" --json /dev/full
check "--json /dev/full names the path and the reason" grep -q "cannot write '/dev/full': No space left on device" err.txt
"$bin" cpa "${headon[@]}" >/dev/full 2>err.txt
code=$?
check "stdout on /dev/full exits 4 (got $code)" [ "$code" -eq 4 ]
run 4 course-change "${headon[@]}" --passing-distance-m 500 --json missing-dir/cc.json
check "... and a missing directory leaves nothing" [ ! -e missing-dir ]

# --json FILE holds exactly what stdout gets.
run 0 cpa "${headon[@]}"
cp out.txt stdout.json
run 0 cpa "${headon[@]}" --json file.json
check "--json leaves stdout empty" [ ! -s out.txt ]
check "cpa --json writes the same JSON as stdout" cmp -s stdout.json file.json
run 0 course-change "${headon[@]}" --passing-distance-m 500
cp out.txt cc_stdout.json
run 0 course-change "${headon[@]}" --passing-distance-m 500 --json cc_file.json
check "course-change --json writes the same JSON as stdout" cmp -s cc_stdout.json cc_file.json

# Help that teaches, and the version.
run 0 --help
check "--help lists both subcommands" sh -c 'grep -q "cpa" out.txt && grep -q "course-change" out.txt'
check "--help gives the units" sh -c 'grep -q "metres" out.txt && grep -q "m/s" out.txt && grep -q "degrees" out.txt'
run 0 cpa --help
check "cpa --help has an example" grep -q "colav cpa --own" out.txt
run 0 course-change --help
check "course-change --help has an example" grep -q "colav course-change --own" out.txt
run 0 --version
check "--version" grep -q "^colav [0-9]" out.txt
run 106 cpa --own 0,0,0,5

echo "colav CLI: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
