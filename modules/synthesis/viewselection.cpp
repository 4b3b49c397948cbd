#include "viewselection.h"

#include "intern/projlinalg.h"

#include <analysis/kmeans.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kinema {

namespace {

// The rotation that carries a cluster's principal axes (largest first) onto
// right, up and normal. Each axis' sign is free; of the four proper choices
// the one with the largest trace is the smallest turn, so a cluster already
// facing the view barely moves.
Eigen::Matrix3d turnToView(const Eigen::Matrix3d& axes, const Eigen::Matrix3d& image)
{
    Eigen::Matrix3d best = Eigen::Matrix3d::Identity();
    double bestTrace = -std::numeric_limits<double>::infinity();
    for (const double s1 : {1.0, -1.0})
        for (const double s2 : {1.0, -1.0}) {
            Eigen::Matrix3d e;
            e.col(0) = s1 * axes.col(0);
            e.col(1) = s2 * axes.col(1);
            e.col(2) = e.col(0).cross(e.col(1));
            const Eigen::Matrix3d r = image * e.transpose();
            if (r.trace() > bestTrace) {
                bestTrace = r.trace();
                best = r;
            }
        }
    return best;
}

}  // namespace

ViewSelection selectViewLayout(const Eigen::MatrixXd& positions, const ViewFrame& view,
                               const ViewSelectionOptions& options)
{
    if (positions.rows() != 3)
        throw std::invalid_argument("selectView: positions have " + std::to_string(positions.rows()) +
                                    " rows; view selection needs 3D control targets");
    intern::requireFinite(positions, "selectView");
    if (!view.center.allFinite() || !view.right.allFinite() || !view.up.allFinite())
        throw std::invalid_argument("selectView: the view has a non-finite centre or axis");
    if (!(view.width > 0.0) || !(view.height > 0.0) || !std::isfinite(view.width) || !std::isfinite(view.height))
        throw std::invalid_argument("selectView: the view's width and height must be positive");
    if (!(options.fill > 0.0) || options.fill > 1.0)
        throw std::invalid_argument("selectView: fill must be in (0, 1]");
    const double rightNorm = view.right.norm();
    if (!(rightNorm > 0.0))
        throw std::invalid_argument("selectView: the view's right axis is zero");
    const Eigen::Vector3d right = view.right / rightNorm;
    Eigen::Vector3d up = view.up - view.up.dot(right) * right;
    if (!(up.norm() > 1e-9 * std::max(view.up.norm(), 1e-300)) || !(up.norm() > 0.0))
        throw std::invalid_argument("selectView: the view's up axis is parallel to its right axis");
    up.normalize();
    Eigen::Matrix3d image;
    image << right, up, right.cross(up);

    ViewSelection out;
    const Eigen::Index n = positions.cols();
    out.positions = positions;
    if (n == 0)
        return out;
    KMeansOptions kmeans;
    kmeans.seed = options.seed;
    const KMeansResult clusters = kMeans(positions, std::max(options.clusters, 1), kmeans);
    out.labels = clusters.labels;
    out.clusters = static_cast<int>(clusters.centroids.cols());
    for (int c = 0; c < out.clusters; ++c) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        int count = 0;
        for (Eigen::Index i = 0; i < n; ++i)
            if (out.labels[i] == c) {
                mean += positions.col(i);
                ++count;
            }
        if (count < 2)
            continue;  // a lone target has no axes to turn
        mean /= count;
        Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
        for (Eigen::Index i = 0; i < n; ++i)
            if (out.labels[i] == c) {
                const Eigen::Vector3d d = positions.col(i) - mean;
                covariance += d * d.transpose();
            }
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance / count);
        const Eigen::Matrix3d axes = solver.eigenvectors().rowwise().reverse();
        const Eigen::Matrix3d turn = turnToView(axes, image);
        for (Eigen::Index i = 0; i < n; ++i)
            if (out.labels[i] == c)
                out.positions.col(i) = mean + turn * (positions.col(i) - mean);
    }

    // Centre: the projected bounding box on the view centre, the mean depth
    // on the centre's; then one scale for all so the box fills the view.
    const Eigen::MatrixXd local = image.transpose() * (out.positions.colwise() - view.center);
    const Eigen::Vector3d low = local.rowwise().minCoeff(), high = local.rowwise().maxCoeff();
    const Eigen::Vector3d shift((low[0] + high[0]) / 2, (low[1] + high[1]) / 2, local.row(2).mean());
    const double spanX = high[0] - low[0], spanY = high[1] - low[1];
    double scale = std::numeric_limits<double>::infinity();
    if (spanX > 0.0)
        scale = std::min(scale, options.fill * view.width / spanX);
    if (spanY > 0.0)
        scale = std::min(scale, options.fill * view.height / spanY);
    if (!std::isfinite(scale))
        scale = 1.0;  // every target projects to one point: nothing to fit
    out.positions = (image * (scale * (local.colwise() - shift))).colwise() + view.center;
    return out;
}

Eigen::MatrixXd selectView(const Eigen::MatrixXd& positions3xN, const ViewFrame& view, int clusters, uint64_t seed)
{
    ViewSelectionOptions options;
    options.clusters = clusters;
    options.seed = seed;
    return selectViewLayout(positions3xN, view, options).positions;
}

}  // namespace kinema
