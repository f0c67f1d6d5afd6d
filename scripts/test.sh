#!/usr/bin/env bash
# Set up a fresh Debian 12 machine, build, and run the whole test suite:
# once with -Werror, once with AddressSanitizer + UndefinedBehaviorSanitizer,
# the CLI without MPI (-DMAGLEV_WITH_MPI=OFF) through the sweep tests, then a
# bounded libFuzzer run of the readers when clang is installed.
# Usage: scripts/test.sh [--fast]   (--fast: skip the sanitizer configuration and fuzzing)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh build -DMAGLEV_WERROR=ON -DMAGLEV_BUILD_TESTS=ON -DMAGLEV_BUILD_BENCH=ON
(cd build && ctest --output-on-failure -j "$(nproc)" --timeout 600)
# maglev sweep without MPI: local worker processes, and mpirun -n 2 refused
TARGET=maglev_cli bash scripts/build.sh build-nompi -DMAGLEV_WERROR=ON -DMAGLEV_WITH_MPI=OFF
(cd build-nompi && ctest --output-on-failure -R "^cli\.test_sweep" --timeout 600)
if [ "${1:-}" != "--fast" ]; then
  bash scripts/build.sh build-asan -DMAGLEV_WERROR=ON -DMAGLEV_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMAGLEV_BUILD_BENCH=OFF
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "$(nproc)" --timeout 900)
  # a bounded fuzzing run (docs/reliability.md, "Fuzzing"), when clang is
  # installed: MAGLEV_FUZZ_SECONDS per harness (5 harnesses, one at a time)
  if command -v clang > /dev/null; then
    bash scripts/fuzz.sh --seconds "${MAGLEV_FUZZ_SECONDS:-40}"
  else
    echo "test.sh: no clang: the bounded fuzzing run is skipped (apt-get install clang)"
  fi
fi
