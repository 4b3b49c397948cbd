// PoseEditorView on the iClone rig (99 joints, fingers and twist joints)
// under Xvfb: hovering names the joint under the cursor, a click between the
// wrist and a finger goes to the nearer centre with the wrist favoured,
// drawn sizes and rings follow the bones, and the joint tree's filter picks
// by name.

#include <views/figuregeometry.h>
#include <views/jointlimitseditor.h>
#include <views/jointtree.h>
#include <views/osgviewport.h>
#include <views/poseeditorscene.h>
#include <views/poseeditorview.h>
#include <views/workbench.h>

#include <document/documentcommand.h>

#include "gltestsupport.h"
#include "testdata.h"
#include "viewfixture.h"

#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPainter>
#include <QTest>
#include <QTreeWidget>

#include <cmath>
#include <memory>

using namespace kinema;

namespace {

using kinema::test::artifactPath;
using kinema::test::RecordingHandler;

double distance(const QPointF& a, const QPointF& b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

}  // namespace

class TestPoseEditorDenseRig : public QObject {
    Q_OBJECT

private slots:
    void init();
    void cleanup();
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }

    void sizesFollowTheBones();
    void hoverNamesTheJoint();
    void clickNearTheWristPicksTheWrist();
    void treeFilterPicksByName();
    void screenshotHandWithHover();

private:
    const Clip* clip() const { return m_document->clip(m_clip); }
    const Skeleton& skeleton() const { return clip()->motion.skeleton(); }
    std::vector<int> fingersOf(int hand) const;  // the hand's child joints
    bool below(int joint, int ancestor) const;
    void settle();
    // Zooms with the wheel at the right hand until the hand fills part of
    // the view, as a user looking at fingers would.
    void zoomOnHand(int steps = 12);
    void hoverAt(const QPointF& position);

    std::unique_ptr<test::ViewFixture> m_fixture;
    Document* m_document = nullptr;
    Workbench* m_workbench = nullptr;
    RecordingHandler* m_handler = nullptr;
    std::unique_ptr<PoseEditorView> m_view;
    ClipId m_clip = kNoClip;
    int m_hand = -1;
};

void TestPoseEditorDenseRig::init()
{
    m_fixture = std::make_unique<test::ViewFixture>();
    m_document = &m_fixture->document;
    m_workbench = &m_fixture->workbench;
    m_handler = &m_fixture->handler;
    m_clip = m_fixture->addClip("armgesture_cmu_02_10_iclone.bvh", QStringLiteral("iclone"));
    QVERIFY(skeleton().jointCount() > 90);
    m_hand = skeleton().roleJoint(JointRole::RightHand);
    QVERIFY(m_hand >= 0);
    QVERIFY(fingersOf(m_hand).size() >= 5);
    // The key pose with the right hand furthest from the head: a hand in
    // front of the face has the face's joints around it on screen.
    const int head = skeleton().roleJoint(JointRole::Head);
    int key = clip()->keyPoses.frames.front();
    float furthest = -1.0f;
    const figure::SceneSpace space = figure::SceneSpace::forClip(skeleton(), clip()->ground);
    const figure::FigureTopology topology = figure::figureTopology(skeleton());
    for (int frame : clip()->keyPoses.frames) {
        const std::vector<osg::Vec3> points =
            figure::figurePoints(clip()->motion, frame, space, figure::FigureAlignment::InPlace, topology);
        const float d = (points[size_t(m_hand)] - points[size_t(head)]).length();
        if (d > furthest) {
            furthest = d;
            key = frame;
        }
    }
    m_document->selection().setClip(m_clip);
    m_document->selection().chooseKeyPose(key);
    m_view = std::make_unique<PoseEditorView>(*m_workbench);
    m_view->resize(900, 640);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
    settle();
}

void TestPoseEditorDenseRig::cleanup()
{
    m_view.reset();
    m_fixture.reset();
}

std::vector<int> TestPoseEditorDenseRig::fingersOf(int hand) const
{
    return skeleton().children(hand);
}

bool TestPoseEditorDenseRig::below(int joint, int ancestor) const
{
    for (int j = skeleton().joint(joint).parent; j >= 0; j = skeleton().joint(j).parent)
        if (j == ancestor)
            return true;
    return false;
}

void TestPoseEditorDenseRig::settle()
{
    const quint64 frames = m_view->viewport()->framesRendered();
    m_view->viewport()->requestRedraw();
    QTRY_VERIFY(m_view->viewport()->framesRendered() > frames);
}

void TestPoseEditorDenseRig::zoomOnHand(int steps)
{
    for (int step = 0; step < steps; ++step) {
        const QPointF at = m_view->projectedJoint(m_hand);
        QWheelEvent wheel(at, m_view->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(m_view->viewport(), &wheel);
    }
    settle();
}

void TestPoseEditorDenseRig::hoverAt(const QPointF& position)
{
    // The event a mouse moving over the view with no button down sends.
    QMouseEvent move(QEvent::MouseMove, position, m_view->viewport()->mapToGlobal(position), Qt::NoButton, Qt::NoButton,
                     Qt::NoModifier);
    QApplication::sendEvent(m_view->viewport(), &move);
}

void TestPoseEditorDenseRig::sizesFollowTheBones()
{
    // Measured on the scene the view draws: a finger's sphere is a fraction
    // of the wrist's, which is under the elbow's, and finger spheres along a
    // finger stay apart (the ball of merged spheres was the problem).
    PoseEditorScene scene;
    scene.setPose(clip()->motion, clip()->ground, 0, -1);
    const int elbow = skeleton().roleJoint(JointRole::RightElbow);
    const float handRadius = scene.sphereRadius(m_hand);
    QVERIFY(handRadius < scene.sphereRadius(elbow));
    int fingerJoints = 0;
    for (int j = 0; j < skeleton().jointCount(); ++j) {
        const int parent = skeleton().joint(j).parent;
        if (parent < 0 || parent == m_hand || !below(j, m_hand))
            continue;
        ++fingerJoints;
        const float gap = (scene.pointPosition(j) - scene.pointPosition(parent)).length();
        QVERIFY2(scene.sphereRadius(j) + scene.sphereRadius(parent) < gap, skeleton().joint(j).name.c_str());
        QVERIFY(scene.sphereRadius(j) < handRadius);
        // A finger's rings hug the finger; the arm's are larger.
        QVERIFY(scene.naturalRingRadius(parent) <
                scene.naturalRingRadius(skeleton().roleJoint(JointRole::RightShoulder)));
    }
    QVERIFY(fingerJoints >= 8);
    // The hips' rings do not reach the chest: smaller than the way up to it.
    const int pelvis = skeleton().roleJoint(JointRole::Pelvis), neck = skeleton().roleJoint(JointRole::Neck);
    QVERIFY(scene.naturalRingRadius(pelvis) <
            0.6f * (scene.pointPosition(neck) - scene.pointPosition(pelvis)).length());
}

void TestPoseEditorDenseRig::hoverNamesTheJoint()
{
    zoomOnHand();
    const QPointF wrist = m_view->projectedJoint(m_hand);
    QVERIFY(m_view->viewport()->rect().contains(wrist.toPoint()));
    hoverAt(wrist);
    QCOMPARE(m_view->hoverJoint(), m_hand);
    QVERIFY(m_view->hoverLabel()->isVisible());
    const QString handName = QString::fromStdString(skeleton().joint(m_hand).name);
    QCOMPARE(m_view->hoverLabel()->text(), handName);
    QVERIFY(handName.contains(QStringLiteral("Hand"), Qt::CaseInsensitive));
    // Each finger's tip joint (the deepest, smallest) names itself.
    int named = 0;
    for (int base : fingersOf(m_hand)) {
        int tip = base;
        while (!skeleton().children(tip).empty())
            tip = skeleton().children(tip).front();
        const QPointF at = m_view->projectedJoint(tip);
        // Only where the finger is apart from the others on screen.
        bool apart = true;
        for (int j = 0; j < skeleton().jointCount(); ++j)
            if (j != tip && distance(m_view->projectedJoint(j), at) < 6.0)
                apart = false;
        if (!apart)
            continue;
        hoverAt(at);
        QCOMPARE(m_view->hoverJoint(), tip);
        QCOMPARE(m_view->hoverLabel()->text(), QString::fromStdString(skeleton().joint(tip).name));
        ++named;
    }
    QVERIFY2(named >= 3, qPrintable(QString::number(named)));
    // Leaving the view clears it.
    QEvent leave(QEvent::Leave);
    QApplication::sendEvent(m_view->viewport(), &leave);
    QCOMPARE(m_view->hoverJoint(), -1);
    QVERIFY(!m_view->hoverLabel()->isVisible());
}

void TestPoseEditorDenseRig::clickNearTheWristPicksTheWrist()
{
    // At the default framing, the hand as the user first sees it: a click on
    // the wrist picks the wrist, not a finger drawn over it.
    QTest::mouseClick(m_view->viewport(), Qt::LeftButton, {}, m_view->projectedJoint(m_hand).toPoint());
    QCOMPARE(m_document->selection().joint(), m_hand);
    m_document->selection().setJoint(-1);

    // A little closer, where the fingers' bases come apart on screen: a click
    // between the wrist and a finger's base, nearer the wrist, picks the
    // wrist; halfway (a tie on distance) the larger joint, the wrist, wins.
    zoomOnHand(6);
    const QPointF wrist = m_view->projectedJoint(m_hand);
    // The distance from `at` to the nearest joint other than those stacked
    // on the wrist.
    auto nearestOther = [&](const QPointF& at) {
        double best = 1e9;
        for (int j = 0; j < skeleton().jointCount(); ++j)
            if (distance(m_view->projectedJoint(j), wrist) > 0.5)
                best = std::min(best, distance(m_view->projectedJoint(j), at));
        return best;
    };
    int tested = 0, ties = 0;
    for (int finger : fingersOf(m_hand)) {
        const QPointF base = m_view->projectedJoint(finger);
        if (distance(base, wrist) < 3.0)
            continue;  // a joint stacked on the wrist: no point between
        // The furthest point along the way that is still nearer the wrist
        // than any other joint (the thumb's base sits between the wrist and
        // the long fingers), and not on top of the wrist.
        for (double t = 0.45; t >= 0.1; t -= 0.05) {
            const QPointF nearer = wrist + t * (base - wrist);
            if (distance(nearer, wrist) >= 6.0 && distance(nearer, wrist) < nearestOther(nearer)) {
                QCOMPARE(m_view->jointAt(nearer), m_hand);
                ++tested;
                break;
            }
        }
        const QPointF halfway = wrist + 0.5 * (base - wrist);
        if (distance(halfway, wrist) <= nearestOther(halfway) + 1e-9 &&
            m_view->projectedJointRadius(m_hand) > m_view->projectedJointRadius(finger)) {
            QCOMPARE(m_view->jointAt(halfway), m_hand);
            ++ties;
        }
    }
    qInfo("wrist against %d finger bases, %d halfway ties", tested, ties);
    QVERIFY2(tested >= 3, qPrintable(QString::number(tested)));
    QVERIFY2(ties >= 1, qPrintable(QString::number(ties)));

    // Zoomed in, a click on a finger's own centre picks the finger.
    zoomOnHand();
    const int finger = skeleton().children(fingersOf(m_hand).front()).front();
    QTest::mouseClick(m_view->viewport(), Qt::LeftButton, {}, m_view->projectedJoint(finger).toPoint());
    QCOMPARE(m_document->selection().joint(), finger);
    // Well away from every joint (and off the figure): nothing.
    QCOMPARE(m_view->jointAt(QPointF(3.0, 3.0)), -1);
}

void TestPoseEditorDenseRig::treeFilterPicksByName()
{
    JointTree* tree = m_view->jointTree();
    QCOMPARE(int(tree->visibleJoints().size()), skeleton().jointCount());
    tree->filterField()->setFocus();
    QTest::keyClicks(tree->filterField(), QStringLiteral("hand"));
    const std::vector<int> visible = tree->visibleJoints();
    std::vector<int> matching;
    for (int j = 0; j < skeleton().jointCount(); ++j)
        if (QString::fromStdString(skeleton().joint(j).name).contains(QStringLiteral("hand"), Qt::CaseInsensitive))
            matching.push_back(j);
    QCOMPARE(int(matching.size()), 2);  // CC_Base_L_Hand, CC_Base_R_Hand
    for (int j : matching)
        QVERIFY(std::find(visible.begin(), visible.end(), j) != visible.end());
    // Whatever else shows is on the way down to a match.
    for (int j : visible) {
        const bool match = std::find(matching.begin(), matching.end(), j) != matching.end();
        const bool ancestor = std::any_of(matching.begin(), matching.end(), [&](int m) { return below(m, j); });
        QVERIFY2(match || ancestor, skeleton().joint(j).name.c_str());
    }
    QVERIFY(int(visible.size()) < skeleton().jointCount() / 3);
    // A click on the right hand's row picks it.
    QTreeWidgetItem* item = tree->item(m_hand);
    QVERIFY(!item->isHidden());
    tree->tree()->scrollToItem(item);
    const QRect row = tree->tree()->visualItemRect(item);
    QVERIFY(row.isValid());
    QTest::mouseClick(tree->tree()->viewport(), Qt::LeftButton, {}, row.center());
    QCOMPARE(m_document->selection().joint(), m_hand);
    QCOMPARE(m_view->limitsEditor()->joint(), m_hand);
    // Clearing the filter shows every joint again, the pick kept.
    tree->filterField()->clear();
    QCOMPARE(int(tree->visibleJoints().size()), skeleton().jointCount());
    QCOMPARE(tree->tree()->currentItem(), item);
}

void TestPoseEditorDenseRig::screenshotHandWithHover()
{
    zoomOnHand();
    const std::vector<int> fingers = fingersOf(m_hand);
    const int finger = skeleton().children(fingers[fingers.size() / 2]).front();
    hoverAt(m_view->projectedJoint(finger));
    QCOMPARE(m_view->hoverJoint(), finger);
    settle();
    QImage image = m_view->grab().toImage();
    {
        QPainter painter(&image);
        const QPoint origin = m_view->viewport()->mapTo(m_view.get(), QPoint(0, 0));
        painter.drawImage(origin, m_view->viewport()->grabFramebuffer());
        painter.drawPixmap(origin + m_view->hoverLabel()->pos(), m_view->hoverLabel()->grab());
    }
    QVERIFY(image.save(artifactPath(QStringLiteral("poseeditor-iclone-hand-hover.png"))));
    // The whole figure at the default framing, hovering the wrist.
    m_view->resetView();
    hoverAt(m_view->projectedJoint(m_hand));
    settle();
    image = m_view->grab().toImage();
    {
        QPainter painter(&image);
        const QPoint origin = m_view->viewport()->mapTo(m_view.get(), QPoint(0, 0));
        painter.drawImage(origin, m_view->viewport()->grabFramebuffer());
        if (m_view->hoverLabel()->isVisible())
            painter.drawPixmap(origin + m_view->hoverLabel()->pos(), m_view->hoverLabel()->grab());
    }
    QVERIFY(image.save(artifactPath(QStringLiteral("poseeditor-iclone-figure-hover.png"))));
}

QTEST_MAIN(TestPoseEditorDenseRig)
#include "test_poseeditordenserig.moc"
