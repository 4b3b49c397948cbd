#pragma once

#include <analysis/analysisexport.h>
#include <motion/jointroles.h>
#include <motion/motion.h>

#include <span>

namespace kinema {

enum class PeriodicitySignal {
    Rotations,  // log-map local rotations relative to their interval mean (radians)
    Positions,  // positions of the part's joints in the root joint's frame, / skeleton height
};

struct PeriodicityOptions {
    PeriodicitySignal signal = PeriodicitySignal::Rotations;
    double minConfidence = 0.6;
    double minCycles = 1.5;
    int minPeriod = 4;  // frames; shorter lags are jitter, not a cycle
};

struct PeriodEstimate {
    bool found = false;
    double period = 0.0;      // frames, sub-frame precision; 0 when not found
    double confidence = 0.0;  // r at the best candidate peak, even when not found
    explicit operator bool() const { return found; }
};

// Period of a body part's movement within an interval (Timeline-based motion
// editing, §4.2, "number of cycles" editing).
//
// The part's motion becomes a multichannel signal: by default each masked
// joint's local rotation as a log-map vector relative to the joint's mean
// rotation over the interval (so it needs no skeleton scale and is the same on
// every rig). Each channel is detrended (a slow turn or drift is not a cycle):
// first by its least-squares line, then, once a period T is estimated, by the
// line through the means of the first and last T frames, which is exactly the
// drift of a periodic signal (the least-squares line of a few cycles is tilted
// by the cycles themselves). The normalised autocorrelation
//     r(tau) = sum_t x(t).x(t+tau) / sqrt(sum_t |x(t)|^2 * sum_t |x(t+tau)|^2)
// (sums over the overlap, so r = 1 at the exact period of a periodic signal
// however little overlaps) is searched after the zero-lag lobe (once r has
// dropped below zero) for the first peak reaching kPeakFraction of the highest
// peak; that avoids both half-period sub-peaks and picking 2T over T. The peak
// is refined to a sub-frame lag by a parabola through its three samples.
// confidence = r at the peak, in [0, 1]. There is no period when fewer than
// `minCycles` periods fit in the interval, when r never drops below zero, or
// when the confidence is below `minConfidence`. Because r is normalised per
// lag, an oscillation that grows or decays at a steady rate counts as periodic.
class KINEMA_ANALYSIS_EXPORT Periodicity {
public:
    using Signal = PeriodicitySignal;
    using Options = PeriodicityOptions;
    using Estimate = PeriodEstimate;

    // Frames [first, last] (inclusive, clamped to the clip). A default-constructed
    // (size 0) mask means all joints; a mask that selects no joint gives no
    // period, and so does a body part whose roles the skeleton lacks.
    static Estimate estimate(const Motion& motion, int first, int last, const JointMask& mask,
                             const Options& options = {});
    static Estimate estimate(const Motion& motion, int first, int last, BodyPart part, const Options& options = {});

    // The core, on any signal: frameCount x channelCount values, frame-major.
    // The signal is detrended here. Non-finite samples are treated as zero.
    static Estimate estimateSignal(std::span<const double> samples, int frameCount, int channelCount,
                                   const Options& options = {});

    // Fraction of the highest peak that the first accepted peak must reach.
    static constexpr double kPeakFraction = 0.85;
};

}  // namespace kinema
