#include "timewarp.h"

#include <runtime/parallel.h>

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <thread>
#include <utility>

namespace kinema {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

enum Step : std::uint8_t { Diagonal = 0, Up = 1, Left = 2, Start = 3 };

using FloatArray = Eigen::Map<Eigen::ArrayXf>;
using ConstFloatArray = Eigen::Map<const Eigen::ArrayXf>;

struct Band {
    std::vector<int> lo, hi;
    std::vector<long long> offset;  // first back-pointer of each row
    long long cells = 0;
};

Band makeBand(int n, int m, int halfWidth)
{
    Band band;
    band.lo.resize(n);
    band.hi.resize(n);
    band.offset.resize(n);
    const double slope = n > 1 ? static_cast<double>(m - 1) / (n - 1) : 0.0;
    for (int i = 0; i < n; ++i) {
        if (halfWidth < 0 || n == 1) {
            band.lo[i] = 0;
            band.hi[i] = m - 1;
        } else {
            const double c = i * slope;
            band.lo[i] = std::clamp(static_cast<int>(std::ceil(c - halfWidth - 1e-9)), 0, m - 1);
            band.hi[i] = std::clamp(static_cast<int>(std::floor(c + halfWidth + 1e-9)), 0, m - 1);
        }
    }
    band.hi[n - 1] = m - 1;
    // A steep diagonal can leave a gap between rows; a row must start no later
    // than one column after the previous row ends, or no path gets through.
    for (int i = 1; i < n; ++i) {
        band.lo[i] = std::min(band.lo[i], band.hi[i - 1] + 1);
        band.hi[i] = std::max(band.hi[i], band.lo[i]);
    }
    for (int i = 0; i < n; ++i) {
        band.offset[i] = band.cells;
        band.cells += band.hi[i] - band.lo[i] + 1;
    }
    return band;
}

// The staircase of the path turned into a smooth, strictly increasing map
// from B's frames to A's (fractional) frames.
std::vector<double> warpFunction(const std::vector<std::pair<int, int>>& path, int n, int m, double sigma)
{
    std::vector<double> sum(m, 0.0), count(m, 0.0);
    for (const auto& [i, j] : path) {
        sum[j] += i;
        count[j] += 1.0;
    }
    std::vector<double> raw(m);
    for (int j = 0; j < m; ++j)
        raw[j] = count[j] > 0.0 ? sum[j] / count[j] : (j > 0 ? raw[j - 1] : 0.0);
    if (m == 1)
        return {0.5 * (n - 1)};
    // DTW pins the corners; the function does too, which also makes the odd
    // reflection below keep the ends exactly where they are.
    raw.front() = 0.0;
    raw.back() = n - 1;

    std::vector<double> out = raw;
    const bool smooth = std::isfinite(sigma) && sigma > 0.0;
    const int radius = smooth ? static_cast<int>(std::min<double>(m - 1, std::ceil(3.0 * sigma))) : 0;
    if (radius > 0) {
        std::vector<double> kernel(radius + 1);
        for (int k = 0; k <= radius; ++k)
            kernel[k] = std::exp(-0.5 * (k / sigma) * (k / sigma));
        // Odd reflection about both ends: the extended sequence stays monotone,
        // a positive kernel keeps it monotone, and the ends stay pinned.
        const auto extended = [&](int j) {
            if (j < 0)
                return 2.0 * raw.front() - raw[-j];
            if (j >= m)
                return 2.0 * raw.back() - raw[2 * (m - 1) - j];
            return raw[j];
        };
        for (int j = 0; j < m; ++j) {
            double acc = kernel[0] * raw[j], weight = kernel[0];
            for (int k = 1; k <= radius; ++k) {
                acc += kernel[k] * (extended(j - k) + extended(j + k));
                weight += 2.0 * kernel[k];
            }
            out[j] = acc / weight;
        }
    }
    // A tiny share of the straight line makes flat steps (B holding while A
    // moves on) strictly increasing, so the inverse is a function; it moves
    // no value by more than a thousandth of A's length.
    constexpr double kLinearShare = 1e-3;
    const double slope = static_cast<double>(n - 1) / (m - 1);
    for (int j = 0; j < m; ++j)
        out[j] = (1.0 - kLinearShare) * out[j] + kLinearShare * slope * j;
    for (int j = 1; j < m; ++j)
        out[j] = std::max(out[j], out[j - 1]);  // guards rounding only
    out.front() = 0.0;
    out.back() = n - 1;
    return out;
}

std::vector<double> inverseFunction(const std::vector<double>& aOfB, int n)
{
    const int m = static_cast<int>(aOfB.size());
    std::vector<double> out(n, 0.0);
    if (m == 1)
        return out;
    int j = 0;
    for (int i = 0; i < n; ++i) {
        while (j + 1 < m - 1 && aOfB[j + 1] < i)
            ++j;
        const double a0 = aOfB[j], a1 = aOfB[j + 1];
        const double t = a1 > a0 ? std::clamp((i - a0) / (a1 - a0), 0.0, 1.0) : 0.5;
        out[i] = j + t;
    }
    if (n == 1)
        out[0] = 0.5 * (m - 1);
    return out;
}

// Below this many cells, strips cost more than they save.
constexpr long long kParallelCells = 1LL << 18;
// Strips of at least this many columns, at most one per thread.
constexpr int kStripColumns = 500;

// Distances from one frame of A (17 values at `a`) to w frames of B (feature
// k of frame j at bt[k * stride + j]), as one fused expression: a single
// vectorised pass over B instead of 17 passes through a buffer.
template <size_t... k>
auto featureDistances(const float* bt, size_t stride, int w, const float* a, std::index_sequence<k...>)
{
    return ((ConstFloatArray(bt + k * stride, w) - a[k]).square() + ...).sqrt();
}

struct Grid {
    int n = 0, m = 0;
    const Band& band;
    const float* av;      // n x K, row-major
    const float* bt;      // K x m, feature-major
    std::uint8_t* steps;  // back-pointer of every band cell, row after row (Band::offset)
};

// A strip of columns [c0, c1] of the recurrence, run over every row. Every
// strip but the last publishes D(i, c1) of each row in `boundary` and counts
// its finished rows in `published`, for the strip to its right, which runs
// one row behind it on another thread.
struct Strip {
    int c0 = 0, c1 = 0;
    // Rows of D shifted by one: index c shifts to c + 1, so index -1 exists
    // and holds D(., -1) = inf (or the boundary of the strip to the left).
    std::vector<float> prevRow, currRow;
    std::vector<float> dist, best;
    std::vector<float> boundary;
    std::atomic<int> published{0};
    float lastCost = kInf;  // D(n-1, c1) once every row has run

    Strip(int first, int last, int m, int n, bool publishes)
        : c0(first), c1(last), prevRow(m + 1, kInf), currRow(m + 1, kInf), dist(last - first + 1),
          best(last - first + 1), boundary(publishes ? n : 0, kInf)
    {
    }
};

// Every row of the strip. `left`, for every strip but the first, is the
// strip to its left, running beside this one: row i waits until it has
// published D(i, c0 - 1).
void runStrip(const Grid& g, Strip& s, const Strip* left)
{
    constexpr int K = kPoseFeatureCount;
    const int n = g.n, m = g.m, c0 = s.c0, c1 = s.c1;
    const bool publish = !s.boundary.empty();
    // Raw pointers, held here: the back-pointer stores are bytes, which may
    // alias anything, so pointers read through `s` would be read again after
    // every store.
    float* prevRow = s.prevRow.data();
    float* currRow = s.currRow.data();
    float* const dist = s.dist.data();
    float* const best = s.best.data();

    for (int i = 0; i < n; ++i) {
        const int lo = std::max(g.band.lo[i], c0), hi = std::min(g.band.hi[i], c1);
        float* curr = currRow + 1;  // curr[j] = D(i, j)
        const float* prev = prevRow + 1;
        if (left) {
            for (int spins = 0; left->published.load(std::memory_order_acquire) <= i; ++spins)
                if (spins > 64)
                    std::this_thread::yield();
            curr[c0 - 1] = left->boundary[i];
        }
        const int nextLo = i + 1 < n ? std::max(g.band.lo[i + 1], c0) : lo;
        const int nextHi = i + 1 < n ? std::min(g.band.hi[i + 1], c1) : hi;
        if (lo > hi) {
            // Nothing of this row here; what the next row reads must be inf.
            for (int j = std::max(c0, nextLo - 1); j <= nextHi; ++j)
                curr[j] = kInf;
        } else {
            const int w = hi - lo + 1;
            FloatArray d(dist, w);
            d = featureDistances(g.bt + lo, static_cast<size_t>(m), w, g.av + static_cast<size_t>(i) * K,
                                 std::make_index_sequence<K>());

            // The array still holds row i-2: clear what row i+1 may read outside row i's band.
            if (lo > c0)
                curr[lo - 1] = kInf;
            for (int j = hi + 1; j <= nextHi; ++j)
                curr[j] = kInf;

            std::uint8_t* step = g.steps + g.band.offset[i] + (lo - g.band.lo[i]);
            if (i == 0) {
                float acc = lo == 0 ? 0.0f : curr[lo - 1];
                for (int j = 0; j < w; ++j) {
                    acc += dist[j];
                    curr[lo + j] = acc;
                    step[j] = Left;
                }
                if (lo == 0)
                    step[0] = Start;
            } else {
                // Vertical and diagonal predecessors in one vector pass; only
                // the horizontal chain is serial, and the back-pointer choice
                // rides along off its critical path.
                FloatArray bv(best, w);
                bv = d + ConstFloatArray(prev + lo, w).min(ConstFloatArray(prev + lo - 1, w));
                float left = curr[lo - 1];
                for (int j = 0; j < w; ++j) {
                    const float side = dist[j] + left;
                    const bool horizontal = side < bv[j];
                    const bool vertical = prev[lo + j] < prev[lo + j - 1];  // ties prefer the diagonal
                    step[j] = horizontal ? Left : (vertical ? Up : Diagonal);
                    left = horizontal ? side : bv[j];
                    curr[lo + j] = left;
                }
            }
        }
        if (publish) {
            s.boundary[i] = hi == c1 && lo <= hi ? curr[c1] : kInf;
            s.published.store(i + 1, std::memory_order_release);
        }
        std::swap(prevRow, currRow);
    }
    s.lastCost = prevRow[c1 + 1];
}

}  // namespace

TimeWarp::Result TimeWarp::align(std::span<const PoseFeatureVector> a, std::span<const PoseFeatureVector> b,
                                 const Options& options)
{
    Result result;
    const int n = static_cast<int>(a.size());
    const int m = static_cast<int>(b.size());
    if (n == 0 || m == 0)
        return result;
    constexpr int K = kPoseFeatureCount;

    // A band as wide as B is no band.
    int halfWidth = options.band < 0 || options.band >= m ? -1 : options.band;
    const auto bandCells = [&](int w) { return w < 0 ? static_cast<long long>(n) * m : (2LL * w + 1) * n; };
    if (bandCells(halfWidth) > kMaxCells)
        halfWidth = static_cast<int>(std::max(0LL, (kMaxCells / n - 1) / 2));
    const Band band = makeBand(n, m, halfWidth);
    result.band = halfWidth;

    // A row-major (a frame's 17 values together), B feature-major (one
    // feature of all B frames together) so a row's distances stream over B.
    std::vector<float> av(static_cast<size_t>(n) * K), bt(static_cast<size_t>(K) * m);
    const auto finite = [](double v) { return std::isfinite(v) ? static_cast<float>(v) : 0.0f; };
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < K; ++k)
            av[static_cast<size_t>(i) * K + k] = finite(a[i][k]);
    for (int j = 0; j < m; ++j)
        for (int k = 0; k < K; ++k)
            bt[static_cast<size_t>(k) * m + j] = finite(b[j][k]);

    // Every cell is written before it is read: no zero fill of megabytes.
    const std::unique_ptr<std::uint8_t[]> steps(new std::uint8_t[band.cells]);
    const Grid grid{n, m, band, av.data(), bt.data(), steps.get()};
    // Without a band every row has work in every column, so the columns are
    // cut into strips, one per thread, and each strip runs one row behind
    // the strip to its left: a pipeline whose threads meet once per row.
    // The recurrence gives the same bits however it is cut. A diagonal band
    // puts whole rows in one strip, so it stays whole (it is cheap anyway).
    const bool strips = halfWidth < 0 && static_cast<long long>(n) * m >= kParallelCells && m >= 2 * kStripColumns;
    const int stripCount = strips ? std::min(runtime::concurrency(), m / kStripColumns) : 1;
    std::deque<Strip> parts;
    for (int p = 0; p < stripCount; ++p)
        parts.emplace_back(static_cast<int>(static_cast<long long>(m) * p / stripCount),
                           static_cast<int>(static_cast<long long>(m) * (p + 1) / stripCount) - 1, m, n,
                           p + 1 < stripCount);
    {
        // The strips but the last each get a thread, started left to right,
        // and the caller runs the last. A job that finds no thread runs on
        // the caller at once, which is safe: the strip it waits for is then
        // running or done.
        std::vector<std::unique_ptr<runtime::BackgroundJob>> beside;
        for (int p = 0; p + 1 < stripCount; ++p)
            beside.push_back(std::make_unique<runtime::BackgroundJob>(
                [&, p] { runStrip(grid, parts[p], p > 0 ? &parts[p - 1] : nullptr); }));
        runStrip(grid, parts.back(), stripCount > 1 ? &parts[stripCount - 2] : nullptr);
        for (auto& job : beside)
            job->wait();
    }
    result.cost = parts.back().lastCost;

    result.path.reserve(static_cast<size_t>(n) + m);
    int i = n - 1, j = m - 1;
    for (int guard = 0; guard <= n + m; ++guard) {
        result.path.emplace_back(i, j);
        if (i == 0 && j == 0)
            break;
        const std::uint8_t s = steps[band.offset[i] + (j - band.lo[i])];
        if (s == Diagonal) {
            --i;
            --j;
        } else if (s == Up) {
            --i;
        } else {
            --j;
        }
        // Cannot leave the band with consistent pointers; a corrupt one ends the walk.
        if (i < 0 || j < 0 || j < band.lo[i] || j > band.hi[i])
            break;
    }
    std::reverse(result.path.begin(), result.path.end());
    if (result.path.front() != std::pair<int, int>(0, 0)) {
        // Not reachable with the band construction above; keep the contract anyway.
        result = {};
        return result;
    }
    result.meanCost = result.cost / static_cast<double>(result.path.size());
    result.aTimeOfB = warpFunction(result.path, n, m, options.smoothing);
    result.bTimeOfA = inverseFunction(result.aTimeOfB, n);
    return result;
}

TimeWarp::Result TimeWarp::align(const Motion& a, int aFirst, int aLast, const Motion& b, int bFirst, int bLast,
                                 const Options& options)
{
    if (a.frameCount() <= 0 || b.frameCount() <= 0)
        return {};
    const auto clampRange = [](const Motion& motion, int& first, int& last) {
        if (first > last)
            std::swap(first, last);
        first = std::clamp(first, 0, motion.frameCount() - 1);
        last = std::clamp(last, 0, motion.frameCount() - 1);
    };
    clampRange(a, aFirst, aLast);
    clampRange(b, bFirst, bLast);
    const std::vector<PoseFeatureVector> featuresA = PoseFeatures::compute(a);
    const std::vector<PoseFeatureVector> featuresB = &a == &b ? featuresA : PoseFeatures::compute(b);
    if (static_cast<int>(featuresA.size()) <= aLast || static_cast<int>(featuresB.size()) <= bLast)
        return {};
    return align(std::span(featuresA).subspan(aFirst, aLast - aFirst + 1),
                 std::span(featuresB).subspan(bFirst, bLast - bFirst + 1), options);
}

double TimeWarp::evaluate(std::span<const double> function, double index)
{
    if (function.empty())
        return 0.0;
    if (!std::isfinite(index) || index <= 0.0)
        return !std::isfinite(index) && index > 0.0 ? function.back() : function.front();
    const double last = static_cast<double>(function.size() - 1);
    if (index >= last)
        return function.back();
    const size_t k = static_cast<size_t>(index);
    const double t = index - static_cast<double>(k);
    return function[k] + t * (function[k + 1] - function[k]);
}

}  // namespace kinema
