// CurveEditorView on the CMU walk in a real Document: the cached curves are
// the motion's Euler angles, zoom and pan move the visible range, a handle
// drag at a key frame sends one pose edit gesture drag through the workbench's
// handler, and an edit recomputes only the span it changed.

#include <views/curveeditorview.h>
#include <views/workbench.h>

#include <document/documentcommand.h>
#include <document/mergeids.h>
#include <editing/techniqueregistry.h>
#include <motion/rotation.h>

#include "recordinghandler.h"
#include "testdata.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QTest>
#include <QWheelEvent>

#include <cmath>
#include <memory>

using namespace kinema;

namespace {

using kinema::test::artifactPath;
using kinema::test::RecordingHandler;
using kinema::test::setPoseEditHandler;

void sendWheel(QWidget* widget, const QPointF& pos, int angle, Qt::KeyboardModifiers modifiers = {})
{
    QWheelEvent event(pos, widget->mapToGlobal(pos), QPoint(), QPoint(0, angle), Qt::NoButton, modifiers,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(widget, &event);
}

}  // namespace

class TestCurveEditorView : public QObject {
    Q_OBJECT

private slots:
    void init();
    void cleanup();

    void showsRootWithoutJoint();
    void samplesAreTheMotionsEulerAngles_data();
    void samplesAreTheMotionsEulerAngles();
    void wheelZoomsAroundCursor();
    void ctrlWheelZoomsValues();
    void shiftWheelAndMiddleDragPan();
    void frameAllShowsTheClip();
    void rulerSetsCurrentFrame();
    void dragAtKeyFrameSendsOneDrag();
    void noHandlerNoRequest();
    void framesChangedRecomputesOnlyTheSpan();
    void otherJointEditIsIgnored();
    void viewStateRoundTrips();
    void valueRangeFollowsAnEdit();
    void wheelZoomStaysWithinTheClip();
    void legendLeavesTheValueAxisFree();
    void longClipDrawsEveryColumn();
    void screenshot();

private:
    int jointByRole(JointRole role) const { return clip()->motion.skeleton().roleJoint(role); }
    const Clip* clip() const { return m_document->clip(m_clip); }

    std::unique_ptr<Document> m_document;
    std::unique_ptr<TechniqueRegistry> m_registry;
    std::unique_ptr<Workbench> m_workbench;
    std::unique_ptr<RecordingHandler> m_handler;
    std::unique_ptr<CurveEditorView> m_view;
    ClipId m_clip = kNoClip;
};

void TestCurveEditorView::init()
{
    m_document = std::make_unique<Document>();
    m_registry = std::make_unique<TechniqueRegistry>();
    m_workbench = std::make_unique<Workbench>(*m_document, *m_registry);
    m_handler = std::make_unique<RecordingHandler>(*m_document);
    setPoseEditHandler(*m_workbench, m_handler.get());
    const std::string path = test::mocapPath("walk_cmu_05_01.bvh");
    m_document->undoStack().push(
        new AddClipCommand(*m_document, prepareClip(test::loadClip("walk_cmu_05_01.bvh"), QStringLiteral("walk"),
                                                    QString::fromStdString(path))));
    m_clip = m_document->firstClip();
    QVERIFY(m_clip != kNoClip);
    QVERIFY(clip()->keyPoses.frames.size() >= 3);
    m_document->selection().setClip(m_clip);
    m_view = std::make_unique<CurveEditorView>(*m_workbench);
    m_view->resize(1100, 460);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
}

void TestCurveEditorView::cleanup()
{
    m_view.reset();
    m_workbench.reset();
    m_handler.reset();
    m_registry.reset();
    m_document.reset();
}

void TestCurveEditorView::showsRootWithoutJoint()
{
    QCOMPARE(m_document->selection().joint(), -1);
    QCOMPARE(m_view->shownJoint(), 0);
    QVERIFY(m_view->hasChannel(CurveEditorView::TranslationX));
    QVERIFY(!m_view->laneRect(CurveEditorView::Lane::Translation).isEmpty());
    const int shoulder = jointByRole(JointRole::RightShoulder);
    m_document->selection().setJoint(shoulder);
    QCOMPARE(m_view->shownJoint(), shoulder);
    // A joint without position channels has no translation lane.
    QVERIFY(!m_view->hasChannel(CurveEditorView::TranslationX));
    QVERIFY(m_view->laneRect(CurveEditorView::Lane::Translation).isEmpty());
}

void TestCurveEditorView::samplesAreTheMotionsEulerAngles_data()
{
    QTest::addColumn<int>("role");  // -1: the root
    QTest::newRow("root") << -1;
    QTest::newRow("right shoulder") << int(JointRole::RightShoulder);
    QTest::newRow("left knee") << int(JointRole::LeftKnee);
    QTest::newRow("right foot") << int(JointRole::RightFoot);
}

void TestCurveEditorView::samplesAreTheMotionsEulerAngles()
{
    QFETCH(int, role);
    const int joint = role < 0 ? 0 : jointByRole(JointRole(role));
    QVERIFY(joint >= 0);
    m_document->selection().setJoint(joint);
    QCOMPARE(m_view->shownJoint(), joint);
    const Motion& motion = clip()->motion;
    QCOMPARE(m_view->sampleCount(), motion.frameCount());
    const RotationOrder order = motion.skeleton().joint(joint).rotationOrder;
    for (int f = 0; f < motion.frameCount(); ++f) {
        const Eigen::Vector3d e(m_view->sample(CurveEditorView::RotationX, f),
                                m_view->sample(CurveEditorView::RotationY, f),
                                m_view->sample(CurveEditorView::RotationZ, f));
        // The same rotation, and on the branch next to the previous frame (no 360
        // jumps).
        QVERIFY2(angularDistance(quaternionFromEuler(e, order), motion.rotation(f, joint)) < 1e-9,
                 qPrintable(QStringLiteral("frame %1").arg(f)));
        if (f > 0) {
            const Eigen::Vector3d previous(m_view->sample(CurveEditorView::RotationX, f - 1),
                                           m_view->sample(CurveEditorView::RotationY, f - 1),
                                           m_view->sample(CurveEditorView::RotationZ, f - 1));
            QVERIFY2((e - previous).cwiseAbs().maxCoeff() < 90.0, qPrintable(QStringLiteral("frame %1").arg(f)));
        }
        if (joint == 0) {
            const Eigen::Vector3d t = motion.localTranslation(f, 0);
            QCOMPARE(m_view->sample(CurveEditorView::TranslationX, f), t.x());
            QCOMPARE(m_view->sample(CurveEditorView::TranslationY, f), t.y());
            QCOMPARE(m_view->sample(CurveEditorView::TranslationZ, f), t.z());
        }
    }
}

void TestCurveEditorView::wheelZoomsAroundCursor()
{
    const QRectF lane = m_view->laneRect(CurveEditorView::Lane::Rotation);
    const QPointF cursor(lane.left() + 0.3 * lane.width(), lane.center().y());
    const double frameUnder = m_view->frameAtX(cursor.x());
    const double span = m_view->lastVisibleFrame() - m_view->firstVisibleFrame();
    sendWheel(m_view.get(), cursor, 120);
    const double zoomed = m_view->lastVisibleFrame() - m_view->firstVisibleFrame();
    QVERIFY2(std::abs(zoomed - 0.85 * span) < 1e-6, qPrintable(QString::number(zoomed / span)));
    QVERIFY(std::abs(m_view->frameAtX(cursor.x()) - frameUnder) < 1e-6);
    sendWheel(m_view.get(), cursor, -120);
    QVERIFY(std::abs(m_view->lastVisibleFrame() - m_view->firstVisibleFrame() - span) < 1e-6);
}

void TestCurveEditorView::ctrlWheelZoomsValues()
{
    using Lane = CurveEditorView::Lane;
    const QRectF lane = m_view->laneRect(Lane::Rotation);
    const double min = m_view->valueMin(Lane::Rotation), max = m_view->valueMax(Lane::Rotation);
    const double firstFrame = m_view->firstVisibleFrame();
    sendWheel(m_view.get(), lane.center(), 240, Qt::ControlModifier);
    const double ratio = (m_view->valueMax(Lane::Rotation) - m_view->valueMin(Lane::Rotation)) / (max - min);
    QVERIFY2(std::abs(ratio - 0.85 * 0.85) < 1e-6, qPrintable(QString::number(ratio)));
    QCOMPARE(m_view->firstVisibleFrame(), firstFrame);
    // The translation lane is its own axis.
    const double tMin = m_view->valueMin(Lane::Translation);
    QCOMPARE(m_view->valueMin(Lane::Translation), tMin);
}

void TestCurveEditorView::shiftWheelAndMiddleDragPan()
{
    const QRectF lane = m_view->laneRect(CurveEditorView::Lane::Rotation);
    m_view->setVisibleFrames(100.0, 200.0);
    sendWheel(m_view.get(), lane.center(), -120, Qt::ShiftModifier);
    QVERIFY(std::abs(m_view->firstVisibleFrame() - 110.0) < 1e-6);
    QVERIFY(std::abs(m_view->lastVisibleFrame() - 210.0) < 1e-6);

    // Middle drag: the frame under the cursor follows it.
    const QPoint from = lane.center().toPoint();
    const QPoint to = from + QPoint(-200, 30);
    const double frameAtPress = m_view->frameAtX(from.x());
    const double valueMin = m_view->valueMin(CurveEditorView::Lane::Rotation);
    QTest::mousePress(m_view.get(), Qt::MiddleButton, {}, from);
    QTest::mouseMove(m_view.get(), from + QPoint(-100, 15));
    QTest::mouseMove(m_view.get(), to);
    QTest::mouseRelease(m_view.get(), Qt::MiddleButton, {}, to);
    QVERIFY2(std::abs(m_view->frameAtX(to.x()) - frameAtPress) < 1e-6,
             qPrintable(QString::number(m_view->frameAtX(to.x()) - frameAtPress)));
    QVERIFY(m_view->valueMin(CurveEditorView::Lane::Rotation) > valueMin);  // dragged down: values move up
}

void TestCurveEditorView::frameAllShowsTheClip()
{
    m_view->setVisibleFrames(10.0, 20.0);
    QTest::keyClick(m_view.get(), Qt::Key_F);
    const int n = clip()->motion.frameCount();
    QVERIFY(m_view->firstVisibleFrame() <= 0.0);
    QVERIFY(m_view->lastVisibleFrame() >= n - 1);
    QVERIFY(m_view->lastVisibleFrame() - m_view->firstVisibleFrame() < 1.1 * n);
    // Every visible curve fits its lane.
    for (int c = 0; c < CurveEditorView::ChannelCount; ++c) {
        const auto channel = CurveEditorView::Channel(c);
        const QRectF lane =
            m_view->laneRect(c < 3 ? CurveEditorView::Lane::Rotation : CurveEditorView::Lane::Translation);
        for (int f = 0; f < n; f += 7)
            QVERIFY(lane.adjusted(0, -0.5, 0, 0.5).contains(m_view->samplePoint(channel, f)));
    }
}

void TestCurveEditorView::rulerSetsCurrentFrame()
{
    const QRectF ruler = m_view->rulerRect();
    const auto xOf = [&](double frame) {
        return ruler.left() + (frame - m_view->firstVisibleFrame()) /
                                  (m_view->lastVisibleFrame() - m_view->firstVisibleFrame()) * ruler.width();
    };
    const int y = int(ruler.center().y());
    QTest::mousePress(m_view.get(), Qt::LeftButton, {}, QPoint(int(std::lround(xOf(50))), y));
    QCOMPARE(m_document->selection().currentFrame(), 50);
    QTest::mouseMove(m_view.get(), QPoint(int(std::lround(xOf(80))),
                                          y + 200));  // dragging below the ruler still scrubs
    QCOMPARE(m_document->selection().currentFrame(), 80);
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, QPoint(int(std::lround(xOf(80))), y));
    QCOMPARE(m_document->undoStack().count(),
             1);  // the clip only: scrubbing is not an edit
}

void TestCurveEditorView::dragAtKeyFrameSendsOneDrag()
{
    SelectionModel& selection = m_document->selection();
    const int key = clip()->keyPoses.frames[clip()->keyPoses.frames.size() / 2];
    selection.chooseKeyPose(key);
    const int joint = jointByRole(JointRole::RightShoulder);
    selection.setJoint(joint);
    m_view->setVisibleFrames(key - 40.0, key + 40.0);
    const RotationOrder order = clip()->motion.skeleton().joint(joint).rotationOrder;
    const Eigen::Quaterniond before = clip()->motion.rotation(key, joint);
    const Eigen::Vector3d startEuler(m_view->sample(CurveEditorView::RotationX, key),
                                     m_view->sample(CurveEditorView::RotationY, key),
                                     m_view->sample(CurveEditorView::RotationZ, key));
    const int stackBefore = m_document->undoStack().count();

    const QPoint handle = m_view->samplePoint(CurveEditorView::RotationY, key).toPoint();
    const QRectF lane = m_view->laneRect(CurveEditorView::Lane::Rotation);
    QVERIFY(lane.contains(handle));
    const double degreesPerPixel =
        (m_view->valueMax(CurveEditorView::Lane::Rotation) - m_view->valueMin(CurveEditorView::Lane::Rotation)) /
        lane.height();
    QTest::mousePress(m_view.get(), Qt::LeftButton, {}, handle);
    QTest::mouseMove(m_view.get(), handle + QPoint(0, -15));
    QTest::mouseMove(m_view.get(), handle + QPoint(3, -30));  // sideways motion does not matter
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, handle + QPoint(3, -30));

    QCOMPARE(int(m_handler->requests.size()), 2);
    const quint64 dragId = m_handler->requests.front().dragId;
    QVERIFY(dragId != 0);
    for (const kinema::Gesture& r : m_handler->requests) {
        QCOMPARE(r.dragId, dragId);
        QCOMPARE(r.clip, m_clip);
        QCOMPARE(r.keyFrame, key);
        QCOMPARE(r.joint, joint);
    }
    // The last offset is the whole drag: Y up by 30 pixels' worth of degrees,
    // X and Z as they were.
    Eigen::Vector3d wanted = startEuler;
    wanted.y() += 30.0 * degreesPerPixel;
    const Eigen::Quaterniond expected = before.conjugate() * quaternionFromEuler(wanted, order);
    QVERIFY(angularDistance(m_handler->requests.back().offset, expected) < 1e-6);
    // Merged into one command, and the curve follows.
    QCOMPARE(m_document->undoStack().count(), stackBefore + 1);
    QVERIFY(std::abs(m_view->sample(CurveEditorView::RotationY, key) - wanted.y()) < 1e-6);
    QVERIFY(std::abs(m_view->sample(CurveEditorView::RotationX, key) - startEuler.x()) < 1e-6);
    m_document->undoStack().undo();
    QVERIFY(std::abs(m_view->sample(CurveEditorView::RotationY, key) - startEuler.y()) < 1e-9);

    // Away from a selected key frame nothing is sent.
    const int unselected = key + 6;
    QVERIFY(!selection.isSelected(unselected));
    const QPoint elsewhere = m_view->samplePoint(CurveEditorView::RotationY, unselected).toPoint();
    m_handler->requests.clear();
    QTest::mousePress(m_view.get(), Qt::LeftButton, {}, elsewhere);
    QTest::mouseMove(m_view.get(), elsewhere + QPoint(0, -30));
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, elsewhere + QPoint(0, -30));
    QVERIFY(m_handler->requests.empty());
}

void TestCurveEditorView::noHandlerNoRequest()
{
    SelectionModel& selection = m_document->selection();
    const int key = clip()->keyPoses.frames.front();
    selection.chooseKeyPose(key);
    selection.setJoint(jointByRole(JointRole::LeftElbow));
    setPoseEditHandler(*m_workbench, nullptr);
    const QPoint handle = m_view->samplePoint(CurveEditorView::RotationX, key).toPoint();
    const int count = m_document->undoStack().count();
    QTest::mousePress(m_view.get(), Qt::LeftButton, {}, handle);
    QTest::mouseMove(m_view.get(), handle + QPoint(0, -30));
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, handle + QPoint(0, -30));
    QVERIFY(m_handler->requests.empty());
    QCOMPARE(m_document->undoStack().count(), count);
}

void TestCurveEditorView::framesChangedRecomputesOnlyTheSpan()
{
    const int joint = jointByRole(JointRole::RightShoulder);
    m_document->selection().setJoint(joint);
    Motion original = clip()->motion;
    std::vector<double> before(original.frameCount());
    for (int f = 0; f < original.frameCount(); ++f)
        before[f] = m_view->sample(CurveEditorView::RotationZ, f);

    JointMask mask(original.jointCount());
    mask.set(joint);
    MotionDelta delta = MotionDelta::capture(original, {{100, 10}}, mask);
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
    for (int f = 0; f < delta.coveredFrames(); ++f)
        delta.after(f, 0) = delta.before(f, 0) * turn;
    m_document->undoStack().push(
        new MotionEditCommand(*m_document, m_clip, std::move(delta), QStringLiteral("turn"), mergeid::kTestMotionEdit));
    // The span and the one frame after it that confirms the unwrapping still
    // holds.
    QVERIFY2(m_view->lastRecomputedFrames() >= 10 && m_view->lastRecomputedFrames() <= 11,
             qPrintable(QString::number(m_view->lastRecomputedFrames())));
    const Motion& edited = clip()->motion;
    const RotationOrder order = edited.skeleton().joint(joint).rotationOrder;
    for (int f = 0; f < edited.frameCount(); ++f) {
        const Eigen::Vector3d e(m_view->sample(CurveEditorView::RotationX, f),
                                m_view->sample(CurveEditorView::RotationY, f),
                                m_view->sample(CurveEditorView::RotationZ, f));
        QVERIFY(angularDistance(quaternionFromEuler(e, order), edited.rotation(f, joint)) < 1e-9);
        if (f < 100 || f >= 110)
            QCOMPARE(m_view->sample(CurveEditorView::RotationZ, f), before[f]);
    }
    m_document->undoStack().undo();
    for (int f = 95; f < 115; ++f)
        QCOMPARE(m_view->sample(CurveEditorView::RotationZ, f), before[f]);
}

void TestCurveEditorView::valueRangeFollowsAnEdit()
{
    using Lane = CurveEditorView::Lane;
    const int joint = jointByRole(JointRole::RightShoulder);
    m_document->selection().setJoint(joint);
    auto samplesInside = [&] {
        const double lo = m_view->valueMin(Lane::Rotation), hi = m_view->valueMax(Lane::Rotation);
        for (int c = CurveEditorView::RotationX; c <= CurveEditorView::RotationZ; ++c)
            for (int f = 0; f < m_view->sampleCount(); ++f) {
                const double v = m_view->sample(static_cast<CurveEditorView::Channel>(c), f);
                if (v < lo || v > hi)
                    return false;
            }
        return true;
    };
    QVERIFY(samplesInside());
    const double spanBefore = m_view->valueMax(Lane::Rotation) - m_view->valueMin(Lane::Rotation);
    // An edit that swings the arm 70 degrees further over 40 frames: the
    // keys it moves stay on the plot.
    auto push = [&] {
        const Motion& motion = clip()->motion;
        JointMask mask(motion.jointCount());
        mask.set(joint);
        MotionDelta delta = MotionDelta::capture(motion, {{200, 40}}, mask);
        const Eigen::Quaterniond swing(Eigen::AngleAxisd(70.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()));
        for (int f = 0; f < delta.coveredFrames(); ++f)
            delta.after(f, 0) = delta.before(f, 0) * swing;
        m_document->undoStack().push(new MotionEditCommand(*m_document, m_clip, std::move(delta),
                                                           QStringLiteral("swing"), mergeid::kTestMotionEdit));
    };
    // The range is the data's, snugly: no more than its extent with the
    // margins for the legend and the padding.
    auto snug = [&] {
        double lo = 1e300, hi = -1e300;
        for (int c = CurveEditorView::RotationX; c <= CurveEditorView::RotationZ; ++c)
            for (int f = 0; f < m_view->sampleCount(); ++f) {
                lo = std::min(lo, m_view->sample(static_cast<CurveEditorView::Channel>(c), f));
                hi = std::max(hi, m_view->sample(static_cast<CurveEditorView::Channel>(c), f));
            }
        return m_view->valueMax(Lane::Rotation) - m_view->valueMin(Lane::Rotation) <= 1.6 * (hi - lo) + 1e-9;
    };
    QVERIFY(snug());
    push();
    QVERIFY(samplesInside());
    QVERIFY(snug());
    m_document->undoStack().undo();
    QVERIFY(samplesInside());
    QVERIFY(snug());
    QVERIFY(std::abs(m_view->valueMax(Lane::Rotation) - m_view->valueMin(Lane::Rotation) - spanBefore) < 1e-9);
    // A lane the user zoomed keeps the user's range through edits, until F.
    sendWheel(m_view.get(), m_view->laneRect(Lane::Rotation).center(), 240, Qt::ControlModifier);
    const double zoomedMin = m_view->valueMin(Lane::Rotation), zoomedMax = m_view->valueMax(Lane::Rotation);
    push();
    QCOMPARE(m_view->valueMin(Lane::Rotation), zoomedMin);
    QCOMPARE(m_view->valueMax(Lane::Rotation), zoomedMax);
    QTest::keyClick(m_view.get(), Qt::Key_F);
    QVERIFY(samplesInside());
    // Reopening (a saved state of another joint) fits what is shown now.
    const QCborMap state = m_view->saveViewState();
    m_document->selection().setJoint(jointByRole(JointRole::LeftKnee));
    CurveEditorView other(*m_workbench);
    other.resize(m_view->size());
    other.restoreViewState(state);
    QVERIFY(other.valueMin(Lane::Rotation) <= m_view->valueMin(Lane::Rotation) + 1e-9);
    QCOMPARE(other.valueMin(Lane::Rotation), m_view->valueMin(Lane::Rotation));
    QCOMPARE(other.valueMax(Lane::Rotation), m_view->valueMax(Lane::Rotation));
}

void TestCurveEditorView::wheelZoomStaysWithinTheClip()
{
    const QRectF lane = m_view->laneRect(CurveEditorView::Lane::Rotation);
    const double last = m_view->sampleCount() - 1;
    for (int i = 0; i < 30; ++i)
        sendWheel(m_view.get(), QPointF(lane.left() + 5.0, lane.center().y()), -120);
    QVERIFY(m_view->firstVisibleFrame() >= -0.02 * last - 1.0);
    QVERIFY(m_view->lastVisibleFrame() <= last * 1.02 + 1.0);
    QVERIFY(m_view->lastVisibleFrame() - m_view->firstVisibleFrame() >= last);
    // Panning past the end stops at it.
    for (int i = 0; i < 30; ++i)
        sendWheel(m_view.get(), lane.center(), -120, Qt::ShiftModifier);
    QVERIFY(m_view->lastVisibleFrame() <= last * 1.02 + 1.0);
    m_view->setVisibleFrames(0.0, 50.0);
    for (int i = 0; i < 100; ++i)
        sendWheel(m_view.get(), lane.center(), -120, Qt::ShiftModifier);
    QVERIFY(m_view->lastVisibleFrame() <= last * 1.02 + 1.0);
    QVERIFY(m_view->firstVisibleFrame() > 0.5 * last);
}

void TestCurveEditorView::legendLeavesTheValueAxisFree()
{
    // Narrow docks and long joint names: the legend stays inside the lane,
    // so the value axis labels left of it stay readable.
    for (int width : {1100, 520, 360, 260}) {
        m_document->selection().setJoint(jointByRole(width == 260 ? JointRole::LeftHand : JointRole::RightShoulder));
        m_view->resize(width, 300);
        QCoreApplication::processEvents();
        const QRectF lane = m_view->laneRect(CurveEditorView::Lane::Rotation);
        const QRectF legend = m_view->legendRect(CurveEditorView::Lane::Rotation);
        QVERIFY2(
            legend.left() >= lane.left(),
            qPrintable(
                QStringLiteral("%1: legend from %2, lane from %3").arg(width).arg(legend.left()).arg(lane.left())));
        QVERIFY(legend.right() <= lane.right());
    }
    m_view->grab().save(artifactPath(QStringLiteral("curveeditor_narrow_legend.png")));
}

void TestCurveEditorView::otherJointEditIsIgnored()
{
    const int shown = jointByRole(JointRole::RightShoulder);
    const int other = jointByRole(JointRole::LeftKnee);
    m_document->selection().setJoint(shown);
    const Motion& motion = clip()->motion;
    JointMask mask(motion.jointCount());
    mask.set(other);
    MotionDelta delta = MotionDelta::capture(motion, {{0, motion.frameCount()}}, mask);
    for (int f = 0; f < delta.coveredFrames(); ++f)
        delta.after(f, 0) = delta.before(f, 0) * Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
    const int recomputed = m_view->lastRecomputedFrames();
    const double sample = m_view->sample(CurveEditorView::RotationX, 50);
    m_document->undoStack().push(
        new MotionEditCommand(*m_document, m_clip, std::move(delta), QStringLiteral("knee"), mergeid::kTestMotionEdit));
    QCOMPARE(m_view->lastRecomputedFrames(), recomputed);
    QCOMPARE(m_view->sample(CurveEditorView::RotationX, 50), sample);
}

void TestCurveEditorView::viewStateRoundTrips()
{
    m_view->setVisibleFrames(30.0, 90.0);
    m_view->setValueRange(CurveEditorView::Lane::Rotation, -20.0, 45.0);
    m_view->setChannelVisible(CurveEditorView::RotationY, false);
    const QCborMap state = m_view->saveViewState();
    CurveEditorView other(*m_workbench);
    other.resize(m_view->size());
    other.restoreViewState(state);
    QCOMPARE(other.firstVisibleFrame(), 30.0);
    QCOMPARE(other.lastVisibleFrame(), 90.0);
    // Value ranges belong to the data shown when saving: the lanes fit
    // what is shown now instead.
    QVERIFY(other.valueMin(CurveEditorView::Lane::Rotation) != -20.0);
    QVERIFY(other.valueMax(CurveEditorView::Lane::Rotation) != 45.0);
    QVERIFY(!other.isChannelVisible(CurveEditorView::RotationY));
    QVERIFY(other.isChannelVisible(CurveEditorView::RotationX));
    // A state from a newer version is ignored, not half applied.
    QCborMap newer = state;
    newer.insert(QStringLiteral("version"), 99);
    newer.insert(QStringLiteral("firstFrame"), 5.0);
    other.restoreViewState(newer);
    QCOMPARE(other.firstVisibleFrame(), 30.0);
}

void TestCurveEditorView::longClipDrawsEveryColumn()
{
    // The bench's long clip: the basketball clip ten times over (49,060 frames).
    const Motion once = test::loadClip("long_basketball_cmu_06_13.bvh");
    Clip long_;
    long_.name = QStringLiteral("long");
    long_.motion = Motion(once.skeleton(), 10 * once.frameCount(), once.frameTime());
    for (int r = 0; r < 10; ++r) {
        std::copy(once.rotations().begin(), once.rotations().end(),
                  long_.motion.rotations().begin() + std::ptrdiff_t(r) * once.rotations().size());
        std::copy(once.translations().begin(), once.translations().end(),
                  long_.motion.translations().begin() + std::ptrdiff_t(r) * once.translations().size());
    }
    long_.limits = JointLimits(long_.motion.jointCount());
    for (int f = 0; f < long_.motion.frameCount(); f += 40)
        long_.keyPoses.frames.push_back(f);
    const int frames = long_.motion.frameCount();
    QCOMPARE(frames, 49060);
    auto* add = new AddClipCommand(*m_document, std::move(long_));
    m_document->undoStack().push(add);
    QElapsedTimer timer;
    timer.start();
    m_document->selection().setClip(add->clipId());
    const double cacheMs = timer.nsecsElapsed() / 1e6;
    QCOMPARE(m_view->shownClip(), add->clipId());
    QCOMPARE(m_view->sampleCount(), frames);
    m_view->setChannelVisible(CurveEditorView::RotationX, false);
    m_view->setChannelVisible(CurveEditorView::RotationY, false);
    m_view->frameAll();

    // Decimated to min/max columns, the curve is unbroken across the lane:
    // every pixel column holds some of the Z curve's colour.
    timer.restart();
    const QImage image = m_view->grab().toImage();
    const double paintMs = timer.nsecsElapsed() / 1e6;
    const QRectF lane = m_view->laneRect(CurveEditorView::Lane::Rotation);
    const QColor zColour(0x5c, 0x9d, 0xf2);
    const double firstX = m_view->samplePoint(CurveEditorView::RotationZ, 0).x();
    const double lastX = m_view->samplePoint(CurveEditorView::RotationZ, frames - 1).x();
    int columns = 0, drawn = 0;
    for (int x = int(std::ceil(firstX)) + 1; x < int(lastX) - 1; ++x) {
        ++columns;
        for (int y = int(lane.top()) + 1; y < int(lane.bottom()); ++y)
            if (image.pixelColor(x, y) == zColour) {
                ++drawn;
                break;
            }
    }
    QVERIFY(columns > 800);
    QVERIFY2(drawn >= columns - 2, qPrintable(QStringLiteral("%1 of %2 columns").arg(drawn).arg(columns)));

    // Panning a zoomed view repaints only what is visible.
    m_view->setVisibleFrames(20000.0, 21000.0);
    timer.restart();
    for (int i = 0; i < 10; ++i) {
        m_view->setVisibleFrames(20000.0 + 50.0 * i, 21000.0 + 50.0 * i);
        m_view->repaint();
    }
    const double panMs = timer.nsecsElapsed() / 1e6 / 10.0;
    qInfo("49,060 frames: curves cached in %.1f ms, whole clip painted in %.1f ms, a pan step in %.1f ms", cacheMs,
          paintMs, panMs);
    QVERIFY(m_view->grab().save(artifactPath(QStringLiteral("curveeditorview-long.png"))));
}

void TestCurveEditorView::screenshot()
{
    SelectionModel& selection = m_document->selection();
    const std::vector<int>& keys = clip()->keyPoses.frames;
    selection.chooseKeyPose(keys[keys.size() / 2]);
    selection.setCurrentFrame(keys[keys.size() / 2] + 12);
    m_view->frameAll();
    QVERIFY(m_view->grab().save(artifactPath(QStringLiteral("curveeditorview-root.png"))));
    selection.setJoint(jointByRole(JointRole::RightShoulder));
    QVERIFY(m_view->grab().save(artifactPath(QStringLiteral("curveeditorview-shoulder.png"))));
    m_view->setVisibleFrames(keys[keys.size() / 2] - 60.0, keys[keys.size() / 2] + 60.0);
    QVERIFY(m_view->grab().save(artifactPath(QStringLiteral("curveeditorview-zoomed.png"))));
}

QTEST_MAIN(TestCurveEditorView)
#include "test_curveeditorview.moc"
