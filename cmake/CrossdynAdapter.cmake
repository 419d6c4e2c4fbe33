# crossdyn_add_adapter(<name> SOURCES <src...> [LIBRARIES <lib...>])
#
# Builds adapters/<name> as a plugin: a MODULE library named
# crossdyn-<name>.so in ${CROSSDYN_PLUGIN_DIR}. Symbols are hidden except the
# factory (CROSSDYN_DEFINE_PLUGIN), and the engine library is linked PRIVATE,
# so no engine header or symbol leaks into crossdyn or another plugin.
set(CROSSDYN_ADAPTER_SUMMARY "" CACHE INTERNAL "")
set(CROSSDYN_BUILT_ADAPTERS "" CACHE INTERNAL "")

function(crossdyn_add_adapter name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target crossdyn-${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE crossdyn_interface crossdyn_warnings ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${CROSSDYN_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # Resolve everything now: a plugin with a missing symbol fails the build,
  # not the first run.
  target_link_options(${target} PRIVATE -Wl,--no-undefined)
  set(CROSSDYN_BUILT_ADAPTERS ${CROSSDYN_BUILT_ADAPTERS} ${name} CACHE INTERNAL "")
endfunction()

function(crossdyn_adapter_summary line)
  set(CROSSDYN_ADAPTER_SUMMARY ${CROSSDYN_ADAPTER_SUMMARY} "${line}" CACHE INTERNAL "")
endfunction()
