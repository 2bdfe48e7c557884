#!/usr/bin/env bash
# The fuzzing harness (libFuzzer under AddressSanitizer and
# UndefinedBehaviorSanitizer): the targets of fuzz/ are entry points of the
# sanitizer preset's test program (Clang; PME_TEST_FUZZ_TARGETS in
# test/CMakeLists.txt: compiled in the unity batches that instantiate the
# same readers and algorithms, not as programs of their own), which this
# script builds first if it is not up to date (nothing to do after the
# test command's sanitizer build). It replays every input that ever crashed
# (fuzz/regressions/TARGET/, each must now pass), then fuzzes each target
# for a bounded time from its seeds (fuzz/corpus/TARGET/, and the shared
# data's mesh files for the readers).
# A crash, a sanitizer report, a hang (10 s), an
# allocation above 64 MB or an uncaught exception fails the script; the
# input is saved under build/fuzz/artifacts/ (add it to the regressions).
# The targets are fuzzed side by side (each is one process on one core).
#   scripts/fuzz.sh [SECONDS_PER_TARGET]     (default 20; run by scripts/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
out=build/fuzz
mkdir -p "$out/artifacts"
program=build/sanitize/test/pme_tests
# The sanitizer preset, configured once and built as the test command does.
[ -f build/sanitize/CMakeCache.txt ] || cmake --preset sanitize >/dev/null
if ! cmake --build --preset sanitize --target pme_tests -j"$(nproc)" >"$out/build.log" 2>&1; then
  tail -40 "$out/build.log" >&2
  echo "fuzz.sh: the sanitizer preset's test program did not build (log: $out/build.log)" >&2
  exit 1
fi
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
targets=(fuzz_readers fuzz_algorithms)

# One target: its regression inputs, then fuzzing from its seeds. What it
# reports goes to $out/$target.summary, printed in target order below.
fuzz_target() {
  local target=$1 summary="$out/$1.summary"
  : > "$summary"
  local regressions=(fuzz/regressions/$target/*)
  if [ -e "${regressions[0]}" ]; then
    echo "=== $target: ${#regressions[@]} regression inputs" >> "$summary"
    "$program" --fuzz="$target" -timeout=10 -malloc_limit_mb=64 "${regressions[@]}" 2>"$out/$target.replay.log" ||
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
  "$program" --fuzz="$target" -max_total_time="$seconds" -timeout=10 -malloc_limit_mb=64 -max_len=4096 -print_final_stats=1 \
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
