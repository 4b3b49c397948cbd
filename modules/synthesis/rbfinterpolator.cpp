#include "rbfinterpolator.h"

#include "intern/rbfgeometry.h"
#include "intern/rbfkernels.h"
#include "intern/rbfsystem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace kinema {

namespace {

using rbf::formatPosition;
using rbf::Geometry;

// Coincident targets merge when their values agree to this, relative to the
// values' magnitude; the merged point then reproduces both to that accuracy.
constexpr double kEqualValues = 1e-9;

bool sameValues(const Eigen::MatrixXd& values, int a, int b)
{
    const double scale = std::max({1.0, values.row(a).cwiseAbs().maxCoeff(), values.row(b).cwiseAbs().maxCoeff()});
    return values.cols() == 0 || (values.row(a) - values.row(b)).cwiseAbs().maxCoeff() <= kEqualValues * scale;
}

std::string coincidentMessage(int a, int b, const Eigen::MatrixXd& positions, int column)
{
    std::ostringstream s;
    s << "targets " << std::min(a, b) << " and " << std::max(a, b) << " coincide at "
      << formatPosition(positions.col(column)) << " but have different values";
    return s.str();
}

// Sizes and finiteness; `first` numbers the targets in messages.
std::string checkInput(const Eigen::MatrixXd& positions, const Eigen::MatrixXd& values, int dims, int valueSize,
                       int first)
{
    if (positions.rows() != 2 && positions.rows() != 3)
        return "positions must have 2 or 3 rows (the control space's dimensions), not " +
               std::to_string(positions.rows());
    if (dims > 0 && positions.rows() != dims)
        return "positions have " + std::to_string(positions.rows()) + " dimensions, the space has " +
               std::to_string(dims);
    if (positions.cols() != values.rows())
        return std::to_string(positions.cols()) + " positions but " + std::to_string(values.rows()) + " value rows";
    if (valueSize >= 0 && values.cols() != valueSize)
        return "values have " + std::to_string(values.cols()) + " columns, the space has " + std::to_string(valueSize);
    for (int i = 0; i < positions.cols(); ++i) {
        if (!positions.col(i).allFinite())
            return "target " + std::to_string(first + i) + " has a non-finite position";
        if (!values.row(i).allFinite())
            return "target " + std::to_string(first + i) + " has a non-finite value";
    }
    return {};
}

// The closest pair of distinct points, to name when the factorisation breaks
// down (only then: O(N^2)).
std::pair<int, int> closestPair(const Eigen::MatrixXd& points)
{
    std::pair<int, int> best{0, std::min<int>(1, points.cols() - 1)};
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int j = 1; j < points.cols(); ++j) {
        Eigen::Index i = 0;
        const double d = (points.leftCols(j).colwise() - points.col(j)).colwise().norm().minCoeff(&i);
        if (d < bestDistance) {
            bestDistance = d;
            best = {static_cast<int>(i), j};
        }
    }
    return best;
}

}  // namespace

struct RbfInterpolator::State {
    Eigen::MatrixXd positions;  // dims x n, as given
    Eigen::MatrixXd values;     // n x m, as given
    std::vector<int> distinct;  // per target, its distinct point
    std::vector<int> first;     // per distinct point, the first target there
    std::vector<int> multiplicity;
    rbf::System system;
    Eigen::MatrixXd coefficients;  // (N + q) x m, ordered as Geometry::basisRow

    Eigen::MatrixXd distinctValues() const
    {
        Eigen::MatrixXd v(first.size(), values.cols());
        for (size_t k = 0; k < first.size(); ++k)
            v.row(static_cast<int>(k)) = values.row(first[k]);
        return v;
    }
    // A full solve of positions and values; on failure the state is garbage
    // and the message says why.
    std::string solve(const std::function<bool(double)>& progress);
    std::string breakdownMessage() const
    {
        const auto [a, b] = closestPair(system.geometry()->points);
        std::ostringstream s;
        s << "targets " << first[a] << " and " << first[b] << " are too close together ("
          << formatPosition(positions.col(first[a])) << " and " << formatPosition(positions.col(first[b]))
          << ") for a stable solve";
        return s.str();
    }
};

RbfInterpolator::RbfInterpolator() = default;
RbfInterpolator::~RbfInterpolator() = default;
RbfInterpolator::RbfInterpolator(const RbfInterpolator& other)
    : m_state(other.m_state ? std::make_unique<State>(*other.m_state) : nullptr)
{
}
RbfInterpolator& RbfInterpolator::operator=(const RbfInterpolator& other)
{
    if (this != &other)
        m_state = other.m_state ? std::make_unique<State>(*other.m_state) : nullptr;
    return *this;
}
RbfInterpolator::RbfInterpolator(RbfInterpolator&&) noexcept = default;
RbfInterpolator& RbfInterpolator::operator=(RbfInterpolator&&) noexcept = default;

std::string RbfInterpolator::State::solve(const std::function<bool(double)>& progress)
{
    State& state = *this;
    const int n = static_cast<int>(state.positions.cols());
    auto geometry = std::make_shared<Geometry>(rbf::buildGeometry(state.positions));
    const Eigen::MatrixXd normalised = (state.positions.colwise() - geometry->mean) / geometry->scale;
    const std::vector<int> group = rbf::coincidentGroups(normalised);
    state.distinct.assign(n, -1);
    state.first.clear();
    state.multiplicity.clear();
    for (int i = 0; i < n; ++i) {
        if (group[i] == i) {
            state.distinct[i] = static_cast<int>(state.first.size());
            state.first.push_back(i);
            state.multiplicity.push_back(1);
            continue;
        }
        if (!sameValues(state.values, group[i], i))
            return coincidentMessage(group[i], i, state.positions, i);
        state.distinct[i] = state.distinct[group[i]];
        ++state.multiplicity[state.distinct[i]];
    }
    Eigen::MatrixXd distinct(geometry->dims, static_cast<int>(state.first.size()));
    for (size_t k = 0; k < state.first.size(); ++k)
        distinct.col(static_cast<int>(k)) = normalised.col(state.first[k]);
    geometry->setPoints(std::move(distinct));

    // Share of the work in the factorisation (N^3/3) against the value
    // solves (2 N^2 m), for an even progress bar.
    const double nn = static_cast<double>(state.first.size());
    const double share = (nn / 3.0) / (nn / 3.0 + 2.0 * static_cast<double>(state.values.cols()) + 1.0);
    const std::string error = state.system.factor(geometry, progress, share);
    if (error == "not definite")
        return state.breakdownMessage();
    if (!error.empty())
        return error;
    if (!state.system.solveValues(state.distinctValues(), state.coefficients, progress, share).empty())
        return state.breakdownMessage();
    if (progress && !progress(1.0))
        return "cancelled";
    return {};
}

std::string RbfInterpolator::solve(const Eigen::MatrixXd& positions, const Eigen::MatrixXd& values,
                                   const std::function<bool(double)>& progress)
{
    m_state.reset();
    if (positions.cols() == 0)
        return "no targets";
    if (std::string error = checkInput(positions, values, 0, -1, 0); !error.empty())
        return error;
    auto state = std::make_unique<State>();
    state->positions = positions;
    state->values = values;
    if (std::string error = state->solve(progress); !error.empty())
        return error;
    m_state = std::move(state);
    return {};
}

std::string RbfInterpolator::addTargets(const Eigen::MatrixXd& positions, const Eigen::MatrixXd& values)
{
    if (!m_state)
        return solve(positions, values);
    const State& old = *m_state;
    const int n = targetCount();
    if (std::string error = checkInput(positions, values, dimensions(), valueSize(), n); !error.empty())
        return error;
    const int k = static_cast<int>(positions.cols());
    if (k == 0)
        return {};

    auto state = std::make_unique<State>(old);
    state->positions.conservativeResize(Eigen::NoChange, n + k);
    state->positions.rightCols(k) = positions;
    state->values.conservativeResize(n + k, Eigen::NoChange);
    state->values.bottomRows(k) = values;

    // Which new targets are new points: compared with every distinct point
    // so far, the earlier new ones included.
    const Geometry& g = *old.system.geometry();
    const Eigen::MatrixXd u = (positions.colwise() - g.mean) / g.scale;
    Eigen::MatrixXd points = g.points;
    bool offSpan = false;
    for (int i = 0; i < k; ++i) {
        const int target = n + i;
        Eigen::Index nearest = -1;
        const double d = points.cols() ? (points.colwise() - u.col(i)).colwise().norm().minCoeff(&nearest)
                                       : std::numeric_limits<double>::infinity();
        if (d <= rbf::kTolerance) {
            const int other = state->first[nearest];
            if (!sameValues(state->values, other, target))
                return coincidentMessage(other, target, state->positions, target);
            state->distinct.push_back(static_cast<int>(nearest));
            ++state->multiplicity[nearest];
            continue;
        }
        offSpan = offSpan || g.offSpan(u.col(i)) > rbf::kTolerance;
        state->distinct.push_back(static_cast<int>(points.cols()));
        state->first.push_back(target);
        state->multiplicity.push_back(1);
        points.conservativeResize(Eigen::NoChange, points.cols() + 1);
        points.rightCols(1) = u.col(i);
    }
    const int added = static_cast<int>(points.cols() - g.points.cols());
    if (added == 0) {
        m_state = std::move(state);
        return {};
    }

    // Bordering keeps the base normalisation and polynomial, so a target
    // that leaves the span (a third point off a line) needs a new basis; and
    // past 10% of the base the border's LU and its O(N k m) share of every
    // value update stop being cheap next to a fresh factorisation.
    const int base = old.system.baseCount();
    const bool refactor = offSpan || 10 * (old.system.borderCount() + added) > base;
    std::string error;
    if (!refactor) {
        auto geometry = std::make_shared<Geometry>(g);
        geometry->setPoints(std::move(points));
        error = state->system.extend(geometry, added);
        if (error.empty()) {
            Eigen::MatrixXd newValues(added, valueSize());
            for (int a = 0; a < added; ++a)
                newValues.row(a) = state->values.row(state->first[state->first.size() - added + a]);
            state->system.borderValues(newValues, state->coefficients);
            if (!state->coefficients.allFinite())
                error = "not definite";
        }
    }
    if (refactor || !error.empty())
        error = state->solve({});
    if (!error.empty())
        return error;
    m_state = std::move(state);
    return {};
}

std::string RbfInterpolator::setValues(const Eigen::MatrixXd& values)
{
    if (!m_state)
        return "the interpolator is not solved";
    if (values.rows() != targetCount())
        return std::to_string(values.rows()) + " value rows for " + std::to_string(targetCount()) + " targets";
    if (std::string error = checkInput(m_state->positions, values, 0, -1, 0); !error.empty())
        return error;
    State& s = *m_state;
    for (int i = 0; i < targetCount(); ++i)
        if (s.first[s.distinct[i]] != i && !sameValues(values, s.first[s.distinct[i]], i))
            return coincidentMessage(s.first[s.distinct[i]], i, s.positions, i);
    auto state = std::make_unique<State>(s);
    state->values = values;
    if (!state->system.solveValues(state->distinctValues(), state->coefficients).empty())
        return state->breakdownMessage();
    m_state = std::move(state);
    return {};
}

void RbfInterpolator::clear()
{
    m_state.reset();
}
bool RbfInterpolator::isSolved() const
{
    return m_state != nullptr;
}
int RbfInterpolator::dimensions() const
{
    return m_state ? static_cast<int>(m_state->positions.rows()) : 0;
}
int RbfInterpolator::targetCount() const
{
    return m_state ? static_cast<int>(m_state->positions.cols()) : 0;
}
int RbfInterpolator::valueSize() const
{
    return m_state ? static_cast<int>(m_state->values.cols()) : 0;
}

const Eigen::MatrixXd& RbfInterpolator::positions() const
{
    static const Eigen::MatrixXd empty;
    return m_state ? m_state->positions : empty;
}

const Eigen::MatrixXd& RbfInterpolator::values() const
{
    static const Eigen::MatrixXd empty;
    return m_state ? m_state->values : empty;
}

void RbfInterpolator::evaluate(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::VectorXd> out) const
{
    if (!m_state || c.size() != dimensions() || out.size() != valueSize() || !c.allFinite()) {
        out.setZero();
        return;
    }
    const Geometry& g = *m_state->system.geometry();
    Eigen::VectorXd row(g.count() + g.terms());
    g.basisRow(c, row);
    const Eigen::MatrixXd& k = m_state->coefficients;
    if (k.size() > 0)
        rbf::kernels().multiplyTransposed(k.data(), k.rows(), k.cols(), k.outerStride(), row.data(), out.data());
}

Eigen::VectorXd RbfInterpolator::evaluate(const Eigen::Ref<const Eigen::VectorXd>& c) const
{
    Eigen::VectorXd out(valueSize());
    evaluate(c, out);
    return out;
}

Eigen::VectorXd RbfInterpolator::Cardinal::weights(const Eigen::Ref<const Eigen::VectorXd>& c) const
{
    const auto geometry = std::static_pointer_cast<const Geometry>(m_owner);
    if (!geometry || c.size() != geometry->dims || !c.allFinite())
        return Eigen::VectorXd::Zero(static_cast<int>(m_targets.size()));
    Eigen::VectorXd row(geometry->count() + geometry->terms());
    geometry->basisRow(c, row);
    return m_columns.transpose() * row;
}

RbfInterpolator::Cardinal RbfInterpolator::cardinalWeights(std::vector<int> targets) const
{
    Cardinal cardinal;
    cardinal.m_targets = std::move(targets);
    if (!m_state)
        return cardinal;
    const State& s = *m_state;
    const Geometry& g = *s.system.geometry();
    const int k = static_cast<int>(cardinal.m_targets.size());
    // A target merged with others at one point owns 1/multiplicity of it:
    // changing all of them together moves the point by the full change.
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(g.count() + g.terms(), k);
    for (int j = 0; j < k; ++j) {
        const int t = cardinal.m_targets[j];
        if (t >= 0 && t < targetCount())
            rhs(s.distinct[t], j) = 1.0 / s.multiplicity[s.distinct[t]];
    }
    cardinal.m_columns = s.system.solve(rhs);
    cardinal.m_owner = s.system.geometry();
    return cardinal;
}

RbfInterpolator::SinglePrecision RbfInterpolator::singlePrecision() const
{
    SinglePrecision copy;
    if (!m_state)
        return copy;
    copy.m_coefficients = m_state->coefficients.transpose().cast<float>();
    copy.m_geometry = m_state->system.geometry();
    return copy;
}

void RbfInterpolator::SinglePrecision::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                                Eigen::MatrixXf& out) const
{
    const auto geometry = std::static_pointer_cast<const Geometry>(m_geometry);
    out.setZero(m_coefficients.rows(), points.cols());
    if (!geometry || points.rows() != geometry->dims || m_coefficients.size() == 0)
        return;
    // Basis rows in double (distances to the targets lose nothing), then one
    // single-precision product; a non-finite cursor's row stays zero.
    Eigen::MatrixXf rows = Eigen::MatrixXf::Zero(geometry->count() + geometry->terms(), points.cols());
    Eigen::VectorXd row(rows.rows());
    for (Eigen::Index c = 0; c < points.cols(); ++c) {
        if (!points.col(c).allFinite())
            continue;
        geometry->basisRow(points.col(c), row);
        rows.col(c) = row.cast<float>();
    }
    rbf::kernels().multiplySingle(m_coefficients.data(), m_coefficients.rows(), m_coefficients.cols(),
                                  m_coefficients.outerStride(), rows.data(), rows.cols(), rows.outerStride(),
                                  out.data(), out.outerStride());
}

}  // namespace kinema
