"""SciPy peer of a bench/peers case: integrate the case's model with
scipy.integrate.solve_ivp and write OUT/timeseries.csv (maglev's header
style `name[unit]`: t, the compared channels, then every state) and
OUT/stats.json.

  python3 peer.py CASE METHOD OUT [--rtol R --atol A] [--structure DIR]
  python3 peer.py CASE --export-mat FILE [--structure DIR]   (data for Octave)

METHOD is a solve_ivp method (BDF, LSODA, RK45, DOP853, Radau). Default
tolerances and max_step: the model file's `solver:` section (cases.py)."""

import argparse
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

import numpy as np  # noqa: E402

import cases  # noqa: E402


def write_csv(path, t, cols):
    """cols: list of (header, values); %.10g like maglev's recorder."""
    names = ["t[s]"] + [h for h, _ in cols]
    data = np.column_stack([t] + [v for _, v in cols])
    with open(path + ".tmp", "w") as f:
        f.write(",".join(names) + "\n")
        np.savetxt(f, data, fmt="%.10g", delimiter=",")
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("method", nargs="?")
    ap.add_argument("out", nargs="?")
    ap.add_argument("--rtol", type=float)
    ap.add_argument("--atol", type=float)
    ap.add_argument("--structure")
    ap.add_argument("--export-mat")
    a = ap.parse_args()
    c = cases.CASES[a.case]
    m = cases.build(a.case, a.structure)
    if a.export_mat:
        from scipy.io import savemat
        d = dict(m.data)
        d.update(x0=m.x0, family=m.family, duration=c["duration"], rate=float(c["rate"]),
                 rtol=c["rtol"], atol=c["atol"], max_step=c["max_step"],
                 tout=np.array(cases.sample_times(c["duration"], c["rate"])),
                 ch_names=np.array(list(c["channels"]), dtype=object),
                 ch_keys=np.array(list(c["channels"].values()), dtype=object))
        if "out_names" in d:
            d["out_names"] = np.array(d["out_names"], dtype=object)
        savemat(a.export_mat, d, oned_as="column")
        return 0
    from scipy.integrate import solve_ivp
    rtol = a.rtol or c["rtol"]
    atol = a.atol or c["atol"]
    t_eval = np.array(cases.sample_times(c["duration"], c["rate"]))
    t0 = time.perf_counter()
    sol = solve_ivp(m.rhs, (0.0, c["duration"]), m.x0, method=a.method, t_eval=t_eval,
                    rtol=rtol, atol=atol, max_step=c["max_step"] or np.inf)
    wall = time.perf_counter() - t0
    os.makedirs(a.out, exist_ok=True)
    stats = dict(case=a.case, method=a.method, rtol=rtol, atol=atol, status=int(sol.status),
                 message=sol.message, nfev=int(sol.nfev), njev=int(sol.njev), nlu=int(sol.nlu),
                 solve_wall_s=wall, rows=int(sol.t.size))
    if sol.status != 0:
        json.dump(stats, open(os.path.join(a.out, "stats.json"), "w"), indent=1)
        print(f"peer {a.case} {a.method}: {sol.message}", file=sys.stderr)
        return 4
    t1 = time.perf_counter()
    ch = m.channels(sol.t, sol.y)
    cols = [(f"{mg}[-]", ch[key]) for mg, key in c["channels"].items()]
    cols += [(f"x{i}[-]", sol.y[i]) for i in range(sol.y.shape[0])]
    write_csv(os.path.join(a.out, "timeseries.csv"), sol.t, cols)
    stats["write_wall_s"] = time.perf_counter() - t1
    json.dump(stats, open(os.path.join(a.out, "stats.json"), "w"), indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
