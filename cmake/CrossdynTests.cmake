# crossdyn_gtest(TARGET [TEST_PREFIX P] [TIMEOUT S] [DISCOVERY_TIMEOUT S] [SHARDS K])
#
# How a GoogleTest binary becomes ctest tests.
#
# Normal trees: one ctest test per gtest case (gtest_discover_tests), so a
# failure names its case and ctest runs the cases in parallel.
#
# CROSSDYN_CTEST_SHARDS (on in the sanitizer tree and in scripts/test.sh
# --ci's trees): the binary runs as K ctest tests (default 1), each one
# process for its share of the cases, by GoogleTest's own sharding
# (GTEST_TOTAL_SHARDS, GTEST_SHARD_INDEX). A process start loads every
# engine plugin: under ASan it cost 0.46 s, more than most cases (one
# bullet-f32 conformance case took 0.61 s run alone, its 50 cases 3.4 s in
# one process); in the -O2 tree 0.14 s, so the 1917 conformance cases took
# 241 s of test time one by one and 12 s in one process (2026-12-15). A
# shard's output names each failing case; scripts/test.sh sums the shards'
# counts. Per case (the default elsewhere) is for `ctest -R CASE`.
include(GoogleTest)
if(CROSSDYN_SANITIZE)
  set(_crossdyn_shards_default ON)
else()
  set(_crossdyn_shards_default OFF)
endif()
option(CROSSDYN_CTEST_SHARDS "One ctest test per GoogleTest shard instead of per case" ${_crossdyn_shards_default})

function(crossdyn_gtest target)
  cmake_parse_arguments(A "" "TEST_PREFIX;TIMEOUT;DISCOVERY_TIMEOUT;SHARDS" "" ${ARGN})
  if(NOT A_DISCOVERY_TIMEOUT)
    set(A_DISCOVERY_TIMEOUT 30)
  endif()
  if(CROSSDYN_CTEST_SHARDS)
    if(NOT A_SHARDS)
      set(A_SHARDS 1)
    endif()
    math(EXPR last "${A_SHARDS} - 1")
    foreach(k RANGE ${last})
      set(name "${A_TEST_PREFIX}${target}.shard${k}of${A_SHARDS}")
      add_test(NAME ${name} COMMAND ${target} --gtest_brief=1)
      # 1200 s: a shard runs many cases; the per-case TIMEOUT does not apply.
      set_tests_properties(${name} PROPERTIES TIMEOUT 1200 LABELS gtest-shard ENVIRONMENT
                                              "GTEST_TOTAL_SHARDS=${A_SHARDS};GTEST_SHARD_INDEX=${k}")
    endforeach()
  else()
    set(props)
    if(A_TIMEOUT)
      set(props PROPERTIES TIMEOUT ${A_TIMEOUT})
    endif()
    if(A_TEST_PREFIX)
      gtest_discover_tests(${target} TEST_PREFIX "${A_TEST_PREFIX}" DISCOVERY_TIMEOUT ${A_DISCOVERY_TIMEOUT} ${props})
    else()
      gtest_discover_tests(${target} DISCOVERY_TIMEOUT ${A_DISCOVERY_TIMEOUT} ${props})
    endif()
  endif()
endfunction()
