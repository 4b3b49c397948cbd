#pragma once

#include "posesimilarity.h"

#include <analysis/analysisexport.h>

#include <span>
#include <utility>
#include <vector>

namespace kinema {

// An interval between two key poses: frames and positions in the key pose list.
struct KeyInterval {
    int firstFrame = -1;
    int lastFrame = -1;  // inclusive
    int firstKey = -1;   // index into the (sorted) key frames
    int lastKey = -1;
    bool operator==(const KeyInterval&) const = default;
};

struct IntervalSearchOptions {
    double threshold = PoseSimilarity::kDefaultThreshold;
    // Not in the paper: when > 1, a candidate lasting more than this many times
    // the selection (or less than its inverse) is rejected. Without it a
    // selection whose inner key poses are not all found within one cycle can
    // match a run of two cycles. 0 (the default) keeps Algorithm 1 as printed.
    double maxDurationRatio = 0.0;
};

// Similar-interval search of Timeline-based motion editing (§4.2, Algorithm 1).
//
// The user's interval [A, B] (frames) is snapped to key poses: p_s1 is the key
// pose nearest to A and p_s2 the key pose nearest to B (ties go to the earlier
// one). When both snap to the same key pose, the interval is widened to the
// next key pose (or the previous one at the end of the list), so a selection
// always spans at least two key poses.
//
// A candidate {p_i, p_j} is accepted when s(p_i, p_s1) >= threshold and
// s(p_j, p_s2) >= threshold (and s > 0, as for similar key poses), and the
// selection's inner key poses p_s1+1 .. p_s2-1 are found strictly between p_i
// and p_j in the same order, each with s >= threshold (an order-preserving
// subsequence match). The search starts at the first key pose, takes for each
// p_i the nearest acceptable p_j, and continues from p_j; when p_i passes but
// no p_j does, it moves on to p_i+1 (the printed pseudo-code advances neither
// there and would loop forever).
//
// Results never overlap the selection nor each other, but an interval may
// share its boundary key pose with the selection or with the previous result:
// consecutive cycles of a periodic motion meet at one pose (the printed test
// "p_i not in the selected interval" would lose the cycles right next to the
// selection). Cost: O(Np * Ns) similarities, then O(Np^2) comparisons.
class KINEMA_ANALYSIS_EXPORT IntervalSearch {
public:
    using Options = IntervalSearchOptions;

    struct Result {
        KeyInterval selection;               // the snapped user interval
        std::vector<KeyInterval> intervals;  // similar intervals, in time order
    };

    // `keyFrames`: the clip's key frames (sorted and deduplicated here, frames
    // outside the clip dropped); `similarity` is built on the clip's per-frame
    // features. A reversed selection (fromFrame > toFrame) is swapped. Fewer
    // than two usable key poses give an empty result with selection {-1, -1}.
    static Result searchSimilarIntervals(const PoseSimilarity& similarity, std::span<const int> keyFrames,
                                         int fromFrame, int toFrame, const Options& options = {});

    // The snapping described above, as key indices {s1, s2}; {-1, -1} when impossible.
    static std::pair<int, int> snapSelection(std::span<const int> sortedKeyFrames, int fromFrame, int toFrame);
};

}  // namespace kinema
