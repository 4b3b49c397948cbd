# Plugins the loader tests and the command line tests use: one good technique
# and one of each kind of broken plugin. They go to folders of their own, never
# into the plugin folder Kinema searches by default.
#   plugins-test/          the good "test-rotate" and the broken ones
#   plugins-incompatible/  only the plugin that needs interface 2.0 (the GUI's
#                          refusal test points KINEMA_PLUGIN_PATH at it)
#   plugins-kit/           "test-sway", built only on the technique kit
function(kinema_test_plugin target folder)
    add_library(${target} MODULE ${ARGN})
    set_target_properties(${target} PROPERTIES AUTOMOC ON LIBRARY_OUTPUT_DIRECTORY ${folder})
    target_link_libraries(${target} PRIVATE Kinema::Editing)
endfunction()

kinema_test_plugin(kinema_testplugin_rotate ${KINEMA_TEST_PLUGIN_DIR} rotate/rotatetechnique.cpp rotate/plugin.json)
kinema_test_plugin(kinema_testplugin_sway ${KINEMA_TEST_KIT_PLUGIN_DIR} sway/swaytechnique.cpp sway/plugin.json)
kinema_test_plugin(kinema_testplugin_incompatible ${KINEMA_TEST_INCOMPATIBLE_PLUGIN_DIR}
    incompatible/incompatibletechnique.cpp incompatible/plugin.json)
kinema_test_plugin(kinema_testplugin_wrongiid ${KINEMA_TEST_PLUGIN_DIR} wrongiid/wrongiid.cpp wrongiid/plugin.json)
kinema_test_plugin(kinema_testplugin_failinit ${KINEMA_TEST_PLUGIN_DIR}
    failinit/failinittechnique.cpp failinit/plugin.json)
kinema_test_plugin(kinema_testplugin_notechnique ${KINEMA_TEST_PLUGIN_DIR}
    notechnique/notechnique.cpp notechnique/plugin.json)
kinema_test_plugin(kinema_testplugin_idmismatch ${KINEMA_TEST_PLUGIN_DIR}
    idmismatch/idmismatchtechnique.cpp idmismatch/plugin.json)
kinema_test_plugin(kinema_testplugin_missingfields ${KINEMA_TEST_PLUGIN_DIR}
    missingfields/missingfieldstechnique.cpp missingfields/plugin.json)

# A real shared library that is no Qt plugin, and a text file named like one.
add_library(kinema_testplugin_plainlibrary MODULE plainlibrary/plainlibrary.cpp)
set_target_properties(kinema_testplugin_plainlibrary PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KINEMA_TEST_PLUGIN_DIR})
file(WRITE ${KINEMA_TEST_PLUGIN_DIR}/libkinema_testplugin_textfile.so "This is a text file, not a library.\n")
file(WRITE ${KINEMA_TEST_PLUGIN_DIR}/README.txt "Test plugins of tests/editing; the loader skips this file.\n")

set(KINEMA_TEST_PLUGIN_TARGETS
    kinema_testplugin_rotate kinema_testplugin_sway kinema_testplugin_incompatible kinema_testplugin_wrongiid kinema_testplugin_failinit
    kinema_testplugin_notechnique kinema_testplugin_idmismatch kinema_testplugin_missingfields
    kinema_testplugin_plainlibrary
    PARENT_SCOPE)
