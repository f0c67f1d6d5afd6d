#!/usr/bin/env bash
# The reliability trial's command-line cases (tests/data/reliability/,
# docs/reliability.md): non-finite options refused by the CLI and the
# library, a PSD comment longer than fgets' 4095 bytes read as a comment, an
# endless or NUL-filled table refused, numerical faults named with their own
# status, time, element and cause.
set -u
bin="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
R="$src/tests/data/reliability"
S="$src/models/basic/spring_mass.yaml"
fail=0
pass() { echo "PASS $*"; }
bad() { echo "FAIL $*"; fail=1; }

# 2. non-finite and negative CLI numbers: exit 2 with the option named, no output made
for a in "--rate inf" "--rate nan" "--rate -5" "--duration inf" "--duration nan" "--duration 1e400" \
         "--checkpoint-every nan" "--checkpoint-every inf" "--checkpoint-every 0"; do
  out=$("$bin" run "$S" $a --out "$work/nf" 2>&1); rc=$?
  opt=${a%% *}
  [ $rc -eq 2 ] && echo "$out" | grep -q -- "$opt" && [ ! -e "$work/nf" ] &&
    pass "run $a: exit 2 naming $opt, nothing written ($out)" || bad "run $a: exit $rc: $out"
done
# the library's own check of the options: rows (1e9 > MG_LIMIT_ROWS) and a
# checkpoint interval shorter than the output interval
out=$("$bin" run "$S" --rate 1e9 --out "$work/nf" 2>&1); rc=$?
[ $rc -eq 2 ] && echo "$out" | grep -q "MG_LIMIT_ROWS" && pass "run --rate 1e9: $out" ||
  bad "run --rate 1e9: exit $rc: $out"
out=$("$bin" run "$S" --checkpoint-every 1e-5 --out "$work/nf" 2>&1); rc=$?
[ $rc -eq 2 ] && echo "$out" | grep -q "checkpoint_every" && pass "run --checkpoint-every 1e-5: $out" ||
  bad "run --checkpoint-every 1e-5: exit $rc: $out"

# 5. a PSD table whose comment line is 4105 bytes long: the same realisation
# as the table without it (the trial's tail became a PSD point, 18x the rms)
(cd "$R/silent" && "$bin" irregularity irr_long_comment.yaml --length 200 --out "$work/lc.csv" &&
 "$bin" irregularity irr_plain.yaml --length 200 --out "$work/pl.csv") > /dev/null 2>&1
cmp -s "$work/lc.csv" "$work/pl.csv" && [ -s "$work/pl.csv" ] &&
  pass "a 4105-byte comment line is a comment: profiles identical" ||
  bad "long comment: profiles differ"
# a line longer than MG_LIMIT_LINE_BYTES, and NUL bytes, are errors naming the line
python3 - "$work" <<'PY'
import sys
w = sys.argv[1]
rows = "0.01,0.002\n0.05,9e-05\n0.2,4e-06\n0.6,3.5e-07\n1.5,4e-08\n4,4.5e-09\n10,5e-10\n"
open(f"{w}/longline.csv", "w").write("# Omega, S\nomega,S\n# " + "x" * 70000 + "\n" + rows)
open(f"{w}/nul.csv", "wb").write(b"# Omega, S\nomega,S\n" + rows.encode() + b"\0" * 100 + b"\n")
for n in ("longline", "nul"):
    open(f"{w}/{n}.yaml", "w").write(f"model: table\nparameters: {{file: {n}.csv}}\n"
                                     "lambda_min: 1\nlambda_max: 100\nharmonics: 300\ndx: 0.1\n")
PY
out=$("$bin" irregularity "$work/longline.yaml" --length 50 --out "$work/x.csv" 2>&1); rc=$?
[ $rc -eq 3 ] && echo "$out" | grep -q "line 3: longer than 65536 bytes" &&
  pass "a 70 kB line: exit 3 ($out)" || bad "70 kB line: exit $rc: $out"
out=$("$bin" irregularity "$work/nul.yaml" --length 50 --out "$work/x.csv" 2>&1); rc=$?
[ $rc -eq 3 ] && echo "$out" | grep -q "line 10: NUL byte" && pass "NUL bytes: exit 3 ($out)" ||
  bad "NUL bytes: exit $rc: $out"
# 4. an endless MODEL and an endless table
out=$("$bin" check /dev/zero 2>&1); rc=$?
[ $rc -eq 3 ] && echo "$out" | grep -q "larger than the limit of 67108864 bytes" &&
  pass "check /dev/zero: exit 3 ($out)" || bad "check /dev/zero: exit $rc: $out"
out=$("$bin" check "$R/hangs/hang_irr_file_devzero.yaml" 2>&1); rc=$?
[ $rc -eq 3 ] && pass "a PSD table from /dev/zero: exit 3 ($out)" || bad "table /dev/zero: exit $rc: $out"

# numerical faults: each with its own status, the time, the element and the cause
# a gap driven to zero (Uv = 100 < Uv* = 226.7, no skids): levitation_lost, not a CVODE failure
"$bin" run "$src/models/um/magnet_1dof.yaml" --set Uv=100 --out "$work/lev" > "$work/lev.log" 2>&1
rc=$?
msg=$(grep -o '"message": "[^"]*"' "$work/lev/summary.json")
[ $rc -eq 4 ] && grep -q '"status": "levitation_lost"' "$work/lev/summary.json" &&
  echo "$msg" | grep -qE 't = 0\.44[0-9]* s: magnet: gap [0-9.e+-]+ m within 2 % of S0 of closing .*then solver_failure' &&
  pass "gap driven to zero: levitation_lost ($msg)" || bad "gap to zero: exit $rc: $msg"
# a contact touching down with stop_on_touchdown: contact_touchdown naming the contact
"$bin" run "$R/cases/touchdown.yaml" --set Ul_v=-500 --out "$work/td" > "$work/td.log" 2>&1
rc=$?
msg=$(grep -o '"message": "[^"]*"' "$work/td/summary.json")
[ $rc -eq 4 ] && grep -q '"status": "contact_touchdown"' "$work/td/summary.json" &&
  echo "$msg" | grep -qE 't = [0-9.]+ s: upper_contact point [1-4]: touched down \(normal force [0-9.]+ N\)' &&
  pass "touchdown: contact_touchdown ($msg)" || bad "touchdown: exit $rc: $msg"
# a non-finite state (mass 1e-300): nonfinite_state naming the state
"$bin" run "$R/cases/mass_tiny.yaml" --out "$work/nf2" > "$work/nf2.log" 2>&1
rc=$?
msg=$(grep -o '"message": "[^"]*"' "$work/nf2/summary.json")
[ $rc -eq 4 ] && grep -q '"status": "nonfinite_state"' "$work/nf2/summary.json" &&
  echo "$msg" | grep -qE 't = [0-9.e+-]+ s: mass\.(z|vz): non-finite value in the state' &&
  pass "non-finite state: nonfinite_state ($msg)" || bad "non-finite: exit $rc: $msg"
# a CVODE failure names the state with the largest error estimate (kp = 1e300)
"$bin" run "$S" --set kp=1e300 --out "$work/sf" > "$work/sf.log" 2>&1
rc=$?
msg=$(grep -o '"message": "[^"]*"' "$work/sf/summary.json")
[ $rc -eq 4 ] && grep -q '"status": "solver_failure"' "$work/sf/summary.json" &&
  echo "$msg" | grep -qE 't = [0-9.e+-]+ s: mass\.(z|vz): CVODE: ' &&
  pass "solver failure names the state: ($msg)" || bad "solver failure: exit $rc: $msg"
# every row written by the failed runs is complete and finite
for d in lev td nf2 sf; do
  python3 - "$work/$d/timeseries.csv" <<'PY' && pass "$d: rows complete and finite" || bad "$d rows"
import sys, math
rows = open(sys.argv[1]).read().split("\n")
assert rows[-1] == ""
n = len(rows[0].split(","))
assert all(len(r.split(",")) == n and all(math.isfinite(float(v)) for v in r.split(",")) for r in rows[1:-1])
PY
done
exit $fail
