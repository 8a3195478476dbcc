#!/usr/bin/env bash
# Formats every C++ file of the tree in the layout of .clang-format (the test format.check
# holds the tree to it).
set -euo pipefail
cd "$(dirname "$0")/.."
formatter=$(command -v clang-format-14 || command -v clang-format || true)
if [[ -z "$formatter" ]]; then
  echo "format.sh: clang-format is not installed (Debian: apt-get install clang-format-14)" >&2
  exit 1
fi
git ls-files -- 'engine/*.h' 'engine/*.cpp' 'database/*.h' 'database/*.cpp' 'ui/*.h' 'ui/*.cpp' 'tests/*.h' 'tests/*.cpp' 'bench/*.h' 'bench/*.cpp' |
  grep -v '^tests/fixtures/' | xargs "$formatter" -i
