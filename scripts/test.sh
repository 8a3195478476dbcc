#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs the whole test suite
# (GoogleTest through CTest, headless on lavapipe, Khronos validation layer on).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
# The glTF Validator comes from npm: without a network its tests are skipped, except in CI.
if ! "$root/scripts/install-test-tools.sh"; then
  [[ "${CI:-}" == true ]] && exit 1
  echo "test: the glTF validator could not be installed; its tests will be skipped"
fi
# In CI the plain tree is built without debug information: GCC makes the same code with or
# without -g, and the line tables cost about 30% of each compile (session_test.cpp 21.8 s with
# -g, 14.4 s without; docs/testing.md, "Time"). A local run keeps RelWithDebInfo's -g for gdb and perf.
plain_flags=(-DS2D_WERROR=ON)
if [[ "${CI:-}" == true ]]; then
  plain_flags+=("-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -DNDEBUG")
fi
"$root/scripts/build.sh" "${plain_flags[@]}"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d /tmp/s2d-xdg.XXXXXX)}
# CTest runs as many tests at once as there are cores, each with an OpenMP thread a core: an
# OpenMP thread that waits should sleep, not spin on a core another test needs. Measured on
# 2 cores, 15 OpenMP-heavy tests: 37.0 s spinning (the default), 25.0 s passive (plain); 13
# under ASan: 142 s, 117 s. The sanitizer jobs below inherit it.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
(cd "${S2D_BUILD_DIR:-$root/build}" && ctest --output-on-failure -j "$(nproc)" --timeout 900)
# Then the sanitizer jobs (docs/testing.md says what runs under which):
# the suite under ASan + UBSan in the clang tree that also holds the fuzz targets, each fuzz
# target's short run (the inputs that once broke it, then 5 s of fuzzing), and the threaded tests
# under TSan. S2D_TEST_SANITIZERS=0 leaves them out of a local run; CI always runs them.
if [[ "${S2D_TEST_SANITIZERS:-1}" == 1 || "${CI:-}" == true ]]; then
  "$root/scripts/sanitize.sh" address
  S2D_FUZZ_SECONDS=${S2D_FUZZ_SECONDS:-5} S2D_FUZZ_TIMEOUT=${S2D_FUZZ_TIMEOUT:-5} "$root/scripts/fuzz.sh"
  "$root/scripts/sanitize.sh" thread
fi
