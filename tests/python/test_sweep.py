"""maglev.read_sweep, maglev.sample_stats and maglev.wilson: a `maglev sweep
--seeds` of tests/data/sweep/heave_pitch.yaml read from its CSV files and
from sweep.h5 (the same values), the statistics of the module equal to
sweep_stats.csv and to a second implementation (Python's statistics module,
the tabulated t(0.975, 5) = 2.570582), the Wilson interval against
Newcombe, Stat. Med. 17 (1998) Table II (81/263: 0.2553-0.3662), errors
raised as maglev.Error."""
import math
import os
import statistics
import subprocess

import numpy as np
import pytest

import maglev
from mgcheck import CLI, SRC, check_abs, check_rel, check_true


def test_read_sweep_and_stats(tmp_path):
    out = str(tmp_path / "sw")
    hp = os.path.join(SRC, "tests", "data", "sweep", "heave_pitch.yaml")
    subprocess.run([CLI, "sweep", hp, "--vary", "v_kmh=170,260", "--seeds", "6", "--duration", "0.7",
                    "--metric", "car.az:rms", "--limit", "car.az:rms>1.1", "--format", "csv,hdf5",
                    "--jobs", "2", "--out", out], check=True, capture_output=True)
    sw = maglev.read_sweep(out)
    check_true(f"12 runs, parameters {sw.parameters}, metrics {sw.metrics}",
               len(sw) == 12 and sw.parameters == ["v_kmh", "seed"] and sw.metrics == ["car.az:rms"])
    check_true("statuses ok", sw.table["status"] == ["ok"] * 12)
    x = sw.table["car.az:rms"][6:]
    st = maglev.sample_stats(x)
    check_true("sample_stats = sweep_stats.csv (point 1), to the last digit",
               st["mean"] == sw.stat("car.az:rms")[1] and st["p95"] == sw.stat("car.az:rms", "p95")[1]
               and st["mean_hi"] == sw.stat("car.az:rms", "mean_hi")[1])
    check_rel("mean = statistics.fmean", st["mean"], statistics.fmean(x), 1e-14)
    check_rel("std = statistics.stdev", st["std"], statistics.stdev(x), 1e-12)
    check_rel("t interval: half width t(0.975, 5) s / sqrt(6)", st["mean_hi"] - st["mean"],
              2.570582 * statistics.stdev(x) / math.sqrt(6), 2e-6)
    check_rel("p50 = numpy median", st["p50"], float(np.median(x)), 1e-14)
    h = maglev.read_sweep(out, format="hdf5")
    check_true("sweep.h5 = CSV: table, stats, exceed",
               np.array_equal(h.table["car.az:rms"], sw.table["car.az:rms"])
               and np.array_equal(h.stats["mean_lo"], sw.stats["mean_lo"])
               and np.array_equal(h.exceed["p_hi"], sw.exceed["p_hi"]) and h.table["status"] == sw.table["status"])
    k = int(sw.exceed["k"][1])
    check_true(f"exceed k = count of car.az:rms > 1.1 ({k})", k == int((x > 1.1).sum()))
    p, lo, hi = maglev.wilson(k, 6)
    check_true("wilson(k, 6) = sweep_exceed.csv", (p, lo, hi) == (sw.exceed["p"][1], sw.exceed["p_lo"][1], sw.exceed["p_hi"][1]))
    check_true("run(3) reads run_3", len(sw.run(3).t) > 100)


def test_wilson_and_errors():
    p, lo, hi = maglev.wilson(81, 263)
    check_abs("Wilson 81/263 lower (Newcombe 1998)", lo, 0.2553, 5e-5)
    check_abs("Wilson 81/263 upper (Newcombe 1998)", hi, 0.3662, 5e-5)
    st = maglev.sample_stats([2.385, float("nan"), 3.117], percentiles=(0, 100))
    check_true("NaN left out: n = 2, p0 = min, p100 = max", st["n"] == 2 and st["p0"] == 2.385 and st["p100"] == 3.117)
    with pytest.raises(maglev.Error, match="confidence"):
        maglev.sample_stats([1.0, 2.0], confidence=1.5)
    with pytest.raises(maglev.Error, match="0 <= k <= n"):
        maglev.wilson(5, 4)
    with pytest.raises(maglev.Error, match="not a maglev sweep"):
        maglev.read_sweep(os.path.join(SRC, "models"))
