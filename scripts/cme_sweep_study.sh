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
#                  (560 runs; about 1.3 h of CPU, bench/README.md cost model);
#                  default the reduced grid 100, 160 km/h x 1, 2, 4 cars x 10
#                  seeds (60 runs: what the shared machine allowed, 2026-12-15)
#   SPEEDS, CARS, SEEDS   override the lists (km/h, cars, count)
#   MPIRUN         e.g. "mpirun -n 2": run the sweep over MPI ranks
#   JOBS           worker processes per rank (default: the sweep's)
#   RESUME=1       continue a killed study in OUT (maglev sweep --resume)
#   MERGE=1        run nothing: the tables and figures of the runs in OUT
#                  (maglev sweep --merge; e.g. after changing a --limit)
# Every run starts in the static equilibrium on its irregular rail and runs
# the model's settle_time (1 s) unrecorded before t = 0, when the first
# magnets reach the bridge ends; it lasts until the last magnet of its trains
# has left the bridge: t_end = t_lead + (280 + (ncar - 1) pitch + 2 x_front)/v
# + 0.3 s (t_lead = 0), an expression of the varied v and ncar (--set
# t_end=...), output 100 Hz; the metrics read every recorded sample.
# The full grid lists the car counts as 1, 3, 8, 2, 4, 6, 5, 7 (the slowest
# axis, speeds inside it): the runs go in that order, so that a study cut
# short has whole speed curves of the one-car, three-car (seed 000 sec. 5.3)
# and eight-car trains first.
set -eu
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$here/build/maglev}"
out="${2:-$here/out/cme_mc}"
figdir="${3:-}"
if [ "${STUDY_FULL:-0}" = 1 ]; then
  speeds="${SPEEDS:-40 60 80 100 120 140 160}"; cars="${CARS:-1,3,8,2,4,6,5,7}"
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
fl="left.car1.floor"   # comfort points of the first car (models/cme/car.yaml)
# shellcheck disable=SC2086
${MPIRUN:-} "$bin" sweep "$here/models/cme/double_line_3car_irregular.yaml" \
  --vary ncar="$cars" --vary v="$vlist" --seeds "$seeds" \
  --set "t_end=t_lead + (280 + (ncar - 1)*pitch + 2*x_front)/v + 0.3" --rate 100 \
  --metric bridge.P3.z:min --metric bridge.P3.az:absmax --metric bridge.P3.y:absmax \
  --metric bridge.P3D.y:absmax \
  --metric left.car1.cabin.az:rms --metric left.car1.cabin.ay:rms \
  --metric left.car1.cabin.az:absmax --metric left.car1.cabin.ay:absmax --metric "$gap:min" \
  --metric "${fl}_mid:aw_z" --metric "${fl}_mid:wz_z" --metric "${fl}_mid:wz_y" \
  --metric "${fl}_front:wz_z" \
  --limit "$gap:min<0.008" --limit "left.car1.cabin.az:absmax>0.25" \
  --limit "${fl}_front:wz_z>2.5" \
  --format csv,hdf5 --out "$out" "${extra[@]}" || rc=$?
# exit 4: a run failed or (MERGE=1 of a study cut short) was not run: the
# tables and figures of the others still
[ "${rc:=0}" -eq 0 ] || [ "$rc" -eq 4 ] || exit "$rc"
echo "sweep done (exit $rc): $out/sweep.csv, sweep_stats.csv, sweep_exceed.csv" >&2
if [ -n "$figdir" ]; then
  # Debian's interpreter (matplotlib) unless MAGLEV_PYTHON names one
  py="${MAGLEV_PYTHON:-python3}"
  [ -z "${MAGLEV_PYTHON:-}" ] && [ -x /usr/bin/python3 ] && py=/usr/bin/python3
  "$py" "$here/scripts/cme_sweep_figures.py" "$out" "$figdir"
fi
exit "$rc"
