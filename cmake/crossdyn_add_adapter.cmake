# crossdyn_add_adapter(<name> SOURCES <src>... [LIBRARIES <lib>...]
#                      [OUTPUT_DIRECTORY <dir>] [INSTALL])
#
# Builds an engine adapter as a crossdyn plugin: a MODULE library named
# crossdyn-<name>.so (the name the registry looks for), linked against the
# public adapter contract (crossdyn::interface: include/crossdyn/, Eigen) and
# the engine libraries given, PRIVATE, so no engine header or symbol leaks.
# Symbols are hidden except the factory (CROSSDYN_DEFINE_PLUGIN), so two
# plugins linked against clashing builds of one library coexist. Undefined
# symbols fail the link, not the first run.
#
# OUTPUT_DIRECTORY defaults to CROSSDYN_PLUGIN_OUTPUT_DIRECTORY if set, else
# the current binary directory. INSTALL installs the plugin where an
# installed crossdyn finds it: ${CMAKE_INSTALL_LIBDIR}/crossdyn/plugins under
# the install prefix (set CMAKE_INSTALL_PREFIX to crossdyn's prefix, or load
# it from anywhere with CROSSDYN_PLUGIN_PATH); CROSSDYN_ADAPTER_INSTALL=ON
# makes that the default.
#
# The same function builds crossdyn's in-tree adapters and out-of-tree ones
# (find_package(crossdyn) provides it); see docs/adding-an-adapter.md.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(crossdyn_add_adapter name)
  cmake_parse_arguments(ARG "INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "crossdyn_add_adapter(${name}): SOURCES is required")
  endif()
  set(target crossdyn-${name})
  if(NOT ARG_OUTPUT_DIRECTORY)
    if(CROSSDYN_PLUGIN_OUTPUT_DIRECTORY)
      set(ARG_OUTPUT_DIRECTORY ${CROSSDYN_PLUGIN_OUTPUT_DIRECTORY})
    else()
      set(ARG_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    endif()
  endif()
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE crossdyn::interface ${CROSSDYN_ADAPTER_PRIVATE_LIBRARIES}
                                          ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # Every symbol resolved at link time, except in clang's sanitizer builds,
  # where the plugin's ASan/UBSan hooks are resolved by the executable's
  # runtime (cmake/CrossdynSanitize.cmake).
  if(NOT CROSSDYN_PLUGINS_ALLOW_UNDEFINED)
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
  if(ARG_INSTALL OR CROSSDYN_ADAPTER_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/crossdyn/plugins)
  endif()
  set_property(GLOBAL APPEND PROPERTY CROSSDYN_ADAPTERS ${name})
endfunction()
