#include "rbfinterpolator.h"

#include "intern/rbfgeometry.h"
#include "intern/rbfkernels.h"
#include "intern/rbfsystem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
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

// A factorisation and the coefficients it gives.
struct Solution {
    rbf::System system;
    Eigen::MatrixXd coefficients;  // (N + q) x m, ordered as Geometry::basisRow
};

// An update is kept when its interpolation error at the targets stays
// within kUpdateTargetError of each value column's magnitude (measured on a
// mix of them; a fresh solve leaves about 1e-12 on the tests' and benches'
// layouts, and evaluation anywhere follows the targets' error) and its side
// conditions within kUpdateSideError. Past that the change is
// ill-conditioned for the kept factorisation (a target dragged next to
// another one, say) and a fresh solve gives the result.
constexpr double kUpdateTargetError = 1e-10;
constexpr double kUpdateSideError = 1e-12;

}  // namespace

struct RbfInterpolator::State {
    Eigen::MatrixXd positions;  // dims x n, as given
    Eigen::MatrixXd values;     // n x m, as given
    std::vector<int> distinct;  // per target, its distinct point
    std::vector<int> first;     // per distinct point, the first target there
    std::vector<int> multiplicity;
    Solution kept;  // the factorisation every update starts from
    // After a change the kept factorisation could not follow accurately: a
    // fresh solve of the targets as they are, over the same distinct points.
    // Evaluation uses it; the next change tries the kept one again.
    std::optional<Solution> fresh;

    const Solution& active() const { return fresh ? *fresh : kept; }
    // Before a change that a fresh solve's factorisation should carry on from.
    void adoptFresh()
    {
        if (fresh) {
            kept = std::move(*fresh);
            fresh.reset();
        }
    }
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
    // updateTargets() by bordering the kept factorisation. Anything but
    // Done leaves the state as it was, for a fresh solve to take over.
    enum class Update { Done, IllConditioned, NewStructure };
    Update update(const std::vector<int>& targets, const Eigen::MatrixXd& positions, const Eigen::MatrixXd& values);
    std::string breakdownMessage() const
    {
        const auto [a, b] = closestPair(active().system.geometry()->points);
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
    state.fresh.reset();
    const std::string error = state.kept.system.factor(geometry, progress, share);
    if (error == "not definite")
        return state.breakdownMessage();
    if (!error.empty())
        return error;
    if (!state.kept.system.solveValues(state.distinctValues(), state.kept.coefficients, progress, share).empty())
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
    state->adoptFresh();
    state->positions.conservativeResize(Eigen::NoChange, n + k);
    state->positions.rightCols(k) = positions;
    state->values.conservativeResize(n + k, Eigen::NoChange);
    state->values.bottomRows(k) = values;

    // Which new targets are new points: compared with every distinct point
    // so far, the earlier new ones included.
    const Geometry& g = *state->kept.system.geometry();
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
    const int base = state->kept.system.baseCount();
    const bool refactor = offSpan || 10 * (state->kept.system.borderCount() + added) > base;
    std::string error;
    if (!refactor) {
        auto geometry = std::make_shared<Geometry>(g);
        geometry->setPoints(std::move(points));
        Eigen::MatrixXd newValues(added, valueSize());
        for (int a = 0; a < added; ++a)
            newValues.row(a) = state->values.row(state->first[state->first.size() - added + a]);
        error = state->kept.system.extend(geometry, newValues, state->kept.coefficients);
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
    state->adoptFresh();
    state->values = values;
    if (!state->kept.system.solveValues(state->distinctValues(), state->kept.coefficients).empty())
        return state->breakdownMessage();
    m_state = std::move(state);
    return {};
}

RbfInterpolator::State::Update RbfInterpolator::State::update(const std::vector<int>& targets,
                                                              const Eigen::MatrixXd& newPositions,
                                                              const Eigen::MatrixXd& newValues)
{
    const rbf::System& system = kept.system;
    const Geometry& g = *system.geometry();
    Eigen::MatrixXd allPositions = positions, allValues = values;
    for (size_t k = 0; k < targets.size(); ++k) {
        if (multiplicity[distinct[targets[k]]] > 1)
            return Update::NewStructure;  // it leaves the targets it was merged with
        allPositions.col(targets[k]) = newPositions.col(static_cast<Eigen::Index>(k));
        allValues.row(targets[k]) = newValues.row(static_cast<Eigen::Index>(k));
    }
    // Every point from the targets as they will be, normalised as the kept
    // factorisation is (the same operations give the same bits for the
    // points that stay), so changes a fresh solve took over are caught up.
    auto geometry = std::make_shared<Geometry>(g);
    geometry->setPoints((allPositions(Eigen::all, first).colwise() - g.mean) / g.scale);
    for (int target : targets) {
        const auto u = geometry->points.col(distinct[target]);
        if (g.offSpan(u) > rbf::kTolerance)
            return Update::NewStructure;  // the polynomial gains a direction
        Eigen::VectorXd d = (geometry->points.colwise() - u).colwise().norm().transpose();
        d(distinct[target]) = std::numeric_limits<double>::infinity();
        if (d.minCoeff() <= rbf::kTolerance)
            return Update::NewStructure;  // merged, or refused by the solve
    }
    const Eigen::MatrixXd pointValues = allValues(first, Eigen::all);
    if (10 * system.borderCountFor(*geometry, pointValues) > system.baseCount())
        return Update::NewStructure;  // a factorisation of its own is cheaper from here

    Solution next{system, {}};
    if (!next.system.update(geometry, pointValues, next.coefficients).empty())
        return Update::IllConditioned;
    // The error at the targets, and in the side conditions, on one fixed
    // mix of the value columns: each column scaled to its magnitude and
    // signs spread, so that the mix's error is about the columns' relative
    // errors times the mix's norm, and no column hides behind a larger one.
    Eigen::VectorXd mix(pointValues.cols());
    for (Eigen::Index j = 0; j < mix.size(); ++j)
        mix(j) = (j % 2 ? -1.0 : 1.0) * (1.0 + 0.5 * std::sin(static_cast<double>(j))) /
                 std::max(1.0, pointValues.col(j).cwiseAbs().maxCoeff());
    const rbf::System::Residual residual = next.system.residual(next.coefficients * mix, pointValues * mix);
    if (!(residual.targets <= kUpdateTargetError * mix.norm() && residual.sideConditions <= kUpdateSideError))
        return Update::IllConditioned;
    positions = std::move(allPositions);
    values = std::move(allValues);
    kept = std::move(next);
    fresh.reset();
    return Update::Done;
}

std::string RbfInterpolator::updateTargets(const std::vector<int>& targets, const Eigen::MatrixXd& positions,
                                           const Eigen::MatrixXd& values)
{
    if (!m_state)
        return "the interpolator is not solved";
    const int n = targetCount();
    if (static_cast<Eigen::Index>(targets.size()) != positions.cols())
        return std::to_string(targets.size()) + " targets but " + std::to_string(positions.cols()) + " positions";
    std::vector<char> listed(static_cast<size_t>(n), 0);
    for (int t : targets) {
        if (t < 0 || t >= n)
            return "there is no target " + std::to_string(t) + " (the interpolator has " + std::to_string(n) + ")";
        if (listed[static_cast<size_t>(t)]++)
            return "target " + std::to_string(t) + " is listed twice";
    }
    if (positions.cols() != values.rows())
        return checkInput(positions, values, dimensions(), valueSize(), 0);
    for (size_t k = 0; k < targets.size(); ++k) {
        const auto column = static_cast<Eigen::Index>(k);
        if (std::string error =
                checkInput(positions.col(column), values.row(column), dimensions(), valueSize(), targets[k]);
            !error.empty())
            return error;
    }
    if (targets.empty())
        return {};
    State& s = *m_state;
    const State::Update outcome = s.update(targets, positions, values);
    if (outcome == State::Update::Done)
        return {};
    auto state = std::make_unique<State>();
    state->positions = s.positions;
    state->values = s.values;
    for (size_t k = 0; k < targets.size(); ++k) {
        state->positions.col(targets[k]) = positions.col(static_cast<Eigen::Index>(k));
        state->values.row(targets[k]) = values.row(static_cast<Eigen::Index>(k));
    }
    if (std::string error = state->solve({}); !error.empty())
        return error;
    if (outcome == State::Update::IllConditioned && state->distinct == s.distinct) {
        // The kept factorisation stays, to take the next change (moving the
        // target back, most often) from where it was.
        s.positions = std::move(state->positions);
        s.values = std::move(state->values);
        s.fresh = std::move(state->kept);
        return {};
    }
    m_state = std::move(state);
    return {};
}

std::string RbfInterpolator::moveTarget(int target, const Eigen::Ref<const Eigen::VectorXd>& position)
{
    if (!m_state)
        return "the interpolator is not solved";
    if (target < 0 || target >= targetCount())
        return "there is no target " + std::to_string(target) + " (the interpolator has " +
               std::to_string(targetCount()) + ")";
    return updateTargets({target}, Eigen::MatrixXd(position), m_state->values.row(target));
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
    const Solution& solution = m_state->active();
    const Geometry& g = *solution.system.geometry();
    Eigen::VectorXd row(g.count() + g.terms());
    g.basisRow(c, row);
    const Eigen::MatrixXd& k = solution.coefficients;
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
    const rbf::System& system = s.active().system;
    const Geometry& g = *system.geometry();
    const int k = static_cast<int>(cardinal.m_targets.size());
    // A target merged with others at one point owns 1/multiplicity of it:
    // changing all of them together moves the point by the full change.
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(g.count() + g.terms(), k);
    for (int j = 0; j < k; ++j) {
        const int t = cardinal.m_targets[j];
        if (t >= 0 && t < targetCount())
            rhs(s.distinct[t], j) = 1.0 / s.multiplicity[s.distinct[t]];
    }
    cardinal.m_columns = system.solve(rhs);
    cardinal.m_owner = system.geometry();
    return cardinal;
}

RbfInterpolator::SinglePrecision RbfInterpolator::singlePrecision() const
{
    SinglePrecision copy;
    if (!m_state)
        return copy;
    copy.m_coefficients = m_state->active().coefficients.transpose().cast<float>();
    copy.m_geometry = m_state->active().system.geometry();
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
