#pragma once

#include <motion/jointmask.h>
#include <motion/pose.h>
#include <motion/skeleton.h>
#include <synthesis/synthesisexport.h>

#include <Eigen/Core>

#include <span>
#include <vector>

namespace kinema {

// Poses of one skeleton as vectors that an RbfInterpolator blends linearly,
// the pose trees paper's parameterisation: per joint in the mask a unit
// quaternion sign-aligned with the reference pose's (q and -q are one
// rotation; aligning keeps the blend on the short way as long as the poses
// lie within 180 degrees of the reference, encodeTargets beyond), plus the
// translation channels of the translated joints in the mask. Decoding renormalises the
// blended quaternions, so the blend is exact at the targets and continuous
// between them.
//
// A mask restricts the encoding to some joints (a refinement node on a limb);
// decode() then writes only those joints and leaves the others untouched.
class KINEMA_SYNTHESIS_EXPORT PoseEncoding {
public:
    PoseEncoding() = default;
    // An empty mask means every joint.
    PoseEncoding(const Skeleton& skeleton, const Pose& reference, JointMask mask = {});

    int size() const { return m_size; }
    const JointMask& mask() const { return m_mask; }
    const Pose& reference() const { return m_reference; }

    void encode(const Pose& pose, Eigen::Ref<Eigen::VectorXd> out) const;
    Eigen::VectorXd encode(const Pose& pose) const;
    // Each quaternion sign-aligned with its peer in `alignWith` (a vector of
    // this encoding) instead of the reference's; any sign decodes the same.
    void encode(const Pose& pose, Eigen::Ref<Eigen::VectorXd> out,
                const Eigen::Ref<const Eigen::VectorXd>& alignWith) const;

    // A set of targets (one row each, `positions` dims x n) with signs that
    // agree between neighbours. Aligning each pose with the one reference
    // breaks where a joint turns past 180 degrees from it (a root turning
    // round): two targets a few degrees apart land on opposite sides and
    // their blend goes the long way, through every heading between. Here
    // target 0 takes the reference's side and every other target its
    // neighbour's along the minimum spanning tree of the positions (the
    // shortest links), so the targets a blend mixes agree; a joint that
    // turns full circle through a ring of targets breaks only across the
    // ring's longest link. Each row still decodes to its pose.
    Eigen::MatrixXd encodeTargets(std::span<const Pose> poses, const Eigen::MatrixXd& positions) const;
    // The tree of that alignment: per target, the target it aligns with
    // (-1: the reference), and an order in which each comes after it.
    // Links are ordered by squared length, ties by the lower then the
    // higher target index, so the tree is unique: where lengths alone
    // decide it is the tree Prim's algorithm grows from target 0. Built by
    // Borůvka's algorithm on a k-d tree, O(n log n) in practice (10^5
    // targets in well under a second); the same on any number of threads.
    // A non-finite position links to nothing and aligns with the reference.
    static std::vector<int> alignmentParents(const Eigen::MatrixXd& positions, std::vector<int>* order = nullptr);
    // Writes the mask's joints of `pose` (which must have the skeleton's
    // layout; a pose of another size is resized to it from the reference).
    void decode(const Eigen::Ref<const Eigen::VectorXd>& vector, Pose& pose) const;
    Pose decode(const Eigen::Ref<const Eigen::VectorXd>& vector) const;

private:
    void encodeAligned(const Pose& pose, Eigen::Ref<Eigen::VectorXd> out, const Eigen::VectorXd* alignWith) const;

    Pose m_reference;
    JointMask m_mask;
    std::vector<int> m_joints;            // rotation joints encoded, in order
    std::vector<int> m_translationSlots;  // translation slots encoded, in order
    int m_size = 0;
};

}  // namespace kinema
