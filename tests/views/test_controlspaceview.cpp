// ControlSpaceView under a real window: a document whose pose tree embeds
// the CMU walk (frames 0-199 as a 2D node of 200 targets, frames 200-259
// as a 3D child), markers matching the targets, marker drags that are one
// undo step (and undo exactly), the cursor dragged and the figure
// following, LAMP moving the other markers, a recorded cursor path, targets
// added from the current frame (by file and frame, or explicitly) and from
// a child, the orbit camera and best view of the 3D node, and the state.

#include <views/controlspaceview.h>
#include <views/workbench.h>

#include <document/documentcommand.h>
#include <document/treecommands.h>
#include <editing/editscript.h>
#include <posetree/motionembedding.h>

#include "controlspacefixture.h"
#include "controlspacetestsupport.h"
#include "gltestsupport.h"
#include "posetestsupport.h"
#include "testdata.h"
#include "viewfixture.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace kinema;

namespace {

using kinema::test::artifactPath;
using kinema::test::samePose;
using kinema::test::screenshot;
using kinema::test::settle;

std::vector<osg::Vec3> copyPoints(std::span<const osg::Vec3> points)
{
    return {points.begin(), points.end()};
}

}  // namespace

class TestControlSpaceView : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }

    void emptyStateDrawsNothing();
    void markersMatchTheTargets();
    void markerDragIsOneUndoStep();
    void cursorDragMovesTheFigure();
    void lampMovesTheOtherMarkers();
    void recordingBecomesTheCursorPath();
    void addTargetFromTheCurrentFrame();
    void addTargetFromAChild();
    void suggestedLocationIsAddedWhereShown();
    void cursorFollowsTheCurrentFrameAndPlays();
    void branchesHaveTheirOwnPaths();
    void targetPosesOnHoverOrAlways();
    void threeDimensionalNodeOrbitsAndSelectsAView();
    void viewStateRoundTrips();

private:
    const SpatialPoseTree& tree() const { return m_document->tree(m_tree)->tree; }
    const PoseTreeNode& root() const { return *tree().node(m_root); }
    void makeView();
    // A widget point at least `clearance` pixels from every marker of the
    // shown node (controlspacetestsupport.h).
    QPoint freePoint(double clearance = 30.0) const
    {
        return test::freePoint(*m_view, *tree().node(m_view->shownNode()), clearance);
    }
    // A target whose marker nothing else covers, near the middle of the view.
    int lonelyTarget() const;
    // A left drag; `moveMs` (optional) gets the mean time the view took per
    // move (the handler and the edits it runs, not the frames drawn).
    void drag(const QPoint& from, const QPoint& to, int steps, int waitMs = 0, QImage* midway = nullptr,
              double* moveMs = nullptr);
    // A move with no button down, sent straight to the view (the platform
    // drops a move to where the pointer already is).
    void hover(const QPoint& at);

    QTemporaryDir m_dir;
    QString m_clipFile;
    std::unique_ptr<test::ViewFixture> m_fixture;
    Document* m_document = nullptr;
    std::unique_ptr<ControlSpaceView> m_view;
    PoseTreeId m_tree = kNoPoseTree;
    PoseTreeNodeId m_root = kNoPoseTreeNode, m_child = kNoPoseTreeNode;
    ClipId m_clip = kNoClip;
};

void TestControlSpaceView::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_clipFile = m_dir.filePath(QStringLiteral("walk.bvh"));
    QVERIFY(QFile::copy(test::dataFile("mocap/walk_cmu_05_01.bvh"), m_clipFile));
}

void TestControlSpaceView::init()
{
    m_fixture = std::make_unique<test::ViewFixture>();
    m_document = &m_fixture->document;
    const Motion walk = test::loadClip("walk_cmu_05_01.bvh");
    QCOMPARE(walk.jointCount(), 31);
    // The clip as the application imports it: its file in the tree's folder.
    m_document->undoStack().push(
        new AddClipCommand(*m_document, prepareClip(walk, QStringLiteral("walk"), m_clipFile)));
    m_clip = m_document->clipIds().front();

    DocumentTree entry;
    entry.name = QStringLiteral("walk");
    entry.filePath = m_dir.filePath(QStringLiteral("walk.kptree.json"));
    entry.tree = SpatialPoseTree(walk.skeleton());
    entry.tree.setFrameTime(walk.frameTime());
    QVERIFY(entry.tree.addClip(PoseTreeClip{"walk.bvh", std::make_shared<const Motion>(walk)}).empty());
    EmbeddingOptions options;
    options.layout = EmbeddingOptions::Layout::Pca2;
    options.first = 0;
    options.last = 199;
    QVERIFY(embedMotion(entry.tree, 0, options, kNoPoseTreeNode, &m_root).empty());
    options.layout = EmbeddingOptions::Layout::Pca3;
    options.first = 200;
    options.last = 259;
    QVERIFY(embedMotion(entry.tree, 0, options, m_root, &m_child).empty());
    auto* add = new AddTreeCommand(*m_document, std::move(entry));
    m_tree = add->treeId();
    m_document->undoStack().push(add);
    QCOMPARE(m_document->selection().tree(), m_tree);
    QCOMPARE(int(root().targets.size()), 200);
    QCOMPARE(root().dims, 2);
    m_document->selection().setClip(m_clip);
    m_document->selection().setNode(m_root);
    makeView();
}

void TestControlSpaceView::makeView()
{
    m_view = std::make_unique<ControlSpaceView>(m_fixture->workbench);
    test::showControlSpace(*m_view);
}

void TestControlSpaceView::cleanup()
{
    m_view.reset();
    m_fixture.reset();
}

int TestControlSpaceView::lonelyTarget() const
{
    const PoseTreeNode* n = tree().node(m_view->shownNode());
    int best = -1;
    double bestGap = 0.0;
    for (int i = 0; i < int(n->targets.size()); ++i) {
        const QPointF p = m_view->projectedTarget(i);
        if (p.x() < 60 || p.y() < 80 || p.x() > m_view->width() - 360 || p.y() > m_view->height() - 60)
            continue;
        double gap = 1e9;
        for (int j = 0; j < int(n->targets.size()); ++j)
            if (j != i) {
                const QPointF q = m_view->projectedTarget(j);
                gap = std::min(gap, std::hypot(p.x() - q.x(), p.y() - q.y()));
            }
        if (gap > bestGap) {
            bestGap = gap;
            best = i;
        }
    }
    return bestGap > 5.0 ? best : -1;
}

void TestControlSpaceView::drag(const QPoint& from, const QPoint& to, int steps, int waitMs, QImage* midway,
                                double* moveMs)
{
    QTest::mousePress(m_view.get(), Qt::LeftButton, {}, from);
    double total = 0.0;
    for (int s = 1; s <= steps; ++s) {
        const QPointF p = QPointF(from) + (QPointF(to) - QPointF(from)) * (double(s) / steps);
        QElapsedTimer timer;
        timer.start();
        QTest::mouseMove(m_view.get(), p.toPoint());
        total += timer.nsecsElapsed() / 1e6;
        if (waitMs > 0)
            QTest::qWait(waitMs);
        if (midway && s == steps / 2) {
            settle(*m_view);
            *midway = screenshot(*m_view);
        }
    }
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, to);
    if (moveMs)
        *moveMs = total / steps;
}

void TestControlSpaceView::hover(const QPoint& at)
{
    QMouseEvent move(QEvent::MouseMove, QPointF(at), m_view->mapToGlobal(QPointF(at)), Qt::NoButton, Qt::NoButton,
                     Qt::NoModifier);
    QApplication::sendEvent(m_view.get(), &move);
}

// --- tests ---

void TestControlSpaceView::emptyStateDrawsNothing()
{
    m_view.reset();
    m_fixture = std::make_unique<test::ViewFixture>();
    m_document = &m_fixture->document;
    makeView();
    QCOMPARE(m_view->shownNode(), kNoPoseTreeNode);
    QCOMPARE(m_view->shownDims(), 0);
    QCOMPARE(m_view->markerCount(), 0);
    QVERIFY(m_view->findChild<QLabel*>(QStringLiteral("controlSpaceHint"))->isVisible());
    QVERIFY(!m_view->action(ControlSpaceView::Action::AddTarget)->isEnabled());
    // A press and drag on nothing does nothing.
    drag(QPoint(300, 300), QPoint(350, 320), 3);
    QCOMPARE(m_document->undoStack().count(), 0);
    settle(*m_view);
    QVERIFY(screenshot(*m_view).save(artifactPath(QStringLiteral("control-space-empty.png"))));
}

void TestControlSpaceView::markersMatchTheTargets()
{
    QCOMPARE(m_view->objectName(), QStringLiteral("controlSpaceView"));
    QCOMPARE(m_view->shownTree(), m_tree);
    QCOMPARE(m_view->shownNode(), m_root);
    QCOMPARE(m_view->shownDims(), 2);
    QCOMPARE(m_view->markerCount(), int(root().targets.size()));
    // Frame all put every marker inside the view.
    for (int i = 0; i < m_view->markerCount(); ++i) {
        const QPointF p = m_view->projectedTarget(i);
        QVERIFY2(p.x() >= 0 && p.y() >= 0 && p.x() <= m_view->width() && p.y() <= m_view->height(),
                 qPrintable(QStringLiteral("target %1 at %2, %3").arg(i).arg(p.x()).arg(p.y())));
    }
    // A marker is picked where it is drawn.
    const int lonely = lonelyTarget();
    QVERIFY(lonely >= 0);
    QCOMPARE(m_view->targetAt(m_view->projectedTarget(lonely)), lonely);
    QCOMPARE(m_view->targetAt(freePoint()), -1);
    // The character at the cursor: on its track at frame 0, the node plays
    // the clip's first frame.
    QVERIFY(!m_view->cursorIsFree());
    QVERIFY(samePose(m_view->shownPose(), tree().evaluate(m_root, 0.0)));
    QCOMPARE(int(m_view->figurePoints().size()), tree().skeleton().pointCount());
    float top = -1e9f, bottom = 1e9f;
    for (const osg::Vec3& p : m_view->figurePoints()) {
        QVERIFY(p.valid());
        top = std::max(top, p.z());
        bottom = std::min(bottom, p.z());
    }
    QVERIFY2(top - bottom > 1.2f && top - bottom < 2.2f, "the figure stands about 1.7 tall");
    m_document->selection().setTarget(lonely);
    settle(*m_view);
    QVERIFY(screenshot(*m_view).save(artifactPath(QStringLiteral("control-space-tree.png"))));
}

void TestControlSpaceView::markerDragIsOneUndoStep()
{
    const int target = lonelyTarget();
    QVERIFY(target >= 0);
    const Eigen::Vector3d before = root().targets[size_t(target)].at;
    const std::vector<Eigen::Vector3d> all = [&] {
        std::vector<Eigen::Vector3d> a;
        for (const PoseTarget& t : root().targets)
            a.push_back(t.at);
        return a;
    }();
    const int commands = m_document->undoStack().count();
    const int rebuilds = m_view->markerRebuilds();
    const QPoint from = m_view->projectedTarget(target).toPoint();
    const QPoint to = from + QPoint(45, -30);
    QImage midway;
    double moveMs = 0.0;
    drag(from, to, 6, 0, &midway, &moveMs);
    qInfo("marker drag, 200 targets: %.3f ms per move (move-target, markers and figure updated)", moveMs);
    QVERIFY(midway.save(artifactPath(QStringLiteral("control-space-drag.png"))));
    QCOMPARE(m_document->selection().target(), target);
    QCOMPARE(m_document->undoStack().count(), commands + 1);
    const Eigen::Vector3d after = root().targets[size_t(target)].at;
    QVERIFY(after != before);
    // The marker is under the mouse where the drag ended.
    const QPointF shown = m_view->projectedMarker(target);
    QVERIFY2(std::hypot(shown.x() - to.x(), shown.y() - to.y()) < 2.0,
             qPrintable(QStringLiteral("%1, %2").arg(shown.x()).arg(shown.y())));
    for (size_t i = 0; i < all.size(); ++i)
        if (int(i) != target)
            QVERIFY(root().targets[i].at == all[i]);
    // Same count: the marker arrays were rewritten, not rebuilt.
    QCOMPARE(m_view->markerRebuilds(), rebuilds);
    const QJsonObject op = editScript(*m_document).last().toObject();
    QCOMPARE(op[QStringLiteral("action")].toString(), QStringLiteral("move-target"));
    QCOMPARE(op[QStringLiteral("target")].toInt(), target);

    m_document->undoStack().undo();
    QVERIFY(root().targets[size_t(target)].at == before);
    QCOMPARE(m_view->markerCount(), int(all.size()));
    const QPointF back = m_view->projectedMarker(target);
    QVERIFY(std::hypot(back.x() - from.x(), back.y() - from.y()) < 1.5);
}

void TestControlSpaceView::cursorDragMovesTheFigure()
{
    const QPoint from = freePoint();
    const std::vector<osg::Vec3> start = copyPoints(m_view->figurePoints());
    const Pose startPose = m_view->shownPose();
    const int updates = m_view->markerUpdates(), rebuilds = m_view->markerRebuilds();
    const int commands = m_document->undoStack().count();

    QTest::mousePress(m_view.get(), Qt::LeftButton, {}, from);
    QVERIFY(m_view->cursorIsFree());
    const QPointF cursor = m_view->projectedCursor();
    QVERIFY(std::hypot(cursor.x() - from.x(), cursor.y() - from.y()) < 1.5);
    QVERIFY(!samePose(m_view->shownPose(), startPose));
    QVERIFY(samePose(m_view->shownPose(), tree().poseAt(m_root, m_view->cursor(), m_view->time())));

    // Per move: the view's own work (evaluation and scene update), the
    // frame (glFinish'd), and from the move until its frame is drawn (the
    // event loop spun without waits).
    m_view->setMeasurePaint(true);
    constexpr int kMoves = 60;
    double cpu = 0.0, paint = 0.0, worstCpu = 0.0, whole = 0.0;
    for (int k = 1; k <= kMoves; ++k) {
        const double a = 2.0 * M_PI * k / kMoves;
        const QPoint p = from + QPoint(int(60 * std::sin(a)), int(40 * (1 - std::cos(a))));
        const std::vector<osg::Vec3> was = copyPoints(m_view->figurePoints());
        const quint64 frames = m_view->framesRendered();
        QElapsedTimer wall;
        wall.start();
        QTest::mouseMove(m_view.get(), p);
        while (m_view->framesRendered() == frames && wall.elapsed() < 5000)
            QCoreApplication::processEvents();
        whole += wall.nsecsElapsed() / 1e6;
        QVERIFY(m_view->framesRendered() > frames);
        cpu += m_view->lastCursorMoveMilliseconds();
        worstCpu = std::max(worstCpu, m_view->lastCursorMoveMilliseconds());
        paint += m_view->lastPaintMilliseconds();
        if (k == 5) {
            // The figure follows: a new pose, a new figure.
            QVERIFY(copyPoints(m_view->figurePoints()) != was);
            QVERIFY(samePose(m_view->shownPose(), tree().poseAt(m_root, m_view->cursor(), m_view->time())));
        }
    }
    const double total = whole / kMoves;
    m_view->setMeasurePaint(false);
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, from);
    qInfo("cursor drag, 200 targets, 31 joints: evaluation + scene update %.3f ms per move (worst %.3f), "
          "frame %.3f ms, move and frame %.2f ms",
          cpu / kMoves, worstCpu, paint / kMoves, total);
    QVERIFY(copyPoints(m_view->figurePoints()) != start);
    // Not an edit, and nothing of the markers was touched.
    QCOMPARE(m_document->undoStack().count(), commands);
    QCOMPARE(m_view->markerUpdates(), updates);
    QCOMPARE(m_view->markerRebuilds(), rebuilds);
}

void TestControlSpaceView::lampMovesTheOtherMarkers()
{
    m_view->setLampOn(true);
    const int target = lonelyTarget();
    QVERIFY(target >= 0);
    std::vector<Eigen::Vector3d> before;
    for (const PoseTarget& t : root().targets)
        before.push_back(t.at);
    const int commands = m_document->undoStack().count();
    const QPoint from = m_view->projectedTarget(target).toPoint();
    drag(from, from + QPoint(-50, 35), 5);
    QCOMPARE(m_document->undoStack().count(), commands + 1);
    QCOMPARE(editScript(*m_document).last().toObject()[QStringLiteral("others")].toString(), QStringLiteral("lamp"));
    int moved = 0;
    for (size_t i = 0; i < before.size(); ++i)
        if (int(i) != target && root().targets[i].at != before[i])
            ++moved;
    QVERIFY2(moved > 10, qPrintable(QStringLiteral("%1 others moved").arg(moved)));
    // The markers are drawn where the targets went.
    for (int i = 0; i < m_view->markerCount(); ++i) {
        const QPointF p = m_view->projectedMarker(i), q = m_view->projectedTarget(i);
        QVERIFY(std::hypot(p.x() - q.x(), p.y() - q.y()) < 0.01);
    }
    m_document->undoStack().undo();
    for (size_t i = 0; i < before.size(); ++i)
        QVERIFY(root().targets[i].at == before[i]);
}

void TestControlSpaceView::recordingBecomesTheCursorPath()
{
    const CursorTrack old = root().cursor;
    m_view->setRecording(true);
    QVERIFY(m_view->isRecording());
    const int updates = m_view->markerUpdates();
    const QPoint from = freePoint();
    // A zig-zag: five corners' worth of movement over ~0.6 s, and a still
    // mouse for 0.25 s at the third corner.
    const QPoint corners[] = {from,
                              from + QPoint(60, 0),
                              from + QPoint(60, 50),
                              from + QPoint(0, 50),
                              from + QPoint(30, 90),
                              from + QPoint(-30, 40)};
    QTest::mousePress(m_view.get(), Qt::LeftButton, {}, corners[0]);
    int moves = 0;
    for (size_t c = 1; c < std::size(corners); ++c) {
        for (int s = 1; s <= 4; ++s) {
            const QPointF p = QPointF(corners[c - 1]) + (QPointF(corners[c]) - QPointF(corners[c - 1])) * (s / 4.0);
            QTest::mouseMove(m_view.get(), p.toPoint());
            QTest::qWait(25);
            ++moves;
        }
        if (c == 3)
            QTest::qWait(250);
    }
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, corners[std::size(corners) - 1]);
    const QJsonObject op = editScript(*m_document).last().toObject();
    QCOMPARE(op[QStringLiteral("action")].toString(), QStringLiteral("cursor-path"));
    const CursorTrack& track = root().cursor;
    QVERIFY(!sameTrack(track, old));
    // Thinned (a key for every few frames at most), but the corners
    // survive; times on the frame grid from 0.
    const int keys = track.keyCount();
    const int frames = int(std::llround(track.times().back() / tree().frameTime())) + 1;
    qInfo("recorded %d moves over %d frames into %d keys", moves, frames, keys);
    QVERIFY2(keys >= 5 && keys < frames / 4, qPrintable(QString::number(keys)));
    // The still mouse held the cursor: two keys at one place, apart in time.
    bool held = false;
    for (int k = 1; k < keys; ++k)
        held = held || (track.positions()[size_t(k)] == track.positions()[size_t(k - 1)] &&
                        track.times()[size_t(k)] - track.times()[size_t(k - 1)] > 0.15);
    QVERIFY(held);
    QCOMPARE(track.times().front(), 0.0);
    const double ft = tree().frameTime();
    for (double t : track.times())
        QCOMPARE(t, CursorTrack::frameTime(int(std::llround(t / ft)), ft));
    QVERIFY(track.times().back() > 0.6);
    const Eigen::Vector3d end = track.positions().back();
    const QPointF shownEnd = m_view->projectedPoint(end);
    QVERIFY(std::hypot(shownEnd.x() - corners[5].x(), shownEnd.y() - corners[5].y()) < 1.5);
    QCOMPARE(m_view->markerUpdates(), updates);
    m_document->undoStack().undo();
    QVERIFY(sameTrack(root().cursor, old));
}

void TestControlSpaceView::addTargetFromTheCurrentFrame()
{
    m_document->selection().setCurrentFrame(250);
    const QPoint where = freePoint(40.0);
    m_view->setCursorPosition(*m_view->pointAt(where, Eigen::Vector3d::Zero()));
    const int count = int(root().targets.size());
    m_view->addTargetFromCurrentFrame();
    QCOMPARE(int(root().targets.size()), count + 1);
    QCOMPARE(m_view->markerCount(), count + 1);
    QCOMPARE(m_document->selection().target(), count);
    const PoseTarget& added = root().targets.back();
    QVERIFY(added.at == m_view->cursor());
    QVERIFY(added.pose && samePose(*added.pose, m_document->clip(m_clip)->motion.pose(250)));
    // The clip's file holds the frame as the document has it: named by
    // file (relative to the tree's folder) and frame.
    const QJsonObject pose = editScript(*m_document).last().toObject()[QStringLiteral("pose")].toObject();
    QCOMPARE(pose[QStringLiteral("clip")].toString(), QStringLiteral("walk.bvh"));
    QCOMPARE(pose[QStringLiteral("frame")].toInt(), 250);
    QCOMPARE(added.sourceFrame, 250);

    // The key pose the pose editor shows (chosen on the timeline), which
    // stays chosen while the current frame moves on.
    const std::vector<int>& keys = m_document->clip(m_clip)->keyPoses.frames;
    QVERIFY(keys.size() >= 3);
    QAction* keyPose = m_view->action(ControlSpaceView::Action::AddKeyPoseTarget);
    m_document->selection().chooseKeyPose(-1);
    QVERIFY(!keyPose->isEnabled());
    const int chosen = keys[keys.size() / 2];
    m_document->selection().chooseKeyPose(chosen);
    QVERIFY(keyPose->isEnabled());
    m_document->selection().setCurrentFrame(chosen + 7);
    QCOMPARE(m_document->selection().chosenKeyFrame(), chosen);
    m_view->setCursorPosition(*m_view->pointAt(freePoint(40.0), Eigen::Vector3d::Zero()));
    keyPose->trigger();
    QCOMPARE(int(root().targets.size()), count + 2);
    QCOMPARE(root().targets.back().sourceFrame, chosen);
    QVERIFY(samePose(*root().targets.back().pose, m_document->clip(m_clip)->motion.pose(chosen)));
    QCOMPARE(
        editScript(*m_document).last().toObject()[QStringLiteral("pose")].toObject()[QStringLiteral("frame")].toInt(),
        chosen);
    m_document->undoStack().undo();
    m_document->selection().chooseKeyPose(-1);

    // A clip made in Kinema (no file): the explicit pose.
    Motion copy = m_document->clip(m_clip)->motion;
    m_document->undoStack().push(new AddClipCommand(*m_document, prepareClip(copy, QStringLiteral("made"), {})));
    const ClipId made = m_document->clipIds().back();
    m_document->selection().setClip(made);
    m_document->selection().setCurrentFrame(120);
    m_view->setCursorPosition(*m_view->pointAt(freePoint(40.0), Eigen::Vector3d::Zero()));
    m_view->addTargetFromCurrentFrame();
    QCOMPARE(int(root().targets.size()), count + 2);
    const QJsonObject explicitPose = editScript(*m_document).last().toObject()[QStringLiteral("pose")].toObject();
    QVERIFY(explicitPose.contains(QStringLiteral("rotations")));
    QCOMPARE(explicitPose[QStringLiteral("rotations")].toArray().size(), 31);
    QCOMPARE(root().targets.back().sourceClip, -1);
    const Pose expected = copy.pose(120);
    const Pose& got = *root().targets.back().pose;
    for (size_t j = 0; j < expected.rotations.size(); ++j)
        QVERIFY(got.rotations[j].isApprox(expected.rotations[j], 1e-12));

    // On a target the engine refuses: the view says why and adds nothing.
    QSignalSpy failed(&m_fixture->workbench, &Workbench::operationFailed);
    m_view->setCursorPosition(root().targets.front().at);
    m_view->addTargetFromCurrentFrame();
    QCOMPARE(failed.count(), 1);
    QCOMPARE(int(root().targets.size()), count + 2);
}

void TestControlSpaceView::addTargetFromAChild()
{
    QCOMPARE(m_view->freeChildren(), std::vector<PoseTreeNodeId>{m_child});
    QVERIFY(m_view->action(ControlSpaceView::Action::AddChildTarget)->isEnabled());
    m_view->setCursorPosition(*m_view->pointAt(freePoint(40.0), Eigen::Vector3d::Zero()));
    const int count = int(root().targets.size());
    const int rebuilds = m_view->markerRebuilds();
    m_view->addTargetFromChild(m_child);
    QCOMPARE(int(root().targets.size()), count + 1);
    QCOMPARE(root().targets.back().child, m_child);
    QCOMPARE(m_view->markerCount(), count + 1);
    QCOMPARE(m_view->markerRebuilds(), rebuilds + 1);
    QVERIFY(m_view->freeChildren().empty());
    QVERIFY(!m_view->action(ControlSpaceView::Action::AddChildTarget)->isEnabled());
    // On that marker the cursor gives the child's output (its rotations: the
    // embedded root's horizontal place is its clip's, rootPathFromClip).
    m_view->setCursorPosition(root().targets.back().at);
    const Pose fed = tree().evaluate(m_child, m_view->time());
    for (size_t j = 0; j < fed.rotations.size(); ++j)
        QVERIFY(m_view->shownPose().rotations[j].coeffs() == fed.rotations[j].coeffs());
    QVERIFY(samePose(m_view->shownPose(), tree().poseAt(m_root, root().targets.back().at, m_view->time())));
}

void TestControlSpaceView::suggestedLocationIsAddedWhereShown()
{
    m_document->selection().setCurrentFrame(100);
    m_view->suggestLocation();
    QVERIFY(m_view->suggestion().has_value());
    QVERIFY(m_view->action(ControlSpaceView::Action::AcceptSuggestion)->isEnabled());
    const Eigen::Vector3d at = *m_view->suggestion();
    QCOMPARE(at.z(), 0.0);
    // Frame 100 is one of the node's targets: the best place is near it.
    const Eigen::Vector3d own = root().targets[100].at;
    const double spread = (root().targets.front().at - root().targets[50].at).norm();
    QVERIFY2((at - own).norm() < spread, qPrintable(QStringLiteral("%1 from its twin").arg((at - own).norm())));
    m_document->selection().setCurrentFrame(330);  // a pose the node lacks
    m_view->suggestLocation();
    const Eigen::Vector3d other = *m_view->suggestion();
    const int count = int(root().targets.size());
    m_view->acceptSuggestion();
    QCOMPARE(int(root().targets.size()), count + 1);
    QVERIFY(root().targets.back().at == other);
    QVERIFY(!m_view->suggestion());
    QCOMPARE(
        editScript(*m_document).last().toObject()[QStringLiteral("pose")].toObject()[QStringLiteral("frame")].toInt(),
        330);
}

void TestControlSpaceView::cursorFollowsTheCurrentFrameAndPlays()
{
    const double ft = tree().frameTime();
    m_document->selection().setCurrentFrame(90);
    QCOMPARE(m_view->time(), 90 * ft);
    QVERIFY(!m_view->cursorIsFree());
    QVERIFY(m_view->cursor() == root().cursor.at(90 * ft));
    // On its track the character is what the node plays there.
    QVERIFY(samePose(m_view->shownPose(), tree().evaluate(m_root, 90 * ft)));
    // A free cursor goes back on the track with the next frame.
    m_view->setCursorPosition(Eigen::Vector3d(0.1, 0.2, 0.0));
    QVERIFY(m_view->cursorIsFree());
    m_document->selection().setCurrentFrame(91);
    QVERIFY(!m_view->cursorIsFree());
    QVERIFY(m_view->cursor() == root().cursor.at(91 * ft));

    m_view->setPlaying(true);
    QVERIFY(m_view->isPlaying());
    QVERIFY(m_view->action(ControlSpaceView::Action::Play)->isChecked());
    const double started = m_view->time();
    QTRY_VERIFY(m_view->time() > started + 0.15);
    m_view->setPlaying(false);
    QVERIFY(!m_view->action(ControlSpaceView::Action::Play)->isChecked());
    QVERIFY(m_view->cursor() == root().cursor.at(m_view->time()));
}

void TestControlSpaceView::branchesHaveTheirOwnPaths()
{
    QCOMPARE(m_view->branchPathCount(), 0);
    const int count = m_view->markerCount();
    const QJsonObject edit{{"technique", "posetree"},
                           {"action", "edit-branch"},
                           {"node", m_root},
                           {"branch", "reach"},
                           {"mode", "interpolate"},
                           {"from", 60},
                           {"to", 110},
                           {"frame", 85},
                           {"pose", QJsonObject{{"clip", "walk.bvh"}, {"frame", 400}}}};
    const RunResult result = m_fixture->registry.runOperation(*m_document, kNoClip, edit);
    QVERIFY2(result.ok, qPrintable(result.message));
    QCOMPARE(m_view->branchPathCount(), 1);
    QVERIFY(int(root().targets.size()) > count);
    QCOMPARE(m_view->markerCount(), int(root().targets.size()));
    QVERIFY(std::any_of(root().targets.begin(), root().targets.end(),
                        [](const PoseTarget& t) { return t.branch == "reach"; }));
    settle(*m_view);
    QVERIFY(screenshot(*m_view).save(artifactPath(QStringLiteral("control-space-branch.png"))));
    m_document->undoStack().undo();
    QCOMPARE(m_view->branchPathCount(), 0);
    QCOMPARE(m_view->markerCount(), count);
}

void TestControlSpaceView::targetPosesOnHoverOrAlways()
{
    QCOMPARE(m_view->targetFigureCount(), 0);
    const int target = lonelyTarget();
    QVERIFY(target >= 0);
    hover(m_view->projectedTarget(target).toPoint());
    QCOMPARE(m_view->targetFigureCount(), 1);
    settle(*m_view);
    QVERIFY(screenshot(*m_view).save(artifactPath(QStringLiteral("control-space-hover.png"))));
    hover(freePoint());
    QCOMPARE(m_view->targetFigureCount(), 0);
    m_view->setAlwaysShowTargetPoses(true);
    QCOMPARE(m_view->targetFigureCount(), int(root().targets.size()));
    settle(*m_view);
    QVERIFY(screenshot(*m_view).save(artifactPath(QStringLiteral("control-space-poses.png"))));
}

void TestControlSpaceView::threeDimensionalNodeOrbitsAndSelectsAView()
{
    m_document->selection().setNode(m_child);
    QCOMPARE(m_view->shownNode(), m_child);
    QCOMPARE(m_view->shownDims(), 3);
    const PoseTreeNode& child = *tree().node(m_child);
    QCOMPARE(m_view->markerCount(), int(child.targets.size()));
    const QCborMap before = m_view->saveViewState();
    // Right drag orbits; a left press elsewhere still moves the cursor.
    const QPoint from = freePoint();
    QTest::mousePress(m_view.get(), Qt::RightButton, {}, from);
    for (int s = 1; s <= 5; ++s)
        QTest::mouseMove(m_view.get(), from + QPoint(12 * s, 4 * s));
    QTest::mouseRelease(m_view.get(), Qt::RightButton, {}, from + QPoint(60, 20));
    const QCborMap orbit = m_view->saveViewState()[QStringLiteral("orbit")].toMap();
    QVERIFY(orbit[QStringLiteral("azimuth")].toDouble() !=
            before[QStringLiteral("orbit")].toMap()[QStringLiteral("azimuth")].toDouble());
    QCOMPARE(m_document->undoStack().count(), 2);
    const int target = lonelyTarget();
    QVERIFY(target >= 0);
    const QPoint at = m_view->projectedTarget(target).toPoint();
    drag(at, at + QPoint(30, 20), 4);
    QCOMPARE(m_document->undoStack().count(), 3);
    const QPointF moved = m_view->projectedTarget(target);
    QVERIFY(std::hypot(moved.x() - at.x() - 30, moved.y() - at.y() - 20) < 2.0);
    settle(*m_view);
    QVERIFY(screenshot(*m_view).save(artifactPath(QStringLiteral("control-space-3d.png"))));

    // Best view: every target moved in one undo step, spread over the view.
    std::vector<Eigen::Vector3d> positions;
    for (const PoseTarget& t : tree().node(m_child)->targets)
        positions.push_back(t.at);
    m_view->bestView(2);
    QCOMPARE(m_document->undoStack().count(), 4);
    int changed = 0;
    for (size_t i = 0; i < positions.size(); ++i)
        changed += tree().node(m_child)->targets[i].at != positions[i] ? 1 : 0;
    QVERIFY(changed > int(positions.size()) / 2);
    double left = 1e9, right = -1e9;
    for (int i = 0; i < m_view->markerCount(); ++i) {
        left = std::min(left, m_view->projectedTarget(i).x());
        right = std::max(right, m_view->projectedTarget(i).x());
    }
    QVERIFY2(right - left > 0.5 * m_view->width(), qPrintable(QStringLiteral("%1 px wide").arg(right - left)));
    settle(*m_view);
    QVERIFY(screenshot(*m_view).save(artifactPath(QStringLiteral("control-space-bestview.png"))));
    m_document->undoStack().undo();
    for (size_t i = 0; i < positions.size(); ++i)
        QVERIFY(tree().node(m_child)->targets[i].at == positions[i]);
}

void TestControlSpaceView::viewStateRoundTrips()
{
    m_view->setLampOn(true);
    m_view->setAlwaysShowTargetPoses(true);
    QWheelEvent wheel(QPointF(400, 300), m_view->mapToGlobal(QPointF(400, 300)), {}, QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(m_view.get(), &wheel);
    const QCborMap state = m_view->saveViewState();
    const QPointF shown = m_view->projectedTarget(7);
    m_view.reset();
    makeView();
    QVERIFY(!m_view->isLampOn());
    m_view->restoreViewState(state);
    QVERIFY(m_view->isLampOn());
    QVERIFY(m_view->alwaysShowsTargetPoses());
    QVERIFY(!m_view->isRecording());
    QCOMPARE(m_view->projectedTarget(7), shown);
    QCOMPARE(m_view->saveViewState(), state);
    // Garbage is ignored.
    m_view->restoreViewState(QCborMap{{QStringLiteral("version"), 1},
                                      {QStringLiteral("topDown"), QCborMap{{QStringLiteral("halfHeight"), qQNaN()}}}});
    QCOMPARE(m_view->projectedTarget(7), shown);
}

QTEST_MAIN(TestControlSpaceView)
#include "test_controlspaceview.moc"
