#include "documenttestutil.h"
#include "testdata.h"

#include <document/document.h>
#include <document/documentcommand.h>
#include <document/mergeids.h>

#include <QSignalSpy>
#include <QTest>

#include <algorithm>
#include <cstring>

using namespace kinema;
using kinema::test::sameMotionBits;

namespace {

bool sameFeatures(const std::vector<PoseFeatureVector>& a, const std::vector<PoseFeatureVector>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
}

std::vector<PoseFeatureVector> fullRecompute(const Clip& clip)
{
    const std::vector<Eigen::Vector3d> positions = forwardKinematicsAll(clip.motion);
    return PoseFeatures::compute(clip.motion, positions, clip.ground);
}

MotionEditCommand* editCommand(Document& document, ClipId id, std::vector<FrameSpan> spans, JointMask mask,
                               std::uint64_t seed)
{
    MotionDelta delta = MotionDelta::capture(document.clip(id)->motion, std::move(spans), mask);
    test::editAfter(delta, seed);
    return new MotionEditCommand(document, id, std::move(delta), QStringLiteral("edit"));
}

}  // namespace

// Every Document::changed() a document sends, to count and read by kind.
struct ChangeLog {
    QObject context;
    std::vector<DocumentChange> changes;
    explicit ChangeLog(Document& document)
    {
        QObject::connect(&document, &Document::changed, &context,
                         [this](const DocumentChange& change) { changes.push_back(change); });
    }
    int count(DocumentChange::Kind kind) const
    {
        return int(std::count_if(changes.begin(), changes.end(), [&](const DocumentChange& c) { return c.has(kind); }));
    }
    const DocumentChange& nth(DocumentChange::Kind kind, int n) const
    {
        for (const DocumentChange& c : changes)
            if (c.has(kind) && n-- == 0)
                return c;
        static const DocumentChange none;
        return none;
    }
};

class TestDocument : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void emptyDocument();
    void addClipSignals();
    void framesChangedCarriesSpansAndMask();
    void keyPosesAndLimitsSignals();
    void removeClipSignals();
    void modifiedFollowsCleanState();
    void featureCacheRecomputesOnlyDirtyFrames_data();
    void featureCacheRecomputesOnlyDirtyFrames();
    void similarityFollowsEdits();
    void resetAndClear();
    void fileName();

private:
    Clip m_walk;
};

void TestDocument::initTestCase()
{
    m_walk = prepareClip(test::loadClip("walk_cmu_05_01.bvh"), QStringLiteral("walk"), QStringLiteral("walk.bvh"));
    QVERIFY(!m_walk.keyPoses.frames.empty());
}

void TestDocument::emptyDocument()
{
    Document document;
    QVERIFY(document.isEmpty());
    QCOMPARE(document.firstClip(), kNoClip);
    QVERIFY(document.clip(1) == nullptr);
    QVERIFY(document.frameFeatures(1).empty());
    QCOMPARE(document.similarity(1).frameCount(), 0);
    QVERIFY(!document.isModified());
}

void TestDocument::addClipSignals()
{
    Document document;
    ChangeLog log(document);
    auto* add = new AddClipCommand(document, m_walk);
    const ClipId id = add->clipId();
    document.undoStack().push(add);
    QCOMPARE(log.count(DocumentChange::ClipAdded), 1);
    QCOMPARE(log.nth(DocumentChange::ClipAdded, 0).clip, id);
    QCOMPARE(document.clipIds(), std::vector<ClipId>{id});
    QVERIFY(sameMotionBits(document.clip(id)->motion, m_walk.motion));
    QCOMPARE(document.selection().clip(), id);  // the first clip of an empty session is shown
    document.undoStack().undo();
    QCOMPARE(log.count(DocumentChange::ClipRemoved), 1);
    QVERIFY(document.isEmpty());
    QCOMPARE(document.selection().clip(), kNoClip);
    document.undoStack().redo();
    QCOMPARE(log.count(DocumentChange::ClipAdded), 2);
    QCOMPARE(document.firstClip(), id);
}

void TestDocument::framesChangedCarriesSpansAndMask()
{
    Document document;
    auto* add = new AddClipCommand(document, m_walk);
    const ClipId id = add->clipId();
    document.undoStack().push(add);
    ChangeLog log(document);
    JointMask mask(m_walk.motion.jointCount());
    mask.set(3);
    mask.set(9);
    document.undoStack().push(editCommand(document, id, {{200, 10}, {50, 5}}, mask, 7));
    QCOMPARE(log.changes.size(), std::size_t(1));  // one notification per edit
    DocumentChange change = log.nth(DocumentChange::Frames, 0);
    QCOMPARE(change.kinds, unsigned(DocumentChange::Frames));
    QCOMPARE(change.clip, id);
    QCOMPARE(change.framesWithin(0, 52), 3);
    QCOMPARE(change.framesWithin(0, 1000), 15);
    QCOMPARE(change.spans.size(), std::size_t(2));
    QVERIFY((change.spans[0] == FrameSpan{50, 5}));
    QVERIFY((change.spans[1] == FrameSpan{200, 10}));
    QVERIFY(change.joints == mask);
    document.undoStack().undo();
    QCOMPARE(log.count(DocumentChange::Frames), 2);
    change = log.nth(DocumentChange::Frames, 1);
    QVERIFY((change.spans[1] == FrameSpan{200, 10}));
    QVERIFY(sameMotionBits(document.clip(id)->motion, m_walk.motion));
}

void TestDocument::keyPosesAndLimitsSignals()
{
    Document document;
    auto* add = new AddClipCommand(document, m_walk);
    const ClipId id = add->clipId();
    document.undoStack().push(add);
    ChangeLog log(document);
    KeyPoseSet set = m_walk.keyPoses;
    const int dropped = set.frames.back();
    set.frames.pop_back();
    set.bars[set.frames[1]] = IntervalBar{4.0, -1.0};
    document.undoStack().push(new SetKeyPosesCommand(document, id, set, QStringLiteral("keys")));
    QCOMPARE(log.count(DocumentChange::KeyPoses), 1);
    // The change names the key poses it touched: the one dropped, the one whose bar moved.
    QCOMPARE(log.nth(DocumentChange::KeyPoses, 0).keyFrames, (std::vector<int>{set.frames[1], dropped}));
    QVERIFY(document.clip(id)->keyPoses == set);
    JointLimits l = m_walk.limits;
    JointLimit one = l.limit(5);
    one.enabled = !one.enabled;
    l.setLimit(5, one);
    document.undoStack().push(new SetJointLimitsCommand(document, id, l));
    QCOMPARE(log.count(DocumentChange::JointLimits), 1);
    QVERIFY(document.clip(id)->limits == l);
    document.undoStack().undo();
    document.undoStack().undo();
    QCOMPARE(log.count(DocumentChange::KeyPoses), 2);
    QCOMPARE(log.count(DocumentChange::JointLimits), 2);
    QVERIFY(document.clip(id)->keyPoses == m_walk.keyPoses);
    QVERIFY(document.clip(id)->limits == m_walk.limits);
}

void TestDocument::removeClipSignals()
{
    Document document;
    auto* a = new AddClipCommand(document, m_walk);
    auto* b = new AddClipCommand(document, m_walk);
    const ClipId first = a->clipId(), second = b->clipId();
    document.undoStack().push(a);
    document.undoStack().push(b);
    QVERIFY(first != second);
    ChangeLog log(document);
    // A listener told the clip is about to go still sees it.
    bool sawClip = false;
    connect(&document, &Document::changed, this, [&](const DocumentChange& change) {
        if (change.has(DocumentChange::ClipAboutToBeRemoved))
            sawClip = document.clip(change.clip) != nullptr;
    });
    document.undoStack().push(new RemoveClipCommand(document, first));
    QCOMPARE(log.count(DocumentChange::ClipAboutToBeRemoved), 1);
    QCOMPARE(log.count(DocumentChange::ClipRemoved), 1);
    QCOMPARE(log.nth(DocumentChange::ClipRemoved, 0).clip, first);
    QVERIFY(sawClip);
    QCOMPARE(document.clipIds(), std::vector<ClipId>{second});
    document.undoStack().undo();
    QCOMPARE(document.clipIds(), (std::vector<ClipId>{first, second}));  // back in its place
}

void TestDocument::modifiedFollowsCleanState()
{
    Document document;
    QSignalSpy modified(&document, &Document::modifiedChanged);
    document.undoStack().push(new AddClipCommand(document, m_walk));
    QVERIFY(document.isModified());
    QCOMPARE(modified.count(), 1);
    QCOMPARE(modified.at(0).at(0).toBool(), true);
    document.undoStack().setClean();
    QVERIFY(!document.isModified());
    QCOMPARE(modified.count(), 2);
    QCOMPARE(modified.at(1).at(0).toBool(), false);
    document.undoStack().undo();
    QVERIFY(document.isModified());
    QCOMPARE(modified.count(), 3);
}

void TestDocument::featureCacheRecomputesOnlyDirtyFrames_data()
{
    QTest::addColumn<int>("first");
    QTest::addColumn<int>("count");
    QTest::addColumn<int>("secondFirst");
    QTest::addColumn<int>("secondCount");
    QTest::newRow("one span") << 100 << 20 << 0 << 0;
    QTest::newRow("two overlapping edits") << 100 << 20 << 110 << 30;
    QTest::newRow("first and last frames") << 0 << 3 << 596 << 3;
}

void TestDocument::featureCacheRecomputesOnlyDirtyFrames()
{
    QFETCH(int, first);
    QFETCH(int, count);
    QFETCH(int, secondFirst);
    QFETCH(int, secondCount);
    Document document;
    auto* add = new AddClipCommand(document, m_walk);
    const ClipId id = add->clipId();
    document.undoStack().push(add);
    const int frames = m_walk.motion.frameCount();

    QCOMPARE(document.computedFeatureFrames(), quint64(0));  // lazy
    QVERIFY(sameFeatures(document.frameFeatures(id), fullRecompute(*document.clip(id))));
    QCOMPARE(document.computedFeatureFrames(), quint64(frames));
    document.frameFeatures(id);
    QCOMPARE(document.computedFeatureFrames(), quint64(frames));  // nothing changed, nothing recomputed

    JointMask mask(m_walk.motion.jointCount());
    mask.set(0);
    mask.set(18);
    document.undoStack().push(editCommand(document, id, {{first, count}}, mask, 11));
    std::vector<char> dirty(frames, 0);
    std::fill(dirty.begin() + first, dirty.begin() + first + count, 1);
    if (secondCount > 0) {
        document.undoStack().push(editCommand(document, id, {{secondFirst, secondCount}}, mask, 12));
        std::fill(dirty.begin() + secondFirst, dirty.begin() + secondFirst + secondCount, 1);
    }
    QCOMPARE(document.computedFeatureFrames(), quint64(frames));  // still lazy
    const auto& features = document.frameFeatures(id);
    const quint64 expectedDirty = std::count(dirty.begin(), dirty.end(), 1);
    QCOMPARE(document.computedFeatureFrames(), quint64(frames) + expectedDirty);
    const auto full = fullRecompute(*document.clip(id));
    QVERIFY(sameFeatures(features, full));
    // The edit did change features, so the check above saw recomputed values.
    QVERIFY(!sameFeatures(full, fullRecompute(m_walk)));

    document.undoStack().undo();
    if (secondCount > 0)
        document.undoStack().undo();
    QVERIFY(sameFeatures(document.frameFeatures(id), fullRecompute(m_walk)));
    QCOMPARE(document.computedFeatureFrames(), quint64(frames) + 2 * expectedDirty);
}

void TestDocument::similarityFollowsEdits()
{
    Document document;
    auto* add = new AddClipCommand(document, m_walk);
    const ClipId id = add->clipId();
    document.undoStack().push(add);
    const PoseSimilarity before = document.similarity(id);
    const PoseSimilarity expected(fullRecompute(m_walk));
    QCOMPARE(before.frameCount(), m_walk.motion.frameCount());
    for (int f : {0, 100, 350})
        QCOMPARE(before.similarity(f, 200), expected.similarity(f, 200));
    document.undoStack().push(editCommand(document, id, {{190, 20}}, JointMask::all(m_walk.motion.jointCount()), 5));
    const PoseSimilarity after = document.similarity(id);
    const PoseSimilarity expectedAfter(fullRecompute(*document.clip(id)));
    QVERIFY(after.similarity(0, 200) != before.similarity(0, 200));
    QCOMPARE(after.similarity(0, 200), expectedAfter.similarity(0, 200));
}

void TestDocument::resetAndClear()
{
    Document document;
    document.undoStack().push(new AddClipCommand(document, m_walk));
    document.selection().setJoint(3);
    ChangeLog log(document);
    QCborMap state;
    state.insert(QStringLiteral("camera"), 1.5);
    std::vector<Clip> clips{m_walk, m_walk};
    clips[1].name = QStringLiteral("second");
    document.reset(std::move(clips), state, QStringLiteral("/tmp/x.kinema"));
    QCOMPARE(log.count(DocumentChange::Reset), 1);
    QCOMPARE(document.undoStack().count(), 0);
    QVERIFY(!document.isModified());
    QCOMPARE(document.clipIds().size(), std::size_t(2));
    QCOMPARE(document.clip(document.clipIds()[1])->name, QStringLiteral("second"));
    QCOMPARE(document.viewState(), state);
    QCOMPARE(document.fileName(), QStringLiteral("/tmp/x.kinema"));
    QCOMPARE(document.selection().clip(), document.firstClip());
    QCOMPARE(document.selection().joint(), -1);
    // Ids are never reused, not even across a reset.
    QVERIFY(document.firstClip() > 1);

    document.clear();
    QCOMPARE(log.count(DocumentChange::Reset), 2);
    QVERIFY(document.isEmpty());
    QCOMPARE(document.selection().clip(), kNoClip);
    QVERIFY(document.fileName().isEmpty());
    QVERIFY(document.viewState().isEmpty());
}

void TestDocument::fileName()
{
    Document document;
    QSignalSpy changed(&document, &Document::fileNameChanged);
    document.setFileName(QStringLiteral("a.kinema"));
    document.setFileName(QStringLiteral("a.kinema"));
    QCOMPARE(changed.count(), 1);
    QCOMPARE(document.fileName(), QStringLiteral("a.kinema"));
}

QTEST_GUILESS_MAIN(TestDocument)
#include "test_document.moc"
