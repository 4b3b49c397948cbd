#include "documenttestutil.h"
#include "testdata.h"

#include <document/autosave.h>
#include <document/document.h>
#include <document/documentcommand.h>
#include <document/projectfile.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace kinema;
using kinema::test::sameMotionBits;

namespace {

void writeJson(const QString& path, const QJsonObject& object)
{
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(object).toJson());
}

QString ownStartTime()
{
    QFile stat(QStringLiteral("/proc/self/stat"));
    if (!stat.open(QIODevice::ReadOnly))
        return {};
    const QByteArray text = stat.readAll();
    return QString::fromLatin1(text.mid(text.lastIndexOf(')') + 1).simplified().split(' ').value(19));
}

}  // namespace

class TestAutosave : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void writesOnlyWhenChanged();
    void savedDocumentRemovesAutosave();
    void liveOwnerNotOffered();
    void killedSessionIsRecovered();
    void recycledPidIsNotTheOwner();
    void brokenRecordsSkipped();
    void failureIsReported();
    void timerTicks();

private:
    MotionEditCommand* edit(Document& document, std::uint64_t seed);

    Clip m_walk;
};

void TestAutosave::initTestCase()
{
    m_walk.name = QStringLiteral("walk");
    m_walk.motion = test::loadClip("walk_cmu_05_01.bvh");
}

MotionEditCommand* TestAutosave::edit(Document& document, std::uint64_t seed)
{
    const ClipId id = document.firstClip();
    MotionDelta delta =
        MotionDelta::capture(document.clip(id)->motion, {{40, 60}}, JointMask::all(m_walk.motion.jointCount()));
    test::editAfter(delta, seed);
    return new MotionEditCommand(document, id, std::move(delta), QStringLiteral("edit"));
}

void TestAutosave::writesOnlyWhenChanged()
{
    QTemporaryDir dir;
    Document document;
    Autosave autosave(document, dir.path());
    QSignalSpy saved(&autosave, &Autosave::saved);
    QVERIFY(!autosave.hasUnsavedChanges());
    QVERIFY(autosave.saveNow());
    QCOMPARE(saved.count(), 0);  // nothing to keep
    QVERIFY(!QFileInfo::exists(autosave.sessionPath()));

    document.undoStack().push(new AddClipCommand(document, m_walk));
    QVERIFY(autosave.hasUnsavedChanges());
    QVERIFY(autosave.saveNow());
    QCOMPARE(saved.count(), 1);
    QVERIFY(QFileInfo::exists(autosave.sessionPath()));
    QVERIFY(autosave.sessionPath().startsWith(dir.path()));
    QVERIFY(!autosave.hasUnsavedChanges());
    QVERIFY(autosave.saveNow());
    QCOMPARE(saved.count(), 1);  // unchanged: not written again

    document.undoStack().push(edit(document, 1));
    QVERIFY(autosave.saveNow());
    QCOMPARE(saved.count(), 2);
    std::vector<Clip> clips;
    QString error;
    QVERIFY2(ProjectFile::load(autosave.sessionPath(), &clips, nullptr, &error), qPrintable(error));
    QVERIFY(sameMotionBits(clips[0].motion, document.clip(document.firstClip())->motion));

    // An undo is a change too.
    document.undoStack().undo();
    QVERIFY(autosave.hasUnsavedChanges());
    QVERIFY(autosave.saveNow());
    QCOMPARE(saved.count(), 3);

    autosave.discard();
    QVERIFY(!QFileInfo::exists(autosave.sessionPath()));
    QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
}

void TestAutosave::savedDocumentRemovesAutosave()
{
    QTemporaryDir dir;
    Document document;
    Autosave autosave(document, dir.path());
    document.undoStack().push(new AddClipCommand(document, m_walk));
    QVERIFY(autosave.saveNow());
    QVERIFY(QFileInfo::exists(autosave.sessionPath()));
    // The user saved: the project file holds everything, the autosave goes.
    document.undoStack().setClean();
    QVERIFY(!autosave.hasUnsavedChanges());
    QVERIFY(autosave.saveNow());
    QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
}

void TestAutosave::liveOwnerNotOffered()
{
    QTemporaryDir dir;
    Document document;
    Autosave autosave(document, dir.path());
    document.undoStack().push(new AddClipCommand(document, m_walk));
    QVERIFY(autosave.saveNow());
    QVERIFY(QFileInfo::exists(autosave.sessionPath()));
    QVERIFY(Autosave::findRecoverable(dir.path()).empty());  // this process is running
    autosave.discard();
}

void TestAutosave::killedSessionIsRecovered()
{
    QTemporaryDir dir;
    const QString projectName = QStringLiteral("/home/someone/walk edit.kinema");
    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QStringLiteral(KINEMA_AUTOSAVE_CHILD),
                {dir.path(), QString::fromStdString(test::mocapPath("walk_cmu_05_01.bvh")), projectName});
    QVERIFY2(child.waitForStarted(), qPrintable(child.errorString()));
    const qint64 childPid = child.processId();
    QByteArray line;
    while (!line.contains('\n') && child.state() == QProcess::Running && child.waitForReadyRead(60000))
        line += child.readAllStandardOutput();
    QVERIFY2(line.startsWith("saved "), line.constData());
    const QString sessionPath = QString::fromUtf8(line.mid(6).trimmed());
    QVERIFY(QFileInfo::exists(sessionPath));

    // Still running: not offered.
    QVERIFY(Autosave::findRecoverable(dir.path()).empty());

    child.kill();  // SIGKILL: no chance to clean up, like a crash
    QVERIFY(child.waitForFinished(30000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);

    const std::vector<RecoverableAutosave> found = Autosave::findRecoverable(dir.path());
    QCOMPARE(found.size(), std::size_t(1));
    const RecoverableAutosave& candidate = found[0];
    QCOMPARE(candidate.path, sessionPath);
    QCOMPARE(candidate.projectFileName, projectName);
    QCOMPARE(candidate.ownerPid, childPid);
    QVERIFY(candidate.savedAt.isValid());
    QVERIFY(qAbs(candidate.savedAt.secsTo(QDateTime::currentDateTimeUtc())) < 600);

    std::vector<Clip> clips;
    QString error;
    QVERIFY2(ProjectFile::load(candidate.path, &clips, nullptr, &error), qPrintable(error));
    QCOMPARE(clips.size(), std::size_t(1));
    Motion expected = m_walk.motion;
    MotionDelta delta = MotionDelta::capture(expected, {{40, 60}}, JointMask::all(expected.jointCount()));
    test::editAfter(delta, 2024);
    delta.applyAfter(expected);
    QVERIFY(sameMotionBits(clips[0].motion, expected));

    QVERIFY(Autosave::removeRecoverable(candidate));
    QVERIFY(Autosave::findRecoverable(dir.path()).empty());
    QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
}

void TestAutosave::recycledPidIsNotTheOwner()
{
    // A record naming this (running) process's pid but another start time:
    // the owner died and the kernel gave its pid to someone else.
    QTemporaryDir dir;
    QVERIFY(!ownStartTime().isEmpty());
    Document document;
    document.undoStack().push(new AddClipCommand(document, m_walk));
    QVERIFY(ProjectFile::save(document, dir.filePath(QStringLiteral("old.kinema")), nullptr));
    const qint64 pid = QCoreApplication::applicationPid();
    QJsonObject record{{QStringLiteral("format"), QStringLiteral("kinema-autosave")},
                       {QStringLiteral("version"), 1},
                       {QStringLiteral("pid"), pid},
                       {QStringLiteral("startTime"), QStringLiteral("1")},
                       {QStringLiteral("data"), QStringLiteral("old.kinema")},
                       {QStringLiteral("project"), QString()},
                       {QStringLiteral("savedAt"), QStringLiteral("2024-01-02T03:04:05.000Z")}};
    writeJson(dir.filePath(QStringLiteral("old.owner.json")), record);
    auto found = Autosave::findRecoverable(dir.path());
    QCOMPARE(found.size(), std::size_t(1));
    QCOMPARE(found[0].savedAt, QDateTime(QDate(2024, 1, 2), QTime(3, 4, 5), Qt::UTC));
    // With this process's real start time it is a live session's.
    record.insert(QStringLiteral("startTime"), ownStartTime());
    writeJson(dir.filePath(QStringLiteral("old.owner.json")), record);
    QVERIFY(Autosave::findRecoverable(dir.path()).empty());
    // Another boot: every owner is gone.
    record.insert(QStringLiteral("bootId"), QStringLiteral("not-this-boot"));
    writeJson(dir.filePath(QStringLiteral("old.owner.json")), record);
    QCOMPARE(Autosave::findRecoverable(dir.path()).size(), std::size_t(1));
}

void TestAutosave::brokenRecordsSkipped()
{
    QTemporaryDir dir;
    QFile junk(dir.filePath(QStringLiteral("junk.owner.json")));
    QVERIFY(junk.open(QIODevice::WriteOnly));
    junk.write("{not json");
    junk.close();
    // A record pointing outside its folder, and one whose data is missing.
    writeJson(dir.filePath(QStringLiteral("escape.owner.json")),
              {{QStringLiteral("format"), QStringLiteral("kinema-autosave")},
               {QStringLiteral("version"), 1},
               {QStringLiteral("pid"), 1 << 30},
               {QStringLiteral("data"), QStringLiteral("../../etc/passwd")}});
    writeJson(dir.filePath(QStringLiteral("gone.owner.json")),
              {{QStringLiteral("format"), QStringLiteral("kinema-autosave")},
               {QStringLiteral("version"), 1},
               {QStringLiteral("pid"), 1 << 30},
               {QStringLiteral("data"), QStringLiteral("gone.kinema")}});
    QVERIFY(Autosave::findRecoverable(dir.path()).empty());
    QVERIFY(Autosave::findRecoverable(dir.filePath(QStringLiteral("no-such-folder"))).empty());
}

void TestAutosave::failureIsReported()
{
    // The autosave folder cannot be made: a file stands where it should be.
    QTemporaryDir dir;
    QFile blocker(dir.filePath(QStringLiteral("blocked")));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    Document document;
    Autosave autosave(document, dir.filePath(QStringLiteral("blocked/autosave")));
    QSignalSpy failed(&autosave, &Autosave::failed);
    document.undoStack().push(new AddClipCommand(document, m_walk));
    QString error;
    QVERIFY(!autosave.saveNow(&error));
    QCOMPARE(failed.count(), 1);
    QVERIFY2(error.contains(QStringLiteral("blocked")), qPrintable(error));
    QVERIFY(autosave.hasUnsavedChanges());  // tried again on the next tick
}

void TestAutosave::timerTicks()
{
    QTemporaryDir dir;
    Document document;
    Autosave autosave(document, dir.path());
    QCOMPARE(autosave.intervalSeconds(), 120);
    autosave.setIntervalSeconds(0);
    QCOMPARE(autosave.intervalSeconds(), 1);
    QSignalSpy saved(&autosave, &Autosave::saved);
    document.undoStack().push(new AddClipCommand(document, m_walk));
    autosave.start();
    QVERIFY(autosave.isActive());
    QVERIFY(saved.wait(10000));
    autosave.stop();
    QVERIFY(!autosave.isActive());
    autosave.discard();
    QCOMPARE(Autosave::defaultFolder().endsWith(QStringLiteral("/autosave")), true);
}

QTEST_GUILESS_MAIN(TestAutosave)
#include "test_autosave.moc"
