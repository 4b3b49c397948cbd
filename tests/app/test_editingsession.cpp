// The editing chain end to end in a real window: view -> plugin -> command ->
// document -> every view, then undo, redo, save and reopen; and the timeline
// paper's study task 1 done the way a user does it, with its edit script.

#include "apptestsupport.h"
#include "apptestviews.h"
#include "gltestsupport.h"

#include <translations.h>

#include "../plugins/propagationtestutil.h"

#include <editing/editscript.h>
#include <motion/rotation.h>
#include <views/figuregeometry.h>
#include <views/osgviewport.h>
#include <views/poseeditorview.h>
#include <views/timelineview.h>

#include <testpaths.h>

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QProcess>
#include <QRegularExpression>
#include <QSettings>
#include <QSlider>

#include <algorithm>
#include <numbers>

using namespace kinema;
using namespace kinema::test;

namespace {

QAction* action(QWidget* window, const char* name)
{
    return window->findChild<QAction*>(QLatin1String(name));
}

// Every selected key pose, read from the panel's list as the user sees it.
std::vector<int> listedKeyPoses(QWidget* window)
{
    auto* list = window->findChild<QListWidget*>(QStringLiteral("selectedKeyPoses"));
    std::vector<int> out;
    if (!list)
        return out;
    for (int row = 0; row < list->count(); ++row)
        out.push_back(list->item(row)->data(Qt::UserRole).toInt());
    std::sort(out.begin(), out.end());
    return out;
}

// What the user sees: the whole window, and each view's dock cut out of it
// (a dock's own winId() would make it a native window and cost the 3D views
// their GL context).
void screenshotViews(MainWindow* window, const QString& stage)
{
    const QString path = saveScreenshot(window, QStringLiteral("editing_%1_window").arg(stage));
    const QImage shot(path);
    QVERIFY(!shot.isNull());
    const double scale = shot.width() / double(window->width());
    for (const char* dock :
         {"timelineDock", "poseEditorDock", "curveEditorDock", "undoHistoryDock", "panelDock.pose-propagation"}) {
        auto* widget = window->findChild<QDockWidget*>(QLatin1String(dock));
        if (!widget || !widget->isVisible() || widget->isFloating())
            continue;
        const QRect area(widget->mapTo(window, QPoint(0, 0)) * scale, widget->size() * scale);
        QVERIFY(shot.copy(area).save(QFileInfo(path).absolutePath() +
                                     QStringLiteral("/app_editing_%1_%2.png").arg(stage, QLatin1String(dock))));
    }
}

}  // namespace

class TestEditingSession : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void initTestCase() { setApplicationIdentity(); }
    void init() { QSettings().clear(); }
    void editThroughTheWindow();
    void studyTaskOne();

private:
    std::unique_ptr<Application> startApp();
    // As main() does: the system's language, English (with its plural forms)
    // when there is no catalogue for it.
    Translations m_translations{QString()};
};

std::unique_ptr<Application> TestEditingSession::startApp()
{
    // The whole window on Xvfb's screen, so the screenshots show all of it.
    const QSize screen = QGuiApplication::primaryScreen()->availableGeometry().size();
    return startApplication(screen.boundedTo(QSize(1600, 1000)));
}

void TestEditingSession::editThroughTheWindow()
{
    auto app = startApp();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    Document& document = app->document();
    const ClipId clipId = document.firstClip();
    const Motion original = document.clip(clipId)->motion;
    auto* timeline = window->findChild<TimelineView*>();
    auto* editor = window->findChild<PoseEditorView*>();
    QVERIFY(timeline && editor);
    settle();

    // Choose a key pose on the timeline: the similar ones are selected too,
    // exactly those eq. 1 finds at the panel's threshold (0.7).
    auto* threshold = window->findChild<QSlider*>(QStringLiteral("threshold"));
    QVERIFY(threshold);
    constexpr int kChosen = 108;
    clickKeyPose(timeline, kChosen);
    const SelectionModel& selection = document.selection();
    QCOMPARE(selection.chosenKeyFrame(), kChosen);
    const std::vector<int>& keys = document.clip(clipId)->keyPoses.frames;
    std::vector<int> similar;
    for (int k : keys)
        if (k == kChosen || document.similarity(clipId).similarity(kChosen, k) >= selection.threshold())
            similar.push_back(k);
    QCOMPARE(selection.threshold(), 0.7);
    QVERIFY2(similar.size() >= 3, "a walk repeats its poses");
    QCOMPARE(selection.keyFrames(), similar);
    QCOMPARE(listedKeyPoses(window), similar);
    QCOMPARE(editor->shownFrame(), kChosen);

    // Pick the right shoulder in the pose editor and type a new angle.
    const Skeleton& skeleton = original.skeleton();
    const int shoulder = skeleton.roleJoint(JointRole::RightShoulder);
    pickJoint(editor, shoulder);
    QCOMPARE(selection.joint(), shoulder);
    QVERIFY(editor->isEditable());
    QDoubleSpinBox* field = editor->angleField(2);
    const RotationOrder order = skeleton.joint(shoulder).rotationOrder;
    const Eigen::Quaterniond current = original.rotation(kChosen, shoulder);
    const Eigen::Vector3d shown(editor->angleField(0)->value(), editor->angleField(1)->value(), field->value());
    Eigen::Vector3d wanted = eulerFromQuaternion(current, order, &shown);
    wanted.z() = std::round(shown.z()) + 15.0;
    field->setFocus();
    field->selectAll();
    QTest::keyClicks(field, QString::number(wanted.z(), 'f', 2));
    QTest::keyClick(field, Qt::Key_Return);
    QCOMPARE(document.undoStack().count(), 1);
    QVERIFY(document.isModified());
    QVERIFY(window->isWindowModified());
    settle();
    screenshotViews(window, QStringLiteral("after"));

    // The propagated result, checked against what the paper asks for: every
    // selected key pose gets the same local offset (clamped by the limits),
    // only the shoulder (and the root, if a foot had to be lifted) changes,
    // and every frame outside the bars is bit-exact.
    const Motion edited = document.clip(clipId)->motion;
    const Eigen::Quaterniond offset = current.conjugate() * quaternionFromEuler(wanted, order);
    QVERIFY(quaternionError(edited.rotation(kChosen, shoulder), current * offset) <= 1e-12);
    const auto* command = dynamic_cast<const MotionEditCommand*>(document.undoStack().command(0));
    QVERIFY(command);
    const std::vector<DisplacementKey> bars = barsOf(command->operation(), original.frameCount());
    QCOMPARE(int(bars.size()), int(similar.size()));
    const JointLimits& limits = document.clip(clipId)->limits;
    for (int k : similar) {
        const Eigen::Quaterniond target = original.rotation(k, shoulder) * offset;
        const Eigen::Quaterniond expected = limits.clamp(skeleton, shoulder, target, original.rotation(k, shoulder));
        QVERIFY2(quaternionError(edited.rotation(k, shoulder), expected) <= 1e-12, qPrintable(QString::number(k)));
    }
    for (int f = 0; f < original.frameCount(); ++f) {
        const bool inBar = weighedByAny(bars, f);
        for (int j = 0; j < original.jointCount(); ++j) {
            if (j == 0 || (j == shoulder && inBar))
                continue;
            QVERIFY2(bitEqual(original.rotation(f, j), edited.rotation(f, j)),
                     qPrintable(QStringLiteral("frame %1 joint %2").arg(f).arg(j)));
        }
        if (!inBar)
            QVERIFY(bitEqual(original.rotation(f, 0), edited.rotation(f, 0)) &&
                    original.rootTranslation(f) == edited.rootTranslation(f));
    }
    // The headless entry gives the very same motion from the recorded operation.
    {
        Clip source = *document.clip(clipId);
        source.motion = original;
        Document fresh;
        fresh.undoStack().push(new AddClipCommand(fresh, source));
        const RunResult r = app->registry().runOperation(fresh, fresh.firstClip(), command->operation());
        QVERIFY2(r.ok, qPrintable(r.message));
        QVERIFY(bitEqual(fresh.clip(fresh.firstClip())->motion, edited));
    }

    // Undo and redo from the Edit menu: bit-exact both ways, and the views follow.
    QCOMPARE(action(window, "actionUndo")->shortcut(), QKeySequence(QKeySequence::Undo));
    action(window, "actionUndo")->trigger();
    QVERIFY(bitEqual(document.clip(clipId)->motion, original));
    QVERIFY(!document.isModified());
    QVERIFY(std::abs(field->value() - shown.z()) < 0.005);
    action(window, "actionRedo")->trigger();
    QVERIFY(bitEqual(document.clip(clipId)->motion, edited));
    QVERIFY(std::abs(field->value() - wanted.z()) < 0.005);

    // Save, reopen, compare.
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("edited.kinema"));
    {
        ModalAnswer answer(QStringLiteral("fileDialog"), chooseFile(path));
        action(window, "actionSaveAs")->trigger();
        QVERIFY(answer.answered());
    }
    QVERIFY(QFileInfo::exists(path));
    QVERIFY(!document.isModified());
    const Clip saved = *document.clip(clipId);
    document.clear();
    {
        ModalAnswer answer(QStringLiteral("fileDialog"), chooseFile(path));
        action(window, "actionOpen")->trigger();
        QVERIFY(answer.answered());
    }
    QCOMPARE(document.clipIds().size(), size_t(1));
    QString why;
    QVERIFY2(sameClip(*document.clip(document.firstClip()), saved, &why), qPrintable(why));
    QVERIFY(bitEqual(document.clip(document.firstClip())->motion, edited));
    settle();
    screenshotViews(window, QStringLiteral("reopened"));
}

void TestEditingSession::studyTaskOne()
{
    // The timeline paper's task 1: change the right shoulder's forward swing at the key
    // poses where it swings forward. On the bundled walk the three forward
    // swings peak at key poses 108, 259 and 393 (tests/plugins checks that
    // from the data); 119 and 404 are later poses of the first and third
    // swing. Four user operations:
    //   1. click key pose 108 on the timeline: 108, 119, 259 and 404 are
    //      selected (393, the third peak, correlates 0.66, under 0.7);
    //   2. shift-click 393 to add it;
    //   3. click the right shoulder in the pose editor;
    //   4. drag its rotation ring forward by 12 degrees.
    // Turning the camera to face a ring is navigation, not an edit.
    auto app = startApp();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    Document& document = app->document();
    const ClipId clipId = document.firstClip();
    const Clip before = *document.clip(clipId);
    auto* timeline = window->findChild<TimelineView*>();
    auto* editor = window->findChild<PoseEditorView*>();
    QVERIFY(timeline && editor);
    settle();

    clickKeyPose(timeline, 108);  // 1
    QCOMPARE(document.selection().keyFrames(), (std::vector<int>{108, 119, 259, 404}));
    clickKeyPose(timeline, 393, Qt::ShiftModifier);  // 2
    const std::vector<int> edited{108, 119, 259, 393, 404};
    QCOMPARE(document.selection().keyFrames(), edited);
    QCOMPARE(document.selection().chosenKeyFrame(), 108);
    QCOMPARE(listedKeyPoses(window), edited);

    const Skeleton& skeleton = before.motion.skeleton();
    const int shoulder = skeleton.roleJoint(JointRole::RightShoulder);
    pickJoint(editor, shoulder);  // 3
    QCOMPARE(document.selection().joint(), shoulder);

    // The ring that swings the arm forward is the one whose axis lies closest
    // to the body's sideways axis; face it, as a user turns the view to it.
    std::vector<Eigen::Vector3d> points(skeleton.pointCount());
    std::vector<Eigen::Quaterniond> globals(skeleton.jointCount());
    forwardKinematics(skeleton, before.motion.frameRotations(108), before.motion.frameTranslations(108), points,
                      globals);
    const Eigen::Vector3d sideways = walkingDirection(before).cross(upAxis(before)).normalized();
    int axis = 0;
    double best = 0.0;
    for (int a = 0; a < 3; ++a) {
        const double along = std::abs(globals[shoulder].toRotationMatrix().col(a).dot(sideways));
        if (along > best)
            best = along, axis = a;
    }
    QVERIFY(best > 0.6);
    faceRing(editor, before, 108, shoulder, axis);

    // Forward is the sense that turns the arm bone toward the walking direction.
    const double forwardSense = globals[shoulder].toRotationMatrix().col(axis).dot(sideways) > 0 ? 1.0 : -1.0;
    const double before108 = forwardSwing(before, before.motion, 108);
    dragRing(editor, axis, 12.0 * forwardSense, 6);  // 4
    QCOMPARE(document.undoStack().count(), 1);       // the drag is one command
    // The history names the joint, the axis and the angle.
    const QRegularExpression named(
        QStringLiteral("^Rotate RightArm −?1[0-4]\\.\\d° about %1 at 5 key poses$").arg(QLatin1Char("XYZ"[axis])));
    QVERIFY2(named.match(document.undoStack().text(0)).hasMatch(), qPrintable(document.undoStack().text(0)));
    settle();
    screenshotViews(window, QStringLiteral("studytask1"));

    // Each of the five poses swings further forward, by about the same angle
    // (the same local offset meets each arm a little differently), and the
    // arm between 108 and 119 and between 393 and 404 stays forward.
    const Motion& result = document.clip(clipId)->motion;
    const double change108 = forwardSwing(before, result, 108) - before108;
    QVERIFY2(change108 > 9.0 && change108 < 15.0, qPrintable(QString::number(change108)));
    for (int k : edited) {
        const double change = forwardSwing(before, result, k) - forwardSwing(before, before.motion, k);
        qInfo("key pose %d: forward swing %+.2f degrees", k, change);
        QVERIFY2(std::abs(change - change108) < 0.25 * change108, qPrintable(QString::number(k)));
    }
    for (int f = 108; f <= 119; ++f)
        QVERIFY(forwardSwing(before, result, f) - forwardSwing(before, before.motion, f) > 0.8 * change108);

    // Edit ▸ Save Edit Script, then the script replayed headless (the real
    // kinema-cli, as a batch user runs it) gives the same motion.
    QTemporaryDir folder;
    const QString script = folder.filePath(QStringLiteral("task1.json"));
    {
        ModalAnswer answer(QStringLiteral("fileDialog"), chooseFile(script));
        action(window, "actionSaveEditScript")->trigger();
        QVERIFY(answer.answered());
    }
    EditScriptError error;
    const std::optional<EditScript> read = EditScript::readFile(script, &error);
    QVERIFY2(read, qPrintable(error.message()));
    QCOMPARE(read->size(), qsizetype(1));
    const QJsonObject operation = read->operations().at(0).toObject();
    QCOMPARE(frames(operation["select"]), edited);
    Document fresh;
    fresh.undoStack().push(new AddClipCommand(fresh, before));
    const RunResult r = app->registry().runScript(fresh, fresh.firstClip(), read->operations());
    QVERIFY2(r.ok, qPrintable(r.message));
    QVERIFY(bitEqual(fresh.clip(fresh.firstClip())->motion, result));

    const QString out = folder.filePath(QStringLiteral("task1.bvh"));
    QProcess cli;
    cli.start(cliExecutable(), {QStringLiteral("apply"), app->samplePath(), QStringLiteral("--script"), script,
                                QStringLiteral("-o"), out});
    QVERIFY(cli.waitForFinished(60000));
    QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
    const Motion applied = BvhReader::readFile(out.toStdString());
    QCOMPARE(applied.frameCount(), result.frameCount());
    // BVH keeps six decimals: the file matches the window's motion to that.
    double worst = 0.0;
    for (int k : edited)
        worst = std::max(worst, quaternionError(applied.rotation(k, shoulder), result.rotation(k, shoulder)));
    QVERIFY2(worst < 1e-5, qPrintable(QString::number(worst)));
}

QTEST_MAIN(TestEditingSession)
#include "test_editingsession.moc"
