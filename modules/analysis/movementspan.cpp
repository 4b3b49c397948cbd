#include "movementspan.h"

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// The rotation angle between two unit quaternions, sign-blind (q and -q are
// one rotation).
double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    const double dot = std::min(1.0, std::abs(a.dot(b)));
    return 2.0 * std::acos(dot);
}

class Distance;
int sideSpan(const Distance& distance, int key, int direction, int available, int floorFrames, int ceilingFrames,
             const MovementSpanOptions& options);

// The angular distance of each frame's pose from the key's: of one joint
// (from `rotation`) or of the whole pose (the root mean square over joints).
class Distance {
public:
    Distance(const JointRotations& rotation, int key) : m_rotation(&rotation), m_keyRotation(rotation(key)) {}
    Distance(const Motion& motion, int key) : m_motion(&motion), m_key(key) {}
    double at(int frame) const
    {
        if (m_rotation)
            return angleBetween(m_keyRotation, (*m_rotation)(frame));
        const auto from = m_motion->frameRotations(m_key), to = m_motion->frameRotations(frame);
        double sum = 0.0;
        for (size_t j = 0; j < from.size(); ++j) {
            const double a = angleBetween(from[j], to[j]);
            sum += a * a;
        }
        return from.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(from.size()));
    }

private:
    const JointRotations* m_rotation = nullptr;
    Eigen::Quaterniond m_keyRotation = Eigen::Quaterniond::Identity();
    const Motion* m_motion = nullptr;
    int m_key = 0;
};

MovementSpan spanOf(const Distance& distance, int frameCount, double frameTime, int key,
                    const MovementSpanOptions& options)
{
    // A ceiling below the floor would make the floor meaningless; frame counts
    // are bounded by the clip, so no option value can make the loops long.
    const double floorSeconds = std::isfinite(options.floorSeconds) ? std::max(0.0, options.floorSeconds) : 0.0;
    const double ceilingSeconds =
        std::isfinite(options.ceilingSeconds) ? std::max(floorSeconds, options.ceilingSeconds) : floorSeconds;
    const int floorFrames = static_cast<int>(std::min<double>(frameCount, std::ceil(floorSeconds / frameTime)));
    const int ceilingFrames = static_cast<int>(std::min<double>(frameCount, std::ceil(ceilingSeconds / frameTime)));
    MovementSpan span;
    span.before = sideSpan(distance, key, -1, key, floorFrames, ceilingFrames, options);
    span.after = sideSpan(distance, key, +1, frameCount - 1 - key, floorFrames, ceilingFrames, options);
    return span;
}

double usableFrameTime(double frameTime)
{
    return frameTime > 0.0 && std::isfinite(frameTime) ? frameTime : 1.0 / 30.0;
}

// Frames from the key to the first turning point on one side (direction
// -1 or +1), within [floor, ceiling] and the clip.
int sideSpan(const Distance& distance, int key, int direction, int available, int floorFrames, int ceilingFrames,
             const MovementSpanOptions& options)
{
    // A maximum just inside the ceiling is confirmed by the fall after it,
    // which may come after the ceiling: look a little further, span no further.
    const int limit = std::min(available, ceilingFrames);
    const int look = std::min(available, ceilingFrames + ceilingFrames / 2);
    double best = 0.0;
    int bestAt = limit;
    bool turned = false;
    for (int step = 1; step <= look; ++step) {
        const double d = distance.at(key + direction * step);
        if (!std::isfinite(d))
            break;
        if (d > best) {
            best = d;
            bestAt = step;
        } else if (best - d > std::max(options.hysteresisDegrees * kDegree, options.hysteresisFraction * best)) {
            turned = true;
            break;
        }
    }
    const int span = turned ? std::min(bestAt, limit) : limit;
    return std::min(available, std::max(span, floorFrames));
}

}  // namespace

MovementSpan MovementSpanFinder::find(const Motion& motion, int joint, int key, const MovementSpanOptions& options)
{
    const int frameCount = motion.frameCount();
    if (frameCount <= 0)
        return {};
    key = std::clamp(key, 0, frameCount - 1);
    if (joint >= 0 && joint < motion.jointCount()) {
        const JointRotations rotation = [&motion, joint](int frame) { return motion.rotation(frame, joint); };
        return spanOf(Distance(rotation, key), frameCount, usableFrameTime(motion.frameTime()), key, options);
    }
    return spanOf(Distance(motion, key), frameCount, usableFrameTime(motion.frameTime()), key, options);
}

MovementSpan MovementSpanFinder::find(const JointRotations& rotation, int frameCount, double frameTime, int key,
                                      const MovementSpanOptions& options)
{
    if (frameCount <= 0 || !rotation)
        return {};
    key = std::clamp(key, 0, frameCount - 1);
    return spanOf(Distance(rotation, key), frameCount, usableFrameTime(frameTime), key, options);
}

}  // namespace kinema
