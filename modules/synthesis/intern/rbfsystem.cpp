#include "rbfsystem.h"

#include "rbfkernels.h"

#include <runtime/parallel.h>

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
    base->geometry = m_geometry;
    m_base = std::move(base);
    m_baseSolution.reset();
    m_baseValues.reset();
    m_unknowns.clear();
    m_unknownOf.assign(static_cast<size_t>(n), -1);
    m_border.resize(n + q, 0);
    m_borderSolved.resize(n + q, 0);
    m_schur.resize(0, 0);
    m_schurLu = Eigen::PartialPivLU<Eigen::MatrixXd>();
    m_borderValues.resize(0, 0);
    m_borderRhs.resize(0, 0);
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

void System::pointColumn(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> column) const
{
    const Geometry& base = *m_base->geometry;
    base.distances(u, column.head(m_base->n));
    base.polynomial(u, column.tail(m_base->q));
}

void System::setColumn(int a, const Eigen::Ref<const Eigen::VectorXd>& solved)
{
    const Unknown& unknown = m_unknowns[static_cast<size_t>(a)];
    if (unknown.release) {
        m_border.col(a).setZero();
        m_border(unknown.point, a) = 1.0;
    } else {
        pointColumn(m_geometry->points.col(unknown.point), m_border.col(a));
    }
    m_borderSolved.col(a) = solved;
}

void System::setRhs(int a, const Eigen::MatrixXd& values)
{
    const Unknown& unknown = m_unknowns[static_cast<size_t>(a)];
    const Eigen::MatrixXd& x0 = *m_baseSolution;
    if (m_borderValues.cols() != values.cols()) {
        m_borderValues.resize(borderCount(), values.cols());
        m_borderRhs.resize(borderCount(), values.cols());
    }
    if (unknown.release)
        m_borderValues.row(a).setZero();
    else
        m_borderValues.row(a) = values.row(unknown.point);
    // Row by row, so a row's bits depend on its own unknown only.
    m_borderRhs.row(a).noalias() = m_borderValues.row(a) - m_border.col(a).transpose() * x0;
}

bool System::atBase(int point, const Geometry& geometry, const Eigen::MatrixXd& values) const
{
    return point < m_base->n && m_baseValues && m_baseValues->cols() == values.cols() &&
           geometry.points.col(point) == m_base->geometry->points.col(point) &&
           values.row(point) == m_baseValues->row(point);
}

void System::removeUnknowns(const std::vector<char>& drop)
{
    std::vector<int> kept;
    for (int a = 0; a < borderCount(); ++a)
        if (!drop[static_cast<size_t>(a)])
            kept.push_back(a);
    if (static_cast<int>(kept.size()) == borderCount())
        return;
    std::vector<Unknown> unknowns;
    for (int a : kept)
        unknowns.push_back(m_unknowns[static_cast<size_t>(a)]);
    m_unknowns = std::move(unknowns);
    m_border = Eigen::MatrixXd(m_border(Eigen::all, kept));
    m_borderSolved = Eigen::MatrixXd(m_borderSolved(Eigen::all, kept));
    m_schur = Eigen::MatrixXd(m_schur(kept, kept));
    m_borderValues = Eigen::MatrixXd(m_borderValues(kept, Eigen::all));
    m_borderRhs = Eigen::MatrixXd(m_borderRhs(kept, Eigen::all));
    std::fill(m_unknownOf.begin(), m_unknownOf.end(), -1);
    for (int a = 0; a < borderCount(); ++a)
        if (!m_unknowns[static_cast<size_t>(a)].release)
            m_unknownOf[static_cast<size_t>(m_unknowns[static_cast<size_t>(a)].point)] = a;
}

std::string System::finish(int first, const std::vector<int>& changed, Eigen::MatrixXd& coefficients)
{
    const int b = borderCount();
    if (m_schur.rows() != b)
        m_schur.conservativeResize(b, b);
    // S_ac = D_ac - (W_a . G_c + W_c . G_a) / 2, D the distances between
    // points now (zero beside a release): symmetric, and each entry a
    // function of its two unknowns alone.
    const Geometry& g = *m_geometry;
    auto entry = [&](int a, int c) {
        const Unknown& ua = m_unknowns[static_cast<size_t>(a)];
        const Unknown& uc = m_unknowns[static_cast<size_t>(c)];
        double d = 0.0;
        if (!ua.release && !uc.release)
            d = (g.points.col(ua.point) - g.points.col(uc.point)).norm();
        return d - 0.5 * (m_border.col(a).dot(m_borderSolved.col(c)) + m_border.col(c).dot(m_borderSolved.col(a)));
    };
    std::vector<int> rows = changed;
    for (int a = first; a < b; ++a)
        rows.push_back(a);
    for (int a : rows)
        for (int c = 0; c < b; ++c)
            m_schur(a, c) = m_schur(c, a) = entry(a, c);
    if (b > 0) {
        m_schurLu.compute(m_schur);
        if (!(m_schurLu.rcond() > 1e3 * std::numeric_limits<double>::epsilon()))
            return "not definite";
    }
    Eigen::MatrixXd z;
    if (b > 0)
        z = m_schurLu.solve(m_borderRhs);
    assemble(*m_baseSolution, z, coefficients);
    return coefficients.allFinite() ? std::string() : std::string("not definite");
}

std::string System::solveValues(const Eigen::MatrixXd& values, Eigen::MatrixXd& coefficients,
                                const std::function<bool(double)>& progress, double progressStart)
{
    const int n = m_base->n, q = m_base->q;
    Eigen::MatrixXd rhs(n + q, values.cols());
    rhs.topRows(n) = values.topRows(n);
    rhs.bottomRows(q).setZero();
    m_baseValues = std::make_shared<const Eigen::MatrixXd>(values.topRows(n));
    m_baseSolution = std::make_shared<const Eigen::MatrixXd>(solveBase(rhs, progress, progressStart, 1.0 - progressStart));
    // A base point that only took another value is a base point again.
    std::vector<char> drop(static_cast<size_t>(borderCount()), 0);
    for (int a = 0; a < borderCount(); ++a)
        drop[static_cast<size_t>(a)] = atBase(m_unknowns[static_cast<size_t>(a)].point, *m_geometry, values);
    removeUnknowns(drop);
    for (int a = 0; a < borderCount(); ++a)
        setRhs(a, values);
    return finish(borderCount(), {}, coefficients);
}

std::string System::extend(std::shared_ptr<const Geometry> geometry, const Eigen::MatrixXd& addedValues,
                           Eigen::MatrixXd& coefficients)
{
    const int before = m_geometry->count();
    m_geometry = std::move(geometry);
    const int added = m_geometry->count() - before;
    const int first = borderCount();
    Eigen::MatrixXd columns(m_base->n + m_base->q, added);
    for (int k = 0; k < added; ++k)
        pointColumn(m_geometry->points.col(before + k), columns.col(k));
    const Eigen::MatrixXd solved = solveBase(columns);
    Eigen::MatrixXd values = Eigen::MatrixXd::Zero(m_geometry->count(), addedValues.cols());
    values.bottomRows(added) = addedValues;
    m_border.conservativeResize(Eigen::NoChange, first + added);
    m_borderSolved.conservativeResize(Eigen::NoChange, first + added);
    m_borderValues.conservativeResize(first + added, addedValues.cols());
    m_borderRhs.conservativeResize(first + added, addedValues.cols());
    m_unknownOf.resize(static_cast<size_t>(m_geometry->count()), -1);
    for (int k = 0; k < added; ++k) {
        m_unknowns.push_back(Unknown{before + k, false});
        m_unknownOf[static_cast<size_t>(before + k)] = first + k;
        setColumn(first + k, solved.col(k));
        setRhs(first + k, values);
    }
    return finish(first, {}, coefficients);
}

int System::borderCountFor(const Geometry& geometry, const Eigen::MatrixXd& values) const
{
    int count = borderCount();
    for (int p = 0; p < m_base->n; ++p) {
        const bool base = atBase(p, geometry, values);
        if (m_unknownOf[static_cast<size_t>(p)] >= 0 && base)
            count -= 2;
        else if (m_unknownOf[static_cast<size_t>(p)] < 0 && !base)
            count += 2;
    }
    return count;
}

std::string System::update(std::shared_ptr<const Geometry> geometry, const Eigen::MatrixXd& values,
                           Eigen::MatrixXd& coefficients)
{
    const std::shared_ptr<const Geometry> before = m_geometry;
    m_geometry = std::move(geometry);
    const Geometry& g = *m_geometry;
    const int n = m_base->n;
    // Base points back where and as they were factored drop their border first.
    std::vector<char> drop(static_cast<size_t>(borderCount()), 0);
    for (int a = 0; a < borderCount(); ++a)
        drop[static_cast<size_t>(a)] = atBase(m_unknowns[static_cast<size_t>(a)].point, g, values);
    removeUnknowns(drop);

    const int first = borderCount();
    std::vector<int> changed;
    auto solvedColumn = [&](int a) {
        Eigen::VectorXd column(n + m_base->q);
        const Unknown& unknown = m_unknowns[static_cast<size_t>(a)];
        if (unknown.release) {
            column.setZero();
            column(unknown.point) = 1.0;
        } else {
            pointColumn(g.points.col(unknown.point), column);
        }
        // One column per solve: its bits do not depend on what else changed.
        setColumn(a, solveBase(column));
    };
    for (int p = 0; p < g.count(); ++p) {
        const int a = m_unknownOf[static_cast<size_t>(p)];
        const bool moved = g.points.col(p) != before->points.col(p);
        if (a >= 0) {
            if (moved) {
                solvedColumn(a);
                changed.push_back(a);
            }
            if (moved || values.row(p) != m_borderValues.row(a))
                setRhs(a, values);
        } else if (!atBase(p, g, values)) {
            const int b = borderCount();
            m_unknowns.push_back(Unknown{p, false});
            m_unknowns.push_back(Unknown{p, true});
            m_unknownOf[static_cast<size_t>(p)] = b;
            m_border.conservativeResize(Eigen::NoChange, b + 2);
            m_borderSolved.conservativeResize(Eigen::NoChange, b + 2);
            m_borderValues.conservativeResize(b + 2, values.cols());
            m_borderRhs.conservativeResize(b + 2, values.cols());
            for (int k : {b, b + 1}) {
                solvedColumn(k);
                setRhs(k, values);
            }
        }
    }
    return finish(first, changed, coefficients);
}

void System::assemble(const Eigen::MatrixXd& baseSolution, const Eigen::MatrixXd& borderSolution,
                      Eigen::MatrixXd& coefficients) const
{
    const int n = m_base->n, q = m_base->q, b = borderCount();
    const int m = static_cast<int>(baseSolution.cols());
    coefficients.resize(m_geometry->count() + q, m);
    coefficients.topRows(n) = baseSolution.topRows(n);
    coefficients.bottomRows(q) = baseSolution.bottomRows(q);
    if (b > 0) {
        coefficients.topRows(n).noalias() -= m_borderSolved.topRows(n) * borderSolution;
        coefficients.bottomRows(q).noalias() -= m_borderSolved.bottomRows(q) * borderSolution;
    }
    // A point's weight is its own unknown; a released base weight is zero
    // up to rounding and its point's place is taken by the new one.
    for (int a = 0; a < b; ++a)
        if (!m_unknowns[static_cast<size_t>(a)].release)
            coefficients.row(m_unknowns[static_cast<size_t>(a)].point) = borderSolution.row(a);
}

Eigen::MatrixXd System::solve(const Eigen::MatrixXd& rhs) const
{
    const int n = m_base->n, q = m_base->q, b = borderCount();
    Eigen::MatrixXd r1(n + q, rhs.cols());
    r1.topRows(n) = rhs.topRows(n);
    r1.bottomRows(q) = rhs.bottomRows(q);
    const Eigen::MatrixXd y = solveBase(r1);
    Eigen::MatrixXd x2(b, rhs.cols());
    for (int a = 0; a < b; ++a) {
        const Unknown& unknown = m_unknowns[static_cast<size_t>(a)];
        if (unknown.release)
            x2.row(a) = -y.row(unknown.point);
        else
            x2.row(a).noalias() = rhs.row(unknown.point) - m_border.col(a).transpose() * y;
    }
    if (b > 0)
        x2 = m_schurLu.solve(x2);
    Eigen::MatrixXd out;
    assemble(y, x2, out);
    return out;
}

System::Residual System::residual(const Eigen::VectorXd& x, const Eigen::VectorXd& f) const
{
    const Geometry& g = *m_geometry;
    const int points = g.count(), q = g.terms();
    const auto w = x.head(points), a = x.tail(q);
    // Pieces keep their own maxima; the maximum of them does not depend on
    // how the pieces were shared out.
    const long grain = runtime::grainFor(points, 4.0 * points);
    std::vector<double> worst(static_cast<size_t>(runtime::pieceCount(points, grain)), 0.0);
    runtime::parallelFor(points, grain, [&](long lo, long hi) {
        Eigen::VectorXd row(points), terms(q);
        double r = 0.0;
        for (long i = lo; i < hi; ++i) {
            const auto u = g.points.col(i);
            g.distances(u, row);
            g.polynomial(u, terms);
            r = std::max(r, std::abs(row.dot(w) + terms.dot(a) - f(i)));
        }
        worst[static_cast<size_t>(lo / grain)] = r;
    });
    Eigen::VectorXd side = Eigen::VectorXd::Zero(q), sideScale = Eigen::VectorXd::Zero(q), terms(q);
    for (int i = 0; i < points; ++i) {
        g.polynomial(g.points.col(i), terms);
        side += w(i) * terms;
        sideScale += std::abs(w(i)) * terms.cwiseAbs();
    }
    Residual result;
    result.targets = *std::max_element(worst.begin(), worst.end());
    for (int k = 0; k < q; ++k)
        if (sideScale(k) > 0.0)
            result.sideConditions = std::max(result.sideConditions, std::abs(side(k)) / sideScale(k));
    return result;
}

}  // namespace kinema::rbf
