#!/usr/bin/env bash
# Configures a sanitizer build; sourced by sanitize.sh and fuzz.sh, which share the address build.
#   configure_sanitized address DIR   clang 14, ASan + UBSan, the test suite and the libFuzzer
#                                     targets in one tree (built once, for both jobs)
#   configure_sanitized thread DIR    GCC, TSan
# -O1: sanitized code near full speed at a fraction of the optimiser's compile time; -g1: line
# numbers in the reports without full debug information; unity builds (16 sources a compile):
# the headers parsed once a batch, not once a file. On 2 cores, fresh, with Ninja (2026-12-20):
# the TSan libraries and tests in 1 min 37 s, the clang tree with every test and fuzz target in
# 6 min 55 s (with Make: 2 min 38 s and 7 min 26 s; file by file, about 8 minutes for the TSan
# libraries, estimated, never timed alone).
# The plain build (scripts/build.sh) stays file by file, so a missing include still fails there.
configure_sanitized() {
  local kind=$1 build=$2 root
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  local flags="-O1 -g1"
  local common=(-G Ninja -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_C_FLAGS=$flags"
                -DS2D_BUILD_BENCH=OFF -DS2D_WERROR=ON -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16)
  # A tree configured before with another compiler (the address build was GCC's until the fuzz
  # targets joined it) cannot be reconfigured; its cache goes, the objects are rebuilt.
  if [[ -f "$build/CMakeCache.txt" ]]; then
    local wants_clang=no has_clang=no
    [[ "$kind" == address ]] && wants_clang=yes
    grep -q '^CMAKE_CXX_COMPILER:.*clang' "$build/CMakeCache.txt" && has_clang=yes
    if [[ "$wants_clang" != "$has_clang" ]]; then rm -rf "$build/CMakeCache.txt" "$build/CMakeFiles"; fi
  fi
  source "$root/scripts/ninja-tree.sh"
  forget_tree_not_made_by_ninja "$build"
  case "$kind" in
    address) CC=clang-14 CXX=clang++-14 cmake "${common[@]}" -DS2D_SANITIZE=address -DS2D_FUZZ=ON >/dev/null ;;
    thread) cmake "${common[@]}" -DS2D_SANITIZE=thread >/dev/null ;;
    *) echo "configure_sanitized: unknown sanitizer '$kind' (address, thread)" >&2; return 2 ;;
  esac
}
