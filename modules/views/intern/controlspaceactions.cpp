// ControlSpaceView's tool bar and the edits it runs: targets added at the
// cursor (from the current frame or a child node), the suggested location
// (Spatial pose trees, §3.1) and the view selection (§3.3), each as
// "posetree" operations through the registry, so they are undone and
// recorded like every other edit.

#include "../controlspaceview.h"
#include "../orbitcamera.h"
#include "../workbench.h"
#include "controlspacepose.h"
#include "controlspacescene.h"

#include <document/document.h>
#include <posetree/motionembedding.h>
#include <synthesis/viewselection.h>

#include <QAction>
#include <QLabel>
#include <QMenu>
#include <QToolBar>
#include <QToolButton>

#include <cmath>
#include <stdexcept>

namespace kinema {

void ControlSpaceView::buildToolBar()
{
    m_toolBar = new QToolBar(this);
    m_toolBar->setObjectName(QStringLiteral("controlSpaceToolBar"));
    m_toolBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_toolBar->setAutoFillBackground(true);
    m_toolBar->setMovable(false);
    m_toolBar->setFloatable(false);
    // Shortcuts act while the view has the focus, not across the window.
    auto add = [&](Action which, const QString& text, const QString& tip, bool checkable) {
        auto* a = new QAction(text, this);
        a->setToolTip(tip);
        a->setCheckable(checkable);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        m_actions.resize(std::max(m_actions.size(), size_t(which) + 1));
        m_actions[size_t(which)] = a;
        addAction(a);
        return a;
    };
    QAction* play =
        add(Action::Play, tr("Play"), tr("Play the node's cursor path at the tree's frame rate (Space)"), true);
    play->setShortcut(Qt::Key_Space);
    add(Action::Record, tr("Record"),
        tr("While on, dragging the cursor records it; on release it becomes the node's cursor path"), true);
    add(Action::Lamp, tr("LAMP"),
        tr("While on, dragging a marker moves the others as LAMP maps them (Spatial keyframes with mocap, "
           "§III.B)"),
        true);
    add(Action::AlwaysShowPoses, tr("Poses"), tr("Show every target's pose on its marker (off: on hover)"), true);
    QAction* addTarget = add(Action::AddTarget, tr("Add Target"),
                             tr("A target at the cursor with the current frame of the selected clip"), false);
    QAction* addKeyPose =
        add(Action::AddKeyPoseTarget, tr("Add Key Pose"),
            tr("A target at the cursor with the key pose the pose editor shows (chosen on the timeline)"), false);
    QAction* child = add(Action::AddChildTarget, tr("Add Child"),
                         tr("A target at the cursor fed by a child node that feeds none yet"), false);
    QAction* suggest =
        add(Action::SuggestLocation, tr("Suggest"),
            tr("Where the current frame's pose changes the space least (shown as a ghost marker)"), false);
    QAction* accept =
        add(Action::AcceptSuggestion, tr("Accept"), tr("Add the current frame's pose at the ghost marker"), false);
    QAction* best = add(Action::BestView, tr("Best View"),
                        tr("Rearrange a 3D node's targets so this view shows as much of their spread as possible "
                           "(Spatial pose trees, §3.3); the cursor paths stay"),
                        false);
    QAction* frame = add(Action::FrameAll, tr("Frame All"), tr("Show every marker and path (F)"), false);
    frame->setShortcut(Qt::Key_F);

    for (Action a : {Action::Play, Action::Record, Action::Lamp, Action::AlwaysShowPoses})
        m_toolBar->addAction(action(a));
    m_toolBar->addSeparator();
    m_toolBar->addAction(addTarget);
    m_toolBar->addAction(addKeyPose);
    auto* childMenu = new QMenu(this);
    child->setMenu(childMenu);
    m_toolBar->addAction(child);
    m_childButton = qobject_cast<QToolButton*>(m_toolBar->widgetForAction(child));
    if (m_childButton)
        m_childButton->setPopupMode(QToolButton::InstantPopup);
    m_toolBar->addAction(suggest);
    m_toolBar->addAction(accept);
    m_toolBar->addSeparator();
    m_toolBar->addAction(best);
    m_toolBar->addAction(frame);

    connect(play, &QAction::toggled, this, &ControlSpaceView::setPlaying);
    connect(action(Action::Record), &QAction::toggled, this, [this] { updateStatus(); });
    connect(action(Action::AlwaysShowPoses), &QAction::toggled, this, [this] {
        rebuildTargetFigures();
        updateHover(m_hovered);
    });
    connect(addTarget, &QAction::triggered, this, &ControlSpaceView::addTargetFromCurrentFrame);
    connect(addKeyPose, &QAction::triggered, this, &ControlSpaceView::addTargetFromChosenKeyPose);
    connect(childMenu, &QMenu::aboutToShow, this, [this, childMenu] { fillChildMenu(childMenu); });
    connect(suggest, &QAction::triggered, this, &ControlSpaceView::suggestLocation);
    connect(accept, &QAction::triggered, this, &ControlSpaceView::acceptSuggestion);
    connect(best, &QAction::triggered, this, [this] { bestView(1); });
    connect(frame, &QAction::triggered, this, &ControlSpaceView::frameAll);
    buildMotionTools();
}

QAction* ControlSpaceView::action(Action which) const
{
    return size_t(which) < m_actions.size() ? m_actions[size_t(which)] : nullptr;
}

void ControlSpaceView::updateActions()
{
    const PoseTreeNode* n = node();
    const Document& document = m_workbench.document();
    const bool clip = document.clip(document.selection().clip()) != nullptr;
    action(Action::Play)->setEnabled(n && n->cursor.keyCount() >= 2);
    action(Action::Record)->setEnabled(n != nullptr);
    action(Action::Lamp)->setEnabled(n != nullptr);
    action(Action::AlwaysShowPoses)->setEnabled(n != nullptr);
    action(Action::AddTarget)->setEnabled(n && clip);
    const Clip* selected = document.clip(document.selection().clip());
    const int chosen = document.selection().chosenKeyFrame();
    action(Action::AddKeyPoseTarget)
        ->setEnabled(n && selected && chosen >= 0 && chosen < selected->motion.frameCount());
    action(Action::AddChildTarget)->setEnabled(n && !freeChildren().empty());
    action(Action::SuggestLocation)->setEnabled(n && clip && !n->targets.empty());
    action(Action::AcceptSuggestion)->setEnabled(n && m_suggestion.has_value());
    action(Action::BestView)->setEnabled(n && m_dims == 3 && n->targets.size() >= 2);
    action(Action::FrameAll)->setEnabled(n != nullptr);
    updateMotionActions(n, clip);
}

bool ControlSpaceView::isLampOn() const
{
    return action(Action::Lamp)->isChecked();
}

void ControlSpaceView::setLampOn(bool on)
{
    action(Action::Lamp)->setChecked(on);
}

bool ControlSpaceView::isRecording() const
{
    return action(Action::Record)->isChecked();
}

void ControlSpaceView::setRecording(bool on)
{
    action(Action::Record)->setChecked(on);
}

bool ControlSpaceView::alwaysShowsTargetPoses() const
{
    return action(Action::AlwaysShowPoses)->isChecked();
}

void ControlSpaceView::setAlwaysShowTargetPoses(bool on)
{
    action(Action::AlwaysShowPoses)->setChecked(on);
}

void ControlSpaceView::fillChildMenu(QMenu* menu)
{
    menu->clear();
    const SpatialPoseTree* t = tree();
    for (PoseTreeNodeId c : freeChildren()) {
        const PoseTreeNode* n = t ? t->node(c) : nullptr;
        QAction* item = menu->addAction(n ? QString::fromStdString(n->name) : QString::number(c));
        connect(item, &QAction::triggered, this, [this, c] { addTargetFromChild(c); });
    }
}

void ControlSpaceView::showContextMenu(const QPoint& position)
{
    QMenu menu(this);
    for (Action a : {Action::Play, Action::Record, Action::Lamp, Action::AlwaysShowPoses})
        menu.addAction(action(a));
    menu.addSeparator();
    for (Action a : {Action::AddTarget, Action::AddKeyPoseTarget, Action::SuggestLocation, Action::AcceptSuggestion})
        menu.addAction(action(a));
    QMenu* children = menu.addMenu(tr("Add Target from Child"));
    fillChildMenu(children);
    children->setEnabled(!children->isEmpty());
    menu.addSeparator();
    menu.addAction(action(Action::BestView));
    menu.addAction(action(Action::FrameAll));
    menu.addSeparator();
    for (Action a : {Action::EditMotion, Action::BlendBranches, Action::DeleteBranch, Action::BakeToClip})
        menu.addAction(action(a));
    menu.setToolTipsVisible(true);  // a disabled entry says why
    menu.exec(mapToGlobal(position));
}

// --- operations ---

QJsonObject ControlSpaceView::operation(const char* action) const
{
    return QJsonObject{{QStringLiteral("technique"), QStringLiteral("posetree")},
                       {QStringLiteral("action"), QString::fromLatin1(action)},
                       {QStringLiteral("tree"), m_tree},
                       {QStringLiteral("node"), m_node}};
}

QJsonArray ControlSpaceView::position(const Eigen::Vector3d& at) const
{
    QJsonArray a{at.x(), at.y()};
    if (m_dims == 3)
        a.append(at.z());
    return a;
}

bool ControlSpaceView::runOperation(const QJsonObject& operation)
{
    const RunResult result = m_workbench.registry().runOperation(m_workbench.document(), kNoClip, operation);
    if (!result.ok) {
        m_status->setText(result.message);
        m_status->adjustSize();
        emit m_workbench.operationFailed(result.message);
    }
    return result.ok;
}

std::optional<QJsonObject> ControlSpaceView::currentFramePose()
{
    return clipFramePose(m_workbench.document().selection().currentFrame());
}

std::optional<QJsonObject> ControlSpaceView::clipFramePose(int wanted)
{
    const Document& document = m_workbench.document();
    const Clip* clip = document.clip(document.selection().clip());
    const SpatialPoseTree* t = tree();
    if (!clip || !t || clip->motion.frameCount() == 0) {
        emit m_workbench.operationFailed(tr("Select a clip: the new target takes its current frame."));
        return std::nullopt;
    }
    const Skeleton& skeleton = t->skeleton();
    if (clip->motion.jointCount() != skeleton.jointCount() ||
        clip->motion.skeleton().translatedJointCount() != skeleton.translatedJointCount()) {
        emit m_workbench.operationFailed(tr("Clip \"%1\" has %2 joints; the tree's skeleton has %3.")
                                             .arg(clip->name)
                                             .arg(clip->motion.jointCount())
                                             .arg(skeleton.jointCount()));
        return std::nullopt;
    }
    const int frame = std::clamp(wanted, 0, clip->motion.frameCount() - 1);
    return m_frames->poseParameter(*clip, frame, documentTree()->filePath);
}

void ControlSpaceView::addTargetAt(const Eigen::Vector3d& at, const QString& source, const QJsonValue& value)
{
    QJsonObject op = operation("add-target");
    op[QStringLiteral("at")] = position(at);
    op[source] = value;
    if (runOperation(op))
        m_workbench.document().selection().setTarget(int(node()->targets.size()) - 1);
}

void ControlSpaceView::addTargetFromCurrentFrame()
{
    if (!node())
        return;
    if (const std::optional<QJsonObject> pose = currentFramePose())
        addTargetAt(m_cursor, QStringLiteral("pose"), *pose);
}

void ControlSpaceView::addTargetFromChosenKeyPose()
{
    const int chosen = m_workbench.document().selection().chosenKeyFrame();
    if (!node() || chosen < 0)
        return;
    if (const std::optional<QJsonObject> pose = clipFramePose(chosen))
        addTargetAt(m_cursor, QStringLiteral("pose"), *pose);
}

void ControlSpaceView::addTargetFromChild(PoseTreeNodeId child)
{
    if (node())
        addTargetAt(m_cursor, QStringLiteral("child"), child);
}

void ControlSpaceView::suggestLocation()
{
    const PoseTreeNode* n = node();
    if (!n)
        return;
    const std::optional<QJsonObject> parameter = currentFramePose();
    if (!parameter)
        return;
    const Document& document = m_workbench.document();
    const Clip& clip = *document.clip(document.selection().clip());
    const int frame = std::clamp(document.selection().currentFrame(), 0, clip.motion.frameCount() - 1);
    const LocationSuggestion found = kinema::suggestLocation(*tree(), m_node, clip.motion.pose(frame), m_time);
    Eigen::Vector3d at = found.at;
    if (m_dims == 2)
        at.z() = 0.0;
    m_suggestion = at;
    m_suggestionPose = parameter;
    m_scene->setGhost(osg::Vec3(float(at.x()), float(at.y()), float(at.z())));
    m_status->setText(tr("Suggested location (%1, %2%3): the pose's distance there is %4% of the height")
                          .arg(at.x(), 0, 'g', 4)
                          .arg(at.y(), 0, 'g', 4)
                          .arg(m_dims == 3 ? QStringLiteral(", %1").arg(at.z(), 0, 'g', 4) : QString())
                          .arg(found.error, 0, 'f', 2));
    m_status->adjustSize();
    updateActions();
    requestRedraw();
}

void ControlSpaceView::acceptSuggestion()
{
    if (!node() || !m_suggestion || !m_suggestionPose)
        return;
    const Eigen::Vector3d at = *m_suggestion;
    const QJsonObject pose = *m_suggestionPose;
    clearSuggestion();
    addTargetAt(at, QStringLiteral("pose"), pose);
}

void ControlSpaceView::clearSuggestion()
{
    m_suggestion.reset();
    m_suggestionPose.reset();
    m_scene->setGhost(std::nullopt);
    updateActions();
    requestRedraw();
}

void ControlSpaceView::bestView(int clusters)
{
    const PoseTreeNode* n = node();
    if (!n || m_dims != 3 || n->targets.size() < 2)
        return;
    const int count = int(n->targets.size());
    Eigen::MatrixXd positions(3, count);
    for (int i = 0; i < count; ++i)
        positions.col(i) = n->targets[size_t(i)].at;
    // The image plane through the orbit centre, as large as the view shows there.
    ViewFrame view;
    const osg::Vec3d centre = m_orbit->centre, right = m_orbit->right(), up = m_orbit->up();
    view.center = Eigen::Vector3d(centre.x(), centre.y(), centre.z());
    view.right = Eigen::Vector3d(right.x(), right.y(), right.z());
    view.up = Eigen::Vector3d(up.x(), up.y(), up.z());
    view.height = 2.0 * m_orbit->distance * std::tan(m_orbit->fovy * M_PI / 360.0);
    view.width = view.height * double(std::max(1, width())) / double(std::max(1, height()));
    ViewSelectionOptions options;
    options.clusters = std::max(1, clusters);
    Eigen::MatrixXd placed;
    try {
        placed = selectViewLayout(positions, view, options).positions;
    } catch (const std::invalid_argument& e) {
        emit m_workbench.operationFailed(tr("Best view: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    std::vector<int> moved;
    for (int i = 0; i < count; ++i)
        if (placed.col(i) != positions.col(i))
            moved.push_back(i);
    if (moved.empty())
        return;
    // One undo step of one move per target (the technique moves one target
    // an operation); the view is refreshed once, after the last.
    QUndoStack& stack = m_workbench.document().undoStack();
    stack.beginMacro(tr("Best View of \"%1\"").arg(QString::fromStdString(n->name)));
    m_bulkEdit = true;
    bool ok = true;
    for (int i : moved) {
        QJsonObject op = operation("move-target");
        op[QStringLiteral("target")] = i;
        op[QStringLiteral("to")] = position(placed.col(i));
        if (!(ok = runOperation(op)))
            break;
    }
    m_bulkEdit = false;
    stack.endMacro();
    if (!ok)
        stack.undo();  // all or nothing: the macro is on the stack, however far it got
    rebuildAll();
}

}  // namespace kinema
