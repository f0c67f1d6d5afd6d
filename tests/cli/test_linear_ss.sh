#!/usr/bin/env bash
# `maglev linear` state space on tests/data/models/psd_body.yaml (a body on
# two spring-damper magnets, k = m (2 pi 1.6 Hz)^2 / 2 each): B, C, D as text
# and .mat with the names; D(frame.az <- mag1.lev) = k/m = (2 pi 1.6)^2/2
# (the spring force of one magnet, closed form); the Bode CSV of the profile
# input mag1.irr_lev at 0.05 Hz equals w^2/2 (the body following half the
# displacement of one magnet, quasi-statically); the
# output PSD file; errors: unknown input pattern, --bode without ':', a
# missing Bode output.
set -u
bin="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail=0
py="${MAGLEV_PYTHON:-python3}"
pass() { echo "PASS $*"; }
failm() { echo "FAIL $*"; fail=1; }
model="$src/tests/data/models/psd_body.yaml"

"$bin" linear "$model" --inputs 'mag*.lev*,frame.fz' --outputs 'frame.az,mag1.gap' \
  --matrices "$work/m" --bode mag1.irr_lev:frame.az --bode-out "$work/bode.csv" \
  --fmin 0.05 --fmax 20 --nfreq 50 --psd frame.az --psd-out "$work/psd.csv" > "$work/out.txt" 2> "$work/err.txt"
rc=$?
[ $rc -eq 0 ] && pass "linear with --inputs/--outputs/--bode/--psd: exit 0" || failm "exit $rc: $(cat "$work/err.txt")"
for f in B.txt C.txt D.txt inputs.txt outputs.txt; do
  [ -s "$work/m/$f" ] && pass "matrices: $f written" || failm "matrices: $f missing"
done
nin=$(wc -l < "$work/m/inputs.txt"); ncol=$(head -1 "$work/m/B.txt" | wc -w)
# --psd adds every guideway input: 2 points x (lev, gui) x 3 orders + frame.fz
[ "$nin" -eq 13 ] && [ "$ncol" -eq 13 ] && pass "B: 13 columns = 13 inputs (12 guideway + frame.fz)" ||
  failm "B: $ncol columns, $nin inputs (expected 13)"
"$py" - "$work" <<'PY' || fail=1
import math, sys
w = sys.argv[1]
ins = [l.split()[0] for l in open(f"{w}/m/inputs.txt")]
outs = [l.split()[0] for l in open(f"{w}/m/outputs.txt")]
D = [[float(x) for x in l.split()] for l in open(f"{w}/m/D.txt")]
ref = (2 * math.pi * 1.6) ** 2 / 2
val = D[outs.index("frame.az")][ins.index("mag1.lev")]
ok = abs(val - ref) <= 1e-6 * ref
print(("PASS" if ok else "FAIL") + f" D(frame.az, mag1.lev) = k/m: value {val:.10g} reference {ref:.10g} rel.tol 1e-6")
g = D[outs.index("mag1.gap")][ins.index("mag1.lev")]
ok2 = abs(g - 1) <= 1e-6
print(("PASS" if ok2 else "FAIL") + f" D(mag1.gap, mag1.lev) = 1 (gap = S0 - z + r): value {g:.10g} reference 1 tol 1e-6")
rows = [l.strip().split(",") for l in open(f"{w}/bode.csv")][1:]
f0, mag0 = float(rows[0][2]), float(rows[0][5])
# quasi-static: the body heaves r/2 and pitches; at the CG az = -w^2 r/2
ref0 = (2 * math.pi * f0) ** 2 / 2
ok3 = abs(mag0 - ref0) <= 2e-3 * ref0
print(("PASS" if ok3 else "FAIL") + f" Bode |H(mag1.irr_lev -> frame.az)| at {f0} Hz = w^2/2: value {mag0:.6g} reference {ref0:.6g} rel.tol 2e-3")
psd = [l.strip().split(",") for l in open(f"{w}/psd.csv")][1:]
ok4 = len(psd) == 50 and all(float(r[2]) >= 0 for r in psd) and max(float(r[2]) for r in psd) > 0
print(("PASS" if ok4 else "FAIL") + f" psd.csv: 50 non-negative values, not all zero")
try:
    import scipy.io
    d = scipy.io.loadmat(f"{w}/m/linear.mat")
    ok5 = d["B"].shape == (4, 13) and d["D"].shape == (2, 13) and str(d["inputs"][0][0][0]) == ins[0]
    print(("PASS" if ok5 else "FAIL") + f" linear.mat: B {d['B'].shape}, D {d['D'].shape}, inputs named")
except ImportError:
    ok5 = True
    print("PASS linear.mat not read (no scipy)")
sys.exit(0 if ok and ok2 and ok3 and ok4 and ok5 else 1)
PY
grep -q "predicted r.m.s. of frame.az" "$work/err.txt" && pass "predicted r.m.s. reported" || failm "no predicted r.m.s. line"

# --- readable modes and check --strict
"$bin" linear "$src/tests/data/models/two_mass_chain.yaml" > "$work/chain.txt" 2>&1
grep -q "upper heave 99%" "$work/chain.txt" && grep -q "zero: free rigid-body coordinate upper.x" "$work/chain.txt" &&
  pass "linear: modes named (upper heave 99%, free upper.x)" || failm "linear: mode names missing: $(head -8 "$work/chain.txt")"
"$bin" check "$src/models/basic/spring_mass.yaml" --strict > /dev/null 2>&1
rc=$?; [ $rc -eq 0 ] && pass "check --strict, stable damped model: exit 0" || failm "check --strict spring_mass: exit $rc"
"$bin" check "$src/tests/data/models/comfort_points.yaml" --strict > "$work/strict.txt" 2> "$work/strict.err"
rc=$?; [ $rc -eq 4 ] && grep -q "marginal mode .*frame heave 100%" "$work/strict.txt" &&
  pass "check --strict, undamped model: exit 4, marginal modes named" || failm "check --strict undamped: exit $rc: $(cat "$work/strict.txt")"
"$bin" check "$src/tests/data/models/comfort_points.yaml" > /dev/null 2>&1
rc=$?; [ $rc -eq 0 ] && pass "check without --strict, undamped model: exit 0" || failm "check undamped: exit $rc"
"$bin" check "$src/models/um/bogie_6dof.yaml" --strict > "$work/bogie.txt" 2>&1
rc=$?; [ $rc -eq 4 ] && grep -q "zero: integrator .*gap_integral without feedback" "$work/bogie.txt" &&
  pass "check --strict, bogie with unused integrators: exit 4, zeros explained" || failm "check --strict bogie: exit $rc"

# --- errors
"$bin" linear "$model" --inputs 'nothing*' > /dev/null 2> "$work/e1.txt"
rc=$?; [ $rc -eq 3 ] && grep -q "input pattern 'nothing\*' matches no input" "$work/e1.txt" &&
  pass "unknown input pattern: exit 3 with the pattern" || failm "unknown input: exit $rc: $(cat "$work/e1.txt")"
"$bin" linear "$model" --bode frame.fz > /dev/null 2> "$work/e2.txt"
rc=$?; [ $rc -eq 2 ] && pass "--bode without ':': exit 2" || failm "--bode without ':': exit $rc"
"$bin" linear "$model" --bode frame.fz:frame.azz > /dev/null 2> "$work/e3.txt"
rc=$?; [ $rc -eq 3 ] && pass "--bode with an unknown output: exit 3" || failm "--bode unknown output: exit $rc: $(cat "$work/e3.txt")"
exit $fail
