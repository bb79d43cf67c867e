"""Configurations: an INI file as the library reads it, or a dict, with
keys edited by their CLI names and checked by the library at once.

    cfg = viscodea.Config("examples/paper-hydrogel.ini")
    cfg["branch.beta.tau"] = 150        # checked now: a bad key or value raises
    cfg["branch.beta.tau"]              # '150', the text the library holds
    cfg.write("slow.ini")               # the file with the new value in place

A file is read by the library's INI reader (vsc_ini_read: the grammar,
the messages and the line numbers of `viscodea run`); a relative path in
it (a voltage trace, a dataset's file) is relative to the file's folder, a
path set here relative to the working directory, as with `--set`. An edit
is an override of the file (vsc_ini_override), so that an error about it
names it ("set branch.beta.tau: ...") and one about the file names its
line. write() is the library's INI writer (vsc_ini_rewrite, the writer of
`viscodea fit -o`): every line of the file is kept byte for byte but for
the edited keys.
"""

import ctypes
import numbers
import os
import tempfile

from . import _core
from ._core import _EINVAL, _ENOMEM, _OK, Error, call, error

_INI_DATASETS = 1  # vsc_ini_config flag


def _text(value, where):
    """A Python value as the text vsc_config_set parses: floats in their
    shortest round-trip form, so that the library sees exactly this double."""
    if isinstance(value, str):
        return value
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if isinstance(value, bool):
        raise error("%s: expected a number or a name, got %r" % (where, value), _EINVAL, where)
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    raise error("%s: expected a number or a name, got %r" % (where, value), _EINVAL, where)


def _split(dotted):
    """"branch.beta.tau" -> ("branch.beta", "tau"): the last dot separates."""
    if not isinstance(dotted, str) or "." not in dotted.strip(".") or dotted.startswith(".") \
            or dotted.endswith("."):
        raise error("key %r: expected 'SECTION.KEY' (branch.beta.tau)" % (dotted,), _EINVAL, str(dotted))
    return tuple(dotted.rsplit(".", 1))


class _CConfig:
    """A vsc_config on the C heap (vsc_config_new), freed with the object."""

    def __init__(self, lib):
        self.lib = lib
        self.ptr = lib.L.vsc_config_new()
        if not self.ptr:
            raise error("out of memory", _ENOMEM)

    def __del__(self):
        if getattr(self, "ptr", None):
            self.lib.L.vsc_config_free(self.ptr)
            self.ptr = None

    def text(self, dotted):
        """vsc_config_get_text: the key's value as the library writes it."""
        buf = ctypes.create_string_buffer(4096)
        call(self.lib, self.lib.L.vsc_config_get_text, self.ptr, dotted.encode(), buf, len(buf))
        return buf.value.decode("utf-8")

    def number(self, dotted):
        v = ctypes.c_double()
        call(self.lib, self.lib.L.vsc_config_get_number, self.ptr, dotted.encode(), ctypes.byref(v))
        return v.value


class _Ini:
    """A parsed INI text (vsc_ini), freed with the object."""

    def __init__(self, lib, text, name, base):
        self.lib = lib
        self.ptr = None
        ini = ctypes.c_void_p()
        call(lib, lib.L.vsc_ini_parse, text, len(text), name.encode() if name else None,
             os.fsencode(base) if base else None, ctypes.byref(ini))
        self.ptr = ini.value

    def __del__(self):
        if getattr(self, "ptr", None):
            self.lib.L.vsc_ini_free(self.ptr)
            self.ptr = None

    def entries(self):
        """[(section, key or None, value or None, line)] in the order of the file."""
        L = self.lib.L
        out = []
        sec, key, val, line = ctypes.c_char_p(), ctypes.c_char_p(), ctypes.c_char_p(), ctypes.c_int()
        for i in range(L.vsc_ini_n_entries(self.ptr)):
            L.vsc_ini_entry(self.ptr, i, ctypes.byref(sec), ctypes.byref(key), ctypes.byref(val),
                            ctypes.byref(line))
            dec = lambda b: None if b is None else b.decode("utf-8")
            out.append((dec(sec.value), dec(key.value), dec(val.value), line.value))
        return out

    def rewrite(self, values, drop_prefix=None):
        """vsc_ini_rewrite: the text with values [(section, key, text)] in
        place, without the sections whose name starts with drop_prefix."""
        lib = self.lib

        class V(ctypes.Structure):
            _fields_ = [("section", ctypes.c_char_p), ("key", ctypes.c_char_p), ("value", ctypes.c_char_p),
                        ("comment", ctypes.c_char_p)]

        if ctypes.sizeof(V) != lib.size("vsc_ini_value"):
            raise error("vsc_ini_value has another layout: binding and library versions differ")
        arr = (V * max(1, len(values)))()
        keep = []
        for k, (section, key, text) in enumerate(values):
            b = [section.encode(), key.encode(), text.encode()]
            keep.append(b)
            arr[k] = V(b[0], b[1], b[2], None)
        out = ctypes.c_void_p()
        call(lib, lib.L.vsc_ini_rewrite, self.ptr, drop_prefix.encode() if drop_prefix else None,
             ctypes.addressof(arr), len(values), None, ctypes.byref(out))
        try:
            return ctypes.string_at(out.value).decode("utf-8")
        finally:
            lib.L.vsc_free(out.value)


class Config:
    """A configuration: Config(path) reads an INI file (Config.from_ini),
    Config(dict) takes {section: {key: value}} (Config.from_dict), Config()
    is empty, Config(other) copies. set={"section.key": value} edits it
    after that.

    cfg["section.key"]          the value as text, as the library holds it
    cfg["section.key"] = value  an edit, checked now (ConfigError & co.)
    cfg.number("section.key")   the value as a float
    cfg.to_dict()               {section: {key: text}}: the file's keys and the edits
    cfg.datasets                a fit's [dataset.NAME] sections
    cfg.write(path), cfg.text() the INI text (the library's INI writer)
    """

    def __init__(self, source=None, set=None):
        self._lib = _core._lib()
        self.path = None  # the INI file, when read from one
        self._source = b""  # the INI text
        self._name = None  # its name in messages
        self._base = None  # where its relative paths start
        self._dict = None  # [(section, key, value)] and declared sections of a dict
        self._sections = []
        self._edits = []  # [(dotted, text)] in order; a later one of a key wins
        if isinstance(source, Config):
            self.path, self._source, self._name, self._base = source.path, source._source, source._name, source._base
            self._dict = None if source._dict is None else list(source._dict)
            self._sections = list(source._sections)
            self._edits = list(source._edits)
        elif isinstance(source, dict):
            self._dict, self._sections = _flatten(source)
            self._check()
        elif source is not None:
            path = os.fspath(source)
            ini = ctypes.c_void_p()
            call(self._lib, self._lib.L.vsc_ini_read, os.fsencode(path), ctypes.byref(ini))
            n = ctypes.c_size_t()
            self._source = ctypes.string_at(self._lib.L.vsc_ini_text(ini.value, ctypes.byref(n)), n.value)
            self._lib.L.vsc_ini_free(ini.value)
            self.path = path
            self._name = path
            self._base = os.path.dirname(path) or "."
            self._check()
        for dotted, value in (set or {}).items():
            self[dotted] = value

    @classmethod
    def from_ini(cls, path, set=None):
        """The INI file at path, read by the library (errors name file and line)."""
        return cls(os.fspath(path), set=set)

    @classmethod
    def from_dict(cls, config, set=None):
        """{section: {key: value}} ({"branch": {"beta": {...}}} is accepted
        for {"branch.beta": {...}}); values are numbers or names."""
        if not isinstance(config, dict):
            raise error("the configuration must be a dict of sections, got %s" % type(config).__name__)
        return cls(config, set=set)

    def copy(self):
        return Config(self)

    # ---- the library's objects --------------------------------------------

    def _ini(self, edits=True):
        """A vsc_ini of the text, with the edits as overrides."""
        ini = _Ini(self._lib, self._source, self._name, self._base)
        for dotted, text in (self._edits if edits else []):
            call(self._lib, self._lib.L.vsc_ini_override, ini.ptr, ("%s=%s" % (dotted, text)).encode(),
                 ("set %s" % dotted).encode())
        return ini

    def _build(self, flags=0, edits=None):
        """(vsc_config, vsc_ini or None): the configuration as the library
        reads it, not validated. flags: vsc_ini_config's (_INI_DATASETS)."""
        edits = self._edits if edits is None else edits
        lib = self._lib
        cfg = _CConfig(lib)
        if self._dict is None:
            ini = _Ini(lib, self._source, self._name, self._base)
            for dotted, text in edits:
                call(lib, lib.L.vsc_ini_override, ini.ptr, ("%s=%s" % (dotted, text)).encode(),
                     ("set %s" % dotted).encode())
            call(lib, lib.L.vsc_ini_config, ini.ptr, cfg.ptr, flags)
            return cfg, ini
        for section in self._sections:
            call(lib, lib.L.vsc_config_declare_section, cfg.ptr, section.encode(), prefix="[%s]" % section)
        for section, key, value in self._dict:
            text = _text(value, "%s.%s" % (section, key))
            call(lib, lib.L.vsc_config_set, cfg.ptr, section.encode(), key.encode(), text.encode(),
                 prefix="[%s] %s" % (section, key))
        for dotted, text in edits:
            call(lib, lib.L.vsc_config_override, cfg.ptr, ("%s=%s" % (dotted, text)).encode(),
                 ("set %s" % dotted).encode())
        return cfg, None

    def _check(self):
        """Every key checked (not the whole: a config may be completed by edits)."""
        self._build(_INI_DATASETS)

    def fail(self, err, rc, ini):
        """The exception for err from a computation on this configuration:
        a key's error points at the line (or the edit) that set it."""
        lib = self._lib
        if ini is not None and err.key():
            lib.L.vsc_ini_locate(ini.ptr, err.ptr)
            return err.exception(rc)
        if err.file():
            return err.exception(rc)  # it names its place: "FILE:LINE: ..."
        prefix = "%s: " % self.path if self.path else ""
        return err.exception(rc, "%s%s: %s" % (prefix, lib.L.vsc_status_string(rc).decode(), err.message()))

    def validated(self, flags=0):
        """(vsc_config, vsc_ini): built and validated, errors located."""
        cfg, ini = self._build(flags)
        err = Error(self._lib)
        rc = self._lib.L.vsc_config_validate(cfg.ptr, err.ptr)
        if rc != _OK:
            raise self.fail(err, rc, ini)
        return cfg, ini

    # ---- keys -------------------------------------------------------------

    def __setitem__(self, dotted, value):
        _split(dotted)
        text = _text(value, dotted)
        edits = self._edits + [(dotted, text)]
        if self._dict is None:
            ini = _Ini(self._lib, self._source, self._name, self._base)
            # the library's check of an override: syntax, key and value
            call(self._lib, self._lib.L.vsc_ini_override, ini.ptr, ("%s=%s" % (dotted, text)).encode(),
                 ("set %s" % dotted).encode())
        self._build(_INI_DATASETS, edits)
        self._edits = [(k, t) for k, t in self._edits if k != dotted] + [(dotted, text)]

    def __getitem__(self, dotted):
        cfg, _ = self._build(_INI_DATASETS)
        return cfg.text(dotted)

    def number(self, dotted):
        """The value of a numeric key, a float (NaN when unset)."""
        cfg, _ = self._build(_INI_DATASETS)
        return cfg.number(dotted)

    def update(self, values):
        for dotted, value in dict(values).items():
            self[dotted] = value

    def to_dict(self):
        """{section: {key: text}}: the file's (or dict's) keys with the edits
        applied, in their order; a relative voltage file as the library
        resolves it (so that the dict runs from any working directory)."""
        out = {}
        if self._dict is None:
            for section, key, value, _ in _Ini(self._lib, self._source, self._name, self._base).entries():
                keys = out.setdefault(section, {})
                if key is not None:
                    keys[key] = value
        else:
            for section in self._sections:
                out.setdefault(section, {})
            for section, key, value in self._dict:
                out.setdefault(section, {})[key] = _text(value, "%s.%s" % (section, key))
        for dotted, text in self._edits:
            section, key = dotted.rsplit(".", 1)
            out.setdefault(section, {})[key] = text
        if "file" in out.get("voltage", {}):
            out["voltage"]["file"] = self["voltage.file"]
        return out

    @property
    def datasets(self):
        """A fit's [dataset.NAME] sections: [(name, file, {"section.key": text})],
        the file joined to the INI file's folder."""
        if self._dict is not None:
            return []
        _, ini = self._build(_INI_DATASETS)
        L = self._lib.L
        entries = ini.entries()
        out = []
        for d in range(L.vsc_ini_n_datasets(ini.ptr)):
            name = L.vsc_ini_dataset_name(ini.ptr, d).decode()
            section = "dataset." + name
            ovs = {k: v for s, k, v, _ in entries if s == section and k is not None and "." in k}
            out.append((name, L.vsc_ini_dataset_file(ini.ptr, d).decode(), ovs))
        return out

    def without_datasets(self):
        """A copy without the [dataset.NAME] sections: the shared base
        configuration of a fit, which runs as it is."""
        out = Config(self)
        if self._dict is None:
            out._source = self._ini(edits=False).rewrite([], drop_prefix="dataset.").encode("utf-8")
        return out

    def dataset(self, name):
        """Dataset NAME's configuration: the base (without_datasets()) with
        the keys its [dataset.NAME] section sets, as edits."""
        for dname, _, ovs in self.datasets:
            if dname == name:
                out = self.without_datasets()
                for dotted, text in ovs.items():
                    out[dotted] = text
                return out
        raise error("no [dataset.%s] section; the datasets are: %s"
                    % (name, ", ".join(d[0] for d in self.datasets) or "none"))

    # ---- writing ----------------------------------------------------------

    def text(self):
        """The configuration as INI text (vsc_ini_rewrite): a file's lines
        byte for byte with the edited keys in place; a dict's keys."""
        if self._dict is None:
            values = [tuple(k.rsplit(".", 1)) + (t,) for k, t in self._edits]
            return self._ini(edits=False).rewrite(values)
        values = []
        for section, keys in self.to_dict().items():
            values += [(section, key, text) for key, text in keys.items()]
        return _Ini(self._lib, b"", None, None).rewrite(values)

    def write(self, path):
        """Write text() to path, through a temporary file renamed into place."""
        path = os.fspath(path)
        folder = os.path.dirname(os.path.abspath(path))
        fd, tmp = tempfile.mkstemp(prefix=".viscodea-", suffix=".ini", dir=folder)
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                f.write(self.text())
            os.replace(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise

    def __repr__(self):
        what = repr(self.path) if self.path else "a dict"
        return "<viscodea.Config from %s, %d edit(s)>" % (what, len(self._edits))


def _flatten(config):
    """Nested dict -> [(section, key, value)] and the sections in order;
    {"branch": {"beta": {...}}} is accepted for {"branch.beta": {...}}."""
    out, sections = [], []
    for section, keys in config.items():
        if not isinstance(keys, dict):
            raise error("[%s]: expected a dict of keys, got %s" % (section, type(keys).__name__), _EINVAL,
                        str(section))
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


def as_config(config, set=None):
    """A Config for what a command is given: a Config (copied when set is
    given), a path, or a dict."""
    if isinstance(config, Config):
        if set:
            config = Config(config, set=set)
        return config
    return Config(config, set=set)
