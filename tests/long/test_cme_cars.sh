#!/usr/bin/env bash
# Seed 000 §5.4 over 1-8 cars (ctest label long, -DMAGLEV_LONG_TESTS=ON; about
# 10 min on 2 idle cores): maglev sweep --vary ncar=1:8:8 of the irregular
# single- and double-line scenarios (100 km/h, start in equilibrium, 15 s,
# 50 Hz) against the independent FE of the CME physics audit
# (shared/reports/cme-physics-audit.md, bridge_fe.py: static influence lines
# of the same section):
#  - single line min P3 vertical = the static P3 under n cars (1.50, 2.87,
#    4.01, 4.89, 5.49, 5.81, 5.88, 5.72 mm) x a dynamic factor 1.00-1.03
#    (slow crossing, alpha = v/(2 f1 L) = 0.09, plus the irregularities);
#  - double / single vertical = 2 +- 1 %;
#  - single line max |P3D lateral| (deck, 2 m above the axis) = the static
#    twist x 2 m (50, 88, 116, 134, -, 151, -, 152 um) +- 10 %;
#  - Fig. 13(b): the single line's deck lateral exceeds the double line's for
#    every n and grows with n.
set -u
bin="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail=0
py="${MAGLEV_PYTHON:-python3}"
for k in s d; do
  model=single_line_3car_irregular.yaml; [ $k = d ] && model=double_line_3car_irregular.yaml
  "$bin" sweep "$src/models/cme/$model" --vary ncar=1:8:8 --duration 15 --rate 50 --jobs 2 \
    --out "$work/cars_$k" --metric bridge.P3.z:min --metric bridge.P3D.y:min \
    --metric bridge.P3D.y:max > "$work/cars_$k.log" 2>&1 ||
    { echo "FAIL sweep $k: $(tail -3 "$work/cars_$k.log")"; fail=1; }
done
"$py" - "$work" <<'PY' || fail=1
import csv, sys
w = sys.argv[1]
def rows(k):
    return {int(float(r["ncar"])): r for r in csv.DictReader(open(f"{w}/cars_{k}/sweep.csv"))}
s, d = rows("s"), rows("d")
static = [1.50, 2.87, 4.01, 4.89, 5.49, 5.81, 5.88, 5.72]
twist = [50, 88, 116, 134, None, 151, None, 152]
bad = 0
def out(ok, text):
    global bad
    print(("PASS " if ok else "FAIL ") + text)
    bad |= not ok
lat = {}
for n in range(1, 9):
    zs, zd = -float(s[n]["bridge.P3.z:min"]) * 1e3, -float(d[n]["bridge.P3.z:min"]) * 1e3
    daf = zs / static[n - 1]
    out(s[n]["status"] == "ok" and d[n]["status"] == "ok", f"{n} cars: both runs ok")
    out(1.0 <= daf <= 1.03, f"{n} cars: single min P3 {zs:.4g} mm / static {static[n - 1]} mm = {daf:.4f} in [1, 1.03]")
    out(abs(zd / zs - 2) <= 0.02, f"{n} cars: double/single vertical {zd / zs:.4f} reference 2 tol 0.02")
    ls = max(abs(float(s[n]["bridge.P3D.y:min"])), abs(float(s[n]["bridge.P3D.y:max"]))) * 1e6
    ld = max(abs(float(d[n]["bridge.P3D.y:min"])), abs(float(d[n]["bridge.P3D.y:max"]))) * 1e6
    lat[n] = (ls, ld)
    if twist[n - 1] is not None:
        out(abs(ls / twist[n - 1] - 1) <= 0.10, f"{n} cars: single deck lateral {ls:.4g} um vs static twist x 2 m {twist[n - 1]} um tol 10 %")
    out(ls > ld, f"{n} cars: deck lateral single {ls:.4g} um > double {ld:.4g} um (Fig. 13(b))")
out(all(lat[n + 1][0] > lat[n][0] for n in range(1, 8)), "single deck lateral grows with the number of cars: " +
    ", ".join(f"{lat[n][0]:.1f}" for n in range(1, 9)) + " um")
sys.exit(1 if bad else 0)
PY
exit $fail
