#!/bin/bash
# The TR08 comparison runs of docs/tr08-validation.md (seed 003 Figs 6-10):
# coarse and fine magnets under MPC (and the PID baseline), 62 s at 300 km/h,
# into OUT/{coarse_mpc,fine_mpc,coarse_pid}, then the figures.
#   scripts/tr08_studies.sh [DURATION [OUT]]   (default 62 s, out/tr08)
# Environment: DT (s) overrides the integration step of the MPC runs (the
# step-size check of §5: DT=5e-4 scripts/tr08_studies.sh 62 out/tr08_h05);
# FIGS=0 skips the figures (written to docs/figures only for the default OUT).
set -eu
cd "$(dirname "$0")/.."
T=${1:-62}
OUT=${2:-out/tr08}
BIN=build/maglev
mkdir -p "$OUT"
set_dt=()
[ -n "${DT:-}" ] && set_dt=(--set "dt=$DT")
for v in coarse_mpc fine_mpc; do
  $BIN run models/tr08/tr08_$v.yaml --out "$OUT/$v" --rate 500 --duration "$T" "${set_dt[@]}" || true
done
[ -z "${DT:-}" ] && { $BIN run models/tr08/tr08_coarse_pid.yaml --out "$OUT/coarse_pid" --rate 500 --duration "$T" || true; }
if [ "${FIGS:-1}" != 0 ]; then
  FIG=docs/figures
  [ "$OUT" != out/tr08 ] && FIG="$OUT/figures"
  /usr/bin/python3 scripts/tr08_figures.py "$OUT" "$FIG" 52
fi
# ride comfort of the car-body floors (comfort points of models/tr08/vehicle.yaml,
# docs/comfort.md): Sperling Wz, ISO 2631-1 a_w, EN 12299 N_MV from summary.json
for v in coarse_mpc fine_mpc; do
  /usr/bin/python3 - "$OUT/$v"/summary.json <<'PY' || true
import json, sys
s = json.load(open(sys.argv[1]))
for n, p in sorted(s.get("comfort", {}).get("points", {}).items()):
    print(f"{sys.argv[1]}: {n}: wz_z {p['wz_z']:.3f} wz_y {p['wz_y']:.3f} aw_z {p['aw_z']:.4f} m/s^2 nmv {p['nmv']}")
PY
done
