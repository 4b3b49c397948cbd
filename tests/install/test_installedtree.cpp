// The install tree as a user gets it: `cmake --install` of this build into a
// temporary prefix, which is then moved (a relocatable tree must not depend
// on where it was installed), and the installed programs run from another
// working directory with a private home, so nothing of the build tree, the
// source tree or the developer's own settings can stand in for what is missing.

#include "installtestsupport.h"
#include "testdata.h"

#include <document/clip.h>
#include <document/document.h>
#include <document/projectfile.h>
#include <formats/motionio.h>

#include <testpaths.h>

#include <QDirIterator>
#include <QElapsedTimer>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMimeDatabase>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

namespace kinema {

using test::Run;

namespace {

// The columns of each joint's channels on a BVH frame line, read from the
// hierarchy independently of Kinema's reader (joints in file order).
QHash<QString, std::pair<int, int>> bvhColumns(const QList<QByteArray>& lines)
{
    QHash<QString, std::pair<int, int>> columns;
    QString joint;
    int next = 0;
    for (const QByteArray& raw : lines) {
        const QList<QByteArray> words = raw.simplified().split(' ');
        if (words.size() >= 2 && (words[0] == "ROOT" || words[0] == "JOINT"))
            joint = QString::fromUtf8(words[1]);
        else if (words.size() >= 2 && words[0] == "CHANNELS") {
            const int count = words[1].toInt();
            columns.insert(joint, {next, count});
            next += count;
        } else if (words[0] == "MOTION")
            break;
    }
    return columns;
}

// The first frame line of a BVH file's lines (after "Frame Time:"); -1 when none.
int firstFrameLine(const QList<QByteArray>& lines)
{
    for (int i = 0; i < lines.size(); ++i)
        if (lines[i].startsWith("Frame Time:"))
            return i + 1;
    return -1;
}

// How far each frame strays from the steady turn its neighbours predict,
// summed over [first + 1, last - 1] (radians).
double roughness(const Motion& motion, int joint, int first, int last)
{
    double sum = 0.0;
    for (int f = first + 1; f < last; ++f) {
        const Eigen::Quaterniond& here = motion.rotation(f, joint);
        sum += (here * motion.rotation(f - 1, joint).conjugate() * here).angularDistance(motion.rotation(f + 1, joint));
    }
    return sum;
}

QList<QByteArray> fileLines(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll().split('\n');
}

}  // namespace

class TestInstalledTree : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void layout();
    void noTestsOrBenches();
    void librariesFromPrefix();
    void cliInfoFromElsewhere_data();
    void cliInfoFromElsewhere();
    void pluginsFromPrefix();
    void translationsBuiltIn();
    void desktopEntryValidates();
    void metainfoValidates();
    void mimeTypes();
    void findPackageFromPrefix();
    void techniqueExampleFromPrefix();
    void launchAndQuit();

private:
    QString installed(const QString& relative) const { return m_prefix + QLatin1Char('/') + relative; }
    Run runInstalled(const QString& program, const QStringList& arguments, int timeoutMs = 120000) const;
    QProcessEnvironment privateEnvironment() const;
    static bool writeProject(const char* clip, const QString& path);

    QTemporaryDir m_root;
    QString m_prefix;
    QString m_elsewhere;
};

void TestInstalledTree::initTestCase()
{
    QVERIFY(m_root.isValid());
    // Outside the build tree: an executable under it would also search the
    // build tree's plugin folder (TechniqueRegistry::defaultSearchPath).
    const QString buildRoot = QFileInfo(kinema::test::binaryDir()).canonicalFilePath();
    QVERIFY2(!QFileInfo(m_root.path()).canonicalFilePath().startsWith(buildRoot + QLatin1Char('/')),
             qPrintable(m_root.path()));

    const QString staging = m_root.filePath(QStringLiteral("staging"));
    QElapsedTimer timer;
    timer.start();
    const Run install = test::run(
        QStringLiteral(KINEMA_CMAKE),
        {QStringLiteral("--install"), kinema::test::binaryDir(), QStringLiteral("--prefix"), staging}, m_root.path());
    QVERIFY2(install.succeeded(), qPrintable(install.describe()));
    qInfo("cmake --install took %lld ms", qlonglong(timer.elapsed()));

    // A space in the new name too: paths must be quoted all the way down.
    m_prefix = m_root.filePath(QStringLiteral("moved prefix"));
    QVERIFY(QDir().rename(staging, m_prefix));
    m_elsewhere = m_root.filePath(QStringLiteral("elsewhere"));
    QVERIFY(QDir().mkpath(m_elsewhere));
    QVERIFY(QDir().mkpath(m_root.filePath(QStringLiteral("home"))));
}

QProcessEnvironment TestInstalledTree::privateEnvironment() const
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    // Every way to reach another Kinema's plugins or helpers is cut, and the
    // settings, autosaves and user plugins go to a home of the test's own.
    env.remove(QStringLiteral("KINEMA_PLUGIN_PATH"));
    env.remove(QStringLiteral("KINEMA_CLI"));
    env.remove(QStringLiteral("LD_LIBRARY_PATH"));
    const QString home = m_root.filePath(QStringLiteral("home"));
    env.insert(QStringLiteral("HOME"), home);
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home + QStringLiteral("/.config"));
    env.insert(QStringLiteral("XDG_DATA_HOME"), home + QStringLiteral("/.local/share"));
    env.insert(QStringLiteral("XDG_CACHE_HOME"), home + QStringLiteral("/.cache"));
    return env;
}

Run TestInstalledTree::runInstalled(const QString& program, const QStringList& arguments, int timeoutMs) const
{
    return test::run(installed(QStringLiteral("bin/") + program), arguments, m_elsewhere, privateEnvironment(),
                     timeoutMs);
}

// A Kinema project holding one shipped clip, written as File > Save writes it.
bool TestInstalledTree::writeProject(const char* clip, const QString& path)
{
    Document document;
    std::vector<Clip> clips;
    clips.push_back(prepareClip(test::loadClip(clip), QFileInfo(QString::fromLatin1(clip)).completeBaseName(),
                                QString::fromStdString(test::mocapPath(clip))));
    document.reset(std::move(clips), {}, {});
    QString error;
    const bool saved = ProjectFile::save(document, path, &error);
    if (!saved)
        qWarning("%s", qPrintable(error));
    return saved;
}

void TestInstalledTree::layout()
{
    const QString lib = QStringLiteral(KINEMA_INSTALL_LIBDIR);
    const QString share = QStringLiteral(KINEMA_INSTALL_DATADIR);
    const QString icons = share + QStringLiteral("/icons/hicolor/");
    const QStringList executables = {QStringLiteral("bin/kinema"), QStringLiteral("bin/kinema-cli")};
    for (const QString& file : executables)
        QVERIFY2(QFileInfo(installed(file)).isExecutable(), qPrintable(file));
    const QStringList files = {
        lib + QStringLiteral("/kinema/plugins/libkinema_posepropagation.so"),
        share + QStringLiteral("/applications/org.kinema.Kinema.desktop"),
        share + QStringLiteral("/metainfo/org.kinema.Kinema.metainfo.xml"),
        share + QStringLiteral("/mime/packages/org.kinema.Kinema.xml"),
        icons + QStringLiteral("scalable/apps/org.kinema.Kinema.svg"),
        icons + QStringLiteral("48x48/apps/org.kinema.Kinema.png"),
        icons + QStringLiteral("128x128/apps/org.kinema.Kinema.png"),
        icons + QStringLiteral("256x256/apps/org.kinema.Kinema.png"),
        share + QStringLiteral("/kinema/samples/walk.bvh"),
        lib + QStringLiteral("/cmake/Kinema/KinemaConfig.cmake"),
        lib + QStringLiteral("/cmake/Kinema/KinemaTargets.cmake"),
        QStringLiteral("include/kinema/editing/edittechnique.h"),
    };
    for (const QString& file : files)
        QVERIFY2(QFileInfo(installed(file)).isFile(), qPrintable(file + QStringLiteral(" is not installed")));
    // The PNGs are the sizes their folders say.
    for (int size : {48, 128, 256}) {
        QCOMPARE(QImage(installed(icons + QStringLiteral("%1x%1/apps/org.kinema.Kinema.png").arg(size))).size(),
                 QSize(size, size));
    }
}

void TestInstalledTree::noTestsOrBenches()
{
    QStringList strays;
    QDirIterator it(m_prefix, QDir::Files, QDirIterator::Subdirectories);
    static const QRegularExpression testLike(QStringLiteral("(^|/)(test|bench|fuzz)|testplugin|_test"));
    while (it.hasNext()) {
        const QString relative = QDir(m_prefix).relativeFilePath(it.next());
        if (!relative.startsWith(QLatin1String("include/")) && testLike.match(relative).hasMatch())
            strays << relative;
    }
    QVERIFY2(strays.isEmpty(), qPrintable(strays.join(QLatin1Char(' '))));
}

void TestInstalledTree::librariesFromPrefix()
{
    // Kinema's own libraries resolve inside the moved prefix through the
    // $ORIGIN run paths, for the programs and for the plugin alike.
    const QString canonicalPrefix = QFileInfo(m_prefix).canonicalFilePath();
    const QStringList binaries = {QStringLiteral("bin/kinema"), QStringLiteral("bin/kinema-cli"),
                                  QStringLiteral(KINEMA_INSTALL_LIBDIR "/kinema/plugins/libkinema_posepropagation.so")};
    static const QRegularExpression entry(QStringLiteral("^\\s*(\\S+) => (.+) \\(0x[0-9a-f]+\\)$"));
    for (const QString& binary : binaries) {
        const Run ldd = test::run(QStringLiteral("ldd"), {installed(binary)}, m_elsewhere, privateEnvironment());
        QVERIFY2(ldd.succeeded(), qPrintable(ldd.describe()));
        const QString out = QString::fromLocal8Bit(ldd.out);
        QVERIFY2(!out.contains(QLatin1String("not found")), qPrintable(binary + QStringLiteral(":\n") + out));
        int ours = 0;
        for (const QString& line : out.split(QLatin1Char('\n'))) {
            const QRegularExpressionMatch m = entry.match(line);
            if (!m.hasMatch() || !m.captured(1).startsWith(QLatin1String("libkinema")))
                continue;
            ++ours;
            const QString resolved = QFileInfo(m.captured(2)).canonicalFilePath();
            QVERIFY2(resolved.startsWith(canonicalPrefix + QLatin1Char('/')),
                     qPrintable(binary + QStringLiteral(": ") + line));
        }
        QVERIFY2(ours >= 2, qPrintable(binary + QStringLiteral(" links none of Kinema's libraries?\n") + out));
    }
}

void TestInstalledTree::cliInfoFromElsewhere_data()
{
    QTest::addColumn<QString>("clip");
    QTest::newRow("jump") << QStringLiteral("jump_cmu_01_01.bvh");
    QTest::newRow("run iclone") << QStringLiteral("run_cmu_02_03_iclone.bvh");
}

void TestInstalledTree::cliInfoFromElsewhere()
{
    QFETCH(QString, clip);
    // A relative path, taken from the working directory the program was started in.
    const QString source = QString::fromStdString(test::mocapPath(clip.toUtf8().constData()));
    QFile::remove(QDir(m_elsewhere).filePath(clip));
    QVERIFY(QFile::copy(source, QDir(m_elsewhere).filePath(clip)));
    const Run info =
        runInstalled(QStringLiteral("kinema-cli"), {QStringLiteral("info"), clip, QStringLiteral("--json")});
    QVERIFY2(info.succeeded(), qPrintable(info.describe()));
    const QJsonObject json = QJsonDocument::fromJson(info.out).object();
    QCOMPARE(json.value(QLatin1String("frames")).toInt(-1), test::declaredFrames(source));
    QCOMPARE(json.value(QLatin1String("format")).toString(), QStringLiteral("bvh"));
}

void TestInstalledTree::pluginsFromPrefix()
{
    const Run plugins =
        runInstalled(QStringLiteral("kinema-cli"), {QStringLiteral("plugins"), QStringLiteral("--json")});
    QVERIFY2(plugins.succeeded(), qPrintable(plugins.describe()));
    const QJsonObject json = QJsonDocument::fromJson(plugins.out).object();
    const QString canonicalPrefix = QFileInfo(m_prefix).canonicalFilePath();
    for (const QJsonValue& folder : json.value(QLatin1String("searchPath")).toArray())
        QVERIFY2(folder.toString().startsWith(canonicalPrefix + QLatin1Char('/')) ||
                     folder.toString().startsWith(m_root.path()),
                 qPrintable(QStringLiteral("searched outside the prefix: ") + folder.toString()));
    QJsonObject propagation;
    for (const QJsonValue& plugin : json.value(QLatin1String("loaded")).toArray())
        if (plugin.toObject().value(QLatin1String("id")).toString() == QLatin1String("pose-propagation"))
            propagation = plugin.toObject();
    QVERIFY2(!propagation.isEmpty(), plugins.out.constData());
    QCOMPARE(QFileInfo(propagation.value(QLatin1String("file")).toString()).canonicalFilePath(),
             QFileInfo(installed(QStringLiteral(KINEMA_INSTALL_LIBDIR "/kinema/plugins/libkinema_posepropagation.so")))
                 .canonicalFilePath());
    QVERIFY2(json.value(QLatin1String("refused")).toArray().isEmpty(), plugins.out.constData());
}

void TestInstalledTree::translationsBuiltIn()
{
    // The catalogues are compiled into kinema (the :/i18n resource), so an
    // installed kinema speaks German without any file beside it.
    QProcessEnvironment env = privateEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    const Run help =
        test::run(installed(QStringLiteral("bin/kinema")),
                  {QStringLiteral("--lang"), QStringLiteral("de"), QStringLiteral("--help")}, m_elsewhere, env);
    QVERIFY2(help.succeeded(), qPrintable(help.describe()));
    QVERIFY2(QString::fromUtf8(help.out).contains(QStringLiteral("ein Editor für Motion-Capture-Daten")),
             help.out.constData());
}

void TestInstalledTree::desktopEntryValidates()
{
    const QString desktop = installed(QStringLiteral(KINEMA_INSTALL_DATADIR "/applications/org.kinema.Kinema.desktop"));
    const Run validate = test::runTool(QStringLiteral("desktop-file-validate"), {desktop}, m_elsewhere);
    QVERIFY2(validate.succeeded() && validate.out.trimmed().isEmpty() && validate.err.trimmed().isEmpty(),
             qPrintable(validate.describe()));

    // What it names is there: the program on the prefix's bin, the icon, and
    // a MIME type for Kinema's own projects.
    const QString exec = test::desktopEntryValue(desktop, "Exec");
    QVERIFY2(QFileInfo(installed(QStringLiteral("bin/") + exec.section(QLatin1Char(' '), 0, 0))).isExecutable(),
             qPrintable(exec));
    QCOMPARE(test::desktopEntryValue(desktop, "Icon"), QStringLiteral("org.kinema.Kinema"));
    QVERIFY(test::desktopEntryValue(desktop, "MimeType")
                .split(QLatin1Char(';'))
                .contains(QLatin1String("application/x-kinema-project")));
}

void TestInstalledTree::metainfoValidates()
{
    const QString metainfo =
        installed(QStringLiteral(KINEMA_INSTALL_DATADIR "/metainfo/org.kinema.Kinema.metainfo.xml"));
    // The file alone, then the tree: validate-tree also checks that the
    // launchable's desktop entry and the icon are where the metadata says.
    const QList<QStringList> checks = {{QStringLiteral("validate"), QStringLiteral("--no-net"), metainfo},
                                       {QStringLiteral("validate-tree"), QStringLiteral("--no-net"), m_prefix}};
    for (const QStringList& arguments : checks) {
        const Run validate = test::runTool(QStringLiteral("appstreamcli"), arguments, m_elsewhere);
        QVERIFY2(validate.succeeded(), qPrintable(validate.describe()));
        // Errors and warnings fail it; infos and pedantic notes do not.
        static const QRegularExpression issue(QStringLiteral("^\\s*[EW]: "), QRegularExpression::MultilineOption);
        QVERIFY2(!issue.match(QString::fromUtf8(validate.out + validate.err)).hasMatch(),
                 qPrintable(validate.describe()));
    }
}

void TestInstalledTree::mimeTypes()
{
    // The database a desktop builds from the installed package file (the
    // .deb's dpkg trigger runs the same update-mime-database).
    // The desktop sees the prefix's share folder through $XDG_DATA_DIRS,
    // which QMimeDatabase reads when first used, here.
    const QByteArray system =
        qgetenv("XDG_DATA_DIRS").isEmpty() ? QByteArray("/usr/local/share:/usr/share") : qgetenv("XDG_DATA_DIRS");
    qputenv("XDG_DATA_DIRS", QFile::encodeName(installed(QStringLiteral(KINEMA_INSTALL_DATADIR))) + ':' + system);
    const QString mimeDir = installed(QStringLiteral(KINEMA_INSTALL_DATADIR "/mime"));
    const Run update = test::runTool(QStringLiteral("update-mime-database"), {mimeDir}, m_elsewhere,
                                     QProcessEnvironment::systemEnvironment());
    QVERIFY2(update.succeeded() && update.err.trimmed().isEmpty(), qPrintable(update.describe()));
    QVERIFY(QFileInfo(mimeDir + QStringLiteral("/mime.cache")).isFile());
    const QMimeDatabase db;

    // A project as ProjectFile writes it, recognised by its bytes alone.
    const QString project = m_root.filePath(QStringLiteral("project-without-suffix"));
    QVERIFY(writeProject("run_cmu_02_03_iclone.bvh", project));
    QCOMPARE(db.mimeTypeForFile(project, QMimeDatabase::MatchContent).name(),
             QStringLiteral("application/x-kinema-project"));
    QCOMPARE(db.mimeTypeForFile(QStringLiteral("walk.kinema"), QMimeDatabase::MatchExtension).name(),
             QStringLiteral("application/x-kinema-project"));

    const QString bvh = m_root.filePath(QStringLiteral("clip-without-suffix"));
    QFile::remove(bvh);
    QVERIFY(QFile::copy(QString::fromStdString(test::mocapPath("jump_cmu_01_01.bvh")), bvh));
    const QMimeType bvhType = db.mimeTypeForFile(bvh, QMimeDatabase::MatchContent);
    QCOMPARE(bvhType.name(), QStringLiteral("application/x-bvh"));
    QVERIFY(bvhType.inherits(QStringLiteral("text/plain")));
    QCOMPARE(db.mimeTypeForFile(QStringLiteral("walk.bvh"), QMimeDatabase::MatchExtension).name(),
             QStringLiteral("application/x-bvh"));
    QCOMPARE(db.mimeTypeForFile(QStringLiteral("rig.dae"), QMimeDatabase::MatchExtension).name(),
             QStringLiteral("model/vnd.collada+xml"));

    // Every type the desktop entry claims is one the database knows.
    const QStringList claimed =
        test::desktopEntryValue(
            installed(QStringLiteral(KINEMA_INSTALL_DATADIR "/applications/org.kinema.Kinema.desktop")), "MimeType")
            .split(QLatin1Char(';'), Qt::SkipEmptyParts);
    QVERIFY(claimed.size() >= 4);
    for (const QString& type : claimed)
        QVERIFY2(db.mimeTypeForName(type).isValid(), qPrintable(type));
}

void TestInstalledTree::findPackageFromPrefix()
{
    // A project outside this tree finds the installed package and its
    // targets (configure and generate check the imported targets' files and
    // include folders exist); tests/install/consumer says what it checks.
    const QString build = m_root.filePath(QStringLiteral("consumer-build"));
    QProcessEnvironment env = privateEnvironment();
    env.remove(QStringLiteral("CMAKE_PREFIX_PATH"));
    const Run configure = test::run(QStringLiteral(KINEMA_CMAKE),
                                    {QStringLiteral("-S"), kinema::test::sourceFile("tests/install/consumer"),
                                     QStringLiteral("-B"), build, QStringLiteral("-G"), QStringLiteral("Ninja"),
                                     QStringLiteral("-DCMAKE_PREFIX_PATH=") + m_prefix,
                                     QStringLiteral("-DKINEMA_EXPECTED_PREFIX=") + m_prefix},
                                    m_elsewhere, env, 180000);
    QVERIFY2(configure.succeeded(), qPrintable(configure.describe()));
    QVERIFY2(configure.out.contains("Kinema 0.1"), configure.out.constData());
}

void TestInstalledTree::techniqueExampleFromPrefix()
{
    // examples/technique as a plugin author builds it: against the installed
    // package only, with its own test; then the installed kinema-cli loads
    // it from KINEMA_PLUGIN_PATH and runs it on a clip.
    const QString build = m_root.filePath(QStringLiteral("example-build"));
    QProcessEnvironment env = privateEnvironment();
    env.remove(QStringLiteral("CMAKE_PREFIX_PATH"));
    QElapsedTimer timer;
    timer.start();
    const Run configure = test::run(QStringLiteral(KINEMA_CMAKE),
                                    {QStringLiteral("-S"), kinema::test::sourceFile("examples/technique"),
                                     QStringLiteral("-B"), build, QStringLiteral("-G"), QStringLiteral("Ninja"),
                                     QStringLiteral("-DCMAKE_CXX_COMPILER=" KINEMA_CXX_COMPILER),
                                     QStringLiteral("-DCMAKE_PREFIX_PATH=") + m_prefix},
                                    m_elsewhere, env, 180000);
    QVERIFY2(configure.succeeded(), qPrintable(configure.describe()));
    const Run make = test::run(QStringLiteral(KINEMA_CMAKE),
                               {QStringLiteral("--build"), build, QStringLiteral("-j"), QStringLiteral("2")},
                               m_elsewhere, env, 600000);
    QVERIFY2(make.succeeded(), qPrintable(make.describe()));
    qInfo("the example configured and built in %lld ms", qlonglong(timer.elapsed()));
    const Run ownTest = test::run(QStringLiteral(KINEMA_CTEST),
                                  {QStringLiteral("--test-dir"), build, QStringLiteral("--output-on-failure")},
                                  m_elsewhere, env, 300000);
    QVERIFY2(ownTest.succeeded() && ownTest.out.contains("100% tests passed"), qPrintable(ownTest.describe()));

    const QString pluginDir = build + QStringLiteral("/plugins");
    const QString plugin = QFileInfo(pluginDir + QStringLiteral("/libkinema_smooth.so")).canonicalFilePath();
    QVERIFY2(!plugin.isEmpty(), qPrintable(pluginDir + QStringLiteral(" holds no libkinema_smooth.so")));
    QProcessEnvironment withPlugin = privateEnvironment();
    withPlugin.insert(QStringLiteral("KINEMA_PLUGIN_PATH"), pluginDir);
    const auto cli = [&](const QStringList& arguments) {
        return test::run(installed(QStringLiteral("bin/kinema-cli")), arguments, m_elsewhere, withPlugin);
    };

    const Run plugins = cli({QStringLiteral("plugins"), QStringLiteral("--json")});
    QVERIFY2(plugins.succeeded(), qPrintable(plugins.describe()));
    const QJsonObject listed = QJsonDocument::fromJson(plugins.out).object();
    QStringList loadedFrom;
    for (const QJsonValue& entry : listed.value(QLatin1String("loaded")).toArray())
        if (entry.toObject().value(QLatin1String("id")).toString() == QLatin1String("smooth"))
            loadedFrom << QFileInfo(entry.toObject().value(QLatin1String("file")).toString()).canonicalFilePath();
    QCOMPARE(loadedFrom, QStringList{plugin});
    QVERIFY2(listed.value(QLatin1String("refused")).toArray().isEmpty(), plugins.out.constData());

    // The same writer with and without the edit: the files may differ only
    // in the smoothed joint's channels on the interval's frames.
    const QString clip = QStringLiteral("walk.bvh");
    QFile::remove(QDir(m_elsewhere).filePath(clip));
    QVERIFY(
        QFile::copy(QString::fromStdString(test::mocapPath("walk_cmu_05_01.bvh")), QDir(m_elsewhere).filePath(clip)));
    const Run convert = cli({QStringLiteral("convert"), clip, QStringLiteral("unedited.bvh")});
    QVERIFY2(convert.succeeded(), qPrintable(convert.describe()));
    const Run apply =
        cli({QStringLiteral("apply"), clip, QStringLiteral("--op"),
             QStringLiteral(R"({"technique": "smooth", "joint": "RightForeArm", "interval": [100, 400]})"),
             QStringLiteral("-o"), QStringLiteral("smoothed.bvh"), QStringLiteral("--json")});
    QVERIFY2(apply.succeeded(), qPrintable(apply.describe()));
    const QJsonObject applied =
        QJsonDocument::fromJson(apply.out).object().value(QLatin1String("operations")).toArray().at(0).toObject();
    QCOMPARE(applied.value(QLatin1String("commands")).toArray(), QJsonArray{QStringLiteral("Smooth RightForeArm")});
    QCOMPARE(applied.value(QLatin1String("frames")).toArray(), (QJsonArray{QJsonArray{100, 400}}));
    QCOMPARE(applied.value(QLatin1String("joints")).toArray(), QJsonArray{QStringLiteral("RightForeArm")});

    const QList<QByteArray> unedited = fileLines(QDir(m_elsewhere).filePath(QStringLiteral("unedited.bvh")));
    const QList<QByteArray> smoothed = fileLines(QDir(m_elsewhere).filePath(QStringLiteral("smoothed.bvh")));
    const int frame0 = firstFrameLine(unedited);
    QVERIFY(frame0 > 0);
    QCOMPARE(smoothed.size(), unedited.size());
    QCOMPARE(smoothed.mid(0, frame0), unedited.mid(0, frame0));
    const auto [armColumn, armChannels] = bvhColumns(unedited).value(QStringLiteral("RightForeArm"), {-1, 0});
    QVERIFY(armColumn > 0 && armChannels == 3);
    int changedFrames = 0;
    for (int line = frame0; line < unedited.size(); ++line) {
        const int frame = line - frame0;
        if (frame < 100 || frame > 400) {
            QVERIFY2(smoothed[line] == unedited[line], qPrintable(QStringLiteral("frame %1 changed").arg(frame)));
            continue;
        }
        QList<QByteArray> before = unedited[line].simplified().split(' ');
        QList<QByteArray> after = smoothed[line].simplified().split(' ');
        QCOMPARE(after.size(), before.size());
        changedFrames += after.mid(armColumn, armChannels) != before.mid(armColumn, armChannels) ? 1 : 0;
        before.remove(armColumn, armChannels);
        after.remove(armColumn, armChannels);
        QVERIFY2(after == before, qPrintable(QStringLiteral("frame %1 changed beyond RightForeArm").arg(frame)));
    }
    QVERIFY2(changedFrames > 290, qPrintable(QString::number(changedFrames)));

    // Smoother, read back as any reader would.
    const Motion before = readMotion(QDir(m_elsewhere).filePath(QStringLiteral("unedited.bvh")).toStdString());
    const Motion after = readMotion(QDir(m_elsewhere).filePath(QStringLiteral("smoothed.bvh")).toStdString());
    const int arm = before.skeleton().findJoint("RightForeArm");
    const double was = roughness(before, arm, 100, 400), now = roughness(after, arm, 100, 400);
    qInfo("kinema-cli apply smooth: RightForeArm roughness over 100..400 %.4f -> %.4f rad", was, now);
    QVERIFY2(now < 0.5 * was, qPrintable(QStringLiteral("%1 -> %2").arg(was).arg(now)));
}

void TestInstalledTree::launchAndQuit()
{
    // The window manager-less Xvfb the test runs on; xdotool finds the main
    // window by the process that owns it and types the Quit shortcut.
    QVERIFY2(qEnvironmentVariableIsSet("DISPLAY"), "needs an X display (tests/support/run-with-display gives one)");
    // A project (by a relative path) rather than a bare clip: it opens
    // unmodified, so Quit closes without asking to save.
    const QString project = QStringLiteral("dance.kinema");
    QVERIFY(writeProject("dance_cmu_05_02.bvh", QDir(m_elsewhere).filePath(project)));

    QProcess kinema;
    kinema.setProgram(installed(QStringLiteral("bin/kinema")));
    kinema.setArguments({project});
    kinema.setWorkingDirectory(m_elsewhere);
    QProcessEnvironment env = privateEnvironment();
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    // Mesa's driver is dlclose'd before the exit-time leak check and leaves
    // two 56-byte blocks no suppression can name (tests/support/lsan.supp);
    // the shell's own leaks are checked in-process by tests/app, which keeps
    // the driver mapped. Every other sanitizer report still fails here.
    const QString asan = env.value(QStringLiteral("ASAN_OPTIONS"));
    env.insert(QStringLiteral("ASAN_OPTIONS"), asan + (asan.isEmpty() ? "" : ":") + QStringLiteral("detect_leaks=0"));
    kinema.setProcessEnvironment(env);
    kinema.start();
    QVERIFY2(kinema.waitForStarted(), qPrintable(kinema.errorString()));
    const auto finish = qScopeGuard([&kinema] {
        if (kinema.state() != QProcess::NotRunning) {
            kinema.kill();
            kinema.waitForFinished();
        }
    });

    const QString pid = QString::number(kinema.processId());
    QString window;
    QString title;
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < 120000 && kinema.state() == QProcess::Running) {
        const Run search =
            test::runTool(QStringLiteral("xdotool"),
                          {QStringLiteral("search"), QStringLiteral("--all"), QStringLiteral("--onlyvisible"),
                           QStringLiteral("--pid"), pid, QStringLiteral("--name"), QStringLiteral("Kinema")},
                          m_elsewhere);
        window = QString::fromUtf8(search.out).section(QLatin1Char('\n'), 0, 0).trimmed();
        if (!window.isEmpty()) {
            title = QString::fromUtf8(
                        test::runTool(QStringLiteral("xdotool"), {QStringLiteral("getwindowname"), window}, m_elsewhere)
                            .out)
                        .trimmed();
            if (title.contains(QLatin1String("dance")))
                break;
        }
        QThread::msleep(250);
    }
    QVERIFY2(title.contains(QLatin1String("dance")),
             qPrintable(QStringLiteral("no main window with the project appeared (title '%1'):\n").arg(title) +
                        QString::fromLocal8Bit(kinema.readAllStandardError())));
    qInfo("main window '%s' after %lld ms", qPrintable(title), qlonglong(timer.elapsed()));

    const Run quit =
        test::runTool(QStringLiteral("xdotool"),
                      {QStringLiteral("windowfocus"), QStringLiteral("--sync"), window, QStringLiteral("key"),
                       QStringLiteral("--clearmodifiers"), QStringLiteral("ctrl+q")},
                      m_elsewhere);
    QVERIFY2(quit.succeeded(), qPrintable(quit.describe()));
    QVERIFY2(kinema.waitForFinished(60000), "kinema did not quit on Ctrl+Q");
    const QString log = QString::fromLocal8Bit(kinema.readAllStandardError());
    QCOMPARE(kinema.exitStatus(), QProcess::NormalExit);
    QVERIFY2(kinema.exitCode() == 0, qPrintable(log));
    QVERIFY2(!log.contains(QLatin1String("Sanitizer")) && !log.contains(QLatin1String("runtime error")),
             qPrintable(log));
}

}  // namespace kinema

QTEST_GUILESS_MAIN(kinema::TestInstalledTree)
#include "test_installedtree.moc"
