# DART adapter: Debian's libdart-dev (6.12). find_package(DART) without
# COMPONENTS: Debian's config has no `dynamics` component to ask for (its
# one component, `dart`, is added by the config itself). The adapter includes
# only the dynamics, simulation and constraint headers it needs; dart/dart.hpp
# would also need libdart-external-ikfast-dev.
# GLOBAL: tests/engines/dart links the same imported target.
find_package(DART CONFIG QUIET GLOBAL)
if(DART_FOUND AND TARGET dart)
  crossdyn_add_adapter(dart
    SOURCES dart_support.cpp dart_defaults.cpp dart_skeleton.cpp dart_engine.cpp
    LIBRARIES dart)
  crossdyn_adapter_summary("dart: built (DART ${DART_VERSION})")

  # Raw World::step / computeInverseDynamics against the adapter's step and
  # inverse (bench/run_all.sh, docs/performance.md).
  if(CROSSDYN_BUILD_BENCHMARKS)
    find_package(benchmark QUIET)
    if(benchmark_FOUND)
      add_executable(bench_raw_step_dart bench_raw_step_dart.cpp dart_skeleton.cpp)
      target_include_directories(bench_raw_step_dart PRIVATE ${PROJECT_SOURCE_DIR}/bench)
      target_link_libraries(bench_raw_step_dart PRIVATE crossdyn_core dart benchmark::benchmark crossdyn_warnings)
      add_dependencies(bench_raw_step_dart crossdyn-dart)
    endif()
  endif()
else()
  crossdyn_adapter_summary("dart: left out (no DART CMake package found; install libdart-dev or set DART_DIR)")
endif()
