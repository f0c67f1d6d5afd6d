#!/usr/bin/env bash
# CLI: maglev irregularity / maglev psd on the shipped specs and bad input.
# usage: test_irr_cli.sh MAGLEV_BINARY SOURCE_DIR WORK_DIR
set -u
MG="$1"; SRC="$2"; WORK="$3"
# sanitizer builds: fontconfig (under PLplot's pngcairo driver) keeps caches for good
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}suppressions=$SRC/tests/data/lsan_plplot.supp"
mkdir -p "$WORK" && cd "$WORK" || exit 1
fail=0
pass() { echo "PASS $1"; }
bad() { echo "FAIL $1"; fail=1; }

if ! "$MG" irregularity --help >/dev/null 2>&1; then
  echo "SKIP the maglev binary does not dispatch 'irregularity' yet (tools/maglev/main.c)"
  exit 0
fi

# the example: two columns, chainage [m] and elevation [m]
"$MG" irregularity "$SRC/models/track/fryba_vertical.yaml" --length 20000 --seed 7 --out f.csv \
  && pass "fryba_vertical 20 km written" || bad "fryba_vertical 20 km written"
rows=$(grep -vc '^#' f.csv)
[ "$rows" -eq 200001 ] && pass "200001 rows at dx 0.1 (got $rows)" || bad "200001 rows (got $rows)"
head -1 f.csv | grep -q '^# chainage \[m\], elevation \[m\]$' && pass "header" || bad "header"
last=$(tail -1 f.csv | cut -d, -f1)
awk -v x="$last" 'BEGIN { exit !(x > 19999.999 && x < 20000.001) }' && pass "last chainage $last" || bad "last chainage $last"
awk -F, '!/^#/ && NF != 2 { exit 1 }' f.csv && pass "two columns" || bad "two columns"

"$MG" irregularity "$SRC/models/track/fryba_vertical.yaml" --length 3000 --seed 7 --out f1.csv
"$MG" irregularity "$SRC/models/track/fryba_vertical.yaml" --length 3000 --seed 7 --out f2.csv
cmp -s f1.csv f2.csv && pass "same seed: identical bytes" || bad "same seed: identical bytes"
"$MG" irregularity "$SRC/models/track/fryba_vertical.yaml" --length 3000 --seed 8 --out f3.csv
cmp -s f1.csv f3.csv && bad "different seed: different track" || pass "different seed: different track"

# Welch PSD against the target, PNG and SVG plots
"$MG" psd f.csv --out p.csv --target "$SRC/models/track/fryba_vertical.yaml" --plot p.png \
  && pass "psd with target and PNG plot" || bad "psd with target and PNG plot"
"$MG" psd f.csv --out p2.csv --plot p.svg && pass "psd with SVG plot" || bad "psd with SVG plot"
head -c 8 p.png | od -An -c | grep -q 'P   N   G' && pass "PNG signature" || bad "PNG signature"
grep -q '<svg' p.svg && pass "SVG document" || bad "SVG document"
# band-integrated power of the estimate within 15 % of the target for 0.2..2 rad/m
awk -F, '!/^#/ && $1 >= 0.2 && $1 <= 2 { e += $2; t += $3 } END { r = e / t; print "power ratio " r; exit !(r > 0.85 && r < 1.15) }' p.csv \
  && pass "psd: estimate/target power 0.2..2 rad/m" || bad "psd: estimate/target power"

# every shipped spec runs; the rail sets write four files
for s in fryba_crosslevel fryba_alignment fryba_gauge maglev_a_omega2 shanghai table; do
  "$MG" irregularity "$SRC/models/track/$s.yaml" --length 500 --seed 3 --out "$s.csv" \
    && pass "shipped spec $s" || bad "shipped spec $s"
done
"$MG" irregularity "$SRC/models/track/rails_fryba.yaml" --length 500 --out r.csv --plot r.svg \
  && pass "rail set runs" || bad "rail set runs"
for l in lev_left lev_right gui_left gui_right; do
  [ -s "r_$l.csv" ] && pass "rail set level $l" || bad "rail set level $l"
done
"$MG" irregularity "$SRC/models/track/rails_levels.yaml" --length 200 --out u.csv
diff <(cut -d, -f2 u_lev_left.csv | tail -n +2) <(cut -d, -f2 u_lev_right.csv | tail -n +2) >/dev/null \
  && pass "coherent: right level = left level" || bad "coherent: right level = left level"

# bad input: exit 3 with file:line:column
"$MG" irregularity "$SRC/tests/data/bad_track/lambda_order.yaml" --out x.csv 2>err.txt
rc=$?
[ $rc -eq 3 ] && grep -q 'lambda_order.yaml:2:1: lambda_min:' err.txt && pass "bad spec: exit 3, $(cat err.txt)" \
  || bad "bad spec: exit $rc, $(cat err.txt)"
"$MG" psd "$SRC/tests/data/bad_track/nonnumeric.csv" --out x.csv 2>err.txt
rc=$?
[ $rc -eq 3 ] && grep -q 'nonnumeric.csv:4:' err.txt && pass "bad csv: exit 3, $(cat err.txt)" \
  || bad "bad csv: exit $rc, $(cat err.txt)"
"$MG" irregularity "$SRC/models/track/fryba_vertical.yaml" --length -5 --out x.csv 2>/dev/null
[ $? -eq 2 ] && pass "bad option: exit 2" || bad "bad option: exit 2"
"$MG" psd --help | grep -q 'one-sided in Omega' && pass "psd --help" || bad "psd --help"
exit $fail
