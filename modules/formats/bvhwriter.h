#pragma once

#include "formaterror.h"

#include <formats/bvhexport.h>
#include <motion/motion.h>

#include <string>

namespace kinema {

// Writes each joint with the channel layout and rotation order it was read
// with; Euler angles are unwrapped against the previous frame so curves stay
// continuous. Throws FormatError (Kind::Io) when the file cannot be written.
class KINEMA_BVH_EXPORT BvhWriter {
public:
    struct Options {
        int decimals = 6;
    };
    static std::string toText(const Motion& motion, const Options& options);
    static std::string toText(const Motion& motion) { return toText(motion, Options{}); }
    static void writeFile(const Motion& motion, const std::string& path, const Options& options);
    static void writeFile(const Motion& motion, const std::string& path) { writeFile(motion, path, Options{}); }
};

}  // namespace kinema
