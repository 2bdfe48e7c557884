#!/usr/bin/env bash
# Builds each case of compile_errors.cpp (targets outside `all`) and checks
# that it fails with exactly one error, ours.
#   compile_errors.sh BUILD_DIR
set -uo pipefail
build=$1
fails=0
check() { # case, the message expected
  local log
  log=$(mktemp)
  if cmake --build "$build" --target "pme_compile_error_$1" >"$log" 2>&1; then
    echo "FAILED: $1: compiled"
    fails=$((fails + 1))
  elif ! grep -q "error: static assertion failed: $2" "$log"; then
    echo "FAILED: $1: not our message"
    grep "error" "$log" | head -5
    fails=$((fails + 1))
  elif [ "$(grep -c ': error: ' "$log")" != 1 ]; then
    echo "FAILED: $1: more than one error"
    grep ': error: ' "$log" | head -5
    fails=$((fails + 1))
  else
    echo "ok: $1: one error, ours"
  fi
  rm -f "$log"
}
check settings_as_argument "Poisson_deformation(mesh, settings): the settings are a named parameter"
check filter_settings_as_argument "Normal_driven_filter(mesh, settings): the settings are a named parameter"
check merge_settings_as_argument "Poisson_merger(a, ha, b, hb, settings): the settings are a named parameter"
check solver_not_a_model "sparse_linear_solver: the solver traits must model PoissonFactorizationTraits"
check solver_type_mismatch "the sparse_linear_solver named parameter must have the class's SolverTraits type"
exit $((fails > 0))
