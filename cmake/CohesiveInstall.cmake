# Install rules: headers, the exported target and a package config, so that
# find_package(cohesive CONFIG REQUIRED) works against an installed tree.
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/cohesive
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(TARGETS cohesive EXPORT cohesiveTargets)
install(EXPORT cohesiveTargets NAMESPACE cohesive::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cohesive)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cohesiveConfig.cmake.in
    ${PROJECT_BINARY_DIR}/cohesiveConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cohesive)
# Header-only: the package fits any architecture.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cohesiveConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/cohesiveConfig.cmake
              ${PROJECT_BINARY_DIR}/cohesiveConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cohesive)
