#!/usr/bin/env bash
# Magnet models through the whole program (maglev run): a mass on a 2-point
# linear_ems unit with the proposed seed-000 gains and a mass on an sc_hybrid
# module return to the nominal gap from a 0.5 mm offset; the undamped lateral
# oscillation of a mass on a U-shaped magnet has the analytic small-shift
# frequency sqrt(k/m)/(2 pi), k = F lambda / S0 (Model A: F = F0/(1+lambda),
# Model B: F = F0), seed 004 §29.6.3; a staggered magnet (lateral_shift,
# §29.8.3) oscillates about the shifted position.
set -u
bin="$1"; src="$2"; work="$3"
mkdir -p "$work"
data="$src/tests/data/magnets"
fail=0
run() { # name model-file extra-args...
  local name="$1" file="$2"; shift 2
  if "$bin" run "$data/$file" --out "$work/$name" "$@" > "$work/$name.log" 2>&1; then
    echo "PASS $name: run ok"
  else
    echo "FAIL $name: run failed: $(cat "$work/$name.log")"; fail=1
  fi
}
run ems linear_ems_1dof.yaml
run sc sc_hybrid_1dof.yaml
run ua u_shaped_lateral.yaml
run us u_shaped_lateral.yaml --set y0=0 --set ls=0.001
# Model B: the same file with the model replaced; a 10 um shift because
# Model B is nonlinear at first order in |y| (1 + pi |y|/(4S))
sed 's/model: u_shaped_a/model: u_shaped_b/' "$data/u_shaped_lateral.yaml" > "$work/u_shaped_b.yaml"
if "$bin" run "$work/u_shaped_b.yaml" --out "$work/ub" --set lam=0.37 --set y0=1e-5 > "$work/ub.log" 2>&1; then
  echo "PASS ub (Model B): run ok"
else
  echo "FAIL ub (Model B): $(cat "$work/ub.log")"; fail=1
fi
python3 - "$work" <<'PY' || fail=1
import csv, math, sys
w = sys.argv[1]
bad = 0
def load(name):
    r = list(csv.reader(open(f"{w}/{name}/timeseries.csv")))
    return r[0], [[float(x) for x in row] for row in r[1:]]
def col(h, rows, prefix):
    i = [k for k, n in enumerate(h) if n.startswith(prefix + "[")][0]
    return [row[i] for row in rows]
def check(what, ok, detail):
    global bad
    print(("PASS " if ok else "FAIL ") + what + ": " + detail)
    bad |= not ok
for name, gapch, s0 in (("ems", "ems.1.gap", 0.010), ("sc", "sc.gap", 0.0253)):
    h, rows = load(name)
    g = col(h, rows, gapch)
    check(f"{name}: gap returns to S0 from 0.5 mm offset", abs(g[-1] - s0) < 1e-6,
          f"final gap {g[-1]:.9g} m, S0 {s0} m, tol 1e-6")
    check(f"{name}: gap stays within 1 mm of S0", max(abs(x - s0) for x in g) < 1e-3,
          f"max |dS| {max(abs(x - s0) for x in g):.3g} m")
for name, lam, model in (("ua", 0.3, "A"), ("ub", 0.37, "B")):
    h, rows = load(name)
    t = [row[0] for row in rows]; y = col(h, rows, "mass.y")
    cr = [t[k-1] + (t[k] - t[k-1]) * y[k-1] / (y[k-1] - y[k])
          for k in range(1, len(y)) if (y[k-1] > 0) != (y[k] > 0)]
    f = (len(cr) - 1) / (2 * (cr[-1] - cr[0]))
    m, f0, s0 = 975.0, 975.0 * 9.81, 0.008
    k = f0 * lam / s0 / ((1 + lam) if model == "A" else 1)
    fa = math.sqrt(k / m) / (2 * math.pi)
    check(f"Model {model}: lateral frequency vs analytic", abs(f / fa - 1) < 1e-3,
          f"value {f:.6g} Hz reference {fa:.6g} Hz rel.err {abs(f/fa-1):.2g} tol 1e-3")
h, rows = load("us")
y = col(h, rows, "mass.y")
mid = (max(y) + min(y)) / 2
check("staggered lateral_shift 1 mm: oscillation centred at y = -1 mm", abs(mid + 1e-3) < 1e-5,
      f"centre {mid:.6g} m, reference -0.001 m, tol 1e-5")
sys.exit(1 if bad else 0)
PY
exit $fail
