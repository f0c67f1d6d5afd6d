#!/usr/bin/python3
"""Figures and numbers of the seed-001 study (docs/sc-validation.md) from the
runs of scripts/sc_studies.sh.

    /usr/bin/python3 scripts/sc_figures.py [OUT_DIR] [FIG_DIR]

OUT_DIR default out/sc_studies, FIG_DIR default docs/figures. Writes
FIG_DIR/sc_histories.png, sc_metrics.png, sc_gust.png and sc_numbers.json.
Metrics over t >= T0 (after the start transient of the irregular guideway):
gap RMS and peak over all 24 modules (gap - h0), cabin accelerations (RMS at
the CG and at the car ends x = +-L_v/2, small-angle), peak control force
max |f_j - f0| over the modules. Needs python3-matplotlib and python3-numpy.
"""
import csv
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "out", "sc_studies")
FIG = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "docs", "figures")
os.makedirs(FIG, exist_ok=True)
T0 = 0.3        # s, start of the evaluation window
H0 = 0.040      # m, nominal gap (models/sc/carbody.yaml)
F0 = 20092.0    # N, nominal module force (carbody.yaml: f0)
XEND = 15.0     # m, half the car length L_v/2


def load(name):
    p = os.path.join(OUT, name, "timeseries.csv")
    if not os.path.exists(p):
        print("missing", p)
        return None
    with open(p) as f:
        h = [c.split("[")[0] for c in next(csv.reader(f))]
    d = np.loadtxt(p, delimiter=",", skiprows=1, ndmin=2)
    return {k: d[:, i] for i, k in enumerate(h)}


def metrics(r):
    w = r["t"] >= T0
    gaps = np.array([r[k][w] - H0 for k in r if k.startswith("mod") and k.endswith(".gap")])
    forces = np.array([r[k][w] - F0 for k in r if k.startswith("mod") and k.endswith(".force")])
    az, ay = r["car.az"][w], r["car.ay"][w]
    azf = az - XEND * r["car.apitch"][w]
    azr = az + XEND * r["car.apitch"][w]
    ayf = ay + XEND * r["car.ayaw"][w]
    ayr = ay - XEND * r["car.ayaw"][w]
    rms = lambda a: float(np.sqrt(np.mean(a * a)))  # noqa: E731
    return {
        "gap_rms_mm": 1e3 * rms(gaps),
        "gap_peak_mm": 1e3 * float(np.max(np.abs(gaps))),
        "az_rms": rms(az), "ay_rms": rms(ay),
        "az_end_rms": max(rms(azf), rms(azr)), "ay_end_rms": max(rms(ayf), rms(ayr)),
        "force_peak_kN": 1e-3 * float(np.max(np.abs(forces))),
        "y_peak_mm": 1e3 * float(np.max(np.abs(r["car.y"][w]))),
        "yaw_peak_mrad": 1e3 * float(np.max(np.abs(r["car.yaw"][w]))),
        "roll_peak_mrad": 1e3 * float(np.max(np.abs(r["car.roll"][w]))),
    }


CASES = [("pd", "PD baseline"), ("lqr", "LQR, no preview"), ("prev_0.01", "preview 10 ms"),
         ("prev_0.02", "preview 20 ms"), ("prev_0.05", "preview 50 ms"),
         ("prev_0.1", "preview 100 ms")]
NUM = {}
runs = {}
for key, label in CASES + [("pd_gust", "PD, gust only"), ("lqr_gust", "LQR, gust only"),
                           ("prev_gust", "preview 50 ms, gust only")]:
    r = load(key)
    if r is None:
        continue
    runs[key] = r
    NUM[key] = metrics(r)
    NUM[key]["label"] = label

print("%-26s %8s %8s %8s %8s %8s %8s %8s" % ("case", "gap rms", "gap pk", "az rms", "ay rms",
                                             "az end", "ay end", "F pk kN"))
for k, v in NUM.items():
    print("%-26s %8.3f %8.3f %8.4f %8.4f %8.4f %8.4f %8.2f" % (
        v["label"], v["gap_rms_mm"], v["gap_peak_mm"], v["az_rms"], v["ay_rms"],
        v["az_end_rms"], v["ay_end_rms"], v["force_peak_kN"]))
with open(os.path.join(FIG, "sc_numbers.json"), "w") as f:
    json.dump(NUM, f, indent=1, sort_keys=True)

# time histories: PD, LQR, preview 50 ms
sel = [("pd", "PD baseline", "C0"), ("lqr", "LQR, no preview", "C1"),
       ("prev_0.05", "LQR, preview 50 ms", "C2")]
fig, ax = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
for key, label, c in sel:
    if key not in runs:
        continue
    r = runs[key]
    ax[0].plot(r["t"], 1e3 * (r["mod1_1.gap"] - H0), c, lw=0.8, label=label)
    ax[1].plot(r["t"], 1e-3 * r["mod1_1.force"], c, lw=0.8)
    ax[2].plot(r["t"], r["car.az"], c, lw=0.8)
    ax[3].plot(r["t"], r["car.ay"], c, lw=0.8)
ax[0].set_ylabel("front module gap\n- h0 [mm]")
ax[1].set_ylabel("front module\nforce [kN]")
ax[2].set_ylabel("vertical acc.\nat CG [m/s²]")
ax[3].set_ylabel("lateral acc.\nat CG [m/s²]")
ax[3].set_xlabel("t [s]")
for a in ax:
    a.axvspan(0.5, 1.5, color="0.9", zorder=0)
    a.grid(True, lw=0.3)
ax[0].legend(loc="upper right", fontsize=8)
ax[0].set_title("SC vehicle, 134 m/s, irregular guideway, cross-wind gust (shaded)")
fig.tight_layout()
fig.savefig(os.path.join(FIG, "sc_histories.png"), dpi=110)

# metrics per case
keys = [k for k, _ in CASES if k in NUM]
labels = [NUM[k]["label"] for k in keys]
fig, ax = plt.subplots(1, 3, figsize=(11, 3.8))
xs = np.arange(len(keys))
ax[0].bar(xs, [NUM[k]["gap_rms_mm"] for k in keys], color="C0")
ax[0].set_ylabel("gap RMS over 24 modules [mm]")
ax[1].bar(xs - 0.2, [NUM[k]["az_rms"] for k in keys], 0.4, label="vertical", color="C1")
ax[1].bar(xs + 0.2, [NUM[k]["ay_rms"] for k in keys], 0.4, label="lateral", color="C2")
ax[1].set_ylabel("cabin acceleration RMS at CG [m/s²]")
ax[1].legend(fontsize=8)
ax[2].bar(xs, [NUM[k]["force_peak_kN"] for k in keys], color="C3")
ax[2].set_ylabel("peak control force max|f - f0| [kN]")
for a in ax:
    a.set_xticks(xs)
    a.set_xticklabels(labels, rotation=40, ha="right", fontsize=8)
    a.grid(True, axis="y", lw=0.3)
fig.tight_layout()
fig.savefig(os.path.join(FIG, "sc_metrics.png"), dpi=110)

# gust alone
fig, ax = plt.subplots(3, 1, figsize=(8, 6.5), sharex=True)
for key, label, c in [("pd_gust", "PD baseline", "C0"), ("lqr_gust", "LQR, no preview", "C1"),
                      ("prev_gust", "LQR, preview 50 ms", "C2")]:
    if key not in runs:
        continue
    r = runs[key]
    ax[0].plot(r["t"], 1e3 * r["car.y"], c, lw=0.9, label=label)
    ax[1].plot(r["t"], 1e3 * r["car.yaw"], c, lw=0.9)
    ax[2].plot(r["t"], r["car.ay"], c, lw=0.9)
ax[0].set_ylabel("lateral y [mm]")
ax[1].set_ylabel("yaw [mrad]")
ax[2].set_ylabel("lateral acc. [m/s²]")
ax[2].set_xlabel("t [s]")
for a in ax:
    a.axvspan(0.5, 1.5, color="0.9", zorder=0)
    a.grid(True, lw=0.3)
ax[0].legend(fontsize=8)
ax[0].set_title("cross-wind gust alone (F_w = 25.7 kN, M_w = 77.2 kN m, 1 s)")
fig.tight_layout()
fig.savefig(os.path.join(FIG, "sc_gust.png"), dpi=110)
