#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz; clang, AddressSanitizer + UndefinedBehaviorSanitizer)
# into build-address/, the tree sanitize.sh address runs the suite in, and runs them:
#   scripts/fuzz.sh                  each target: its regression inputs, then fuzzing for
#                                    S2D_FUZZ_SECONDS seconds (default 30)
#   scripts/fuzz.sh --runs N [T...]  each target (or the ones named) until N executions
# A crash, a sanitizer report, a leak, an input taking over 1 s (S2D_FUZZ_TIMEOUT) or over
# 1 GiB fails the run;
# libFuzzer writes the input to build-address/artifacts/TARGET/. The corpus each run grows lives
# in build-address/corpus/TARGET/ (seeded from tests/fuzz/corpus/TARGET/, which stays as it is).
# One line per target goes to build-address/fuzz-summary.tsv (or S2D_FUZZ_SUMMARY): executions,
# seconds, execs/s.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${S2D_FUZZ_BUILD_DIR:-$root/build-address}
fuzz="$root/tests/fuzz"
runs=""
if [[ "${1:-}" == "--runs" ]]; then runs=${2:?--runs N}; shift 2; fi
seconds=${S2D_FUZZ_SECONDS:-30}
# An input that takes longer than this many seconds is a hang. The short runs of test.sh allow
# 5 s, so that a machine busy with other work does not fail a run that is not hung.
timeout=${S2D_FUZZ_TIMEOUT:-1}

source "$root/scripts/configure-sanitized.sh"
configure_sanitized address "$build"
cmake --build "$build" -j "$(nproc)" --target s2d_fuzzers

targets=("$@")
if ((${#targets[@]} == 0)); then
  mapfile -t targets < <(sed -n '/set(S2D_FUZZ_TARGETS/,/)/p' "$fuzz/CMakeLists.txt" | grep -o 'fuzz_[a-z0-9_]*')
fi
dictionary() {
  case "$1" in
    fuzz_off|fuzz_obj) echo "$fuzz/dict/mesh.dict" ;;
    fuzz_labeled_off) cat "$fuzz/dict/mesh.dict" "$fuzz/dict/parts.dict" > "$build/labeled_off.dict"; echo "$build/labeled_off.dict" ;;
    fuzz_s2db_sections) cat "$fuzz/dict/json.dict" "$fuzz/dict/parts.dict" > "$build/sections.dict"; echo "$build/sections.dict" ;;
    fuzz_partnet) cat "$fuzz/dict/json.dict" "$fuzz/dict/mesh.dict" "$fuzz/dict/parts.dict" > "$build/partnet.dict"; echo "$build/partnet.dict" ;;
    fuzz_svg) echo "$fuzz/dict/svg.dict" ;;
    fuzz_gltf|fuzz_glb|fuzz_strokes|fuzz_label_mapping|fuzz_orientation|fuzz_session|fuzz_design_script) echo "$fuzz/dict/json.dict" ;;
    *) echo "" ;;
  esac
}
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/sanitizers/ubsan.supp"
# One input at a time: OpenMP's threads only spin between the small loops of one input (perf:
# libomp 15% of fuzz_session's time), and two targets can then fuzz side by side on 2 cores.
export OMP_NUM_THREADS=1
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d /tmp/s2d-xdg.XXXXXX)}
# The session and script targets replay against one small database: the first process builds
# it here, every later one reads it (tests/fuzz/fuzz_database.h). Removed first, so that it is
# always built by the code under test.
export S2D_FUZZ_DATABASE="$build/fuzz-database.s2db"
rm -f "$S2D_FUZZ_DATABASE"
# Two fuzz.sh runs side by side (one target each on 2 cores) keep their summaries apart.
summary=${S2D_FUZZ_SUMMARY:-$build/fuzz-summary.tsv}
printf 'target\texecutions\tseconds\texecs_per_s\tcorpus\n' > "$summary"
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/$t"
  corpus="$build/corpus/$t"
  artifacts="$build/artifacts/$t/"
  mkdir -p "$corpus" "$artifacts"
  common=(-timeout="$timeout" -rss_limit_mb=1024 -artifact_prefix="$artifacts")
  # The importers analyse the geometry they read (symmetry, parts, contacts), work that grows
  # with the mesh: inputs are kept to the seeds' size, where an input over 1 s is a hang.
  case "$t" in fuzz_obj|fuzz_gltf|fuzz_glb|fuzz_labeled_off|fuzz_partnet) common+=(-max_len=8192) ;; esac
  dict=$(dictionary "$t")
  [[ -n "$dict" ]] && common+=(-dict="$dict")
  regressions="$fuzz/regressions/$t"
  if compgen -G "$regressions/*" >/dev/null; then
    echo "fuzz: $t: the inputs that once broke it"
    "$exe" "${common[@]}" "$regressions"/* 2>&1 | tail -n 3
  fi
  if [[ -n "$runs" ]]; then
    limit=(-runs="$runs")
    echo "fuzz: $t: $runs executions"
  else
    limit=(-max_total_time="$seconds")
    echo "fuzz: $t: $seconds s"
  fi
  log="$build/$t.log"
  start=$(date +%s.%N)
  if ! "$exe" "${common[@]}" "${limit[@]}" -print_final_stats=1 "$corpus" "$fuzz/corpus/$t" > "$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz: $t FAILED; the input is in $artifacts (log: $log)" >&2
    exit 1
  fi
  end=$(date +%s.%N)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  secs=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.0f", b - a }')
  rate=$(awk -v n="$execs" -v a="$start" -v b="$end" 'BEGIN { printf "%.0f", n / (b - a) }')
  printf '%s\t%s\t%s\t%s\t%s\n' "$t" "$execs" "$secs" "$rate" "$(ls "$corpus" | wc -l)" >> "$summary"
  echo "fuzz: $t: $execs executions in $secs s ($rate/s), no crash, leak or hang"
done
cat "$summary"
