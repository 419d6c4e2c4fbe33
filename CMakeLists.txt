cmake_minimum_required(VERSION 3.25)
project(crossdyn VERSION 0.2.0 LANGUAGES C CXX)

# crossdyn: cross-validates physics engines against an analytic model.
# Layout: src/ (library + CLI), adapters/<engine>/ (one plugin each),
# tests/ (GoogleTest, ctest), bench/ (Google Benchmark).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CROSSDYN_WERROR "Treat warnings as errors (on in CI)" OFF)
option(CROSSDYN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CROSSDYN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

add_library(crossdyn_warnings INTERFACE)
target_compile_options(crossdyn_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wnon-virtual-dtor -Wconversion-null)
if(CROSSDYN_WERROR)
  target_compile_options(crossdyn_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

# Executables and plugins land at the top of the build tree: crossdyn finds
# its in-tree plugins in ./plugins beside itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(CROSSDYN_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
# Installed (cmake --install): bin/crossdyn finds its plugins at this path
# relative to itself, so a copied prefix still works (GNUInstallDirs).
include(GNUInstallDirs)
set(CROSSDYN_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/crossdyn/plugins)
file(RELATIVE_PATH CROSSDYN_PLUGIN_DIR_FROM_BIN ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${CROSSDYN_INSTALL_PLUGIN_DIR})

include(cmake/CrossdynAdapter.cmake)
include(cmake/CrossdynSanitize.cmake)
include(cmake/CrossdynTests.cmake)

add_subdirectory(src)
add_subdirectory(adapters)
get_property(CROSSDYN_BUILT_ADAPTERS GLOBAL PROPERTY CROSSDYN_ADAPTERS)  # for tests and benchmarks
include(cmake/Install.cmake)

if(CROSSDYN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
elseif(CROSSDYN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(CROSSDYN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

message(STATUS "")
message(STATUS "crossdyn configure summary")
message(STATUS "  build type: ${CMAKE_BUILD_TYPE}, -Werror: ${CROSSDYN_WERROR}")
foreach(line IN LISTS CROSSDYN_ADAPTER_SUMMARY)
  message(STATUS "  ${line}")
endforeach()
message(STATUS "")
