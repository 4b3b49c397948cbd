#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace kinema {

struct KMeansOptions {
    uint64_t seed = 1;        // same seed, same data: same clusters, on every machine
    int maxIterations = 100;  // Lloyd iterations after the k-means++ start
};

struct KMeansResult {
    std::vector<int> labels;    // per point, in [0, k)
    Eigen::MatrixXd centroids;  // dims x k
    double inertia = 0.0;       // sum of squared distances to the centroids
};

// k-means on the columns of `points` (dims x n) under the squared Euclidean
// distance: a k-means++ start from a seeded generator of our own (std::
// distributions differ between standard libraries), then Lloyd iterations.
// k is capped at the number of distinct points; no cluster comes out empty.
// k < 1 is taken as 1; no points give no labels and dims x 0 centroids; a
// non-finite coordinate throws std::invalid_argument naming its entry. Ties
// go to the lowest centroid index, and sums run in a fixed order, so the
// same binary gives the same clusters on any machine and thread count.
KMeansResult kMeans(const Eigen::MatrixXd& points, int k, const KMeansOptions& options = {});

}  // namespace kinema
