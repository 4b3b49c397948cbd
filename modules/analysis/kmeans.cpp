#include "kmeans.h"

#include "random.h"

#include <runtime/parallel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>

namespace kinema {

namespace {

using Points = Eigen::Ref<const Eigen::MatrixXd>;
using Members = std::vector<Eigen::Index>;  // of one cluster, in point order

// Shares of the progress bar: the start, then Lloyd's iterations.
constexpr double kStartShare = 0.8;

class Report {
public:
    explicit Report(const std::function<bool(double)>& callback) : m_callback(callback) {}
    // False once the callback has asked to cancel.
    bool operator()(double fraction)
    {
        m_cancelled = m_cancelled || (m_callback && !m_callback(std::clamp(fraction, 0.0, 1.0)));
        return !m_cancelled;
    }

private:
    const std::function<bool(double)>& m_callback;
    bool m_cancelled = false;
};

void requireFinitePoints(const Points& points)
{
    if (points.allFinite())
        return;
    for (Eigen::Index i = 0; i < points.cols(); ++i)
        for (Eigen::Index d = 0; d < points.rows(); ++d)
            if (!std::isfinite(points(d, i)))
                throw std::invalid_argument("kMeans: coordinate " + std::to_string(d) + " of point " +
                                            std::to_string(i) + " is not finite");
}

// Plain loops in a fixed order: the sums, and so ties and labels, do not
// depend on how a vectorised reduction happens to group them.
double squaredDistance(const double* a, const double* b, Eigen::Index dims)
{
    double s = 0.0;
    for (Eigen::Index i = 0; i < dims; ++i) {
        const double d = a[i] - b[i];
        s += d * d;
    }
    return s;
}

// k-means++ (Arthur, Vassilvitskii, "k-means++: the advantages of careful
// seeding", 2007, section 2.2): each new centre drawn with probability
// proportional to the squared distance to the nearest centre so far. A
// point already chosen (or equal to one) has weight zero, so the draw stops
// by itself when the distinct points run out: that caps k.
std::vector<Eigen::Index> plusPlusCentres(const Points& points, int k, Random& random, Report& report)
{
    const Eigen::Index n = points.cols(), dims = points.rows();
    std::vector<Eigen::Index> centres{static_cast<Eigen::Index>(random.below(static_cast<uint64_t>(n)))};
    std::vector<double> nearest(n);
    for (Eigen::Index i = 0; i < n; ++i)
        nearest[i] = squaredDistance(points.col(i).data(), points.col(centres[0]).data(), dims);
    while (static_cast<int>(centres.size()) < k) {
        double total = 0.0;
        for (const double d : nearest)
            total += d;
        if (!(total > 0.0))
            break;
        const double target = random.uniform() * total;
        Eigen::Index pick = -1;
        double running = 0.0;
        for (Eigen::Index i = 0; i < n; ++i) {
            if (nearest[i] <= 0.0)
                continue;
            pick = i;  // the last positive one, should rounding leave target past the end
            running += nearest[i];
            if (running > target)
                break;
        }
        centres.push_back(pick);
        for (Eigen::Index i = 0; i < n; ++i)
            nearest[i] = std::min(nearest[i], squaredDistance(points.col(i).data(), points.col(pick).data(), dims));
        if (!report(kStartShare * centres.size() / k))
            return {};
    }
    return centres;
}

void meanOf(const Points& points, const Members& members, Eigen::VectorXd& mean)
{
    mean.setZero();
    for (const Eigen::Index i : members)
        mean += points.col(i);
    mean /= static_cast<double>(std::max<size_t>(members.size(), 1));
}

double scatterOf(const Points& points, const Members& members, const Eigen::VectorXd& mean)
{
    double s = 0.0;
    for (const Eigen::Index i : members)
        s += squaredDistance(points.col(i).data(), mean.data(), points.rows());
    return s;
}

Eigen::Index farthestFrom(const Points& points, const Members& members, const double* from)
{
    Eigen::Index far = members.front();
    double farthest = -1.0;
    for (const Eigen::Index i : members)
        if (const double d = squaredDistance(points.col(i).data(), from, points.rows()); d > farthest) {
            farthest = d;
            far = i;
        }
    return far;
}

// The bisecting start. Its 2-means is seeded by the member farthest from
// the mean and the one farthest from that: deterministic, and it splits
// along the spread. A cluster with a positive spread has two distinct
// members, which land on different sides at the first assignment, so the
// splits run out only when every cluster holds equal points.
std::vector<Members> bisectingStart(const Points& points, int wanted, Report& report)
{
    const Eigen::Index n = points.cols(), dims = points.rows();
    std::vector<Members> members(1, Members(n));
    std::iota(members[0].begin(), members[0].end(), Eigen::Index(0));
    Eigen::VectorXd mean(dims), m0(dims), m1(dims);
    meanOf(points, members[0], mean);
    std::priority_queue<std::pair<double, int>> byScatter;
    byScatter.push({scatterOf(points, members[0], mean), 0});
    while (static_cast<int>(members.size()) < wanted && !byScatter.empty()) {
        const auto [scatter, index] = byScatter.top();
        byScatter.pop();
        if (!(scatter > 0.0))
            break;
        Members& group = members[index];
        meanOf(points, group, mean);
        const Eigen::Index s0 = farthestFrom(points, group, mean.data());
        const Eigen::Index s1 = farthestFrom(points, group, points.col(s0).data());
        m0 = points.col(s0);
        m1 = points.col(s1);
        Members a, b;
        for (int iteration = 0; iteration < 8; ++iteration) {
            Members nearA, nearB;
            for (const Eigen::Index i : group)
                (squaredDistance(points.col(i).data(), m0.data(), dims) <=
                         squaredDistance(points.col(i).data(), m1.data(), dims)
                     ? nearA
                     : nearB)
                    .push_back(i);
            if (nearA.empty() || nearB.empty())
                break;
            const bool settled = nearA == a;
            a = std::move(nearA);
            b = std::move(nearB);
            meanOf(points, a, m0);
            meanOf(points, b, m1);
            if (settled)
                break;
        }
        if (a.empty() || b.empty()) {
            byScatter.push({0.0, index});  // equal points that rounding gave a spread
            continue;
        }
        group = std::move(a);
        members.push_back(std::move(b));
        byScatter.push({scatterOf(points, members[index], m0), index});
        byScatter.push({scatterOf(points, members.back(), m1), static_cast<int>(members.size()) - 1});
        if (!report(kStartShare * members.size() / wanted))
            return {};
    }
    return members;
}

// Nearest centroid per point (the lowest index on a tie); returns whether
// any label changed.
bool assign(const Points& points, const Eigen::MatrixXd& centroids, std::vector<int>& labels,
            std::vector<double>& distances)
{
    const Eigen::Index n = points.cols(), dims = points.rows();
    const int k = static_cast<int>(centroids.cols());
    std::vector<char> changed(n, 0);
    runtime::parallelFor(n, runtime::grainFor(n, static_cast<double>(k) * dims * 3.0), [&](long lo, long hi) {
        for (Eigen::Index i = lo; i < hi; ++i) {
            int best = 0;
            double bestDistance = std::numeric_limits<double>::infinity();
            for (int c = 0; c < k; ++c) {
                const double d = squaredDistance(points.col(i).data(), centroids.col(c).data(), dims);
                if (d < bestDistance) {
                    bestDistance = d;
                    best = c;
                }
            }
            changed[i] = labels[i] != best;
            labels[i] = best;
            distances[i] = bestDistance;
        }
    });
    return std::find(changed.begin(), changed.end(), 1) != changed.end();
}

// Each centroid the mean of its points, summed in point order; an empty
// cluster keeps its centroid until fillEmpty gives it a point.
void updateCentroids(const Points& points, const std::vector<int>& labels, Eigen::MatrixXd& centroids,
                     std::vector<int>& sizes)
{
    const Eigen::Index n = points.cols();
    const Eigen::MatrixXd previous = centroids;
    centroids.setZero();
    std::fill(sizes.begin(), sizes.end(), 0);
    for (Eigen::Index i = 0; i < n; ++i) {
        centroids.col(labels[i]) += points.col(i);
        ++sizes[labels[i]];
    }
    for (Eigen::Index c = 0; c < centroids.cols(); ++c) {
        if (sizes[c] > 0)
            centroids.col(c) /= sizes[c];
        else
            centroids.col(c) = previous.col(c);
    }
}

// An empty cluster takes the point farthest from its centroid. That point
// is not alone in its cluster (a lone point sits on its centroid) and such a
// point exists because k never exceeds the distinct points.
bool fillEmpty(const Points& points, std::vector<int>& labels, std::vector<double>& distances,
               Eigen::MatrixXd& centroids, std::vector<int>& sizes)
{
    bool moved = false;
    for (Eigen::Index c = 0; c < centroids.cols(); ++c) {
        if (sizes[c] > 0)
            continue;
        Eigen::Index far = -1;
        for (Eigen::Index i = 0; i < points.cols(); ++i)
            if (sizes[labels[i]] > 1 && distances[i] > 0.0 && (far < 0 || distances[i] > distances[far]))
                far = i;
        if (far < 0)
            break;
        --sizes[labels[far]];
        labels[far] = static_cast<int>(c);
        sizes[c] = 1;
        distances[far] = 0.0;
        centroids.col(c) = points.col(far);
        moved = true;
    }
    return moved;
}

KMeansResult none(Eigen::Index dims)
{
    KMeansResult result;
    result.centroids.resize(dims, 0);
    return result;
}

}  // namespace

KMeansResult kMeans(const Points& points, int k, const KMeansOptions& options)
{
    requireFinitePoints(points);
    const Eigen::Index n = points.cols(), dims = points.rows();
    if (n == 0)
        return none(dims);
    Report report(options.progress);
    const int wanted = static_cast<int>(std::clamp<Eigen::Index>(k, 1, n));
    Eigen::MatrixXd centroids;
    std::vector<int> labels(n, -1), sizes;
    std::vector<double> distances(n, 0.0);
    if (options.start == KMeansStart::PlusPlus) {
        Random random(options.seed);
        const std::vector<Eigen::Index> centres = plusPlusCentres(points, wanted, random, report);
        if (centres.empty())
            return none(dims);
        centroids.resize(dims, static_cast<Eigen::Index>(centres.size()));
        for (size_t c = 0; c < centres.size(); ++c)
            centroids.col(static_cast<Eigen::Index>(c)) = points.col(centres[c]);
        sizes.assign(centres.size(), 0);
        assign(points, centroids, labels, distances);
        updateCentroids(points, labels, centroids, sizes);
    } else {
        const std::vector<Members> members = bisectingStart(points, wanted, report);
        if (members.empty())
            return none(dims);
        for (size_t c = 0; c < members.size(); ++c)
            for (const Eigen::Index i : members[c])
                labels[i] = static_cast<int>(c);
        centroids.setZero(dims, static_cast<Eigen::Index>(members.size()));
        sizes.assign(members.size(), 0);
        updateCentroids(points, labels, centroids, sizes);
        for (Eigen::Index i = 0; i < n; ++i)
            distances[i] = squaredDistance(points.col(i).data(), centroids.col(labels[i]).data(), dims);
    }
    for (int it = 0; it < options.maxIterations; ++it) {
        const bool refilled = fillEmpty(points, labels, distances, centroids, sizes);
        if (refilled)
            updateCentroids(points, labels, centroids, sizes);
        const bool relabelled = assign(points, centroids, labels, distances);
        if (relabelled)
            updateCentroids(points, labels, centroids, sizes);
        if (!report(kStartShare + (1.0 - kStartShare) * (it + 1) / options.maxIterations))
            return none(dims);
        if (!relabelled && !refilled)
            break;
    }
    // Lloyd's last step can empty a cluster; the result never has one.
    if (fillEmpty(points, labels, distances, centroids, sizes))
        updateCentroids(points, labels, centroids, sizes);
    if (!report(1.0))
        return none(dims);
    KMeansResult result;
    for (Eigen::Index i = 0; i < n; ++i)
        result.inertia += squaredDistance(points.col(i).data(), centroids.col(labels[i]).data(), dims);
    result.labels = std::move(labels);
    result.centroids = std::move(centroids);
    return result;
}

}  // namespace kinema
