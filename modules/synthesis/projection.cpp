#include "projection.h"

#include "intern/projlinalg.h"
#include "intern/random.h"

#include <runtime/parallel.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kinema {

namespace intern {

void fixSign(Eigen::Ref<Eigen::VectorXd> axis)
{
    if (axis.size() == 0)
        return;
    Eigen::Index largest = 0;
    for (Eigen::Index i = 1; i < axis.size(); ++i)
        if (std::abs(axis[i]) > std::abs(axis[largest]))
            largest = i;
    if (axis[largest] < 0.0)
        axis = -axis;
}

void requireFinite(const Eigen::MatrixXd& m, const char* what)
{
    if (m.allFinite())
        return;
    for (Eigen::Index c = 0; c < m.cols(); ++c)
        for (Eigen::Index r = 0; r < m.rows(); ++r)
            if (!std::isfinite(m(r, c)))
                throw std::invalid_argument(std::string(what) + ": entry (" + std::to_string(r) + ", " +
                                            std::to_string(c) + ") is not finite");
}

PrincipalAxes principalAxes(const Eigen::MatrixXd& data, int dims)
{
    const Eigen::Index rows = data.rows(), n = data.cols();
    PrincipalAxes out;
    out.mean = n > 0 ? Eigen::VectorXd(data.rowwise().mean()) : Eigen::VectorXd::Zero(rows);
    out.axes = Eigen::MatrixXd::Zero(rows, dims);
    out.variances = Eigen::VectorXd::Zero(dims);
    const int usable = static_cast<int>(std::min<Eigen::Index>(dims, rows));
    if (usable == 0)
        return out;
    const Eigen::MatrixXd centred = data.colwise() - out.mean;
    const double inv = n > 0 ? 1.0 / static_cast<double>(n) : 0.0;
    if (rows <= n || n == 0) {
        // Covariance (rows x rows): the usual case, frames outnumber features.
        Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(rows, rows);
        cov.selfadjointView<Eigen::Lower>().rankUpdate(centred, inv);
        cov = cov.selfadjointView<Eigen::Lower>();
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(cov);
        for (int k = 0; k < usable; ++k) {
            out.axes.col(k) = solver.eigenvectors().col(rows - 1 - k);
            out.variances[k] = std::max(0.0, solver.eigenvalues()[rows - 1 - k]);
        }
    } else {
        // Fewer points than features: the Gram matrix (n x n) has the same
        // non-zero spectrum, and its eigenvectors map to the axes.
        Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(n, n);
        gram.selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose(), inv);
        gram = gram.selfadjointView<Eigen::Lower>();
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
        int filled = 0;
        for (Eigen::Index k = n - 1; k >= 0 && filled < usable; --k) {
            const double lambda = solver.eigenvalues()[k];
            Eigen::VectorXd axis = centred * solver.eigenvectors().col(k);
            // Re-orthogonalise: rounding leaks between close eigenvalues.
            for (int j = 0; j < filled; ++j)
                axis -= out.axes.col(j).dot(axis) * out.axes.col(j);
            const double norm = axis.norm();
            if (!(lambda > 0.0) || norm <= 1e-12 * std::sqrt(std::max(lambda, 0.0) * n) || norm == 0.0)
                break;
            out.axes.col(filled) = axis / norm;
            out.variances[filled] = lambda;
            ++filled;
        }
        // Directions with no variance: any orthonormal completion, taken
        // from the coordinate axes in order so it is reproducible.
        for (Eigen::Index e = 0; e < rows && filled < usable; ++e) {
            Eigen::VectorXd axis = Eigen::VectorXd::Unit(rows, e);
            for (int j = 0; j < filled; ++j)
                axis -= out.axes.col(j).dot(axis) * out.axes.col(j);
            if (axis.norm() > 0.5) {
                out.axes.col(filled) = axis.normalized();
                ++filled;
            }
        }
    }
    for (int k = 0; k < usable; ++k)
        fixSign(out.axes.col(k));
    return out;
}

}  // namespace intern

namespace {

constexpr double kSqrt2 = 1.4142135623730951;

double heightOf(const Skeleton& skeleton)
{
    const double h = skeleton.height();
    return h > 0.0 && std::isfinite(h) ? h : 1.0;
}

void requireDims(int dims, const char* what)
{
    if (dims < 1)
        throw std::invalid_argument(std::string(what) + ": dims must be at least 1, not " + std::to_string(dims));
}

void requireDistances(const Eigen::MatrixXd& distances, const char* what)
{
    if (distances.rows() != distances.cols())
        throw std::invalid_argument(std::string(what) + ": the distance matrix is " + std::to_string(distances.rows()) +
                                    " x " + std::to_string(distances.cols()) + ", not square");
    intern::requireFinite(distances, what);
    if (distances.size() > 0 && distances.minCoeff() < 0.0)
        throw std::invalid_argument(std::string(what) + ": the distance matrix has a negative entry");
}

// Entries of the squared distance matrix, symmetrised (a matrix built from
// two passes of a non-symmetric metric would give a non-symmetric B).
inline double squaredDistance(const Eigen::MatrixXd& d, Eigen::Index i, Eigen::Index j)
{
    const double v = 0.5 * (d(i, j) + d(j, i));
    return v * v;
}

// B q for the double-centred B = -1/2 J (D o D) J of classical MDS, without
// forming B or D o D (5,000 frames would be two more 200 MB matrices).
Eigen::MatrixXd applyMdsOperator(const Eigen::MatrixXd& distances, const Eigen::MatrixXd& q)
{
    const Eigen::Index n = distances.rows();
    const Eigen::MatrixXd qc = q.rowwise() - q.colwise().mean();
    Eigen::MatrixXd t(n, q.cols());
    constexpr Eigen::Index kBlock = 128;
    const int blocks = static_cast<int>((n + kBlock - 1) / kBlock);
    const long grain = runtime::grainFor(blocks, static_cast<double>(kBlock) * n * q.cols() * 2.0);
    runtime::parallelFor(blocks, grain, [&](long lo, long hi) {
        Eigen::MatrixXd squares;
        for (int b = lo; b < hi; ++b) {
            const Eigen::Index r0 = b * kBlock, rows = std::min(kBlock, n - r0);
            squares.resize(rows, n);
            for (Eigen::Index j = 0; j < n; ++j)
                for (Eigen::Index i = 0; i < rows; ++i)
                    squares(i, j) = squaredDistance(distances, r0 + i, j);
            t.middleRows(r0, rows).noalias() = squares * qc;
        }
    });
    return -0.5 * (t.rowwise() - t.colwise().mean());
}

Eigen::MatrixXd mdsCoordinates(const Eigen::MatrixXd& vectors, const Eigen::VectorXd& values, int dims)
{
    const Eigen::Index n = vectors.rows();
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(dims, n);
    for (int k = 0; k < dims && k < vectors.cols(); ++k) {
        // Negative eigenvalues (distances that no Euclidean layout has) give
        // no coordinate rather than an imaginary one.
        if (!(values[k] > 0.0))
            continue;
        Eigen::VectorXd v = vectors.col(k);
        intern::fixSign(v);
        out.row(k) = std::sqrt(values[k]) * v.transpose();
    }
    return out;
}

}  // namespace

std::string_view projectionMethodName(ProjectionMethod method)
{
    switch (method) {
    case ProjectionMethod::Pca:
        return "pca";
    case ProjectionMethod::Mds:
        return "mds";
    case ProjectionMethod::Force:
        return "force";
    case ProjectionMethod::Lamp:
        return "lamp";
    }
    return "pca";
}

std::optional<ProjectionMethod> projectionMethodFromName(std::string_view name)
{
    for (ProjectionMethod m :
         {ProjectionMethod::Pca, ProjectionMethod::Mds, ProjectionMethod::Force, ProjectionMethod::Lamp})
        if (projectionMethodName(m) == name)
            return m;
    return std::nullopt;
}

PoseSpace featureSpace()
{
    return PoseSpace{true, true};
}

Eigen::MatrixXd poseFeatureMatrix(const Motion& motion, PoseMetric metric, int first, int count)
{
    return poseFeatureMatrix(motion, metric, PoseDistance(motion.skeleton()), estimateGround(motion), featureSpace(),
                             first, count);
}

Eigen::MatrixXd poseFeatureMatrix(const Motion& motion, PoseMetric metric, const PoseDistance& distance,
                                  const Ground& ground, PoseSpace space, int first, int count)
{
    const Skeleton& skeleton = motion.skeleton();
    const int frames = motion.frameCount();
    first = std::clamp(first, 0, frames);
    count = count < 0 ? frames - first : std::min(count, frames - first);
    const int points = skeleton.pointCount(), joints = skeleton.jointCount();
    if (metric == PoseMetric::Positional) {
        const int weighted = std::min<int>(points, static_cast<int>(distance.pointWeights().size()));
        Eigen::MatrixXd out = Eigen::MatrixXd::Zero(3 * points, count);
        if (count == 0 || points == 0)
            return out;
        std::vector<Eigen::Vector3d> positions = forwardKinematicsRange(motion, first, count);
        std::vector<double> roots(weighted);
        for (int i = 0; i < weighted; ++i)
            roots[i] = std::sqrt(distance.pointWeights()[i]);
        runtime::parallelFor(count, runtime::grainFor(count, points * 60.0), [&](long lo, long hi) {
            for (int f = lo; f < hi; ++f) {
                std::span<Eigen::Vector3d> frame(positions.data() + static_cast<size_t>(f) * points, points);
                const Eigen::Quaterniond root =
                    joints > 0 ? motion.rotation(first + f, 0) : Eigen::Quaterniond::Identity();
                PoseDistance::transformPositions(skeleton, frame, root, ground, space);
                for (int i = 0; i < weighted; ++i)
                    out.block<3, 1>(3 * i, f) = roots[i] * frame[i];
            }
        });
        return out;
    }

    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(10 * joints + 3, count);
    if (count == 0 || joints == 0)
        return out;
    const int weighted = std::min<int>(joints, static_cast<int>(distance.jointWeights().size()));
    std::vector<double> roots(weighted);
    for (int j = 0; j < weighted; ++j)
        roots[j] = std::sqrt(0.5 * distance.jointWeights()[j]);
    const bool inSpace = space.rootAligned || space.scaleFree;
    double w0 = distance.rootPositionWeight();
    if (space.scaleFree)
        w0 *= heightOf(skeleton) * heightOf(skeleton);
    const double rootWeight = std::sqrt(w0);
    std::vector<Eigen::Vector3d> positions;
    if (inSpace)
        positions = forwardKinematicsRange(motion, first, count);
    runtime::parallelFor(count, runtime::grainFor(count, joints * 40.0), [&](long lo, long hi) {
        for (int f = lo; f < hi; ++f) {
            const std::span<const Eigen::Quaterniond> rotations = motion.frameRotations(first + f);
            Eigen::Vector3d rootPosition = Eigen::Vector3d::Zero();
            Eigen::Quaterniond rootRotation = rotations[0];
            if (inSpace) {
                std::span<Eigen::Vector3d> frame(positions.data() + static_cast<size_t>(f) * points, points);
                if (space.rootAligned)
                    rootRotation = PoseDistance::headingInverse(skeleton, frame, rotations[0], ground) * rotations[0];
                PoseDistance::transformPositions(skeleton, frame, rotations[0], ground, space);
                rootPosition = frame[0];
            } else if (skeleton.translatedJointCount() > 0) {
                rootPosition = motion.frameTranslations(first + f)[0];
            }
            for (int j = 0; j < weighted; ++j) {
                const Eigen::Quaterniond q = (j == 0 ? rootRotation : rotations[j]).normalized();
                const double c[4] = {q.w(), q.x(), q.y(), q.z()};
                double* row = &out(10 * j, f);
                int r = 0;
                for (int a = 0; a < 4; ++a)
                    for (int b = a; b < 4; ++b)
                        row[r++] = roots[j] * c[a] * c[b] * (a == b ? 1.0 : kSqrt2);
            }
            out.block<3, 1>(10 * joints, f) = rootWeight * rootPosition;
        }
    });
    return out;
}

Eigen::MatrixXd pcaProject(const Eigen::MatrixXd& data, int dims)
{
    requireDims(dims, "pcaProject");
    intern::requireFinite(data, "pcaProject");
    const intern::PrincipalAxes pca = intern::principalAxes(data, dims);
    return pca.axes.transpose() * (data.colwise() - pca.mean);
}

Eigen::MatrixXd classicalMds(const Eigen::MatrixXd& distances, int dims)
{
    requireDims(dims, "classicalMds");
    requireDistances(distances, "classicalMds");
    const Eigen::Index n = distances.rows();
    if (n == 0)
        return Eigen::MatrixXd(dims, 0);
    if (n <= 400 || dims + 10 >= n) {
        Eigen::MatrixXd b(n, n);
        for (Eigen::Index j = 0; j < n; ++j)
            for (Eigen::Index i = 0; i < n; ++i)
                b(i, j) = squaredDistance(distances, i, j);
        const Eigen::VectorXd rowMean = b.rowwise().mean();
        const double mean = rowMean.mean();
        // B = -1/2 (S_ij - r_i - r_j + m): S double-centred (S is symmetric).
        for (Eigen::Index j = 0; j < n; ++j)
            for (Eigen::Index i = 0; i < n; ++i)
                b(i, j) = -0.5 * (b(i, j) - rowMean[i] - rowMean[j] + mean);
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(b);
        const int k = static_cast<int>(std::min<Eigen::Index>(dims, n));
        return mdsCoordinates(solver.eigenvectors().rightCols(k).rowwise().reverse(),
                              solver.eigenvalues().tail(k).reverse(), dims);
    }
    // Subspace iteration with Rayleigh-Ritz on a block a little wider than
    // dims: O(n^2) per step instead of the O(n^3) of a full solve. The start
    // block comes from our own generator, so the result is reproducible.
    const int block = static_cast<int>(std::min<Eigen::Index>(dims + 10, n));
    intern::Random random(0x6d6473);
    Eigen::MatrixXd q(n, block);
    for (Eigen::Index c = 0; c < block; ++c)
        for (Eigen::Index r = 0; r < n; ++r)
            q(r, c) = random.uniform() - 0.5;
    q = Eigen::HouseholderQR<Eigen::MatrixXd>(q).householderQ() * Eigen::MatrixXd::Identity(n, block);
    Eigen::MatrixXd ritzVectors;
    Eigen::VectorXd ritzValues;
    for (int iteration = 0; iteration < 300; ++iteration) {
        const Eigen::MatrixXd z = applyMdsOperator(distances, q);
        const Eigen::MatrixXd h = q.transpose() * z;
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> small(0.5 * (h + h.transpose()));
        // Largest first, by value (B is indefinite for non-Euclidean distances).
        const Eigen::MatrixXd w = small.eigenvectors().rowwise().reverse();
        ritzValues = small.eigenvalues().reverse();
        ritzVectors = q * w;
        const Eigen::MatrixXd residual = z * w - ritzVectors * ritzValues.asDiagonal();
        const double scale = std::max(ritzValues.cwiseAbs().maxCoeff(), 1e-300);
        bool converged = true;
        for (int k = 0; k < dims && k < block; ++k)
            converged = converged && residual.col(k).norm() <= 1e-9 * scale;
        if (converged)
            break;
        q = Eigen::HouseholderQR<Eigen::MatrixXd>(z).householderQ() * Eigen::MatrixXd::Identity(n, block);
    }
    return mdsCoordinates(ritzVectors, ritzValues, dims);
}

Eigen::MatrixXd distanceMatrix(const Eigen::MatrixXd& data)
{
    intern::requireFinite(data, "distanceMatrix");
    const Eigen::Index n = data.cols();
    if (n == 0)
        return Eigen::MatrixXd(0, 0);
    // Centring first keeps the Gram expansion's cancellation small; entries
    // that still come out near zero are computed directly.
    const Eigen::MatrixXd centred = data.colwise() - data.rowwise().mean();
    const Eigen::VectorXd norms = centred.colwise().squaredNorm().transpose();
    Eigen::MatrixXd out(n, n);
    constexpr Eigen::Index kBlock = 128;
    const int blocks = static_cast<int>((n + kBlock - 1) / kBlock);
    const long grain = runtime::grainFor(blocks, static_cast<double>(kBlock) * n * data.rows() * 2.0);
    runtime::parallelFor(blocks, grain, [&](long lo, long hi) {
        for (int b = lo; b < hi; ++b) {
            const Eigen::Index c0 = b * kBlock, cols = std::min(kBlock, n - c0);
            out.middleCols(c0, cols).noalias() = -2.0 * (centred.transpose() * centred.middleCols(c0, cols));
            for (Eigen::Index j = c0; j < c0 + cols; ++j)
                for (Eigen::Index i = 0; i < n; ++i) {
                    double d2 = out(i, j) + norms[i] + norms[j];
                    if (d2 <= 1e-8 * std::max(norms[i], norms[j]))
                        d2 = (centred.col(i) - centred.col(j)).squaredNorm();
                    out(i, j) = std::sqrt(std::max(d2, 0.0));
                }
        }
    });
    // Exactly symmetric with a zero diagonal, whatever the rounding did.
    for (Eigen::Index j = 0; j < n; ++j) {
        out(j, j) = 0.0;
        for (Eigen::Index i = j + 1; i < n; ++i)
            out(i, j) = out(j, i);
    }
    return out;
}

}  // namespace kinema
