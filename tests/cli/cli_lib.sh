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
