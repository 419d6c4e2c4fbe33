# Reliability (docs/reliability.md): determinism, interruption, divergence,
# hostile input, resource limits, odd plugins.

# strip_volatile RESULTS.json: the document without its volatile fields,
# for `cmp` (determinism.sh; docs/reliability.md tells users how to run it).
add_executable(strip_volatile strip_volatile.cpp)
target_link_libraries(strip_volatile PRIVATE crossdyn_core crossdyn_warnings)

set(_plugin_deps "")
foreach(adapter IN LISTS CROSSDYN_BUILT_ADAPTERS)
  list(APPEND _plugin_deps crossdyn-${adapter})
endforeach()

# Plugins wrong in one way each, in their own directory (odd_plugin.cpp).
set(CROSSDYN_ODD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/odd-plugins)
foreach(spec good:good:good twin-a:twin:twin twin-b:twin:twin other-abi:other_abi:otherabi no-symbol:no_symbol:none)
  string(REPLACE ":" ";" spec ${spec})
  list(GET spec 0 file)
  list(GET spec 1 kind)
  list(GET spec 2 engine)
  add_library(crossdyn-odd-${file} MODULE odd_plugin.cpp)
  target_compile_definitions(crossdyn-odd-${file} PRIVATE ODD_PLUGIN_KIND_${kind} ODD_PLUGIN_ENGINE="${engine}"
                                                          ODD_PLUGIN_LIBRARY="${file}")
  target_link_libraries(crossdyn-odd-${file} PRIVATE crossdyn_interface crossdyn_warnings)
  set_target_properties(crossdyn-odd-${file} PROPERTIES PREFIX "" OUTPUT_NAME crossdyn-${file}
                                                        LIBRARY_OUTPUT_DIRECTORY ${CROSSDYN_ODD_PLUGIN_DIR}
                                                        CXX_VISIBILITY_PRESET hidden)
  list(APPEND _odd_plugins crossdyn-odd-${file})
endforeach()
# A real plugin cut after its first 4 kB: a valid ELF header whose segments
# lie past the end of the file. dlopen faulted on it with SIGBUS and
# `crossdyn engines` died with status 135 (measured 2026-12-14), until the
# registry checked the headers first (src/engine/elf_check.hpp).
add_custom_command(TARGET crossdyn-odd-good POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:crossdyn-odd-good>
                           ${CROSSDYN_ODD_PLUGIN_DIR}/crossdyn-truncated.so
                   COMMAND truncate -s 4096 ${CROSSDYN_ODD_PLUGIN_DIR}/crossdyn-truncated.so
                   VERBATIM)
# Not an ELF file at all: text where the ELF header should be.
file(WRITE ${CROSSDYN_ODD_PLUGIN_DIR}/crossdyn-corrupt.so "ELF? no: this text is not a shared library\n")

add_executable(reliability_tests
  test_interrupt.cpp
  test_divergence.cpp
  test_plugins.cpp
  test_hostile_input.cpp
  test_limits.cpp)
target_include_directories(reliability_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(reliability_tests PRIVATE ${CROSSDYN_SOURCE_DIR_DEFINE}
                                                     CROSSDYN_EXE="$<TARGET_FILE:crossdyn>"
                                                     CROSSDYN_ODD_PLUGIN_DIR="${CROSSDYN_ODD_PLUGIN_DIR}")
target_link_libraries(reliability_tests PRIVATE crossdyn_core crossdyn_report GTest::gmock GTest::gtest_main
                                                crossdyn_warnings)
add_dependencies(reliability_tests crossdyn crossdyn-crashy strip_volatile ${_odd_plugins} ${_plugin_deps})
crossdyn_gtest(reliability_tests TEST_PREFIX "reliability." DISCOVERY_TIMEOUT 60 TIMEOUT 300)

add_test(NAME Reliability.Determinism
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:crossdyn> $<TARGET_FILE:strip_volatile>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/determinism.yaml ${CMAKE_CURRENT_BINARY_DIR}/determinism)
add_test(NAME Reliability.Interrupt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh $<TARGET_FILE:crossdyn> ${CMAKE_BINARY_DIR}/test-plugins
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/hang.yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/quick.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/interrupt)
set_tests_properties(Reliability.Determinism Reliability.Interrupt PROPERTIES TIMEOUT 300 LABELS reliability)
# Every engine's blow-up detected and located (suites/divergence.yaml); an
# engine this build lacks is reported missing, not failed.
add_test(NAME Reliability.DivergenceSuite
         COMMAND $<TARGET_FILE:crossdyn> validate ${PROJECT_SOURCE_DIR}/suites/divergence.yaml --allow-missing
                 --out ${CMAKE_CURRENT_BINARY_DIR}/divergence)
set_tests_properties(Reliability.DivergenceSuite PROPERTIES TIMEOUT 300 LABELS reliability)
