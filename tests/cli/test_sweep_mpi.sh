#!/usr/bin/env bash
# `mpirun -n 2 maglev sweep` (a build with MPI): the 2-rank sweep gives the
# 1-rank sweep byte for byte (sweep.csv, the statistics, every run's
# timeseries.csv), both ranks ran runs, and a sweep killed on one process
# resumes on 2 ranks to the same bytes, and one killed on 2 ranks (SIGTERM)
# resumes on 1 process to the same bytes. mpirun runs with --oversubscribe
# (and --allow-run-as-root: CI runs as root). A maglev built without MPI
# (-DMAGLEV_WITH_MPI=OFF) started by mpirun -n 2 refuses with exit 2 and
# says why (every process would run the whole sweep); skipped (exit 77)
# when mpirun is missing.
set -u
bin="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
mpiexec="${MAGLEV_MPIEXEC:-}"
[ -n "$mpiexec" ] || mpiexec=$(command -v mpirun || true)
if [ -z "$mpiexec" ]; then
  echo "SKIP: no mpirun (openmpi-bin)"
  exit 77
fi
if ! "$bin" sweep --help | grep -q "built with MPI"; then
  timeout 120 "$mpiexec" --oversubscribe --allow-run-as-root --bind-to none -n 2 "$bin" sweep \
    "$src/tests/data/sweep/heave_pitch.yaml" --seeds 2 --duration 0.1 --out "$work/nompi" > "$work/nompi.log" 2>&1
  rc=$?
  n=$(grep -c "built without MPI (install libopenmpi-dev and build again): every process would run the whole sweep" "$work/nompi.log")
  if [ "$n" -eq 2 ] && [ $rc -eq 2 ] && [ ! -e "$work/nompi/sweep.csv" ]; then
    echo "PASS built without MPI: mpirun -n 2 maglev sweep refused on both processes (exit 2), no sweep.csv"
    exit 0
  fi
  echo "FAIL built without MPI: mpirun -n 2 maglev sweep: exit $rc: $(cat "$work/nompi.log")"
  exit 1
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

# killed on 2 ranks (SIGTERM to mpirun, as a batch system's time limit
# does), resumed on 1 process with 2 workers
# (the runs take milliseconds: when the sweep has finished before the
# SIGTERM reached it, nothing was cut; start it again, up to 5 times)
for attempt in 1 2 3 4 5; do
  rm -rf "$work/cut2"
  setsid "${mpi[@]}" "$bin" "${args[@]}" --out "$work/cut2" > "$work/cut2.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 1000); do
    [ "$(cat "$work"/cut2/rows/rank*.csv 2> /dev/null | wc -l)" -ge 6 ] && break
    sleep 0.02
  done
  kill -TERM -- "-$pid" 2> /dev/null
  wait "$pid" 2> /dev/null
  sleep 0.5
  n=$(cat "$work"/cut2/rows/rank*.csv | wc -l)
  [ "$n" -lt 20 ] && break
  echo "note: attempt $attempt: the sweep finished ($n rows) before the SIGTERM"
done
[ "$n" -ge 6 ] && [ "$n" -lt 20 ] && [ ! -e "$work/cut2/sweep.csv" ] && pass "2 ranks killed by SIGTERM after $n of 20 runs, no sweep.csv" ||
  failm "2 ranks killed after $n of 20 runs"
left=$(pgrep -f -- "--out $work/cut2" | wc -l)
[ "$left" -eq 0 ] && pass "no rank or worker process left after the SIGTERM" || failm "$left processes of the killed sweep left"
# (a worker may die of the SIGTERM before its rank: a crashed row, run again)
nc=$(cat "$work"/cut2/rows/rank*.csv | grep -c ",crashed,")
"$bin" "${args[@]}" --jobs 2 --out "$work/cut2" --resume > "$work/resume2.log" 2>&1
grep -q "20 runs ($((n - nc)) done, $((20 - n + nc)) to run)" "$work/resume2.log" &&
  [ "$(grep -c "^maglev sweep: run .*/20: " "$work/resume2.log")" -eq $((20 - n + nc)) ] &&
  pass "resume on 1 process: $((n - nc)) done, $((20 - n + nc)) computed ($nc crashed by the SIGTERM among them)" ||
  failm "resume line: $(head -2 "$work/resume2.log")"
cmp -s "$work/one/sweep.csv" "$work/cut2/sweep.csv" && cmp -s "$work/one/sweep_stats.csv" "$work/cut2/sweep_stats.csv" &&
  pass "killed on 2 ranks + resumed on 1 process = 1 process: sweep.csv and sweep_stats.csv byte for byte" ||
  failm "resumed table differs (killed on 2 ranks)"
exit $fail
