#!/usr/bin/env bash
# An unstable controller (Uv = 200 < Uv* = 226.656) on the free bogie: the run
# stops with status levitation_lost naming the magnet and the time, exit code 4,
# and every CSV row written is complete and finite.
set -u
bin="$1"; src="$2"; work="$3"
mkdir -p "$work"
"$bin" run "$src/models/um/bogie_6dof.yaml" --set Ul_v=200 --set contacts_on=0 \
  --duration 200 --out "$work/unstable" > "$work/log.txt" 2>&1
rc=$?
fail=0
[ $rc -eq 4 ] && echo "PASS exit code 4 on levitation loss" || { echo "FAIL exit code $rc (expected 4)"; fail=1; }
grep -q '"status": "levitation_lost"' "$work/unstable/summary.json" &&
  echo "PASS summary status levitation_lost" || { echo "FAIL summary status"; fail=1; }
msg=$(grep -o '"message": "[^"]*"' "$work/unstable/summary.json")
echo "$msg" | grep -qE 't = [0-9.]+ s: LMagnet_[LR][12]: gap reached' &&
  echo "PASS message names time and magnet: $msg" || { echo "FAIL message: $msg"; fail=1; }
python3 - "$work/unstable/timeseries.csv" <<'PY' || fail=1
import sys, math
rows = open(sys.argv[1]).read().split("\n")
assert rows[-1] == "", "file does not end with a newline"
hdr = rows[0].split(","); n = len(hdr)
bad = [i for i, r in enumerate(rows[1:-1]) if len(r.split(",")) != n or
       not all(math.isfinite(float(v)) for v in r.split(","))]
print(("PASS" if not bad else "FAIL") + f" {len(rows)-2} rows complete and finite ({n} columns)")
sys.exit(1 if bad else 0)
PY
exit $fail
