#!/bin/sh
# Cost against the arm's size for every engine (docs/performance.md): arms of
# N = 2, 4, 8, 16, 32, 64 links, planar and spatial, written by
# `crossdyn model`; one step and one inverse-dynamics call of each engine on
# each (bench_engine_scaling); the fitted exponents (bench/fit_exponents.py);
# and a log-log plot of step time against N (gnuplot, SVG).
#   usage: bench/run_scaling.sh [BUILD_DIR] [OUT_DIR]   (defaults: build, build/scaling)
set -eu
build=${1:-build}
out=${2:-$build/scaling}
reps=${REPS:-3}
here=$(dirname "$0")
mkdir -p "$out/models"
models=""
for n in 2 4 8 16 32 64; do
  for axis in planar spatial; do
    f="$out/models/arm${n}_$axis.yaml"
    "$build/crossdyn" model --links "$n" --axis "$axis" --out "$f"
    models="$models $f"
  done
done
# shellcheck disable=SC2086  # one argument per model file
"$build/bench_engine_scaling" $models --benchmark_repetitions="$reps" --benchmark_min_time=0.05 \
  --benchmark_report_aggregates_only=true --benchmark_out="$out/scaling.json" --benchmark_out_format=json \
  >/dev/null
python3 "$here/fit_exponents.py" "$out/scaling.json" | tee "$out/exponents.txt"
# One data file per engine and arm kind: N, median step time [us].
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
rows = {}
for b in json.load(open(os.path.join(out, "scaling.json")))["benchmarks"]:
    if b.get("aggregate_name") != "median" or not b["run_name"].startswith("step/"):
        continue
    family, n = b["run_name"].rsplit("/N:", 1)
    t = b["real_time"] * {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]
    rows.setdefault(family[len("step/"):], []).append((int(n), t))
with open(os.path.join(out, "step.plot"), "w") as f:
    for name in sorted(rows):
        f.write("# %s\n" % name)
        for n, t in sorted(rows[name]):
            f.write("%d %.6g\n" % (n, t))
        f.write("\n\n")
with open(os.path.join(out, "step.gp"), "w") as f:
    f.write("set terminal svg size 900,560 noenhanced font 'sans,12' background '#ffffff'\n")
    f.write("set output '%s'\n" % os.path.join(out, "engine_scaling.svg"))
    f.write("set logscale xy\nset xlabel 'links N'\nset ylabel 'step time (us, median)'\n")
    f.write("set title 'one step against the arm size, dt = 1e-4 s'\nset key outside right\nset grid\n")
    f.write("set xtics (2, 4, 8, 16, 32, 64)\n")
    names = sorted(rows)
    f.write("plot " + ", \\\n  ".join("'%s' index %d with linespoints title '%s'" %
                                      (os.path.join(out, "step.plot"), i, n) for i, n in enumerate(names)) + "\n")
PY
gnuplot "$out/step.gp"
echo "plot: $out/engine_scaling.svg" >&2
