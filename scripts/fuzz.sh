#!/usr/bin/env bash
# The fuzzing harness (libFuzzer, Debian's clang, under AddressSanitizer and
# UndefinedBehaviorSanitizer): builds the targets in fuzz/, replays every
# input that ever crashed (fuzz/regressions/TARGET/, each must now pass),
# then fuzzes each target for a bounded time from its seeds
# (fuzz/corpus/TARGET/). A crash, a sanitizer report, a hang (10 s), an
# allocation above 64 MB or an uncaught exception fails the script; the
# input is saved under build/fuzz/artifacts/ (add it to the regressions).
#   scripts/fuzz.sh [SECONDS_PER_TARGET]     (default 20; run by scripts/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
out=build/fuzz
mkdir -p "$out/artifacts"
cxx=${FUZZ_CXX:-clang++}
# UBSan without its alignment, null and vptr checks, as in the sanitizer
# preset (CMakePresets.json; doc/layout.md says why).
flags=(-std=c++17 -O1 -g1 -fsanitize=fuzzer,address,undefined -fno-sanitize=alignment,null,vptr -fno-sanitize-recover=undefined
       -DCGAL_EIGEN3_ENABLED -Iinclude -I/usr/include/eigen3 -w)
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
targets=(fuzz_readers fuzz_algorithms)
# Build the targets side by side (one compiler each; they are independent),
# rebuilding one when its source or any header is newer than its binary.
pids=()
for target in "${targets[@]}"; do
  exe="$out/$target"
  if [ ! -x "$exe" ] || [ -n "$(find fuzz/$target.cpp include -newer "$exe" -print -quit)" ]; then
    echo "=== build $target" >&2
    "$cxx" "${flags[@]}" "fuzz/$target.cpp" -o "$exe.new" -lgmp -lmpfr && mv "$exe.new" "$exe" &
    pids+=($!)
  fi
done
for pid in "${pids[@]}"; do wait "$pid"; done
for target in "${targets[@]}"; do
  exe="$out/$target"
  regressions=(fuzz/regressions/$target/*)
  if [ -e "${regressions[0]}" ]; then
    echo "=== $target: ${#regressions[@]} regression inputs" >&2
    "$exe" -timeout=10 -malloc_limit_mb=64 "${regressions[@]}" 2>"$out/$target.replay.log" ||
      { tail -30 "$out/$target.replay.log" >&2; exit 1; }
  fi
  corpus=$(mktemp -d)
  echo "=== $target: fuzzing for $seconds s" >&2
  "$exe" -max_total_time="$seconds" -timeout=10 -malloc_limit_mb=64 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$out/artifacts/" "$corpus" "fuzz/corpus/$target" 2>"$out/$target.log" ||
    { tail -40 "$out/$target.log" >&2; rm -rf "$corpus"; exit 1; }
  grep -E 'stat::number_of_executed_units|stat::peak_rss_mb' "$out/$target.log" | tr '\n' ' ' >&2
  echo >&2
  rm -rf "$corpus"
done
