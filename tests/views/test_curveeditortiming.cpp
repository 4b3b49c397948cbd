// CurveEditorView's cursor timing channel on a pose tree embedding the CMU
// walk, whose root's cursor path is re-keyed at six frames of its own
// embedded path: the channel shows when the node is selected and goes when
// a joint is, a key's handle dragged with the mouse re-times that key only
// (one undo step, clamped between its neighbours, the path untouched),
// undo and redo are bit-exact, the recorded operation replays to the same
// timing on a fresh document, and the view reloads and repaints only for
// that node's cursor.

#include <views/curveeditorview.h>
#include <views/workbench.h>

#include <document/documentcommand.h>
#include <document/treecommands.h>
#include <editing/editscript.h>
#include <posetree/motionembedding.h>

#include "testdata.h"
#include "viewfixture.h"

#include <QApplication>
#include <QFile>
#include <QJsonArray>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace kinema;

namespace {

using kinema::test::artifactPath;

constexpr int kKeyFrames[] = {0, 30, 60, 90, 120, 150};
constexpr int kKeys = int(std::size(kKeyFrames));

// Counts the paints a widget gets.
class PaintCounter : public QObject {
public:
    int paints = 0;

protected:
    bool eventFilter(QObject*, QEvent* event) override
    {
        if (event->type() == QEvent::Paint)
            ++paints;
        return false;
    }
};

// The document every test starts from, built the same way each time so a
// recorded script can replay on a fresh one: the walk, and a tree whose 2D
// root embeds frames 0-199 and whose 3D child embeds frames 200-259.
struct TreeDocument {
    test::ViewFixture fixture;
    ClipId clip = kNoClip;
    PoseTreeId tree = kNoPoseTree;
    PoseTreeNodeId root = kNoPoseTreeNode, child = kNoPoseTreeNode;

    explicit TreeDocument(const QString& clipFile)
    {
        Document& document = fixture.document;
        const Motion walk = test::loadClip("walk_cmu_05_01.bvh");
        document.undoStack().push(new AddClipCommand(document, prepareClip(walk, QStringLiteral("walk"), clipFile)));
        clip = document.clipIds().front();
        DocumentTree entry;
        entry.name = QStringLiteral("walk");
        entry.tree = SpatialPoseTree(walk.skeleton());
        entry.tree.setFrameTime(walk.frameTime());
        if (!entry.tree.addClip(PoseTreeClip{"walk.bvh", std::make_shared<const Motion>(walk)}).empty())
            return;
        EmbeddingOptions options;
        options.layout = EmbeddingOptions::Layout::Pca2;
        options.first = 0;
        options.last = 199;
        if (!embedMotion(entry.tree, 0, options, kNoPoseTreeNode, &root).empty())
            return;
        options.layout = EmbeddingOptions::Layout::Pca3;
        options.first = 200;
        options.last = 259;
        if (!embedMotion(entry.tree, 0, options, root, &child).empty())
            return;
        auto* add = new AddTreeCommand(document, std::move(entry));
        tree = add->treeId();
        document.undoStack().push(add);
    }

    const SpatialPoseTree& poseTree() const { return fixture.document.tree(tree)->tree; }
    RunResult run(const QJsonObject& operation)
    {
        return fixture.registry.runOperation(fixture.document, kNoClip, operation);
    }
    QJsonObject operation(const char* action, PoseTreeNodeId node) const
    {
        return QJsonObject{{"technique", "posetree"}, {"action", action}, {"tree", tree}, {"node", node}};
    }
};

}  // namespace

class TestCurveEditorTiming : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();

    void channelFollowsTheSelection();
    void curveIsTheTimingBetweenKeys();
    void dragRetimesOnlyThatKey();
    void dragIsClampedBetweenNeighbours();
    void secondDragKeepsTheFirst();
    void hoverShowsTheHandle();
    void reloadsOnlyForItsNodesCursor();
    void screenshot();

private:
    const SpatialPoseTree& tree() const { return m_doc->poseTree(); }
    const CursorTrack& rootCursor() const { return tree().node(m_doc->root)->cursor; }
    double frameTime() const { return tree().frameTime(); }
    // The play time key `key` is reached at.
    double keyPlay(int key) const { return rootCursor().playTime(rootCursor().times()[size_t(key)]); }
    QPoint handle(int key) const { return m_view->timingKeyPoint(key).toPoint(); }
    // Presses key `key`'s handle, moves along play time to `toFrame` in
    // `steps` moves and (unless `release` is false) lets go.
    void dragKey(int key, double toFrame, int steps = 4, bool release = true);
    double xOfFrame(double frame) const;

    QTemporaryDir m_dir;
    QString m_clipFile;
    std::unique_ptr<TreeDocument> m_doc;
    Document* m_document = nullptr;
    std::unique_ptr<CurveEditorView> m_view;
};

void TestCurveEditorTiming::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_clipFile = m_dir.filePath(QStringLiteral("walk.bvh"));
    QVERIFY(QFile::copy(test::dataFile("mocap/walk_cmu_05_01.bvh"), m_clipFile));
}

void TestCurveEditorTiming::init()
{
    m_doc = std::make_unique<TreeDocument>(m_clipFile);
    m_document = &m_doc->fixture.document;
    QVERIFY(m_doc->tree != kNoPoseTree && m_doc->child != kNoPoseTreeNode);
    // Six keys of the root's own embedded path, as a recording would leave.
    const CursorTrack embedded = rootCursor();
    QCOMPARE(embedded.keyCount(), 200);
    QJsonArray keys;
    for (int f : kKeyFrames) {
        const double t = CursorTrack::frameTime(f, frameTime());
        const Eigen::Vector3d at = embedded.atPathTime(t);
        keys.append(QJsonArray{t, at.x(), at.y()});
    }
    QJsonObject path = m_doc->operation("cursor-path", m_doc->root);
    path[QStringLiteral("keys")] = keys;
    const RunResult result = m_doc->run(path);
    QVERIFY2(result.ok, qPrintable(result.message));
    QCOMPARE(rootCursor().keyCount(), kKeys);
    QVERIFY(rootCursor().timingPlayTimes().empty());

    m_document->selection().setClip(m_doc->clip);
    m_view = std::make_unique<CurveEditorView>(m_doc->fixture.workbench);
    m_view->resize(1100, 460);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
    QVERIFY(!m_view->showsCursorTiming());
    m_document->selection().setNode(m_doc->root);
    QVERIFY(m_view->showsCursorTiming());
}

void TestCurveEditorTiming::cleanup()
{
    m_view.reset();
    m_doc.reset();
}

double TestCurveEditorTiming::xOfFrame(double frame) const
{
    const QRectF ruler = m_view->rulerRect();
    return ruler.left() + (frame - m_view->firstVisibleFrame()) /
                              (m_view->lastVisibleFrame() - m_view->firstVisibleFrame()) * ruler.width();
}

void TestCurveEditorTiming::dragKey(int key, double toFrame, int steps, bool release)
{
    const QPoint from = handle(key);
    // Inside the widget: a frame left of the view is its left edge.
    const QPoint to(std::clamp(int(std::lround(xOfFrame(toFrame))), 2, m_view->width() - 2), from.y());
    QTest::mousePress(m_view.get(), Qt::LeftButton, {}, from);
    for (int s = 1; s <= steps; ++s)
        QTest::mouseMove(m_view.get(), from + (to - from) * s / steps);
    if (release)
        QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, to);
}

void TestCurveEditorTiming::channelFollowsTheSelection()
{
    SelectionModel& selection = m_document->selection();
    QCOMPARE(m_view->timingTree(), m_doc->tree);
    QCOMPARE(m_view->timingNode(), m_doc->root);
    QCOMPARE(m_view->timingKeyCount(), kKeys);
    QCOMPARE(m_view->shownClip(), kNoClip);
    QCOMPARE(m_view->shownJoint(), -1);
    const QString title = m_view->legendTitle(CurveEditorView::Lane::Rotation);
    QVERIFY2(title.contains(QString::fromStdString(tree().node(m_doc->root)->name)), qPrintable(title));
    QVERIFY(m_view->laneRect(CurveEditorView::Lane::Translation).isEmpty());
    // The whole timing is framed: every handle inside the lane, at its key's
    // frame (an untimed cursor plays keys at their own times).
    const QRectF lane = m_view->laneRect(CurveEditorView::Lane::Rotation);
    for (int k = 0; k < kKeys; ++k) {
        const QPointF p = m_view->timingKeyPoint(k);
        QVERIFY(lane.contains(p));
        QVERIFY(std::abs(p.x() - xOfFrame(kKeyFrames[k])) < 1e-6);
    }

    // A joint picked afterwards brings its channels back, framed on its clip.
    const int knee = m_document->clip(m_doc->clip)->motion.skeleton().roleJoint(JointRole::LeftKnee);
    selection.setJoint(knee);
    QVERIFY(!m_view->showsCursorTiming());
    QCOMPARE(m_view->shownJoint(), knee);
    QCOMPARE(m_view->shownClip(), m_doc->clip);
    QVERIFY(m_view->hasChannel(CurveEditorView::RotationX));
    QVERIFY(!m_view->legendTitle(CurveEditorView::Lane::Rotation).contains(QStringLiteral("timing")));
    QVERIFY(m_view->lastVisibleFrame() - m_view->firstVisibleFrame() >
            m_document->clip(m_doc->clip)->motion.frameCount() - 1);

    // Another node: its own cursor (the child's embedded path, a key a frame).
    selection.setNode(m_doc->child);
    QVERIFY(m_view->showsCursorTiming());
    QCOMPARE(m_view->timingNode(), m_doc->child);
    QCOMPARE(m_view->timingKeyCount(), tree().node(m_doc->child)->cursor.keyCount());

    // A node without cursor keys has no timing to show: the joint stays.
    QJsonObject add = m_doc->operation("add-node", m_doc->root);
    add.remove(QStringLiteral("node"));
    add[QStringLiteral("name")] = QStringLiteral("empty");
    add[QStringLiteral("parent")] = m_doc->root;
    add[QStringLiteral("dims")] = 2;
    QVERIFY(m_doc->run(add).ok);
    const PoseTreeNode* empty = tree().findNode("empty");
    QVERIFY(empty && empty->cursor.empty());
    selection.setNode(empty->id);
    QVERIFY(!m_view->showsCursorTiming());
    QCOMPARE(m_view->shownJoint(), knee);
}

void TestCurveEditorTiming::curveIsTheTimingBetweenKeys()
{
    // A timing that slows the middle down: drawn as the cursor plays it, a
    // monotone cubic between keys, not their joining lines.
    QJsonObject timing = m_doc->operation("cursor-timing", m_doc->root);
    const double ft = frameTime();
    timing[QStringLiteral("timing")] = QJsonArray{QJsonArray{0.0, 0.0}, QJsonArray{40 * ft, 30 * ft},
                                                  QJsonArray{120 * ft, 60 * ft}, QJsonArray{150 * ft, 150 * ft}};
    QVERIFY(m_doc->run(timing).ok);
    QCOMPARE(m_view->timingKeyCount(), kKeys);
    for (double f = 0.0; f <= 180.0; f += 7.25)
        QCOMPARE(m_view->timingPathFrame(f), rootCursor().pathTime(f * ft) / ft);
    // Key 2 (path frame 60) is reached at play frame 120, where it is drawn.
    QVERIFY(std::abs(m_view->timingKeyPoint(2).x() - xOfFrame(120.0)) < 1e-6);
    // Between knots the curve is not the chord.
    const double chordMid = 0.5 * (30.0 + 60.0);
    QVERIFY(std::abs(m_view->timingPathFrame(80.0) - chordMid) > 0.1);
}

void TestCurveEditorTiming::dragRetimesOnlyThatKey()
{
    const CursorTrack before = rootCursor();
    const int stackBefore = m_document->undoStack().count();
    const int key = 2;  // path frame 60
    std::vector<double> playBefore;
    for (int k = 0; k < kKeys; ++k)
        playBefore.push_back(keyPlay(k));

    dragKey(key, 75.0, 5);

    const CursorTrack after = rootCursor();
    // The path is untouched, bit for bit.
    QVERIFY(after.times() == before.times());
    QVERIFY(after.positions() == before.positions());
    // The timing is keyed at the cursor keys; only the dragged key's play
    // time moved, to the frame the mouse went to.
    QVERIFY(after.timingPathTimes() == before.times());
    QCOMPARE(int(after.timingPlayTimes().size()), kKeys);
    for (int k = 0; k < kKeys; ++k) {
        if (k == key)
            continue;
        QCOMPARE(after.timingPlayTimes()[size_t(k)], playBefore[size_t(k)]);
        QCOMPARE(keyPlay(k), playBefore[size_t(k)]);
    }
    const double moved = after.timingPlayTimes()[size_t(key)];
    QVERIFY2(std::abs(moved / frameTime() - 75.0) <= 1.0, qPrintable(QString::number(moved / frameTime())));
    QCOMPARE(moved, CursorTrack::frameTime(int(std::llround(moved / frameTime())), frameTime()));
    // The key keeps its path time and position: the cursor reaches the same
    // place, later.
    QCOMPARE(after.pathTime(moved), before.times()[size_t(key)]);
    QVERIFY(after.at(moved) == before.positions()[size_t(key)]);
    QVERIFY(std::abs(m_view->timingKeyPoint(key).x() - xOfFrame(moved / frameTime())) < 1e-6);

    // One undo step, one recorded plain operation.
    QCOMPARE(m_document->undoStack().count(), stackBefore + 1);
    const QJsonArray script = editScript(*m_document);
    const QJsonObject op = script.last().toObject();
    QCOMPARE(op[QStringLiteral("action")].toString(), QStringLiteral("cursor-timing"));
    QCOMPARE(op[QStringLiteral("timing")].toArray().size(), qsizetype(kKeys));

    m_document->undoStack().undo();
    QVERIFY(sameTrack(rootCursor(), before));
    QVERIFY(std::abs(m_view->timingKeyPoint(key).x() - xOfFrame(60.0)) < 1e-6);
    m_document->undoStack().redo();
    QVERIFY(sameTrack(rootCursor(), after));

    // Headless: the script, through its file form, replays on a fresh
    // document to the same track.
    const std::optional<EditScript> read = EditScript::fromJson(EditScript(script).toJson(), QStringLiteral("drag"));
    QVERIFY(read);
    TreeDocument fresh(m_clipFile);
    for (const QJsonValue& operation : read->operations()) {
        const RunResult result = fresh.run(operation.toObject());
        QVERIFY2(result.ok, qPrintable(result.message));
    }
    QVERIFY(sameTrack(fresh.poseTree().node(fresh.root)->cursor, after));
}

void TestCurveEditorTiming::dragIsClampedBetweenNeighbours()
{
    const int stackBefore = m_document->undoStack().count();
    // Key 2 past key 1 and key 0: it stops just after key 1.
    dragKey(2, -20.0, 6);
    std::vector<double> play = rootCursor().timingPlayTimes();
    QCOMPARE(int(play.size()), kKeys);
    QCOMPARE(play[1], CursorTrack::frameTime(30, frameTime()));
    QVERIFY(play[2] > play[1]);
    QVERIFY(play[2] - play[1] <= 0.011 * frameTime());
    QCOMPARE(m_document->undoStack().count(), stackBefore + 1);
    m_document->undoStack().undo();

    // Key 2 past key 3: it stops just before it.
    dragKey(2, 140.0, 6);
    play = rootCursor().timingPlayTimes();
    QVERIFY(play[2] < play[3]);
    QVERIFY(play[3] - play[2] <= 0.011 * frameTime());
    QCOMPARE(play[3], CursorTrack::frameTime(90, frameTime()));
    m_document->undoStack().undo();

    // The first key does not go before play time 0.
    dragKey(0, -30.0, 3);
    QCOMPARE(m_document->undoStack().index(), stackBefore);  // it was there already: nothing to do
    QVERIFY(rootCursor().timingPlayTimes().empty());
    for (int k = 1; k < kKeys; ++k)
        QCOMPARE(keyPlay(k), rootCursor().times()[size_t(k)]);
}

void TestCurveEditorTiming::secondDragKeepsTheFirst()
{
    dragKey(1, 45.0);
    const CursorTrack first = rootCursor();
    dragKey(4, 100.0);
    const CursorTrack second = rootCursor();
    const std::vector<double>& a = first.timingPlayTimes();
    const std::vector<double>& b = second.timingPlayTimes();
    QCOMPARE(int(b.size()), kKeys);
    for (int k = 0; k < kKeys; ++k)
        if (k != 4)
            QCOMPARE(b[size_t(k)], a[size_t(k)]);
    QVERIFY(std::abs(b[4] / frameTime() - 100.0) <= 1.0);
    QVERIFY(std::abs(a[1] / frameTime() - 45.0) <= 1.0);
    m_document->undoStack().undo();
    QVERIFY(sameTrack(rootCursor(), first));
    m_document->undoStack().redo();
    QVERIFY(sameTrack(rootCursor(), second));
}

void TestCurveEditorTiming::hoverShowsTheHandle()
{
    // Moves with no button down, sent straight to the view (the platform
    // drops a move to where the pointer already is).
    auto hover = [this](const QPoint& at) {
        QMouseEvent move(QEvent::MouseMove, QPointF(at), m_view->mapToGlobal(QPointF(at)), Qt::NoButton, Qt::NoButton,
                         Qt::NoModifier);
        QApplication::sendEvent(m_view.get(), &move);
    };
    const QPoint at = handle(3);
    hover(at + QPoint(0, 40));
    QCOMPARE(m_view->cursor().shape(), Qt::ArrowCursor);
    hover(at + QPoint(2, 1));
    QCOMPARE(m_view->cursor().shape(), Qt::SizeHorCursor);
    QVERIFY(m_view->toolTip().contains(QStringLiteral("re-time")));
    hover(at + QPoint(0, 40));
    QCOMPARE(m_view->cursor().shape(), Qt::ArrowCursor);
}

void TestCurveEditorTiming::reloadsOnlyForItsNodesCursor()
{
    PaintCounter counter;
    m_view->installEventFilter(&counter);
    QCoreApplication::processEvents();
    counter.paints = 0;
    const int loads = m_view->timingLoads();

    // A target of the same node moved, and another node's cursor keyed:
    // neither is this timing.
    QJsonObject move = m_doc->operation("move-target", m_doc->root);
    move[QStringLiteral("target")] = 7;
    const Eigen::Vector3d at = tree().node(m_doc->root)->targets[7].at;
    move[QStringLiteral("to")] = QJsonArray{at.x() + 0.1, at.y()};
    QVERIFY(m_doc->run(move).ok);
    QJsonObject key = m_doc->operation("cursor-key", m_doc->child);
    key[QStringLiteral("time")] = 0.5;
    key[QStringLiteral("at")] = QJsonArray{0.0, 0.0, 0.0};
    QVERIFY(m_doc->run(key).ok);
    QCoreApplication::processEvents();
    QCOMPARE(m_view->timingLoads(), loads);
    QCOMPARE(counter.paints, 0);

    // This node's timing changed: read once, drawn.
    QJsonObject timing = m_doc->operation("cursor-timing", m_doc->root);
    timing[QStringLiteral("timing")] = QJsonArray{QJsonArray{0.0, 0.0}, QJsonArray{2.0, 3.0}};
    QVERIFY(m_doc->run(timing).ok);
    QCOMPARE(m_view->timingLoads(), loads + 1);
    QTRY_VERIFY(counter.paints > 0);
    m_view->removeEventFilter(&counter);
}

void TestCurveEditorTiming::screenshot()
{
    m_document->selection().setCurrentFrame(70);
    dragKey(1, 50.0);
    QVERIFY(m_view->grab().save(artifactPath(QStringLiteral("curveeditor-timing.png"))));
    dragKey(3, 110.0, 4, false);
    QVERIFY(m_view->grab().save(artifactPath(QStringLiteral("curveeditor-timing-drag.png"))));
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, handle(3));
}

QTEST_MAIN(TestCurveEditorTiming)
#include "test_curveeditortiming.moc"
