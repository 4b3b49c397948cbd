#include "poseencoding.h"

#include <cmath>

namespace kinema {

namespace {

// Blends of sign-aligned unit quaternions stay far from zero; a vector this
// short comes from a caller's zeros (or an extrapolation far outside the
// targets) and carries no direction to normalise.
constexpr double kMinimumQuaternionNorm = 1e-12;

}  // namespace

PoseEncoding::PoseEncoding(const Skeleton& skeleton, const Pose& reference, JointMask mask)
    : m_reference(reference), m_mask(std::move(mask))
{
    const int joints = skeleton.jointCount();
    if (m_mask.empty())
        m_mask = JointMask::all(joints);
    // The reference fills whatever the caller left out, so encode and decode
    // never index past it.
    m_reference.rotations.resize(joints, Eigen::Quaterniond::Identity());
    m_reference.translations.resize(skeleton.translatedJointCount(), Eigen::Vector3d::Zero());
    for (auto& q : m_reference.rotations) {
        const double norm = q.norm();
        q = (std::isfinite(norm) && norm > kMinimumQuaternionNorm) ? Eigen::Quaterniond(q.coeffs() / norm)
                                                                   : Eigen::Quaterniond::Identity();
    }
    for (int j = 0; j < joints; ++j) {
        if (!m_mask.contains(j))
            continue;
        m_joints.push_back(j);
        const int slot = skeleton.joint(j).translationSlot;
        if (slot >= 0 && slot < static_cast<int>(m_reference.translations.size()))
            m_translationSlots.push_back(slot);
    }
    m_size = 4 * static_cast<int>(m_joints.size()) + 3 * static_cast<int>(m_translationSlots.size());
}

void PoseEncoding::encode(const Pose& pose, Eigen::Ref<Eigen::VectorXd> out) const
{
    if (out.size() != m_size)
        return;
    int k = 0;
    for (int j : m_joints) {
        const Eigen::Quaterniond& ref = m_reference.rotations[j];
        Eigen::Vector4d q = j < static_cast<int>(pose.rotations.size()) ? pose.rotations[j].coeffs() : ref.coeffs();
        if (q.dot(ref.coeffs()) < 0.0)
            q = -q;
        out.segment<4>(k) = q;
        k += 4;
    }
    for (int slot : m_translationSlots) {
        out.segment<3>(k) = slot < static_cast<int>(pose.translations.size()) ? pose.translations[slot]
                                                                              : m_reference.translations[slot];
        k += 3;
    }
}

Eigen::VectorXd PoseEncoding::encode(const Pose& pose) const
{
    Eigen::VectorXd out(m_size);
    encode(pose, out);
    return out;
}

void PoseEncoding::decode(const Eigen::Ref<const Eigen::VectorXd>& vector, Pose& pose) const
{
    if (pose.rotations.size() != m_reference.rotations.size())
        pose.rotations = m_reference.rotations;
    if (pose.translations.size() != m_reference.translations.size())
        pose.translations = m_reference.translations;
    if (vector.size() != m_size)
        return;
    int k = 0;
    for (int j : m_joints) {
        const Eigen::Vector4d q = vector.segment<4>(k);
        const double norm = q.norm();
        // No direction to normalise (or non-finite input): the reference
        // rotation rather than a NaN quaternion.
        pose.rotations[j] = (std::isfinite(norm) && norm > kMinimumQuaternionNorm) ? Eigen::Quaterniond(q / norm)
                                                                                   : m_reference.rotations[j];
        k += 4;
    }
    for (int slot : m_translationSlots) {
        const Eigen::Vector3d t = vector.segment<3>(k);
        pose.translations[slot] = t.allFinite() ? t : m_reference.translations[slot];
        k += 3;
    }
}

Pose PoseEncoding::decode(const Eigen::Ref<const Eigen::VectorXd>& vector) const
{
    Pose pose = m_reference;
    decode(vector, pose);
    return pose;
}

}  // namespace kinema
