#!/usr/bin/env bash
# A sweep's rows are single runs of the same points (issue #16): over
# tests/data/sweep/heave_pitch_settle.yaml (start in the static equilibrium,
# settle_time unrecorded before t = 0, a comfort point), 2 speeds x 3 seeds on
# 2 worker processes, then every point again as `maglev run --set`:
#   - run_k/timeseries.csv of the sweep = the single run's, byte for byte;
#   - the row's channel metrics = recomputed from the single run's
#     timeseries.csv (min, max, absmax, rms, mean in sample order), to the
#     last digit;
#   - the row's comfort metrics (POINT:INDEX) = the single run's
#     summary.json "comfort" values (printed to 10 digits: rel. 1e-9), and the
#     sweep run's summary.json comfort block = the single run's, key by key;
#   - the channel min/max/rms of the single run's summary.json (the
#     recorder's own statistics, a second implementation) = the row's metrics
#     to the 10 printed digits.
# With MPI (built with it and mpirun there) the same sweep on 2 ranks gives
# the same sweep.csv bytes.
set -u
bin="$1"; src="$2"; work="$3"
py="${MAGLEV_PYTHON:-python3}"
rm -rf "$work"; mkdir -p "$work"
fail=0
model="$src/tests/data/sweep/heave_pitch_settle.yaml"
pass() { echo "PASS $*"; }
failm() { echo "FAIL $*"; fail=1; }
args=(sweep "$model" --vary v_kmh=170,290 --seeds 3 --seed-base 2 --duration 0.8
      --metric car.az:rms --metric car.z:min --metric car.pitch:absmax --metric mag1.gap:min
      --metric mag2.gap:mean --metric car.vz:max
      --metric floor:aw_z --metric floor:wz_z --metric floor:vdv_z --metric floor:peak_z --metric floor:rms_x)
"$bin" "${args[@]}" --jobs 2 --out "$work/sw" > "$work/sw.log" 2>&1
rc=$?
[ $rc -eq 0 ] && pass "sweep: exit 0" || { failm "sweep: exit $rc"; cat "$work/sw.log"; }
for k in 0 1 2 3 4 5; do
  v=$((k < 3 ? 170 : 290)); s=$((2 + k % 3))
  "$bin" run "$model" --set v_kmh=$v --set seed=$s --duration 0.8 --out "$work/single_$k" > /dev/null 2>&1 ||
    failm "maglev run --set v_kmh=$v --set seed=$s: exit $?"
  cmp -s "$work/single_$k/timeseries.csv" "$work/sw/run_$k/timeseries.csv" &&
    pass "run $k = maglev run --set v_kmh=$v --set seed=$s: timeseries.csv byte for byte" ||
    failm "run $k: timeseries.csv differs from the single run"
done

"$py" - "$work" <<'PY' || fail=1
import csv, json, math, os, sys
w = sys.argv[1]
bad = 0
def ok(cond, what):
    global bad
    bad |= not cond
    print(("PASS " if cond else "FAIL ") + what)
rows = list(csv.DictReader(open(os.path.join(w, "sw", "sweep.csv"))))
ok(len(rows) == 6 and all(r["status"] == "ok" for r in rows), "6 rows, all ok")
def rms(x):
    s = 0.0
    for v in x: s += v * v
    return math.sqrt(s / len(x))
def mean(x):
    s = 0.0
    for v in x: s += v
    return s / len(x)
red = {"min": min, "max": max, "absmax": lambda x: max(abs(v) for v in x), "rms": rms, "mean": mean}
chan = ("car.az:rms", "car.z:min", "car.pitch:absmax", "mag1.gap:min", "mag2.gap:mean", "car.vz:max")
comf = ("floor:aw_z", "floor:wz_z", "floor:vdv_z", "floor:peak_z", "floor:rms_x")
for k, r in enumerate(rows):
    d = os.path.join(w, f"single_{k}")
    lines = open(os.path.join(d, "timeseries.csv")).read().splitlines()
    col = {h.split("[")[0]: i for i, h in enumerate(lines[0].split(","))}
    data = [list(map(float, l.split(","))) for l in lines[1:]]
    ok(data[0][0] == 0.0 and len(data) == 401, f"run {k}: the record starts at t = 0 after the settle phase, 401 samples ({len(data)})")
    summ = json.load(open(os.path.join(d, "summary.json")))
    for m in chan:
        c, st = m.split(":")
        ref = red[st]([x[col[c]] for x in data])
        ok(float(r[m]) == ref, f"run {k} {m} = from the single run's timeseries.csv, to the last digit: {float(r[m])!r} {ref!r}")
        if st in ("min", "max", "rms"):
            s = summ["channels"][c][st]
            e = abs(float(r[m]) - s) / abs(s)
            ok(e <= 1e-9, f"run {k} {m}: value {float(r[m]):.12g} summary.json {s:.10g} rel.err {e:.2g} tol 1e-9")
    ref = summ["comfort"]["points"]["floor"]
    for m in comf:
        s = ref[m.split(":")[1]]
        e = abs(float(r[m]) - s) / abs(s)
        ok(s != 0 and e <= 1e-9, f"run {k} {m}: value {float(r[m]):.12g} single run's summary.json {s:.10g} rel.err {e:.2g} tol 1e-9")
    mine = json.load(open(os.path.join(w, "sw", f"run_{k}", "summary.json")))["comfort"]
    ok(mine == summ["comfort"], f"run {k}: the sweep run's summary.json comfort block = the single run's ({len(ref)} keys)")
wz = [float(r["floor:wz_z"]) for r in rows]
ok(max(wz[3:]) > min(wz[:3]) and len(set(wz)) == 6, f"the comfort metric differs over the points: {', '.join('%.4f' % x for x in wz)}")
sys.exit(bad)
PY

# 2 MPI ranks: the same table
if "$bin" sweep --help | grep -q "built with MPI"; then
  mpiexec="${MAGLEV_MPIEXEC:-$(command -v mpirun || true)}"
  if [ -n "$mpiexec" ]; then
    export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
    timeout 120 "$mpiexec" --oversubscribe --allow-run-as-root --bind-to none -n 2 \
      "$bin" "${args[@]}" --out "$work/mpi" > "$work/mpi.log" 2>&1
    rc=$?
    [ $rc -eq 0 ] && cmp -s "$work/sw/sweep.csv" "$work/mpi/sweep.csv" &&
      pass "2 MPI ranks: sweep.csv = 2 local workers, byte for byte" || failm "2 MPI ranks: exit $rc or sweep.csv differs"
  fi
else
  echo "SKIP the 2-rank part: this maglev was built without MPI"
fi
exit $fail
