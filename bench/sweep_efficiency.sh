#!/usr/bin/env bash
# Parallel efficiency of `maglev sweep` on this machine (bench/README.md,
# "sweep: parallel efficiency"): a 64-point seed-000 sweep (the CME double
# line, models/cme/double_line_3car_irregular.yaml: 2 speeds (100, 160 km/h) x 4 car counts
# x 8 irregularity seeds, DURATION s each) once on one process
# (--jobs 1), once on 2 MPI ranks (mpirun -n 2, 1 job each) and once on 2
# local worker processes (--jobs 2); the three tables must be the same
# bytes. Prints wall and CPU times (of all processes: /usr/bin/time), the
# load average before and after each, the efficiencies
#   E_wall = T_1 / (2 T_2)            (wall times: depends on the load)
#   E_cpu  = CPU_2 / (2 T_2)          (share of the 2 cores the sweep got)
# and the simulated schedules from the measured point costs
# (bench/sweep_schedule.py: P = 1, 2, 64).
# Usage: bench/sweep_efficiency.sh [BIN] [OUT]   (DURATION=3 by default)
set -eu
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$here/build/maglev}"
out="${2:-$here/out/bench_sweep}"
dur="${DURATION:-3}"
model="$here/models/cme/double_line_3car_irregular.yaml"
args=(sweep "$model" --vary v=27.777777777777779,44.444444444444443 --vary ncar=1,2,4,8 --seeds 8
      --duration "$dur" --rate 50 --metric bridge.P3.z:min --metric left.car1.cabin.az:rms)
# --bind-to none: Open MPI binds 2 ranks to one core each by default, and on a
# shared machine the core of one may be taken by others (2026-12-15: rank 1
# got 15 % of its core, rank 0 73 %); unbound, the kernel moves them
mpi=(mpirun --oversubscribe --allow-run-as-root --bind-to "${MPI_BIND:-none}" -n 2)
rm -rf "$out"; mkdir -p "$out"
timed() { # name command...
  local name="$1"; shift
  local l0; l0=$(cut -d' ' -f1-3 /proc/loadavg)
  /usr/bin/time -f "%e %U %S" -o "$out/$name.time" "$@" > "$out/$name.log" 2>&1 || true
  local l1; l1=$(cut -d' ' -f1-3 /proc/loadavg)
  read -r w u s < "$out/$name.time"
  echo "$name: wall $w s, CPU $(awk -v u="$u" -v s="$s" 'BEGIN{print u+s}') s, load before $l0, after $l1"
}
timed jobs1 "$bin" "${args[@]}" --jobs 1 --out "$out/jobs1"
if command -v mpirun > /dev/null; then
  timed mpi2 "${mpi[@]}" "$bin" "${args[@]}" --out "$out/mpi2"
fi
timed jobs2 "$bin" "${args[@]}" --jobs 2 --out "$out/jobs2"
for r in mpi2 jobs2; do
  [ -f "$out/$r/sweep.csv" ] || continue
  cmp -s "$out/jobs1/sweep.csv" "$out/$r/sweep.csv" && echo "sweep.csv of $r = jobs1, byte for byte" ||
    echo "sweep.csv of $r DIFFERS from jobs1"
done
python3 - "$out" <<'PY'
import os, sys
out = sys.argv[1]
def t(name):
    w, u, s = open(os.path.join(out, name + ".time")).read().split()[:3]
    return float(w), float(u) + float(s)
w1, c1 = t("jobs1")
for r in ("mpi2", "jobs2"):
    if not os.path.exists(os.path.join(out, r + ".time")):
        continue
    w2, c2 = t(r)
    print(f"{r}: E_wall = T1/(2 T2) = {w1:.1f}/(2 x {w2:.1f}) = {w1 / (2 * w2):.1%}; "
          f"E_cpu = CPU/(2 T2) = {c2:.1f}/(2 x {w2:.1f}) = {c2 / (2 * w2):.1%}")
PY
echo "schedule from the point costs of the 1-process run:"
python3 "$here/bench/sweep_schedule.py" "$out/jobs1/sweep_timing.csv" --ranks 1,2,64
