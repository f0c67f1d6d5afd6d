#!/usr/bin/env bash
# Line and branch coverage of src/ by the test suite (docs/reliability.md,
# "Coverage"), with gcov (gcc --coverage) and gcovr.
#   scripts/coverage.sh [BUILD_DIR]   (default build-coverage; configured with
#                                      -DMAGLEV_COVERAGE=ON when it is not)
# or, in a build configured so, `cmake --build BUILD_DIR --target coverage`.
# Writes BUILD_DIR/coverage/{coverage.txt,index.html,summary.json} and prints
# the totals. Failing tests are reported but the coverage is still measured.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$src/build-coverage}"
command -v gcovr > /dev/null || { echo "coverage: gcovr not found (apt-get install gcovr)"; exit 1; }
if ! grep -qs "MAGLEV_COVERAGE:BOOL=ON" "$build/CMakeCache.txt"; then
  cmake -S "$src" -B "$build" -DMAGLEV_COVERAGE=ON -DCMAKE_BUILD_TYPE=Debug -DMAGLEV_BUILD_TESTS=ON \
    -DMAGLEV_BUILD_BENCH=OFF > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
fi
cmake --build "$build" -j 2
find "$build" -name '*.gcda' -delete
(cd "$build" && ctest -j 2 --timeout 1800 > "$build/coverage-ctest.log" 2>&1) ||
  echo "coverage: some tests failed: $(grep -c 'Failed\|\*\*\*' "$build/coverage-ctest.log") (see $build/coverage-ctest.log)"
mkdir -p "$build/coverage"
gcovr -r "$src" --object-directory "$build" --filter "$src/src/" \
  --exclude-unreachable-branches --exclude-throw-branches \
  --txt "$build/coverage/coverage.txt" --html-details "$build/coverage/index.html" \
  --json-summary-pretty --json-summary "$build/coverage/summary.json" --print-summary
