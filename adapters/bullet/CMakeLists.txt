# Bullet adapters (docs: engine-notes, Bullet).
#  crossdyn-bullet      float64 Bullet: engines bullet (btMultiBody) and
#                       bullet-rigid (btRigidBody + btHingeConstraint)
#  crossdyn-bullet-f32  float Bullet: engine bullet-f32, the multibody source
#                       compiled again (never linked with the float64 build)
find_package(PkgConfig)
if(PkgConfig_FOUND)
  # GLOBAL: tests/engines/bullet links the float64 build directly.
  pkg_check_modules(BULLET64 QUIET IMPORTED_TARGET GLOBAL bullet-float64)
  pkg_check_modules(BULLET32 QUIET IMPORTED_TARGET GLOBAL bullet)
endif()

if(NOT BULLET64_FOUND)
  crossdyn_adapter_summary("bullet: left out (pkg-config bullet-float64 not found; Debian: libbullet-dev)")
  return()
endif()

# bullet-float64.pc omits Bullet3Common-float64 (b3AlignedFreeInternal
# undefined without it); bullet.pc likewise omits Bullet3Common.
find_library(CROSSDYN_BULLET3COMMON64 NAMES Bullet3Common-float64 HINTS ${BULLET64_LIBRARY_DIRS})
if(NOT CROSSDYN_BULLET3COMMON64)
  crossdyn_adapter_summary("bullet: left out (libBullet3Common-float64 not found beside bullet-float64)")
  return()
endif()

# The float64 Bullet as one target, headers as SYSTEM so -Werror holds.
add_library(crossdyn_bullet64 INTERFACE)
target_include_directories(crossdyn_bullet64 SYSTEM INTERFACE ${BULLET64_INCLUDE_DIRS})
target_link_libraries(crossdyn_bullet64 INTERFACE PkgConfig::BULLET64 ${CROSSDYN_BULLET3COMMON64})
target_compile_definitions(crossdyn_bullet64 INTERFACE BT_USE_DOUBLE_PRECISION)

crossdyn_add_adapter(bullet SOURCES plugin.cpp multibody_engine.cpp rigid_engine.cpp LIBRARIES crossdyn_bullet64)
crossdyn_adapter_summary("bullet: built (Bullet ${BULLET64_VERSION} float64: bullet, bullet-rigid)")

if(BULLET32_FOUND)
  find_library(CROSSDYN_BULLET3COMMON32 NAMES Bullet3Common HINTS ${BULLET32_LIBRARY_DIRS})
endif()
if(BULLET32_FOUND AND CROSSDYN_BULLET3COMMON32)
  add_library(crossdyn_bullet32 INTERFACE)
  target_include_directories(crossdyn_bullet32 SYSTEM INTERFACE ${BULLET32_INCLUDE_DIRS})
  target_link_libraries(crossdyn_bullet32 INTERFACE PkgConfig::BULLET32 ${CROSSDYN_BULLET3COMMON32})
  crossdyn_add_adapter(bullet-f32 SOURCES plugin.cpp multibody_engine.cpp LIBRARIES crossdyn_bullet32)
  target_compile_definitions(crossdyn-bullet-f32 PRIVATE CROSSDYN_BULLET_F32)
  crossdyn_adapter_summary("bullet-f32: built (Bullet ${BULLET32_VERSION} float: bullet-f32)")
else()
  crossdyn_adapter_summary("bullet-f32: left out (pkg-config bullet or libBullet3Common not found)")
endif()

# Raw stepSimulation against the adapter's step (bench/run_all.sh,
# docs/performance.md): one source, built once per Bullet build, each binary
# linking only that build and opening only the plugin built against it.
if(CROSSDYN_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_raw_step_bullet bench_raw_step_bullet.cpp)
    target_include_directories(bench_raw_step_bullet PRIVATE ${PROJECT_SOURCE_DIR}/bench)
    target_link_libraries(bench_raw_step_bullet PRIVATE crossdyn_core crossdyn_bullet64 benchmark::benchmark
                                                        crossdyn_warnings)
    add_dependencies(bench_raw_step_bullet crossdyn-bullet)
    if(TARGET crossdyn-bullet-f32)
      add_executable(bench_raw_step_bullet_f32 bench_raw_step_bullet.cpp)
      target_compile_definitions(bench_raw_step_bullet_f32 PRIVATE CROSSDYN_BULLET_F32)
      target_include_directories(bench_raw_step_bullet_f32 PRIVATE ${PROJECT_SOURCE_DIR}/bench)
      target_link_libraries(bench_raw_step_bullet_f32 PRIVATE crossdyn_core crossdyn_bullet32 benchmark::benchmark
                                                              crossdyn_warnings)
      add_dependencies(bench_raw_step_bullet_f32 crossdyn-bullet-f32)
    endif()
  endif()
endif()
