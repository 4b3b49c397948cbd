#pragma once

// What ControlSpaceView keeps while a mouse button is down.

#include "../controlspaceview.h"
#include "controlspacecamera.h"

namespace kinema {

struct ControlSpaceView::Drag {
    enum class Kind { RightPress, Orbit, Pan, Marker, Cursor, Range };
    Kind kind = Kind::Pan;
    QPointF press, last;
    bool moved = false;
    int target = -1;
    int anchorFrame = -1, lastFrame = -1;  // a range drag's first frame and the one it is at
    quint64 dragId = 0;
    bool lamp = false;
    Eigen::Vector3d grabOffset = Eigen::Vector3d::Zero();  // marker minus the point under the mouse
    Eigen::Vector3d depth = Eigen::Vector3d::Zero();       // a 3D drag's plane goes through it
};

struct ControlSpaceView::Recording {
    RecordedPath path;
    QElapsedTimer clock;
    double frameTime = 1.0 / 30.0;
    double lastMove = 0.0;  // clock seconds of the last mouse move
};

}  // namespace kinema
