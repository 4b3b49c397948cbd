#include "particleswarm.h"

#include <analysis/random.h>

#include <cmath>
#include <limits>
#include <vector>

namespace kinema {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double sanitised(double e)
{
    return std::isnan(e) ? kInfinity : e;
}

}  // namespace

ParticleSwarmResult particleSwarmBatch(const Eigen::MatrixXd& starts, const ParticleSwarmBatchError& errors,
                                       const ParticleSwarmOptions& options)
{
    ParticleSwarmResult result;
    const Eigen::Index dims = starts.rows(), m = starts.cols();
    result.best = Eigen::VectorXd::Zero(dims);
    result.error = kInfinity;
    if (m == 0 || !errors)
        return result;
    Eigen::MatrixXd s = starts, v = Eigen::MatrixXd::Zero(dims, m), personal = starts;
    Eigen::VectorXd personalError(m);
    // Evaluates the listed particles, then updates their bests.
    Eigen::MatrixXd batch;
    Eigen::VectorXd batchErrors;
    std::vector<Eigen::Index> moved;
    auto evaluate = [&](const std::vector<Eigen::Index>& which, bool first) {
        std::vector<Eigen::Index> finite;
        for (const Eigen::Index i : which)
            if (s.col(i).allFinite())
                finite.push_back(i);
            else if (first)
                personalError[i] = kInfinity;
        if (finite.empty())
            return;
        batch.resize(dims, static_cast<Eigen::Index>(finite.size()));
        for (size_t c = 0; c < finite.size(); ++c)
            batch.col(static_cast<Eigen::Index>(c)) = s.col(finite[c]);
        batchErrors = Eigen::VectorXd::Constant(batch.cols(), kInfinity);
        errors(batch, batchErrors);
        result.evaluations += static_cast<int>(finite.size());
        for (size_t c = 0; c < finite.size(); ++c) {
            const Eigen::Index i = finite[c];
            const double e = sanitised(batchErrors[static_cast<Eigen::Index>(c)]);
            if (first || e < personalError[i]) {
                personalError[i] = e;
                personal.col(i) = s.col(i);
            }
        }
    };
    std::vector<Eigen::Index> all(m);
    for (Eigen::Index i = 0; i < m; ++i)
        all[i] = i;
    evaluate(all, true);
    auto bestIndex = [&] {
        Eigen::Index g = 0;
        for (Eigen::Index i = 1; i < m; ++i)
            if (personalError[i] < personalError[g])
                g = i;
        return g;
    };
    Eigen::Index g = bestIndex();
    Random random(options.seed);
    for (int it = 0; it < options.iterations; ++it) {
        const Eigen::VectorXd global = personal.col(g);
        moved.clear();
        for (Eigen::Index i = 0; i < m; ++i) {
            const double r1 = random.uniform(), r2 = random.uniform();
            v.col(i) += options.w1 * r1 * (personal.col(i) - s.col(i)) + options.w2 * r2 * (global - s.col(i));
            if (v.col(i).isZero(0.0))
                continue;
            s.col(i) += v.col(i);
            moved.push_back(i);
        }
        if (moved.empty())
            break;  // every particle sits on the swarm's best: nothing can change
        evaluate(moved, false);
        g = bestIndex();
    }
    result.best = personal.col(g);
    result.error = personalError[g];
    return result;
}

ParticleSwarmResult particleSwarm(const Eigen::MatrixXd& starts,
                                  const std::function<double(const Eigen::VectorXd&)>& error,
                                  const ParticleSwarmOptions& options)
{
    if (!error)
        return particleSwarmBatch(starts, {}, options);
    return particleSwarmBatch(
        starts,
        [&](const Eigen::MatrixXd& points, Eigen::Ref<Eigen::VectorXd> out) {
            Eigen::VectorXd point(points.rows());
            for (Eigen::Index c = 0; c < points.cols(); ++c) {
                point = points.col(c);
                out[c] = error(point);
            }
        },
        options);
}

}  // namespace kinema
