# The technique itself, headless: the plugin, its tests and the bench link it.
add_library(kinema_posepropagation_core STATIC
    posepropagation.h posepropagation.cpp
    intern/propagationparameters.h intern/propagationparameters.cpp
    intern/feetchains.h intern/feetchains.cpp
)
target_include_directories(kinema_posepropagation_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinema_posepropagation_core PUBLIC Kinema::Editing)

kinema_plugin(kinema_posepropagation
    posepropagationplugin.h posepropagationplugin.cpp
    posepropagationpanel.h posepropagationpanel.cpp
    plugin.json
)
target_link_libraries(kinema_posepropagation PRIVATE kinema_posepropagation_core Kinema::Views)
