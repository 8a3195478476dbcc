#!/bin/bash
# Regenerates the `s2d bench` table of docs/performance.md (between the "s2d bench" markers)
# from a run of `s2d bench` on this machine, so the numbers there are the tool's own output.
#   scripts/update-bench-table.sh [path/to/s2d] [extra s2d bench options]
set -euo pipefail
cd "$(dirname "$0")/.."
s2d=${1:-build-release/ui/s2d}
shift || true
[ -x "$s2d" ] || { echo "update-bench-table: $s2d is not built (run scripts/main.sh, or pass the binary)" >&2; exit 1; }
out=$(mktemp)
trap 'rm -f "$out" "$out.readme"' EXIT
"$s2d" bench "$@" > "$out"
grep -q '^| stage |' "$out" || { echo "update-bench-table: s2d bench printed no table" >&2; exit 1; }
# Everything between the markers is replaced; the rest of the page is kept as it is.
awk -v table="$out" '
  /<!-- s2d bench: begin -->/ { print; while ((getline line < table) > 0) print line; skip = 1; next }
  /<!-- s2d bench: end -->/ { skip = 0 }
  !skip { print }
' docs/performance.md > "$out.readme"
grep -q '<!-- s2d bench: end -->' "$out.readme" || { echo "update-bench-table: docs/performance.md has no s2d bench markers" >&2; exit 1; }
mv "$out.readme" docs/performance.md
echo "docs/performance.md: bench table updated from $s2d bench $*"
