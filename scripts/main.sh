#!/usr/bin/env bash
# The main job: install what is missing, build, and design with s2d on the embedded default
# database. With a display it opens the studio (`s2d studio`); without one it runs the
# bundled design scripts headlessly through `s2d design`: a chair, a table, an
# airplane, a vase, a lamp and a bird, each sketched part by part over the class's reference
# model, retrieved in context, assembled and exported as glb, gltf and OBJ with pictures of
# every step. The default database is built on first run (about 6 minutes on 2 cores, used
# class by class as it comes; resumable) and cached under ${XDG_CACHE_HOME:-~/.cache}/s2d.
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
# On a first run the default database builds beside the work, class group by class group, and
# is cached once complete (resumable after a kill): the studio opens at once and shows each
# class's progress; the headless designs start with the smallest group (vases), each waiting
# only for its own class while the build goes on with the next one's.
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
  exec "$s2d" studio default --out "$out/studio"
fi
scripts=()
for demo in vase lamp chair table airplane bird; do scripts+=(--script "$root/ui/demos/demo-$demo.json"); done
"$s2d" design default "${scripts[@]}" --out "$out"
"$s2d" default-database  # finishes and caches what the designs left (nothing, when all six classes were needed)
"$s2d" generate --out "$out/collection"
echo "main: designs in $out/demo-*/ (design.glb, design-shaded.png, steps/*.png); collection sheet $out/collection/contact_sheet.png"
