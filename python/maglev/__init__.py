"""maglev: maglev vehicle-guideway dynamics from Python (docs/python.md).

    import maglev
    m = maglev.load("models/um/bogie_6dof.yaml", set={"Ul_v": 250})
    print(m.check()["total_mass"])          # sizes, masses, static loads
    r = m.run(duration=2.0, rate=500)       # every recorded channel as a numpy array
    r["frame.z"], r["frame.z"].unit, r.summary["status"]
    lin = m.linear()                        # A, eigenvalues, modes
    r2 = maglev.read("out/bogie_6dof")      # a run written by `maglev run` (CSV, HDF5, MAT)
    sw = maglev.read_sweep("out/study")     # `maglev sweep`: table, stats, exceed
    maglev.sample_stats([...]), maglev.wilson(k, n)   # statistics over realisations

The model runs in the C library (libmaglev, through cffi); results are
numpy arrays in SI units.
"""
from ._model import Model, load
from ._results import Error, Linear, Mode, Result, Signal, read
from ._sweep import Sweep, read_sweep, sample_stats, wilson

__all__ = ["Error", "Linear", "Mode", "Model", "Result", "Signal", "Sweep", "load", "read",
           "read_sweep", "sample_stats", "wilson"]
__version__ = "0.1.0"
