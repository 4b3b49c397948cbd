#pragma once

// Smoothness measures of a joint's motion and of an edit's offset, in
// degrees per second (and per second squared), computed from frame to frame
// independently of the code under test: what tests compare an edit's own
// movement with.

#include <motion/motion.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace kinema::test {

inline double angleDegrees(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b)))) * 180.0 / std::numbers::pi;
}

// The joint's local rotation speed between consecutive frames.
inline std::vector<double> angularSpeeds(const Motion& motion, int joint)
{
    std::vector<double> out;
    const double fps = 1.0 / motion.frameTime();
    for (int f = 0; f + 1 < motion.frameCount(); ++f)
        out.push_back(angleDegrees(motion.rotation(f, joint), motion.rotation(f + 1, joint)) * fps);
    return out;
}

// The rotation an edit added to the joint at every frame: before^-1 after.
inline std::vector<Eigen::Quaterniond> addedOffsets(const Motion& before, const Motion& after, int joint)
{
    std::vector<Eigen::Quaterniond> out;
    for (int f = 0; f < before.frameCount(); ++f)
        out.push_back((before.rotation(f, joint).conjugate() * after.rotation(f, joint)).normalized());
    return out;
}

// The offset's own angular speed from frame to frame.
inline std::vector<double> offsetSpeeds(const Motion& before, const Motion& after, int joint)
{
    const std::vector<Eigen::Quaterniond> offsets = addedOffsets(before, after, joint);
    std::vector<double> out;
    const double fps = 1.0 / before.frameTime();
    for (size_t f = 0; f + 1 < offsets.size(); ++f)
        out.push_back(angleDegrees(offsets[f], offsets[f + 1]) * fps);
    return out;
}

// The rate of change of a speed series (second differences of the angle).
inline std::vector<double> accelerations(const std::vector<double>& speeds, double frameTime)
{
    std::vector<double> out;
    for (size_t f = 0; f + 1 < speeds.size(); ++f)
        out.push_back(std::abs(speeds[f + 1] - speeds[f]) / frameTime);
    return out;
}

inline double percentile(std::vector<double> values, double fraction)
{
    if (values.empty())
        return 0.0;
    const size_t at = std::min(values.size() - 1, static_cast<size_t>(fraction * (values.size() - 1) + 0.5));
    std::nth_element(values.begin(), values.begin() + at, values.end());
    return values[at];
}

inline double peak(const std::vector<double>& values)
{
    return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}

}  // namespace kinema::test
