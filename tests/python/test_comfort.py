"""Comfort points from Python (tests/data/models/comfort_points.yaml): the
indices in Result.summary["comfort"] against a second method written here
from the standards' formulas, independent of the C meters: the r.m.s. and
peak of the recorded channel (numpy), and the ISO 2631-1 Wk-weighted
r.m.s. by the spectral method (FFT of the recorded centre.az weighted with
|Wk(j 2 pi f)| of ISO 2631-1:1997 Annex A, Table A.2); and the same
summary written to summary.json by out=."""
import json
import math
import os

import numpy as np

import maglev
from mgcheck import SRC, check_rel, check_true

MODEL = os.path.join(SRC, "tests", "data", "models", "comfort_points.yaml")


def wk_mag(f):
    """|Wk| of ISO 2631-1:1997 Annex A (Table A.2: band limits 0.4 / 100 Hz,
    a-v transition f3 = f4 = 12.5 Hz, Q4 = 0.63, upward step f5 = 2.37 Hz,
    Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91)."""
    s = 2j * math.pi * np.asarray(f, dtype=float)
    w1, w2, w3, w4, w5, w6 = (2 * math.pi * x for x in (0.4, 100, 12.5, 12.5, 2.37, 3.35))
    q4, q5, q6 = 0.63, 0.91, 0.91
    hl = 1 / (1 + math.sqrt(2) * w1 / s + (w1 / s) ** 2)
    hh = 1 / (1 + math.sqrt(2) * s / w2 + (s / w2) ** 2)
    ht = (1 + s / w3) / (1 + s / (q4 * w4) + (s / w4) ** 2)
    hs = (s**2 + s * w5 / q5 + w5**2) / (s**2 + s * w6 / q6 + w6**2)  # (f5/f6)^2 at low f
    return np.abs(hl * hh * ht * hs)


def test_comfort_points_summary(tmp_path):
    m = maglev.load(MODEL)
    r = m.run(channels=["centre.*", "floor.*"], out=tmp_path / "run")
    check_true("run ok", r.ok)
    c = r.summary["comfort"]
    check_true("both points in the summary", set(c["points"]) == {"floor", "centre"})
    settle = c["settle_s"]
    az = r["centre.az"][r.t >= settle - 1e-9]
    p = c["points"]["centre"]
    check_rel("rms_z = r.m.s. of centre.az after settle (numpy)", p["rms_z"],
              float(np.sqrt(np.mean(az**2))), 1e-9)
    check_rel("peak_z = max |centre.az| after settle", p["peak_z"], float(np.max(np.abs(az))), 1e-9)  # JSON keeps 10 digits
    fs = c["rate_hz"]
    x = np.fft.rfft(az - az.mean())
    f = np.fft.rfftfreq(len(az), 1 / fs)
    w = np.ones_like(f)
    w[1:] = wk_mag(f[1:])
    # Parseval: mean square = 2 sum_k>0 |X_k|^2 / n^2 (no Nyquist bin for odd n)
    aw = math.sqrt(2 * float(np.sum(np.abs(x[1:] * w[1:]) ** 2))) / len(az)
    check_rel("aw_z (Wk filter) vs Wk-weighted spectrum of the record", p["aw_z"], aw, 5e-3)
    with open(tmp_path / "run" / "summary.json") as fh:
        js = json.load(fh)
    check_rel("summary.json has the same aw_z", js["comfort"]["points"]["centre"]["aw_z"], p["aw_z"],
              1e-9)
    check_rel("summary.json has the same wz_z", js["comfort"]["points"]["floor"]["wz_z"],
              c["points"]["floor"]["wz_z"], 1e-9)
