#include "testdata.h"

#include <document/document.h>
#include <document/documentcommand.h>

#include <QSignalSpy>
#include <QTest>

using namespace kinema;

class TestSelectionModel : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void chooseSelectsSimilar_data();
    void chooseSelectsSimilar();
    void chooseNonKeyFrameIgnored();
    void toggle();
    void thresholdChange();
    void setKeyFramesFilters();
    void keyPoseChangesKeepSelectionValid();
    void clipRemovalMovesSelection();
    void jointAndFrame();
    void setClipResets();

private:
    std::vector<int> expectedSimilar(int keyFrame, double threshold) const;

    Clip m_walk;
    std::unique_ptr<Document> m_document;
    ClipId m_id = kNoClip;
};

void TestSelectionModel::initTestCase()
{
    m_walk = prepareClip(test::loadClip("walk_cmu_05_01.bvh"), QStringLiteral("walk"), {});
    QVERIFY(m_walk.keyPoses.frames.size() >= 10);
}

void TestSelectionModel::init()
{
    m_document = std::make_unique<Document>();
    auto* add = new AddClipCommand(*m_document, m_walk);
    m_id = add->clipId();
    m_document->undoStack().push(add);
    QCOMPARE(m_document->selection().clip(), m_id);
}

void TestSelectionModel::cleanup()
{
    m_document.reset();
}

std::vector<int> TestSelectionModel::expectedSimilar(int keyFrame, double threshold) const
{
    const PoseSimilarity similarity(
        PoseFeatures::compute(m_walk.motion, forwardKinematicsAll(m_walk.motion), m_walk.ground));
    const std::vector<int>& frames = m_walk.keyPoses.frames;
    std::vector<int> out;
    for (int index : similarity.similarKeyPoses(frames, m_walk.keyPoses.indexOf(keyFrame), threshold, true))
        out.push_back(frames[index]);
    return out;
}

void TestSelectionModel::chooseSelectsSimilar_data()
{
    QTest::addColumn<int>("keyIndex");
    for (int i : {1, 3, 6, 10})
        QTest::newRow(qPrintable(QStringLiteral("key pose %1").arg(i))) << i;
}

void TestSelectionModel::chooseSelectsSimilar()
{
    QFETCH(int, keyIndex);
    SelectionModel& selection = m_document->selection();
    QSignalSpy changed(&selection, &SelectionModel::keyPoseSelectionChanged);
    const int keyFrame = m_walk.keyPoses.frames[keyIndex];
    selection.chooseKeyPose(keyFrame);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(selection.chosenKeyFrame(), keyFrame);
    QVERIFY(selection.isSelected(keyFrame));
    const std::vector<int> expected = expectedSimilar(keyFrame, selection.threshold());
    QCOMPARE(selection.keyFrames(), expected);
    // A walk repeats its poses every cycle: the chosen pose has company, but
    // not every key pose is like it.
    QVERIFY2(selection.keyFrames().size() >= 2, qPrintable(QString::number(selection.keyFrames().size())));
    QVERIFY(selection.keyFrames().size() < m_walk.keyPoses.frames.size());
}

void TestSelectionModel::chooseNonKeyFrameIgnored()
{
    SelectionModel& selection = m_document->selection();
    selection.chooseKeyPose(m_walk.keyPoses.frames[2]);
    const auto before = selection.keyFrames();
    selection.chooseKeyPose(m_walk.keyPoses.frames[2] + 1);  // not a key frame
    QCOMPARE(selection.keyFrames(), before);
    selection.chooseKeyPose(-1);  // deselects
    QCOMPARE(selection.chosenKeyFrame(), -1);
    QVERIFY(selection.keyFrames().empty());
}

void TestSelectionModel::toggle()
{
    SelectionModel& selection = m_document->selection();
    const int chosen = m_walk.keyPoses.frames[3];
    selection.chooseKeyPose(chosen);
    std::vector<int> set = selection.keyFrames();
    // Add a key pose that was not selected.
    int outsider = -1;
    for (int f : m_walk.keyPoses.frames)
        if (!selection.isSelected(f)) {
            outsider = f;
            break;
        }
    QVERIFY(outsider >= 0);
    selection.toggleKeyPose(outsider);
    QVERIFY(selection.isSelected(outsider));
    QCOMPARE(selection.keyFrames().size(), set.size() + 1);
    QVERIFY(std::is_sorted(selection.keyFrames().begin(), selection.keyFrames().end()));
    QCOMPARE(selection.chosenKeyFrame(), chosen);
    selection.toggleKeyPose(outsider);
    QCOMPARE(selection.keyFrames(), set);
    // Removing the chosen one hands the choice to the first remaining.
    selection.toggleKeyPose(chosen);
    QVERIFY(!selection.isSelected(chosen));
    std::erase(set, chosen);
    QCOMPARE(selection.keyFrames(), set);
    QCOMPARE(selection.chosenKeyFrame(), set.empty() ? -1 : set.front());
    // Toggling a frame that is not a key frame does nothing.
    const auto kept = selection.keyFrames();
    selection.toggleKeyPose(m_walk.keyPoses.frames[1] + 1);
    QCOMPARE(selection.keyFrames(), kept);
    // With nothing chosen, toggling one chooses it.
    selection.chooseKeyPose(-1);
    selection.toggleKeyPose(m_walk.keyPoses.frames[5]);
    QCOMPARE(selection.chosenKeyFrame(), m_walk.keyPoses.frames[5]);
}

void TestSelectionModel::thresholdChange()
{
    SelectionModel& selection = m_document->selection();
    QSignalSpy threshold(&selection, &SelectionModel::thresholdChanged);
    const int chosen = m_walk.keyPoses.frames[4];
    selection.chooseKeyPose(chosen);
    const auto atDefault = selection.keyFrames();
    selection.setThreshold(0.3);
    QCOMPARE(threshold.count(), 1);
    QCOMPARE(selection.threshold(), 0.3);
    const auto loose = selection.keyFrames();
    QCOMPARE(loose, expectedSimilar(chosen, 0.3));
    QVERIFY(loose.size() > atDefault.size());
    QVERIFY(std::includes(loose.begin(), loose.end(), atDefault.begin(), atDefault.end()));
    selection.setThreshold(1.0);
    QCOMPARE(selection.keyFrames(), std::vector<int>{chosen});  // only itself correlates 1
    selection.setThreshold(1.0);
    QCOMPARE(threshold.count(), 2);
    selection.setThreshold(std::nan(""));
    QCOMPARE(selection.threshold(), 1.0);
}

void TestSelectionModel::setKeyFramesFilters()
{
    SelectionModel& selection = m_document->selection();
    const auto& frames = m_walk.keyPoses.frames;
    selection.setKeyFrames({frames[5], frames[2], frames[2], frames[2] + 1, -4});
    QCOMPARE(selection.keyFrames(), (std::vector<int>{frames[2], frames[5]}));
    QCOMPARE(selection.chosenKeyFrame(), frames[2]);
    selection.setKeyFrames({});
    QCOMPARE(selection.chosenKeyFrame(), -1);
}

void TestSelectionModel::keyPoseChangesKeepSelectionValid()
{
    SelectionModel& selection = m_document->selection();
    const int chosen = m_walk.keyPoses.frames[3];
    selection.chooseKeyPose(chosen);
    const auto before = selection.keyFrames();
    QVERIFY(before.size() >= 2);
    QSignalSpy changed(&selection, &SelectionModel::keyPoseSelectionChanged);
    KeyPoseSet set = m_walk.keyPoses;
    std::erase(set.frames, chosen);
    m_document->undoStack().push(new SetKeyPosesCommand(*m_document, m_id, set, QStringLiteral("remove key")));
    QCOMPARE(changed.count(), 1);
    QVERIFY(!selection.isSelected(chosen));
    auto expected = before;
    std::erase(expected, chosen);
    QCOMPARE(selection.keyFrames(), expected);
    QCOMPARE(selection.chosenKeyFrame(), expected.front());
    for (int f : selection.keyFrames())
        QVERIFY(m_document->clip(m_id)->keyPoses.indexOf(f) >= 0);
    // A change that keeps every selected key pose leaves the selection alone.
    m_document->undoStack().undo();
    QCOMPARE(changed.count(), 1);
}

void TestSelectionModel::clipRemovalMovesSelection()
{
    SelectionModel& selection = m_document->selection();
    auto* add = new AddClipCommand(*m_document, m_walk);
    const ClipId second = add->clipId();
    m_document->undoStack().push(add);
    QCOMPARE(selection.clip(), m_id);  // adding a clip does not steal the selection
    selection.chooseKeyPose(m_walk.keyPoses.frames[2]);
    selection.setJoint(4);
    QSignalSpy clipChanged(&selection, &SelectionModel::clipChanged);
    m_document->undoStack().push(new RemoveClipCommand(*m_document, m_id));
    QCOMPARE(clipChanged.count(), 1);
    QCOMPARE(selection.clip(), second);
    QCOMPARE(selection.chosenKeyFrame(), -1);
    QVERIFY(selection.keyFrames().empty());
    QCOMPARE(selection.joint(), -1);
    m_document->undoStack().push(new RemoveClipCommand(*m_document, second));
    QCOMPARE(selection.clip(), kNoClip);
}

void TestSelectionModel::jointAndFrame()
{
    SelectionModel& selection = m_document->selection();
    QSignalSpy joint(&selection, &SelectionModel::jointChanged);
    QSignalSpy frame(&selection, &SelectionModel::currentFrameChanged);
    selection.setJoint(5);
    QCOMPARE(selection.joint(), 5);
    selection.setJoint(10000);
    QCOMPARE(selection.joint(), -1);
    QCOMPARE(joint.count(), 2);
    selection.setCurrentFrame(120);
    QCOMPARE(selection.currentFrame(), 120);
    selection.setCurrentFrame(100000);
    QCOMPARE(selection.currentFrame(), m_walk.motion.frameCount() - 1);
    selection.setCurrentFrame(-5);
    QCOMPARE(selection.currentFrame(), 0);
    QCOMPARE(frame.count(), 3);
}

void TestSelectionModel::setClipResets()
{
    SelectionModel& selection = m_document->selection();
    selection.chooseKeyPose(m_walk.keyPoses.frames[2]);
    selection.setJoint(2);
    selection.setCurrentFrame(50);
    selection.setClip(12345);  // unknown: nothing selected
    QCOMPARE(selection.clip(), kNoClip);
    QCOMPARE(selection.chosenKeyFrame(), -1);
    QCOMPARE(selection.joint(), -1);
    QCOMPARE(selection.currentFrame(), 0);
    selection.setClip(m_id);
    QCOMPARE(selection.clip(), m_id);
    selection.clear();
    QCOMPARE(selection.clip(), kNoClip);
}

QTEST_GUILESS_MAIN(TestSelectionModel)
#include "test_selectionmodel.moc"
