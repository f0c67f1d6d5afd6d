"""A maglev model in Python: load, edit parameters, check, run, linearise."""
import collections
import fnmatch
import json
import math
import os

import numpy as np

from ._maglev import ffi, lib
from ._results import Error, Linear, Mode, Result

MG_OK = 0
MG_ERR_INPUT = -1
_ERRSZ = 4096
_EQUILIBRIUM = {"auto": 0, "newton": 1, "integrate": 2, "none": 3}
_SORT = {"freq": 0, "real": 1, "damping": 2}
CHECK_LINEAR_MAX_STATES = 600  # as `maglev check`: dense O(n^3) above it

Channel = collections.namedtuple("Channel", "name unit description")


class Report(dict):
    """A dict whose keys are also attributes (report.total_mass)."""

    def __getattr__(self, key):
        try:
            return self[key]
        except KeyError:
            raise AttributeError(key) from None


def _err(buf):
    return ffi.string(buf).decode("utf-8", "replace")


def _str(p):
    return ffi.string(p).decode("utf-8", "replace") if p != ffi.NULL else ""


def _set_entry(name, value):
    """'name=value' for mg_spec_load: numbers exactly (repr), strings as
    expressions of the model's parameters."""
    if isinstance(value, bool):
        value = int(value)
    if isinstance(value, (int, float, np.integer, np.floating)):
        v = float(value)
        if not math.isfinite(v):
            raise Error(f"set: {name}: {value} is not finite")
        text = repr(v)
    else:
        text = str(value)
    if not name or "=" in name:
        raise Error(f"set: bad parameter name '{name}'")
    return f"{name}={text}"


def load(path, set=None):
    """Load and compile a model file; `set` overrides entries of its
    `parameters` section ({"Ul_v": 250, "z0": "-2*s0_l"}: numbers or
    expressions of the other parameters). Raises maglev.Error with
    `file:line:column: key: message` on invalid input."""
    return Model(path, set)


class Model:
    """A compiled model (the C library's mgModel). `parameters` are the
    evaluated model-file parameters, `sizes` the counts `maglev check`
    prints; set() changes parameters (and recompiles), run() simulates,
    linear() linearises, check() validates, channels() lists the outputs."""

    def __init__(self, path, set=None):
        self.path = os.fspath(path)
        self._set = {}
        self._spec = None
        self._m = None
        self._compile(dict(set or {}))

    # --- loading and editing

    def _compile(self, values):
        """Load the spec with the overrides `values` and compile it; on failure
        the model stays as it was. (Today every change reloads the file with
        the whole set list; once the library has mg_spec_set, the spec is
        loaded once and each change is applied to it before recompiling.)"""
        err = ffi.new("char[]", _ERRSZ)
        entries = [_set_entry(k, v).encode() for k, v in values.items()]
        keep = [ffi.new("char[]", e) for e in entries]
        arr = ffi.new("const char*[]", keep) if keep else ffi.NULL
        spec = lib.mg_spec_load(self.path.encode(), len(keep), arr, err, _ERRSZ)
        if spec == ffi.NULL:
            raise Error(_err(err))
        spec = ffi.gc(spec, lib.mg_spec_free)
        m = lib.mg_compile(spec, err, _ERRSZ)
        if m == ffi.NULL:
            raise Error(_err(err))
        m = ffi.gc(m, lib.mg_model_free)
        self._spec, self._m, self._set = spec, m, dict(values)
        z = ffi.new("mgpySizes*")
        lib.mgpy_sizes(m, z)
        self._z = z

    def set(self, values=None, **kw):
        """Change model-file parameters ({"Ul_v": 240} or Ul_v=240; numbers or
        expressions) and recompile. Returns the model (m.set(Ul_v=240).run()).
        Raises maglev.Error (unknown parameter, invalid model), leaving the
        model unchanged."""
        new = dict(self._set)
        new.update(values or {})
        new.update(kw)
        self._compile(new)
        return self

    def copy(self, set=None):
        """A new Model of the same file with this one's overrides plus `set`."""
        v = dict(self._set)
        v.update(set or {})
        return Model(self.path, v)

    @property
    def overrides(self):
        """The parameter overrides in effect (the `set` of load and set())."""
        return dict(self._set)

    @property
    def file(self):
        return _str(lib.mgpy_file(self._m))

    @property
    def parameters(self):
        """The evaluated model-file parameters, {name: value}, in file order."""
        return {_str(lib.mgpy_param_name(self._m, p)): lib.mgpy_param_value(self._m, p)
                for p in range(self._z.nparam)}

    @property
    def sizes(self):
        z = self._z
        return Report(bodies=z.nbody, independent_bodies=z.nroot, dof=z.ndof, states=z.nx,
                      magnet_states=z.nmag_states, sensor_states=2 * z.nsensor,
                      structure_states=z.nstructure_states, structure_unknowns=z.nsd,
                      magnet_units=z.nmag, magnet_points=z.nmagpt, contacts=z.ncontact,
                      contact_points=z.ncpt, vehicles=z.nvehicle, channels=z.nchan)

    @property
    def states(self):
        """The names of the state vector's entries."""
        return [_str(lib.mgpy_state_name(self._m, i)) for i in range(self._z.nx)]

    @property
    def duration(self):
        return self._z.duration

    @property
    def rate(self):
        return self._z.rate

    def __repr__(self):
        return (f"<maglev.Model {self.path}: {self._z.nbody} bodies, {self._z.nx} states, "
                f"{self._z.nchan} channels>")

    # --- channels

    def _channel_names(self):
        return [_str(lib.mgpy_chan_name(self._m, k)) for k in range(self._z.nchan)]

    def _select(self, patterns):
        """Channel indices matching any pattern; an error naming each pattern
        that matches nothing."""
        names = self._channel_names()
        for p in patterns:
            if not any(fnmatch.fnmatchcase(n, p) for n in names):
                s = lib.mg_channel_suggest(self._m, p.encode())
                hint = f" (did you mean '{_str(s)}'?)" if s != ffi.NULL else ""
                raise Error(f"{self.path}: channel pattern '{p}' matches no channel{hint}; "
                            f"Model.channels() lists the {len(names)} channels")
        keep = [ffi.new("char[]", p.encode()) for p in patterns]
        sel = ffi.new("int[]", max(self._z.nchan, 1))
        n = lib.mg_channels_select(self._m, len(keep), ffi.new("const char*[]", keep) if keep else ffi.NULL, sel)
        return [sel[i] for i in range(n)]

    def channels(self, *patterns):
        """The output channels (all, or those matching glob patterns) as
        (name, unit, description) tuples."""
        idx = self._select(patterns) if patterns else range(self._z.nchan)
        buf = ffi.new("char[]", 1024)
        out = []
        for k in idx:
            lib.mg_channel_describe(self._m, k, buf, 1024)
            out.append(Channel(_str(lib.mgpy_chan_name(self._m, k)),
                               _str(lib.mgpy_chan_unit(self._m, k)), _str(buf)))
        return out

    # --- check

    def check(self, linear=True):
        """What `maglev check` prints, as data: sizes, total mass and weight,
        the static equilibrium of the mechanics and the static load of every
        magnet point and contact point, and (linear=True, up to 600 states) the
        linear analysis summary: eigenvalue count, largest real part, stable,
        number of eigenvalues at 0."""
        z = self._z
        pts = ffi.new("mgpyPoint[]", max(z.nmagpt, 1))
        cts = ffi.new("mgpyContact[]", max(z.ncpt, 1))
        eq = ffi.new("mgpyEq*")
        if lib.mgpy_static_loads(self._m, eq, pts, cts):
            raise Error("out of memory", "memory_error")
        mass = lib.mg_model_total_mass(self._m)
        mags = [Report(point=_str(p.name), unit=_str(p.unit), model=_str(p.model), F0=p.F0,
                       static=p.force, vertical=p.vertical, gap=p.gap, enabled=bool(p.enabled))
                for p in (pts[i] for i in range(z.nmagpt))]
        rep = Report(model=self.path, sizes=self.sizes, total_mass=mass, weight=mass * z.gravity,
                     static_equilibrium=Report(converged=eq.status == MG_OK,
                                               status=_str(lib.mg_status_key(eq.status)),
                                               iterations=eq.iterations, residual=eq.residual),
                     magnet_loads=mags, vertical_sum=sum(p.vertical for p in mags),
                     contact_loads=[Report(name=_str(cts[k].name), N=cts[k].N) for k in range(z.ncpt)])
        if not linear:
            return rep
        if z.nx > CHECK_LINEAR_MAX_STATES:
            rep["linear"] = Report(skipped=f"{z.nx} states > {CHECK_LINEAR_MAX_STATES}; use Model.linear()")
            return rep
        try:
            lin = self.linear(equilibrium="newton", sort="real")
        except Error as e:
            rep["linear"] = Report(skipped=str(e))
            return rep
        ev = lin.eigenvalues
        rep["linear"] = Report(eigenvalues=len(ev), max_real=lin.max_real, stable=lin.stable,
                               unstable=list(lin.unstable),
                               zero_eigenvalues=int(np.sum(np.abs(ev) <= lin.tol)),
                               partitioned_structure_excluded=bool(z.partitioned))
        return rep

    # --- run

    def run(self, duration=None, rate=None, channels=None, out=None, format=None):
        """Simulate from the initial state over [0, duration] s with output at
        `rate` Hz (default: the scenario's). `channels`: glob patterns of the
        channels to record (default: the scenario's output patterns, else all;
        "*" for all). `out`: also write the run directory of `maglev run`
        (timeseries.csv and summary.json, or `format` "hdf5", "mat",
        "csv,hdf5", ...). Returns a Result; a run that fails (levitation
        lost, solver failure) returns its samples up to the failure with
        result.ok False and the status and message in result.summary."""
        z = self._z
        if channels is None:
            pats = [_str(lib.mgpy_pattern(self._m, i)) for i in range(z.npattern)]
        elif isinstance(channels, str):
            pats = [channels]
        else:
            pats = list(channels)
        sel = self._select(pats) if pats else list(range(z.nchan))
        mask = 0
        if format is not None:
            if out is None:
                raise Error("run: format= needs out= (the directory to write)")
            m = ffi.new("unsigned*")
            err = ffi.new("char[]", 256)
            if lib.mg_format_parse(format.encode(), m, err, 256):
                raise Error(f"run: format: {_err(err)}")
            mask = m[0]
            if mask & ~lib.mg_format_available():
                raise Error(f"run: format {format}: this maglev was built without it")
        if duration is not None and not (duration > 0 and math.isfinite(duration)):
            raise Error(f"run: duration must be a number > 0 (got {duration})")
        if rate is not None and not (rate > 0 and math.isfinite(rate)):
            raise Error(f"run: rate must be a number > 0 (got {rate})")
        err = ffi.new("char[]", _ERRSZ)
        csel = ffi.new("int[]", sel)
        outdir = os.fspath(out).encode() if out is not None else ffi.NULL
        run = lib.mgpy_run_create(self._m, len(sel), csel, outdir, mask, err, _ERRSZ)
        if run == ffi.NULL:
            raise Error(_err(err), "memory_error")
        run = ffi.gc(run, lib.mgpy_run_free)
        st = ffi.new("mgpyStats*")
        io = ffi.new("int*")
        status = lib.mgpy_run(run, duration or 0.0, rate or 0.0, st, io, err, _ERRSZ)
        msg = _err(err)
        if io[0]:
            raise Error(msg, "io_error")
        if status == MG_ERR_INPUT and lib.mgpy_run_rows(run) == 0:
            raise Error(f"run: {msg}")
        rows = lib.mgpy_run_rows(run)
        ncol = len(sel) + 1
        data = np.frombuffer(ffi.buffer(lib.mgpy_run_data(run), rows * ncol * 8), dtype=np.float64)
        data = data.reshape(rows, ncol).T.copy() if rows else np.zeros((ncol, 0))
        names = [_str(lib.mgpy_chan_name(self._m, k)) for k in sel]
        units = [_str(lib.mgpy_chan_unit(self._m, k)) for k in sel]
        buf = ffi.new("char[]", 1024)
        desc = []
        for k in sel:
            lib.mg_channel_describe(self._m, k, buf, 1024)
            desc.append(_str(buf))
        summary = self._summary(status, msg, st, run, names, units, data, rows)
        return Result(data[0], data[1:], names, units, desc, summary, source=os.fspath(out) if out else None)

    def _summary(self, status, msg, st, run, names, units, data, rows):
        """The content of summary.json for a run in memory."""
        z = self._z
        w = ffi.new("mgpyWarning[]", 16)
        nw = min(lib.mgpy_run_warnings(run, w, 16), 16)
        warnings = [dict(kind=_str(w[i].key), text=_str(w[i].text), count=w[i].count,
                         t_first=w[i].t_first, t_last=w[i].t_last, element=_str(w[i].element),
                         value=w[i].value) for i in range(nw)]
        chans = {}
        t = data[0]
        for j, n in enumerate(names):
            v = data[j + 1]
            if rows:
                imn, imx = int(np.argmin(v)), int(np.argmax(v))
                chans[n] = dict(unit=units[j], min=float(v[imn]), max=float(v[imx]),
                                rms=float(np.sqrt(np.mean(v * v))), t_min=float(t[imn]),
                                t_max=float(t[imx]))
            else:
                chans[n] = dict(unit=units[j], min=None, max=None, rms=None, t_min=0.0, t_max=0.0)
        s = dict(model=self.path, status=_str(lib.mg_status_key(status)), ok=status >= 0,
                 message=msg, t_end=st.t_end, rows=rows, wall_time_s=st.wall, states=z.nx,
                 dof=z.ndof,
                 solver=dict(steps=st.steps, rhs_evals=st.rhs_evals, jac_evals=st.jac_evals,
                             lin_setups=st.lin_setups, err_test_fails=st.err_fails,
                             nonlin_iters=st.nonlin_iters, nonlin_conv_fails=st.nonlin_fails,
                             roots=st.roots, last_step=st.last_step),
                 warnings=warnings, channels=chans)
        cj = _str(lib.mgpy_run_comfort_json(run))
        if cj:  # the comfort points' indices, as in summary.json (docs/comfort.md)
            s["comfort"] = json.loads("{" + cj + "}")["comfort"]
        if st.cpl_steps > 0:
            s["coupling"] = dict(method="partitioned", steps=st.cpl_steps, iterations=st.cpl_iters,
                                 iterations_max=st.cpl_iters_max, residual_max_m=st.cpl_res_max,
                                 nonconverged_steps=st.cpl_nonconv)
        return s

    # --- linear analysis

    def linear(self, equilibrium="auto", sort="freq", inputs=None, outputs=None):
        """Equilibrium (auto: Newton, then integration at v = 0 if Newton
        fails; newton; integrate; none: the initial state) and linearisation
        of the full state equations about it, as `maglev linear`: returns a
        Linear with A, the states, eigenvalues, eigenvectors and the mode
        table (sort: freq, real or damping). With `inputs` and/or `outputs`
        (glob patterns, as `maglev linear --inputs/--outputs`: POINT.lev,
        POINT.lev_rate, BODY.fy, POINT.gap_ref, ...; any channel) also B, C,
        D and the input and output names (docs/linear-analysis.md). Raises
        maglev.Error when the equilibrium, the linearisation or a pattern
        fails."""
        if equilibrium not in _EQUILIBRIUM:
            raise Error(f"linear: equilibrium must be one of {', '.join(_EQUILIBRIUM)}")
        if sort not in _SORT:
            raise Error(f"linear: sort must be one of {', '.join(_SORT)}")
        n = self._z.nx
        Ab = np.zeros(n * n)  # column-major A[i + j n] = a_ij
        x = np.zeros(n)
        eq = ffi.new("mgpyEq*")
        msg = ffi.new("char[]", _ERRSZ)
        st = lib.mgpy_linearize(self._m, _EQUILIBRIUM[equilibrium], ffi.from_buffer("double[]", Ab),
                                ffi.from_buffer("double[]", x), eq, msg, _ERRSZ)
        if st != MG_OK:
            raise Error(f"linear: equilibrium ({equilibrium}): {_str(lib.mg_strerror(st))}: {_err(msg)}",
                        _str(lib.mg_status_key(st)))
        modes = ffi.new("mgpyMode[]", max(n, 1))
        nmodes = ffi.new("int*")
        wr, wi = np.zeros(n), np.zeros(n)
        vb = np.zeros(n * n)
        st = lib.mgpy_modes(n, ffi.from_buffer("double[]", Ab), _SORT[sort], modes, nmodes,
                            ffi.from_buffer("double[]", wr), ffi.from_buffer("double[]", wi),
                            ffi.from_buffer("double[]", vb))
        if st != MG_OK:
            raise Error(f"linear: eigenvalues: {_str(lib.mg_strerror(st))}", _str(lib.mg_status_key(st)))
        A = Ab.reshape((n, n), order="F")
        vr = vb.reshape((n, n), order="F")
        ev = wr + 1j * wi
        V = vr.astype(complex)
        j = 0
        while j < n:  # LAPACK dgeev layout: a pair j, j+1 is vr[:, j] +- i vr[:, j+1]
            if wi[j] != 0 and j + 1 < n:
                V[:, j] = vr[:, j] + 1j * vr[:, j + 1]
                V[:, j + 1] = vr[:, j] - 1j * vr[:, j + 1]
                j += 2
            else:
                j += 1
        names = self.states
        ml = []
        for k in range(nmodes[0]):
            md = modes[k]
            dom = [(names[md.dom_state[i]], md.dom_share[i]) for i in range(md.ndom)]
            ml.append(Mode(complex(md.re, md.im), md.freq_hz, md.damping, md.tau, dom))
        info = dict(method={v: k for k, v in _EQUILIBRIUM.items()}.get(eq.method, "?"),
                    iterations=eq.iterations, residual=eq.residual)
        lin = Linear(A, names, x, ev, V, ml, info)
        if inputs is not None or outputs is not None:
            ins = [inputs] if isinstance(inputs, str) else list(inputs or [])
            outs = [outputs] if isinstance(outputs, str) else list(outputs or [])
            cin = [ffi.new("char[]", p.encode()) for p in ins]
            cout = [ffi.new("char[]", p.encode()) for p in outs]
            ss = lib.mgpy_ss_create(self._m, ffi.from_buffer("double[]", x), len(ins),
                                    ffi.new("char*[]", cin) if cin else ffi.NULL, len(outs),
                                    ffi.new("char*[]", cout) if cout else ffi.NULL, msg, _ERRSZ)
            if ss == ffi.NULL:
                raise Error(f"linear: state space: {_err(msg)}")
            ss = ffi.gc(ss, lib.mgpy_ss_free)
            nu, ny = ffi.new("int*"), ffi.new("int*")
            lib.mgpy_ss_sizes(ss, nu, ny)
            nu, ny = nu[0], ny[0]
            B, C, D = np.zeros(n * nu), np.zeros(ny * n), np.zeros(ny * nu)
            lib.mgpy_ss_copy(ss, ffi.from_buffer("double[]", B), ffi.from_buffer("double[]", C),
                             ffi.from_buffer("double[]", D))
            lin.B = B.reshape((n, nu), order="F")
            lin.C = C.reshape((ny, n), order="F")
            lin.D = D.reshape((ny, nu), order="F")
            lin.inputs = [_str(lib.mgpy_ss_input(ss, j)) for j in range(nu)]
            lin.input_units = [_str(lib.mgpy_ss_input_unit(ss, j)) for j in range(nu)]
            lin.outputs = [_str(lib.mgpy_ss_output(ss, i)) for i in range(ny)]
        return lin
