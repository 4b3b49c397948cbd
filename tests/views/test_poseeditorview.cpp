// PoseEditorView on the CMU walk in a real Document under Xvfb: picking a
// joint by clicking where it is drawn, turning it by dragging a ring and by
// typing an angle (checked through a recording PoseEditHandler that applies
// the requests), limits shown and edited, and the tools disabled without a
// handler or a chosen key pose.

#include <views/jointlimitseditor.h>
#include <views/osgviewport.h>
#include <views/poseeditorview.h>
#include <views/workbench.h>

#include <document/documentcommand.h>
#include <document/mergeids.h>
#include <motion/forwardkinematics.h>
#include <motion/rotation.h>
#include <views/figuregeometry.h>
#include <views/jointtree.h>
#include <views/orbitcamera.h>

#include "gltestsupport.h"
#include "testdata.h"
#include "viewfixture.h"

#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPainter>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>

#include <cmath>
#include <memory>
#include <numbers>

using namespace kinema;

namespace {

constexpr double kPi = std::numbers::pi;

using kinema::test::artifactPath;
using kinema::test::RecordingHandler;
using kinema::test::setPoseEditHandler;

// Screen angle (counter-clockwise, y up) from a to b around c, in (-pi, pi].
double sweep(const QPointF& c, const QPointF& a, const QPointF& b)
{
    const double t0 = std::atan2(-(a.y() - c.y()), a.x() - c.x());
    const double t1 = std::atan2(-(b.y() - c.y()), b.x() - c.x());
    return std::remainder(t1 - t0, 2.0 * kPi);
}

}  // namespace

class TestPoseEditorView : public QObject {
    Q_OBJECT

private slots:
    void init();
    void cleanup();
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }

    void showsTheChosenKeyPose();
    void clickPicksJoint_data();
    void clickPicksJoint();
    void ringDragTurnsAboutLocalAxis_data();
    void ringDragTurnsAboutLocalAxis();
    void fieldsShowEulerAngles();
    void editingAFieldSendsTheOffset();
    void fieldsFollowEdits();
    void limitsShownAndEditable();
    void noHandlerDisablesTools();
    void currentFrameIsReadOnly();
    void orbitAndZoom();
    void wheelZoomsTowardsTheCursor();
    void frameAndResetView();
    void cameraFollowsTheFigureUntilMoved();
    void limitsEmptyWithoutJoint();
    void jointTreeFollowsSelection();
    void viewStateRoundTrips();
    void screenshot();

private:
    const Clip* clip() const { return m_document->clip(m_clip); }
    int jointByRole(JointRole role) const { return clip()->motion.skeleton().roleJoint(role); }
    // Waits until the viewport has drawn what the view last asked for.
    void settle();
    // Camera looking straight down a joint's local axis (the ring for it face
    // on).
    void faceRing(int joint, int axis);

    std::unique_ptr<test::ViewFixture> m_fixture;
    Document* m_document = nullptr;
    Workbench* m_workbench = nullptr;
    RecordingHandler* m_handler = nullptr;
    std::unique_ptr<PoseEditorView> m_view;
    ClipId m_clip = kNoClip;
    int m_key = -1;
};

void TestPoseEditorView::init()
{
    m_fixture = std::make_unique<test::ViewFixture>();
    m_document = &m_fixture->document;
    m_workbench = &m_fixture->workbench;
    m_handler = &m_fixture->handler;
    m_clip = m_fixture->addClip("walk_cmu_05_01.bvh", QStringLiteral("walk"));
    QVERIFY(m_clip != kNoClip);
    QVERIFY(clip()->keyPoses.frames.size() >= 3);
    m_key = clip()->keyPoses.frames[clip()->keyPoses.frames.size() / 2];
    m_document->selection().setClip(m_clip);
    m_document->selection().chooseKeyPose(m_key);
    m_view = std::make_unique<PoseEditorView>(*m_workbench);
    m_view->resize(1100, 720);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
    settle();
}

void TestPoseEditorView::cleanup()
{
    m_view.reset();
    m_fixture.reset();
}

void TestPoseEditorView::settle()
{
    const quint64 frames = m_view->viewport()->framesRendered();
    m_view->viewport()->requestRedraw();
    QTRY_VERIFY(m_view->viewport()->framesRendered() > frames);
}

void TestPoseEditorView::faceRing(int joint, int axis)
{
    // The joint's local axis in scene space, the way the figure is drawn.
    const Motion& motion = clip()->motion;
    std::vector<Eigen::Vector3d> points(motion.skeleton().pointCount());
    std::vector<Eigen::Quaterniond> globals(motion.jointCount());
    forwardKinematics(motion.skeleton(), motion.frameRotations(m_key), motion.frameTranslations(m_key), points,
                      globals);
    const figure::SceneSpace space = figure::SceneSpace::forClip(motion.skeleton(), clip()->ground);
    const Eigen::Vector3d w = (space.axes * globals[joint].toRotationMatrix().col(axis)).normalized();
    const double yaw = std::atan2(w.y(), w.x()) * 180.0 / kPi;
    const double pitch = std::asin(std::clamp(w.z(), -1.0, 1.0)) * 180.0 / kPi;
    m_view->setCamera(yaw, std::clamp(pitch, -89.0, 89.0), 3.0);
}

void TestPoseEditorView::showsTheChosenKeyPose()
{
    QCOMPARE(m_view->shownClip(), m_clip);
    QCOMPARE(m_view->shownFrame(), m_key);
    QVERIFY(m_view->isEditable());
    const int next = clip()->keyPoses.frames.back();
    m_document->selection().chooseKeyPose(next);
    QCOMPARE(m_view->shownFrame(), next);
}

void TestPoseEditorView::clickPicksJoint_data()
{
    QTest::addColumn<int>("role");
    QTest::newRow("right shoulder") << int(JointRole::RightShoulder);
    QTest::newRow("right elbow") << int(JointRole::RightElbow);
    QTest::newRow("head") << int(JointRole::Head);
    QTest::newRow("right knee") << int(JointRole::RightKnee);
    QTest::newRow("left foot") << int(JointRole::LeftFoot);
}

void TestPoseEditorView::clickPicksJoint()
{
    QFETCH(int, role);
    const int joint = jointByRole(JointRole(role));
    QVERIFY(joint >= 0);
    // Looking at the figure's side where the joint is, so nothing hides it.
    const bool left = role == int(JointRole::LeftFoot);
    m_view->resetView();
    // The default view is 30 degrees off the figure's front; the yaw of
    // setCamera is OrbitCamera's azimuth less 90.
    const double front = m_view->camera().azimuth * 180.0 / kPi - 90.0 - 30.0;
    m_view->setCamera(front + (left ? 60.0 : -60.0), 5.0, m_view->camera().distance);
    settle();
    const QPointF at = m_view->projectedJoint(joint);
    QVERIFY(m_view->viewport()->rect().contains(at.toPoint()));
    QTest::mouseClick(m_view->viewport(), Qt::LeftButton, {}, at.toPoint());
    QCOMPARE(m_document->selection().joint(), joint);
    QCOMPARE(m_view->jointAt(at), joint);
    // Rings appear around the picked joint.
    settle();
    QVERIFY(m_view->ringAt(m_view->projectedRingPoint(0, 0.3)) >= 0);
}

void TestPoseEditorView::ringDragTurnsAboutLocalAxis_data()
{
    QTest::addColumn<int>("axis");
    QTest::addColumn<double>("degrees");
    QTest::newRow("X +40") << 0 << 40.0;
    QTest::newRow("X -25") << 0 << -25.0;
    QTest::newRow("Y +30") << 1 << 30.0;
    QTest::newRow("Z +35") << 2 << 35.0;
}

void TestPoseEditorView::ringDragTurnsAboutLocalAxis()
{
    QFETCH(int, axis);
    QFETCH(double, degrees);
    const int joint = jointByRole(JointRole::RightShoulder);
    m_document->selection().setJoint(joint);
    faceRing(joint, axis);
    settle();
    const Eigen::Quaterniond before = clip()->motion.rotation(m_key, joint);
    const int stackBefore = m_document->undoStack().count();

    // Along the ring from its reference point, in steps, as a hand would.
    const double radians = degrees * kPi / 180.0;
    const QPoint start = m_view->projectedRingPoint(axis, 0.0).toPoint();
    QCOMPARE(m_view->ringAt(start), axis);
    const QPointF centre = m_view->projectedRingCentre();
    // The path is planned before the press: the ring turns with the joint.
    constexpr int kSteps = 6;
    std::vector<QPoint> path;
    for (int s = 1; s <= kSteps; ++s) {
        // Points outside the ring turn the same: the angle is about the centre.
        const QPointF onRing = m_view->projectedRingPoint(axis, radians * s / kSteps);
        path.push_back((centre + 1.4 * (onRing - centre)).toPoint());
    }
    const QPoint end = path.back();
    QTest::mousePress(m_view->viewport(), Qt::LeftButton, {}, start);
    for (const QPoint& p : path)
        QTest::mouseMove(m_view->viewport(), p);
    QTest::mouseRelease(m_view->viewport(), Qt::LeftButton, {}, end);

    QCOMPARE(int(m_handler->requests.size()), kSteps);
    const quint64 dragId = m_handler->requests.front().dragId;
    QVERIFY(dragId != 0);
    for (const kinema::Gesture& r : m_handler->requests) {
        QCOMPARE(r.dragId, dragId);
        QCOMPARE(r.keyFrame, m_key);
        QCOMPARE(r.joint, joint);
        QCOMPARE(r.clip, m_clip);
    }
    // The last offset is the total: about the local axis, by the angle the
    // mouse swept around the ring's centre on screen (the ring faces us, so
    // that is the ring's own angle, give or take pixel rounding).
    const Eigen::Quaterniond offset = m_handler->requests.back().offset;
    const Eigen::AngleAxisd turn(offset);
    const double angle = turn.axis().dot(Eigen::Vector3d::Unit(axis)) >= 0.0 ? turn.angle() : -turn.angle();
    QVERIFY2(
        std::abs(std::abs(turn.axis()[axis]) - 1.0) < 1e-9 || std::abs(turn.angle()) < 1e-9,
        qPrintable(QStringLiteral("axis %1 %2 %3").arg(turn.axis().x()).arg(turn.axis().y()).arg(turn.axis().z())));
    const double swept = sweep(centre, QPointF(start), QPointF(end));
    QVERIFY2(std::abs(std::remainder(angle - radians, 2.0 * kPi)) < 2.0 * kPi / 180.0,
             qPrintable(QStringLiteral("turned %1 deg, dragged %2 deg, swept %3 deg on screen")
                            .arg(angle * 180.0 / kPi)
                            .arg(degrees)
                            .arg(swept * 180.0 / kPi)));
    QVERIFY(std::abs(std::abs(swept) - std::abs(radians)) < 2.0 * kPi / 180.0);
    // One command for the drag, and the pose is the one requested.
    QCOMPARE(m_document->undoStack().count(), stackBefore + 1);
    QVERIFY(angularDistance(clip()->motion.rotation(m_key, joint), before * offset) < 1e-12);
    m_document->undoStack().undo();
    QVERIFY(angularDistance(clip()->motion.rotation(m_key, joint), before) == 0.0);
}

void TestPoseEditorView::fieldsShowEulerAngles()
{
    for (JointRole role : {JointRole::RightShoulder, JointRole::LeftKnee, JointRole::Pelvis}) {
        const int joint = jointByRole(role);
        m_document->selection().setJoint(joint);
        const RotationOrder order = clip()->motion.skeleton().joint(joint).rotationOrder;
        const Eigen::Vector3d shown(m_view->angleField(0)->value(), m_view->angleField(1)->value(),
                                    m_view->angleField(2)->value());
        // Two decimals are shown: the same rotation to within a hundredth of a
        // degree per axis.
        QVERIFY2(angularDistance(quaternionFromEuler(shown, order), clip()->motion.rotation(m_key, joint)) <
                     0.03 * kPi / 180.0,
                 qPrintable(QString::fromLatin1(jointRoleName(role).data())));
        QVERIFY(m_view->angleField(0)->isEnabled());
    }
}

void TestPoseEditorView::editingAFieldSendsTheOffset()
{
    const int joint = jointByRole(JointRole::RightElbow);
    m_document->selection().setJoint(joint);
    const RotationOrder order = clip()->motion.skeleton().joint(joint).rotationOrder;
    const Eigen::Quaterniond current = clip()->motion.rotation(m_key, joint);
    const Eigen::Vector3d angles(m_view->angleField(0)->value(), m_view->angleField(1)->value(),
                                 m_view->angleField(2)->value());
    QDoubleSpinBox* field = m_view->angleField(1);
    const double typed = std::round(angles.y()) + 12.0;
    // Typed and confirmed, as a user does (keyboard tracking is off: one edit).
    field->setFocus();
    field->selectAll();
    QTest::keyClicks(field, QString::number(typed, 'f', 2));
    QVERIFY(m_handler->requests.empty());
    QTest::keyClick(field, Qt::Key_Return);
    QCOMPARE(int(m_handler->requests.size()), 1);
    const kinema::Gesture& r = m_handler->requests.front();
    QCOMPARE(r.joint, joint);
    QCOMPARE(r.keyFrame, m_key);
    QVERIFY(r.dragId != 0);
    // offset = current^-1 x new, with the other two angles as they were (full
    // precision, not the rounded text).
    const Eigen::Vector3d euler = eulerFromQuaternion(current, order, &angles);
    Eigen::Vector3d wanted = euler;
    wanted.y() = typed;
    const Eigen::Quaterniond expected = current.conjugate() * quaternionFromEuler(wanted, order);
    QVERIFY(angularDistance(r.offset, expected) < 1e-9);
    QVERIFY(std::abs(field->value() - typed) < 0.005);
    // The X field shows the same X as before.
    QVERIFY(std::abs(m_view->angleField(0)->value() - angles.x()) < 0.01);
}

void TestPoseEditorView::fieldsFollowEdits()
{
    const int joint = jointByRole(JointRole::LeftShoulder);
    m_document->selection().setJoint(joint);
    const RotationOrder order = clip()->motion.skeleton().joint(joint).rotationOrder;
    // An edit from elsewhere (another view, undo) at the shown frame.
    JointMask mask(clip()->motion.jointCount());
    mask.set(joint);
    MotionDelta delta = MotionDelta::capture(clip()->motion, {{m_key - 3, 7}}, mask);
    for (int f = 0; f < delta.coveredFrames(); ++f)
        delta.after(f, 0) = delta.before(f, 0) * Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()));
    m_document->undoStack().push(
        new MotionEditCommand(*m_document, m_clip, std::move(delta), QStringLiteral("edit"), mergeid::kTestMotionEdit));
    const Eigen::Vector3d shown(m_view->angleField(0)->value(), m_view->angleField(1)->value(),
                                m_view->angleField(2)->value());
    QVERIFY(angularDistance(quaternionFromEuler(shown, order), clip()->motion.rotation(m_key, joint)) <
            0.03 * kPi / 180.0);
    QVERIFY(m_handler->requests.empty());  // showing is not editing
}

void TestPoseEditorView::limitsShownAndEditable()
{
    const int joint = jointByRole(JointRole::RightKnee);
    m_document->selection().setJoint(joint);
    const JointLimit limit = clip()->limits.limit(joint);
    QVERIFY(limit.enabled);  // the knee moves in the walk
    QVERIFY(m_view->rangeLabel(0)->text().contains(QString::number(limit.axes[0].min, 'f', 1)));
    QVERIFY(m_view->rangeLabel(0)->text().contains(QString::number(limit.axes[0].max, 'f', 1)));
    JointLimitsEditor* editor = m_view->limitsEditor();
    QCOMPARE(editor->joint(), joint);
    QVERIFY(editor->enabledBox()->isChecked());
    QCOMPARE(editor->minimumBox(0)->value(), std::round(limit.axes[0].min * 10.0) / 10.0);

    // Widening X's max through the editor is one undoable command, shown at once.
    const int count = m_document->undoStack().count();
    const double wider = std::min(180.0, std::round(limit.axes[0].max) + 10.0);
    editor->maximumBox(0)->setValue(wider);
    QCOMPARE(m_document->undoStack().count(), count + 1);
    QCOMPARE(clip()->limits.limit(joint).axes[0].max, wider);
    // The fields not edited keep their exact values, not the one decimal shown.
    QCOMPARE(clip()->limits.limit(joint).axes[0].min, limit.axes[0].min);
    QVERIFY(clip()->limits.limit(joint).axes[1] == limit.axes[1]);
    QVERIFY(clip()->limits.limit(joint).axes[2] == limit.axes[2]);
    QVERIFY(m_view->rangeLabel(0)->text().contains(QString::number(wider, 'f', 1)));
    editor->maximumBox(0)->setValue(wider - 1.0);  // the same field again: merged
    QCOMPARE(m_document->undoStack().count(), count + 1);
    editor->enabledBox()->setChecked(false);
    QCOMPARE(m_document->undoStack().count(), count + 2);
    QVERIFY(!clip()->limits.limit(joint).enabled);
    QCOMPARE(m_view->rangeLabel(0)->text(), QStringLiteral("no limit"));
    m_document->undoStack().undo();
    m_document->undoStack().undo();
    QVERIFY(clip()->limits.limit(joint) == limit);
    QVERIFY(editor->enabledBox()->isChecked());
}

void TestPoseEditorView::noHandlerDisablesTools()
{
    const int joint = jointByRole(JointRole::RightShoulder);
    m_document->selection().setJoint(joint);
    faceRing(joint, 0);
    settle();
    QVERIFY(m_view->angleField(0)->isEnabled());
    setPoseEditHandler(*m_workbench, nullptr);
    QVERIFY(!m_view->isEditable());
    for (int a = 0; a < 3; ++a) {
        QVERIFY(!m_view->angleField(a)->isEnabled());
        QVERIFY(m_view->angleField(a)->toolTip().contains(QStringLiteral("plugin")));
    }
    QVERIFY(m_view->disabledReason().contains(QStringLiteral("plugin")));
    // A drag on the ring does nothing (and orbits instead).
    const QPoint start = m_view->projectedRingPoint(0, 0.0).toPoint();
    const int count = m_document->undoStack().count();
    QTest::mousePress(m_view->viewport(), Qt::LeftButton, {}, start);
    QTest::mouseMove(m_view->viewport(), m_view->projectedRingPoint(0, 0.5).toPoint());
    QTest::mouseRelease(m_view->viewport(), Qt::LeftButton, {}, m_view->projectedRingPoint(0, 0.5).toPoint());
    QCOMPARE(m_document->undoStack().count(), count);
    QVERIFY(m_handler->requests.empty());
    setPoseEditHandler(*m_workbench, m_handler);
    QVERIFY(m_view->angleField(0)->isEnabled());
}

void TestPoseEditorView::currentFrameIsReadOnly()
{
    SelectionModel& selection = m_document->selection();
    selection.setClip(kNoClip);
    selection.setClip(m_clip);  // no key pose chosen
    QCOMPARE(selection.chosenKeyFrame(), -1);
    selection.setCurrentFrame(42);
    QCOMPARE(m_view->shownFrame(), 42);
    QVERIFY(!m_view->isEditable());
    selection.setJoint(jointByRole(JointRole::Head));
    QVERIFY(!m_view->angleField(0)->isEnabled());
    QVERIFY(m_view->disabledReason().contains(QStringLiteral("key pose")));
    selection.setCurrentFrame(43);
    QCOMPARE(m_view->shownFrame(), 43);
}

void TestPoseEditorView::orbitAndZoom()
{
    const OrbitCamera before = m_view->camera();
    QVERIFY(!m_view->cameraMovedByUser());
    const QPoint from(40, 40);  // empty space, not the figure
    QTest::mousePress(m_view->viewport(), Qt::LeftButton, {}, from);
    QTest::mouseMove(m_view->viewport(), from + QPoint(20, 0));
    QTest::mouseMove(m_view->viewport(), from + QPoint(50, 10));
    QTest::mouseRelease(m_view->viewport(), Qt::LeftButton, {}, from + QPoint(50, 10));
    const OrbitCamera orbited = m_view->camera();
    QVERIFY(orbited.azimuth != before.azimuth);
    QVERIFY(orbited.elevation != before.elevation);
    QCOMPARE(m_document->selection().joint(), -1);  // a drag is not a click
    QVERIFY(m_view->cameraMovedByUser());

    const QPoint centre = m_view->viewport()->rect().center();
    QWheelEvent wheel(centre, m_view->viewport()->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(m_view->viewport(), &wheel);
    QVERIFY(m_view->camera().distance < orbited.distance);
}

void TestPoseEditorView::wheelZoomsTowardsTheCursor()
{
    // A point off centre: the scene point under it (on the plane through the
    // camera's centre, facing it) must stay under it as the wheel zooms.
    const QPoint cursor(m_view->viewport()->width() / 4, m_view->viewport()->height() / 3);
    osg::Vec3d nearPoint, farPoint;
    QVERIFY(m_view->viewport()->rayAt(QPointF(cursor), nearPoint, farPoint));
    const OrbitCamera before = m_view->camera();
    const osg::Vec3d normal = before.centre - before.eye();
    const osg::Vec3d ray = farPoint - nearPoint;
    const osg::Vec3d under = nearPoint + ray * (((before.centre - nearPoint) * normal) / (ray * normal));
    const QPointF centreBefore = m_view->viewport()->projectToWidget(before.centre);
    for (int step = 0; step < 3; ++step) {
        QWheelEvent wheel(QPointF(cursor), m_view->viewport()->mapToGlobal(QPointF(cursor)), QPoint(), QPoint(0, 120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(m_view->viewport(), &wheel);
    }
    QVERIFY(m_view->camera().distance < 0.75 * before.distance);
    const QPointF after = m_view->viewport()->projectToWidget(under);
    QVERIFY2(std::hypot(after.x() - cursor.x(), after.y() - cursor.y()) < 1.5,
             qPrintable(QStringLiteral("the point under the cursor moved to %1, %2").arg(after.x()).arg(after.y())));
    // Not a zoom about the centre: the old centre moved away on screen.
    const QPointF centreAfter = m_view->viewport()->projectToWidget(before.centre);
    QVERIFY(std::hypot(centreAfter.x() - centreBefore.x(), centreAfter.y() - centreBefore.y()) > 20.0);
    QVERIFY(m_view->cameraMovedByUser());
}

void TestPoseEditorView::frameAndResetView()
{
    const OrbitCamera initial = m_view->camera();
    // Orbit and zoom far out, as a user might.
    m_view->setCamera(10.0, 40.0, 30.0);
    QVERIFY(m_view->cameraMovedByUser());
    m_view->viewport()->setFocus();
    QTest::keyClick(m_view->viewport(), Qt::Key_F);
    QVERIFY(!m_view->cameraMovedByUser());
    QVERIFY(m_view->camera().distance < 10.0);
    // Frame keeps the angle.
    QVERIFY(std::abs(m_view->camera().azimuth - (10.0 + 90.0) * kPi / 180.0) < 1e-9);
    m_view->setCamera(10.0, 40.0, 30.0);
    QVERIFY(m_view->frameButton()->isVisible());
    QTest::mouseClick(m_view->frameButton(), Qt::LeftButton);
    QVERIFY(!m_view->cameraMovedByUser());
    QVERIFY(m_view->camera().distance < 10.0);
    // Reset View: back to the first angle, framed.
    QTest::mouseClick(m_view->resetViewButton(), Qt::LeftButton);
    QVERIFY(std::abs(m_view->camera().azimuth - initial.azimuth) < 1e-9);
    QVERIFY(std::abs(m_view->camera().elevation - initial.elevation) < 1e-9);
    QVERIFY(std::abs(m_view->camera().distance - initial.distance) < 1e-6 * initial.distance);
}

void TestPoseEditorView::cameraFollowsTheFigureUntilMoved()
{
    // The walk travels, but the figure is drawn in place: a key pose with
    // different legs has a different bounding sphere, so a framed camera
    // moves with the frame.
    const std::vector<int>& keys = clip()->keyPoses.frames;
    const OrbitCamera first = m_view->camera();
    bool moved = false;
    for (int key : keys) {
        m_document->selection().chooseKeyPose(key);
        if ((m_view->camera().centre - first.centre).length() > 1e-4 ||
            std::abs(m_view->camera().distance - first.distance) > 1e-4)
            moved = true;
    }
    QVERIFY(moved);
    QCOMPARE(m_view->camera().azimuth, first.azimuth);  // the angle stays
    // The user's camera stays the user's.
    m_view->setCamera(20.0, 15.0, 6.0);
    const OrbitCamera mine = m_view->camera();
    for (int key : keys)
        m_document->selection().chooseKeyPose(key);
    QCOMPARE(m_view->camera().distance, mine.distance);
    QVERIFY(m_view->camera().centre == mine.centre);
}

void TestPoseEditorView::limitsEmptyWithoutJoint()
{
    JointLimitsEditor* editor = m_view->limitsEditor();
    QCOMPARE(m_document->selection().joint(), -1);
    QCOMPARE(editor->joint(), -1);
    QVERIFY(editor->hintLabel()->isVisible());
    QVERIFY(editor->hintLabel()->text().contains(QStringLiteral("Pick a joint")));
    QVERIFY(!editor->controls()->isVisible());
    QVERIFY(!editor->isEnabled());
    // A joint, then none again: nothing of the first joint stays in view.
    m_document->selection().setJoint(jointByRole(JointRole::RightKnee));
    QVERIFY(editor->controls()->isVisible());
    QVERIFY(!editor->hintLabel()->isVisible());
    QVERIFY(editor->minimumBox(0)->value() != 0.0 || editor->maximumBox(0)->value() != 0.0);
    m_document->selection().setJoint(-1);
    QVERIFY(!editor->controls()->isVisible());
    QVERIFY(editor->hintLabel()->isVisible());
    QCOMPARE(editor->minimumBox(0)->value(), 0.0);
    QVERIFY(!editor->enabledBox()->isChecked());
}

void TestPoseEditorView::jointTreeFollowsSelection()
{
    JointTree* tree = m_view->jointTree();
    QCOMPARE(int(tree->visibleJoints().size()), clip()->motion.jointCount());
    const int elbow = jointByRole(JointRole::LeftElbow);
    m_document->selection().setJoint(elbow);
    QCOMPARE(tree->joint(), elbow);
    QCOMPARE(tree->tree()->currentItem(), tree->item(elbow));
    // The hierarchy is the skeleton's.
    const int parent = clip()->motion.skeleton().joint(elbow).parent;
    QCOMPARE(tree->item(elbow)->parent(), tree->item(parent));
    // Picking in the tree picks in the document.
    const int knee = jointByRole(JointRole::RightKnee);
    tree->tree()->setCurrentItem(tree->item(knee));
    QCOMPARE(m_document->selection().joint(), knee);
    QCOMPARE(m_view->limitsEditor()->joint(), knee);
    m_document->selection().setJoint(-1);
    QVERIFY(tree->tree()->currentItem() == nullptr);
}

void TestPoseEditorView::viewStateRoundTrips()
{
    m_view->setCamera(33.0, 21.0, 5.5);
    const QCborMap state = m_view->saveViewState();
    PoseEditorView other(*m_workbench);
    other.restoreViewState(state);
    QCOMPARE(other.saveViewState(), state);
    QVERIFY(other.cameraMovedByUser());
    QVERIFY(std::abs(other.camera().azimuth - (33.0 + 90.0) * kPi / 180.0) < 1e-12);
    QCborMap newer = state;
    newer.insert(QStringLiteral("version"), 7);
    newer.insert(QStringLiteral("camera"), QCborMap{{QStringLiteral("azimuth"), 0.0}});
    other.restoreViewState(newer);
    QCOMPARE(other.saveViewState(), state);
}

void TestPoseEditorView::screenshot()
{
    const int joint = jointByRole(JointRole::RightShoulder);
    m_document->selection().setJoint(joint);
    m_view->frameFigure();
    settle();
    QImage image = m_view->grab().toImage();
    // QWidget::grab() leaves the GL area to the widget itself: paint its
    // framebuffer in.
    {
        QPainter painter(&image);
        painter.drawImage(m_view->viewport()->geometry().topLeft(), m_view->viewport()->grabFramebuffer());
    }
    QVERIFY(image.save(artifactPath(QStringLiteral("poseeditorview.png"))));
    setPoseEditHandler(*m_workbench, nullptr);
    settle();
    image = m_view->grab().toImage();
    {
        QPainter painter(&image);
        painter.drawImage(m_view->viewport()->geometry().topLeft(), m_view->viewport()->grabFramebuffer());
    }
    QVERIFY(image.save(artifactPath(QStringLiteral("poseeditorview-noplugin.png"))));
}

QTEST_MAIN(TestPoseEditorView)
#include "test_poseeditorview.moc"
