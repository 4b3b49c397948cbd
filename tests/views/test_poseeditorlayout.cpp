// PoseEditorView in the main window's default layout under Xvfb: a 1280 x 800
// QMainWindow whose docks are laid out the way app/kinema/viewdocks.cpp does
// (timeline across the top, pose and curve editor side by side under it, a
// right column), so the widths measured are the ones a user gets.

#include <views/figuregeometry.h>
#include <views/osgviewport.h>
#include <views/poseeditorview.h>
#include <views/workbench.h>

#include <motion/forwardkinematics.h>

#include <document/documentcommand.h>

#include "gltestsupport.h"
#include "testdata.h"
#include "viewfixture.h"

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QMainWindow>
#include <QPainter>
#include <QScrollArea>
#include <QSplitter>
#include <QTest>

#include <QFileInfo>

#include <memory>

using namespace kinema;

namespace {

using kinema::test::artifactPath;
using kinema::test::RecordingHandler;

// A stand-in for a view of another dock: no minimum of its own beyond a small
// one, as the real timeline and curve editor have.
QWidget* filler(const QString& name)
{
    auto* w = new QWidget;
    w->setObjectName(name);
    w->setMinimumSize(60, 60);
    w->setAutoFillBackground(true);
    return w;
}

}  // namespace

class TestPoseEditorLayout : public QObject {
    Q_OBJECT

private slots:
    void init();
    void cleanup();
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }

    void viewGetsMostOfTheDock();
    void extremePosesStayInView_data();
    void extremePosesStayInView();
    void twoWindowsOnA1600Screen();
    void splitterIsTheUsers();
    void screenshotAtDefaultLayout();

private:
    void arrange(int width, int height);
    void settle();
    QImage grabWindow() const;
    // Every joint and end site of the shown pose, on the viewport.
    std::vector<QPointF> projectedPoints() const;

    std::unique_ptr<test::ViewFixture> m_fixture;
    Document* m_document = nullptr;
    Workbench* m_workbench = nullptr;
    RecordingHandler* m_handler = nullptr;
    std::unique_ptr<QMainWindow> m_window;
    PoseEditorView* m_view = nullptr;
    QDockWidget* m_dock = nullptr;
    ClipId m_clip = kNoClip;
};

void TestPoseEditorLayout::init()
{
    m_fixture = std::make_unique<test::ViewFixture>();
    m_document = &m_fixture->document;
    m_workbench = &m_fixture->workbench;
    m_handler = &m_fixture->handler;
    m_clip = m_fixture->addClip("walk_cmu_05_01.bvh", QStringLiteral("walk"));
    m_document->selection().setClip(m_clip);
    m_document->selection().chooseKeyPose(m_document->clip(m_clip)->keyPoses.frames.front());

    arrange(1280, 800);
}

void TestPoseEditorLayout::arrange(int width, int height)
{
    m_window.reset();
    m_window = std::make_unique<QMainWindow>();
    m_window->setDockNestingEnabled(true);
    m_window->setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    m_window->setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    auto dock = [&](const QString& name, QWidget* content) {
        auto* d = new QDockWidget(name, m_window.get());
        d->setObjectName(name);
        d->setWidget(content);
        return d;
    };
    m_view = new PoseEditorView(*m_workbench);
    QDockWidget* timeline = dock(QStringLiteral("timelineDock"), filler(QStringLiteral("timeline")));
    m_dock = dock(QStringLiteral("poseEditorDock"), m_view);
    QDockWidget* curves = dock(QStringLiteral("curveEditorDock"), filler(QStringLiteral("curves")));
    QDockWidget* clips = dock(QStringLiteral("clipListDock"), filler(QStringLiteral("clips")));
    // The arithmetic of ViewDocks::arrangeDefault / applyDefaultSizes.
    m_window->addDockWidget(Qt::TopDockWidgetArea, timeline);
    m_window->addDockWidget(Qt::BottomDockWidgetArea, m_dock);
    m_window->addDockWidget(Qt::BottomDockWidgetArea, curves);
    m_window->splitDockWidget(m_dock, curves, Qt::Horizontal);
    m_window->addDockWidget(Qt::RightDockWidgetArea, clips);
    m_window->resize(width, height);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    const int w = m_window->width(), h = m_window->height();
    const int rightColumn = std::clamp(w * 3 / 10, 260, 380);
    m_window->resizeDocks({clips}, {rightColumn}, Qt::Horizontal);
    m_window->resizeDocks({m_dock, curves}, {(w - rightColumn) * 11 / 20, (w - rightColumn) * 9 / 20}, Qt::Horizontal);
    m_window->resizeDocks({timeline, m_dock}, {h * 9 / 20, h * 11 / 20}, Qt::Vertical);
    QTest::qWait(50);
    settle();
}

void TestPoseEditorLayout::cleanup()
{
    m_window.reset();
    m_view = nullptr;
    m_fixture.reset();
}

void TestPoseEditorLayout::settle()
{
    const quint64 frames = m_view->viewport()->framesRendered();
    m_view->viewport()->requestRedraw();
    QTRY_VERIFY(m_view->viewport()->framesRendered() > frames);
}

QImage TestPoseEditorLayout::grabWindow() const
{
    QImage image = m_window->grab().toImage();
    // QWidget::grab() leaves the GL area to the widget itself: paint its
    // framebuffer in.
    QPainter painter(&image);
    const QPoint origin = m_view->viewport()->mapTo(m_window.get(), QPoint(0, 0));
    painter.drawImage(origin, m_view->viewport()->grabFramebuffer());
    // Widgets over the GL area (the hover name) go on top again.
    for (QWidget* child : m_view->viewport()->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
        if (child->isVisible())
            painter.drawPixmap(origin + child->pos(), child->grab());
    return image;
}

std::vector<QPointF> TestPoseEditorLayout::projectedPoints() const
{
    const Clip* c = m_document->clip(m_clip);
    std::vector<QPointF> out;
    for (int p = 0; p < c->motion.skeleton().pointCount(); ++p)
        out.push_back(m_view->projectedJoint(p));
    return out;
}

void TestPoseEditorLayout::viewGetsMostOfTheDock()
{
    const int dock = m_view->width(), view = m_view->viewport()->width();
    qInfo("1280 x 800: pose editor dock %d px, 3D view %d px (%.0f%%)", dock, view, 100.0 * view / dock);
    QVERIFY(dock > 400);  // the layout is the app's, not a squeezed one
    QVERIFY2(3 * view >= dock, qPrintable(QStringLiteral("view %1 of %2").arg(view).arg(dock)));
    QVERIFY(2 * view >= dock);  // by default, more than the side
    // The side scrolls rather than pushing the view out.
    QVERIFY(m_view->panelArea()->widgetResizable());
}

void TestPoseEditorLayout::extremePosesStayInView_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("pose");
    for (const char* file : {"dance_cmu_05_02.bvh", "armgesture_cmu_02_10_iclone.bvh", "jump_cmu_01_01.bvh"})
        for (const char* pose : {"widest", "raised"})
            QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(QLatin1String(file), QLatin1String(pose))))
                << QString::fromLatin1(file) << QString::fromLatin1(pose);
}

void TestPoseEditorLayout::extremePosesStayInView()
{
    QFETCH(QString, file);
    QFETCH(QString, pose);
    const ClipId id = m_fixture->addClip(file.toUtf8().constData(), file);
    QVERIFY(id != kNoClip);
    const Motion& motion = m_document->clip(id)->motion;
    const Skeleton& skeleton = motion.skeleton();
    // The frame with the hands furthest apart (arms spread: a T-pose or
    // near it) or with a hand highest above the head (an arm raised).
    const int left = skeleton.roleJoint(JointRole::LeftHand), right = skeleton.roleJoint(JointRole::RightHand);
    const int head = skeleton.roleJoint(JointRole::Head);
    QVERIFY(left >= 0 && right >= 0 && head >= 0);
    const figure::SceneSpace space = figure::SceneSpace::forClip(skeleton, m_document->clip(id)->ground);
    const figure::FigureTopology topology = figure::figureTopology(skeleton);
    int best = 0;
    double bestValue = -1e9;
    std::vector<osg::Vec3> points;
    for (int f = 0; f < motion.frameCount(); f += 2) {
        figure::figurePoints(motion, f, space, figure::FigureAlignment::InPlace, topology, points);
        const double value = pose == QLatin1String("widest")
                                 ? (points[left] - points[right]).length()
                                 : std::max(points[left].z(), points[right].z()) - points[head].z();
        if (value > bestValue) {
            bestValue = value;
            best = f;
        }
    }
    qInfo("%s: frame %d (%s %.2f scene units)", qPrintable(file), best,
          pose == QLatin1String("widest") ? "hands apart" : "hand above head", bestValue);
    SelectionModel& selection = m_document->selection();
    selection.setClip(id);
    selection.setCurrentFrame(best);
    QCOMPARE(m_view->shownFrame(), best);
    settle();
    // Every joint and end site inside the view, with a margin.
    const QRectF inside = QRectF(m_view->viewport()->rect()).adjusted(4, 4, -4, -4);
    for (const QPointF& p : projectedPoints())
        QVERIFY2(inside.contains(p), qPrintable(QStringLiteral("point at %1, %2 outside %3 x %4")
                                                    .arg(p.x())
                                                    .arg(p.y())
                                                    .arg(m_view->viewport()->width())
                                                    .arg(m_view->viewport()->height())));
    // Framed, not lost in the distance: the figure spans a good part of the view.
    double top = 1e9, bottom = -1e9;
    for (const QPointF& p : projectedPoints()) {
        top = std::min(top, p.y());
        bottom = std::max(bottom, p.y());
    }
    QVERIFY2(bottom - top > 0.3 * m_view->viewport()->height(), qPrintable(QString::number(bottom - top)));
    const QString name = QStringLiteral("poseeditor-%1-%2.png").arg(QFileInfo(file).completeBaseName(), pose);
    QVERIFY(grabWindow().copy(m_dock->geometry()).save(artifactPath(name)));
}

void TestPoseEditorLayout::twoWindowsOnA1600Screen()
{
    // Half a 1600 px screen each.
    arrange(800, 800);
    const int dock = m_view->width(), view = m_view->viewport()->width();
    qInfo("800 x 800: pose editor dock %d px, 3D view %d px; pose editor minimum %d px", dock, view,
          m_view->minimumSizeHint().width());
    QVERIFY(m_view->minimumSizeHint().width() <= 290);
    QVERIFY(m_window->minimumSizeHint().width() <= 800);
    QVERIFY2(3 * view >= dock, qPrintable(QStringLiteral("view %1 of %2").arg(view).arg(dock)));
    // Still editable: pick a joint, the angle fields are there to type in.
    const Clip* c = m_document->clip(m_clip);
    m_document->selection().setJoint(c->motion.skeleton().roleJoint(JointRole::RightElbow));
    QVERIFY(m_view->isEditable());
    QDoubleSpinBox* field = m_view->angleField(0);
    QVERIFY(field->isEnabled());
    m_view->panelArea()->ensureWidgetVisible(field);
    QVERIFY(field->visibleRegion().boundingRect().width() >= 40);
    const QPoint at = field->mapTo(m_view->panelArea()->viewport(), QPoint(0, 0));
    QVERIFY(at.x() >= 0 && at.x() < m_view->panelArea()->viewport()->width());
    // The panel lays itself out again for the joint's longer texts.
    QTest::qWait(20);
    settle();
    QVERIFY(field->height() >= field->minimumSizeHint().height());
    QVERIFY(m_view->panelArea()->widget()->width() <= m_view->panelArea()->viewport()->width());
    QVERIFY(grabWindow().save(artifactPath(QStringLiteral("poseeditor-800x800.png"))));
}

void TestPoseEditorLayout::splitterIsTheUsers()
{
    // Once the user drags the handle, a resize keeps the split's side width.
    QSplitter* splitter = m_view->splitter();
    const QList<int> before = splitter->sizes();
    QSplitterHandle* handle = splitter->handle(1);
    const QPoint from = handle->rect().center();
    QTest::mousePress(handle, Qt::LeftButton, {}, from);
    QTest::mouseMove(handle, from - QPoint(60, 0));
    QTest::mouseRelease(handle, Qt::LeftButton, {}, from - QPoint(60, 0));
    const QList<int> dragged = splitter->sizes();
    QVERIFY2(dragged[0] < before[0] - 30, qPrintable(QStringLiteral("%1 -> %2").arg(before[0]).arg(dragged[0])));
    m_dock->setFloating(true);
    m_dock->resize(m_dock->width() + 100, m_dock->height());
    QTest::qWait(50);
    QCOMPARE(splitter->sizes()[1], dragged[1]);
}

void TestPoseEditorLayout::screenshotAtDefaultLayout()
{
    m_document->selection().setJoint(m_document->clip(m_clip)->motion.skeleton().roleJoint(JointRole::RightShoulder));
    settle();
    qInfo("dock %d px wide, view %d px wide", m_dock->width(), m_view->viewport()->width());
    QVERIFY(grabWindow().save(artifactPath(QStringLiteral("poseeditor-1280x800.png"))));
}

QTEST_MAIN(TestPoseEditorLayout)
#include "test_poseeditorlayout.moc"
