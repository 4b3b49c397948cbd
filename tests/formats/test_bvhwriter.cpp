#include <formats/bvhreader.h>
#include <formats/bvhwriter.h>
#include <motion/forwardkinematics.h>
#include <motion/rotation.h>

#include "testdata.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <sstream>

using namespace kinema;

namespace {

// The rotation channels of every frame line of a BVH text, by channel index.
std::vector<std::vector<double>> writtenRotationCurves(const std::string& text, const Skeleton& skeleton)
{
    std::vector<int> rotationColumns;
    int column = 0;
    for (const Joint& joint : skeleton.joints()) {
        for (Channel c : joint.channels) {
            if (!isPositionChannel(c))
                rotationColumns.push_back(column);
            ++column;
        }
    }
    std::vector<std::vector<double>> curves(rotationColumns.size());
    std::istringstream in(text.substr(text.find('\n', text.find("Frame Time:")) + 1));
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream values(line);
        std::vector<double> row;
        for (double v; values >> v;)
            row.push_back(v);
        for (size_t i = 0; i < rotationColumns.size(); ++i)
            curves[i].push_back(row.at(rotationColumns[i]));
    }
    return curves;
}

double rotationGap(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return angularDistance(a.normalized(), b.normalized());
}

}  // namespace

class TestBvhWriter : public QObject {
    Q_OBJECT

private slots:
    void roundTripKeepsEverything_data();
    void roundTripKeepsEverything();
    void eulerCurvesStayContinuous_data();
    void eulerCurvesStayContinuous();
    void unwrapsAcrossTheHalfTurn();
    void keepsUnusualLayouts();
    void jointWithoutChannelsKeepsItsMotion();
    void decimalsOption();
    void writeFileAndReadBack();
    void unwritablePathIsAnIoError();
};

void TestBvhWriter::roundTripKeepsEverything_data()
{
    QTest::addColumn<QString>("file");
    for (const char* clip : test::kAllClips)
        QTest::newRow(clip) << clip;
}

void TestBvhWriter::roundTripKeepsEverything()
{
    QFETCH(QString, file);
    const Motion original = test::loadClip(file.toUtf8().constData());
    const std::string text = BvhWriter::toText(original);
    const Motion copy = BvhReader::readText(text, "copy.bvh");

    const Skeleton& a = original.skeleton();
    const Skeleton& b = copy.skeleton();
    QCOMPARE(b.jointCount(), a.jointCount());
    QCOMPARE(b.endSiteCount(), a.endSiteCount());
    QCOMPARE(copy.frameCount(), original.frameCount());
    QCOMPARE(copy.frameTime(), original.frameTime());  // exact: written shortest round-trip
    for (int j = 0; j < a.jointCount(); ++j) {
        QCOMPARE(b.joint(j).name, a.joint(j).name);
        QCOMPARE(b.joint(j).parent, a.joint(j).parent);
        QCOMPARE(b.joint(j).channels, a.joint(j).channels);
        QCOMPARE(b.joint(j).rotationOrder, a.joint(j).rotationOrder);
        QVERIFY(b.joint(j).offset == a.joint(j).offset);  // exact as well
    }
    for (int e = 0; e < a.endSiteCount(); ++e) {
        QCOMPARE(b.endSites()[e].parent, a.endSites()[e].parent);
        QVERIFY(b.endSites()[e].offset == a.endSites()[e].offset);
    }

    // Six decimals of a degree: local rotations within 1e-7 rad, world
    // positions of every joint and end site within 1e-6 of the skeleton's size.
    double worstRotation = 0.0;
    for (size_t i = 0; i < original.rotations().size(); ++i)
        worstRotation = std::max(worstRotation, rotationGap(original.rotations()[i], copy.rotations()[i]));
    QVERIFY2(worstRotation < 1e-7, qPrintable(QString::number(worstRotation)));

    const std::vector<Eigen::Vector3d> before = forwardKinematicsAll(original);
    const std::vector<Eigen::Vector3d> after = forwardKinematicsAll(copy);
    QCOMPARE(after.size(), before.size());
    double worstPosition = 0.0, extent = 0.0;
    for (size_t i = 0; i < before.size(); ++i) {
        worstPosition = std::max(worstPosition, (before[i] - after[i]).norm());
        extent = std::max(extent, before[i].cwiseAbs().maxCoeff());
    }
    QVERIFY2(worstPosition <= 1e-6 * extent, qPrintable(QString("%1 of %2").arg(worstPosition).arg(extent)));

    // Writing what was read back gives the same text: nothing drifts.
    QCOMPARE(BvhWriter::toText(copy), text);
}

void TestBvhWriter::eulerCurvesStayContinuous_data()
{
    roundTripKeepsEverything_data();
}

void TestBvhWriter::eulerCurvesStayContinuous()
{
    QFETCH(QString, file);
    const Motion motion = test::loadClip(file.toUtf8().constData());
    const auto curves = writtenRotationCurves(BvhWriter::toText(motion), motion.skeleton());
    // 120 fps capture turns no joint by half a turn between two frames; a
    // wrap or a switch to the other Euler solution would jump by 180 or more.
    double worst = 0.0;
    for (const auto& curve : curves) {
        QCOMPARE(int(curve.size()), motion.frameCount());
        for (size_t f = 1; f < curve.size(); ++f)
            worst = std::max(worst, std::abs(curve[f] - curve[f - 1]));
    }
    QVERIFY2(worst < 180.0, qPrintable(QString("largest step %1 degrees").arg(worst)));
}

void TestBvhWriter::unwrapsAcrossTheHalfTurn()
{
    // A root spinning about Y past 180 degrees: the file keeps counting up
    // (170, 190, 210, ...) instead of jumping to -170.
    Skeleton skeleton;
    Joint root;
    root.name = "spin";
    root.channels = {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
    skeleton.addJoint(root);
    Motion motion(skeleton, 40, 0.1);
    for (int f = 0; f < 40; ++f)
        motion.rotation(f, 0) = quaternionFromEuler({5.0, 20.0 * f, 0.0}, RotationOrder::ZYX);
    const auto curves = writtenRotationCurves(BvhWriter::toText(motion), motion.skeleton());
    QCOMPARE(curves.size(), size_t(3));
    const std::vector<double>& y = curves[1];
    for (int f = 0; f < 40; ++f)
        QVERIFY2(std::abs(y[f] - 20.0 * f) < 1e-6, qPrintable(QString("frame %1: %2").arg(f).arg(y[f])));
    for (int f = 0; f < 40; ++f)
        QVERIFY(std::abs(curves[2][f] - 5.0) < 1e-6 && std::abs(curves[0][f]) < 1e-6);
}

void TestBvhWriter::keepsUnusualLayouts()
{
    // Position channels on a child, a partial rotation layout, an XZY order,
    // channels interleaved, and a joint with no channels at all.
    const std::string text = "HIERARCHY\nROOT base\n{\n\tOFFSET 1 2 3\n\tCHANNELS 4 Xrotation Zposition Zrotation "
                             "Yrotation\n\tJOINT slider\n\t{\n\t\tOFFSET 10 20 30\n\t\tCHANNELS 2 Yposition Xrotation\n"
                             "\t\tJOINT fixed\n\t\t{\n\t\t\tOFFSET 0 5 0\n\t\t\tCHANNELS 0\n\t\t\tEnd Site\n\t\t\t{\n"
                             "\t\t\t\tOFFSET 0 1 0\n\t\t\t}\n\t\t}\n\t}\n}\nMOTION\nFrames: 3\nFrame Time: 0.25\n"
                             "10 1 20 30 -4 45\n-10 2 -20 30 2.5 0\n0 3 0 0 0 -45\n";
    const Motion motion = BvhReader::readText(text, "layouts.bvh");
    QCOMPARE(motion.skeleton().joint(0).rotationOrder, RotationOrder::XZY);
    const std::string written = BvhWriter::toText(motion);
    QVERIFY(written.find("CHANNELS 4 Xrotation Zposition Zrotation Yrotation") != std::string::npos);
    QVERIFY(written.find("CHANNELS 2 Yposition Xrotation") != std::string::npos);
    QVERIFY(written.find("CHANNELS 0") != std::string::npos);
    QVERIFY(written.find("10.000000 1.000000 20.000000 30.000000 -4.000000 45.000000\n") != std::string::npos);
    const Motion copy = BvhReader::readText(written, "copy.bvh");
    for (int f = 0; f < 3; ++f) {
        for (int j = 0; j < 3; ++j) {
            QVERIFY(rotationGap(copy.rotation(f, j), motion.rotation(f, j)) < 1e-9);
            QVERIFY((copy.localTranslation(f, j) - motion.localTranslation(f, j)).norm() < 1e-9);
        }
    }
    QCOMPARE(copy.localTranslation(1, 1), Eigen::Vector3d(10, 2.5, 30));
}

void TestBvhWriter::jointWithoutChannelsKeepsItsMotion()
{
    // A motion built elsewhere (an importer) may leave a joint's layout empty
    // while still rotating it: the writer adds rotation channels rather than
    // dropping the motion.
    Skeleton skeleton;
    Joint root;
    root.name = "root";
    root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    skeleton.addJoint(root);
    Joint child;
    child.name = "child";
    child.parent = 0;
    child.offset = {0, 1, 0};
    skeleton.addJoint(child);
    Motion motion(skeleton, 2, 1.0 / 30);
    motion.rotation(1, 1) = quaternionFromEuler({0, 0, 30}, skeleton.joint(1).rotationOrder);
    const Motion copy = BvhReader::readText(BvhWriter::toText(motion), "copy.bvh");
    QCOMPARE(copy.skeleton().joint(1).channels.size(), size_t(3));
    QVERIFY(rotationGap(copy.rotation(1, 1), motion.rotation(1, 1)) < 1e-9);
    QCOMPARE(copy.skeleton().joint(0).channels.size(), size_t(3));  // the root had none to add
}

void TestBvhWriter::decimalsOption()
{
    const Motion motion = test::loadClip("walk_cmu_05_01.bvh");
    BvhWriter::Options options;
    options.decimals = 2;
    const std::string text = BvhWriter::toText(motion, options);
    const std::string firstFrame = text.substr(text.find('\n', text.find("Frame Time:")) + 1, 40);
    QVERIFY2(firstFrame.rfind("1.01 16.52 -34.82 0.00 0.00 0.00", 0) == 0, firstFrame.c_str());
    QVERIFY(text.find("-0.00") == std::string::npos);  // no negative zeros
    QVERIFY(text.size() < BvhWriter::toText(motion).size());
}

void TestBvhWriter::writeFileAndReadBack()
{
    QTemporaryDir dir;
    const std::string path = dir.path().toStdString() + "/dance.bvh";
    const Motion motion = test::loadClip("dance_cmu_05_02.bvh");
    BvhWriter::writeFile(motion, path);
    const Motion copy = BvhReader::readFile(path);
    QCOMPARE(copy.frameCount(), motion.frameCount());
    QCOMPARE(copy.skeleton().channelCount(), motion.skeleton().channelCount());
    QVERIFY((copy.rootTranslation(700) - motion.rootTranslation(700)).norm() < 1e-6);
}

void TestBvhWriter::unwritablePathIsAnIoError()
{
    QTemporaryDir dir;
    const std::string path = dir.path().toStdString() + "/no/such/folder/out.bvh";
    try {
        BvhWriter::writeFile(test::loadClip("walk_cmu_05_01.bvh"), path);
        QFAIL("no error");
    } catch (const FormatError& e) {
        QCOMPARE(e.kind(), FormatError::Kind::Io);
        QCOMPARE(e.file(), path);
    }
}

QTEST_APPLESS_MAIN(TestBvhWriter)
#include "test_bvhwriter.moc"
