#pragma once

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

// The 17 scale-free distances of the timeline seed's Figure 1, per frame:
// hand-hand, foot-foot, each hand-head, each hand-shoulder, each hand-pelvis,
// each foot-pelvis, each hand to the opposite foot, and the heights above the
// floor of both hands, both feet and the pelvis. Divided by the skeleton
// height, so clips in centimetres and in CMU units compare.
class PoseFeatures {
public:
    static std::string_view featureName(int index);

    // Features of every frame (frameCount x 17). Missing roles give zero columns.
    static std::vector<PoseFeatureVector> compute(const Motion& motion);
    // Same from precomputed world positions (frameCount x pointCount).
    static std::vector<PoseFeatureVector> compute(const Motion& motion, std::span<const Eigen::Vector3d> allPositions,
                                                  const Ground& ground);
    static PoseFeatureVector computeFrame(const Skeleton& skeleton, std::span<const Eigen::Vector3d> positions,
                                          const Ground& ground, double scale);
};

}  // namespace kinema
