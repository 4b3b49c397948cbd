#pragma once

// PoseEditorView's private state that its source files share: a ring drag
// (poseeditorview.cpp) and the pose tree node shown (poseeditornode.cpp).

#include "../poseeditorview.h"

#include <motion/forwardkinematics.h>
#include <motion/motion.h>

#include <memory>

namespace kinema {

// One ring drag: where it started, so each step sends the whole offset since
// the press.
struct PoseEditorView::RingDrag {
    int axis = 0;
    QPointF centre;
    double lastAngle = 0.0;
    double total = 0.0;  // screen angle swept, radians, counter-clockwise positive
    double sign = 1.0;   // +1 when the axis points at the viewer
    quint64 dragId = 0;
};

// The node shown, and its pose as one frame of the tree's skeleton (the
// scene, fields and joint tree read a Motion; the skeleton is this copy, so
// nothing points into a tree that may be removed).
struct PoseEditorView::NodeView {
    PoseTreeId tree = kNoPoseTree;
    PoseTreeNodeId node = kNoPoseTreeNode;
    Motion motion;
    Pose pose;
    int joint = -1;  // picked in this view: the selection's joint is its clip's
    // The floor: estimated from the tree's first clip, as the Control Space
    // places its figure, so both docks stand the figure alike. A tree's clip
    // need not be a clip of the document, and estimating reads every frame,
    // so it is done once per tree and clip. A tree without clips stands Y up
    // (BVH's convention).
    Ground ground;
    PoseTreeId groundTree = kNoPoseTree;
    std::shared_ptr<const Motion> groundFrom;
    quint64 evaluations = 0;
};

}  // namespace kinema
