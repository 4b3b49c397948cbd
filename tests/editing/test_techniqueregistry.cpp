// The plugin loader and the headless entry: real plugins built for the test
// (tests/editing/plugins), each kind of broken plugin refused with its reason,
// the search path, and operations run on the real walk with undo bit-exact.

#include <document/documentcommand.h>
#include <editing/techniqueregistry.h>

#include <testdata.h>

#include <testpaths.h>

#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstring>

using namespace kinema;

namespace {

const QString kTestPlugins = kinema::test::binaryFile("tests/plugins-test");
const QString kIncompatiblePlugins = kinema::test::incompatiblePluginDir();

QString pluginFile(const QString& folder, const char* target)
{
    return QFileInfo(folder + QStringLiteral("/lib") + QLatin1String(target) + QStringLiteral(".so"))
        .canonicalFilePath();
}

const RefusedPlugin* refusedFile(const TechniqueRegistry& registry, const QString& path)
{
    for (const RefusedPlugin& r : registry.refused())
        if (r.filePath == path)
            return &r;
    return nullptr;
}

bool sameBits(const Motion& a, const Motion& b)
{
    return a.frameCount() == b.frameCount() && a.rotations().size() == b.rotations().size() &&
           a.translations().size() == b.translations().size() &&
           std::memcmp(a.rotations().data(), b.rotations().data(), a.rotations().size() * sizeof(Eigen::Quaterniond)) ==
               0 &&
           std::memcmp(a.translations().data(), b.translations().data(),
                       a.translations().size() * sizeof(Eigen::Vector3d)) == 0;
}

bool sameBits(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::memcmp(a.coeffs().data(), b.coeffs().data(), 4 * sizeof(double)) == 0;
}

// A document holding the walk, as kinema-cli apply and the GUI make it.
struct WalkDocument {
    Document document;
    ClipId clip = kNoClip;
    Motion original;

    WalkDocument()
    {
        original = test::loadClip("walk_cmu_05_01.bvh");
        auto* add = new AddClipCommand(document, prepareClip(original, "walk", "walk_cmu_05_01.bvh"));
        document.undoStack().push(add);
        clip = add->clipId();
    }
    const Motion& motion() const { return document.clip(clip)->motion; }
};

QJsonObject rotateOperation(const char* joint, int first, int last, double angleDegrees = 30.0)
{
    const double half = angleDegrees * M_PI / 360.0;
    return QJsonObject{{"technique", "test-rotate"},
                       {"joint", joint},
                       {"quaternion", QJsonArray{std::cos(half), 0.0, 0.0, std::sin(half)}},
                       {"first", first},
                       {"last", last}};
}

// A technique the test owns, for registerTechnique().
class CountingTechnique : public EditTechnique {
public:
    explicit CountingTechnique(QString id) : m_id(std::move(id)) {}
    QString techniqueId() const override { return m_id; }
    RunResult run(Document&, ClipId, const QJsonObject& parameters) override
    {
        ++runs;
        if (parameters.value("fail").toBool())
            return RunResult::failure({});
        if (parameters.value("throw").toBool())
            throw std::runtime_error("bug in the technique");
        return RunResult::success();
    }
    int runs = 0;

private:
    QString m_id;
};

}  // namespace

class TestTechniqueRegistry : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void loadsTheGoodPlugin();
    void refusals_data();
    void refusals();
    void skipsFilesThatAreNoLibraries();
    void duplicateIdIsRefused();
    void sameFileTwiceIsNotADuplicate();
    void incompatibility_data();
    void incompatibility();
    void searchPathHonoursEnvironment();
    void searchPathHasInstallTree();
    void loadsFromEnvironmentPath();
    void registerTechnique();
    void unknownTechniqueListsKnownOnes();
    void unknownTechniqueSaysWhyItWasRefused();
    void operationWithoutTechnique();
    void refusalAndExceptionChangeNothing();
    void runOperationEditsOnlyWhatItSays();
    void undoRestoresBitExactly();
    void runScriptStopsAtFailureWithIndex();
    void recordedScriptReplaysBitExactly();
};

void TestTechniqueRegistry::initTestCase()
{
    // Keep the user's own plugin folder out of the tests.
    QStandardPaths::setTestModeEnabled(true);
    qunsetenv("KINEMA_PLUGIN_PATH");
    QVERIFY2(QFileInfo::exists(pluginFile(kTestPlugins, "kinema_testplugin_rotate")), "the test plugins are not built");
}

void TestTechniqueRegistry::loadsTheGoodPlugin()
{
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins});
    QCOMPARE(registry.loaded().size(), size_t(1));
    const LoadedPlugin& plugin = registry.loaded().front();
    QCOMPARE(plugin.metadata.id, QString("test-rotate"));
    QCOMPARE(plugin.metadata.name, QString("Test Rotate"));
    QCOMPARE(plugin.metadata.version, QString("1.0.0"));
    QCOMPARE(plugin.metadata.compatVersion, QString("1.0"));
    QCOMPARE(plugin.metadata.category, QString("Test"));
    QVERIFY(plugin.metadata.description.startsWith("Rotates one joint"));
    QCOMPARE(plugin.filePath, pluginFile(kTestPlugins, "kinema_testplugin_rotate"));
    QVERIFY(plugin.instance);
    QVERIFY(plugin.technique);
    QCOMPARE(registry.technique("test-rotate"), plugin.technique);
    QCOMPARE(registry.techniqueIds(), QStringList{"test-rotate"});
    QVERIFY(!registry.technique("pose-propagation"));
}

void TestTechniqueRegistry::refusals_data()
{
    QTest::addColumn<QString>("folder");
    QTest::addColumn<QString>("target");
    QTest::addColumn<QString>("id");  // what the metadata gave, empty when unreadable
    QTest::addColumn<QStringList>("reason");

    QTest::newRow("incompatible") << kIncompatiblePlugins << "kinema_testplugin_incompatible"
                                  << "test-incompatible"
                                  << QStringList{"needs plugin interface 2.0 but this Kinema provides 1.0"};
    QTest::newRow("wrong interface") << kTestPlugins << "kinema_testplugin_wrongiid"
                                     << "test-wrong-iid"
                                     << QStringList{"org.example.SomethingElse/1", "org.kinema.EditTechnique/1"};
    QTest::newRow("initialize fails") << kTestPlugins << "kinema_testplugin_failinit"
                                      << "test-fail-init"
                                      << QStringList{"initialize() failed", "missing.dat is missing"};
    QTest::newRow("no technique object") << kTestPlugins << "kinema_testplugin_notechnique"
                                         << "test-no-technique"
                                         << QStringList{"NoTechniquePlugin", "is not an EditTechnique"};
    QTest::newRow("id mismatch") << kTestPlugins << "kinema_testplugin_idmismatch"
                                 << "test-id-in-json" << QStringList{"\"test-id-in-code\"", "\"test-id-in-json\""};
    QTest::newRow("missing fields") << kTestPlugins << "kinema_testplugin_missingfields"
                                    << "test-missing-fields" << QStringList{"lacks version, compatVersion"};
    QTest::newRow("plain library") << kTestPlugins << "kinema_testplugin_plainlibrary"
                                   << "" << QStringList{"not a Kinema plugin", "not a Qt plugin"};
    QTest::newRow("text file named .so") << kTestPlugins << "kinema_testplugin_textfile"
                                         << "" << QStringList{"not a Kinema plugin", "ELF"};
}

void TestTechniqueRegistry::refusals()
{
    QFETCH(QString, folder);
    QFETCH(QString, target);
    QFETCH(QString, id);
    QFETCH(QStringList, reason);

    TechniqueRegistry registry;
    registry.loadPlugins({folder});
    const QString path = pluginFile(folder, target.toLatin1().constData());
    const RefusedPlugin* refused = refusedFile(registry, path);
    QVERIFY2(refused, qPrintable(path));
    QCOMPARE(refused->metadata.id, id);
    for (const QString& part : reason)
        QVERIFY2(refused->reason.contains(part), qPrintable(refused->reason));
    if (!id.isEmpty()) {
        QCOMPARE(registry.refusedPlugin(id), refused);
        QVERIFY(!registry.technique(id));
    }
    // The app goes on: the good plugin beside it still loads.
    if (folder == kTestPlugins)
        QVERIFY(registry.technique("test-rotate"));
}

void TestTechniqueRegistry::skipsFilesThatAreNoLibraries()
{
    QVERIFY(QFileInfo::exists(kTestPlugins + "/README.txt"));
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins});
    // Everything named like a library is loaded or refused; nothing else is.
    QCOMPARE(registry.loaded().size() + registry.refused().size(), size_t(8));
    for (const RefusedPlugin& r : registry.refused())
        QVERIFY2(r.filePath.endsWith(".so"), qPrintable(r.filePath));
}

void TestTechniqueRegistry::duplicateIdIsRefused()
{
    QTemporaryDir copyDir;
    const QString original = pluginFile(kTestPlugins, "kinema_testplugin_rotate");
    const QString copy = copyDir.filePath("libkinema_rotate_copy.so");
    QVERIFY(QFile::copy(original, copy));

    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins, copyDir.path()});
    QCOMPARE(registry.loaded().size(), size_t(1));
    QCOMPARE(registry.loaded().front().filePath, original);
    const RefusedPlugin* refused = refusedFile(registry, QFileInfo(copy).canonicalFilePath());
    QVERIFY(refused);
    QVERIFY2(refused->reason.contains("\"test-rotate\" is taken by " + original), qPrintable(refused->reason));
}

void TestTechniqueRegistry::sameFileTwiceIsNotADuplicate()
{
    QTemporaryDir linkDir;
    QVERIFY(QFile::link(pluginFile(kTestPlugins, "kinema_testplugin_rotate"),
                        linkDir.filePath("libkinema_rotate_link.so")));
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins, kTestPlugins, linkDir.path()});
    const size_t refusedOnce = registry.refused().size();
    registry.loadPlugins({kTestPlugins});
    QCOMPARE(registry.loaded().size(), size_t(1));
    QCOMPARE(registry.refused().size(), refusedOnce);
    for (const RefusedPlugin& r : registry.refused())
        QVERIFY2(!r.reason.contains("taken"), qPrintable(r.reason));
}

void TestTechniqueRegistry::incompatibility_data()
{
    QTest::addColumn<QString>("compatVersion");
    QTest::addColumn<QString>("reason");  // empty: compatible
    QTest::newRow("same") << "1.0"
                          << "";
    QTest::newRow("newer minor") << "1.1"
                                 << "needs plugin interface 1.1 but this Kinema provides 1.0";
    QTest::newRow("older major") << "0.9"
                                 << "needs plugin interface 0.9";
    QTest::newRow("newer major") << "2.0"
                                 << "needs plugin interface 2.0";
    QTest::newRow("no minor") << "1"
                              << "not of the form MAJOR.MINOR";
    QTest::newRow("three parts") << "1.0.0"
                                 << "not of the form MAJOR.MINOR";
    QTest::newRow("words") << "one.zero"
                           << "not of the form MAJOR.MINOR";
    QTest::newRow("negative") << "-1.0"
                              << "not of the form MAJOR.MINOR";
}

void TestTechniqueRegistry::incompatibility()
{
    QFETCH(QString, compatVersion);
    QFETCH(QString, reason);
    PluginMetadata metadata;
    metadata.id = "x";
    metadata.compatVersion = compatVersion;
    const QString why = TechniqueRegistry::incompatibility(metadata);
    if (reason.isEmpty())
        QVERIFY2(why.isEmpty(), qPrintable(why));
    else
        QVERIFY2(why.contains(reason), qPrintable(why));
}

void TestTechniqueRegistry::searchPathHonoursEnvironment()
{
    QTemporaryDir a, b;
    const QString dataPlugins = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/plugins";
    QVERIFY(QDir().mkpath(dataPlugins));
    qputenv("KINEMA_PLUGIN_PATH", (a.path() + "::/nonexistent/kinema-plugins:" + b.path() + ":" + a.path()).toUtf8());
    const QStringList path = TechniqueRegistry::defaultSearchPath();
    qunsetenv("KINEMA_PLUGIN_PATH");

    const QString ca = QFileInfo(a.path()).canonicalFilePath(), cb = QFileInfo(b.path()).canonicalFilePath();
    QVERIFY(path.contains(ca));
    QVERIFY(path.contains(cb));
    QCOMPARE(path.count(ca), 1);  // listed twice, searched once
    QVERIFY(!path.contains("/nonexistent/kinema-plugins"));
    // In order: the environment's entries as given, the user's data folder last.
    QVERIFY(path.indexOf(ca) < path.indexOf(cb));
    QCOMPARE(path.last(), QFileInfo(dataPlugins).canonicalFilePath());
    // This test runs from the build tree, so its plugin folder comes first when it exists.
    if (QFileInfo(kinema::test::binaryFile("plugins")).isDir())
        QCOMPARE(path.first(), QFileInfo(kinema::test::binaryFile("plugins")).canonicalFilePath());
    QDir(dataPlugins).removeRecursively();
}

void TestTechniqueRegistry::searchPathHasInstallTree()
{
    // An installed Kinema finds its plugins relative to its executable
    // (bin/../lib/kinema/plugins), wherever it was installed.
    const QString installed = QCoreApplication::applicationDirPath() + QStringLiteral("/../" KINEMA_PLUGIN_INSTALL_DIR);
    const bool existed = QFileInfo(installed).isDir();
    QVERIFY(QDir().mkpath(installed));
    const QStringList path = TechniqueRegistry::defaultSearchPath();
    const QString canonical = QFileInfo(installed).canonicalFilePath();
    if (!existed)
        QDir().rmpath(installed);  // the empty folders this test made, no more
    QVERIFY2(path.contains(canonical), qPrintable(path.join(' ')));
}

void TestTechniqueRegistry::loadsFromEnvironmentPath()
{
    qputenv("KINEMA_PLUGIN_PATH", (kIncompatiblePlugins + ":" + kTestPlugins).toUtf8());
    TechniqueRegistry registry;
    registry.loadPlugins();
    qunsetenv("KINEMA_PLUGIN_PATH");
    QVERIFY(registry.technique("test-rotate"));
    const RefusedPlugin* incompatible = registry.refusedPlugin("test-incompatible");
    QVERIFY(incompatible);
    QCOMPARE(incompatible->filePath, pluginFile(kIncompatiblePlugins, "kinema_testplugin_incompatible"));
}

void TestTechniqueRegistry::registerTechnique()
{
    CountingTechnique counting("counting"), other("other"), clash("test-rotate");
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins});
    QVERIFY(registry.registerTechnique(&counting, {}));
    QCOMPARE(registry.technique("counting"), &counting);
    QCOMPARE(registry.loaded().back().metadata.id, QString("counting"));
    QVERIFY(registry.loaded().back().filePath.isEmpty());
    QVERIFY(!registry.registerTechnique(&counting, {}));  // id taken
    QVERIFY(!registry.registerTechnique(&clash, {}));     // taken by a plugin
    PluginMetadata wrongId;
    wrongId.id = "not-other";
    QVERIFY(!registry.registerTechnique(&other, wrongId));  // metadata and technique disagree
    QVERIFY(!registry.registerTechnique(nullptr, {}));
    QCOMPARE(registry.techniqueIds(), (QStringList{"counting", "test-rotate"}));
}

void TestTechniqueRegistry::unknownTechniqueListsKnownOnes()
{
    WalkDocument walk;
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins});
    const RunResult result = registry.runOperation(walk.document, walk.clip, {{"technique", "warp-drive"}});
    QVERIFY(!result.ok);
    QVERIFY2(result.message.contains("unknown technique \"warp-drive\""), qPrintable(result.message));
    QVERIFY2(result.message.contains("test-rotate"), qPrintable(result.message));

    TechniqueRegistry empty;
    const RunResult none = empty.runOperation(walk.document, walk.clip, {{"technique", "warp-drive"}});
    QVERIFY2(none.message.contains("no techniques are loaded"), qPrintable(none.message));
}

void TestTechniqueRegistry::unknownTechniqueSaysWhyItWasRefused()
{
    WalkDocument walk;
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins});
    const RunResult result = registry.runOperation(walk.document, walk.clip, {{"technique", "test-fail-init"}});
    QVERIFY(!result.ok);
    QVERIFY2(result.message.contains("was refused"), qPrintable(result.message));
    QVERIFY2(result.message.contains("missing.dat is missing"), qPrintable(result.message));
}

void TestTechniqueRegistry::operationWithoutTechnique()
{
    WalkDocument walk;
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins});
    for (const QJsonObject& op : {QJsonObject{}, QJsonObject{{"technique", 5}}, QJsonObject{{"technique", ""}}}) {
        const RunResult result = registry.runOperation(walk.document, walk.clip, op);
        QVERIFY(!result.ok);
        QVERIFY2(result.message.contains("no \"technique\""), qPrintable(result.message));
    }
    const RunResult noClip = registry.runOperation(walk.document, walk.clip + 100, rotateOperation("RightArm", 0, 9));
    QVERIFY(!noClip.ok);
    QVERIFY2(noClip.message.contains("no clip"), qPrintable(noClip.message));
}

void TestTechniqueRegistry::refusalAndExceptionChangeNothing()
{
    WalkDocument walk;
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins});
    CountingTechnique counting("counting");
    QVERIFY(registry.registerTechnique(&counting, {}));
    const int commands = walk.document.undoStack().count();

    const RunResult badJoint = registry.runOperation(walk.document, walk.clip, rotateOperation("RightWing", 0, 9));
    QVERIFY(!badJoint.ok);
    QVERIFY2(badJoint.message.contains("RightWing"), qPrintable(badJoint.message));
    const RunResult badRange = registry.runOperation(walk.document, walk.clip, rotateOperation("RightArm", 0, 599));
    QVERIFY(!badRange.ok);
    QVERIFY2(badRange.message.contains("outside the clip (frames 0 to 598)"), qPrintable(badRange.message));

    const RunResult silent =
        registry.runOperation(walk.document, walk.clip, {{"technique", "counting"}, {"fail", true}});
    QVERIFY(!silent.ok);
    QVERIFY2(silent.message.contains("\"counting\" refused"), qPrintable(silent.message));
    const RunResult thrown =
        registry.runOperation(walk.document, walk.clip, {{"technique", "counting"}, {"throw", true}});
    QVERIFY(!thrown.ok);
    QVERIFY2(thrown.message.contains("bug in the technique"), qPrintable(thrown.message));
    QCOMPARE(counting.runs, 2);

    QCOMPARE(walk.document.undoStack().count(), commands);
    QVERIFY(sameBits(walk.motion(), walk.original));
}

void TestTechniqueRegistry::runOperationEditsOnlyWhatItSays()
{
    WalkDocument walk;
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins});
    const QJsonObject op = rotateOperation("RightArm", 100, 250);
    const RunResult result = registry.runOperation(walk.document, walk.clip, op);
    QVERIFY2(result.ok, qPrintable(result.message));
    QCOMPARE(walk.document.undoStack().count(), 2);

    const Motion& edited = walk.motion();
    const int arm = edited.skeleton().findJoint("RightArm");
    QVERIFY(arm >= 0);
    const QJsonArray q = op["quaternion"].toArray();
    const Eigen::Quaterniond offset(q[0].toDouble(), q[1].toDouble(), q[2].toDouble(), q[3].toDouble());
    int changed = 0;
    for (int f = 0; f < edited.frameCount(); ++f) {
        for (int j = 0; j < edited.jointCount(); ++j) {
            const Eigen::Quaterniond& now = edited.rotation(f, j);
            const Eigen::Quaterniond& was = walk.original.rotation(f, j);
            if (j == arm && f >= 100 && f <= 250) {
                QVERIFY(now.angularDistance(was * offset) < 1e-12);
                ++changed;
            } else {
                QVERIFY2(sameBits(now, was), qPrintable(QString("frame %1 joint %2").arg(f).arg(j)));
            }
        }
    }
    QCOMPARE(changed, 151);
    QVERIFY(std::memcmp(edited.translations().data(), walk.original.translations().data(),
                        edited.translations().size() * sizeof(Eigen::Vector3d)) == 0);

    const auto* command = dynamic_cast<const DocumentCommand*>(walk.document.undoStack().command(1));
    QVERIFY(command);
    QCOMPARE(command->operation(), op);
}

void TestTechniqueRegistry::undoRestoresBitExactly()
{
    WalkDocument walk;
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins});
    const QJsonArray script{rotateOperation("RightArm", 0, 598, 25.0), rotateOperation("LeftUpLeg", 40, 300, -12.5),
                            rotateOperation("RightArm", 200, 400, 7.0)};
    const RunResult result = registry.runScript(walk.document, walk.clip, script);
    QVERIFY2(result.ok, qPrintable(result.message));
    QCOMPARE(walk.document.undoStack().count(), 4);
    const Motion afterScript = walk.motion();
    QVERIFY(!sameBits(afterScript, walk.original));

    walk.document.undoStack().setIndex(1);
    QVERIFY(sameBits(walk.motion(), walk.original));
    walk.document.undoStack().setIndex(4);
    QVERIFY(sameBits(walk.motion(), afterScript));
}

void TestTechniqueRegistry::runScriptStopsAtFailureWithIndex()
{
    WalkDocument walk;
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins});

    const QJsonArray script{rotateOperation("RightArm", 0, 100), rotateOperation("Tail", 0, 100),
                            rotateOperation("LeftArm", 0, 100)};
    const RunResult result = registry.runScript(walk.document, walk.clip, script);
    QVERIFY(!result.ok);
    QVERIFY2(result.message.startsWith("operation 2 of 3 (test-rotate): "), qPrintable(result.message));
    QVERIFY2(result.message.contains("Tail"), qPrintable(result.message));
    // What ran before the failure stays, as its own command; nothing after it ran.
    QCOMPARE(walk.document.undoStack().count(), 2);
    const int leftArm = walk.motion().skeleton().findJoint("LeftArm");
    QVERIFY(sameBits(walk.motion().rotation(50, leftArm), walk.original.rotation(50, leftArm)));

    const RunResult notObject =
        registry.runScript(walk.document, walk.clip, QJsonArray{rotateOperation("RightArm", 0, 1), 3});
    QVERIFY(!notObject.ok);
    QVERIFY2(notObject.message.contains("operation 2 of 2 is not a JSON object"), qPrintable(notObject.message));

    const RunResult unknown = registry.runScript(walk.document, walk.clip, QJsonArray{QJsonObject{{"technique", "x"}}});
    QVERIFY2(unknown.message.startsWith("operation 1 of 1 (x): unknown technique"), qPrintable(unknown.message));

    QVERIFY(registry.runScript(walk.document, walk.clip, QJsonArray{}).ok);
}

void TestTechniqueRegistry::recordedScriptReplaysBitExactly()
{
    // What the GUI records (Edit > Save Edit Script) replays on a fresh
    // document to the same bits: the headless entry is the same one.
    WalkDocument session;
    TechniqueRegistry registry;
    registry.loadPlugins({kTestPlugins});
    QVERIFY(registry.runOperation(session.document, session.clip, rotateOperation("RightArm", 10, 500, 40.0)).ok);
    QVERIFY(registry.runOperation(session.document, session.clip, rotateOperation("Head", 0, 598, -20.0)).ok);
    QVERIFY(registry.runOperation(session.document, session.clip, rotateOperation("LeftLeg", 0, 598, 5.0)).ok);
    session.document.undoStack().undo();  // the undone edit is not part of the script
    const QJsonArray recorded = editScript(session.document);
    QCOMPARE(recorded.size(), 2);

    WalkDocument replay;
    const RunResult result = registry.runScript(replay.document, replay.clip, recorded);
    QVERIFY2(result.ok, qPrintable(result.message));
    QVERIFY(sameBits(replay.motion(), session.motion()));
}

QTEST_GUILESS_MAIN(TestTechniqueRegistry)
#include "test_techniqueregistry.moc"
