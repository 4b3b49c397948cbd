// LAMP, the local affine multidimensional projection of Joia, Coimbra,
// Cuminato, Paulovich and Nonato (2011), behind kinema::lamp (projection.h).
//
// For a point x with control points x_i placed at y_i:
//   alpha_i = 1 / ||x_i - x||^2,  x~ = sum alpha_i x_i / sum alpha_i,  y~ likewise,
//   A^T B = sum_i alpha_i (x_i - x~)(y_i - y~)^T = U S V^T,  M = U V^T,
//   y = (x - x~) M + y~,
// M being the orthogonal map that best carries the weighted controls onto
// their places. Every point is independent, so the points are split over the
// cores; within a chunk the sums over the controls are matrix products.

#include "../projection.h"

#include "projlinalg.h"

#include <runtime/parallel.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kinema {

namespace {

constexpr Eigen::Index kChunk = 64;

struct LampSetup {
    Eigen::MatrixXd controls;      // d x k, centred on their mean
    Eigen::VectorXd controlNorms;  // k, squared norms of the centred controls
    Eigen::MatrixXd positions;     // p x k
    Eigen::VectorXd mean;          // d
    Eigen::MatrixXd fallbackAxes;  // d x p, the data's principal axes
    double spread2 = 1.0;          // mean squared norm of the centred controls
};

// Completes column `k` of `u` (d x p, columns before k orthonormal) when the
// fitted map says nothing about that direction (fewer controls than
// dimensions, or controls that span less): the data's own principal axes,
// then the coordinate axes, keep the layout reproducible and NaN-free.
template <typename UType> void completeAxis(UType& u, int k, const Eigen::MatrixXd& fallback)
{
    const Eigen::Index d = u.rows();
    auto tryAxis = [&](Eigen::VectorXd axis) {
        for (int j = 0; j < k; ++j)
            axis -= u.col(j).dot(axis) * u.col(j);
        const double norm = axis.norm();
        if (!(norm > 0.25))
            return false;
        u.col(k) = axis / norm;
        return true;
    };
    for (Eigen::Index c = 0; c < fallback.cols(); ++c)
        if (fallback.col(c).squaredNorm() > 0.5 && tryAxis(fallback.col(c)))
            return;
    for (Eigen::Index e = 0; e < d; ++e)
        if (tryAxis(Eigen::VectorXd::Unit(d, e)))
            return;
    u.col(k).setZero();  // d < p: no direction left; that coordinate stays at y~
}

template <int P>
void lampChunk(const LampSetup& s, const Eigen::MatrixXd& data, Eigen::Index c0, Eigen::Index cols,
               Eigen::MatrixXd& out)
{
    // Fixed sizes for the usual 2 and 3 dimensions: no allocation per point
    // and the closed-form eigen solver.
    using Small = Eigen::Matrix<double, P, P>;
    using SmallVector = Eigen::Matrix<double, P, 1>;
    const Eigen::Index d = s.controls.rows(), k = s.controls.cols(), p = s.positions.rows();
    const Eigen::MatrixXd x = data.middleCols(c0, cols).colwise() - s.mean;
    // Squared distances to every control by the Gram expansion (one matrix
    // product for the chunk); the few that come out small are redone
    // directly, since those carry the largest weights.
    Eigen::MatrixXd d2 = -2.0 * (s.controls.transpose() * x);
    const Eigen::VectorXd xNorms = x.colwise().squaredNorm().transpose();
    d2.colwise() += s.controlNorms;
    d2.rowwise() += xNorms.transpose();
    const double near = 1e-6 * s.spread2, coincident = 1e-24 * s.spread2;
    // Right-hand sides for one product: per point the weights alpha and the
    // weighted offsets alpha_i (y_i - y~), giving x~ and A^T B at once.
    Eigen::MatrixXd rhs(k, cols * (p + 1));
    Eigen::VectorXd alphaSum(cols);
    Eigen::MatrixXd yMean(p, cols);
    std::vector<Eigen::Index> landed(cols, -1);
    for (Eigen::Index c = 0; c < cols; ++c) {
        Eigen::Index nearest = 0;
        for (Eigen::Index i = 0; i < k; ++i) {
            double& v = d2(i, c);
            if (v <= near)
                v = (s.controls.col(i) - x.col(c)).squaredNorm();
            if (v < d2(nearest, c))
                nearest = i;
        }
        if (d2(nearest, c) <= coincident) {
            // On a control (or its duplicate: the first one wins): exactly there.
            landed[c] = nearest;
            rhs.middleCols(c * (p + 1), p + 1).setZero();
            continue;
        }
        auto alpha = rhs.col(c * (p + 1));
        alpha = d2.col(c).cwiseInverse();
        alphaSum[c] = alpha.sum();
        yMean.col(c) = s.positions * alpha / alphaSum[c];
        for (Eigen::Index r = 0; r < p; ++r)
            rhs.col(c * (p + 1) + 1 + r) =
                alpha.cwiseProduct((s.positions.row(r).array() - yMean(r, c)).matrix().transpose());
    }
    const Eigen::MatrixXd sums = s.controls * rhs;  // d x cols (p + 1)
    Eigen::MatrixXd u(d, p);
    for (Eigen::Index c = 0; c < cols; ++c) {
        if (landed[c] >= 0) {
            out.col(c0 + c) = s.positions.col(landed[c]);
            continue;
        }
        const Eigen::VectorXd xMean = sums.col(c * (p + 1)) / alphaSum[c];
        // sum alpha_i (x_i - x~)(y_i - y~)^T = sum alpha_i x_i (y_i - y~)^T
        // - x~ sum alpha_i (y_i - y~)^T; the second sum is zero up to rounding.
        SmallVector offsetSum(p);
        for (Eigen::Index r = 0; r < p; ++r)
            offsetSum[r] = rhs.col(c * (p + 1) + 1 + r).sum();
        const Eigen::MatrixXd m = sums.middleCols(c * (p + 1) + 1, p) - xMean * offsetSum.transpose();
        // Polar factor U V^T of m from the eigen decomposition of m^T m = V S^2 V^T.
        const Small mtm = m.transpose() * m;
        Eigen::SelfAdjointEigenSolver<Small> eig;
        if constexpr (P == Eigen::Dynamic)
            eig.compute(mtm);
        else
            eig.computeDirect(mtm);
        const Small v = eig.eigenvectors().rowwise().reverse();
        const SmallVector sigma2 = eig.eigenvalues().reverse();
        const double top = std::max(sigma2[0], 0.0);
        int k2 = 0;
        for (; k2 < p; ++k2) {
            const double s2 = sigma2[k2];
            if (!(top > 0.0) || !(s2 > 1e-20 * top))
                break;
            u.col(k2) = m * v.col(k2) / std::sqrt(s2);
        }
        for (int r = k2; r < p; ++r)
            completeAxis(u, r, s.fallbackAxes);
        const Eigen::VectorXd offset = x.col(c) - xMean;
        out.col(c0 + c) = v * (u.transpose() * offset) + yMean.col(c);
    }
}

}  // namespace

Eigen::MatrixXd lamp(const Eigen::MatrixXd& data, const Eigen::MatrixXd& controlData,
                     const Eigen::MatrixXd& controlPositions)
{
    if (controlData.cols() != controlPositions.cols())
        throw std::invalid_argument("lamp: " + std::to_string(controlData.cols()) + " control points but " +
                                    std::to_string(controlPositions.cols()) + " control positions");
    if (controlData.cols() == 0)
        throw std::invalid_argument("lamp: no control points");
    if (controlData.rows() != data.rows())
        throw std::invalid_argument("lamp: the data has " + std::to_string(data.rows()) +
                                    " features, the control points " + std::to_string(controlData.rows()));
    if (controlPositions.rows() < 1)
        throw std::invalid_argument("lamp: the control positions have no coordinates");
    intern::requireFinite(data, "lamp (data)");
    intern::requireFinite(controlData, "lamp (control points)");
    intern::requireFinite(controlPositions, "lamp (control positions)");
    const Eigen::Index n = data.cols(), p = controlPositions.rows();
    Eigen::MatrixXd out(p, n);
    if (n == 0)
        return out;
    LampSetup s;
    s.mean = controlData.rowwise().mean();
    s.controls = controlData.colwise() - s.mean;
    s.controlNorms = s.controls.colwise().squaredNorm().transpose();
    s.positions = controlPositions;
    s.spread2 = s.controlNorms.mean();
    if (!(s.spread2 > 0.0))
        s.spread2 = std::max((data.colwise() - s.mean).colwise().squaredNorm().maxCoeff(), 1e-300);
    s.fallbackAxes = intern::principalAxes(data, static_cast<int>(p)).axes;
    const int chunks = static_cast<int>((n + kChunk - 1) / kChunk);
    const double cost = static_cast<double>(kChunk) * controlData.cols() * controlData.rows() * (2.0 * p + 4.0);
    runtime::parallelFor(chunks, runtime::grainFor(chunks, cost), [&](long lo, long hi) {
        for (int b = lo; b < hi; ++b) {
            const Eigen::Index c0 = b * kChunk, cols = std::min(kChunk, n - c0);
            if (p == 2)
                lampChunk<2>(s, data, c0, cols, out);
            else if (p == 3)
                lampChunk<3>(s, data, c0, cols, out);
            else
                lampChunk<Eigen::Dynamic>(s, data, c0, cols, out);
        }
    });
    return out;
}

}  // namespace kinema
