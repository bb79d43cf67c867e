"""Shared fixtures of the Python binding's tests.

The tests import the viscodea found on PYTHONPATH: the source tree's
python/ (ctest, with VISCODEA_LIBRARY pointing at the build tree's library)
or an installed prefix (tests/install/test_install.sh, VISCODEA_EXPECT_PREFIX
set, nothing of the build tree visible).
"""
import pytest

# The seed paper's actuator with hydrogel electrodes, typed here from the
# paper (not read from examples/, which may change): section -> key -> value.
HYDROGEL = {
    "elastomer": {"thickness": 1e-3, "prestretch": 3, "permittivity": 4.11e-11},
    "equilibrium": {"model": "gent", "mu": 24.5e3, "jlim": 110},
    "branch.beta": {"model": "gent", "mu": 40e3, "jlim": 55, "tau": 400},
    "electrode": {"thickness": 0.5e-3, "model": "gent", "mu": 0.6e3, "jlim": 500},
    "voltage": {"waveform": "triangle", "peak": 4000, "ramp": 250, "cycles": 3},
}

# Neo-Hookean springs at a low prestretch: the membrane pulls in (a fold of
# the equilibrium branch below 12 kV).
PULL_IN = {
    "elastomer": {"thickness": 1e-3, "prestretch": 1.5, "permittivity": 4.11e-11},
    "equilibrium": {"model": "neo-hookean", "mu": 24.5e3},
    "branch.beta": {"model": "neo-hookean", "mu": 40e3, "tau": 400},
    "electrode": {"thickness": 0, "mu": 0.6e3, "jlim": 500},
    "voltage": {"peak": 12000, "ramp": 250, "cycles": 2},
}

# First-cycle maximum areal strain of the seed cases from the independent
# scipy implementation (tests/reference/model_scipy.py), and the accuracy
# the library's default tolerances are set for (docs/numerics.md).
REF_FIRST_MAX = {"hydrogel": 0.30166779, "grease": 0.31331654}
REF_TOL = 2e-6


def ini_text(config, comments=True):
    """An INI file for a nested dict, with comments in the CLI's syntax."""
    out = ["; written by the tests", ""]
    for section, keys in config.items():
        out.append("[%s]" % section)
        for key, value in keys.items():
            text = repr(value) if isinstance(value, float) else str(value)
            out.append("%s = %s%s" % (key, text, "   ; a comment" if comments else ""))
        out.append("")
    return "\n".join(out)


@pytest.fixture
def hydrogel_ini(tmp_path):
    path = tmp_path / "hydrogel.ini"
    path.write_text(ini_text(HYDROGEL))
    return str(path)


@pytest.fixture
def hydrogel():
    return {s: dict(k) for s, k in HYDROGEL.items()}
