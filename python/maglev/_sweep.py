"""Sweeps of `maglev sweep` from disk, and the statistics over realisations
(the library's mgu_sample_stats / mgu_wilson_interval: the numbers of
sweep_stats.csv and sweep_exceed.csv)."""
import csv
import math
import os

import numpy as np

from ._maglev import ffi, lib
from ._results import Error

_ERRSZ = 1024


def sample_stats(values, confidence=0.95, percentiles=(5, 50, 95)):
    """Statistics of a sample of realisations (NaN/Inf left out): a dict with
    n, mean, std (divisor n - 1), mean_lo, mean_hi (Student-t interval of the
    mean at `confidence`), min, max, and "p<P>" for each percentile (linear
    interpolation, Hyndman & Fan type 7), as `maglev sweep` writes them."""
    x = np.ascontiguousarray(values, dtype=float).ravel()
    pct = np.ascontiguousarray(percentiles, dtype=float).ravel()
    work = np.empty(max(len(x), 1))
    q = np.empty(max(len(pct), 1))
    s = ffi.new("mgpySampleStats*")
    err = ffi.new("char[]", _ERRSZ)
    rc = lib.mgpy_sample_stats(ffi.from_buffer("double[]", x), len(x), confidence, len(pct),
                               ffi.from_buffer("double[]", pct), ffi.from_buffer("double[]", work), s,
                               ffi.from_buffer("double[]", q), err, _ERRSZ)
    if rc != 0:
        raise Error(ffi.string(err).decode())
    out = {k: getattr(s, k) for k in ("n", "mean", "std", "mean_lo", "mean_hi", "min", "max")}
    for p, v in zip(pct, q):
        out["p%g" % p] = float(v)
    return out


def wilson(k, n, confidence=0.95):
    """(p, lo, hi): p = k/n and its Wilson score interval at `confidence`."""
    p, lo, hi = ffi.new("double*"), ffi.new("double*"), ffi.new("double*")
    err = ffi.new("char[]", _ERRSZ)
    if lib.mgu_wilson_interval(int(k), int(n), confidence, p, lo, hi, err, _ERRSZ) != 0:
        raise Error(ffi.string(err).decode())
    return p[0], lo[0], hi[0]


def _read_csv(path):
    """{column: numpy array (numbers) or list (strings)} in column order."""
    if not os.path.exists(path):
        return {}
    rows = list(csv.reader(open(path, newline="")))
    if not rows:
        return {}
    cols = {}
    for j, name in enumerate(rows[0]):
        cells = [r[j] if j < len(r) else "" for r in rows[1:]]
        try:
            cols[name] = np.array([float(c) for c in cells])
        except ValueError:
            cols[name] = cells
    return cols


class Sweep:
    """A sweep directory of `maglev sweep`: `table` (sweep.csv: run, the
    varied parameters, status, the metrics, message), `stats`
    (sweep_stats.csv, with --seeds), `exceed` (sweep_exceed.csv, with
    --limit), `timing` (sweep_timing.csv), each a dict of columns (numpy
    arrays for numbers, lists for strings), and `run(k)`: maglev.read of
    DIR/run_<k>. `format="hdf5"` reads the tables from sweep.h5 instead."""

    def __init__(self, path, format=None):
        self.path = path
        if format == "hdf5":
            import h5py
            with h5py.File(os.path.join(path, "sweep.h5"), "r") as f:
                def grp(g):
                    if g not in f:
                        return {}
                    out = {}
                    for key, d in f[g].items():
                        v = d[()]
                        name = d.attrs.get("name", key)
                        name = name.decode() if isinstance(name, bytes) else name
                        out[name] = [x.decode() for x in v] if v.dtype.kind in "OS" else np.asarray(v, float)
                    return out
                self.table, self.stats, self.exceed = grp("sweep"), grp("stats"), grp("exceed")
        elif format in (None, "csv"):
            self.table = _read_csv(os.path.join(path, "sweep.csv"))
            self.stats = _read_csv(os.path.join(path, "sweep_stats.csv"))
            self.exceed = _read_csv(os.path.join(path, "sweep_exceed.csv"))
        else:
            raise Error(f"format {format!r}: csv or hdf5")
        if not self.table:
            raise Error(f"{path}: no sweep.csv (not a maglev sweep directory)", "io_error")
        self.timing = _read_csv(os.path.join(path, "sweep_timing.csv"))
        names = list(self.table)
        i = names.index("status")
        self.parameters = names[1:i]
        self.metrics = names[i + 1:-1]

    def __len__(self):
        return len(self.table["run"])

    def run(self, k):
        from ._results import read
        return read(os.path.join(self.path, "run_%d" % k))

    def stat(self, metric, column="mean"):
        """The column of sweep_stats.csv for one metric, over the points."""
        sel = [i for i, m in enumerate(self.stats.get("metric", [])) if m == metric]
        if not sel:
            raise Error(f"no statistics of metric {metric!r} (metrics: {', '.join(self.metrics)})")
        return np.asarray(self.stats[column])[sel]


def read_sweep(path, format=None):
    """Read a `maglev sweep` directory (see Sweep)."""
    return Sweep(path, format)
