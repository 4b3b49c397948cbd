#pragma once

#include <synthesis/synthesisexport.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>

namespace kinema {

// Particle swarm optimisation as in Spatial pose trees, §3.1: one particle
// starts at each column of `starts`, with zero velocity; each iteration
//     v_i += w1 r1 (s'_i - s_i) + w2 r2 (s_g - s_i),   s_i += v_i,
// r1, r2 uniform in [0, 1] from a seeded generator of our own; s'_i is each
// particle's best, s_g the swarm's. The result is never worse than the best
// start, since the starts are evaluated first.
//
// The swarm moves synchronously: every particle steps with the s_g of the
// previous iteration, then the moved ones are evaluated together (a
// particle sitting still at its own best, as the best one does until s_g
// moves, is not evaluated again). So the batch form below can evaluate a
// whole iteration at once (one matrix product, several cores), and both
// forms give the same result for the same errors. r1 and r2 are drawn per
// particle and iteration, as the paper writes them. A non-finite error counts
// as +infinity; no starts give an empty `best` and an infinite error.
struct ParticleSwarmOptions {
    double w1 = 0.15, w2 = 0.15;
    int iterations = 100;
    uint64_t seed = 1;
};
struct ParticleSwarmResult {
    Eigen::VectorXd best;
    double error = 0.0;
    int evaluations = 0;
};
KINEMA_SYNTHESIS_EXPORT ParticleSwarmResult particleSwarm(const Eigen::MatrixXd& starts,
                                                          const std::function<double(const Eigen::VectorXd&)>& error,
                                                          const ParticleSwarmOptions& options = {});

// Batch form: `errors(points, out)` fills out[i] with the error at column i of
// `points` (dims x m, m varying per call). It may split the columns over
// threads; each column's error must depend only on that column.
using ParticleSwarmBatchError = std::function<void(const Eigen::MatrixXd& points, Eigen::Ref<Eigen::VectorXd> out)>;
KINEMA_SYNTHESIS_EXPORT ParticleSwarmResult particleSwarmBatch(const Eigen::MatrixXd& starts,
                                                               const ParticleSwarmBatchError& errors,
                                                               const ParticleSwarmOptions& options = {});

}  // namespace kinema
