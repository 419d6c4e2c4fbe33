# ODE adapter tests. The plugin is loaded through crossdyn's registry from
# <build>/plugins, so the executables stay at the top of the build tree.
# ODE is linked directly too: the error-handler test calls ODE itself.
add_executable(test_ode_engine test_ode_engine.cpp)
target_link_libraries(test_ode_engine PRIVATE crossdyn_core GTest::gtest_main PkgConfig::ODE crossdyn_warnings)
target_compile_definitions(test_ode_engine PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE} dIDEDOUBLE)
add_dependencies(test_ode_engine crossdyn-ode crossdyn-analytic)
crossdyn_gtest(test_ode_engine DISCOVERY_TIMEOUT 30)

# Spatial arms (joint axes other than +z): state, kinematics, figures, and
# the checks that catch a wrong inertia. Against crossdyn's analytic
# Newton-Euler (src/analytic), so no engine but ODE is needed.
add_executable(test_ode_spatial test_ode_spatial_state.cpp test_ode_spatial_figures.cpp
                                test_ode_spatial_catches.cpp)
target_include_directories(test_ode_spatial PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_ode_spatial PRIVATE crossdyn_core GTest::gtest_main crossdyn_warnings)
target_compile_definitions(test_ode_spatial PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE})
add_dependencies(test_ode_spatial crossdyn-ode)
crossdyn_gtest(test_ode_spatial DISCOVERY_TIMEOUT 30 TIMEOUT 300)
