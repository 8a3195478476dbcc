#!/usr/bin/env bash
# Builds s2d with a sanitizer into build-<kind>/ and runs tests under it:
#   scripts/sanitize.sh address   AddressSanitizer + UndefinedBehaviorSanitizer (clang), the suite;
#                                 the same tree holds the fuzz targets (scripts/fuzz.sh)
#   scripts/sanitize.sh thread    ThreadSanitizer, the tests labelled "threads" (the studio's
#                                 retrieval worker and background task, the progressive build
#                                 on its own thread)
# A report fails the test it came from. What is suppressed, and why, is in tests/sanitizers/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
kind=${1:?usage: sanitize.sh address|thread}
build=${S2D_BUILD_DIR:-$root/build-$kind}
supp="$root/tests/sanitizers"
source "$root/scripts/configure-sanitized.sh"
configure_sanitized "$kind" "$build"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d /tmp/s2d-xdg.XXXXXX)}
# Waiting OpenMP threads sleep instead of spinning on a core the other test needs (scripts/test.sh).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
# The CLI tests' hang limit (tests/cli/expect.cmake), for code running several times slower.
export S2D_TEST_TIMEOUT=900
case "$kind" in
  address)
    cmake --build "$build" -j "$(nproc)"  # the tests and the fuzz targets
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:exitcode=23:strict_string_checks=1:detect_stack_use_after_return=1"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
    # What is left out, to keep CI's run within its time (docs/testing.md, "What runs under which
    # sanitizer"): the speed benchmark (cli.bench_quick: kernels the unit tests run here too),
    # the determinism check (cli.reproducible_build: the same build as cli.build_generated,
    # twice) and the studio's 2,000-frame soak (studio.soak: the frames studio.session and the
    # fault tests draw here too; it is about memory growth, which the plain suite measures).
    # Fewer kill trials: each starts s2d several times, six times slower here.
    export S2D_KILL_TRIALS=${S2D_KILL_TRIALS:-3} S2D_STUDIO_KILL_TRIALS=${S2D_STUDIO_KILL_TRIALS:-1}
    cd "$build" && ctest --output-on-failure -j "$(nproc)" --timeout 1800 -E '^(cli\.bench_quick|cli\.reproducible_build|studio\.soak|studio\.soak_memory)$'
    ;;
  thread)
    cmake --build "$build" -j "$(nproc)" --target database_progressive_test studio_background_test studio_retrieval_worker_test
    export TSAN_OPTIONS="halt_on_error=1:exitcode=66:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
    # OpenMP loops run on one thread here: GCC's libgomp synchronises its pool with futexes
    # ThreadSanitizer cannot see (every parallel loop would report races that are not there),
    # and Debian 12's LLVM OpenMP ships without Archer, the tool that would tell it.
    export OMP_NUM_THREADS=1
    cd "$build" && ctest --output-on-failure -j "$(nproc)" --timeout 1800 -L threads
    ;;
  *) echo "sanitize: unknown sanitizer '$kind' (address, thread)" >&2; exit 2 ;;
esac
