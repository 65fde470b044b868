#!/usr/bin/env bash
# CI stage: the test suite under sanitizers.
#   asan  AddressSanitizer + UndefinedBehaviorSanitizer build, the whole test suite (build-asan)
#   tsan  ThreadSanitizer build, the tests that run the planner thread: the planning and
#         controller suites (build-tsan)
# Usage: bash .ci/sanitizers.sh [asan|tsan|all]   (default all). Environment: JOBS (default:
# cores), SAN_CXX (default clang++-14: the sanitizer runtimes of libclang-rt-14-dev, the same
# toolchain as the fuzzers; GCC 12 at -O1 also reports -Wmismatched-new-delete false positives on
# the tests that replace operator new). Warnings are not errors here (WALKMATE_WERROR=OFF): the
# GCC Release build of .ci/run enforces them; clang-14 adds its stricter -Wdouble-promotion
# (every implicit float -> double), which the code base is not written against.
# RelWithDebInfo at -O1: fast enough to run the suite, still readable stack traces. Benchmarks
# are off (they are timing code, not behaviour). Excluded from the ASan run, by label:
#   packaging  the find_package consumer is built without the sanitizer runtime and cannot load
#              a sanitized libwalkmate.so (ASan must come first in the library list).
# Tests that replace the C allocator to count allocations skip themselves under a sanitizer
# (the sanitizer owns malloc there); see tests/blending/malloc_counter.hpp.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
what="${1:-all}"
jobs="${JOBS:-$(nproc)}"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cxx="${SAN_CXX:-clang++-14}"
common=(-DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g"
  -DWALKMATE_BUILD_BENCHMARKS=OFF -DWALKMATE_WERROR=OFF "${launcher[@]}")

# Any report fails the test that triggered it (and so the stage).
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_init_order=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"

run_asan() {
  local t0; t0=$(date +%s)
  cmake -S "$root" -B "$root/build-asan" "${common[@]}" -DWALKMATE_SANITIZE=address,undefined
  cmake --build "$root/build-asan" -j "$jobs"
  # The 6 x 30-minute sessions and the planning benchmark are left to the Release run (they
  # take minutes there and 5-10x that under ASan), and so is the test that two runs of a walk are
  # equal: they are only while each planner call ends within its wall-clock budget, which ASan's
  # slowdown breaks (the shortening stops earlier). Everything else runs.
  ctest --test-dir "$root/build-asan" --output-on-failure -j "$jobs" --timeout 900 -LE '^packaging$' \
    -E 'LongSessions|bench_planning_maps|BenchSimSpeed.RunsOnOneMapAreTheSame'
  echo "sanitizers: asan+ubsan stage took $(( $(date +%s) - t0 )) s"
}

run_tsan() {
  local t0; t0=$(date +%s)
  cmake -S "$root" -B "$root/build-tsan" "${common[@]}" -DWALKMATE_SANITIZE=thread
  cmake --build "$root/build-tsan" -j "$jobs" --target test_planning test_controller
  ctest --test-dir "$root/build-tsan" --output-on-failure -j "$jobs" --timeout 900 -L '^(planning|controller)$'
  echo "sanitizers: tsan stage took $(( $(date +%s) - t0 )) s"
}

case "$what" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan; run_tsan ;;
  *) echo "usage: $0 [asan|tsan|all]" >&2; exit 2 ;;
esac
