#!/usr/bin/env bash
# Builds crossdyn with every engine found and runs all tests, as CI does:
# installs missing Debian packages, configures with -Werror, checks
# formatting against .clang-format, builds, runs ctest.
#   ./scripts/test.sh            (build tree: build-test/)
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-deps.sh

echo "== clang-format check" >&2
files=$(git ls-files '*.cpp' '*.hpp' '*.h' 2>/dev/null || find src include adapters tests bench -name '*.[ch]pp')
clang-format --dry-run --Werror $files

build=${CROSSDYN_BUILD_DIR:-build-test}
jobs=$(nproc)
echo "== configure and build ($build, -j$jobs)" >&2
mkdir -p "$build"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCROSSDYN_WERROR=ON >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
grep -A20 "crossdyn configure summary" "$build/configure.log" | sed -n '1,12p' >&2
cmake --build "$build" -j"$jobs"

echo "== tests" >&2
cd "$build"
ctest --output-on-failure -j"$jobs" --timeout 600
