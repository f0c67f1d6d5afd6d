#!/usr/bin/env bash
# Outputs that never lie (docs/reliability.md, "Outputs"): a full disk, a
# read-only directory, two runs into one directory, a run killed or
# interrupted mid-run. After each: the earlier outputs are intact or the new
# ones are complete and consistent (summary.json lists the files with their
# sizes and rows), and no temporary file is left (after SIGKILL, the next run
# removes them).
#
# The full disk is a 64 KiB tmpfs mounted in a private mount namespace
# (unshare -m, needs root) and, always, a file size limit (ulimit -f: the CLI
# ignores SIGXFSZ, so writes fail with EFBIG); the read-only directory is a
# tmpfs remounted read-only (root), or a 0555 directory (not root).
set -u
bin="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
S="$src/models/basic/spring_mass.yaml"
CME="$src/models/cme/single_line_1car_smooth.yaml"
fail=0
pass() { echo "PASS $*"; }
bad() { echo "FAIL $*"; fail=1; }

# the directory holds exactly a consistent pair: summary.json's rows = the
# CSV's data rows, its file sizes = the files', the last row at t_end (at or
# before it for a run that stopped between samples)
consistent() {
  python3 - "$1" <<'PY'
import json, os, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
rows = open(f"{d}/timeseries.csv").read().split("\n")
ok = rows[-1] == "" and len(rows) - 2 == s["rows"]
ok = ok and all(os.path.getsize(f"{d}/{n}") == v["bytes"] and v["rows"] == s["rows"]
                for n, v in s["files"].items())
last = float(rows[-2].split(",")[0])  # the last sample is at or before the time reached
ok = ok and last <= s["t_end"] * (1 + 1e-12) + 1e-12 and (s["status"] != "ok" or last == s["t_end"])
extra = sorted(set(os.listdir(d)) - {"summary.json", "timeseries.csv"})
print(f"{d}: {s['rows']} rows, status {s['status']}, t_end {s['t_end']}, other files {extra}")
sys.exit(0 if ok and not extra else 1)
PY
}
debris() { ls -A "$1" | grep -c '^\.maglev-' ; }

# ---- a full disk
d="$work/fsize"
"$bin" run "$S" --duration 0.01 --out "$d" > /dev/null 2>&1
md5=$(cat "$d/summary.json" "$d/timeseries.csv" | md5sum)
out=$( (ulimit -f 64; "$bin" run "$S" --out "$d") 2>&1); rc=$?
[ $rc -eq 5 ] && echo "$out" | grep -q "timeseries.csv: write failed: File too large" &&
  ! echo "$out" | grep -q "maglev run: ok" &&
  pass "file size limit: exit 5, the CSV's error reported, no 'ok' ($(echo "$out" | head -1))" ||
  bad "file size limit: exit $rc: $out"
[ "$(cat "$d/summary.json" "$d/timeseries.csv" | md5sum)" = "$md5" ] && [ "$(debris "$d")" = 0 ] &&
  consistent "$d" > /dev/null && pass "file size limit: earlier outputs intact, no temporaries" ||
  bad "file size limit: outputs changed or debris: $(ls -A "$d")"

if [ "$(id -u)" = 0 ] && unshare -m --propagation private true 2> /dev/null; then
  mnt="$work/mnt"; mkdir -p "$mnt"
  unshare -m --propagation private bash -s "$bin" "$S" "$mnt" > "$work/ns.log" 2>&1 <<'SH'
bin="$1"; S="$2"; mnt="$3"
mount -t tmpfs -o size=64k tmpfs "$mnt" || { echo "SKIP mount"; exit 0; }
"$bin" run "$S" --duration 0.01 --out "$mnt/x" > /dev/null 2>&1
md5=$(cat "$mnt/x/summary.json" "$mnt/x/timeseries.csv" | md5sum)
used0=$(df -k "$mnt" | awk 'NR==2 {print $3}')
out=$("$bin" run "$S" --out "$mnt/x" 2>&1); rc=$?
used1=$(df -k "$mnt" | awk 'NR==2 {print $3}')
n=$(ls -A "$mnt/x" | grep -c '^\.maglev-')
[ $rc -eq 5 ] && echo "$out" | grep -q "No space left on device" && echo "PASS tmpfs full: exit 5 ($(echo "$out" | head -1))" || echo "FAIL tmpfs full: exit $rc: $out"
[ "$(cat "$mnt/x/summary.json" "$mnt/x/timeseries.csv" | md5sum)" = "$md5" ] && [ "$n" = 0 ] && [ "$used1" = "$used0" ] &&
  echo "PASS tmpfs full: earlier outputs intact, no temporaries, the space freed ($used1 KiB used)" ||
  echo "FAIL tmpfs full: changed or debris ($n), $used0 -> $used1 KiB"
# a run into a fresh directory on the same disk still works (the disk is not left full)
"$bin" run "$S" --duration 0.01 --out "$mnt/y" > /dev/null 2>&1 && echo "PASS tmpfs: the next run succeeds" || echo "FAIL tmpfs: the next run fails"
# a read-only directory: the earlier pair stays, exit 5 with the reason
mount -o remount,ro "$mnt"
out=$("$bin" run "$S" --duration 0.02 --out "$mnt/x" 2>&1); rc=$?
[ $rc -eq 5 ] && echo "$out" | grep -q "Read-only file system" &&
  [ "$(cat "$mnt/x/summary.json" "$mnt/x/timeseries.csv" | md5sum)" = "$md5" ] &&
  echo "PASS read-only directory: exit 5, outputs intact ($out)" || echo "FAIL read-only: exit $rc: $out"
umount "$mnt"
SH
  cat "$work/ns.log"
  grep -q "^FAIL" "$work/ns.log" && fail=1
else
  echo "SKIP tmpfs full and read-only mount: not root or unshare not permitted"
  if [ "$(id -u)" != 0 ]; then
    d="$work/ro"; "$bin" run "$S" --duration 0.01 --out "$d" > /dev/null 2>&1; chmod 0555 "$d"
    out=$("$bin" run "$S" --out "$d" 2>&1); rc=$?
    [ $rc -eq 5 ] && pass "read-only directory (0555): exit 5 ($out)" || bad "0555: exit $rc: $out"
    chmod 0755 "$d"
  fi
fi

# ---- summary.json cannot be replaced (a directory of that name): nothing renamed
d="$work/sumdir"
"$bin" run "$S" --duration 0.01 --out "$d" > /dev/null 2>&1
rm "$d/summary.json"; mkdir "$d/summary.json"
md5=$(md5sum < "$d/timeseries.csv")
out=$("$bin" run "$S" --out "$d" 2>&1); rc=$?
[ $rc -eq 5 ] && [ "$(md5sum < "$d/timeseries.csv")" = "$md5" ] && [ "$(debris "$d")" = 0 ] &&
  pass "summary.json not writable: exit 5, the earlier CSV is not replaced ($(echo "$out" | head -1))" ||
  bad "summary not writable: exit $rc: $out"

# ---- two runs into one directory
d="$work/two"
"$bin" run "$S" --duration 0.01 --out "$d" > /dev/null 2>&1
md5=$(cat "$d/summary.json" "$d/timeseries.csv" | md5sum)
# deterministic: the directory is locked (flock(1) holds it while the run starts)
out=$(flock "$d" "$bin" run "$S" --out "$d" 2>&1); rc=$?
[ $rc -eq 5 ] && echo "$out" | grep -q "in use by another maglev run" &&
  [ "$(cat "$d/summary.json" "$d/timeseries.csv" | md5sum)" = "$md5" ] &&
  pass "a second run while one holds the directory: exit 5, nothing touched ($out)" ||
  bad "locked directory: exit $rc: $out"
# concurrent: whatever the timing, a run that exits 0 leaves a consistent pair
"$bin" run "$S" --duration 20 --rate 2000 --out "$d" > "$work/two1.log" 2>&1 & p1=$!
"$bin" run "$S" --duration 10 --rate 2000 --out "$d" > "$work/two2.log" 2>&1 & p2=$!
wait $p1; r1=$?; wait $p2; r2=$?
{ [ $r1 -eq 0 ] || [ $r2 -eq 0 ]; } && { [ $r1 -eq 0 ] || [ $r1 -eq 5 ]; } && { [ $r2 -eq 0 ] || [ $r2 -eq 5 ]; } &&
  consistent "$d" && pass "two runs at once: exits $r1, $r2; the directory holds one consistent pair" ||
  bad "two runs at once: exits $r1 $r2: $(cat "$work/two1.log" "$work/two2.log")"

# ---- a run killed mid-run: earlier outputs intact; the next run cleans up
wait_tmp() { # until the run has written rows into its temporary CSV
  for _ in $(seq 1 400); do
    f=$(ls -A "$1" 2> /dev/null | grep '^\.maglev-timeseries\.csv' | head -1)
    [ -n "$f" ] && [ "$(wc -l < "$1/$f")" -gt 20 ] && return 0
    sleep 0.05
  done
  return 1
}
d="$work/kill"
"$bin" run "$S" --duration 0.01 --out "$d" > /dev/null 2>&1
md5=$(cat "$d/summary.json" "$d/timeseries.csv" | md5sum)
"$bin" run "$CME" --duration 600 --out "$d" > /dev/null 2>&1 & p=$!
wait_tmp "$d"; kill -KILL $p; wait $p; rc=$?
[ $rc -eq 137 ] && [ "$(cat "$d/summary.json" "$d/timeseries.csv" | md5sum)" = "$md5" ] &&
  pass "SIGKILL mid-run: the earlier pair intact ($(debris "$d") temporaries left by the killed run)" ||
  bad "SIGKILL: rc $rc, outputs changed"
"$bin" run "$S" --duration 0.02 --out "$d" > /dev/null 2>&1 && [ "$(debris "$d")" = 0 ] &&
  consistent "$d" > /dev/null && pass "the next run into it removes the temporaries, consistent pair" ||
  bad "after SIGKILL: debris $(ls -A "$d")"

# ---- SIGINT / SIGTERM: status interrupted, the rows so far kept complete
for sig in INT TERM; do
  d="$work/sig$sig"
  "$bin" run "$CME" --duration 600 --out "$d" > "$work/sig$sig.log" 2>&1 & p=$!
  wait_tmp "$d"; kill -$sig $p; wait $p; rc=$?
  want=$([ $sig = INT ] && echo 130 || echo 143)
  [ $rc -eq $want ] && grep -q '"status": "interrupted"' "$d/summary.json" &&
    grep -q '"message": "t = [0-9.]* s: interrupted by a signal"' "$d/summary.json" &&
    consistent "$d" && pass "SIG$sig: exit $rc, status interrupted, the rows so far complete" ||
    bad "SIG$sig: rc $rc: $(cat "$work/sig$sig.log")"
done
exit $fail
