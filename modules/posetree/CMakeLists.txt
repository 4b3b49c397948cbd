kinema_module(kinema_posetree Kinema::PoseTree
    cursortrack.cpp
    cursortrack.h
    hierarchysplit.cpp
    hierarchysplit.h
    motionembedding.cpp
    motionembedding.h
    posetreefile.cpp
    posetreefile.h
    spatialposetree.cpp
    spatialposetree.h
    intern/edit.cpp
    intern/embedsupport.cpp
    intern/embedsupport.h
    intern/keyframe.cpp
    intern/treechecks.cpp
    intern/treechecks.h
    intern/treeevaluation.cpp
    intern/treefile.h
    intern/treefilecommit.cpp
    intern/treefilecommit.h
    intern/treefileinput.cpp
    intern/treefileinput.h
    intern/treefilereader.cpp
    intern/treefilescope.cpp
    intern/treefilescope.h
    intern/treefilewriter.cpp
    intern/treejson.cpp
    intern/treejson.h
    intern/treesolved.h
    intern/treetiming.cpp
    intern/treetiming.h
    intern/treestructure.cpp
    relocation.cpp
    relocation.h
)
# QtCore for the tree files (JSON) only; the model itself is plain C++.
target_link_libraries(kinema_posetree PUBLIC Kinema::Synthesis Kinema::Analysis Kinema::Motion PRIVATE Qt6::Core Kinema::Bvh Kinema::Formats)
