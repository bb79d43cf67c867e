"""viscodea run with every waveform, a series resistance and the energy
outputs (issue 9): waveform keys from the INI, a csv trace found beside the
configuration file, errors with file and line, the JSON energy fields."""

import math

from cli_helpers import HYDROGEL, preset, run, sets, strict_json


def write_config(tmp_path, voltage, extra=""):
    """The hydrogel preset with its [voltage] section replaced."""
    text = preset(HYDROGEL)
    head, _, rest = text.partition("[voltage]")
    tail = rest[rest.find("\n["):] if "\n[" in rest else ""
    cfg = tmp_path / "sub" / "case.ini"
    cfg.parent.mkdir(exist_ok=True)
    cfg.write_text(head + "[voltage]\n" + voltage + "\n" + tail + extra)
    return cfg


def test_sine_json_energy(tmp_path):
    cfg = write_config(tmp_path, "waveform = sine\npeak = 3000\nfrequency = 0.05\ncycles = 3\n")
    proc = run("run", cfg, "--json")
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    assert doc["parameters"]["voltage"] == {"waveform": "sine", "peak": 3000, "frequency": 0.05,
                                            "bipolar": False, "cycles": 3}
    assert len(doc["cycles"]) == 3
    for c in doc["cycles"]:
        bal = c["electrical_work"] + c["mechanical_work"] - c["stored_energy_change"] - c["dissipation"]
        scale = max(abs(c["electrical_work"]), abs(c["mechanical_work"]), abs(c["stored_energy_change"]))
        assert abs(bal) < 1e-4 * scale
        assert c["dissipation"] > 0 and c["film_peak_voltage"] == 3000
    assert doc["steady"]["found"] and doc["steady"]["dissipation"] > 0
    assert doc["period"] == 20


def test_csv_beside_the_config(tmp_path):
    cfg = write_config(tmp_path, "waveform = csv\nfile = trace.csv\nperiod = 10\n")
    (cfg.parent / "trace.csv").write_text("time,voltage\n0,0\n5,2000\n10,0\n15,2000\n20,0\n")
    proc = run("run", cfg, "--json", cwd=tmp_path)  # not the config's directory
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    assert len(doc["cycles"]) == 2
    assert doc["cycles"][0]["time_of_max"] == 5
    assert doc["steady"]["found"] is False and "not periodic" in doc["steady"]["note"]
    # a --set path is relative to the working directory
    proc = run("run", cfg, *sets("voltage.file=sub/trace.csv"), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr


def test_missing_trace_exits_2_naming_file_and_line(tmp_path):
    """A trace that cannot be read is an I/O error (exit 2), not "invalid
    argument": the message names the file and the INI line that names it."""
    cfg = write_config(tmp_path, "waveform = csv\nfile = absent.csv\n")
    line = 1 + cfg.read_text().split("\n").index("file = absent.csv")
    proc = run("run", cfg)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.startswith(f"{cfg}:{line}: [voltage] file: cannot read the voltage trace "
                                  f"'{cfg.parent / 'absent.csv'}'"), proc.stderr
    # given by --set, the path is the argument's
    proc = run("run", cfg, *sets("voltage.file=nowhere.csv"), cwd=tmp_path)
    assert proc.returncode == 2 and "--set voltage.file=nowhere.csv: cannot read the voltage trace" in proc.stderr


def test_trace_units_and_bom(tmp_path):
    """The trace is read by the library's one CSV reader: BOM, CRLF, and
    units in the column names, converted (ms, kV)."""
    cfg = write_config(tmp_path, "waveform = csv\nfile = trace.csv\nperiod = 10\n")
    (cfg.parent / "trace.csv").write_bytes(
        b"\xef\xbb\xbf# measured\r\ntime (ms),voltage [kV]\r\n0,0\r\n5000,2\r\n10000,0\r\n15000,2\r\n20000,0\r\n")
    units = strict_json(run("run", cfg, "--json").stdout)
    (cfg.parent / "trace.csv").write_text("time,voltage\n0,0\n5,2000\n10,0\n15,2000\n20,0\n")
    si = strict_json(run("run", cfg, "--json").stdout)
    units.pop("parameters")
    si.pop("parameters")
    assert units == si and len(si["cycles"]) == 2


def test_bad_trace_line(tmp_path):
    cfg = write_config(tmp_path, "waveform = csv\nfile = trace.csv\n")
    (cfg.parent / "trace.csv").write_text("time,voltage\n0,0\n5,2000\n4,0\n")
    proc = run("run", cfg)
    assert proc.returncode == 1
    # the trace's own place, as a compiler writes it
    assert proc.stderr.startswith(f"{cfg.parent / 'trace.csv'}:4: time 4 s does not increase"), proc.stderr


def test_bad_waveform_input(tmp_path):
    cfg = write_config(tmp_path, "waveform = square\npeak = 1000\nramp = 10\ncycles = 1\n")
    proc = run("run", cfg)
    assert proc.returncode == 1 and "square" in proc.stderr and "sine" in proc.stderr
    cfg = write_config(tmp_path, "waveform = sine\npeak = 1000\ncycles = 1\n")
    proc = run("run", cfg)
    assert proc.returncode == 1 and "frequency" in proc.stderr
    cfg = write_config(tmp_path, "waveform = trapezoid\npeak = 1000\nramp = 100\nhold_high = -1\ncycles = 1\n")
    proc = run("run", cfg)
    assert proc.returncode == 1 and "hold_high" in proc.stderr and ">= 0" in proc.stderr


def test_step_and_resistance(tmp_path):
    cfg = write_config(tmp_path, "waveform = step\npeak = 3000\nrise = 5\nhold = 100\n",
                       "\n[geometry]\nelectrode_radius = 0.02\n\n[circuit]\nresistance = 1e9\n")
    hist = tmp_path / "h.csv"
    proc = run("run", cfg, "--json", "-o", hist)
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    c = doc["cycles"][0]
    assert c["resistor_heat"] > 0 and 0 < c["film_peak_voltage"] < 3000
    assert math.isclose(doc["active_volume"], math.pi * (0.02 / 3) ** 2 * 1e-3, rel_tol=1e-12)
    header = hist.read_text().splitlines()[0].split(",")
    assert header[-2:] == ["film_voltage_V", "charge_C"]
    # resistance without the electrode radius: exit 1 naming the key
    cfg = write_config(tmp_path, "waveform = step\npeak = 3000\nrise = 5\nhold = 100\n",
                       "\n[circuit]\nresistance = 1e9\n")
    proc = run("run", cfg)
    assert proc.returncode == 1 and "electrode_radius" in proc.stderr


def test_energy_from_the_history(tmp_path):
    """The reported electrical work and dissipation against quadratures of
    the printed history (numpy, the Gent stress written out here): -loop
    integral of q dV with q = eps V lambda^4 / H0^2, and the integral of
    2 sigma_beta^2 / eta dt."""
    import numpy as np
    hist = tmp_path / "h.csv"
    proc = run("run", HYDROGEL, "--json", "-o", hist,
               *sets("voltage.cycles=2", "solver.samples_per_segment=4000"))
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    p = doc["parameters"]
    eps, h0 = p["elastomer"]["permittivity"], p["elastomer"]["thickness"]
    mu, jl, tau = p["branch.beta"]["mu"], p["branch.beta"]["jlim"], p["branch.beta"]["tau"]
    t, v, lam, xi, _ = np.loadtxt(hist, delimiter=",", skiprows=1).T
    q = eps * v * lam ** 4 / h0 ** 2
    a = lam / xi
    sigma = mu * (a ** 2 - a ** -4) / (1 - (2 * a ** 2 + a ** -4 - 3) / jl)
    rate = 2 * sigma ** 2 / (tau * mu)
    per = doc["period"]
    for k, c in enumerate(doc["cycles"]):
        m = (t >= k * per - 1e-9) & (t <= (k + 1) * per + 1e-9)
        we = -np.trapz(q[m], v[m])  # [V q] = 0: V = 0 at both ends
        d = np.trapz(rate[m], t[m])
        assert abs(we - c["electrical_work"]) < 1e-4 * c["electrical_work"], (we, c["electrical_work"])
        assert abs(d - c["dissipation"]) < 1e-5 * c["dissipation"], (d, c["dissipation"])


def test_step_summary_counts_its_own_cycle(tmp_path):
    """The step waveform has one cycle: the summary said "cycle 1 of 30"
    (30 from voltage.cycles, a key step ignores)."""
    cfg = write_config(tmp_path, "waveform = step\npeak = 3000\nrise = 5\nhold = 100\ncycles = 30\n")
    proc = run("run", cfg)
    assert proc.returncode == 0, proc.stderr
    assert "(cycle 1 of 1)" in proc.stdout and "of 30" not in proc.stdout
    doc = strict_json(run("run", cfg, "--json").stdout)
    assert doc["planned_cycles"] == 1 and doc["n_cycles"] == 1
    # a csv trace cut into cycles: the trace's number of cycles
    (tmp_path / "sub" / "t.csv").write_text("time,voltage\n0,0\n10,1000\n20,0\n30,1000\n40,0\n")
    cfg = write_config(tmp_path, "waveform = csv\nfile = t.csv\nperiod = 20\ncycles = 7\n")
    proc = run("run", cfg)
    assert proc.returncode == 0, proc.stderr
    assert "(cycle 2 of 2)" in proc.stdout
