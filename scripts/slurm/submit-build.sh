#!/usr/bin/env bash
# Submits a sharded s2d build to Slurm as three dependent jobs (database/shards.h):
#   1. s2d vocabularies SOURCES... --out WORK/V.s2dvs                 one job
#   2. s2d build SOURCES... --vocabularies WORK/V.s2dvs --shard K/N   a job array, K = 0..N-1
#      --out WORK/shard-K.s2db                                       (after 1 succeeded)
#   3. s2d merge WORK/shard-0.s2db ... --out OUT                     (after every shard succeeded)
# A job that fails cancels the jobs waiting on it. A shard job run again (scontrol requeue, or a
# new submission) writes its shard again, atomically; a killed one resumes from its .partial folder.
#
#   submit-build.sh --shards N --work DIR --out OUT.s2db [options] -- SOURCES... [source options]
#     --s2d PATH                 the s2d every job runs (default: s2d on PATH, else build/ui/s2d)
#     --sample N                 models of each source the vocabularies are trained on (300)
#     --vocabulary-options "..." drawing and vocabulary options for stage 1 (--views 24 --vocab 500 ...);
#                                the shards take them from the vocabulary set
#     --sbatch "..."             options for every sbatch (--partition, --time, --cpus-per-task, ...)
#     --wait                     wait for the merge; exit 0 only when it completed and wrote OUT
# Source options (--class, --mapping, --categories, --limit, --overrides) go to stages 1 and 2.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
shards="" work="" out="" sample=300 vocab_options="" sbatch_options="" wait=0
s2d=$(command -v s2d || echo "$root/build/ui/s2d")
while (($#)); do
  case "$1" in
    --shards) shards=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --s2d) s2d=$2; shift 2 ;;
    --sample) sample=$2; shift 2 ;;
    --vocabulary-options) vocab_options=$2; shift 2 ;;
    --sbatch) sbatch_options=$2; shift 2 ;;
    --wait) wait=1; shift ;;
    --) shift; break ;;
    *) echo "submit-build: unknown option '$1' (see the comment at the top of $0)" >&2; exit 2 ;;
  esac
done
[[ -n "$shards" && -n "$work" && -n "$out" && $# -gt 0 ]] || { echo "usage: submit-build.sh --shards N --work DIR --out OUT.s2db [options] -- SOURCES..." >&2; exit 2; }
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "submit-build: --shards '$shards' is not a positive number" >&2; exit 2; }
[[ -x "$s2d" ]] || { echo "submit-build: $s2d is not an s2d program (--s2d PATH)" >&2; exit 2; }
mkdir -p "$work"
work=$(cd "$work" && pwd)
sources=("$@")
read -r -a vocab_args <<< "$vocab_options"
read -r -a sbatch_args <<< "$sbatch_options"

# The words as one shell command line, each quoted as the job's shell needs.
quoted() {
  local line
  line=$(printf '%q ' "$@")
  printf '%s' "${line% }"
}
vocabularies=$(sbatch --parsable "${sbatch_args[@]}" --job-name=s2d-vocabularies --output="$work/vocabularies.log" \
  --wrap="$(quoted "$s2d" vocabularies "${sources[@]}" "${vocab_args[@]}" --sample "$sample" --out "$work/V.s2dvs")")
# The array's command reads its task id when it runs: escaped here, expanded there.
shard_command="$(quoted "$s2d" build "${sources[@]}" --vocabularies "$work/V.s2dvs") --shard \${SLURM_ARRAY_TASK_ID}/$shards --out $(quoted "$work")/shard-\${SLURM_ARRAY_TASK_ID}.s2db"
array=$(sbatch --parsable "${sbatch_args[@]}" --job-name=s2d-shard --array="0-$((shards - 1))" --dependency="afterok:$vocabularies" \
  --kill-on-invalid-dep=yes --output="$work/shard-%a.log" --wrap="$shard_command")
shard_files=()
for ((k = 0; k < shards; k++)); do shard_files+=("$work/shard-$k.s2db"); done
merge_args=(--parsable "${sbatch_args[@]}" --job-name=s2d-merge --dependency="afterok:$array" --kill-on-invalid-dep=yes
            --output="$work/merge.log" --wrap="$(quoted "$s2d" merge "${shard_files[@]}" --out "$out")")
printf 'vocabularies %s\nshards %s (%s tasks)\n' "$vocabularies" "$array" "$shards" | tee "$work/jobs.txt"
merge=$(sbatch "${merge_args[@]}")
echo "merge $merge" | tee -a "$work/jobs.txt"
((wait)) || exit 0
# Until the merge has left the queue (polled: sbatch --wait backs off to many seconds), then its
# end state while slurmctld still remembers it (MinJobAge) and its file.
while [[ -n "$(squeue -h -j "$merge" -o %T 2>/dev/null)" ]]; do sleep 0.5; done
state=$(scontrol -o show job "$merge" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 || true)
if [[ "${state:-COMPLETED}" != COMPLETED || ! -f "$out" ]]; then
  echo "submit-build: the merge ended ${state:-without its file}; a stage before it may have failed (see $work/*.log)" >&2
  exit 1
fi
echo "submit-build: wrote $out"
