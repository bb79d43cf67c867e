#!/usr/bin/python3
# Run with Debian's interpreter /usr/bin/python3: it has numpy and scipy from
# apt. The `python3` first on PATH is a different build without numpy.
"""Benchmark of the scipy reference model (tests/reference/model_scipy.py).

For each case (default: the 30-cycle seed presets examples/paper-hydrogel.ini
and examples/paper-carbon-grease.ini) it times simulate() -- all cycles, at
the reference tolerances -- best of N runs (wall seconds), and prints one JSON
line per case:

  {"impl": "scipy", "case": "paper-hydrogel", "seconds": ..., "nfev": ...,
   "cycles": 30, "repeat": 3}

nfev counts right-hand-side evaluations of solve_ivp. With --steady the line
also carries the time and nfev of steady_state() (best of N as well).

Usage: /usr/bin/python3 bench/bench_scipy.py [--repeat N] [--steady] [FILE.ini ...]
"""

import argparse
import json
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "reference"))
import model_scipy  # noqa: E402  (path set just above)

DEFAULT_CASES = [REPO / "examples" / "paper-hydrogel.ini",
                 REPO / "examples" / "paper-carbon-grease.ini"]


def best_of(fn, repeat):
    """(best wall time in s, result of the last call)."""
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main(argv=None):
    ap = argparse.ArgumentParser(description="Time the scipy reference model.")
    ap.add_argument("ini", nargs="*", type=Path, default=DEFAULT_CASES)
    ap.add_argument("--repeat", type=int, default=3, help="runs per case (best is kept)")
    ap.add_argument("--steady", action="store_true", help="also time steady_state()")
    args = ap.parse_args(argv)
    for path in args.ini:
        if not path.exists():
            print(f"bench_scipy: {path}: no such file", file=sys.stderr)
            return 1
        params = model_scipy.read_ini(path)
        seconds, res = best_of(lambda: model_scipy.simulate(params), args.repeat)
        line = {"impl": "scipy", "case": path.stem, "seconds": round(seconds, 6),
                "nfev": res["nfev"], "cycles": len(res["cycles"]),
                "repeat": args.repeat}
        if args.steady:
            s_sec, st = best_of(lambda: model_scipy.steady_state(params), args.repeat)
            line["steady_seconds"] = round(s_sec, 6)
            line["steady_nfev"] = st["nfev"]
        print(json.dumps(line), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
