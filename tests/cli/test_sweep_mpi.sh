#!/usr/bin/env bash
# `mpirun -n 2 maglev sweep` (a build with MPI): the 2-rank sweep gives the
# 1-rank sweep byte for byte (sweep.csv, the statistics, every run's
# timeseries.csv), both ranks ran runs, and a sweep killed on one process
# resumes on 2 ranks to the same bytes. mpirun runs with --oversubscribe
# (and --allow-run-as-root: CI runs as root). Skipped (exit 77) when maglev
# was built without MPI or mpirun is missing.
set -u
bin="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
mpiexec="${MAGLEV_MPIEXEC:-}"
if ! "$bin" sweep --help | grep -q "built with MPI"; then
  echo "SKIP: this maglev was built without MPI (install libopenmpi-dev openmpi-bin and configure again)"
  exit 77
fi
[ -n "$mpiexec" ] || mpiexec=$(command -v mpirun || true)
if [ -z "$mpiexec" ]; then
  echo "SKIP: no mpirun (openmpi-bin)"
  exit 77
fi
# a sanitizer build: Open MPI's own allocations are not ours to report
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
# (bounded: a hung launch fails the test instead of holding ctest)
mpi=(timeout 120 "$mpiexec" --oversubscribe --allow-run-as-root --bind-to none -n 2)
fail=0
hp="$src/tests/data/sweep/heave_pitch.yaml"
pass() { echo "PASS $*"; }
failm() { echo "FAIL $*"; fail=1; }
args=(sweep "$hp" --vary v_kmh=160,230 --vary a=1.2,1.3 --seeds 5 --set fail_at=4 --duration 0.8
      --metric car.az:rms --metric mag1.gap:min --limit "mag1.gap:min<0.0085")

"$bin" "${args[@]}" --jobs 1 --out "$work/one" > "$work/one.log" 2>&1
"${mpi[@]}" "$bin" "${args[@]}" --out "$work/two" > "$work/two.log" 2>&1
rc=$?
[ $rc -eq 4 ] && pass "2 ranks: exit 4 (the seed-4 runs fail), the sweep went on" || { failm "2 ranks: exit $rc"; cat "$work/two.log"; }
grep -q "20 runs, 1 jobs x 2 ranks" "$work/two.log" && pass "2 ranks, 1 worker each" || failm "rank line: $(head -1 "$work/two.log")"
for f in sweep.csv sweep_stats.csv sweep_exceed.csv; do
  cmp -s "$work/one/$f" "$work/two/$f" && pass "2 ranks = 1 process: $f byte for byte" || failm "$f differs between 1 and 2 ranks"
done
same=0
for k in $(seq 0 19); do cmp -s "$work/one/run_$k/timeseries.csv" "$work/two/run_$k/timeseries.csv" && same=$((same + 1)); done
[ $same -eq 20 ] && pass "2 ranks = 1 process: 20 of 20 run_k/timeseries.csv byte for byte" || failm "only $same of 20 timeseries.csv equal"
r0=$(awk -F, 'NR > 1 && $2 == 0' "$work/two/sweep_timing.csv" | wc -l)
r1=$(awk -F, 'NR > 1 && $2 == 1' "$work/two/sweep_timing.csv" | wc -l)
[ "$r0" -gt 0 ] && [ "$r1" -gt 0 ] && [ $((r0 + r1)) -eq 20 ] && pass "the queue fed both ranks: rank 0 ran $r0, rank 1 ran $r1" ||
  failm "runs per rank: $r0, $r1"

# killed on one process, resumed on 2 ranks
setsid "$bin" "${args[@]}" --jobs 1 --out "$work/cut" > "$work/cut.log" 2>&1 &
pid=$!
for _ in $(seq 1 400); do
  [ -f "$work/cut/rows/rank0.csv" ] && [ "$(wc -l < "$work/cut/rows/rank0.csv")" -ge 5 ] && break
  sleep 0.02
done
kill -KILL -- "-$pid" 2> /dev/null
wait "$pid" 2> /dev/null
n=$(wc -l < "$work/cut/rows/rank0.csv")
"${mpi[@]}" "$bin" "${args[@]}" --out "$work/cut" --resume > "$work/resume.log" 2>&1
grep -q "20 runs ($n done, $((20 - n)) to run)" "$work/resume.log" && pass "resume on 2 ranks: $n done, $((20 - n)) to run" ||
  failm "resume line: $(head -1 "$work/resume.log")"
cmp -s "$work/one/sweep.csv" "$work/cut/sweep.csv" && cmp -s "$work/one/sweep_stats.csv" "$work/cut/sweep_stats.csv" &&
  pass "killed on 1 process + resumed on 2 ranks = 1 process: sweep.csv and sweep_stats.csv byte for byte" ||
  failm "resumed table differs"
exit $fail
