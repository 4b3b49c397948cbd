#include "keyposeextractor.h"

#include "intern/segmentsearch.h"
#include "kmeans.h"
#include "posedistance.h"
#include "posefeatures.h"
#include "reconstruction.h"

#include <motion/forwardkinematics.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <queue>
#include <thread>

namespace kinema {

namespace {

using namespace intern;

// ---------------------------------------------------------------------------

int clampCount(int frames, int count)
{
    if (frames <= 0)
        return 0;
    if (frames == 1)
        return 1;
    return std::clamp(count, 2, frames);
}

std::vector<int> allFrames(int frames)
{
    std::vector<int> out(std::max(frames, 0));
    for (int f = 0; f < frames; ++f)
        out[f] = f;
    return out;
}

int requestedCount(int frames, const KeyPoseTarget& target)
{
    if (target.kind == KeyPoseTarget::Kind::Ratio)
        return KeyPoseExtractor::countForRatio(frames, target.value);
    const double v = target.value;
    const int n = std::isfinite(v) ? static_cast<int>(std::clamp(std::round(v), 0.0, double(frames))) : 2;
    return clampCount(frames, n);
}

// Bisection on the count for a tolerance on the max error. `extract(count)`
// returns a key set (empty when cancelled).
template <typename Extract>
std::vector<int> byTolerance(const Reconstruction& reconstruction, double percent, const Progress& progress,
                             Extract&& extract)
{
    const int frames = reconstruction.motion().frameCount();
    if (frames <= 2)
        return allFrames(frames);
    if (!std::isfinite(percent) || percent < 0.0)
        percent = 0.0;
    int lo = 1;  // counts <= lo fail (2 is tried first)
    int hi = frames;
    std::vector<int> best = allFrames(frames);
    int probe = 2;
    const int steps = static_cast<int>(std::ceil(std::log2(double(frames)))) + 1;
    const double share = 1.0 / steps;
    for (int step = 0; hi - lo > 1; ++step) {
        // Each probe reports within its own share (the count of probes is about log2 frames).
        if (!progress.report(std::min(1.0, step * share)))
            return {};
        std::vector<int> keys =
            extract(probe, progress.range(std::min(1.0, step * share), std::min(1.0, (step + 1) * share)));
        if (keys.empty())
            return {};
        if (reconstruction.error(keys).max <= percent) {
            hi = probe;
            best = std::move(keys);
        } else {
            lo = probe;
        }
        probe = lo + (hi - lo) / 2;
    }
    return best;
}

std::vector<int> finishedKeys(std::vector<int> keys, int frames)
{
    keys = Reconstruction::normalizedKeys(keys, frames);
    if (frames > 0) {
        if (keys.empty() || keys.front() != 0)
            keys.insert(keys.begin(), 0);
        if (keys.back() != frames - 1)
            keys.push_back(frames - 1);
    }
    return keys;
}

}  // namespace

namespace {

// ---------------------------------------------------------------------------
// simplify: exact check against evenly spaced frames, and repair of the max.

struct SegmentErrors {
    std::vector<double> sum, max;  // per key pair, skeleton units
    double total() const
    {
        double t = 0.0;
        for (double v : sum)
            t += v;
        return t;
    }
    double worst() const { return max.empty() ? 0.0 : *std::max_element(max.begin(), max.end()); }
};

SegmentErrors exactErrors(const Reconstruction& reconstruction, const std::vector<int>& keys)
{
    SegmentErrors e;
    const int segments = static_cast<int>(keys.size()) - 1;
    e.sum.assign(std::max(segments, 0), 0.0);
    e.max.assign(std::max(segments, 0), 0.0);
    parallelFor(segments, double(reconstruction.motion().frameCount()) * reconstruction.pointCount(),
                [&](int lo, int hi) {
                    for (int i = lo; i < hi; ++i)
                        e.sum[i] = reconstruction.segmentCost(keys[i], keys[i + 1], e.max[i]);
                });
    return e;
}

// Trades keys until no segment's max exceeds `limit`: a key goes into the
// worst segment (at its best proxy split) and the key whose removal costs
// least, among those whose merged segment stays within the limit, goes out.
void repairMax(const Reconstruction& reconstruction, const SegmentModel& cost, std::vector<int>& keys,
               SegmentErrors& errors, double limit)
{
    const int frames = reconstruction.motion().frameCount();
    std::vector<double> dropCost(frames, kInfinity);
    auto refreshDrop = [&](int i) {
        if (i > 0 && i + 1 < static_cast<int>(keys.size()))
            dropCost[keys[i]] =
                cost.cost(keys[i - 1], keys[i + 1]) - cost.cost(keys[i - 1], keys[i]) - cost.cost(keys[i], keys[i + 1]);
    };
    for (int i = 1; i + 1 < static_cast<int>(keys.size()); ++i)
        refreshDrop(i);
    for (int iteration = 0; iteration < 64; ++iteration) {
        const int w = static_cast<int>(std::max_element(errors.max.begin(), errors.max.end()) - errors.max.begin());
        if (errors.max[w] <= limit)
            return;
        const int a = keys[w], b = keys[w + 1];
        const int p = cost.bestSplit(a, b).at;
        if (p < 0)
            return;
        double leftMax = 0.0, rightMax = 0.0;
        const double leftSum = reconstruction.segmentCost(a, p, leftMax);
        const double rightSum = reconstruction.segmentCost(p, b, rightMax);
        // Candidates to drop: the 16 cheapest by the proxy, away from the new key.
        std::vector<int> order;
        for (int i = 1; i + 1 < static_cast<int>(keys.size()); ++i)
            if (i != w && i != w + 1)
                order.push_back(i);
        const size_t take = std::min<size_t>(16, order.size());
        std::partial_sort(order.begin(), order.begin() + take, order.end(),
                          [&](int x, int y) { return dropCost[keys[x]] < dropCost[keys[y]]; });
        int best = -1;
        double bestIncrease = kInfinity, bestSum = 0.0, bestMax = 0.0;
        for (size_t c = 0; c < take; ++c) {
            const int i = order[c];
            double mergedMax = 0.0;
            const double merged = reconstruction.segmentCost(keys[i - 1], keys[i + 1], mergedMax);
            const double increase = merged - errors.sum[i - 1] - errors.sum[i];
            if (mergedMax <= limit && increase < bestIncrease) {
                best = i;
                bestIncrease = increase;
                bestSum = merged;
                bestMax = mergedMax;
            }
        }
        if (best < 0)
            return;
        // Insert first, then drop (indices after w shift by one).
        keys.insert(keys.begin() + w + 1, p);
        errors.sum[w] = leftSum;
        errors.max[w] = leftMax;
        errors.sum.insert(errors.sum.begin() + w + 1, rightSum);
        errors.max.insert(errors.max.begin() + w + 1, rightMax);
        const int i = best > w ? best + 1 : best;
        dropCost[keys[i]] = kInfinity;
        keys.erase(keys.begin() + i);
        errors.sum[i - 1] = bestSum;
        errors.max[i - 1] = bestMax;
        errors.sum.erase(errors.sum.begin() + i);
        errors.max.erase(errors.max.begin() + i);
        for (int j : {i - 2, i - 1, i, w - 1, w, w + 1, w + 2})
            if (j >= 0 && j < static_cast<int>(keys.size()))
                refreshDrop(j);
    }
}

// The best `count` keys drawn from the union of two sets, by exact dynamic
// programming over the union (segments spanning at most a few of its members,
// and every pair of adjacent even keys), no segment's max above `limit`. The
// evenly spaced set is one of the candidates, so the result is never worse
// than it in mean or max; usually it keeps the optimised keys and takes even
// ones only where those did worse. Too large a problem returns `even`.
std::vector<int> mergeWithEven(const Reconstruction& reconstruction, const std::vector<int>& keys,
                               const std::vector<int>& even, double limit)
{
    std::vector<int> pool;
    std::set_union(keys.begin(), keys.end(), even.begin(), even.end(), std::back_inserter(pool));
    const int m = static_cast<int>(pool.size()), k = static_cast<int>(even.size());
    if (double(m) * k > 4e6 || k < 2)
        return even;
    constexpr int kSpan = 4;
    // Allowed segments from each pool member: the next kSpan, and the next even key.
    std::vector<char> isEven(m, 0);
    for (int i = 0, e = 0; i < m; ++i) {
        while (e < k && even[e] < pool[i])
            ++e;
        isEven[i] = e < k && even[e] == pool[i];
    }
    std::vector<std::vector<std::pair<int, double>>> next(m);  // (pool index, cost)
    std::vector<int> nextEven(m, -1);
    for (int i = m - 2, upcoming = -1; i >= 0; --i) {
        if (isEven[i + 1])
            upcoming = i + 1;
        nextEven[i] = upcoming;
    }
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i + 1 < m; ++i) {
        for (int j = i + 1; j <= std::min(m - 1, i + kSpan); ++j)
            pairs.push_back({i, j});
        if (isEven[i] && nextEven[i] > i + kSpan)
            pairs.push_back({i, nextEven[i]});
    }
    std::vector<double> costs(pairs.size()), maxima(pairs.size());
    parallelFor(static_cast<int>(pairs.size()), double(reconstruction.motion().frameCount()) * kSpan * 40,
                [&](int lo, int hi) {
                    for (int p = lo; p < hi; ++p)
                        costs[p] = reconstruction.segmentCost(pool[pairs[p].first], pool[pairs[p].second], maxima[p]);
                });
    for (size_t p = 0; p < pairs.size(); ++p)
        if (maxima[p] <= limit)
            next[pairs[p].first].push_back({pairs[p].second, costs[p]});
    // best[j][i]: least cost with key j at pool member i.
    std::vector<double> best(m, kInfinity), step(m);
    std::vector<int> back(size_t(k) * m, -1);
    best[0] = 0.0;
    for (int j = 1; j < k; ++j) {
        std::fill(step.begin(), step.end(), kInfinity);
        for (int i = 0; i < m; ++i) {
            if (best[i] == kInfinity)
                continue;
            for (const auto& [to, c] : next[i]) {
                if (best[i] + c < step[to]) {
                    step[to] = best[i] + c;
                    back[size_t(j) * m + to] = i;
                }
            }
        }
        std::swap(best, step);
    }
    if (best[m - 1] == kInfinity)
        return even;
    std::vector<int> out(k);
    for (int j = k - 1, i = m - 1; j >= 0; --j) {
        out[j] = pool[i];
        i = j > 0 ? back[size_t(j) * m + i] : i;
    }
    return out;
}

std::vector<int> simplifyCount(const Reconstruction& reconstruction, const Curve& curve, int count,
                               const Progress& progress)
{
    const int frames = reconstruction.motion().frameCount();
    count = clampCount(frames, count);
    if (count >= frames)
        return allFrames(frames);
    const std::vector<int> even = KeyPoseExtractor::evenlySpaced(frames, count);
    std::vector<int> keys = even;
    // The linear proxy first (no kinematics at all), to convergence; then the
    // quadratic one, which follows the exact rebuild, from where it stopped:
    // one round (an exchange pass and the descent after it) is enough there,
    // further rounds cost ~15% more time for no gain on the shipped clips.
    const LinearCost linear(curve);
    const QuadraticCost cost(curve, reconstruction, &linear);
    SegmentSearch(linear, frames).optimize(keys, progress.range(0.0, 0.3));
    SegmentSearch(cost, frames).optimize(keys, progress.range(0.3, 0.8), 1);
    if (progress.cancelled())
        return {};
    if (keys == even)
        return keys;
    // The guarantee, on the exact rebuild: never worse than evenly spaced in
    // mean or max. Max values are bit-identical to Reconstruction::error's
    // (same segment scan); sums differ only in summation order, hence the margin.
    const SegmentErrors evenErrors = exactErrors(reconstruction, even);
    SegmentErrors errors = exactErrors(reconstruction, keys);
    if (!progress.report(0.9))
        return {};
    const double limit = evenErrors.worst();
    if (errors.worst() > limit)
        repairMax(reconstruction, cost, keys, errors, limit);
    if (errors.worst() > limit || errors.total() > evenErrors.total() * (1.0 - 1e-9)) {
        // Still worse somewhere: the best mix of the two sets.
        keys = mergeWithEven(reconstruction, keys, even, limit);
        if (keys != even)
            errors = exactErrors(reconstruction, keys);
        if (keys == even || errors.worst() > limit || errors.total() > evenErrors.total() * (1.0 - 1e-9))
            return even;
    }
    progress.report(1.0);
    return keys;
}

// ---------------------------------------------------------------------------
// features: where the 17 feature values change distinctly, read as their
// turning points: a frame where a feature peaks or bottoms out scores the
// prominence of that extremum (how far the value rises above, or falls below,
// the deeper of the two valleys, or the lower of the two crests, it stands
// between; the topographic measure, so jitter on a slope or on a crest scores
// next to nothing while a stride's full foot spread scores its whole swing),
// summed over the features. Those are a walk's contact and passing poses, a
// punch's wind-up and reach. Frames are taken by decreasing score, each keeping
// the others at least half the even gap away (then a quarter, ...), and still
// stretches get the midpoints of the widest gaps, so the count is exact.

// Adds the prominence of every crest and every valley of v to `score`. The
// series is first reduced to its turning points (the lowest point between a
// crest and the next higher one is always a valley, so nothing else matters),
// then two monotonic-stack sweeps find, for each crest, the lowest value
// between it and the nearest higher turning point on each side.
void addProminence(const std::vector<double>& v, std::vector<int>& turns, std::vector<double>& values,
                   std::vector<double>& score)
{
    const int n = static_cast<int>(v.size());
    turns.clear();
    turns.push_back(0);
    int direction = 0;
    for (int f = 1; f < n; ++f) {
        const double d = v[f] - v[f - 1];
        if ((d > 0.0 && direction < 0) || (d < 0.0 && direction > 0))
            turns.push_back(f - 1);  // a plateau's last frame stands for it
        if (d != 0.0)
            direction = d > 0.0 ? 1 : -1;
    }
    if (turns.back() != n - 1)
        turns.push_back(n - 1);
    const int m = static_cast<int>(turns.size());
    values.resize(m);
    std::vector<double> leftBase(m), rightBase(m);
    struct Entry {
        double value, lowest;  // lowest: min since the entry below it on the stack
    };
    std::vector<Entry> stack;
    auto sweep = [&](int begin, int end, int step, std::vector<double>& base, bool throughEqual) {
        stack.clear();
        for (int i = begin; i != end; i += step) {
            double lowest = values[i];
            while (!stack.empty() &&
                   (throughEqual ? stack.back().value <= values[i] : stack.back().value < values[i])) {
                lowest = std::min(lowest, stack.back().lowest);
                stack.pop_back();
            }
            base[i] = lowest;  // nothing higher on this side: the valley runs to the clip's end
            stack.push_back({values[i], lowest});
        }
    };
    for (double sign : {1.0, -1.0}) {  // crests, then valleys as crests of -v
        for (int i = 0; i < m; ++i)
            values[i] = sign * v[turns[i]];
        sweep(0, m, 1, leftBase, true);
        sweep(m - 1, -1, -1, rightBase, false);
        for (int i = 1; i + 1 < m; ++i)
            score[turns[i]] += std::max(0.0, values[i] - std::max(leftBase[i], rightBase[i]));
    }
}

std::vector<int> featureExtremes(const std::vector<PoseFeatureVector>& values, int count)
{
    const int n = static_cast<int>(values.size());
    count = clampCount(n, count);
    if (count >= n)
        return allFrames(n);
    const double gap = double(n - 1) / (count - 1);
    // One score per core (features split between them), summed after.
    const int threads = double(n) * kPoseFeatureCount > 2e5 ? std::min(hardwareThreads(), kPoseFeatureCount) : 1;
    std::vector<std::vector<double>> partial(threads, std::vector<double>(n, 0.0));
    parallelFor(threads, 1e9, [&](int lo, int hi) {
        std::vector<double> column(n), turnValues;
        std::vector<int> turns;
        for (int t = lo; t < hi; ++t) {
            for (int i = t; i < kPoseFeatureCount; i += threads) {
                for (int f = 0; f < n; ++f)
                    column[f] = values[f][i];
                addProminence(column, turns, turnValues, partial[t]);
            }
        }
    });
    std::vector<double>& score = partial[0];
    for (int t = 1; t < threads; ++t)
        for (int f = 0; f < n; ++f)
            score[f] += partial[t][f];
    std::vector<int> order;
    for (int f = 1; f + 1 < n; ++f)
        if (score[f] > 1e-12)
            order.push_back(f);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return score[a] != score[b] ? score[a] > score[b] : a < b; });
    std::vector<char> key(n, 0);
    key[0] = key[n - 1] = 1;
    int chosen = 2;
    std::vector<int> blocked(n, 0);
    for (int radius = std::max(1, static_cast<int>(gap / 2.0)); radius >= 1 && chosen < count; radius /= 2) {
        std::fill(blocked.begin(), blocked.end(), 0);
        auto block = [&](int f) {
            for (int g = std::max(0, f - radius); g <= std::min(n - 1, f + radius); ++g)
                blocked[g] = 1;
        };
        for (int f = 0; f < n; ++f)
            if (key[f])
                block(f);
        for (int f : order) {
            if (chosen == count)
                break;
            if (!blocked[f]) {
                key[f] = 1;
                ++chosen;
                block(f);
            }
        }
    }
    std::vector<int> keys;
    for (int f = 0; f < n; ++f)
        if (key[f])
            keys.push_back(f);
    // Still frames: split the widest gaps.
    std::priority_queue<std::pair<int, int>> gaps;  // (length, start)
    for (size_t i = 0; i + 1 < keys.size(); ++i)
        gaps.push({keys[i + 1] - keys[i], -keys[i]});
    while (chosen < count && !gaps.empty()) {
        const auto [length, negativeStart] = gaps.top();
        gaps.pop();
        if (length < 2)
            break;
        const int a = -negativeStart, m = a + length / 2;
        keys.push_back(m);
        ++chosen;
        gaps.push({m - a, -a});
        gaps.push({a + length - m, -m});
    }
    std::sort(keys.begin(), keys.end());
    return keys;
}

// ---------------------------------------------------------------------------
// cluster: the medoids of k-means clusters.

std::vector<int> clusterCount(const Curve& data, int count, const Progress& progress)
{
    const int n = data.frames, dims = data.dims;
    count = clampCount(n, count);
    if (count >= n)
        return allFrames(n);
    if (count <= 2)
        return finishedKeys({}, n);
    const Eigen::Map<const Eigen::MatrixXd> poses(data.data, dims, n);
    KMeansOptions options;
    // Hundreds of keys on a long clip: the bisecting start's log2(k) passes
    // rather than k-means++'s k, and Lloyd's polish only while n x k x dims
    // stays modest.
    options.start = KMeansStart::Bisecting;
    options.maxIterations = double(n) * (count - 2) * dims < 2e8 ? 6 : 0;
    options.progress = [&progress](double fraction) { return progress.report(fraction); };
    const KMeansResult c = kMeans(poses, count - 2, options);
    if (progress.cancelled())
        return {};
    // Members by distance to their mean: the first is the medoid.
    std::vector<std::vector<std::pair<double, int>>> ranked(c.centroids.cols());
    for (int f = 0; f < n; ++f)
        ranked[c.labels[f]].push_back({(poses.col(f) - c.centroids.col(c.labels[f])).squaredNorm(), f});
    std::vector<char> chosen(n, 0);
    chosen[0] = chosen[n - 1] = 1;
    int total = 2;
    for (auto& r : ranked) {
        std::sort(r.begin(), r.end());
        for (const auto& [d, f] : r)
            if (!chosen[f]) {
                chosen[f] = 1;
                ++total;
                break;
            }
    }
    // Fewer distinct clusters than asked (repeated poses): fill with the
    // frames farthest from their cluster mean, the least represented ones.
    if (total < count) {
        std::vector<std::pair<double, int>> spread;
        for (const auto& r : ranked)
            for (const auto& [d, f] : r)
                if (!chosen[f])
                    spread.push_back({-d, f});
        std::sort(spread.begin(), spread.end());
        for (size_t i = 0; i < spread.size() && total < count; ++i, ++total)
            chosen[spread[i].second] = 1;
    }
    std::vector<int> keys;
    for (int f = 0; f < n; ++f)
        if (chosen[f])
            keys.push_back(f);
    // More than asked can happen only if count - 2 clusters plus the ends overlap nothing; trim evenly.
    while (static_cast<int>(keys.size()) > count)
        keys.erase(keys.begin() + keys.size() / 2);
    return keys;
}

Curve alignedPoseCurve(const Motion& motion, const std::vector<Eigen::Vector3d>& positions, const Ground& ground,
                       const std::vector<double>& weights)
{
    const Skeleton& skeleton = motion.skeleton();
    const int points = skeleton.pointCount();
    std::vector<Eigen::Vector3d> aligned(positions);
    parallelFor(motion.frameCount(), double(motion.frameCount()) * points * 10, [&](int lo, int hi) {
        for (int f = lo; f < hi; ++f)
            PoseDistance::transformPositions(skeleton, std::span(aligned.data() + size_t(f) * points, points),
                                             motion.jointCount() > 0 ? motion.rotation(f, 0)
                                                                     : Eigen::Quaterniond::Identity(),
                                             ground, PoseSpace{true, true});
    });
    Curve curve = positionCurve(points, aligned, motion.frameCount(), weights);
    if (curve.storage.empty()) {
        curve.storage.assign(aligned.data()->data(), aligned.data()->data() + aligned.size() * 3);
        curve.data = curve.storage.data();
    }
    return curve;
}

}  // namespace

// ---------------------------------------------------------------------------

std::string_view KeyPoseExtractor::methodName(KeyPoseMethod method)
{
    switch (method) {
    case KeyPoseMethod::Features:
        return "features";
    case KeyPoseMethod::Simplify:
        return "simplify";
    case KeyPoseMethod::Cluster:
        return "cluster";
    }
    return {};
}

std::optional<KeyPoseMethod> KeyPoseExtractor::methodFromName(std::string_view name)
{
    for (KeyPoseMethod m : {KeyPoseMethod::Features, KeyPoseMethod::Simplify, KeyPoseMethod::Cluster})
        if (methodName(m) == name)
            return m;
    return std::nullopt;
}

int KeyPoseExtractor::countForRatio(int frameCount, double ratio)
{
    if (frameCount <= 0)
        return 0;
    const double wanted = std::isfinite(ratio) ? std::round(std::max(ratio, 0.0) * frameCount) : 2.0;
    return clampCount(frameCount, static_cast<int>(std::min(wanted, double(frameCount))));
}

std::vector<int> KeyPoseExtractor::evenlySpaced(int frameCount, int count)
{
    count = clampCount(frameCount, count);
    if (count <= 1)
        return allFrames(count);
    std::vector<int> out(count);
    for (int i = 0; i < count; ++i)
        out[i] = static_cast<int>(std::llround(double(i) * (frameCount - 1) / (count - 1)));
    return out;
}

std::vector<int> KeyPoseExtractor::extract(const Motion& motion, KeyPoseMethod method, const KeyPoseOptions& options)
{
    switch (method) {
    case KeyPoseMethod::Features:
        return features(motion, options);
    case KeyPoseMethod::Simplify:
        return simplify(motion, options);
    case KeyPoseMethod::Cluster:
        return cluster(motion, options);
    }
    return {};
}

std::vector<int> KeyPoseExtractor::features(const Motion& motion, const KeyPoseOptions& options)
{
    const int frames = motion.frameCount();
    if (frames <= 2 || motion.skeleton().pointCount() == 0)
        return allFrames(frames);
    Progress progress(options.progress);
    std::vector<Eigen::Vector3d> positions = forwardKinematicsAll(motion);
    const Ground ground = estimateGround(motion, positions);
    const std::vector<PoseFeatureVector> values = PoseFeatures::compute(motion, positions, ground);
    auto run = [&](int count, const Progress& p) {
        return p.report(0.0) ? featureExtremes(values, count) : std::vector<int>{};
    };
    std::vector<int> keys;
    if (options.target.kind == KeyPoseTarget::Kind::Tolerance) {
        const Reconstruction reconstruction(motion, std::move(positions));
        keys = byTolerance(reconstruction, options.target.value, progress,
                           [&](int count, const Progress& p) { return run(count, p); });
    } else {
        keys = run(requestedCount(frames, options.target), progress);
    }
    if (progress.cancelled() || !progress.report(1.0))
        return {};
    return keys;
}

std::vector<int> KeyPoseExtractor::simplify(const Motion& motion, const KeyPoseOptions& options)
{
    const int frames = motion.frameCount();
    if (frames <= 2 || motion.skeleton().pointCount() == 0)
        return allFrames(frames);
    Progress progress(options.progress);
    const Reconstruction reconstruction(motion);
    const Curve curve =
        positionCurve(motion.skeleton().pointCount(), reconstruction.originalPositions(), frames, options.pointWeights);
    std::vector<int> keys;
    if (options.target.kind == KeyPoseTarget::Kind::Tolerance) {
        keys = byTolerance(reconstruction, options.target.value, progress, [&](int count, const Progress& p) {
            return simplifyCount(reconstruction, curve, count, p);
        });
    } else {
        keys = simplifyCount(reconstruction, curve, requestedCount(frames, options.target), progress);
    }
    if (progress.cancelled() || !progress.report(1.0))
        return {};
    return keys;
}

std::vector<int> KeyPoseExtractor::cluster(const Motion& motion, const KeyPoseOptions& options)
{
    const int frames = motion.frameCount();
    if (frames <= 2 || motion.skeleton().pointCount() == 0)
        return allFrames(frames);
    Progress progress(options.progress);
    std::vector<Eigen::Vector3d> positions = forwardKinematicsAll(motion);
    const Ground ground = estimateGround(motion, positions);
    const Curve data = alignedPoseCurve(motion, positions, ground, options.pointWeights);
    std::vector<int> keys;
    if (options.target.kind == KeyPoseTarget::Kind::Tolerance) {
        const Reconstruction reconstruction(motion, std::move(positions));
        keys = byTolerance(reconstruction, options.target.value, progress,
                           [&](int count, const Progress& p) { return clusterCount(data, count, p); });
    } else {
        keys = clusterCount(data, requestedCount(frames, options.target), progress);
    }
    if (progress.cancelled() || !progress.report(1.0))
        return {};
    return keys;
}

KeyPoseExtractor::Optimum KeyPoseExtractor::optimal(const Motion& motion, int count, int window,
                                                    const std::function<bool(double)>& callback)
{
    Optimum result;
    const int n = motion.frameCount();
    const int k = clampCount(n, count);
    if (k >= n || n <= 2) {
        result.frames = allFrames(n);
        result.largestGap = n > 1 ? 1 : 0;
        result.window = result.largestGap;
        return result;
    }
    if (double(k) * n > 5e7)
        return result;
    Progress progress(callback);
    const Reconstruction reconstruction(motion);
    const int evenGap = (n - 2) / (k - 1) + 1;
    int w = window > 0 ? window : 4 * evenGap;
    for (int attempt = 0;; ++attempt) {
        w = std::clamp(w, evenGap, n - 1);
        if (double(n) * w > 2.5e7)
            return result;
        // cost[a * w + (l - 1)]: rebuild error of the frames between a and a + l.
        std::vector<double> cost(size_t(n) * w, kInfinity);
        const int block = 64;
        for (int start = 0; start < n - 1; start += block) {
            const int end = std::min(n - 1, start + block);
            parallelFor(end - start, 1e9, [&](int lo, int hi) {
                for (int a = start + lo; a < start + hi; ++a)
                    for (int l = 1; l <= w && a + l < n; ++l)
                        cost[size_t(a) * w + l - 1] = reconstruction.segmentCost(a, a + l);
            });
            // Each widening (4x the work) gets the next half of what is left.
            const double done = 1.0 - std::pow(0.5, attempt);
            if (!progress.report(0.99 * (done + std::pow(0.5, attempt + 1) * end / (n - 1))))
                return result;
        }
        // best[b] for key j at frame b; back[j][b] the gap to key j - 1.
        std::vector<double> best(n, kInfinity), next(n, kInfinity);
        std::vector<std::uint16_t> back(size_t(k) * n, 0);
        best[0] = 0.0;
        for (int j = 1; j < k; ++j) {
            std::fill(next.begin(), next.end(), kInfinity);
            // Key j sits at least j frames in and leaves room for the keys after it.
            const int lo = j, hi = n - 1 - (k - 1 - j);
            for (int b = lo; b <= (j == k - 1 ? n - 1 : hi); ++b) {
                if (j == k - 1 && b != n - 1)
                    continue;
                double v = kInfinity;
                int gap = 0;
                for (int l = 1; l <= w && b - l >= j - 1; ++l) {
                    const double c = best[b - l] + cost[size_t(b - l) * w + l - 1];
                    if (c < v)
                        v = c, gap = l;
                }
                next[b] = v;
                back[size_t(j) * n + b] = static_cast<std::uint16_t>(gap);
            }
            std::swap(best, next);
        }
        result.totalCost = best[n - 1];
        result.frames.assign(k, 0);
        int b = n - 1;
        result.largestGap = 0;
        for (int j = k - 1; j > 0; --j) {
            result.frames[j] = b;
            const int gap = back[size_t(j) * n + b];
            result.largestGap = std::max(result.largestGap, gap);
            b -= gap;
        }
        result.frames[0] = b;
        result.window = w;
        // Accept only a bound at least twice the largest gap the optimum uses;
        // else widen it and solve again.
        if (2 * result.largestGap <= w || w >= n - 1 || w > 65535 / 2)
            break;
        w *= 2;
    }
    progress.report(1.0);
    return result;
}

}  // namespace kinema
