#include <formats/assimpimporter.h>
#include <formats/bvhreader.h>
#include <formats/bvhwriter.h>
#include <formats/gltfexporter.h>
#include <motion/forwardkinematics.h>

#include "testdata.h"

#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace kinema;

namespace {

// Long clips are cut to keep the test fast under the sanitizers; the cut keeps
// thousands of frames of real motion.
constexpr int kMaxFrames = 1500;

Motion clip(const char* file)
{
    Motion motion = test::loadClip(file);
    return motion.frameCount() > kMaxFrames ? motion.slice(0, kMaxFrames) : motion;
}

// Largest world distance of any joint or end site over all frames, joints
// matched by index (the skeletons must have the same layout).
double maxWorldError(const Motion& a, const Motion& b)
{
    const auto pa = forwardKinematicsAll(a);
    const auto pb = forwardKinematicsAll(b);
    double worst = 0.0;
    for (size_t i = 0; i < pa.size() && i < pb.size(); ++i)
        worst = std::max(worst, (pa[i] - pb[i]).norm());
    return worst;
}

// The extent of the animated figure: the scale the tolerances refer to (the
// iClone rest pose is not upright, so its rest height is a poor yardstick).
double animatedExtent(const Motion& motion)
{
    const auto positions = forwardKinematicsRange(motion, 0, std::min(motion.frameCount(), 50));
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    const int points = motion.skeleton().pointCount();
    for (int i = 0; i < points; ++i) {
        lo = lo.cwiseMin(positions[i]);
        hi = hi.cwiseMax(positions[i]);
    }
    return (hi - lo).maxCoeff();
}

void compareLayout(const Motion& original, const Motion& back)
{
    QCOMPARE(back.jointCount(), original.jointCount());
    QCOMPARE(back.skeleton().endSiteCount(), original.skeleton().endSiteCount());
    QCOMPARE(back.frameCount(), original.frameCount());
    QVERIFY2(std::abs(back.frameTime() - original.frameTime()) <= 1e-6 * original.frameTime(),
             qPrintable(QString("frame time %1 vs %2").arg(back.frameTime()).arg(original.frameTime())));
    for (int j = 0; j < original.jointCount(); ++j) {
        QCOMPARE(QString::fromStdString(back.skeleton().joint(j).name),
                 QString::fromStdString(original.skeleton().joint(j).name));
        QCOMPARE(back.skeleton().joint(j).parent, original.skeleton().joint(j).parent);
    }
    for (int e = 0; e < original.skeleton().endSiteCount(); ++e)
        QCOMPARE(back.skeleton().endSites()[e].parent, original.skeleton().endSites()[e].parent);
}

} // namespace

class TestGltfExporter : public QObject {
    Q_OBJECT

private slots:
    void roundTripGlb_data();
    void roundTripGlb();
    void roundTripGltfFile();
    void keepsHeightAndRoles();
    void uniqueNames();
    void translatedChildJoint();
    void refusesBadMotion_data();
    void refusesBadMotion();
    void reportsIoErrors();
};

void TestGltfExporter::roundTripGlb_data()
{
    QTest::addColumn<QString>("file");
    for (const char* file : test::kAllClips)
        QTest::newRow(file) << QString(file);
}

// BVH -> GLB -> Motion -> BVH: every joint and end site of every frame stays in place.
void TestGltfExporter::roundTripGlb()
{
    QFETCH(QString, file);
    const Motion original = clip(file.toUtf8().constData());
    const std::vector<std::uint8_t> glb = GltfExporter::toGlb(original);
    QVERIFY(glb.size() > 12);
    QCOMPARE(QByteArray(reinterpret_cast<const char*>(glb.data()), 4), QByteArray("glTF"));

    const Motion back = AssimpImporter::readData(glb.data(), glb.size(), "glb", file.toStdString());
    compareLayout(original, back);
    const double scale = animatedExtent(original);
    const double glbError = maxWorldError(original, back);
    qInfo("%s: %d frames, max world error after GLB %.3g (%.2g of the figure)", qPrintable(file), original.frameCount(),
          glbError, glbError / scale);
    QVERIFY2(glbError <= 1e-4 * scale, qPrintable(QString("error %1, figure %2").arg(glbError).arg(scale)));

    // The imported motion is a plain BVH skeleton: the root and any other
    // translated joint have position channels, everything else ZYX rotations.
    QVERIFY(back.skeleton().joint(0).translationSlot >= 0);
    for (const Joint& joint : back.skeleton().joints())
        QCOMPARE(joint.rotationOrder, RotationOrder::ZYX);

    const Motion bvh = BvhReader::readText(BvhWriter::toText(back), file.toStdString() + " (written)");
    compareLayout(original, bvh);
    const double bvhError = maxWorldError(original, bvh);
    QVERIFY2(bvhError <= 1e-4 * scale, qPrintable(QString("error %1, figure %2").arg(bvhError).arg(scale)));
}

void TestGltfExporter::roundTripGltfFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const Motion original = clip("runleap_cmu_49_04_makehuman.bvh");
    const std::string path = dir.filePath("runleap.gltf").toStdString();
    GltfExporter::writeFile(original, path);
    QVERIFY(QFileInfo::exists(dir.filePath("runleap.gltf")));
    QVERIFY(QFileInfo::exists(dir.filePath("runleap.bin")));
    const Motion back = AssimpImporter::readFile(path);
    compareLayout(original, back);
    QVERIFY(maxWorldError(original, back) <= 1e-4 * animatedExtent(original));
    // Dotted and "__" helper names of the MakeHuman rig survive the trip.
    QVERIFY(back.skeleton().findJoint("eye.l") >= 0);
    QVERIFY(back.skeleton().findJoint("finger2-1.r") >= 0);
}

void TestGltfExporter::keepsHeightAndRoles()
{
    const Motion original = clip("walk_cmu_131_01_3dsmax.bvh");
    const std::vector<std::uint8_t> glb = GltfExporter::toGlb(original);
    const Motion back = AssimpImporter::readData(glb.data(), glb.size(), "glb", "3dsmax");
    QVERIFY(std::abs(back.skeleton().height() - original.skeleton().height()) < 1e-4 * original.skeleton().height());
    for (int r = 0; r < kJointRoleCount; ++r) {
        const auto role = static_cast<JointRole>(r);
        QCOMPARE(back.skeleton().roleJoint(role), original.skeleton().roleJoint(role));
    }
    QVERIFY(back.skeleton().hasRole(JointRole::LeftHand));
}

void TestGltfExporter::uniqueNames()
{
    Skeleton skeleton;
    skeleton.addJoint(Joint{"A",
                            -1,
                            {0, 0, 0},
                            {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation,
                             Channel::Yrotation, Channel::Xrotation}});
    skeleton.addJoint(Joint{"A", 0, {0, 1, 0}, {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}});
    skeleton.addJoint(Joint{"", 1, {0, 1, 0}, {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}});
    skeleton.addEndSite(EndSite{2, {0, 0.5, 0}});
    Motion motion(skeleton, 3, 0.1);
    for (int f = 0; f < 3; ++f) {
        motion.setLocalTranslation(f, 0, Eigen::Vector3d(f, 1, 0));
        motion.rotation(f, 1) = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * f, Eigen::Vector3d::UnitZ()));
    }
    const std::vector<std::uint8_t> glb = GltfExporter::toGlb(motion);
    const Motion back = AssimpImporter::readData(glb.data(), glb.size(), "glb", "names");
    QCOMPARE(back.jointCount(), 3);
    QCOMPARE(QString::fromStdString(back.skeleton().joint(0).name), QString("A"));
    QCOMPARE(QString::fromStdString(back.skeleton().joint(1).name), QString("A_2"));
    QCOMPARE(QString::fromStdString(back.skeleton().joint(2).name), QString("joint2"));
    QVERIFY(maxWorldError(motion, back) < 1e-5);
}

// A joint below the root with position channels (a prop bone, a stretchy
// spine) comes back translated; joints whose translation never changes do not.
void TestGltfExporter::translatedChildJoint()
{
    const std::vector<Channel> six = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                      Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    const std::vector<Channel> three = {Channel::Yrotation, Channel::Xrotation, Channel::Zrotation};
    // Depth-first order, as every BVH has it and as the import produces it.
    Skeleton skeleton;
    skeleton.addJoint(Joint{"Root", -1, {0, 0, 0}, six});
    skeleton.addJoint(Joint{"Slider", 0, {0, 1, 0}, six});
    skeleton.addJoint(Joint{"Tip", 1, {0, 0.5, 0}, three});
    skeleton.addJoint(Joint{"Still", 0, {0.5, 0, 0}, six}); // position channels that never change
    skeleton.addEndSite(EndSite{2, {0, 0.25, 0}});
    skeleton.addEndSite(EndSite{3, {0.1, 0, 0}});
    Motion motion(skeleton, 20, 1.0 / 60.0);
    for (int f = 0; f < 20; ++f) {
        motion.setLocalTranslation(f, 0, Eigen::Vector3d(0.01 * f, 0, 0));
        motion.setLocalTranslation(f, 1, Eigen::Vector3d(0, 1 + 0.05 * f, 0));
        motion.setLocalTranslation(f, 3, Eigen::Vector3d(0.5, 0, 0));
        motion.rotation(f, 1) = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * f, Eigen::Vector3d::UnitX()));
        motion.rotation(f, 2) = Eigen::Quaterniond(Eigen::AngleAxisd(-0.2 * f, Eigen::Vector3d::UnitY()));
    }
    const std::vector<std::uint8_t> glb = GltfExporter::toGlb(motion);
    const Motion back = AssimpImporter::readData(glb.data(), glb.size(), "glb", "slider");
    compareLayout(motion, back);
    QCOMPARE(back.skeleton().translatedJointCount(), 2);
    QVERIFY(back.skeleton().joint(1).translationSlot >= 0);
    QCOMPARE(back.skeleton().joint(3).translationSlot, -1);
    QVERIFY((back.skeleton().joint(3).offset - Eigen::Vector3d(0.5, 0, 0)).norm() < 1e-6);
    QCOMPARE(back.skeleton().joint(1).channels.size(), size_t(6));
    QVERIFY(maxWorldError(motion, back) < 1e-5);
}

void TestGltfExporter::refusesBadMotion_data()
{
    QTest::addColumn<int>("defect");
    QTest::addColumn<QString>("message");
    QTest::newRow("no frames") << 0 << "without frames";
    QTest::newRow("no joints") << 1 << "no joints";
    QTest::newRow("NaN rotation") << 2 << "rotation";
    QTest::newRow("infinite translation") << 3 << "translation";
    QTest::newRow("zero frame time") << 4 << "frame time";
}

void TestGltfExporter::refusesBadMotion()
{
    QFETCH(int, defect);
    QFETCH(QString, message);
    Motion motion = clip("walk_cmu_05_01.bvh").slice(0, 10);
    switch (defect) {
    case 0:
        motion = motion.slice(0, 0);
        break;
    case 1:
        motion = Motion(Skeleton{}, 3, 0.1);
        break;
    case 2:
        motion.rotation(4, 7).coeffs().setConstant(NAN);
        break;
    case 3:
        motion.setLocalTranslation(2, 0, Eigen::Vector3d(INFINITY, 0, 0));
        break;
    case 4:
        motion.setFrameTime(0.0);
        break;
    }
    try {
        GltfExporter::toGlb(motion);
        QFAIL("a bad motion was exported");
    } catch (const FormatError& error) {
        QCOMPARE(error.kind(), FormatError::Kind::BadInput);
        QVERIFY2(QString(error.what()).contains(message), error.what());
    }
}

void TestGltfExporter::reportsIoErrors()
{
    const Motion motion = clip("walk_cmu_05_01.bvh").slice(0, 5);
    try {
        GltfExporter::writeFile(motion, "/nonexistent-kinema-dir/sub/out.glb");
        QFAIL("wrote into a missing directory");
    } catch (const FormatError& error) {
        QCOMPARE(error.kind(), FormatError::Kind::Io);
        QVERIFY(QString(error.what()).contains("out.glb"));
    }
    try {
        GltfExporter::writeFile(motion, "/tmp/out.fbx");
        QFAIL("wrote an FBX file");
    } catch (const FormatError& error) {
        QCOMPARE(error.kind(), FormatError::Kind::BadInput);
        QVERIFY(QString(error.what()).contains(".glb"));
    }
}

QTEST_APPLESS_MAIN(TestGltfExporter)
#include "test_gltfexporter.moc"
