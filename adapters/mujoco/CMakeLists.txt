# MuJoCo adapter: built when MuJoCo's CMake package (Debian libmujoco-dev) is
# found. MuJoCo headers are used only in this folder (and its tests).
# GLOBAL: tests/engines/mujoco links the same imported target.
find_package(mujoco QUIET GLOBAL)
if(mujoco_FOUND)
  # Debian's libmujoco-dev 2.2.2 lists /usr/include/libqhull_r/ among the
  # target's include directories, which exists only with libqhull-dev and
  # which MuJoCo's public headers do not need. CMake refuses a missing
  # directory, so keep only those that exist.
  get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_mujoco_kept "")
  foreach(_dir IN LISTS _mujoco_includes)
    if(EXISTS "${_dir}")
      list(APPEND _mujoco_kept "${_dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_kept}")

  crossdyn_add_adapter(mujoco
    SOURCES mjcf.cpp mujoco_support.cpp mujoco_engine.cpp
    LIBRARIES mujoco::mujoco)
  crossdyn_adapter_summary("mujoco: built (MuJoCo ${mujoco_VERSION})")

  # Raw mj_inverse/mj_forward against the analytic model in one binary
  # (docs/performance.md), with the benchmarks when Google Benchmark is found.
  if(CROSSDYN_BUILD_BENCHMARKS)
    find_package(benchmark QUIET)
    if(benchmark_FOUND)
      add_executable(bench_raw_mujoco bench_raw_mujoco.cpp)
      target_compile_definitions(bench_raw_mujoco PRIVATE CROSSDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      target_link_libraries(bench_raw_mujoco PRIVATE crossdyn_core mujoco::mujoco benchmark::benchmark
                                                     crossdyn_warnings)
      # Raw mj_step / mj_inverse against the adapter's step / inverse (bench/run_all.sh).
      add_executable(bench_raw_step_mujoco bench_raw_step_mujoco.cpp mjcf.cpp mujoco_support.cpp)
      target_include_directories(bench_raw_step_mujoco PRIVATE ${PROJECT_SOURCE_DIR}/bench)
      target_link_libraries(bench_raw_step_mujoco PRIVATE crossdyn_core mujoco::mujoco benchmark::benchmark
                                                          crossdyn_warnings)
      add_dependencies(bench_raw_step_mujoco crossdyn-mujoco)
    endif()
  endif()
else()
  crossdyn_adapter_summary("mujoco: left out (no MuJoCo CMake package found; install libmujoco-dev or set mujoco_DIR)")
endif()
