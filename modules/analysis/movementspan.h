#pragma once

#include <analysis/analysisexport.h>
#include <motion/motion.h>

#include <Eigen/Geometry>

#include <functional>

namespace kinema {

// How far an edit at one frame should blend in and out so that it rides on
// the joint's own movement instead of flicking against it.
//
// An edit's offset blends over its bar with the cubic 3x^2 - 2x^3, whose
// peak rate is 1.5 / T for a ramp of T seconds. "Halfway to the
// neighbouring key pose" makes T a frame count: on a walk with key poses
// every ~20 frames a 20 degree edit then moves at ~550 deg/s against the
// arm's own ~160 deg/s (Timeline-based motion editing, §4.1.1 leaves the bar
// ends to the user, and its study found users could not place them). The
// motion's own time scale is the time between the joint's turning points:
// going outward from the key, the joint's angular distance from its pose at
// the key grows until the joint reverses (an extreme of its swing), so the
// first significant maximum of that distance on each side is where the
// joint's movement around the key begins and ends. An edit ramped over that
// stretch changes the swing rather than adding a jerk of its own.
struct MovementSpanOptions {
    // Each side spans at least this long, so a key pose next to a jittery
    // turn still gets a ramp slower than the eye reads as a flick...
    double floorSeconds = 0.25;
    // ...and at most this long, for a joint that keeps turning one way.
    double ceilingSeconds = 1.0;
    // A maximum counts as a turning point once the distance has fallen back
    // by the larger of these: capture noise makes small false maxima.
    double hysteresisDegrees = 2.0;
    double hysteresisFraction = 0.15;
};

// Frames before and after the key (each >= 0, within the clip).
struct MovementSpan {
    int before = 0;
    int after = 0;
};

// One joint's local rotation at each frame of a clip: a motion as it is, or
// as it was (a drag in progress measures spans on the motion it started from,
// so every step of it blends over the same frames).
using JointRotations = std::function<Eigen::Quaterniond(int frame)>;

class KINEMA_ANALYSIS_EXPORT MovementSpanFinder {
public:
    static MovementSpan find(const JointRotations& rotation, int frameCount, double frameTime, int key,
                             const MovementSpanOptions& options = {});
    // joint < 0 (or out of range): the whole pose, as the root mean square
    // of every joint's angular distance, for bars drawn before a joint is
    // picked.
    static MovementSpan find(const Motion& motion, int joint, int key, const MovementSpanOptions& options = {});
};

}  // namespace kinema
