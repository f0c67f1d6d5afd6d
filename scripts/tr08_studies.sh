#!/bin/bash
# The TR08 comparison runs of docs/tr08-validation.md (seed 003 Figs 6-10):
# coarse and fine magnets under MPC, into out/tr08/{coarse_mpc,fine_mpc}.
#   scripts/tr08_studies.sh [DURATION]        (default 12 s; the paper: 62 s)
set -eu
cd "$(dirname "$0")/.."
T=${1:-12}
BIN=build/maglev
mkdir -p out/tr08
for v in coarse_mpc fine_mpc; do
  $BIN run models/tr08/tr08_$v.yaml --out out/tr08/$v --rate 500 --duration "$T" || true
done
/usr/bin/python3 scripts/tr08_figures.py out/tr08 docs/figures
# ride comfort of the car-body floors (comfort points of models/tr08/vehicle.yaml,
# docs/comfort.md): Sperling Wz, ISO 2631-1 a_w, EN 12299 N_MV from summary.json
for v in coarse_mpc fine_mpc; do
  /usr/bin/python3 - out/tr08/$v/summary.json <<'PY' || true
import json, sys
s = json.load(open(sys.argv[1]))
for n, p in sorted(s.get("comfort", {}).get("points", {}).items()):
    print(f"{sys.argv[1]}: {n}: wz_z {p['wz_z']:.3f} wz_y {p['wz_y']:.3f} aw_z {p['aw_z']:.4f} m/s^2 nmv {p['nmv']}")
PY
done
