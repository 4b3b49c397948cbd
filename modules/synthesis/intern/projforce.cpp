// The force scheme of Tejada, Minghim and Nonato (2003), behind
// kinema::forceScheme (projection.h).

#include "../projection.h"

#include "projlinalg.h"

#include <analysis/random.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinema {

namespace {

// One sweep: for every point i (in the given order) each other point j moves
// along the line from i by `step` times the gap between its target distance
// and its current one. Points are rows of `y` (n x Dims, row-major), so a
// pair touches two adjacent cache lines.
template <int Dims>
void sweep(const Eigen::MatrixXd& distances, std::vector<double>& y, int dims, const std::vector<int>& order,
           double step, double tiny, Random& random)
{
    const int d = Dims > 0 ? Dims : dims;
    const int n = static_cast<int>(distances.rows());
    for (const int i : order) {
        const double* target = &distances(0, i);  // column i = row i (symmetric)
        for (int j = 0; j < n; ++j) {
            if (j == i)
                continue;
            double* yj = &y[static_cast<size_t>(j) * d];
            const double* yi = &y[static_cast<size_t>(i) * d];
            double v[Dims > 0 ? Dims : 8];
            double length2 = 0.0;
            for (int c = 0; c < d; ++c) {
                v[c] = yj[c] - yi[c];
                length2 += v[c] * v[c];
            }
            double length = std::sqrt(length2);
            if (length < tiny) {
                // Coincident points have no direction between them: push
                // along one drawn from the seeded generator.
                length2 = 0.0;
                for (int c = 0; c < d; ++c) {
                    v[c] = random.uniform() - 0.5;
                    length2 += v[c] * v[c];
                }
                length = std::sqrt(length2);
                if (length == 0.0)
                    continue;
                const double scale = tiny / length;
                for (int c = 0; c < d; ++c)
                    v[c] *= scale;
                length = tiny;
            }
            const double move = step * (target[j] - length) / length;
            for (int c = 0; c < d; ++c)
                yj[c] += move * v[c];
        }
    }
}

}  // namespace

Eigen::MatrixXd forceScheme(const Eigen::MatrixXd& distances, int dims, const ForceSchemeOptions& options)
{
    if (dims < 1 || dims > 8)
        throw std::invalid_argument("forceScheme: dims must be 1 to 8, not " + std::to_string(dims));
    if (distances.rows() != distances.cols())
        throw std::invalid_argument("forceScheme: the distance matrix is " + std::to_string(distances.rows()) + " x " +
                                    std::to_string(distances.cols()) + ", not square");
    intern::requireFinite(distances, "forceScheme");
    if (distances.size() > 0 && distances.minCoeff() < 0.0)
        throw std::invalid_argument("forceScheme: the distance matrix has a negative entry");
    if (!std::isfinite(options.step) || options.step <= 0.0 || options.step > 1.0)
        throw std::invalid_argument("forceScheme: step must be in (0, 1]");
    const int n = static_cast<int>(distances.rows());
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(dims, n);
    if (n == 0)
        return out;
    // The sweep reads column i as row i; a matrix from a slightly asymmetric
    // metric is averaged with its transpose first.
    Eigen::MatrixXd symmetric;
    const Eigen::MatrixXd* d = &distances;
    if (distances != distances.transpose()) {
        symmetric = 0.5 * (distances + distances.transpose());
        d = &symmetric;
    }
    const double extent = distances.maxCoeff();
    const double scale = extent > 0.0 ? extent : 1.0;
    // The start: uniform in a box as wide as the largest distance, from the
    // seeded generator (so a seed names a layout on every machine).
    Random random(options.seed);
    std::vector<double> y(static_cast<size_t>(n) * dims);
    for (double& v : y)
        v = random.uniform() * scale;
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    const int iterations = std::max(options.iterations, 0);
    const double tiny = 1e-12 * scale;
    for (int it = 0; it < iterations; ++it) {
        // Fisher-Yates with our generator: a fresh order per sweep keeps
        // early points from always being the ones pushed around.
        for (int k = n - 1; k > 0; --k)
            std::swap(order[k], order[random.below(static_cast<uint64_t>(k) + 1)]);
        // A step that decays to zero lets the layout settle instead of
        // oscillating between the pairs' competing corrections.
        const double step = options.step * static_cast<double>(iterations - it) / iterations;
        switch (dims) {
        case 2:
            sweep<2>(*d, y, dims, order, step, tiny, random);
            break;
        case 3:
            sweep<3>(*d, y, dims, order, step, tiny, random);
            break;
        default:
            sweep<0>(*d, y, dims, order, step, tiny, random);
        }
    }
    for (int i = 0; i < n; ++i)
        for (int c = 0; c < dims; ++c)
            out(c, i) = y[static_cast<size_t>(i) * dims + c];
    // Centred on the origin: the start box's corner means nothing.
    out.colwise() -= out.rowwise().mean();
    return out;
}

}  // namespace kinema
