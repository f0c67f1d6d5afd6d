#!/usr/bin/env bash
# libFuzzer campaigns over the readers (docs/reliability.md, "Fuzzing").
#
#   scripts/fuzz.sh [--seconds N] [--runs N] [--harness NAME]... [--build DIR]
#
# Builds fuzz/fuzz_*.c with clang (-fsanitize=fuzzer,address,undefined; the
# library with fuzzer-no-link), seeds one corpus per harness from models/,
# tests/data and the trial's inputs, and runs the harnesses one after the
# other (the machine is shared: one fuzzer process at a time) for N seconds
# each (default 60: the bounded run for CI) or N executions each (the long
# run: --runs 1000000; with both, whichever comes first). The corpora grow in BUILD/corpus/ across campaigns;
# a crash, timeout, leak or out-of-memory input lands in BUILD/artifacts/ and
# makes the script exit 1 (turn it into a test: copy it to
# tests/data/fuzz/HARNESS/, which ctest replays as fuzz.replay_HARNESS).
# Prints one line per harness (executions, exec/s, coverage, corpus,
# findings) and appends it to BUILD/fuzz-results.md. Without clang and
# libFuzzer the script says so and exits 0, so CI can call it unconditionally.
set -uo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
build="$src/build-fuzz"
seconds="" runs="" harnesses=()
all=(fuzz_model fuzz_irregularity fuzz_geometry fuzz_table fuzz_expr)
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --harness) harnesses+=("$2"); shift 2 ;;
    --build) build="$2"; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "fuzz.sh: unknown option $1"; exit 2 ;;
  esac
done
[ ${#harnesses[@]} -eq 0 ] && harnesses=("${all[@]}")

# clang with libFuzzer (Debian: clang, libclang-rt-dev)
probe=$(mktemp -d)
echo 'int LLVMFuzzerTestOneInput(const unsigned char* d, unsigned long n) { (void)d; (void)n; return 0; }' \
  > "$probe/p.c"
if ! command -v clang > /dev/null ||
   ! clang -fsanitize=fuzzer,address,undefined "$probe/p.c" -o "$probe/p" > /dev/null 2>&1; then
  echo "fuzz.sh: SKIP: clang with libFuzzer not found (apt-get install clang)"
  rm -rf "$probe"
  exit 0
fi
rm -rf "$probe"

mkdir -p "$build"
if ! grep -qs "MAGLEV_FUZZ:BOOL=ON" "$build/CMakeCache.txt"; then
  CC=clang cmake -S "$src" -B "$build" -DMAGLEV_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMAGLEV_BUILD_TESTS=OFF -DMAGLEV_BUILD_BENCH=OFF -DMAGLEV_BUILD_PYTHON=OFF \
    > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
fi
cmake --build "$build" -j 2 --target "${harnesses[@]}" > "$build/build.log" 2>&1 ||
  { tail -40 "$build/build.log"; exit 1; }

# seed corpora (kept small and fast: the CME and TR08 models compile for
# seconds under the sanitizers and are left out of the model seeds)
seed() { # harness files...
  local d="$build/seeds/$1"; shift
  mkdir -p "$d"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$d/$(echo "$f" | sed "s|$src/||; s|/|_|g")"; done
}
seed fuzz_model $(ls "$src"/models/{basic,um,validation,track}/*.yaml "$src"/tests/data/good/*.yaml \
  "$src"/tests/data/bad/*.yaml 2> /dev/null | xargs grep -L "/dev/" 2> /dev/null)
seed fuzz_irregularity $(grep -l "^model:\|^rails:" "$src"/models/track/*.yaml)
seed fuzz_geometry $(grep -l "^geometry:" "$src"/models/track/*.yaml) "$src"/tests/data/bad_track/*.yaml
seed fuzz_table "$src"/models/track/*.csv "$src"/tests/data/reliability/silent/*.csv \
  $(ls "$src"/tests/data/*/*.csv 2> /dev/null)
mkdir -p "$build/seeds/fuzz_expr"
printf 'm = 2385.0\nkp = 3.7e6\nzeta = 0.05\n2*zeta*sqrt(kp*m)\n' > "$build/seeds/fuzz_expr/cp"
printf 'L = 24.768\nn = 3\nmod(floor(L*n), 7) + max(1, 2, n) - atan2(L, n)^2\n' > "$build/seeds/fuzz_expr/funcs"
printf 'a = 1e-3\nb = -a\nstep(b) + (a < b) + pow(a, 0.5) + log10(1/a)\n' > "$build/seeds/fuzz_expr/misc"
# and every input a campaign ever found (the regressions)
for h in "${all[@]}"; do
  [ -d "$src/tests/data/fuzz/$h" ] && seed "$h" "$src"/tests/data/fuzz/"$h"/*
done

status=0
results="$build/fuzz-results.md"
[ -f "$results" ] || {
  echo "| date | harness | budget | executions | exec/s | cov | corpus | crashes/timeouts/leaks/ooms |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- |"; } > "$results"
for h in "${harnesses[@]}"; do
  corpus="$build/corpus/$h" art="$build/artifacts/$h"
  mkdir -p "$corpus" "$art"
  budget=""
  [ -n "$runs" ] && budget="-runs=$runs"
  [ -n "$seconds" ] && budget="$budget -max_total_time=$seconds"
  [ -z "$budget" ] && budget="-max_total_time=60"
  budget=${budget# }
  before=$(ls "$art" | wc -l)
  # one process (no -jobs/-fork): the machine is shared
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
    nice -n 10 "$build/fuzz/$h" $budget -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -dict="$src/fuzz/maglev.dict" -artifact_prefix="$art/" -print_final_stats=1 \
      "$corpus" "$build/seeds/$h" > "$build/$h.log" 2>&1
  rc=$?
  ex=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/$h.log" | grep -o '[0-9]*$')
  eps=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$build/$h.log" | grep -o '[0-9]*$')
  cov=$(grep -o 'cov: [0-9]*' "$build/$h.log" | tail -1 | grep -o '[0-9]*')
  ncorp=$(ls "$corpus" | wc -l)
  new=$(( $(ls "$art" | wc -l) - before ))
  kinds=$(for k in crash timeout leak oom; do ls "$art" | grep -c "^$k-"; done | paste -sd/)
  line="| $(date -u +%F) | $h | $(echo "$budget" | sed 's/^-//; s/ -/, /') | ${ex:-?} | ${eps:-?} | ${cov:-?} | $ncorp | $kinds |"
  echo "$line" | tee -a "$results"
  if [ $rc -ne 0 ] || [ $new -gt 0 ]; then
    echo "fuzz.sh: $h: exit $rc, $new new finding(s) in $art (log $build/$h.log):"
    grep -m3 "ERROR\|SUMMARY\|failed with an empty message" "$build/$h.log"
    status=1
  fi
done
exit $status
