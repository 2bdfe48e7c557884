#!/usr/bin/env bash
# The PETSc solver through pme_denoise: on one process and under MPI on two
# (mpiexec -np 2), it gives the default solver's result (within 1e-5 of the
# diagonal, 0.1 degree of mean normal error against the clean surface), only
# rank 0 writes and reports, and a failure leaves no output.
#   test_petsc_mpi.sh PME_DENOISE PME_COMPARE PME_GENERATE MPIEXEC
denoise=$1
compare=$2
generate=$3
mpiexec=$4
source "$(dirname "$0")/tool_test_lib.sh"
# Open MPI refuses to start as root unless told; CI runs as root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi() { "$mpiexec" --oversubscribe -np 2 "$@"; }

# A bumpy plane of 14,641 vertices (diagonal about 2.8), and a noisy copy
expect_ok "clean plane" "$generate" bumps 120 1 0.05 -o clean.off
expect_ok "noisy plane" "$generate" bumps 120 1 0.05 --noise 0.3 --seed 7 -o noisy.off
expect_ok "default solver" "$denoise" noisy.off -o default.off
expect_ok "PETSc, one process" "$denoise" noisy.off -o petsc1.off --solver petsc
expect_true "one process: said on stderr" grep -q "^pme_denoise: solver: PETSc conjugate gradients (GAMG, 1 process)$" "$work/err.txt"
expect_ok "PETSc, two processes" mpi "$denoise" noisy.off -o petsc2.off --solver petsc
expect_true "two processes: said once, by rank 0" test "$(grep -c "^pme_denoise: solver: PETSc conjugate gradients (GAMG, 2 processes)$" "$work/err.txt")" = 1
expect_true "two processes: one report of the output" test "$(grep -c "^pme_denoise: wrote petsc2.off" "$work/err.txt")" = 1
for run in petsc1 petsc2; do
  expect_ok "$run against the default's result" "$compare" "$run.off" default.off
  expect_true "$run: within 1e-5 of the diagonal" awk -v d="$(field max_vertex_distance)" 'BEGIN { exit !(d != "" && d <= 2.8e-5) }'
done
expect_ok "default against the clean plane" "$compare" default.off clean.off
default_error=$(field mean_normal_angle_deg)
expect_ok "noisy against the clean plane" "$compare" noisy.off clean.off
noisy_error=$(field mean_normal_angle_deg)
expect_ok "two processes against the clean plane" "$compare" petsc2.off clean.off
expect_true "two processes: the default's normal error within 0.1 degree" \
  awk -v a="$(field mean_normal_angle_deg)" -v b="$default_error" 'BEGIN { d = a - b; exit !(a != "" && b != "" && d < 0.1 && d > -0.1) }'
expect_true "denoised: at least halves the normal error" awk -v a="$default_error" -v b="$noisy_error" 'BEGIN { exit !(a != "" && b != "" && 2 * a <= b) }'
# bad input under MPI: every process fails alike, and nothing is written
expect_true "two processes, unreadable input: fails, writes nothing" \
  bash -c "! \"$mpiexec\" --oversubscribe -np 2 \"$denoise\" missing.off -o bad.off --solver petsc 2>/dev/null && test ! -e bad.off"
finish
