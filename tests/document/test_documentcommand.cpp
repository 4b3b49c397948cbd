#include "documenttestutil.h"
#include "testdata.h"

#include <document/document.h>
#include <document/documentcommand.h>
#include <document/mergeids.h>

#include <QTest>

#include <set>

using namespace kinema;
using kinema::test::sameMotionBits;

namespace {

JointMask maskOf(int jointCount, std::initializer_list<int> joints)
{
    JointMask mask(jointCount);
    for (int j : joints)
        mask.set(j);
    return mask;
}

QJsonObject op(int n)
{
    return QJsonObject{{QStringLiteral("technique"), QStringLiteral("test")}, {QStringLiteral("n"), n}};
}

}  // namespace

class TestDocumentCommand : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void merge_data();
    void merge();
    void mergedCommandUndoesToTheStart();
    void dragBackToStartIsDropped();
    void noMergeIntoCleanState();
    void continuedDrag();
    void addRemoveClipUndo();
    void setKeyPosesMerge();
    void setJointLimitsMerge();
    void editScript();
    void newDragIdsAreUnique();

private:
    // One step of a drag on (m_id): computed from the drag's start as a
    // technique does, via continuedDrag.
    MotionEditCommand* dragStep(std::vector<FrameSpan> spans, const JointMask& mask, int mergeId, quint64 dragId,
                                std::uint64_t seed, int n);

    Clip m_walk;
    std::unique_ptr<Document> m_document;
    ClipId m_id = kNoClip;
};

void TestDocumentCommand::initTestCase()
{
    m_walk.motion = test::loadClip("walk_cmu_05_01.bvh");
    m_walk.name = QStringLiteral("walk");
    m_walk.limits = JointLimits::fromMotion(m_walk.motion);
    m_walk.keyPoses.frames = {0, 100, 200, 300, 400, 500, 598};
}

void TestDocumentCommand::init()
{
    m_document = std::make_unique<Document>();
    auto* add = new AddClipCommand(*m_document, m_walk);
    m_id = add->clipId();
    m_document->undoStack().push(add);
}

void TestDocumentCommand::cleanup()
{
    m_document.reset();
}

MotionEditCommand* TestDocumentCommand::dragStep(std::vector<FrameSpan> spans, const JointMask& mask, int mergeId,
                                                 quint64 dragId, std::uint64_t seed, int n)
{
    const MotionEditCommand* continued = MotionEditCommand::continuedDrag(*m_document, m_id, mergeId, dragId);
    MotionDelta delta =
        continued ? continued->delta() : MotionDelta::capture(m_document->clip(m_id)->motion, std::move(spans), mask);
    test::editAfter(delta, seed);
    return new MotionEditCommand(*m_document, m_id, std::move(delta), QStringLiteral("drag"), mergeId, dragId, op(n));
}

void TestDocumentCommand::merge_data()
{
    QTest::addColumn<int>("secondMergeId");
    QTest::addColumn<quint64>("secondDragId");
    QTest::addColumn<int>("secondFirstFrame");
    QTest::addColumn<int>("secondJoint");
    QTest::addColumn<bool>("otherClip");
    QTest::addColumn<bool>("merges");
    const int id = mergeid::kTestMotionEdit;
    QTest::newRow("same drag") << id << quint64(7) << 10 << 3 << false << true;
    QTest::newRow("other drag") << id << quint64(8) << 10 << 3 << false << false;
    QTest::newRow("other merge id") << mergeid::kIntervalBarDrag << quint64(7) << 10 << 3 << false << false;
    QTest::newRow("other spans") << id << quint64(7) << 11 << 3 << false << false;
    QTest::newRow("other mask") << id << quint64(7) << 10 << 4 << false << false;
    QTest::newRow("other clip") << id << quint64(7) << 10 << 3 << true << false;
}

void TestDocumentCommand::merge()
{
    QFETCH(int, secondMergeId);
    QFETCH(quint64, secondDragId);
    QFETCH(int, secondFirstFrame);
    QFETCH(int, secondJoint);
    QFETCH(bool, otherClip);
    QFETCH(bool, merges);
    const int joints = m_walk.motion.jointCount();
    ClipId second = m_id;
    if (otherClip) {
        auto* add = new AddClipCommand(*m_document, m_walk);
        second = add->clipId();
        m_document->undoStack().push(add);
    }
    QUndoStack& stack = m_document->undoStack();
    const int base = stack.count();
    MotionDelta a = MotionDelta::capture(m_document->clip(m_id)->motion, {{10, 20}}, maskOf(joints, {3}));
    test::editAfter(a, 1);
    stack.push(new MotionEditCommand(*m_document, m_id, a, QStringLiteral("a"), mergeid::kTestMotionEdit, 7, op(1)));
    MotionDelta b =
        MotionDelta::capture(m_document->clip(second)->motion, {{secondFirstFrame, 20}}, maskOf(joints, {secondJoint}));
    test::editAfter(b, 2);
    stack.push(new MotionEditCommand(*m_document, second, b, QStringLiteral("b"), secondMergeId, secondDragId, op(2)));
    QCOMPARE(stack.count(), base + (merges ? 1 : 2));
    const auto* top = dynamic_cast<const MotionEditCommand*>(stack.command(stack.count() - 1));
    QVERIFY(top);
    QCOMPARE(top->operation(), op(2));  // the merged command takes the newer operation
}

void TestDocumentCommand::mergedCommandUndoesToTheStart()
{
    QUndoStack& stack = m_document->undoStack();
    const JointMask mask = maskOf(m_walk.motion.jointCount(), {0, 8, 9});
    const quint64 drag = newDragId();
    for (int step = 0; step < 5; ++step)
        stack.push(dragStep({{50, 30}, {300, 10}}, mask, mergeid::kTestMotionEdit, drag, 100 + step, step));
    QCOMPARE(stack.count(), 2);  // the add and one drag

    // The merged edit equals its last step applied to the start.
    Motion expected = m_walk.motion;
    MotionDelta last = MotionDelta::capture(expected, {{50, 30}, {300, 10}}, mask);
    test::editAfter(last, 104);
    last.applyAfter(expected);
    QVERIFY(sameMotionBits(m_document->clip(m_id)->motion, expected));
    stack.undo();
    QVERIFY(sameMotionBits(m_document->clip(m_id)->motion, m_walk.motion));
    stack.redo();
    QVERIFY(sameMotionBits(m_document->clip(m_id)->motion, expected));
}

void TestDocumentCommand::dragBackToStartIsDropped()
{
    QUndoStack& stack = m_document->undoStack();
    const JointMask mask = maskOf(m_walk.motion.jointCount(), {5});
    const quint64 drag = newDragId();
    stack.push(dragStep({{0, 10}}, mask, mergeid::kTestMotionEdit, drag, 1, 1));
    QCOMPARE(stack.count(), 2);
    // The last step puts every value back where it started.
    const MotionEditCommand* continued =
        MotionEditCommand::continuedDrag(*m_document, m_id, mergeid::kTestMotionEdit, drag);
    QVERIFY(continued);
    MotionDelta back = continued->delta();
    for (int f = 0; f < back.coveredFrames(); ++f)
        back.after(f, 0) = back.before(f, 0);
    stack.push(new MotionEditCommand(*m_document, m_id, back, QStringLiteral("drag"), mergeid::kTestMotionEdit, drag));
    QCOMPARE(stack.count(), 1);
    QVERIFY(sameMotionBits(m_document->clip(m_id)->motion, m_walk.motion));
}

void TestDocumentCommand::noMergeIntoCleanState()
{
    QUndoStack& stack = m_document->undoStack();
    const JointMask mask = maskOf(m_walk.motion.jointCount(), {6});
    const quint64 drag = newDragId();
    stack.push(dragStep({{0, 10}}, mask, mergeid::kTestMotionEdit, drag, 1, 1));
    stack.setClean();  // saved mid-drag
    // QUndoStack will not merge into the clean state, so the drag must not be
    // continued from the saved command's before values.
    QVERIFY(!MotionEditCommand::continuedDrag(*m_document, m_id, mergeid::kTestMotionEdit, drag));
    stack.push(dragStep({{0, 10}}, mask, mergeid::kTestMotionEdit, drag, 2, 2));
    QCOMPARE(stack.count(), 3);
    Motion expected = m_walk.motion;
    for (std::uint64_t seed : {1, 2}) {
        MotionDelta d = MotionDelta::capture(expected, {{0, 10}}, mask);
        test::editAfter(d, seed);
        d.applyAfter(expected);
    }
    QVERIFY(sameMotionBits(m_document->clip(m_id)->motion, expected));
    stack.undo();
    stack.undo();
    QVERIFY(sameMotionBits(m_document->clip(m_id)->motion, m_walk.motion));
}

void TestDocumentCommand::continuedDrag()
{
    QUndoStack& stack = m_document->undoStack();
    const JointMask mask = maskOf(m_walk.motion.jointCount(), {2});
    const int kind = mergeid::kTestMotionEdit;
    const quint64 drag = newDragId();
    QVERIFY(!MotionEditCommand::continuedDrag(*m_document, m_id, kind, drag));  // top is the add
    stack.push(dragStep({{0, 10}}, mask, kind, drag, 1, 1));
    const auto* command = MotionEditCommand::continuedDrag(*m_document, m_id, kind, drag);
    QVERIFY(command);
    QCOMPARE(command->dragId(), drag);
    QCOMPARE(command->clip(), m_id);
    QVERIFY(!MotionEditCommand::continuedDrag(*m_document, m_id, kind, drag + 1000));
    QVERIFY(!MotionEditCommand::continuedDrag(*m_document, m_id, mergeid::kIntervalBarDrag, drag));
    QVERIFY(!MotionEditCommand::continuedDrag(*m_document, m_id + 1, kind, drag));
    QVERIFY(!MotionEditCommand::continuedDrag(*m_document, m_id, kind, 0));
    // Undone: the drag is over.
    stack.undo();
    QVERIFY(!MotionEditCommand::continuedDrag(*m_document, m_id, kind, drag));
    stack.redo();
    QCOMPARE(MotionEditCommand::continuedDrag(*m_document, m_id, kind, drag), command);
    // Something redoable above the drag: push drops it and merges with the
    // drag, so the drag continues.
    stack.push(new MotionEditCommand(*m_document, m_id, MotionDelta::capture(m_walk.motion, {{400, 2}}, mask),
                                     QStringLiteral("other")));
    QVERIFY(!MotionEditCommand::continuedDrag(*m_document, m_id, kind, drag));
    stack.undo();
    QCOMPARE(MotionEditCommand::continuedDrag(*m_document, m_id, kind, drag), command);
    stack.push(dragStep({{0, 10}}, mask, kind, drag, 2, 2));
    QCOMPARE(stack.count(), 2);
    stack.undo();
    QVERIFY(sameMotionBits(m_document->clip(m_id)->motion, m_walk.motion));
}

void TestDocumentCommand::addRemoveClipUndo()
{
    QUndoStack& stack = m_document->undoStack();
    Clip second = m_walk;
    second.name = QStringLiteral("second");
    auto* add = new AddClipCommand(*m_document, second);
    const ClipId id = add->clipId();
    QVERIFY(id != m_id);
    stack.push(add);
    QCOMPARE(m_document->clipIds(), (std::vector<ClipId>{m_id, id}));
    stack.push(new RemoveClipCommand(*m_document, m_id));
    QCOMPARE(m_document->clipIds(), std::vector<ClipId>{id});
    QVERIFY(!m_document->clip(m_id));
    stack.undo();
    QCOMPARE(m_document->clipIds(), (std::vector<ClipId>{m_id, id}));
    QVERIFY(sameMotionBits(m_document->clip(m_id)->motion, m_walk.motion));
    QCOMPARE(m_document->clip(m_id)->name, QStringLiteral("walk"));
    stack.undo();
    QCOMPARE(m_document->clipIds(), std::vector<ClipId>{m_id});
    stack.redo();
    QCOMPARE(m_document->clip(id)->name, QStringLiteral("second"));
    stack.redo();
    QCOMPARE(m_document->clipIds(), std::vector<ClipId>{id});
    // Removing an unknown clip is harmless both ways.
    stack.push(new RemoveClipCommand(*m_document, 999));
    stack.undo();
    QCOMPARE(m_document->clipIds(), std::vector<ClipId>{id});
}

void TestDocumentCommand::setKeyPosesMerge()
{
    QUndoStack& stack = m_document->undoStack();
    const quint64 drag = newDragId();
    KeyPoseSet set = m_walk.keyPoses;
    for (double before : {10.0, 20.0, 30.0}) {
        set.bars[200] = {before, -1.0};
        stack.push(
            new SetKeyPosesCommand(*m_document, m_id, set, QStringLiteral("bar"), mergeid::kIntervalBarDrag, drag));
    }
    QCOMPARE(stack.count(), 2);
    QCOMPARE(m_document->clip(m_id)->keyPoses.bars.at(200).before, 30.0);
    stack.undo();
    QVERIFY(m_document->clip(m_id)->keyPoses == m_walk.keyPoses);
    stack.redo();
    // Another drag is another command.
    set.bars[200] = {5.0, 5.0};
    stack.push(
        new SetKeyPosesCommand(*m_document, m_id, set, QStringLiteral("bar"), mergeid::kIntervalBarDrag, newDragId()));
    QCOMPARE(stack.count(), 3);
    // Dragging back to where that drag began drops it.
    const quint64 back = newDragId();
    KeyPoseSet moved = set;
    moved.bars[200] = {6.0, 5.0};
    stack.push(
        new SetKeyPosesCommand(*m_document, m_id, moved, QStringLiteral("bar"), mergeid::kIntervalBarDrag, back));
    stack.push(new SetKeyPosesCommand(*m_document, m_id, set, QStringLiteral("bar"), mergeid::kIntervalBarDrag, back));
    QCOMPARE(stack.count(), 3);
}

void TestDocumentCommand::setJointLimitsMerge()
{
    QUndoStack& stack = m_document->undoStack();
    JointLimits limits = m_walk.limits;
    const quint64 drag = newDragId();
    for (double max : {10.0, 20.0}) {
        JointLimit l = limits.limit(3);
        l.axes[0].max = max;
        limits.setLimit(3, l);
        stack.push(new SetJointLimitsCommand(*m_document, m_id, limits, drag));
    }
    QCOMPARE(stack.count(), 2);
    // Without a drag id (a typed value) every edit is its own command.
    stack.push(new SetJointLimitsCommand(*m_document, m_id, limits));
    stack.push(new SetJointLimitsCommand(*m_document, m_id, limits));
    QCOMPARE(stack.count(), 4);
    stack.undo();
    stack.undo();
    stack.undo();
    QVERIFY(m_document->clip(m_id)->limits == m_walk.limits);
}

void TestDocumentCommand::editScript()
{
    QUndoStack& stack = m_document->undoStack();
    const JointMask mask = maskOf(m_walk.motion.jointCount(), {1});
    auto edit = [&](int n, QJsonObject operation) {
        MotionDelta d = MotionDelta::capture(m_document->clip(m_id)->motion, {{n, 3}}, mask);
        test::editAfter(d, n);
        return new MotionEditCommand(*m_document, m_id, d, QStringLiteral("e"), -1, 0, operation);
    };
    QVERIFY(kinema::editScript(*m_document).isEmpty());  // adding a clip is not an operation
    stack.push(edit(1, op(1)));
    stack.push(edit(2, {}));  // not expressible: skipped
    stack.beginMacro(QStringLiteral("macro"));
    stack.push(edit(3, op(3)));
    stack.push(edit(4, op(4)));
    stack.endMacro();
    stack.push(edit(5, op(5)));
    QCOMPARE(kinema::editScript(*m_document), (QJsonArray{op(1), op(3), op(4), op(5)}));
    stack.undo();
    QCOMPARE(kinema::editScript(*m_document), (QJsonArray{op(1), op(3), op(4)}));
    stack.undo();  // the whole macro
    QCOMPARE(kinema::editScript(*m_document), QJsonArray{op(1)});
    stack.redo();
    stack.redo();
    QCOMPARE(kinema::editScript(*m_document).size(), 4);
    // Merged drags report their last step once.
    const quint64 drag = newDragId();
    stack.push(dragStep({{500, 5}}, mask, mergeid::kTestMotionEdit, drag, 1, 10));
    stack.push(dragStep({{500, 5}}, mask, mergeid::kTestMotionEdit, drag, 2, 11));
    const QJsonArray script = kinema::editScript(*m_document);
    QCOMPARE(script.size(), 5);
    QCOMPARE(script.last().toObject(), op(11));
}

void TestDocumentCommand::newDragIdsAreUnique()
{
    std::set<quint64> ids;
    for (int i = 0; i < 1000; ++i) {
        const quint64 id = newDragId();
        QVERIFY(id != 0);
        ids.insert(id);
    }
    QCOMPARE(ids.size(), std::size_t(1000));
}

QTEST_GUILESS_MAIN(TestDocumentCommand)
#include "test_documentcommand.moc"
