# What built this crossdyn, for `--version` and the reports' reproducibility block.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE CROSSDYN_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT CROSSDYN_GIT_DESCRIBE)
  set(CROSSDYN_GIT_DESCRIBE "${PROJECT_VERSION}")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(CROSSDYN_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}")
if(CROSSDYN_WERROR)
  string(APPEND CROSSDYN_FLAGS " -Werror")
endif()
configure_file(version.hpp.in ${CMAKE_BINARY_DIR}/generated/crossdyn/version.hpp @ONLY)

# The public adapter contract: header-only, Eigen and the standard library.
# Installed and exported as crossdyn::interface (cmake/Install.cmake); the
# generated version header is for crossdyn's own code, never installed.
add_library(crossdyn_interface INTERFACE)
add_library(crossdyn::interface ALIAS crossdyn_interface)
set_target_properties(crossdyn_interface PROPERTIES EXPORT_NAME interface)
target_include_directories(crossdyn_interface INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                        $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
                                                        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(crossdyn_interface INTERFACE Eigen3::Eigen)
target_compile_features(crossdyn_interface INTERFACE cxx_std_17)

# model/: arm description, loading, validation. Knows no engine.
add_library(crossdyn_model STATIC model/model_file.cpp model/generate.cpp)
target_include_directories(crossdyn_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crossdyn_model PUBLIC crossdyn_interface PRIVATE yaml-cpp crossdyn_warnings)

# analytic/: the Lagrangian model, closed forms, Newton-Euler, integrators.
add_library(crossdyn_analytic STATIC
  analytic/lagrangian.cpp
  analytic/newton_euler.cpp
  analytic/fast_dynamics.cpp
  analytic/closed_form.cpp
  analytic/integrators.cpp
  analytic/reference_integrator.cpp)
target_include_directories(crossdyn_analytic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# quadmath and gnu++20: the Quad scalar (analytic/quad.hpp, GCC's
# __float128, which libstdc++ counts as a floating-point type only with GNU
# extensions on). Only this library and the tests that use Quad include it.
target_link_libraries(crossdyn_analytic PUBLIC crossdyn_interface quadmath PRIVATE Boost::headers crossdyn_warnings)
set_target_properties(crossdyn_analytic PROPERTIES CXX_EXTENSIONS ON)
# clang (the sanitizer and fuzzing tree) has __float128 and links GCC's
# libquadmath, but does not search GCC's private include directory for
# quadmath.h, and that directory's other headers break clang: give it a copy
# of quadmath.h alone.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  file(GLOB _gcc_quadmath /usr/lib/gcc/${CMAKE_LIBRARY_ARCHITECTURE}/*/include/quadmath.h
       /usr/lib/gcc/*/*/include/quadmath.h)
  if(NOT _gcc_quadmath)
    message(FATAL_ERROR "clang build: GCC's quadmath.h not found (Debian: libgcc-12-dev)")
  endif()
  list(GET _gcc_quadmath 0 _quadmath_h)
  get_filename_component(_quadmath_dir ${_quadmath_h} DIRECTORY)
  file(COPY ${_quadmath_h} ${_quadmath_dir}/quadmath_weak.h DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/quadmath-include)
  target_include_directories(crossdyn_analytic SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/quadmath-include)
endif()

# Scenario types, one file each (src/harness/scenarios/, registered in its
# registry.cpp): a new type's file is picked up without editing this list.
file(GLOB CROSSDYN_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/scenarios/*.cpp)

# Everything the CLI needs above the model: CSV, plugin registry, results, harness.
add_library(crossdyn_core STATIC
  io/csv.cpp
  io/files.cpp
  io/interrupt.cpp
  engine/registry.cpp
  engine/elf_check.cpp
  results/engine_json.cpp
  results/document.cpp
  results/junit.cpp
  results/baseline.cpp
  results/causes.cpp
  harness/suite_reader.cpp
  harness/suite.cpp
  harness/scenario.cpp
  harness/figure_spec.cpp
  harness/trajectory.cpp
  harness/trajectory_scenario.cpp
  harness/references.cpp
  harness/kinematics.cpp
  harness/metrics.cpp
  harness/jobs.cpp
  harness/run_suite.cpp
  harness/limits.cpp
  harness/shard.cpp
  ${CROSSDYN_SCENARIO_SOURCES})
target_include_directories(crossdyn_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The registry looks for installed plugins at this path relative to bin/.
set_property(SOURCE engine/registry.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             CROSSDYN_PLUGIN_DIR_FROM_BIN="${CROSSDYN_PLUGIN_DIR_FROM_BIN}")
target_link_libraries(crossdyn_core PUBLIC crossdyn_model crossdyn_analytic nlohmann_json::nlohmann_json
                                           ${CMAKE_DL_LIBS}
                                    PRIVATE yaml-cpp Boost::headers crossdyn_warnings)

# conformance/: the conformance suite as data (checks, tolerance policy by
# engine class), run by tests/conformance and by `crossdyn conformance`.
add_library(crossdyn_conformance STATIC conformance/suite.cpp)
target_include_directories(crossdyn_conformance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crossdyn_conformance PUBLIC crossdyn_analytic PRIVATE crossdyn_warnings)

# report/: tables and plots from a results document (gnuplot draws the plots
# at run time). Knows the results format only, never an engine or the harness.
add_library(crossdyn_report STATIC
  report/format.cpp
  report/plots.cpp
  report/gnuplot.cpp
  report/figures.cpp
  report/animation.cpp
  report/values.cpp
  report/overview.cpp
  report/content.cpp
  report/html.cpp
  report/markdown.cpp
  report/report.cpp)
target_include_directories(crossdyn_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# crossdyn_core for io::write_file_atomic only.
target_link_libraries(crossdyn_report PUBLIC crossdyn_interface nlohmann_json::nlohmann_json
                                      PRIVATE crossdyn_core crossdyn_warnings)

add_executable(crossdyn
  cli/main.cpp
  cli/engine_args.cpp
  cli/commands_dynamics.cpp
  cli/commands_info.cpp
  cli/commands_validate.cpp
  cli/commands_conformance.cpp
  cli/commands_report.cpp
  cli/commands_merge.cpp
  cli/commands_model.cpp
  cli/commands_diff.cpp)
# `crossdyn conformance` finds the installed models relative to bin/, else the source tree's.
file(RELATIVE_PATH CROSSDYN_DATA_DIR_FROM_BIN ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/crossdyn)
set_property(SOURCE cli/commands_conformance.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             CROSSDYN_DATA_DIR_FROM_BIN="${CROSSDYN_DATA_DIR_FROM_BIN}"
             CROSSDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(crossdyn PRIVATE crossdyn_core crossdyn_report crossdyn_conformance CLI11::CLI11 nlohmann_json::nlohmann_json
                                       crossdyn_warnings)
