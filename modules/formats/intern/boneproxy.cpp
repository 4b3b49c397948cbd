#include "boneproxy.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace kinema::intern {

namespace {

// Shape of a bone as modelling tools draw one: widest a fifth of the way from
// the joint, a tenth of the length across.
constexpr double kWaist = 0.2;
constexpr double kWidth = 0.1;

void addOctahedron(BoneProxy& proxy, const Eigen::Vector3d& from, const Eigen::Vector3d& to, int joint)
{
    const Eigen::Vector3d along = to - from;
    const double length = along.norm();
    const Eigen::Vector3d u = along / length;
    // Any axis not parallel to the bone spans the cross-section.
    Eigen::Index least = 0;
    u.cwiseAbs().minCoeff(&least);
    const Eigen::Vector3d p = u.cross(Eigen::Vector3d::Unit(least)).normalized();
    const Eigen::Vector3d q = u.cross(p); // (p, q, u) is right-handed
    const Eigen::Vector3d waist = from + kWaist * along;
    const double w = kWidth * length;

    const auto base = static_cast<std::uint32_t>(proxy.positions.size());
    const Eigen::Vector3d ring[4] = {waist + w * p, waist + w * q, waist - w * p, waist - w * q};
    proxy.positions.push_back(from.cast<float>());
    for (const Eigen::Vector3d& v : ring)
        proxy.positions.push_back(v.cast<float>());
    proxy.positions.push_back(to.cast<float>());
    proxy.joints.insert(proxy.joints.end(), 6, static_cast<std::uint16_t>(joint));
    const std::uint32_t head = base, tail = base + 5;
    for (std::uint32_t k = 0; k < 4; ++k) {
        const std::uint32_t a = base + 1 + k, b = base + 1 + (k + 1) % 4;
        // The ring runs p -> q -> -p -> -q, counter-clockwise seen from the tail.
        proxy.indices.insert(proxy.indices.end(), {a, b, tail, b, a, head});
    }
}

} // namespace

BoneProxy makeBoneProxy(const Skeleton& skeleton)
{
    BoneProxy proxy;
    const std::vector<Eigen::Vector3d> rest = skeleton.restPositions();
    const double height = skeleton.height();
    // Below this a bone has no direction to draw along (a zero offset, common
    // for helper joints stacked on one point).
    const double shortest = 1e-6 * std::max(height, 1e-9);
    std::vector<char> drawn(skeleton.jointCount(), 0);
    auto bone = [&](int joint, const Eigen::Vector3d& to) {
        const Eigen::Vector3d& from = rest[joint];
        if ((to - from).norm() <= shortest)
            return;
        addOctahedron(proxy, from, to, joint);
        drawn[joint] = 1;
    };
    for (int j = 0; j < skeleton.jointCount(); ++j)
        if (skeleton.joint(j).parent >= 0)
            bone(skeleton.joint(j).parent, rest[j]);
    for (int e = 0; e < skeleton.endSiteCount(); ++e)
        bone(skeleton.endSites()[e].parent, rest[skeleton.jointCount() + e]);
    // A joint with nothing beyond it still gets a small upright marker, so
    // every joint has geometry to pick and to see.
    const double marker = height > 0 ? 0.02 * height : 0.02;
    for (int j = 0; j < skeleton.jointCount(); ++j)
        if (!drawn[j])
            addOctahedron(proxy, rest[j], rest[j] + Eigen::Vector3d(0, marker, 0), j);
    return proxy;
}

} // namespace kinema::intern
