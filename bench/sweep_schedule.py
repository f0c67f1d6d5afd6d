#!/usr/bin/env python3
"""Parallel efficiency of `maglev sweep` from measured point costs.

usage: sweep_schedule.py SWEEP_TIMING.csv [--ranks 1,2,64] [--overhead S]

Reads the CPU seconds of every run (sweep_timing.csv, column cpu_s: user +
system time of the run's worker process, wait4) and simulates the dynamic
master/worker queue of sweep_exec.c: runs are handed out in run order, each
to the rank that becomes free first (list scheduling); a run occupies its
rank for cpu_s + overhead (the dispatch: request, fork, result file; measured
separately). Prints, per rank count P, the makespan and the efficiency
E = sum(cost) / (P * makespan), i.e. the time every rank spends on runs
over the time it is held, and the lower bound of the makespan
max(sum/P, largest run) for comparison. Standard library only.
"""
import csv
import heapq
import sys


def schedule(costs, p):
    free = [(0.0, r) for r in range(p)]
    heapq.heapify(free)
    for c in costs:
        t, r = heapq.heappop(free)
        heapq.heappush(free, (t + c, r))
    return max(t for t, _ in free)


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    ranks, overhead = [1, 2, 64], 0.0
    i = 2
    while i < len(argv):
        if argv[i] == "--ranks":
            ranks = [int(x) for x in argv[i + 1].split(",")]
        elif argv[i] == "--overhead":
            overhead = float(argv[i + 1])
        i += 2
    rows = sorted(csv.DictReader(open(argv[1])), key=lambda r: int(r["run"]))
    costs = [float(r["cpu_s"]) + overhead for r in rows]
    total = sum(costs)
    print(f"{len(costs)} runs, CPU {total:.2f} s (mean {total / len(costs):.3f} s, "
          f"min {min(costs):.3f} s, max {max(costs):.3f} s), dispatch overhead {overhead * 1e3:.1f} ms/run")
    print("ranks  makespan_s  bound_s  efficiency")
    for p in ranks:
        ms = schedule(costs, p)
        bound = max(total / p, max(costs))
        print(f"{p:5d}  {ms:10.3f}  {bound:7.3f}  {total / (p * ms):9.1%}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
