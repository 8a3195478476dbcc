#!/usr/bin/env bash
# Sourced by build.sh and configure-sanitized.sh: every s2d tree is built with Ninja. Make runs
# a target's compiles only after everything it links against is built, so with few large
# compiles a target (the unity-built sanitizer trees) one of two cores sat idle; Ninja starts
# any compile whose inputs are there (the ASan tree: 8 min 27 s with Make, 7 min 13 s with
# Ninja, fresh, 2 cores). A tree an earlier s2d configured for Make cannot change generator:
# its cache goes and its objects are built again, once.
forget_tree_not_made_by_ninja() {
  local build=$1
  if [[ -f "$build/CMakeCache.txt" ]] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=Ninja' "$build/CMakeCache.txt"; then
    echo "build: $build was configured for another generator; configuring it again for Ninja (a full rebuild)"
    rm -rf "$build/CMakeCache.txt" "$build/CMakeFiles"
  fi
}
