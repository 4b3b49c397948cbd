// The shell as a user meets it: undo from the field an angle was typed in,
// a layout that survives launch and quit unchanged, two windows side by side
// on a 1600 px screen, and a ring drag whose propagated edit blends as slowly
// as the arm itself moves (with the curve editor's before/after pictures).

#include "apptestsupport.h"
#include "apptestviews.h"
#include "gltestsupport.h"

#include "../plugins/propagationtestutil.h"

#include <motionspeed.h>

#include <motion/rotation.h>
#include <views/curveeditorview.h>

#include <testpaths.h>

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QPainter>
#include <QRegularExpression>
#include <QSettings>

#include <map>
#include <numbers>

using namespace kinema;
using namespace kinema::test;

namespace {

// The geometry of a window and of each of its docks, relative to the window.
std::map<QString, QRect> layoutOf(MainWindow* window)
{
    std::map<QString, QRect> out;
    out[QStringLiteral("window")] = QRect(QPoint(0, 0), window->size());
    for (QDockWidget* dock : window->findChildren<QDockWidget*>())
        if (dock->isVisible())
            out[dock->objectName()] = QRect(dock->mapTo(window, QPoint(0, 0)), dock->size());
    return out;
}

QString describe(const std::map<QString, QRect>& layout)
{
    QStringList parts;
    for (const auto& [name, rect] : layout)
        parts << QStringLiteral("%1 %2,%3 %4x%5")
                     .arg(name)
                     .arg(rect.x())
                     .arg(rect.y())
                     .arg(rect.width())
                     .arg(rect.height());
    return parts.join(QStringLiteral("; "));
}

void quitApplication(Application& app)
{
    // Nothing was edited: no question. Should one come, the test is not
    // about it: discard.
    ModalAnswer answer(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    QVERIFY(app.quit(app.windows().front()));
    settle();
}

void activate(QWidget* window)
{
    window->activateWindow();
    window->raise();
    QVERIFY(QTest::qWaitForWindowActive(window));
}

// Types an angle into the pose editor's field for `axis` and commits it.
void typeAngle(QDoubleSpinBox* field, double degrees)
{
    field->setFocus();
    field->selectAll();
    QTest::keyClicks(field, QString::number(degrees, 'f', 2));
    QTest::keyClick(field, Qt::Key_Return);
}

}  // namespace

class TestShellBehaviour : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { setApplicationIdentity(); }
    void cleanupTestCase() { keepGlDriverMapped(); }
    void init() { QSettings().clear(); }

    void undoFromAFocusedField();
    void layoutSurvivesRelaunch();
    void extraWidthGoesToTheViews();
    void twoWindowsSideBySide();
    void ringDragBlendsWithTheMotion();
};

void TestShellBehaviour::undoFromAFocusedField()
{
    auto app = startApplication(QSize(1280, 800));
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    activate(window);
    Document& document = app->document();
    const ClipId clip = document.firstClip();
    const Motion original = document.clip(clip)->motion;
    auto* timeline = window->findChild<TimelineView*>();
    auto* editor = window->findChild<PoseEditorView*>();
    QVERIFY(timeline && editor);
    const std::vector<int>& keys = document.clip(clip)->keyPoses.frames;
    clickKeyPose(timeline, keys[keys.size() / 2]);
    const int shoulder = original.skeleton().roleJoint(JointRole::RightShoulder);
    pickJoint(editor, shoulder);
    QDoubleSpinBox* field = editor->angleField(2);
    const double before = field->value();
    typeAngle(field, std::round(before) + 12.0);
    QCOMPARE(document.undoStack().count(), 1);
    QCOMPARE(document.undoStack().index(), 1);
    QVERIFY(field->hasFocus());
    const Motion edited = document.clip(clip)->motion;

    // The field still has the keyboard: Ctrl+Z undoes the document's edit.
    QTest::keyClick(field, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(document.undoStack().index(), 0);
    QVERIFY(bitEqual(document.clip(clip)->motion, original));
    QVERIFY(std::abs(field->value() - before) < 0.01);
    // Ctrl+Y and Ctrl+Shift+Z redo it, from the same field.
    QTest::keyClick(field, Qt::Key_Y, Qt::ControlModifier);
    QCOMPARE(document.undoStack().index(), 1);
    QVERIFY(bitEqual(document.clip(clip)->motion, edited));
    QTest::keyClick(field, Qt::Key_Z, Qt::ControlModifier);
    QTest::keyClick(field, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(document.undoStack().index(), 1);
    QVERIFY(bitEqual(document.clip(clip)->motion, edited));

    // Redo brings back the key pose and joint the edit was made at, though
    // the user had moved on.
    const int chosen = document.selection().chosenKeyFrame();
    QTest::keyClick(field, Qt::Key_Z, Qt::ControlModifier);
    document.selection().chooseKeyPose(keys.front());
    document.selection().setJoint(-1);
    QTest::keyClick(window, Qt::Key_Y, Qt::ControlModifier);
    QCOMPARE(document.undoStack().index(), 1);
    QCOMPARE(document.selection().chosenKeyFrame(), chosen);
    QCOMPARE(document.selection().joint(), shoulder);
    // The history says what the edit was.
    const QString text = document.undoStack().text(0);
    QVERIFY2(QRegularExpression(QStringLiteral("^Rotate RightArm −?\\d+\\.\\d° about ")).match(text).hasMatch(),
             qPrintable(text));
    quitApplication(*app);
}

void TestShellBehaviour::layoutSurvivesRelaunch()
{
    // Launch and quit three times with nothing done in between: every
    // window and dock comes back exactly where it was.
    std::map<QString, QRect> first;
    for (int launch = 0; launch < 4; ++launch) {
        auto app = startApplication(launch == 0 ? QSize(1280, 800) : QSize());
        QVERIFY(app);
        settle(600);  // the clip opened, the views laid out
        const std::map<QString, QRect> now = layoutOf(app->windows().front());
        if (launch == 1)
            first = now;
        else if (launch > 1)
            QVERIFY2(now == first,
                     qPrintable(
                         QStringLiteral("launch %1:\n%2\nfirst:\n%3").arg(launch).arg(describe(now), describe(first))));
        quitApplication(*app);
    }
}

void TestShellBehaviour::extraWidthGoesToTheViews()
{
    auto app = startApplication(QSize(1280, 800));
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    settle(300);
    const std::map<QString, QRect> narrow = layoutOf(window);
    window->resize(1480, 800);
    settle(300);
    const std::map<QString, QRect> wide = layoutOf(window);
    // The right column keeps its width; the timeline takes the 200 px.
    for (const auto& [name, rect] : narrow) {
        if (name.startsWith(QLatin1String("panelDock")) || name == QLatin1String("clipListDock") ||
            name == QLatin1String("undoHistoryDock"))
            QVERIFY2(std::abs(wide.at(name).width() - rect.width()) <= 2, qPrintable(name));
    }
    QVERIFY(wide.at(QStringLiteral("timelineDock")).width() - narrow.at(QStringLiteral("timelineDock")).width() >= 190);
    quitApplication(*app);
}

void TestShellBehaviour::twoWindowsSideBySide()
{
    auto app = startApplication(QSize(800, 860));
    QVERIFY(app);
    MainWindow* left = app->windows().front();
    MainWindow* right = app->newWindow();
    QVERIFY(QTest::qWaitForWindowExposed(right));
    // Each window fits half of a 1600 px screen.
    for (MainWindow* w : {left, right}) {
        QVERIFY2(w->minimumSizeHint().width() <= 800, qPrintable(QString::number(w->minimumSizeHint().width())));
        w->resize(800, 860);
    }
    left->move(0, 0);
    right->move(800, 0);
    settle(400);
    QCOMPARE(left->width(), 800);
    QCOMPARE(right->width(), 800);

    // Both edit the one document: a key pose and a joint in the left window,
    // an angle typed in the right one, another in the left.
    Document& document = app->document();
    const ClipId clip = document.firstClip();
    const std::vector<int>& keys = document.clip(clip)->keyPoses.frames;
    const int shoulder = document.clip(clip)->motion.skeleton().roleJoint(JointRole::RightShoulder);
    auto* leftTimeline = left->findChild<TimelineView*>();
    const int key = keyPoseOnScreen(leftTimeline, keys);
    QVERIFY(key >= 0);
    clickKeyPose(leftTimeline, key);
    auto* rightEditor = right->findChild<PoseEditorView*>();
    auto* leftEditor = left->findChild<PoseEditorView*>();
    QVERIFY(rightEditor && leftEditor);
    pickJoint(rightEditor, shoulder);
    QVERIFY(rightEditor->isEditable() && leftEditor->isEditable());
    activate(right);
    typeAngle(rightEditor->angleField(2), std::round(rightEditor->angleField(2)->value()) + 10.0);
    QCOMPARE(document.undoStack().count(), 1);
    QVERIFY(std::abs(leftEditor->angleField(2)->value() - rightEditor->angleField(2)->value()) < 1e-9);
    activate(left);
    typeAngle(leftEditor->angleField(0), std::round(leftEditor->angleField(0)->value()) - 8.0);
    QCOMPARE(document.undoStack().count(), 2);
    settle(300);
    // The screen as the user sees it.
    if (QScreen* screen = left->screen()) {
        const QPixmap shot = screen->grabWindow(0);
        const QString folder = artifactsDir();
        QVERIFY(shot.save(folder + QStringLiteral("/app_two_windows_1600.png")));
    }
    ModalAnswer answer(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    QVERIFY(app->quit(left));
}

void TestShellBehaviour::ringDragBlendsWithTheMotion()
{
    auto app = startApplication(QSize(1280, 800));
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    Document& document = app->document();
    const ClipId clipId = document.firstClip();
    const Clip before = *document.clip(clipId);
    auto* timeline = window->findChild<TimelineView*>();
    auto* editor = window->findChild<PoseEditorView*>();
    QVERIFY(timeline && editor);
    settle();
    const std::vector<int>& keys = before.keyPoses.frames;
    const int key = keys[keys.size() / 2];
    clickKeyPose(timeline, key);
    const Skeleton& skeleton = before.motion.skeleton();
    const int shoulder = skeleton.roleJoint(JointRole::RightShoulder);
    pickJoint(editor, shoulder);

    // Face the ring of the joint's own X axis and drag it 20 degrees.
    const int axis = 0;
    faceRing(editor, before, key, shoulder, axis);
    dragRing(editor, axis, 20.0, 10);
    QCOMPARE(document.undoStack().count(), 1);
    settle();

    // Each selected key pose got about the 20 degrees; the offset the edit
    // added moves no faster than the arm itself usually does.
    const Motion result = document.clip(clipId)->motion;
    const QJsonObject recorded = topEdit(document)->operation();
    const std::vector<int> selected = frames(recorded["select"]);
    QVERIFY(!selected.empty());
    for (int k : selected) {
        const double degrees = angleDegrees(before.motion.rotation(k, shoulder), result.rotation(k, shoulder));
        QVERIFY2(degrees > 15.0 && degrees < 25.0, qPrintable(QStringLiteral("%1: %2").arg(k).arg(degrees)));
    }
    const double offsetPeak = peak(offsetSpeeds(before.motion, result, shoulder));
    const double ownP95 = percentile(angularSpeeds(before.motion, shoulder), 0.95);
    qInfo("ring drag at %d over %zu key poses: offset peak %.0f deg/s, arm's own p95 %.0f deg/s", key, selected.size(),
          offsetPeak, ownP95);
    QVERIFY2(offsetPeak <= ownP95, qPrintable(QStringLiteral("%1 > %2").arg(offsetPeak).arg(ownP95)));
    auto* curves = window->findChild<QDockWidget*>(QStringLiteral("curveEditorDock"));
    QVERIFY(curves);
    curves->grab().save(
        QFileInfo(saveScreenshot(window, QStringLiteral("propagation_wide_blend_window"))).absolutePath() +
        QStringLiteral("/app_propagation_curve_wide_blend.png"));

    // The same edit with the former default bars (halfway to the
    // neighbouring key poses), for the picture the issue describes: every
    // key pose at the bottom of a narrow notch.
    document.undoStack().undo();
    QJsonObject halfway = recorded;
    QJsonArray bars;
    auto isSelected = [&](int f) { return std::binary_search(selected.begin(), selected.end(), f); };
    for (int k : selected) {
        const int i = before.keyPoses.indexOf(k);
        const int previous = i > 0 ? keys[i - 1] : -1, next = i + 1 < int(keys.size()) ? keys[i + 1] : -1;
        const double b = previous < 0 ? k : isSelected(previous) ? k - previous : 0.5 * (k - previous);
        const double a = next < 0 ? before.motion.frameCount() - 1 - k : isSelected(next) ? next - k : 0.5 * (next - k);
        bars.append(QJsonObject{{"frame", k}, {"before", b}, {"after", a}});
    }
    halfway["interval"] = bars;
    halfway.remove(QStringLiteral("dragId"));
    const RunResult r = app->registry().runScript(document, clipId, QJsonArray{halfway});
    QVERIFY2(r.ok, qPrintable(r.message));
    settle();
    const double notchPeak = peak(offsetSpeeds(before.motion, document.clip(clipId)->motion, shoulder));
    qInfo("the same edit with halfway bars: offset peak %.0f deg/s", notchPeak);
    QVERIFY(notchPeak > offsetPeak);
    curves->grab().save(QFileInfo(saveScreenshot(window, QStringLiteral("propagation_notch_window"))).absolutePath() +
                        QStringLiteral("/app_propagation_curve_notch.png"));
    ModalAnswer answer(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    QVERIFY(app->quit(window));
}

QTEST_MAIN(TestShellBehaviour)
#include "test_shellbehaviour.moc"
