#!/usr/bin/env bash
# maglev modes: the structure modes against closed forms:
#  three equal continuous FE spans (tests/data/models/three_span_fe.yaml):
#  vertical frequency parameters 3.1416, 3.5564, 4.2975 (Blevins table 8-4),
#  Rayleigh damping 0.023 at the first two vertical modes, modal mass of the
#  first mode m 3L/2 (each span a half sine);
#  one simply supported modal span (tests/data/models/one_span_modal.yaml):
#  w_n = (n pi/L)^2 sqrt(EI/m), modal mass m L/2, participation 4/(n pi),
#  effective mass 8/(n pi)^2 (odd n), 0 (even n), damping zeta;
#  --json lowest first, --csv shapes (the first mode's shape sin(pi s/L)),
#  --plot written, errors (rigid guideway, unknown line).
set -u
bin="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail=0
py="${MAGLEV_PYTHON:-python3}"
pass() { echo "PASS $*"; }
failm() { echo "FAIL $*"; fail=1; }
d="$src/tests/data/models"
"$bin" modes "$d/three_span_fe.yaml" --json --count 10 > "$work/fe.json" || failm "modes fe exit $?"
"$bin" modes "$d/one_span_modal.yaml" --json --csv "$work/span.csv" --plot "$work/span.png" > "$work/span.json" ||
  failm "modes span exit $?"
[ -s "$work/span.png" ] && pass "--plot written" || failm "--plot missing"
"$py" - "$work" <<'PY' || fail=1
import json, math, sys
w = sys.argv[1]
bad = 0
def check(what, v, ref, tol):
    global bad
    err = abs(v - ref) / (abs(ref) if ref else 1)
    ok = err <= tol
    print(("PASS" if ok else "FAIL") + f" {what}: value {v:.10g} reference {ref:.10g} rel.err {err:.3g} tol {tol:.3g}")
    bad |= not ok
fe = json.load(open(f"{w}/fe.json"))
L, E, Iy, m = 32.6, 3.45e10, 7.85, 38150.0
f = [x["freq_hz"] for x in fe["modes"]]
print(("PASS" if f == sorted(f) else "FAIL") + " --json lists the modes lowest first")
bad |= f != sorted(f)
vert = [x for x in fe["modes"] if x["kind"] == "vertical"]
for k, lam_ref in enumerate((3.1416, 3.5564, 4.2975)):
    wk = 2 * math.pi * vert[k]["freq_hz"]
    check(f"3-span vertical lambda_{k + 1}", L * (wk * wk * m / (E * Iy)) ** 0.25, lam_ref, 2e-3)
check("3-span Rayleigh damping at vertical mode 1", vert[0]["damping"], 0.023, 1e-9)
check("3-span Rayleigh damping at vertical mode 2", vert[1]["damping"], 0.023, 1e-9)
check("3-span modal mass of mode 1 = m 3L/2", vert[0]["modal_mass_kg"], m * 3 * L / 2, 2e-3)
sp = json.load(open(f"{w}/span.json"))
Ls, EI, ms = 27.35, 3.1e10 * 2.385, 2417.5
for n, md in enumerate(sp["modes"], start=1):
    check(f"span mode {n}: omega = (n pi/L)^2 sqrt(EI/m)", md["omega"], (n * math.pi / Ls) ** 2 * math.sqrt(EI / ms), 1e-9)
    check(f"span mode {n}: modal mass m L/2", md["modal_mass_kg"], ms * Ls / 2, 1e-9)
    check(f"span mode {n}: damping", md["damping"], 0.0185, 1e-9)
    if n % 2:
        check(f"span mode {n}: participation 4/(n pi)", md["participation"], 4 / (n * math.pi), 2e-4)
        check(f"span mode {n}: effective mass 8/(n pi)^2", md["effective_mass_fraction"], 8 / (n * math.pi) ** 2, 4e-4)
    else:
        ok = abs(md["participation"]) < 1e-9
        print(("PASS" if ok else "FAIL") + f" span mode {n}: participation 0 (even mode): value {md['participation']:.3g} tol 1e-9")
        bad |= not ok
rows = [l.strip().split(",") for l in open(f"{w}/span.csv")]
hdr, rows = rows[0], rows[1:]
err = max(abs(float(r[1]) - math.sin(math.pi * float(r[0]) / Ls)) for r in rows)
ok = err < 1e-9 and hdr[1] == "mode1.z"
print(("PASS" if ok else "FAIL") + f" --csv: mode 1 shape = sin(pi s/L): max error {err:.3g} tol 1e-9")
bad |= not ok
sys.exit(1 if bad else 0)
PY
"$bin" modes "$src/models/basic/spring_mass.yaml" > /dev/null 2> "$work/e1.txt"
rc=$?; [ $rc -eq 3 ] && grep -q "rigid guideway" "$work/e1.txt" && pass "rigid guideway: exit 3" || failm "rigid: exit $rc"
"$bin" modes "$d/three_span_fe.yaml" --line nope > /dev/null 2> "$work/e2.txt"
rc=$?; [ $rc -eq 3 ] && pass "unknown --line: exit 3" || failm "unknown line: exit $rc"
exit $fail
