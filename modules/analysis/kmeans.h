#pragma once

#include <analysis/analysisexport.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <vector>

namespace kinema {

// Where Lloyd's iterations start from.
enum class KMeansStart {
    // k-means++ from the seed: the better start, at k passes over the data.
    PlusPlus,
    // Bisecting: the cluster of largest squared error is split by a 2-means
    // seeded at its two most distant members, until there are k. About
    // log2(k) passes, so thousands of clusters of a long clip stay cheap;
    // the seed is not used.
    Bisecting,
};

struct KMeansOptions {
    uint64_t seed = 1;        // same seed, same data: same clusters, on every machine
    int maxIterations = 100;  // Lloyd iterations after the start
    KMeansStart start = KMeansStart::PlusPlus;
    // Called with the fraction done, in [0, 1]; returning false cancels, and
    // kMeans returns no labels and dims x 0 centroids.
    std::function<bool(double)> progress;
};

struct KMeansResult {
    std::vector<int> labels;    // per point, in [0, k)
    Eigen::MatrixXd centroids;  // dims x k
    double inertia = 0.0;       // sum of squared distances to the centroids
};

// k-means on the columns of `points` (dims x n) under the squared Euclidean
// distance: a start (KMeansStart; k-means++ draws from a seeded generator of
// our own, std:: distributions differ between standard libraries), then
// Lloyd iterations. k is capped at the number of distinct points; no
// cluster comes out empty. k < 1 is taken as 1; no points give no labels and dims x 0
// centroids; a non-finite coordinate throws std::invalid_argument naming
// its entry. Ties go to the lowest centroid index, and sums run in a fixed
// order, so the same binary gives the same clusters on any machine and
// thread count. A frame-major buffer is taken as it is through an
// Eigen::Map (dims x frames), without a copy.
KINEMA_ANALYSIS_EXPORT KMeansResult kMeans(const Eigen::Ref<const Eigen::MatrixXd>& points, int k,
                                           const KMeansOptions& options = {});

}  // namespace kinema
