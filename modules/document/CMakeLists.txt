kinema_module(kinema_document Kinema::Document
    clip.h clip.cpp
    motiondelta.h motiondelta.cpp
    selectionmodel.h selectionmodel.cpp
    documentchange.h
    document.h document.cpp
    mergeids.h
    documentcommand.h documentcommand.cpp
    documenttree.h documenttree.cpp
    treecommands.h treecommands.cpp
    projectfile.h projectfile.cpp
    autosave.h autosave.cpp
    intern/cborfields.h
)
set_target_properties(kinema_document PROPERTIES AUTOMOC ON)
target_link_libraries(kinema_document PUBLIC Kinema::Analysis Kinema::PoseTree Qt6::Core Qt6::Gui PRIVATE Kinema::Bvh)
