#!/usr/bin/python3
"""Checks the output of one examples/api program against independent values.

usage: check_examples.py NAME OUTPUT_FILE

The reference numbers are the first-cycle maximum areal strains of the seed
case from the independent scipy implementation (tests/reference/model_scipy.py,
DOP853 at rtol 1e-11): they do not come from the library under test.
"""
import re
import sys

# Cycle-1 maximum areal strain, scipy reference, and the accepted deviation:
# the library runs at rtol 1e-9 for 1e-6 strain accuracy (docs/numerics.md).
REF = {"hydrogel": 0.30166779, "grease": 0.31331654}
TOL = 2e-6


def values(text, pattern):
    return [float(m) for m in re.findall(pattern, text, re.M)]


def close(label, got, want, problems):
    if abs(got - want) > TOL:
        problems.append("%s: %.10f, expected %.8f +- %g" % (label, got, want, TOL))


def main():
    name, path = sys.argv[1], sys.argv[2]
    text = open(path).read()
    problems = []
    found = dict(re.findall(r"^(hydrogel|grease) first_max_strain (\S+)$", text, re.M))
    if name == "first_cycle":
        # run twice by the test: once per seed case
        for case in REF:
            if case not in found:
                problems.append("no line '%s first_max_strain'" % case)
            else:
                close(case, float(found[case]), REF[case], problems)
    elif name == "config_keys":
        if not re.search(r"^refused elastomer\.thicknes: .*did you mean 'thickness'", text, re.M):
            problems.append("the misspelt key was not refused with a suggestion")
        cyc = values(text, r"^cycle \d+ max_strain (\S+)")
        if len(cyc) != 3:
            problems.append("expected 3 cycles, got %d" % len(cyc))
        else:
            close("cycle 1", cyc[0], REF["hydrogel"], problems)
            # Viscous creep under a repeated load: each maximum above the last.
            if not cyc[0] < cyc[1] < cyc[2]:
                problems.append("cycle maxima do not increase: %s" % cyc)
        first = values(text, r"^first_max_strain (\S+)")
        if not first or not cyc or first[0] != cyc[0]:
            problems.append("first_max_strain is not cycle 1's maximum")
    elif name == "threads":
        for case in REF:
            if case not in found:
                problems.append("no line '%s first_max_strain'" % case)
            else:
                close(case, float(found[case]), REF[case], problems)
        if "threads: identical to serial" not in text:
            problems.append("parallel and serial runs differ")
    else:
        problems.append("no check for example '%s': add one to %s" % (name, __file__))
    for p in problems:
        print("%s: %s" % (name, p), file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
