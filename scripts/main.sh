#!/usr/bin/env bash
# The main job: install what is missing, build, and run the most complete s2d job there is.
# Today: build (on first run) and describe the embedded default database, write the generated
# collection with a contact sheet, and draw suggestive contours of bundled meshes from all 169
# view-sphere directions, all under ./s2d-output/.
# (The studio and the headless design session will take over this script as they land.)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d /tmp/s2d-xdg.XXXXXX)}
s2d="${S2D_BUILD_DIR:-$root/build}/ui/s2d"
out=${S2D_OUTPUT_DIR:-$root/s2d-output}
"$s2d" devices
"$s2d" default-database
"$s2d" generate --out "$out/collection"
for mesh in builtin:vase builtin:torus; do
  "$s2d" contours "$mesh" --out "$out/contours-${mesh#builtin:}"
done
echo "main: the collection's contact sheet is $out/collection/contact_sheet.png; contour sheets in $out/contours-*/"
