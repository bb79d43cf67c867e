"""viscodea from Python: the C library (libviscodea.so) through ctypes.

    import viscodea
    res = viscodea.run("examples/paper-hydrogel.ini", set={"branch.beta.tau": 150.0})
    res.first_max_strain, res.steady_max_strain, res.shift
    res.cycles[0].max_strain   # a Record: the keys of `run --json`, also as attributes
    h = res.history()          # numpy arrays: time [s], voltage [V], stretch, areal_strain, xi_NAME
    cfg = viscodea.Config("examples/paper-hydrogel.ini"); cfg["voltage.peak"] = 3000
    viscodea.sweep(cfg, vary={"voltage.peak": [2000, 3000, 4000]}, jobs=2).frame()
    viscodea.stability(cfg).instantaneous.critical_voltage
    viscodea.fit("examples/fit/joint.ini", free=["equilibrium.mu", "branch.beta.tau"])
    r = viscodea.response("examples/loudspeaker-hydrogel.ini", np.logspace(-3, 4, 61))
    r.natural_frequency  # Hz (None without [inertia])
    r.h1_amplitude, r.h1_phase_deg, r.heat_per_cycle   # numpy arrays, one value per frequency

docs/python.md is the guide; docs/output.md lists every field.

The numbers are the library's own doubles, not a re-implementation: they
equal those of `viscodea run --json` bit for bit (same library, same keys).
SI units throughout; strains and stretches are dimensionless.

Errors raise a ViscodeaError subclass (viscodea.errors) with .status (a vsc_status code), .key ("section.key"
or ""), .message (the library's text, with file and line for INI files) and
.file, .line (the input file and line the error is about, or "" and 0).

Configuration files are read by the library's own INI reader (vsc_ini_read,
the reader of `viscodea run`): the same grammar, the same messages, and a
relative path in the file (a csv voltage trace) is relative to the file's
folder, as in the CLI.

The shared library is looked for in this order:
  1. the file named by the environment variable VISCODEA_LIBRARY;
  2. libviscodea.so.0.1 next to this package (a copy placed there);
  3. the lib directory of the prefix this package was installed into
     (recorded by `cmake --install` in viscodea/_paths.py);
  4. the system's search path (ctypes.util.find_library("viscodea")).

The library has no global state and ctypes releases the GIL during a call,
so independent runs may be made from several threads at once.
"""

import collections.abc

from . import errors
# the private names the tests use (layout checks)
from ._core import _CHARS, _DOUBLE, _INT, _LONG, _SIZE, _SONAME, _STRING, Record, _lib  # noqa: F401
from ._commands import (COMMANDS, FitResult, Response, ResponseResult, Result, StabilityResult, SweepResult, Table,
                        fit, response, response_config, run, run_config, stability, sweep)
from ._paper import PaperGrid, PaperResult, paper
from .config import Config
from .errors import (ConfigError, InputFileError, InputFormatError, MissingKeyError, NoConvergenceError,
                     NoEquilibriumError, NumericalError, OutOfMemoryError, SolverError, StoppedError,
                     UnknownKeyError, UnknownSectionError, ViscodeaError)

__all__ = [
    "Config", "run", "run_config", "fit", "sweep", "stability", "response", "response_config", "paper", "read_ini",
    "COMMANDS", "Result", "FitResult", "SweepResult", "StabilityResult", "ResponseResult", "Response", "Table",
    "PaperResult", "PaperGrid",
    "Record",
    "ViscodeaError", "ConfigError", "UnknownKeyError", "UnknownSectionError", "MissingKeyError",
    "InputFormatError", "InputFileError", "NumericalError", "SolverError", "NoEquilibriumError",
    "NoConvergenceError", "StoppedError", "OutOfMemoryError",
    "library_path", "version", "STATUS", "errors",
]


COMMANDS["paper"] = paper  # after _commands: paper's results are its Result and Table


def library_path():
    """Path of the shared library in use (loads it)."""
    return _lib().path


def version():
    """Version of the loaded library, "MAJOR.MINOR.PATCH"."""
    return _lib().version


def read_ini(path):
    """The configuration file as a nested dict {section: {key: text}}, every
    key checked by the library (unknown keys and bad values raise with file
    and line); Config(path).to_dict()."""
    return Config(path).to_dict()


class _Status(collections.abc.Mapping):
    """The library's status codes by name ("VSC_EINVAL": -1), read from the
    library (vsc_status_name over its VSC_STATUS_TABLE) on first use."""

    _codes = None

    def _table(self):
        if self._codes is None:
            L = _lib().L
            codes = {}
            for code in range(-64, 65):
                name = L.vsc_status_name(code)
                if name:
                    codes[name.decode()] = code
            type(self)._codes = codes
        return self._codes

    def __getitem__(self, name):
        return self._table()[name]

    def __iter__(self):
        return iter(self._table())

    def __len__(self):
        return len(self._table())

    def __repr__(self):
        return repr(dict(self._table()))


#: The library's status codes (vsc_status), by name.
STATUS = _Status()


