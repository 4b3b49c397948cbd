#pragma once

// Shared by the embedding, keyframe, edit and suggestion tests.

#include <posetree/spatialposetree.h>

#include <algorithm>
#include <memory>
#include <string>

namespace kinema::test {

// A tree of the clip's skeleton holding the clip as clip 0.
inline SpatialPoseTree treeWithClip(const Motion& motion, const std::string& path = "clip.bvh")
{
    SpatialPoseTree tree(motion.skeleton());
    tree.setFrameTime(motion.frameTime());
    tree.addClip(PoseTreeClip{path, std::make_shared<const Motion>(motion)});
    return tree;
}

inline double rotationDifference(const Pose& a, const Pose& b)
{
    double worst = 0.0;
    for (size_t j = 0; j < std::min(a.rotations.size(), b.rotations.size()); ++j)
        worst = std::max(worst, a.rotations[j].normalized().angularDistance(b.rotations[j].normalized()));
    return worst;
}

inline double translationDifference(const Pose& a, const Pose& b)
{
    double worst = 0.0;
    for (size_t j = 0; j < std::min(a.translations.size(), b.translations.size()); ++j)
        worst = std::max(worst, (a.translations[j] - b.translations[j]).cwiseAbs().maxCoeff());
    return worst;
}

// Worst rotation (radians) and translation (fraction of the height)
// difference of `played` against frames first.. of `original`.
struct PlaybackError {
    double rotation = 0.0;
    double translation = 0.0;
    int frames = 0;
};
inline PlaybackError playbackError(const Motion& original, int first, const Motion& played)
{
    PlaybackError e;
    const double height = std::max(original.skeleton().height(), 1e-12);
    e.frames = played.frameCount();
    for (int f = 0; f < played.frameCount() && first + f < original.frameCount(); ++f) {
        const Pose a = original.pose(first + f), b = played.pose(f);
        e.rotation = std::max(e.rotation, rotationDifference(a, b));
        e.translation = std::max(e.translation, translationDifference(a, b) / height);
    }
    return e;
}

}  // namespace kinema::test
