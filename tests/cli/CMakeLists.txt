# kinema-cli as a user runs it: each test starts the real executable.
function(kinema_cli_test name)
    add_executable(cli_${name} ${name}.cpp)
    set_target_properties(cli_${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(cli_${name} PRIVATE Qt6::Core Qt6::Test kinema_testsupport Kinema::Bvh)
    add_dependencies(cli_${name} kinema-cli)
    add_test(NAME cli.${name} COMMAND cli_${name})
    set_tests_properties(cli.${name} PROPERTIES TIMEOUT 600)
endfunction()

kinema_cli_test(test_kinemacli)

# kinema-cli apply and plugins, with the test plugins of tests/editing/plugins.
kinema_cli_test(test_applycommand)
target_compile_definitions(cli_test_applycommand PRIVATE
    KINEMA_HAVE_POSE_PROPAGATION=$<BOOL:$<TARGET_EXISTS:kinema_posepropagation>>)
add_dependencies(cli_test_applycommand kinema_testplugin_rotate kinema_testplugin_incompatible
    kinema_testplugin_wrongiid kinema_testplugin_failinit kinema_testplugin_notechnique kinema_testplugin_idmismatch
    kinema_testplugin_missingfields kinema_testplugin_plainlibrary)
if(TARGET kinema_posepropagation)
    add_dependencies(cli_test_applycommand kinema_posepropagation)
endif()

# kinema-cli posetree: embedding, keyframes, play, edit, split, suggest, info.
kinema_cli_test(test_posetreecommand)

# Truncated and miscounted BVH files through every command that reads a clip.
kinema_cli_test(test_truncatedclips)

# Pipes, devices, folders and empty files as clips and edit scripts: refused
# at once, never waited on or read without end.
kinema_cli_test(test_specialfiles)
