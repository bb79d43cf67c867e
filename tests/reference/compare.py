"""Helpers of the scipy cross-checks (tests/test_scipy_*.py): an INI file
from sections, and the C CLI's cycles against the reference's."""


def write_ini(path, sections):
    """Write {section: {key: text}} as an INI file at path; returns path."""
    with open(path, "w", encoding="utf-8") as f:
        for name, keys in sections.items():
            f.write(f"[{name}]\n")
            for k, v in keys.items():
                f.write(f"{k} = {v}\n")
    return path


def worst_strain_difference(c, ref, tol, what):
    """Largest |C - reference| over every cycle's max and residual strain
    and the limit cycle's; asserts each below tol (what names the case)."""
    worst = 0.0
    for a, b in zip(c["cycles"], ref["cycles"]):
        for key in ("max_strain", "residual_strain"):
            d = abs(a[key] - b[key])
            worst = max(worst, d)
            assert d < tol, f"{what} cycle {b['cycle']} {key}: C {a[key]} scipy {b[key]}"
    for key in ("steady_max_strain", "steady_residual_strain"):
        assert c[key] is not None and ref[key] is not None, key
        d = abs(c[key] - ref[key])
        worst = max(worst, d)
        assert d < tol, f"{what} {key}: C {c[key]} scipy {ref[key]}"
    return worst
