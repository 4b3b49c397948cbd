// The Pose Tree menu's build dialogs: Embed Clip in Tree and Build Spatial
// Keyframes, on shipped clips. Each is filled and accepted as a user does;
// the node is in the tree with the targets the engine gives, the build is
// one undo step that puts the tree back bit for bit, and the recorded
// operation run headless (in process and by kinema-cli) gives the same tree
// file. A build cancelled from its progress dialog changes nothing.

#include "apptestsupport.h"

#include <documentcontroller.h>
#include <treebuild.h>
#include <treedialogs.h>
#include <treefiles.h>

#include <document/documentcommand.h>
#include <editing/posetreetechnique.h>
#include <editing/techniqueregistry.h>
#include <formats/motionio.h>
#include <posetree/posetreefile.h>

#include "gltestsupport.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QMenuBar>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>

using namespace kinema;
using namespace kinema::test;

namespace {

QString copyClip(const QTemporaryDir& folder, const char* name)
{
    const QString to = QDir(folder.path()).filePath(QString::fromLatin1(name));
    QFile::copy(dataFile((std::string("mocap/") + name).c_str()), to);
    return to;
}

// The tree's files as its writer stages them, at `path`: what "bit for bit"
// is checked against (positions and poses are written to round trip).
QByteArray staged(const SpatialPoseTree& tree, const QString& path)
{
    QByteArray all;
    for (const auto& [file, text] : PoseTreeFile::stage(tree, path.toStdString(), {}).files)
        all += QByteArray::fromStdString(file) + '\n' + QByteArray::fromStdString(text);
    return all;
}

const SpatialPoseTree& onlyTree(const Document& document)
{
    return document.tree(document.treeIds().front())->tree;
}

template <typename Dialog> QPointer<Dialog> openDialog(MainWindow* window, const char* action, const char* name)
{
    auto* trigger = window->findChild<QAction*>(QLatin1String(action));
    if (!trigger || !trigger->isEnabled())
        return nullptr;
    trigger->trigger();
    return window->findChild<Dialog*>(QLatin1String(name));
}

template <typename T> T* child(QWidget* dialog, const char* name)
{
    return dialog->findChild<T*>(QLatin1String(name));
}

void choose(QWidget* dialog, const char* combo, const QVariant& data)
{
    auto* box = child<QComboBox>(dialog, combo);
    QVERIFY2(box, combo);
    const int index = box->findData(data);
    QVERIFY2(index >= 0, qPrintable(data.toString()));
    box->setCurrentIndex(index);
}

QPushButton* okButton(QWidget* dialog)
{
    return child<QDialogButtonBox>(dialog, "buttonBox")->button(QDialogButtonBox::Ok);
}

// The last operation Edit ▸ Save Edit Script would write.
QJsonObject lastRecorded(const Document& document)
{
    const QJsonArray script = editScript(document);
    return script.isEmpty() ? QJsonObject() : script.last().toObject();
}

// The operation run headless on a document holding `start` alone.
QByteArray headless(TechniqueRegistry& registry, DocumentTree start, const QString& fileName,
                    const QJsonObject& operation, const QString& stagePath, QString* message)
{
    Document document;
    std::vector<DocumentTree> trees;
    trees.push_back(std::move(start));
    document.reset({}, std::move(trees), {}, fileName);
    const RunResult result = registry.runOperation(document, kNoClip, operation);
    *message = result.message;
    return result.ok ? staged(onlyTree(document), stagePath) : QByteArray();
}

// A session with a shipped clip (copied into a folder of its own) open as
// the document, and `trees` new pose trees of it (File ▸ New Pose Tree).
struct Session {
    QTemporaryDir folder;
    QString clipPath;
    QString stagePath;  // where tree files are staged for comparison
    std::unique_ptr<Application> app;
    MainWindow* window = nullptr;
    Document& document() const { return app->document(); }
    const Clip& clip() const { return *document().clip(document().selection().clip()); }
};

std::unique_ptr<Session> openSession(const char* clip, int trees = 0)
{
    auto session = std::make_unique<Session>();
    session->clipPath = copyClip(session->folder, clip);
    session->stagePath = QDir(session->folder.path()).filePath(QStringLiteral("tree.kptree.json"));
    session->app = startApplication(QSize(1280, 800));
    if (!session->app)
        return nullptr;
    session->window = session->app->windows().front();
    if (!session->app->files().openClip(session->window, session->clipPath))
        return nullptr;
    for (int t = 0; t < trees; ++t)
        if (!session->app->files().trees().newTree(session->window))
            return nullptr;
    return session;
}

// Clicks OK as a user does; what the status line says after (empty when the
// dialog closed, which a build that worked does).
QString acceptDialog(QDialog* dialog)
{
    QPointer<QDialog> guard(dialog);
    okButton(dialog)->click();
    if (!guard || !guard->isVisible())
        return {};
    const QString status = child<QLabel>(dialog, "statusLabel")->text();
    return status.isEmpty() ? QStringLiteral("(the dialog stayed open without a message)") : status;
}

// The tree file `kinema-cli posetree ARGS -o OUT` writes, staged as the session stages.
QByteArray cliTree(const Session& session, QStringList arguments)
{
    const QString out = QDir(session.folder.path()).filePath(QStringLiteral("cli.kptree.json"));
    arguments << QStringLiteral("-o") << out;
    QProcess cli;
    cli.start(cliExecutable(), QStringList{QStringLiteral("posetree")} + arguments);
    if (!cli.waitForFinished(300000) || cli.exitCode() != 0)
        return {};
    return staged(PoseTreeFile::read(out.toStdString()), session.stagePath);
}

}  // namespace

class TestTreeDialogs : public QObject {
    Q_OBJECT

private slots:
    // Mesa's driver must stay mapped for the exit-time leak check (gltestsupport.h).
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }

    void theMenuEntriesNeedAClipWithAFile()
    {
        auto app = startApplication(QSize(1280, 800));
        QVERIFY(app);
        MainWindow* window = app->windows().front();
        auto* embed = window->findChild<QAction*>(QStringLiteral("actionEmbedClip"));
        auto* keyframes = window->findChild<QAction*>(QStringLiteral("actionBuildSpatialKeyframes"));
        QVERIFY(embed && keyframes);
        QVERIFY(window->findChild<QMenu*>(QStringLiteral("menuPoseTree")));
        // The sample is a clip with its file.
        QVERIFY(embed->isEnabled() && keyframes->isEnabled());
        app->document().reset({}, {}, QString());
        QVERIFY(!embed->isEnabled() && !keyframes->isEnabled());
        QVERIFY(!embed->statusTip().isEmpty());
    }

    void embedIntoNoTreeMakesOneInOneUndoStep()
    {
        const auto session = openSession("walk_cmu_05_01.bvh");
        QVERIFY(session);
        Document& document = session->document();
        QVERIFY(document.treeIds().empty());
        const int frames = session->clip().motion.frameCount();

        QPointer<EmbedClipDialog> dialog =
            openDialog<EmbedClipDialog>(session->window, "actionEmbedClip", "embedClipDialog");
        QVERIFY(dialog);
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        // Defaults: the selected clip, all of it, PCA 2D, a new tree whose root the node becomes.
        QCOMPARE(dialog->clip(), document.selection().clip());
        QCOMPARE(child<QSpinBox>(dialog, "fromSpin")->value(), 0);
        QCOMPARE(child<QSpinBox>(dialog, "toSpin")->value(), frames - 1);
        QCOMPARE(dialog->tree(), kNoPoseTree);
        QCOMPARE(dialog->parentNode(), kNoPoseTreeNode);
        QVERIFY(okButton(dialog)->isEnabled());
        settle();
        saveScreenshot(dialog, QStringLiteral("embed-clip-dialog"));
        const QJsonObject asked = dialog->operation();

        const int commands = document.undoStack().count();
        const QString status = acceptDialog(dialog);
        QVERIFY2(status.isEmpty(), qPrintable(status));
        QCOMPARE(document.undoStack().count(), commands + 1);
        QCOMPARE(document.treeIds().size(), size_t(1));
        const PoseTreeId id = document.treeIds().front();
        const SpatialPoseTree& tree = document.tree(id)->tree;
        QCOMPARE(tree.nodeIds().size(), size_t(1));
        const PoseTreeNode* node = tree.node(tree.root());
        QVERIFY(node);
        QCOMPARE(node->dims, 2);
        QCOMPARE(int(node->targets.size()), frames);  // every frame of a walk is a pose of its own
        QCOMPARE(document.selection().tree(), id);
        QCOMPARE(document.selection().node(), node->id);
        for (const char* dock : {"poseTreeDock", "controlSpaceDock"})
            QVERIFY(session->window->findChild<QDockWidget*>(QLatin1String(dock))->isVisible());

        const QByteArray built = staged(tree, session->stagePath);
        const QJsonObject recorded = lastRecorded(document);
        QCOMPARE(recorded.value("action").toString(), QStringLiteral("embed"));
        QCOMPARE(recorded.value("layout").toString(), asked.value("layout").toString());
        QCOMPARE(recorded.value("clip").toString(), QFileInfo(session->clipPath).absoluteFilePath());
        QString message;
        QCOMPARE(headless(session->app->registry(), PoseTreeFiles::emptyTreeOf(session->clip()), document.fileName(),
                          recorded, session->stagePath, &message),
                 built);
        QCOMPARE(cliTree(*session, {QStringLiteral("embed"), session->clipPath}), built);

        document.undoStack().undo();
        QVERIFY(document.treeIds().empty());
        document.undoStack().redo();
        QCOMPARE(document.treeIds().size(), size_t(1));
        QCOMPARE(staged(onlyTree(document), session->stagePath), built);
    }

    void embedAJointPathUnderTheRoot()
    {
        const auto session = openSession("runleap_cmu_49_04_makehuman.bvh", 1);
        QVERIFY(session);
        Document& document = session->document();
        const PoseTreeId id = document.treeIds().front();
        const DocumentTree startEntry = *document.tree(id);
        const PoseTreeNodeId root = startEntry.tree.root();
        const QByteArray before = staged(startEntry.tree, session->stagePath);

        QPointer<EmbedClipDialog> dialog =
            openDialog<EmbedClipDialog>(session->window, "actionEmbedClip", "embedClipDialog");
        QVERIFY(dialog);
        QCOMPARE(dialog->tree(), id);
        QCOMPARE(dialog->parentNode(), root);
        choose(dialog, "layoutCombo", QStringLiteral("joint"));
        auto* joint = child<QComboBox>(dialog, "jointCombo");
        QVERIFY(joint->isEnabled());
        joint->setCurrentIndex(joint->findText(QStringLiteral("rhand")));
        QVERIFY(joint->currentIndex() >= 0);
        child<QSpinBox>(dialog, "fromSpin")->setValue(40);
        child<QSpinBox>(dialog, "toSpin")->setValue(199);
        QVERIFY(child<QLabel>(dialog, "frameInfoLabel")->text().contains(QStringLiteral("160")));
        settle();
        saveScreenshot(dialog, QStringLiteral("embed-clip-dialog-joint"));
        const int commands = document.undoStack().count();
        const QString status = acceptDialog(dialog);
        QVERIFY2(status.isEmpty(), qPrintable(status));

        const SpatialPoseTree& tree = document.tree(id)->tree;
        QCOMPARE(document.undoStack().count(), commands + 1);
        QCOMPARE(tree.nodeIds().size(), size_t(2));
        const PoseTreeNode* node = tree.node(document.selection().node());
        QVERIFY(node && node->id != root);
        QCOMPARE(node->parent, root);
        QCOMPARE(node->dims, 3);
        QCOMPARE(node->firstFrame, 40);
        // A target per frame, less frames where the hand stands still (they share one).
        QVERIFY(int(node->targets.size()) <= 160 && node->targets.size() >= 100);
        QCOMPARE(node->cursor.keyCount(), 160);
        const QByteArray built = staged(tree, session->stagePath);

        const QJsonObject recorded = lastRecorded(document);
        QCOMPARE(recorded.value("layout").toString(), QStringLiteral("joint:rhand"));
        QCOMPARE(recorded.value("from").toInt(), 40);
        QCOMPARE(recorded.value("to").toInt(), 199);
        QCOMPARE(recorded.value("parent").toInt(), root);
        QString message;
        QCOMPARE(
            headless(session->app->registry(), startEntry, document.fileName(), recorded, session->stagePath, &message),
            built);

        document.undoStack().undo();
        QCOMPARE(staged(document.tree(id)->tree, session->stagePath), before);
        document.undoStack().redo();
        QCOMPARE(staged(document.tree(id)->tree, session->stagePath), built);
    }

    void spatialKeyframesAsTheHeadlessOperation()
    {
        const auto session = openSession("walk_cmu_05_01.bvh");
        QVERIFY(session);
        Document& document = session->document();

        QPointer<SpatialKeyframesDialog> dialog = openDialog<SpatialKeyframesDialog>(
            session->window, "actionBuildSpatialKeyframes", "spatialKeyframesDialog");
        QVERIFY(dialog);
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        QCOMPARE(child<QComboBox>(dialog, "layoutCombo")->currentData().toString(), QStringLiteral("spiral"));
        QVERIFY(!child<QComboBox>(dialog, "projectionCombo")->isEnabled());
        // 10 % of 599 frames.
        QVERIFY2(child<QLabel>(dialog, "keyCountLabel")->text().startsWith(QStringLiteral("60 ")),
                 qPrintable(child<QLabel>(dialog, "keyCountLabel")->text()));
        child<QDoubleSpinBox>(dialog, "ratioSpin")->setValue(5.0);
        QVERIFY(child<QLabel>(dialog, "keyCountLabel")->text().startsWith(QStringLiteral("30 ")));
        settle();
        saveScreenshot(dialog, QStringLiteral("spatial-keyframes-dialog"));
        const int commands = document.undoStack().count();
        const QString status = acceptDialog(dialog);
        QVERIFY2(status.isEmpty(), qPrintable(status));

        QCOMPARE(document.undoStack().count(), commands + 1);
        const SpatialPoseTree& tree = onlyTree(document);
        const PoseTreeNode* node = tree.node(document.selection().node());
        QVERIFY(node);
        QCOMPARE(node->dims, 2);
        QCOMPARE(int(node->targets.size()), 30);  // the walk's key poses are all different
        QCOMPARE(node->cursor.keyCount(), session->clip().motion.frameCount());
        const QJsonObject recorded = lastRecorded(document);
        QCOMPARE(recorded.value("action").toString(), QStringLiteral("keyframe"));
        QCOMPARE(recorded.value("ratio").toDouble(), 0.05);
        QCOMPARE(recorded.value("layout").toString(), QStringLiteral("spiral"));
        QCOMPARE(recorded.value("keys").toString(), QStringLiteral("simplify"));

        const QByteArray built = staged(tree, session->stagePath);
        QString message;
        QCOMPARE(headless(session->app->registry(), PoseTreeFiles::emptyTreeOf(session->clip()), document.fileName(),
                          recorded, session->stagePath, &message),
                 built);
        QCOMPARE(cliTree(*session, {QStringLiteral("keyframe"), session->clipPath, QStringLiteral("--ratio"),
                                    QStringLiteral("0.05")}),
                 built);

        document.undoStack().undo();
        QVERIFY(document.treeIds().empty());
    }

    void aProjectionLayoutIntoASecondTree()
    {
        const auto session = openSession("runleap_cmu_49_04_makehuman.bvh", 2);
        QVERIFY(session);
        Document& document = session->document();
        QCOMPARE(document.treeIds().size(), size_t(2));
        const PoseTreeId second = document.treeIds().back();
        const DocumentTree startEntry = *document.tree(second);
        const QByteArray before = staged(startEntry.tree, session->stagePath);
        const QByteArray first = staged(document.tree(document.treeIds().front())->tree, session->stagePath);

        QPointer<SpatialKeyframesDialog> dialog = openDialog<SpatialKeyframesDialog>(
            session->window, "actionBuildSpatialKeyframes", "spatialKeyframesDialog");
        QVERIFY(dialog);
        QCOMPARE(dialog->tree(), second);  // the selected tree
        choose(dialog, "keysCombo", QStringLiteral("cluster"));
        choose(dialog, "layoutCombo", QStringLiteral("projection"));
        QVERIFY(child<QComboBox>(dialog, "projectionCombo")->isEnabled());
        choose(dialog, "projectionCombo", QStringLiteral("mds"));
        settle();
        saveScreenshot(dialog, QStringLiteral("spatial-keyframes-dialog-projection"));
        const QString status = acceptDialog(dialog);
        QVERIFY2(status.isEmpty(), qPrintable(status));

        const QJsonObject recorded = lastRecorded(document);
        QCOMPARE(recorded.value("tree").toInt(), second);  // the document holds two
        QCOMPARE(recorded.value("projection").toString(), QStringLiteral("mds"));
        QCOMPARE(recorded.value("keys").toString(), QStringLiteral("cluster"));
        const SpatialPoseTree& tree = document.tree(second)->tree;
        const PoseTreeNode* node = tree.node(document.selection().node());
        QVERIFY(node && node->parent == tree.root());
        QVERIFY(node->targets.size() >= 20 && node->targets.size() <= 25);  // 10 % of 252 frames
        QCOMPARE(staged(document.tree(document.treeIds().front())->tree, session->stagePath), first);
        QJsonObject alone = recorded;
        alone.remove(QStringLiteral("tree"));
        QString message;
        QCOMPARE(
            headless(session->app->registry(), startEntry, document.fileName(), alone, session->stagePath, &message),
            staged(tree, session->stagePath));
        document.undoStack().undo();
        QCOMPARE(staged(document.tree(second)->tree, session->stagePath), before);
    }

    void aClipEditedSinceItsFileWasReadIsRefused()
    {
        const auto session = openSession("walk_cmu_05_01.bvh");
        QVERIFY(session);
        Document& document = session->document();
        const Clip& clip = session->clip();
        QVERIFY(clip.keyPoses.frames.size() > 2);
        const QJsonObject rotate{{"technique", "pose-propagation"},
                                 {"keyFrame", clip.keyPoses.frames[clip.keyPoses.frames.size() / 2]},
                                 {"joint", "RightArm"},
                                 {"rotation", QJsonArray{0.0, 0.0, 20.0}}};
        const RunResult edited = session->app->registry().runOperation(document, document.selection().clip(), rotate);
        QVERIFY2(edited.ok, qPrintable(edited.message));
        const int commands = document.undoStack().count();

        QPointer<EmbedClipDialog> dialog =
            openDialog<EmbedClipDialog>(session->window, "actionEmbedClip", "embedClipDialog");
        QVERIFY(dialog);
        const QString status = acceptDialog(dialog);
        QVERIFY2(status.contains(QStringLiteral("has edits its file")), qPrintable(status));
        QCOMPARE(document.undoStack().count(), commands);
        QVERIFY(document.treeIds().empty());
        dialog->reject();
    }

    void theTechniqueReportsProgressAndACancelChangesNothing()
    {
        QTemporaryDir folder;
        const QString clipPath = copyClip(folder, "walk_cmu_05_01.bvh");
        Document document;
        Clip clip;
        clip.name = QStringLiteral("walk");
        clip.motion = readMotion(clipPath.toStdString());
        std::vector<DocumentTree> trees;
        trees.push_back(PoseTreeFiles::emptyTreeOf(clip));
        document.reset({}, std::move(trees), {}, QString());
        const QString stagePath = QDir(folder.path()).filePath(QStringLiteral("tree.kptree.json"));
        const QByteArray before = staged(onlyTree(document), stagePath);
        const QJsonObject op{{"technique", "posetree"}, {"action", "keyframe"}, {"clip", clipPath}};
        std::vector<double> reported;
        PoseTreeTechnique technique;
        technique.setProgress([&reported](double f) {
            reported.push_back(f);
            return f < 0.45;
        });
        const RunResult cancelled = technique.run(document, kNoClip, op);
        QVERIFY(!cancelled.ok);
        QVERIFY2(cancelled.message.contains(QStringLiteral("cancelled")), qPrintable(cancelled.message));
        QVERIFY(reported.size() >= 2);
        QVERIFY(std::is_sorted(reported.begin(), reported.end()));
        QVERIFY(reported.back() >= 0.45 && reported.back() < 0.9);  // stopped before the solve
        QCOMPARE(document.undoStack().count(), 0);
        QCOMPARE(staged(onlyTree(document), stagePath), before);

        reported.clear();
        technique.setProgress([&reported](double f) {
            reported.push_back(f);
            return true;
        });
        QVERIFY(technique.run(document, kNoClip, op).ok);
        QCOMPARE(document.undoStack().count(), 1);
        QVERIFY(!reported.empty() && reported.back() == 1.0);
    }

    void cancellingFromTheProgressDialogChangesNothing()
    {
        const auto session = openSession("long_basketball_cmu_06_13.bvh", 1);
        QVERIFY(session);
        Document& document = session->document();
        const PoseTreeId id = document.treeIds().front();
        const QByteArray before = staged(document.tree(id)->tree, session->stagePath);
        const int commands = document.undoStack().count();

        QPointer<SpatialKeyframesDialog> dialog = openDialog<SpatialKeyframesDialog>(
            session->window, "actionBuildSpatialKeyframes", "spatialKeyframesDialog");
        QVERIFY(dialog);
        QString shot;
        ModalAnswer cancel(QStringLiteral("progressDialog"), [&shot](QWidget* w) {
            auto* progress = qobject_cast<QProgressDialog*>(w);
            QVERIFY(progress);
            shot = saveScreenshot(w, QStringLiteral("spatial-keyframes-progress"));
            progress->findChild<QPushButton*>()->click();
        });
        QElapsedTimer clock;
        clock.start();
        const QString status = acceptDialog(dialog);
        const qint64 ms = clock.elapsed();
        QVERIFY(cancel.answered());
        qInfo("build of 4,906 frames cancelled from its progress dialog; returned after %lld ms", ms);
        // The dialog stays, saying what happened.
        QCOMPARE(status, QCoreApplication::translate("kinema::TreeBuild", "Cancelled: nothing was added."));
        QVERIFY(dialog && dialog->isVisible());
        QCOMPARE(document.undoStack().count(), commands);
        QCOMPARE(document.treeIds().size(), size_t(1));
        QCOMPARE(staged(document.tree(id)->tree, session->stagePath), before);
        QVERIFY(!shot.isEmpty());
        dialog->reject();
    }
};

QTEST_MAIN(TestTreeDialogs)
#include "test_treedialogs.moc"
