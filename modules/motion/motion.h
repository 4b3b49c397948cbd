#pragma once

#include "pose.h"
#include "skeleton.h"

#include <motion/motionexport.h>

#include <Eigen/Geometry>

#include <span>
#include <vector>

namespace kinema {

// A clip: a skeleton and its frames in contiguous storage, frame-major. Joints
// without position channels are placed at their offset; joints with them (the
// root, usually) take the channel values as their local position, which replaces
// the offset as BVH readers such as Blender's and Assimp's do.
class KINEMA_MOTION_EXPORT Motion {
public:
    Motion() = default;
    Motion(Skeleton skeleton, int frameCount, double frameTime);

    const Skeleton& skeleton() const { return m_skeleton; }
    Skeleton& skeleton() { return m_skeleton; }  // roles only; the joint layout is fixed
    int frameCount() const { return m_frameCount; }
    double frameTime() const { return m_frameTime; }
    void setFrameTime(double seconds) { m_frameTime = seconds; }
    int jointCount() const { return m_skeleton.jointCount(); }
    double duration() const { return m_frameCount * m_frameTime; }

    // Frames keep their contents; new frames repeat the last one (or rest if none).
    void resize(int frameCount);

    Eigen::Quaterniond& rotation(int frame, int joint) { return m_rotations[index(frame, joint)]; }
    const Eigen::Quaterniond& rotation(int frame, int joint) const { return m_rotations[index(frame, joint)]; }
    std::span<Eigen::Quaterniond> frameRotations(int frame);
    std::span<const Eigen::Quaterniond> frameRotations(int frame) const;
    std::span<Eigen::Vector3d> frameTranslations(int frame);
    std::span<const Eigen::Vector3d> frameTranslations(int frame) const;

    // Local position of a joint relative to its parent at a frame.
    Eigen::Vector3d localTranslation(int frame, int joint) const;
    // Sets the channel translation of a translated joint; ignored for others.
    void setLocalTranslation(int frame, int joint, const Eigen::Vector3d& t);
    Eigen::Vector3d rootTranslation(int frame) const { return localTranslation(frame, 0); }

    // Out-of-range frames give the rest pose, and setting them does nothing;
    // setPose copies only as many entries as both sides have.
    Pose pose(int frame) const;
    void setPose(int frame, const Pose& pose);
    Pose restPose() const;

    // Raw storage for bulk work (readers, FK, analysis). Rotations are
    // frameCount x jointCount, translations frameCount x translatedJointCount.
    std::vector<Eigen::Quaterniond>& rotations() { return m_rotations; }
    const std::vector<Eigen::Quaterniond>& rotations() const { return m_rotations; }
    std::vector<Eigen::Vector3d>& translations() { return m_translations; }
    const std::vector<Eigen::Vector3d>& translations() const { return m_translations; }

    // A copy of frames [first, first + count).
    Motion slice(int first, int count) const;

private:
    size_t index(int frame, int joint) const
    {
        return static_cast<size_t>(frame) * m_skeleton.jointCount() + joint;
    }

    Skeleton m_skeleton;
    int m_frameCount = 0;
    double m_frameTime = 1.0 / 30.0;
    std::vector<Eigen::Quaterniond> m_rotations;
    std::vector<Eigen::Vector3d> m_translations;
};

}  // namespace kinema
