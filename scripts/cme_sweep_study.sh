#!/usr/bin/env bash
# Monte Carlo study of the seed-000 double-line case (docs/cme-validation.md,
# "Monte Carlo over irregularity seeds"): models/cme/double_line_3car_irregular.yaml
# over speeds x cars per train x irregularity seeds, one `maglev sweep`, with
# the statistics of the P3 and cabin metrics over the seeds, then the
# figures (scripts/cme_sweep_figures.py). ctest: `ctest -C study -L study`.
#
# Usage: scripts/cme_sweep_study.sh [BIN] [OUT] [FIGDIR]
# Environment:
#   STUDY_FULL=1   the full grid: 40, 60, ..., 160 km/h x 1..8 cars x 10 seeds
#                  (560 runs; about 2 h of CPU on this machine's cores, 2026-12);
#                  default the reduced grid 100, 160 km/h x 1, 2, 4 cars x 10
#                  seeds (60 runs: what the shared machine allowed, 2026-12-15)
#   SPEEDS, CARS, SEEDS   override the lists (km/h, cars, count)
#   MPIRUN         e.g. "mpirun -n 2": run the sweep over MPI ranks
#   JOBS           worker processes per rank (default: the sweep's)
#   RESUME=1       continue a killed study in OUT (maglev sweep --resume)
#   MERGE=1        run nothing: the tables and figures of the runs in OUT
#                  (maglev sweep --merge; e.g. after changing a --limit)
# Every run lasts until the last magnet of its trains has left the bridge:
# t_end = t_lead + (280 + (ncar - 1) pitch + 2 x_front)/v + 0.3 s, an
# expression of the varied v and ncar (--set t_end=...), output 100 Hz. The
# scenario starts in the static equilibrium on the irregular rail after an
# unrecorded 1 s settle_time (t_lead = 0: the first magnets at the bridge end
# at t = 0, no start transient in the records), so the metrics read every
# sample.
set -eu
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$here/build/maglev}"
out="${2:-$here/out/cme_mc}"
figdir="${3:-}"
if [ "${STUDY_FULL:-0}" = 1 ]; then
  speeds="${SPEEDS:-40 60 80 100 120 140 160}"; cars="${CARS:-1,2,3,4,5,6,7,8}"
else
  speeds="${SPEEDS:-100 160}"; cars="${CARS:-1,2,4}"
fi
seeds="${SEEDS:-10}"
vlist=$(for s in $speeds; do awk -v k="$s" 'BEGIN{printf "%.17g,", k/3.6}'; done)
vlist="${vlist%,}"
extra=()
[ -n "${JOBS:-}" ] && extra+=(--jobs "$JOBS")
[ "${RESUME:-0}" = 1 ] && extra+=(--resume)
[ "${MERGE:-0}" = 1 ] && extra+=(--merge)
gap="left.car1.ems1_1_1.1.gap"
# shellcheck disable=SC2086
${MPIRUN:-} "$bin" sweep "$here/models/cme/double_line_3car_irregular.yaml" \
  --vary v="$vlist" --vary ncar="$cars" --seeds "$seeds" \
  --set "t_end=t_lead + (280 + (ncar - 1)*pitch + 2*x_front)/v + 0.3" --rate 100 \
  --metric bridge.P3.z:min --metric bridge.P3.az:absmax --metric bridge.P3.y:absmax \
  --metric left.car1.cabin.az:rms --metric left.car1.cabin.ay:rms \
  --metric left.car1.cabin.az:absmax --metric left.car1.cabin.ay:absmax --metric "$gap:min" \
  --limit "$gap:min<0.008" --limit "left.car1.cabin.az:absmax>0.25" \
  --format csv,hdf5 --out "$out" "${extra[@]}"
echo "sweep done: $out/sweep.csv, sweep_stats.csv, sweep_exceed.csv" >&2
if [ -n "$figdir" ]; then
  # Debian's interpreter (matplotlib) unless MAGLEV_PYTHON names one
  py="${MAGLEV_PYTHON:-python3}"
  [ -z "${MAGLEV_PYTHON:-}" ] && [ -x /usr/bin/python3 ] && py=/usr/bin/python3
  "$py" "$here/scripts/cme_sweep_figures.py" "$out" "$figdir"
fi
