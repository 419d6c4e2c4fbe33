# DART adapter tests. One executable: white-box checks compile the adapter's
# skeleton builder, defaults reader and call guard and link DART directly
# (skeleton_test, the quirks in defaults_test, errors_test); engine-level
# checks load the built plugin through crossdyn's registry (one libdart in
# the process, shared by both).
set(adapter_dir ${PROJECT_SOURCE_DIR}/adapters/dart)
add_executable(crossdyn-dart-tests
  skeleton_test.cpp
  dynamics_test.cpp
  stepping_test.cpp
  defaults_test.cpp
  errors_test.cpp
  ${adapter_dir}/dart_support.cpp
  ${adapter_dir}/dart_skeleton.cpp
  ${adapter_dir}/dart_defaults.cpp)
target_include_directories(crossdyn-dart-tests PRIVATE ${adapter_dir} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(crossdyn-dart-tests PRIVATE GTest::gtest_main crossdyn_core dart crossdyn_warnings)
target_compile_definitions(crossdyn-dart-tests PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE}
                           CROSSDYN_DART_PLUGIN="$<TARGET_FILE:crossdyn-dart>"
                           CROSSDYN_EXE="$<TARGET_FILE:crossdyn>")
add_dependencies(crossdyn-dart-tests crossdyn crossdyn-dart crossdyn-analytic)
crossdyn_gtest(crossdyn-dart-tests DISCOVERY_TIMEOUT 60)
