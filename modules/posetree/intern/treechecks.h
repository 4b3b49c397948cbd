#pragma once

#include <motion/jointmask.h>
#include <motion/pose.h>
#include <motion/skeleton.h>

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace kinema::intern {

// Empty when both skeletons have the same joint layout (names, parents,
// channels in order), else what differs first.
std::string layoutDifference(const Skeleton& expected, const Skeleton& actual);

// Empty when `pose` has the skeleton's layout with finite, non-zero
// quaternions and finite translations, else what is wrong.
std::string poseProblem(const Skeleton& skeleton, const Pose& pose);

// Positions closer than this count as one: relative to the layout's scale
// so centimetre and metre spaces behave alike.
double coincidenceTolerance(const std::vector<Eigen::Vector3d>& positions);

// The first pair (i, j), i < j, of positions closer than `tolerance` where
// j >= firstNew (pairs among the old positions are not reported; they were
// checked when they came). {-1, -1} when there is none. O(n log n) by a sweep
// along the widest axis, so checking a 5,000-frame embedding costs no quadratic scan.
std::array<int, 2> coincidentPair(const std::vector<Eigen::Vector3d>& positions, int firstNew, double tolerance);

// Copies the joints of `mask` (every joint when empty) from `from` to `to`:
// their rotations and the translations of those that have a slot.
void copyMasked(const Skeleton& skeleton, const JointMask& mask, const Pose& from, Pose& to);

// Bit pattern key of a position (with -0 folded into +0) for exact lookups.
struct PositionKey {
    std::array<double, 3> v;
    bool operator==(const PositionKey&) const = default;
};
PositionKey positionKey(const Eigen::Vector3d& p, int dims);
struct PositionKeyHash {
    size_t operator()(const PositionKey& key) const;
};

}  // namespace kinema::intern
