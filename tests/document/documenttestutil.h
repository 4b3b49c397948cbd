#pragma once

// Helpers the document tests share: bit-exact comparisons and a deterministic
// edit of a motion delta.

#include <document/motiondelta.h>
#include <motion/motion.h>

#include <Eigen/Geometry>

#include <cstring>
#include <random>

namespace kinema::test {

inline bool sameBits(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::memcmp(a.coeffs().data(), b.coeffs().data(), sizeof(double) * 4) == 0;
}

inline bool sameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

// Every rotation and translation bit for bit, and the frame layout.
inline bool sameMotionBits(const Motion& a, const Motion& b)
{
    if (a.frameCount() != b.frameCount() || a.jointCount() != b.jointCount() ||
        a.rotations().size() != b.rotations().size() || a.translations().size() != b.translations().size())
        return false;
    const auto bytes = [](const auto& v) { return v.size() * sizeof(v.front()); };
    return (a.rotations().empty() ||
            std::memcmp(a.rotations().data(), b.rotations().data(), bytes(a.rotations())) == 0) &&
           (a.translations().empty() ||
            std::memcmp(a.translations().data(), b.translations().data(), bytes(a.translations())) == 0);
}

inline Eigen::Quaterniond randomRotation(std::mt19937_64& rng, double maxRadians)
{
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Eigen::Vector3d axis(unit(rng), unit(rng), unit(rng));
    if (axis.norm() < 1e-6)
        axis = Eigen::Vector3d::UnitX();
    return Eigen::Quaterniond(Eigen::AngleAxisd(maxRadians * unit(rng), axis.normalized()));
}

// Rotates every slot of `delta`'s after by a random offset (right-multiplied)
// and shifts its translations, from the before values; the same seed gives
// the same after.
inline void editAfter(MotionDelta& delta, std::uint64_t seed, double maxRadians = 0.4, double maxShift = 2.0)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> shift(-maxShift, maxShift);
    for (int f = 0; f < delta.coveredFrames(); ++f) {
        for (int j = 0; j < delta.maskedJointCount(); ++j)
            delta.after(f, j) = (delta.before(f, j) * randomRotation(rng, maxRadians)).normalized();
        for (int t = 0; t < delta.translatedSlotCount(); ++t)
            delta.afterTranslation(f, t) =
                delta.beforeTranslation(f, t) + Eigen::Vector3d(shift(rng), shift(rng), shift(rng));
    }
}

}  // namespace kinema::test
