# An engine adapter in its own project, built against an installed crossdyn:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/crossdyn/prefix
#   cmake --build build
#   ctest --test-dir build        # runs `crossdyn conformance` on the plugin
#   CROSSDYN_PLUGIN_PATH=$PWD/build crossdyn engines
#
# See docs/adding-an-adapter.md in crossdyn.
cmake_minimum_required(VERSION 3.16)
project(crossdyn-toychain VERSION 1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(crossdyn 0.2 REQUIRED)

# One plugin: crossdyn-toychain.so in this build directory.
crossdyn_add_adapter(toychain SOURCES toychain_engine.cpp)
target_compile_options(crossdyn-toychain PRIVATE -Wall -Wextra -Wpedantic -Werror)

enable_testing()
# The same conformance checks crossdyn runs on its own adapters, every
# variant of this plugin, on crossdyn's installed models (planar and spatial).
add_test(NAME conformance
         COMMAND crossdyn::crossdyn conformance --plugin $<TARGET_FILE:crossdyn-toychain>
                 --junit ${CMAKE_CURRENT_BINARY_DIR}/conformance.xml)
# A deliberately wrong inertia (link inertias 1% too large) must fail it:
# exit status 1, and the inverse-dynamics check named with its residual.
add_test(NAME conformance_catches_wrong_inertia
         COMMAND sh -c "\"$0\" conformance --plugin \"$1\" --option inertia_scale=1.01 > wrong.txt; \
                        status=$?; cat wrong.txt; test $status -eq 1 && \
                        grep -Eq 'inverse_dynamics +[0-9.e+-]+ +3.00e-13 +FAIL' wrong.txt"
                 $<TARGET_FILE:crossdyn::crossdyn> $<TARGET_FILE:crossdyn-toychain>)
