#include "rbfsystem.h"

#include "rbfkernels.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinema::rbf {

namespace {

// Columns per chunk of a multi-column solve: enough for the kernels to keep
// every core busy with pieces of 64 columns, few enough for progress to move
// and a cancel to be felt within a fraction of a second.
constexpr int kSolveChunk = 256;

bool report(const std::function<bool(double)>& progress, double fraction)
{
    return !progress || progress(std::clamp(fraction, 0.0, 1.0));
}

struct ProgressContext {
    const std::function<bool(double)>* progress;
    double start, share;
};

bool forwardProgress(void* context, double fraction)
{
    const auto* c = static_cast<const ProgressContext*>(context);
    return report(*c->progress, c->start + c->share * fraction);
}

}  // namespace

std::string System::factor(std::shared_ptr<const Geometry> geometry, const std::function<bool(double)>& progress,
                           double progressShare)
{
    m_geometry = std::move(geometry);
    const Geometry& g = *m_geometry;
    auto base = std::make_shared<Base>();
    const int n = g.count();
    const int q = g.terms();
    const int r = n - q;
    base->n = n;
    base->q = q;

    Eigen::MatrixXd p(n, q);
    Eigen::VectorXd terms(q);
    for (int i = 0; i < n; ++i) {
        g.polynomial(g.points.col(i), terms);
        p.row(i) = terms.transpose();
    }
    base->qr.compute(p);

    Eigen::MatrixXd& t = base->transformed;
    t.resize(n, n);
    for (int j = 0; j < n; ++j)
        g.distances(g.points.col(j), t.col(j));
    if (!report(progress, 0.02 * progressShare))
        return "cancelled";
    // Q^T Phi Q by the q reflections from both sides: O(n^2 q).
    t.applyOnTheLeft(base->qr.householderQ().adjoint());
    t.applyOnTheRight(base->qr.householderQ());
    base->b11 = t.topLeftCorner(q, q);
    base->b12 = t.topRightCorner(q, r);
    if (!report(progress, 0.05 * progressShare))
        return "cancelled";
    if (r > 0) {
        auto m = t.bottomRightCorner(r, r);
        m = -m;
        ProgressContext context{&progress, 0.05 * progressShare, 0.95 * progressShare};
        const int failed =
            kernels().cholesky(m.data(), r, t.outerStride(), progress ? forwardProgress : nullptr, &context);
        if (failed == -2)
            return "cancelled";
        if (failed >= 0)
            return "not definite";
    }
    m_base = std::move(base);
    m_border.resize(n + q, 0);
    m_borderSolved.resize(n + q, 0);
    m_schur.resize(0, 0);
    m_schurLu = Eigen::PartialPivLU<Eigen::MatrixXd>();
    m_baseSolution.resize(0, 0);
    m_borderTargets.resize(0, 0);
    return {};
}

Eigen::MatrixXd System::solveBase(const Eigen::Ref<const Eigen::MatrixXd>& rhs,
                                  const std::function<bool(double)>& progress, double progressStart,
                                  double progressShare) const
{
    const Base& b = *m_base;
    const int n = b.n, q = b.q, r = n - q;
    const int m = static_cast<int>(rhs.cols());
    Eigen::MatrixXd out(n + q, m);
    const auto rTri = b.qr.matrixQR().topLeftCorner(q, q).triangularView<Eigen::Upper>();
    const auto l = b.transformed.bottomRightCorner(r, r);
    for (int c0 = 0; c0 < m; c0 += kSolveChunk) {
        const int cols = std::min(kSolveChunk, m - c0);
        Eigen::MatrixXd h = rhs.block(0, c0, n, cols);
        h.applyOnTheLeft(b.qr.householderQ().adjoint());
        const Eigen::MatrixXd y1 = rTri.transpose().solve(rhs.block(n, c0, q, cols));
        Eigen::MatrixXd y2;
        if (r > 0) {
            y2 = h.bottomRows(r);
            y2.noalias() -= b.b12.transpose() * y1;
            kernels().choleskySolve(l.data(), r, l.outerStride(), y2.data(), cols, y2.outerStride());
            y2 = -y2;
        }
        Eigen::MatrixXd a = h.topRows(q);
        a.noalias() -= b.b11 * y1;
        if (r > 0)
            a.noalias() -= b.b12 * y2;
        rTri.solveInPlace(a);
        auto w = out.block(0, c0, n, cols);
        w.topRows(q) = y1;
        if (r > 0)
            w.bottomRows(r) = y2;
        w.applyOnTheLeft(b.qr.householderQ());
        out.block(n, c0, q, cols) = a;
        report(progress, progressStart + progressShare * (c0 + cols) / std::max(1, m));
    }
    return out;
}

Eigen::MatrixXd System::borderColumns(int first, int count) const
{
    const Geometry& g = *m_geometry;
    const int n = m_base->n, q = m_base->q;
    Eigen::MatrixXd columns(n + q, count);
    for (int k = 0; k < count; ++k) {
        const auto u = g.points.col(first + k);
        g.distances(u, columns.col(k).head(n));
        g.polynomial(u, columns.col(k).tail(q));
    }
    return columns;
}

std::string System::extend(std::shared_ptr<const Geometry> geometry, int added)
{
    m_geometry = std::move(geometry);
    const Geometry& g = *m_geometry;
    const int n = m_base->n;
    const int before = borderCount();
    const int total = before + added;
    const Eigen::MatrixXd columns = borderColumns(n + before, added);
    const Eigen::MatrixXd solved = solveBase(columns);

    const auto border = g.points.middleCols(n, total);
    Eigen::MatrixXd schur(total, total);
    schur.topLeftCorner(before, before) = m_schur;
    for (int k = 0; k < added; ++k) {
        const int j = before + k;
        Eigen::VectorXd c = (border.colwise() - border.col(j)).colwise().norm().transpose();
        if (before > 0)
            c.head(before).noalias() -= m_border.transpose() * solved.col(k);
        c.tail(added).noalias() -= columns.transpose() * solved.col(k);
        schur.col(j) = c;
        schur.row(j) = c.transpose();
    }
    m_border.conservativeResize(Eigen::NoChange, total);
    m_border.rightCols(added) = columns;
    m_borderSolved.conservativeResize(Eigen::NoChange, total);
    m_borderSolved.rightCols(added) = solved;
    m_schur = std::move(schur);
    m_schurLu.compute(m_schur);
    if (!(m_schurLu.rcond() > 1e3 * std::numeric_limits<double>::epsilon()))
        return "not definite";
    return {};
}

void System::assemble(const Eigen::MatrixXd& baseSolution, const Eigen::MatrixXd& borderSolution,
                      Eigen::MatrixXd& coefficients) const
{
    const int n = m_base->n, q = m_base->q, k = borderCount();
    const int m = static_cast<int>(baseSolution.cols());
    coefficients.resize(n + k + q, m);
    coefficients.topRows(n) = baseSolution.topRows(n);
    coefficients.bottomRows(q) = baseSolution.bottomRows(q);
    if (k > 0) {
        coefficients.topRows(n).noalias() -= m_borderSolved.topRows(n) * borderSolution;
        coefficients.bottomRows(q).noalias() -= m_borderSolved.bottomRows(q) * borderSolution;
        coefficients.middleRows(n, k) = borderSolution;
    }
}

std::string System::solveValues(const Eigen::MatrixXd& values, Eigen::MatrixXd& coefficients,
                                const std::function<bool(double)>& progress, double progressStart)
{
    const int n = m_base->n, q = m_base->q, k = borderCount();
    const int m = static_cast<int>(values.cols());
    Eigen::MatrixXd rhs(n + q, m);
    rhs.topRows(n) = values.topRows(n);
    rhs.bottomRows(q).setZero();
    m_baseSolution = solveBase(rhs, progress, progressStart, 1.0 - progressStart);
    m_borderTargets = values.bottomRows(k);
    Eigen::MatrixXd x2;
    if (k > 0) {
        x2 = m_borderTargets;
        x2.noalias() -= m_border.transpose() * m_baseSolution;
        x2 = m_schurLu.solve(x2);
    }
    assemble(m_baseSolution, x2, coefficients);
    return coefficients.allFinite() ? std::string() : std::string("not definite");
}

void System::borderValues(const Eigen::MatrixXd& borderValues, Eigen::MatrixXd& coefficients)
{
    const int before = static_cast<int>(m_borderTargets.rows());
    m_borderTargets.conservativeResize(before + borderValues.rows(), m_baseSolution.cols());
    m_borderTargets.bottomRows(borderValues.rows()) = borderValues;
    Eigen::MatrixXd x2 = m_borderTargets;
    x2.noalias() -= m_border.transpose() * m_baseSolution;
    x2 = m_schurLu.solve(x2);
    assemble(m_baseSolution, x2, coefficients);
}

Eigen::MatrixXd System::solve(const Eigen::MatrixXd& rhs) const
{
    const int n = m_base->n, q = m_base->q, k = borderCount();
    Eigen::MatrixXd r1(n + q, rhs.cols());
    r1.topRows(n) = rhs.topRows(n);
    r1.bottomRows(q) = rhs.bottomRows(q);
    const Eigen::MatrixXd y = solveBase(r1);
    Eigen::MatrixXd x2;
    if (k > 0) {
        x2 = rhs.middleRows(n, k);
        x2.noalias() -= m_border.transpose() * y;
        x2 = m_schurLu.solve(x2);
    }
    Eigen::MatrixXd out;
    assemble(y, x2, out);
    return out;
}

}  // namespace kinema::rbf
