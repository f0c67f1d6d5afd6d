#!/usr/bin/env bash
# Runs of the seed-001 study (docs/sc-validation.md): the SC vehicle at
# 134 m/s over an irregular guideway with a 1 - cosine cross-wind gust, with
# the PD baseline, the plain LQR and the preview LQR (preview times 10, 20,
# 50, 100 ms), and the gust alone (irregularities scaled to 1e-6).
#   scripts/sc_studies.sh [BUILD_DIR] [OUT_DIR]
# then: python3 scripts/sc_figures.py OUT_DIR docs/figures
set -eu
here="$(cd "$(dirname "$0")" && pwd)"
bin="${1:-$here/../build}/maglev"
out="${2:-$here/../out/sc_studies}"
m="$here/../models/sc"
mkdir -p "$out"
run() { name="$1"; shift; "$bin" run "$@" --out "$out/$name" > "$out/$name.log" 2>&1 || { cat "$out/$name.log"; exit 1; }; tail -1 "$out/$name.log"; }
run pd "$m/irregular_gust.yaml"
run lqr "$m/irregular_gust_lqr.yaml" --set t_prev=0
for tp in 0.01 0.02 0.05 0.1; do run "prev_$tp" "$m/irregular_gust_lqr.yaml" --set t_prev=$tp; done
run pd_gust "$m/irregular_gust.yaml" --set irr_factor=1e-6
run lqr_gust "$m/irregular_gust_lqr.yaml" --set t_prev=0 --set irr_factor=1e-6
run prev_gust "$m/irregular_gust_lqr.yaml" --set t_prev=0.05 --set irr_factor=1e-6
