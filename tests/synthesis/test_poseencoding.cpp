#include "testdata.h"

#include <motion/forwardkinematics.h>
#include <runtime/parallel.h>
#include <synthesis/poseencoding.h>
#include <synthesis/projection.h>
#include <synthesis/rbfinterpolator.h>

#include <QTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>

using namespace kinema;

namespace {

// Angle between two rotations (q and -q are one rotation).
double angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return 2.0 * std::acos(std::min(1.0, std::abs(a.coeffs().dot(b.coeffs()))));
}

double poseDifference(const Pose& a, const Pose& b)
{
    double worst = 0.0;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        worst = std::max(worst, 1.0 - std::abs(a.rotations[j].coeffs().dot(b.rotations[j].coeffs())));
    for (size_t s = 0; s < a.translations.size(); ++s)
        worst = std::max(worst, (a.translations[s] - b.translations[s]).cwiseAbs().maxCoeff());
    return worst;
}

// Each clip read once for the four tests that use it (Debug reading dominates).
const Motion& clipNamed(const QString& name)
{
    static std::map<QString, Motion> clips;
    auto it = clips.find(name);
    if (it == clips.end())
        it = clips.emplace(name, test::loadClip(name)).first;
    return it->second;
}

// Frames spread over the clip, at most `count`.
std::vector<int> spreadFrames(const Motion& motion, int count)
{
    std::vector<int> frames;
    const int n = std::min(count, motion.frameCount());
    for (int i = 0; i < n; ++i)
        frames.push_back(static_cast<int>(static_cast<long long>(i) * motion.frameCount() / n));
    return frames;
}


// Summed in axis order, a 2D layout with zeros for z.
double squaredLength(const Eigen::MatrixXd& positions, int a, int b)
{
    double d = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double x = k < positions.rows() ? positions(k, a) - positions(k, b) : 0.0;
        d += x * x;
    }
    return d;
}

// Prim's algorithm from target 0 over all n^2 / 2 squared distances, as the
// alignment tree was first built, kept as the reference: each point joins by
// its strictly nearest tree point, so ties go to whatever came first. With
// `breakTies`, links are ordered as alignmentParents documents instead (by
// squared length, then the lower index, then the higher).
std::vector<int> densePrimParents(const Eigen::MatrixXd& positions, bool breakTies = false)
{
    const int n = static_cast<int>(positions.cols());
    using Key = std::array<double, 3>;
    auto key = [&](int a, int b) {
        const double d = squaredLength(positions, a, b);
        return breakTies ? Key{d, double(std::min(a, b)), double(std::max(a, b))} : Key{d, 0.0, 0.0};
    };
    std::vector<Key> best(static_cast<size_t>(n), Key{std::numeric_limits<double>::infinity(), 0.0, 0.0});
    std::vector<int> parent(static_cast<size_t>(n), -1);
    std::vector<char> in(static_cast<size_t>(n), 0);
    for (int current = 0, added = 1; n > 0; ++added) {
        in[static_cast<size_t>(current)] = 1;
        if (added == n)
            break;
        int next = -1;
        for (int r = 0; r < n; ++r) {
            if (in[static_cast<size_t>(r)])
                continue;
            const Key k = key(r, current);
            if (k < best[static_cast<size_t>(r)]) {
                best[static_cast<size_t>(r)] = k;
                parent[static_cast<size_t>(r)] = current;
            }
            if (next < 0 || best[static_cast<size_t>(r)] < best[static_cast<size_t>(next)])
                next = r;
        }
        current = next;
    }
    return parent;
}

Eigen::MatrixXd randomPositions(int dims, int n, uint64_t seed)
{
    std::mt19937_64 generator(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    Eigen::MatrixXd p(dims, n);
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < dims; ++k)
            p(k, i) = uniform(generator);
    return p;
}

// Every target after the one it aligns with, each once.
bool isOrderOf(const std::vector<int>& parent, const std::vector<int>& order)
{
    std::vector<int> at(parent.size(), -1);
    for (size_t k = 0; k < order.size(); ++k) {
        if (order[k] < 0 || order[k] >= static_cast<int>(parent.size()) || at[static_cast<size_t>(order[k])] >= 0)
            return false;
        at[static_cast<size_t>(order[k])] = static_cast<int>(k);
    }
    for (size_t i = 0; i < parent.size(); ++i)
        if (at[i] < 0 || (parent[i] >= 0 && at[static_cast<size_t>(parent[i])] > at[i]))
            return false;
    return order.size() == parent.size();
}

}  // namespace

class TestPoseEncoding : public QObject {
    Q_OBJECT

private slots:
    void layout();
    void roundTrip_data() { test::addClipRows(); }
    void roundTrip();
    void maskLeavesOtherJoints_data() { test::addClipRows(); }
    void maskLeavesOtherJoints();
    void decodeRenormalisesAndGuards();
    void rbfReproducesFrames_data() { test::addClipRows(); }
    void rbfReproducesFrames();
    void blendIsContinuous_data() { test::addClipRows(); }
    void blendIsContinuous();
    void turnBlendsTheShortWay();
    void alignmentTreeIsPrims_data();
    void alignmentTreeIsPrims();
    void alignmentTreeOnClips_data() { test::addClipRows(); }
    void alignmentTreeOnClips();
    void alignmentTreeBreaksTies();
    void alignmentTreeSkipsNonFinite();
};

void TestPoseEncoding::layout()
{
    const Motion motion = test::loadClip("walk_cmu_05_01.bvh");
    const Skeleton& s = motion.skeleton();
    const PoseEncoding all(s, motion.pose(0));
    QCOMPARE(all.size(), 4 * s.jointCount() + 3 * s.translatedJointCount());
    QCOMPARE(all.mask().count(), s.jointCount());
    const JointMask arm = s.bodyPartMask(BodyPart::LeftArm);
    QVERIFY(!arm.empty());
    const PoseEncoding limb(s, motion.pose(0), arm);
    QCOMPARE(limb.size(), 4 * arm.count());  // the root (the translated joint) is not in the arm
    JointMask rootOnly(s.jointCount());
    rootOnly.set(0);
    QCOMPARE(PoseEncoding(s, motion.pose(0), rootOnly).size(), 4 + 3);
    QCOMPARE(PoseEncoding().size(), 0);
}

void TestPoseEncoding::roundTrip()
{
    QFETCH(QString, clip);
    const Motion& motion = clipNamed(clip);
    const PoseEncoding encoding(motion.skeleton(), motion.pose(0));
    for (int f : spreadFrames(motion, 200)) {
        const Pose pose = motion.pose(f);
        const Eigen::VectorXd v = encoding.encode(pose);
        // Sign-aligned with the reference: the blend takes the short way.
        for (int j = 0; j < motion.jointCount(); ++j)
            QVERIFY(v.segment<4>(4 * j).dot(encoding.reference().rotations[j].coeffs()) >= 0.0);
        const Pose back = encoding.decode(v);
        QVERIFY2(poseDifference(pose, back) < 1e-14, std::to_string(poseDifference(pose, back)).c_str());
        QVERIFY((encoding.encode(back) - v).cwiseAbs().maxCoeff() < 1e-15);
    }
}

void TestPoseEncoding::maskLeavesOtherJoints()
{
    QFETCH(QString, clip);
    const Motion& motion = clipNamed(clip);
    const Skeleton& s = motion.skeleton();
    JointMask mask = s.bodyPartMask(BodyPart::RightLeg);
    if (mask.empty()) {  // roles not found: any limb-sized set will do
        mask = JointMask(s.jointCount());
        for (int j = s.jointCount() / 2; j < s.jointCount(); ++j)
            mask.set(j);
    }
    const PoseEncoding encoding(s, motion.pose(0), mask);
    const Pose source = motion.pose(motion.frameCount() / 2);
    Pose target = motion.pose(motion.frameCount() - 1);
    const Pose untouched = target;
    encoding.decode(encoding.encode(source), target);
    for (int j = 0; j < s.jointCount(); ++j) {
        const Eigen::Quaterniond& expected = mask.contains(j) ? source.rotations[j] : untouched.rotations[j];
        QVERIFY2(angle(target.rotations[j], expected) < 1e-7, s.joint(j).name.c_str());
        if (!mask.contains(j))
            QCOMPARE(target.rotations[j].coeffs(), untouched.rotations[j].coeffs());
    }
    for (int j = 0; j < s.jointCount(); ++j) {
        const int slot = s.joint(j).translationSlot;
        if (slot >= 0)
            QCOMPARE(target.translations[slot],
                     mask.contains(j) ? source.translations[slot] : untouched.translations[slot]);
    }
}

void TestPoseEncoding::decodeRenormalisesAndGuards()
{
    const Motion motion = test::loadClip("jump_cmu_01_01.bvh");
    const PoseEncoding encoding(motion.skeleton(), motion.pose(0));
    Eigen::VectorXd v = 3.0 * encoding.encode(motion.pose(10));
    const int rotations = 4 * motion.jointCount();
    v.tail(v.size() - rotations) /= 3.0;
    const Pose scaled = encoding.decode(v);
    QVERIFY(poseDifference(scaled, motion.pose(10)) < 1e-14);
    for (const auto& q : scaled.rotations)
        QVERIFY(std::abs(q.norm() - 1.0) < 1e-14);
    // Zeros or NaNs carry no rotation: the reference's, never a NaN.
    v.segment<4>(4).setZero();
    v(9) = std::nan("");
    const Pose guarded = encoding.decode(v);
    QCOMPARE(guarded.rotations[1].coeffs(), encoding.reference().rotations[1].coeffs());
    QCOMPARE(guarded.rotations[2].coeffs(), encoding.reference().rotations[2].coeffs());
    // A vector of the wrong size leaves the pose alone; a pose of the wrong
    // size takes the reference's layout.
    Pose small;
    encoding.decode(Eigen::VectorXd::Zero(3), small);
    QCOMPARE(static_cast<int>(small.rotations.size()), motion.jointCount());
}

void TestPoseEncoding::rbfReproducesFrames()
{
    QFETCH(QString, clip);
    const Motion& motion = clipNamed(clip);
    const PoseEncoding encoding(motion.skeleton(), motion.pose(0));
    const std::vector<int> frames = spreadFrames(motion, 80);
    const int n = static_cast<int>(frames.size());
    Eigen::MatrixXd positions(3, n), values(n, encoding.size());
    for (int i = 0; i < n; ++i) {
        const double t = 0.4 * i;
        positions.col(i) << std::cos(t) * (1 + 0.1 * i), std::sin(t) * (1 + 0.1 * i), 0.05 * i;
        values.row(i) = encoding.encode(motion.pose(frames[i])).transpose();
    }
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values), std::string());
    for (int i = 0; i < n; ++i) {
        const Pose p = encoding.decode(rbf.evaluate(positions.col(i)));
        QVERIFY2(poseDifference(p, motion.pose(frames[i])) < 1e-9, std::to_string(frames[i]).c_str());
    }
}

void TestPoseEncoding::blendIsContinuous()
{
    QFETCH(QString, clip);
    const Motion& motion = clipNamed(clip);
    const PoseEncoding encoding(motion.skeleton(), motion.pose(0));
    const std::vector<int> frames = spreadFrames(motion, 12);
    const int n = static_cast<int>(frames.size());
    Eigen::MatrixXd positions(2, n), values(n, encoding.size());
    for (int i = 0; i < n; ++i) {
        positions.col(i) << std::cos(0.5 * i) * (1 + 0.2 * i), std::sin(0.5 * i) * (1 + 0.2 * i);
        values.row(i) = encoding.encode(motion.pose(frames[i])).transpose();
    }
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values), std::string());
    // Walk from target 2 to target 7 in small steps: the poses change little
    // per step, shrink with the step, and stay unit quaternions.
    const Eigen::Vector2d a = positions.col(2), b = positions.col(7);
    for (int steps : {200, 2000}) {
        Pose previous = encoding.decode(rbf.evaluate(a));
        double largest = 0.0;
        for (int s = 1; s <= steps; ++s) {
            const Pose p = encoding.decode(rbf.evaluate(a + (b - a) * (double(s) / steps)));
            for (int j = 0; j < motion.jointCount(); ++j) {
                QVERIFY(std::abs(p.rotations[j].norm() - 1.0) < 1e-12);
                largest = std::max(largest, angle(p.rotations[j], previous.rotations[j]));
            }
            previous = p;
        }
        QVERIFY2(poseDifference(previous, motion.pose(frames[7])) < 1e-9, "the walk ends at the target");
        // The interpolant is Lipschitz: a step 10x smaller turns no joint
        // more than a few degrees over 200 steps, a tenth of that over 2000.
        const double bound = steps == 200 ? 0.1 : 0.01;
        QVERIFY2(largest < bound, std::to_string(largest).c_str());
    }
}

void TestPoseEncoding::turnBlendsTheShortWay()
{
    // A root turning round, 300 degrees over eight targets along an arc: past
    // 180 degrees from the reference (the first target) a target lands on the
    // quaternion's other side of the reference, so blending it with its
    // neighbour goes the long way, through the headings near the reference;
    // aligned along the targets, the blend between neighbours stays between.
    const Motion& motion = clipNamed("walk_cmu_05_01.bvh");
    const Pose base = motion.pose(0);
    const double degrees[] = {0, 50, 100, 150, 175, 205, 250, 300};
    const int n = 8;
    std::vector<Pose> poses;
    Eigen::MatrixXd positions(2, n);
    for (int i = 0; i < n; ++i) {
        Pose p = base;
        p.rotations[0] = Eigen::AngleAxisd(degrees[i] * M_PI / 180.0, Eigen::Vector3d::UnitY()) * base.rotations[0];
        poses.push_back(p);
        positions.col(i) << i, 0.05 * i * i;
    }
    const PoseEncoding encoding(motion.skeleton(), poses.front());
    const Eigen::MatrixXd aligned = encoding.encodeTargets(poses, positions);
    Eigen::MatrixXd plain(n, encoding.size());
    for (int i = 0; i < n; ++i)
        plain.row(i) = encoding.encode(poses[static_cast<size_t>(i)]).transpose();
    QVERIFY(plain.row(5).head<4>().dot(plain.row(4).head<4>()) < 0.0);  // the flip the alignment removes
    for (int i = 1; i < n; ++i)
        QVERIFY(aligned.row(i).head<4>().dot(aligned.row(i - 1).head<4>()) > 0.0);

    RbfInterpolator plainRbf, alignedRbf;
    QCOMPARE(plainRbf.solve(positions, plain), std::string());
    QCOMPARE(alignedRbf.solve(positions, aligned), std::string());
    for (int i = 0; i < n; ++i)
        QVERIFY(poseDifference(encoding.decode(alignedRbf.evaluate(positions.col(i))), poses[size_t(i)]) < 1e-9);
    const Eigen::Vector2d mid = 0.5 * (positions.col(4) + positions.col(5));
    const Eigen::Quaterniond shortWay = encoding.decode(alignedRbf.evaluate(mid)).rotations[0];
    const Eigen::Quaterniond longWay = encoding.decode(plainRbf.evaluate(mid)).rotations[0];
    const double tolerance = 20.0 * M_PI / 180.0;  // the other targets pull a 2D blend a little
    QVERIFY2(angle(shortWay, poses[4].rotations[0]) < 15.0 * M_PI / 180.0 + tolerance &&
                 angle(shortWay, poses[5].rotations[0]) < 15.0 * M_PI / 180.0 + tolerance,
             std::to_string(angle(shortWay, poses[4].rotations[0])).c_str());
    QVERIFY2(angle(longWay, poses[4].rotations[0]) > M_PI / 2,
             std::to_string(angle(longWay, poses[4].rotations[0])).c_str());

    // Continuous along the way from target 3 to target 6, through the turn.
    Pose previous = encoding.decode(alignedRbf.evaluate(positions.col(3)));
    double largest = 0.0;
    for (int s = 1; s <= 300; ++s) {
        const Eigen::Vector2d c = positions.col(3) + (positions.col(6) - positions.col(3)) * (s / 300.0);
        const Pose p = encoding.decode(alignedRbf.evaluate(c));
        largest = std::max(largest, angle(p.rotations[0], previous.rotations[0]));
        previous = p;
    }
    QVERIFY2(largest < 0.05, std::to_string(largest).c_str());

    // The alignment tree: every target after the one it aligns with.
    std::vector<int> order;
    const std::vector<int> parent = PoseEncoding::alignmentParents(positions, &order);
    QCOMPARE(static_cast<int>(order.size()), n);
    QCOMPARE(parent[0], -1);
    for (int i = 1; i < n; ++i) {
        const auto at = [&](int t) { return std::find(order.begin(), order.end(), t) - order.begin(); };
        QVERIFY(parent[size_t(i)] >= 0 && at(parent[size_t(i)]) < at(i));
    }
    // Positions that do not match the poses: each aligned with the reference.
    QCOMPARE(encoding.encodeTargets(poses, Eigen::MatrixXd(2, 3)), plain);
}

void TestPoseEncoding::alignmentTreeIsPrims_data()
{
    QTest::addColumn<int>("dims");
    QTest::addColumn<int>("count");
    for (int dims : {2, 3})
        for (int count : {1, 2, 3, 9, 10, 64, 700, 3000})
            QTest::addRow("%dD, %d", dims, count) << dims << count;
}

void TestPoseEncoding::alignmentTreeIsPrims()
{
    QFETCH(int, dims);
    QFETCH(int, count);
    for (uint64_t seed : {1u, 2u}) {
        const Eigen::MatrixXd positions = randomPositions(dims, count, seed + 10u * count);
        std::vector<int> order;
        const std::vector<int> parent = PoseEncoding::alignmentParents(positions, &order);
        QCOMPARE(parent, densePrimParents(positions));
        QVERIFY(isOrderOf(parent, order));
        // The pieces of the search are the problem's, never the machine's.
        std::vector<int> oneThreadOrder;
        runtime::ThreadLimit one(1);
        QCOMPARE(PoseEncoding::alignmentParents(positions, &oneThreadOrder), parent);
        QCOMPARE(oneThreadOrder, order);
    }
}

void TestPoseEncoding::alignmentTreeOnClips()
{
    // Layouts a control space gets from a clip: a hand's path in 3D (as a
    // joint-path embedding places it) and the 2D PCA of the poses.
    QFETCH(QString, clip);
    const Motion& motion = clipNamed(clip);
    const int frames = std::min(motion.frameCount(), 2500);
    const std::vector<Eigen::Vector3d> world = forwardKinematicsAll(motion);
    const int points = motion.skeleton().pointCount();
    const int hand = std::max(0, motion.skeleton().roleJoint(JointRole::LeftHand));
    Eigen::MatrixXd path(3, frames);
    for (int f = 0; f < frames; ++f)
        path.col(f) = world[static_cast<size_t>(f) * points + hand];
    const Eigen::MatrixXd pca = pcaProject(poseFeatureMatrix(motion, PoseMetric::Positional, 0, frames), 2);
    for (const Eigen::MatrixXd* positions : std::array<const Eigen::MatrixXd*, 2>{&path, &pca}) {
        std::vector<int> order;
        const std::vector<int> parent = PoseEncoding::alignmentParents(*positions, &order);
        QCOMPARE(parent, densePrimParents(*positions, true));
        QCOMPARE(parent, densePrimParents(*positions));
        QVERIFY(isOrderOf(parent, order));
    }
}

void TestPoseEncoding::alignmentTreeBreaksTies()
{
    // A grid has equal links everywhere, and repeated positions links of
    // length zero: the tree is the one the documented order picks, and the
    // same however often it is built.
    Eigen::MatrixXd grid(2, 12 * 12 + 20);
    for (int i = 0; i < 144; ++i)
        grid.col(i) << i % 12, i / 12;
    for (int i = 0; i < 20; ++i)
        grid.col(144 + i) = grid.col((37 * i) % 144);
    std::vector<int> order;
    const std::vector<int> parent = PoseEncoding::alignmentParents(grid, &order);
    QCOMPARE(parent, densePrimParents(grid, true));
    QVERIFY(isOrderOf(parent, order));
    // Ties aside it is a minimum spanning tree: as long as Prim's, in total.
    auto length = [&](const std::vector<int>& p) {
        double sum = 0.0;
        for (size_t i = 0; i < p.size(); ++i)
            if (p[i] >= 0)
                sum += (grid.col(static_cast<Eigen::Index>(i)) - grid.col(p[i])).norm();
        return sum;
    };
    QCOMPARE(length(parent), length(densePrimParents(grid)));
}

void TestPoseEncoding::alignmentTreeSkipsNonFinite()
{
    Eigen::MatrixXd positions = randomPositions(3, 50, 7);
    positions(1, 5) = std::numeric_limits<double>::quiet_NaN();
    positions(0, 9) = std::numeric_limits<double>::infinity();
    std::vector<int> order;
    const std::vector<int> parent = PoseEncoding::alignmentParents(positions, &order);
    QVERIFY(isOrderOf(parent, order));
    QCOMPARE(parent[5], -1);
    QCOMPARE(parent[9], -1);
    QCOMPARE(static_cast<int>(std::count(parent.begin(), parent.end(), -1)), 3);  // and target 0
    QVERIFY(std::find(parent.begin(), parent.end(), 5) == parent.end());
    QVERIFY(std::find(parent.begin(), parent.end(), 9) == parent.end());
    QCOMPARE(parent, densePrimParents(positions));
    QVERIFY(PoseEncoding::alignmentParents(Eigen::MatrixXd(3, 0)).empty());
}

QTEST_GUILESS_MAIN(TestPoseEncoding)
#include "test_poseencoding.moc"
