#pragma once

#include "motion.h"

#include <motion/motionexport.h>

#include <Eigen/Geometry>

#include <map>
#include <span>
#include <utility>
#include <vector>

namespace kinema {

// One key of a displacement curve: the frame where an edit applies in full,
// and its bar [start, end] outside which the edit has no effect. Frame times,
// fractional allowed; start <= key <= end.
struct DisplacementKey {
    double start = 0.0;
    double key = 0.0;
    double end = 0.0;
};

// An edit made at one key pose: local-rotation offsets per joint index,
// right-multiplied (new = original * offset), and translation offsets for
// joints with position channels, added.
struct PoseOffset {
    std::map<int, Eigen::Quaterniond> rotations;
    std::map<int, Eigen::Vector3d> translations;
};

// Blend weights for pose propagation (Timeline-based motion editing, §4.1.1: "the offset
// blends from zero at the bar's ends to full at the key pose along a cubic
// spline"). On each side of the key the weight is the cubic Hermite segment
// from 0 to 1 with zero end slopes, w = 3x^2 - 2x^3 with x the fraction of the
// way from the bar end to the key: exactly 0 at and outside the ends, exactly
// 1 at the key, zero slope at all three, so the edited motion is C1 wherever
// the original is.
class KINEMA_MOTION_EXPORT DisplacementCurve {
public:
    DisplacementCurve() = default;
    explicit DisplacementCurve(const std::vector<DisplacementKey>& keys);

    // Orders the three times so that start <= key <= end. Returns the key's
    // index, or -1 (nothing added) when a time is not finite.
    int addKey(double start, double key, double end);
    int keyCount() const { return static_cast<int>(m_keys.size()); }
    const std::vector<DisplacementKey>& keys() const { return m_keys; }

    // Weight of key `index` at time t, in [0, 1]; 0 for an index out of range.
    // When the bar starts or ends at the key, the key frame itself still weighs 1.
    double weight(int index, double t) const;
    double weightDerivative(int index, double t) const;
    static double weight(const DisplacementKey& key, double t);
    static double weightDerivative(const DisplacementKey& key, double t);

    // The frames [first, last] where some key weighs more than zero, within
    // [0, frameCount); first > last when there are none.
    std::pair<int, int> affectedFrames(int frameCount) const;

    // Applies offsets[k] at key k: at every frame where key k weighs w > 0,
    // rotation = rotation * slerp(identity, offset, w) (shortest path) and
    // translation += w * offset. Where bars overlap, the keys compose in key
    // order. Frames outside every bar are left bit-exact, and so are joints
    // without an offset. Offsets past keyCount(), joint indices out of range
    // and non-finite offsets are ignored.
    void apply(Motion& motion, std::span<const PoseOffset> offsets) const;
    // The same offset at every key: one edit propagated to similar key poses.
    void apply(Motion& motion, const PoseOffset& offset) const;

private:
    std::vector<DisplacementKey> m_keys;
};

}  // namespace kinema
