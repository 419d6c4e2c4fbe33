# Bullet adapter tests.
#  crossdyn-bullet-tests   engine-level checks through the plugins (loaded by
#                          crossdyn::Registry; this executable links no Bullet,
#                          so the float and float64 plugins can both load)
#  crossdyn-bullet-quirks  Bullet's own defaults, linked against the float64
#                          Bullet directly (never loads a plugin)
add_executable(crossdyn-bullet-tests engine_test.cpp rigid_test.cpp multibody_spatial_test.cpp
                                     tip_test.cpp rigid_spatial_test.cpp gyroscopic_test.cpp)
target_include_directories(crossdyn-bullet-tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(crossdyn-bullet-tests PRIVATE GTest::gtest_main crossdyn_core crossdyn_warnings)
target_compile_definitions(crossdyn-bullet-tests PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE})
add_dependencies(crossdyn-bullet-tests crossdyn-bullet crossdyn-analytic)
if(TARGET crossdyn-bullet-f32)
  add_dependencies(crossdyn-bullet-tests crossdyn-bullet-f32)
endif()
crossdyn_gtest(crossdyn-bullet-tests DISCOVERY_TIMEOUT 60)

add_executable(crossdyn-bullet-quirks quirks_test.cpp)
target_link_libraries(crossdyn-bullet-quirks PRIVATE GTest::gtest_main crossdyn_bullet64 crossdyn_warnings)
crossdyn_gtest(crossdyn-bullet-quirks DISCOVERY_TIMEOUT 60)
