#!/usr/bin/env python3
"""Cost model of the seed-000 Monte Carlo study and the 64-rank schedule of its
full grid (bench/README.md, "sweep: parallel efficiency").

usage: sweep_fit_cme.py STUDY_DIR      (a sweep of scripts/cme_sweep_study.sh,
                                        finished or merged with --merge)

Fits the measured CPU seconds of every run that has a row (sweep_timing.csv)
as cpu = a + T (b + c ncar), T = 1 + (280 + (ncar - 1) 16.194 + 41/3)/v + 0.3
s the simulated time (settle_time 1 s, then until the last magnet has left
the bridge), by least squares; then the full grid (40, 60, ..., 160 km/h x
1..8 cars x 10 seeds) in the study's run order (cars 1, 3, 8, 2, 4, 6, 5, 7
the slowest axis, speeds inside, seeds fastest): the measured cost of every
run that has one, the fit for the others; and the master/worker queue
(bench/sweep_schedule.py's list scheduling: the next run to the first free
rank) on 1, 2 and 64 ranks.
"""
import csv
import heapq
import math
import sys

import numpy as np

if len(sys.argv) != 2:
    sys.exit(__doc__)
d = sys.argv[1]
rows = {int(r["run"]): r for r in csv.DictReader(open(d + "/sweep.csv")) if r["status"] != "not_run"}
tim = {int(r["run"]): float(r["cpu_s"]) for r in csv.DictReader(open(d + "/sweep_timing.csv"))}
pitch, xf = 16.194, 41 / 6


def dur(v, n):
    return 1 + (280 + (n - 1) * pitch + 2 * xf) / v + 0.3


A, y = [], []
for k, r in rows.items():
    v, n = float(r["v"]), float(r["ncar"])
    T = dur(v, n)
    A.append([1, T, T * n])
    y.append(tim[k])
A, y = np.array(A), np.array(y)
coef, *_ = np.linalg.lstsq(A, y, rcond=None)
res = y - A @ coef
rms = math.sqrt((res ** 2).mean())
print(f"{len(y)} runs measured, {y.sum():.0f} s CPU; fit cpu = {coef[0]:.3f} + T*({coef[1]:.4f} + {coef[2]:.4f} ncar), "
      f"rms residual {rms:.3f} s ({100 * rms / y.mean():.1f} %)")
cars, kmh, seeds = (1, 3, 8, 2, 4, 6, 5, 7), range(40, 161, 20), 10
full, measured = [], 0
for ic, n in enumerate(cars):
    for iv, s in enumerate(kmh):
        for j in range(seeds):
            k = (ic * len(kmh) + iv) * seeds + j
            if k in rows:
                full.append(tim[k])
                measured += 1
            else:
                full.append(float(coef @ [1, dur(s / 3.6, n), dur(s / 3.6, n) * n]))


def sched(c, p):
    h = [(0.0, i) for i in range(p)]
    for x in c:
        t, i = heapq.heappop(h)
        heapq.heappush(h, (t + x, i))
    return max(t for t, _ in h)


tot = sum(full)
print(f"full grid: {len(full)} runs ({measured} measured, {len(full) - measured} from the fit), {tot:.0f} s CPU "
      f"({tot / 3600:.2f} h), {min(full):.2f} ... {max(full):.2f} s per run")
for p in (1, 2, 64):
    ms = sched(full, p)
    lb = max(tot / p, max(full))
    print(f" P={p}: makespan {ms:.1f} s, lower bound {lb:.1f} s, efficiency {100 * tot / (p * ms):.1f} %")
