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
"$root/scripts/build.sh" -DS2D_WERROR=ON
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d /tmp/s2d-xdg.XXXXXX)}
(cd "${S2D_BUILD_DIR:-$root/build}" && ctest --output-on-failure -j "$(nproc)" --timeout 900)
# Then the fuzz targets' short runs: each on the inputs that once broke it, then 5 s of
# fuzzing (issue 16). S2D_TEST_SANITIZERS=1 also runs the suite under ASan + UBSan and the
# threaded tests under TSan (not yet in CI by default: their cost on CI's two cores is not
# measured; see the README).
S2D_FUZZ_SECONDS=${S2D_FUZZ_SECONDS:-5} S2D_FUZZ_TIMEOUT=${S2D_FUZZ_TIMEOUT:-5} "$root/scripts/fuzz.sh"
if [[ "${S2D_TEST_SANITIZERS:-0}" == 1 ]]; then
  "$root/scripts/sanitize.sh" address
  "$root/scripts/sanitize.sh" thread
fi
