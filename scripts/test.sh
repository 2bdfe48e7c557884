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

for preset in "${presets[@]}"; do
  phase "preset $preset"
  # Release builds the two benchmarks the figures need (the others are
  # targets by name: cmake --build --preset release --target engine_benchmark);
  # the sanitizer preset builds the library's tests in the same two unity
  # batches as release, runs the mesh-generic ones on Surface_mesh only
  # (release runs them on every mesh type), and builds no tools (their tests
  # run in release; the readers and algorithms they call are fuzzed under
  # ASan below).
  extra=()
  [ "$preset" = release ] && extra=(-DPME_BENCHMARKS="deform_benchmark;denoise_benchmark" -DPME_CGAL_LAB_USER_PLUGINS=OFF)
  cmake --preset "$preset" "${extra[@]}" >/dev/null
  cmake --build --preset "$preset" -j"$jobs"
  phase "preset $preset: tests"
  ctest --preset "$preset" -j"$jobs"
done

phase "install and find_package from an outside project"
prefix=$(mktemp -d)
consumer_build=$(mktemp -d)
trap 'rm -rf "$prefix" "$consumer_build"' EXIT
cmake --install build/"${presets[0]}" --prefix "$prefix" >/dev/null
cmake -S test/consumer -B "$consumer_build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$consumer_build" -j"$jobs" >/dev/null
"$consumer_build"/pme_consumer

phase "fuzzing: the readers and the one-call functions (libFuzzer, ASan, UBSan; scripts/fuzz.sh)"
bash scripts/fuzz.sh "${PME_FUZZ_SECONDS:-20}"

phase "the Doxygen reference (fails on any warning)"
bash scripts/build-reference.sh

if [[ " ${presets[*]} " == *" release "* ]]; then
  phase "the manual's figures render (doc/make_figures.py into build/fig-check)"
  python3 doc/make_figures.py --build build/release --out build/fig-check
  # The renders are deterministic (one POV-Ray thread, no jitter, no date):
  # a difference means doc/fig is older than the code, or another CPU's
  # rounding. Reported, not failed.
  for f in build/fig-check/*.png; do
    cmp -s "$f" "doc/fig/$(basename "$f")" || echo "note: $(basename "$f") differs from doc/fig (re-run python3 doc/make_figures.py)" >&2
  done
fi
phase "done"
