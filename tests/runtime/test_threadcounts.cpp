// Every parallel loop of the modules gives the same bits on one thread as on
// all of them (runtime/parallel.h cuts work by the problem, never by the
// threads), run on the shipped clips.

#include <analysis/keyposeextractor.h>
#include <analysis/kmeans.h>
#include <analysis/posefeatures.h>
#include <analysis/reconstruction.h>
#include <analysis/timewarp.h>
#include <formats/bvhreader.h>
#include <motion/forwardkinematics.h>
#include <runtime/parallel.h>
#include <synthesis/poseencoding.h>
#include <synthesis/projection.h>
#include <synthesis/rbfinterpolator.h>

#include "testdata.h"

#include <QTest>

#include <algorithm>
#include <cstring>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using namespace kinema;

namespace {

// Byte for byte, so -0.0 and 0.0 differ, as do two NaNs of any kind. For
// vectors of doubles and of Eigen's fixed-size types, which hold no padding.
template <typename T> bool sameBits(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

template <typename Derived> bool sameBits(const Eigen::MatrixBase<Derived>& a, const Eigen::MatrixBase<Derived>& b)
{
    using Scalar = typename Derived::Scalar;
    return a.rows() == b.rows() && a.cols() == b.cols() &&
           (a.size() == 0 || std::memcmp(a.derived().data(), b.derived().data(), a.size() * sizeof(Scalar)) == 0);
}

// What `compute` gives on one thread, then on all of them.
template <typename Compute> auto oneAndAll(Compute&& compute)
{
    auto one = [&] {
        const runtime::ThreadLimit limit(1);
        return compute();
    }();
    return std::pair(std::move(one), compute());
}

const Motion& longClip()
{
    static const Motion clip = test::loadClip("long_basketball_cmu_06_13.bvh");
    return clip;
}

// The long clip three times over, 14,718 frames: long enough that every loop
// of the key pose search runs in pieces.
const Motion& tripledClip()
{
    static const Motion tripled = [] {
        const Motion& clip = longClip();
        Motion out(clip.skeleton(), 3 * clip.frameCount(), clip.frameTime());
        for (int f = 0; f < out.frameCount(); ++f)
            out.setPose(f, clip.pose(f % clip.frameCount()));
        return out;
    }();
    return tripled;
}

Eigen::MatrixXd columns(const Eigen::MatrixXd& data, int count)
{
    Eigen::MatrixXd out(data.rows(), count);
    for (int i = 0; i < count; ++i)
        out.col(i) = data.col(static_cast<Eigen::Index>(i) * (data.cols() - 1) / std::max(count - 1, 1));
    return out;
}

}  // namespace

class TestThreadCounts : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void forwardKinematics();
    void bvhRead();
    void reconstruction();
    void keyPoseSearch();
    void timeWarp();
    void projections();
    void rbfSolveAndEvaluate();
};

void TestThreadCounts::initTestCase()
{
    qInfo("%d threads", runtime::concurrency());
}

void TestThreadCounts::forwardKinematics()
{
    const auto [one, all] = oneAndAll([] { return forwardKinematicsAll(tripledClip()); });
    QCOMPARE(one.size(), size_t(tripledClip().frameCount()) * tripledClip().skeleton().pointCount());
    QVERIFY(sameBits(one, all));
}

void TestThreadCounts::bvhRead()
{
    // Chunks of the frame text on the runtime's threads; progress reaches
    // the caller on its own thread, counting every chunk's frames.
    const std::string path = test::mocapPath("long_basketball_cmu_06_13.bvh");
    auto read = [&] {
        const std::thread::id caller = std::this_thread::get_id();
        bool elsewhere = false;
        std::vector<double> fractions;
        BvhReader::Options options;
        options.progress = [&](double f) {
            elsewhere |= std::this_thread::get_id() != caller;
            fractions.push_back(f);
            return true;
        };
        Motion motion = BvhReader::readFile(path, options);
        if (elsewhere || fractions.size() < 3 || !std::is_sorted(fractions.begin(), fractions.end()) ||
            fractions.back() != 1.0)
            qFatal("progress: %zu reports, %s the calling thread", fractions.size(), elsewhere ? "not on" : "on");
        return motion;
    };
    const auto [one, all] = oneAndAll(read);
    QCOMPARE(one.frameCount(), 4906);
    QVERIFY(sameBits(one.rotations(), all.rotations()));
    QVERIFY(sameBits(one.translations(), all.translations()));
}

void TestThreadCounts::reconstruction()
{
    const Motion& clip = longClip();
    const Reconstruction rebuilt(clip);
    // Dense keys (segments shorter than a piece) and sparse ones (segments
    // crossing many pieces, each scanning only its share).
    for (int count : {250, 12}) {
        const std::vector<int> keys = KeyPoseExtractor::evenlySpaced(clip.frameCount(), count);
        const auto [oneErrors, allErrors] = oneAndAll([&] { return rebuilt.frameErrors(keys); });
        QVERIFY(sameBits(oneErrors, allErrors));
        QVERIFY(oneErrors[keys[1] / 2] > 0.0);
        const auto [oneMotion, allMotion] = oneAndAll([&] { return rebuilt.rebuild(keys); });
        QVERIFY(sameBits(oneMotion.rotations(), allMotion.rotations()));
        const auto [oneError, allError] = oneAndAll([&] { return rebuilt.error(keys); });
        QCOMPARE(oneError.mean, allError.mean);
        QCOMPARE(oneError.max, allError.max);
        QCOMPARE(oneError.worstFrame, allError.worstFrame);
    }
}

void TestThreadCounts::keyPoseSearch()
{
    // Simplify: segment costs in pieces, coordinate descent in blocks side
    // by side; cluster: Lloyd iterations in pieces.
    KeyPoseOptions options;
    options.target = KeyPoseTarget::ratio(0.1);
    const auto [oneSimplified, allSimplified] =
        oneAndAll([&] { return KeyPoseExtractor::simplify(tripledClip(), options); });
    QCOMPARE(oneSimplified.size(), size_t(KeyPoseExtractor::countForRatio(tripledClip().frameCount(), 0.1)));
    QVERIFY(oneSimplified == allSimplified);
    options.target = KeyPoseTarget::count(40);
    const auto [oneClustered, allClustered] = oneAndAll([&] { return KeyPoseExtractor::cluster(longClip(), options); });
    QCOMPARE(oneClustered.size(), size_t(40));
    QVERIFY(oneClustered == allClustered);
}

void TestThreadCounts::timeWarp()
{
    // 2,000 x 2,000 without a band: four column strips as a wavefront. A
    // band as wide as the matrix is the same problem in one strip.
    const std::vector<PoseFeatureVector> features = PoseFeatures::compute(longClip());
    const std::span<const PoseFeatureVector> a = std::span(features).subspan(100, 2000);
    const std::span<const PoseFeatureVector> b = std::span(features).subspan(2500, 2000);
    const auto [one, all] = oneAndAll([&] { return TimeWarp::align(a, b); });
    QCOMPARE(one.band, -1);
    QCOMPARE(one.cost, all.cost);
    QVERIFY(one.path == all.path);
    QVERIFY(sameBits(one.aTimeOfB, all.aTimeOfB));
    TimeWarpOptions wide;
    wide.band = int(b.size()) - 1;
    const TimeWarpResult whole = TimeWarp::align(a, b, wide);
    QCOMPARE(whole.cost, all.cost);
    QVERIFY(whole.path == all.path);
}

void TestThreadCounts::projections()
{
    const Motion clip = longClip().slice(0, 2000);
    const auto [onePositions, allPositions] =
        oneAndAll([&] { return poseFeatureMatrix(clip, PoseMetric::Positional); });
    QVERIFY(sameBits(onePositions, allPositions));
    const auto [oneRotations, allRotations] =
        oneAndAll([&] { return poseFeatureMatrix(clip, PoseMetric::Rotational); });
    QVERIFY(sameBits(oneRotations, allRotations));

    const Eigen::MatrixXd& features = allPositions;
    const auto [oneDistances, allDistances] = oneAndAll([&] { return distanceMatrix(features); });
    QVERIFY(sameBits(oneDistances, allDistances));
    const auto [oneMds, allMds] = oneAndAll([&] { return classicalMds(allDistances, 2); });
    QVERIFY(sameBits(oneMds, allMds));

    const Eigen::MatrixXd controls = columns(features, 120);
    const Eigen::MatrixXd placed = pcaProject(controls, 2);
    const auto [oneLamp, allLamp] = oneAndAll([&] { return lamp(features, controls, placed); });
    QVERIFY(sameBits(oneLamp, allLamp));

    const auto [oneMeans, allMeans] = oneAndAll([&] { return kMeans(features, 30); });
    QVERIFY(oneMeans.labels == allMeans.labels);
    QVERIFY(sameBits(oneMeans.centroids, allMeans.centroids));
}

void TestThreadCounts::rbfSolveAndEvaluate()
{
    // 1,000 poses of the long clip in a 2D space: the blocked Cholesky's
    // panel and trailing update, the multi-column solves and the batched
    // single-precision product all run in pieces.
    const Motion& clip = longClip();
    const PoseEncoding encoding(clip.skeleton(), clip.pose(0));
    constexpr int kTargets = 1000;
    Eigen::MatrixXd values(kTargets, encoding.size());
    std::vector<int> frames;
    for (int i = 0; i < kTargets; ++i) {
        frames.push_back(i * (clip.frameCount() - 1) / (kTargets - 1));
        values.row(i) = encoding.encode(clip.pose(frames.back())).transpose();
    }
    const Eigen::MatrixXd layout = pcaProject(columns(poseFeatureMatrix(clip, PoseMetric::Positional), kTargets), 2);
    auto solved = [&] {
        RbfInterpolator rbf;
        const std::string error = rbf.solve(layout, values);
        if (!error.empty())
            qFatal("%s", error.c_str());
        return rbf;
    };
    const auto [one, all] = oneAndAll(solved);
    Eigen::MatrixXd cursors(2, 600);
    for (int c = 0; c < cursors.cols(); ++c)
        cursors.col(c) = layout.col(c) * 0.7 + layout.col(kTargets - 1 - c) * 0.3;
    for (int c = 0; c < cursors.cols(); c += 37)
        QVERIFY(sameBits(one.evaluate(cursors.col(c)), all.evaluate(cursors.col(c))));
    const RbfInterpolator::SinglePrecision single = all.singlePrecision();
    const auto [oneBatch, allBatch] = oneAndAll([&] {
        Eigen::MatrixXf out;
        single.evaluate(cursors, out);
        return out;
    });
    QVERIFY(sameBits(oneBatch, allBatch));
}

QTEST_GUILESS_MAIN(TestThreadCounts)
#include "test_threadcounts.moc"
