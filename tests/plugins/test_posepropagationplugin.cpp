// PosePropagationPlugin as the application sees it: the built plugin file,
// loaded with QPluginLoader (and through TechniqueRegistry), its metadata,
// its three interfaces, the pose edit handler it registers and its panel.

#include "propagationtestutil.h"

#include <document/document.h>
#include <document/documentcommand.h>
#include <editing/techniqueregistry.h>
#include <views/techniquepanel.h>
#include <views/workbench.h>

#include <testpaths.h>

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QLabel>
#include <QListWidget>
#include <QPluginLoader>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include <cstring>
#include <memory>

using namespace kinema;
using kinema::test::bitEqual;
using kinema::test::quaternionError;

namespace {

// A document with the walk, and the session objects a window would hand a plugin.
struct Session {
    Document document;
    TechniqueRegistry registry;
    Workbench workbench{document, registry};
    ClipId clip = kNoClip;

    explicit Session(const Clip& prepared)
    {
        auto* add = new AddClipCommand(document, prepared);
        document.undoStack().push(add);
        clip = add->clipId();
        document.selection().setClip(clip);
    }
    const Motion& motion() const { return document.clip(clip)->motion; }
};

}  // namespace

class TestPosePropagationPlugin : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void metadata();
    void interfaces();
    void registryLoadsAndRunsIt();
    void registryRoutesPoseEditsToIt();
    void editPoseDragIsOneReplayableEdit();
    void editPoseRefusesWhatItCannotDo();
    void panelFollowsAndEditsTheSelection();
    void cleanupTestCase();

private:
    std::unique_ptr<QPluginLoader> m_loader;
    QObject* m_instance = nullptr;
    Clip m_walk;
};

void TestPosePropagationPlugin::initTestCase()
{
    m_loader = std::make_unique<QPluginLoader>(QStringLiteral(KINEMA_POSEPROPAGATION_PLUGIN));
    QVERIFY2(QFileInfo::exists(m_loader->fileName()), qPrintable(m_loader->fileName()));
    m_instance = m_loader->instance();
    QVERIFY2(m_instance, qPrintable(m_loader->errorString()));
    m_walk = prepareClip(test::loadClip("walk_cmu_05_01.bvh"), QStringLiteral("walk"), QString());
}

void TestPosePropagationPlugin::metadata()
{
    const QJsonObject all = m_loader->metaData();
    QCOMPARE(all["IID"].toString(), QStringLiteral(KINEMA_EDIT_TECHNIQUE_IID));
    const QJsonObject meta = all["MetaData"].toObject();
    QCOMPARE(meta["id"].toString(), QStringLiteral("pose-propagation"));
    QCOMPARE(meta["version"].toString(), QStringLiteral("1.0.0"));
    QCOMPARE(meta["compatVersion"].toString(), QStringLiteral("1.0"));
    QCOMPARE(meta["category"].toString(), QStringLiteral("Pose editing"));
    QVERIFY(!meta["name"].toString().isEmpty());
    QVERIFY(meta["description"].toString().size() > 20);
    PluginMetadata metadata{meta["id"].toString(),       meta["name"].toString(),
                            meta["version"].toString(),  meta["compatVersion"].toString(),
                            meta["category"].toString(), meta["description"].toString()};
    QCOMPARE(TechniqueRegistry::incompatibility(metadata), QString());
}

void TestPosePropagationPlugin::interfaces()
{
    auto* technique = qobject_cast<EditTechnique*>(m_instance);
    QVERIFY(technique);
    QCOMPARE(technique->techniqueId(), QStringLiteral("pose-propagation"));
    auto* provider = qobject_cast<TechniquePanelProvider*>(m_instance);
    QVERIFY(provider);
    QVERIFY(!provider->panelTitle().isEmpty());
    auto* claimant = dynamic_cast<GestureClaimant*>(m_instance);
    QVERIFY(claimant);
    QCOMPARE(claimant->claimedGestures(), std::vector<GestureKind>{GestureKind::PoseEdit});
}

void TestPosePropagationPlugin::registryLoadsAndRunsIt()
{
    Session s(m_walk);
    s.registry.loadPlugins({QFileInfo(m_loader->fileName()).absolutePath()});
    QVERIFY(s.registry.technique(QStringLiteral("pose-propagation")));
    for (const RefusedPlugin& refused : s.registry.refused())
        QVERIFY2(refused.metadata.id != QLatin1String("pose-propagation"), qPrintable(refused.reason));
    const QJsonObject op{
        {"technique", "pose-propagation"}, {"keyFrame", 108}, {"joint", "RightArm"}, {"rotation", QJsonArray{0, 0, 8}}};
    const RunResult r = s.registry.runOperation(s.document, s.clip, op);
    QVERIFY2(r.ok, qPrintable(r.message));
    QCOMPARE(s.document.undoStack().count(), 2);
    const RunResult bad =
        s.registry.runOperation(s.document, s.clip, {{"technique", "pose-propagation"}, {"keyFrame", 108}});
    QVERIFY(!bad.ok);
    QVERIFY2(bad.message.contains(QLatin1String("joint")), qPrintable(bad.message));
    QCOMPARE(s.document.undoStack().count(), 2);
}

void TestPosePropagationPlugin::registryRoutesPoseEditsToIt()
{
    Session s(m_walk);
    QVERIFY(!s.workbench.handlesGesture(GestureKind::PoseEdit));
    s.registry.loadPlugins({QFileInfo(m_loader->fileName()).absolutePath()});
    QVERIFY(s.workbench.handlesGesture(GestureKind::PoseEdit));
    QCOMPARE(s.registry.gestureTechnique(GestureKind::PoseEdit)->techniqueId(), QStringLiteral("pose-propagation"));
    // Bar drags belong to another technique, live at the same time.
    QCOMPARE(s.registry.gestureTechnique(GestureKind::BarDrag)->techniqueId(), QStringLiteral("interval-bars"));
}

void TestPosePropagationPlugin::editPoseDragIsOneReplayableEdit()
{
    Session s(m_walk);
    s.registry.loadPlugins({QFileInfo(m_loader->fileName()).absolutePath()});
    SelectionModel& selection = s.document.selection();
    selection.chooseKeyPose(108);
    selection.toggleKeyPose(393);  // the user adds one to the similar ones
    const std::vector<int> selected = selection.keyFrames();
    QVERIFY(selected.size() >= 3);
    const int arm = s.motion().skeleton().findJoint("RightArm");
    selection.setJoint(arm);

    // A ring drag in the pose editor: the whole rotation since the press, each step.
    const Eigen::Quaterniond final(Eigen::AngleAxisd(0.25, Eigen::Vector3d(0.2, -0.9, 0.3).normalized()));
    const quint64 dragId = newDragId();
    for (int i = 1; i <= 6; ++i) {
        Gesture gesture;
        gesture.clip = s.clip;
        gesture.keyFrame = 108;
        gesture.joint = arm;
        gesture.offset = i == 6 ? final : Eigen::Quaterniond::Identity().slerp(i / 6.0, final);
        gesture.dragId = dragId;
        const RunResult r = s.workbench.runGesture(gesture);
        QVERIFY2(r.ok, qPrintable(r.message));
    }
    QCOMPARE(s.document.undoStack().count(), 2);
    for (int k : selected)
        QVERIFY(quaternionError(s.motion().rotation(k, arm), m_walk.motion.rotation(k, arm) * final) <= 1e-12);

    // The edit script replays it exactly on a fresh session.
    const QJsonArray script = editScript(s.document);
    QCOMPARE(script.size(), qsizetype(1));
    QVERIFY(!script[0].toObject().contains("dragId"));
    Session replay(m_walk);
    replay.registry.loadPlugins({QFileInfo(m_loader->fileName()).absolutePath()});
    const RunResult r = replay.registry.runScript(replay.document, replay.clip, script);
    QVERIFY2(r.ok, qPrintable(r.message));
    QVERIFY(bitEqual(replay.motion(), s.motion()));
}

void TestPosePropagationPlugin::editPoseRefusesWhatItCannotDo()
{
    Session s(m_walk);
    Gesture gesture;
    gesture.clip = s.clip;
    gesture.keyFrame = 108;
    gesture.joint = 25;
    // Nothing takes pose edits before the plugin is loaded.
    QVERIFY(!s.workbench.runGesture(gesture).ok);
    s.registry.loadPlugins({QFileInfo(m_loader->fileName()).absolutePath()});
    gesture.joint = -1;
    RunResult r = s.workbench.runGesture(gesture);
    QVERIFY(!r.ok && !r.message.isEmpty());
    gesture.joint = 25;
    gesture.keyFrame = 100;  // not a key pose
    r = s.workbench.runGesture(gesture);
    QVERIFY(!r.ok);
    QVERIFY2(r.message.contains(QLatin1String("not a key pose")), qPrintable(r.message));
    gesture.keyFrame = 108;
    gesture.clip = 999;
    QVERIFY(!s.workbench.runGesture(gesture).ok);
    QCOMPARE(s.document.undoStack().count(), 1);
}

void TestPosePropagationPlugin::panelFollowsAndEditsTheSelection()
{
    Session s(m_walk);
    auto* provider = qobject_cast<TechniquePanelProvider*>(m_instance);
    std::unique_ptr<QWidget> panel(provider->createPanel(s.workbench, nullptr));
    QVERIFY(panel);
    panel->resize(320, 480);
    panel->show();
    auto* slider = panel->findChild<QSlider*>("threshold");
    auto* list = panel->findChild<QListWidget*>("selectedKeyPoses");
    auto* note = panel->findChild<QLabel*>("note");
    auto* chosen = panel->findChild<QLabel*>("chosenKeyPose");
    auto* joint = panel->findChild<QLabel*>("pickedJoint");
    auto* candidates = panel->findChild<QComboBox*>("candidateKeyPoses");
    auto* add = panel->findChild<QPushButton*>("addKeyPose");
    auto* remove = panel->findChild<QPushButton*>("removeKeyPose");
    QVERIFY(slider && list && note && chosen && joint && candidates && add && remove);
    SelectionModel& selection = s.document.selection();

    // Nothing chosen: a note says what to do; the default threshold shows.
    QCOMPARE(slider->value(), 70);
    QCOMPARE(list->count(), 0);
    QVERIFY(note->text().contains(QLatin1String("No key pose chosen")));
    const QString artifacts = kinema::test::artifactsDir();
    QDir().mkpath(artifacts);
    QVERIFY(panel->grab().save(artifacts + "/posepropagation-panel-empty.png"));

    selection.chooseKeyPose(108);
    QCOMPARE(list->count(), int(selection.keyFrames().size()));
    QVERIFY(list->count() >= 3);
    QVERIFY(chosen->text().contains(QLatin1String("108")));
    QVERIFY(!note->text().contains(QLatin1String("No key pose chosen")));
    selection.setJoint(s.motion().skeleton().findJoint("RightArm"));
    QCOMPARE(joint->text(), QStringLiteral("RightArm"));

    // The slider is the selection's threshold.
    const int before = list->count();
    slider->setValue(95);
    QCOMPARE(selection.threshold(), 0.95);
    QCOMPARE(list->count(), int(selection.keyFrames().size()));
    QVERIFY(list->count() < before);
    selection.setThreshold(0.7);
    QCOMPARE(slider->value(), 70);

    // Add 393 from the candidates, remove it again from the list.
    const int index = candidates->findData(393);
    QVERIFY(index >= 0);
    candidates->setCurrentIndex(index);
    QTest::mouseClick(add, Qt::LeftButton);
    QVERIFY(selection.isSelected(393));
    QCOMPARE(candidates->findData(393), -1);
    QList<QListWidgetItem*> found = list->findItems(QStringLiteral("Frame 393"), Qt::MatchExactly);
    QCOMPARE(found.size(), 1);
    // Choosing moved the playhead to 108; a click on a key pose in the list
    // takes it there.
    QCOMPARE(selection.currentFrame(), 108);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(found.front()).center());
    QCOMPARE(selection.currentFrame(), 393);
    QVERIFY(selection.isSelected(393));
    list->setCurrentItem(found.front());
    QVERIFY(panel->grab().save(artifacts + "/posepropagation-panel-selection.png"));
    QVERIFY(remove->isEnabled());
    QTest::mouseClick(remove, Qt::LeftButton);
    QVERIFY(!selection.isSelected(393));
    QVERIFY(selection.isSelected(108));
    QCOMPARE(list->count(), int(selection.keyFrames().size()));

    selection.chooseKeyPose(-1);
    QVERIFY(note->text().contains(QLatin1String("No key pose chosen")));
    QCOMPARE(chosen->text(), QStringLiteral("none"));
}

void TestPosePropagationPlugin::cleanupTestCase()
{
    // Qt unloads the library at exit; the instance stays owned by the loader.
    m_instance = nullptr;
}

QTEST_MAIN(TestPosePropagationPlugin)
#include "test_posepropagationplugin.moc"
