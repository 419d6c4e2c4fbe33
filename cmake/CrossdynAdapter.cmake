# crossdyn's own adapters (adapters/<name>/) use the same
# crossdyn_add_adapter() that the installed CMake package gives out-of-tree
# adapters (cmake/crossdyn_add_adapter.cmake), with in-tree settings: plugins
# land in plugins/ beside the crossdyn executable, are built with the
# project's warnings, and are installed with crossdyn. The top-level
# CMakeLists.txt reads the adapters built from the global property
# CROSSDYN_ADAPTERS; crossdyn_adapter_summary() feeds the configure summary.
set(CROSSDYN_ADAPTER_SUMMARY "" CACHE INTERNAL "")
set(CROSSDYN_PLUGIN_OUTPUT_DIRECTORY ${CROSSDYN_PLUGIN_DIR})
set(CROSSDYN_ADAPTER_PRIVATE_LIBRARIES crossdyn_warnings)
set(CROSSDYN_ADAPTER_INSTALL ON)

include(${CMAKE_CURRENT_LIST_DIR}/crossdyn_add_adapter.cmake)

function(crossdyn_adapter_summary line)
  set(CROSSDYN_ADAPTER_SUMMARY ${CROSSDYN_ADAPTER_SUMMARY} "${line}" CACHE INTERNAL "")
endfunction()
