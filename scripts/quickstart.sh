#!/usr/bin/env bash
# The README's two commands:
#   bash scripts/quickstart.sh bench   install what is missing, build (Release), run the default
#                                      corridor benchmark suite (maps/scenarios) -> out/bench/
#   bash scripts/quickstart.sh test    install what is missing, build (Release), run every test
# Environment: BUILD_DIR (default build), JOBS (default: number of cores).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
what="${1:-}"
case "$what" in
  bench|test) ;;
  *) echo "usage: $0 bench|test" >&2; exit 2 ;;
esac

bash "$here/install-deps.sh"

build="${BUILD_DIR:-$root/build}"
jobs="${JOBS:-$(nproc)}"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build "$build" -j "$jobs"

if [ "$what" = bench ]; then
  "$build/benchmarks/walkmate-bench"
else
  cd "$build"
  ctest --output-on-failure -j "$jobs" --timeout 900
fi
