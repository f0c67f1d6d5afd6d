#!/usr/bin/env bash
# The seed-000 car (models/cme/car.yaml): structure (55 DOF, 210 states),
# static magnet loads = G0 of seed 000 eq. (3), linear stability with the
# damping bound claimed in docs/assumptions.md ("CME car (seed 000)"), and
# recovery from a 1 mm vertical cabin offset at the rate of the cabin-bounce
# eigenvalue of the linear analysis. References: Table 1 numbers by hand
# (G0), the eigenvalues (run vs linear analysis).
set -u
bin="$1"; src="$2"; work="$3"
mkdir -p "$work"
model="$src/models/cme/car.yaml"
fail=0
pass() { echo "PASS $*"; }
failm() { echo "FAIL $*"; fail=1; }

# --- maglev check: DOF, states, static loads
if ! "$bin" check "$model" > "$work/check.txt" 2>&1; then
  failm "maglev check"; cat "$work/check.txt"; exit 1
fi
if grep -q '^degrees of freedom: 55$' "$work/check.txt"; then
  pass "check: 55 DOF"
else
  failm "check: DOF: $(grep 'degrees of freedom' "$work/check.txt") (ref 55)"
fi
want='states: 210 = 55 positions + 55 velocities + 100 magnet/controller + 0 sensor'
if grep -qF "$want" "$work/check.txt"; then
  pass "check: $want"
else
  failm "check: $(grep '^states' "$work/check.txt") (ref: $want)"
fi
# seed 000 eq. (3): G0 = (mc/40 + mb/4) g with Table 1 masses; check prints 6
# significant digits, so the printing error (<= 6.5e-7 relative) is below the
# 1e-6 tolerance
python3 - "$work/check.txt" <<'EOF' || fail=1
import re, sys
g0 = (23292 / 40 + 846 / 4) * 9.81
loads = [float(m.group(1)) for m in
         (re.search(r'static =\s*([-0-9.eE+]+) N', l) for l in open(sys.argv[1])) if m]
tol = 1e-6
if len(loads) != 40:
    print('FAIL check: %d static magnet loads (ref 40)' % len(loads)); sys.exit(1)
err = max(abs(f - g0) / g0 for f in loads)
print('%s check: static load per magnet, max rel. deviation from G0 = %.3f N: %.2e (tol %.0e, %d magnets)'
      % ('PASS' if err <= tol else 'FAIL', g0, err, tol, len(loads)))
sys.exit(0 if err <= tol else 1)
EOF

# --- maglev linear: no unstable or zero eigenvalue, every mode zeta >= bound
zeta_min=0.03      # claimed bound (lateral passive modes; controlled vertical modes >= 0.70)
zeta_vert=0.70
if ! "$bin" linear "$model" --json > "$work/linear.json" 2> "$work/linear.err"; then
  failm "maglev linear"; cat "$work/linear.err"
else
  python3 - "$work/linear.json" "$zeta_min" <<'EOF' || fail=1
import json, sys
d = json.load(open(sys.argv[1])); zmin = float(sys.argv[2])
modes = d['modes']; ok = True
n = sum(2 if m['pair'] else 1 for m in modes)
print('%s linear: %d eigenvalues (ref 210)' % ('PASS' if n == 210 else 'FAIL', n)); ok &= n == 210
print('%s linear: %d unstable eigenvalues reported (ref 0)' % ('PASS' if not d['unstable'] else 'FAIL', len(d['unstable'])))
ok &= not d['unstable']
remax = max(m['re'] for m in modes)
print('%s linear: max Re = %.4g 1/s (ref < -0.1: no zero or rigid-body modes)' % ('PASS' if remax < -0.1 else 'FAIL', remax))
ok &= remax < -0.1
low = min(modes, key=lambda m: m['damping'])
good = low['damping'] >= zmin
print('%s linear: least damping ratio %.4f at %.3f Hz (%s) (bound %.2f)'
      % ('PASS' if good else 'FAIL', low['damping'], low['freq_hz'], low['dominant'][0]['state'], zmin))
sys.exit(0 if ok and good else 1)
EOF
fi
# the controlled (vertical) modes: those that do not move when the lateral
# spring-dampers change by 1e-4 relative; they must have zeta >= zeta_vert
"$bin" linear "$model" --json --set k_cz=6000.6 --set c_cz=4000.4 --set k_bz=4300.43 \
  --set c_bz=2100.21 > "$work/linear_lat.json" 2>/dev/null || { failm "maglev linear (perturbed)"; }
python3 - "$work/linear.json" "$work/linear_lat.json" "$zeta_vert" <<'EOF' || fail=1
import json, sys
a = json.load(open(sys.argv[1]))['modes']; b = json.load(open(sys.argv[2]))['modes']
zv = float(sys.argv[3])
ev = lambda m: complex(m['re'], m['im'])
eb = [ev(m) for m in b]
vert = [m for m in a if min(abs(ev(m) - w) for w in eb) <= 1e-7 * max(1.0, abs(ev(m)))]
lat = [m for m in a if m not in vert]
low = min(vert, key=lambda m: m['damping'])
print('%s linear: vertical/controller modes: %d, least damping %.4f at %.3f Hz (bound %.2f)'
      % ('PASS' if low['damping'] >= zv - 1e-4 else 'FAIL', len(vert), low['damping'], low['freq_hz'], zv))
ll = min(lat, key=lambda m: m['damping'])
print('INFO linear: lateral (passive) modes: %d, least damping %.4f at %.3f Hz' % (len(lat), ll['damping'], ll['freq_hz']))
sys.exit(0 if low['damping'] >= zv - 1e-4 else 1)
EOF

# --- maglev run: 2 s from a 1 mm vertical cabin offset on the rigid track;
# the cabin returns (|z(2 s)| < 5 % of the offset) at the rate of the slowest
# cabin-bounce eigenvalue (log decrement over 1.5..2 s within 5 %)
if "$bin" run "$model" --set z0_c=0.001 --duration 2 --out "$work/offset" > "$work/offset.log" 2>&1; then
  python3 - "$work/offset/timeseries.csv" "$work/linear.json" <<'EOF' || fail=1
import csv, json, math, sys
rows = list(csv.reader(open(sys.argv[1])))
h = rows[0]; iz = h.index('cabin.z[m]'); it = 0
data = [(float(r[it]), float(r[iz])) for r in rows[1:]]
z0 = data[0][1]; t2, z2 = data[-1]
z15 = min(data, key=lambda p: abs(p[0] - 1.5))
ok = abs(z2) < 0.05 * abs(z0) and abs(t2 - 2) < 1e-9
print('%s run: cabin z from %.4g m to %.4g m at t = %g s (%.2f %%; bound 5 %%)'
      % ('PASS' if ok else 'FAIL', z0, z2, t2, 100 * abs(z2 / z0)))
rate = math.log(z15[1] / z2) / (t2 - z15[0])
modes = json.load(open(sys.argv[2]))['modes']
cab = [m for m in modes if not m['pair'] and m['dominant'][0]['state'] in ('cabin.vz', 'cabin.z')]
lam = max(m['re'] for m in cab)
rel = abs(rate + lam) / abs(lam)
ok2 = rel < 0.05
print('%s run: decay rate of cabin z over 1.5..2 s %.4f 1/s vs cabin-bounce eigenvalue %.4f 1/s (rel. %.2e, tol 5e-2)'
      % ('PASS' if ok2 else 'FAIL', rate, lam, rel))
sys.exit(0 if ok and ok2 else 1)
EOF
else
  failm "maglev run with a 1 mm cabin offset"; tail -5 "$work/offset.log"
fi

exit $fail
