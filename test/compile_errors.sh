#!/usr/bin/env bash
# Builds compile_errors.cpp (a target outside `all`) and checks that it
# fails with exactly one error per mistake in it, each ours.
#   compile_errors.sh BUILD_DIR
set -uo pipefail
build=$1
log=$(mktemp)
trap 'rm -f "$log"' EXIT
messages=(
  "Poisson_deformation(mesh, settings): the settings are a named parameter"
  "Normal_driven_filter(mesh, settings): the settings are a named parameter"
  "Poisson_merger(a, ha, b, hb, settings): the settings are a named parameter"
  "sparse_linear_solver: the solver traits must model PoissonFactorizationTraits"
  "the sparse_linear_solver named parameter must have the class's SolverTraits type"
)
if cmake --build "$build" --target pme_compile_errors >"$log" 2>&1; then
  echo "FAILED: the mistakes compiled"
  exit 1
fi
fails=0
for m in "${messages[@]}"; do
  n=$(grep -cF "error: static assertion failed: $m" "$log")
  if [ "$n" = 1 ]; then echo "ok: one error: $m"; else echo "FAILED: $n errors: $m"; fails=$((fails + 1)); fi
done
errors=$(grep -c ': error: ' "$log")
if [ "$errors" = "${#messages[@]}" ]; then
  echo "ok: no other error"
else
  echo "FAILED: $errors errors for ${#messages[@]} mistakes:"
  grep ': error: ' "$log" | head -10
  fails=$((fails + 1))
fi
exit $((fails > 0))
