#include "treechecks.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>

namespace kinema::intern {

std::string layoutDifference(const Skeleton& expected, const Skeleton& actual)
{
    if (expected.jointCount() != actual.jointCount())
        return "it has " + std::to_string(actual.jointCount()) + " joints where the tree's skeleton has " +
               std::to_string(expected.jointCount());
    for (int j = 0; j < expected.jointCount(); ++j) {
        const Joint& a = expected.joint(j);
        const Joint& b = actual.joint(j);
        if (a.name != b.name)
            return "joint " + std::to_string(j) + " is \"" + b.name + "\" where the tree's skeleton has \"" + a.name +
                   "\"";
        if (a.parent != b.parent)
            return "joint \"" + a.name + "\" has another parent than in the tree's skeleton";
        if (a.channels != b.channels)
            return "joint \"" + a.name + "\" has other channels than in the tree's skeleton";
    }
    return {};
}

std::string poseProblem(const Skeleton& skeleton, const Pose& pose)
{
    if (static_cast<int>(pose.rotations.size()) != skeleton.jointCount())
        return "the pose has " + std::to_string(pose.rotations.size()) + " rotations where the skeleton has " +
               std::to_string(skeleton.jointCount()) + " joints";
    if (static_cast<int>(pose.translations.size()) != skeleton.translatedJointCount())
        return "the pose has " + std::to_string(pose.translations.size()) + " translations where the skeleton has " +
               std::to_string(skeleton.translatedJointCount()) + " translated joints";
    for (size_t j = 0; j < pose.rotations.size(); ++j) {
        const Eigen::Quaterniond& q = pose.rotations[j];
        if (!q.coeffs().allFinite() || q.squaredNorm() < 1e-12)
            return "the rotation of joint \"" + skeleton.joint(static_cast<int>(j)).name +
                   "\" is not a finite, non-zero quaternion";
    }
    for (const Eigen::Vector3d& t : pose.translations)
        if (!t.allFinite())
            return "the pose has a translation that is not finite";
    return {};
}

std::string decimal(double value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string numberProblem(double value)
{
    if (!std::isfinite(value))
        return "is not finite";
    if (std::abs(value) > kMaxTreeMagnitude)
        return "is " + decimal(value) + ", beyond the " + decimal(kMaxTreeMagnitude) +
               " a pose tree's numbers may reach";
    return {};
}

double playFrameCount(const CursorTrack& track, double frameTime)
{
    if (track.empty())
        return 0.0;
    const double span = track.endTime() - track.startTime();
    if (!std::isfinite(span) || !(frameTime > 0.0))
        return std::numeric_limits<double>::infinity();
    return std::floor(span / frameTime + 1e-6) + 1.0;
}

double coincidenceTolerance(const std::vector<Eigen::Vector3d>&)
{
    return 1e-9;
}

namespace {

double scaleOf(const Eigen::Vector3d& p)
{
    return std::max(1.0, p.cwiseAbs().maxCoeff());
}

}  // namespace

std::array<int, 2> coincidentPair(const std::vector<Eigen::Vector3d>& positions, int firstNew, double tolerance)
{
    // Sweep along the axis of largest spread: a joint path straight along z
    // has one x for every frame, and sweeping x would compare every pair.
    int axis = 0;
    if (!positions.empty()) {
        Eigen::Vector3d lo = positions.front(), hi = positions.front();
        for (const Eigen::Vector3d& p : positions) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        (hi - lo).maxCoeff(&axis);
    }
    std::vector<int> order(positions.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return positions[a][axis] < positions[b][axis]; });
    std::array<int, 2> found{-1, -1};
    for (size_t a = 0; a < order.size(); ++a) {
        const int i = order[a];
        // A partner of i lies within tolerance x max(scale i, scale j), and
        // scale j is at most scale i plus their distance: so within this
        // gap along the axis (the sweep's end, never too early).
        const double reach = tolerance * scaleOf(positions[i]) / (1.0 - tolerance);
        for (size_t b = a + 1; b < order.size(); ++b) {
            const int j = order[b];
            if (positions[j][axis] - positions[i][axis] > reach)
                break;
            if (std::max(i, j) < firstNew)
                continue;
            // Each coordinate first: the squared distance of far-apart
            // positions can overflow where their difference does not.
            const Eigen::Vector3d difference = positions[i] - positions[j];
            const double bound = tolerance * std::max(scaleOf(positions[i]), scaleOf(positions[j]));
            if (!(difference.cwiseAbs().maxCoeff() < bound) || difference.norm() >= bound)
                continue;
            const std::array<int, 2> pair{std::min(i, j), std::max(i, j)};
            // The lowest new index first, so the message names the same pair
            // whatever the sort did with ties.
            if (found[0] < 0 || pair[1] < found[1] || (pair[1] == found[1] && pair[0] < found[0]))
                found = pair;
        }
    }
    return found;
}

void copyMasked(const Skeleton& skeleton, const JointMask& mask, const Pose& from, Pose& to)
{
    const bool all = mask.empty();
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        if (!all && !mask.contains(j))
            continue;
        const auto jj = static_cast<size_t>(j);
        if (jj < from.rotations.size() && jj < to.rotations.size())
            to.rotations[jj] = from.rotations[jj];
        const int slot = skeleton.joint(j).translationSlot;
        if (slot >= 0 && static_cast<size_t>(slot) < from.translations.size() &&
            static_cast<size_t>(slot) < to.translations.size())
            to.translations[static_cast<size_t>(slot)] = from.translations[static_cast<size_t>(slot)];
    }
}

PositionKey positionKey(const Eigen::Vector3d& p, int dims)
{
    return {{p.x() + 0.0, p.y() + 0.0, dims >= 3 ? p.z() + 0.0 : 0.0}};
}

size_t PositionKeyHash::operator()(const PositionKey& key) const
{
    uint64_t h = 0x9e3779b97f4a7c15ull;
    for (double d : key.v) {
        h ^= std::bit_cast<uint64_t>(d) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return static_cast<size_t>(h);
}

}  // namespace kinema::intern
