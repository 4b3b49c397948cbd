# The install tree and the .deb, checked as a user meets them: test_installedtree
# installs this build into a temporary prefix and runs what it installed (a
# window appears under Xvfb, hence the GUI runner), builds examples/technique
# against it and runs that plugin with the installed kinema-cli; test_debpackage
# runs cpack on this build and reads the package's control fields and contents.
kinema_add_gui_tests(install Kinema::Document Kinema::Formats)

foreach(name test_installedtree test_debpackage)
    set(target install_${name})
    target_sources(${target} PRIVATE installtestsupport.h)
    target_compile_definitions(${target} PRIVATE
        KINEMA_CMAKE="${CMAKE_COMMAND}"
        KINEMA_CPACK="${CMAKE_CPACK_COMMAND}"
        KINEMA_CTEST="${CMAKE_CTEST_COMMAND}"
        KINEMA_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
        KINEMA_VERSION="${PROJECT_VERSION}"
        KINEMA_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
        KINEMA_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}")
    # What the install rules copy must be built before the test runs.
    add_dependencies(${target} kinema kinema-cli kinema_posepropagation)
endforeach()
# cpack strips and compresses every installed file: the package's own label,
# so `ctest -LE package` leaves it out.
set_tests_properties(install.test_debpackage PROPERTIES LABELS "install;package")
set_tests_properties(install.test_installedtree PROPERTIES LABELS install)
