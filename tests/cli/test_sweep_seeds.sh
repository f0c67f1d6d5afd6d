#!/usr/bin/env bash
# `maglev sweep` grids and Monte Carlo over irregularity seeds on
# tests/data/sweep/heave_pitch.yaml (a heave-pitch car over Fryba's
# vertical irregularity, seed a parameter, `fail_at` the seed whose run fails):
#   - --vary x --zip: the zipped parameter steps with its --vary, the product
#     with the next --vary, --seeds last and fastest (base = the model's seed,
#     --seed-base, --set seed=);
#   - a run of the sweep = `maglev run --set` of its point: timeseries.csv byte
#     for byte, and its metrics recomputed from that file (min, max, absmax,
#     rms, mean in sample order) equal to the last digit;
#   - a failing point (fail_at) is recorded with its status and message and
#     the sweep goes on (exit 4, every other row ok);
#   - the statistics per point against a second implementation (Python's
#     statistics module, numpy's percentile (linear, Hyndman-Fan 7), the
#     tabulated t quantiles, the Wilson formula with NormalDist's quantile);
#   - --metric-from T: the metrics over the samples at t >= T only;
#   - --jobs 1 and --jobs 2 give the same bytes; sweep.h5 holds the tables;
#   - usage and input errors.
set -u
bin="$1"; src="$2"; work="$3"
py="${MAGLEV_PYTHON:-python3}"
rm -rf "$work"; mkdir -p "$work"
fail=0
hp="$src/tests/data/sweep/heave_pitch.yaml"
pass() { echo "PASS $*"; }
failm() { echo "FAIL $*"; fail=1; }

# grid: 2 x (v_kmh zipped with Uv) x 2 a x 6 seeds = 24 runs, seed 3 fails
args=(sweep "$hp" --vary v_kmh=150,250 --zip Uv=1580,1630 --vary a=1.2,1.3 --seeds 6 --set fail_at=3
      --duration 0.8 --metric car.az:rms --metric car.z:min --metric car.z:max --metric car.pitch:absmax
      --metric mag1.gap:mean --metric mag1.gap:min --limit "mag1.gap:min<0.0088" --limit "car.az:rms>1.2"
      --percentiles 10,50,90 --confidence 0.9)
sed 's/^    Uv: 1600$/    Uv: Uv/; s/^  fail_at: 0 .*/&\n  Uv: 1600/' "$hp" > "$work/hp.yaml"
args[1]="$work/hp.yaml"
"$bin" "${args[@]}" --jobs 2 --format csv,hdf5 --out "$work/g2" > "$work/g2.log" 2>&1
rc=$?
[ $rc -eq 4 ] && pass "grid with a failing point: exit 4, the sweep went on" || { failm "grid exit $rc (expected 4)"; cat "$work/g2.log"; }
"$bin" "${args[@]}" --jobs 1 --out "$work/g1" > "$work/g1.log" 2>&1
cmp -s "$work/g1/sweep.csv" "$work/g2/sweep.csv" && cmp -s "$work/g1/sweep_stats.csv" "$work/g2/sweep_stats.csv" &&
  cmp -s "$work/g1/sweep_exceed.csv" "$work/g2/sweep_exceed.csv" &&
  pass "--jobs 1 and --jobs 2: sweep.csv, sweep_stats.csv, sweep_exceed.csv byte for byte" ||
  failm "--jobs 1 and --jobs 2 differ"

# run 17 as a single run: v_kmh = 250, Uv = 1630, a = 1.2, seed 6
"$bin" run "$work/hp.yaml" --set fail_at=3 --set v_kmh=250 --set Uv=1630 --set a=1.2 --set seed=6 \
  --duration 0.8 --out "$work/single" > /dev/null 2>&1 || failm "maglev run of point 17: exit $?"
cmp -s "$work/single/timeseries.csv" "$work/g2/run_17/timeseries.csv" &&
  pass "run 17 = maglev run --set v_kmh=250 --set Uv=1630 --set a=1.2 --set seed=6: timeseries.csv byte for byte" ||
  failm "run 17 differs from the single run"

# the same point with --metric-from 0.4: the metrics over the samples at t >= 0.4 s
"$bin" sweep "$work/hp.yaml" --set fail_at=3 --vary v_kmh=250 --zip Uv=1630 --vary a=1.2 --seeds 1 --seed-base 6 \
  --duration 0.8 --metric car.az:rms --metric car.z:min --metric-from 0.4 --out "$work/from" > /dev/null 2>&1 ||
  failm "sweep --metric-from: exit $?"

"$py" - "$work" <<'PY' || fail=1
import csv, math, os, statistics, sys
w = sys.argv[1]
bad = 0
def ok(cond, what):
    global bad
    bad |= not cond
    print(("PASS " if cond else "FAIL ") + what)
def rel(what, v, ref, tol):
    e = abs(v - ref) / max(abs(ref), 1e-300)
    ok(math.isfinite(v) and e <= tol, f"{what}: value {v:.12g} reference {ref:.12g} rel.err {e:.3g} tol {tol:g}")
rows = list(csv.DictReader(open(os.path.join(w, "g2", "sweep.csv"))))
hdr = open(os.path.join(w, "g2", "sweep.csv")).readline().strip()
ok(hdr == "run,v_kmh,Uv,a,seed,status,car.az:rms,car.z:min,car.z:max,car.pitch:absmax,mag1.gap:mean,mag1.gap:min,message",
   "header: " + hdr)
ok(len(rows) == 24 and [int(r["run"]) for r in rows] == list(range(24)), "24 rows in run order")
# the grid: v_kmh and Uv together (zip), then a, then seed fastest (base 1 = the model's seed)
exp = [(v, u, a, s) for v, u in ((150, 1580), (250, 1630)) for a in (1.2, 1.3) for s in range(1, 7)]
got = [(float(r["v_kmh"]), float(r["Uv"]), float(r["a"]), float(r["seed"])) for r in rows]
ok(got == [tuple(map(float, e)) for e in exp], "zip: v_kmh with Uv; product with a; seeds 1..6 fastest")
st = [r["status"] for r in rows]
failing = [int(r["run"]) for r in rows if r["status"] != "ok"]
ok(failing == [2, 8, 14, 20], f"the seed-3 runs fail and only they: {failing}")
ok(all(rows[k]["message"].startswith("t = ") for k in failing) and all(rows[k]["message"] == "" for k in range(24) if k not in failing),
   "failing rows carry the message (t = ...), the others none: " + rows[2]["message"][:60])
# run 17 recomputed from the single run's timeseries.csv
hdr = open(os.path.join(w, "single", "timeseries.csv")).readline().strip().split(",")
col = {h.split("[")[0]: i for i, h in enumerate(hdr)}
data = [list(map(float, l.split(","))) for l in open(os.path.join(w, "single", "timeseries.csv")).readlines()[1:]]
def series(c): return [d[col[c]] for d in data]
def rms(x):
    s = 0.0
    for v in x: s += v * v
    return math.sqrt(s / len(x))
def mean(x):
    s = 0.0
    for v in x: s += v
    return s / len(x)
r = rows[17]
for name, ref in (("car.az:rms", rms(series("car.az"))), ("car.z:min", min(series("car.z"))),
                  ("car.z:max", max(series("car.z"))), ("car.pitch:absmax", max(abs(v) for v in series("car.pitch"))),
                  ("mag1.gap:mean", mean(series("mag1.gap"))), ("mag1.gap:min", min(series("mag1.gap")))):
    ok(float(r[name]) == ref, f"run 17 {name} = from the single run's timeseries.csv, to the last digit: {float(r[name])!r} {ref!r}")
late = [d for d in data if d[0] >= 0.4]
f = list(csv.DictReader(open(os.path.join(w, "from", "sweep.csv"))))[0]
ref = rms([d[col["car.az"]] for d in late])
ok(float(f["car.az:rms"]) == ref and float(f["car.z:min"]) == min(d[col["car.z"]] for d in late) and ref != float(r["car.az:rms"]),
   f"--metric-from 0.4: car.az:rms and car.z:min over the {len(late)} samples at t >= 0.4 s, to the last digit")
# statistics: a second implementation
T = {3: 2.353363, 4: 2.131847, 5: 2.015048}  # t(0.95, n-1), tabulated (90 % two-sided)
z = statistics.NormalDist().inv_cdf(0.95)
def pct(x, p):  # Hyndman-Fan 7 (numpy's default 'linear')
    x = sorted(x); h = (len(x) - 1) * p / 100; i = int(math.floor(h))
    return x[i] + (x[min(i + 1, len(x) - 1)] - x[i]) * (h - i)
stats = list(csv.DictReader(open(os.path.join(w, "g2", "sweep_stats.csv"))))
ok(len(stats) == 4 * 6, f"sweep_stats.csv: 4 points x 6 metrics = {len(stats)} rows")
for s in stats:
    p = int(s["point"]); runs = [rows[p * 6 + i] for i in range(6)]
    x = [float(q[s["metric"]]) for q in runs if q["status"] == "ok"]
    n = len(x)
    ok(int(float(s["n"])) == n == 5 and int(float(s["n_failed"])) == 1 and float(s["v_kmh"]) == float(runs[0]["v_kmh"])
       and float(s["a"]) == float(runs[0]["a"]), f"point {p} {s['metric']}: n 5, n_failed 1, the point's values")
    rel(f"point {p} {s['metric']}: mean", float(s["mean"]), statistics.fmean(x), 1e-13)
    sd = statistics.stdev(x)
    rel(f"point {p} {s['metric']}: std", float(s["std"]), sd, 1e-11)
    rel(f"point {p} {s['metric']}: 90 % t interval half width", float(s["mean_hi"]) - float(s["mean"]), T[n - 1] * sd / math.sqrt(n), 2e-6)
    for q in (10, 50, 90):
        rel(f"point {p} {s['metric']}: p{q}", float(s[f"p{q}"]), pct(x, q), 1e-13)
ex = list(csv.DictReader(open(os.path.join(w, "g2", "sweep_exceed.csv"))))
ok(len(ex) == 8, f"sweep_exceed.csv: 4 points x 2 limits = {len(ex)} rows")
for e in ex:
    p = int(e["point"]); runs = [rows[p * 6 + i] for i in range(6) if rows[p * 6 + i]["status"] == "ok"]
    m, op, lim = (e["limit"].partition("<") if "<" in e["limit"] else e["limit"].partition(">"))
    k = sum((float(q[m]) < float(lim)) if op == "<" else (float(q[m]) > float(lim)) for q in runs)
    n = len(runs); ph = k / n
    c = (ph + z * z / (2 * n)) / (1 + z * z / n); h = z * math.sqrt(ph * (1 - ph) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    ok(int(float(e["k"])) == k and int(float(e["n"])) == n, f"point {p} {e['limit']}: k {k} of n {n}")
    lo = 0.0 if k == 0 else c - h; hi = 1.0 if k == n else c + h
    ok(abs(float(e["p_lo"]) - lo) <= 1e-12 and abs(float(e["p_hi"]) - hi) <= 1e-12,
       f"point {p} {e['limit']}: Wilson 90 % [{float(e['p_lo']):.6f}, {float(e['p_hi']):.6f}] = [{lo:.6f}, {hi:.6f}] (1e-12)")
ks = sorted(int(float(e["k"])) for e in ex)
ok(ks[0] < ks[-1], f"the limits give different counts over the points: {ks}")
# sweep.h5
try:
    import h5py
except ImportError:
    h5py = None
if h5py and os.path.exists(os.path.join(w, "g2", "sweep.h5")):
    f = h5py.File(os.path.join(w, "g2", "sweep.h5"), "r")
    ok(list(f["sweep"].keys())[:5] == ["run", "v_kmh", "Uv", "a", "seed"], "sweep.h5 /sweep columns in order")
    ok([v for v in f["sweep"]["car.az:rms"][:]] == [float(r["car.az:rms"]) for r in rows], "sweep.h5 /sweep/car.az:rms = sweep.csv")
    ok([x.decode() for x in f["sweep"]["status"][:]] == st, "sweep.h5 /sweep/status = sweep.csv")
    ok(list(f["stats"]["mean"][:]) == [float(s["mean"]) for s in stats], "sweep.h5 /stats/mean = sweep_stats.csv")
    ok(list(f["exceed"]["p_hi"][:]) == [float(e["p_hi"]) for e in ex], "sweep.h5 /exceed/p_hi = sweep_exceed.csv")
else:
    print("SKIP sweep.h5 checks (no h5py or a build without HDF5)")
sys.exit(bad)
PY

# seeds: base from --seed-base and from --set seed=
"$bin" sweep "$hp" --seeds 3 --seed-base 40 --duration 0.1 --jobs 2 --out "$work/b1" > /dev/null 2>&1
"$bin" sweep "$hp" --seeds 3 --set seed=40 --duration 0.1 --jobs 2 --out "$work/b2" > /dev/null 2>&1
got1=$(cut -d, -f2 "$work/b1/sweep.csv" | tr '\n' ' '); got2=$(cut -d, -f2 "$work/b2/sweep.csv" | tr '\n' ' ')
[ "$got1" = "seed 40 41 42 " ] && [ "$got2" = "$got1" ] && pass "--seed-base 40 and --set seed=40: seeds 40 41 42" ||
  failm "seed bases: '$got1' / '$got2'"

# errors
expect() {
  local want=$1 what=$2; shift 2
  "$bin" sweep "$@" > "$work/e.out" 2> "$work/e.err"
  local rc=$?
  if [ $rc -eq "$want" ] && [ -s "$work/e.err" ]; then pass "$what: exit $rc: $(head -1 "$work/e.err")"
  else failm "$what: exit $rc (expected $want): $(cat "$work/e.err")"; fi
}
sm="$src/models/basic/spring_mass.yaml"
expect 2 "--zip without --vary" "$hp" --zip a=1,2 --out "$work/e1"
expect 2 "--zip of another length" "$hp" --vary v_kmh=1,2,3 --zip a=1,2 --out "$work/e2"
expect 2 "--seeds 0" "$hp" --seeds 0 --out "$work/e3"
expect 3 "--seeds without a seed parameter" "$sm" --seeds 4 --out "$work/e4"
expect 2 "--limit without --seeds" "$hp" --vary a=1,2 --limit "car.az:rms>1" --out "$work/e5"
expect 2 "--limit without an operator" "$hp" --seeds 2 --limit "car.az:rms=1" --out "$work/e6"
expect 2 "--limit of a bad stat" "$hp" --seeds 2 --limit "car.az:median<1" --out "$work/e7"
expect 3 "--limit of an unknown channel" "$hp" --seeds 2 --limit "car.azz:rms<1" --out "$work/e8"
expect 2 "--percentiles 120" "$hp" --seeds 2 --percentiles 5,120 --out "$work/e9"
expect 2 "--confidence 1" "$hp" --seeds 2 --confidence 1 --out "$work/e10"
expect 2 "--metric twice" "$hp" --seeds 2 --metric car.z:min --metric car.z:min --out "$work/e11"
expect 2 "--resume of nothing" "$hp" --seeds 2 --resume --out "$work/e12"
expect 2 "--seeds and --vary of the seed" "$hp" --vary seed=1,2 --seeds 2 --out "$work/e13"
exit $fail
