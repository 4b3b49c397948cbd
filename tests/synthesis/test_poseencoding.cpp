#include "testdata.h"

#include <synthesis/poseencoding.h>
#include <synthesis/rbfinterpolator.h>

#include <QTest>

#include <cmath>
#include <map>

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

QTEST_GUILESS_MAIN(TestPoseEncoding)
#include "test_poseencoding.moc"
