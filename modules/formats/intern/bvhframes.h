#pragma once

#include <motion/motion.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace kinema::intern {

// How the values of one frame line land in a joint: its channels in file
// order (0-2 position axis, 3-5 rotation axis), its rotation order, and the
// offset whose components stay where the joint has no position channel.
struct JointPlan {
    unsigned char channelCount = 0;
    unsigned char channels[6] = {};
    std::array<int, 3> axes = {2, 1, 0};  // rotationAxes(order), looked up once
    int translationSlot = -1;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

struct FramePlan {
    std::vector<JointPlan> joints;  // the kept joints, in skeleton order
    int skippedChannels = 0;       // trailing values of further ROOTs (Options::firstRootOnly)
    int valuesPerLine = 0;
};

// Where the frame lines are. Only lines holding something other than blanks
// count as frames; blank lines are skipped but still counted for line numbers.
struct FrameLines {
    struct Split {
        const char* begin;  // start of a frame line
        int frame;         // its 0-based frame index
        int64_t line;      // its 1-based line in the file
    };
    int64_t count = 0;            // frame lines present
    int64_t lineOfFrameAfter = 0;  // line of frame `limit` when present (too many lines)
    int64_t lineAfterLast = 0;    // the line just past the last frame line
    const char* lastBegin = nullptr;  // start of the last frame line, when there is one
    std::vector<Split> splits;    // chunk starts, the first at frame 0
};

// The first, cheap pass: memchr over the data finds the lines, so storage is
// sized by the lines present, never by the Frames: header. Splits the lines in
// `chunks` parts of about equal size in bytes. `limit` is the declared frame count.
FrameLines scanFrameLines(std::string_view data, int64_t firstLine, int chunks, int64_t limit);

// The values on the frame line at `begin` when they are fewer than
// `valuesPerLine` and read as a frame line cut short: numbers, the last of
// them possibly cut mid-number. -1 otherwise (a complete line, or one whose
// text is wrong in another way, which parseFrames then reports).
int partialValueCount(const char* begin, const char* dataEnd, int valuesPerLine);

// A motion of `frames` rest-pose frames. Its rotation storage is advised to
// use huge pages and faulted in on `threads` threads before it is filled: on a
// virtual machine a page fault can cost microseconds, and 4 KiB pages faulted
// one by one made filling a 49 MB clip take longer than parsing its 37 MB of text.
Motion allocateMotion(Skeleton skeleton, int frames, double frameTime, int threads);

// Parses frames [split.frame, endFrame) into `motion` (already sized). Throws
// FormatError naming `file` and the line. Stops early (returning false) when
// `cancel` becomes true; `progress`, when set, is called now and then with
// the number of frames done and returns false to cancel.
bool parseFrames(const FramePlan& plan, const FrameLines::Split& split, int endFrame, const char* dataEnd,
                 Motion& motion, const std::string& file, const std::atomic<bool>& cancel,
                 const std::function<bool(int)>& progress);

// Euler angles (degrees, by axis) to a quaternion: quaternionFromEuler to
// within 1e-15, with a faster sine and cosine and zero angles skipped.
Eigen::Quaterniond eulerToQuaternion(const double degreesXYZ[3], RotationOrder order);
Eigen::Quaterniond eulerToQuaternion(const double degreesXYZ[3], const std::array<int, 3>& axes);

}  // namespace kinema::intern
