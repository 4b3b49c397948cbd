#include "keyposeextractor.h"

#include "posedistance.h"
#include "posefeatures.h"
#include "reconstruction.h"
#include "intern/segmentsearch.h"

#include <motion/forwardkinematics.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <queue>
#include <thread>

namespace kinema {

namespace {

using namespace detail;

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
        std::vector<int> keys = extract(probe, progress.range(std::min(1.0, step * share), std::min(1.0, (step + 1) * share)));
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
            dropCost[keys[i]] = cost.cost(keys[i - 1], keys[i + 1]) - cost.cost(keys[i - 1], keys[i]) -
                                cost.cost(keys[i], keys[i + 1]);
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

std::vector<int> simplifyCount(const Reconstruction& reconstruction, const Curve& curve, int count,
                               const Progress& progress)
{
    const int frames = reconstruction.motion().frameCount();
    count = clampCount(frames, count);
    if (count >= frames)
        return allFrames(frames);
    const std::vector<int> even = KeyPoseExtractor::evenlySpaced(frames, count);
    std::vector<int> keys = even;
    // The linear proxy first (no kinematics at all), then the quadratic one
    // that follows the exact rebuild, starting from where the first stopped.
    const LinearCost linear(curve);
    const QuadraticCost cost(curve, reconstruction, &linear);
    auto T = [] { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); };
    double t0 = T();
    SegmentSearch(linear, frames).optimize(keys, progress.range(0.0, 0.3));
    double t1 = T();
    SegmentSearch(cost, frames).optimize(keys, progress.range(0.3, 0.8));
    double t2 = T();
    if (getenv("KP_TRACE")) fprintf(stderr, "linear %.0f quad %.0f ms\n", (t1-t0)*1e3, (t2-t1)*1e3);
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
    if (errors.worst() > limit || errors.total() > evenErrors.total() * (1.0 - 1e-9))
        return even;
    if (getenv("KP_TRACE")) fprintf(stderr, "guard %.0f ms\n", (T()-t2)*1e3);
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

// Prominence of every local maximum of v (0 elsewhere), by two monotonic-stack
// passes: the lowest value between f and the nearest higher sample on each side.
void addProminence(const std::vector<double>& v, std::vector<double>& score)
{
    const int n = static_cast<int>(v.size());
    std::vector<double> leftBase(n), rightBase(n);
    struct Entry {
        double value, lowest;  // lowest: min of v since the entry below it on the stack
    };
    std::vector<Entry> stack;
    auto sweep = [&](int begin, int end, int step, std::vector<double>& base, bool throughEqual) {
        stack.clear();
        for (int f = begin; f != end; f += step) {
            double lowest = v[f];
            while (!stack.empty() && (throughEqual ? stack.back().value <= v[f] : stack.back().value < v[f])) {
                lowest = std::min(lowest, stack.back().lowest);
                stack.pop_back();
            }
            // Nothing higher on this side: the valley runs to the end of the clip.
            base[f] = lowest;
            stack.push_back({v[f], lowest});
        }
    };
    sweep(0, n, 1, leftBase, true);
    sweep(n - 1, -1, -1, rightBase, false);
    for (int f = 1; f + 1 < n; ++f)
        score[f] += std::max(0.0, v[f] - std::max(leftBase[f], rightBase[f]));
}

std::vector<int> featureExtremes(const std::vector<PoseFeatureVector>& values, int count)
{
    const int n = static_cast<int>(values.size());
    count = clampCount(n, count);
    if (count >= n)
        return allFrames(n);
    const double gap = double(n - 1) / (count - 1);
    std::vector<double> score(n, 0.0), column(n);
    for (int i = 0; i < kPoseFeatureCount; ++i) {
        for (int f = 0; f < n; ++f)
            column[f] = values[f][i];
        addProminence(column, score);  // crests
        for (double& c : column)
            c = -c;
        addProminence(column, score);  // valleys
    }
    std::vector<int> order;
    for (int f = 1; f + 1 < n; ++f)
        if (score[f] > 1e-12)
            order.push_back(f);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score[a] > score[b]; });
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
// cluster: bisecting k-means, then Lloyd iterations when affordable.

struct Clusters {
    std::vector<int> label;     // per frame
    std::vector<double> means;  // clusters x dims
    int count = 0;
};

double squaredDistance(const double* a, const double* b, int dims)
{
    double s = 0.0;
    for (int d = 0; d < dims; ++d)
        s += (a[d] - b[d]) * (a[d] - b[d]);
    return s;
}

Clusters kMeans(const Curve& data, int wanted, const Progress& progress)
{
    const int n = data.frames, dims = data.dims;
    Clusters c;
    c.label.assign(n, 0);
    std::vector<std::vector<int>> members(1, allFrames(n));
    auto meanOf = [&](const std::vector<int>& m, double* out) {
        std::fill(out, out + dims, 0.0);
        for (int f : m)
            for (int d = 0; d < dims; ++d)
                out[d] += data.row(f)[d];
        for (int d = 0; d < dims; ++d)
            out[d] /= std::max<size_t>(m.size(), 1);
    };
    auto sseOf = [&](const std::vector<int>& m, const double* mean) {
        double s = 0.0;
        for (int f : m)
            s += squaredDistance(data.row(f), mean, dims);
        return s;
    };
    std::vector<double> mean(dims);
    meanOf(members[0], mean.data());
    std::priority_queue<std::pair<double, int>> bySse;
    bySse.push({sseOf(members[0], mean.data()), 0});
    std::vector<double> m0(dims), m1(dims);
    while (static_cast<int>(members.size()) < wanted && !bySse.empty()) {
        const auto [sse, index] = bySse.top();
        bySse.pop();
        std::vector<int>& group = members[index];
        if (sse <= 0.0 || group.size() < 2)
            break;
        // Two-means seeded by the farthest member from the mean and the
        // farthest from that one: deterministic, and splits along the spread.
        meanOf(group, mean.data());
        int s0 = group[0], s1 = group[0];
        double far = -1.0;
        for (int f : group)
            if (const double d = squaredDistance(data.row(f), mean.data(), dims); d > far)
                far = d, s0 = f;
        far = -1.0;
        for (int f : group)
            if (const double d = squaredDistance(data.row(f), data.row(s0), dims); d > far)
                far = d, s1 = f;
        std::copy(data.row(s0), data.row(s0) + dims, m0.begin());
        std::copy(data.row(s1), data.row(s1) + dims, m1.begin());
        std::vector<int> a, b;
        for (int iteration = 0; iteration < 8; ++iteration) {
            std::vector<int> na, nb;
            for (int f : group)
                (squaredDistance(data.row(f), m0.data(), dims) <= squaredDistance(data.row(f), m1.data(), dims) ? na
                                                                                                                : nb)
                    .push_back(f);
            if (na.empty() || nb.empty())
                break;
            const bool same = na == a;
            a = std::move(na);
            b = std::move(nb);
            meanOf(a, m0.data());
            meanOf(b, m1.data());
            if (same)
                break;
        }
        if (a.empty() || b.empty()) {
            bySse.push({0.0, index});  // identical poses: cannot split
            continue;
        }
        group = std::move(a);
        members.push_back(std::move(b));
        bySse.push({sseOf(members[index], m0.data()), index});
        bySse.push({sseOf(members.back(), m1.data()), static_cast<int>(members.size()) - 1});
        if (!progress.report(0.8 * members.size() / wanted))
            return c;
    }
    c.count = static_cast<int>(members.size());
    c.means.assign(static_cast<size_t>(c.count) * dims, 0.0);
    for (int k = 0; k < c.count; ++k) {
        meanOf(members[k], c.means.data() + size_t(k) * dims);
        for (int f : members[k])
            c.label[f] = k;
    }
    // Lloyd iterations polish the bisection when n x k x dims stays modest.
    const int iterations = double(n) * c.count * dims < 2e8 ? 6 : 0;
    for (int iteration = 0; iteration < iterations; ++iteration) {
        std::atomic<int> changed{0};
        parallelFor(n, double(c.count) * dims * n, [&](int lo, int hi) {
            int local = 0;
            for (int f = lo; f < hi; ++f) {
                int best = c.label[f];
                double bestD = squaredDistance(data.row(f), c.means.data() + size_t(best) * dims, dims);
                for (int k = 0; k < c.count; ++k)
                    if (const double d = squaredDistance(data.row(f), c.means.data() + size_t(k) * dims, dims);
                        d < bestD)
                        bestD = d, best = k;
                local += best != c.label[f];
                c.label[f] = best;
            }
            changed += local;
        });
        std::vector<int> sizes(c.count, 0);
        std::vector<double> sums(c.means.size(), 0.0);
        for (int f = 0; f < n; ++f) {
            ++sizes[c.label[f]];
            for (int d = 0; d < dims; ++d)
                sums[size_t(c.label[f]) * dims + d] += data.row(f)[d];
        }
        for (int k = 0; k < c.count; ++k)
            if (sizes[k] > 0)  // an emptied cluster keeps its mean
                for (int d = 0; d < dims; ++d)
                    c.means[size_t(k) * dims + d] = sums[size_t(k) * dims + d] / sizes[k];
        if (!progress.report(0.8 + 0.2 * (iteration + 1) / iterations) || changed == 0)
            break;
    }
    return c;
}

std::vector<int> clusterCount(const Curve& data, int count, const Progress& progress)
{
    const int n = data.frames, dims = data.dims;
    count = clampCount(n, count);
    if (count >= n)
        return allFrames(n);
    if (count <= 2)
        return finishedKeys({}, n);
    const Clusters c = kMeans(data, count - 2, progress);
    if (progress.cancelled())
        return {};
    // Members by distance to their mean: the first is the medoid.
    std::vector<std::vector<std::pair<double, int>>> ranked(c.count);
    for (int f = 0; f < n; ++f)
        ranked[c.label[f]].push_back({squaredDistance(data.row(f), c.means.data() + size_t(c.label[f]) * dims, dims), f});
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
    int w = window > 0 ? window : 3 * evenGap;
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
