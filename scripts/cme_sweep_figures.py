#!/usr/bin/env python3
"""Figures and numbers of the seed-000 Monte Carlo study (scripts/cme_sweep_study.sh,
docs/cme-validation.md "Monte Carlo over irregularity seeds").

usage: cme_sweep_figures.py SWEEP_DIR FIGDIR

Reads SWEEP_DIR/sweep_stats.csv and sweep_exceed.csv (maglev sweep --seeds)
and writes FIGDIR/cme_mc_p3.png (P3 vertical displacement minimum, vertical
acceleration and lateral displacement maxima), FIGDIR/cme_mc_cabin.png
(cabin r.m.s. and peak accelerations of the first car of the left train)
against the speed, one line per car count: the mean over the seeds with its
t interval (error bars) and the 5-95 % percentile band, and
FIGDIR/cme_mc_numbers.json with every plotted number.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []


def series(stats, metric, scale):
    """{ncar: (kmh[], mean[], lo[], hi[], p5[], p95[], n[])} of one metric."""
    out = {}
    for r in stats:
        if r["metric"] != metric:
            continue
        c = int(float(r["ncar"]))
        s = out.setdefault(c, [[] for _ in range(7)])
        vals = (float(r["v"]) * 3.6, float(r["mean"]) * scale, float(r["mean_lo"]) * scale,
                float(r["mean_hi"]) * scale, float(r["p5"]) * scale, float(r["p95"]) * scale,
                int(float(r["n"])))
        for lst, v in zip(s, vals):
            lst.append(v)
    return dict(sorted(out.items()))


def panel(ax, stats, metric, scale, ylabel, title):
    data = series(stats, metric, scale)
    for c, (kmh, mean, lo, hi, p5, p95, n) in data.items():
        line = ax.errorbar(kmh, mean, yerr=[[m - a for m, a in zip(mean, lo)], [b - m for m, b in zip(mean, hi)]],
                           marker="o", ms=3, capsize=2, label=f"{c} car{'s' if c > 1 else ''}")
        ax.fill_between(kmh, p5, p95, color=line[0].get_color(), alpha=0.12, lw=0)
    ax.set_xlabel("speed [km/h]")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    return {str(c): {"kmh": d[0], "mean": d[1], "mean_lo": d[2], "mean_hi": d[3], "p5": d[4], "p95": d[5], "n": d[6]}
            for c, d in data.items()}


def main(argv):
    if len(argv) != 3:
        print(__doc__)
        return 2
    sweep, figdir = argv[1], argv[2]
    os.makedirs(figdir, exist_ok=True)
    stats = load(os.path.join(sweep, "sweep_stats.csv"))
    exceed = load(os.path.join(sweep, "sweep_exceed.csv"))
    if not stats:
        print(f"{sweep}/sweep_stats.csv: missing or empty", file=sys.stderr)
        return 1
    nums = {}
    fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
    nums["P3.z:min [mm]"] = panel(axs[0], stats, "bridge.P3.z:min", 1e3, "min P3 z [mm]", "P3 vertical displacement, minimum")
    nums["P3.az:absmax [m/s2]"] = panel(axs[1], stats, "bridge.P3.az:absmax", 1, "max |P3 az| [m/s²]", "P3 vertical acceleration, peak")
    nums["P3.y:absmax [mm]"] = panel(axs[2], stats, "bridge.P3.y:absmax", 1e3, "max |P3 y| [mm]", "P3 lateral displacement, peak")
    axs[0].legend(fontsize=7)
    fig.suptitle("Seed 000 double line, irregularity seeds: mean ± 95 % t interval, band 5–95 %", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "cme_mc_p3.png"), dpi=90)
    fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
    nums["cabin.az:rms [m/s2]"] = panel(axs[0], stats, "left.car1.cabin.az:rms", 1, "r.m.s. az [m/s²]", "cabin vertical acceleration, r.m.s.")
    nums["cabin.ay:rms [m/s2]"] = panel(axs[1], stats, "left.car1.cabin.ay:rms", 1, "r.m.s. ay [m/s²]", "cabin lateral acceleration, r.m.s.")
    nums["cabin.az:absmax [m/s2]"] = panel(axs[2], stats, "left.car1.cabin.az:absmax", 1, "max |az| [m/s²]", "cabin vertical acceleration, peak")
    axs[0].legend(fontsize=7)
    fig.suptitle("Seed 000 double line, first car of the left train (unweighted; comfort indices: issue #14)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "cme_mc_cabin.png"), dpi=90)
    nums["exceed"] = [{k: e[k] for k in ("v", "ncar", "limit", "n", "n_failed", "k", "p", "p_lo", "p_hi")} for e in exceed]
    json.dump(nums, open(os.path.join(figdir, "cme_mc_numbers.json"), "w"), indent=1)
    print(f"wrote {figdir}/cme_mc_p3.png, cme_mc_cabin.png, cme_mc_numbers.json")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
