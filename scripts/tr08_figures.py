#!/usr/bin/python3
"""Figures 6-10 of seed 003 (fine vs coarse magnet force distribution) from
two runs of models/tr08 (docs/tr08-validation.md):

    scripts/tr08_studies.sh                 # the runs, into out/tr08
    /usr/bin/python3 scripts/tr08_figures.py [OUT_DIR] [FIG_DIR] [T0]

OUT_DIR default out/tr08 (subfolders coarse_mpc, fine_mpc with
timeseries.csv), FIG_DIR default docs/figures, T0 the start of the 1 s
window of Figs 6 and 8 (default: 2 s before the common end; the seed's is
52 s); Fig. 9 covers 4 s around it, Fig. 10 the passage of ring span 0 that
starts last before the window ends. Writes
tr08_fig6..10.png and FIG_DIR/tr08_numbers.json (the differences table).
Needs python3-matplotlib and python3-numpy (scripts/deps.sh).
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
OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "out", "tr08")
FIG = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "docs", "figures")
os.makedirs(FIG, exist_ok=True)
S_DES, U_NOM, I_NOM = 0.010, 48.37, 22.90  # m, V (R I0 of a standard half magnet), A
V, LEAD, L, NRING = 300 / 3.6, 100.0, 24.768, 6
X_FRONT = 23 * 3.096 + 0.258 + 1.2304  # m, foremost coarse force (mg22.3) in the vehicle frame

# (label, magnet, coarse point, fine GMU point, coil): rear end, mid centre, mid-to-front
POS = [("rear end", "mg0", 3, 17, 3), ("mid-section centre", "mg11", 1, 13, 1),
       ("mid-to-front transition", "mg15", 1, 13, 1)]
CHASSIS = [("rear section", "ch0"), ("mid section", "ch5"), ("front section", "ch8")]
BODIES = [("rear", "cb0"), ("mid", "cb1"), ("front", "cb2")]


def load(name):
    with open(os.path.join(OUT, name, "timeseries.csv")) as f:
        r = csv.reader(f)
        head = [h.split("[")[0] for h in next(r)]
        data = np.array([[float(x) for x in row] for row in r])
    return {h: data[:, i] for i, h in enumerate(head)}


c, f = load("coarse_mpc"), load("fine_mpc")
n = min(len(c["t"]), len(f["t"]))
for d in (c, f):
    for k in d:
        d[k] = d[k][:n]
t = c["t"]
t_end = t[-1]
T0 = float(sys.argv[3]) if len(sys.argv) > 3 else max(0.0, t_end - 2.0)
win = (t >= T0) & (t <= T0 + 1.0)


def quantities(d, fine, mag, pc, pf, coil):
    p = pf if fine else pc
    return {"s": d[f"{mag}.{p}.gap"] / S_DES, "a": d[f"{mag}.{p}.accel"],
            "U": d[f"{mag}.U{coil}"] / U_NOM, "I": d[f"{mag}.I{coil}"] / I_NOM,
            "F": d[f"{mag}.F{coil}"]}


qc = [quantities(c, 0, *p[1:]) for p in POS]
qf = [quantities(f, 1, *p[1:]) for p in POS]
F_NOM = [np.mean(q["F"]) for q in qc]
A_MAX = max(np.max(np.abs(q["a"])) for q in qc + qf)
LAB = {"s": "s_GMU / s_des", "a": "a_GMU / a_max", "U": "U_mag / U_nom", "I": "I_mag / I_nom",
       "F": "F_mag / F_nom"}


def norm(q, k, j):
    return q[k] / (A_MAX if k == "a" else F_NOM[j] if k == "F" else 1.0)


# Fig. 6: time series over one second
fig, ax = plt.subplots(5, 3, figsize=(11, 11), sharex=True)
for j, (lab, *_r) in enumerate(POS):
    for i, k in enumerate("saUIF"):
        ax[i, j].plot(t[win], norm(qf[j], k, j)[win], "b-", lw=1, label="detailed (per pole)")
        ax[i, j].plot(t[win], norm(qc[j], k, j)[win], "r--", lw=1, label="simplified (per half magnet)")
        if j == 0:
            ax[i, j].set_ylabel(LAB[k])
    ax[0, j].set_title(lab)
    ax[4, j].set_xlabel("t / s")
ax[0, 0].legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(FIG, "tr08_fig6.png"), dpi=90)

# Fig. 7: relative and cumulative frequency over the evaluated interval
ev = t >= min(2.0, T0)
fig, ax = plt.subplots(5, 3, figsize=(11, 11))
for j, (lab, *_r) in enumerate(POS):
    for i, k in enumerate("saUIF"):
        a, b = norm(qf[j], k, j)[ev], norm(qc[j], k, j)[ev]
        bins = np.linspace(min(a.min(), b.min()), max(a.max(), b.max()), 31)
        for x, col, nm in ((a, "b", "detailed"), (b, "r", "simplified")):
            h, e = np.histogram(x, bins)
            ax[i, j].bar(e[:-1], h / len(x), width=np.diff(e), align="edge", alpha=0.4, color=col,
                         label=nm)
            ax2 = ax[i, j].twinx() if col == "b" else ax2
            ax2.plot(e[1:], np.cumsum(h) / len(x), col + "-", lw=1)
        ax[i, j].set_xlabel(LAB[k], fontsize=8)
    ax[0, j].set_title(lab)
ax[0, 0].legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(FIG, "tr08_fig7.png"), dpi=90)


def pair_plot(names, key_pairs, fname, ta, tb):
    sel = (t >= ta) & (t <= tb)
    fig, ax = plt.subplots(2, 3, figsize=(11, 5), sharex=True)
    for j, (lab, b) in enumerate(names):
        for i, (k, sc, yl) in enumerate(key_pairs):
            ax[i, j].plot(t[sel], f[f"{b}.{k}"][sel] * sc, "b-", lw=1, label="detailed")
            ax[i, j].plot(t[sel], c[f"{b}.{k}"][sel] * sc, "r--", lw=1, label="simplified")
            ax[i, 0].set_ylabel(yl)
        ax[0, j].set_title(lab)
        ax[1, j].set_xlabel("t / s")
    ax[0, 0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, fname), dpi=90)


KP = [("z", 1e3, "z / mm"), ("pitch", 180 / np.pi, "beta / deg")]
# Fig. 8 over the window of Fig. 6 (the seed: 52-53 s), Fig. 9 over 4 s
# around it (the seed plots car bodies over 4 s)
pair_plot(CHASSIS, KP, "tr08_fig8.png", T0, T0 + 1.0)
T9 = min(max(0.0, T0 - 1.5), max(0.0, t_end - 4.0))
pair_plot(BODIES, KP, "tr08_fig9.png", T9, T9 + 4.0)

# Fig. 10: midspan deflection of ring span 0 (physical spans 0, 6, 12, ...)
# against the position of the foremost coarse force from that span's start
xf = LEAD * 0 + V * t + X_FRONT - LEAD  # chainage of the foremost force from the structure origin
xrel = np.mod(xf, NRING * L)
fig, ax = plt.subplots(figsize=(7, 4))
# the passage of ring span 0 whose loading starts last before the window end
kpass = np.floor(xf / (NRING * L))
kw = kpass[np.searchsorted(t, min(T0 + 1.0, t_end))] if t_end > T0 else kpass[-1]
# up to the recycling of the span behind the train (its state is zeroed
# when the rear-most force leaves it; the two variants' rear-most points
# differ, 1.61 m coarse, 1.09 m fine: the margin 2.2 m)
sel = (kpass == kw) & (xf > 0) & (np.mod(xf, NRING * L) < L + X_FRONT - 2.2)
ax.plot(xrel[sel], f["gw.mid0.z"][sel] * 1e3, "b-", label="detailed")
ax.plot(xrel[sel], c["gw.mid0.z"][sel] * 1e3, "r--", label="simplified")
ax.set_xlabel("x_MF,front / m (from the span's start)")
ax.set_ylabel("w_mid / mm")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(FIG, "tr08_fig10.png"), dpi=90)

# the differences table (over t >= 2 s: after the start transient)
num = {"t_end": float(t_end), "window": [float(T0), float(T0 + 1)],
       "fig10_passage_t": [float(t[sel][0]), float(t[sel][-1])] if sel.any() else []}
for lab, b in CHASSIS:
    d = np.abs(f[f"{b}.z"][ev] - c[f"{b}.z"][ev])
    num[f"z_LC {lab}"] = {"max_mm": 1e3 * d.max(), "mean_mm": 1e3 * d.mean(),
                          "max_amp_mm": 1e3 * np.abs(c[f"{b}.z"][ev]).max()}
for lab, b in BODIES:
    d = np.abs(f[f"{b}.z"][ev] - c[f"{b}.z"][ev])
    num[f"z_CB {lab}"] = {"max_mm": 1e3 * d.max(), "mean_mm": 1e3 * d.mean(),
                          "max_amp_mm": 1e3 * np.abs(c[f"{b}.z"][ev]).max()}
# w_mid while ring span 0 carries the train (the foremost force on it, up to
# the last force leaving it): the recycling instant differs between the
# variants (the fine points reach 1.68 m beyond the magnet centre, the coarse
# ones 1.23 m), and a recycled span's free vibration is dropped
onspan = ev & (xrel < L + X_FRONT - 2.2) & (xf > 0)  # 2.2 m: the rear-most force at 1.61 m, margin
d = np.abs(f["gw.mid0.z"][onspan] - c["gw.mid0.z"][onspan])
num["w_mid"] = {"max_mm": 1e3 * d.max(), "mean_mm": 1e3 * d.mean(),
                "max_amp_mm": 1e3 * np.abs(c["gw.mid0.z"][onspan]).max()}
for j, (lab, *_r) in enumerate(POS):
    for k in "sUIF":
        dd = np.abs(norm(qf[j], k, j)[ev] - norm(qc[j], k, j)[ev])
        num[f"{k} {lab}"] = {"max_rel": float(dd.max()), "mean_rel": float(dd.mean())}
with open(os.path.join(FIG, "tr08_numbers.json"), "w") as fo:
    json.dump(num, fo, indent=1, default=float)
print(json.dumps(num, indent=1, default=float))
