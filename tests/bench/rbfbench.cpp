// RBF control spaces (modules/synthesis): the solve of eq. 1 at 1,000 and
// 5,000 targets beside a plain LU of the whole saddle system, the bordered
// addition of three targets beside the fresh solve, moving a target by the
// low-rank update beside the fresh solve, one pose at a cursor among 5,000
// targets beside the storage layouts it could have used, and the encoding's
// alignment tree of 10^4 and 10^5 targets beside the dense Prim it replaced;
// and the same move on a pose tree node (SpatialPoseTree::moveTarget: the
// update, the alignment again and the signs that follow it).
// Pose sizes: a synthetic 100-joint skeleton (4 x 100 + 3 = 403 values) and
// the CMU 31-joint one (127 values).

#include "benchsupport.h"

#include <analysis/random.h>
#include <formats/bvhreader.h>
#include <motion/rotation.h>
#include <posetree/motionembedding.h>
#include <runtime/parallel.h>
#include <synthesis/poseencoding.h>
#include <synthesis/rbfinterpolator.h>

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <time.h>

namespace kinema::bench {

namespace {

using Clock = std::chrono::steady_clock;

// A 100-joint tree (each joint's parent the one at half its index) with a
// translated root: the pose size the performance targets name.
Motion syntheticMotion(int joints, int frames)
{
    Skeleton s;
    for (int j = 0; j < joints; ++j) {
        Joint joint;
        joint.name = "j" + std::to_string(j);
        joint.parent = j == 0 ? -1 : (j - 1) / 2;
        joint.offset = Eigen::Vector3d(0.1 * (j % 3), 1.0, 0.1 * (j % 5));
        if (j == 0)
            joint.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
        joint.channels.insert(joint.channels.end(), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
        s.addJoint(joint);
    }
    Motion motion(s, frames, 1.0 / 120.0);
    for (int f = 0; f < frames; ++f) {
        for (int j = 0; j < joints; ++j) {
            const Eigen::Vector3d axis = Eigen::Vector3d(std::sin(j), std::cos(1.3 * j), 0.5).normalized();
            motion.rotation(f, j) = Eigen::Quaterniond(Eigen::AngleAxisd(0.8 * std::sin(0.01 * f + j), axis));
        }
        motion.setLocalTranslation(f, 0, Eigen::Vector3d(0.01 * f, 1.0 + 0.1 * std::sin(0.05 * f), 0.0));
    }
    return motion;
}

// A control path as an embedding gives one: a smooth 3D curve, one target
// per frame, never crossing itself.
Eigen::MatrixXd pathPositions(int n)
{
    Eigen::MatrixXd p(3, n);
    for (int i = 0; i < n; ++i) {
        const double t = 6.0 * M_PI * i / n;
        p.col(i) << (1.0 + 0.3 * t) * std::cos(t), (1.0 + 0.3 * t) * std::sin(t), 0.2 * std::sin(3.1 * t) + 0.05 * t;
    }
    return p;
}

struct Space {
    std::string name;
    PoseEncoding encoding;
    Eigen::MatrixXd positions;  // 3 x n
    Eigen::MatrixXd values;     // n x m
};

Space makeSpace(const std::string& name, const Motion& motion, int n)
{
    Space space{name, PoseEncoding(motion.skeleton(), motion.pose(0)), pathPositions(n), {}};
    space.values.resize(n, space.encoding.size());
    for (int i = 0; i < n; ++i)
        space.values.row(i) = space.encoding.encode(motion.pose(i % motion.frameCount())).transpose();
    return space;
}

// The peer: the whole saddle system [Phi P; P^T 0] by a partial-pivoting LU.
double luSolve(const Space& s)
{
    const int n = static_cast<int>(s.positions.cols());
    const int q = 4;
    const auto start = Clock::now();
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + q, n + q);
    for (int j = 0; j < n; ++j)
        k.col(j).head(n) = (s.positions.colwise() - s.positions.col(j)).colwise().norm().transpose();
    k.block(0, n, n, 1).setOnes();
    k.block(0, n + 1, n, 3) = s.positions.transpose();
    k.bottomLeftCorner(q, n) = k.topRightCorner(n, q).transpose();
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + q, s.values.cols());
    rhs.topRows(n) = s.values;
    const Eigen::MatrixXd x = k.partialPivLu().solve(rhs);
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    if (!x.allFinite())
        throw std::runtime_error("LU peer failed");
    return t;
}

RbfInterpolator solved(const Space& s, double* seconds = nullptr)
{
    RbfInterpolator rbf;
    const auto start = Clock::now();
    const std::string error = rbf.solve(s.positions, s.values);
    if (seconds)
        *seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (!error.empty())
        throw std::runtime_error("rbf solve: " + error);
    return rbf;
}

double maxTargetError(const RbfInterpolator& rbf, int samples)
{
    double worst = 0.0;
    const int n = rbf.targetCount();
    for (int k = 0; k < samples; ++k) {
        const int i = static_cast<int>(static_cast<long long>(k) * n / samples);
        worst = std::max(
            worst, (rbf.evaluate(rbf.positions().col(i)) - rbf.values().row(i).transpose()).cwiseAbs().maxCoeff());
    }
    return worst;
}

// Cursor positions moving along the path between targets, as playback does.
Eigen::MatrixXd cursorPath(const Space& s, int count)
{
    const int n = static_cast<int>(s.positions.cols());
    Eigen::MatrixXd c(3, count);
    for (int k = 0; k < count; ++k) {
        const int i = static_cast<int>(static_cast<long long>(k) * (n - 1) / count);
        c.col(k) = 0.5 * (s.positions.col(i) + s.positions.col(i + 1)) + Eigen::Vector3d(0.01, -0.02, 0.005);
    }
    return c;
}

// CPU seconds of this thread for `work`: on a machine shared with other
// builds the wall time above it can be several times larger.
double cpuSeconds(const std::function<void()>& work)
{
    auto now = [] {
        timespec t{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
        return t.tv_sec + 1e-9 * t.tv_nsec;
    };
    const double start = now();
    work();
    return now() - start;
}

// Per call, the best of 5 passes over the cursors.
template <class Work> double perCall(int calls, Work&& work)
{
    return bestOf(5,
                  [&] {
                      for (int k = 0; k < calls; ++k)
                          work(k);
                  }) /
           calls;
}

// Evicts the caches between cold evaluations (a frame's other work does).
void flushCaches()
{
    static std::vector<double> junk(8 << 20, 1.0);  // 64 MB
    volatile double sink = 0.0;
    for (size_t i = 0; i < junk.size(); i += 8)
        junk[i] += 1.0;
    sink = junk[junk.size() / 2];
    (void)sink;
}

void solveRows(const Space& big, const Space& cmu, int n)
{
    const Space bigN{big.name, big.encoding, big.positions.leftCols(n), big.values.topRows(n)};
    const Space cmuN{cmu.name, cmu.encoding, cmu.positions.leftCols(n), cmu.values.topRows(n)};
    const int repeats = n <= 1000 ? 5 : 1;
    const double ours = bestOf(repeats, [&] { solved(bigN); });
    const double oursCmu = bestOf(repeats, [&] { solved(cmuN); });
    const double lu = n <= 1000 ? bestOf(3, [&] { luSolve(bigN); }) : luSolve(bigN);
    const double error = maxTargetError(solved(bigN), 100);
    const double cpu = cpuSeconds([&] { solved(bigN); });
    char peers[240];
    std::snprintf(peers, sizeof peers,
                  "thread CPU %s; PartialPivLU of K %s; CMU 31 joints (127 values) %s; max error at targets %.1e",
                  seconds(cpu).c_str(), seconds(lu).c_str(), seconds(oursCmu).c_str(), error);
    printRow(BenchRow::atMost("solve " + std::to_string(n) + " targets, 100 joints (403 values)", {ours, Unit::Seconds},
                              n <= 1000 ? 0.050 : 3.0, peers));
}

// Uniform in the cube [-1, 1]^3: the alignment tree's hardest layout (every
// point has neighbours on all sides at every scale).
Eigen::MatrixXd cloudPositions(int n)
{
    Random random(12);
    Eigen::MatrixXd p(3, n);
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k)
            p(k, i) = 2.0 * random.uniform() - 1.0;
    return p;
}

// The alignment tree as PoseEncoding built it before: Prim's algorithm over
// all n^2 / 2 pairs.
std::vector<int> densePrim(const Eigen::MatrixXd& p)
{
    const int n = static_cast<int>(p.cols());
    std::vector<int> parent(static_cast<size_t>(n), -1), nearest(static_cast<size_t>(n), -1);
    std::vector<double> distance(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
    std::vector<char> in(static_cast<size_t>(n), 0);
    for (int current = 0, added = 1; added < n; ++added) {
        in[static_cast<size_t>(current)] = 1;
        int best = -1;
        for (int r = 0; r < n; ++r) {
            if (in[static_cast<size_t>(r)])
                continue;
            double d = 0.0;  // in axis order, as PoseEncoding sums it
            for (int k = 0; k < 3; ++k)
                d += (p(k, r) - p(k, current)) * (p(k, r) - p(k, current));
            if (d < distance[static_cast<size_t>(r)]) {
                distance[static_cast<size_t>(r)] = d;
                nearest[static_cast<size_t>(r)] = current;
            }
            if (best < 0 || distance[static_cast<size_t>(r)] < distance[static_cast<size_t>(best)])
                best = r;
        }
        parent[static_cast<size_t>(best)] = nearest[static_cast<size_t>(best)];
        current = best;
    }
    return parent;
}

void alignmentRows()
{
    printHeading("pose encoding: the alignment tree (Boruvka on a k-d tree) beside dense Prim");
    for (int n : {10000, 100000}) {
        const Eigen::MatrixXd cloud = cloudPositions(n), path = pathPositions(n);
        std::vector<int> tree;
        const double ours = bestOf(3, [&] { tree = PoseEncoding::alignmentParents(cloud); });
        const double alongPath = bestOf(3, [&] { PoseEncoding::alignmentParents(path); });
        std::string peers = "along a path " + seconds(alongPath);
        if (n <= 10000) {
            std::vector<int> dense;
            const double prim = bestOf(1, [&] { dense = densePrim(cloud); });
            peers += "; dense Prim " + seconds(prim) + (dense == tree ? ", the same tree" : ", ANOTHER TREE");
        } else {
            peers += "; dense Prim not run (n^2: about 100x its 10^4 figure)";
        }
        const std::string name = "align " + std::string(n == 10000 ? "10^4" : "10^5") + " targets, 3D cloud";
        printRow(n == 10000 ? BenchRow::shown(name, seconds(ours), peers)
                            : BenchRow::atMost(name, {ours, Unit::Seconds}, 1.0, peers));
    }
}

// Moving one target of a solved space (1,000 targets, the CMU skeleton's
// 127 values) by the low-rank update: the first move of a target, a further
// move of it (a drag step) and the move back (undo), each the median of ten
// targets, beside the fresh solve the update replaces.
void moveRows(const Space& cmu)
{
    const int n = 1000;
    const Space base{cmu.name, cmu.encoding, cmu.positions.leftCols(n), cmu.values.topRows(n)};
    const double fresh = bestOf(3, [&] { solved(base); });
    const RbfInterpolator rbf = solved(base);
    const Eigen::MatrixXd cursors = cursorPath(base, 50);
    const double spacing = (base.positions.col(1) - base.positions.col(0)).norm();
    std::vector<double> apply, drag, undo;
    double deviation = 0.0;
    bool exact = true;
    auto timed = [](RbfInterpolator& r, int target, const Eigen::Vector3d& to) {
        const auto start = Clock::now();
        const std::string error = r.moveTarget(target, to);
        if (!error.empty())
            throw std::runtime_error("moveTarget: " + error);
        return std::chrono::duration<double>(Clock::now() - start).count();
    };
    for (int k = 0; k < 10; ++k) {
        const int target = 50 + 97 * k;
        const Eigen::Vector3d from = base.positions.col(target);
        const Eigen::Vector3d step = spacing * Eigen::Vector3d(0.3, -0.2, 0.25);
        RbfInterpolator moved = rbf;
        apply.push_back(timed(moved, target, from + step));
        drag.push_back(timed(moved, target, from + 2.0 * step));
        Eigen::MatrixXd positions = base.positions;
        positions.col(target) = from + 2.0 * step;
        RbfInterpolator reference;
        reference.solve(positions, base.values);
        for (int c = 0; c < cursors.cols(); ++c)
            deviation = std::max(
                deviation, (moved.evaluate(cursors.col(c)) - reference.evaluate(cursors.col(c))).cwiseAbs().maxCoeff());
        undo.push_back(timed(moved, target, from));
        for (int c = 0; c < cursors.cols(); ++c)
            exact = exact && moved.evaluate(cursors.col(c)) == rbf.evaluate(cursors.col(c));
    }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    char peers[200];
    std::snprintf(peers, sizeof peers, "fresh solve %s; max difference to it %.1e", seconds(fresh).c_str(),
                  deviation);
    printRow(BenchRow::atMost("move a target, 1000 targets, 31 joints: apply", {median(apply), Unit::Seconds}, 0.016,
                              peers));
    printRow(BenchRow::atMost("  undo", {median(undo), Unit::Seconds}, 0.016,
                              exact ? "the solution before, bit for bit" : "NOT the solution before"));
    printRow(BenchRow::atMost("  drag step", {median(drag), Unit::Seconds}, 0.016,
                              "slowest of ten: apply " + seconds(*std::max_element(apply.begin(), apply.end())) +
                                  ", drag " + seconds(*std::max_element(drag.begin(), drag.end()))));
}

double poseDifference(const Pose& a, const Pose& b)
{
    double worst = 0.0;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        worst = std::max(worst, angularDistance(a.rotations[j], b.rotations[j]));
    for (size_t t = 0; t < a.translations.size(); ++t)
        worst = std::max(worst, (a.translations[t] - b.translations[t]).cwiseAbs().maxCoeff());
    return worst;
}

// The same on a pose tree node: the first 1,000 frames of the CMU clip
// embedded by PCA (one target per frame, 31 joints), a target moved, dragged
// on and moved back through SpatialPoseTree::moveTarget, beside solving the
// node afresh.
void nodeMoveRows(const Motion& motion)
{
    SpatialPoseTree tree(motion.skeleton());
    tree.setFrameTime(motion.frameTime());
    tree.addClip(PoseTreeClip{"cmu.bvh", std::make_shared<const Motion>(motion.slice(0, 1000))});
    EmbeddingOptions options;
    options.layout = EmbeddingOptions::Layout::Pca3;
    PoseTreeNodeId id = kNoPoseTreeNode;
    if (const std::string error = embedMotion(tree, 0, options, kNoPoseTreeNode, &id); !error.empty())
        throw std::runtime_error("embedding: " + error);
    const PoseTreeNode& node = *tree.node(id);
    const int n = static_cast<int>(node.targets.size());
    std::vector<Eigen::Vector3d> probes;
    for (int k = 1; k < 40; ++k)
        probes.push_back(0.5 * (node.targets[static_cast<size_t>(k * n / 40)].at +
                                node.targets[static_cast<size_t>(k * n / 40 + 1)].at));
    std::vector<Pose> before;
    for (const Eigen::Vector3d& at : probes)
        before.push_back(tree.poseAt(id, at, 0.0));
    auto timed = [&](int target, const Eigen::Vector3d& to) {
        const auto start = Clock::now();
        const std::string error = tree.moveTarget(id, target, to);
        if (!error.empty())
            throw std::runtime_error("moveTarget: " + error);
        return std::chrono::duration<double>(Clock::now() - start).count();
    };
    std::vector<double> apply, drag, undo;
    double deviation = 0.0, fresh = 1e300;
    bool exact = true;
    for (int k = 0; k < 5; ++k) {
        const int target = 60 + 181 * k;
        const Eigen::Vector3d from = node.targets[static_cast<size_t>(target)].at;
        const Eigen::Vector3d step = 0.3 * (node.targets[static_cast<size_t>(target + 1)].at - from);
        apply.push_back(timed(target, from + Eigen::Vector3d(step.y(), -step.x(), step.z())));
        drag.push_back(timed(target, from + Eigen::Vector3d(2.0 * step.y(), -step.x(), step.z())));
        SpatialPoseTree copy(tree.skeleton());
        copy.addClip(tree.clips().front());
        PoseTreeNodeId copyId = kNoPoseTreeNode;
        copy.addNode("fresh", 3, kNoPoseTreeNode, &copyId);
        copy.addTargets(copyId, node.targets);
        copy.setEmbedding(copyId, node.clip, node.firstFrame);
        copy.setRootPathFromClip(copyId, node.rootPathFromClip);
        fresh = std::min(fresh, bestOf(1, [&] { copy.solveAll(); }));
        for (const Eigen::Vector3d& at : probes)
            deviation = std::max(deviation, poseDifference(tree.poseAt(id, at, 0.0), copy.poseAt(copyId, at, 0.0)));
        undo.push_back(timed(target, from));
        for (size_t p = 0; p < probes.size(); ++p)
            exact = exact && poseDifference(tree.poseAt(id, probes[p], 0.0), before[p]) == 0.0;
    }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    char peers[200];
    std::snprintf(peers, sizeof peers, "%d targets; solving the node afresh %s; max difference to it %.1e", n,
                  seconds(fresh).c_str(), deviation);
    printRow(BenchRow::atMost("move a node's target, 1000 targets: apply", {median(apply), Unit::Seconds},
                              0.016, peers));
    printRow(BenchRow::atMost("  undo", {median(undo), Unit::Seconds}, 0.016,
                              exact ? "plays what it did before, bit for bit" : "NOT what it played before"));
    printRow(BenchRow::atMost("  drag step", {median(drag), Unit::Seconds}, 0.016,
                              "median of five targets; slowest apply " +
                                  seconds(*std::max_element(apply.begin(), apply.end()))));
}

}  // namespace

void runRbfBench()
{
    if (!synthesisCpuSupported())
        throw std::runtime_error(synthesisCpuMessage());
    const int n = 5000;
    const Motion synthetic = syntheticMotion(100, 600);
    const Motion cmuMotion = BvhReader::readFile(dataPath("mocap/long_basketball_cmu_06_13.bvh"));
    const Space big = makeSpace("synthetic 100 joints", synthetic, n + 3);
    const Space cmu = makeSpace("CMU 31 joints", cmuMotion, n + 3);

    // Which kernel set runs is modules/synthesis's own (intern/rbfkernels.h,
    // not exported): the bench names only what it asked for.
    const char* forced = std::getenv("KINEMA_SYNTHESIS_KERNELS");
    const bool baseline = forced && std::string_view(forced) == "baseline";
    printHeading(std::string("RBF control spaces (3D): QR of P + Cholesky of -Q2^T Phi Q2, kernels ") +
                 (baseline ? "x86-64 baseline (KINEMA_SYNTHESIS_KERNELS=baseline)"
                           : "the best this CPU runs (KINEMA_SYNTHESIS_KERNELS=baseline for the SSE2 ones)"));
    solveRows(big, cmu, 1000);
    solveRows(big, cmu, n);

    // Three targets added to a solved 5,000-target space: the bordered update
    // beside the fresh 5,003-target solve it replaces.
    {
        const Space base{big.name, big.encoding, big.positions.leftCols(n), big.values.topRows(n)};
        const RbfInterpolator rbf = solved(base);
        std::vector<double> times;
        double worst = 0.0;
        RbfInterpolator probe = rbf;
        const double cpu = cpuSeconds([&] { probe.addTargets(big.positions.rightCols(3), big.values.bottomRows(3)); });
        for (int r = 0; r < 5; ++r) {
            RbfInterpolator copy = rbf;
            const auto start = Clock::now();
            const std::string error = copy.addTargets(big.positions.rightCols(3), big.values.bottomRows(3));
            times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
            if (!error.empty())
                throw std::runtime_error("addTargets: " + error);
            worst = maxTargetError(copy, 50);
        }
        double fresh = 0.0;
        const RbfInterpolator all = solved(big, &fresh);
        double gap = 0.0;
        RbfInterpolator copy = rbf;
        copy.addTargets(big.positions.rightCols(3), big.values.bottomRows(3));
        const Eigen::MatrixXd cursors = cursorPath(big, 50);
        for (int k = 0; k < cursors.cols(); ++k)
            gap = std::max(gap, (copy.evaluate(cursors.col(k)) - all.evaluate(cursors.col(k))).cwiseAbs().maxCoeff());
        const double best = *std::min_element(times.begin(), times.end());
        char peers[240];
        std::snprintf(peers, sizeof peers,
                      "thread CPU %s; fresh 5003-target solve %s; max difference to it %.1e, error at targets %.1e",
                      fineSeconds(cpu).c_str(), seconds(fresh).c_str(), gap, worst);
        printRow(
            BenchRow::atMost("add 3 targets to 5000 (bordered), 403 values", {best, Unit::FineSeconds}, 0.200, peers));
    }

    moveRows(cmu);
    nodeMoveRows(cmuMotion);

    // One pose at a cursor among 5,000 targets: evaluate (5,000 distances and
    // a 5,004 x 403 product) plus decode, warm and with the caches evicted.
    // Peers: the same product with the coefficients stored transposed, in
    // float, and split over two threads (raw Eigen, same shapes).
    {
        const Space base{big.name, big.encoding, big.positions.leftCols(n), big.values.topRows(n)};
        const RbfInterpolator rbf = solved(base);
        const Eigen::MatrixXd cursors = cursorPath(base, 200);
        Eigen::VectorXd v(rbf.valueSize());
        Pose pose = synthetic.pose(0);
        const double warm = perCall(200, [&](int k) {
            rbf.evaluate(cursors.col(k), v);
            base.encoding.decode(v, pose);
        });
        double cold = 1e9;
        for (int k = 0; k < 20; ++k) {
            flushCaches();
            const auto start = Clock::now();
            rbf.evaluate(cursors.col(k), v);
            base.encoding.decode(v, pose);
            cold = std::min(cold, std::chrono::duration<double>(Clock::now() - start).count());
        }
        const Space cmuBase{cmu.name, cmu.encoding, cmu.positions.leftCols(n), cmu.values.topRows(n)};
        const RbfInterpolator rbfCmu = solved(cmuBase);
        Eigen::VectorXd vc(rbfCmu.valueSize());
        const double warmCmu = perCall(200, [&](int k) { rbfCmu.evaluate(cursors.col(k), vc); });

        const int rows = n + 4, m = rbf.valueSize();
        const Eigen::MatrixXd c = Eigen::MatrixXd::Random(rows, m);
        const Eigen::MatrixXd ct = c.transpose();
        const Eigen::MatrixXf cf = c.cast<float>();
        const Eigen::VectorXd b = Eigen::VectorXd::Random(rows);
        const Eigen::VectorXf bf = b.cast<float>();
        Eigen::VectorXd out(m);
        Eigen::VectorXf outf(m);
        const double plain = perCall(200, [&](int) { out.noalias() = c.transpose() * b; });
        const double transposed = perCall(200, [&](int) { out.noalias() = ct * b; });
        const double single = perCall(200, [&](int) { outf.noalias() = cf.transpose() * bf; });
        const double twoThreads = perCall(50, [&](int) {
            const int half = m / 2;
            runtime::runTasks(2, [&](long t) {
                if (t == 0)
                    out.head(half).noalias() = c.leftCols(half).transpose() * b;
                else
                    out.tail(m - half).noalias() = c.rightCols(m - half).transpose() * b;
            });
        });
        // Warm and evicted are each held to the target, each on its own row.
        char peers[300];
        std::snprintf(peers, sizeof peers,
                      "CMU 127 values %s; product alone: as stored %s, transposed %s, float %s, 2 threads %s",
                      fineSeconds(warmCmu).c_str(), fineSeconds(plain).c_str(), fineSeconds(transposed).c_str(),
                      fineSeconds(single).c_str(), fineSeconds(twoThreads).c_str());
        printRow(BenchRow::atMost("one pose at a cursor, 5000 targets, 100 joints", {warm, Unit::FineSeconds}, 0.0005,
                                  peers));
        printRow(BenchRow::atMost("  the same, caches evicted", {cold, Unit::FineSeconds}, 0.0005,
                                  "best of 20, each after writing over 64 MB"));

        // New values at fixed positions (a parent whose children changed),
        // and the cardinal functions that avoid even that.
        const Eigen::MatrixXd changed = base.values.reverse();
        RbfInterpolator copy = rbf;
        const double setValues = bestOf(1, [&] { copy.setValues(changed); });
        const RbfInterpolator::Cardinal cardinal = rbf.cardinalWeights({0, 1000, 2000, 3000, 4000});
        const double weights = perCall(200, [&](int k) { cardinal.weights(cursors.col(k)); });
        printRow(BenchRow::shown("setValues, 5000 targets, 403 values", seconds(setValues),
                                 "cardinal weights of 5 targets at a cursor " + fineSeconds(weights)));
    }

    alignmentRows();
}

}  // namespace kinema::bench
