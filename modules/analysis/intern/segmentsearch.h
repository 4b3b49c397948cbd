#pragma once

// Private to the analysis module (included by keyposeextractor.cpp only): the
// segment cost models and the local search of KeyPoseExtractor::simplify.
// Header-only so the module's source list stays as it is.

#include "../reconstruction.h"

#include <runtime/parallel.h>

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <span>
#include <unordered_map>
#include <vector>

namespace kinema::intern {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Threads the loops may run on; for sizing only: a split by it would make
// results depend on the machine.
inline int hardwareThreads()
{
    return runtime::concurrency();
}

// Runs work(begin, end) over pieces of [0, count) on the runtime's threads,
// `workUnits` being the whole loop's rough cost. The pieces depend on count
// and workUnits only.
template <typename Work> void parallelFor(int count, double workUnits, Work&& work)
{
    const double perItem = count > 0 ? workUnits / count : 0.0;
    runtime::parallelFor(count, runtime::grainFor(count, perItem),
                         [&work](long begin, long end) { work(int(begin), int(end)); });
}

// Fractions of one overall progress bar; the cancel flag is shared by every sub-range.
class Progress {
public:
    explicit Progress(const std::function<bool(double)>& callback) : m_callback(&callback) {}
    Progress range(double lo, double hi) const
    {
        Progress p = *this;
        p.m_lo = m_lo + (m_hi - m_lo) * lo;
        p.m_hi = m_lo + (m_hi - m_lo) * hi;
        return p;
    }
    bool report(double fraction) const
    {
        if (*m_cancelled)
            return false;
        if (*m_callback && !(*m_callback)(m_lo + (m_hi - m_lo) * std::clamp(fraction, 0.0, 1.0)))
            *m_cancelled = true;
        return !*m_cancelled;
    }
    bool cancelled() const { return *m_cancelled; }

private:
    const std::function<bool(double)>* m_callback;
    std::shared_ptr<bool> m_cancelled = std::make_shared<bool>(false);
    double m_lo = 0.0, m_hi = 1.0;
};

// ---------------------------------------------------------------------------
// A curve sampled at every frame, frame-major: world positions (scaled by
// sqrt(w_j) per point, so squared distances are eq. 1) or the 17 features.
// Views the caller's positions when every weight is 1, to spare a 45 MB copy.
struct Curve {
    int frames = 0;
    int dims = 0;
    const double* data = nullptr;
    std::vector<double> storage;
    std::vector<double> pointScale;  // sqrt(w) per point; empty when all are 1
    const double* row(int f) const { return data + static_cast<size_t>(f) * dims; }
};

inline Curve positionCurve(int points, std::span<const Eigen::Vector3d> positions, int frames,
                           const std::vector<double>& weights)
{
    static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "positions are read as packed doubles");
    Curve c;
    c.frames = frames;
    c.dims = 3 * points;
    bool uniform = true;
    if (static_cast<int>(weights.size()) == points) {
        c.pointScale.assign(points, 1.0);
        for (int p = 0; p < points; ++p) {
            c.pointScale[p] = std::isfinite(weights[p]) && weights[p] > 0.0 ? std::sqrt(weights[p]) : 0.0;
            uniform = uniform && c.pointScale[p] == 1.0;
        }
    }
    if (uniform) {
        c.pointScale.clear();
        c.data = positions.empty() ? nullptr : positions.data()->data();
        return c;
    }
    c.storage.resize(static_cast<size_t>(frames) * c.dims);
    for (int f = 0; f < frames; ++f)
        for (int p = 0; p < points; ++p)
            for (int d = 0; d < 3; ++d)
                c.storage[(static_cast<size_t>(f) * points + p) * 3 + d] =
                    c.pointScale[p] * positions[size_t(f) * points + p][d];
    c.data = c.storage.data();
    return c;
}

struct Split {
    int at = -1;             // best frame strictly between a and b; -1 when there is none
    double value = 0.0;      // cost(a, at) + cost(at, b)
    double atCurrent = 0.0;  // the same for the frame `current`, when asked
};

// A segment cost model: what rebuilding the frames strictly between two key
// frames costs, and the best single key to add between them.
class SegmentModel {
public:
    virtual ~SegmentModel() = default;
    virtual double cost(int a, int b) const = 0;
    virtual Split bestSplit(int a, int b, int current = -1) const = 0;
};

// Squared error of rebuilding a curve by linear interpolation between two
// frames: the eq. 1 proxy of the exact rebuild, since slerp of local rotations
// moves world positions nearly linearly over a short gap.
class LinearCost : public SegmentModel {
public:
    explicit LinearCost(const Curve& curve) : m_curve(curve) {}

    double cost(int a, int b) const override
    {
        const int dims = m_curve.dims;
        const double* xa = m_curve.row(a);
        const double* xb = m_curve.row(b);
        const double length = b - a;
        double sum = 0.0;
        for (int f = a + 1; f < b; ++f) {
            const double t = (f - a) / length;
            const double* xf = m_curve.row(f);
            for (int d = 0; d < dims; ++d) {
                const double e = xa[d] + t * (xb[d] - xa[d]) - xf[d];
                sum += e * e;
            }
        }
        return sum;
    }

    // The best single key between a and b in O((b - a) x dims): prefix sums of
    // Y = X - X_a, Y * index and |Y|^2 over the window make each candidate's
    // two segment costs closed-form, sum_f |A + t (B - A) - Y_f|^2 expanded.
    Split bestSplit(int a, int b, int current = -1) const override
    {
        Split split;
        const int length = b - a;
        if (length < 2)
            return split;
        const int dims = m_curve.dims;
        thread_local std::vector<double> y, s, g, q;
        y.resize(static_cast<size_t>(length + 1) * dims);
        s.resize(static_cast<size_t>(length + 1) * dims);
        g.resize(static_cast<size_t>(length + 1) * dims);
        q.resize(length + 1);
        const double* x0 = m_curve.row(a);
        for (int i = 0; i <= length; ++i) {
            const double* xi = m_curve.row(a + i);
            double* yi = &y[size_t(i) * dims];
            for (int d = 0; d < dims; ++d)
                yi[d] = xi[d] - x0[d];
        }
        // s[i] = sum_{j<i} Y_j, g[i] = sum_{j<i} j Y_j, q[i] = sum_{j<i} |Y_j|^2.
        std::fill(s.begin(), s.begin() + dims, 0.0);
        std::fill(g.begin(), g.begin() + dims, 0.0);
        q[0] = 0.0;
        for (int i = 0; i < length; ++i) {
            const double* yi = &y[size_t(i) * dims];
            double norm = 0.0;
            for (int d = 0; d < dims; ++d) {
                s[size_t(i + 1) * dims + d] = s[size_t(i) * dims + d] + yi[d];
                g[size_t(i + 1) * dims + d] = g[size_t(i) * dims + d] + i * yi[d];
                norm += yi[d] * yi[d];
            }
            q[i + 1] = q[i] + norm;
        }
        const double* yb = &y[size_t(length) * dims];
        const double* sl = &s[size_t(length) * dims];
        const double* gl = &g[size_t(length) * dims];
        double bb = 0.0, bSl = 0.0, bGl = 0.0;
        for (int d = 0; d < dims; ++d) {
            bb += yb[d] * yb[d];
            bSl += yb[d] * sl[d];
            bGl += yb[d] * gl[d];
        }
        split.value = kInfinity;
        for (int i = 1; i < length; ++i) {
            const double* ya = &y[size_t(i) * dims];
            const double* gi = &g[size_t(i) * dims];
            const double* si1 = &s[size_t(i + 1) * dims];
            const double* gi1 = &g[size_t(i + 1) * dims];
            double aa = 0, ab = 0, aGi = 0, aSl = 0, aGl = 0, aSi1 = 0, aGi1 = 0, bSi1 = 0, bGi1 = 0;
            for (int d = 0; d < dims; ++d) {
                const double v = ya[d];
                aa += v * v;
                ab += v * yb[d];
                aGi += v * gi[d];
                aSl += v * sl[d];
                aGl += v * gl[d];
                aSi1 += v * si1[d];
                aGi1 += v * gi1[d];
                bSi1 += yb[d] * si1[d];
                bGi1 += yb[d] * gi1[d];
            }
            double left = 0.0, right = 0.0;
            if (const double m = i - 1; m > 0) {
                // From 0 (A = 0) to i (B = Y_i): sum t_j Y_j = g[i] / i.
                const double s2 = m * (m + 1) * (2 * m + 1) / (6.0 * i * i);
                left = q[i] - 2.0 * aGi / i + s2 * aa;
            }
            if (const double m = length - i - 1; m > 0) {
                const double span = length - i;
                const double aSum = aSl - aSi1, aIdx = aGl - aGi1;
                const double bSum = bSl - bSi1, bIdx = bGl - bGi1;
                const double aT = (aIdx - i * aSum) / span, bT = (bIdx - i * bSum) / span;
                const double s1 = m * (m + 1) / (2.0 * span);
                const double s2 = m * (m + 1) * (2 * m + 1) / (6.0 * span * span);
                const double dA = ab - aa, dT = bT - aT, dd = bb - 2.0 * ab + aa;
                right = m * aa - 2.0 * aSum + (q[length] - q[i + 1]) + 2.0 * (s1 * dA - dT) + s2 * dd;
            }
            const double value = std::max(left, 0.0) + std::max(right, 0.0);
            if (a + i == current)
                split.atCurrent = value;
            if (value < split.value) {
                split.value = value;
                split.at = a + i;
            }
        }
        return split;
    }

private:
    const Curve& m_curve;
};

// ---------------------------------------------------------------------------
// The exact rebuild's path between two keys bends away from the straight
// line (slerp swings limbs on arcs); the linear proxy ignores that and its
// optimum lands ~10% above the true one on CMU clips. This model bends the
// line into the quadratic through the rebuilt pose at t = 1/2:
//   R(t) = X_a + t (X_b - X_a) + 4 t (1 - t) C,  C = R(1/2) - (X_a + X_b) / 2,
// which follows the exact rebuild to within a fraction of a percent and keeps
// the squared error closed-form (prefix sums of Y, j Y, j^2 Y and |Y|^2), at
// the price of one forward kinematics per segment looked at.
class QuadraticCost : public SegmentModel {
public:
    // With a `guide`, the search for a key between a and b looks only within a
    // sixth of the gap around the key's current place, or around the guide's
    // best split when placing a new key: the costly part here is one forward
    // kinematics per candidate segment, and the guide (the linear model, already
    // optimised) knows roughly where the answer is.
    QuadraticCost(const Curve& curve, const Reconstruction& reconstruction, const SegmentModel* guide = nullptr)
        : m_curve(curve), m_reconstruction(reconstruction), m_guide(guide)
    {
    }

    double cost(int a, int b) const override
    {
        if (b - a < 2)
            return 0.0;
        const int dims = m_curve.dims;
        thread_local std::vector<double> c;
        c.resize(dims);
        bulge(a, b, c.data());
        const double* xa = m_curve.row(a);
        const double* xb = m_curve.row(b);
        const double length = b - a;
        double sum = 0.0;
        for (int f = a + 1; f < b; ++f) {
            const double t = (f - a) / length, w = 4.0 * t * (1.0 - t);
            const double* xf = m_curve.row(f);
            for (int d = 0; d < dims; ++d) {
                const double e = xa[d] + t * (xb[d] - xa[d]) + w * c[d] - xf[d];
                sum += e * e;
            }
        }
        return sum;
    }

    Split bestSplit(int a, int b, int current = -1) const override
    {
        Split split;
        const int length = b - a;
        if (length < 2)
            return split;
        const int dims = m_curve.dims;
        Window& w = window();
        w.fill(m_curve, a, b);
        thread_local std::vector<double> left, right;
        left.resize(dims);
        right.resize(dims);
        split.value = kInfinity;
        int first = 1, last = length - 1;
        if (m_guide) {
            const int centre = current > a && current < b ? current : m_guide->bestSplit(a, b).at;
            const int radius = std::max(2, length / 6);
            first = std::max(first, centre - a - radius);
            last = std::min(last, centre - a + radius);
        }
        for (int i = first; i <= last; ++i) {
            bulge(a, a + i, left.data());
            bulge(a + i, b, right.data());
            const double value = w.cost(0, i, left.data()) + w.cost(i, length, right.data());
            if (a + i == current)
                split.atCurrent = value;
            if (value < split.value) {
                split.value = value;
                split.at = a + i;
            }
        }
        return split;
    }

private:
    // Prefix sums over frames a..b, relative to frame a (small numbers, no cancellation).
    struct Window {
        int dims = 0;
        std::vector<double> y, s, g, h, q;

        void fill(const Curve& curve, int a, int b)
        {
            dims = curve.dims;
            const int length = b - a;
            const size_t rows = static_cast<size_t>(length + 1) * dims;
            y.resize(rows);
            s.resize(rows);
            g.resize(rows);
            h.resize(rows);
            q.resize(length + 1);
            const double* x0 = curve.row(a);
            for (int j = 0; j <= length; ++j) {
                const double* xj = curve.row(a + j);
                for (int d = 0; d < dims; ++d)
                    y[size_t(j) * dims + d] = xj[d] - x0[d];
            }
            std::fill(s.begin(), s.begin() + dims, 0.0);
            std::fill(g.begin(), g.begin() + dims, 0.0);
            std::fill(h.begin(), h.begin() + dims, 0.0);
            q[0] = 0.0;
            for (int j = 0; j < length; ++j) {
                double norm = 0.0;
                for (int d = 0; d < dims; ++d) {
                    const size_t at = size_t(j) * dims + d, next = at + dims;
                    const double v = y[at];
                    s[next] = s[at] + v;
                    g[next] = g[at] + j * v;
                    h[next] = h[at] + double(j) * j * v;
                    norm += v * v;
                }
                q[j + 1] = q[j] + norm;
            }
        }

        // Cost of the window's frames strictly between local indices u and v,
        // rebuilt on the quadratic with bulge c (the line when c is null).
        double cost(int u, int v, const double* c) const
        {
            const double m = v - u - 1;
            if (m <= 0)
                return 0.0;
            const double len = v - u;
            const double p1 = m * (m + 1) / 2, p2 = m * (m + 1) * (2 * m + 1) / 6, p3 = p1 * p1,
                         p4 = m * (m + 1) * (2 * m + 1) * (3 * m * m + 3 * m - 1) / 30;
            const double s1 = p1 / len, s2 = p2 / (len * len), s3 = p3 / (len * len * len),
                         s4 = p4 / (len * len * len * len);
            const double sw = 4 * (s1 - s2), swt = 4 * (s2 - s3), sww = 16 * (s2 - 2 * s3 + s4);
            double total = q[v] - q[u + 1];
            const double* ya = &y[size_t(u) * dims];
            const double* yb = &y[size_t(v) * dims];
            const double* sv = &s[size_t(v) * dims];
            const double* su = &s[size_t(u + 1) * dims];
            const double* gv = &g[size_t(v) * dims];
            const double* gu = &g[size_t(u + 1) * dims];
            const double* hv = &h[size_t(v) * dims];
            const double* hu = &h[size_t(u + 1) * dims];
            for (int d = 0; d < dims; ++d) {
                const double a = ya[d], delta = yb[d] - a;
                const double sy = sv[d] - su[d], sg = gv[d] - gu[d], sh = hv[d] - hu[d];
                const double t1 = (sg - u * sy) / len;                                     // sum t Y
                const double t2 = (sh - 2.0 * u * sg + double(u) * u * sy) / (len * len);  // sum t^2 Y
                total += m * a * a - 2.0 * a * sy + 2.0 * (s1 * delta * a - delta * t1) + s2 * delta * delta;
                if (c)
                    total += 2.0 * c[d] * (a * sw + delta * swt - 4.0 * (t1 - t2)) + c[d] * c[d] * sww;
            }
            return std::max(total, 0.0);
        }
    };

    static Window& window()
    {
        thread_local Window w;
        return w;
    }

    void bulge(int a, int b, double* out) const
    {
        const int points = m_reconstruction.pointCount();
        thread_local std::vector<Eigen::Vector3d> middle;
        middle.resize(points);
        m_reconstruction.rebuiltPositions(a, b, 0.5, middle);
        const double* xa = m_curve.row(a);
        const double* xb = m_curve.row(b);
        const bool scaled = !m_curve.pointScale.empty();
        for (int p = 0; p < points; ++p) {
            const double k = scaled ? m_curve.pointScale[p] : 1.0;
            for (int d = 0; d < 3; ++d)
                out[3 * p + d] = k * middle[p][d] - 0.5 * (xa[3 * p + d] + xb[3 * p + d]);
        }
    }

    const Curve& m_curve;
    const Reconstruction& m_reconstruction;
    const SegmentModel* m_guide;
};

// ---------------------------------------------------------------------------
// Local search for the k key frames minimising the summed segment cost of a
// SegmentModel: exchanges (drop the cheapest key, add the most useful one) and
// coordinate descent (each key to its best place between its neighbours).
class SegmentSearch {
public:
    static constexpr double kMinGain = 1e-4;

    SegmentSearch(const SegmentModel& cost, int frames) : m_cost(cost), m_frames(frames) {}

    // Alternates exchanges and descent sweeps until neither changes anything.
    void optimize(std::vector<int>& keys, const Progress& progress, int maxRounds = 12, int maxSweeps = 8,
                  bool exchanges = true)
    {
        std::vector<unsigned char> dirty(keys.size(), 1);
        for (int round = 0; round < maxRounds; ++round) {
            const int exchanged = exchanges ? exchange(keys) : 0;
            if (exchanged > 0) {
                // Only keys next to a change need another look.
                for (size_t i = 0; i < keys.size(); ++i)
                    dirty[i] = dirty[i] || m_touched[keys[i]] || (i > 0 && m_touched[keys[i - 1]]) ||
                               (i + 1 < keys.size() && m_touched[keys[i + 1]]);
            }
            int moved = 0;
            for (int sweep = 0; sweep < maxSweeps; ++sweep) {
                const int m = descend(keys, sweep, dirty);
                moved += m;
                if (m == 0)
                    break;
            }
            if (!progress.report(double(round + 1) / maxRounds) || (exchanged == 0 && moved == 0))
                break;
        }
    }

    // One sweep of coordinate descent over the keys flagged in `dirty`, split
    // into blocks that run side by side; a block's end keys stay put for the
    // sweep and `phase` shifts the blocks. A key that moves flags its
    // neighbours. The blocks follow the key count, not the core count: which
    // keys stay put decides where the others move.
    int descend(std::vector<int>& keys, int phase, std::vector<unsigned char>& dirty) const
    {
        const int k = static_cast<int>(keys.size());
        if (k < 3)
            return 0;
        std::unique_ptr<std::atomic<unsigned char>[]> flags(new std::atomic<unsigned char>[k]);
        int pending = 0;
        for (int i = 0; i < k; ++i) {
            flags[i].store(dirty[i], std::memory_order_relaxed);
            pending += dirty[i] != 0;
        }
        if (pending == 0)
            return 0;
        constexpr int kMaxBlocks = 8;
        const int blocks = double(pending) * m_frames / k > 2000 && k > 64 ? std::min(kMaxBlocks, k / 32) : 1;
        std::atomic<int> moves{0};
        auto run = [&](int lo, int hi) {
            int local = 0;
            for (int i = std::max(lo, 1); i < std::min(hi, k - 1); ++i) {
                if (!flags[i].exchange(0, std::memory_order_relaxed))
                    continue;
                const auto split = m_cost.bestSplit(keys[i - 1], keys[i + 1], keys[i]);
                // Moves that gain less than 1e-4 of the pair's cost only shuffle
                // keys back and forth between sweeps.
                if (split.at >= 0 && split.at != keys[i] && split.value < split.atCurrent * (1.0 - kMinGain)) {
                    keys[i] = split.at;
                    flags[i - 1].store(1, std::memory_order_relaxed);
                    flags[i + 1].store(1, std::memory_order_relaxed);
                    ++local;
                }
            }
            moves += local;
        };
        if (blocks == 1) {
            run(1, k - 1);
        } else {
            std::vector<int> bounds(blocks + 1);
            const int shift = (phase % 2) * (k / (2 * blocks));
            for (int t = 0; t <= blocks; ++t)
                bounds[t] = std::clamp(long(k) * t / blocks + (t > 0 && t < blocks ? shift : 0), 1L, long(k - 1));
            // Block t moves keys strictly inside (bounds[t], bounds[t + 1]), the
            // first block from key 1; the boundary keys are only read (and
            // flagged) this sweep.
            runtime::runTasks(blocks, [&](long t) { run(t == 0 ? 1 : bounds[t] + 1, bounds[t + 1]); });
        }
        for (int i = 0; i < k; ++i)
            dirty[i] = flags[i].load(std::memory_order_relaxed);
        dirty.front() = dirty.back() = 0;
        return moves;
    }

    // Exchanges until none helps. Keys live in a linked list over frames and
    // the candidates in two lazily invalidated heaps, so each exchange costs a
    // few local segment evaluations.
    int exchange(std::vector<int>& keys)
    {
        const int k = static_cast<int>(keys.size());
        if (k < 3)
            return 0;
        m_prev.assign(m_frames, -1);
        m_next.assign(m_frames, -1);
        m_segment.assign(m_frames, 0.0);
        m_gainStamp.assign(m_frames, 0);
        m_dropStamp.assign(m_frames, 0);
        m_insertAt.assign(m_frames, -1);
        m_touched.assign(m_frames, 0);
        for (int i = 0; i < k; ++i) {
            m_prev[keys[i]] = i > 0 ? keys[i - 1] : -1;
            m_next[keys[i]] = i + 1 < k ? keys[i + 1] : -1;
        }
        // Segment costs, best splits and merged costs: the bulk of the work. Rounds
        // after the first find most segments unchanged, so they are remembered
        // by key pair; the missing ones are computed in parallel.
        std::vector<std::pair<int, int>> missingSplits, missingCosts;
        for (int i = 0; i + 1 < k; ++i) {
            const int a = keys[i], b = keys[i + 1];
            const Known& known = m_known[pairKey(a, b)];
            if (known.at == kUnknown)
                missingSplits.push_back({a, b});
            else if (known.cost < 0.0)
                missingCosts.push_back({a, b});
            if (i + 2 < k && m_known[pairKey(a, keys[i + 2])].cost < 0.0)
                missingCosts.push_back({a, keys[i + 2]});
        }
        std::vector<Known> computed(missingSplits.size() + missingCosts.size());
        parallelFor(static_cast<int>(computed.size()), double(m_frames) * 20.0, [&](int lo, int hi) {
            for (int i = lo; i < hi; ++i) {
                const bool split = i < static_cast<int>(missingSplits.size());
                const auto [a, b] = split ? missingSplits[i] : missingCosts[i - missingSplits.size()];
                computed[i].cost = m_cost.cost(a, b);
                if (split) {
                    const auto best = m_cost.bestSplit(a, b);
                    computed[i].at = best.at;
                    computed[i].split = best.value;
                }
            }
        });
        for (size_t i = 0; i < computed.size(); ++i) {
            const bool split = i < missingSplits.size();
            const auto [a, b] = split ? missingSplits[i] : missingCosts[i - missingSplits.size()];
            Known& known = m_known[pairKey(a, b)];
            known.cost = computed[i].cost;
            if (split) {
                known.at = computed[i].at;
                known.split = computed[i].split;
            }
        }
        m_gains = {};
        m_drops = {};
        for (int i = 0; i + 1 < k; ++i) {
            const Known& known = m_known[pairKey(keys[i], keys[i + 1])];
            m_segment[keys[i]] = known.cost;
            m_insertAt[keys[i]] = known.at;
            if (known.at >= 0)
                m_gains.push({known.cost - known.split, keys[i], 0});
        }
        for (int i = 1; i + 1 < k; ++i)
            pushDrop(keys[i]);

        int exchanges = 0;
        const int limit = 4 * m_frames + 100;
        while (exchanges < limit && !m_gains.empty()) {
            const Entry gain = m_gains.top();
            if (gain.stamp != m_gainStamp[gain.frame] || m_next[gain.frame] < 0) {
                m_gains.pop();
                continue;
            }
            const int s = gain.frame;
            // The cheapest key to drop that does not touch segment s.
            std::vector<Entry> skipped;
            int drop = -1;
            double dropCost = kInfinity;
            while (!m_drops.empty()) {
                const Entry e = m_drops.top();
                if (e.stamp != m_dropStamp[e.frame] || !isKey(e.frame)) {
                    m_drops.pop();
                    continue;
                }
                if (e.frame == s || m_prev[e.frame] == s) {
                    skipped.push_back(e);
                    m_drops.pop();
                    continue;
                }
                drop = e.frame;
                dropCost = e.value;
                break;
            }
            for (const Entry& e : skipped)
                m_drops.push(e);
            if (drop < 0 || gain.value <= dropCost + kMinGain * (std::abs(gain.value) + std::abs(dropCost)) + 1e-300)
                break;
            m_gains.pop();
            applyExchange(drop, s);
            ++exchanges;
        }
        // Back to a sorted vector.
        int f = keys.front();
        for (int i = 0; i < k && f >= 0; ++i, f = m_next[f])
            keys[i] = f;
        return exchanges;
    }

private:
    struct Entry {
        double value;
        int frame;
        unsigned stamp;
    };
    // What is known of the segment between two key frames.
    static constexpr int kUnknown = -2;
    struct Known {
        double cost = -1.0;  // < 0: not computed
        double split = 0.0;  // cost with the best key added
        int at = kUnknown;   // that key, -1 when the segment has no inner frame
    };
    struct GainOrder {
        bool operator()(const Entry& a, const Entry& b) const { return a.value < b.value; }
    };
    struct DropOrder {
        bool operator()(const Entry& a, const Entry& b) const { return a.value > b.value; }
    };

    bool isKey(int f) const { return m_prev[f] >= 0 || m_next[f] >= 0; }

    static std::uint64_t pairKey(int a, int b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); }

    double cachedCost(int a, int b)
    {
        Known& known = m_known[pairKey(a, b)];
        if (known.cost < 0.0)
            known.cost = m_cost.cost(a, b);
        return known.cost;
    }

    void pushDrop(int f)
    {
        const int l = m_prev[f], r = m_next[f];
        if (l < 0 || r < 0)
            return;
        const double merged = cachedCost(l, r);
        m_drops.push({merged - m_segment[l] - m_segment[f], f, ++m_dropStamp[f]});
    }

    void pushGain(int a)
    {
        const int b = m_next[a];
        ++m_gainStamp[a];
        if (b < 0)
            return;
        Known& known = m_known[pairKey(a, b)];
        if (known.at == kUnknown) {
            const auto split = m_cost.bestSplit(a, b);
            known.at = split.at;
            known.split = split.value;
        }
        m_insertAt[a] = known.at;
        if (known.at >= 0)
            m_gains.push({m_segment[a] - known.split, a, m_gainStamp[a]});
    }

    void applyExchange(int drop, int s)
    {
        const int l = m_prev[drop], r = m_next[drop];
        for (int f : {drop, l, r, s, m_insertAt[s], m_next[s]})
            m_touched[f] = 1;
        m_next[l] = r;
        m_prev[r] = l;
        m_prev[drop] = m_next[drop] = -1;
        ++m_gainStamp[drop];
        ++m_dropStamp[drop];
        m_segment[l] = cachedCost(l, r);

        const int p = m_insertAt[s], t = m_next[s];
        m_next[s] = p;
        m_prev[p] = s;
        m_next[p] = t;
        m_prev[t] = p;
        m_segment[s] = cachedCost(s, p);
        m_segment[p] = cachedCost(p, t);

        for (int a : {l, s, p})
            pushGain(a);
        for (int f : {l, r, s, p, t})
            pushDrop(f);
        // The keys next to l and s see a changed neighbour segment too.
        for (int f : {m_prev[l], m_prev[s]})
            if (f >= 0)
                pushDrop(f);
    }

    const SegmentModel& m_cost;
    int m_frames;
    std::vector<int> m_prev, m_next, m_insertAt;
    std::vector<unsigned char> m_touched;  // frames an exchange added, removed or re-linked
    std::vector<double> m_segment;
    std::vector<unsigned> m_gainStamp, m_dropStamp;
    std::priority_queue<Entry, std::vector<Entry>, GainOrder> m_gains;
    std::priority_queue<Entry, std::vector<Entry>, DropOrder> m_drops;
    std::unordered_map<std::uint64_t, Known> m_known;
};

}  // namespace kinema::intern
