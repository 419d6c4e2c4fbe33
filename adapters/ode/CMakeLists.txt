# ODE adapter: Debian's libode-dev (0.16.x, double precision), via pkg-config.
# GLOBAL: tests/engines/ode links PkgConfig::ODE too.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ODE QUIET IMPORTED_TARGET GLOBAL ode)
endif()

if(NOT PkgConfig_FOUND)
  crossdyn_adapter_summary("ode: left out (pkg-config not found)")
  return()
endif()
if(NOT ODE_FOUND)
  crossdyn_adapter_summary("ode: left out (pkg-config module 'ode' not found; install libode-dev)")
  return()
endif()

crossdyn_add_adapter(ode SOURCES ode_engine.cpp ode_arm.cpp ode_support.cpp LIBRARIES PkgConfig::ODE)
# ODE's headers are included as system headers so -Werror covers crossdyn's
# code only. ode/precision.h defines dDOUBLE unless dIDESINGLE is set; the
# pkg-config cflags of Debian's package give no precision flag, so crossdyn
# defines dIDEDOUBLE to ask for double explicitly, and checks the library's
# build at run time (dCheckConfiguration("ODE_double_precision")).
get_target_property(_ode_includes PkgConfig::ODE INTERFACE_INCLUDE_DIRECTORIES)
if(_ode_includes)
  target_include_directories(crossdyn-ode SYSTEM PRIVATE ${_ode_includes})
endif()
target_compile_definitions(crossdyn-ode PRIVATE dIDEDOUBLE
                                                CROSSDYN_ODE_PKG_VERSION="${ODE_VERSION}")
crossdyn_adapter_summary("ode: built (ODE ${ODE_VERSION})")

# Raw dWorldStep against the adapter's step (bench/run_all.sh, docs/performance.md).
if(CROSSDYN_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_raw_step_ode bench_raw_step_ode.cpp ode_arm.cpp ode_support.cpp)
    if(_ode_includes)
      target_include_directories(bench_raw_step_ode SYSTEM PRIVATE ${_ode_includes})
    endif()
    target_compile_definitions(bench_raw_step_ode PRIVATE dIDEDOUBLE CROSSDYN_ODE_PKG_VERSION="${ODE_VERSION}")
    target_include_directories(bench_raw_step_ode PRIVATE ${PROJECT_SOURCE_DIR}/bench)
    target_link_libraries(bench_raw_step_ode PRIVATE crossdyn_core PkgConfig::ODE benchmark::benchmark
                                                     crossdyn_warnings)
    add_dependencies(bench_raw_step_ode crossdyn-ode)
  endif()
endif()
