#include "kmeans.h"

#include "intern/projlinalg.h"
#include "intern/random.h"

#include <runtime/parallel.h>

#include <algorithm>
#include <limits>

namespace kinema {

namespace {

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

// k-means++ (Arthur, Vassilvitskii 2007): each new centre drawn with
// probability proportional to the squared distance to the nearest centre
// so far. A point already chosen (or equal to one) has weight zero, so the
// draw stops by itself when the distinct points run out: that caps k.
std::vector<Eigen::Index> seedCentres(const Eigen::MatrixXd& points, int k, detail::Random& random)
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
    }
    return centres;
}

// Nearest centroid per point (the lowest index on a tie); returns whether
// any label changed.
bool assign(const Eigen::MatrixXd& points, const Eigen::MatrixXd& centroids, std::vector<int>& labels,
            std::vector<double>& distances)
{
    const Eigen::Index n = points.cols(), dims = points.rows();
    const int k = static_cast<int>(centroids.cols());
    std::vector<char> changed(n, 0);
    runtime::parallelFor(n, runtime::grainFor(n, static_cast<double>(k) * dims * 3.0), [&](long lo, long hi) {
        for (int i = lo; i < hi; ++i) {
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

void updateCentroids(const Eigen::MatrixXd& points, const std::vector<int>& labels, Eigen::MatrixXd& centroids,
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
bool fillEmpty(const Eigen::MatrixXd& points, std::vector<int>& labels, std::vector<double>& distances,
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

}  // namespace

KMeansResult kMeans(const Eigen::MatrixXd& points, int k, const KMeansOptions& options)
{
    detail::requireFinite(points, "kMeans");
    KMeansResult result;
    const Eigen::Index n = points.cols(), dims = points.rows();
    if (n == 0) {
        result.centroids.resize(dims, 0);
        return result;
    }
    detail::Random random(options.seed);
    const std::vector<Eigen::Index> centres = seedCentres(points, std::clamp<Eigen::Index>(k, 1, n), random);
    const int clusters = static_cast<int>(centres.size());
    Eigen::MatrixXd centroids(dims, clusters);
    for (int c = 0; c < clusters; ++c)
        centroids.col(c) = points.col(centres[c]);
    std::vector<int> labels(n, -1), sizes(clusters, 0);
    std::vector<double> distances(n, 0.0);
    assign(points, centroids, labels, distances);
    updateCentroids(points, labels, centroids, sizes);
    for (int it = 0; it < options.maxIterations; ++it) {
        const bool refilled = fillEmpty(points, labels, distances, centroids, sizes);
        if (refilled)
            updateCentroids(points, labels, centroids, sizes);
        if (!assign(points, centroids, labels, distances) && !refilled)
            break;
        updateCentroids(points, labels, centroids, sizes);
    }
    // Lloyd's last step can empty a cluster; the result never has one.
    if (fillEmpty(points, labels, distances, centroids, sizes))
        updateCentroids(points, labels, centroids, sizes);
    result.inertia = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
        result.inertia += squaredDistance(points.col(i).data(), centroids.col(labels[i]).data(), dims);
    result.labels = std::move(labels);
    result.centroids = std::move(centroids);
    return result;
}

}  // namespace kinema
