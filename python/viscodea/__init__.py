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

    r = viscodea.response("examples/loudspeaker-hydrogel.ini", np.logspace(-3, 4, 61))
    r.natural_frequency  # Hz (None without [inertia])
    r.h1_amplitude       # numpy arrays, one value per frequency (NaN: none)
    r.status             # ["ok", ...]

The library has no global state and ctypes releases the GIL during a call,
so independent runs may be made from several threads at once.
"""

import collections.abc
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
    "Response",
    "response",
    "response_config",
    "read_ini",
    "library_path",
    "version",
    "STATUS",
]

_OK = 0
_INSTABILITY = 1
_EINVAL = -1
_ENOMEM = -2

# The soname this binding was written against: libviscodea.so.MAJOR.MINOR
# while the major version is 0 (a new minor version may change the ABI).
_SONAME = "libviscodea.so.0.1"


class ViscodeaError(Exception):
    """A failure reported by the library.

    status  the library's vsc_status code (negative), see STATUS
    key     "section.key" concerned, or ""
    message the human-readable reason (file and line for INI input)
    file    the input file whose content is at fault, or ""
    line    its 1-based line, or 0
    """

    def __init__(self, message, status=_EINVAL, key="", file="", line=0):
        super().__init__(message)
        self.message = message
        self.status = status
        self.key = key
        self.file = file
        self.line = line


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
            "vsc_config_declare_section": (i, [vp, cp, vp]),
            "vsc_config_override": (i, [vp, cp, cp, vp]),
            "vsc_config_get_text": (i, [vp, cp, cp, sz, vp]),
            "vsc_ini_read": (i, [cp, ctypes.POINTER(vp), vp]),
            "vsc_ini_free": (None, [vp]),
            "vsc_ini_override": (i, [vp, cp, cp, vp]),
            "vsc_ini_config": (i, [vp, vp, i, vp]),
            "vsc_ini_locate": (i, [vp, vp]),
            "vsc_ini_n_entries": (sz, [vp]),
            "vsc_ini_entry": (i, [vp, sz, ctypes.POINTER(cp), ctypes.POINTER(cp), ctypes.POINTER(cp),
                                  ctypes.POINTER(i)]),
            "vsc_config_validate": (i, [vp, vp]),
            "vsc_config_period_s": (d, [vp]),
            "vsc_config_active_volume_m3": (d, [vp]),
            "vsc_struct_size": (sz, [cp]),
            "vsc_struct_field": (i, [cp, cp, ctypes.POINTER(sz), ctypes.POINTER(i), ctypes.POINTER(sz)]),
            "vsc_run_options_default": (None, [vp]),
            "vsc_response_options_default": (None, [vp]),
            "vsc_response_run": (i, [vp, ctypes.POINTER(d), sz, vp, vp, vp]),
            "vsc_response_natural_frequency": (i, [vp, ctypes.POINTER(d), vp]),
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
            "vsc_result_summary": (i, [vp, vp]),
            "vsc_status_name": (cp, [i]),
            "vsc_schema_group": (vp, [i]),
            "vsc_schema_n_fields": (i, [i]),
            "vsc_schema_field": (vp, [i, i]),
            "vsc_schema_match": (i, [i, cp, cp, sz]),
            "vsc_schema_present": (i, [vp, vp]),
            "vsc_schema_value_name": (cp, [vp, i, cp, sz]),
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

    _KINDS = {0: ctypes.c_int, 1: ctypes.c_long, 2: ctypes.c_double, 3: None, 4: ctypes.c_char_p,
              5: ctypes.c_size_t}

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
        value = ctype.from_address(addr).value
        return value.decode("utf-8") if isinstance(value, bytes) else value

    def write(self, ptr, type_name, field, kind, value):
        off, ctype, _ = self.field(type_name, field, kind)
        ctype.from_address(ptr + off).value = value


_INT, _LONG, _DOUBLE, _CHARS, _STRING, _SIZE = 0, 1, 2, 3, 4, 5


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

    def raise_(self, rc, message=None):
        """Raise ViscodeaError with this error's key, file and line."""
        raise ViscodeaError(
            self.message() if message is None else message,
            rc,
            self.key(),
            self.lib.read(self.ptr, "vsc_error", "file", _CHARS),
            self.lib.read(self.ptr, "vsc_error", "line", _INT),
        )


def _call(lib, fn, *args, prefix=None):
    """fn(*args, err): raise ViscodeaError unless it returns VSC_OK; prefix
    ("[section] key") goes before the library's message."""
    err = _Error(lib)
    rc = fn(*args, err.ptr)
    if rc != _OK:
        err.raise_(rc, None if prefix is None else "%s: %s" % (prefix, err.message()))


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


def _assignment(dotted, value):
    """("branch.beta.tau", 150.0) -> (b"branch.beta.tau=150.0", b"set branch.beta.tau"):
    the library splits it (the last dot of the key separates the section)."""
    if not isinstance(dotted, str):
        raise ViscodeaError("override key %r: expected 'SECTION.KEY'" % (dotted,), _EINVAL, str(dotted))
    return ("%s=%s" % (dotted, _text(value, dotted))).encode(), ("set %s" % dotted).encode()


class _Config:
    """A vsc_config on the C heap (vsc_config_new), freed with the object."""

    def __init__(self, lib):
        self.lib = lib
        self.ptr = lib.L.vsc_config_new()
        if not self.ptr:
            raise ViscodeaError("out of memory", _ENOMEM)

    def __del__(self):
        if getattr(self, "ptr", None):
            self.lib.L.vsc_config_free(self.ptr)
            self.ptr = None

    def declare(self, section):
        """vsc_config_declare_section: a section without keys (an empty
        [branch.NAME] is created, so that validation names what it lacks)."""
        _call(self.lib, self.lib.L.vsc_config_declare_section, self.ptr, section.encode(), prefix="[%s]" % section)

    def set(self, section, key, value):
        """vsc_config_set; on failure raise "[section] key: reason"."""
        text = _text(value, "%s.%s" % (section, key))
        _call(self.lib, self.lib.L.vsc_config_set, self.ptr, section.encode(), key.encode(), text.encode(),
              prefix="[%s] %s" % (section, key))

    def override(self, dotted, value):
        """vsc_config_override: set={"section.key": value}."""
        _call(self.lib, self.lib.L.vsc_config_override, self.ptr, *_assignment(dotted, value))

    def text(self, dotted):
        """vsc_config_get_text: the key's value as the library writes it."""
        buf = ctypes.create_string_buffer(4096)
        _call(self.lib, self.lib.L.vsc_config_get_text, self.ptr, dotted.encode(), buf, len(buf))
        return buf.value.decode("utf-8")


class _Ini:
    """An INI file as the library reads it (vsc_ini_read), with overrides."""

    def __init__(self, lib, path):
        self.lib = lib
        self.ptr = None
        ini = ctypes.c_void_p()
        _call(lib, lib.L.vsc_ini_read, os.fsencode(path), ctypes.byref(ini))
        self.ptr = ini.value

    def __del__(self):
        if getattr(self, "ptr", None):
            self.lib.L.vsc_ini_free(self.ptr)
            self.ptr = None

    def override(self, dotted, value):
        _call(self.lib, self.lib.L.vsc_ini_override, self.ptr, *_assignment(dotted, value))

    def config(self):
        """The configuration (vsc_ini_config), every key checked with its line."""
        cfg = _Config(self.lib)
        _call(self.lib, self.lib.L.vsc_ini_config, self.ptr, cfg.ptr, 0)
        return cfg

    def locate(self, err):
        """Point a key's error at the line (or override) that set the key."""
        self.lib.L.vsc_ini_locate(self.ptr, err.ptr)

    def entries(self):
        """[(section, key or None, value or None, line)] in the order of the file."""
        out = []
        sec, key, val, line = ctypes.c_char_p(), ctypes.c_char_p(), ctypes.c_char_p(), ctypes.c_int()
        for i in range(self.lib.L.vsc_ini_n_entries(self.ptr)):
            self.lib.L.vsc_ini_entry(self.ptr, i, ctypes.byref(sec), ctypes.byref(key), ctypes.byref(val),
                                     ctypes.byref(line))
            dec = lambda b: None if b is None else b.decode("utf-8")
            out.append((dec(sec.value), dec(key.value), dec(val.value), line.value))
        return out


def read_ini(path):
    """The configuration file as a nested dict {section: {key: text}}, every
    key checked by the library (unknown keys and bad values raise with file
    and line). A relative [voltage] file is given resolved against the
    file's folder, as the library reads it, so that the dict runs from any
    working directory. Feed it, changed or not, to run_config()."""
    ini = _Ini(_lib(), os.fspath(path))
    cfg = ini.config()
    out = {}
    for section, key, value, _ in ini.entries():
        keys = out.setdefault(section, {})
        if key is not None:
            keys[key] = cfg.text("voltage.file") if (section, key) == ("voltage", "file") else value
    return out


def _flatten(config):
    """Nested dict -> [(section, key, value)] and the sections without keys;
    {"branch": {"beta": {...}}} is accepted for {"branch.beta": {...}}."""
    if not isinstance(config, dict):
        raise ViscodeaError("the configuration must be a dict of sections, got %s" % type(config).__name__)
    out, sections = [], []
    for section, keys in config.items():
        if not isinstance(keys, dict):
            raise ViscodeaError(
                "[%s]: expected a dict of keys, got %s" % (section, type(keys).__name__), _EINVAL, str(section)
            )
        if section == "branch" and keys and all(isinstance(v, dict) for v in keys.values()):
            for name, sub in keys.items():
                sub_out, sub_sections = _flatten({"branch.%s" % name: sub})
                out += sub_out
                sections += sub_sections
            continue
        sections.append(section)
        for key, value in keys.items():
            out.append((section, key, value))
    return out, sections


def _file_config(path, set):
    """(the _Ini, its _Config) of the INI file path with set's overrides."""
    ini = _Ini(_lib(), path)
    for dotted, value in (set or {}).items():
        ini.override(dotted, value)
    return ini, ini.config()


def _dict_config(config, set):
    """The _Config of a nested dict (run_config()) with set's overrides."""
    entries, sections = _flatten(config)
    cfg = _Config(_lib())
    for section in sections:
        cfg.declare(section)
    for section, key, value in entries:
        cfg.set(section, key, value)
    for dotted, value in (set or {}).items():
        cfg.override(dotted, value)
    return cfg


def run(path, set=None, history=True, steady=True):
    """Simulate the configuration file path (INI, as `viscodea run` reads it:
    the library's reader; a relative trace file is beside the INI file).

    set      {"section.key": value} overrides applied after the file, like
             `--set section.key=value` (the last dot separates the key; a
             relative path given here is relative to the working directory)
    history  record the time history (Result.history())
    steady   compute the periodic steady state (limit cycle)

    Returns a Result; also when the run ended at an instability
    (Result.instability is then a dict). Raises ViscodeaError otherwise.
    """
    path = os.fspath(path)
    ini, cfg = _file_config(path, set)
    return _run(cfg, history, steady, path, ini)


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
    return _run(_dict_config(config, set), history, steady, None, None)


def _finite(x):
    """JSON's convention, as in `run --json`: a non-finite number is null."""
    return x if math.isfinite(x) else None


def _raise_failure(lib, err, rc, path, ini):
    """Raise the library's failure rc: a key's error names the line (or the
    override) that set it; one that names its place ("FILE:LINE: ...") as
    it is; any other after the file and the status's name."""
    if ini is not None and err.key():
        ini.locate(err)
        err.raise_(rc)
    if lib.read(err.ptr, "vsc_error", "file", _CHARS):
        err.raise_(rc)
    prefix = "%s: " % path if path else ""
    err.raise_(rc, "%s%s: %s" % (prefix, lib.L.vsc_status_string(rc).decode(), err.message()))


def _run(cfg, history, steady, path, ini):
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
        _raise_failure(lib, err, rc, path, ini)
    try:
        return Result(lib, cfg, res.value, rc, bool(history))
    finally:
        lib.L.vsc_result_free(res.value)


# ---------------------------------------------------------------------------
# Results
# ---------------------------------------------------------------------------

# The result schema (include/viscodea/schema.h, docs/output.md): the library
# describes every output field (name, C offset, storage, type, unit); the
# result objects below are built by iterating it, so that their keys are
# those of `viscodea run --json` by construction.

_TYPE_REAL, _TYPE_COUNT, _TYPE_BOOL, _TYPE_ENUM, _TYPE_STATUS, _TYPE_TEXT = range(6)
_FIELD_PRESENCE = 1
_FIELD_EXTRA = 32


class _Field:
    """One field of the schema (a vsc_field_desc), read through the layout
    the library reports for vsc_field_desc."""

    __slots__ = ("ptr", "name", "column", "member", "offset", "kind", "size", "type", "unit", "values",
                 "flags", "label", "meaning", "presence")

    def __init__(self, lib, ptr):
        self.ptr = ptr
        for attr in self.__slots__[1:]:
            kind = _STRING if attr in ("name", "column", "member", "unit", "values", "label", "meaning") else (
                _SIZE if attr in ("offset", "size", "presence") else _INT)
            setattr(self, attr, lib.read(ptr, "vsc_field_desc", attr, kind))


class _Schema:
    """The groups of the schema by name ("summary", "cycle", ...): their
    index, description and fields."""

    def __init__(self, lib):
        self.lib = lib
        self.groups = {}
        g = 0
        while True:
            gp = lib.L.vsc_schema_group(g)
            if not gp:
                break
            name = lib.read(gp, "vsc_group_desc", "name", _STRING)
            fields = [_Field(lib, lib.L.vsc_schema_field(g, i)) for i in range(lib.L.vsc_schema_n_fields(g))]
            self.groups[name] = (g, lib.read(gp, "vsc_group_desc", "key", _STRING), fields)
            g += 1

    def index(self, group):
        return self.groups[group][0]

    def record(self, group, ptr):
        """The record at ptr as a dict of its output fields (None when the
        record holds no values: an instability that did not occur)."""
        lib = self.lib
        _, _, fields = self.groups[group]
        if not ptr or (fields and not lib.L.vsc_schema_present(fields[0].ptr, ptr)):
            return None
        out = {}
        for f in fields:
            if f.flags & _FIELD_PRESENCE:
                continue
            out[f.name] = self.value(f, ptr)
        return out

    def value(self, f, ptr):
        """Field f of the record at ptr, as JSON has it: a float (None when
        not finite), an int, a bool, an enum's name (None for an empty one)
        or a str."""
        lib = self.lib
        if f.type == _TYPE_TEXT:
            raw = ctypes.string_at(ptr + f.offset, f.size)
            return raw.split(b"\0", 1)[0].decode("utf-8", "replace")
        v = lib._KINDS[f.kind].from_address(ptr + f.offset).value
        if f.type == _TYPE_REAL:
            return _finite(v)
        if f.type == _TYPE_BOOL:
            return v != 0
        if f.type in (_TYPE_ENUM, _TYPE_STATUS):
            buf = ctypes.create_string_buffer(64)
            name = lib.L.vsc_schema_value_name(f.ptr, v, buf, len(buf))
            return name.decode() if name is not None else None
        return int(v)

    def key(self, group, column):
        """The output key of a column as a result names it ("time_s" ->
        "time", "xi_beta" -> "xi_beta"); the column itself when the schema
        does not know it."""
        buf = ctypes.create_string_buffer(256)
        if self.lib.L.vsc_schema_match(self.index(group), column.encode(), buf, len(buf)) < 0:
            return column
        return buf.value.decode()


_schema_cache = None


def _schema():
    global _schema_cache
    lib = _lib()  # takes _lock itself
    with _lock:
        if _schema_cache is None:
            _schema_cache = _Schema(lib)
        return _schema_cache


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
    cycles       [{"cycle", "max_strain", "time_of_max" [s], ...}], one dict per completed cycle
    instability  None, or {"time" [s], "voltage" [V], "stretch", "cycle", "strain", "kind", ...}
    steady       {"found", "max_strain", "iterations", "map_residual", ...}
    stats        solver counters {"steps", "rhs_evals", ...}

    SI units throughout; a value that does not exist is None.
    """

    def __init__(self, lib, cfg, res, rc, with_history):
        L = lib.L
        sc = _schema()
        self._keys = []
        summary = ctypes.create_string_buffer(lib.size("vsc_summary"))
        L.vsc_result_summary(res, ctypes.addressof(summary))
        self.cycles = [sc.record("cycle", L.vsc_result_cycle(res, i)) for i in range(L.vsc_result_n_cycles(res))]
        self._keys.append("cycles")
        for k, v in sc.record("summary", ctypes.addressof(summary)).items():
            setattr(self, k, v)
            self._keys.append(k)
        self.instability = sc.record("instability", L.vsc_result_instability(res))
        self.steady = sc.record("steady", L.vsc_result_steady(res))
        self.stats = sc.record("stats", L.vsc_result_stats(res))
        self._keys += ["instability", "steady", "stats"]
        self._history = None
        if with_history:
            self._history = self._copy_history(L, res, sc)

    @staticmethod
    def _copy_history(L, res, sc):
        import numpy as np

        rows = L.vsc_result_history_rows(res)
        cols = L.vsc_result_history_cols(res)
        keys = [sc.key("history", L.vsc_result_history_name(res, j).decode()) for j in range(cols)]
        if rows == 0 or cols == 0:
            return {k: np.empty(0) for k in keys}
        data = np.ctypeslib.as_array(L.vsc_result_history_data(res), shape=(rows, cols)).copy()
        return {k: data[:, j].copy() for j, k in enumerate(keys)}

    def history(self):
        """The time history as a dict of numpy arrays (copies), keyed by the
        schema's names without units: time [s], voltage [V], stretch,
        xi_NAME (one per branch; a finite-linear branch also has xi3_NAME),
        areal_strain; film_voltage [V] and
        charge [C] with a series resistance. Raises ViscodeaError when the
        run was made with history=False."""
        if self._history is None:
            raise ViscodeaError("no history: the run was made with history=False")
        return {k: v.copy() for k, v in self._history.items()}

    def to_dict(self):
        """The results as the keys of `viscodea run --json` (without
        "parameters"): equal to its values."""
        out = {}
        for k in self._keys:
            v = getattr(self, k)
            out[k] = [dict(c) for c in v] if k == "cycles" else (dict(v) if isinstance(v, dict) else v)
        return out

    def __repr__(self):
        return "<viscodea.Result %s: %d cycles, first_max_strain=%r, steady_max_strain=%r>" % (
            self.status,
            len(self.cycles),
            self.first_max_strain,
            self.steady_max_strain,
        )


# ---------------------------------------------------------------------------
# Frequency response
# ---------------------------------------------------------------------------


def response(path, frequencies, set=None, jobs=1, qs_ratio=None):
    """The frequency response of the configuration file path, as `viscodea
    response PATH --frequencies ...` computes it (vsc_response_run): at
    each frequency of its sine (voltage.waveform = sine, either form) the
    periodic steady state, found by shooting, each frequency from the
    previous one's orbit (docs/dynamics.md).

    frequencies  Hz, > 0: a sequence or numpy array (e.g. np.logspace(-3, 4, 61))
    set          {"section.key": value} overrides, as for run()
    jobs         threads for the monodromy matrices (the results do not depend on it)
    qs_ratio     with [inertia], the quasi-static model below f0 / qs_ratio
                 (None: the library's default, 1000; 30 for shape = circular)

    Returns a Response. A frequency whose orbit reaches an instability or
    is not periodic says so in its status; ViscodeaError is raised only
    for a configuration or arguments the library refuses.
    """
    path = os.fspath(path)
    ini, cfg = _file_config(path, set)
    return _response(cfg, frequencies, jobs, qs_ratio, path, ini)


def response_config(config, frequencies, set=None, jobs=1, qs_ratio=None):
    """response() of a configuration given as a nested dict (as for
    run_config())."""
    return _response(_dict_config(config, set), frequencies, jobs, qs_ratio, None, None)


def _response(cfg, frequencies, jobs, qs_ratio, path, ini):
    import numpy as np

    lib = _lib()
    try:
        freq = np.array(frequencies, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise ViscodeaError("frequencies: expected numbers (Hz), got %r" % (frequencies,)) from None
    if freq.size == 0:
        raise ViscodeaError("frequencies: expected at least one frequency (Hz)")
    if isinstance(jobs, bool) or not isinstance(jobs, numbers.Integral):
        raise ViscodeaError("jobs: expected a whole number, got %r" % (jobs,))
    opt = ctypes.create_string_buffer(lib.size("vsc_response_options"))
    optp = ctypes.addressof(opt)
    lib.L.vsc_response_options_default(optp)
    lib.write(optp, "vsc_response_options", "jobs", _INT, int(jobs))
    if qs_ratio is not None:
        if isinstance(qs_ratio, bool) or not isinstance(qs_ratio, numbers.Real) or not qs_ratio > 0:
            raise ViscodeaError("qs_ratio: expected a ratio > 0, got %r" % (qs_ratio,))
        lib.write(optp, "vsc_response_options", "qs_ratio", _DOUBLE, float(qs_ratio))
    point_size = lib.size("vsc_response_point")
    points = ctypes.create_string_buffer(point_size * freq.size)
    err = _Error(lib)
    f0 = ctypes.c_double(math.nan)
    # as `viscodea response`: no equilibrium at the offset, no natural frequency
    rc = lib.L.vsc_response_natural_frequency(cfg.ptr, ctypes.byref(f0), err.ptr)
    if rc == STATUS["VSC_ENOEQUIL"]:
        f0.value, rc = math.nan, _OK
    if rc == _OK:
        fp = freq.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
        rc = lib.L.vsc_response_run(cfg.ptr, fp, freq.size, optp, ctypes.addressof(points), err.ptr)
    if rc != _OK:
        _raise_failure(lib, err, rc, path, ini)
    base = ctypes.addressof(points)
    return Response(lib, [base + i * point_size for i in range(freq.size)], f0.value)


class Response:
    """The frequency response: plain Python values and numpy arrays,
    independent of the library; its fields are those of `viscodea response
    --json` (docs/output.md lists them with their units and meanings):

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
    points()           the "frequencies" objects of the JSON, as dicts
    to_dict()          the keys of `viscodea response --json` but "parameters"
    """

    def __init__(self, lib, ptrs, f0_Hz):
        import numpy as np

        sc = _schema()
        _, _, fields = sc.groups["response"]
        self.natural_frequency = _finite(f0_Hz)
        self.version = lib.version
        self._fields = [f for f in fields if not f.flags & _FIELD_PRESENCE]
        self._records = [{f.name: sc.value(f, p) for f in self._fields} for p in ptrs]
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
            if f.type == _TYPE_REAL:
                values = np.array([math.nan if v is None else v for v in values], dtype=np.float64)
            elif f.type == _TYPE_BOOL:
                values = np.array(values, dtype=bool)
            elif f.type == _TYPE_COUNT:
                values = np.array(values, dtype=np.int64)
            setattr(self, f.name, values)

    def points(self):
        """One dict per frequency, as the objects of "frequencies" in
        `viscodea response --json`: the fields but the diagnostics, and
        when the status is not ok its note, when not periodic the
        multipliers as [re, im] pairs."""
        out = []
        for r, m in zip(self._records, self.multipliers):
            d = {f.name: r[f.name] for f in self._fields if not f.flags & _FIELD_EXTRA}
            if r["status"] == "not periodic":
                d["multipliers"] = [[z.real, z.imag] for z in m.tolist()]
            if r["status"] != "ok":
                d["note"] = r["note"]
            out.append(d)
        return out

    def to_dict(self):
        """The keys of `viscodea response --json` but "parameters": equal to its values."""
        return {"natural_frequency": self.natural_frequency, "frequencies": self.points(),
                "version": self.version}

    def __len__(self):
        return len(self._records)

    def __repr__(self):
        return "<viscodea.Response: %d frequencies, natural_frequency=%r, %d ok>" % (
            len(self), self.natural_frequency, sum(s == "ok" for s in self.status))
