#pragma once

#include <posetree/spatialposetree.h>

namespace kinema::test {

// Bit-for-bit equality of two poses (every quaternion coefficient and
// translation), for the places the pose tree promises exactness.
inline bool samePose(const Pose& a, const Pose& b)
{
    if (a.rotations.size() != b.rotations.size() || a.translations.size() != b.translations.size())
        return false;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        if (a.rotations[j].coeffs() != b.rotations[j].coeffs())
            return false;
    return a.translations == b.translations;
}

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
