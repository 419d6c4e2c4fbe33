# Simbody adapter: Debian's libsimbody-dev (Simbody 3.7), through its CMake
# package. Simbody's headers are used only in this folder.
#
# Simbody 3.7's headers do not compile as C++20 (C++20's rewritten
# comparisons make ContactGeometryTypeId's operator== ambiguous in
# simmath/internal/ContactGeometry.h), so everything that includes them is
# compiled as C++17; the public crossdyn headers it also includes are C++17
# too. They come in as SYSTEM headers (imported targets), so their
# deprecation warnings do not trip -Werror.
#
# Debian's Simbody 3.7 is built without NDEBUG, and its State classes have
# debug-only members (StateImpl.h, CacheEntryInfo: #ifndef NDEBUG): code that
# includes them with NDEBUG defined (every Release/RelWithDebInfo build) sees
# another class layout and crashes on the first State change. So NDEBUG is
# undefined for everything here that includes Simbody's headers.
find_package(Simbody 3.7 QUIET CONFIG)
if(NOT Simbody_FOUND)
  crossdyn_adapter_summary("simbody: left out (no Simbody CMake package 3.7+ found; install libsimbody-dev)")
  return()
endif()

# The arm as a Simbody system and its queries, shared by the plugin and by
# tests/engines/simbody (which read the built system back through
# simbody_probe.hpp, a header without Simbody types). GLOBAL-free: the tests
# link this target by name from the same build.
add_library(crossdyn_simbody_system STATIC simbody_system.cpp simbody_probe.cpp)
target_link_libraries(crossdyn_simbody_system PUBLIC crossdyn_interface ${Simbody_LIBRARIES}
                                              PRIVATE crossdyn_warnings)
target_include_directories(crossdyn_simbody_system PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(crossdyn_simbody_system PRIVATE -UNDEBUG)
set_target_properties(crossdyn_simbody_system PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON
                                                         CXX_VISIBILITY_PRESET hidden
                                                         VISIBILITY_INLINES_HIDDEN ON)

crossdyn_add_adapter(simbody SOURCES simbody_engine.cpp simbody_integrators.cpp
                     LIBRARIES crossdyn_simbody_system)
set_target_properties(crossdyn-simbody PROPERTIES CXX_STANDARD 17)
target_compile_options(crossdyn-simbody PRIVATE -UNDEBUG)
crossdyn_adapter_summary("simbody: built (Simbody ${Simbody_VERSION}, C++17)")

# Raw stepTo / calcResidualForceIgnoringConstraints against the adapter's
# step and inverse (bench/run_all.sh, docs/performance.md); C++17 without
# NDEBUG, as everything here that includes Simbody's headers.
if(CROSSDYN_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_raw_step_simbody bench_raw_step_simbody.cpp simbody_integrators.cpp)
    target_include_directories(bench_raw_step_simbody PRIVATE ${PROJECT_SOURCE_DIR}/bench)
    target_link_libraries(bench_raw_step_simbody PRIVATE crossdyn_core crossdyn_simbody_system benchmark::benchmark
                                                         crossdyn_warnings)
    target_compile_options(bench_raw_step_simbody PRIVATE -UNDEBUG)
    set_target_properties(bench_raw_step_simbody PROPERTIES CXX_STANDARD 17)
    add_dependencies(bench_raw_step_simbody crossdyn-simbody)
  endif()
endif()
