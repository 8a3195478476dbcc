#!/usr/bin/env bash
# The main job: install what is missing, build, and run the most complete s2d job there is.
# Today: build (on first run) and describe the embedded default database; write the generated
# collection with a contact sheet; build a small database with its views (36 models, 24 views,
# 200 words) and query it with a bundled sketch of a chair back, writing the gallery of
# candidates and suggestions; draw suggestive contours of bundled meshes from all 169
# view-sphere directions. Everything goes under ./s2d-output/.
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
"$s2d" generate --count 36 --no-sheet --out "$out/demo-collection"
"$s2d" build "$out/demo-collection" --views 24 --vocab 200 --vocab-samples 100000 --out "$out/demo.s2db"
"$s2d" info "$out/demo.s2db" --sheet "$out/demo-models.png"
"$s2d" query "$out/demo.s2db" --class chair --label back --sketch "$root/ui/demos/sketch-chair-back.json" \
  --view 20,15 --top 10 --gallery "$out/query-gallery.png" --suggest 3
for mesh in builtin:vase builtin:torus; do
  "$s2d" contours "$mesh" --out "$out/contours-${mesh#builtin:}"
done
echo "main: collection sheet $out/collection/contact_sheet.png, query gallery $out/query-gallery.png, contour sheets in $out/contours-*/"
