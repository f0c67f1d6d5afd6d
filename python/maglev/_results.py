"""Results of maglev runs and linear analyses, and reading runs from disk."""
import difflib
import fnmatch
import json
import os

import numpy as np


class Error(Exception):
    """An error of the maglev library: `status` is its key ("input_error",
    "levitation_lost", ...), the message says where and why."""

    def __init__(self, message, status="input_error"):
        super().__init__(message)
        self.status = status


class Signal(np.ndarray):
    """A recorded channel: a 1-D numpy array (SI units) with `name`, `unit`
    and `description`. Slices keep them; arithmetic gives plain arrays (the
    unit of a product is not the channel's)."""

    def __new__(cls, values, name="", unit="", description=""):
        obj = np.asarray(values, dtype=float).view(cls)
        obj.name, obj.unit, obj.description = name, unit, description
        return obj

    def __array_finalize__(self, obj):
        self.name = getattr(obj, "name", "")
        self.unit = getattr(obj, "unit", "")
        self.description = getattr(obj, "description", "")

    def __array_wrap__(self, out, context=None, *args):
        # ufunc results (a + b, np.abs(a), ...) are plain arrays; 0-d are scalars
        out = np.asarray(out)
        return out[()] if out.ndim == 0 else out


def _suggest(name, names):
    close = difflib.get_close_matches(name, names, n=1)
    return f" (did you mean '{close[0]}'?)" if close else ""


class Result:
    """The recorded channels of a run: `t` and `result[name]` are Signals
    (numpy arrays with unit), `channels` their names in order, `units` and
    `descriptions` dicts, `summary` the run's summary (the content of
    summary.json: status, message, solver statistics, warnings, and per
    channel min/max/rms), `status`, `ok`, `message` and `warnings` its main
    entries, `source` the directory or file it came from (None for a run in
    memory)."""

    def __init__(self, t, columns, names, units, descriptions=None, summary=None, source=None):
        self.t = Signal(t, "t", "s", "time")
        self._data = {}
        self.channels = list(names)
        self.units = dict(zip(names, units))
        self.descriptions = dict(zip(names, descriptions or [""] * len(names)))
        for k, n in enumerate(names):
            self._data[n] = Signal(columns[k], n, self.units[n], self.descriptions[n])
        self.summary = summary or {}
        self.source = source

    # mapping interface
    def __getitem__(self, name):
        if name == "t":
            return self.t
        try:
            return self._data[name]
        except KeyError:
            raise KeyError(f"no channel '{name}' in this result{_suggest(name, self.channels)}") from None

    def __contains__(self, name):
        return name == "t" or name in self._data

    def __iter__(self):
        return iter(self.channels)

    def __len__(self):
        return len(self.channels)

    def keys(self):
        return list(self.channels)

    def items(self):
        return [(n, self._data[n]) for n in self.channels]

    def __repr__(self):
        return (f"<maglev.Result {self.status}: {len(self.channels)} channels, "
                f"{len(self.t)} samples, t = {self.t[0] if len(self.t) else 0:g} .. "
                f"{self.t[-1] if len(self.t) else 0:g} s>")

    @property
    def status(self):
        return self.summary.get("status", "")

    @property
    def ok(self):
        return bool(self.summary.get("ok", False))

    @property
    def message(self):
        return self.summary.get("message", "")

    @property
    def warnings(self):
        return self.summary.get("warnings", [])

    def select(self, *patterns):
        """The names of the channels matching any of the glob patterns."""
        return [n for n in self.channels if any(fnmatch.fnmatchcase(n, p) for p in patterns)]

    def to_dataframe(self):
        """A pandas DataFrame, index t, one column per channel (needs pandas)."""
        import pandas as pd

        return pd.DataFrame({n: np.asarray(self._data[n]) for n in self.channels},
                            index=pd.Index(np.asarray(self.t), name="t"))


class Mode:
    """One mode of a linearised model: a real eigenvalue or a complex pair
    (`eigenvalue` with Im >= 0), `freq_hz`, `damping` ratio, time constant
    `tau` [s], and `dominant`: the states with the largest share of the
    eigenvector, [(state name, share |v_i|^2 / sum |v_k|^2), ...]."""

    def __init__(self, eigenvalue, freq_hz, damping, tau, dominant):
        self.eigenvalue = eigenvalue
        self.freq_hz = freq_hz
        self.damping = damping
        self.tau = tau
        self.dominant = dominant

    def __repr__(self):
        dom = ", ".join(f"{n} {s:.2f}" for n, s in self.dominant[:2])
        return (f"<mode {self.eigenvalue.real:.6g}{self.eigenvalue.imag:+.6g}j: "
                f"{self.freq_hz:.6g} Hz, damping {self.damping:.4g}; {dom}>")


class Linear:
    """A model linearised about its equilibrium: x' = A x + B u, y = C x + D u.
    `B`, `C`, `D`, `inputs`, `input_units` and `outputs` are filled when
    Model.linear() was given inputs or outputs, else None. `A` (n x n), `states` (names), `x0` (the
    equilibrium state), `eigenvalues` (complex, n), `vectors` (n x n right
    eigenvectors, columns), `modes` (Mode list sorted as asked), `stable`,
    `unstable` (eigenvalues with Re > tol), `tol` = 1e-8 (1 + max |lambda|)
    as in `maglev linear`, `equilibrium` (method, iterations, residual)."""

    def __init__(self, A, states, x0, eigenvalues, vectors, modes, equilibrium):
        self.A = A
        self.B = self.C = self.D = None
        self.inputs = self.outputs = self.input_units = None
        self.states = states
        self.x0 = x0
        self.eigenvalues = eigenvalues
        self.vectors = vectors
        self.modes = modes
        self.equilibrium = equilibrium
        mx = float(np.max(np.abs(eigenvalues))) if len(eigenvalues) else 0.0
        self.tol = 1e-8 * (1 + mx)
        self.unstable = eigenvalues[eigenvalues.real > self.tol]
        self.stable = len(self.unstable) == 0

    @property
    def max_real(self):
        """The largest real part of the eigenvalues, 1/s."""
        return float(np.max(self.eigenvalues.real)) if len(self.eigenvalues) else float("nan")

    def __repr__(self):
        return (f"<maglev.Linear {len(self.states)} states, {len(self.modes)} modes, "
                f"largest real part {self.max_real:.6g} 1/s: {'stable' if self.stable else 'UNSTABLE'}>")


# ---------------------------------------------------------------- reading

_FILES = (("csv", "timeseries.csv"), ("hdf5", "timeseries.h5"), ("mat", "timeseries.mat"))


def _split_header(cell):
    """'frame.z[m]' -> ('frame.z', 'm')"""
    cell = cell.strip()
    if cell.endswith("]") and "[" in cell:
        i = cell.rindex("[")
        return cell[:i], cell[i + 1:-1]
    return cell, ""


def read_csv(path):
    """(names, units, t, columns) of a timeseries.csv (header name[unit])."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().rstrip("\r\n").split(",")
        data = np.loadtxt(f, delimiter=",", ndmin=2) if header else np.zeros((0, 0))
    cells = [_split_header(c) for c in header]
    if data.size == 0:
        data = np.zeros((0, len(cells)))
    return [c[0] for c in cells[1:]], [c[1] for c in cells[1:]], data[:, 0], data[:, 1:].T


def _read_h5(path):
    import h5py

    with h5py.File(path, "r") as f:
        names = [n.decode() if isinstance(n, bytes) else n for n in f["channel_names"][()]]
        t = f["t"][()]
        cols, units, desc = [], [], []
        for n in names:
            d = f["channels"][n.replace("/", "_")]
            cols.append(d[()])
            units.append(_text(d.attrs.get("unit", "")))
            desc.append(_text(d.attrs.get("description", "")))
        summary = _text(f["metadata/summary_json"][()]) if "metadata/summary_json" in f else ""
    return names, units, desc, t, cols, json.loads(summary) if summary.strip() else None


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def _read_mat(path):
    import scipy.io

    m = scipy.io.loadmat(path, squeeze_me=True, struct_as_record=False, chars_as_strings=True)
    names = [str(s) for s in np.atleast_1d(m["channels"])]
    paths = [str(s) for s in np.atleast_1d(m["channel_vars"])]
    units = [str(s) for s in np.atleast_1d(m["channel_units"])]
    desc = [str(s) for s in np.atleast_1d(m["channel_descriptions"])]
    cols = []
    for p in paths:
        parts = p.split(".")
        v = m[parts[0]]
        for q in parts[1:]:
            v = getattr(v, q)
        cols.append(np.atleast_1d(np.asarray(v, dtype=float)))
    summary = str(m.get("summary_json", "") or "")
    return (names, units, desc, np.atleast_1d(np.asarray(m["t"], dtype=float)), cols,
            json.loads(summary) if summary.strip() else None)


def read(path, format=None):
    """Read a run written by `maglev run` or `maglev sweep` (or Model.run with
    out=): `path` is its directory (timeseries.csv, else .h5, else .mat, or
    the one of `format`: "csv", "hdf5", "mat") or one of those files. Returns
    a Result; its summary is summary.json next to the file (or the copy inside
    the HDF5/MAT file). The HDF5 reader needs h5py, the MAT reader scipy."""
    path = os.fspath(path)
    if os.path.isdir(path):
        files = [(k, os.path.join(path, f)) for k, f in _FILES if format in (None, k)]
        found = [(k, f) for k, f in files if os.path.isfile(f)]
        if not found:
            want = format or "csv, hdf5 or mat"
            raise Error(f"{path}: no timeseries file ({want}) in this directory")
        kind, file = found[0]
    elif os.path.isfile(path):
        file = path
        kind = format or ("hdf5" if path.endswith((".h5", ".hdf5")) else
                          "mat" if path.endswith(".mat") else "csv")
    else:
        raise Error(f"{path}: no such run directory or file")
    summary = None
    if kind == "csv":
        names, units, t, cols = read_csv(file)
        desc = None
    elif kind == "hdf5":
        names, units, desc, t, cols, summary = _read_h5(file)
    elif kind == "mat":
        names, units, desc, t, cols, summary = _read_mat(file)
    else:
        raise Error(f"unknown format '{kind}' (csv, hdf5 or mat)")
    sj = os.path.join(os.path.dirname(file), "summary.json")
    if os.path.isfile(sj):
        with open(sj, encoding="utf-8") as f:
            summary = json.load(f)
    return Result(t, cols, names, units, desc, summary, source=file)
