#!/bin/sh
# Raw engine API against crossdyn's adapter, one table (docs/performance.md):
# every bench_raw_step_<engine> this build has (mujoco, ode, bullet,
# bullet_f32, dart, simbody), each run with repetitions, the minimum over
# repetitions of each benchmark's CPU time (the machine is shared: CPU time,
# not wall time, and minima, not means), and the adapter's overhead as
# adapter / raw - 1. Step rows first, then inverse dynamics; a raw
# benchmark without an adapter pair (Simbody's running clock) is listed
# with "-". The load average before and after is printed with the table.
#   usage: bench/run_all.sh [BUILD_DIR]     (default build; REPS=10)
set -eu
build=${1:-build}
reps=${REPS:-10}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
found=0
load_before=$(uptime)
for bench in "$build"/bench_raw_step_*; do
  [ -x "$bench" ] || continue
  found=1
  name=$(basename "$bench")
  # Each binary first checks that raw and adapter agree bit for bit; its
  # messages are shown only if it fails.
  # Random interleaving: the repetitions of raw and adapter alternate in a
  # random order, so both see the same load on a shared machine (run one
  # after the other, they differed by up to 50 % either way at load 6).
  if ! "$bench" --benchmark_repetitions="$reps" --benchmark_min_time=0.1 \
    --benchmark_enable_random_interleaving=true --benchmark_out="$tmp/$name.json" --benchmark_out_format=json >"$tmp/$name.out" 2>&1; then
    cat "$tmp/$name.out" >&2
    echo "run_all.sh: $name failed" >&2
    exit 1
  fi
done
[ "$found" = 1 ] || { echo "run_all.sh: no $build/bench_raw_step_* (configure with benchmarks on)" >&2; exit 2; }
echo "before: $load_before"
echo "after:  $(uptime)"
python3 - "$tmp" <<'PY'
import glob, json, os, sys
best = {}  # name -> min cpu time [ns]
for path in sorted(glob.glob(os.path.join(sys.argv[1], "*.json"))):
    for b in json.load(open(path))["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        t = b["cpu_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
        best[b["run_name"]] = min(best.get(b["run_name"], t), t)
rows = []
for name in best:
    if not name.startswith("raw/"):
        continue
    kind, engine = name.split("/")[1:3]
    rows.append((0 if kind == "step" else 1 if kind == "inverse" else 2, kind, engine, name))
print("%-20s %-18s %10s %12s %9s" % ("what", "engine", "raw [us]", "adapter [us]", "overhead"))
for _, kind, engine, name in sorted(rows):
    raw = best[name]
    adapter = best.get("adapter/" + kind + "/" + engine)
    if adapter is None:
        print("%-20s %-18s %10.3f %12s %9s" % (kind, engine, raw / 1e3, "-", "-"))
        continue
    ratio = adapter / raw
    overhead = "x%.1f" % ratio if ratio >= 2 else "%+.1f%%" % (100 * (ratio - 1))
    print("%-20s %-18s %10.3f %12.3f %9s" % (kind, engine, raw / 1e3, adapter / 1e3, overhead))
PY
