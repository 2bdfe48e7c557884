#!/usr/bin/env bash
# The fuzzing harness (libFuzzer, Debian's clang, under AddressSanitizer and
# UndefinedBehaviorSanitizer): builds the targets in fuzz/, replays every
# input that ever crashed (fuzz/regressions/TARGET/, each must now pass),
# then fuzzes each target for a bounded time from its seeds
# (fuzz/corpus/TARGET/, and the shared data's mesh files for the readers).
# A crash, a sanitizer report, a hang (10 s), an
# allocation above 64 MB or an uncaught exception fails the script; the
# input is saved under build/fuzz/artifacts/ (add it to the regressions).
# The targets are built side by side and fuzzed side by side (each is one
# process on one core).
#   scripts/fuzz.sh [SECONDS_PER_TARGET]     (default 20; run by scripts/test.sh)
#   scripts/fuzz.sh --build-only             build the targets, run nothing
#                                            (scripts/test.sh starts it early)
set -euo pipefail
cd "$(dirname "$0")/.."
build_only=false
if [ "${1:-}" = --build-only ]; then build_only=true; shift; fi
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
# Each target's sources: the algorithms' target is two translation units
# (the merge, and the rest: about half of the compiling each), so that its
# build, the longest, takes both cores where it runs alone (the end of
# scripts/test.sh).
declare -A sources=([fuzz_readers]="fuzz/fuzz_readers.cpp"
                    [fuzz_algorithms]="fuzz/fuzz_algorithms.cpp fuzz/fuzz_algorithms_merge.cpp")
# build_target NAME: its sources compiled side by side, then linked.
build_target() {
  local target=$1 src obj status=0
  local objects=() pids=()
  for src in ${sources[$target]}; do
    obj="$out/$(basename "$src" .cpp).o"
    "$cxx" "${flags[@]}" -c "$src" -o "$obj" &
    pids+=($!)
    objects+=("$obj")
  done
  for pid in "${pids[@]}"; do wait "$pid" || status=1; done
  [ "$status" -eq 0 ] || return 1
  "$cxx" "${flags[@]}" "${objects[@]}" -o "$out/$target.new" -lgmp -lmpfr && mv "$out/$target.new" "$out/$target"
}
# Build the targets side by side (they are independent), rebuilding one
# when a source of it, a header of fuzz/ or of the library is newer than its binary.
pids=()
for target in "${targets[@]}"; do
  exe="$out/$target"
  # shellcheck disable=SC2086 # the sources are a word list
  if [ ! -x "$exe" ] || [ -n "$(find ${sources[$target]} fuzz/*.h include -newer "$exe" -print -quit)" ]; then
    echo "=== build $target" >&2
    build_target "$target" &
    pids+=($!)
  fi
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
[ "$status" -eq 0 ] || { echo "fuzz.sh: a target did not build" >&2; exit 1; }
$build_only && exit 0

# One target: its regression inputs, then fuzzing from its seeds. What it
# reports goes to $out/$target.summary, printed in target order below.
fuzz_target() {
  local target=$1 exe="$out/$1" summary="$out/$1.summary"
  : > "$summary"
  local regressions=(fuzz/regressions/$target/*)
  if [ -e "${regressions[0]}" ]; then
    echo "=== $target: ${#regressions[@]} regression inputs" >> "$summary"
    "$exe" -timeout=10 -malloc_limit_mb=64 "${regressions[@]}" 2>"$out/$target.replay.log" ||
      { tail -30 "$out/$target.replay.log" >> "$summary"; return 1; }
  fi
  local corpus
  corpus=$(mktemp -d)
  # The readers' seeds also come from the shared data's real files when the
  # folder is there (never committed: see its SOURCES.md): the small ones
  # whole, the first 4 kB of the others (a file cut short must be refused).
  local data=${PME_DATA_DIR:-../shared/data}
  if [ "$target" = fuzz_readers ] && [ -d "$data" ]; then
    local f code k=0
    while IFS= read -r f; do
      case "$f" in *.off) code='\x00' ;; *.obj) code='\x01' ;; *.ply) code='\x02' ;; *.stl) code='\x03' ;; *) continue ;; esac
      { printf "$code"; head -c 4000 "$f"; } > "$corpus/real_$k"
      k=$((k + 1))
    done < <(find "$data" -type f \( -name '*.off' -o -name '*.obj' -o -name '*.ply' -o -name '*.stl' \) | sort)
    echo "=== $target: $k seeds from $data" >> "$summary"
  fi
  echo "=== $target: fuzzing for $seconds s" >> "$summary"
  "$exe" -max_total_time="$seconds" -timeout=10 -malloc_limit_mb=64 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$out/artifacts/" "$corpus" "fuzz/corpus/$target" 2>"$out/$target.log" ||
    { tail -40 "$out/$target.log" >> "$summary"; rm -rf "$corpus"; return 1; }
  grep -E 'stat::number_of_executed_units|stat::peak_rss_mb' "$out/$target.log" | tr '\n' ' ' >> "$summary"
  echo >> "$summary"
  rm -rf "$corpus"
}
pids=()
for target in "${targets[@]}"; do
  fuzz_target "$target" &
  pids+=($!)
done
status=0
for i in "${!targets[@]}"; do
  wait "${pids[$i]}" || status=1
  cat "$out/${targets[$i]}.summary" >&2
done
exit "$status"
