#pragma once

#include <analysis/analysisexport.h>
#include <motion/forwardkinematics.h>
#include <motion/motion.h>
#include <motion/pose.h>

#include <Eigen/Geometry>

#include <span>
#include <vector>

namespace kinema {

// How positions are expressed before they are compared.
struct PoseSpace {
    // Remove the pelvis' horizontal position and the body heading (a rotation
    // about the up axis), so the same pose struck anywhere on the floor, facing
    // anywhere, compares equal. The vertical coordinate stays, measured from the
    // floor, so a crouch still differs from a stand. Needs a Ground.
    bool rootAligned = false;
    // Divide positions by Skeleton::height(): clips in centimetres and in CMU
    // units compare, and eq. 1 becomes a fraction of height squared.
    bool scaleFree = false;
};

// The pose distances of Spatial keyframes with mocap (§III.A):
//   eq. 1  E_p(A, B) = sum_j w_j ||P(A_j) - P(B_j)||^2
//   eq. 2  E_r(A, B) = w_0 ||P(A_0) - P(B_0)||^2 + sum_j w_j (1 - <Q(A_j), Q(B_j)>^2)
// Eq. 1 runs over every joint and end site (Skeleton::pointCount() weights);
// eq. 2 over the joints' local rotations (jointCount() weights) plus the root
// position term with its own weight w_0. Both are symmetric, zero on identical
// poses and positive otherwise; eq. 2 is blind to q vs -q.
//
// Default weights follow the paper's experiment: the level in the hierarchy,
// the root being 1 (a joint at depth d weighs d + 1, an end site one more than
// its joint), so hands, feet and the head tip count more than the spine; that
// is the "extremities matter more" rule without naming joints, so it works on
// any rig. The root position weight of eq. 2 defaults to 1 / height^2, which
// makes that term scale-free like the rotation terms. Weights are not
// normalised: eq. 1 is the literal sum.
class KINEMA_ANALYSIS_EXPORT PoseDistance {
public:
    explicit PoseDistance(const Skeleton& skeleton);

    // Depth + 1 per joint, then parent depth + 2 per end site.
    static std::vector<double> hierarchyWeights(const Skeleton& skeleton);
    static std::vector<double> uniformWeights(const Skeleton& skeleton);

    const std::vector<double>& pointWeights() const { return m_pointWeights; }
    // Size pointCount(); a wrong size or a negative or non-finite entry is
    // replaced by the default for that entry.
    void setPointWeights(std::vector<double> weights);
    const std::vector<double>& jointWeights() const { return m_jointWeights; }
    void setJointWeights(std::vector<double> weights);  // size jointCount()
    double rootPositionWeight() const { return m_rootPositionWeight; }
    void setRootPositionWeight(double w0);

    // Eq. 1 on two sets of pointCount() positions, in the units given.
    double positional(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b) const;
    // Eq. 2 on two poses of this skeleton's layout. P(A_0) is the first translated
    // joint's channel translation (the root's, on every rig we read), in skeleton units.
    double rotational(const Pose& a, const Pose& b) const;

    // Frames of two clips with the same joint layout (or one clip twice). The
    // grounds (estimateGround of each clip) are read only when rootAligned is
    // set. With scaleFree, eq. 2's root term compares positions divided by each
    // clip's height and weighs them w_0 * height^2, so the default stays 1.
    double positional(const Motion& a, int frameA, const Ground& groundA, const Motion& b, int frameB,
                      const Ground& groundB, PoseSpace space = {}) const;
    double rotational(const Motion& a, int frameA, const Ground& groundA, const Motion& b, int frameB,
                      const Ground& groundB, PoseSpace space = {}) const;
    // World space shorthand.
    double positional(const Motion& a, int frameA, const Motion& b, int frameB) const;
    double rotational(const Motion& a, int frameA, const Motion& b, int frameB) const;

    // World positions of a frame (joints then end sites) expressed in `space`.
    static std::vector<Eigen::Vector3d> positionsIn(const Motion& motion, int frame, const Ground& ground,
                                                    PoseSpace space);
    // In place, for positions already computed; `rootRotation` is joint 0's rotation.
    static void transformPositions(const Skeleton& skeleton, std::span<Eigen::Vector3d> positions,
                                   const Eigen::Quaterniond& rootRotation, const Ground& ground, PoseSpace space);
    // The heading rootAligned removes, as the inverse rotation about the up axis
    // that turns the body to a fixed facing. From the hip line (left hip to
    // right hip) when those roles exist, else the shoulders, else the root's X axis.
    static Eigen::Quaterniond headingInverse(const Skeleton& skeleton, std::span<const Eigen::Vector3d> positions,
                                             const Eigen::Quaterniond& rootRotation, const Ground& ground);

private:
    std::vector<double> m_pointWeights;
    std::vector<double> m_jointWeights;
    std::vector<double> m_defaultPointWeights;
    std::vector<double> m_defaultJointWeights;
    double m_rootPositionWeight = 1.0;
    double m_defaultRootPositionWeight = 1.0;
};

}  // namespace kinema
