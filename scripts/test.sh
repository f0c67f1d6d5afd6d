#!/usr/bin/env bash
# Set up a fresh Debian 12 machine, build, and run the whole test suite:
# once with -Werror, once with AddressSanitizer + UndefinedBehaviorSanitizer,
# and the CLI without MPI (-DMAGLEV_WITH_MPI=OFF) through the sweep tests.
# Usage: scripts/test.sh [--fast]   (--fast: skip the sanitizer configuration)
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
fi
