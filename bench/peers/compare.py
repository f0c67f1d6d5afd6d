"""Agreement of a peer's trajectories with maglev's (bench/peers).

For each compared channel: e = max_t |peer(t) - maglev(t)| / P with the
peak of the response P = max_t |maglev(t) - maglev(0)| (the excursion from
the initial value, so that a static offset such as the nominal gap or
current does not dilute the criterion). The sample times must be the same.

  python3 compare.py CASE MAGLEV_DIR PEER_DIR"""

import os
import sys

import numpy as np

CRITERION = 1e-5


def read_csv(path):
    with open(path) as f:
        head = f.readline().strip().split(",")
    names = [h[:h.index("[")] if "[" in h else h for h in head]
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}


def agreement(maglev_dir, peer_dir, channels):
    """{channel: (error / peak, error, peak)}; raises ValueError if the sample
    times differ or a channel is missing."""
    a = read_csv(os.path.join(maglev_dir, "timeseries.csv"))
    b = read_csv(os.path.join(peer_dir, "timeseries.csv"))
    if a["t"].size != b["t"].size or np.max(np.abs(a["t"] - b["t"])) > 1e-9:
        raise ValueError(f"sample times differ: {a['t'].size} maglev rows, {b['t'].size} peer rows")
    out = {}
    for ch in channels:
        x, y = a[ch], b[ch]
        peak = np.max(np.abs(x - x[0]))
        err = np.max(np.abs(y - x))
        out[ch] = (err / peak if peak > 0 else np.inf, err, peak)
    return out


def main():
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import cases
    c = cases.CASES[sys.argv[1]]
    res = agreement(sys.argv[2], sys.argv[3], list(c["channels"]))
    worst = 0
    for ch, (rel, err, peak) in res.items():
        print(f"{ch:32s} max|diff| {err:.3e}  peak {peak:.3e}  ratio {rel:.2e}")
        worst = max(worst, rel)
    print(f"worst {worst:.2e} ({'PASS' if worst < CRITERION else 'FAIL'} < {CRITERION:g})")
    return 0 if worst < CRITERION else 1


if __name__ == "__main__":
    sys.exit(main())
