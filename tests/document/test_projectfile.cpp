#include "documenttestutil.h"
#include "testdata.h"

#include <document/document.h>
#include <document/documentcommand.h>
#include <document/projectfile.h>

#include <QCborArray>
#include <QCborValue>
#include <QDir>
#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <cstring>
#include <sys/resource.h>

using namespace kinema;
using kinema::test::sameBits;
using kinema::test::sameMotionBits;

namespace {

QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

bool writeAll(const QString& path, const QByteArray& data)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(data) == data.size();
}

void compareClips(const Clip& a, const Clip& b)
{
    QCOMPARE(b.name, a.name);
    QCOMPARE(b.sourcePath, a.sourcePath);
    const Skeleton& sa = a.motion.skeleton();
    const Skeleton& sb = b.motion.skeleton();
    QCOMPARE(sb.jointCount(), sa.jointCount());
    for (int j = 0; j < sa.jointCount(); ++j) {
        const Joint& ja = sa.joint(j);
        const Joint& jb = sb.joint(j);
        QCOMPARE(jb.name, ja.name);
        QCOMPARE(jb.parent, ja.parent);
        QVERIFY(sameBits(jb.offset, ja.offset));
        QVERIFY(jb.channels == ja.channels);
        QCOMPARE(jb.rotationOrder, ja.rotationOrder);
        QCOMPARE(jb.translationSlot, ja.translationSlot);
    }
    QCOMPARE(sb.endSiteCount(), sa.endSiteCount());
    for (int e = 0; e < sa.endSiteCount(); ++e) {
        QCOMPARE(sb.endSites()[e].parent, sa.endSites()[e].parent);
        QVERIFY(sameBits(sb.endSites()[e].offset, sa.endSites()[e].offset));
    }
    for (int r = 0; r < kJointRoleCount; ++r)
        QCOMPARE(sb.roleJoint(JointRole(r)), sa.roleJoint(JointRole(r)));
    const double ta = a.motion.frameTime(), tb = b.motion.frameTime();
    QVERIFY(std::memcmp(&ta, &tb, sizeof ta) == 0);
    QVERIFY(sameMotionBits(b.motion, a.motion));
    QVERIFY(b.keyPoses == a.keyPoses);
    QVERIFY(b.limits == a.limits);
    QCOMPARE(b.ground.upAxis, a.ground.upAxis);
    QCOMPARE(b.ground.upSign, a.ground.upSign);
    QVERIFY(std::memcmp(&a.ground.floorHeight, &b.ground.floorHeight, sizeof(double)) == 0);
}

}  // namespace

class TestProjectFile : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void roundTrip_data();
    void roundTrip();
    void roundTripDocumentWithEdits();
    void newerVersionRefused();
    void truncatedRefused_data();
    void truncatedRefused();
    void garbageRefused_data();
    void garbageRefused();
    void wrongContentRefused_data();
    void wrongContentRefused();
    void nearUnitQuaternionsNormalised();
    void missingFile();
    void failedSaveKeepsOldFile();
    void saveIntoMissingOrFileFolderFails();

private:
    QCborMap validWalkMap() const;

    QTemporaryDir m_dir;
    Clip m_walk;
    QByteArray m_walkBytes;
};

void TestProjectFile::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_walk = prepareClip(test::loadClip("walk_cmu_05_01.bvh"), QStringLiteral("walk"),
                         QString::fromStdString(test::mocapPath("walk_cmu_05_01.bvh")));
    m_walk.keyPoses.bars[m_walk.keyPoses.frames[2]] = {12.5, -1.0};
    m_walkBytes = QCborValue(ProjectFile::toCbor({&m_walk}, {})).toCbor();
}

QCborMap TestProjectFile::validWalkMap() const
{
    return QCborValue::fromCbor(m_walkBytes).toMap();
}

void TestProjectFile::roundTrip_data()
{
    test::addClipRows();
}

void TestProjectFile::roundTrip()
{
    QFETCH(QString, clip);
    Clip original = prepareClip(test::loadClip(clip), clip, QStringLiteral("/data/") + clip);
    // Make sure every part of a key pose set is exercised.
    if (original.keyPoses.frames.size() > 2) {
        original.keyPoses.bars[original.keyPoses.frames[1]] = {3.25, 7.5};
        original.keyPoses.bars[original.keyPoses.frames[2]] = {-1.0, 4.0};
    }
    original.keyPoses.target = KeyPoseTarget::tolerance(2.5);
    Document document;
    document.undoStack().push(new AddClipCommand(document, original));
    QCborMap state;
    state.insert(QStringLiteral("windows"), QCborArray{QCborMap{{QStringLiteral("geometry"), QByteArray("\x01\x02")}}});
    document.setViewState(state);

    const QString path = m_dir.filePath(QFileInfo(clip).baseName() + QStringLiteral(".kinema"));
    QString error;
    QVERIFY2(ProjectFile::save(document, path, &error), qPrintable(error));
    std::vector<Clip> clips;
    QCborMap loadedState;
    QVERIFY2(ProjectFile::load(path, &clips, &loadedState, &error), qPrintable(error));
    QCOMPARE(clips.size(), std::size_t(1));
    compareClips(original, clips[0]);
    QCOMPARE(loadedState, state);
    // Saving what was loaded gives the same bytes.
    Document reopened;
    reopened.reset(std::move(clips), loadedState, path);
    QCOMPARE(ProjectFile::encode(reopened), readAll(path));
}

void TestProjectFile::roundTripDocumentWithEdits()
{
    Document document;
    auto* add = new AddClipCommand(document, m_walk);
    const ClipId id = add->clipId();
    document.undoStack().push(add);
    document.undoStack().push(new AddClipCommand(
        document, prepareClip(test::loadClip("run_cmu_02_03_iclone.bvh"), QStringLiteral("run"), {})));
    JointMask mask = JointMask::all(m_walk.motion.jointCount());
    MotionDelta delta = MotionDelta::capture(m_walk.motion, {{10, 200}}, mask);
    test::editAfter(delta, 99);
    document.undoStack().push(new MotionEditCommand(document, id, delta, QStringLiteral("edit")));
    const QString path = m_dir.filePath(QStringLiteral("edited.kinema"));
    QString error;
    QVERIFY2(ProjectFile::save(document, path, &error), qPrintable(error));
    std::vector<Clip> clips;
    QVERIFY2(ProjectFile::load(path, &clips, nullptr, &error), qPrintable(error));
    QCOMPARE(clips.size(), std::size_t(2));
    compareClips(*document.clip(id), clips[0]);
    compareClips(*document.clip(document.clipIds()[1]), clips[1]);
    QVERIFY(!sameMotionBits(clips[0].motion, m_walk.motion));
}

void TestProjectFile::newerVersionRefused()
{
    QCborMap map = validWalkMap();
    map.insert(QStringLiteral("version"), 7);
    const QString path = m_dir.filePath(QStringLiteral("future.kinema"));
    QVERIFY(writeAll(path, QCborValue(map).toCbor()));
    std::vector<Clip> clips{m_walk};
    QString error;
    QVERIFY(!ProjectFile::load(path, &clips, nullptr, &error));
    QVERIFY(clips.empty());
    QVERIFY2(error.contains(QStringLiteral("version 7")), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("version 1")), qPrintable(error));
    QVERIFY2(error.contains(path), qPrintable(error));
}

void TestProjectFile::truncatedRefused_data()
{
    QTest::addColumn<double>("fraction");
    for (double f : {0.0, 0.0001, 0.01, 0.3, 0.5, 0.9, 0.99999})
        QTest::newRow(qPrintable(QString::number(f))) << f;
}

void TestProjectFile::truncatedRefused()
{
    QFETCH(double, fraction);
    const QByteArray cut = m_walkBytes.left(qsizetype(fraction * m_walkBytes.size()));
    std::vector<Clip> clips;
    QString error;
    QVERIFY(!ProjectFile::decode(cut, QStringLiteral("cut.kinema"), &clips, nullptr, &error));
    QVERIFY(clips.empty());
    QVERIFY2(error.contains(QStringLiteral("cut.kinema")), qPrintable(error));
}

void TestProjectFile::garbageRefused_data()
{
    QTest::addColumn<QByteArray>("data");
    QByteArray random(4096, 0);
    QRandomGenerator rng(17);
    for (char& c : random)
        c = char(rng.bounded(256));
    QTest::newRow("random bytes") << random;
    QTest::newRow("json") << QByteArray(R"({"format":"kinema-project","version":1})");
    QTest::newRow("bvh") << QByteArray("HIERARCHY\nROOT Hips\n{\n");
    QTest::newRow("cbor number") << QCborValue(42).toCbor();
    QTest::newRow("cbor map without format") << QCborValue(QCborMap{{QStringLiteral("version"), 1}}).toCbor();
    QTest::newRow("other format") << QCborValue(QCborMap{{QStringLiteral("format"), QStringLiteral("x")}}).toCbor();
    // A byte string header claiming 2^62 bytes, then nothing.
    QTest::newRow("huge byte string") << QByteArray::fromHex("5b4000000000000000");
    // An array header claiming 2^62 elements, then nothing.
    QTest::newRow("huge array") << QByteArray::fromHex("9b4000000000000000");
    QByteArray trailing = m_walkBytes;
    trailing.append('x');
    QTest::newRow("trailing garbage") << trailing;
    QByteArray flipped = m_walkBytes;
    flipped[flipped.size() / 3] = char(flipped[flipped.size() / 3] ^ 0xff);
    QTest::newRow("flipped byte (may still parse)") << flipped;
}

void TestProjectFile::garbageRefused()
{
    QFETCH(QByteArray, data);
    std::vector<Clip> clips;
    QString error;
    const bool ok = ProjectFile::decode(data, QStringLiteral("junk.kinema"), &clips, nullptr, &error);
    if (QByteArray(QTest::currentDataTag()).startsWith("flipped")) {
        // A flipped byte inside a double array is still a valid file; the
        // point is that it does not crash and, if refused, says so.
        QVERIFY(ok || error.contains(QStringLiteral("junk.kinema")));
        return;
    }
    QVERIFY(!ok);
    QVERIFY(clips.empty());
    QVERIFY2(error.contains(QStringLiteral("junk.kinema")), qPrintable(error));
}

void TestProjectFile::wrongContentRefused_data()
{
    QTest::addColumn<QString>("mutation");
    QTest::addColumn<QString>("expectedInMessage");
    QTest::newRow("clips not an array") << "clipsNotArray"
                                        << "clips";
    QTest::newRow("frame count too large") << "frameCountLarge"
                                           << "rotations";
    QTest::newRow("frame count huge") << "frameCountHuge"
                                      << "rotations";
    QTest::newRow("rotations short") << "rotationsShort"
                                     << "rotations";
    QTest::newRow("rotations text") << "rotationsText"
                                    << "rotations";
    QTest::newRow("translations short") << "translationsShort"
                                        << "translations";
    QTest::newRow("parent after child") << "parentForward"
                                        << "parent";
    QTest::newRow("parent negative") << "parentNegative"
                                     << "parent";
    QTest::newRow("nan offset") << "nanOffset"
                                << "offset";
    QTest::newRow("unknown channel") << "badChannel"
                                     << "channels";
    QTest::newRow("order not matching channels") << "badOrder"
                                                 << "rotationOrder";
    QTest::newRow("non-unit quaternion") << "longQuaternion"
                                         << "unit quaternion";
    QTest::newRow("nan quaternion") << "nanQuaternion"
                                    << "unit quaternion";
    QTest::newRow("infinite translation") << "infTranslation"
                                          << "translation";
    QTest::newRow("key frame out of range") << "keyFrameRange"
                                            << "frames";
    QTest::newRow("key frames unsorted") << "keyFramesUnsorted"
                                         << "sorted";
    QTest::newRow("unknown method") << "badMethod"
                                    << "method";
    QTest::newRow("limits count") << "limitsCount"
                                  << "limits";
    QTest::newRow("role out of range") << "badRole"
                                       << "roles";
    QTest::newRow("zero frame time") << "zeroFrameTime"
                                     << "frameTime";
    QTest::newRow("up axis") << "badUpAxis"
                             << "upAxis";
    QTest::newRow("name a number") << "nameNumber"
                                   << "name";
    QTest::newRow("view state a list") << "viewStateList"
                                       << "viewState";
    QTest::newRow("version text") << "versionText"
                                  << "version";
}

void TestProjectFile::wrongContentRefused()
{
    QFETCH(QString, mutation);
    QFETCH(QString, expectedInMessage);
    QCborMap top = validWalkMap();
    QCborArray clips = top.value(QStringLiteral("clips")).toArray();
    QCborMap clip = clips[0].toMap();
    QCborMap skeleton = clip.value(QStringLiteral("skeleton")).toMap();
    QCborArray joints = skeleton.value(QStringLiteral("joints")).toArray();
    QCborMap joint3 = joints[3].toMap();
    QByteArray rotations = clip.value(QStringLiteral("rotations")).toByteArray();
    QByteArray translations = clip.value(QStringLiteral("translations")).toByteArray();
    QCborMap keyPoses = clip.value(QStringLiteral("keyPoses")).toMap();
    auto setDouble = [](QByteArray& bytes, qsizetype index, double value) {
        std::memcpy(bytes.data() + index * sizeof(double), &value, sizeof value);
    };
    const QString m = mutation;
    if (m == "clipsNotArray")
        top.insert(QStringLiteral("clips"), 3);
    else if (m == "frameCountLarge")
        clip.insert(QStringLiteral("frameCount"), m_walk.motion.frameCount() + 1);
    else if (m == "frameCountHuge")
        clip.insert(QStringLiteral("frameCount"), 2147483647);
    else if (m == "rotationsShort")
        rotations.chop(8);
    else if (m == "rotationsText")
        clip.insert(QStringLiteral("rotations"), QStringLiteral("abc"));
    else if (m == "translationsShort")
        translations.chop(24);
    else if (m == "parentForward")
        joint3.insert(QStringLiteral("parent"), 5);
    else if (m == "parentNegative")
        joint3.insert(QStringLiteral("parent"), -2);
    else if (m == "nanOffset")
        joint3.insert(QStringLiteral("offset"), QCborArray{1.0, std::nan(""), 0.0});
    else if (m == "badChannel")
        joint3.insert(QStringLiteral("channels"), QCborArray{QStringLiteral("Wrotation")});
    else if (m == "badOrder")
        joint3.insert(QStringLiteral("rotationOrder"),
                      joint3.value(QStringLiteral("rotationOrder")).toString() == QLatin1String("XYZ")
                          ? QStringLiteral("ZYX")
                          : QStringLiteral("XYZ"));
    else if (m == "longQuaternion")
        setDouble(rotations, 4 * 40 + 3, 1.5);
    else if (m == "nanQuaternion")
        setDouble(rotations, 4 * 41 + 1, std::nan(""));
    else if (m == "infTranslation")
        setDouble(translations, 3 * 7 + 2, INFINITY);
    else if (m == "keyFrameRange")
        keyPoses.insert(QStringLiteral("frames"), QCborArray{0, m_walk.motion.frameCount()});
    else if (m == "keyFramesUnsorted")
        keyPoses.insert(QStringLiteral("frames"), QCborArray{0, 50, 20});
    else if (m == "badMethod")
        keyPoses.insert(QStringLiteral("method"), QStringLiteral("magic"));
    else if (m == "limitsCount")
        clip.insert(QStringLiteral("limits"), QCborArray{QCborArray{true, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0}});
    else if (m == "badRole")
        skeleton.insert(QStringLiteral("roles"), QCborMap{{QStringLiteral("pelvis"), 1000}});
    else if (m == "zeroFrameTime")
        clip.insert(QStringLiteral("frameTime"), 0.0);
    else if (m == "badUpAxis")
        clip.insert(QStringLiteral("ground"), QCborMap{{QStringLiteral("upAxis"), 3},
                                                       {QStringLiteral("upSign"), 1.0},
                                                       {QStringLiteral("floorHeight"), 0.0}});
    else if (m == "nameNumber")
        clip.insert(QStringLiteral("name"), 5);
    else if (m == "viewStateList")
        top.insert(QStringLiteral("viewState"), QCborArray{1});
    else if (m == "versionText")
        top.insert(QStringLiteral("version"), QStringLiteral("1"));
    else
        QFAIL("unknown mutation");
    if (!top.value(QStringLiteral("clips")).isInteger()) {
        joints[3] = joint3;
        skeleton.insert(QStringLiteral("joints"), joints);
        clip.insert(QStringLiteral("skeleton"), skeleton);
        if (!clip.value(QStringLiteral("rotations")).isString())
            clip.insert(QStringLiteral("rotations"), rotations);
        clip.insert(QStringLiteral("translations"), translations);
        clip.insert(QStringLiteral("keyPoses"), keyPoses);
        clips[0] = clip;
        top.insert(QStringLiteral("clips"), clips);
    }
    std::vector<Clip> loaded;
    QString error;
    QVERIFY(!ProjectFile::decode(QCborValue(top).toCbor(), QStringLiteral("bad.kinema"), &loaded, nullptr, &error));
    QVERIFY(loaded.empty());
    QVERIFY2(error.contains(QStringLiteral("bad.kinema")), qPrintable(error));
    QVERIFY2(error.contains(expectedInMessage), qPrintable(error));
    qInfo("%s", qPrintable(error));
}

void TestProjectFile::nearUnitQuaternionsNormalised()
{
    QCborMap top = validWalkMap();
    QCborArray clips = top.value(QStringLiteral("clips")).toArray();
    QCborMap clip = clips[0].toMap();
    QByteArray rotations = clip.value(QStringLiteral("rotations")).toByteArray();
    // Frame 2, joint 4, scaled by 1 + 1e-5: within tolerance, so normalised.
    const qsizetype at = (2 * m_walk.motion.jointCount() + 4) * 4;
    for (int i = 0; i < 4; ++i) {
        double d;
        std::memcpy(&d, rotations.constData() + (at + i) * sizeof(double), sizeof d);
        d *= 1.0 + 1e-5;
        std::memcpy(rotations.data() + (at + i) * sizeof(double), &d, sizeof d);
    }
    clip.insert(QStringLiteral("rotations"), rotations);
    clips[0] = clip;
    top.insert(QStringLiteral("clips"), clips);
    std::vector<Clip> loaded;
    QString error;
    QVERIFY2(ProjectFile::decode(QCborValue(top).toCbor(), {}, &loaded, nullptr, &error), qPrintable(error));
    const Eigen::Quaterniond q = loaded[0].motion.rotation(2, 4);
    QVERIFY(std::abs(q.norm() - 1.0) < 1e-12);
    QVERIFY(q.angularDistance(m_walk.motion.rotation(2, 4)) < 1e-9);
    // Every other rotation is untouched.
    QVERIFY(sameBits(loaded[0].motion.rotation(2, 5), m_walk.motion.rotation(2, 5)));
}

void TestProjectFile::missingFile()
{
    QString error;
    const QString path = m_dir.filePath(QStringLiteral("nothing-here.kinema"));
    QVERIFY(!ProjectFile::load(path, nullptr, nullptr, &error));
    QVERIFY2(error.contains(path), qPrintable(error));
}

void TestProjectFile::failedSaveKeepsOldFile()
{
    Document document;
    document.undoStack().push(new AddClipCommand(document, m_walk));
    const QString path = m_dir.filePath(QStringLiteral("keep.kinema"));
    QString error;
    QVERIFY2(ProjectFile::save(document, path, &error), qPrintable(error));
    const QByteArray old = readAll(path);
    QVERIFY(old.size() > 100000);

    // Edit, then save while the disk cannot take the file. The tests run as
    // root, for whom a read-only folder (chmod) does not stop a write, and
    // mounting needs privileges a container lacks. A file size limit
    // (RLIMIT_FSIZE) binds root too: the write fails with EFBIG as on a full
    // disk. SIGXFSZ is ignored so that the write returns the error instead
    // of killing the test.
    MotionDelta delta = MotionDelta::capture(m_walk.motion, {{0, 100}}, JointMask::all(m_walk.motion.jointCount()));
    test::editAfter(delta, 5);
    document.undoStack().push(new MotionEditCommand(document, document.firstClip(), delta, QStringLiteral("edit")));
    struct rlimit saved;
    QCOMPARE(getrlimit(RLIMIT_FSIZE, &saved), 0);
    auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = saved;
    small.rlim_cur = 4096;
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
    const bool ok = ProjectFile::save(document, path, &error);
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previousHandler);
    QVERIFY(!ok);
    QVERIFY2(error.contains(path), qPrintable(error));
    QCOMPARE(readAll(path), old);
    // No temporary file was left beside it.
    QCOMPARE(QDir(m_dir.path()).entryList({QStringLiteral("keep.kinema*")}, QDir::Files),
             QStringList{QStringLiteral("keep.kinema")});
    // And it still opens to the clip as it was saved.
    std::vector<Clip> clips;
    QVERIFY2(ProjectFile::load(path, &clips, nullptr, &error), qPrintable(error));
    QVERIFY(sameMotionBits(clips[0].motion, m_walk.motion));
}

void TestProjectFile::saveIntoMissingOrFileFolderFails()
{
    Document document;
    document.undoStack().push(new AddClipCommand(document, m_walk));
    QString error;
    // A folder that does not exist, and a "folder" that is a file: both fail
    // for root too (ENOENT, ENOTDIR).
    const QString missing = m_dir.filePath(QStringLiteral("no/such/folder/x.kinema"));
    QVERIFY(!ProjectFile::save(document, missing, &error));
    QVERIFY2(error.contains(missing), qPrintable(error));
    const QString file = m_dir.filePath(QStringLiteral("plain-file"));
    QVERIFY(writeAll(file, "x"));
    const QString underFile = file + QStringLiteral("/x.kinema");
    error.clear();
    QVERIFY(!ProjectFile::save(document, underFile, &error));
    QVERIFY2(error.contains(underFile), qPrintable(error));
    QCOMPARE(readAll(file), QByteArray("x"));
}

QTEST_GUILESS_MAIN(TestProjectFile)
#include "test_projectfile.moc"
