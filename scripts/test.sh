#!/usr/bin/env bash
# Builds crossdyn with every engine found and runs all tests, as CI does:
# installs missing Debian packages, configures with -Werror, checks
# formatting against .clang-format, builds, runs ctest.
#   ./scripts/test.sh              the normal pass (build tree: build-test/)
#   ./scripts/test.sh --sanitize   also: every test under ASan + UBSan (GCC, build-asan/)
#   ./scripts/test.sh --fuzz       also: the libFuzzer targets (clang, build-fuzz/), 60 s each
#   ./scripts/test.sh --ci         all three (docs/reliability.md)
#   ./scripts/test.sh --only-sanitize / --only-fuzz   that pass alone, no normal pass
# Environment: CROSSDYN_BUILD_DIR (build-test), CROSSDYN_ASAN_BUILD_DIR
# (build-asan), CROSSDYN_FUZZ_BUILD_DIR (build-fuzz), CROSSDYN_FUZZ_SECONDS
# (60, per target).
set -euo pipefail
cd "$(dirname "$0")/.."

normal=1 sanitize=0 fuzz=0 ci_tree=OFF
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    --fuzz) fuzz=1 ;;
    --ci) sanitize=1 fuzz=1 ci_tree=ON ;;
    --only-sanitize) normal=0 sanitize=1 ;;
    --only-fuzz) normal=0 fuzz=1 ;;
    *) echo "test.sh: unknown option $arg (see the comment at the top)" >&2; exit 2 ;;
  esac
done

./scripts/install-deps.sh
jobs=$(nproc)
start=$SECONDS
stamp() { echo "== [$((SECONDS - start)) s] $*" >&2; }
# The GoogleTest cases behind a tree's shards (cmake/CrossdynTests.cmake):
# GoogleTest's own summary lines in ctest's log, summed.
count_cases() {
  awk -v pass="$1" '/^\[  PASSED  \] [0-9]+ test/ {p += $4} /^\[  SKIPPED \] [0-9]+ test/ {s += $4}
       /^\[  FAILED  \] [0-9]+ test/ {f += $4}
       END {printf "%s: GoogleTest cases %d passed, %d skipped, %d failed\n", pass, p, s, f}' \
    "$2/Testing/Temporary/LastTest.log" >&2
}

if [ $normal -eq 1 ]; then
  stamp "clang-format check"
  files=$(git ls-files '*.cpp' '*.hpp' '*.h' 2>/dev/null || find src include adapters tests bench -name '*.[ch]pp')
  clang-format --dry-run --Werror $files

  build=${CROSSDYN_BUILD_DIR:-build-test}
  stamp "configure and build ($build, -j$jobs)"
  mkdir -p "$build"
  # -g1 (line tables, enough for a backtrace) instead of RelWithDebInfo's -g:
  # the same code, a third less compile time (tests/harness/
  # test_validate_cli.cpp: 22.2 s of CPU at -O2 -g, 14.8 s at -O2 -g1,
  # 2026-12-15), and the build is most of this pass.
  # --ci registers each GoogleTest binary as shards, not one ctest test per
  # case: a process start loads every plugin, and the 1917 conformance
  # cases took 241 s of test time one by one, 12 s in one process
  # (cmake/CrossdynTests.cmake). Without --ci, `ctest -R CASE` works here.
  # --ci also unity-builds the test programs (tests/CMakeLists.txt,
  # CROSSDYN_UNITY_TESTS); the library, CLI and plugins stay file by file.
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCROSSDYN_WERROR=ON \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
    -DCROSSDYN_CTEST_SHARDS=$ci_tree -DCROSSDYN_UNITY_TESTS=$ci_tree >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
  grep -A20 "crossdyn configure summary" "$build/configure.log" | sed -n '1,12p' >&2
  cmake --build "$build" -j"$jobs"

  stamp "tests"
  (cd "$build" && ctest --output-on-failure -j"$jobs" --timeout 600)
  if [ $ci_tree = ON ]; then count_cases "normal pass" "$build"; fi
fi

# The sanitizer pass builds with the default compiler (GCC 12) in its own
# tree; the fuzzers need clang's libFuzzer and get a clang tree of their
# own, with only the fuzz targets and the plugin they load built
# (docs/reliability.md, "Sanitizers").
asan=${CROSSDYN_ASAN_BUILD_DIR:-build-asan}
fz=${CROSSDYN_FUZZ_BUILD_DIR:-build-fuzz}

if [ $sanitize -eq 1 ]; then
  # Every unit, conformance and engine test under ASan + UBSan; left to the
  # normal pass (docs/reliability.md, "Sanitizers"):
  #  - Sdk.OutOfTreeAdapter: installs crossdyn and builds the example adapter
  #    as a separate CMake project without the sanitizers; it tests packaging,
  #    and would add a second build to the pass;
  #  - the long suites: whole suite files through the CLI (suites/ci.yaml
  #    took 224 s under ASan, the damped suite 32 s, the four-shard runs
  #    51 s, the scaling examples 28 s; measured 2026-12-15). They drive the
  #    same scenarios and adapters as the harness, engine and conformance
  #    tests run here, on more engines and longer;
  #  - the benchmarks (not built: timing under ASan measures ASan).
  stamp "configure and build with -fsanitize=address,undefined ($asan, -j$jobs)"
  mkdir -p "$asan"
  # A unity build (8 sources per compiler run): the headers (Eigen,
  # GoogleTest, nlohmann/json, yaml-cpp) are parsed and their templates
  # instantiated and instrumented once per batch instead of once per file:
  # this tree built in 646 s against 1189 s file by file (clean, 2 cores,
  # quiet, 2026-12-15). The normal pass builds file by file, so a missing
  # #include still fails there.
  cmake -S . -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCROSSDYN_SANITIZE=ON \
    -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8 \
    -DCROSSDYN_BUILD_BENCHMARKS=OFF >"$asan/configure.log" 2>&1 || { cat "$asan/configure.log"; exit 1; }
  cmake --build "$asan" -j"$jobs"
  stamp "tests under the sanitizers"
  supp=$PWD/tests/reliability/sanitizers
  # In this tree each GoogleTest binary is one ctest test per shard, not one
  # per case (cmake/CrossdynTests.cmake says why), so the long suites are
  # left out by GoogleTest's own filter, the rest by ctest's.
  gtest_long='Validate.CiSuitePassesAndWritesJunit:Validate.DampedSuitePasses:ShardEndToEnd.*'
  # detect_leaks: LeakSanitizer at exit (forked jobs _exit and are not checked);
  # abort_on_error so a finding is a crash ctest reports; UBSan halts (the
  # build also says -fno-sanitize-recover=all).
  # intercept_tls_get_addr=0: GCC 12's runtime takes some dynamic-TLS blocks
  # for glibc 2.19's layout (google/sanitizers#1322) and its leak checker
  # then dies scanning a bogus range ("Tracer caught signal 11", "DTLS 7 at
  # 0xf09-0x80000200b"): every `crossdyn engines --json` did, 2026-12-15. The
  # cost: pointers held only in plugins' thread_local storage are not roots.
  (
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:intercept_tls_get_addr=0"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
    export GTEST_FILTER="-$gtest_long"
    cd "$asan" && ctest --output-on-failure -j"$jobs" --timeout 1200 -E '^(Sdk\.OutOfTreeAdapter|Scaling\.Examples)$'
  )
  count_cases "sanitizer pass" "$asan"
fi

if [ $fuzz -eq 1 ]; then
  seconds=${CROSSDYN_FUZZ_SECONDS:-60}
  stamp "configure $fz: clang, -fsanitize=address,undefined, libFuzzer"
  mkdir -p "$fz"
  CC=clang CXX=clang++ cmake -S . -B "$fz" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCROSSDYN_FUZZ=ON \
    -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8 \
    -DCROSSDYN_BUILD_BENCHMARKS=OFF >"$fz/configure.log" 2>&1 || { cat "$fz/configure.log"; exit 1; }
  targets=$(cut -d' ' -f1 "$fz/fuzz-targets.txt")
  stamp "build the fuzz targets ($fz)"
  # crossdyn-analytic: the suite loader checks engine ids against the plugins found.
  cmake --build "$fz" -j"$jobs" --target $(printf 'fuzz_%s ' $targets) crossdyn-analytic
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # One fuzzer per core at a time (each is one process on one core): the
  # three take 2 x 60 s on two cores instead of 3 x 60 s.
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb: over
  # 2 GB is a memory blow-up; both are findings, as are crashes, leaks and
  # uncaught exceptions (an abort).
  # -seed=1 fixes the mutation sequence, but not what an input reaches: the
  # checkout's path is in every error message. CI found `jobs: 2e12` in
  # src/harness/suite.cpp after 13 906 executions where a run in another
  # directory had passed 57 135 (2026-12-15); a green run here is no promise.
  fuzz_one() {
    local target=$1 seeds=$2 corpus="$fz/fuzz/corpus/$1" crashes="$fz/fuzz/crashes/$1"
    mkdir -p "$corpus" "$crashes"
    if "$fz/fuzz_$target" -seed=1 -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
      -print_final_stats=1 -artifact_prefix="$crashes/" "$corpus" $seeds </dev/null >"$fz/fuzz/$target.log" 2>&1; then
      grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$fz/fuzz/$target.log" | sed "s/^/fuzz_$target: /" >&2
    else
      tail -60 "$fz/fuzz/$target.log"
      echo "test.sh: fuzz_$target found a crash, leak, hang or uncaught exception: input in $crashes/;" \
        "fix it, then add the input to tests/fuzz/regressions/$target/" >&2
      return 1
    fi
  }
  pids=()
  while read -r target seeds; do
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
    stamp "fuzz_$target for $seconds s"
    fuzz_one "$target" "$seeds" &
    pids+=($!)
  done <"$fz/fuzz-targets.txt"
  failed=0
  for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
  [ $failed -eq 0 ] || exit 1
fi
stamp "all passes green"
