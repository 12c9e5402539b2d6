# The installable CMake package: `cmake --install` writes lib/cmake/simspace/ with
# simspaceConfig.cmake (finding the third-party libraries the layers link), its version file
# (same major version compatible) and the exported targets simspace::<layer>.
include(CMakePackageConfigHelpers)
set(SIMSPACE_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/simspace")
get_property(SIMSPACE_LAYERS_INSTALLED GLOBAL PROPERTY SIMSPACE_LAYERS)
install(EXPORT simspaceTargets NAMESPACE simspace:: DESTINATION "${SIMSPACE_CMAKE_DIR}")
configure_package_config_file(cmake/simspaceConfig.cmake.in
                              "${PROJECT_BINARY_DIR}/package/simspaceConfig.cmake"
                              INSTALL_DESTINATION "${SIMSPACE_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/package/simspaceConfigVersion.cmake"
                                 COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/package/simspaceConfig.cmake"
              "${PROJECT_BINARY_DIR}/package/simspaceConfigVersion.cmake"
        DESTINATION "${SIMSPACE_CMAKE_DIR}")
