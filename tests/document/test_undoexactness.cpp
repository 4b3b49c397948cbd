// Undo and redo exactness under a long random session: thousands of edits
// (some as multi-step drags that merge), undos, redos and saves interleaved;
// the document must always equal a fresh replay of the edits still on the
// stack, bit for bit, and undoing everything must give the original back.

#include "documenttestutil.h"
#include "testdata.h"

#include <document/document.h>
#include <document/documentcommand.h>
#include <document/mergeids.h>

#include <QTest>

#include <cstring>
#include <random>

using namespace kinema;
using kinema::test::sameMotionBits;

namespace {

// What an operation of this test does is a function of its seed: the spans
// and joints it touches (the same for every step of one drag, so the steps
// merge) and, with its step, the values. The test interprets its own
// operations when it replays them; no plugin is involved.
std::vector<FrameSpan> spansOf(std::uint64_t seed, int frameCount)
{
    std::mt19937_64 rng(seed);
    std::vector<FrameSpan> spans(1 + rng() % 3);
    for (FrameSpan& s : spans) {
        // A little past either end now and then, to exercise clipping.
        s.first = static_cast<int>(rng() % (frameCount + 10)) - 5;
        s.count = 1 + static_cast<int>(rng() % 20);
    }
    return spans;
}

JointMask maskOf(std::uint64_t seed, int jointCount)
{
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
    JointMask mask(jointCount);
    if (rng() % 3 == 0)
        mask.set(0);  // the root: rotation and translation
    const int joints = 1 + static_cast<int>(rng() % 6);
    for (int i = 0; i < joints; ++i)
        mask.set(1 + static_cast<int>(rng() % (jointCount - 1)));
    return mask;
}

std::uint64_t valueSeed(std::uint64_t seed, int step)
{
    return seed * 1000003ull + static_cast<std::uint64_t>(step);
}

QJsonObject operation(std::uint64_t seed, int step)
{
    // Seeds stay below 2^31 so JSON's doubles hold them exactly.
    return {{QStringLiteral("technique"), QStringLiteral("test-random-edit")},
            {QStringLiteral("seed"), static_cast<qint64>(seed)},
            {QStringLiteral("step"), step}};
}

// The replay: the operation applied to `motion` as it is now.
void replay(Motion& motion, const QJsonObject& op)
{
    const auto seed = static_cast<std::uint64_t>(op.value(QStringLiteral("seed")).toInteger());
    const int step = op.value(QStringLiteral("step")).toInt();
    MotionDelta delta =
        MotionDelta::capture(motion, spansOf(seed, motion.frameCount()), maskOf(seed, motion.jointCount()));
    test::editAfter(delta, valueSeed(seed, step), 0.3, 1.5);
    delta.applyAfter(motion);
}

}  // namespace

class TestUndoExactness : public QObject {
    Q_OBJECT

private slots:
    void randomSession();

private:
    void push(std::uint64_t seed, int step, quint64 dragId);
    bool matchesReplay() const;

    Clip m_walk;
    std::unique_ptr<Document> m_document;
    ClipId m_id = kNoClip;
};

void TestUndoExactness::push(std::uint64_t seed, int step, quint64 dragId)
{
    const Motion& motion = m_document->clip(m_id)->motion;
    // A drag's later steps start from the before values of the command they
    // merge into, as a technique does; a first step (or one that will not
    // merge) captures the document as it is.
    const MotionEditCommand* continued =
        dragId ? MotionEditCommand::continuedDrag(*m_document, m_id, mergeid::kTestMotionEdit, dragId) : nullptr;
    MotionDelta delta =
        continued ? continued->delta()
                  : MotionDelta::capture(motion, spansOf(seed, motion.frameCount()), maskOf(seed, motion.jointCount()));
    test::editAfter(delta, valueSeed(seed, step), 0.3, 1.5);
    m_document->undoStack().push(
        new MotionEditCommand(*m_document, m_id, std::move(delta), QStringLiteral("random edit"),
                              dragId ? mergeid::kTestMotionEdit : -1, dragId, operation(seed, step)));
}

bool TestUndoExactness::matchesReplay() const
{
    Motion fresh = m_walk.motion;
    for (const QJsonValue& op : editScript(*m_document))
        replay(fresh, op.toObject());
    return sameMotionBits(m_document->clip(m_id)->motion, fresh);
}

void TestUndoExactness::randomSession()
{
    m_walk.name = QStringLiteral("walk");
    m_walk.motion = test::loadClip("walk_cmu_05_01.bvh");
    m_document = std::make_unique<Document>();
    auto* add = new AddClipCommand(*m_document, m_walk);
    m_id = add->clipId();
    QUndoStack& stack = m_document->undoStack();
    stack.push(add);
    const int addIndex = stack.index();

    std::mt19937_64 rng(20240611);
    std::uint64_t nextSeed = 1;
    int edits = 0, dragSteps = 0, merged = 0, undos = 0, redos = 0, saves = 0;
    constexpr int kActions = 4000;
    for (int action = 0; action < kActions; ++action) {
        const int roll = static_cast<int>(rng() % 100);
        if (roll < 40) {
            push(nextSeed++, 0, 0);
            ++edits;
        } else if (roll < 60) {
            // A drag of 2..6 steps, sometimes saved or undone in the middle.
            const std::uint64_t seed = nextSeed++;
            const quint64 drag = newDragId();
            const int steps = 2 + static_cast<int>(rng() % 5);
            for (int step = 0; step < steps; ++step) {
                const int before = stack.count();
                push(seed, step, drag);
                ++dragSteps;
                if (stack.count() <= before)
                    ++merged;
                const int interrupt = static_cast<int>(rng() % 20);
                if (interrupt == 0) {
                    stack.setClean();
                    ++saves;
                } else if (interrupt == 1 && stack.index() > addIndex) {
                    stack.undo();
                    ++undos;
                }
            }
        } else if (roll < 85) {
            for (int n = 1 + static_cast<int>(rng() % 3); n > 0 && stack.index() > addIndex; --n) {
                stack.undo();
                ++undos;
            }
        } else if (roll < 97) {
            for (int n = 1 + static_cast<int>(rng() % 3); n > 0 && stack.canRedo(); --n) {
                stack.redo();
                ++redos;
            }
        } else {
            stack.setClean();
            ++saves;
        }
        if (action % 500 == 499)
            QVERIFY2(matchesReplay(), qPrintable(QStringLiteral("diverged by action %1").arg(action)));
    }
    qInfo("%d edits, %d drag steps (%d merged), %d undos, %d redos, %d saves; %d commands on the stack", edits,
          dragSteps, merged, undos, redos, saves, stack.count());
    QVERIFY(edits + dragSteps >= 2000);
    QVERIFY(merged > 100);
    QVERIFY(stack.index() > addIndex + 10);
    QVERIFY(matchesReplay());

    // The features the document keeps equal a full recompute after it all.
    QVERIFY(std::memcmp(m_document->frameFeatures(m_id).data(),
                        PoseFeatures::compute(m_document->clip(m_id)->motion,
                                              forwardKinematicsAll(m_document->clip(m_id)->motion),
                                              m_document->clip(m_id)->ground)
                            .data(),
                        sizeof(PoseFeatureVector) * m_walk.motion.frameCount()) == 0);

    const Motion edited = m_document->clip(m_id)->motion;
    const int endIndex = stack.index();
    while (stack.index() > addIndex)
        stack.undo();
    QVERIFY(sameMotionBits(m_document->clip(m_id)->motion, m_walk.motion));
    while (stack.index() < endIndex)
        stack.redo();
    QVERIFY(sameMotionBits(m_document->clip(m_id)->motion, edited));
    while (stack.canRedo())
        stack.redo();
    QVERIFY(matchesReplay());
}

QTEST_GUILESS_MAIN(TestUndoExactness)
#include "test_undoexactness.moc"
