#!/usr/bin/env bash
# What the tests need beyond the build: clang with libFuzzer and its OpenMP (the fuzz targets,
# scripts/fuzz.sh), Slurm and munge (a single-node cluster the sharded-build test starts,
# scripts/slurm/local-cluster.sh runs its own daemons; nothing here configures the system's), Node.js and the Khronos
# glTF Validator (npm package gltf-validator, pinned), installed into .cache/gltf-validator of
# the checkout.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
validator_version=2.0.0-dev.3.10
dir=${S2D_GLTF_VALIDATOR_DIR:-$root/.cache/gltf-validator}
packages=(clang-14 clang-format-14 libclang-rt-14-dev libomp-14-dev slurmctld slurmd slurm-client munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-test-tools: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "install-test-tools: installing nodejs npm"
  export DEBIAN_FRONTEND=noninteractive
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends nodejs npm
fi
if [[ "$(node -p "try{require('$dir/node_modules/gltf-validator/package.json').version}catch(e){''}" 2>/dev/null)" != "$validator_version" ]]; then
  echo "install-test-tools: installing gltf-validator $validator_version into $dir"
  mkdir -p "$dir"
  npm install --silent --no-audit --no-fund --prefix "$dir" "gltf-validator@$validator_version"
else
  echo "install-test-tools: gltf-validator $validator_version present"
fi
