"""The shared library through ctypes: loading it, its prototypes, the
layouts of its structs (as it reports them), its errors, and its result
schema (include/viscodea/schema.h) read into Python values.

Nothing here knows a result field by name: records are read by iterating
the library's schema table (vsc_schema_group / vsc_schema_field), so that
every object of the binding has the fields of the CLI's JSON by
construction. ctypes releases the GIL for the duration of every call into
the library; a Python callback passed to it takes the GIL back while it runs.
"""

import ctypes
import ctypes.util
import math
import os
import threading

from . import errors as _errors
from .errors import ViscodeaError

_OK = 0
_INSTABILITY = 1
_EINVAL = -1
_ENOMEM = -2

# The soname this binding was written against: libviscodea.so.MAJOR.MINOR
# while the major version is 0 (a new minor version may change the ABI).
_SONAME = "libviscodea.so.0.1"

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
    # the dynamic loader's own search (LD_LIBRARY_PATH, ld.so.cache) by soname
    if all(p != _SONAME for p, _ in out):
        out.append((_SONAME, "dynamic loader search path"))
    return out


vp, cp, i_, d_, sz = ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_double, ctypes.c_size_t
lng = ctypes.c_long
P = ctypes.POINTER

#: Callback types of the library (viscodea.h).
SWEEP_CALLBACK = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_long, ctypes.c_long, ctypes.c_void_p)
FIT_CALLBACK = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p)
PAPER_CALLBACK = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_char_p, ctypes.c_void_p)

# name -> (restype, argtypes)
_PROTOTYPES = {
    "vsc_version": (cp, []),
    "vsc_status_string": (cp, [i_]),
    "vsc_status_name": (cp, [i_]),
    "vsc_free": (None, [vp]),
    "vsc_struct_size": (sz, [cp]),
    "vsc_struct_field": (i_, [cp, cp, P(sz), P(i_), P(sz)]),
    # configuration
    "vsc_config_new": (vp, []),
    "vsc_config_free": (None, [vp]),
    "vsc_config_set": (i_, [vp, cp, cp, cp, vp]),
    "vsc_config_declare_section": (i_, [vp, cp, vp]),
    "vsc_config_override": (i_, [vp, cp, cp, vp]),
    "vsc_config_get_text": (i_, [vp, cp, cp, sz, vp]),
    "vsc_config_get_number": (i_, [vp, cp, P(d_), vp]),
    "vsc_config_validate": (i_, [vp, vp]),
    "vsc_config_period_s": (d_, [vp]),
    "vsc_config_active_volume_m3": (d_, [vp]),
    # INI input
    "vsc_ini_read": (i_, [cp, P(vp), vp]),
    "vsc_ini_parse": (i_, [cp, sz, cp, cp, P(vp), vp]),
    "vsc_ini_free": (None, [vp]),
    "vsc_ini_override": (i_, [vp, cp, cp, vp]),
    "vsc_ini_config": (i_, [vp, vp, i_, vp]),
    "vsc_ini_locate": (i_, [vp, vp]),
    "vsc_ini_file_name": (cp, [vp]),
    "vsc_ini_text": (vp, [vp, P(sz)]),
    "vsc_ini_n_entries": (sz, [vp]),
    "vsc_ini_entry": (i_, [vp, sz, P(cp), P(cp), P(cp), P(i_)]),
    "vsc_ini_line": (i_, [vp, cp, cp]),
    "vsc_ini_n_datasets": (i_, [vp]),
    "vsc_ini_dataset_name": (cp, [vp, i_]),
    "vsc_ini_dataset_file": (cp, [vp, i_]),
    "vsc_ini_dataset_config": (i_, [vp, i_, vp, vp, vp]),
    "vsc_ini_rewrite": (i_, [vp, cp, vp, sz, cp, P(vp), vp]),
    # CSV tables
    "vsc_table_read": (i_, [cp, P(vp), vp]),
    "vsc_table_free": (None, [vp]),
    "vsc_table_rows": (sz, [vp]),
    "vsc_table_cols": (sz, [vp]),
    "vsc_table_data": (P(d_), [vp]),
    "vsc_table_strain_columns": (i_, [vp, P(i_), P(sz), P(sz), P(sz), vp]),
    "vsc_fit_table_points": (i_, [vp, cp, vp, P(i_), P(d_), P(d_), vp]),
    # run
    "vsc_run_options_default": (None, [vp]),
    "vsc_run": (i_, [vp, vp, P(vp), vp]),
    "vsc_result_free": (None, [vp]),
    "vsc_result_n_cycles": (i_, [vp]),
    "vsc_result_cycle": (vp, [vp, i_]),
    "vsc_result_instability": (vp, [vp]),
    "vsc_result_steady": (vp, [vp]),
    "vsc_result_stats": (vp, [vp]),
    "vsc_result_summary": (i_, [vp, vp]),
    "vsc_result_history_rows": (sz, [vp]),
    "vsc_result_history_cols": (sz, [vp]),
    "vsc_result_history_data": (P(d_), [vp]),
    "vsc_result_history_name": (cp, [vp, sz]),
    "vsc_result_n_profiles": (sz, [vp]),
    "vsc_result_profile": (vp, [vp, sz]),
    "vsc_result_profile_rows": (sz, [vp]),
    "vsc_result_profile_cols": (sz, [vp]),
    "vsc_result_profile_name": (cp, [vp, sz]),
    # stability
    "vsc_stability_compute": (i_, [vp, sz, P(vp), vp]),
    "vsc_stability_free": (None, [vp]),
    "vsc_stability_curve_of": (vp, [vp, i_]),
    "vsc_stability_points": (vp, [vp, P(sz)]),
    "vsc_stability_prestretch": (d_, [vp]),
    "vsc_stability_stretch_end": (d_, [vp]),
    # sweep
    "vsc_sweep_new": (i_, [vp, P(vp), vp]),
    "vsc_sweep_free": (None, [vp]),
    "vsc_sweep_add": (i_, [vp, cp, vp]),
    "vsc_sweep_add_values": (i_, [vp, cp, P(cp), i_, vp]),
    "vsc_sweep_n_cases": (lng, [vp]),
    "vsc_sweep_n_axes": (i_, [vp]),
    "vsc_sweep_axis_key": (cp, [vp, i_]),
    "vsc_sweep_axis_size": (i_, [vp, i_]),
    "vsc_sweep_axis_value": (cp, [vp, i_, i_, cp, sz]),
    "vsc_sweep_case_indices": (None, [vp, lng, P(i_)]),
    "vsc_sweep_options_default": (None, [vp]),
    "vsc_sweep_run": (i_, [vp, vp, lng, lng, lng, vp, vp]),
    # fit
    "vsc_fit_new": (i_, [P(vp), vp]),
    "vsc_fit_free": (None, [vp]),
    "vsc_fit_add_dataset": (i_, [vp, cp, vp, i_, P(d_), P(d_), sz, vp]),
    "vsc_fit_add_parameter": (i_, [vp, cp, i_, d_, d_, vp]),
    "vsc_fit_params_default": (None, [vp]),
    "vsc_fit_set_params": (i_, [vp, vp, vp]),
    "vsc_fit_set_callback": (None, [vp, FIT_CALLBACK, vp]),
    "vsc_fit_run": (i_, [vp, vp]),
    "vsc_fit_get_report": (vp, [vp]),
    "vsc_fit_n_params": (i_, [vp]),
    "vsc_fit_param_key": (cp, [vp, i_]),
    "vsc_fit_apply": (i_, [vp, vp, vp]),
    "vsc_fit_dataset_model": (P(d_), [vp, i_, P(sz)]),
    "vsc_fit_get_summary": (i_, [vp, vp]),
    "vsc_fit_get_parameter": (i_, [vp, i_, vp]),
    "vsc_fit_n_directions": (i_, [vp]),
    "vsc_fit_get_direction": (i_, [vp, i_, vp]),
    "vsc_fit_n_combinations": (i_, [vp]),
    "vsc_fit_get_combination": (i_, [vp, i_, vp]),
    "vsc_fit_get_dataset": (i_, [vp, i_, vp]),
    # schema
    "vsc_response_options_default": (None, [vp]),
    "vsc_response_run": (i_, [vp, P(d_), sz, vp, vp, vp]),
    "vsc_response_natural_frequency": (i_, [vp, P(d_), vp]),

    "vsc_schema_group": (vp, [i_]),
    "vsc_schema_n_fields": (i_, [i_]),
    "vsc_schema_field": (vp, [i_, i_]),
    "vsc_schema_match": (i_, [i_, cp, cp, sz]),
    "vsc_schema_present": (i_, [vp, vp]),
    "vsc_schema_value_name": (cp, [vp, i_, cp, sz]),
    "vsc_schema_flag": (cp, [i_, P(i_)]),
    "vsc_schema_value_type": (cp, [i_, P(i_)]),
    # the seed paper's study
    "vsc_paper_options_default": (None, [vp]),
    "vsc_paper_run": (i_, [vp, P(vp), vp]),
    "vsc_paper_free": (None, [vp]),
    "vsc_paper_n_cases": (i_, []),
    "vsc_paper_case_info": (vp, [i_]),
    "vsc_paper_case_config": (vp, [vp, i_]),
    "vsc_paper_case_result": (vp, [vp, i_]),
    "vsc_paper_case_history": (vp, [vp, i_]),
    "vsc_paper_n_runs": (i_, [vp]),
    "vsc_paper_n_bisections": (i_, []),
    "vsc_paper_bisection_of": (vp, [vp, i_]),
    "vsc_paper_n_grids": (i_, []),
    "vsc_paper_grid_info": (vp, [i_]),
    "vsc_paper_grid_rows": (vp, [vp, i_, P(lng)]),
    "vsc_paper_n_figures": (i_, []),
    "vsc_paper_figure_info": (vp, [i_]),
    "vsc_paper_case_label": (i_, [i_, cp, cp, sz]),
    "vsc_paper_n_shift_series": (i_, []),
    "vsc_paper_shift_series": (i_, [vp, i_, cp, cp, sz, P(d_), P(d_)]),
    "vsc_paper_figure_csv": (i_, [vp, i_, P(vp), vp]),
    "vsc_paper_report": (i_, [vp, P(vp), vp]),
}

_INT, _LONG, _DOUBLE, _CHARS, _STRING, _SIZE, _POINTER = 0, 1, 2, 3, 4, 5, 6


class _Lib:
    """The loaded library with prototypes and the layouts it reports."""

    _KINDS = {_INT: ctypes.c_int, _LONG: ctypes.c_long, _DOUBLE: ctypes.c_double, _CHARS: None,
              _STRING: ctypes.c_char_p, _SIZE: ctypes.c_size_t, _POINTER: ctypes.c_void_p}

    def __init__(self, path):
        self.path = path
        L = ctypes.CDLL(path)
        self.L = L
        for name, (res, args) in _PROTOTYPES.items():
            try:
                fn = getattr(L, name)
            except AttributeError:
                raise ViscodeaError(
                    "%s has no function %s: the library is older than this binding" % (path, name)
                ) from None
            fn.restype = res
            fn.argtypes = args
        if os.sep not in path:
            self.path = _file_of(L.vsc_version) or path  # found by name: the file the loader chose
        self.version = L.vsc_version().decode()
        self._fields = {}
        self.error_size = self.size("vsc_error")

    def size(self, type_name):
        n = self.L.vsc_struct_size(type_name.encode())
        if n == 0:
            raise ViscodeaError("%s does not describe struct %s" % (self.path, type_name))
        return n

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

    def doubles(self, ptr, type_name, field, n):
        """n doubles of the array member field of the struct at ptr."""
        off, _, size = self.field(type_name, field, _DOUBLE)
        if n * 8 > size:
            raise ViscodeaError("%s.%s holds %d bytes, not %d doubles" % (type_name, field, size, n))
        return list((ctypes.c_double * n).from_address(ptr + off))


def _file_of(fn):
    """The file of the shared object that holds function fn (dladdr), or None."""

    class DlInfo(ctypes.Structure):
        _fields_ = [("dli_fname", ctypes.c_char_p), ("dli_fbase", ctypes.c_void_p), ("dli_sname", ctypes.c_char_p),
                    ("dli_saddr", ctypes.c_void_p)]

    try:
        dladdr = ctypes.CDLL(None).dladdr
    except (OSError, AttributeError):
        return None
    dladdr.argtypes = [ctypes.c_void_p, ctypes.POINTER(DlInfo)]
    info = DlInfo()
    if dladdr(ctypes.cast(fn, ctypes.c_void_p), ctypes.byref(info)) == 0 or not info.dli_fname:
        return None
    return os.fsdecode(info.dli_fname)


class Struct:
    """A public struct of the library, allocated at the size it reports and
    accessed by member name at the offsets it reports."""

    def __init__(self, lib, type_name):
        self.lib = lib
        self.type = type_name
        self.buf = ctypes.create_string_buffer(lib.size(type_name))
        self.ptr = ctypes.addressof(self.buf)

    def __setitem__(self, member, value):
        kind = _KIND_OF[type(value)] if not isinstance(value, tuple) else value[0]
        if isinstance(value, tuple):
            value = value[1]
        self.lib.write(self.ptr, self.type, member, kind, value)

    def get(self, member, kind):
        return self.lib.read(self.ptr, self.type, member, kind)


_KIND_OF = {int: _INT, float: _DOUBLE}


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


# ---------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------


class Error:
    """A vsc_error the library fills, allocated at the size it reports."""

    def __init__(self, lib):
        self.lib = lib
        self.buf = ctypes.create_string_buffer(lib.error_size)
        self.ptr = ctypes.addressof(self.buf)

    def key(self):
        return self.lib.read(self.ptr, "vsc_error", "key", _CHARS)

    def message(self):
        return self.lib.read(self.ptr, "vsc_error", "message", _CHARS)

    def file(self):
        return self.lib.read(self.ptr, "vsc_error", "file", _CHARS)

    def exception(self, rc, message=None):
        """The ViscodeaError subclass of status rc with this error's key,
        file and line."""
        name = self.lib.L.vsc_status_name(rc)
        return _errors.for_status(name.decode() if name else "")(
            self.message() if message is None else message,
            rc,
            self.key(),
            self.file(),
            self.lib.read(self.ptr, "vsc_error", "line", _INT),
        )

    def raise_(self, rc, message=None):
        raise self.exception(rc, message)


def call(lib, fn, *args, prefix=None):
    """fn(*args, err): raise ViscodeaError unless it returns VSC_OK; prefix
    ("[section] key") goes before the library's message."""
    err = Error(lib)
    rc = fn(*args, err.ptr)
    if rc != _OK:
        err.raise_(rc, None if prefix is None else "%s: %s" % (prefix, err.message()))
    return rc


def error(message, status=_EINVAL, key=""):
    """A ViscodeaError the binding raises itself (a bad argument), of the
    class of its status."""
    name = _lib().L.vsc_status_name(status)
    return _errors.for_status(name.decode() if name else "")(message, status, key)


# ---------------------------------------------------------------------------
# The result schema
# ---------------------------------------------------------------------------

_NO_PRESENCE = ctypes.c_size_t(-1).value


def finite(x):
    """JSON's convention, as in the CLI's --json: a non-finite number is null."""
    return x if math.isfinite(x) else None


class Record(dict):
    """One record of the schema: a dict with the keys of the CLI's JSON
    (nested objects are Records too), also readable as attributes
    (rec.max_strain is rec["max_strain"])."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def __dir__(self):
        return list(super().__dir__()) + [k for k in self if isinstance(k, str) and k.isidentifier()]

    def to_dict(self):
        return to_plain(self)


def to_plain(v):
    """v with Records as dicts, numpy arrays as lists and NaN as None: the
    value json.loads() gives for the CLI's output."""
    if isinstance(v, dict):
        return {k: to_plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [to_plain(x) for x in v]
    if hasattr(v, "tolist"):
        return to_plain(v.tolist())
    if isinstance(v, float):
        return finite(v)
    return v


class Field:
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


class Group:
    """A group of the schema: index, name, key, command and fields."""

    def __init__(self, lib, index, ptr, presence_flag):
        self.index = index
        self.name = lib.read(ptr, "vsc_group_desc", "name", _STRING)
        self.key = lib.read(ptr, "vsc_group_desc", "key", _STRING)
        self.type = lib.read(ptr, "vsc_group_desc", "type", _STRING)
        self.command = lib.read(ptr, "vsc_group_desc", "command", _STRING)
        self.meaning = lib.read(ptr, "vsc_group_desc", "meaning", _STRING)
        self.fields = [Field(lib, lib.L.vsc_schema_field(index, i)) for i in range(lib.L.vsc_schema_n_fields(index))]
        # presence fields that govern only the fields named "NAME.KEY"
        self.nested_presence = {f.name for f in self.fields if f.flags & presence_flag
                                and any(g.name.startswith(f.name + ".") for g in self.fields)}


def _named(table):
    """{name: value} of one of the library's named tables (vsc_schema_flag,
    vsc_schema_value_type)."""
    out = {}
    value = ctypes.c_int()
    i = 0
    while True:
        name = table(i, ctypes.byref(value))
        if name is None:
            return out
        out[name.decode()] = value.value
        i += 1


class Schema:
    """The groups of the schema by name ("summary", "cycle", ...)."""

    def __init__(self, lib):
        self.lib = lib
        self.flags = _named(lib.L.vsc_schema_flag)
        self.types = _named(lib.L.vsc_schema_value_type)
        self._text, self._terms, self._real, self._bool = (self.type(t) for t in ("text", "terms", "real", "bool"))
        self._named_types = (self.type("enum"), self.type("status"))
        self.groups = {}
        g = 0
        while True:
            gp = lib.L.vsc_schema_group(g)
            if not gp:
                break
            grp = Group(lib, g, gp, self.flag("presence"))
            self.groups[grp.name] = grp
            g += 1

    def _named(self, table, what, name):
        try:
            return table[name]
        except KeyError:
            raise ViscodeaError("%s has no %s '%s': binding and library versions differ"
                                % (self.lib.path, what, name)) from None

    def flag(self, name):
        """The value of field flag NAME ("energy" is VSC_FIELD_ENERGY), as
        the library defines it (vsc_schema_flag)."""
        return self._named(self.flags, "field flag", name)

    def type(self, name):
        """The value of value type NAME ("real" is VSC_TYPE_REAL), as the
        library defines it (vsc_schema_value_type)."""
        return self._named(self.types, "value type", name)

    def group(self, name):
        return self._named(self.groups, "result group", name)

    def index(self, group):
        return self.group(group).index

    def record(self, group, ptr, terms=None, skip_flags=0):
        """The record at ptr as a Record of its output fields, nested as
        the JSON nests them ("ci95.low" -> {"ci95": {"low": ...}}); None
        when the record holds no values (an instability that did not
        occur). terms names the entries of a TERMS field (a fit's
        parameters); fields with a flag of skip_flags are left out."""
        lib = self.lib
        grp = self.group(group)
        fields = grp.fields
        if not ptr or (fields and not lib.L.vsc_schema_present(fields[0].ptr, ptr)):
            return None
        out = Record()
        absent = set()
        for f in fields:
            if f.flags & skip_flags:
                continue
            if f.flags & self.flag("presence"):
                if f.name in grp.nested_presence and not lib.L.vsc_schema_present(f.ptr, ptr):
                    out[f.name] = None
                    absent.add(f.name)
                continue
            parts = f.name.split(".")
            if parts[0] in absent:
                continue
            where = out
            for p in parts[:-1]:
                where = where.setdefault(p, Record())
            where[parts[-1]] = self.value(f, ptr, terms) if lib.L.vsc_schema_present(f.ptr, ptr) else None
        return out

    def value(self, f, ptr, terms=None):
        """Field f of the record at ptr, as JSON has it: a float (None when
        not finite), an int, a bool, an enum's name (None for an empty one),
        a str, or for TERMS {term: coefficient} of its non-zero entries."""
        lib = self.lib
        if f.type == self._text:
            raw = ctypes.string_at(ptr + f.offset, f.size)
            return raw.split(b"\0", 1)[0].decode("utf-8", "replace")
        if f.type == self._terms:
            n = len(terms or ())
            arr = (ctypes.c_double * (f.size // 8)).from_address(ptr + f.offset)
            return Record((terms[j], finite(arr[j])) for j in range(min(n, len(arr))) if arr[j] != 0.0)
        v = lib._KINDS[f.kind].from_address(ptr + f.offset).value
        if f.type == self._real:
            return finite(v)
        if f.type == self._bool:
            return v != 0
        if f.type in self._named_types:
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


def schema():
    global _schema_cache
    lib = _lib()  # takes _lock itself
    with _lock:
        if _schema_cache is None:
            _schema_cache = Schema(lib)
        return _schema_cache
