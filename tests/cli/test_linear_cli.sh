#!/usr/bin/env bash
# `maglev linear` on the bogie (models/um/bogie_6dof.yaml, skids off) and the
# 1-DOF magnet: the single-pole estimates in text and --json output against the
# values of seed 004 Fig. 29.48 for the 950 kg magnet (I0 = U0 = 9.65376,
# L0 = 2 H, T = 0.0225762 s, Ti = 2 s, Us* = 965.376, Uv* = 226.656,
# Ua* = 0.492036, ks = 2.07173, kv = 10.7825 (Uv = 235), ka = 8.12948,
# kv* = 10.3997); --matrices files loadable with the right size and equal to
# each other; the root locus over Ul_v crossing at 226.656 (0.1 %); an
# unstable setting (Ul_v = 200) makes `maglev linear` and `maglev check` warn
# with the unstable eigenvalues on stderr; usage errors.
set -u
bin="$1"; src="$2"; work="$3"
mkdir -p "$work"
fail=0
bogie="$src/models/um/bogie_6dof.yaml"
pass() { echo "PASS $*"; }
failm() { echo "FAIL $*"; fail=1; }

# --- JSON estimates
"$bin" linear "$bogie" --set contacts_on=0 --json > "$work/lin.json" 2> "$work/lin.err"
rc=$?
[ $rc -eq 0 ] && pass "linear --json exit 0" || failm "linear --json exit $rc: $(cat "$work/lin.err")"
python3 - "$work/lin.json" <<'PY' || fail=1
import json, sys
j = json.load(open(sys.argv[1]))
ref = {"I0": 9.65376, "U0": 9.65376, "L0": 2.0, "T": 0.0225762, "Ti": 2.0, "Us_star": 965.376,
       "Uv_star": 226.656, "Ua_star": 0.492036, "ks": 2.07173, "kv": 10.7825, "ka": 8.12948,
       "kv_star": 10.3997}
bad = 0
for mag in ("LMagnet_L1", "LMagnet_R2"):
    t = j["magnets"][mag]
    extra = set(t) - set(ref)
    if extra:
        print(f"FAIL {mag}: unexpected keys {sorted(extra)}"); bad = 1
    for k, v in ref.items():
        val = t.get(k)
        ok = val is not None and abs(val - v) <= 2e-5 * abs(v)
        print(("PASS" if ok else "FAIL") + f" json {mag}.{k}: value {val} reference {v} rel.tol 2e-5")
        bad |= not ok
ok = j["states"] == 28 and len(j["modes"]) > 0 and j["unstable"] == []
print(("PASS" if ok else "FAIL") + f" json: 28 states, modes listed, no unstable eigenvalues ({j['states']}, {len(j['modes'])}, {j['unstable']})")
re = max(m["re"] for m in j["modes"] if abs(m["re"]) > 1e-6)
ok = abs(re - (-0.0749256)) <= 1e-4 * 0.0749256
print(("PASS" if ok else "FAIL") + f" json: least-damped mode re {re} reference -0.0749256 rel.tol 1e-4")
sys.exit(1 if bad or not ok else 0)
PY
[ -s "$work/lin.err" ] && failm "stable model: stderr not empty: $(cat "$work/lin.err")" || pass "stable model: no warning on stderr"

# --- text estimates (1-DOF model)
"$bin" linear "$src/models/um/magnet_1dof.yaml" > "$work/lin1.txt" 2>&1 || failm "linear magnet_1dof exit $?"
for kv in "Nominal current I0 *9.65376 A" "L0 *2 H" "Nominal time constant T *0.0225762 s" \
          "Circuit time constant Ti *2 s" "Us\* *965.376 V/m" "Uv\* *226.656 V s/m" \
          "Ua\* *0.492036 V s\^2/m" "ks *2.07173" "kv *10.7825" "ka *8.12948" "kv\* *10.3997"; do
  grep -qE "^$kv\$" "$work/lin1.txt" && pass "text: '$kv'" || failm "text: '$kv' not in output"
done
grep -qE -- "-0.0749256 +15.4317" "$work/lin1.txt" && pass "text: mode -0.0749256 +- 15.4317i" ||
  failm "text: least-damped mode missing"

# --- matrices
"$bin" linear "$bogie" --set contacts_on=0 --matrices "$work/mat" > /dev/null 2>&1 || failm "--matrices exit $?"
python3 - "$work/mat" <<'PY' || fail=1
import sys, os
d = sys.argv[1]
rows = [[float(v) for v in l.split()] for l in open(os.path.join(d, "A.txt")) if l.strip()]
n = len(rows)
ok = n == 28 and all(len(r) == 28 for r in rows)
print(("PASS" if ok else "FAIL") + f" A.txt: {n} rows x {len(rows[0]) if rows else 0} columns (28 x 28)")
lines = [l for l in open(os.path.join(d, "A.mtx")) if not l.startswith("%")]
nr, nc, nz = map(int, lines[0].split())
B = [[0.0] * nc for _ in range(nr)]
for l in lines[1:]:
    i, j, v = l.split(); B[int(i) - 1][int(j) - 1] = float(v)
ok2 = (nr, nc) == (28, 28) and nz == len(lines) - 1 and nz == sum(v != 0 for r in rows for v in r)
print(("PASS" if ok2 else "FAIL") + f" A.mtx: {nr} x {nc}, {nz} nonzeros (= A.txt's)")
ok3 = ok and ok2 and all(B[i][j] == rows[i][j] for i in range(n) for j in range(n))
print(("PASS" if ok3 else "FAIL") + " A.mtx entries equal A.txt's exactly")
names = [l.strip() for l in open(os.path.join(d, "states.txt"))]
ok4 = len(names) == 28 and names[0] == "frame.x" and len(set(names)) == 28
print(("PASS" if ok4 else "FAIL") + f" states.txt: {len(names)} distinct names, first {names[:1]}")
sys.exit(0 if ok and ok2 and ok3 and ok4 else 1)
PY

# --- root locus over Ul_v
"$bin" linear "$bogie" --set contacts_on=0 --vary Ul_v --from 150 --to 300 --count 31 \
  --locus-out "$work/locus.csv" --json > "$work/locus.json" 2> "$work/locus.err" || failm "--vary exit $?"
python3 - "$work/locus.json" "$work/locus.csv" <<'PY' || fail=1
import json, sys
j = json.load(open(sys.argv[1]))["root_locus"]
c = j["crossing"]["value"] if j["crossing"] else float("nan")
ok = abs(c - 226.656) <= 1e-3 * 226.656 and j["crossing"]["direction"] == "unstable_to_stable"
print(("PASS" if ok else "FAIL") + f" root locus crossing Ul_v = {c} reference 226.656 rel.tol 1e-3 ({j['crossing']})")
rows = open(sys.argv[2]).read().strip().split("\n")
ok2 = rows[0] == "parameter,index,re,im,freq_hz,damping" and len(rows) - 1 == 31 * 28
print(("PASS" if ok2 else "FAIL") + f" rootlocus.csv: {len(rows) - 1} rows (31 x 28)")
sys.exit(0 if ok and ok2 else 1)
PY

# --- unstable set: warnings from linear and check
"$bin" linear "$bogie" --set contacts_on=0 --set Ul_v=200 > "$work/u.txt" 2> "$work/u.err"
grep -q "warning: the linearised system is unstable" "$work/u.err" &&
  grep -qE "warning: +0\.2[0-9]+ [+-]14\.[0-9]+i" "$work/u.err" &&
  pass "linear Ul_v=200: warning with the unstable eigenvalues on stderr: $(sed -n 2p "$work/u.err")" ||
  failm "linear Ul_v=200: no warning: $(cat "$work/u.err")"
"$bin" check "$bogie" --set contacts_on=0 --set Ul_v=200 > "$work/c.txt" 2> "$work/c.err"
rc=$?
[ $rc -eq 0 ] && pass "check Ul_v=200: exit 0" || failm "check Ul_v=200: exit $rc"
grep -q "warning: the linearised system is unstable" "$work/c.err" &&
  grep -qE "warning: +0\.2[0-9]+ [+-]14\.[0-9]+i" "$work/c.err" &&
  pass "check Ul_v=200: warning with the unstable eigenvalues on stderr" ||
  failm "check Ul_v=200: no warning: $(cat "$work/c.err")"
grep -q "linear analysis: .*UNSTABLE" "$work/c.txt" && pass "check Ul_v=200: summary says UNSTABLE" ||
  failm "check Ul_v=200: summary line missing"
"$bin" check "$bogie" --set contacts_on=0 > "$work/c2.txt" 2> "$work/c2.err"
[ ! -s "$work/c2.err" ] && grep -q "linear analysis: .*: stable" "$work/c2.txt" &&
  pass "check Ul_v=235: stable, no warning" || failm "check Ul_v=235: $(cat "$work/c2.err")"

# --- errors
"$bin" linear "$bogie" --vary Ul_v --from 150 --to 300 --count 1 > /dev/null 2>&1
rc=$?; [ $rc -eq 2 ] && pass "--count 1: exit 2" || failm "--count 1: exit $rc (expected 2)"
"$bin" linear "$bogie" --vary Ul_v --from 150 > /dev/null 2>&1
rc=$?; [ $rc -eq 2 ] && pass "--vary without --to/--count: exit 2" || failm "--vary incomplete: exit $rc"
"$bin" linear "$work/missing.yaml" > /dev/null 2>&1
rc=$?; [ $rc -eq 3 ] && pass "missing model: exit 3" || failm "missing model: exit $rc (expected 3)"
exit $fail
