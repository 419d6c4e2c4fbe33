# ODE adapter tests. The plugin is loaded through crossdyn's registry from
# <build>/plugins, so the executable stays at the top of the build tree.
# ODE is linked directly too: the error-handler test calls ODE itself.
add_executable(test_ode_engine test_ode_engine.cpp)
target_link_libraries(test_ode_engine PRIVATE crossdyn_core GTest::gtest_main PkgConfig::ODE crossdyn_warnings)
target_compile_definitions(test_ode_engine PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE} dIDEDOUBLE)
add_dependencies(test_ode_engine crossdyn-ode crossdyn-analytic)
gtest_discover_tests(test_ode_engine DISCOVERY_TIMEOUT 30)
