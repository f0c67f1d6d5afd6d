#!/usr/bin/env python3
"""Cost model of the seed-000 Monte Carlo study and the 64-rank schedule of its
full grid (bench/README.md, "sweep: parallel efficiency").

usage: sweep_fit_cme.py STUDY_DIR      (a sweep of scripts/cme_sweep_study.sh)

Fits the measured CPU seconds of every run (sweep_timing.csv) as
cpu = a + t_end (b + c ncar), t_end = 1 + (280 + (ncar - 1) 16.194 + 41/3)/v
+ 0.3 s (least squares), extrapolates to the full grid (40, 60, ..., 160 km/h
x 1..8 cars x 10 seeds, in run order: speed slowest) and simulates the
master/worker queue (bench/sweep_schedule.py's list scheduling) on 2 and 64
ranks; also the queue over the measured runs themselves.
"""
import csv, sys, math, heapq
if len(sys.argv) != 2:
    sys.exit(__doc__)
d = sys.argv[1]
rows = {int(r["run"]): r for r in csv.DictReader(open(d + "/sweep.csv"))}
tim = {int(r["run"]): float(r["cpu_s"]) for r in csv.DictReader(open(d + "/sweep_timing.csv"))}
pitch, xf = 16.194, 41/6
def dur(v, n): return 1 + (280 + (n - 1) * pitch + 2 * xf) / v + 0.3
# least squares cost = a + dur * (b + c n)
import numpy as np
A, y = [], []
for k, r in rows.items():
    v, n = float(r["v"]), float(r["ncar"]); T = dur(v, n)
    A.append([1, T, T * n]); y.append(tim[k])
A, y = np.array(A), np.array(y)
coef, *_ = np.linalg.lstsq(A, y, rcond=None)
res = y - A @ coef
print("fit cpu = %.3f + dur*(%.4f + %.4f ncar), rms residual %.3f s (%.1f %%)" % (*coef, math.sqrt((res**2).mean()), 100*math.sqrt((res**2).mean())/y.mean()))
full = [coef @ [1, dur(k/3.6, n), dur(k/3.6, n) * n] for k in range(40, 161, 20) for n in range(1, 9) for s in range(10)]
def sched(c, p):
    h = [(0.0, i) for i in range(p)]
    for x in c:
        t, i = heapq.heappop(h); heapq.heappush(h, (t + x, i))
    return max(t for t, _ in h)
tot = sum(full)
print("full grid: %d runs, %.0f s CPU (%.2f h), mean %.2f s, max %.2f s" % (len(full), tot, tot/3600, tot/len(full), max(full)))
for p in (2, 64):
    ms = sched(full, p); print(" P=%d: makespan %.1f s, efficiency %.1f %%" % (p, ms, 100*tot/(p*ms)))
red = [tim[k] for k in sorted(tim)]
for p in (2, 64):
    ms = sched(red, p); print(" reduced measured P=%d: makespan %.1f s, eff %.1f %%" % (p, ms, 100*sum(red)/(p*ms)))
