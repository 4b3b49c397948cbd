#pragma once

#include "posefeatures.h"

#include <analysis/analysisexport.h>
#include <motion/motion.h>

#include <span>
#include <utility>
#include <vector>

namespace kinema {

struct TimeWarpOptions {
    // Sakoe-Chiba band: half-width in frames of B around the scaled diagonal
    // j = i * (m-1)/(n-1), so ranges of unequal length keep a band that joins
    // both corners. Rows are widened where a steep diagonal would leave a gap
    // (the path must stay connected). < 0: no band.
    int band = -1;
    // Gaussian smoothing (sigma, frames of B) of the time-warp function; 0
    // gives the path's staircase averaged per frame.
    double smoothing = 2.0;
};

struct TimeWarpResult {
    // (frame of A, frame of B), relative to the ranges' first frames, from
    // (0, 0) to (n-1, m-1); each step advances i, j or both by one.
    std::vector<std::pair<int, int>> path;
    // For each frame j of B, the fractional frame time of A (relative);
    // strictly increasing when n > 1, with the ends pinned to 0 and n-1.
    std::vector<double> aTimeOfB;
    // The inverse: for each frame i of A, the fractional frame time of B.
    std::vector<double> bTimeOfA;
    double cost = 0.0;      // accumulated local distance along the path
    double meanCost = 0.0;  // cost / path length
    int band = -1;          // the half-width used (-1: none); see TimeWarp::kMaxCells
    bool empty() const { return path.empty(); }
};

// Dynamic time warping between two frame ranges, of one clip or of two clips
// with different skeletons (Timeline-based motion editing, §4.4 duration sync and §4.2
// retiming).
//
// The local distance is the Euclidean distance between the frames' 17 pose
// features (PoseFeatures): they are distances between role joints divided by
// the skeleton height, so they compare a CMU rig in inches with an iClone rig
// in centimetres and need no joint correspondence beyond the roles. The
// recurrence is the symmetric one, D(i,j) = d(i,j) + min(D(i-1,j-1), D(i-1,j),
// D(i,j-1)); ties prefer the diagonal, so identical ranges align on it.
//
// Costs are accumulated in float with two rows in memory; the back-pointers
// take one byte per cell (4 MB for 2,000 x 2,000, less with a band). Large
// problems without a band split the columns over two threads.
class KINEMA_ANALYSIS_EXPORT TimeWarp {
public:
    using Options = TimeWarpOptions;
    using Result = TimeWarpResult;

    // Features of A's and B's frames. An empty side gives an empty result.
    static Result align(std::span<const PoseFeatureVector> a, std::span<const PoseFeatureVector> b,
                        const Options& options = {});
    // Frames [aFirst, aLast] of `a` against [bFirst, bLast] of `b` (inclusive,
    // clamped; `a` and `b` may be the same clip). Features are computed on the
    // whole clips, so the floor estimate does not depend on the ranges.
    static Result align(const Motion& a, int aFirst, int aLast, const Motion& b, int bFirst, int bLast,
                        const Options& options = {});

    // Linear interpolation of a sampled function (aTimeOfB, bTimeOfA) at a
    // fractional index, clamped to the ends; 0 for an empty function.
    static double evaluate(std::span<const double> function, double index);

    // Upper bound on the cells of one alignment (one byte each, so 128 MB);
    // larger problems are given the widest band that fits.
    static constexpr long long kMaxCells = 1LL << 27;
};

}  // namespace kinema
