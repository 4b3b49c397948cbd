#include "motion.h"

#include <algorithm>

namespace kinema {

Motion::Motion(Skeleton skeleton, int frameCount, double frameTime)
    : m_skeleton(std::move(skeleton)), m_frameTime(frameTime)
{
    resize(frameCount);
}

void Motion::resize(int frameCount)
{
    frameCount = std::max(0, frameCount);
    const int joints = m_skeleton.jointCount();
    const int translated = m_skeleton.translatedJointCount();
    const Pose fill = m_frameCount > 0 ? pose(m_frameCount - 1) : restPose();
    const int old = m_frameCount;
    m_rotations.resize(static_cast<size_t>(frameCount) * joints);
    m_translations.resize(static_cast<size_t>(frameCount) * translated);
    m_frameCount = frameCount;
    for (int f = old; f < frameCount; ++f)
        setPose(f, fill);
}

std::span<Eigen::Quaterniond> Motion::frameRotations(int frame)
{
    return {m_rotations.data() + index(frame, 0), static_cast<size_t>(jointCount())};
}

std::span<const Eigen::Quaterniond> Motion::frameRotations(int frame) const
{
    return {m_rotations.data() + index(frame, 0), static_cast<size_t>(jointCount())};
}

std::span<Eigen::Vector3d> Motion::frameTranslations(int frame)
{
    const size_t n = m_skeleton.translatedJointCount();
    return {m_translations.data() + frame * n, n};
}

std::span<const Eigen::Vector3d> Motion::frameTranslations(int frame) const
{
    const size_t n = m_skeleton.translatedJointCount();
    return {m_translations.data() + frame * n, n};
}

Eigen::Vector3d Motion::localTranslation(int frame, int joint) const
{
    const Joint& j = m_skeleton.joint(joint);
    if (j.translationSlot < 0)
        return j.offset;
    return m_translations[static_cast<size_t>(frame) * m_skeleton.translatedJointCount() + j.translationSlot];
}

void Motion::setLocalTranslation(int frame, int joint, const Eigen::Vector3d& t)
{
    const Joint& j = m_skeleton.joint(joint);
    if (j.translationSlot >= 0)
        m_translations[static_cast<size_t>(frame) * m_skeleton.translatedJointCount() + j.translationSlot] = t;
}

Pose Motion::pose(int frame) const
{
    if (frame < 0 || frame >= m_frameCount)
        return restPose();
    const auto r = frameRotations(frame);
    const auto t = frameTranslations(frame);
    return Pose{{r.begin(), r.end()}, {t.begin(), t.end()}};
}

void Motion::setPose(int frame, const Pose& pose)
{
    // A pose of another skeleton fills what fits rather than writing past the frame.
    if (frame < 0 || frame >= m_frameCount)
        return;
    const auto r = frameRotations(frame);
    const auto t = frameTranslations(frame);
    std::copy_n(pose.rotations.begin(), std::min(pose.rotations.size(), r.size()), r.begin());
    std::copy_n(pose.translations.begin(), std::min(pose.translations.size(), t.size()), t.begin());
}

Pose Motion::restPose() const
{
    Pose rest;
    rest.rotations.assign(jointCount(), Eigen::Quaterniond::Identity());
    rest.translations.resize(m_skeleton.translatedJointCount());
    for (const Joint& j : m_skeleton.joints())
        if (j.translationSlot >= 0)
            rest.translations[j.translationSlot] = j.offset;
    return rest;
}

Motion Motion::slice(int first, int count) const
{
    first = std::clamp(first, 0, m_frameCount);
    count = std::clamp(count, 0, m_frameCount - first);
    Motion out(m_skeleton, 0, m_frameTime);
    out.m_frameCount = count;
    const size_t joints = jointCount();
    const size_t translated = m_skeleton.translatedJointCount();
    out.m_rotations.assign(m_rotations.begin() + first * joints, m_rotations.begin() + (first + count) * joints);
    out.m_translations.assign(m_translations.begin() + first * translated,
                              m_translations.begin() + (first + count) * translated);
    return out;
}

}  // namespace kinema
