kinema_module(kinema_editing Kinema::Editing
    edittechnique.h
    parameterreader.h parameterreader.cpp
    gesture.h gesture.cpp
    technique.h technique.cpp
    builtintechniques.h builtintechniques.cpp
    techniqueregistry.h techniqueregistry.cpp
    editscript.h editscript.cpp
    posetreetechnique.h posetreetechnique.cpp
    intern/treeoperation.h intern/treeactions.cpp intern/treebake.cpp
)
set_target_properties(kinema_editing PROPERTIES AUTOMOC ON)
target_link_libraries(kinema_editing PUBLIC Kinema::Document PRIVATE Kinema::Formats)
target_compile_definitions(kinema_editing PRIVATE
    KINEMA_PLUGIN_BUILD_DIR="${KINEMA_PLUGIN_BUILD_DIR}"
    KINEMA_PLUGIN_INSTALL_DIR="${KINEMA_PLUGIN_INSTALL_DIR}")
