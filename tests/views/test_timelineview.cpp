// TimelineView under a real X display (Xvfb): the walk's key poses as
// figures, selection by clicking icons at their projected positions, bar
// drags as one undo step, playback, and redraws that follow the document.

#include <views/osgviewport.h>
#include <views/timelineview.h>
#include <views/workbench.h>

#include <document/documentcommand.h>
#include <document/mergeids.h>

#include "gltestsupport.h"
#include "testdata.h"

#include <testpaths.h>

#include <QApplication>
#include <QDir>
#include <QSpinBox>
#include <QTest>

#include <memory>
#include <vector>

using namespace kinema;

namespace {

}  // namespace

class TestTimelineView : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void init();
    void cleanup();

    void oneFigurePerKeyPose();
    void clickChoosesAndSelectsSimilar();
    void shiftClickToggles_data();
    void shiftClickToggles();
    void clickOnEmptySpaceSelectsNothing();
    void barDragIsOneUndoStep_data();
    void barDragIsOneUndoStep();
    void barDragBackToStartLeavesNoCommand();
    void playbackAdvancesTheFrame();
    void keysAndFrameFieldMoveThePlayhead();
    void framesChangedRewritesOnlyTouchedFigures();
    void keyPosesChangedRebuilds();
    void fewOrNoKeyPoses_data();
    void fewOrNoKeyPoses();
    void orbitPanZoomAndViewState();
    void emptyDocument();
    void screenshots();

private:
    const Clip* clip() const { return m_document->clip(m_clip); }
    const std::vector<int>& keys() const { return clip()->keyPoses.frames; }
    // A key pose's bar as the timeline draws it and an edit of the picked
    // joint would use it.
    DisplacementKey shownBar(const KeyPoseSet& set, int key) const
    {
        const SelectionModel& selection = m_document->selection();
        return set.allBars(selection.keyFrames(), clip()->motion, selection.joint())[set.indexOf(key)];
    }
    void settle();
    void click(int keyFrame, Qt::KeyboardModifiers modifiers = Qt::NoModifier);
    void save(const QString& name);

    Clip m_prepared;
    std::unique_ptr<Document> m_document;
    std::unique_ptr<TechniqueRegistry> m_registry;
    std::unique_ptr<Workbench> m_workbench;
    std::unique_ptr<TimelineView> m_view;
    ClipId m_clip = kNoClip;
};

void TestTimelineView::initTestCase()
{
    const std::string path = test::mocapPath("walk_cmu_05_01.bvh");
    m_prepared =
        prepareClip(test::loadClip("walk_cmu_05_01.bvh"), QStringLiteral("walk"), QString::fromStdString(path));
    QVERIFY(m_prepared.keyPoses.frames.size() >= 6);
}

void TestTimelineView::init()
{
    m_document = std::make_unique<Document>();
    m_registry = std::make_unique<TechniqueRegistry>();
    m_workbench = std::make_unique<Workbench>(*m_document, *m_registry);
    m_document->undoStack().push(new AddClipCommand(*m_document, m_prepared));
    m_clip = m_document->firstClip();
    m_view = std::make_unique<TimelineView>(*m_workbench);
    m_view->resize(1200, 560);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
    settle();
}

void TestTimelineView::cleanup()
{
    m_view.reset();
    m_workbench.reset();
    m_registry.reset();
    m_document.reset();
}

void TestTimelineView::settle()
{
    // Layout and the queued re-framing after resizes, then one frame drawn.
    QCoreApplication::processEvents();
    QTest::qWait(30);
    const quint64 frames = m_view->viewport()->framesRendered();
    m_view->viewport()->requestRedraw();
    QTRY_VERIFY(m_view->viewport()->framesRendered() > frames);
}

void TestTimelineView::click(int keyFrame, Qt::KeyboardModifiers modifiers)
{
    const QPointF at = m_view->iconPosition(keyFrame);
    QVERIFY(m_view->viewport()->rect().contains(at.toPoint()));
    QCOMPARE(m_view->iconAt(at), keyFrame);
    QTest::mouseClick(m_view->viewport(), Qt::LeftButton, modifiers, at.toPoint());
}

void TestTimelineView::save(const QString& name)
{
    const QString dir = kinema::test::artifactsDir();
    QDir().mkpath(dir);
    // The whole widget (tool bar and 3D view): the 3D part is grabbed from
    // its framebuffer, which QWidget::grab composes in.
    QVERIFY(m_view->grab().save(dir + QStringLiteral("/timelineview_") + name + QStringLiteral(".png")));
}

void TestTimelineView::oneFigurePerKeyPose()
{
    QCOMPARE(m_view->shownClip(), m_clip);  // no clip selected: the first clip
    QCOMPARE(m_view->figureCount(), int(keys().size()));
    // Every icon is on screen in the default camera, in time order left to
    // right, above its figure.
    double lastX = -1e9;
    for (int key : keys()) {
        const QPointF at = m_view->iconPosition(key);
        QVERIFY2(m_view->viewport()->rect().contains(at.toPoint()), qPrintable(QString::number(key)));
        QVERIFY(at.x() > lastX);
        lastX = at.x();
        QCOMPARE(m_view->iconAt(at), key);
    }
}

void TestTimelineView::clickChoosesAndSelectsSimilar()
{
    const SelectionModel& selection = m_document->selection();
    const int key = keys()[keys().size() / 2];
    click(key);
    QCOMPARE(selection.clip(), m_clip);
    QCOMPARE(selection.chosenKeyFrame(), key);
    QVERIFY(selection.isSelected(key));
    // A walk repeats its poses: choosing one selects its repeats, and exactly
    // those SelectionModel::chooseKeyPose picks by itself.
    QVERIFY2(selection.keyFrames().size() >= 2, "no similar key pose selected in a walk");
    Document reference;
    reference.undoStack().push(new AddClipCommand(reference, m_prepared));
    reference.selection().setClip(reference.firstClip());
    reference.selection().chooseKeyPose(key);
    QCOMPARE(selection.keyFrames(), reference.selection().keyFrames());
}

void TestTimelineView::shiftClickToggles_data()
{
    QTest::addColumn<int>("chosenIndex");
    QTest::newRow("first") << 0;
    QTest::newRow("middle") << -1;  // the middle key pose
}

void TestTimelineView::shiftClickToggles()
{
    QFETCH(int, chosenIndex);
    const SelectionModel& selection = m_document->selection();
    const int chosen = chosenIndex < 0 ? keys()[keys().size() / 2] : keys()[chosenIndex];
    click(chosen);
    QCOMPARE(selection.chosenKeyFrame(), chosen);
    // A key pose not selected: shift-click adds it, again removes it; the
    // chosen one stays chosen.
    int other = -1;
    for (int key : keys())
        if (!selection.isSelected(key)) {
            other = key;
            break;
        }
    QVERIFY(other >= 0);
    const std::size_t before = selection.keyFrames().size();
    click(other, Qt::ShiftModifier);
    QVERIFY(selection.isSelected(other));
    QCOMPARE(selection.keyFrames().size(), before + 1);
    QCOMPARE(selection.chosenKeyFrame(), chosen);
    click(other, Qt::ShiftModifier);
    QVERIFY(!selection.isSelected(other));
    QCOMPARE(selection.keyFrames().size(), before);
    QCOMPARE(selection.chosenKeyFrame(), chosen);
}

void TestTimelineView::clickOnEmptySpaceSelectsNothing()
{
    const QPoint corner(10, m_view->viewport()->height() - 10);
    QCOMPARE(m_view->iconAt(corner), -1);
    QTest::mouseClick(m_view->viewport(), Qt::LeftButton, Qt::NoModifier, corner);
    QCOMPARE(m_document->selection().chosenKeyFrame(), -1);
    QVERIFY(m_document->selection().keyFrames().empty());
}

void TestTimelineView::barDragIsOneUndoStep_data()
{
    QTest::addColumn<bool>("end");
    QTest::addColumn<int>("pixels");
    QTest::newRow("end outwards") << true << 60;
    QTest::newRow("start outwards") << false << -60;
    QTest::newRow("end inwards") << true << -15;
}

void TestTimelineView::barDragIsOneUndoStep()
{
    QFETCH(bool, end);
    QFETCH(int, pixels);
    const int key = keys()[keys().size() / 2];
    click(key);
    settle();
    const KeyPoseSet original = clip()->keyPoses;
    const DisplacementKey bar = shownBar(original, key);
    const int commands = m_document->undoStack().count();

    const QPoint from = m_view->barEndPosition(key, end).toPoint();
    int hitKey = -1;
    bool hitEnd = !end;
    QVERIFY(m_view->barEndAt(from, &hitKey, &hitEnd));
    QCOMPARE(hitKey, key);
    QCOMPARE(hitEnd, end);
    QTest::mousePress(m_view->viewport(), Qt::LeftButton, Qt::NoModifier, from);
    for (int step = 1; step <= 6; ++step)
        QTest::mouseMove(m_view->viewport(), from + QPoint(pixels * step / 6, 0));
    QTest::mouseRelease(m_view->viewport(), Qt::LeftButton, Qt::NoModifier, from + QPoint(pixels, 0));

    // One command however many steps the drag had, and the end moved the way
    // the mouse went.
    QCOMPARE(m_document->undoStack().count(), commands + 1);
    const DisplacementKey moved = shownBar(clip()->keyPoses, key);
    if (end) {
        QVERIFY(pixels > 0 ? moved.end > bar.end : moved.end < bar.end);
        QCOMPARE(moved.start, bar.start);
    } else {
        QVERIFY(moved.start < bar.start);
        QCOMPARE(moved.end, bar.end);
    }
    QCOMPARE(moved.key, bar.key);
    // The handle is drawn where the bar now ends.
    settle();
    QVERIFY(std::abs(m_view->barEndPosition(key, end).x() - (from.x() + pixels)) < 12.0);

    m_document->undoStack().undo();
    QCOMPARE(clip()->keyPoses, original);
    m_document->undoStack().redo();
    QCOMPARE(shownBar(clip()->keyPoses, key).end, moved.end);
    QCOMPARE(shownBar(clip()->keyPoses, key).start, moved.start);
    // A second drag (outwards, so it surely changes something) is a second step.
    const QPoint again = m_view->barEndPosition(key, end).toPoint();
    const QPoint outwards(end ? 25 : -25, 0);
    QTest::mousePress(m_view->viewport(), Qt::LeftButton, Qt::NoModifier, again);
    QTest::mouseMove(m_view->viewport(), again + outwards);
    QTest::mouseRelease(m_view->viewport(), Qt::LeftButton, Qt::NoModifier, again + outwards);
    QCOMPARE(m_document->undoStack().count(), commands + 2);
}

void TestTimelineView::barDragBackToStartLeavesNoCommand()
{
    const int key = keys()[keys().size() / 2];
    click(key);
    settle();
    const KeyPoseSet original = clip()->keyPoses;
    const int commands = m_document->undoStack().count();
    const QPoint from = m_view->barEndPosition(key, true).toPoint();
    // Grab and let go: no edit.
    QTest::mousePress(m_view->viewport(), Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseRelease(m_view->viewport(), Qt::LeftButton, Qt::NoModifier, from);
    QCOMPARE(m_document->undoStack().count(), commands);
    // Out and back: the merged command cancels out and leaves the stack.
    QTest::mousePress(m_view->viewport(), Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(m_view->viewport(), from + QPoint(40, 0));
    QVERIFY(!(clip()->keyPoses == original));
    QTest::mouseMove(m_view->viewport(), from);
    QTest::mouseRelease(m_view->viewport(), Qt::LeftButton, Qt::NoModifier, from);
    QCOMPARE(clip()->keyPoses, original);
    QCOMPARE(m_document->undoStack().count(), commands);
}

void TestTimelineView::playbackAdvancesTheFrame()
{
    const SelectionModel& selection = m_document->selection();
    m_view->viewport()->setFocus();
    QCOMPARE(selection.currentFrame(), 0);
    QTest::keyClick(m_view->viewport(), Qt::Key_Space);
    QVERIFY(m_view->isPlaying());
    QCOMPARE(selection.clip(), m_clip);
    const quint64 frames = m_view->viewport()->framesRendered();
    QTRY_VERIFY(selection.currentFrame() >= 5);
    QVERIFY(m_view->viewport()->framesRendered() > frames);  // the playhead redraws
    QCOMPARE(m_view->frameField()->value(), selection.currentFrame());
    QTest::keyClick(m_view->viewport(), Qt::Key_Space);
    QVERIFY(!m_view->isPlaying());
    const int stopped = selection.currentFrame();
    QTest::qWait(200);
    QCOMPARE(selection.currentFrame(), stopped);
}

void TestTimelineView::keysAndFrameFieldMoveThePlayhead()
{
    const SelectionModel& selection = m_document->selection();
    m_view->viewport()->setFocus();
    QTest::keyClick(m_view->viewport(), Qt::Key_Right);
    QCOMPARE(selection.currentFrame(), 1);
    QTest::keyClick(m_view->viewport(), Qt::Key_Right);
    QTest::keyClick(m_view->viewport(), Qt::Key_Left);
    QCOMPARE(selection.currentFrame(), 1);
    QTest::keyClick(m_view->viewport(), Qt::Key_End);
    QCOMPARE(selection.currentFrame(), clip()->motion.frameCount() - 1);
    QCOMPARE(m_view->frameField()->value(), clip()->motion.frameCount() - 1);
    QTest::keyClick(m_view->viewport(), Qt::Key_Home);
    QCOMPARE(selection.currentFrame(), 0);
    m_view->frameField()->setValue(123);
    QCOMPARE(selection.currentFrame(), 123);
    m_document->selection().setCurrentFrame(77);
    QCOMPARE(m_view->frameField()->value(), 77);
}

void TestTimelineView::framesChangedRewritesOnlyTouchedFigures()
{
    const int rebuilds = m_view->rebuildCount();
    const int key = keys()[2];
    // An edit of one joint over a few frames around one key pose (an edit
    // made through a command, as every edit is).
    const Motion& motion = clip()->motion;
    JointMask mask(motion.jointCount());
    const int joint = motion.skeleton().roleJoint(JointRole::RightElbow);
    QVERIFY(joint >= 0);
    mask.set(joint);
    MotionDelta delta = MotionDelta::capture(motion, {FrameSpan{key - 1, 3}}, mask);
    for (int f = 0; f < delta.coveredFrames(); ++f)
        delta.after(f, 0) = delta.after(f, 0) * Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitX()));
    const QImage before = m_view->viewport()->grabFramebuffer();
    m_document->undoStack().push(
        new MotionEditCommand(*m_document, m_clip, std::move(delta), QStringLiteral("test"), mergeid::kTestMotionEdit));
    QCOMPARE(m_view->lastRewrittenFigures(), std::vector<int>{key});
    QCOMPARE(m_view->rebuildCount(), rebuilds);
    const QImage after = m_view->viewport()->grabFramebuffer();
    QVERIFY(before != after);  // the bent elbow shows
    m_document->undoStack().undo();
    QCOMPARE(m_view->lastRewrittenFigures(), std::vector<int>{key});
    // Outside every key frame: nothing to rewrite.
    int gapFrame = -1;
    for (std::size_t i = 1; i < keys().size(); ++i)
        if (keys()[i] - keys()[i - 1] > 2) {
            gapFrame = keys()[i - 1] + 1;
            break;
        }
    QVERIFY(gapFrame > 0);
    MotionDelta between = MotionDelta::capture(clip()->motion, {FrameSpan{gapFrame, 1}}, mask);
    between.after(0, 0) = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
    m_document->undoStack().push(new MotionEditCommand(*m_document, m_clip, std::move(between), QStringLiteral("test"),
                                                       mergeid::kTestMotionEdit));
    QVERIFY(m_view->lastRewrittenFigures().empty());
    QCOMPARE(m_view->rebuildCount(), rebuilds);
}

void TestTimelineView::keyPosesChangedRebuilds()
{
    KeyPoseSet fewer = clip()->keyPoses;
    fewer.frames.erase(fewer.frames.begin() + 1, fewer.frames.begin() + 3);
    const int count = int(fewer.frames.size());
    m_document->undoStack().push(new SetKeyPosesCommand(*m_document, m_clip, fewer, QStringLiteral("fewer")));
    QCOMPARE(m_view->figureCount(), count);
    m_document->undoStack().undo();
    QCOMPARE(m_view->figureCount(), int(m_prepared.keyPoses.frames.size()));
}

void TestTimelineView::fewOrNoKeyPoses_data()
{
    QTest::addColumn<std::vector<int>>("frames");
    QTest::newRow("none") << std::vector<int>{};
    QTest::newRow("one") << std::vector<int>{300};
    QTest::newRow("first and last") << std::vector<int>{0, 598};
}

void TestTimelineView::fewOrNoKeyPoses()
{
    QFETCH(std::vector<int>, frames);
    KeyPoseSet set = clip()->keyPoses;
    set.frames = frames;
    set.bars.clear();
    m_document->undoStack().push(new SetKeyPosesCommand(*m_document, m_clip, set, QStringLiteral("set")));
    QCOMPARE(m_view->figureCount(), int(frames.size()));
    m_view->frameAll();
    settle();
    for (int key : frames) {
        QVERIFY(m_view->viewport()->rect().contains(m_view->iconPosition(key).toPoint()));
        QCOMPARE(m_view->iconAt(m_view->iconPosition(key)), key);
    }
    // Playback and the playhead still work.
    m_view->viewport()->setFocus();
    QTest::keyClick(m_view->viewport(), Qt::Key_End);
    QCOMPARE(m_document->selection().currentFrame(), clip()->motion.frameCount() - 1);
}

void TestTimelineView::orbitPanZoomAndViewState()
{
    OsgViewport* viewport = m_view->viewport();
    const osg::Matrixd start = viewport->viewer()->getCamera()->getViewMatrix();
    const QPoint centre = viewport->rect().center() + QPoint(0, 150);
    QVERIFY(m_view->iconAt(centre) < 0);
    QTest::mousePress(viewport, Qt::RightButton, Qt::NoModifier, centre);
    QTest::mouseMove(viewport, centre + QPoint(80, 30));
    QTest::mouseRelease(viewport, Qt::RightButton, Qt::NoModifier, centre + QPoint(80, 30));
    const osg::Matrixd orbited = viewport->viewer()->getCamera()->getViewMatrix();
    QVERIFY(orbited != start);
    QWheelEvent wheel(QPointF(centre), viewport->mapToGlobal(QPointF(centre)), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(viewport, &wheel);
    const osg::Matrixd zoomed = viewport->viewer()->getCamera()->getViewMatrix();
    QVERIFY(zoomed != orbited);
    QTest::mousePress(viewport, Qt::MiddleButton, Qt::NoModifier, centre);
    QTest::mouseMove(viewport, centre + QPoint(-40, 10));
    QTest::mouseRelease(viewport, Qt::MiddleButton, Qt::NoModifier, centre + QPoint(-40, 10));
    const osg::Matrixd panned = viewport->viewer()->getCamera()->getViewMatrix();
    QVERIFY(panned != zoomed);

    // The camera round-trips through the view state into another view.
    const QCborMap state = m_view->saveViewState();
    TimelineView other(*m_workbench);
    other.resize(m_view->size());
    other.restoreViewState(state);
    other.show();
    QVERIFY(QTest::qWaitForWindowExposed(&other));
    QCoreApplication::processEvents();
    const osg::Matrixd restored = other.viewport()->viewer()->getCamera()->getViewMatrix();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            QVERIFY(std::abs(restored(r, c) - panned(r, c)) < 1e-9);
    // F frames everything again.
    viewport->setFocus();
    QTest::keyClick(viewport, Qt::Key_F);
    for (int key : keys())
        QVERIFY(viewport->rect().contains(m_view->iconPosition(key).toPoint()));
    // A bad state is ignored.
    QCborMap bad;
    bad.insert(QStringLiteral("camera"), QCborMap{{QStringLiteral("distance"), qQNaN()}});
    const osg::Matrixd framed = viewport->viewer()->getCamera()->getViewMatrix();
    m_view->restoreViewState(bad);
    QVERIFY(viewport->viewer()->getCamera()->getViewMatrix() == framed);
}

void TestTimelineView::emptyDocument()
{
    Document empty;
    TechniqueRegistry registry;
    Workbench workbench(empty, registry);
    TimelineView view(workbench);
    view.resize(600, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QCOMPARE(view.figureCount(), 0);
    QCOMPARE(view.shownClip(), kNoClip);
    view.viewport()->setFocus();
    QTest::keyClick(view.viewport(), Qt::Key_Space);
    QVERIFY(!view.isPlaying());
    QTest::mouseClick(view.viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(300, 150));
    view.viewport()->grabFramebuffer();
    // A clip arriving shows up.
    empty.undoStack().push(new AddClipCommand(empty, m_prepared));
    QCOMPARE(view.figureCount(), int(m_prepared.keyPoses.frames.size()));
    empty.undoStack().undo();
    QCOMPARE(view.figureCount(), 0);
}

void TestTimelineView::screenshots()
{
    m_view->resize(1280, 720);
    settle();
    save(QStringLiteral("default"));
    const int key = keys()[keys().size() / 2];
    click(key);
    m_document->selection().setCurrentFrame(keys()[3] + 4);
    settle();
    save(QStringLiteral("chosen_similar"));
    // Closer, from the side: the figures' depth and the bars.
    OsgViewport* viewport = m_view->viewport();
    const QPoint at = m_view->iconPosition(key).toPoint();
    for (int i = 0; i < 4; ++i) {
        QWheelEvent wheel(QPointF(at), viewport->mapToGlobal(QPointF(at)), QPoint(), QPoint(0, 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(viewport, &wheel);
    }
    const QPoint empty(40, viewport->height() - 30);
    QTest::mousePress(viewport, Qt::RightButton, Qt::NoModifier, empty);
    QTest::mouseMove(viewport, empty + QPoint(60, -20));
    QTest::mouseRelease(viewport, Qt::RightButton, Qt::NoModifier, empty + QPoint(60, -20));
    settle();
    save(QStringLiteral("closeup"));
}

QTEST_MAIN(TestTimelineView)
#include "test_timelineview.moc"
