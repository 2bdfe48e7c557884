#!/usr/bin/env bash
# Installs the library from a build folder to a temporary prefix, then
# configures, builds and runs this outside project against it with
# find_package (run by scripts/test.sh); where PETSc and mpiexec are
# installed, through its PETSc component, and runs it again with PETSc's
# solver on two processes.
#   test/consumer/run.sh BUILD_DIR
set -euo pipefail
if [ $# -ne 1 ] || [ ! -f "$1/cmake_install.cmake" ]; then
  echo "usage: test/consumer/run.sh BUILD_DIR (a configured and built folder of this project)" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
cd "$(dirname "$0")"
prefix=$(mktemp -d)
out=$(mktemp -d)
trap 'rm -rf "$prefix" "$out"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
petsc=OFF
if pkg-config --exists petsc 2>/dev/null && command -v mpiexec >/dev/null; then petsc=ON; fi
cmake -S . -B "$out" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release -DPME_CONSUMER_PETSC=$petsc >/dev/null
cmake --build "$out" >/dev/null
"$out"/pme_consumer
if [ "$petsc" = ON ]; then
  # Open MPI refuses to start as root unless told; CI runs as root.
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpiexec --oversubscribe -np 2 "$out"/pme_consumer petsc 2
fi
