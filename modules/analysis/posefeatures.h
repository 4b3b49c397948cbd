#pragma once

#include <analysis/analysisexport.h>
#include <motion/forwardkinematics.h>
#include <motion/motion.h>

#include <Eigen/Core>

#include <array>
#include <span>
#include <string_view>
#include <vector>

namespace kinema {

inline constexpr int kPoseFeatureCount = 17;
using PoseFeatureVector = std::array<double, kPoseFeatureCount>;

// The 17 scale-free distances of Timeline-based motion editing's Figure 1, per frame:
// hand-hand, foot-foot, each hand-head, each hand-shoulder, each hand-pelvis,
// each foot-pelvis, each hand to the opposite foot, and the heights above the
// floor of both hands, both feet and the pelvis. Divided by the skeleton
// height, so clips in centimetres and in CMU units compare.
//
// Order (featureName gives the names): 0 hand-hand, 1 foot-foot, 2/3 left/right
// hand-head, 4/5 left hand-left shoulder / right hand-right shoulder, 6/7
// left/right hand-pelvis, 8/9 left/right foot-pelvis, 10 left hand-right foot,
// 11 right hand-left foot, 12/13 left/right hand height, 14/15 left/right foot
// height, 16 pelvis height. Distances use the role joints (the foot is the
// ankle). A foot's height is the lowest point of the foot subtree (ankle, toes
// and their end sites), the same points the floor estimate uses, so a planted
// foot reads about 0 on every rig rather than the rig's ankle height.
class KINEMA_ANALYSIS_EXPORT PoseFeatures {
public:
    static std::string_view featureName(int index);

    // Features of every frame (frameCount x 17). Missing roles give zero columns.
    static std::vector<PoseFeatureVector> compute(const Motion& motion);
    // Same from precomputed world positions (frameCount x pointCount).
    static std::vector<PoseFeatureVector> compute(const Motion& motion, std::span<const Eigen::Vector3d> allPositions,
                                                  const Ground& ground);
    // `scale` is the length the values are divided by (normally Skeleton::height());
    // a non-positive scale leaves them in skeleton units.
    static PoseFeatureVector computeFrame(const Skeleton& skeleton, std::span<const Eigen::Vector3d> positions,
                                          const Ground& ground, double scale);
};

}  // namespace kinema
