"""The commands: run, fit, sweep, stability, response, each a sequence of library
calls (the CLI's), and their results, built from the result schema.

Every command is an entry of COMMANDS (name -> function); its result's
fields are the schema groups whose command is that name, read by
_core.Schema.record(). A long call (sweep, fit) runs inside the library
with the GIL released and reports through a progress callback; an
exception raised by the callback stops the computation and is raised
again from the call.
"""

import ctypes
import math
import numbers
import os

from . import _core
from ._core import _DOUBLE, _INT, _LONG, _OK, _POINTER, Error, Record, Struct, call, error, to_plain
from .config import _INI_DATASETS, as_config, _text

_ENOEQUIL = -4
_ENOCONV = -5


def _np():
    import numpy

    return numpy


def _pandas():
    try:
        import pandas
    except ImportError:
        raise ImportError("frame() / to_pandas() need pandas (python3-pandas); the numpy arrays of "
                          "columns() work without it") from None
    return pandas


class Table:
    """Records of one schema group (a sweep's cases, a curve's points):
    rows as Records, columns as numpy arrays (None -> NaN in a column of
    numbers), a pandas DataFrame when pandas is installed."""

    def __init__(self, rows, keys=None):
        self.rows = rows
        self.keys = list(keys if keys is not None else (rows[0].keys() if rows else []))

    def __len__(self):
        return len(self.rows)

    def __getitem__(self, i):
        if isinstance(i, str):
            return self.columns()[i]
        return self.rows[i]

    def __iter__(self):
        return iter(self.rows)

    def columns(self):
        """{key: numpy array}: numbers as float64 (None as NaN), counts as
        int64, flags as bool, names and texts as object arrays."""
        np = _np()
        out = {}
        for k in self.keys:
            vals = [r.get(k) for r in self.rows]
            if all(isinstance(v, bool) for v in vals) and vals:
                out[k] = np.array(vals, dtype=bool)
            elif all(isinstance(v, int) and not isinstance(v, bool) for v in vals) and vals:
                out[k] = np.array(vals, dtype=np.int64)
            elif all(v is None or (isinstance(v, (int, float)) and not isinstance(v, bool)) for v in vals):
                out[k] = np.array([np.nan if v is None else float(v) for v in vals], dtype=float)
            else:
                out[k] = np.array(vals, dtype=object)
        return out

    def frame(self):
        """A pandas DataFrame of columns() (needs pandas)."""
        return _pandas().DataFrame(self.columns(), columns=self.keys)

    to_pandas = frame

    def to_list(self):
        return [to_plain(r) for r in self.rows]

    def __repr__(self):
        return "<viscodea.Table: %d rows of %s>" % (len(self.rows), ", ".join(self.keys))


def _fail_progress(state):
    """Raise the exception a progress callback raised, if it did."""
    if state.get("exc") is not None:
        exc, state["exc"] = state["exc"], None
        raise exc


# ---------------------------------------------------------------------------
# run
# ---------------------------------------------------------------------------


class Result:
    """What a run produced; plain Python values, independent of the library.
    Its fields are those of `viscodea run --json` (docs/output.md lists
    them with their units and meanings), from the library's result schema:

    the summary's fields as attributes
        first_max_strain, last_max_strain, steady_max_strain,
        steady_residual_strain, shift, last_residual_strain, n_cycles,
        status ("ok" or "instability"), version, period [s],
        active_volume [m^3] (J/m^3 times it is joules; None without
        geometry.electrode_radius)
    cycles       [Record(cycle=1, max_strain=..., time_of_max=..., ...)], one per completed cycle
    instability  None, or Record(time=..., voltage=..., stretch=..., kind=..., ...)
    steady       Record(found=..., max_strain=..., iterations=..., ...)
    stats        solver counters Record(steps=..., rhs_evals=..., ...)
    profiles     shape = circular with profiles=True: [Record(cycle, at, time,
                 voltage, columns={"R": array, "r": ..., "lambda1": ..., ...})]

    history()    the time history, {column: numpy array}
    frame()      the cycles as a pandas DataFrame (to_pandas() too); cycles_table() without pandas
    to_dict()    the keys of `viscodea run --json` but "parameters", equal to its values

    SI units throughout; a value that does not exist is None.
    """

    def __init__(self, lib, res, with_history, with_profiles):
        L = lib.L
        sc = _core.schema()
        self._keys = []
        summary = Struct(lib, "vsc_summary")
        L.vsc_result_summary(res, summary.ptr)
        self.cycles = [sc.record("cycle", L.vsc_result_cycle(res, i)) for i in range(L.vsc_result_n_cycles(res))]
        self._keys.append(sc.group("cycle").key)
        for k, v in sc.record("summary", summary.ptr).items():
            setattr(self, k, v)
            self._keys.append(k)
        for group, get in (("instability", L.vsc_result_instability), ("steady", L.vsc_result_steady),
                           ("stats", L.vsc_result_stats)):
            setattr(self, sc.group(group).key, sc.record(group, get(res)))
            self._keys.append(sc.group(group).key)
        self._history = self._copy_history(L, res, sc) if with_history else None
        self.profiles = self._copy_profiles(lib, res, sc) if with_profiles else None

    @staticmethod
    def _copy_history(L, res, sc):
        np = _np()
        rows = L.vsc_result_history_rows(res)
        cols = L.vsc_result_history_cols(res)
        keys = [sc.key("history", L.vsc_result_history_name(res, j).decode()) for j in range(cols)]
        if rows == 0 or cols == 0:
            return {k: np.empty(0) for k in keys}
        data = np.ctypeslib.as_array(L.vsc_result_history_data(res), shape=(rows, cols)).copy()
        return {k: data[:, j].copy() for j, k in enumerate(keys)}

    @staticmethod
    def _copy_profiles(lib, res, sc):
        np = _np()
        L = lib.L
        rows, cols = L.vsc_result_profile_rows(res), L.vsc_result_profile_cols(res)
        keys = [sc.key("profile_column", L.vsc_result_profile_name(res, j).decode()) for j in range(cols)]
        out = []
        for i in range(L.vsc_result_n_profiles(res)):
            p = L.vsc_result_profile(res, i)
            rec = sc.record("profile", p)
            data_ptr = lib.read(p, "vsc_profile", "data", _POINTER)
            data = np.ctypeslib.as_array((ctypes.c_double * (rows * cols)).from_address(data_ptr)).reshape(
                rows, cols).copy() if rows and cols and data_ptr else np.empty((0, cols))
            rec["columns"] = {k: data[:, j].copy() for j, k in enumerate(keys)}
            out.append(rec)
        return out

    def history(self):
        """The time history as a dict of numpy arrays (copies), keyed by the
        schema's names without units: time [s], voltage [V], stretch,
        xi_NAME (one per branch; a finite-linear branch also has xi3_NAME),
        areal_strain; film_voltage [V] and charge [C] with a series
        resistance. Raises ViscodeaError when the
        run was made with history=False."""
        if self._history is None:
            raise error("no history: the run was made with history=False")
        return {k: v.copy() for k, v in self._history.items()}

    def cycles_table(self):
        return Table(self.cycles, [f.name for f in _core.schema().group("cycle").fields])

    def frame(self):
        """The cycles as a pandas DataFrame, one row per completed cycle."""
        return self.cycles_table().frame()

    to_pandas = frame

    def history_frame(self):
        """The time history as a pandas DataFrame."""
        return _pandas().DataFrame(self.history())

    def to_dict(self):
        """The results as the keys of `viscodea run --json` (without
        "parameters"): equal to its values."""
        return {k: to_plain(getattr(self, k)) for k in self._keys}

    def __repr__(self):
        return "<viscodea.Result %s: %d cycles, first_max_strain=%r, steady_max_strain=%r>" % (
            self.status, len(self.cycles), self.first_max_strain, self.steady_max_strain)


def run(config, set=None, history=True, profiles=False, steady=True, energy=True):
    """Simulate a configuration (a Config, the path of an INI file as
    `viscodea run` reads it, or a dict of sections) and return a Result.

    set       {"section.key": value} edits after the file, like `--set`
    history   record the time history (Result.history())
    profiles  shape = circular: the radial profiles at each cycle's maximum and end (`run --profiles`)
    steady    compute the periodic steady state (limit cycle)
    energy    account the energy per cycle (as `viscodea run` does)

    Returns also when the run ended at an instability (Result.instability
    is then a Record). Raises a ViscodeaError subclass otherwise.
    """
    cfg = as_config(config, set)
    c, ini = cfg._build(0)
    lib = _core._lib()
    opt = Struct(lib, "vsc_run_options")
    lib.L.vsc_run_options_default(opt.ptr)
    opt["record_history"] = 1 if history else 0
    opt["compute_steady"] = 1 if steady else 0
    opt["compute_energy"] = 1 if energy else 0
    opt["record_profiles"] = 1 if profiles else 0
    err = Error(lib)
    res = ctypes.c_void_p()
    rc = lib.L.vsc_run(c.ptr, opt.ptr, ctypes.byref(res), err.ptr)
    try:
        if rc < 0 or not res.value:
            raise cfg.fail(err, rc, ini)
        return Result(lib, res.value, bool(history), bool(profiles))
    finally:
        if res.value:
            lib.L.vsc_result_free(res.value)


def run_config(config, set=None, history=True, steady=True, profiles=False, energy=True):
    """run() of a configuration given as a nested dict, without a file:

        viscodea.run_config({
            "elastomer": {"thickness": 1e-3, "prestretch": 3, "permittivity": 4.11e-11},
            "equilibrium": {"model": "gent", "mu": 24.5e3, "jlim": 110},
            "branch.beta": {"mu": 40e3, "jlim": 55, "tau": 400},
            "electrode": {"thickness": 0.5e-3, "mu": 0.6e3, "jlim": 500},
            "voltage": {"peak": 4000, "ramp": 250, "cycles": 30},
        })
    """
    from .config import Config

    return run(Config.from_dict(config), set=set, history=history, steady=steady, profiles=profiles,
               energy=energy)


# ---------------------------------------------------------------------------
# stability
# ---------------------------------------------------------------------------


class StabilityResult:
    """`viscodea stability`: the quasi-static voltage-stretch curves.

    curves         {"instantaneous": Record, "relaxed": Record} (group stability_curve:
                   mode, exists, critical_voltage [V], critical_stretch, critical_strain,
                   stretch_limit)
    instantaneous, relaxed   the same Records
    points         Table of the grid (group stability_point: stretch, areal_strain,
                   voltage_instantaneous [V], voltage_relaxed [V]): the rows of `stability -o`
    prestretch, stretch_end  the grid's ends
    """

    def __init__(self, lib, s):
        sc = _core.schema()
        L = lib.L
        self.curves = {}
        for mode in (0, 1):
            rec = sc.record("stability_curve", L.vsc_stability_curve_of(s, mode))
            self.curves[rec["mode"]] = rec
            setattr(self, rec["mode"], rec)
        n = ctypes.c_size_t()
        p = L.vsc_stability_points(s, ctypes.byref(n))
        size = lib.size("vsc_stability_point")
        self.points = Table([sc.record("stability_point", p + k * size) for k in range(n.value)],
                            [f.name for f in sc.group("stability_point").fields])
        self.prestretch = L.vsc_stability_prestretch(s)
        self.stretch_end = L.vsc_stability_stretch_end(s)

    def frame(self):
        return self.points.frame()

    to_pandas = frame

    def to_dict(self):
        return {"curves": to_plain(self.curves), "points": self.points.to_list(),
                "prestretch": self.prestretch, "stretch_end": self.stretch_end}

    def __repr__(self):
        return "<viscodea.StabilityResult: %d points, critical voltages %r V (instantaneous), %r V (relaxed)>" % (
            len(self.points), self.instantaneous.critical_voltage, self.relaxed.critical_voltage)


def stability(config, set=None, points=400):
    """The quasi-static stability of a configuration (`viscodea stability
    CONFIG --points N`): both limits' curves and their folds."""
    cfg = as_config(config, set)
    c, ini = cfg.validated()
    lib = _core._lib()
    err = Error(lib)
    out = ctypes.c_void_p()
    rc = lib.L.vsc_stability_compute(c.ptr, int(points), ctypes.byref(out), err.ptr)
    if rc != _OK:
        name = lib.L.vsc_status_string(rc).decode()
        if ini is not None and err.key():
            lib.L.vsc_ini_locate(ini.ptr, err.ptr)
        raise err.exception(rc, "stability: %s: %s" % (name, err.message()))
    try:
        return StabilityResult(lib, out.value)
    finally:
        lib.L.vsc_stability_free(out.value)


# ---------------------------------------------------------------------------
# sweep
# ---------------------------------------------------------------------------


class SweepResult(Table):
    """`viscodea sweep`: one row per case, in case order (the last varied
    key fastest). Each row has "case" (1-based), the varied keys with the
    value applied (as text, as the CSV has it) and the fields of the sweep
    group (status, first_max_strain, ..., error): the columns of the CSV.

    vary       {key: [values as text]} as applied
    columns()  {column: numpy array}; frame() a pandas DataFrame
    """

    def __init__(self, rows, keys, vary):
        Table.__init__(self, rows, keys)
        self.vary = vary


def _progress_state(progress):
    state = {"exc": None}

    def cb(done, total, user):
        try:
            return 1 if progress(int(done), int(total)) else 0
        except BaseException as e:  # stop the library, raise after it returns
            state["exc"] = e
            return 1

    return state, (_core.SWEEP_CALLBACK(cb) if progress is not None else None)


def sweep(config, vary, set=None, jobs=1, energy=False, stability=False, progress=None):
    """Run the Cartesian product of vary's values (`viscodea sweep CONFIG
    --vary KEY=v1,v2,...`): vary is {key: values} (a list of numbers or
    names, or "start:stop:count" as the CLI takes it). jobs threads of the
    library's own; the rows do not depend on their number. energy: the
    last cycle's energies (`--energy`). stability: each case's quasi-static
    critical voltages and strains (`--stability`). progress(done, total) is called
    after each case (never concurrently, in a thread of the library: the
    GIL is taken for it); a true return value stops the sweep
    (StoppedError)."""
    cfg = as_config(config, set)
    c, ini = cfg.validated()
    lib = _core._lib()
    L = lib.L
    sw = ctypes.c_void_p()
    call(lib, L.vsc_sweep_new, c.ptr, ctypes.byref(sw))
    try:
        for key, values in vary.items():
            err = Error(lib)
            if isinstance(values, str):
                rc = L.vsc_sweep_add(sw.value, ("%s=%s" % (key, values)).encode(), err.ptr)
            else:
                texts = [_text(v, key).encode() for v in values]
                arr = (ctypes.c_char_p * max(1, len(texts)))(*texts)
                rc = L.vsc_sweep_add_values(sw.value, key.encode(), arr, len(texts), err.ptr)
            if rc != _OK:
                raise err.exception(rc, "sweep: vary %s: %s" % (key, err.message()))
        n = L.vsc_sweep_n_cases(sw.value)
        axes = [L.vsc_sweep_axis_key(sw.value, a).decode() for a in range(L.vsc_sweep_n_axes(sw.value))]
        buf = ctypes.create_string_buffer(1024)
        axis_values = [[L.vsc_sweep_axis_value(sw.value, a, i, buf, len(buf)).decode()
                        for i in range(L.vsc_sweep_axis_size(sw.value, a))] for a in range(len(axes))]
        opt = Struct(lib, "vsc_sweep_options")
        L.vsc_sweep_options_default(opt.ptr)
        opt["jobs"] = int(jobs)
        opt["compute_energy"] = 1 if energy else 0
        opt["compute_stability"] = 1 if stability else 0
        state, cb = _progress_state(progress)
        if cb is not None:
            opt["progress"] = (_POINTER, ctypes.cast(cb, ctypes.c_void_p).value)
        size = lib.size("vsc_sweep_row")
        rows = ctypes.create_string_buffer(size * max(1, n))
        err = Error(lib)
        rc = L.vsc_sweep_run(sw.value, opt.ptr, 0, 1, n, ctypes.addressof(rows), err.ptr)
        _fail_progress(state)
        if rc != _OK:
            raise err.exception(rc, "sweep: %s" % err.message())
        sc = _core.schema()
        idx = (ctypes.c_int * max(1, len(axes)))()
        out = []
        skip = (0 if energy else sc.flag("energy")) | (0 if stability else sc.flag("stability"))
        fields = [f.name for f in sc.group("sweep").fields if not (f.flags & skip)]
        for k in range(n):
            L.vsc_sweep_case_indices(sw.value, k, idx)
            rec = Record(case=k + 1)
            for a, key in enumerate(axes):
                rec[key] = axis_values[a][idx[a]]
            rec.update(sc.record("sweep", ctypes.addressof(rows) + k * size, skip_flags=skip))
            out.append(rec)
        return SweepResult(out, ["case"] + axes + fields, dict(zip(axes, axis_values)))
    finally:
        L.vsc_sweep_free(sw.value)


# ---------------------------------------------------------------------------
# fit
# ---------------------------------------------------------------------------

_SPACES = {"auto": 0, "log": 1, "linear": 2}


class FitResult(Record):
    """`viscodea fit --json` as a Record: its keys (config, converged,
    reason, identified, ..., parameters, correlation, identifiability,
    datasets), parameters etc. as Records; correlation (n x n) and
    identifiability.singular_values as numpy arrays. Also:

    values          {key: fitted value}
    config_fitted   a Config with the fitted values: the base configuration (without
                    [dataset.*] sections, as `fit -o` writes it), edited
    dataset_config(name)  dataset NAME's configuration at the fitted values
    models          {dataset: (x, measured, fitted)} numpy arrays at the data points
    frame()         the parameters as a pandas DataFrame
    """

    def frame(self):
        return Table(self["parameters"]).frame()

    def dataset_config(self, name):
        """Dataset NAME's configuration (its [dataset.NAME] keys, or the
        base for a data file) at the fitted values."""
        names = [d["name"] for d in self["datasets"]]
        if name not in names:
            raise error("no dataset '%s' in this fit; its datasets are: %s" % (name, ", ".join(names)))
        own = {n for n, _, _ in self._config.datasets}
        out = self._config.dataset(name) if name in own else self._config.without_datasets()
        out.update({k: v for k, v in self.values.items() if v is not None})
        return out

    to_pandas = frame

    def to_dict(self):
        return to_plain({k: v for k, v in self.items()})


def _fit_progress(lib, progress):
    state = {"exc": None}

    def cb(p, user):
        try:
            n = lib.read(p, "vsc_fit_progress", "n_params", _INT)
            vals = ctypes.cast(lib.read(p, "vsc_fit_progress", "values", _POINTER), ctypes.POINTER(ctypes.c_double))
            keys = ctypes.cast(lib.read(p, "vsc_fit_progress", "keys", _POINTER), ctypes.POINTER(ctypes.c_char_p))
            info = Record(start=lib.read(p, "vsc_fit_progress", "start", _INT) + 1,
                          iteration=lib.read(p, "vsc_fit_progress", "iteration", _INT),
                          rms=lib.read(p, "vsc_fit_progress", "rms", _DOUBLE),
                          values={keys[j].decode(): vals[j] for j in range(n)})
            return 1 if progress(info) else 0
        except BaseException as e:
            state["exc"] = e
            return 1

    return state, (_core.FIT_CALLBACK(cb) if progress is not None else _core.FIT_CALLBACK())


def _dataset_name(path, taken):
    """A dataset for a file given as data: named after it (without its
    extension), made unique as `viscodea fit` does."""
    base = os.path.basename(path)
    name = base
    dot = name.rfind(".")
    if dot > 0:
        name = name[:dot]
    name = name[:63]
    unique, k = name, 2
    while unique in taken:
        unique = "%.36s-%d" % (name, k)
        k += 1
    return unique


def _read_points(lib, path, name, cfg, where=None):
    """(kind, x, y) of a data file: the library's table reader, then
    vsc_fit_table_points (its rule for measured strain and the checks of
    `viscodea fit` against the dataset's configuration cfg, errors naming
    FILE:LINE). where: (config, line, name) of the "file = " that names
    it, for a file that cannot be read."""
    np = _np()
    L = lib.L
    t = ctypes.c_void_p()
    err = Error(lib)
    rc = L.vsc_table_read(os.fsencode(path), ctypes.byref(t), err.ptr)
    if rc != _OK:
        if not err.file() and where and where[1] > 0:
            raise err.exception(rc, "%s:%d: [dataset.%s] file: %s" % (where[0], where[1], where[2], err.message()))
        raise err.exception(rc)
    try:
        n = L.vsc_table_rows(t.value)
        x, y = np.empty(n), np.empty(n)
        kind = ctypes.c_int()
        call(lib, L.vsc_fit_table_points, t.value, name.encode(), cfg.ptr, ctypes.byref(kind),
             x.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), y.ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
        return kind.value, x, y
    finally:
        L.vsc_table_free(t.value)


def fit(config, data=None, free=(), bounds=None, linear=(), starts=1, seed=1, max_iter=100, xtol=None, gtol=None,
        set=None, progress=None, jobs=1):
    """Fit configuration keys to measured areal strain (`viscodea fit
    CONFIG [DATA.csv...] --free KEY,... --bound KEY=LO:HI --linear KEY
    --starts N --seed N --max-iter N -j N --json`).

    config    a Config or INI path; its [dataset.NAME] sections are datasets
    data      data files (each a dataset with the configuration as it is, named after
              its file as `viscodea fit CONFIG DATA.csv...` names it), {name: file} (the
              same, named by the keys), or None
    free      the keys to fit ["equilibrium.mu", "branch.beta.tau"]
    bounds    {key: (low, high)}, None on a side for none
    linear    keys fitted in linear space
    progress  progress(Record(start, iteration, rms, values)) after each iteration; true stops
    jobs      threads for the simulations of each Jacobian and residual evaluation (the
              result does not depend on it, to the last bit); progress is still called
              on the calling thread

    Returns a FitResult, also when the fit did not converge or the data do
    not determine every key (converged / identified say so, as the JSON).
    """
    if isinstance(jobs, bool) or not isinstance(jobs, numbers.Integral):
        raise error("fit: jobs: expected a whole number, got %r" % (jobs,))
    lib = _core._lib()
    L = lib.L
    cfg = as_config(config, set)
    base, ini = cfg._build(_INI_DATASETS)
    err = Error(lib)
    rc = L.vsc_config_validate(base.ptr, err.ptr)
    if rc != _OK:
        raise cfg.fail(err, rc, ini)
    if isinstance(free, str):
        free = [k.strip() for k in free.split(",")]
    free = list(free)
    if not free:
        raise error("fit: no free key: name the parameters to fit, e.g. free=['equilibrium.mu', 'branch.beta.tau']")
    if len({*free}) != len(free):
        raise error("fit: a free key is given twice: %s" % ", ".join(free))
    bounds = dict(bounds or {})
    for key in list(bounds) + list(linear):
        if key not in free:
            raise error("fit: %s is not a free parameter" % key, key=key)
    starts_of = {}
    for key in free:
        v = base.number(key)
        if v != v:
            raise error("fit: free %s: the configuration gives it no starting value" % key, key=key)
        starts_of[key] = v
    # the datasets: the configuration's sections, then the files given
    datasets = []  # (name, file, overrides, vsc_config)
    for d, (name, file, ovs) in enumerate(cfg.datasets):
        for dotted in ovs:
            if dotted in free:
                line = L.vsc_ini_line(ini.ptr, ("dataset." + name).encode(), dotted.encode())
                raise error("%s:%d: [dataset.%s] %s: is a free parameter, shared by every dataset; a dataset "
                            "cannot override it" % (cfg.path, line, name, dotted), key=dotted)
        dc = type(base)(lib)
        call(lib, L.vsc_ini_dataset_config, ini.ptr, d, base.ptr, dc.ptr)
        datasets.append((name, file, ovs, dc))
    if isinstance(data, (str, os.PathLike)):
        data = [data]
    if isinstance(data, dict):
        # {name: file}: each a dataset of that name, with the configuration as it is
        for name, path in data.items():
            if not isinstance(name, str) or not isinstance(path, (str, os.PathLike)):
                raise error("fit: data: expected {name: file} with str names and file paths, got %r: %r"
                            % (name, path))
            if name in {d[0] for d in datasets}:
                raise error("fit: data: dataset '%s' is also a [dataset.%s] section of the configuration"
                            % (name, name))
            datasets.append((name, os.fspath(path), {}, base))
    else:
        for path in data or []:
            path = os.fspath(path)
            datasets.append((_dataset_name(path, {d[0] for d in datasets}), path, {}, base))
    if not datasets:
        raise error("fit: no data: give data=[files], or [dataset.NAME] sections in the configuration")
    f = ctypes.c_void_p()
    call(lib, L.vsc_fit_new, ctypes.byref(f))
    try:
        points = []
        for name, file, _, dc in datasets:
            line = L.vsc_ini_line(ini.ptr, ("dataset." + name).encode(), b"file") if ini is not None else 0
            kind, x, y = _read_points(lib, file, name, dc, (cfg.path, line, name))
            points.append((kind, x, y))
            err = Error(lib)
            rc = L.vsc_fit_add_dataset(f.value, name.encode(), dc.ptr, kind,
                                       x.ctypes.data_as(ctypes.POINTER(ctypes.c_double)),
                                       y.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), len(x), err.ptr)
            if rc != _OK:
                raise err.exception(rc, "%s: %s" % (file, err.message()))
        total = sum(len(p[1]) for p in points)
        if total <= len(free):
            raise error("%d data points for %d free parameters: need at least %d" % (total, len(free), len(free) + 1))
        for key in free:
            lo, hi = bounds.get(key, (None, None))
            lo = float("nan") if lo is None else float(lo)
            hi = float("nan") if hi is None else float(hi)
            space = _SPACES["linear"] if key in linear else _SPACES["auto"]
            err = Error(lib)
            rc = L.vsc_fit_add_parameter(f.value, key.encode(), space, lo, hi, err.ptr)
            if rc != _OK:
                raise err.exception(rc, "free %s: %s" % (key, err.message()))
        prm = Struct(lib, "vsc_fit_params")
        L.vsc_fit_params_default(prm.ptr)
        prm["starts"] = int(starts)
        prm["seed"] = (_LONG, int(seed))
        prm["max_iterations"] = int(max_iter)
        prm["jobs"] = int(jobs)
        if xtol is not None:
            prm["xtol"] = float(xtol)
        if gtol is not None:
            prm["gtol"] = float(gtol)
        call(lib, L.vsc_fit_set_params, f.value, prm.ptr, prefix="fit")
        state, cb = _fit_progress(lib, progress)
        L.vsc_fit_set_callback(f.value, cb, None)
        err = Error(lib)
        rc = L.vsc_fit_run(f.value, err.ptr)
        _fail_progress(state)
        if rc not in (_OK, _ENOCONV):
            raise err.exception(rc, "fit: %s" % err.message())
        return _fit_result(lib, f.value, cfg, datasets, points, free)
    finally:
        L.vsc_fit_free(f.value)


def _fit_result(lib, f, cfg, datasets, points, free):
    np = _np()
    L = lib.L
    sc = _core.schema()
    keys = [L.vsc_fit_param_key(f, j).decode() for j in range(L.vsc_fit_n_params(f))]

    def rec(group, getter, *index):
        s = Struct(lib, sc.group(group).type)
        call(lib, getter, f, *index, s.ptr)
        return sc.record(group, s.ptr, terms=keys)

    out = FitResult()
    out["config"] = cfg.path if cfg.path else None
    out.update(rec("fit", L.vsc_fit_get_summary))
    out["parameters"] = [rec("fit_parameter", L.vsc_fit_get_parameter, j) for j in range(len(keys))]
    r = L.vsc_fit_get_report(f)
    n = lib.read(r, "vsc_fit_report", "n_params", _INT)
    corr = np.array(lib.doubles(r, "vsc_fit_report", "correlation", n * n)).reshape(n, n)
    ns = lib.read(r, "vsc_fit_report", "n_singular", _INT)
    out["correlation"] = corr
    ident = out.setdefault("identifiability", Record())
    ident["singular_values"] = np.array(lib.doubles(r, "vsc_fit_report", "singular_value", ns))
    ident["undetermined_directions"] = [rec("fit_direction", L.vsc_fit_get_direction, k)
                                        for k in range(L.vsc_fit_n_directions(f))]
    ident["determined_combinations"] = [rec("fit_combination", L.vsc_fit_get_combination, i)
                                        for i in range(L.vsc_fit_n_combinations(f))]
    dsets = []
    models = {}
    for d, (name, file, ovs, _) in enumerate(datasets):
        dr = rec("fit_dataset", L.vsc_fit_get_dataset, d)
        dr["file"] = file
        dr["overrides"] = dict(ovs)
        dsets.append(dr)
        nm = ctypes.c_size_t()
        m = L.vsc_fit_dataset_model(f, d, ctypes.byref(nm))
        fitted = np.ctypeslib.as_array(m, shape=(nm.value,)).copy() if m and nm.value else None
        models[name] = (points[d][1].copy(), points[d][2].copy(), fitted)
    out["datasets"] = dsets
    # not keys of the JSON: attributes
    out.__dict__["values"] = {p["key"]: p["value"] for p in out["parameters"]}
    # as `fit -o` writes it: the base configuration with the fitted values
    out.__dict__["config_fitted"] = cfg.without_datasets()
    out.config_fitted.update({k: v for k, v in out.values.items() if v is not None})
    out.__dict__["_config"] = cfg
    out.__dict__["models"] = models
    return out


# ---------------------------------------------------------------------------
# response
# ---------------------------------------------------------------------------


class ResponseResult:
    """The frequency response (`viscodea response`): plain Python values and
    numpy arrays, independent of the library; its fields are those of the
    schema's response group, as `viscodea response --json` has them
    (docs/output.md lists them with their units and meanings):

    natural_frequency  Hz, None without [inertia] (or without an
                       equilibrium at the offset)
    frequency, strain_mean, strain_amplitude, strain_max, strain_min,
    h1_amplitude, h1_phase_deg, h2_amplitude, h2_phase_deg,
    heat_per_cycle, electrical_work_per_cycle [J/m^3], floquet_max
                       numpy float arrays, one value per frequency (NaN
                       where the JSON has null)
    status             list of "ok", "instability", "not periodic", ...
    note               list of str: why a status is not ok, or what an ok
                       point's reader should know ("" when nothing)
    multipliers        list of numpy complex arrays: the largest Floquet
                       multipliers of each point, by decreasing modulus
    inertial, periods, steps, map_residual
                       numpy arrays of the diagnostics (the CSV's columns)
    points()           the "frequencies" objects of the JSON, as Records
    table()            the points as a Table (columns(), frame())
    to_dict()          the keys of `viscodea response --json` but "parameters"
    """

    def __init__(self, lib, ptrs, f0_Hz):
        np = _np()
        sc = _core.schema()
        grp = sc.group("response")
        self.natural_frequency = _core.finite(f0_Hz)
        self.version = lib.version
        self._fields = [f for f in grp.fields if not f.flags & sc.flag("presence")]
        self._records = [sc.record("response", p) for p in ptrs]
        off_n, _, _ = lib.field("vsc_response_point", "n_multipliers", _INT)
        off_re, _, size = lib.field("vsc_response_point", "multiplier_re", _DOUBLE)
        off_im, _, _ = lib.field("vsc_response_point", "multiplier_im", _DOUBLE)
        cap = size // ctypes.sizeof(ctypes.c_double)
        self.multipliers = []
        for p in ptrs:
            n = min(max(ctypes.c_int.from_address(p + off_n).value, 0), cap)
            re = (ctypes.c_double * n).from_address(p + off_re)
            im = (ctypes.c_double * n).from_address(p + off_im)
            self.multipliers.append(np.array(re[:]) + 1j * np.array(im[:]))
        for f in self._fields:
            values = [r[f.name] for r in self._records]
            if f.type == sc.type("real"):
                values = np.array([math.nan if v is None else v for v in values], dtype=np.float64)
            elif f.type == sc.type("bool"):
                values = np.array(values, dtype=bool)
            elif f.type == sc.type("count"):
                values = np.array(values, dtype=np.int64)
            setattr(self, f.name, values)

    def points(self):
        """One Record per frequency, as the objects of "frequencies" in
        `viscodea response --json`: the fields but the diagnostics, and
        when the status is not ok its note, when not periodic the
        multipliers as [re, im] pairs."""
        out = []
        extra = _core.schema().flag("extra")
        for r, m in zip(self._records, self.multipliers):
            d = Record((f.name, r[f.name]) for f in self._fields if not f.flags & extra)
            if r["status"] == "not periodic":
                d["multipliers"] = [[z.real, z.imag] for z in m.tolist()]
            if r["status"] != "ok":
                d["note"] = r["note"]
            out.append(d)
        return out

    def table(self):
        """Every field of every point (the diagnostics too, as the CSV) as a Table."""
        return Table(self._records, [f.name for f in self._fields])

    def frame(self):
        """The points as a pandas DataFrame (needs pandas)."""
        return self.table().frame()

    to_pandas = frame

    def to_dict(self):
        """The keys of `viscodea response --json` but "parameters": equal to its values."""
        return {"natural_frequency": self.natural_frequency, "frequencies": to_plain(self.points()),
                "version": self.version}

    def __len__(self):
        return len(self._records)

    def __repr__(self):
        return "<viscodea.ResponseResult: %d frequencies, natural_frequency=%r, %d ok>" % (
            len(self), self.natural_frequency, sum(s == "ok" for s in self.status))


#: the old name of ResponseResult
Response = ResponseResult


def response(config, frequencies, set=None, jobs=1, qs_ratio=None):
    """The frequency response of a configuration (a Config, the path of an
    INI file, or a dict of sections), as `viscodea response CONFIG
    --frequencies ...` computes it (vsc_response_run): at each frequency
    of its sine (voltage.waveform = sine, either form) the periodic steady
    state, found by shooting, each frequency from the previous one's orbit
    (docs/dynamics.md). The library runs with the GIL released.

    frequencies  Hz, > 0: a sequence or numpy array (e.g. np.logspace(-3, 4, 61))
    set          {"section.key": value} overrides, as for run()
    jobs         threads for the monodromy matrices (the results do not depend on it)
    qs_ratio     with [inertia], the quasi-static model below f0 / qs_ratio
                 (None: the library's default, 1000; 30 for shape = circular)

    Returns a ResponseResult. A frequency whose orbit reaches an
    instability or is not periodic says so in its status; a ViscodeaError
    is raised only for a configuration or arguments the library refuses.
    """
    np = _np()
    try:
        freq = np.array(frequencies, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise error("frequencies: expected numbers (Hz), got %r" % (frequencies,)) from None
    if freq.size == 0:
        raise error("frequencies: expected at least one frequency (Hz)")
    if isinstance(jobs, bool) or not isinstance(jobs, numbers.Integral):
        raise error("jobs: expected a whole number, got %r" % (jobs,))
    if qs_ratio is not None and (isinstance(qs_ratio, bool) or not isinstance(qs_ratio, numbers.Real)
                                 or not qs_ratio > 0):
        raise error("qs_ratio: expected a ratio > 0, got %r" % (qs_ratio,))
    cfg = as_config(config, set)
    c, ini = cfg.validated()
    lib = _core._lib()
    L = lib.L
    opt = Struct(lib, "vsc_response_options")
    L.vsc_response_options_default(opt.ptr)
    opt["jobs"] = int(jobs)
    if qs_ratio is not None:
        opt["qs_ratio"] = float(qs_ratio)
    point_size = lib.size("vsc_response_point")
    points = ctypes.create_string_buffer(point_size * freq.size)
    err = Error(lib)
    f0 = ctypes.c_double(math.nan)
    # as `viscodea response`: no equilibrium at the offset, no natural frequency
    rc = L.vsc_response_natural_frequency(c.ptr, ctypes.byref(f0), err.ptr)
    if rc == _ENOEQUIL:
        f0.value, rc = math.nan, _OK
    if rc == _OK:
        fp = freq.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
        rc = L.vsc_response_run(c.ptr, fp, freq.size, opt.ptr, ctypes.addressof(points), err.ptr)
    if rc != _OK:
        raise cfg.fail(err, rc, ini)
    base = ctypes.addressof(points)
    return ResponseResult(lib, [base + i * point_size for i in range(freq.size)], f0.value)


def response_config(config, frequencies, set=None, jobs=1, qs_ratio=None):
    """response() of a configuration given as a nested dict of sections."""
    from .config import Config

    return response(Config.from_dict(config), frequencies, set=set, jobs=jobs, qs_ratio=qs_ratio)


# ---------------------------------------------------------------------------
# The command table
# ---------------------------------------------------------------------------

#: Every command of the binding by its CLI name. A command is a function
#: of (config, keyword options) whose result carries the fields of the
#: schema groups of that command (vsc_group_desc.command); paper, of
#: (outdir, keyword options), is added by the package (_paper.py).
COMMANDS = {
    "run": run,
    "stability": stability,
    "sweep": sweep,
    "fit": fit,
    "response": response,
}
