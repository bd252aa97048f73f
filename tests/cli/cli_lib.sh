# Shared helpers of the CLI contract scripts (sourced). Set $bin (the program) and
# $tool (its name for messages) first; counts go to $pass and $fail.
pass=0 fail=0

check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $name" >&2; fi
}
run() {  # run EXPECTED_CODE ARGS... ; stdout -> out.txt, stderr -> err.txt, code -> $code
  local expected="$1"; shift
  "$bin" "$@" >out.txt 2>err.txt
  code=$?
  if [ "$code" -ne "$expected" ]; then
    echo "FAIL: $tool $* exited $code, expected $expected; stderr:" >&2; cat err.txt >&2
    fail=$((fail + 1))
  else
    pass=$((pass + 1))
  fi
}

# ---- file checks shared by the colav scripts (and any program that writes --out DIR) ----
pyc() {  # pyc FILE EXPR: asserts the Python expression EXPR with d = the JSON in FILE
  python3 -c "import json, math, sys; d = json.load(open(sys.argv[1])); assert $2, d" "$1"
}
check_files_written() {  # check_files_written LABEL DIR FILE...: each DIR/FILE exists and is not empty
  local label="$1" dir="$2"; shift 2
  local f
  for f in "$@"; do check "$label wrote $f" test -s "$dir/$f"; done
}
check_no_png() {  # check_no_png DIR: --no-plots left no PNG in DIR
  check "no PNG in $1 with --no-plots" sh -c '! ls "$1"/*.png >/dev/null 2>&1' sh "$1"
}
check_no_nan() {  # check_no_nan NAME FILE...: no NaN (any case) in the files
  local name="$1"; shift
  check "$name" sh -c '! grep -q -i nan "$@"' sh "$@"
}
check_self_contained_page() {  # check_self_contained_page PAGE: an HTML page that works offline
  check "page $1 exists" test -s "$1"
  check "page $1 has an inline SVG" grep -q "<svg" "$1"
  check "page $1 loads nothing over https" sh -c '! grep -q "https://" "$1"' sh "$1"
  check "page $1 has no <script src=" sh -c '! grep -q "<script[^>]*src=" "$1"' sh "$1"
}
check_bad_config() {  # check_bad_config LABEL KEY OUT ARGS...: `ARGS --out OUT` exits 2 naming KEY, writes nothing
  local label="$1" key="$2" out="$3"; shift 3
  run 2 "$@" --out "$out"
  check "$label names $key" grep -q -- "$key" err.txt
  check "$label: nothing written" test ! -e "$out"
}
check_missing_out() {  # check_missing_out ARGS...: without --out, a usage error (CLI11, >= 100) naming it
  "$bin" "$@" >out.txt 2>err.txt
  code=$?
  check "missing --out is a usage error" test "$code" -ge 100
  check "missing --out names it" grep -q -- "--out" err.txt
}
