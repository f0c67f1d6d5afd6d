#!/usr/bin/env bash
# `maglev sweep` over models/basic/spring_mass.yaml (m = 2385 kg, g = 9.81,
# z0 = 1.2 mm) with 2 jobs, against closed forms:
#   zeta = 0 (undamped, F0 = m g, start at rest at z0): z(t) = z0 cos(w t), so
#     max mass.z = z0, min = -z0, rms = z0 sqrt(1/2 + sin(2 w T)/(4 w T))
#     over the 1 s run (w = sqrt(kp/m));
#   F0 = 0, z0 = 0, zeta = 1 (critical damping, no overshoot): mass.z falls
#     monotonically to the static deflection -m g / kp (< 2 S0 = 20 mm, else
#     the gap check stops the run), so min = -m g / kp
#     and max = 0;
# rows in run order with the varied values (list and a:b:n linspace), status
# column, one run directory per run; a failing run (bogie, Ul_v = 200) gives
# status levitation_lost in its row and exit code 4; usage errors give 2,
# invalid input 3.
set -u
bin="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail=0
sm="$src/models/basic/spring_mass.yaml"
pass() { echo "PASS $*"; }
failm() { echo "FAIL $*"; fail=1; }

"$bin" sweep "$sm" --vary kp=1e6,2.5e6,3.7e6 --set zeta=0 --jobs 2 --out "$work/undamped" \
  --metric mass.z:max --metric mass.z:min --metric mass.z:rms > "$work/u.log" 2>&1
rc=$?
[ $rc -eq 0 ] && pass "undamped sweep: exit 0" || { failm "undamped sweep: exit $rc"; cat "$work/u.log"; }
grep -q "3 runs, 2 jobs" "$work/u.log" && pass "undamped sweep: 3 runs on 2 jobs" || failm "job count line"
python3 - "$work/undamped" <<'PY' || fail=1
import csv, math, os, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(d, "sweep.csv"))))
bad = 0
def chk(what, v, ref, tol):
    global bad
    err = abs(v - ref) / abs(ref)
    ok = math.isfinite(v) and err <= tol
    bad |= not ok
    print(("PASS" if ok else "FAIL") + f" {what}: value {v:.10g} reference {ref:.10g} rel.err {err:.3g} tol {tol:g}")
hdr = open(os.path.join(d, "sweep.csv")).readline().strip()
ok = hdr == "run,kp,status,mass.z:max,mass.z:min,mass.z:rms,message"
print(("PASS" if ok else "FAIL") + f" header: {hdr}"); bad |= not ok
kps = [1e6, 2.5e6, 3.7e6]
wall = {t["run"]: t["wall_s"] for t in csv.DictReader(open(os.path.join(d, "sweep_timing.csv")))}
ok = [int(r["run"]) for r in rows] == [0, 1, 2] and [float(r["kp"]) for r in rows] == kps
print(("PASS" if ok else "FAIL") + " rows in run order with kp = 1e6, 2.5e6, 3.7e6"); bad |= not ok
m, z0, T = 2385.0, 0.0012, 1.0
for r in rows:
    kp = float(r["kp"]); w = math.sqrt(kp / m)
    ok = r["status"] == "ok" and r["message"] == "" and float(wall[r["run"]]) >= 0
    print(("PASS" if ok else "FAIL") + f" kp={kp:g}: status {r['status']}"); bad |= not ok
    chk(f"kp={kp:g}: max mass.z = z0", float(r["mass.z:max"]), z0, 1e-6)
    chk(f"kp={kp:g}: min mass.z = -z0 (sampled at 2 kHz)", float(r["mass.z:min"]), -z0, 1e-4)
    rms = z0 * math.sqrt(0.5 + math.sin(2 * w * T) / (4 * w * T))
    chk(f"kp={kp:g}: rms mass.z = z0 sqrt(1/2 + sin(2wT)/(4wT))", float(r["mass.z:rms"]), rms, 2e-3)
    rd = os.path.join(d, "run_%s" % r["run"])
    ok = all(os.path.isfile(os.path.join(rd, f)) for f in ("timeseries.csv", "summary.json"))
    ok = ok and not os.path.exists(os.path.join(rd, "sweep_result.txt"))
    print(("PASS" if ok else "FAIL") + f" {rd}: timeseries.csv and summary.json"); bad |= not ok
ok = not [f for f in os.listdir(d) if ".tmp" in f]
print(("PASS" if ok else "FAIL") + " no temporary files left"); bad |= not ok
sys.exit(1 if bad else 0)
PY

"$bin" sweep "$sm" --vary kp=2.5e6:4.5e6:3 --set F0=0 --set z0=0 --set zeta=1 --jobs 2 \
  --out "$work/static" --metric mass.z:min --metric mass.z:max > "$work/s.log" 2>&1
rc=$?
[ $rc -eq 0 ] && pass "static sweep: exit 0" || { failm "static sweep: exit $rc"; cat "$work/s.log"; }
python3 - "$work/static/sweep.csv" <<'PY' || fail=1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
bad = 0
ok = [float(r["kp"]) for r in rows] == [2.5e6, 3.5e6, 4.5e6]
print(("PASS" if ok else "FAIL") + f" linspace 2.5e6:4.5e6:3 -> {[r['kp'] for r in rows]}"); bad |= not ok
for r in rows:
    kp = float(r["kp"]); ref = -2385.0 * 9.81 / kp
    v = float(r["mass.z:min"]); err = abs(v - ref) / abs(ref)
    ok = r["status"] == "ok" and err <= 1e-6
    print(("PASS" if ok else "FAIL") + f" kp={kp:g}: min mass.z {v:.10g} = -m g/kp {ref:.10g} rel.err {err:.3g} tol 1e-6")
    bad |= not ok
    v = float(r["mass.z:max"])
    ok = abs(v) <= 1e-12
    print(("PASS" if ok else "FAIL") + f" kp={kp:g}: max mass.z {v:.3g} = 0 (critical damping, no overshoot) tol 1e-12")
    bad |= not ok
sys.exit(bad)
PY

# cartesian product order: the first --vary varies slowest
"$bin" sweep "$sm" --vary kp=1e6,2e6 --vary zeta=0.05:0.1:2 --duration 0.05 --jobs 2 \
  --out "$work/product" > /dev/null 2>&1 || failm "product sweep exit $?"
got=$(cut -d, -f1-3 "$work/product/sweep.csv" | tr '\n' ' ')
exp="run,kp,zeta 0,1000000,0.050000000000000003 1,1000000,0.10000000000000001 2,2000000,0.050000000000000003 3,2000000,0.10000000000000001 "
[ "$got" = "$exp" ] && pass "product: 4 rows, first --vary slowest" || failm "product rows: '$got'"

# a failing run
"$bin" sweep "$src/models/um/bogie_6dof.yaml" --vary Ul_v=200,235 --set contacts_on=0 \
  --duration 5 --rate 50 --jobs 2 --out "$work/fail" > "$work/f.log" 2>&1
rc=$?
[ $rc -eq 4 ] && pass "failing run: exit 4" || failm "failing run: exit $rc (expected 4)"
st=$(cut -d, -f3 "$work/fail/sweep.csv" | tr '\n' ' ')
[ "$st" = "status levitation_lost ok " ] && pass "failing run: statuses '$st'" || failm "statuses '$st'"
grep -q "run 0: levitation_lost: t = " "$work/f.log" && pass "failing run: message on stderr" ||
  failm "failing run: no message"
grep -q '^0,200,levitation_lost,"t = .*"$' "$work/fail/sweep.csv" && pass "failing run: message in its row" ||
  failm "failing run: no message in sweep.csv: $(cat "$work/fail/sweep.csv")"

# errors
expect() {
  local want=$1 what=$2; shift 2
  "$bin" sweep "$@" > "$work/e.out" 2> "$work/e.err"
  local rc=$?
  if [ $rc -eq "$want" ] && [ -s "$work/e.err" ]; then pass "$what: exit $rc: $(head -1 "$work/e.err")"
  else failm "$what: exit $rc (expected $want): $(cat "$work/e.err")"; fi
}
expect 3 "unknown parameter" "$sm" --vary nosuch=1,2 --out "$work/e1"
expect 2 "empty list" "$sm" --vary kp= --out "$work/e2"
expect 2 "empty value in list" "$sm" --vary kp=1e6,,2e6 --out "$work/e3"
expect 2 "non-numeric value" "$sm" --vary kp=1e6,abc --out "$work/e4"
expect 2 "range a:b" "$sm" --vary kp=1e6:2e6 --out "$work/e5"
expect 2 "range count not an integer" "$sm" --vary kp=1e6:2e6:2.5 --out "$work/e6"
expect 2 "range count 0" "$sm" --vary kp=1e6:2e6:0 --out "$work/e7"
expect 2 "no --vary" "$sm" --out "$work/e8"
expect 2 "--vary without =" "$sm" --vary kp --out "$work/e9"
expect 2 "parameter varied twice" "$sm" --vary kp=1e6 --vary kp=2e6 --out "$work/e10"
expect 2 "bad metric stat" "$sm" --vary kp=1e6 --metric mass.z:median --out "$work/e11"
expect 3 "unknown metric channel" "$sm" --vary kp=1e6 --metric nosuch.z:max --out "$work/e12"
expect 2 "--jobs 0" "$sm" --vary kp=1e6 --jobs 0 --out "$work/e13"
expect 3 "missing model" "$work/missing.yaml" --vary kp=1e6 --out "$work/e14"
expect 2 "varied and --set" "$sm" --vary kp=1e6 --set kp=2e6 --out "$work/e15"
[ ! -e "$work/e1" ] && [ ! -e "$work/e12" ] && pass "no output directory for rejected sweeps" ||
  failm "output directory created for a rejected sweep"
exit $fail
