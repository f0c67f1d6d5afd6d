#!/usr/bin/env bash
# Checkpoint and restart (docs/reliability.md): `run --checkpoint-every T`
# keeps the latest checkpoint in DIR/checkpoint; `run --restart
# DIR/checkpoint` continues from it, and its rows (after the checkpoint's
# time) equal the first run's rows, byte for byte. On the bogie (CVODE BDF),
# a partitioned seed-000 case (CME one car on the three-span bridge, Newmark
# + CVODE vehicles), a ring of recycled spans (partitioned, precise
# integration) and a modal structure under moving loads (adaptive ERK); a
# run killed mid-way restarts from its last checkpoint to the same rows; a
# checkpoint of another model, other parameters or another rate, and a
# damaged one, are refused.
set -u
bin="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail=0
pass() { echo "PASS $*"; }
bad() { echo "FAIL $*"; fail=1; }

# rows of B (after the checkpoint) = the rows of A from the same time on
same_rows() {
  python3 - "$1" "$2" <<'PY'
import sys
a = open(sys.argv[1] + "/timeseries.csv").read().split("\n")
b = open(sys.argv[2] + "/timeseries.csv").read().split("\n")
t0 = b[1].split(",")[0]
i = next((k for k, l in enumerate(a) if l.split(",")[0] == t0), None)
ok = i is not None and a[0] == b[0] and a[i:] == b[1:]
print(f"{len(b) - 2} rows from t = {t0} s of {len(a) - 2}: " + ("identical" if ok else "DIFFERENT"))
sys.exit(0 if ok and len(b) > 3 else 1)
PY
}

case_ckpt() { # name model duration every [--set ...]
  name=$1 model=$2 dur=$3 every=$4; shift 4
  a="$work/$name.a" b="$work/$name.b"
  "$bin" run "$src/models/$model" --duration "$dur" --checkpoint-every "$every" "$@" --out "$a" \
    > "$work/$name.a.log" 2>&1 || { bad "$name: first run failed: $(cat "$work/$name.a.log")"; return; }
  [ -s "$a/checkpoint" ] || { bad "$name: no checkpoint in $a"; return; }
  tc=$(grep -o '"checkpoint": {[^}]*}' "$a/summary.json" | grep -o '"t": [0-9.e+-]*')
  "$bin" run "$src/models/$model" --duration "$dur" "$@" --restart "$a/checkpoint" --out "$b" \
    > "$work/$name.b.log" 2>&1 || { bad "$name: restart failed: $(cat "$work/$name.b.log")"; return; }
  r=$(same_rows "$a" "$b") && pass "$name: checkpoint at $tc s: $r" || bad "$name: $r"
}
case_ckpt bogie um/bogie_6dof.yaml 1 0.6
case_ckpt cme_partitioned cme/single_line_1car_smooth.yaml 0.15 0.09
case_ckpt ring validation/infinite_guideway.yaml 2 1.1 --set nspans=7
case_ckpt erk_modal validation/sprung_mass_biggs.yaml 0.3 0.17

# a run killed mid-way (SIGKILL) restarts from its latest checkpoint to the
# rows of the complete run
M="$src/models/validation/infinite_guideway.yaml"
"$bin" run "$M" --set nspans=150 --checkpoint-every 0.5 --out "$work/full" > /dev/null 2>&1
"$bin" run "$M" --set nspans=150 --checkpoint-every 0.5 --out "$work/killed" > /dev/null 2>&1 & p=$!
for _ in $(seq 1 400); do [ -s "$work/killed/checkpoint" ] && break; sleep 0.02; done
kill -KILL $p 2> /dev/null; wait $p 2> /dev/null
"$bin" run "$M" --set nspans=150 --restart "$work/killed/checkpoint" --out "$work/resumed" \
  > "$work/resumed.log" 2>&1 &&
  r=$(same_rows "$work/full" "$work/resumed") && pass "killed run restarted: $r" ||
  bad "killed run restarted: $(cat "$work/resumed.log") $r"

# refusals: exit 3 with the reason, the output directory not created
C="$work/bogie.a/checkpoint"
B="$src/models/um/bogie_6dof.yaml"
refuse() { # what expected-text args...
  what=$1 want=$2; shift 2
  out=$("$bin" run "$@" --out "$work/refused" 2>&1); rc=$?
  [ $rc -eq 3 ] && echo "$out" | grep -q "$want" && [ ! -e "$work/refused" ] &&
    pass "$what: exit 3 ($out)" || bad "$what: exit $rc: $out"
}
refuse "another model" "written by another model" "$src/models/um/magnet_1dof.yaml" --restart "$C"
refuse "another parameter value" "written by another model" "$B" --set Ul_v=250 --restart "$C"
refuse "another rate" "the same" "$B" --rate 1000 --restart "$C"
head -c 300 "$C" > "$work/trunc"
refuse "a truncated checkpoint" "truncated checkpoint" "$B" --restart "$work/trunc"
python3 -c "import sys; b = bytearray(open(sys.argv[1], 'rb').read()); b[len(b) // 2] ^= 1; open(sys.argv[2], 'wb').write(b)" "$C" "$work/flip"
refuse "one flipped bit" "checksum" "$B" --restart "$work/flip"
exit $fail
