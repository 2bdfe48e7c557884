#!/usr/bin/env bash
# Try the library with a mouse: installs what is missing, builds CGAL Lab
# (CGAL 5.5's Polyhedron demo, from Debian's libcgal-demo) with the Poisson
# editing plugin (release preset, target cgal_lab; minutes of compiling
# the first time), and starts it on the files given, if any. The
# plugin's menu is Operations > Poisson editing; its dock widget opens with
# the first action.
#   bash scripts/cgal-lab.sh [MESH.off ...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-dependencies.sh
cmake --preset release -DPME_CGAL_LAB=ON -DPME_CGAL_LAB_USER_PLUGINS=ON >/dev/null
cmake --build --preset release -j"$(nproc)" --target cgal_lab
files=()
for f in "$@"; do files+=("$(realpath "$f")"); done
exec build/release/cgal_lab/build/Polyhedron_3 "${files[@]}"
