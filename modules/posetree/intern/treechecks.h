#pragma once

#include "../posetreefile.h"

#include <motion/jointmask.h>
#include <motion/pose.h>
#include <motion/skeleton.h>
#include <posetree/cursortrack.h>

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

inline constexpr double kMaxTreeMagnitude = PoseTreeFile::kMaxMagnitude;
// Empty for a finite number within kMaxTreeMagnitude, else what is wrong
// with it ("is 1e+308, beyond ..."), to follow the value's name.
std::string numberProblem(double value);
// The shortest decimal that reads back as `value`, for messages.
std::string decimal(double value);

// How many frames playing `track` at `frameTime` gives (SpatialPoseTree::play,
// editMotion's frames), as a double so no absurd track or frame time can
// overflow it; 0 for an empty track, infinity for a non-finite span.
double playFrameCount(const CursorTrack& track, double frameTime);

// The relative tolerance of coincidentPair. The positions are not needed
// (each pair is measured against its own scale); the parameter stays for
// the callers.
double coincidenceTolerance(const std::vector<Eigen::Vector3d>& positions);

// The first pair (i, j), i < j, of coincident positions where j >= firstNew
// (pairs among the old positions are not reported; they were checked when
// they came). {-1, -1} when there is none. Two positions coincide when they
// are closer than `tolerance` times the larger of 1 and their own largest
// coordinate: relative, so centimetre and metre spaces behave alike, and per
// pair, so one far-away target makes no other two coincide (a scale taken
// from the whole set did, and its square overflowed at 1e155). O(n log n) by
// a sweep along the widest axis, so checking a 5,000-frame embedding costs no
// quadratic scan.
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
