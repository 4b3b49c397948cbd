#pragma once

#include "jointmask.h"
#include "jointroles.h"
#include "rotation.h"

#include <motion/motionexport.h>

#include <Eigen/Core>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kinema {

enum class Channel : unsigned char { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

KINEMA_MOTION_EXPORT std::string_view channelName(Channel channel);
KINEMA_MOTION_EXPORT std::optional<Channel> channelFromName(std::string_view name);
inline bool isPositionChannel(Channel c) { return c <= Channel::Zposition; }
inline int channelAxis(Channel c) { return static_cast<int>(c) % 3; }

struct Joint {
    std::string name;
    int parent = -1;  // index into Skeleton::joints(); parents always come before children
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::vector<Channel> channels;  // in file order; the writer reproduces it
    RotationOrder rotationOrder = RotationOrder::ZYX;
    int translationSlot = -1;  // index into a frame's translations, -1 without position channels
};

struct EndSite {
    int parent = -1;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

class KINEMA_MOTION_EXPORT Skeleton {
public:
    // Appends a joint; its parent must already exist (or be -1 for a root;
    // any other parent makes it a root). Derives rotationOrder from the
    // rotation channels and assigns translationSlot.
    int addJoint(Joint joint);
    // Ignored unless its parent is an existing joint.
    void addEndSite(EndSite site);

    const std::vector<Joint>& joints() const { return m_joints; }
    const std::vector<EndSite>& endSites() const { return m_endSites; }
    const Joint& joint(int index) const { return m_joints[index]; }
    int jointCount() const { return static_cast<int>(m_joints.size()); }
    int endSiteCount() const { return static_cast<int>(m_endSites.size()); }
    // Joints plus end sites: the points forward kinematics produces per frame.
    int pointCount() const { return jointCount() + endSiteCount(); }
    int translatedJointCount() const { return m_translatedJoints; }
    int channelCount() const;
    int findJoint(std::string_view name) const;  // -1 when absent
    std::vector<int> children(int joint) const;
    int depth(int joint) const;  // 0 for a root, -1 for an index out of range

    // Roles: detected from names, then by structure where names fail.
    // assignRoles() runs detection; overrideRoles() applies a user map
    // (role -> joint name) on top, returning the names it could not find.
    void assignRoles();
    std::vector<std::string> overrideRoles(const std::map<JointRole, std::string>& roleToJoint);
    int roleJoint(JointRole role) const { return m_roles[static_cast<int>(role)]; }
    void setRoleJoint(JointRole role, int joint) { m_roles[static_cast<int>(role)] = joint; }
    bool hasRole(JointRole role) const { return roleJoint(role) >= 0; }

    // Joint masks of the body parts, built from the roles (empty when the roles are missing).
    JointMask bodyPartMask(BodyPart part) const;

    // Largest extent (bounding box edge) of the rest pose: identity rotations,
    // every joint at its offset. Scale reference for errors and features.
    double height() const;
    // Rest pose positions of joints then end sites.
    std::vector<Eigen::Vector3d> restPositions() const;

private:
    std::vector<Joint> m_joints;
    std::vector<EndSite> m_endSites;
    std::array<int, kJointRoleCount> m_roles = [] {
        std::array<int, kJointRoleCount> roles{};
        roles.fill(-1);
        return roles;
    }();
    int m_translatedJoints = 0;
};

}  // namespace kinema
