# The OSG-in-Qt bridge and the views (docs/architecture.md: views).
kinema_module(kinema_views Kinema::Views
    workbench.h
    techniquepanel.h
    osgviewport.h osgviewport.cpp
    timelineview.h timelineview.cpp
    poseeditorview.h poseeditorview.cpp
    jointlimitseditor.h jointlimitseditor.cpp
    jointtree.h jointtree.cpp
    curveeditorview.h curveeditorview.cpp
    figuregeometry.h figuregeometry.cpp
    treelayout.h treelayout.cpp
    posetreegraphview.h posetreegraphview.cpp
    intern/posetreegraphitems.h intern/posetreegraphitems.cpp
    intern/labelbatch.h intern/labelbatch.cpp
    orbitcamera.h orbitcamera.cpp
    intern/timelinescene.h intern/timelinescene.cpp
    timelineoverview.h timelineoverview.cpp
    intern/timelineviewcamera.cpp
    poseeditorscene.h poseeditorscene.cpp
    intern/poseeditorpanel.cpp
    intern/poseeditorstate.h intern/poseeditornode.cpp
    intern/curveeditorcache.h intern/curveeditorcache.cpp
    intern/curveeditorpaint.cpp
    intern/curveeditortiming.cpp
    intern/cursortiminglane.h intern/cursortiminglane.cpp
    intern/curveeditorstyle.h
    controlspaceview.h controlspaceview.cpp
    intern/controlspaceactions.cpp
    intern/controlspacebranches.h intern/controlspacebranches.cpp
    intern/controlspacedrag.h intern/controlspaceinput.cpp
    intern/controlspacecamera.h intern/controlspacecamera.cpp
    intern/controlspacepose.h intern/controlspacepose.cpp
    intern/controlspacescene.h intern/controlspacescene.cpp
)
set_target_properties(kinema_views PROPERTIES AUTOMOC ON)
# Kinema::Formats privately: the control space reads a clip's file to tell
# whether a target can name its pose by file and frame.
target_link_libraries(kinema_views PUBLIC Kinema::Editing Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets kinema_osg
    PRIVATE Kinema::Formats)
