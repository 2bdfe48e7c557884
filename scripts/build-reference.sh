#!/usr/bin/env bash
# Builds the API reference from the headers' Doxygen comments (doc/Doxyfile)
# into build/doc/html; fails, listing them, if Doxygen warns (an
# undocumented public entity, a broken command). Run by scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf build/doc
mkdir -p build/doc
doxygen doc/Doxyfile >/dev/null
if [ -s build/doc/warnings.txt ]; then
  echo "reference: $(wc -l <build/doc/warnings.txt) lines of Doxygen warnings:" >&2
  cat build/doc/warnings.txt >&2
  exit 1
fi
echo "reference: build/doc/html/index.html (no warning)" >&2
