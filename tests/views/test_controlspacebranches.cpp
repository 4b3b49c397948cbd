// ControlSpaceView's motions on the tree (Spatial pose trees, §4.1-§4.2)
// under a real window: the CMU walk embedded in a node by the "embed"
// operation, frames of its path selected with Shift + drag and the edited
// frame with Shift + click, Edit Motion with a frame of the CMU dance as the
// pose (a new branch, then a further edit of it), Blend Branches, Delete
// Branch, Bake to Clip; the chooser of the path that plays; each step undone
// bit for bit and the recorded operations replayed on a fresh document.

#include <views/controlspaceview.h>
#include <views/workbench.h>

#include <document/documentcommand.h>
#include <editing/editscript.h>

#include "controlspacefixture.h"
#include "gltestsupport.h"
#include "posetestsupport.h"
#include "testdata.h"
#include "treedocumenttestsupport.h"
#include "viewfixture.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolBar>

#include <cmath>
#include <functional>
#include <memory>

using namespace kinema;

namespace {

using kinema::test::artifactPath;
using kinema::test::samePose;
using kinema::test::screenshot;
using kinema::test::settle;
using A = ControlSpaceView::Action;

bool sameFrames(const Motion& a, const Motion& b)
{
    if (a.frameCount() != b.frameCount() || a.jointCount() != b.jointCount())
        return false;
    for (int f = 0; f < a.frameCount(); ++f)
        if (!samePose(a.pose(f), b.pose(f)))
            return false;
    return true;
}

double largestRotationDifference(const Pose& a, const Pose& b)
{
    double largest = 0.0;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        largest = std::max(largest, (a.rotations[j].coeffs() - b.rotations[j].coeffs()).cwiseAbs().maxCoeff());
    return largest;
}

// Runs `fill` on the modal dialog the next action opens, then accepts it.
void onNextDialog(const std::function<void(QDialog&)>& fill)
{
    QTimer::singleShot(0, [fill] {
        auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
        if (!dialog)
            return;
        fill(*dialog);
        dialog->accept();
    });
}

}  // namespace

class TestControlSpaceBranches : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }

    void actionsSayWhyTheyAreOff();
    void editBlendDeleteBakeUndoAndReplay();
    void playedPathIsKeptInTheViewState();

private:
    const SpatialPoseTree& tree() const { return m_document->tree(m_document->treeIds().front())->tree; }
    const PoseTreeNode& node() const { return *tree().node(m_node); }
    void resetDocument(Document& document) const;
    QByteArray treeText(const Document& document) const;
    void makeView();
    // Shift + left drag through the drawn frames from..to of the played path.
    void selectFrames(int from, int to);
    // A frame of the path whose drawn place no frame further along is near.
    int clearFrame(int near) const;

    QTemporaryDir m_dir;
    std::unique_ptr<test::ViewFixture> m_fixture;
    Document* m_document = nullptr;
    std::unique_ptr<ControlSpaceView> m_view;
    PoseTreeNodeId m_node = kNoPoseTreeNode;
    ClipId m_walk = kNoClip, m_dance = kNoClip;
};

void TestControlSpaceBranches::initTestCase()
{
    QVERIFY(m_dir.isValid());
    for (const char* file : {"walk_cmu_05_01.bvh", "dance_cmu_05_02.bvh"})
        QVERIFY(QFile::copy(test::dataFile(("mocap/" + std::string(file)).c_str()),
                            m_dir.filePath(QString::fromLatin1(file))));
}

void TestControlSpaceBranches::resetDocument(Document& document) const
{
    test::resetToEmptyTree(document, test::loadClip("walk_cmu_05_01.bvh"), QStringLiteral("walk"),
                           m_dir.filePath(QStringLiteral("walk.kptree.json")));
}

QByteArray TestControlSpaceBranches::treeText(const Document& document) const
{
    return test::firstTreeText(document, m_dir.path());
}

void TestControlSpaceBranches::init()
{
    m_fixture = std::make_unique<test::ViewFixture>();
    m_document = &m_fixture->document;
    resetDocument(*m_document);
    for (auto [file, id] : {std::pair{"walk_cmu_05_01.bvh", &m_walk}, std::pair{"dance_cmu_05_02.bvh", &m_dance}}) {
        const QString path = m_dir.filePath(QString::fromLatin1(file));
        m_document->undoStack().push(
            new AddClipCommand(*m_document, prepareClip(test::loadClip(file), QFileInfo(path).baseName(), path)));
        *id = m_document->clipIds().back();
    }
    const RunResult embedded = m_fixture->registry.runOperation(*m_document, kNoClip,
                                                                QJsonObject{{"technique", "posetree"},
                                                                            {"action", "embed"},
                                                                            {"clip", "walk_cmu_05_01.bvh"},
                                                                            {"layout", "pca2"},
                                                                            {"from", 0},
                                                                            {"to", 159}});
    QVERIFY2(embedded.ok, qPrintable(embedded.message));
    m_node = tree().nodeIds().back();
    QCOMPARE(node().dims, 2);
    m_document->selection().setTree(m_document->treeIds().front());
    m_document->selection().setNode(m_node);
    m_document->selection().setClip(m_walk);
    makeView();
}

void TestControlSpaceBranches::makeView()
{
    m_view = std::make_unique<ControlSpaceView>(m_fixture->workbench);
    test::showControlSpace(*m_view);
}

void TestControlSpaceBranches::cleanup()
{
    m_view.reset();
    m_fixture.reset();
}

int TestControlSpaceBranches::clearFrame(int near) const
{
    const int count = m_view->pathFrameCount();
    for (int f = near; f < count; ++f) {
        const QPointF p = m_view->projectedPathFrame(f);
        bool clear = true;
        for (int g = 0; g < count && clear; ++g) {
            const QPointF q = m_view->projectedPathFrame(g);
            clear = std::abs(g - f) <= 3 || std::hypot(p.x() - q.x(), p.y() - q.y()) > 14.0;
        }
        if (clear)
            return f;
    }
    return -1;
}

void TestControlSpaceBranches::selectFrames(int from, int to)
{
    QTest::mousePress(m_view.get(), Qt::LeftButton, Qt::ShiftModifier, m_view->projectedPathFrame(from).toPoint());
    const int step = from < to ? 1 : -1;
    for (int f = from + step; f != to + step; f += step)
        QTest::mouseMove(m_view.get(), m_view->projectedPathFrame(f).toPoint());
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, Qt::ShiftModifier, m_view->projectedPathFrame(to).toPoint());
}

// --- tests ---

void TestControlSpaceBranches::actionsSayWhyTheyAreOff()
{
    auto* chooser = m_view->findChild<QComboBox*>(QStringLiteral("playedPathChooser"));
    QVERIFY(chooser);
    QCOMPARE(chooser->count(), 1);
    QVERIFY(chooser->isEnabled());
    QVERIFY(!m_view->action(A::EditMotion)->isEnabled());
    QVERIFY(m_view->action(A::EditMotion)->toolTip().contains(QStringLiteral("Shift")));
    QVERIFY(!m_view->action(A::BlendBranches)->isEnabled());
    QVERIFY(m_view->action(A::BlendBranches)->toolTip().contains(QStringLiteral("branch")));
    QVERIFY(!m_view->action(A::DeleteBranch)->isEnabled());
    QVERIFY(m_view->action(A::DeleteBranch)->toolTip().contains(QStringLiteral("main path")));
    QVERIFY(m_view->action(A::BakeToClip)->isEnabled());
    // A range, but no clip for the pose.
    m_view->setFrameRange(ControlSpaceView::FrameRange{10, 30, 20});
    m_document->selection().setClip(kNoClip);
    QVERIFY(!m_view->action(A::EditMotion)->isEnabled());
    QVERIFY(m_view->action(A::EditMotion)->toolTip().contains(QStringLiteral("clip")));
    m_document->selection().setClip(m_walk);
    QVERIFY(m_view->action(A::EditMotion)->isEnabled());
    // No node: everything off, the chooser too.
    m_document->selection().setNode(kNoPoseTreeNode);
    QVERIFY(!chooser->isEnabled());
    for (A a : {A::EditMotion, A::BlendBranches, A::DeleteBranch, A::BakeToClip}) {
        QVERIFY(!m_view->action(a)->isEnabled());
        QVERIFY(m_view->action(a)->toolTip().contains(QStringLiteral("node")));
    }
}

void TestControlSpaceBranches::editBlendDeleteBakeUndoAndReplay()
{
    auto* chooser = m_view->findChild<QComboBox*>(QStringLiteral("playedPathChooser"));
    const Motion main = tree().play(m_node);
    QCOMPARE(m_view->pathFrameCount(), main.frameCount());
    QCOMPARE(main.frameCount(), 160);
    std::vector<QByteArray> states{treeText(*m_document)};
    const int commandsBefore = m_document->undoStack().count();

    // Frames F0..F1 by Shift + drag along the path, F by Shift + click.
    const int f0 = clearFrame(30);
    QVERIFY(f0 >= 0 && f0 < 80);
    const int f1 = f0 + 60;
    selectFrames(f0, f1);
    QVERIFY(m_view->frameRange().has_value());
    QCOMPARE(m_view->frameRange()->from, f0);
    QCOMPARE(m_view->frameRange()->to, f1);
    QCOMPARE(m_view->frameRange()->frame, (f0 + f1) / 2);
    QCOMPARE(m_document->undoStack().count(), commandsBefore);  // selecting is no edit
    const int frame = clearFrame(f0 + 15);
    QVERIFY(frame > f0 && frame < f1);
    const QPoint at = m_view->projectedPathFrame(frame).toPoint();
    QTest::mouseClick(m_view.get(), Qt::LeftButton, Qt::ShiftModifier, at);
    QCOMPARE(m_view->frameRange()->frame, frame);
    settle(*m_view);
    QVERIFY(screenshot(*m_view).save(artifactPath(QStringLiteral("control-space-range.png"))));

    // Edit Motion with frame 120 of the dance.
    m_document->selection().setClip(m_dance);
    m_document->selection().setCurrentFrame(120);
    const Pose dance120 = m_document->clip(m_dance)->motion.pose(120);
    QVERIFY(m_view->action(A::EditMotion)->isEnabled());
    QString offered;
    onNextDialog([&](QDialog& dialog) {
        offered = dialog.findChild<QLineEdit*>(QStringLiteral("editMotionBranch"))->text();
        dialog.findChild<QComboBox*>(QStringLiteral("editMotionMode"))->setCurrentIndex(0);
    });
    m_view->action(A::EditMotion)->trigger();
    QCOMPARE(offered, QStringLiteral("edit 1"));
    QCOMPARE(node().branches.size(), size_t(1));
    QCOMPARE(QString::fromStdString(node().branches[0].name), QStringLiteral("edit 1"));
    QCOMPARE(chooser->count(), 2);
    QCOMPARE(chooser->currentText(), QStringLiteral("edit 1"));
    QCOMPARE(m_view->playedPath(), QStringLiteral("edit 1"));
    QCOMPARE(m_view->branchPathCount(), 1);
    const QJsonObject recorded = editScript(*m_document).last().toObject();
    QCOMPARE(recorded[QStringLiteral("action")].toString(), QStringLiteral("edit-branch"));
    QCOMPARE(recorded[QStringLiteral("mode")].toString(), QStringLiteral("interpolate"));
    QCOMPARE(recorded[QStringLiteral("frame")].toInt(), frame);
    QCOMPARE(recorded[QStringLiteral("pose")].toObject()[QStringLiteral("frame")].toInt(), 120);
    const Motion edited = tree().play(m_node, "edit 1");
    QCOMPARE(edited.frameCount(), main.frameCount());
    QVERIFY(largestRotationDifference(edited.pose(frame), dance120) < 1e-9);
    for (int f = 0; f < main.frameCount(); ++f)
        if (f < f0 || f > f1)
            QVERIFY2(samePose(edited.pose(f), main.pose(f)), qPrintable(QStringLiteral("frame %1").arg(f)));
    // Play and scrubbing follow the branch.
    m_document->selection().setCurrentFrame(frame);
    QVERIFY(samePose(m_view->shownPose(), tree().evaluate(m_node, m_view->time(), "edit 1")));
    // The whole branch in view, in its colour (no range over it).
    const std::optional<ControlSpaceView::FrameRange> kept = m_view->frameRange();
    m_view->setFrameRange(std::nullopt);
    m_view->frameAll();
    settle(*m_view);
    QVERIFY(screenshot(*m_view).save(artifactPath(QStringLiteral("control-space-edited-branch.png"))));
    m_view->setFrameRange(kept);
    states.push_back(treeText(*m_document));

    // A further edit of the branch, later in it: still one branch.
    const int g0 = f1 - 20, g1 = std::min(f1 + 15, main.frameCount() - 1), g = f1;
    m_view->setFrameRange(ControlSpaceView::FrameRange{g0, g1, g});
    m_document->selection().setCurrentFrame(300);
    const Pose dance300 = m_document->clip(m_dance)->motion.pose(300);
    onNextDialog([](QDialog& dialog) {
        QVERIFY(!dialog.findChild<QLineEdit*>(QStringLiteral("editMotionBranch"))->isVisible());
    });
    m_view->action(A::EditMotion)->trigger();
    QCOMPARE(node().branches.size(), size_t(1));
    QCOMPARE(node().branches[0].lastFrame, node().firstFrame + g1);
    QCOMPARE(chooser->count(), 2);
    const Motion further = tree().play(m_node, "edit 1");
    QVERIFY(largestRotationDifference(further.pose(g), dance300) < 1e-9);
    QVERIFY(largestRotationDifference(further.pose(frame), dance120) < 1e-9);
    for (int f = 0; f < main.frameCount(); ++f)
        if (f < f0 || f > g1)
            QVERIFY(samePose(further.pose(f), main.pose(f)));
    states.push_back(treeText(*m_document));

    // Blend the branch with the main path.
    m_view->setPlayedPath(QString());
    QVERIFY(m_view->action(A::BlendBranches)->isEnabled());
    onNextDialog([](QDialog& dialog) {
        dialog.findChild<QComboBox*>(QStringLiteral("blendFirst"))->setCurrentIndex(0);
        dialog.findChild<QComboBox*>(QStringLiteral("blendSecond"))->setCurrentIndex(1);
        dialog.findChild<QDoubleSpinBox*>(QStringLiteral("blendWeight"))->setValue(0.25);
        QCOMPARE(dialog.findChild<QLineEdit*>(QStringLiteral("blendName"))->text(), QStringLiteral("blend 1"));
    });
    m_view->action(A::BlendBranches)->trigger();
    QCOMPARE(node().branches.size(), size_t(2));
    QCOMPARE(m_view->playedPath(), QStringLiteral("blend 1"));
    QCOMPARE(chooser->count(), 3);
    QCOMPARE(m_view->branchPathCount(), 2);
    QCOMPARE(editScript(*m_document).last().toObject()[QStringLiteral("weight")].toDouble(), 0.25);
    const Motion blend = tree().play(m_node, "blend 1");
    QVERIFY(samePose(blend.pose(f0 - 1), main.pose(f0 - 1)));
    QVERIFY(largestRotationDifference(blend.pose(frame), main.pose(frame)) > 1e-3);
    // The branch a blend draws on is not edited further or deleted under it.
    m_view->setPlayedPath(QStringLiteral("edit 1"));
    QVERIFY(!m_view->action(A::EditMotion)->isEnabled());
    QVERIFY(m_view->action(A::EditMotion)->toolTip().contains(QStringLiteral("blend 1")));
    QVERIFY(!m_view->action(A::DeleteBranch)->isEnabled());
    states.push_back(treeText(*m_document));

    // Delete the blend.
    m_view->setPlayedPath(QStringLiteral("blend 1"));
    QVERIFY(m_view->action(A::DeleteBranch)->isEnabled());
    m_view->action(A::DeleteBranch)->trigger();
    QCOMPARE(node().branches.size(), size_t(1));
    QCOMPARE(m_view->playedPath(), QString());
    QCOMPARE(chooser->count(), 2);
    QCOMPARE(m_view->branchPathCount(), 1);
    QVERIFY(!m_view->action(A::DeleteBranch)->isEnabled());
    states.push_back(treeText(*m_document));
    QCOMPARE(states.back(), states[2]);  // the blend went with nothing else

    // Bake the branch: a new clip, selected.
    chooser->setCurrentIndex(1);
    QCOMPARE(m_view->playedPath(), QStringLiteral("edit 1"));
    const size_t clips = m_document->clipIds().size();
    m_view->action(A::BakeToClip)->trigger();
    QCOMPARE(m_document->clipIds().size(), clips + 1);
    const ClipId baked = m_document->clipIds().back();
    QCOMPARE(m_document->selection().clip(), baked);
    QVERIFY(sameFrames(m_document->clip(baked)->motion, tree().play(m_node, "edit 1")));
    QCOMPARE(treeText(*m_document), states.back());

    // The recorded operations replay on a fresh document to the same tree.
    const QJsonArray script = editScript(*m_document);
    QCOMPARE(script.size(), 6);  // embed, two edits, blend, delete, bake
    {
        Document replay;
        resetDocument(replay);
        const RunResult result = m_fixture->registry.runScript(replay, kNoClip, script);
        QVERIFY2(result.ok, qPrintable(result.message));
        QCOMPARE(treeText(replay), states.back());
        QCOMPARE(replay.clipIds().size(), size_t(1));
        QVERIFY(sameFrames(replay.clip(replay.clipIds().front())->motion, m_document->clip(baked)->motion));
    }

    // Undo each step bit for bit.
    QUndoStack& stack = m_document->undoStack();
    stack.undo();  // the bake
    QCOMPARE(m_document->clipIds().size(), clips);
    QCOMPARE(treeText(*m_document), states.back());
    for (int s = int(states.size()) - 2; s >= 0; --s) {
        stack.undo();
        QCOMPARE(treeText(*m_document), states[size_t(s)]);
    }
    QCOMPARE(stack.index(), commandsBefore);
    QCOMPARE(chooser->count(), 1);
    QCOMPARE(m_view->branchPathCount(), 0);
}

void TestControlSpaceBranches::playedPathIsKeptInTheViewState()
{
    m_view->setFrameRange(ControlSpaceView::FrameRange{20, 60, 40});
    QVERIFY(m_view->editMotion(ControlSpaceView::EditChoice{false, QStringLiteral("kept"), false}));
    QCOMPARE(m_view->playedPath(), QStringLiteral("kept"));
    const QCborMap state = m_view->saveViewState();
    m_view->setPlayedPath(QString());
    m_view->restoreViewState(state);
    QCOMPARE(m_view->playedPath(), QStringLiteral("kept"));
    // A new view gets it when its node is shown.
    m_view.reset();
    makeView();
    m_view->restoreViewState(state);
    QCOMPARE(m_view->playedPath(), QStringLiteral("kept"));
    QCOMPARE(m_view->playedPathChooser()->currentText(), QStringLiteral("kept"));
    // A path the node no longer has falls back to the main path.
    m_document->undoStack().undo();
    QCOMPARE(m_view->playedPath(), QString());
}

QTEST_MAIN(TestControlSpaceBranches)
#include "test_controlspacebranches.moc"
