// The pose editor showing a pose tree node's output (issue 12, "Selecting a
// node shows it in every control-space viewport and its pose in the pose
// editor"): a hand-made tree of the CMU walk (a 2D "body" blending three of
// its frames and the output of a child "arms", and a child "legs" that feeds
// none of its targets). A selected node's pose is the Control Space's at its
// cursor; a cursor drag there moves it live (and a second Control Space
// follows); an edit of the child that feeds it moves it, one of the other
// child does not; it is read-only; a clip, key
// pose or joint selected again shows the clip; removing the node or its
// tree goes back to the clip.

#include <views/controlspaceview.h>
#include <views/jointlimitseditor.h>
#include <views/jointtree.h>
#include <views/osgviewport.h>
#include <views/poseeditorview.h>
#include <views/workbench.h>

#include <document/documentcommand.h>
#include <document/treecommands.h>
#include <motion/rotation.h>

#include "controlspacefixture.h"
#include "gltestsupport.h"
#include "testdata.h"
#include "viewfixture.h"

#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonObject>
#include <QLabel>
#include <QPainter>
#include <QTest>

#include <cmath>
#include <memory>

using namespace kinema;

namespace {

// Largest difference of two poses' values (rotations as quaternion
// coefficients), or infinity when their layouts differ.
double poseDistance(const Pose& a, const Pose& b)
{
    if (a.rotations.size() != b.rotations.size() || a.translations.size() != b.translations.size())
        return INFINITY;
    double worst = 0.0;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        worst = std::max(worst, (a.rotations[j].coeffs() - b.rotations[j].coeffs()).cwiseAbs().maxCoeff());
    for (size_t j = 0; j < a.translations.size(); ++j)
        worst = std::max(worst, (a.translations[j] - b.translations[j]).cwiseAbs().maxCoeff());
    return worst;
}

QJsonArray point(double x, double y)
{
    return QJsonArray{x, y};
}

}  // namespace

class TestPoseEditorNode : public QObject {
    Q_OBJECT

private slots:
    void init();
    void cleanup();
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }

    void selectingANodeShowsItsPose();
    void cursorDragMovesThePose();
    void feedingChildEditMovesItOthersDoNot();
    void isReadOnly();
    void clipKeyPoseOrJointShowsTheClipAgain();
    void removedNodeOrTreeShowsTheClip();
    void screenshot();

private:
    const SpatialPoseTree& tree() const { return m_document->tree(m_tree)->tree; }
    // What the Control Space draws at its cursor, evaluated as it does.
    Pose controlSpacePose(PoseTreeNodeId node) const
    {
        return m_space->cursorIsFree() || tree().node(node)->cursor.empty()
                   ? tree().poseAt(node, m_space->cursor(), m_space->time())
                   : tree().evaluate(node, m_space->time());
    }
    void settle();
    bool run(const QJsonObject& operation);
    // A joint a click on the pose editor's figure picks.
    int clickableJoint() const;

    std::unique_ptr<test::ViewFixture> m_fixture;
    Document* m_document = nullptr;
    std::unique_ptr<QWidget> m_window;
    ControlSpaceView* m_space = nullptr;
    PoseEditorView* m_editor = nullptr;
    PoseTreeId m_tree = kNoPoseTree;
    PoseTreeNodeId m_body = kNoPoseTreeNode, m_arms = kNoPoseTreeNode, m_legs = kNoPoseTreeNode;
    ClipId m_clip = kNoClip;
    Motion m_walk;
};

void TestPoseEditorNode::init()
{
    m_fixture = std::make_unique<test::ViewFixture>();
    m_document = &m_fixture->document;
    m_clip = m_fixture->addClip("walk_cmu_05_01.bvh", QStringLiteral("walk"));
    QVERIFY(m_clip != kNoClip);
    m_walk = m_document->clip(m_clip)->motion;

    DocumentTree entry;
    entry.name = QStringLiteral("walk");
    entry.tree = SpatialPoseTree(m_walk.skeleton());
    entry.tree.setFrameTime(m_walk.frameTime());
    SpatialPoseTree& t = entry.tree;
    QVERIFY(t.addClip(PoseTreeClip{"walk.bvh", std::make_shared<const Motion>(m_walk)}).empty());
    QVERIFY(t.addNode("body", 2, kNoPoseTreeNode, &m_body).empty());
    QVERIFY(t.addNode("arms", 2, m_body, &m_arms).empty());
    QVERIFY(t.addNode("legs", 2, m_body, &m_legs).empty());
    auto pose = [&](double x, double y, int frame) {
        PoseTarget target;
        target.at = Eigen::Vector3d(x, y, 0.0);
        target.pose = m_walk.pose(frame);
        target.sourceClip = 0;
        target.sourceFrame = frame;
        return target;
    };
    QVERIFY(t.addTargets(m_arms, {pose(0, 0, 120), pose(1, 0, 150), pose(0, 1, 180)}).empty());
    const Eigen::Vector3d armsCursor(0.4, 0.3, 0.0);
    QVERIFY(t.setCursor(m_arms, CursorTrack({0.0, 5.0}, {armsCursor, armsCursor})).empty());
    QVERIFY(t.addTargets(m_legs, {pose(0, 0, 30), pose(1, 0, 45)}).empty());
    PoseTarget fromArms;
    fromArms.at = Eigen::Vector3d(0.0, 1.0, 0.0);
    fromArms.child = m_arms;
    QVERIFY(t.addTargets(m_body, {pose(0, 0, 0), pose(1, 0, 60), fromArms, pose(1, 1, 90)}).empty());
    auto* add = new AddTreeCommand(*m_document, std::move(entry));
    m_tree = add->treeId();
    m_document->undoStack().push(add);
    QCOMPARE(m_document->selection().tree(), m_tree);

    m_window = std::make_unique<QWidget>();
    auto* layout = new QHBoxLayout(m_window.get());
    layout->setContentsMargins(0, 0, 0, 0);
    m_space = new ControlSpaceView(m_fixture->workbench, m_window.get());
    m_editor = new PoseEditorView(m_fixture->workbench, m_window.get());
    layout->addWidget(m_space, 3);
    layout->addWidget(m_editor, 2);
    m_window->resize(1500, 640);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    m_document->selection().setClip(m_clip);
    settle();
}

void TestPoseEditorNode::cleanup()
{
    m_window.reset();
    m_fixture.reset();
}

void TestPoseEditorNode::settle()
{
    test::settle(*m_space);
    const quint64 frames = m_editor->viewport()->framesRendered();
    m_editor->viewport()->requestRedraw();
    QTRY_VERIFY(m_editor->viewport()->framesRendered() > frames);
}

bool TestPoseEditorNode::run(const QJsonObject& operation)
{
    QJsonObject op = operation;
    op.insert(QStringLiteral("technique"), QStringLiteral("posetree"));
    const RunResult result = m_fixture->registry.runOperation(*m_document, kNoClip, op);
    if (!result.ok)
        qWarning("%s", qPrintable(result.message));
    return result.ok;
}

int TestPoseEditorNode::clickableJoint() const
{
    // An arm or the head, or any joint a click on its centre picks.
    const Skeleton& skeleton = tree().skeleton();
    for (const char* name : {"LeftArm", "RightArm", "Head"}) {
        const int j = skeleton.findJoint(name);
        if (j >= 0 && m_editor->jointAt(m_editor->projectedJoint(j)) == j)
            return j;
    }
    for (int j = 0; j < skeleton.jointCount(); ++j)
        if (m_editor->jointAt(m_editor->projectedJoint(j)) == j)
            return j;
    return -1;
}

// --- tests ---

void TestPoseEditorNode::selectingANodeShowsItsPose()
{
    QVERIFY(!m_editor->showsNode());
    QCOMPARE(m_editor->shownClip(), m_clip);
    QCOMPARE(m_editor->shownNodePose(), nullptr);

    m_document->selection().setNode(m_body);
    QVERIFY(m_editor->showsNode());
    QCOMPARE(m_editor->shownTree(), m_tree);
    QCOMPARE(m_editor->shownNode(), m_body);
    QCOMPARE(m_editor->shownClip(), kNoClip);
    QVERIFY(!m_editor->isEditable());
    bool titled = false;
    for (QLabel* label : m_editor->findChildren<QLabel*>())
        titled = titled || (label->text().contains(QStringLiteral("\u201cbody\u201d")) &&
                            label->text().contains(QStringLiteral("read-only")));
    QVERIFY(titled);
    // The Control Space published the cursor it draws at; the pose editor
    // shows the same pose, the node's output there.
    const std::optional<NodeCursor>& cursor = m_document->selection().nodeCursor();
    QVERIFY(cursor.has_value());
    QCOMPARE(cursor->node, m_body);
    QVERIFY(cursor->at == m_space->cursor());
    QCOMPARE(cursor->time, m_space->time());
    const Pose* shown = m_editor->shownNodePose();
    QVERIFY(shown);
    QVERIFY(poseDistance(*shown, controlSpacePose(m_body)) <= 1e-9);
    QVERIFY(poseDistance(*shown, m_space->shownPose()) == 0.0);
    // The body's cursor starts on its first target: the walk's frame 0.
    QVERIFY(poseDistance(*shown, m_walk.pose(0)) <= 1e-9);
    // The figure is drawn: its joints project into the view.
    const QPointF root = m_editor->projectedJoint(0);
    QVERIFY(root.x() > 0 && root.y() > 0 && root.x() < m_editor->viewport()->width() &&
            root.y() < m_editor->viewport()->height());

    // A cursor for another node than the current one is not taken.
    NodeCursor elsewhere = *cursor;
    elsewhere.node = m_arms;
    elsewhere.at = Eigen::Vector3d(0.7, 0.7, 0.0);
    m_document->selection().setNodeCursor(elsewhere);
    QCOMPARE(m_document->selection().nodeCursor()->node, m_body);

    // Another node: its own output, the child's at its cursor track.
    m_document->selection().setNode(m_arms);
    QCOMPARE(m_editor->shownNode(), m_arms);
    QVERIFY(!m_space->cursorIsFree());
    QVERIFY(poseDistance(*m_editor->shownNodePose(), tree().evaluate(m_arms, m_space->time())) <= 1e-9);
    QVERIFY(poseDistance(*m_editor->shownNodePose(), m_space->shownPose()) == 0.0);
}

void TestPoseEditorNode::cursorDragMovesThePose()
{
    m_document->selection().setNode(m_body);
    settle();
    // A second window's Control Space of the same node.
    ControlSpaceView other(m_fixture->workbench);
    test::showControlSpace(other);
    QCOMPARE(other.shownNode(), m_body);

    const QPoint from = m_space->projectedPoint(Eigen::Vector3d(0.45, 0.35, 0.0)).toPoint();
    const QPoint to = m_space->projectedPoint(Eigen::Vector3d(0.2, 0.75, 0.0)).toPoint();
    QCOMPARE(m_space->targetAt(from), -1);
    const int commands = m_document->undoStack().count();
    const Pose before = *m_editor->shownNodePose();
    QTest::mousePress(m_space, Qt::LeftButton, {}, from);
    QVERIFY(m_space->cursorIsFree());
    QVERIFY(poseDistance(*m_editor->shownNodePose(), before) > 1e-3);
    constexpr int kSteps = 30;
    double worstMs = 0.0, totalMs = 0.0;
    for (int s = 1; s <= kSteps; ++s) {
        const QPoint p = from + (to - from) * s / kSteps;
        const quint64 evaluations = m_editor->nodeEvaluations();
        QElapsedTimer timer;
        timer.start();
        QTest::mouseMove(m_space, p);
        const double ms = timer.nsecsElapsed() / 1e6;
        worstMs = std::max(worstMs, ms);
        totalMs += ms;
        // One pose evaluated per move, the one the Control Space draws.
        QCOMPARE(m_editor->nodeEvaluations(), evaluations + 1);
        const Pose expected = tree().poseAt(m_body, m_space->cursor(), m_space->time());
        QVERIFY2(poseDistance(*m_editor->shownNodePose(), expected) <= 1e-9, qPrintable(QString::number(s)));
        QVERIFY(poseDistance(m_space->shownPose(), expected) <= 1e-9);
        // The other window follows the cursor.
        QVERIFY(other.cursor() == m_space->cursor());
        QVERIFY(other.cursorIsFree());
        QVERIFY(poseDistance(other.shownPose(), expected) == 0.0);
    }
    QTest::mouseRelease(m_space, Qt::LeftButton, {}, to);
    qInfo("cursor drag with the pose editor and a second Control Space following: %.2f ms per move (worst %.2f)",
          totalMs / kSteps, worstMs);
    QCOMPARE(m_document->undoStack().count(), commands);  // a cursor is not an edit
    QVERIFY(poseDistance(*m_editor->shownNodePose(), before) > 1e-3);

    // A drag in the second window moves the first and the pose editor too,
    // without either publishing back (one evaluation per move).
    const quint64 evaluations = m_editor->nodeEvaluations();
    other.setCursorPosition(Eigen::Vector3d(0.9, 0.2, 0.0));
    QCOMPARE(m_editor->nodeEvaluations(), evaluations + 1);
    QVERIFY(m_space->cursor() == other.cursor());
    QVERIFY(poseDistance(*m_editor->shownNodePose(),
                         tree().poseAt(m_body, Eigen::Vector3d(0.9, 0.2, 0.0), other.time())) <= 1e-9);
    settle();
}

void TestPoseEditorNode::feedingChildEditMovesItOthersDoNot()
{
    m_document->selection().setNode(m_body);
    // The body's cursor on the target its child feeds: the arms' output.
    m_space->setCursorPosition(Eigen::Vector3d(0.0, 1.0, 0.0));
    const Pose before = *m_editor->shownNodePose();
    QVERIFY(poseDistance(before, tree().evaluate(m_arms, m_space->time())) <= 1e-9);

    quint64 evaluations = m_editor->nodeEvaluations();
    QVERIFY(run({{"action", "move-target"}, {"node", m_legs}, {"target", 1}, {"to", point(1.3, 0.2)}}));
    QCOMPARE(m_editor->nodeEvaluations(), evaluations);  // feeds no target of the body: nothing recomputed
    QVERIFY(run({{"action", "rename-node"}, {"node", m_legs}, {"name", "lower"}}));
    QCOMPARE(m_editor->nodeEvaluations(), evaluations);

    QVERIFY(run({{"action", "move-target"}, {"node", m_arms}, {"target", 1}, {"to", point(0.5, 0.2)}}));
    QCOMPARE(m_editor->nodeEvaluations(), evaluations + 1);
    const Pose after = *m_editor->shownNodePose();
    QVERIFY(poseDistance(after, before) > 1e-3);
    QVERIFY(poseDistance(after, tree().poseAt(m_body, m_space->cursor(), m_space->time())) <= 1e-9);
    QVERIFY(poseDistance(after, tree().evaluate(m_arms, m_space->time())) <= 1e-9);

    // Undo puts the child back, and the pose with it.
    evaluations = m_editor->nodeEvaluations();
    m_document->undoStack().undo();
    QVERIFY(m_editor->nodeEvaluations() > evaluations);
    QVERIFY(poseDistance(*m_editor->shownNodePose(), before) <= 1e-9);

    // Renaming the shown node renames it in the title.
    QVERIFY(run({{"action", "rename-node"}, {"node", m_body}, {"name", "torso"}}));
    bool named = false;
    for (QLabel* label : m_editor->findChildren<QLabel*>())
        named = named || label->text().contains(QStringLiteral("\u201ctorso\u201d"));
    QVERIFY(named);
}

void TestPoseEditorNode::isReadOnly()
{
    m_document->selection().setNode(m_body);
    m_editor->frameFigure();
    settle();
    const int joint = clickableJoint();
    QVERIFY(joint >= 0);
    // A click picks the joint here, not in the selection (its joint is the clip's).
    QTest::mouseClick(m_editor->viewport(), Qt::LeftButton, {}, m_editor->projectedJoint(joint).toPoint());
    QCOMPARE(m_editor->shownJoint(), joint);
    QVERIFY(m_editor->showsNode());
    QCOMPARE(m_document->selection().joint(), -1);
    QCOMPARE(m_editor->jointTree()->joint(), joint);
    // The fields show the pose's angles, and take no edit.
    const RotationOrder order = tree().skeleton().joint(joint).rotationOrder;
    const Eigen::Vector3d angles = eulerFromQuaternion(m_editor->shownNodePose()->rotations[joint], order);
    for (int a = 0; a < 3; ++a) {
        QVERIFY(!m_editor->angleField(a)->isEnabled());
        QVERIFY2(std::abs(m_editor->angleField(a)->value() - angles[a]) <= 0.005 + 1e-9,
                 qPrintable(
                     QStringLiteral("axis %1: %2 vs %3").arg(a).arg(m_editor->angleField(a)->value()).arg(angles[a])));
    }
    QVERIFY(m_editor->disabledReason().contains(QStringLiteral("Control Space")));
    QVERIFY(!m_editor->limitsEditor()->isVisible());  // a tree's poses have no limits
    // The rings are shown but refuse a drag: no gesture leaves the view.
    const QPointF ring = m_editor->projectedRingPoint(0, 0.4);
    QVERIFY(!ring.isNull());
    QCOMPARE(m_editor->ringAt(ring), 0);
    const int commands = m_document->undoStack().count();
    const size_t gestures = m_fixture->handler.requests.size();
    const Pose before = *m_editor->shownNodePose();
    QTest::mousePress(m_editor->viewport(), Qt::LeftButton, {}, ring.toPoint());
    QTest::mouseMove(m_editor->viewport(), m_editor->projectedRingPoint(0, 1.2).toPoint());
    QTest::mouseRelease(m_editor->viewport(), Qt::LeftButton, {}, m_editor->projectedRingPoint(0, 1.2).toPoint());
    QCOMPARE(m_fixture->handler.requests.size(), gestures);
    QCOMPARE(m_document->undoStack().count(), commands);
    QVERIFY(poseDistance(*m_editor->shownNodePose(), before) == 0.0);
    // Typing in a field changes nothing either.
    m_editor->angleField(0)->setValue(angles[0] + 20.0);
    QCOMPARE(m_fixture->handler.requests.size(), gestures);
}

void TestPoseEditorNode::clipKeyPoseOrJointShowsTheClipAgain()
{
    SelectionModel& selection = m_document->selection();
    selection.setCurrentFrame(40);
    selection.setNode(m_body);
    QVERIFY(m_editor->showsNode());
    // A joint picked in another view: the clip again, at its current frame.
    selection.setJoint(5);
    QVERIFY(!m_editor->showsNode());
    QCOMPARE(m_editor->shownClip(), m_clip);
    QCOMPARE(m_editor->shownFrame(), 40);
    QCOMPARE(m_editor->shownJoint(), 5);
    QVERIFY(m_editor->limitsEditor()->isVisible());
    QVERIFY(m_editor->angleField(0)->value() != 0.0 || m_editor->angleField(1)->value() != 0.0);

    // The node again; then a key pose chosen on the timeline.
    selection.setNodes({m_arms}, m_arms);
    QCOMPARE(m_editor->shownNode(), m_arms);
    const std::vector<int>& keys = m_document->clip(m_clip)->keyPoses.frames;
    QVERIFY(!keys.empty());
    selection.chooseKeyPose(keys.back());
    QVERIFY(!m_editor->showsNode());
    QCOMPARE(m_editor->shownFrame(), keys.back());
    QVERIFY(m_editor->isEditable());

    // The node again, then the clip chosen (deselected and selected).
    selection.setNode(m_body);
    QVERIFY(m_editor->showsNode());
    selection.setClip(kNoClip);
    selection.setClip(m_clip);
    QVERIFY(!m_editor->showsNode());
    QCOMPARE(m_editor->shownClip(), m_clip);
    QCOMPARE(m_editor->shownFrame(), 0);
    // The frame moving on the timeline moves the clip's frame, not a node.
    selection.setCurrentFrame(12);
    QCOMPARE(m_editor->shownFrame(), 12);
}

void TestPoseEditorNode::removedNodeOrTreeShowsTheClip()
{
    SelectionModel& selection = m_document->selection();
    selection.setNode(m_arms);
    QCOMPARE(m_editor->shownNode(), m_arms);
    QVERIFY(run({{"action", "remove-node"}, {"node", m_arms}}));
    QVERIFY(!m_editor->showsNode());
    QCOMPARE(m_editor->shownClip(), m_clip);
    m_document->undoStack().undo();
    QVERIFY(tree().node(m_arms));

    selection.setNode(m_body);
    QVERIFY(m_editor->showsNode());
    m_document->undoStack().push(new RemoveTreeCommand(*m_document, m_tree));
    QVERIFY(!m_document->tree(m_tree));
    QVERIFY(!m_editor->showsNode());
    QCOMPARE(m_editor->shownClip(), m_clip);
    QVERIFY(m_editor->jointTree()->joint() == -1);
    settle();
    m_document->undoStack().undo();
    QVERIFY(m_document->tree(m_tree));
}

void TestPoseEditorNode::screenshot()
{
    m_document->selection().setNode(m_body);
    m_space->setCursorPosition(Eigen::Vector3d(0.3, 0.6, 0.0));
    m_editor->frameFigure();
    const int joint = clickableJoint();
    QVERIFY(joint >= 0);
    QTest::mouseClick(m_editor->viewport(), Qt::LeftButton, {}, m_editor->projectedJoint(joint).toPoint());
    settle();
    QImage image = m_window->grab().toImage();
    {
        QPainter painter(&image);
        painter.drawImage(m_space->geometry().topLeft(), test::screenshot(*m_space));
        painter.drawImage(m_editor->viewport()->mapTo(m_window.get(), QPoint(0, 0)),
                          m_editor->viewport()->grabFramebuffer());
    }
    QVERIFY(image.save(test::artifactPath(QStringLiteral("pose-editor-node.png"))));
}

QTEST_MAIN(TestPoseEditorNode)
#include "test_poseeditornode.moc"
