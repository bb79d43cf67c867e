"""viscodea from Python: the C library (libviscodea.so) through ctypes.

    import viscodea
    res = viscodea.run("examples/paper-hydrogel.ini", set={"branch.beta.tau": 150.0})
    res.first_max_strain, res.steady_max_strain, res.shift
    res.cycles[0]        # {"cycle": 1, "max_strain": ..., "time_of_max": ..., "residual_strain": ...}
    h = res.history()    # numpy arrays: time [s], voltage [V], stretch, areal_strain, xi_NAME

The numbers are the library's own doubles, not a re-implementation: they
equal those of `viscodea run --json` bit for bit (same library, same keys).
SI units throughout; strains and stretches are dimensionless.

Errors raise ViscodeaError with .status (a vsc_status code), .key ("section.key"
or "") and .message (the library's text, with file and line for INI files).

The shared library is looked for in this order:
  1. the file named by the environment variable VISCODEA_LIBRARY;
  2. libviscodea.so.0 next to this package (a copy placed there);
  3. the lib directory of the prefix this package was installed into
     (recorded by `cmake --install` in viscodea/_paths.py);
  4. the system's search path (ctypes.util.find_library("viscodea")).

The library has no global state and ctypes releases the GIL during a call,
so independent runs may be made from several threads at once.
"""

import ctypes
import ctypes.util
import math
import numbers
import os
import threading

__all__ = [
    "ViscodeaError",
    "Result",
    "run",
    "run_config",
    "read_ini",
    "library_path",
    "version",
    "STATUS",
]

#: The library's status codes (vsc_status), by name.
STATUS = {
    "VSC_OK": 0,
    "VSC_INSTABILITY": 1,
    "VSC_EINVAL": -1,
    "VSC_ENOMEM": -2,
    "VSC_ESOLVER": -3,
    "VSC_ENOEQUIL": -4,
    "VSC_ENOCONV": -5,
    "VSC_ERANGE": -6,
    "VSC_EUNKNOWN_KEY": -7,
    "VSC_EMISSING": -8,
}
_OK = 0
_INSTABILITY = 1
_EINVAL = -1
_EUNKNOWN_KEY = -7

# The soname this binding was written against (ABI major version).
_SONAME = "libviscodea.so.0"


class ViscodeaError(Exception):
    """A failure reported by the library (or by the INI reader in front of it).

    status  the library's vsc_status code (negative), see STATUS
    key     "section.key" concerned, or ""
    message the human-readable reason (file and line for INI input)
    """

    def __init__(self, message, status=_EINVAL, key=""):
        super().__init__(message)
        self.message = message
        self.status = status
        self.key = key


# ---------------------------------------------------------------------------
# Loading the shared library
# ---------------------------------------------------------------------------

_here = os.path.dirname(os.path.abspath(__file__))
_lock = threading.Lock()
_loaded = None  # _Lib once loaded


def _candidates():
    """(path or name, where it came from) in search order."""
    env = os.environ.get("VISCODEA_LIBRARY")
    if env:
        # An explicit choice is final: falling back would hide a mistake.
        return [(env, "VISCODEA_LIBRARY")]
    out = [(os.path.join(_here, _SONAME), "next to the package")]
    try:
        from . import _paths  # written by cmake --install

        libdir = _paths.LIBDIR
        if not os.path.isabs(libdir):
            libdir = os.path.normpath(os.path.join(_here, libdir))
        out.append((os.path.join(libdir, _SONAME), "install prefix"))
    except ImportError:
        pass
    found = ctypes.util.find_library("viscodea")
    if found:
        out.append((found, "system search path"))
    return out


class _Lib:
    """The loaded library with prototypes and the layouts it reports."""

    def __init__(self, path):
        self.path = path
        L = ctypes.CDLL(path)
        self.L = L
        vp, cp, i, d, sz = ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_double, ctypes.c_size_t
        proto = {
            "vsc_version": (cp, []),
            "vsc_status_string": (cp, [i]),
            "vsc_config_new": (vp, []),
            "vsc_config_free": (None, [vp]),
            "vsc_config_set": (i, [vp, cp, cp, cp, vp]),
            "vsc_config_validate": (i, [vp, vp]),
            "vsc_config_period_s": (d, [vp]),
            "vsc_config_active_volume_m3": (d, [vp]),
            "vsc_struct_size": (sz, [cp]),
            "vsc_struct_field": (i, [cp, cp, ctypes.POINTER(sz), ctypes.POINTER(i), ctypes.POINTER(sz)]),
            "vsc_run_options_default": (None, [vp]),
            "vsc_run": (i, [vp, vp, ctypes.POINTER(vp), vp]),
            "vsc_result_free": (None, [vp]),
            "vsc_result_n_cycles": (i, [vp]),
            "vsc_result_cycle": (vp, [vp, i]),
            "vsc_result_instability": (vp, [vp]),
            "vsc_result_steady": (vp, [vp]),
            "vsc_result_stats": (vp, [vp]),
            "vsc_result_first_max_strain": (d, [vp]),
            "vsc_result_last_max_strain": (d, [vp]),
            "vsc_result_shift": (d, [vp]),
            "vsc_result_history_rows": (sz, [vp]),
            "vsc_result_history_cols": (sz, [vp]),
            "vsc_result_history_data": (ctypes.POINTER(d), [vp]),
            "vsc_result_history_name": (cp, [vp, sz]),
        }
        for name, (res, args) in proto.items():
            try:
                fn = getattr(L, name)
            except AttributeError:
                raise ViscodeaError(
                    "%s has no function %s: the library is older than this binding" % (path, name)
                ) from None
            fn.restype = res
            fn.argtypes = args
        self.version = L.vsc_version().decode()
        self._fields = {}
        self.error_size = self.size("vsc_error")
        self.options_size = self.size("vsc_run_options")

    def size(self, type_name):
        n = self.L.vsc_struct_size(type_name.encode())
        if n == 0:
            raise ViscodeaError("%s does not describe struct %s" % (self.path, type_name))
        return n

    _KINDS = {0: ctypes.c_int, 1: ctypes.c_long, 2: ctypes.c_double, 3: None}

    def field(self, type_name, field, kind):
        """(offset, ctype or None for chars, size) of type_name.field, checked
        against the kind this binding expects."""
        k = (type_name, field, kind)
        if k not in self._fields:
            off, knd, size = ctypes.c_size_t(), ctypes.c_int(), ctypes.c_size_t()
            rc = self.L.vsc_struct_field(
                type_name.encode(), field.encode(), ctypes.byref(off), ctypes.byref(knd), ctypes.byref(size)
            )
            if rc != _OK or knd.value != kind:
                raise ViscodeaError(
                    "%s: %s.%s is missing or has another type: binding and library versions differ"
                    % (self.path, type_name, field)
                )
            self._fields[k] = (off.value, self._KINDS[kind], size.value)
        return self._fields[k]

    def read(self, ptr, type_name, field, kind):
        """The value of field in the struct at address ptr."""
        off, ctype, size = self.field(type_name, field, kind)
        addr = ptr + off
        if ctype is None:
            raw = ctypes.string_at(addr, size)
            return raw.split(b"\0", 1)[0].decode("utf-8", "replace")
        return ctype.from_address(addr).value

    def write(self, ptr, type_name, field, kind, value):
        off, ctype, _ = self.field(type_name, field, kind)
        ctype.from_address(ptr + off).value = value


_INT, _LONG, _DOUBLE, _CHARS = 0, 1, 2, 3


def _lib():
    global _loaded
    with _lock:
        if _loaded is None:
            tried = []
            for path, where in _candidates():
                if os.sep in path and not os.path.exists(path):
                    tried.append("%s (%s): no such file" % (path, where))
                    continue
                try:
                    _loaded = _Lib(path)
                    break
                except OSError as e:
                    tried.append("%s (%s): %s" % (path, where, e))
            if _loaded is None:
                raise ViscodeaError(
                    "cannot load the viscodea library; tried:\n  "
                    + "\n  ".join(tried or ["nothing"])
                    + "\nset VISCODEA_LIBRARY to the path of libviscodea.so"
                )
        return _loaded


def library_path():
    """Path of the shared library in use (loads it)."""
    return _lib().path


def version():
    """Version of the loaded library, "MAJOR.MINOR.PATCH"."""
    return _lib().version


# ---------------------------------------------------------------------------
# Configuration
# ---------------------------------------------------------------------------


class _Error:
    """A vsc_error the library fills, allocated at the size it reports."""

    def __init__(self, lib):
        self.lib = lib
        self.buf = ctypes.create_string_buffer(lib.error_size)
        self.ptr = ctypes.addressof(self.buf)

    def key(self):
        return self.lib.read(self.ptr, "vsc_error", "key", _CHARS)

    def message(self):
        return self.lib.read(self.ptr, "vsc_error", "message", _CHARS)


def _text(value, where):
    """A Python value as the text vsc_config_set parses: floats in their
    shortest round-trip form, so the library sees exactly this double."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        raise ViscodeaError("%s: expected a number or a name, got %r" % (where, value), _EINVAL, where)
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    raise ViscodeaError("%s: expected a number or a name, got %r" % (where, value), _EINVAL, where)


def _split_dotted(dotted):
    """'branch.beta.tau' -> ('branch.beta', 'tau'): the last dot separates the key."""
    if not isinstance(dotted, str):
        raise ViscodeaError("override key %r: expected 'SECTION.KEY'" % (dotted,), _EINVAL, str(dotted))
    section, dot, key = dotted.strip().rpartition(".")
    section, key = section.strip(), key.strip()
    if not dot or not section or not key:
        raise ViscodeaError(
            "override '%s': expected SECTION.KEY, e.g. branch.beta.tau" % dotted, _EINVAL, dotted
        )
    return section, key


class _Config:
    """A vsc_config on the C heap (vsc_config_new), freed with the object."""

    def __init__(self, lib):
        self.lib = lib
        self.ptr = lib.L.vsc_config_new()
        if not self.ptr:
            raise ViscodeaError("out of memory", STATUS["VSC_ENOMEM"])

    def __del__(self):
        if getattr(self, "ptr", None):
            self.lib.L.vsc_config_free(self.ptr)
            self.ptr = None

    def set(self, section, key, value, prefix):
        """vsc_config_set; on failure raise with prefix ("file:line: [s] k")."""
        err = _Error(self.lib)
        text = _text(value, "%s.%s" % (section, key))
        rc = self.lib.L.vsc_config_set(self.ptr, section.encode(), key.encode(), text.encode(), err.ptr)
        if rc != _OK:
            raise ViscodeaError("%s: %s" % (prefix, err.message()), rc, err.key() or "%s.%s" % (section, key))

    def section_known(self, name):
        """None if the library knows section name, else its reason."""
        err = _Error(self.lib)
        scratch = _Config(self.lib)
        rc = self.lib.L.vsc_config_set(scratch.ptr, name.encode(), b"", b"", err.ptr)
        msg = err.message()
        if rc == _EUNKNOWN_KEY and msg.startswith("unknown key"):
            return None
        return rc, msg


_BLANKS = " \t\r\f\v"


def _parse_ini(path):
    """The entries of an INI file as the CLI reads it: [(section, key, value,
    line)] and [(section, line)], comments (';' or '#' at the start of a
    line or after a blank) and surrounding blanks removed, keys
    case-sensitive, no interpolation, no continuation lines."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise ViscodeaError("cannot read configuration '%s': %s" % (path, e.strerror or e), _EINVAL) from None
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    lib = _lib()
    probe = _Config(lib)
    entries, sections, seen = [], [], {}
    section = ""
    for lineno, raw in enumerate(data.split(b"\n"), start=1):
        where = "%s:%d" % (path, lineno)
        if b"\0" in raw:
            raise ViscodeaError("%s: the line contains a NUL byte (is this a text file?)" % where)
        try:
            line = raw.decode("utf-8")
        except UnicodeDecodeError:
            raise ViscodeaError("%s: not UTF-8 text" % where) from None
        line = line.lstrip(_BLANKS)
        if not line or line[0] in ";#":
            continue
        for i in range(1, len(line)):
            if line[i] in ";#" and line[i - 1] in _BLANKS:
                line = line[:i]
                break
        line = line.rstrip(_BLANKS)
        if line.startswith("["):
            if not line.endswith("]"):
                if "]" in line:
                    raise ViscodeaError("%s: unexpected text after the section header" % where)
                raise ViscodeaError("%s: a section header needs a closing ']'" % where)
            name = line[1:-1].strip(_BLANKS)
            if not name:
                raise ViscodeaError("%s: empty section name '[]'" % where)
            if "[" in name or "]" in name:
                raise ViscodeaError("%s: a section name cannot contain '[' or ']'" % where)
            bad = probe.section_known(name)
            if bad is not None:
                raise ViscodeaError("%s: [%s]: %s" % (where, name, bad[1]), bad[0], name)
            section = name
            sections.append((name, lineno))
            continue
        cut = [i for i in (line.find("="), line.find(":")) if i >= 0]
        if not cut:
            raise ViscodeaError("%s: expected '[section]' or 'key = value', found '%s'" % (where, line[:60]))
        key = line[: min(cut)].rstrip(_BLANKS)
        value = line[min(cut) + 1 :].strip(_BLANKS)
        if not section:
            raise ViscodeaError(
                "%s: %s: key outside any section; put it below its [section] header" % (where, key), _EINVAL, key
            )
        if (section, key) in seen:
            raise ViscodeaError(
                "%s: [%s] %s: duplicate key, already set on line %d" % (where, section, key, seen[(section, key)]),
                _EINVAL,
                "%s.%s" % (section, key),
            )
        seen[(section, key)] = lineno
        entries.append((section, key, value, lineno))
    return entries, sections


def read_ini(path):
    """The configuration file as a nested dict {section: {key: text}}, every
    key checked by the library (unknown keys and bad values raise with file
    and line). Feed it, changed or not, to run_config()."""
    entries, sections = _parse_ini(path)
    cfg = _Config(_lib())
    out = {name: {} for name, _ in sections}
    for section, key, value, line in entries:
        cfg.set(section, key, value, "%s:%d: [%s] %s" % (path, line, section, key))
        out.setdefault(section, {})[key] = value
    return out


def _flatten(config):
    """Nested dict -> [(section, key, value)]; {"branch": {"beta": {...}}}
    is accepted for {"branch.beta": {...}}."""
    if not isinstance(config, dict):
        raise ViscodeaError("the configuration must be a dict of sections, got %s" % type(config).__name__)
    out, empty = [], []
    for section, keys in config.items():
        if not isinstance(keys, dict):
            raise ViscodeaError(
                "[%s]: expected a dict of keys, got %s" % (section, type(keys).__name__), _EINVAL, str(section)
            )
        if section == "branch" and keys and all(isinstance(v, dict) for v in keys.values()):
            for name, sub in keys.items():
                sub_out, sub_empty = _flatten({"branch.%s" % name: sub})
                out += sub_out
                empty += sub_empty
            continue
        if not keys:
            empty.append(section)
        for key, value in keys.items():
            out.append((section, key, value))
    return out, empty


def _build(entries, empty_sections, overrides, where_of):
    lib = _lib()
    cfg = _Config(lib)
    for name in empty_sections:
        bad = cfg.section_known(name)
        if bad is not None:
            raise ViscodeaError("%s[%s]: %s" % (where_of(name, None), name, bad[1]), bad[0], name)
        # An empty [branch.NAME] still declares a branch, as in the CLI:
        # created with the default model so validation names what it lacks.
        if name.startswith("branch."):
            cfg.set(name, "model", "gent", "[%s]" % name)
    for section, key, value in entries:
        cfg.set(section, key, value, "%s[%s] %s" % (where_of(section, key), section, key))
    for dotted, value in (overrides or {}).items():
        section, key = _split_dotted(dotted)
        cfg.set(section, key, value, "set %s" % dotted)
    return cfg


def run(path, set=None, history=True, steady=True):
    """Simulate the configuration file path (INI, as `viscodea run` reads it).

    set      {"section.key": value} overrides applied after the file, like
             `--set section.key=value` (the last dot separates the key)
    history  record the time history (Result.history())
    steady   compute the periodic steady state (limit cycle)

    Returns a Result; also when the run ended at an instability
    (Result.instability is then a dict). Raises ViscodeaError otherwise.
    """
    path = os.fspath(path)
    entries, sections = _parse_ini(path)
    lines = {(s, k): line for s, k, _, line in entries}
    lines.update({(s, None): line for s, line in sections})
    keyed = {s for s, _, _, _ in entries}
    empty = [s for s, _ in sections if s not in keyed]

    def where_of(section, key):
        return "%s:%d: " % (path, lines.get((section, key), 0))

    cfg = _build([(s, k, v) for s, k, v, _ in entries], empty, set, where_of)
    return _run(cfg, history, steady, path)


def run_config(config, set=None, history=True, steady=True):
    """Simulate a configuration given as a nested dict, without a file:

        viscodea.run_config({
            "elastomer": {"thickness": 1e-3, "prestretch": 3, "permittivity": 4.11e-11},
            "equilibrium": {"model": "gent", "mu": 24.5e3, "jlim": 110},
            "branch.beta": {"mu": 40e3, "jlim": 55, "tau": 400},
            "electrode": {"thickness": 0.5e-3, "mu": 0.6e3, "jlim": 500},
            "voltage": {"peak": 4000, "ramp": 250, "cycles": 30},
        })

    Sections and keys are those of the INI files (SI units); values are
    numbers or names. set, history and steady as for run().
    """
    entries, empty = _flatten(config)
    cfg = _build(entries, empty, set, lambda s, k: "")
    return _run(cfg, history, steady, None)


def _finite(x):
    """JSON's convention, as in `run --json`: a non-finite number is null."""
    return x if math.isfinite(x) else None


def _run(cfg, history, steady, path):
    lib = _lib()
    opt = ctypes.create_string_buffer(lib.options_size)
    optp = ctypes.addressof(opt)
    lib.L.vsc_run_options_default(optp)
    lib.write(optp, "vsc_run_options", "record_history", _INT, 1 if history else 0)
    lib.write(optp, "vsc_run_options", "compute_steady", _INT, 1 if steady else 0)
    # as `viscodea run`: the energy per cycle is accounted
    lib.write(optp, "vsc_run_options", "compute_energy", _INT, 1)
    err = _Error(lib)
    res = ctypes.c_void_p()
    rc = lib.L.vsc_run(cfg.ptr, optp, ctypes.byref(res), err.ptr)
    if rc < 0 or not res.value:
        prefix = "%s: " % path if path else ""
        raise ViscodeaError(
            "%s%s: %s" % (prefix, lib.L.vsc_status_string(rc).decode(), err.message()), rc, err.key()
        )
    try:
        return Result(lib, cfg, res.value, rc, bool(history))
    finally:
        lib.L.vsc_result_free(res.value)


# ---------------------------------------------------------------------------
# Results
# ---------------------------------------------------------------------------

# JSON key -> (C field of vsc_cycle, kind): the keys of `viscodea run --json`.
_CYCLE_KEYS = [
    ("cycle", "cycle", _INT),
    ("max_strain", "max_strain", _DOUBLE),
    ("time_of_max", "time_of_max_s", _DOUBLE),
    ("residual_strain", "residual_strain", _DOUBLE),
    # energies per cycle, J per m^3 of reference elastomer (docs/energy.md)
    ("electrical_work", "electrical_work_J_per_m3", _DOUBLE),
    ("dissipation", "dissipation_J_per_m3", _DOUBLE),
    ("mechanical_work", "mechanical_work_J_per_m3", _DOUBLE),
    ("stored_energy_change", "stored_energy_change_J_per_m3", _DOUBLE),
    ("resistor_heat", "resistor_heat_J_per_m3", _DOUBLE),
    ("film_peak_voltage", "film_peak_V", _DOUBLE),
]
# steady JSON key -> C field of vsc_steady (null unless found)
_STEADY_ENERGY_KEYS = [
    ("dissipation", "dissipation_J_per_m3"),
    ("electrical_work", "electrical_work_J_per_m3"),
    ("resistor_heat", "resistor_heat_J_per_m3"),
    ("film_peak_voltage", "film_peak_V"),
]
_INSTABILITY_KEYS = [
    ("time", "time_s", _DOUBLE),
    ("voltage", "voltage_V", _DOUBLE),
    ("stretch", "stretch", _DOUBLE),
    ("cycle", "cycle", _INT),
    ("strain", "strain", _DOUBLE),
]
_STATS_KEYS = ["steps", "rhs_evals", "jac_evals", "root_evals", "newton_iters"]


def _value(v, kind):
    return _finite(v) if kind == _DOUBLE else v


def _history_key(name):
    """History column name without its unit suffix: time_s -> time,
    voltage_V -> voltage; stretch, xi_NAME and areal_strain are kept."""
    for unit in ("_s", "_V"):
        if name in ("time" + unit, "voltage" + unit):
            return name[: -len(unit)]
    return name


class Result:
    """What a run produced; plain Python values, independent of the library.

    status                 "ok" or "instability"
    cycles                 [{"cycle", "max_strain", "time_of_max" [s], "residual_strain",
                            "electrical_work", "dissipation", "mechanical_work",
                            "stored_energy_change", "resistor_heat" [J/m^3], "film_peak_voltage" [V]}]
    first_max_strain       maximum areal strain of cycle 1 (None: no cycle completed)
    last_max_strain        same for the last completed cycle
    steady_max_strain      maximum areal strain of the periodic steady state (None: not found)
    steady_residual_strain areal strain at the end of the steady cycle
    last_residual_strain   areal strain at the end of the last completed cycle
    shift                  steady_max_strain - first_max_strain (None without both)
    instability            None, or {"time" [s], "voltage" [V], "stretch", "cycle", "strain"}
    steady                 {"found", "iterations", "map_residual", "time_of_max" [s], "note",
                            "dissipation", "electrical_work", "resistor_heat" [J/m^3 per cycle],
                            "film_peak_voltage" [V]}
    stats                  solver counters {"steps", "rhs_evals", ...}
    period_s               duration of one voltage cycle [s]
    active_volume_m3       reference volume of the electroded elastomer [m^3] (None without
                           geometry.electrode_radius): J/m^3 times it is joules
    version                library version
    """

    def __init__(self, lib, cfg, res, rc, with_history):
        L = lib.L
        self.status = "instability" if rc == _INSTABILITY else "ok"
        self.version = lib.version
        self.cycles = []
        for i in range(L.vsc_result_n_cycles(res)):
            c = L.vsc_result_cycle(res, i)
            self.cycles.append(
                {k: _value(lib.read(c, "vsc_cycle", f, kind), kind) for k, f, kind in _CYCLE_KEYS}
            )
        self.first_max_strain = _finite(L.vsc_result_first_max_strain(res))
        self.last_max_strain = _finite(L.vsc_result_last_max_strain(res))
        st = L.vsc_result_steady(res)
        found = lib.read(st, "vsc_steady", "found", _INT) != 0
        self.steady_max_strain = _finite(lib.read(st, "vsc_steady", "max_strain", _DOUBLE)) if found else None
        self.steady_residual_strain = (
            _finite(lib.read(st, "vsc_steady", "residual_strain", _DOUBLE)) if found else None
        )
        self.shift = _finite(L.vsc_result_shift(res))
        self.last_residual_strain = self.cycles[-1]["residual_strain"] if self.cycles else None
        inst = L.vsc_result_instability(res)
        if inst and lib.read(inst, "vsc_instability", "occurred", _INT):
            self.instability = {
                k: _value(lib.read(inst, "vsc_instability", f, kind), kind) for k, f, kind in _INSTABILITY_KEYS
            }
            # As `run --json`: what stopped the run, and where (shape = circular)
            kind = lib.read(inst, "vsc_instability", "kind", _INT)
            self.instability["kind"] = "wrinkling" if kind == 2 else "pull-in"
            self.instability["radius_m"] = _finite(lib.read(inst, "vsc_instability", "radius_m", _DOUBLE))
            self.instability["deformed_radius_m"] = _finite(
                lib.read(inst, "vsc_instability", "deformed_radius_m", _DOUBLE)
            )
            if kind == 2:
                direction = lib.read(inst, "vsc_instability", "direction", _INT)
                self.instability["direction"] = "radial" if direction == 1 else "hoop"
        else:
            self.instability = None
        iterations = lib.read(st, "vsc_steady", "iterations", _INT)
        self.steady = {
            "found": found,
            "iterations": iterations,
            # As `run --json`: no residual when the root finder never ran.
            "map_residual": _finite(lib.read(st, "vsc_steady", "map_residual", _DOUBLE))
            if found or iterations > 0
            else None,
            "time_of_max": _finite(lib.read(st, "vsc_steady", "time_of_max_s", _DOUBLE)) if found else None,
            "note": lib.read(st, "vsc_steady", "note", _CHARS),
        }
        for k, f in _STEADY_ENERGY_KEYS:
            self.steady[k] = _finite(lib.read(st, "vsc_steady", f, _DOUBLE)) if found else None
        sp = L.vsc_result_stats(res)
        self.stats = {k: lib.read(sp, "vsc_stats", k, _LONG) for k in _STATS_KEYS}
        self.period_s = _finite(L.vsc_config_period_s(cfg.ptr))
        self.active_volume_m3 = _finite(L.vsc_config_active_volume_m3(cfg.ptr))
        self._history = None
        if with_history:
            self._history = self._copy_history(L, res)

    @staticmethod
    def _copy_history(L, res):
        import numpy as np

        rows = L.vsc_result_history_rows(res)
        cols = L.vsc_result_history_cols(res)
        names = [L.vsc_result_history_name(res, j).decode() for j in range(cols)]
        if rows == 0 or cols == 0:
            return {_history_key(n): np.empty(0) for n in names}
        data = np.ctypeslib.as_array(L.vsc_result_history_data(res), shape=(rows, cols)).copy()
        return {_history_key(n): data[:, j].copy() for j, n in enumerate(names)}

    def history(self):
        """The time history as a dict of numpy arrays (copies):
        time [s], voltage [V], stretch, xi_NAME (one per branch), areal_strain.
        Raises ViscodeaError when the run was made with history=False."""
        if self._history is None:
            raise ViscodeaError("no history: the run was made with history=False")
        return {k: v.copy() for k, v in self._history.items()}

    def to_dict(self):
        """The results as the keys of `viscodea run --json` (without
        "parameters"): equal to its values."""
        return {
            "cycles": [dict(c) for c in self.cycles],
            "first_max_strain": self.first_max_strain,
            "last_max_strain": self.last_max_strain,
            "steady_max_strain": self.steady_max_strain,
            "steady_residual_strain": self.steady_residual_strain,
            "shift": self.shift,
            "instability": dict(self.instability) if self.instability else None,
            "last_residual_strain": self.last_residual_strain,
            "steady": dict(self.steady),
            "stats": dict(self.stats),
            "version": self.version,
            "status": self.status,
            "period_s": self.period_s,
            "active_volume_m3": self.active_volume_m3,
        }

    def __repr__(self):
        return "<viscodea.Result %s: %d cycles, first_max_strain=%r, steady_max_strain=%r>" % (
            self.status,
            len(self.cycles),
            self.first_max_strain,
            self.steady_max_strain,
        )
