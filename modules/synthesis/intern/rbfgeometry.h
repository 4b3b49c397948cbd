#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kinema::rbf {

// Positions below this distance apart (in the normalised frame, where the
// targets span at most [-1, 1] per axis) are one point; a direction along
// which the targets spread less than this is outside their affine span.
inline constexpr double kTolerance = 1e-9;

// Where the targets live, normalised for conditioning: u = (c - mean) / scale
// keeps the kernel and the polynomial columns O(1) whatever the units.
// Immutable once built: cardinal functions and copies of an interpolator share it.
struct Geometry {
    int dims = 0;
    Eigen::VectorXd mean;
    double scale = 1.0;
    // Orthonormal directions (dims x r) of the targets' affine span; the
    // polynomial is a(u) = a_0 + b . (basis^T u), so it has 1 + r terms.
    Eigen::MatrixXd basis;
    Eigen::MatrixXd points;  // dims x N, the distinct targets, normalised
    // The same points as N x dims, one contiguous column per axis, so that
    // the distances from a position to every target vectorise. setPoints()
    // keeps the two in step.
    Eigen::MatrixXd axes;
    void setPoints(Eigen::MatrixXd distinct);

    int count() const { return static_cast<int>(points.cols()); }
    int terms() const { return 1 + static_cast<int>(basis.cols()); }
    Eigen::VectorXd normalise(const Eigen::Ref<const Eigen::VectorXd>& c) const { return (c - mean) / scale; }
    // The polynomial terms [1, basis^T u] of a normalised position.
    void polynomial(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> out) const;
    // |u - u_i| for the first out.size() targets i (all of them, or the
    // base of a bordered system), for a normalised position u.
    void distances(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> out) const;
    // [|u - u_0|, ..., |u - u_{N-1}|, polynomial(u)] for a raw position c:
    // the row that, times the coefficients, gives f(c).
    void basisRow(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::VectorXd> out) const;
    // Distance of a normalised position from the affine span.
    double offSpan(const Eigen::Ref<const Eigen::VectorXd>& u) const;
};

// Normalisation and affine span of `positions` (dims x n, finite, n >= 1);
// The caller sets the distinct targets with setPoints().
Geometry buildGeometry(const Eigen::MatrixXd& positions);

// Groups coincident columns of normalised points (dims x n): group[i] is the
// index of the first column at the same place as column i (i itself when it
// is the first). Sort-and-sweep along the first axis: O(n log n) for spread
// layouts.
std::vector<int> coincidentGroups(const Eigen::MatrixXd& points);

// Formats a position for messages: "(0.5, 1, 2)".
std::string formatPosition(const Eigen::Ref<const Eigen::VectorXd>& c);

}  // namespace kinema::rbf
