#pragma once

#include "motion.h"

#include <motion/motionexport.h>

#include <span>

namespace kinema {

enum class Interpolation : unsigned char { Linear, Cubic };

struct ResampleOptions {
    // Linear: slerp between the two neighbouring frames. Cubic: the C1
    // quaternion spline through every frame (QuaternionSpline with unit knot
    // spacing, evaluated locally from the four neighbouring frames).
    Interpolation rotations = Interpolation::Cubic;
    // Linear, or the C1 cubic Hermite with three-point tangents (Catmull-Rom
    // inside, the parabola's tangent at the clip's ends).
    Interpolation translations = Interpolation::Cubic;
};

// The pose at a fractional frame time, clamped to [0, frameCount - 1]; a
// whole frame time gives that frame exactly. An empty motion gives its rest
// pose; NaN counts as frame 0.
KINEMA_MOTION_EXPORT Pose samplePose(const Motion& motion, double frameTime, const ResampleOptions& options = {});

// Frames at the given fractional frame times, in the given order: a motion
// of frameTimes.size() frames with the same skeleton and frame time. This is
// how a time-warp function (TimeWarp's aTimeOfB) retimes a clip.
KINEMA_MOTION_EXPORT Motion sampleAt(const Motion& motion, std::span<const double> frameTimes,
                                     const ResampleOptions& options = {});

// Frames [first, last] (inclusive, clamped to the clip) resampled to `count`
// frames evenly spread over the same span, so the first and the last come out
// exact. The neighbours outside the range shape the cubic tangents at its
// ends, so the range joins the rest of the clip smoothly. count < 1 gives no
// frames; count 1 gives frame `first`.
KINEMA_MOTION_EXPORT Motion resampleRange(const Motion& motion, int first, int last, int count,
                                          const ResampleOptions& options = {});

// Replaces frames [first, last] with all of `frames`; the frame count changes
// by frames.frameCount() - (last - first + 1). first is clamped to
// [0, frameCount] and last to [first - 1, frameCount - 1] (last = first - 1
// inserts before `first`). Returns false and leaves the motion alone when
// `frames` has another joint or translation layout.
KINEMA_MOTION_EXPORT bool replaceRange(Motion& motion, int first, int last, const Motion& frames);

// resampleRange then replaceRange: retimes [first, last] to `count` frames in
// place. Returns the new last frame of the range (first + count - 1).
KINEMA_MOTION_EXPORT int retimeRange(Motion& motion, int first, int last, int count,
                                     const ResampleOptions& options = {});

}  // namespace kinema
