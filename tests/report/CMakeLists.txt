# crossdyn report: rendering a committed results fixture (data/results.json,
# a trimmed real run of suites/example.yaml). Needs gnuplot at run time; the
# rendering tests skip, saying so, when it is missing.
add_executable(report_tests test_report.cpp)
target_include_directories(report_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(report_tests PRIVATE CROSSDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                CROSSDYN_EXE="$<TARGET_FILE:crossdyn>")
target_link_libraries(report_tests PRIVATE crossdyn_report GTest::gtest_main crossdyn_warnings)
add_dependencies(report_tests crossdyn)
crossdyn_gtest(report_tests TEST_PREFIX "report." DISCOVERY_TIMEOUT 30)

add_executable(report_unit_tests test_values.cpp test_animation.cpp)
target_include_directories(report_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(report_unit_tests PRIVATE crossdyn_report GTest::gtest_main crossdyn_warnings)
crossdyn_gtest(report_unit_tests TEST_PREFIX "report." DISCOVERY_TIMEOUT 30)

add_executable(report_baseline_tests test_baseline.cpp test_causes.cpp)
target_include_directories(report_baseline_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(report_baseline_tests PRIVATE CROSSDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         CROSSDYN_EXE="$<TARGET_FILE:crossdyn>")
target_link_libraries(report_baseline_tests PRIVATE crossdyn_core GTest::gtest_main crossdyn_warnings)
add_dependencies(report_baseline_tests crossdyn)
crossdyn_gtest(report_baseline_tests TEST_PREFIX "report." DISCOVERY_TIMEOUT 30)
