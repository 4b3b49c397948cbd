# Plugins export nothing of their own: the loader finds them through Qt's
# entry points (Q_PLUGIN_METADATA exports those), so everything here, a
# plugin's static core library too, is built with hidden visibility.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

# kinema_plugin(target SOURCES...): one edit technique as a Qt plugin, built
# into the plugin folder the loader searches.
function(kinema_plugin target)
    add_library(${target} MODULE ${ARGN})
    set_target_properties(${target} PROPERTIES AUTOMOC ON
        LIBRARY_OUTPUT_DIRECTORY ${KINEMA_PLUGIN_BUILD_DIR}
        INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${target} LIBRARY DESTINATION ${KINEMA_PLUGIN_INSTALL_DIR})
endfunction()

add_subdirectory(pose-propagation)
