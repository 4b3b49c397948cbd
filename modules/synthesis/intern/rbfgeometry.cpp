#include "rbfgeometry.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <numeric>
#include <sstream>

namespace kinema::rbf {

void Geometry::polynomial(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> out) const
{
    out(0) = 1.0;
    if (basis.cols() > 0)
        out.tail(basis.cols()).noalias() = basis.transpose() * u;
}

void Geometry::setPoints(Eigen::MatrixXd distinct)
{
    points = std::move(distinct);
    axes = points.transpose();
}

void Geometry::distances(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> out) const
{
    auto d = out.array();
    const Eigen::Index n = out.size();
    d = (axes.col(0).head(n).array() - u[0]).square();
    for (int k = 1; k < dims; ++k)
        d += (axes.col(k).head(n).array() - u[k]).square();
    d = d.sqrt();
}

void Geometry::basisRow(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::VectorXd> out) const
{
    const Eigen::VectorXd u = normalise(c);
    distances(u, out.head(count()));
    polynomial(u, out.tail(terms()));
}

double Geometry::offSpan(const Eigen::Ref<const Eigen::VectorXd>& u) const
{
    return (u - basis * (basis.transpose() * u)).norm();
}

Geometry buildGeometry(const Eigen::MatrixXd& positions)
{
    Geometry g;
    g.dims = static_cast<int>(positions.rows());
    g.mean = positions.rowwise().mean();
    const Eigen::MatrixXd centred = positions.colwise() - g.mean;
    const double extent = centred.cwiseAbs().maxCoeff();
    g.scale = extent > 0.0 ? extent : 1.0;
    const Eigen::MatrixXd u = centred / g.scale;
    // The span's directions are the principal axes along which the targets
    // actually spread; measuring the spread as the largest projection (not
    // the eigenvalue) keeps the test in the same units as kTolerance.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(u * u.transpose());
    std::vector<int> kept;
    for (int k = g.dims - 1; k >= 0; --k) {
        const double spread = (eigen.eigenvectors().col(k).transpose() * u).cwiseAbs().maxCoeff();
        if (spread > kTolerance && static_cast<int>(kept.size()) < positions.cols() - 1)
            kept.push_back(k);
    }
    g.basis.resize(g.dims, static_cast<int>(kept.size()));
    for (size_t k = 0; k < kept.size(); ++k)
        g.basis.col(static_cast<int>(k)) = eigen.eigenvectors().col(kept[k]);
    return g;
}

std::vector<int> coincidentGroups(const Eigen::MatrixXd& points)
{
    const int n = static_cast<int>(points.cols());
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return points(0, a) < points(0, b) || (points(0, a) == points(0, b) && a < b); });
    std::vector<int> group(n);
    std::iota(group.begin(), group.end(), 0);
    for (int s = 0; s < n; ++s) {
        const int i = order[s];
        for (int t = s + 1; t < n && points(0, order[t]) - points(0, i) <= kTolerance; ++t) {
            const int j = order[t];
            if ((points.col(i) - points.col(j)).norm() <= kTolerance) {
                const int first = std::min(group[i], group[j]);
                group[i] = group[j] = std::min(first, std::min(i, j));
            }
        }
    }
    // Chains (a near b near c) collapse onto their smallest index.
    for (int i = 0; i < n; ++i)
        group[i] = group[group[i]];
    return group;
}

std::string formatPosition(const Eigen::Ref<const Eigen::VectorXd>& c)
{
    std::ostringstream s;
    s.precision(6);
    s << '(';
    for (int k = 0; k < c.size(); ++k)
        s << (k ? ", " : "") << c(k);
    s << ')';
    return s.str();
}

}  // namespace kinema::rbf
