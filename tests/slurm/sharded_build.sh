#!/usr/bin/env bash
# The sharded build through a real Slurm: a single-node cluster started here (Debian's slurmctld,
# slurmd and munge; scripts/slurm/local-cluster.sh), a generated collection of 12 models built
# as 3 shards by scripts/slurm/submit-build.sh (vocabularies -> job array -> merge, with
# dependencies), and the merged database compared with the one-machine build of the same
# collection with the same vocabulary set: the same models, the same matching data, the same
# representatives.
#   sharded_build.sh S2D ROOT OUT
# Exit 77 (skipped) when Slurm is not installed, except in CI, where that is a failure.
set -euo pipefail
s2d=${1:?S2D} root=${2:?ROOT} out=${3:?OUT}
for tool in munged slurmctld slurmd sbatch; do
  if ! command -v "$tool" >/dev/null; then
    echo "slurm test: $tool is missing (scripts/install-test-tools.sh installs Slurm and munge)"
    [[ "${CI:-}" == true ]] && exit 1
    exit 77
  fi
done
rm -rf "$out"
mkdir -p "$out"
cluster="$out/cluster"
# Stopping the cluster must not change the test's result: a failed stop is reported, not fatal.
trap 'bash "$root/scripts/slurm/local-cluster.sh" stop "$cluster" || echo "slurm test: stopping the cluster failed"' EXIT
bash "$root/scripts/slurm/local-cluster.sh" start "$cluster"
export SLURM_CONF="$cluster/slurm.conf"

"$s2d" generate --count 12 --out "$out/collection" > /dev/null
views="--views 6 --size 96 --vocab 24 --vocab-samples 4000 --kmeans-iterations 4"
status=0
timeout 900 bash "$root/scripts/slurm/submit-build.sh" --shards 3 --work "$out/work" --out "$out/merged.s2db" --s2d "$s2d" \
  --sample 12 --vocabulary-options "$views" --wait -- "$out/collection" --backend cpu || status=$?
if ((status)); then
  echo "slurm test: the sharded build failed (exit $status); the jobs' logs:"
  for log in "$out"/work/*.log; do echo "--- $log"; cat "$log"; done
  squeue || true
  tail -n 20 "$cluster/log/slurmctld.log"
  exit 1
fi
cat "$out/work/jobs.txt"
for k in 0 1 2; do
  grep -q "shard $k of 3: [0-9]* models" "$out/work/shard-$k.log" || { echo "slurm test: shard $k's log says no shard:"; cat "$out/work/shard-$k.log"; exit 1; }
done
grep -q "merged 3 shards: 12 models" "$out/work/merge.log" || { echo "slurm test: the merge's log:"; cat "$out/work/merge.log"; exit 1; }

"$s2d" build "$out/collection" --vocabularies "$out/work/V.s2dvs" --backend cpu --out "$out/one-machine.s2db" > /dev/null
summary() { "$s2d" info "$1" | grep -E '^  (models: XXH3|matching data: XXH3|representatives)'; }
merged=$(summary "$out/merged.s2db")
one=$(summary "$out/one-machine.s2db")
echo "merged:"; echo "$merged"
echo "one machine:"; echo "$one"
if [[ "$merged" != "$one" || $(echo "$merged" | wc -l) -ne 3 ]]; then
  echo "slurm test: the merged database differs from the one-machine build"
  exit 1
fi
echo "slurm test: 3 shards through Slurm equal the one-machine build"
