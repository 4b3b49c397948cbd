#pragma once

#include <posetree/spatialposetree.h>

#include "posetestsupport.h"

namespace kinema::test {

// A target holding frame `frame` of clip 0 of the tree.
inline PoseTarget clipTarget(const Motion& clip, int frame, const Eigen::Vector3d& at)
{
    PoseTarget t;
    t.at = at;
    t.pose = clip.pose(frame);
    t.sourceClip = 0;
    t.sourceFrame = frame;
    return t;
}

}  // namespace kinema::test
