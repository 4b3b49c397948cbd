#pragma once

#include <motion/motionexport.h>

// The anatomical roles and body parts a skeleton's joints are sorted into,
// and their names in files and on the command line. Detection lives on
// Skeleton (assignRoles, overrideRoles, bodyPartMask), defined with these in
// jointroles.cpp.

#include <optional>
#include <string_view>

namespace kinema {

// Anatomical roles the analysis needs. "Shoulder" is the ball joint where the
// upper arm starts (CMU "LeftArm"), not the clavicle; "Hand" is the wrist;
// "Foot" is the ankle; "Spine" is the chest-level spine joint.
enum class JointRole : unsigned char {
    Pelvis,
    Spine,
    Neck,
    Head,
    LeftShoulder,
    RightShoulder,
    LeftElbow,
    RightElbow,
    LeftHand,
    RightHand,
    LeftHip,
    RightHip,
    LeftKnee,
    RightKnee,
    LeftFoot,
    RightFoot,
    LeftToe,
    RightToe,
};
inline constexpr int kJointRoleCount = 18;
KINEMA_MOTION_EXPORT std::string_view jointRoleName(JointRole role);  // "pelvis", "left-shoulder", ...
KINEMA_MOTION_EXPORT std::optional<JointRole> jointRoleFromName(std::string_view name);

enum class BodyPart : unsigned char { Head, Torso, LeftArm, RightArm, LeftLeg, RightLeg, UpperBody, LowerBody };
inline constexpr int kBodyPartCount = 8;
KINEMA_MOTION_EXPORT std::string_view bodyPartName(BodyPart part);  // "head", "left-arm", "upper-body", ...
KINEMA_MOTION_EXPORT std::optional<BodyPart> bodyPartFromName(std::string_view name);

}  // namespace kinema
