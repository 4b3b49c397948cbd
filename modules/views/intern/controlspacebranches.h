#pragma once

// What ControlSpaceView keeps for motions on the tree (Spatial pose trees,
// §4.1-§4.2): the path that plays, its chooser and the selected frames.

#include "../controlspaceview.h"

#include <QString>

#include <optional>

class QComboBox;
class QMenu;

namespace kinema {

struct ControlSpaceView::MotionTools {
    QString played;  // empty: the main path
    std::optional<FrameRange> range;
    QComboBox* chooser = nullptr;
    QAction* chooserAction = nullptr;  // the chooser's place in the tool bar
    QMenu* menu = nullptr;             // the motion actions, behind one tool bar button
    bool filling = false;              // the chooser is being refilled: its signals are not the user's
    // A played path from the view state, for the node it was saved with
    // (shown now or later, as the cameras are).
    std::optional<QString> restoredPath;
    PoseTreeId restoredTree = kNoPoseTree;
    PoseTreeNodeId restoredNode = kNoPoseTreeNode;
};

}  // namespace kinema
