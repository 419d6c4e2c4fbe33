include(GoogleTest)

# CROSSDYN_UNITY_TESTS (scripts/test.sh --ci): the test programs are built
# 8 sources per compiler run, so GoogleTest, GoogleMock, Eigen and
# nlohmann/json are parsed and instantiated once per batch. crossdyn's
# library, CLI and plugins stay file by file (a missing #include there
# still fails the build); the sanitizer and fuzz trees build everything
# as a unity build (scripts/test.sh).
option(CROSSDYN_UNITY_TESTS "Unity-build the test programs (tests/)" OFF)
if(CROSSDYN_UNITY_TESTS)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

# Where tests find the repository's models/ and suites/.
set(CROSSDYN_SOURCE_DIR_DEFINE CROSSDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Engine-specific tests, one folder per adapter, built with their adapter.
foreach(engine mujoco bullet ode dart simbody)
  if(TARGET crossdyn-${engine} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/engines/${engine}/CMakeLists.txt)
    add_subdirectory(engines/${engine})
  endif()
endforeach()

# The analytic model, the model loader and the CLI: crossdyn's own foundation.
add_executable(foundation_tests
  analytic/test_lagrangian_properties.cpp
  analytic/test_closed_form.cpp
  analytic/test_sympy_reference.cpp
  analytic/test_sympy_spatial_reference.cpp
  analytic/test_spatial_contract.cpp
  analytic/test_analytic_engine.cpp
  analytic/test_spatial_properties.cpp
  analytic/test_spatial_reductions.cpp
  analytic/test_integrators.cpp
  analytic/test_fast_dynamics.cpp
  model/test_model_file.cpp
  model/test_model_axis.cpp
  cli/test_cli_dynamics.cpp
  cli/test_cli_info.cpp)
target_include_directories(foundation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(foundation_tests PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE}
                                                    CROSSDYN_EXE="$<TARGET_FILE:crossdyn>")
target_link_libraries(foundation_tests PRIVATE crossdyn_core GTest::gmock GTest::gtest_main crossdyn_warnings)
add_dependencies(foundation_tests crossdyn)
foreach(adapter IN LISTS CROSSDYN_BUILT_ADAPTERS)
  add_dependencies(foundation_tests crossdyn-${adapter})  # `crossdyn engines` lists them all
endforeach()
crossdyn_gtest(foundation_tests DISCOVERY_TIMEOUT 30)

# The reference's precision: quad against the sympy data, the ladder, a
# loosened reference. gnu++20 for the Quad scalar (src/CMakeLists.txt,
# crossdyn_analytic).
add_executable(precision_tests
  analytic/test_sympy_quad.cpp
  analytic/test_reference_precision.cpp)
target_compile_definitions(precision_tests PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE})
target_link_libraries(precision_tests PRIVATE crossdyn_core GTest::gtest_main crossdyn_warnings)
set_target_properties(precision_tests PROPERTIES CXX_EXTENSIONS ON)
add_dependencies(precision_tests crossdyn-analytic)  # analytic:rk4 is a plugin
crossdyn_gtest(precision_tests DISCOVERY_TIMEOUT 30)

# The conformance suite: one test per engine variant x model x check, over
# every plugin this build produced (tests/conformance/tolerances.hpp).
add_executable(conformance_tests
  conformance/test_conformance.cpp
  conformance/test_conformance_catches.cpp)
target_include_directories(conformance_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(conformance_tests PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE})
target_link_libraries(conformance_tests PRIVATE crossdyn_core crossdyn_conformance fmt::fmt GTest::gtest_main
                                                crossdyn_warnings)
# Plugins are loaded at run time: build them first.
foreach(adapter IN LISTS CROSSDYN_BUILT_ADAPTERS)
  add_dependencies(conformance_tests crossdyn-${adapter})
endforeach()
crossdyn_gtest(conformance_tests TEST_PREFIX "conformance." DISCOVERY_TIMEOUT 60 SHARDS 4)

# The harness: suite files, metrics, isolated jobs, and validate end to end.
add_library(crossdyn-crashy MODULE harness/crashy_plugin.cpp)
target_link_libraries(crossdyn-crashy PRIVATE crossdyn_interface)
set_target_properties(crossdyn-crashy PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-plugins
                                                 CXX_VISIBILITY_PRESET hidden)
add_library(crossdyn-prescribed MODULE harness/prescribed_plugin.cpp)
target_include_directories(crossdyn-prescribed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crossdyn-prescribed PRIVATE crossdyn_interface crossdyn_warnings)
set_target_properties(crossdyn-prescribed PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-plugins
                                                     CXX_VISIBILITY_PRESET hidden)
add_executable(harness_tests
  harness/test_jobs.cpp
  harness/test_suite_file.cpp
  harness/test_metrics.cpp
  harness/test_metrics_by_hand.cpp
  harness/test_scenario_units.cpp
  harness/test_kinematics_scenario.cpp
  harness/test_tip_metric.cpp
  harness/test_several_models.cpp
  harness/test_results_document.cpp
  harness/test_validate_cli.cpp
  harness/test_shard.cpp
  harness/test_sweep_timing.cpp
  harness/test_scaling_scenario.cpp
  harness/test_pipeline.cpp)
target_include_directories(harness_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(harness_tests PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE}
                                                 CROSSDYN_EXE="$<TARGET_FILE:crossdyn>"
                                                 CROSSDYN_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins")
target_link_libraries(harness_tests PRIVATE crossdyn_core GTest::gmock GTest::gtest_main crossdyn_warnings)
add_dependencies(harness_tests crossdyn crossdyn-crashy crossdyn-prescribed)
foreach(adapter IN LISTS CROSSDYN_BUILT_ADAPTERS)
  add_dependencies(harness_tests crossdyn-${adapter})
endforeach()
crossdyn_gtest(harness_tests DISCOVERY_TIMEOUT 60 TIMEOUT 300 SHARDS 2)

# docs/scaling.md's examples (examples/scaling/): the Slurm array, the
# Kubernetes indexed Job and the GitHub Actions matrix, each run here with 4
# shards and merged, equal to the unsharded run (tests/harness/scaling_examples.sh).
add_test(NAME Scaling.Examples
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/harness/scaling_examples.sh $<TARGET_FILE:crossdyn> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/scaling-examples $<TARGET_FILE:strip_volatile>)
set_tests_properties(Scaling.Examples PROPERTIES TIMEOUT 300)

# results_match OLD NEW: two results.json measure the same, volatile fields
# stripped (tests/harness/results_match.cpp; docs/results-format.md).
add_executable(results_match harness/results_match.cpp)
target_link_libraries(results_match PRIVATE crossdyn_core crossdyn_warnings)

# Fuzz targets' replay over their seeds and regressions (tests/fuzz/).
add_subdirectory(fuzz)

# Reliability: determinism, interruption, divergence, hostile input, limits, plugins.
add_subdirectory(reliability)

# Reports: links exist, HTML self-contained, plots labelled (tests/report/).
add_subdirectory(report)

# The SDK: install, relocate, build the out-of-tree example adapter against
# the installed package, run its conformance and a suite (tests/sdk/).
add_test(NAME Sdk.OutOfTreeAdapter
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sdk/out_of_tree.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/sdk-test)
set_tests_properties(Sdk.OutOfTreeAdapter PROPERTIES TIMEOUT 600)
