#!/usr/bin/env bash
# Builds the voyage-decoding fuzz target with clang (libFuzzer + AddressSanitizer +
# UndefinedBehaviorSanitizer, leaks checked) and runs it for a bounded time on a corpus seeded
# from the conformance files (each line of ../shared/corpus/{ais,nmea,voyages} a seed).
# Usage: bash scripts/fuzz.sh [SECONDS]   (default 60)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
out="$root/build-fuzz"
mkdir -p "$out/corpus"
clang++ -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$root/libvoyage/include" "$root"/libvoyage/src/*.cpp "$root/tests/fuzz/fuzz_voyage.cpp" \
  -o "$out/fuzz_voyage"
# Seeds: every line of the conformance corpora as a one-line stream (prefix byte 0: lenient
# stream), plus each whole file in strict mode (prefix byte 2).
shared="$root/../shared/corpus"
if [ -d "$shared" ] && [ -z "$(ls -A "$out/corpus")" ]; then
  python3 - "$shared" "$out/corpus" <<'PY'
import hashlib, pathlib, sys
src, dst = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
def put(data):
    (dst / hashlib.sha1(data).hexdigest()).write_bytes(data)
for f in sorted(src.glob("*/*")):
    if not f.is_file() or f.suffix in (".jsonl", ".json", ".md", ".py", ".js", ".chk"):
        continue
    raw = f.read_bytes()
    put(b"\x02" + raw[:4000])
    for line in raw.splitlines()[:400]:
        put(b"\x00" + line)
PY
fi
# detect_stack_use_after_return: views into moved small strings are stack memory in the harness.
ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1 \
  "$out/fuzz_voyage" -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=2048 -print_final_stats=1 "$out/corpus" \
  > "$out/fuzz.log" 2>&1 || { tail -60 "$out/fuzz.log"; exit 1; }
tail -8 "$out/fuzz.log"
