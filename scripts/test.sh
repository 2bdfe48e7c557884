#!/usr/bin/env bash
# The README's test command: installs what is missing, then builds and runs
# the whole test suite in the release preset (with CGAL Lab, the Poisson
# editing plugin and its headless check under Xvfb) and the library's tests in the
# debug AddressSanitizer/UBSan preset, then installs the library to a temporary
# prefix and builds an outside project against it with find_package, and
# fuzzes the readers and the one-call functions for a bounded time
# (scripts/fuzz.sh), builds the Doxygen reference, failing on any warning, and (with the
# release preset) renders the manual's figures into build/fig-check.
#   scripts/test.sh            everything
#   scripts/test.sh release    one preset only (release or sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-dependencies.sh
jobs=$(nproc)
# Each phase's start is printed with the seconds since this script began,
# so a run's log tells where its time went.
phase() { echo "=== $* (at ${SECONDS} s)" >&2; }
presets=("$@")
[ ${#presets[@]} -eq 0 ] && presets=(release sanitize)
mkdir -p build

# Side jobs: work of one process each that needs nothing from the phases
# after it (the outside project, the figures) runs at
# the lowest priority beside them, on the core a build or a test run leaves
# idle (a configure step, the last unity batch alone, the serial CGAL Lab
# session). Each writes build/side-NAME.log, printed when it is waited for;
# a failed side job fails the script there. Each is a session of its own
# (setsid), killed if the script stops early; Linux shares the CPU between
# sessions first ("autogroups"), so each also lowers its session's priority
# (/proc/self/autogroup), or it would take half the CPU from the builds.
declare -A side_pid=()
side() {
  local name=$1
  shift
  phase "side job $name started (build/side-$name.log)"
  setsid -w bash -c 'echo 19 >/proc/self/autogroup 2>/dev/null || true; exec nice -n 19 "$@"' side "$@" \
    >"build/side-$name.log" 2>&1 &
  side_pid[$name]=$!
}
wait_side() {
  local status=0
  wait "${side_pid[$1]}" || status=$?
  unset "side_pid[$1]"
  cat "build/side-$1.log" >&2
  [ "$status" -eq 0 ] || { echo "side job $1 failed (exit $status)" >&2; exit 1; }
}
cleanup() {
  local pid
  for pid in "${side_pid[@]}"; do kill -- -"$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

for preset in "${presets[@]}"; do
  phase "preset $preset"
  # Release builds the two benchmarks the figures need (the others are
  # targets by name: cmake --build --preset release --target engine_benchmark);
  # the sanitizer preset (Clang) builds the library's tests in the same two
  # unity batches as release, with the fuzz targets in them, runs the
  # mesh-generic ones on Surface_mesh only (release runs them on every mesh
  # type), and builds no tools (their tests run in release; the readers and
  # algorithms they call are fuzzed under ASan below).
  extra=()
  [ "$preset" = release ] && extra=(-DPME_BENCHMARKS="deform_benchmark;denoise_benchmark" -DPME_CGAL_LAB_USER_PLUGINS=OFF)
  cmake --preset "$preset" "${extra[@]}" >/dev/null
  cmake --build --preset "$preset" -j"$jobs"
  if [ "$preset" = "${presets[0]}" ]; then
    # The installed package used from an outside project.
    side consumer bash test/consumer/run.sh build/"$preset"
  fi
  if [ "$preset" = release ]; then
    # The manual's figures, rendered by the release build's programs.
    side figures python3 doc/make_figures.py --build build/release --out build/fig-check
  fi
  phase "preset $preset: tests"
  ctest --preset "$preset" -j"$jobs"
done

phase "install and find_package from an outside project (side job)"
wait_side consumer

phase "fuzzing: the readers and the one-call functions (libFuzzer, ASan, UBSan; scripts/fuzz.sh)"
# The fuzz targets are in the sanitizer preset's test program (built above
# when that preset ran; fuzz.sh builds it otherwise).
bash scripts/fuzz.sh "${PME_FUZZ_SECONDS:-20}"

phase "the Doxygen reference (fails on any warning)"
bash scripts/build-reference.sh

if [[ " ${presets[*]} " == *" release "* ]]; then
  phase "the manual's figures render (doc/make_figures.py into build/fig-check; side job)"
  wait_side figures
  # The renders are deterministic (one POV-Ray thread, no jitter, no date):
  # a difference means doc/fig is older than the code, or another CPU's
  # rounding. Reported, not failed.
  for f in build/fig-check/*.png; do
    cmp -s "$f" "doc/fig/$(basename "$f")" || echo "note: $(basename "$f") differs from doc/fig (re-run python3 doc/make_figures.py)" >&2
  done
fi
phase "done"
