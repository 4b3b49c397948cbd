# The shell's tests drive real MainWindows (3D views need a display: they run
# under Xvfb through run-with-display), the real kinema executable (recovery
# after a kill) and the real kinema-cli (imports in a child process).
kinema_add_gui_tests(app kinema_app Kinema::Formats)

file(GLOB app_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${app_tests})
    get_filename_component(name ${source} NAME_WE)
    set(target app_${name})
    target_sources(${target} PRIVATE apptestsupport.h treetestsupport.h)
    # The programs these tests run come from testpaths.h.
    add_dependencies(${target} kinema kinema-cli)
    # The plugins the shell loads; the incompatible one proves refusal.
    foreach(plugin kinema_posepropagation kinema_testplugin_incompatible)
        if(TARGET ${plugin})
            add_dependencies(${target} ${plugin})
        endif()
    endforeach()
endforeach()
# Two windows side by side need a 1600 px screen.
set_property(TEST app.test_shellbehaviour APPEND PROPERTY ENVIRONMENT KINEMA_TEST_SCREEN=1600x900)
