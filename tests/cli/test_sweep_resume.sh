#!/usr/bin/env bash
# `maglev sweep --resume` (tests/data/sweep/heave_pitch.yaml, 2 speeds x 12
# seeds = 24 runs, seed 5 fails): a sweep killed part-way (SIGKILL to its
# process group, its worker processes included) continues with --resume and
# computes only the runs without a row: the timing ledger then names every
# run exactly once, and sweep.csv and the statistics are the bytes of an
# uninterrupted sweep. --merge writes the tables of a killed sweep without
# running anything (the missing runs not_run). A resume with nothing left runs nothing; a resume with
# another definition is refused (exit 2); without --resume the directory
# starts over.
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

# without --resume: a new sweep
"$bin" sweep "$hp" --seeds 2 --duration 0.1 --out "$work/cut" > /dev/null 2>&1
[ "$(wc -l < "$work/cut/sweep.csv")" -eq 3 ] && [ "$(cat "$work"/cut/rows/rank*.csv | wc -l)" -eq 2 ] &&
  pass "without --resume the directory starts over (2 rows)" || failm "a new sweep kept old rows"
exit $fail
