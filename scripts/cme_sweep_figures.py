#!/usr/bin/env python3
"""Figures and numbers of the seed-000 Monte Carlo study (scripts/cme_sweep_study.sh,
docs/cme-validation.md "Monte Carlo over irregularity seeds").

usage: cme_sweep_figures.py SWEEP_DIR FIGDIR

Reads SWEEP_DIR/sweep_stats.csv and sweep_exceed.csv (maglev sweep --seeds)
and writes FIGDIR/cme_mc_p3.png (P3 vertical displacement minimum, vertical
acceleration and lateral displacement maxima on the girder axis and at the
deck), FIGDIR/cme_mc_cabin.png (cabin r.m.s. and peak accelerations of the
first car of the left train, unweighted) and FIGDIR/cme_mc_comfort.png (its
comfort indices: ISO 2631-1 a_w (Wk) and Sperling's Wz at mid-car, Wz over the
front bogies) against the speed, one line per car count: the mean over the
seeds with its t interval (error bars) and the 5-95 % percentile band;
points without realisations (not run: a study cut short, merged with
maglev sweep --merge) are left out and listed. FIGDIR/cme_mc_numbers.json
holds every plotted number, the exceedance rows and the missing points;
the Markdown table of docs/cme-validation.md goes to stdout.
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
    """{ncar: (kmh[], mean[], lo[], hi[], p5[], p95[], n[])} of one metric, by speed."""
    out = {}
    for r in sorted(stats, key=lambda r: (float(r["ncar"]), float(r["v"]))):
        if r["metric"] != metric or int(float(r["n"])) == 0:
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
    fig, axs = plt.subplots(1, 4, figsize=(17, 3.8))
    nums["P3.z:min [mm]"] = panel(axs[0], stats, "bridge.P3.z:min", 1e3, "min P3 z [mm]", "P3 vertical displacement, minimum")
    nums["P3.az:absmax [m/s2]"] = panel(axs[1], stats, "bridge.P3.az:absmax", 1, "max |P3 az| [m/s²]", "P3 vertical acceleration, peak")
    nums["P3.y:absmax [mm]"] = panel(axs[2], stats, "bridge.P3.y:absmax", 1e3, "max |P3 y| [mm]", "P3 lateral displacement (axis), peak")
    nums["P3D.y:absmax [mm]"] = panel(axs[3], stats, "bridge.P3D.y:absmax", 1e3, "max |P3D y| [mm]", "P3 lateral displacement (deck), peak")
    axs[0].legend(fontsize=7)
    fig.suptitle("Seed 000 double line, irregularity seeds: mean ± 95 % t interval, band 5–95 %", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "cme_mc_p3.png"), dpi=90)
    fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
    nums["cabin.az:rms [m/s2]"] = panel(axs[0], stats, "left.car1.cabin.az:rms", 1, "r.m.s. az [m/s²]", "cabin vertical acceleration, r.m.s.")
    nums["cabin.ay:rms [m/s2]"] = panel(axs[1], stats, "left.car1.cabin.ay:rms", 1, "r.m.s. ay [m/s²]", "cabin lateral acceleration, r.m.s.")
    nums["cabin.az:absmax [m/s2]"] = panel(axs[2], stats, "left.car1.cabin.az:absmax", 1, "max |az| [m/s²]", "cabin vertical acceleration, peak")
    axs[0].legend(fontsize=7)
    fig.suptitle("Seed 000 double line, first car of the left train, cabin CG (unweighted)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "cme_mc_cabin.png"), dpi=90)
    fig, axs = plt.subplots(1, 4, figsize=(17, 3.8))
    nums["floor_mid:aw_z [m/s2]"] = panel(axs[0], stats, "left.car1.floor_mid:aw_z", 1, "a_w,z [m/s²]", "mid-car floor, ISO 2631-1 a_w (Wk), vertical")
    nums["floor_mid:wz_z"] = panel(axs[1], stats, "left.car1.floor_mid:wz_z", 1, "Wz", "mid-car floor, Sperling Wz, vertical")
    nums["floor_mid:wz_y"] = panel(axs[2], stats, "left.car1.floor_mid:wz_y", 1, "Wz", "mid-car floor, Sperling Wz, lateral")
    nums["floor_front:wz_z"] = panel(axs[3], stats, "left.car1.floor_front:wz_z", 1, "Wz", "front floor, Sperling Wz, vertical")
    axs[0].legend(fontsize=7)
    fig.suptitle("Seed 000 double line, first car of the left train: comfort indices (docs/comfort.md)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "cme_mc_comfort.png"), dpi=90)
    keys = ("v", "ncar", "limit", "n", "n_failed", "n_not_run", "k", "p", "p_lo", "p_hi")
    nums["exceed"] = [{k: e.get(k) for k in keys} for e in exceed]
    pts = {}
    for r in stats:
        pts.setdefault((int(float(r["ncar"])), round(float(r["v"]) * 3.6)), r)
    nums["missing"] = [{"ncar": c, "kmh": k, "n": int(float(r["n"])), "n_failed": int(float(r["n_failed"])),
                        "n_not_run": int(float(r.get("n_not_run", 0)))}
                       for (c, k), r in sorted(pts.items()) if int(float(r.get("n_not_run", 0))) > 0]
    json.dump(nums, open(os.path.join(figdir, "cme_mc_numbers.json"), "w"), indent=1)
    table(stats, exceed)
    print(f"wrote {figdir}/cme_mc_p3.png, cme_mc_cabin.png, cme_mc_comfort.png, cme_mc_numbers.json", file=sys.stderr)
    return 0


def table(stats, exceed):
    """The Markdown table of docs/cme-validation.md: mean [95 % t interval] per point."""
    by = {}
    for r in stats:
        by.setdefault((int(float(r["ncar"])), round(float(r["v"]) * 3.6)), {})[r["metric"]] = r
    ex = {}
    for e in exceed:
        ex.setdefault((int(float(e["ncar"])), round(float(e["v"]) * 3.6)), {})[e["limit"]] = e
    cols = (("bridge.P3.z:min", 1e3, "min P3 z [mm]", ".3f"), ("bridge.P3.az:absmax", 1e3, "max \\|P3 az\\| [mm/s²]", ".2f"),
            ("bridge.P3D.y:absmax", 1e6, "max \\|P3D y\\| [µm]", ".1f"), ("left.car1.cabin.az:rms", 1e3, "cabin az r.m.s. [mm/s²]", ".1f"),
            ("left.car1.floor_mid:aw_z", 1e3, "a_w,z mid [mm/s²]", ".1f"), ("left.car1.floor_mid:wz_z", 1, "Wz z mid", ".3f"),
            ("left.car1.floor_mid:wz_y", 1, "Wz y mid", ".3f"), ("left.car1.floor_front:wz_z", 1, "Wz z front", ".3f"))
    lims = (("left.car1.ems1_1_1.1.gap:min<0.008", "P(gap < 8 mm)"), ("left.car1.floor_front:wz_z>2.5", "P(Wz front > 2.5)"))
    print("| cars | km/h | n | " + " | ".join(c[2] for c in cols) + " | " + " | ".join(l[1] for l in lims) + " |")
    print("|" + "---|" * (3 + len(cols) + len(lims)))
    for key in sorted(by):
        m = by[key]
        n = int(float(next(iter(m.values()))["n"]))
        if n == 0:
            continue
        cells = []
        for name, sc, _, dig in cols:
            r = m[name]
            f = lambda x: f"{float(x) * sc:{dig}}"
            cells.append(f"{f(r['mean'])} [{f(r['mean_lo'])}, {f(r['mean_hi'])}]")
        for lim, _ in lims:
            e = ex.get(key, {}).get(lim)
            cells.append(f"{int(float(e['k']))}/{int(float(e['n']))} [{float(e['p_lo']):.2f}, {float(e['p_hi']):.2f}]" if e else "")
        print(f"| {key[0]} | {key[1]} | {n} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
