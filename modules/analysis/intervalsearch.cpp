#include "intervalsearch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace kinema {

namespace {

int nearestKey(std::span<const int> keys, int frame)
{
    const auto it = std::lower_bound(keys.begin(), keys.end(), frame);
    if (it == keys.begin())
        return 0;
    if (it == keys.end())
        return static_cast<int>(keys.size()) - 1;
    const int after = static_cast<int>(it - keys.begin());
    const int before = after - 1;
    // Ties go to the earlier key pose. 64-bit differences: frames may be anything.
    const long long dBefore = static_cast<long long>(frame) - keys[before];
    const long long dAfter = static_cast<long long>(keys[after]) - frame;
    return dBefore <= dAfter ? before : after;
}

}  // namespace

std::pair<int, int> IntervalSearch::snapSelection(std::span<const int> sortedKeyFrames, int fromFrame, int toFrame)
{
    const int count = static_cast<int>(sortedKeyFrames.size());
    if (count < 2)
        return {-1, -1};
    if (fromFrame > toFrame)
        std::swap(fromFrame, toFrame);
    int s1 = nearestKey(sortedKeyFrames, fromFrame);
    int s2 = nearestKey(sortedKeyFrames, toFrame);
    if (s1 == s2) {
        if (s2 + 1 < count)
            ++s2;
        else
            --s1;
    }
    return {s1, s2};
}

IntervalSearch::Result IntervalSearch::searchSimilarIntervals(const PoseSimilarity& similarity,
                                                              std::span<const int> keyFrames, int fromFrame,
                                                              int toFrame, const Options& options)
{
    const double threshold = options.threshold;
    Result result;
    std::vector<int> keys;
    keys.reserve(keyFrames.size());
    for (int f : keyFrames)
        if (f >= 0 && f < similarity.frameCount())
            keys.push_back(f);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

    const auto [s1, s2] = snapSelection(keys, fromFrame, toFrame);
    if (s1 < 0)
        return result;
    result.selection = {keys[s1], keys[s2], s1, s2};

    const int np = static_cast<int>(keys.size());
    const int ns = s2 - s1 + 1;
    // passes[k * ns + q]: key pose k is similar to the q-th key pose of the selection.
    // Computed once, so the search below only compares flags.
    std::vector<std::uint8_t> passes(static_cast<size_t>(np) * ns);
    for (int k = 0; k < np; ++k)
        for (int q = 0; q < ns; ++q) {
            const double s = similarity.similarity(keys[k], keys[s1 + q]);
            passes[static_cast<size_t>(k) * ns + q] = (s > 0.0 && s >= threshold) ? 1 : 0;
        }
    const auto similar = [&](int k, int q) { return passes[static_cast<size_t>(k) * ns + q] != 0; };

    const bool limitDuration = std::isfinite(options.maxDurationRatio) && options.maxDurationRatio > 1.0;
    const double selectionLength = keys[s2] - keys[s1];
    const double minLength = limitDuration ? selectionLength / options.maxDurationRatio : 0.0;
    const double maxLength = limitDuration ? selectionLength * options.maxDurationRatio : 0.0;

    int i = 0;
    while (i <= np - ns) {
        // A candidate must lie wholly before the selection (ending at p_s1 at
        // the latest) or wholly after it (starting at p_s2 at the earliest).
        const bool before = i < s1;
        const bool after = i >= s2;
        if (!(before || after) || !similar(i, 0)) {
            ++i;
            continue;
        }
        const int lastAllowed = before ? s1 : np - 1;
        // Earliest order-preserving match of the inner key poses: the greedy
        // choice leaves the most room for p_j, so no p_j is missed.
        int pos = i;
        bool matched = true;
        for (int q = 1; q < ns - 1 && matched; ++q) {
            int k = pos + 1;
            while (k < lastAllowed && !similar(k, q))
                ++k;
            if (k >= lastAllowed)
                matched = false;
            else
                pos = k;
        }
        int j = -1;
        if (matched)
            for (int k = pos + 1; k <= lastAllowed; ++k) {
                if (!similar(k, ns - 1))
                    continue;
                const double length = keys[k] - keys[i];
                if (limitDuration && length < minLength)
                    continue;
                if (limitDuration && length > maxLength)
                    break;  // later p_j only get longer
                j = k;
                break;
            }
        if (j < 0) {
            ++i;
            continue;
        }
        result.intervals.push_back({keys[i], keys[j], i, j});
        i = j;  // j > i, so the loop always advances
    }
    return result;
}

}  // namespace kinema
