#!/usr/bin/env bash
# Configures and builds s2d into build/ (or $S2D_BUILD_DIR). Extra arguments go to cmake;
# S2D_BUILD_TARGET builds that target alone (default: everything).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${S2D_BUILD_DIR:-$root/build}
source "$root/scripts/ninja-tree.sh"
forget_tree_not_made_by_ninja "$build"
cmake -G Ninja -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
if [[ -n "${S2D_BUILD_TARGET:-}" ]]; then
  cmake --build "$build" -j "$(nproc)" --target "$S2D_BUILD_TARGET"
else
  cmake --build "$build" -j "$(nproc)"
fi
