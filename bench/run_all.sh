#!/bin/sh
# Raw engine API against crossdyn's adapter, one table (docs/performance.md):
# every bench_raw_step_<engine> this build has, each run with repetitions,
# the minimum over repetitions of each benchmark's CPU time (the machine is
# shared: CPU time, not wall time, and minima, not means), and the adapter's
# overhead as adapter / raw - 1.
#   usage: bench/run_all.sh [BUILD_DIR]     (default build)
set -eu
build=${1:-build}
reps=${REPS:-5}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
found=0
for bench in "$build"/bench_raw_step_*; do
  [ -x "$bench" ] || continue
  found=1
  "$bench" --benchmark_repetitions="$reps" --benchmark_min_time=0.2 \
    --benchmark_out="$tmp/$(basename "$bench").json" --benchmark_out_format=json >/dev/null
done
[ "$found" = 1 ] || { echo "run_all.sh: no $build/bench_raw_step_* (configure with benchmarks on)" >&2; exit 2; }
python3 - "$tmp" <<'PY'
import glob, json, os, sys
best = {}  # name -> min cpu time [ns]
for path in sorted(glob.glob(os.path.join(sys.argv[1], "*.json"))):
    for b in json.load(open(path))["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        t = b["cpu_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
        best[b["run_name"]] = min(best.get(b["run_name"], t), t)
print("%-10s %-16s %12s %12s %9s" % ("what", "engine", "raw [us]", "adapter [us]", "overhead"))
for name in sorted(best):
    if not name.startswith("raw/"):
        continue
    kind, engine = name.split("/")[1:3]
    adapter = best.get("adapter/" + kind + "/" + engine)
    if adapter is None:
        continue
    raw = best[name]
    print("%-10s %-16s %12.3f %12.3f %+8.1f%%" % (kind, engine, raw / 1e3, adapter / 1e3, 100 * (adapter / raw - 1)))
PY
