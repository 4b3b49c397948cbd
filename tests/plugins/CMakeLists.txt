# test_posepropagation compiles the technique in (kinema_posepropagation_core),
# so it builds and inspects commands directly and needs no widgets;
# test_posepropagationplugin loads the built plugin with QPluginLoader, as the
# application does, and drives its interfaces and its panel (offscreen).
# Registered one by one rather than by kinema_add_tests' glob because the two
# link different things.
function(kinema_plugin_test name)
    set(target plugins_${name})
    add_executable(${target} ${name}.cpp)
    set_target_properties(${target} PROPERTIES AUTOMOC ON)
    target_link_libraries(${target} PRIVATE ${ARGN} Qt6::Test kinema_testsupport)
    add_test(NAME plugins.${name} COMMAND ${target})
    set_tests_properties(plugins.${name} PROPERTIES TIMEOUT 300
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KINEMA_TEST_ARTIFACTS=${KINEMA_TEST_ARTIFACTS}")
endfunction()

kinema_plugin_test(test_posepropagation kinema_posepropagation_core Kinema::Formats)
kinema_plugin_test(test_posepropagationplugin Kinema::Views Kinema::Formats Qt6::Widgets)
add_dependencies(plugins_test_posepropagationplugin kinema_posepropagation)
target_compile_definitions(plugins_test_posepropagationplugin PRIVATE
    KINEMA_POSEPROPAGATION_PLUGIN="$<TARGET_FILE:kinema_posepropagation>")
kinema_plugin_test(test_propagationsmoothness kinema_posepropagation_core Kinema::Formats)
