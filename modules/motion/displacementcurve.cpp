#include "displacementcurve.h"

#include "rotation.h"

#include <algorithm>
#include <cmath>

namespace kinema {

DisplacementCurve::DisplacementCurve(const std::vector<DisplacementKey>& keys)
{
    for (const DisplacementKey& k : keys)
        addKey(k.start, k.key, k.end);
}

int DisplacementCurve::addKey(double start, double key, double end)
{
    if (!std::isfinite(start) || !std::isfinite(key) || !std::isfinite(end))
        return -1;
    start = std::min(start, key);
    end = std::max(end, key);
    m_keys.push_back({start, key, end});
    return keyCount() - 1;
}

double DisplacementCurve::weight(const DisplacementKey& key, double t)
{
    if (t == key.key)
        return 1.0;
    if (!(t > key.start && t < key.end))
        return 0.0;
    const double x = t < key.key ? (t - key.start) / (key.key - key.start) : (key.end - t) / (key.end - key.key);
    return std::clamp(x * x * (3.0 - 2.0 * x), 0.0, 1.0);
}

double DisplacementCurve::weightDerivative(const DisplacementKey& key, double t)
{
    if (t == key.key || !(t > key.start && t < key.end))
        return 0.0;
    if (t < key.key) {
        const double h = key.key - key.start, x = (t - key.start) / h;
        return 6.0 * x * (1.0 - x) / h;
    }
    const double h = key.end - key.key, x = (key.end - t) / h;
    return -6.0 * x * (1.0 - x) / h;
}

double DisplacementCurve::weight(int index, double t) const
{
    return index >= 0 && index < keyCount() ? weight(m_keys[index], t) : 0.0;
}

double DisplacementCurve::weightDerivative(int index, double t) const
{
    return index >= 0 && index < keyCount() ? weightDerivative(m_keys[index], t) : 0.0;
}

std::pair<int, int> DisplacementCurve::affectedFrames(int frameCount) const
{
    // Weights are zero at the ends themselves, so only frames strictly inside
    // a bar (or on its key) count.
    double lo = INFINITY, hi = -INFINITY;
    for (const DisplacementKey& k : m_keys) {
        lo = std::min(lo, std::floor(k.start) + 1.0);
        hi = std::max(hi, std::ceil(k.end) - 1.0);
        if (k.key == std::floor(k.key)) {
            lo = std::min(lo, k.key);
            hi = std::max(hi, k.key);
        }
    }
    const double last = frameCount - 1.0;
    const int first = static_cast<int>(std::clamp(lo, 0.0, std::max(0.0, last + 1.0)));
    const int final = static_cast<int>(std::clamp(hi, -1.0, last));
    return {first, final};
}

void DisplacementCurve::apply(Motion& motion, std::span<const PoseOffset> offsets) const
{
    const Skeleton& skeleton = motion.skeleton();
    const int keys = std::min(keyCount(), static_cast<int>(offsets.size()));
    const auto [first, last] = affectedFrames(motion.frameCount());
    for (int f = first; f <= last; ++f) {
        for (int k = 0; k < keys; ++k) {
            const double w = weight(m_keys[k], f);
            if (w <= 0.0)
                continue;
            for (const auto& [joint, offset] : offsets[k].rotations) {
                const double norm = offset.norm();
                if (joint < 0 || joint >= skeleton.jointCount() || !std::isfinite(norm) || norm < 1e-12)
                    continue;
                const Eigen::Quaterniond unit(offset.coeffs() / norm);
                Eigen::Quaterniond& q = motion.rotation(f, joint);
                q = q * (w == 1.0 ? unit : slerpShortest(Eigen::Quaterniond::Identity(), unit, w));
            }
            for (const auto& [joint, offset] : offsets[k].translations) {
                if (joint < 0 || joint >= skeleton.jointCount() || skeleton.joint(joint).translationSlot < 0
                    || !offset.allFinite())
                    continue;
                motion.setLocalTranslation(f, joint, motion.localTranslation(f, joint) + w * offset);
            }
        }
    }
}

void DisplacementCurve::apply(Motion& motion, const PoseOffset& offset) const
{
    apply(motion, std::vector<PoseOffset>(keyCount(), offset));
}

}  // namespace kinema
