#include <formats/rolemapfile.h>
#include <motion/jointroles.h>

#include "testdata.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace kinema;

class TestRoleMapFile : public QObject {
    Q_OBJECT

private slots:
    void appliesMap_data();
    void appliesMap();
    void refusesBadMaps_data();
    void refusesBadMaps();
    void missingJointChangesNothing();
    void readsFile();
    void missingFile();
};

void TestRoleMapFile::appliesMap_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("role");
    QTest::addColumn<QString>("joint");
    // The CMU rig's "LeftHand" is the wrist; a user who wants the finger base as the hand says so.
    QTest::newRow("override hand") << "walk_cmu_05_01.bvh" << QByteArray(R"({"left-hand": "LeftFingerBase"})")
                                   << "left-hand"
                                   << "LeftFingerBase";
    QTest::newRow("spine to chest") << "walk_cmu_131_01_3dsmax.bvh"
                                    << QByteArray("{\n  \"spine\": \"Chest2\",\n  \"pelvis\": \"Hips\"\n}") << "spine"
                                    << "Chest2";
    QTest::newRow("dotted names") << "runleap_cmu_49_04_makehuman.bvh" << QByteArray(R"({"head": "eye.l"})") << "head"
                                  << "eye.l";
    QTest::newRow("loose role spelling") << "walk_cmu_05_01.bvh" << QByteArray(R"({"Right_Foot": "RightToeBase"})")
                                         << "right-foot"
                                         << "RightToeBase";
    QTest::newRow("joint case differs") << "walk_cmu_05_01.bvh" << QByteArray(R"({"neck": "neck1"})") << "neck"
                                        << "Neck1";
    QTest::newRow("empty map") << "walk_cmu_05_01.bvh" << QByteArray("{}") << "pelvis"
                               << "Hips";
}

void TestRoleMapFile::appliesMap()
{
    QFETCH(QString, clip);
    QFETCH(QByteArray, json);
    QFETCH(QString, role);
    QFETCH(QString, joint);
    Motion motion = test::loadClip(clip.toUtf8().constData());
    const Skeleton before = motion.skeleton();
    const RoleMapFile::RoleMap map = RoleMapFile::parse(json.toStdString(), "map.json");
    RoleMapFile::apply(motion.skeleton(), map, "map.json");
    const auto r = jointRoleFromName(role.toStdString());
    QVERIFY(r.has_value());
    QCOMPARE(motion.skeleton().roleJoint(*r), motion.skeleton().findJoint(joint.toStdString()));
    // Roles the map does not name keep what detection found.
    for (int i = 0; i < kJointRoleCount; ++i) {
        const auto other = static_cast<JointRole>(i);
        if (!map.count(other))
            QCOMPARE(motion.skeleton().roleJoint(other), before.roleJoint(other));
    }
}

void TestRoleMapFile::refusesBadMaps_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("message");
    QTest::newRow("syntax error on line 3")
        << QByteArray("{\n  \"pelvis\": \"Hips\",\n  \"head\" \"Head\"\n}") << 3 << "not valid JSON";
    QTest::newRow("unterminated") << QByteArray("{\"pelvis\": \"Hips\"") << 1 << "not valid JSON";
    QTest::newRow("empty file") << QByteArray("") << 1 << "not valid JSON";
    QTest::newRow("array") << QByteArray("[\"Hips\"]") << 1 << "JSON object";
    QTest::newRow("unknown role on line 3")
        << QByteArray("{\n  \"pelvis\": \"Hips\",\n  \"tail\": \"Tail1\"\n}") << 3 << "unknown role \"tail\"";
    QTest::newRow("role list in message") << QByteArray("{\"hand\": \"LeftHand\"}") << 1 << "left-hand, right-hand";
    QTest::newRow("number value") << QByteArray("{\n\"pelvis\": 3}") << 2 << "must be a string";
    QTest::newRow("empty joint name") << QByteArray("{\"pelvis\": \"\"}") << 1 << "is empty";
}

void TestRoleMapFile::refusesBadMaps()
{
    QFETCH(QByteArray, json);
    QFETCH(int, line);
    QFETCH(QString, message);
    try {
        RoleMapFile::parse(json.toStdString(), "roles.json");
        QFAIL("a bad role map was accepted");
    } catch (const FormatError& error) {
        qInfo("%s", error.what());
        QCOMPARE(error.kind(), FormatError::Kind::BadInput);
        QCOMPARE(QString::fromStdString(error.file()), QString("roles.json"));
        QCOMPARE(error.line(), line);
        QVERIFY2(QString(error.what()).contains(message), error.what());
    }
}

void TestRoleMapFile::missingJointChangesNothing()
{
    Motion motion = test::loadClip("walk_cmu_05_01.bvh");
    const Skeleton before = motion.skeleton();
    const auto map = RoleMapFile::parse(R"({"pelvis": "LowerBack", "left-hand": "LeftWrist", "head": "Skull"})", "m");
    try {
        RoleMapFile::apply(motion.skeleton(), map, "m");
        QFAIL("a map naming missing joints was applied");
    } catch (const FormatError& error) {
        qInfo("%s", error.what());
        QVERIFY(QString(error.what()).contains("\"LeftWrist\" (left-hand)"));
        QVERIFY(QString(error.what()).contains("\"Skull\" (head)"));
        QVERIFY(!QString(error.what()).contains("LowerBack"));
    }
    for (int i = 0; i < kJointRoleCount; ++i)
        QCOMPARE(motion.skeleton().roleJoint(static_cast<JointRole>(i)), before.roleJoint(static_cast<JointRole>(i)));
}

void TestRoleMapFile::readsFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath("roles.json");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(
        "{\n  \"pelvis\": \"Hips\",\n  \"left-hand\": \"LeftFingerBase\",\n  \"right-hand\": \"RightFingerBase\"\n}\n");
    file.close();
    Motion motion = test::loadClip("dance_cmu_05_02.bvh");
    RoleMapFile::applyFile(motion.skeleton(), path.toStdString());
    QCOMPARE(motion.skeleton().roleJoint(JointRole::LeftHand), motion.skeleton().findJoint("LeftFingerBase"));
    QCOMPARE(motion.skeleton().roleJoint(JointRole::RightHand), motion.skeleton().findJoint("RightFingerBase"));
    QCOMPARE(motion.skeleton().roleJoint(JointRole::Pelvis), 0);

    // A file with a bad line reports that file and line.
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write("{\n  \"pelvis\": \"Hips\",\n  \"left-hand\": LeftFingerBase\n}\n");
    file.close();
    try {
        RoleMapFile::read(path.toStdString());
        QFAIL("bad JSON accepted");
    } catch (const FormatError& error) {
        QCOMPARE(QString::fromStdString(error.file()), path);
        QCOMPARE(error.line(), 3);
    }
}

void TestRoleMapFile::missingFile()
{
    try {
        RoleMapFile::read("/nonexistent-kinema/roles.json");
        QFAIL("read a missing file");
    } catch (const FormatError& error) {
        QCOMPARE(error.kind(), FormatError::Kind::Io);
        QVERIFY(QString(error.what()).contains("roles.json"));
    }
}

QTEST_APPLESS_MAIN(TestRoleMapFile)
#include "test_rolemapfile.moc"
