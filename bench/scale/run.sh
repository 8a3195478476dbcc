#!/usr/bin/env bash
# Retrieval at scale: generated collections of 300, 1,000, 3,000 and 10,000 models,
# each built as a sharded build (s2d vocabularies on a 300-model sample, 2 shards, s2d merge,
# the merge timed), then bench/scale_bench on all of them: file size, load time, index memory,
# retrieval per part. 4 views per part instead of 169: a full build of 10,000 models would take
# about 2.5 hours on 2 cores (6.9M drawings at 2.6 ms of CPU each, estimated); the per-query cost depends on the parts in one view, not on how many
# views there are (the sketch is matched in the one view nearest the user's).
#   bench/scale/run.sh [build|measure|all] [OUT]   (default: all, build/scale)
#   S2D_SCALE_SIZES="300 1000" to choose the sizes.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
what=${1:-all}
out=${2:-$root/build/scale}
s2d=${S2D:-$root/build/ui/s2d}
bench=${S2D_SCALE_BENCH:-$root/build/bench/scale_bench}
sizes=(${S2D_SCALE_SIZES:-300 1000 3000 10000})
views="--views 4 --vocab 2500 --vocab-samples 300000"
mkdir -p "$out"
if [[ "$what" == build || "$what" == all ]]; then
  for n in "${sizes[@]}"; do
    db="$out/generated-$n.s2db"
    [[ -f "$db" ]] && { echo "scale: $db is there"; continue; }
    work="$out/work-$n"
    rm -rf "$work"
    mkdir -p "$work"
    "$s2d" generate --count "$n" --out "$work/collection" > /dev/null
    start=$(date +%s.%N)
    "$s2d" vocabularies "$work/collection" $views --sample 300 --backend cpu --out "$work/V.s2dvs" 2>/dev/null | tail -n 1
    for k in 0 1; do
      "$s2d" build "$work/collection" --vocabularies "$work/V.s2dvs" --shard "$k/2" --backend cpu --out "$work/shard-$k.s2db" 2>/dev/null | tail -n 2
    done
    "$s2d" merge "$work/shard-0.s2db" "$work/shard-1.s2db" --out "$db" | tee "$work/merge.txt"
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" -v n="$n" 'BEGIN { printf "scale: %d models built in %.0f s (vocabularies, 2 shards, merge; one after another)\n", n, b - a }' | tee "$work/build.txt"
    rm -rf "$work/collection"
  done
fi
if [[ "$what" == measure || "$what" == all ]]; then
  dbs=()
  for n in "${sizes[@]}"; do dbs+=("$out/generated-$n.s2db"); done
  "$bench" "${dbs[@]}" --queries 200 --json "$out/scale.json" --plot "$out/scale.png" | tee "$out/scale.md"
fi
