set(KINEMA_TEST_PLUGIN_DIR ${PROJECT_BINARY_DIR}/tests/plugins-test)
set(KINEMA_TEST_INCOMPATIBLE_PLUGIN_DIR ${PROJECT_BINARY_DIR}/tests/plugins-incompatible)
set(KINEMA_TEST_KIT_PLUGIN_DIR ${PROJECT_BINARY_DIR}/tests/plugins-kit)
add_subdirectory(plugins)

kinema_add_tests(editing Kinema::Editing Kinema::Formats)
# The plugin folders come from testpaths.h; the install folder is relative.
target_compile_definitions(editing_test_techniqueregistry PRIVATE
    KINEMA_PLUGIN_INSTALL_DIR="${KINEMA_PLUGIN_INSTALL_DIR}")
add_dependencies(editing_test_techniqueregistry ${KINEMA_TEST_PLUGIN_TARGETS})
add_dependencies(editing_test_techniquekit kinema_testplugin_sway)
