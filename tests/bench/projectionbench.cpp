// Projections, particle swarm and their peers (issue 4's performance list):
// LAMP of 5,000 frames with 250 control points next to a naive per-point
// LAMP (one SVD per point, the paper's recipe as written); the force scheme
// of 500 poses next to classical MDS of the same distances; the particle
// swarm on 200 targets whose every evaluation is a real pose error (the RBF
// blend of 200 CMU poses at the cursor, forward kinematics, the Kovar
// distance relative to the root), batched over the cores in single
// precision, next to the same swarm evaluating one cursor at a time in
// double; MDS and PCA of 5,000 frames.

#include "benchsupport.h"

#include <formats/bvhreader.h>
#include <motion/forwardkinematics.h>
#include <runtime/parallel.h>
#include <synthesis/particleswarm.h>
#include <synthesis/poseencoding.h>
#include <synthesis/projection.h>
#include <synthesis/rbfinterpolator.h>

#include <Eigen/SVD>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

namespace kinema::bench {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

Eigen::MatrixXd columns(const Eigen::MatrixXd& m, const std::vector<int>& which)
{
    Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(which.size()));
    for (size_t i = 0; i < which.size(); ++i)
        out.col(static_cast<Eigen::Index>(i)) = m.col(which[i]);
    return out;
}

std::vector<int> spread(int frames, int count)
{
    std::vector<int> out;
    for (int i = 0; i < count; ++i)
        out.push_back(static_cast<int>(static_cast<long>(frames) * i / count));
    return out;
}

double stress(const Eigen::MatrixXd& layout, const Eigen::MatrixXd& distances)
{
    return std::sqrt((distanceMatrix(layout) - distances).squaredNorm() / distances.squaredNorm());
}

// LAMP exactly as Joia et al. write it, one point at a time with a full SVD:
// the baseline the matrix-product formulation is measured against.
Eigen::MatrixXd naiveLamp(const Eigen::MatrixXd& data, const Eigen::MatrixXd& xs, const Eigen::MatrixXd& ys)
{
    const Eigen::Index k = xs.cols(), p = ys.rows();
    Eigen::MatrixXd out(p, data.cols());
    for (Eigen::Index c = 0; c < data.cols(); ++c) {
        const Eigen::VectorXd x = data.col(c);
        Eigen::VectorXd alpha(k);
        Eigen::Index hit = -1;
        for (Eigen::Index i = 0; i < k; ++i) {
            const double d2 = (xs.col(i) - x).squaredNorm();
            if (d2 == 0.0 && hit < 0)
                hit = i;
            alpha[i] = d2 > 0.0 ? 1.0 / d2 : 0.0;
        }
        if (hit >= 0) {
            out.col(c) = ys.col(hit);
            continue;
        }
        const Eigen::VectorXd xt = xs * alpha / alpha.sum();
        const Eigen::VectorXd yt = ys * alpha / alpha.sum();
        Eigen::MatrixXd a(k, xs.rows()), b(k, p);
        for (Eigen::Index i = 0; i < k; ++i) {
            a.row(i) = std::sqrt(alpha[i]) * (xs.col(i) - xt).transpose();
            b.row(i) = std::sqrt(alpha[i]) * (ys.col(i) - yt).transpose();
        }
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(a.transpose() * b, Eigen::ComputeThinU | Eigen::ComputeThinV);
        const Eigen::MatrixXd m = svd.matrixU() * svd.matrixV().transpose();
        out.col(c) = m.transpose() * (x - xt) + yt;
    }
    return out;
}

// The pose suggestion problem of Spatial pose trees, §3.1 on real poses: a
// 2D control space over the target poses (eq. 1, the product's RBF), each
// evaluation the blend at a cursor, forward kinematics and the Kovar
// distance to the wanted pose relative to the root.
class PoseSuggestion {
public:
    PoseSuggestion(const Motion& motion, const std::vector<int>& frames, const Eigen::MatrixXd& layout, int wanted)
        : m_skeleton(motion.skeleton()), m_points(m_skeleton.pointCount()),
          m_encoding(m_skeleton, motion.pose(frames.front()))
    {
        Eigen::MatrixXd values(static_cast<Eigen::Index>(frames.size()), m_encoding.size());
        for (size_t i = 0; i < frames.size(); ++i)
            values.row(static_cast<Eigen::Index>(i)) = m_encoding.encode(motion.pose(frames[i])).transpose();
        if (const std::string error = m_rbf.solve(layout, values); !error.empty())
            throw std::runtime_error("pose suggestion space: " + error);
        m_single = m_rbf.singlePrecision();
        m_wanted = rootRelative(motion.pose(wanted));
    }

    // The swarm's batch error: one single-precision product for the blends
    // (over the cores, in the kernel's worker pool), then decode, FK and
    // the distance per cursor.
    void evaluateBatch(const Eigen::MatrixXd& points, Eigen::Ref<Eigen::VectorXd> out) const
    {
        Eigen::MatrixXf blended;
        m_single.evaluate(points, blended);
        Pose pose = m_encoding.reference();
        for (Eigen::Index c = 0; c < points.cols(); ++c) {
            m_encoding.decode(blended.col(c).cast<double>(), pose);
            out[c] = distance(pose);
        }
    }

    // The same error in double precision, one cursor at a time.
    double evaluate(const Eigen::VectorXd& at) const
    {
        Pose pose = m_encoding.reference();
        m_encoding.decode(m_rbf.evaluate(at), pose);
        return distance(pose);
    }

private:
    double distance(const Pose& pose) const
    {
        const std::vector<Eigen::Vector3d> p = rootRelative(pose);
        double e = 0.0;
        for (int i = 0; i < m_points; ++i)
            e += (p[i] - m_wanted[i]).squaredNorm();
        return std::sqrt(e);
    }

    // Joint positions relative to the root (Kovar et al.'s distance ignores
    // where the pose stands).
    std::vector<Eigen::Vector3d> rootRelative(const Pose& pose) const
    {
        std::vector<Eigen::Vector3d> p(m_points);
        forwardKinematics(m_skeleton, pose.rotations, pose.translations, p);
        const Eigen::Vector3d root = p[0];
        for (auto& v : p)
            v -= root;
        return p;
    }

    Skeleton m_skeleton;
    int m_points;
    PoseEncoding m_encoding;
    RbfInterpolator m_rbf;
    RbfInterpolator::SinglePrecision m_single;
    std::vector<Eigen::Vector3d> m_wanted;
};

}  // namespace

void runProjectionBench()
{
    const Motion longMotion = BvhReader::readFile(longClipPath());
    const Motion clip = longMotion.slice(0, 5000);
    printHeading("projections (5,000 frames of CMU 06_13, eq. 1 features, root-aligned and scale-free)");
    auto start = Clock::now();
    const Eigen::MatrixXd features = poseFeatureMatrix(clip, PoseMetric::Positional);
    const double featureTime = since(start);
    char note[320];

    // LAMP: 250 key frames placed by the force scheme, the rest mapped.
    const std::vector<int> keys = spread(clip.frameCount(), 250);
    const Eigen::MatrixXd controls = columns(features, keys);
    const Eigen::MatrixXd placed = forceScheme(distanceMatrix(controls), 2);
    Eigen::MatrixXd mapped;
    const double lampTime = bestOf(5, [&] { mapped = lamp(features, controls, placed); });
    Eigen::MatrixXd naive;
    start = Clock::now();
    naive = naiveLamp(features, controls, placed);
    const double naiveTime = since(start);
    const double extent = (placed.rowwise().maxCoeff() - placed.rowwise().minCoeff()).norm();
    std::snprintf(note, sizeof note,
                  "%d cores; naive per-point SVD %s; max difference %.1e of the layout; features in %s",
                  runtime::concurrency(), seconds(naiveTime).c_str(), (mapped - naive).cwiseAbs().maxCoeff() / extent,
                  seconds(featureTime).c_str());
    printRow(BenchRow::atMost("LAMP, 5,000 frames, 250 control points", {lampTime, Unit::Seconds}, 0.1, note));

    // Force scheme of 500 poses.
    const Eigen::MatrixXd d500 = distanceMatrix(columns(features, spread(clip.frameCount(), 500)));
    Eigen::MatrixXd force;
    const double forceTime = bestOf(5, [&] { force = forceScheme(d500, 2); });
    Eigen::MatrixXd mds500;
    const double mds500Time = bestOf(3, [&] { mds500 = classicalMds(d500, 2); });
    std::snprintf(note, sizeof note, "50 sweeps, stress %.3f; classical MDS %s, stress %.3f", stress(force, d500),
                  seconds(mds500Time).c_str(), stress(mds500, d500));
    printRow(BenchRow::atMost("force scheme, 500 poses", {forceTime, Unit::Seconds}, 0.2, note));

    // For information: PCA and classical MDS of all 5,000 frames.
    Eigen::MatrixXd pca;
    const double pcaTime = bestOf(3, [&] { pca = pcaProject(features, 2); });
    printRow(BenchRow::shown("PCA 2D, 5,000 frames", seconds(pcaTime), "features x frames = 114 x 5,000"));
    start = Clock::now();
    const Eigen::MatrixXd d5000 = distanceMatrix(features);
    const double distanceTime = since(start);
    start = Clock::now();
    const Eigen::MatrixXd mds = classicalMds(d5000, 2);
    const double mdsTime = since(start);
    double agreement = 0.0;
    for (int k = 0; k < 2; ++k)
        agreement = std::max(agreement, std::min((mds.row(k) - pca.row(k)).norm(), (mds.row(k) + pca.row(k)).norm()) /
                                            pca.row(k).norm());
    std::snprintf(note, sizeof note, "distance matrix %s; subspace iteration; equals PCA to %.1e",
                  seconds(distanceTime).c_str(), agreement);
    printRow(BenchRow::shown("classical MDS 2D, 5,000 frames", seconds(mdsTime), note));

    // Particle swarm on 200 targets, each evaluation a real pose error.
    printHeading("particle swarm, 200 targets (CMU 06_13 poses in a 2D RBF space, FK, Kovar distance)");
    const std::vector<int> targetFrames = spread(clip.frameCount(), 200);
    const Eigen::MatrixXd layout = pcaProject(columns(features, targetFrames), 2);
    const PoseSuggestion problem(clip, targetFrames, layout, targetFrames[77] + 11);
    const int threads = runtime::concurrency();
    auto batch = [&](const Eigen::MatrixXd& points, Eigen::Ref<Eigen::VectorXd> out) {
        problem.evaluateBatch(points, out);
    };
    ParticleSwarmResult swarm;
    const double swarmTime = bestOf(5, [&] { swarm = particleSwarmBatch(layout, batch); });
    ParticleSwarmResult serial;
    const double serialTime = bestOf(
        3, [&] { serial = particleSwarm(layout, [&](const Eigen::VectorXd& c) { return problem.evaluate(c); }); });
    double bestStart = std::numeric_limits<double>::infinity();
    for (Eigen::Index t = 0; t < layout.cols(); ++t)
        bestStart = std::min(bestStart, problem.evaluate(layout.col(t)));
    std::snprintf(note, sizeof note,
                  "%d evaluations, blend in single precision on %d cores; error %.4g in double (best target %.4g); "
                  "one cursor at a time in double %s (error %.4g)",
                  swarm.evaluations, threads, problem.evaluate(swarm.best), bestStart, seconds(serialTime).c_str(),
                  serial.error);
    printRow(BenchRow::atMost("particle swarm, 200 targets, 100 iterations", {swarmTime, Unit::Seconds}, 0.05, note));
}

}  // namespace kinema::bench
