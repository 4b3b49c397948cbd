#include "viewdocks.h"

#include "cliplist.h"

#include <views/techniquepanel.h>
#include <views/workbench.h>

#if __has_include(<views/timelineview.h>)
#include <views/timelineview.h>
#define KINEMA_HAVE_TIMELINE 1
#endif
#if __has_include(<views/poseeditorview.h>)
#include <views/poseeditorview.h>
#define KINEMA_HAVE_POSEEDITOR 1
#endif
#if __has_include(<views/curveeditorview.h>)
#include <views/curveeditorview.h>
#define KINEMA_HAVE_CURVEEDITOR 1
#endif

#if __has_include(<views/posetreegraphview.h>)
#include <views/posetreegraphview.h>
#define KINEMA_HAVE_POSETREEGRAPH 1
#endif
#if __has_include(<views/controlspaceview.h>)
#include <views/controlspaceview.h>
#define KINEMA_HAVE_CONTROLSPACE 1
#endif

#include <QDockWidget>
#include <QMainWindow>
#include <QUndoView>

namespace kinema {

namespace {
const QString kTimeline = QStringLiteral("timeline");
const QString kPoseEditor = QStringLiteral("poseEditor");
const QString kCurveEditor = QStringLiteral("curveEditor");
const QString kPoseTree = QStringLiteral("poseTree");
const QString kControlSpace = QStringLiteral("controlSpace");
}  // namespace

ViewDocks::ViewDocks(QMainWindow& window, Workbench& workbench, const std::vector<PanelPlugin>& panels)
    : m_window(window)
{
    window.setDockNestingEnabled(true);
    window.setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks | QMainWindow::AllowTabbedDocks |
                          QMainWindow::GroupedDragging);
    {
        // Every view is a dock, but QMainWindow shares space well only around
        // a central widget: without one each relayout nudged the docks (the
        // right column grew ~20 px a launch) and extra width went to the side
        // panels. A central widget of no height and any width makes the
        // column of the timeline, pose and curve editors the one that grows.
        auto* centre = new QWidget(&window);
        centre->setObjectName(QStringLiteral("centralSpacer"));
        centre->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        centre->setMaximumHeight(0);
        window.setCentralWidget(centre);
    }
    window.setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    window.setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

#ifdef KINEMA_HAVE_TIMELINE
    addView<TimelineView>(kTimeline, tr("3D Timeline"), workbench);
#endif
#ifdef KINEMA_HAVE_POSEEDITOR
    addView<PoseEditorView>(kPoseEditor, tr("Pose Editor"), workbench);
#endif
#ifdef KINEMA_HAVE_CURVEEDITOR
    addView<CurveEditorView>(kCurveEditor, tr("Curve Editor"), workbench);
#endif
#ifdef KINEMA_HAVE_POSETREEGRAPH
    addView<PoseTreeGraphView>(kPoseTree, tr("Pose Tree"), workbench);
#endif
#ifdef KINEMA_HAVE_CONTROLSPACE
    addView<ControlSpaceView>(kControlSpace, tr("Control Space"), workbench);
#endif

    for (const PanelPlugin& panel : panels) {
        QWidget* content = panel.provider->createPanel(workbench, nullptr);
        if (!content)
            continue;
        QDockWidget* dock = addDock(QStringLiteral("panelDock.") + panel.id, panel.provider->panelTitle(), content);
        if (content->objectName().isEmpty())
            content->setObjectName(QStringLiteral("panel.") + panel.id);
        m_panelDocks << dock;
    }

    auto* clips = new ClipList(workbench.document());
    addDock(QStringLiteral("clipListDock"), tr("Clips"), clips);

    auto* undo = new QUndoView(&workbench.document().undoStack());
    undo->setObjectName(QStringLiteral("undoView"));
    undo->setEmptyLabel(tr("<Opened>"));
    addDock(QStringLiteral("undoHistoryDock"), tr("Undo History"), undo);

    arrangeDefault();
}

QDockWidget* ViewDocks::addDock(const QString& name, const QString& title, QWidget* content)
{
    auto* dock = new QDockWidget(title, &m_window);
    dock->setObjectName(name);
    dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                      QDockWidget::DockWidgetFloatable);
    dock->setWidget(content);
    m_docks << dock;
    return dock;
}

template <typename View> void ViewDocks::addView(const QString& key, const QString& title, Workbench& workbench)
{
    auto* view = new View(workbench, nullptr);
    if (view->objectName().isEmpty())
        view->setObjectName(key + QStringLiteral("View"));
    ViewEntry entry;
    entry.key = key;
    entry.dock = addDock(key + QStringLiteral("Dock"), title, view);
    entry.save = [view] { return view->saveViewState(); };
    entry.restore = [view](const QCborMap& state) { view->restoreViewState(state); };
    m_views.push_back(std::move(entry));
}

QDockWidget* ViewDocks::dock(const QString& objectName) const
{
    for (QDockWidget* d : m_docks) {
        if (d->objectName() == objectName)
            return d;
    }
    return nullptr;
}

QCborMap ViewDocks::saveViewStates() const
{
    QCborMap states;
    for (const ViewEntry& view : m_views)
        states.insert(view.key, view.save());
    return states;
}

void ViewDocks::restoreViewStates(const QCborMap& states)
{
    for (const ViewEntry& view : m_views) {
        const QCborValue state = states.value(view.key);
        if (state.isMap())
            view.restore(state.toMap());
    }
}

void ViewDocks::arrangeDefault()
{
    // Timeline across the top, pose editor and curve editor side by side
    // under it, panels, clips and history in a column on the right.
    QDockWidget* timeline = dock(kTimeline + QStringLiteral("Dock"));
    QDockWidget* poseEditor = dock(kPoseEditor + QStringLiteral("Dock"));
    QDockWidget* curveEditor = dock(kCurveEditor + QStringLiteral("Dock"));
    QDockWidget* clips = dock(QStringLiteral("clipListDock"));
    QDockWidget* undo = dock(QStringLiteral("undoHistoryDock"));
    QDockWidget* poseTree = dock(kPoseTree + QStringLiteral("Dock"));
    QDockWidget* controlSpace = dock(kControlSpace + QStringLiteral("Dock"));

    for (QDockWidget* d : m_docks) {
        d->setFloating(false);
        d->show();
    }
    if (timeline)
        m_window.addDockWidget(Qt::TopDockWidgetArea, timeline);
    if (poseEditor)
        m_window.addDockWidget(Qt::BottomDockWidgetArea, poseEditor);
    if (curveEditor) {
        m_window.addDockWidget(Qt::BottomDockWidgetArea, curveEditor);
        if (poseEditor)
            m_window.splitDockWidget(poseEditor, curveEditor, Qt::Horizontal);
    }
    // The pose tree wing shares the places of the pose and curve editors, a
    // tab away: a supervisor working on hierarchies brings it forward, an
    // animator on a clip never has it in the way.
    if (poseTree) {
        m_window.addDockWidget(Qt::BottomDockWidgetArea, poseTree);
        if (curveEditor)
            m_window.tabifyDockWidget(curveEditor, poseTree);
    }
    if (controlSpace) {
        m_window.addDockWidget(Qt::BottomDockWidgetArea, controlSpace);
        if (poseEditor)
            m_window.tabifyDockWidget(poseEditor, controlSpace);
    }
    if (poseEditor)
        poseEditor->raise();
    if (curveEditor)
        curveEditor->raise();
    // Until a tree is open they stay out of the way (PoseTreeFiles shows
    // them when one is); hidden, they take no room from the others.
    for (QDockWidget* d : {poseTree, controlSpace})
        if (d)
            d->hide();
    QDockWidget* rightTop = nullptr;
    for (QDockWidget* panel : m_panelDocks) {
        m_window.addDockWidget(Qt::RightDockWidgetArea, panel);
        if (rightTop)
            m_window.tabifyDockWidget(rightTop, panel);
        else
            rightTop = panel;
    }
    m_window.addDockWidget(Qt::RightDockWidgetArea, clips);
    m_window.addDockWidget(Qt::RightDockWidgetArea, undo);
    if (rightTop)
        rightTop->raise();

    applyDefaultSizes();
}

void ViewDocks::applyDefaultSizes()
{
    // Only meaningful once the window has its size: resizeDocks shares out
    // the space the window has now.
    QDockWidget* timeline = dock(kTimeline + QStringLiteral("Dock"));
    QDockWidget* poseEditor = dock(kPoseEditor + QStringLiteral("Dock"));
    QDockWidget* curveEditor = dock(kCurveEditor + QStringLiteral("Dock"));
    QDockWidget* clips = dock(QStringLiteral("clipListDock"));
    const int width = m_window.width();
    const int height = m_window.height();
    const int rightColumn = std::clamp(width * 3 / 10, 260, 380);
    m_window.resizeDocks({clips}, {rightColumn}, Qt::Horizontal);
    if (poseEditor && curveEditor)
        m_window.resizeDocks({poseEditor, curveEditor},
                             {(width - rightColumn) * 11 / 20, (width - rightColumn) * 9 / 20}, Qt::Horizontal);
    if (timeline && poseEditor)
        m_window.resizeDocks({timeline, poseEditor}, {height * 9 / 20, height * 11 / 20}, Qt::Vertical);
}

}  // namespace kinema
