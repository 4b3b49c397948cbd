# The installed CMake package: find_package(Kinema) gives Kinema::Motion ...
# Kinema::Views and kinema_plugin(), so a technique plugin builds outside this
# tree against an installed Kinema.
include(CMakePackageConfigHelpers)

install(TARGETS kinema_osg EXPORT KinemaTargets)
# The public headers; kinema_module() installs each library's generated
# export header (<motion/motionexport.h> ...) beside them.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/modules/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinema
    FILES_MATCHING PATTERN "*.h" PATTERN "intern" EXCLUDE)
install(EXPORT KinemaTargets NAMESPACE Kinema:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Kinema)

# Where app/kinema installs its sample clips.
set(KINEMA_SAMPLE_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/kinema/samples)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/KinemaConfig.cmake.in
    ${PROJECT_BINARY_DIR}/KinemaConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Kinema
    PATH_VARS KINEMA_PLUGIN_INSTALL_DIR KINEMA_SAMPLE_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/KinemaConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/KinemaConfig.cmake ${PROJECT_BINARY_DIR}/KinemaConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Kinema)
