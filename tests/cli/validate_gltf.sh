#!/usr/bin/env bash
# Runs the Khronos glTF Validator on the given files. scripts/install-test-tools.sh installs it
# (Node.js and the gltf-validator npm package); without it the test is skipped (exit 77),
# except in CI, where it must be there.
set -euo pipefail
dir=${S2D_GLTF_VALIDATOR_DIR:?}
if ! command -v node >/dev/null || [[ ! -d "$dir/node_modules/gltf-validator" ]]; then
  if [[ "${CI:-}" == true ]]; then
    echo "validate_gltf: the glTF validator is not installed in $dir (scripts/install-test-tools.sh)" >&2
    exit 1
  fi
  echo "validate_gltf: skipped, no glTF validator in $dir (run scripts/install-test-tools.sh)"
  exit 77
fi
exec node "$(dirname "$0")/validate_gltf.js" "$dir" "$@"
