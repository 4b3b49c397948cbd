add_executable(cli_test_kinemacli test_kinemacli.cpp)
set_target_properties(cli_test_kinemacli PROPERTIES AUTOMOC ON)
target_link_libraries(cli_test_kinemacli PRIVATE Qt6::Core Qt6::Test kinema_testsupport Kinema::Bvh)
target_compile_definitions(cli_test_kinemacli PRIVATE KINEMA_CLI="$<TARGET_FILE:kinema-cli>")
add_dependencies(cli_test_kinemacli kinema-cli)
add_test(NAME cli.test_kinemacli COMMAND cli_test_kinemacli)
set_tests_properties(cli.test_kinemacli PROPERTIES TIMEOUT 600)

# kinema-cli apply and plugins, with the test plugins of tests/editing/plugins.
add_executable(cli_test_applycommand test_applycommand.cpp)
set_target_properties(cli_test_applycommand PROPERTIES AUTOMOC ON)
target_link_libraries(cli_test_applycommand PRIVATE Qt6::Core Qt6::Test kinema_testsupport Kinema::Bvh)
target_compile_definitions(cli_test_applycommand PRIVATE KINEMA_CLI="$<TARGET_FILE:kinema-cli>"
    KINEMA_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/plugins-test"
    KINEMA_TEST_INCOMPATIBLE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/plugins-incompatible"
    KINEMA_HAVE_POSE_PROPAGATION=$<BOOL:$<TARGET_EXISTS:kinema_posepropagation>>)
add_dependencies(cli_test_applycommand kinema-cli kinema_testplugin_rotate kinema_testplugin_incompatible
    kinema_testplugin_wrongiid kinema_testplugin_failinit kinema_testplugin_notechnique kinema_testplugin_idmismatch
    kinema_testplugin_missingfields kinema_testplugin_plainlibrary)
if(TARGET kinema_posepropagation)
    add_dependencies(cli_test_applycommand kinema_posepropagation)
endif()
add_test(NAME cli.test_applycommand COMMAND cli_test_applycommand)
set_tests_properties(cli.test_applycommand PROPERTIES TIMEOUT 600)

# kinema-cli posetree: embedding, keyframes, play, edit, split, suggest, info.
add_executable(cli_test_posetreecommand test_posetreecommand.cpp)
set_target_properties(cli_test_posetreecommand PROPERTIES AUTOMOC ON)
target_link_libraries(cli_test_posetreecommand PRIVATE Qt6::Core Qt6::Test kinema_testsupport Kinema::Bvh)
target_compile_definitions(cli_test_posetreecommand PRIVATE KINEMA_CLI="$<TARGET_FILE:kinema-cli>")
add_dependencies(cli_test_posetreecommand kinema-cli)
add_test(NAME cli.test_posetreecommand COMMAND cli_test_posetreecommand)
set_tests_properties(cli.test_posetreecommand PROPERTIES TIMEOUT 600)

# Truncated and miscounted BVH files through every command that reads a clip.
add_executable(cli_test_truncatedclips test_truncatedclips.cpp)
set_target_properties(cli_test_truncatedclips PROPERTIES AUTOMOC ON)
target_link_libraries(cli_test_truncatedclips PRIVATE Qt6::Core Qt6::Test kinema_testsupport Kinema::Bvh)
target_compile_definitions(cli_test_truncatedclips PRIVATE KINEMA_CLI="$<TARGET_FILE:kinema-cli>")
add_dependencies(cli_test_truncatedclips kinema-cli)
add_test(NAME cli.test_truncatedclips COMMAND cli_test_truncatedclips)
set_tests_properties(cli.test_truncatedclips PROPERTIES TIMEOUT 600)
