#pragma once

// Private to the analysis module (included by keyposeextractor.cpp only):
// the k-means of KeyPoseExtractor::cluster.

#include "segmentsearch.h"

#include <algorithm>
#include <atomic>
#include <queue>
#include <vector>

namespace kinema::detail {

// Bisecting k-means (the cluster of largest squared error is split by a
// deterministic 2-means) up to `wanted` clusters, then Lloyd iterations over
// all clusters while frames x clusters x dims stays modest.

struct Clusters {
    std::vector<int> label;     // per frame
    std::vector<double> means;  // clusters x dims
    int count = 0;
};

inline double squaredDistance(const double* a, const double* b, int dims)
{
    double s = 0.0;
    for (int d = 0; d < dims; ++d)
        s += (a[d] - b[d]) * (a[d] - b[d]);
    return s;
}

inline Clusters kMeans(const Curve& data, int wanted, const Progress& progress)
{
    const int n = data.frames, dims = data.dims;
    Clusters c;
    c.label.assign(n, 0);
    std::vector<std::vector<int>> members(1, std::vector<int>(n));
    for (int f = 0; f < n; ++f)
        members[0][f] = f;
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

}  // namespace kinema::detail
