# The shell is a static library plus main.cpp, so tests/app drives the very
# classes the executable runs.
add_library(kinema_app STATIC
    application.h application.cpp
    apppaths.h apppaths.cpp
    clipimporter.h clipimporter.cpp
    cliplist.h cliplist.cpp
    commandline.h commandline.cpp
    documentcontroller.h documentcontroller.cpp
    treefiles.h treefiles.cpp
    treebuild.h treebuild.cpp
    treedialogs.h treedialogs.cpp
    fieldundorouter.h fieldundorouter.cpp
    mainmenus.h mainmenus.cpp
    mainwindow.h mainwindow.cpp
    plugindialog.h plugindialog.cpp
    progresstask.h progresstask.cpp
    recentfiles.h recentfiles.cpp
    translations.h translations.cpp
    viewdocks.h viewdocks.cpp
)
set_target_properties(kinema_app PROPERTIES AUTOMOC ON)
target_include_directories(kinema_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinema_app PUBLIC Kinema::Views Kinema::Editing Kinema::Document Kinema::Formats Qt6::Widgets)
# The sample and kinema-cli are looked up relative to the executable first
# (install tree), then at these build-tree paths.
target_compile_definitions(kinema_app PRIVATE
    KINEMA_VERSION="${PROJECT_VERSION}"
    KINEMA_SAMPLE_BUILD_DIR="${PROJECT_SOURCE_DIR}/resources/samples"
    KINEMA_DATA_INSTALL_DIR="${CMAKE_INSTALL_DATADIR}/kinema"
    KINEMA_CLI_BUILD_PATH="$<TARGET_FILE:kinema-cli>")
add_dependencies(kinema_app kinema-cli)

# Translations: one catalogue for the shell, the views, the document, the
# editing module and the plugins (lupdate reads all of them; the plugins'
# tr() calls find their strings through the application's translator).
# `ninja kinema_app_lupdate` refreshes the .ts files; the .qm files land in
# the :/i18n resource.
file(GLOB_RECURSE kinema_translated_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/app/kinema/*.cpp ${PROJECT_SOURCE_DIR}/app/kinema/*.h
    ${PROJECT_SOURCE_DIR}/modules/views/*.cpp ${PROJECT_SOURCE_DIR}/modules/views/*.h
    ${PROJECT_SOURCE_DIR}/modules/document/*.cpp ${PROJECT_SOURCE_DIR}/modules/document/*.h
    ${PROJECT_SOURCE_DIR}/modules/editing/*.cpp ${PROJECT_SOURCE_DIR}/modules/editing/*.h
    ${PROJECT_SOURCE_DIR}/plugins/*.cpp ${PROJECT_SOURCE_DIR}/plugins/*.h)
qt_add_translations(kinema_app
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/kinema_de.ts ${PROJECT_SOURCE_DIR}/translations/kinema_ja.ts
    SOURCES ${kinema_translated_sources}
    LUPDATE_OPTIONS -no-obsolete -locations relative)
# English is the source language, so its catalogue holds only the plural
# forms of %n messages ("1 key pose", "5 key poses"); refresh it with
# lupdate -pluralonly (tests/app/test_translationfiles checks it is whole).
set(kinema_en_qm ${CMAKE_CURRENT_BINARY_DIR}/kinema_en.qm)
add_custom_command(OUTPUT ${kinema_en_qm}
    COMMAND Qt6::lrelease -silent ${PROJECT_SOURCE_DIR}/translations/kinema_en.ts -qm ${kinema_en_qm}
    DEPENDS ${PROJECT_SOURCE_DIR}/translations/kinema_en.ts Qt6::lrelease VERBATIM)
qt_add_resources(kinema_app kinema_en_translation PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
    FILES ${kinema_en_qm})

add_executable(kinema main.cpp)
target_link_libraries(kinema PRIVATE kinema_app)
install(TARGETS kinema)
install(FILES ${PROJECT_SOURCE_DIR}/resources/samples/walk.bvh ${PROJECT_SOURCE_DIR}/resources/samples/SOURCES.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/kinema/samples)
