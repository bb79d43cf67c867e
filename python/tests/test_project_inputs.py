"""Every INI file and INI snippet the project has (examples/, the tests'
hand-written configurations, the ```ini blocks of README.md and docs/) is
accepted by the library's INI reader (vsc_ini_parse: the grammar) and every
key by vsc_ini_config (a fit's [dataset.*] sections included): the reader
that replaced libinih takes what the project writes."""
import ctypes
import glob
import os
import re

import pytest

import viscodea

ROOT = os.path.dirname(os.path.abspath(os.environ["VISCODEA_EXAMPLES"]))


def project_files():
    pats = ["examples/**/*.ini", "tests/fuzz/seeds/*/*.ini", "tests/fuzz/regressions/*/*.ini"]
    out = []
    for p in pats:
        out += glob.glob(os.path.join(ROOT, p), recursive=True)
    return sorted(out)


def snippets():
    """(where, text) of every ```ini block of the README and docs/."""
    out = []
    for md in [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md"))):
        text = open(md, encoding="utf-8").read()
        for m in re.finditer(r"^```ini\n(.*?)^```", text, flags=re.S | re.M):
            line = text[: m.start()].count("\n") + 2
            out.append(("%s:%d" % (os.path.relpath(md, ROOT), line), m.group(1)))
    return out


def parse(text, name):
    lib = viscodea._lib()
    L = lib.L
    L.vsc_ini_parse.restype = ctypes.c_int
    L.vsc_ini_parse.argtypes = [ctypes.c_char_p, ctypes.c_size_t, ctypes.c_char_p, ctypes.c_char_p,
                                ctypes.POINTER(ctypes.c_void_p), ctypes.c_void_p]
    err = viscodea._core.Error(lib)
    ini = ctypes.c_void_p()
    data = text.encode("utf-8") if isinstance(text, str) else text
    rc = L.vsc_ini_parse(data, len(data), name.encode(), None, ctypes.byref(ini), err.ptr)
    msg = err.message()
    if rc == 0:
        cfg = viscodea.config._CConfig(lib)
        rc = L.vsc_ini_config(ini.value, cfg.ptr, 1, err.ptr)  # VSC_INI_DATASETS
        msg = err.message()
        L.vsc_ini_free(ini.value)
    return rc, msg


def test_there_is_something_to_check():
    assert len(project_files()) >= 20 and len(snippets()) >= 4


@pytest.mark.parametrize("path", project_files(), ids=lambda p: os.path.relpath(p, ROOT))
def test_project_ini_files_are_read(path):
    name = os.path.basename(path)
    rc, msg = parse(open(path, "rb").read(), path)
    if name.startswith("errors-"):
        assert rc != 0, "a fuzz seed written to be refused was accepted"
    elif "/regressions/" in path:
        # inputs that once crashed a harness: the grammar reads them (their
        # values may be out of range: that is what they test)
        assert rc != viscodea.STATUS["VSC_EFORMAT"], msg
    else:
        assert rc == 0, msg


@pytest.mark.parametrize("where,text", snippets(), ids=[w for w, _ in snippets()])
def test_doc_snippets_are_read(where, text):
    rc, msg = parse(text, where)
    assert rc == 0, msg
