#!/usr/bin/env bash
# Comfort points from the CLI (tests/data/models/comfort_points.yaml, an
# undamped frame in heave at f_z with the point `centre` at the CG): maglev run
# writes the indices into summary.json; maglev sweep --metric centre:rms_z
# over f_z gives for every run the closed form A/sqrt(2), A = (2 pi f_z)^2 z0
# (a sinusoid after the 5 s settle), and equals the run's summary.json;
# --metric of an unknown comfort point or index: exit 3 / 2.
set -u
bin="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail=0
py="${MAGLEV_PYTHON:-python3}"
pass() { echo "PASS $*"; }
failm() { echo "FAIL $*"; fail=1; }
model="$src/tests/data/models/comfort_points.yaml"
"$bin" run "$model" --duration 12 --out "$work/run" > /dev/null 2>&1 || failm "run exit $?"
"$bin" sweep "$model" --vary f_z=1.1,1.7 --set t_end=12 --metric centre:rms_z --metric centre:wz_z \
  --metric centre.az:rms --jobs 1 --out "$work/sw" > /dev/null 2>&1 || failm "sweep exit $?"
"$py" - "$work" <<'PY' || fail=1
import csv, json, math, sys
w = sys.argv[1]
s = json.load(open(f"{w}/run/summary.json"))
c = s.get("comfort", {})
ok = set(c.get("points", {})) == {"floor", "centre"} and c["settle_s"] == 5 and c["window_s"] == 2
print(("PASS" if ok else "FAIL") + " summary.json: comfort member with both points, settle 5 s, window 2 s")
bad = not ok
z0 = 0.00217
for r in csv.DictReader(open(f"{w}/sw/sweep.csv")):
    f = float(r["f_z"])
    ref = (2 * math.pi * f) ** 2 * z0 / math.sqrt(2)
    v = float(r["centre:rms_z"])
    err = abs(v - ref) / ref
    ok = r["status"] == "ok" and err <= 5e-3
    print(("PASS" if ok else "FAIL") + f" sweep f_z = {f}: centre:rms_z {v:.8g} reference A/sqrt(2) {ref:.8g} rel.err {err:.2g} tol 5e-3")
    bad |= not ok
    run = json.load(open(f"{w}/sw/run_{r['run']}/summary.json"))["comfort"]["points"]["centre"]
    ok = abs(float(r["centre:wz_z"]) - run["wz_z"]) <= 1e-9 * run["wz_z"]
    print(("PASS" if ok else "FAIL") + f" sweep f_z = {f}: centre:wz_z = the run's summary.json ({run['wz_z']:.10g})")
    bad |= not ok
sys.exit(1 if bad else 0)
PY
"$bin" sweep "$model" --vary f_z=1.1 --metric nowhere:wz_z --out "$work/sw2" > /dev/null 2> "$work/e1.txt"
rc=$?; [ $rc -eq 3 ] && grep -q "no comfort point 'nowhere'" "$work/e1.txt" && pass "unknown comfort point: exit 3" ||
  failm "unknown comfort point: exit $rc: $(cat "$work/e1.txt")"
"$bin" sweep "$model" --vary f_z=1.1 --metric centre:wzz --out "$work/sw3" > /dev/null 2> "$work/e2.txt"
rc=$?; [ $rc -eq 2 ] && pass "unknown index: exit 2" || failm "unknown index: exit $rc"
exit $fail
