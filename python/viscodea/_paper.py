"""paper(): the seed paper's study (`viscodea paper`), run in-process by
the library (vsc_paper_run). The cases, the studies, report.md and the CSV
of each figure's data are the library's, so that paper(outdir) writes the
bytes `viscodea paper -d OUTDIR` writes; the figures are drawn here with
matplotlib (when it is installed) from those CSVs' data, as PNG.
"""

import csv
import ctypes
import io
import os
import tempfile

from . import _core
from ._commands import Record, Result, Table, _fail_progress
from ._core import _DOUBLE, _INT, _OK, _POINTER, _STRING, Error, Struct, error

_FIG_STRAIN_VOLTAGE, _FIG_STRAIN_TIME, _FIG_MAXIMA, _FIG_SHIFTS = range(4)
_FIG_KINDS = {_FIG_STRAIN_VOLTAGE: "strain_voltage", _FIG_STRAIN_TIME: "strain_time", _FIG_MAXIMA: "maxima",
              _FIG_SHIFTS: "shifts"}


def _array(lib, ptr, type_name, field, kind, ctype):
    """The elements of the array member field of the struct at ptr."""
    off, _, size = lib.field(type_name, field, kind)
    n = size // ctypes.sizeof(ctype)
    return list((ctype * n).from_address(ptr + off))


def _text(lib, fn, *args):
    """A text the library allocates (report.md, a CSV), as str."""
    out = ctypes.c_void_p()
    err = Error(lib)
    rc = fn(*args, ctypes.byref(out), err.ptr)
    if rc != _OK:
        raise err.exception(rc)
    try:
        return ctypes.string_at(out.value).decode("utf-8")
    finally:
        lib.L.vsc_free(out.value)


class PaperGrid:
    """One grid of the study, a sweep of the library: name, what (one
    sentence), axes {key: [values]} (the last fastest), rows (a Table of
    the sweep's records, as `viscodea sweep` has them, without the energy
    and stability columns the grids do not compute)."""

    def __init__(self, name, what, axes, rows):
        self.name, self.what, self.axes, self.rows = name, what, axes, rows

    def to_dict(self):
        return {"name": self.name, "what": self.what,
                "axes": [{"key": k, "values": list(v)} for k, v in self.axes.items()],
                "rows": [dict(r) for r in self.rows]}

    def __repr__(self):
        return "<viscodea.PaperGrid %s: %d rows over %s>" % (self.name, len(self.rows), ", ".join(self.axes))


class PaperResult:
    """What paper() computed; plain Python values.

    cases        {id: Result}: each case as run(PRESET, history=False) gives it (the numbers of
                 `viscodea run PRESET --json`, energy accounted)
    histories    {id: Result}: the same case run with its history (the figures' data)
    case_info    {id: Record(id, electrode, peak [V], ramp [V/s], circular)}
    bisections   [Record]: the "what it would take" bisections (schema group paper_bisection)
    grids        {name: PaperGrid}: relaxation_time, prestretch, wang2016, slow_branch
    figures      {name: Record(name, title, what, kind, cases, cycles, labels)}: labels {case or
                 series id: its legend label, as `viscodea paper` draws it}
    csv          {figure name: text of NAME.csv}, as `viscodea paper` writes it
    report       the text of report.md
    runs         every simulation of the study

    write(outdir, figures=None)  report.md, the CSVs and (with matplotlib) the PNGs
    series(name)  a figure's data, {column: numpy array}, from its CSV
    to_dict()     the keys of `viscodea paper --json` (each case's result without "parameters")
    """

    def __init__(self, lib, p):
        L = lib.L
        sc = _core.schema()
        self.version = lib.version
        self.cases, self.histories, self.case_info = {}, {}, {}
        for i in range(L.vsc_paper_n_cases()):
            c = L.vsc_paper_case_info(i)
            info = Record(id=lib.read(c, "vsc_paper_case", "id", _STRING),
                          electrode=lib.read(c, "vsc_paper_case", "electrode", _STRING),
                          peak=lib.read(c, "vsc_paper_case", "peak_V", _DOUBLE),
                          ramp=lib.read(c, "vsc_paper_case", "ramp_V_per_s", _DOUBLE),
                          circular=bool(lib.read(c, "vsc_paper_case", "circular", _INT)))
            self.case_info[info.id] = info
            self.cases[info.id] = Result(lib, L.vsc_paper_case_result(p, i), False, False)
            self.histories[info.id] = Result(lib, L.vsc_paper_case_history(p, i), True, False)
        self.bisections = [sc.record("paper_bisection", L.vsc_paper_bisection_of(p, i))
                           for i in range(L.vsc_paper_n_bisections())]
        skip = sc.flag("energy") | sc.flag("stability")
        keys = [f.name for f in sc.group("sweep").fields if not (f.flags & skip)]
        row_size = lib.size("vsc_sweep_row")
        self.grids = {}
        for g in range(L.vsc_paper_n_grids()):
            gp = L.vsc_paper_grid_info(g)
            n_axes = lib.read(gp, "vsc_paper_grid", "n_axes", _INT)
            gkeys = _array(lib, gp, "vsc_paper_grid", "keys", _STRING, ctypes.c_char_p)[:n_axes]
            counts = _array(lib, gp, "vsc_paper_grid", "counts", _INT, ctypes.c_int)[:n_axes]
            vptrs = _array(lib, gp, "vsc_paper_grid", "values", _POINTER, ctypes.c_void_p)[:n_axes]
            axes = {k.decode(): list((ctypes.c_double * n).from_address(v)) for k, n, v in zip(gkeys, counts, vptrs)}
            n = ctypes.c_long()
            rows = L.vsc_paper_grid_rows(p, g, ctypes.byref(n))
            recs = [sc.record("sweep", rows + k * row_size, skip_flags=skip) for k in range(n.value)]
            name = lib.read(gp, "vsc_paper_grid", "name", _STRING)
            self.grids[name] = PaperGrid(name, lib.read(gp, "vsc_paper_grid", "what", _STRING), axes,
                                         Table(recs, keys))
        self.figures, self.csv = {}, {}
        for i in range(L.vsc_paper_n_figures()):
            fp = L.vsc_paper_figure_info(i)
            name = lib.read(fp, "vsc_paper_figure", "name", _STRING)
            ids = _array(lib, fp, "vsc_paper_figure", "case_ids", _STRING, ctypes.c_char_p)
            cycles = _array(lib, fp, "vsc_paper_figure", "cycles", _INT, ctypes.c_int)
            kind = lib.read(fp, "vsc_paper_figure", "kind", _INT)
            cases = [c.decode() for c in ids if c]
            self.figures[name] = Record(
                name=name, title=lib.read(fp, "vsc_paper_figure", "title", _STRING),
                what=lib.read(fp, "vsc_paper_figure", "what", _STRING), kind=_FIG_KINDS.get(kind, kind),
                cases=cases, cycles=[c for c in cycles if c],
                labels=_shift_labels(L, p) if kind == _FIG_SHIFTS else {c: _case_label(L, i, c) for c in cases})
            self.csv[name] = _text(lib, L.vsc_paper_figure_csv, p, i)
        self.report = _text(lib, L.vsc_paper_report, p)
        self.runs = L.vsc_paper_n_runs(p)

    def series(self, name):
        """Figure NAME's data as {column: numpy array} (texts as object
        arrays, numbers as float64, an empty cell as NaN): its CSV's."""
        import numpy as np

        rows = list(csv.reader(io.StringIO(self.csv[name])))
        head, body = rows[0], rows[1:]
        out = {}
        for j, k in enumerate(head):
            col = [r[j] for r in body]
            try:
                out[k] = np.array([float(v) if v != "" else np.nan for v in col], dtype=np.float64)
            except ValueError:
                out[k] = np.array(col, dtype=object)
        return out

    def to_dict(self):
        """The keys of `viscodea paper --json`, equal to its values (each
        case's "result" without "parameters")."""
        return {
            "version": self.version,
            "cases": [dict(id=k, electrode=c.electrode, peak=c.peak, ramp=c.ramp, circular=c.circular,
                           result=self.cases[k].to_dict()) for k, c in self.case_info.items()],
            "bisections": [dict(b) for b in self.bisections],
            "grids": [g.to_dict() for g in self.grids.values()],
            "runs": self.runs,
        }

    def write(self, outdir, figures=None):
        """Write report.md and NAME.csv of every figure into outdir (created
        if missing), the bytes `viscodea paper -d OUTDIR` writes, and the
        figures as NAME.png drawn with matplotlib: figures=None draws them
        when matplotlib is installed, True requires it, False draws none.
        Every file is written to a temporary file first and renamed into
        place once all are written: all of them or none. Returns the paths
        written."""
        texts = {"report.md": self.report}
        texts.update(("%s.csv" % k, v) for k, v in self.csv.items())
        plt = _pyplot(figures)
        os.makedirs(outdir, exist_ok=True)
        targets = list(texts) + ([n + ".png" for n in self.figures] if plt is not None else [])
        for name in targets:  # what would make a rename fail, before anything is written
            path = os.path.join(outdir, name)
            if os.path.isdir(path):
                raise IsADirectoryError("paper: %s is a directory" % path)
        tmps = []
        try:
            for name, text in texts.items():
                tmps.append((_temp(outdir, name, text.encode("utf-8")), os.path.join(outdir, name)))
            if plt is not None:
                for name in self.figures:
                    fd, tmp = tempfile.mkstemp(prefix=".%s." % name, suffix=".png", dir=outdir)
                    os.close(fd)
                    tmps.append((tmp, os.path.join(outdir, name + ".png")))
                    self._draw(plt, name, tmp)
        except BaseException:
            for tmp, _ in tmps:
                if os.path.exists(tmp):
                    os.unlink(tmp)
            raise
        try:
            for tmp, path in tmps:
                os.replace(tmp, path)
        finally:
            for tmp, _ in tmps:
                if os.path.exists(tmp):
                    os.unlink(tmp)
        return [path for _, path in tmps]

    def _draw(self, plt, name, path):
        """Figure NAME from its CSV's data, as a PNG at path."""
        import numpy as np

        f = self.figures[name]
        d = self.series(name)
        fig, ax = plt.subplots(figsize=(8, 5.5))
        try:
            if f.kind == "strain_voltage":
                for c in f.cycles:
                    m = d["cycle"] == c
                    ax.plot(d["voltage_V"][m], d["areal_strain"][m], ".-", label="cycle %d" % c)
                ax.set(xlabel="Voltage [V]", ylabel="Areal strain [-]")
                ax.legend(loc="upper left")
            elif f.kind == "strain_time":
                ax.plot(d["time_s"], d["areal_strain"], "-")
                ax.set(xlabel="Time [s]", ylabel="Areal strain [-]")
            elif f.kind == "maxima":
                for case in f.cases:
                    m = d["case"] == case
                    label = "%s: shift %.3f" % (f.labels[case], self.histories[case].shift)
                    line, = ax.plot(d["cycle"][m], d["max_strain"][m], "o-", ms=3, label=label)
                    steady = d["steady_max_strain"][m]
                    if len(steady) and np.isfinite(steady[0]):
                        ax.axhline(steady[0], ls="--", color=line.get_color())
                ax.set(xlabel="Cycle number [-]", ylabel="Maximum areal strain [-]")
                ax.legend(fontsize="small")
            else:
                for s in dict.fromkeys(d["series"]):
                    m = d["series"] == s
                    ax.plot(d["ramp_V_per_s"][m], d["cycle30_shift"][m], "o" if s == "measured" else "o-",
                            label=f.labels.get(s, s))
                ax.set(xlabel="Ramp rate [V/s]", ylabel="Cycle-30 max - first max [-]", xlim=(0, 1100))
                ax.legend(fontsize="small")
            ax.set_title(f.title, fontsize="medium")
            ax.grid(True, alpha=0.3)
            fig.tight_layout()
            fig.savefig(path, format="png", dpi=100)
        finally:
            plt.close(fig)

    def __repr__(self):
        return "<viscodea.PaperResult: %d cases, %d runs>" % (len(self.cases), self.runs)


def _case_label(L, fig, case):
    """The legend label of case in figure fig, the CLI's (vsc_paper_case_label)."""
    buf = ctypes.create_string_buffer(128)
    L.vsc_paper_case_label(fig, case.encode(), buf, len(buf))
    return buf.value.decode()


def _shift_labels(L, p):
    """fig5's series: {id (the CSV's): legend label}, the CLI's."""
    out = {}
    for k in range(L.vsc_paper_n_shift_series()):
        sid, label = ctypes.create_string_buffer(128), ctypes.create_string_buffer(128)
        s30, shift = (ctypes.c_double * 3)(), (ctypes.c_double * 3)()
        if L.vsc_paper_shift_series(p, k, sid, label, len(label), s30, shift) == _OK:
            out[sid.value.decode()] = label.value.decode()
    return out


def _temp(outdir, name, data):
    fd, tmp = tempfile.mkstemp(prefix=".%s." % name, dir=outdir)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
    except BaseException:
        os.unlink(tmp)
        raise
    return tmp


def _pyplot(figures):
    """matplotlib.pyplot on a file backend, or None (figures=None and no
    matplotlib, or figures=False)."""
    if figures is False:
        return None
    try:
        import matplotlib

        matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt
    except ImportError:
        if figures:
            raise error("paper: figures=True needs matplotlib, which is not installed")
        return None
    return plt


def paper(outdir=None, figures=None, progress=None):
    """The seed paper's study (`viscodea paper -d OUTDIR`), in-process:
    every case of the seed on its embedded parameters, the "what it would
    take" studies, report.md and the CSV of each figure's data, byte for
    byte those of the CLI. outdir: where to write them (None: nothing is
    written; PaperResult.write() later), with the figures as PNG drawn
    with matplotlib (figures: None when installed, True required, False
    none). progress(done, total, what) as each step starts (a case, a
    study); true stops the study (StoppedError). The library runs with the
    GIL released. Returns a PaperResult."""
    lib = _core._lib()
    L = lib.L
    state = {"exc": None}

    def cb(done, total, what, user):
        try:
            return 1 if progress(int(done), int(total), what.decode()) else 0
        except BaseException as e:  # stop the library, raise after it returns
            state["exc"] = e
            return 1

    opt = Struct(lib, "vsc_paper_options")
    L.vsc_paper_options_default(opt.ptr)
    fn = _core.PAPER_CALLBACK(cb) if progress is not None else None
    if fn is not None:
        opt["progress"] = (_POINTER, ctypes.cast(fn, ctypes.c_void_p).value)
    p = ctypes.c_void_p()
    err = Error(lib)
    rc = L.vsc_paper_run(opt.ptr, ctypes.byref(p), err.ptr)
    _fail_progress(state)
    if rc != _OK:
        raise err.exception(rc)
    try:
        result = PaperResult(lib, p.value)
    finally:
        L.vsc_paper_free(p.value)
    if outdir is not None:
        result.write(os.fspath(outdir), figures=figures)
    return result
