#!/usr/bin/env bash
# The README's demo command: installs what is missing, builds the release
# preset and runs the demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-dependencies.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target engine_reconstruct
mkdir -p out/demo
cd out/demo
../../build/release/examples/engine_reconstruct "$@"
echo "demo output in out/demo"
