#!/usr/bin/env bash
# `maglev sweep --resume` (tests/data/sweep/heave_pitch.yaml, 2 speeds x 12
# seeds = 24 runs, seed 5 fails): a sweep killed part-way (SIGKILL to its
# process group, its worker processes included) continues with --resume and
# computes only the runs without a row: the timing ledger then names every
# run exactly once, and sweep.csv and the statistics are the bytes of an
# uninterrupted sweep. --merge writes the tables of a killed sweep without
# running anything (the missing runs not_run). A resume with nothing left runs nothing; a resume with
# another definition is refused (exit 2); without --resume the directory
# starts over. A worker process killed on its own (SIGKILL, as the OOM killer
# does) leaves a `crashed` row and the sweep goes on (exit 4); --merge keeps
# that row, --resume computes that run again (and only it) to the bytes of
# the uninterrupted sweep.
set -u
bin="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail=0
hp="$src/tests/data/sweep/heave_pitch.yaml"
pass() { echo "PASS $*"; }
failm() { echo "FAIL $*"; fail=1; }
args=(sweep "$hp" --vary v_kmh=180,240 --seeds 12 --set fail_at=5 --metric car.az:rms
      --metric mag1.gap:min --limit "mag1.gap:min<0.007")

"$bin" "${args[@]}" --jobs 2 --out "$work/ref" > "$work/ref.log" 2>&1
[ $? -eq 4 ] && pass "uninterrupted sweep: exit 4 (the seed-5 runs fail)" || failm "reference sweep: $(tail -2 "$work/ref.log")"

# kill it after 6 rows
setsid "$bin" "${args[@]}" --jobs 1 --out "$work/cut" > "$work/cut.log" 2>&1 &
pid=$!
rows="$work/cut/rows/rank0.csv"
for _ in $(seq 1 400); do
  [ -f "$rows" ] && [ "$(wc -l < "$rows")" -ge 6 ] && break
  sleep 0.02
done
kill -KILL -- "-$pid" 2> /dev/null
wait "$pid" 2> /dev/null
sleep 0.2
ndone=$(wc -l < "$rows")
[ "$ndone" -ge 6 ] && [ "$ndone" -lt 24 ] && pass "killed after $ndone of 24 runs" ||
  failm "the kill came at $ndone of 24 runs"
[ ! -e "$work/cut/sweep.csv" ] && pass "no sweep.csv from the killed sweep" || failm "sweep.csv written by a killed sweep"

# --merge: the tables of the rows there are, nothing run
"$bin" "${args[@]}" --out "$work/cut" --merge > "$work/merge.log" 2>&1
rc=$?
nr=$(grep -c ",not_run," "$work/cut/sweep.csv")
[ $rc -eq 4 ] && [ "$nr" -eq $((24 - ndone)) ] && [ "$(cat "$work"/cut/rows/timing*.csv | wc -l)" -eq "$ndone" ] &&
  pass "--merge: exit 4, $nr rows not_run, nothing run" || failm "--merge: exit $rc, $nr rows not_run"
grep -q "24 runs, [0-9]* failed, $nr not run," "$work/merge.log" && pass "--merge: '$(tail -1 "$work/merge.log" | cut -d, -f1-3)'" ||
  failm "--merge summary line: $(tail -1 "$work/merge.log")"
python3 - "$work/cut" <<'PY' || fail=1
import csv, os, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(d, "sweep.csv"))))
bad = 0
for name in ("sweep_stats.csv", "sweep_exceed.csv"):
    for s in csv.DictReader(open(os.path.join(d, name))):
        p = int(s["point"]); mine = rows[p * 12:(p + 1) * 12]
        want = (sum(r["status"] == "ok" for r in mine), sum(r["status"] not in ("ok", "not_run") for r in mine),
                sum(r["status"] == "not_run" for r in mine))
        got = (int(float(s["n"])), int(float(s["n_failed"])), int(float(s["n_not_run"])))
        bad |= got != want
        what = s.get("metric", s.get("limit"))
        print(("PASS" if got == want else "FAIL") + f" --merge {name} point {p} {what}: n, n_failed, n_not_run = {got}, from sweep.csv {want}")
sys.exit(bad)
PY

"$bin" "${args[@]}" --jobs 2 --out "$work/cut" --resume > "$work/resume.log" 2>&1
rc=$?
[ $rc -eq 4 ] && pass "resume: exit 4" || failm "resume: exit $rc: $(tail -3 "$work/resume.log")"
grep -q "24 runs ($ndone done, $((24 - ndone)) to run)" "$work/resume.log" &&
  pass "resume: $ndone done, $((24 - ndone)) to run" || failm "resume line: $(head -1 "$work/resume.log")"
started=$(grep -c "^maglev sweep: run .*/24: " "$work/resume.log")
[ "$started" -eq $((24 - ndone)) ] && pass "resume computed $started runs = the missing ones" ||
  failm "resume computed $started runs, $((24 - ndone)) were missing"
total=$(cat "$work"/cut/rows/timing*.csv | wc -l)
uniq=$(cat "$work"/cut/rows/timing*.csv | cut -d, -f1 | sort -u | wc -l)
[ "$total" -eq 24 ] && [ "$uniq" -eq 24 ] && pass "every run computed exactly once ($total timing rows, $uniq runs)" ||
  failm "timing rows $total, distinct runs $uniq (expected 24, 24)"
for f in sweep.csv sweep_stats.csv sweep_exceed.csv; do
  cmp -s "$work/ref/$f" "$work/cut/$f" && pass "killed + resumed $f = uninterrupted, byte for byte" ||
    failm "$f differs after the resume"
done

# nothing left
"$bin" "${args[@]}" --out "$work/cut" --resume > "$work/again.log" 2>&1
grep -q "24 runs (24 done, 0 to run)" "$work/again.log" && cmp -s "$work/ref/sweep.csv" "$work/cut/sweep.csv" &&
  [ "$(cat "$work"/cut/rows/timing*.csv | wc -l)" -eq 24 ] &&
  pass "resume of a finished sweep: nothing run, the same table" || failm "resume of a finished sweep: $(head -1 "$work/again.log")"

# another definition
"$bin" "${args[@]}" --duration 0.5 --out "$work/cut" --resume > "$work/other.log" 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q "different sweep" "$work/other.log" && pass "resume with --duration 0.5: exit 2: $(head -1 "$work/other.log")" ||
  failm "resume with another definition: exit $rc: $(cat "$work/other.log")"

# a worker killed on its own: a crashed row, the sweep goes on; --resume runs it again
"$bin" "${args[@]}" --jobs 1 --out "$work/crash" > "$work/crash.log" 2>&1 &
pid=$!
rows="$work/crash/rows/rank0.csv"
# one worker at a time (--jobs 1): stop the one running (SIGSTOP, so that it
# cannot finish in between), and if it is stopped (not a zombie already:
# then try the next one), kill it and wait for its crashed row
for _ in $(seq 1 2000); do
  if [ -f "$rows" ] && [ "$(wc -l < "$rows")" -ge 3 ]; then
    c=$(pgrep -P "$pid" | head -1)
    if [ -n "$c" ] && kill -STOP "$c" 2> /dev/null && [[ "$(ps -o stat= -p "$c")" == T* ]]; then
      kill -KILL "$c"
      for _ in $(seq 1 500); do grep -q ",crashed," "$rows" && break; sleep 0.01; done
      break
    fi
  fi
  sleep 0.01
done
wait "$pid"
rc=$?
kr=$(grep ",crashed," "$work/crash/sweep.csv" | cut -d, -f1)
[ $rc -eq 4 ] && [ "$(echo "$kr" | wc -w)" -eq 1 ] && [ "$(wc -l < "$work/crash/sweep.csv")" -eq 25 ] &&
  pass "a worker killed by SIGKILL: run $kr crashed, the sweep went on (exit 4, 24 rows)" ||
  failm "crash: exit $rc, crashed runs '$kr': $(tail -3 "$work/crash.log")"
grep -q "^$kr,.*,crashed,.*\"worker killed by signal 9 (Killed)\"$" "$work/crash/sweep.csv" &&
  pass "run $kr: status crashed, message 'worker killed by signal 9 (Killed)'" || failm "crashed row: $(grep ",crashed," "$work/crash/sweep.csv")"
"$bin" "${args[@]}" --out "$work/crash" --merge > /dev/null 2>&1
grep -q "^$kr,.*,crashed," "$work/crash/sweep.csv" && pass "--merge keeps the crashed row" || failm "--merge lost the crashed row"
"$bin" "${args[@]}" --jobs 2 --out "$work/crash" --resume > "$work/crash_resume.log" 2>&1
grep -q "1 crashed run to run again" "$work/crash_resume.log" && grep -q "24 runs (23 done, 1 to run)" "$work/crash_resume.log" &&
  [ "$(grep -c "^maglev sweep: run .*/24: " "$work/crash_resume.log")" -eq 1 ] && grep -q "^maglev sweep: run $kr/24: $(awk -F, -v k="$kr" '$1 == k {print $4}' "$work/ref/sweep.csv") " "$work/crash_resume.log" &&
  pass "--resume after a crash: run $kr computed again (its status of the uninterrupted sweep), only it" || failm "resume after a crash: $(head -3 "$work/crash_resume.log")"
total=$(cat "$work"/crash/rows/timing*.csv | wc -l)
uniq=$(cat "$work"/crash/rows/timing*.csv | cut -d, -f1 | sort -u | wc -l)
[ "$total" -eq 24 ] && [ "$uniq" -eq 24 ] && [ "$(cat "$work"/crash/rows/rank*.csv | wc -l)" -eq 24 ] &&
  pass "after the resume: 24 rows, 24 timing lines, every run once" || failm "after the resume: $total timing lines, $uniq runs"
for f in sweep.csv sweep_stats.csv sweep_exceed.csv; do
  cmp -s "$work/ref/$f" "$work/crash/$f" && pass "crashed + resumed $f = uninterrupted, byte for byte" ||
    failm "$f differs after the crash and the resume"
done

# without --resume: a new sweep
"$bin" sweep "$hp" --seeds 2 --duration 0.1 --out "$work/cut" > /dev/null 2>&1
[ "$(wc -l < "$work/cut/sweep.csv")" -eq 3 ] && [ "$(cat "$work"/cut/rows/rank*.csv | wc -l)" -eq 2 ] &&
  pass "without --resume the directory starts over (2 rows)" || failm "a new sweep kept old rows"
exit $fail
