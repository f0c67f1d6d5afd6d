#!/usr/bin/python3
"""Figures 7-13 of seed 000 from the runs of scripts/cme_studies.sh.

    /usr/bin/python3 scripts/cme_figures.py [OUT_DIR] [FIG_DIR]

OUT_DIR default out/cme_studies, FIG_DIR default docs/figures. Missing runs
are skipped (the figure is drawn with what exists). Also prints the numbers
quoted in docs/cme-validation.md and writes FIG_DIR/cme_numbers.json.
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
OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "out", "cme_studies")
FIG = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "docs", "figures")
os.makedirs(FIG, exist_ok=True)
NUM = {}
T_LEAD = 0.0  # s, lead-in of the irregular scenarios (models/cme: t_lead; now 0: they start in
#               equilibrium with an unrecorded settle_time of 1 s)


def load(name):
    p = os.path.join(OUT, name, "timeseries.csv")
    if not os.path.exists(p):
        print("missing", p)
        return None
    with open(p) as f:
        r = csv.reader(f)
        h = [c.split("[")[0] for c in next(r)]
    d = np.loadtxt(p, delimiter=",", skiprows=1, ndmin=2)
    return {k: d[:, i] for i, k in enumerate(h)}


def save(fig, name):
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, name), dpi=90)
    plt.close(fig)
    print("wrote", os.path.join(FIG, name))


def absmax(a):
    return float(np.max(np.abs(a)))


# ---- Fig 7: cabin displacements, one car per train, smooth, 100 km/h
d1 = load("d1_smooth")
s1 = load("s1_smooth")
if d1 is not None:
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    ax[0].plot(d1["t"], d1["left.car1.cabin.z"] * 1e3, label="left train")
    ax[0].plot(d1["t"], d1["right.car1.cabin.z"] * 1e3, "--", label="right train")
    ax[0].set(xlabel="t [s]", ylabel="cabin vertical displacement [mm]", title="(a) vertical")
    # track axes: the right train's frame is turned 180 deg about z
    ax[1].plot(d1["t"], d1["left.car1.cabin.y"] * 1e3, label="left train")
    ax[1].plot(d1["t"], -d1["right.car1.cabin.y"] * 1e3, "--", label="right train")
    ax[1].set(xlabel="t [s]", ylabel="cabin lateral displacement, track axes [mm]", title="(b) lateral")
    for a in ax:
        a.axvline(5.286, color="0.6", lw=0.8)
        a.axvline(10.572, color="0.6", lw=0.8)
        a.legend()
        a.grid(alpha=0.3)
    save(fig, "cme_fig07.png")
    NUM["fig07"] = dict(
        cabin_z_min_mm=float(d1["left.car1.cabin.z"].min() * 1e3),
        cabin_z_diff_max_m=absmax(d1["left.car1.cabin.z"] - d1["right.car1.cabin.z"]),
        cabin_y_absmax_mm=absmax(d1["left.car1.cabin.y"]) * 1e3,
        # left y_track + right y_track = left.y - right.y (own frames): 0 if exactly opposite
        cabin_y_track_sum_max_m=absmax(d1["left.car1.cabin.y"] - d1["right.car1.cabin.y"]),
    )

# ---- Fig 8: P3 displacements, double vs single line, one car
if d1 is not None and s1 is not None:
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    ax[0].plot(d1["t"], d1["bridge.P3.z"] * 1e3, label="double line")
    ax[0].plot(s1["t"], s1["bridge.P3.z"] * 1e3, "--", label="single line")
    ax[0].set(xlabel="t [s]", ylabel="P3 vertical displacement [mm]", title="(a) vertical")
    # lateral at the deck (girder centre line at rail level, P3D): the
    # eccentric vertical loads twist the girder, the deck moves sideways
    # (audit of 2026-12: the axis point P3 hardly moves laterally)
    for d, lab, st in ((d1, "double line", "-"), (s1, "single line", "--")):
        key = "bridge.P3D.y" if "bridge.P3D.y" in d else "bridge.P3.y"
        ax[1].plot(d["t"], d[key] * 1e3, st, label=lab + (" (deck P3D)" if key.endswith("D.y") else ""))
    ax[1].set(xlabel="t [s]", ylabel="P3 lateral displacement at the deck [mm]", title="(b) lateral")
    for a in ax:
        a.legend()
        a.grid(alpha=0.3)
    save(fig, "cme_fig08.png")
    NUM["fig08"] = dict(P3z_min_double_mm=float(d1["bridge.P3.z"].min() * 1e3),
                        P3z_min_single_mm=float(s1["bridge.P3.z"].min() * 1e3),
                        P3y_absmax_double_m=absmax(d1["bridge.P3.y"]),
                        P3y_absmax_single_m=absmax(s1["bridge.P3.y"]))
    if "bridge.P3D.y" in d1:
        NUM["fig08"].update(P3Dy_absmax_double_m=absmax(d1["bridge.P3D.y"]),
                            P3Dy_absmax_single_m=absmax(s1["bridge.P3D.y"]))

# ---- Figs 9-10: second cabin (left) and P3 accelerations, smooth vs irregular, 3 cars
d3s = load("d3_smooth")
d3i = load("d3_irr")
if d3s is not None or d3i is not None:
    for fname, keys, title in (
            ("cme_fig09.png", ("left.car2.cabin.az", "left.car2.cabin.ay"), "second cabin, left train"),
            ("cme_fig10.png", ("bridge.P3.az", "bridge.P3.ay"), "bridge midpoint P3")):
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
        for a, k, lab in zip(ax, keys, ("(a) vertical", "(b) lateral")):
            if d3i is not None:  # from the first magnet at the bridge end (the lead-in is not drawn)
                w = d3i["t"] >= T_LEAD
                a.plot(d3i["t"][w] - T_LEAD, d3i[k][w], lw=0.8, label="irregular")
            if d3s is not None:
                a.plot(d3s["t"], d3s[k], lw=1.2, label="smooth")
            a.set(xlabel="t [s] (from the first magnet at the bridge end)", ylabel=k + " [m/s^2]",
                  title=lab + ", " + title)
            a.set_xlim(0, 12)
            a.axvline(5.869, color="0.6", lw=0.8)
            a.legend()
            a.grid(alpha=0.3)
        save(fig, fname)
    for tag, d, sh in (("smooth", d3s, 0.0), ("irregular", d3i, T_LEAD)):
        if d is None:
            continue
        on = (d["t"] - sh >= 0.583) & (d["t"] - sh <= 11.156)  # car 2 on the bridge
        NUM["fig09_10_" + tag] = {k + "_absmax": absmax(d[k][on]) for k in (
            "left.car2.cabin.az", "left.car2.cabin.ay", "left.car2.cabin.z", "left.car2.cabin.y",
            "bridge.P3.az", "bridge.P3.ay", "bridge.P3.z", "bridge.P3.y")}
        NUM["fig09_10_" + tag]["t_P3az_absmax"] = float(d["t"][on][np.argmax(np.abs(d["bridge.P3.az"][on]))] - sh)
        NUM["fig09_10_" + tag]["t_car2az_absmax"] = float(
            d["t"][on][np.argmax(np.abs(d["left.car2.cabin.az"][on]))] - sh)

# ---- Figs 11-12: maxima vs speed (3 cars, irregular)
speeds = []
for n in sorted(os.listdir(OUT)) if os.path.isdir(OUT) else []:
    if n.startswith("speed_d_") and not n.endswith(".log"):
        speeds.append(int(n.split("_")[-1]))
speeds.sort()
if speeds:
    res = {"d": {}, "s": {}}
    for k in ("d", "s"):
        for v in speeds:
            if not os.path.exists(os.path.join(OUT, "speed_%s_%d" % (k, v), "summary.json")):
                continue
            d = load("speed_%s_%d" % (k, v))
            if d is None:
                continue
            vm = v / 3.6
            t_out2 = T_LEAD + (280 + 16.194 + 41 / 3) / vm
            on = (d["t"] >= T_LEAD + 16.194 / vm) & (d["t"] <= t_out2)  # car 2 on the bridge
            res[k][v] = [absmax(d[c][on]) for c in ("left.car2.cabin.az", "left.car2.cabin.ay",
                                                     "bridge.P3.az", "bridge.P3.ay")]
    NUM["speed"] = {k: {str(v): x for v, x in r.items()} for k, r in res.items()}
    for fname, idx, title in (("cme_fig11.png", (0, 1), "second cabin, left train"),
                              ("cme_fig12.png", (2, 3), "bridge midpoint P3")):
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
        for a, i, lab in zip(ax, idx, ("(a) max |vertical acc.|", "(b) max |lateral acc.|")):
            for k, name, st in (("d", "double line", "o-"), ("s", "single line", "s--")):
                vs = sorted(res[k])
                a.plot(vs, [res[k][v][i] for v in vs], st, label=name)
            a.set(xlabel="speed [km/h]", ylabel="[m/s^2]", title=lab + ", " + title)
            a.legend()
            a.grid(alpha=0.3)
        save(fig, fname)

# ---- Fig 13: minima of P3 vs number of cars (sweep.csv of maglev sweep)
cars = {}
for k in ("d", "s"):
    p = os.path.join(OUT, "cars_" + k, "sweep.csv")
    if os.path.exists(p):
        with open(p) as f:
            rows = list(csv.DictReader(f))
        def deck(r):  # max |P3D.y| (deck level), NaN for an older sweep without it
            if "bridge.P3D.y:min" not in r:
                return float("nan")
            return max(abs(float(r["bridge.P3D.y:min"])), abs(float(r["bridge.P3D.y:max"])))
        cars[k] = {int(float(r["ncar"])): (float(r["bridge.P3.z:min"]), float(r["bridge.P3.y:min"]),
                                           float(r["bridge.P3.y:max"]), r["status"], deck(r),
                                           {c: float(r[c]) for c in r if c.startswith("left.car1.floor_mid:")})
                   for r in rows}
        continue
    # sweep not finished: the finished runs run_<i> of the list CARS (cme_studies.sh)
    lst = [int(x) for x in os.environ.get("CARS", "1,2,3,4,5,6,7,8").split(",")]
    for i, n in enumerate(lst):
        if not os.path.exists(os.path.join(OUT, "cars_" + k, "run_%d" % i, "summary.json")):
            continue
        d = load(os.path.join("cars_" + k, "run_%d" % i))
        if d is not None:
            cars.setdefault(k, {})[n] = (float(d["bridge.P3.z"].min()), float(d["bridge.P3.y"].min()),
                                         float(d["bridge.P3.y"].max()), "ok (sweep unfinished)",
                                         absmax(d["bridge.P3D.y"]) if "bridge.P3D.y" in d else float("nan"), {})
if cars:
    NUM["cars"] = {k: {str(n): v for n, v in r.items()} for k, r in cars.items()}
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    for k, name, st in (("d", "double line", "o-"), ("s", "single line", "s--")):
        if k not in cars:
            continue
        ns = sorted(cars[k])
        ax[0].plot(ns, [cars[k][n][0] * 1e3 for n in ns], st, label=name)
        ax[1].plot(ns, [cars[k][n][4] * 1e6 for n in ns], st, label=name + ", deck P3D")
        ax[1].plot(ns, [abs(cars[k][n][1]) * 1e6 for n in ns], st[0] + ":", color="0.6", lw=0.8,
                   label=name + ", axis P3")
    ax[0].set(xlabel="number of cars", ylabel="min P3 vertical displacement [mm]", title="(a) vertical")
    ax[1].set(xlabel="number of cars", ylabel="max |P3 lateral displacement| [um]", title="(b) lateral")
    for a in ax:
        a.legend()
        a.grid(alpha=0.3)
    save(fig, "cme_fig13.png")

# keep the numbers of the parts not redone (e.g. the speed study when only
# hist and cars were run)
path = os.path.join(FIG, "cme_numbers.json")
if os.path.exists(path):
    with open(path) as f:
        old = json.load(f)
    old.update(NUM)
    NUM = old
with open(path, "w") as f:
    json.dump(NUM, f, indent=1, sort_keys=True)
print(json.dumps(NUM, indent=1, sort_keys=True))
