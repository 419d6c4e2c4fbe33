# Simbody adapter tests. The plugin is loaded through crossdyn's registry
# from <build>/plugins. The tests also link the adapter's system library and
# read the built Simbody system back through simbody_probe.hpp, which has no
# Simbody types (Simbody's headers compile as C++17 only; these tests are
# C++20 like the rest of crossdyn).
add_executable(crossdyn-simbody-tests model_test.cpp dynamics_test.cpp integrators_test.cpp
                                      second_reference_test.cpp)
target_link_libraries(crossdyn-simbody-tests PRIVATE GTest::gtest_main crossdyn_core crossdyn_simbody_system
                                                     crossdyn_warnings)
target_compile_definitions(crossdyn-simbody-tests PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE})
add_dependencies(crossdyn-simbody-tests crossdyn-simbody crossdyn-analytic)
crossdyn_gtest(crossdyn-simbody-tests DISCOVERY_TIMEOUT 60 TIMEOUT 300 SHARDS 4)
