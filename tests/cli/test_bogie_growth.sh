#!/usr/bin/env bash
# The bogie (models/um/bogie_6dof.yaml) started 0.5 mm below the equilibrium
# with Ul_v = 220 < Uv* = 226.656 and the skids disabled: the oscillation grows
# (rate ~ +0.06 1/s, tests/analysis/test_bogie_envelope.c) until a levitation
# gap leaves [0, 2 S0] at about t = 15.3 s; `maglev run` stops with status
# levitation_lost naming the magnet and the time, exit code 4, no NaN output.
# With Ul_v = 235 the same start decays and the run succeeds.
set -u
bin="$1"; src="$2"; work="$3"
mkdir -p "$work"
fail=0
"$bin" run "$src/models/um/bogie_6dof.yaml" --set Ul_v=220 --set contacts_on=0 \
  --duration 60 --out "$work/grow" > "$work/grow.log" 2>&1
rc=$?
[ $rc -eq 4 ] && echo "PASS Ul_v=220: exit code 4" || { echo "FAIL Ul_v=220: exit code $rc (expected 4)"; cat "$work/grow.log"; fail=1; }
grep -q '"status": "levitation_lost"' "$work/grow/summary.json" 2>/dev/null &&
  echo "PASS Ul_v=220: summary status levitation_lost" || { echo "FAIL Ul_v=220: summary status"; fail=1; }
msg=$(grep -o '"message": "[^"]*"' "$work/grow/summary.json" 2>/dev/null)
t=$(echo "$msg" | sed -n 's/.*"t = \([0-9.]*\) s: LMagnet_[LR][12]: gap reached.*/\1/p')
if [ -n "$t" ] && awk -v t="$t" 'BEGIN{exit !(t > 13 && t < 18)}'; then
  echo "PASS Ul_v=220: message names the magnet and the time t = $t s (expected 13..18 s): $msg"
else
  echo "FAIL Ul_v=220: message '$msg' (expected 't = 13..18 s: LMagnet_..: gap reached')"; fail=1
fi
grep -q "levitation_lost: t = " "$work/grow.log" &&
  echo "PASS Ul_v=220: stderr reports levitation_lost with the time" || { echo "FAIL Ul_v=220: stderr"; fail=1; }
python3 - "$work/grow/timeseries.csv" <<'PY' || fail=1
import sys, math
rows = open(sys.argv[1]).read().split("\n")
hdr = rows[0].split(","); n = len(hdr)
bad = [i for i, r in enumerate(rows[1:-1]) if len(r.split(",")) != n or
       not all(math.isfinite(float(v)) for v in r.split(","))]
iz = [i for i, h in enumerate(hdr) if h.startswith("frame.z")][0]
zmin = min(float(r.split(",")[iz]) for r in rows[1:-1])
ok = not bad and rows[-1] == "" and zmin < -0.005
print(("PASS" if ok else "FAIL") +
      f" Ul_v=220: {len(rows)-2} rows complete and finite, min frame.z {zmin:.4g} m (< -5 mm: grew)")
sys.exit(0 if ok else 1)
PY
"$bin" run "$src/models/um/bogie_6dof.yaml" --set Ul_v=235 --set contacts_on=0 \
  --duration 20 --out "$work/decay" > "$work/decay.log" 2>&1
rc=$?
[ $rc -eq 0 ] && grep -q '"status": "ok"' "$work/decay/summary.json" &&
  echo "PASS Ul_v=235: run succeeds (exit 0, status ok)" || { echo "FAIL Ul_v=235: exit $rc"; fail=1; }
exit $fail
