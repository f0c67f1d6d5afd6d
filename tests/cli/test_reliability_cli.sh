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
# sweep: the same options refused before any run
for a in "--rate inf" "--rate nan" "--duration inf" "--duration nan"; do
  out=$("$bin" sweep "$S" --vary kp=3.7e6,3.8e6 $a --out "$work/sw" 2>&1); rc=$?
  opt=${a%% *}
  [ $rc -eq 2 ] && echo "$out" | grep -q -- "$opt" && [ ! -e "$work/sw" ] &&
    pass "sweep $a: exit 2 naming $opt, nothing written ($out)" || bad "sweep $a: exit $rc: $out"
done
# --duration 1e300 (the trial: exit 4 after a CVODE failure at t = 0): refused by the row budget
out=$("$bin" run "$S" --duration 1e300 --out "$work/nf" 2>&1); rc=$?
[ $rc -eq 2 ] && echo "$out" | grep -q "MG_LIMIT_ROWS" && [ ! -e "$work/nf" ] &&
  pass "run --duration 1e300: exit 2 ($out)" || bad "run --duration 1e300: exit $rc: $out"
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

# the trial's speed_huge_run: finite channels above 1e154 (v^2 overflows) have a
# finite rms in summary.json, against the closed forms: vehicle.v = v, and
# vehicle.s = v t at t_k = k / 2000 s, k = 0..20: rms = v / 2000 sqrt(2870 / 21)
sed 's/speed: {mode: zero}/speed: {mode: constant, v: 2.385e300}/' "$S" > "$work/fast.yaml"
"$bin" run "$work/fast.yaml" --duration 0.01 --out "$work/fast" > "$work/fast.log" 2>&1
python3 - "$work/fast/summary.json" <<'PY' && pass "rms of channels near 1e300 finite and exact" || bad "rms near 1e300"
import json, math, sys
c = json.load(open(sys.argv[1]))["channels"]
v = 2.385e300
ok = True
for name, val, ref in (("vehicle.v", c["vehicle.v"]["rms"], v),
                       ("vehicle.s", c["vehicle.s"]["rms"], v / 2000 * math.sqrt(2870 / 21))):
    good = val is not None and abs(val - ref) <= 1e-9 * ref
    print(f"{'PASS' if good else 'FAIL'} {name} rms = {val} ref {ref:.10g} rel tol 1e-9")
    ok = ok and good
sys.exit(0 if ok else 1)
PY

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
# the README's unstable example as printed there (the trial's ran ok in its
# default 4 s): levitation_lost at t = 3.24 s, exit 4
"$bin" run "$src/models/um/bogie_6dof.yaml" --set Ul_v=200 --set contacts_on=0 --out "$work/readme" \
  > "$work/readme.log" 2>&1
rc=$?
msg=$(grep -o '"message": "[^"]*"' "$work/readme/summary.json")
grep -q 'Ul_v=200 --set contacts_on=0 .*levitation_lost at t = 3.24 s, exit 4' "$src/README.md" &&
  [ $rc -eq 4 ] && echo "$msg" | grep -qE 't = 3\.24[0-9]* s: LMagnet_' &&
  pass "README's unstable example: exit 4, levitation_lost ($msg)" || bad "README example: exit $rc: $msg"
# docs/cli.md's eigen-analysis limit is the code's (the trial: 2000 documented, 600 used):
# 301 bodies with one dof each = 602 states, skipped with the limit named
printf 'bodies:\n  - repeat: {count: 301, index: i}\n    name: "b{i}"\n    mass: 2.385\n    inertia: [1, 1, 1]\n    dof: [z]\nscenario: {duration: 1}\n' \
  > "$work/big.yaml"
out=$("$bin" check "$work/big.yaml" 2>&1 | grep "linear analysis")
lim=$(echo "$out" | grep -o '> [0-9]*' | grep -o '[0-9]*')
[ -n "$lim" ] && echo "$out" | grep -q "602 states > $lim" &&
  grep -q "more than $lim states" "$src/docs/cli.md" &&
  pass "check skips the eigen-analysis above $lim states, as docs/cli.md says ($out)" ||
  bad "eigen-analysis limit: '$out' vs docs/cli.md"
# every row written by the failed runs is complete and finite
for d in lev td nf2 sf readme; do
  python3 - "$work/$d/timeseries.csv" <<'PY' && pass "$d: rows complete and finite" || bad "$d rows"
import sys, math
rows = open(sys.argv[1]).read().split("\n")
assert rows[-1] == ""
n = len(rows[0].split(","))
assert all(len(r.split(",")) == n and all(math.isfinite(float(v)) for v in r.split(",")) for r in rows[1:-1])
PY
done
exit $fail
