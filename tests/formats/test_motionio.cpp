#include <formats/motionio.h>
#include <motion/forwardkinematics.h>

#include "testdata.h"

#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

using namespace kinema;

namespace {

double maxWorldError(const Motion& a, const Motion& b)
{
    const auto pa = forwardKinematicsAll(a);
    const auto pb = forwardKinematicsAll(b);
    double worst = pa.size() == pb.size() ? 0.0 : INFINITY;
    for (size_t i = 0; i < pa.size() && i < pb.size(); ++i)
        worst = std::max(worst, (pa[i] - pb[i]).norm());
    return worst;
}

} // namespace

class TestMotionIo : public QObject {
    Q_OBJECT

private slots:
    void formatNames_data();
    void formatNames();
    void readsEveryFormat_data();
    void readsEveryFormat();
    void writesAndReadsBack_data();
    void writesAndReadsBack();
    void convertsToBvh_data();
    void convertsToBvh();
    void refuses_data();
    void refuses();
};

void TestMotionIo::formatNames_data()
{
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("format");
    QTest::addColumn<bool>("readable");
    QTest::addColumn<bool>("writable");
    QTest::newRow("bvh") << "clips/walk.bvh"
                         << "bvh" << true << true;
    QTest::newRow("upper case") << "WALK.BVH"
                                << "bvh" << true << true;
    QTest::newRow("mixed case glb") << "/a/b/take.GlB"
                                    << "glb" << true << true;
    QTest::newRow("gltf") << "take.gltf"
                          << "gltf" << true << true;
    QTest::newRow("fbx") << "rig.Fbx"
                         << "fbx" << true << false;
    QTest::newRow("dae") << "rig.dae"
                         << "dae" << true << false;
    QTest::newRow("obj") << "mesh.obj"
                         << "" << false << false;
    QTest::newRow("no extension") << "README"
                                  << "" << false << false;
    QTest::newRow("dot in folder only") << "takes.v2/walk"
                                        << "" << false << false;
    QTest::newRow("trailing dot") << "walk."
                                  << "" << false << false;
    QTest::newRow("double extension") << "walk.bvh.glb"
                                      << "glb" << true << true;
}

void TestMotionIo::formatNames()
{
    QFETCH(QString, path);
    QFETCH(QString, format);
    QFETCH(bool, readable);
    QFETCH(bool, writable);
    QCOMPARE(QString::fromStdString(formatName(path.toStdString())), format);
    QCOMPARE(canReadMotion(path.toStdString()), readable);
    QCOMPARE(canWriteMotion(path.toStdString()), writable);
}

void TestMotionIo::readsEveryFormat_data()
{
    QTest::addColumn<QString>("path");
    QTest::addColumn<int>("joints");
    QTest::addColumn<int>("frames");
    QTest::newRow("bvh") << QString::fromStdString(test::mocapPath("walk_cmu_05_01.bvh")) << 31 << 599;
    const QString fixture = QString::fromStdString(test::dataPath("interchange/walk_cmu_05_01_100_blender"));
    QTest::newRow("fbx") << fixture + ".fbx" << 31 << 100;
    QTest::newRow("dae") << fixture + ".dae" << 31 << 100;
    QTest::newRow("glb") << fixture + ".glb" << 31 << 100;
}

void TestMotionIo::readsEveryFormat()
{
    QFETCH(QString, path);
    QFETCH(int, joints);
    QFETCH(int, frames);
    const Motion motion = readMotion(path.toStdString());
    QCOMPARE(motion.jointCount(), joints);
    QCOMPARE(motion.frameCount(), frames);
    QVERIFY(motion.skeleton().hasRole(JointRole::Pelvis));
}

void TestMotionIo::writesAndReadsBack_data()
{
    QTest::addColumn<QString>("name");
    QTest::newRow("bvh") << "out.bvh";
    QTest::newRow("BVH upper case") << "OUT.BVH";
    QTest::newRow("glb") << "out.glb";
    QTest::newRow("GLB upper case") << "out.GLB";
    QTest::newRow("gltf") << "out.gltf";
}

void TestMotionIo::writesAndReadsBack()
{
    QFETCH(QString, name);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath(name).toStdString();
    const Motion original = test::loadClip("walk_cmu_131_01_3dsmax.bvh").slice(100, 200);
    writeMotion(original, path);
    QVERIFY(QFileInfo::exists(QString::fromStdString(path)));
    const Motion back = readMotion(path);
    QCOMPARE(back.jointCount(), original.jointCount());
    QCOMPARE(back.frameCount(), original.frameCount());
    QVERIFY(maxWorldError(original, back) < 1e-4 * original.skeleton().height());
}

void TestMotionIo::convertsToBvh_data()
{
    QTest::addColumn<QString>("extension");
    QTest::newRow("fbx") << "fbx";
    QTest::newRow("dae") << "dae";
    QTest::newRow("glb") << "glb";
}

// What `kinema-cli convert rig.fbx out.bvh` does: the BVH keeps the imported
// skeleton (rest rotations baked into the rotations) and its world positions.
void TestMotionIo::convertsToBvh()
{
    QFETCH(QString, extension);
    QTemporaryDir dir;
    const Motion imported =
        readMotion(test::dataPath("interchange/walk_cmu_05_01_100_blender.") + extension.toStdString());
    const std::string path = dir.filePath("converted.bvh").toStdString();
    writeMotion(imported, path);
    const Motion back = readMotion(path);
    QCOMPARE(back.jointCount(), imported.jointCount());
    QCOMPARE(back.skeleton().endSiteCount(), imported.skeleton().endSiteCount());
    QCOMPARE(back.frameCount(), imported.frameCount());
    QVERIFY(std::abs(back.frameTime() - imported.frameTime()) < 1e-6);
    // Six decimals in the file, on a figure up to 100x the BVH's size (FBX is in centimetres).
    QVERIFY2(maxWorldError(imported, back) < 1e-4 * imported.skeleton().height(),
             qPrintable(QString::number(maxWorldError(imported, back))));
}

void TestMotionIo::refuses_data()
{
    QTest::addColumn<bool>("write");
    QTest::addColumn<QString>("path");
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("message");
    const int bad = static_cast<int>(FormatError::Kind::BadInput);
    const int io = static_cast<int>(FormatError::Kind::Io);
    QTest::newRow("read obj") << false << "mesh.obj" << bad << ".bvh, .fbx, .gltf, .glb, .dae";
    QTest::newRow("read no extension") << false << "motion" << bad << "without an extension";
    QTest::newRow("read missing bvh") << false << "/nonexistent-kinema/walk.bvh" << io << "walk.bvh";
    QTest::newRow("read missing fbx") << false << "/nonexistent-kinema/walk.fbx" << io << "walk.fbx";
    QTest::newRow("write fbx") << true << "out.fbx" << bad << "FBX export does not read back";
    QTest::newRow("write dae") << true << "out.DAE" << bad << "Collada";
    QTest::newRow("write obj") << true << "out.obj" << bad << ".bvh, .gltf, .glb";
    QTest::newRow("write into missing folder") << true << "/nonexistent-kinema/out.glb" << io << "out.glb";
}

void TestMotionIo::refuses()
{
    QFETCH(bool, write);
    QFETCH(QString, path);
    QFETCH(int, kind);
    QFETCH(QString, message);
    const Motion motion = test::loadClip("walk_cmu_05_01.bvh").slice(0, 5);
    try {
        if (write)
            writeMotion(motion, path.toStdString());
        else
            readMotion(path.toStdString());
        QFAIL("no FormatError");
    } catch (const FormatError& error) {
        qInfo("%s", error.what());
        QCOMPARE(static_cast<int>(error.kind()), kind);
        QVERIFY2(QString(error.what()).contains(message), error.what());
    }
}

QTEST_APPLESS_MAIN(TestMotionIo)
#include "test_motionio.moc"
