# cmake --install: the crossdyn SDK under a prefix, in the GNUInstallDirs
# layout. Everything is found relative to where it is installed, so a copied
# prefix keeps working (see docs/adding-an-adapter.md, "Out of tree"):
#
#   bin/crossdyn                              the executable
#   lib/crossdyn/plugins/crossdyn-*.so        the in-tree adapters (found from bin/)
#   include/crossdyn/{arm,engine}.hpp         the adapter contract
#   lib/cmake/crossdyn/crossdynConfig.cmake   find_package(crossdyn): crossdyn::interface,
#                                             crossdyn::crossdyn, crossdyn_add_adapter()
#   share/crossdyn/{models,suites}/           data
#   share/doc/crossdyn/                       the docs
include(CMakePackageConfigHelpers)

set(CROSSDYN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/crossdyn)

install(TARGETS crossdyn EXPORT crossdynTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS crossdyn_interface EXPORT crossdynTargets)
install(FILES include/crossdyn/arm.hpp include/crossdyn/engine.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/crossdyn)
install(EXPORT crossdynTargets NAMESPACE crossdyn:: DESTINATION ${CROSSDYN_INSTALL_CMAKEDIR})

# The ABI number, read from the header that defines it (one source of truth).
file(STRINGS include/crossdyn/engine.hpp _abi_line REGEX "kPluginAbiVersion = [0-9]+;")
string(REGEX REPLACE ".*= ([0-9]+);.*" "\\1" CROSSDYN_PLUGIN_ABI "${_abi_line}")
configure_package_config_file(cmake/crossdynConfig.cmake.in ${CMAKE_BINARY_DIR}/crossdynConfig.cmake
                              INSTALL_DESTINATION ${CROSSDYN_INSTALL_CMAKEDIR}
                              PATH_VARS CROSSDYN_INSTALL_PLUGIN_DIR)
# The plugin ABI, not the release number, decides whether a plugin loads;
# the package version still says which crossdyn headers a plugin built against.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/crossdynConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/crossdynConfig.cmake ${CMAKE_BINARY_DIR}/crossdynConfigVersion.cmake
              cmake/crossdyn_add_adapter.cmake
        DESTINATION ${CROSSDYN_INSTALL_CMAKEDIR})

install(DIRECTORY models suites DESTINATION ${CMAKE_INSTALL_DATADIR}/crossdyn)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
