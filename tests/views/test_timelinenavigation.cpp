// Getting around the 3D timeline as an animator does on real clips: a clip
// opens framed (never with another clip's camera), each clip keeps its own
// camera, a long clip shows a readable window of key poses with an overview
// strip of the whole, and next / previous key pose steps through it with the
// view following.

#include <views/osgviewport.h>
#include <views/timelineoverview.h>
#include <views/timelineview.h>
#include <views/workbench.h>

#include <document/documentcommand.h>

#include "gltestsupport.h"
#include "recordinghandler.h"
#include "testdata.h"

#include <QApplication>
#include <QSpinBox>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>

#include <memory>

using namespace kinema;

class TestTimelineNavigation : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void init();
    void cleanup();

    void secondClipOpensFramed();
    void savedCamerasBelongToTheirClip();
    void longClipShowsAReadableWindow();
    void danceOpensReadable();
    void nextAndPreviousKeyPose();
    void overviewGoesToAFrame();
    void chosenKeyPoseMovesTheFrameCounter();

private:
    ClipId add(const Clip& clip);
    void settle();
    void zoomIn(int steps);
    int iconsOnScreen() const;
    bool onScreen(int keyFrame) const;

    Clip m_walk, m_run, m_long, m_dance;
    std::unique_ptr<Document> m_document;
    std::unique_ptr<TechniqueRegistry> m_registry;
    std::unique_ptr<Workbench> m_workbench;
    std::unique_ptr<TimelineView> m_view;
};

void TestTimelineNavigation::initTestCase()
{
    auto prepare = [](const char* file) {
        return prepareClip(test::loadClip(file), QString::fromLatin1(file),
                           QString::fromStdString(test::mocapPath(file)));
    };
    m_walk = prepare("walk_cmu_05_01.bvh");
    // Another rig in other units (the iClone skeleton, centimetres).
    m_run = prepare("run_cmu_02_03_iclone.bvh");
    m_long = prepare("long_basketball_cmu_06_13.bvh");
    m_dance = prepare("dance_cmu_05_02.bvh");
    QVERIFY(m_long.keyPoses.frames.size() > 60);
}

void TestTimelineNavigation::init()
{
    m_document = std::make_unique<Document>();
    m_registry = std::make_unique<TechniqueRegistry>();
    m_workbench = std::make_unique<Workbench>(*m_document, *m_registry);
    m_view = std::make_unique<TimelineView>(*m_workbench);
    m_view->resize(1200, 520);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
}

void TestTimelineNavigation::cleanup()
{
    m_view.reset();
    m_workbench.reset();
    m_registry.reset();
    m_document.reset();
}

ClipId TestTimelineNavigation::add(const Clip& clip)
{
    auto* command = new AddClipCommand(*m_document, clip);
    m_document->undoStack().push(command);
    return command->clipId();
}

void TestTimelineNavigation::settle()
{
    QCoreApplication::processEvents();
    QTest::qWait(30);
    const quint64 frames = m_view->viewport()->framesRendered();
    m_view->viewport()->requestRedraw();
    QTRY_VERIFY(m_view->viewport()->framesRendered() > frames);
}

void TestTimelineNavigation::zoomIn(int steps)
{
    OsgViewport* viewport = m_view->viewport();
    const QPointF at(viewport->width() * 0.8, viewport->height() * 0.5);
    for (int i = 0; i < steps; ++i) {
        QWheelEvent wheel(at, viewport->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(viewport, &wheel);
    }
}

bool TestTimelineNavigation::onScreen(int keyFrame) const
{
    return m_view->viewport()->rect().contains(m_view->iconPosition(keyFrame).toPoint());
}

int TestTimelineNavigation::iconsOnScreen() const
{
    const Clip* c = m_document->clip(m_view->shownClip());
    int count = 0;
    for (int key : c->keyPoses.frames)
        count += onScreen(key) ? 1 : 0;
    return count;
}

void TestTimelineNavigation::secondClipOpensFramed()
{
    const ClipId walk = add(m_walk);
    m_document->selection().setClip(walk);
    settle();
    QCOMPARE(iconsOnScreen(), int(m_walk.keyPoses.frames.size()));
    // The user looks closely at the end of the walk.
    zoomIn(8);
    settle();
    const osg::Matrixd walkCamera = m_view->viewport()->viewer()->getCamera()->getViewMatrix();
    QVERIFY(iconsOnScreen() < int(m_walk.keyPoses.frames.size()));

    // A second clip, another rig and scale: it opens framed, every key pose
    // on screen, not seen through the walk's zoomed camera.
    const ClipId run = add(m_run);
    m_document->selection().setClip(run);
    settle();
    QCOMPARE(m_view->shownClip(), run);
    QCOMPARE(iconsOnScreen(), int(m_run.keyPoses.frames.size()));
    m_view->grab().save(test::artifactPath(QStringLiteral("timeline_second_clip_framed.png")));

    // Back on the walk: the camera the user left it with.
    m_document->selection().setClip(walk);
    settle();
    QVERIFY(m_view->viewport()->viewer()->getCamera()->getViewMatrix() == walkCamera);
}

void TestTimelineNavigation::savedCamerasBelongToTheirClip()
{
    const ClipId walk = add(m_walk);
    m_document->selection().setClip(walk);
    settle();
    zoomIn(8);
    const QCborMap state = m_view->saveViewState();
    const osg::Matrixd zoomed = m_view->viewport()->viewer()->getCamera()->getViewMatrix();

    // The next session opens another clip: the walk's camera is not for it.
    Document other;
    Workbench workbench(other, *m_registry);
    other.undoStack().push(new AddClipCommand(other, m_run));
    TimelineView view(workbench);
    view.resize(m_view->size());
    view.restoreViewState(state);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QCoreApplication::processEvents();
    int shown = 0;
    for (int key : m_run.keyPoses.frames)
        shown += view.viewport()->rect().contains(view.iconPosition(key).toPoint()) ? 1 : 0;
    QCOMPARE(shown, int(m_run.keyPoses.frames.size()));
    QVERIFY(view.saveViewState() != QCborMap());

    // A session with the walk again gets the walk's camera back.
    Document again;
    Workbench workbench2(again, *m_registry);
    again.undoStack().push(new AddClipCommand(again, m_walk));
    TimelineView walkView(workbench2);
    walkView.resize(m_view->size());
    walkView.show();
    QVERIFY(QTest::qWaitForWindowExposed(&walkView));
    walkView.restoreViewState(state);
    QCoreApplication::processEvents();
    const osg::Matrixd restored = walkView.viewport()->viewer()->getCamera()->getViewMatrix();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            QVERIFY(std::abs(restored(r, c) - zoomed(r, c)) < 1e-9);
}

void TestTimelineNavigation::longClipShowsAReadableWindow()
{
    const ClipId id = add(m_long);
    m_document->selection().setClip(id);
    m_view->resize(1280, 520);
    settle();
    const int keys = int(m_long.keyPoses.frames.size());
    // Framed whole, a figure per few pixels: what Frame All still gives.
    m_view->frameAll();
    settle();
    m_view->grab().save(test::artifactPath(QStringLiteral("timeline_long_frame_all.png")));
    QCOMPARE(iconsOnScreen(), keys);
    // The clip's default view: a readable window of key poses.
    m_view->resetView();
    settle();
    m_view->grab().save(test::artifactPath(QStringLiteral("timeline_long_window.png")));
    const int shown = iconsOnScreen();
    QVERIFY2(shown >= 6 && shown <= 24, qPrintable(QString::number(shown)));
    // Neighbouring figures on screen are far enough apart to read.
    const std::vector<int>& frames = m_long.keyPoses.frames;
    double gap = 0.0;
    int pairs = 0;
    for (size_t i = 0; i + 1 < frames.size(); ++i)
        if (onScreen(frames[i]) && onScreen(frames[i + 1])) {
            gap += m_view->iconPosition(frames[i + 1]).x() - m_view->iconPosition(frames[i]).x();
            ++pairs;
        }
    QVERIFY(pairs > 0);
    QVERIFY2(gap / pairs >= 40.0, qPrintable(QString::number(gap / pairs)));
    // The overview strip shows the whole clip and where the view is in it.
    auto* overview = m_view->findChild<TimelineOverview*>();
    QVERIFY(overview && overview->isVisible());
    const auto [first, last] = m_view->shownFrames();
    QVERIFY(first < frames[3] && last > frames[3]);
    QVERIFY(last - first < 0.3 * m_long.motion.frameCount());
}

void TestTimelineNavigation::danceOpensReadable()
{
    // The dance at 1280 px: whole (what every clip opened as before) and as
    // it opens now, a readable window with the overview strip under it.
    const ClipId id = add(m_dance);
    m_document->selection().setClip(id);
    m_view->resize(1280, 520);
    settle();
    m_view->frameAll();
    settle();
    m_view->grab().save(test::artifactPath(QStringLiteral("timeline_dance_before_frame_all.png")));
    const int whole = iconsOnScreen();
    m_view->resetView();
    settle();
    m_view->grab().save(test::artifactPath(QStringLiteral("timeline_dance_after_window.png")));
    const int window = iconsOnScreen();
    const auto [first, last] = m_view->shownFrames();
    qInfo("dance: %d key poses; whole clip %d on screen, the default window %d (frames %.0f to %.0f)",
          int(m_dance.keyPoses.frames.size()), whole, window, first, last);
    // The overview's bright window is that stretch.
    auto* overview = m_view->findChild<TimelineOverview*>();
    QVERIFY(overview);
    QCOMPARE(overview->shownRange().first, first);
    QCOMPARE(overview->shownRange().second, last);
    QVERIFY(last - first < 0.6 * m_dance.motion.frameCount());
    QCOMPARE(whole, int(m_dance.keyPoses.frames.size()));
    QVERIFY(window < whole && window >= 6);
}

void TestTimelineNavigation::nextAndPreviousKeyPose()
{
    const ClipId id = add(m_long);
    SelectionModel& selection = m_document->selection();
    selection.setClip(id);
    m_view->resize(1280, 520);
    settle();
    const std::vector<int>& frames = m_long.keyPoses.frames;
    OsgViewport* viewport = m_view->viewport();
    viewport->setFocus();
    // Page Down through the first 40 key poses: each one is current in turn
    // and on screen (the view pans along with it).
    for (int i = 0; i < 40; ++i) {
        QTest::keyClick(viewport, Qt::Key_PageDown);
        const int expected = frames[frames.front() == 0 ? i + 1 : i];
        QCOMPARE(selection.currentFrame(), expected);
        QCOMPARE(m_view->frameField()->value(), expected);
        QVERIFY2(onScreen(expected), qPrintable(QString::number(expected)));
    }
    settle();
    m_view->grab().save(test::artifactPath(QStringLiteral("timeline_long_stepped.png")));
    const int reached = selection.currentFrame();
    QTest::keyClick(viewport, Qt::Key_PageUp);
    QVERIFY(selection.currentFrame() < reached);
    QCOMPARE(selection.currentFrame(), *std::prev(std::lower_bound(frames.begin(), frames.end(), reached)));
    // From between two key poses, the buttons go to the neighbours.
    selection.setCurrentFrame(frames[10] + 1);
    auto* next = m_view->findChild<QToolButton*>(QStringLiteral("nextKeyPose"));
    auto* previous = m_view->findChild<QToolButton*>(QStringLiteral("previousKeyPose"));
    QVERIFY(next && previous);
    next->click();
    QCOMPARE(selection.currentFrame(), frames[11]);
    previous->click();
    QCOMPARE(selection.currentFrame(), frames[10]);
    // At the ends it stays.
    selection.setCurrentFrame(m_long.motion.frameCount() - 1);
    next->click();
    QCOMPARE(selection.currentFrame(),
             frames.back() < m_long.motion.frameCount() - 1 ? frames.back() : m_long.motion.frameCount() - 1);
    QVERIFY(onScreen(selection.currentFrame()) || selection.currentFrame() == m_long.motion.frameCount() - 1);
}

void TestTimelineNavigation::overviewGoesToAFrame()
{
    const ClipId id = add(m_long);
    SelectionModel& selection = m_document->selection();
    selection.setClip(id);
    m_view->resize(1280, 520);
    settle();
    auto* overview = m_view->findChild<TimelineOverview*>();
    QVERIFY(overview);
    const int frames = m_long.motion.frameCount();
    const QPoint at(int(overview->xOfFrame(0.75 * (frames - 1))), overview->height() / 2);
    QTest::mouseClick(overview, Qt::LeftButton, {}, at);
    QVERIFY(std::abs(selection.currentFrame() - 0.75 * (frames - 1)) <= frames / double(overview->width()) + 1.0);
    settle();
    // The view went there: the key poses around the frame are on screen.
    const std::vector<int>& keys = m_long.keyPoses.frames;
    const auto near = std::lower_bound(keys.begin(), keys.end(), selection.currentFrame());
    QVERIFY(near != keys.end());
    QVERIFY(onScreen(*near) || (near != keys.begin() && onScreen(*std::prev(near))));
    const auto [first, last] = m_view->shownFrames();
    QVERIFY(first <= selection.currentFrame() && selection.currentFrame() <= last);
}

void TestTimelineNavigation::chosenKeyPoseMovesTheFrameCounter()
{
    const ClipId id = add(m_walk);
    m_document->selection().setClip(id);
    settle();
    const int key = m_walk.keyPoses.frames[m_walk.keyPoses.frames.size() / 2];
    QTest::mouseClick(m_view->viewport(), Qt::LeftButton, {}, m_view->iconPosition(key).toPoint());
    QCOMPARE(m_document->selection().chosenKeyFrame(), key);
    QCOMPARE(m_document->selection().currentFrame(), key);
    QCOMPARE(m_view->frameField()->value(), key);
}

QTEST_MAIN(TestTimelineNavigation)
#include "test_timelinenavigation.moc"
