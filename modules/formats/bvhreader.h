#pragma once

#include "formaterror.h"

#include <motion/motion.h>

#include <functional>
#include <string>
#include <string_view>

namespace kinema {

// Our own BVH reader: Assimp keeps translations only for 6-channel joints,
// reads one ROOT only and reserves memory from the Frames: header, and it is
// several times slower than a direct scan (see DESIGN.md). Throws FormatError.
class BvhReader {
public:
    struct Options {
        // Several ROOT hierarchies: refused unless this is set, in which case
        // the first one is read and the rest is skipped.
        bool firstRootOnly = false;
        // Called with a fraction in [0, 1] while frames are parsed; return false to cancel.
        std::function<bool(double)> progress;
    };

    static Motion readFile(const std::string& path, const Options& options = {});
    // `name` is used in error messages in place of a path.
    static Motion readText(std::string_view text, const std::string& name, const Options& options = {});
};

}  // namespace kinema
