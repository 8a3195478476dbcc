#!/usr/bin/env bash
# The main job: install what is missing, build, and design with s2d on the embedded default
# database. With a display it opens the studio (`s2d studio`); without one it runs the
# bundled design scripts headlessly through `s2d design`: a chair, a table, an
# airplane, a vase, a lamp and a bird, each sketched part by part over the class's reference
# model, retrieved in context, assembled and exported as glb, gltf and OBJ with pictures of
# every step. The default database is built on first run (about 6 minutes on 2 cores, with a
# progress bar; resumable) and cached under ${XDG_CACHE_HOME:-~/.cache}/s2d.
# Everything goes under ./s2d-output/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
# The tool alone, optimised, in its own folder: tests and benchmarks belong to the test command.
export S2D_BUILD_DIR=${S2D_BUILD_DIR:-$root/build-release}
S2D_BUILD_TARGET=s2d "$root/scripts/build.sh" -DCMAKE_BUILD_TYPE=Release -DS2D_BUILD_TESTS=OFF -DS2D_BUILD_BENCH=OFF
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d /tmp/s2d-xdg.XXXXXX)}
s2d="$S2D_BUILD_DIR/ui/s2d"
out=${S2D_OUTPUT_DIR:-$root/s2d-output}
"$s2d" devices
"$s2d" default-database
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
  exec "$s2d" studio default --out "$out/studio"
fi
"$s2d" generate --out "$out/collection"
for demo in chair table airplane vase lamp bird; do
  "$s2d" design default --script "$root/ui/demos/demo-$demo.json" --out "$out/design-$demo"
done
echo "main: designs in $out/design-*/ (design.glb, design-shaded.png, steps/*.png); collection sheet $out/collection/contact_sheet.png"
