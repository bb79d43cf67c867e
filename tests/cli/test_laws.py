"""The spring laws through the command-line tool: the JSON `parameters`
echo and the text report print each spring by its law with its own keys;
a key of another law is refused with file, line and the law's keys; sweep
--vary and fit --free work on the new keys; stability works for a new law.
"""

import csv
import io
import math

from cli_helpers import CARBON, key_line, run, sets, strict_json

OGDEN = """\
[elastomer]
thickness = 1e-3
prestretch = 3
relative_permittivity = 4.64

[equilibrium]
model = ogden
mu1 = 20.825e3
alpha1 = 1.3
mu2 = 3.626e3
alpha2 = -2

[branch.beta]
model = arruda-boyce
mu = 39.2e3
lambda_lock = 5.99
tau = 400

[branch.fast]
model = mooney-rivlin
c10 = 4e3
c01 = 1e3
viscosity = 1e5

[electrode]
thickness = 0.5e-3
model = yeoh
c10 = 300
c30 = 1

[voltage]
peak = 3000
ramp = 250
cycles = 3
"""


def write(tmp_path, text, name="laws.ini"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_json_echo_by_law(tmp_path):
    cfg = write(tmp_path, OGDEN)
    proc = run("run", cfg, "--json")
    assert proc.returncode == 0, proc.stderr
    p = strict_json(proc.stdout)["parameters"]
    assert p["elastomer"] == {"thickness": 1e-3, "prestretch": 3, "relative_permittivity": 4.64}
    assert p["equilibrium"] == {"model": "ogden", "mu1": 20.825e3, "alpha1": 1.3, "mu2": 3.626e3, "alpha2": -2}
    assert p["branch.beta"] == {"model": "arruda-boyce", "mu": 39.2e3, "lambda_lock": 5.99, "tau": 400}
    assert p["branch.fast"] == {"model": "mooney-rivlin", "c10": 4e3, "c01": 1e3, "viscosity": 1e5}
    assert p["electrode"] == {"thickness": 0.5e-3, "model": "yeoh", "c10": 300, "c20": 0, "c30": 1}
    # a neo-Hookean spring never reports jlim, even over a Gent file's value
    proc = run("run", CARBON, "--json", *sets("voltage.cycles=1", "branch.beta.model=neo-hookean"))
    assert proc.returncode == 0, proc.stderr
    assert strict_json(proc.stdout)["parameters"]["branch.beta"] == {"model": "neo-hookean", "mu": 40e3, "tau": 400}


def test_text_report_by_law(tmp_path):
    proc = run("run", write(tmp_path, OGDEN))
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout
    assert "relative permittivity = 4.64 (4.10834e-11 F/m)" in out
    assert "equilibrium ogden, mu1 = 20825 Pa, alpha1 = 1.3, mu2 = 3626 Pa, alpha2 = -2\n" in out
    assert "branch beta arruda-boyce, mu = 39200 Pa, lambda_lock = 5.99, tau = 400 s\n" in out
    assert "branch fast mooney-rivlin, c10 = 4000 Pa, c01 = 1000 Pa, viscosity = 100000 Pa s (tau = 10 s)\n" in out
    assert "electrode   H2 = 0.0005 m, yeoh, c10 = 300 Pa, c20 = 0 Pa, c30 = 1 Pa\n" in out
    assert "jlim" not in out


def test_key_of_another_law_is_refused_with_its_line(tmp_path):
    text = OGDEN.replace("alpha2 = -2\n", "alpha2 = -2\njlim = 110\n")
    cfg = write(tmp_path, text)
    proc = run("run", cfg)
    assert proc.returncode == 1
    line = key_line(text, "equilibrium", "jlim")
    assert f"{cfg}:{line}: [equilibrium] jlim" in proc.stderr, proc.stderr
    assert "not a key of model = ogden" in proc.stderr and "mu1, alpha1" in proc.stderr
    # an Ogden term with a non-positive modulus, named
    proc = run("run", write(tmp_path, OGDEN.replace("mu2 = 3.626e3", "mu2 = -1"), "neg.ini"))
    assert proc.returncode == 1 and "[equilibrium] mu2" in proc.stderr and "term 2" in proc.stderr, proc.stderr
    # both tau and viscosity
    proc = run("run", write(tmp_path, OGDEN), *sets("branch.fast.tau=3"))
    assert proc.returncode == 1 and "not both" in proc.stderr, proc.stderr
    # typo: did-you-mean among the law keys
    proc = run("run", write(tmp_path, OGDEN), *sets("equilibrium.alpah1=2"))
    assert proc.returncode == 1 and "did you mean 'alpha1'" in proc.stderr, proc.stderr


def test_sweep_varies_an_ogden_term(tmp_path):
    cfg = write(tmp_path, OGDEN)
    proc = run("sweep", cfg, "--energy", "--vary", "equilibrium.mu2=2e3,3.626e3,6e3", "--vary", "branch.fast.c01=0,2e3")
    assert proc.returncode == 0, proc.stderr
    rows = list(csv.DictReader(io.StringIO(proc.stdout)))
    assert len(rows) == 6 and all(r["status"] == "ok" for r in rows)
    first = {(float(r["equilibrium.mu2"]), float(r["branch.fast.c01"])): float(r["first_max_strain"]) for r in rows}
    # a stiffer spring strains less, in both keys
    assert first[(2e3, 0)] > first[(3.626e3, 0)] > first[(6e3, 0)]
    assert first[(3.626e3, 0)] > first[(3.626e3, 2e3)]
    # the sweep's case is the run's (both account energy)
    one = strict_json(run("run", cfg, "--json", *sets("branch.fast.c01=0")).stdout)
    assert math.isclose(first[(3.626e3, 0)], one["first_max_strain"], rel_tol=0, abs_tol=1e-12)


def test_fit_recovers_an_ogden_exponent(tmp_path):
    cfg = write(tmp_path, OGDEN)
    data = tmp_path / "measured.csv"
    truth = 1.45
    proc = run("run", cfg, *sets(f"equilibrium.alpha1={truth}"), "-o", data)
    assert proc.returncode == 0, proc.stderr
    proc = run("fit", cfg, data, "--free", "equilibrium.alpha1,branch.beta.lambda_lock", "--json", "-q")
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    fitted = {p["key"]: p["value"] for p in doc["parameters"]}
    assert abs(fitted["equilibrium.alpha1"] - truth) < 1e-4 * truth, fitted
    assert abs(fitted["branch.beta.lambda_lock"] - 5.99) < 1e-3 * 5.99, fitted


def test_stability_of_a_new_law(tmp_path):
    soft = OGDEN.replace("mu2 = 3.626e3\nalpha2 = -2\n", "").replace("mu1 = 20.825e3", "mu1 = 24.5e3")
    proc = run("stability", write(tmp_path, soft))
    assert proc.returncode == 0, proc.stderr
    assert "critical voltage" in proc.stdout, proc.stdout
    # with its alpha = -2 term the spring stiffens as lambda^4: no fold below 100 lambda_p
    proc = run("stability", write(tmp_path, OGDEN.replace("alpha2 = -2", "alpha2 = 6")))
    assert proc.returncode == 0, proc.stderr
    assert "no pull-in" in proc.stdout, proc.stdout


# ---- finite-linear branches (kind = finite-linear) ---------------------------

FINITE_LINEAR = """\
[elastomer]
thickness = 1e-3
prestretch = 4
relative_permittivity = 4.8

[equilibrium]
model = arruda-boyce
mu = 15.36e3
lambda_lock = 5.99

[branch.b1]
kind = finite-linear
mu = 26.06e3
tau = 0.6074

[branch.beta]
model = gent
mu = 10e3
jlim = 55
tau = 40

[branch.b3]
kind = finite-linear
mu = 10.83e3
tau = 61.25

[electrode]
thickness = 0

[voltage]
peak = 2000
ramp = 250
cycles = 3
"""


def test_finite_linear_echo_report_and_history(tmp_path):
    cfg = write(tmp_path, FINITE_LINEAR, "fl.ini")
    hist = tmp_path / "h.csv"
    proc = run("run", cfg, "--json", "-o", hist)
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    p = doc["parameters"]
    assert p["branch.b1"] == {"kind": "finite-linear", "mu": 26.06e3, "tau": 0.6074}
    assert p["branch.b3"] == {"kind": "finite-linear", "mu": 10.83e3, "tau": 61.25}
    assert p["branch.beta"] == {"model": "gent", "mu": 10e3, "jlim": 55, "tau": 40}  # a maxwell branch as before
    assert doc["shift"] > 0 and doc["instability"] is None
    # the history: xi and xi3 per finite-linear branch, the prestretch's at rest
    rows = list(csv.DictReader(io.StringIO(hist.read_text())))
    assert list(rows[0]) == ["time_s", "voltage_V", "stretch", "xi_b1", "xi3_b1", "xi_beta", "xi_b3", "xi3_b3",
                             "areal_strain"]
    assert float(rows[0]["xi_b1"]) == 4 and float(rows[0]["xi3_b1"]) == 1 / 16 and float(rows[0]["xi_beta"]) == 4
    # relaxing toward lambda (in plane) and lambda^-2 (thickness) under the voltage
    peak = max(rows, key=lambda r: float(r["stretch"]))
    assert 4 < float(peak["xi_b1"]) < float(peak["stretch"])
    assert 1 / float(peak["stretch"]) ** 2 < float(peak["xi3_b1"]) < 1 / 16
    out = run("run", cfg).stdout
    assert "branch b1   finite-linear, mu = 26060 Pa, tau = 0.6074 s\n" in out, out
    assert "branch beta gent, mu = 10000 Pa, jlim = 55, tau = 40 s\n" in out, out


def test_finite_linear_keys_are_refused_with_their_line(tmp_path):
    def refused(text, section, key, *words, sets_=()):
        cfg = write(tmp_path, text, "bad.ini")
        proc = run("run", cfg, *sets(*sets_))
        assert proc.returncode == 1, proc.stderr
        if key is not None:
            assert f"{cfg}:{key_line(text, section, key)}: [{section}] {key}" in proc.stderr, proc.stderr
        for w in words:
            assert w in proc.stderr, proc.stderr
        return proc.stderr

    keys = "its keys: kind, mu (its modulus G, Pa), tau (s)"
    # a spring law's key
    refused(FINITE_LINEAR.replace("tau = 0.6074\n", "tau = 0.6074\njlim = 110\n"), "branch.b1", "jlim",
            "not a key of kind = finite-linear", keys)
    # a model, after the kind and before it
    refused(FINITE_LINEAR.replace("tau = 0.6074\n", "tau = 0.6074\nmodel = neo-hookean\n"), "branch.b1", "model",
            "has no spring law", keys)
    refused(FINITE_LINEAR.replace("kind = finite-linear\nmu = 26.06e3", "model = gent\nkind = finite-linear\nmu = 26.06e3"),
            "branch.b1", "model", "has no spring law", keys)
    # a viscosity, a missing tau
    refused(FINITE_LINEAR.replace("tau = 0.6074\n", "tau = 0.6074\nviscosity = 1e4\n"), "branch.b1", "viscosity",
            "not a key of kind = finite-linear")
    err = refused(FINITE_LINEAR.replace("tau = 0.6074\n", ""), None, None, "branch.b1.tau", "relaxation time")
    assert "[branch.b1]" in err
    # overrides: a model on a finite-linear branch, a misspelt kind
    err = refused(FINITE_LINEAR, None, None, "--set branch.b1.model=gent: ", "has no spring law",
                  sets_=("branch.b1.model=gent",))
    assert err.count("--set") == 1, err
    refused(FINITE_LINEAR, None, None, "did you mean 'finite-linear'", sets_=("branch.b1.kind=finite-linaer",))
    # kind = finite-linear over a spring law's branch: its model line
    text = FINITE_LINEAR
    cfg = write(tmp_path, text, "bad.ini")
    proc = run("run", cfg, *sets("branch.beta.kind=finite-linear"))
    assert proc.returncode == 1
    assert "viscodea: --set branch.beta.kind=finite-linear: a finite-linear branch has no spring law" in proc.stderr
    assert f"[branch.beta] has a model on line {key_line(text, 'branch.beta', 'model')} of {cfg}" in proc.stderr, \
        proc.stderr
    assert proc.stderr.count("--set") == 1, proc.stderr
    # a law other than neo-Hookean before the kind: refused at the kind's line
    text = FINITE_LINEAR.replace("kind = finite-linear\nmu = 26.06e3", "model = ogden\nkind = finite-linear\nmu = 26.06e3")
    refused(text, "branch.b1", "kind", "has model = ogden", keys)


def test_finite_linear_to_maxwell_by_override(tmp_path):
    cfg = write(tmp_path, FINITE_LINEAR, "fl.ini")
    fl = strict_json(run("run", cfg, "--json").stdout)
    # the branch becomes the neo-Hookean maxwell branch of the same modulus:
    # tau 6 x 0.6074 s is its small-strain equivalent (docs/model.md)
    proc = run("run", cfg, "--json", *sets("branch.b1.kind=maxwell", "branch.b1.tau=3.6444"))
    assert proc.returncode == 0, proc.stderr
    mx = strict_json(proc.stdout)
    assert mx["parameters"]["branch.b1"] == {"model": "neo-hookean", "mu": 26.06e3, "tau": 3.6444}
    # close (the strains are large: not equal) and not the same
    d = abs(mx["first_max_strain"] - fl["first_max_strain"])
    assert 0 < d < 0.05 * fl["first_max_strain"], (mx["first_max_strain"], fl["first_max_strain"])


def test_finite_linear_sweep_fit_stability(tmp_path):
    cfg = write(tmp_path, FINITE_LINEAR, "fl.ini")
    # sweep: a slower fast branch creeps more within a cycle
    proc = run("sweep", cfg, "--vary", "branch.b1.tau=0.3,0.6074,3", "--vary", "branch.b3.mu=5e3,10.83e3")
    assert proc.returncode == 0, proc.stderr
    rows = list(csv.DictReader(io.StringIO(proc.stdout)))
    assert len(rows) == 6 and all(r["status"] == "ok" for r in rows)
    first = {(float(r["branch.b1.tau"]), float(r["branch.b3.mu"])): float(r["first_max_strain"]) for r in rows}
    assert first[(0.3, 10.83e3)] > first[(0.6074, 10.83e3)] > first[(3, 10.83e3)]
    assert first[(0.6074, 5e3)] > first[(0.6074, 10.83e3)]
    one = strict_json(run("run", cfg, "--json").stdout)
    assert math.isclose(first[(0.6074, 10.83e3)], one["first_max_strain"], rel_tol=0, abs_tol=1e-12)
    # fit: the modulus and time of the fast branch from a history
    data = tmp_path / "measured.csv"
    proc = run("run", cfg, *sets("branch.b1.mu=30e3", "branch.b1.tau=0.5"), "-o", data)
    assert proc.returncode == 0, proc.stderr
    proc = run("fit", cfg, data, "--free", "branch.b1.mu,branch.b1.tau", "--json", "-q")
    assert proc.returncode == 0, proc.stderr
    fitted = {p["key"]: p["value"] for p in strict_json(proc.stdout)["parameters"]}
    assert abs(fitted["branch.b1.mu"] - 30e3) < 1e-4 * 30e3, fitted
    assert abs(fitted["branch.b1.tau"] - 0.5) < 1e-4 * 0.5, fitted
    # stability: instantaneous as the maxwell branches frozen at the prestretch
    soft = FINITE_LINEAR.replace("prestretch = 4", "prestretch = 2").replace(
        "model = arruda-boyce\nmu = 15.36e3\nlambda_lock = 5.99", "model = neo-hookean\nmu = 15.36e3")
    proc = run("stability", write(tmp_path, soft, "soft.ini"))
    assert proc.returncode == 0, proc.stderr
    mx = run("stability", write(tmp_path, soft, "soft.ini"),
             *sets("branch.b1.kind=maxwell", "branch.b3.kind=maxwell"))
    assert mx.returncode == 0, mx.stderr
    assert "instantaneous (dashpots frozen at the prestretch): critical voltage" in proc.stdout, proc.stdout
    assert proc.stdout.splitlines()[:2] == mx.stdout.splitlines()[:2]


def test_finite_linear_circular_profiles(tmp_path):
    cfg = write(tmp_path, FINITE_LINEAR, "fl.ini")
    prof = tmp_path / "p.csv"
    proc = run("run", cfg, "--json", "--profiles", prof,
               *sets("geometry.shape=circular", "geometry.electrode_radius=0.01", "geometry.ring_radius=0.03",
                     "voltage.cycles=2"))
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    assert doc["steady"]["found"] and doc["cycles"][1]["dissipation"] > 0
    header = prof.read_text().splitlines()[0].split(",")
    assert header[8:] == ["xi1_b1", "xi2_b1", "xi3_b1", "xi1_beta", "xi2_beta", "xi1_b3", "xi2_b3", "xi3_b3",
                          "s1_Pa", "s2_Pa"]
