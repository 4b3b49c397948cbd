#pragma once

#include "formaterror.h"

#include <formats/bvhexport.h>
#include <motion/motion.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace kinema {

// Our own BVH reader, because Assimp 5.2.5 does not do the job (docs/architecture.md, formats):
// it reads only the first ROOT, keeps translations only for joints with exactly
// 6 channels (position channels elsewhere are lost), parses Frames: as a float
// and reserves memory from it before looking at the data, has no BVH export to
// round-trip with, and is several times slower than a direct scan (0.84-1.19 s
// on the 37 MB benchmark clip, where this reader has a 0.15 s budget).
//
// What is read: every rotation order and mixed orders per joint, position
// channels on any joint (the channel values replace the offset's components as
// the joint's local position; components without a channel keep the offset),
// End Sites, CRLF or LF, tabs, trailing blanks, numbers like ".0083333" or
// "1e-05". Storage is sized by the frame lines present, never by Frames:.
//
// Frame counts. A frame is a complete frame line: one value per channel. A
// partial last line (fewer values than channels, as a file cut short mid-line
// has) is not a frame. Frames: counting fewer frames than the file holds is a
// miscounting exporter (Assimp's own Boxing_Toes.bvh says 3069 and holds
// 3070): every complete frame is read, with a warning. Fewer complete frames
// than Frames: says is a truncated file: refused (the FormatError carries the
// Truncation counts) unless Options::allowTruncated, which reads the complete
// frames, with a warning.
//
// What is refused, with a FormatError naming the file, the 1-based line and
// the problem: anything malformed (braces, CHANNELS counts, channel names,
// number tokens, values per frame line, text after the frames), NaN and
// infinities, numbers beyond 1e12, a truncated file (see above), a
// non-positive Frame Time, nesting deeper than kMaxDepth, several ROOT
// hierarchies (unless Options::firstRootOnly), and duplicate joint names (names
// identify joints in role maps, pose transfer and edit scripts, so a file with
// two "LeftHand" joints would make those ambiguous). Zero frames is valid.
class KINEMA_BVH_EXPORT BvhReader {
public:
    static constexpr int kMaxDepth = 1024;

    struct Options {
        // Several ROOT hierarchies: refused unless this is set, in which case
        // the first one is read and the rest is skipped.
        bool firstRootOnly = false;
        // Called with a fraction in [0, 1] while frames are parsed, on the
        // calling thread; return false to cancel (FormatError::Kind::Cancelled).
        std::function<bool(double)> progress;
        // Threads for the frame lines: 0 picks by file size and cores (large
        // files only), 1 parses on the calling thread alone.
        int maxThreads = 0;
        // A file that ends before its declared frames: read its complete
        // frames (with a warning) instead of refusing it.
        bool allowTruncated = false;
        // Where warnings go when set: what was accepted although the file
        // disagrees with itself (see above).
        std::vector<FormatWarning>* warnings = nullptr;
    };

    // Overloads rather than `= {}` defaults: a nested struct with member
    // initializers cannot be a default argument inside its own class.
    static Motion readFile(const std::string& path, const Options& options);
    static Motion readFile(const std::string& path) { return readFile(path, Options{}); }
    // `name` is used in error messages in place of a path.
    static Motion readText(std::string_view text, const std::string& name, const Options& options);
    static Motion readText(std::string_view text, const std::string& name) { return readText(text, name, Options{}); }
};

}  // namespace kinema
