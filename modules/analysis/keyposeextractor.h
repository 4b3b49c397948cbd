#pragma once

#include <analysis/analysisexport.h>
#include <motion/motion.h>

#include <functional>
#include <optional>
#include <string_view>
#include <vector>

namespace kinema {

// How many key frames to pick.
struct KeyPoseTarget {
    enum class Kind : unsigned char { Count, Ratio, Tolerance };
    Kind kind = Kind::Ratio;
    // Count: number of key frames; Ratio: fraction of the frames, giving exactly
    // max(2, round(ratio x frames)); Tolerance: percent of Skeleton::height().
    double value = 0.05;

    static KeyPoseTarget count(int n) { return {Kind::Count, double(n)}; }
    static KeyPoseTarget ratio(double r) { return {Kind::Ratio, r}; }
    // The smallest set found whose MAX rebuild error (Reconstruction: the worst
    // joint or end site of any frame) is <= percent. Max rather than mean because
    // a tolerance is read as "nothing strays further than this". The count is
    // searched by bisection, so "smallest" is the smallest count the method
    // meets it at along that search, and the result always meets it.
    static KeyPoseTarget tolerance(double percent) { return {Kind::Tolerance, percent}; }
};

enum class KeyPoseMethod : unsigned char { Features, Simplify, Cluster };

struct KeyPoseOptions {
    KeyPoseTarget target;
    // Called with the fraction done in [0, 1]; returning false cancels, and the
    // extractor then returns an empty list.
    std::function<bool(double)> progress;
    // Eq. 1 weights (Skeleton::pointCount() entries) for simplify's and
    // cluster's pose distance. Empty: every joint and end site weighs 1, the
    // weighting of the reconstruction error that simplify is judged by.
    std::vector<double> pointWeights;
};

// Key pose extraction. Every method returns sorted unique frame indices that
// include the first and the last frame (one frame for a one-frame clip, none
// for an empty one), with exactly the requested count when a count or ratio
// is given (capped at the frame count).
//
// - features: Timeline-based motion editing, §3, frames where the 17 pose features change
//   distinctly: their turning points. Each frame scores the topographic
//   prominence of every feature crest or valley it holds (a stride's full foot
//   spread scores its whole swing, jitter next to nothing); frames are taken by
//   decreasing score, kept at least half the even gap apart (relaxed when that
//   runs out), and still stretches get the midpoints of the widest gaps. A walk
//   gives its contact and passing poses, a punch its wind-up and reach.
// - simplify: curve simplification (spatial keyframes §III.A) under the
//   positional distance, eq. 1 (squared, weighted by pointWeights): the key
//   frames that minimise the rebuild error. Evenly spaced seeds; exchanges
//   (drop the key that costs least, add one where it helps most) and moves
//   (each key to its best place between its neighbours) until neither helps,
//   first on a linear proxy of the rebuild (world positions interpolated
//   linearly; O(dimension) per segment through prefix sums), then on a
//   quadratic one bent through the exactly rebuilt pose halfway (one forward
//   kinematics per segment), which follows slerp-and-FK closely: the linear
//   proxy's own optimum is ~10% off the true one on CMU clips, the quadratic
//   one's ~2%. Then the guarantee, on the exact rebuild: against evenly spaced
//   frames of the same count, a worse max is repaired by trading keys, and if
//   mean or max is still worse the result is the best mix of both sets (exact
//   DP over their union, which contains the even set, so it cannot lose).
//   Time and memory linear in the clip length.
// - cluster: k-means (bisecting, then Lloyd) on root-aligned, scale-free poses
//   under eq. 1; the medoid of each cluster (the member nearest the mean, which
//   is the exact medoid for squared distances) plus the first and last frame.
class KINEMA_ANALYSIS_EXPORT KeyPoseExtractor {
public:
    static std::string_view methodName(KeyPoseMethod method);  // "features", "simplify", "cluster"
    static std::optional<KeyPoseMethod> methodFromName(std::string_view name);

    static std::vector<int> extract(const Motion& motion, KeyPoseMethod method, const KeyPoseOptions& options = {});
    static std::vector<int> features(const Motion& motion, const KeyPoseOptions& options = {});
    static std::vector<int> simplify(const Motion& motion, const KeyPoseOptions& options = {});
    static std::vector<int> cluster(const Motion& motion, const KeyPoseOptions& options = {});

    // max(2, round(ratio x frames)), capped at frames; 0 or 1 for tiny clips.
    static int countForRatio(int frameCount, double ratio);
    // `count` frames spread as evenly as integers allow, first and last included.
    static std::vector<int> evenlySpaced(int frameCount, int count);

    // The exact optimum: the `count` key frames (first and last included) with
    // the least total rebuild error under Reconstruction (so the least mean),
    // by dynamic programming over exact segment costs: O(frames x window^2)
    // rebuilt frames for the cost table, then O(count x frames x window). No gap
    // may exceed `window` frames (0: four times the even gap); whenever the
    // optimum found uses a gap longer than half the window, the window doubles
    // and it solves again, so the bound it reports is at least twice the
    // largest gap of its optimum. Slow: meant for benches and tests.
    struct Optimum {
        std::vector<int> frames;  // empty when cancelled or too large (count x frames > 5e7)
        double totalCost = 0.0;   // sum of point distances over all frames, skeleton units
        int window = 0;           // the bound the result was computed with
        int largestGap = 0;       // the largest gap the optimum uses (<= window / 2 unless window = frames - 1)
    };
    static Optimum optimal(const Motion& motion, int count, int window = 0,
                           const std::function<bool(double)>& progress = {});
};

}  // namespace kinema
