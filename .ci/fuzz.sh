#!/usr/bin/env bash
# CI stage: builds the libFuzzer harnesses (fuzz/, clang-14, ASan + UBSan) and runs each for a
# bounded time over its seed corpus in fuzz/corpus/<harness>/. Any crash, hang (-timeout), memory
# blow-up (-rss_limit_mb), leak or sanitizer report fails the stage; the input that did it is
# left in $build/fuzz/artifacts/<harness>/ (turn it into a test in tests/regressions/).
# Environment: FUZZ_SECONDS per harness (default 20), FUZZ_CXX (default clang++-14),
# FUZZ_BUILD_DIR (default build-fuzz), JOBS (default: cores), FUZZ_ONLY (one harness name).
# Warnings are not errors in this clang build (see .ci/sanitizers.sh: the GCC build enforces them).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-20}"
jobs="${JOBS:-$(nproc)}"
cxx="${FUZZ_CXX:-clang++-14}"
t0=$(date +%s)

launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DWALKMATE_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DWALKMATE_BUILD_TESTS=OFF -DWALKMATE_BUILD_BENCHMARKS=OFF -DWALKMATE_WERROR=OFF "${launcher[@]}"
cmake --build "$build" -j "$jobs" --target walkmate_fuzzers
echo "fuzz: build took $(( $(date +%s) - t0 )) s"

export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=()
for seeds in "$root"/fuzz/corpus/*/; do
  name="$(basename "$seeds")"
  if [ -n "${FUZZ_ONLY:-}" ] && [ "$name" != "$FUZZ_ONLY" ]; then continue; fi
  exe="$build/fuzz/fuzz_$name"
  if [ ! -x "$exe" ]; then
    echo "fuzz: no harness fuzz_$name for the corpus $seeds" >&2
    failed+=("$name"); continue
  fi
  # New inputs go to a scratch corpus in the build folder, never into the repository.
  work="$build/fuzz/corpus/$name" artifacts="$build/fuzz/artifacts/$name"
  mkdir -p "$work" "$artifacts"
  log="$build/fuzz/$name.log"
  if "$exe" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$artifacts/" "$work" "$seeds" >"$log" 2>&1; then
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "fuzz: $name ok, ${execs:-?} executions in ${seconds} s"
  else
    echo "fuzz: $name FAILED (artifacts in $artifacts):" >&2
    grep -E "ERROR|SUMMARY|runtime error|deadly|timeout|out-of-memory|leak" "$log" | head -20 >&2 || tail -30 "$log" >&2
    failed+=("$name")
  fi
done
echo "fuzz: stage took $(( $(date +%s) - t0 )) s"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: failed harnesses: ${failed[*]}" >&2
  exit 1
fi
