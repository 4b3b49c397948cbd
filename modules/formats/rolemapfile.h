#pragma once

#include "formaterror.h"

#include <formats/formatsexport.h>
#include <motion/jointroles.h>
#include <motion/skeleton.h>

#include <map>
#include <string>
#include <string_view>

namespace kinema {

// A JSON role map, {"pelvis": "Hips", "left-hand": "LeftWrist", ...}: role
// names as jointRoleFromName reads them, joint names as the skeleton has them.
// It overrides the roles detected from names and structure for rigs whose
// naming defeats detection. Throws FormatError naming the file and the line.
class KINEMA_FORMATS_EXPORT RoleMapFile {
public:
    using RoleMap = std::map<JointRole, std::string>;

    static RoleMap read(const std::string& path);
    // `name` is used in error messages in place of a path.
    static RoleMap parse(std::string_view json, const std::string& name);

    // Checks every joint name first and changes nothing when one is missing.
    static void apply(Skeleton& skeleton, const RoleMap& roles, const std::string& name);
    static void applyFile(Skeleton& skeleton, const std::string& path) { apply(skeleton, read(path), path); }
};

} // namespace kinema
