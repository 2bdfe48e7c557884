#!/usr/bin/env bash
# Installs the library from a build folder to a temporary prefix, then
# configures, builds and runs this outside project against it with
# find_package (run by scripts/test.sh).
#   test/consumer/run.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
cd "$(dirname "$0")"
prefix=$(mktemp -d)
out=$(mktemp -d)
trap 'rm -rf "$prefix" "$out"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S . -B "$out" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$out" >/dev/null
"$out"/pme_consumer
