#!/usr/bin/env bash
# crossdyn's main job: installs missing Debian packages, builds crossdyn
# with every engine found (Release), runs the default validation suite over
# every engine and writes its report.
#   ./scripts/run.sh [SUITE]      (default suites/ci.yaml; output in reports/<suite name>/)
# Exit status: 0 every check passed, 1 some check failed, 2 bad input.
set -euo pipefail
cd "$(dirname "$0")/.."

suite=${1:-suites/ci.yaml}
./scripts/install-deps.sh

build=${CROSSDYN_BUILD_DIR:-build}
mkdir -p "$build"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCROSSDYN_WERROR=OFF -DCROSSDYN_BUILD_TESTS=OFF \
  -DCROSSDYN_BUILD_BENCHMARKS=OFF \
  >"$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 2; }
grep -A12 "crossdyn configure summary" "$build/configure.log" | sed '/^-- $/q' >&2
cmake --build "$build" -j"$(nproc)" >"$build/build.log" 2>&1 || { tail -50 "$build/build.log"; exit 2; }

name=$(basename "$suite" .yaml)
out=reports/$name
status=0
"$build/crossdyn" validate "$suite" --out "$out" --junit "$out/junit.xml" || status=$?
if [ "$status" -le 1 ] && "$build/crossdyn" report --help >/dev/null 2>&1; then
  "$build/crossdyn" report "$suite" --out "$out" --results "$out/results.json"
  echo "report: $out/index.html and $out/report.md" >&2
fi
exit "$status"
