#!/usr/bin/env bash
# The main job: install what is missing, build, and run the most complete s2d job there is.
# Today that is `s2d contours`: suggestive-contour drawings of bundled meshes from all 169
# view-sphere directions, written as PNGs and contact sheets to ./s2d-output/.
# (The studio and the headless design session will take over this script as they land.)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d /tmp/s2d-xdg.XXXXXX)}
s2d="${S2D_BUILD_DIR:-$root/build}/ui/s2d"
out=${S2D_OUTPUT_DIR:-$root/s2d-output}
"$s2d" devices
for mesh in builtin:vase builtin:torus; do
  "$s2d" contours "$mesh" --out "$out/contours-${mesh#builtin:}"
done
echo "main: contact sheets in $out/contours-*/contact_sheet.png"
