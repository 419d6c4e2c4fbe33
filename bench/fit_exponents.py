#!/usr/bin/env python3
"""Cost exponents against N from a bench_analytic JSON run.

Reads Google Benchmark JSON (--benchmark_out=FILE --benchmark_out_format=json,
with --benchmark_repetitions so that median aggregates exist), takes the
median real time of every "family/N:n" benchmark, and fits
log t = log c + p log N by least squares, over all N and over N >= 8 (where
the leading term dominates). Plain Python, no numpy.

    python3 bench/fit_exponents.py bench_analytic.json
"""
import json
import math
import sys
from collections import defaultdict


def fit(points):
    """Least-squares slope and intercept of log t against log N."""
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    p = sxy / sxx
    return p, math.exp(my - p * mx)


def main(path):
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    times = defaultdict(dict)  # family -> {N: median ns}
    for b in doc["benchmarks"]:
        if b.get("aggregate_name") != "median" or "/N:" not in b["run_name"]:
            continue
        family, n = b["run_name"].rsplit("/N:", 1)
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
        times[family][int(n)] = b["real_time"] * scale
    if not times:
        sys.exit(f"{path}: no median aggregates of */N:n benchmarks (run with --benchmark_repetitions)")
    sizes = sorted({n for t in times.values() for n in t})
    print("median ns per call")
    print(f"{'':24}" + "".join(f"{n:>11}" for n in sizes))
    for family in sorted(times):
        row = times[family]
        print(f"{family:24}" + "".join(f"{row[n]:>11.4g}" if n in row else f"{'':>11}" for n in sizes))
    print()
    print(f"{'fitted exponent p (t ~ N^p)':30}{'N = 1..64':>12}{'N = 8..64':>12}")
    for family in sorted(times):
        pts = sorted(times[family].items())
        if len(pts) < 3:
            continue
        p_all, _ = fit(pts)
        big = [(n, t) for n, t in pts if n >= 8]
        p_big = f"{fit(big)[0]:>12.2f}" if len(big) >= 2 else f"{'':>12}"
        print(f"{family:30}{p_all:>12.2f}{p_big}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
