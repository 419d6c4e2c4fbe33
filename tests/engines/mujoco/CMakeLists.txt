# MuJoCo adapter tests. They compile the adapter's MJCF generator and MuJoCo
# plumbing directly (white-box checks of the compiled model and the error
# handlers), load the built plugin for engine-level checks, and run the
# crossdyn command on the spatial headline arm.
set(adapter_dir ${PROJECT_SOURCE_DIR}/adapters/mujoco)
add_executable(crossdyn-mujoco-tests
  mjcf_test.cpp
  errors_test.cpp
  engine_test.cpp
  spatial_test.cpp
  cli_test.cpp
  ${adapter_dir}/mjcf.cpp
  ${adapter_dir}/mujoco_support.cpp)
target_include_directories(crossdyn-mujoco-tests PRIVATE ${adapter_dir} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(crossdyn-mujoco-tests PRIVATE GTest::gtest_main crossdyn_core mujoco::mujoco
                                                    crossdyn_warnings)
target_compile_definitions(crossdyn-mujoco-tests PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE}
                           CROSSDYN_MUJOCO_PLUGIN="$<TARGET_FILE:crossdyn-mujoco>"
                           CROSSDYN_ANALYTIC_PLUGIN="$<TARGET_FILE:crossdyn-analytic>"
                           CROSSDYN_EXE="$<TARGET_FILE:crossdyn>")
# The command-line tests run crossdyn with the mujoco and analytic engines.
add_dependencies(crossdyn-mujoco-tests crossdyn-mujoco crossdyn crossdyn-analytic)
crossdyn_gtest(crossdyn-mujoco-tests DISCOVERY_TIMEOUT 60 SHARDS 2)
