#pragma once

#include <motion/jointmask.h>
#include <motion/pose.h>
#include <motion/skeleton.h>

#include <Eigen/Core>

namespace kinema {

// Poses of one skeleton as vectors that an RbfInterpolator blends linearly,
// the pose trees seed's parameterisation: per joint in the mask a unit
// quaternion sign-aligned with the reference pose's (q and -q are one
// rotation; aligning keeps the blend on the short way), plus the translation
// channels of the translated joints in the mask. Decoding renormalises the
// blended quaternions, so the blend is exact at the targets and continuous
// between them.
//
// A mask restricts the encoding to some joints (a refinement node on a limb);
// decode() then writes only those joints and leaves the others untouched.
class PoseEncoding {
public:
    PoseEncoding() = default;
    // An empty mask means every joint.
    PoseEncoding(const Skeleton& skeleton, const Pose& reference, JointMask mask = {});

    int size() const { return m_size; }
    const JointMask& mask() const { return m_mask; }
    const Pose& reference() const { return m_reference; }

    void encode(const Pose& pose, Eigen::Ref<Eigen::VectorXd> out) const;
    Eigen::VectorXd encode(const Pose& pose) const;
    // Writes the mask's joints of `pose` (which must have the skeleton's
    // layout; a pose of another size is resized to it from the reference).
    void decode(const Eigen::Ref<const Eigen::VectorXd>& vector, Pose& pose) const;
    Pose decode(const Eigen::Ref<const Eigen::VectorXd>& vector) const;

private:
    Pose m_reference;
    JointMask m_mask;
    std::vector<int> m_joints;            // rotation joints encoded, in order
    std::vector<int> m_translationSlots;  // translation slots encoded, in order
    int m_size = 0;
};

}  // namespace kinema
