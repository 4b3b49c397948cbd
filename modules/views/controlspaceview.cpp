#include "controlspaceview.h"

#include "figuregeometry.h"
#include "intern/controlspacebranches.h"
#include "intern/controlspacecamera.h"
#include "intern/controlspacedrag.h"
#include "intern/controlspacepose.h"
#include "intern/controlspacescene.h"
#include "orbitcamera.h"
#include "workbench.h"

#include <document/document.h>
#include <motion/forwardkinematics.h>

#include <QAction>
#include <QLabel>
#include <QMenu>
#include <QResizeEvent>
#include <QToolBar>
#include <QToolButton>

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

constexpr double kFrameMargin = 0.08;
constexpr int kPathSamplesPerKey = 8;
constexpr int kMinPathSamples = 64;
constexpr int kMaxPathSamples = 4000;
constexpr double kDefaultElevation = 0.45;  // radians: a 3D space seen from a little above
constexpr int kInsetMargin = 8;             // logical pixels between the inset and the view's edges

osg::Vec3 toScene(const Eigen::Vector3d& at, int dims)
{
    return osg::Vec3(float(at.x()), float(at.y()), dims == 3 ? float(at.z()) : 0.0f);
}

void expand(osg::BoundingBox& box, const Eigen::Vector3d& at, int dims)
{
    if (at.allFinite())
        box.expandBy(toScene(at, dims));
}

}  // namespace

struct ControlSpaceView::Space {
    figure::SceneSpace scene;
    PoseTreeId tree = kNoPoseTree;
    const Motion* from = nullptr;  // the tree clip whose ground placed it; null: Y up
    int pointCount = -1;
    bool placed = false;
    osg::BoundingBox paths;  // the drawn paths, for frameAll
};

ControlSpaceView::ControlSpaceView(Workbench& workbench, QWidget* parent)
    : OsgViewport(parent), m_workbench(workbench), m_scene(std::make_unique<ControlSpaceScene>()),
      m_orbit(std::make_unique<OrbitCamera>()), m_topDown(std::make_unique<TopDownCamera>()),
      m_frames(std::make_unique<ClipFrameSource>()), m_space(std::make_unique<Space>()),
      m_motion(std::make_unique<MotionTools>())
{
    setObjectName(QStringLiteral("controlSpaceView"));
    setMouseTracking(true);  // hovering a marker shows its pose
    setCursor(Qt::CrossCursor);
    osg::Camera* camera = viewer()->getCamera();
    camera->setClearColor(figure::colour::kBackground);
    // Markers and keys are points, whose bounds have no size: small feature
    // culling would drop a lone one.
    camera->setCullingMode(camera->getCullingMode() & ~osg::CullSettings::SMALL_FEATURE_CULLING);
    m_scene->inset()->setCullingMode(m_scene->inset()->getCullingMode() & ~osg::CullSettings::SMALL_FEATURE_CULLING);
    sceneRoot()->addChild(m_scene->space());
    sceneRoot()->addChild(m_scene->inset());
    m_orbit->elevation = kDefaultElevation;

    buildToolBar();
    m_hint = new QLabel(tr("Select a node of a pose tree to see its control space."), this);
    m_hint->setObjectName(QStringLiteral("controlSpaceHint"));
    m_hint->setAlignment(Qt::AlignCenter);
    m_hint->setWordWrap(true);
    m_hint->setAttribute(Qt::WA_TransparentForMouseEvents);
    m_hint->setStyleSheet(QStringLiteral("color: #9aa0a8; background: transparent;"));
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("controlSpaceStatus"));
    m_status->setAttribute(Qt::WA_TransparentForMouseEvents);
    m_status->setStyleSheet(QStringLiteral("color: #c8ccd2; background: rgba(20, 22, 26, 170); padding: 2px 5px;"));

    m_playTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_playTimer, &QTimer::timeout, this, &ControlSpaceView::stepPlayback);
    m_recordTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_recordTimer, &QTimer::timeout, this, [this] { recordSample(false); });

    Document& document = m_workbench.document();
    connect(&document, &Document::changed, this, &ControlSpaceView::onDocumentChanged);
    SelectionModel& selection = document.selection();
    connect(&selection, &SelectionModel::treeChanged, this, &ControlSpaceView::showSelection);
    connect(&selection, &SelectionModel::nodeSelectionChanged, this, &ControlSpaceView::showSelection);
    connect(&selection, &SelectionModel::targetChanged, this, &ControlSpaceView::updateHighlights);
    connect(&selection, &SelectionModel::currentFrameChanged, this, &ControlSpaceView::onCurrentFrameChanged);
    connect(&selection, &SelectionModel::clipChanged, this, &ControlSpaceView::updateActions);
    connect(&selection, &SelectionModel::keyPoseSelectionChanged, this, &ControlSpaceView::updateActions);
    connect(&selection, &SelectionModel::nodeCursorChanged, this, &ControlSpaceView::followSharedCursor);
    showSelection();
    if (!node())
        rebuildAll();  // the empty state: nothing shown, the actions off
}

ControlSpaceView::~ControlSpaceView()
{
    m_playTimer.stop();
    m_recordTimer.stop();
}

const DocumentTree* ControlSpaceView::documentTree() const
{
    return m_workbench.document().tree(m_tree);
}

const SpatialPoseTree* ControlSpaceView::tree() const
{
    const DocumentTree* t = documentTree();
    return t ? &t->tree : nullptr;
}

const PoseTreeNode* ControlSpaceView::node() const
{
    const SpatialPoseTree* t = tree();
    return t ? t->node(m_node) : nullptr;
}

int ControlSpaceView::markerCount() const
{
    return m_scene->markerCount();
}

int ControlSpaceView::markerUpdates() const
{
    return m_scene->markerUpdates();
}

int ControlSpaceView::markerRebuilds() const
{
    return m_scene->markerRebuilds();
}

int ControlSpaceView::targetFigureCount() const
{
    return m_scene->targetFigureCount() + (m_scene->hoverFigureShown() ? 1 : 0);
}

int ControlSpaceView::branchPathCount() const
{
    return m_scene->branchPathCount();
}

std::span<const osg::Vec3> ControlSpaceView::figurePoints() const
{
    return m_scene->characterPoints();
}

std::vector<PoseTreeNodeId> ControlSpaceView::freeChildren() const
{
    std::vector<PoseTreeNodeId> free;
    const PoseTreeNode* n = node();
    if (!n)
        return free;
    for (PoseTreeNodeId child : n->children)
        if (std::none_of(n->targets.begin(), n->targets.end(),
                         [child](const PoseTarget& t) { return t.child == child; }))
            free.push_back(child);
    return free;
}

// --- following the selection and the document ---

void ControlSpaceView::showSelection()
{
    const Document& document = m_workbench.document();
    const SelectionModel& selection = document.selection();
    PoseTreeId treeId = selection.tree();
    PoseTreeNodeId nodeId = selection.node();
    const DocumentTree* entry = document.tree(treeId);
    if (!entry || !entry->tree.node(nodeId)) {
        treeId = entry ? treeId : kNoPoseTree;
        nodeId = kNoPoseTreeNode;
    }
    if (treeId == m_tree && nodeId == m_node && (m_dims != 0) == (nodeId != kNoPoseTreeNode))
        return;
    m_drag.reset();
    m_recording.reset();
    m_recordTimer.stop();
    setPlaying(false);
    m_suggestion.reset();
    m_suggestionPose.reset();
    m_hovered = -1;
    m_freeCursor = false;
    m_motion->played.clear();
    m_motion->range.reset();
    m_tree = treeId;
    m_node = nodeId;
    const PoseTreeNode* n = node();
    if (n && n->cursor.empty() && !n->targets.empty())
        m_cursor = n->targets.front().at;  // somewhere to start from
    else if (!n)
        m_cursor.setZero();
    rebuildAll();
    if (!n)
        return;
    if (m_cameraRestored && m_restoredTree == m_tree && m_restoredNode == m_node) {
        m_cameraRestored = false;
        applyCamera();
    } else {
        frameAll();
    }
}

void ControlSpaceView::onDocumentChanged(const DocumentChange& change)
{
    if (change.has(DocumentChange::TreeAboutToBeRemoved) && change.tree == m_tree) {
        // Nothing of it may be read once it is gone.
        m_drag.reset();
        m_recording.reset();
        m_recordTimer.stop();
        setPlaying(false);
        m_tree = kNoPoseTree;
        m_node = kNoPoseTreeNode;
        rebuildAll();
        return;
    }
    if (change.has(DocumentChange::Reset) || change.has(DocumentChange::TreeAdded) ||
        change.has(DocumentChange::TreeRemoved)) {
        showSelection();
        return;
    }
    if (!change.has(DocumentChange::Tree) || change.tree != m_tree || m_bulkEdit)
        return;
    const PoseTreeNode* n = node();
    if (!n) {
        showSelection();
        return;
    }
    using K = PoseTreeChange::Kind;
    if (change.touchesNode(m_node, K::NodeChanged) || change.touchesNode(m_node, K::NodeAdded) || n->dims != m_dims) {
        rebuildAll();
        return;
    }
    const bool targets = change.touchesNode(m_node, K::TargetsChanged);
    const bool branches = change.touchesNode(m_node, K::BranchesChanged);
    const bool cursor = change.touchesNode(m_node, K::CursorChanged);
    updateSpace();
    if (targets || branches)
        rebuildMarkers();
    else if (alwaysShowsTargetPoses())
        rebuildTargetFigures();  // a child's output may have changed
    if (cursor || branches) {
        rebuildPaths();
        if (!m_freeCursor && !playedTrack()->empty())
            m_cursor = playedTrack()->at(m_time);
        m_scene->setCursor(toScene(m_cursor, m_dims));
    }
    evaluateFigure();
    updateActions();
    updateStatus();
    requestRedraw();
}

void ControlSpaceView::rebuildAll()
{
    const PoseTreeNode* n = node();
    m_hint->setVisible(!n);
    m_status->setVisible(n != nullptr);
    if (!n) {
        m_dims = 0;
        m_scene->clear();
        m_space->tree = kNoPoseTree;
        m_space->pointCount = -1;
        m_pose = Pose{};
        updateActions();
        requestRedraw();
        return;
    }
    m_dims = n->dims == 3 ? 3 : 2;
    updateSpace();
    m_time = m_workbench.document().selection().currentFrame() * tree()->frameTime();
    if (!m_freeCursor && !playedTrack()->empty())
        m_cursor = playedTrack()->at(m_time);
    if (m_dims == 2)
        m_cursor.z() = 0.0;
    rebuildMarkers();
    rebuildPaths();
    osg::BoundingBox box = m_space->paths;
    for (const PoseTarget& t : n->targets)
        expand(box, t.at, m_dims);
    expand(box, m_cursor, m_dims);
    m_scene->setGrid(box);
    m_scene->setGhost(m_suggestion ? std::optional<osg::Vec3>(toScene(*m_suggestion, m_dims)) : std::nullopt);
    m_scene->setCursor(toScene(m_cursor, m_dims));
    m_scene->setCursorVisible(true);
    evaluateFigure();
    applyCamera();
    updateActions();
    updateStatus();
}

void ControlSpaceView::updateSpace()
{
    const SpatialPoseTree* t = tree();
    if (!t)
        return;
    const Motion* first = t->clips().empty() ? nullptr : t->clips().front().motion.get();
    const int points = t->skeleton().pointCount();
    if (m_space->tree != m_tree || m_space->pointCount != points) {
        m_scene->setSkeleton(&t->skeleton());
        m_space->tree = m_tree;
        m_space->pointCount = points;
        m_space->placed = false;
    }
    if (m_space->placed && m_space->from == first)
        return;
    m_space->placed = true;
    m_space->from = first;
    // The floor and up axis of the clips the tree's poses come from; a tree
    // without clips is taken as Y up (BVH's convention).
    m_space->scene = figure::SceneSpace::forClip(t->skeleton(), first ? estimateGround(*first) : Ground{});
}

void ControlSpaceView::rebuildMarkers()
{
    const PoseTreeNode* n = node();
    std::vector<osg::Vec3> positions;
    std::vector<ControlSpaceScene::MarkerKind> kinds;
    if (n) {
        positions.reserve(n->targets.size());
        kinds.reserve(n->targets.size());
        for (const PoseTarget& t : n->targets) {
            positions.push_back(toScene(t.at, m_dims));
            kinds.push_back(t.child != kNoPoseTreeNode ? ControlSpaceScene::MarkerKind::Child
                            : t.branch.empty()         ? ControlSpaceScene::MarkerKind::Own
                                                       : ControlSpaceScene::MarkerKind::Branch);
        }
    }
    m_scene->setMarkers(positions, kinds);
    if (m_hovered >= int(positions.size()))
        m_hovered = -1;
    updateHighlights();
    rebuildTargetFigures();
    updateHover(m_hovered);
}

void ControlSpaceView::rebuildPaths()
{
    const PoseTreeNode* n = node();
    m_space->paths.init();
    if (!n) {
        m_scene->setMainPath({}, {});
        m_scene->setBranchPaths({});
        refreshMotionTools();
        return;
    }
    auto sample = [&](const CursorTrack& track, double from, double to, bool playTime) {
        std::vector<osg::Vec3> samples;
        if (track.empty())
            return samples;
        const int count = std::clamp(track.keyCount() * kPathSamplesPerKey, kMinPathSamples, kMaxPathSamples);
        samples.reserve(size_t(count) + 1);
        for (int i = 0; i <= count; ++i) {
            const double t = from + (to - from) * double(i) / count;
            const Eigen::Vector3d at = playTime ? track.at(t) : track.atPathTime(t);
            samples.push_back(toScene(at, m_dims));
            expand(m_space->paths, at, m_dims);
        }
        return samples;
    };
    const CursorTrack& main = n->cursor;
    std::vector<osg::Vec3> mainSamples, keys;
    if (!main.empty()) {
        mainSamples = sample(main, main.times().front(), main.times().back(), false);
        for (const Eigen::Vector3d& k : main.positions())
            keys.push_back(toScene(k, m_dims));
    }
    m_scene->setMainPath(mainSamples, keys);
    // A branch equals the main path outside its frames: only its own stretch
    // is drawn, in its colour.
    std::vector<std::vector<osg::Vec3>> branches;
    const double frameTime = tree()->frameTime();
    for (const PoseTreeBranch& b : n->branches) {
        if (b.track.empty()) {
            branches.emplace_back();
            continue;
        }
        double from = CursorTrack::frameTime(b.firstFrame, frameTime),
               to = CursorTrack::frameTime(b.lastFrame, frameTime);
        from = std::max(from, b.track.startTime());
        to = std::min(to, b.track.endTime());
        if (!(to > from)) {
            from = b.track.startTime();
            to = b.track.endTime();
        }
        branches.push_back(sample(b.track, from, to, true));
    }
    m_scene->setBranchPaths(branches);
    refreshMotionTools();
}

void ControlSpaceView::updateHighlights()
{
    m_scene->setHighlights(m_workbench.document().selection().target(), m_hovered);
    requestRedraw();
}

namespace {

// Scene points of a pose standing in place, facing -Y (the figure's own
// frame; the scene maps it onto the screen).
void targetFigurePoints(const Skeleton& skeleton, const Pose& pose, const figure::SceneSpace& space,
                        const figure::FigureTopology& topology, std::vector<Eigen::Vector3d>& clipPoints,
                        std::vector<osg::Vec3>& out)
{
    clipPoints.resize(size_t(skeleton.pointCount()));
    forwardKinematics(skeleton, pose.rotations, pose.translations, clipPoints);
    figure::placePoints(clipPoints, space, figure::FigureAlignment::InPlaceFacing, topology, out);
}

}  // namespace

void ControlSpaceView::rebuildTargetFigures()
{
    const PoseTreeNode* n = node();
    if (!n || !alwaysShowsTargetPoses()) {
        m_scene->setTargetFigures({}, {});
        return;
    }
    const SpatialPoseTree& t = *tree();
    std::vector<std::vector<osg::Vec3>> figures(n->targets.size());
    std::vector<osg::Vec3> anchors(n->targets.size());
    std::vector<Eigen::Vector3d> clipPoints;
    for (size_t i = 0; i < n->targets.size(); ++i) {
        const PoseTarget& target = n->targets[i];
        const Pose pose = target.pose ? *target.pose : t.evaluate(target.child, m_time);
        targetFigurePoints(t.skeleton(), pose, m_space->scene, m_scene->topology(), clipPoints, figures[i]);
        anchors[i] = toScene(target.at, m_dims);
    }
    m_scene->setTargetFigures(std::move(figures), std::move(anchors));
}

void ControlSpaceView::updateHover(int target)
{
    const PoseTreeNode* n = node();
    if (!n || target < 0 || target >= int(n->targets.size()))
        target = -1;
    m_hovered = target;
    m_scene->setHighlights(m_workbench.document().selection().target(), target);
    if (target >= 0 && !alwaysShowsTargetPoses()) {
        const SpatialPoseTree& t = *tree();
        const PoseTarget& hovered = n->targets[size_t(target)];
        const Pose pose = hovered.pose ? *hovered.pose : t.evaluate(hovered.child, m_time);
        std::vector<Eigen::Vector3d> clipPoints;
        std::vector<osg::Vec3> points;
        targetFigurePoints(t.skeleton(), pose, m_space->scene, m_scene->topology(), clipPoints, points);
        m_scene->setHoverFigure(points, toScene(hovered.at, m_dims));
    } else {
        m_scene->setHoverFigure({}, osg::Vec3());
    }
    setCursor(target >= 0 ? Qt::PointingHandCursor : Qt::CrossCursor);
    requestRedraw();
}

void ControlSpaceView::updateStatus()
{
    const PoseTreeNode* n = node();
    if (!n) {
        m_status->clear();
        return;
    }
    const QString targets = n->targets.size() == 1 ? tr("1 target") : tr("%1 targets").arg(n->targets.size());
    QString text = tr("\"%1\" \u00b7 %2D \u00b7 %3").arg(QString::fromStdString(n->name)).arg(m_dims).arg(targets);
    text += m_freeCursor ? tr(" \u00b7 free cursor at %1 s").arg(m_time, 0, 'f', 2)
                         : tr(" \u00b7 %1 s").arg(m_time, 0, 'f', 2);
    if (isRecording())
        text += tr(" \u00b7 recording: drag to record the cursor path");
    m_status->setText(text);
    m_status->adjustSize();
    m_status->move(6, height() - m_status->height() - 6);
}

// --- time and the cursor ---

void ControlSpaceView::onCurrentFrameChanged()
{
    const PoseTreeNode* n = node();
    if (!n || m_drag)
        return;
    setPlaying(false);
    m_time = m_workbench.document().selection().currentFrame() * tree()->frameTime();
    if (playedTrack()->empty())
        moveCursor(m_cursor, m_freeCursor);
    else
        moveCursor(playedTrack()->at(m_time), false);
    if (alwaysShowsTargetPoses() &&
        std::any_of(n->targets.begin(), n->targets.end(), [](const PoseTarget& t) { return !t.pose; }))
        rebuildTargetFigures();
    updateStatus();
}

void ControlSpaceView::setPlaying(bool on)
{
    const PoseTreeNode* n = node();
    if (on && (!n || playedTrack()->keyCount() < 2))
        on = false;
    if (QAction* play = action(Action::Play); play && play->isChecked() != on)
        play->setChecked(on);
    if (on == isPlaying())
        return;
    if (!on) {
        m_playTimer.stop();
        return;
    }
    const double start = playedTrack()->startTime(), end = playedTrack()->endTime();
    m_playStart = m_time >= end || m_time < start ? start : m_time;
    m_playClock.start();
    m_freeCursor = false;
    m_playTimer.start(std::max(5, int(std::lround(1000.0 * tree()->frameTime()))));
}

void ControlSpaceView::stepPlayback()
{
    const PoseTreeNode* n = node();
    if (!n || playedTrack()->keyCount() < 2) {
        setPlaying(false);
        return;
    }
    const double start = playedTrack()->startTime(), end = playedTrack()->endTime();
    double t = m_playStart + m_playClock.nsecsElapsed() / 1e9;
    if (t > end && end > start)
        t = start + std::fmod(t - start, end - start);
    m_time = t;
    moveCursor(playedTrack()->at(t), false);
    if (alwaysShowsTargetPoses() &&
        std::any_of(n->targets.begin(), n->targets.end(), [](const PoseTarget& target) { return !target.pose; }))
        rebuildTargetFigures();
    updateStatus();
}

void ControlSpaceView::setCursorPosition(const Eigen::Vector3d& at)
{
    if (!node() || !at.allFinite())
        return;
    setPlaying(false);
    moveCursor(at, true);
    updateStatus();
}

void ControlSpaceView::followTrack()
{
    const PoseTreeNode* n = node();
    if (!n)
        return;
    moveCursor(playedTrack()->empty() ? m_cursor : playedTrack()->at(m_time), false);
    updateStatus();
}

void ControlSpaceView::moveCursor(const Eigen::Vector3d& at, bool free)
{
    QElapsedTimer timer;
    timer.start();
    m_cursor = at;
    if (m_dims == 2)
        m_cursor.z() = 0.0;
    m_freeCursor = free;
    m_scene->setCursor(toScene(m_cursor, m_dims));
    evaluateFigure();
    m_lastMoveMs = timer.nsecsElapsed() / 1e6;
    requestRedraw();
    emit cursorMoved();
}

void ControlSpaceView::evaluateFigure()
{
    const PoseTreeNode* n = node();
    if (!n)
        return;
    const SpatialPoseTree& t = *tree();
    // On its track the cursor plays what the node plays (its own targets,
    // its children at their cursors); a free cursor blends every target.
    m_pose = !m_freeCursor && !playedTrack()->empty() ? t.evaluate(m_node, m_time, playedBranch())
                                                      : t.poseAt(m_node, m_cursor, m_time);
    const Skeleton& skeleton = t.skeleton();
    m_clipPoints.resize(size_t(skeleton.pointCount()));
    forwardKinematics(skeleton, m_pose.rotations, m_pose.translations, m_clipPoints);
    figure::placePoints(m_clipPoints, m_space->scene, figure::FigureAlignment::InPlace, m_scene->topology(),
                        m_scenePoints);
    m_scene->setCharacter(m_scenePoints);
    if (m_sharingCursor)
        return;  // what another window published: not ours to publish again
    const bool onPath = !m_freeCursor && !playedTrack()->empty();
    m_sharingCursor = true;
    m_workbench.document().selection().setNodeCursor(
        {m_tree, m_node, m_cursor, m_time, !onPath, onPath ? playedBranch() : std::string()});
    m_sharingCursor = false;
}

void ControlSpaceView::followSharedCursor()
{
    // Another window's Control Space of this node moved the cursor: this one
    // shows it too (along its own played path when on a path).
    const std::optional<NodeCursor>& shared = m_workbench.document().selection().nodeCursor();
    if (m_sharingCursor || !shared || shared->tree != m_tree || shared->node != m_node || !node() || m_drag ||
        m_recording)
        return;
    setPlaying(false);
    m_time = shared->time;
    m_sharingCursor = true;
    moveCursor(shared->free || playedTrack()->empty() ? shared->at : playedTrack()->at(m_time), shared->free);
    m_sharingCursor = false;
    updateStatus();
}

// --- camera ---

double ControlSpaceView::viewHeight() const
{
    return std::max(1, height());
}

void ControlSpaceView::applyCamera()
{
    osg::Camera* camera = viewer()->getCamera();
    const QSize size = deviceSize();
    const double aspect = double(size.width()) / double(std::max(1, size.height()));
    osg::Vec3 right(1, 0, 0), up(0, 1, 0), towards(0, 0, 1);
    double perPixel = 0.0;
    if (m_dims == 3) {
        camera->setComputeNearFarMode(osg::CullSettings::COMPUTE_NEAR_FAR_USING_BOUNDING_VOLUMES);
        camera->setProjectionMatrixAsPerspective(m_orbit->fovy, aspect, 0.01, 1000.0);
        camera->setViewMatrix(m_orbit->viewMatrix());
        right = osg::Vec3(m_orbit->right());
        up = osg::Vec3(m_orbit->up());
        osg::Vec3d t = m_orbit->eye() - m_orbit->centre;
        t.normalize();
        towards = osg::Vec3(t);
        perPixel = m_orbit->unitsPerPixel(viewHeight());
    } else {
        camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
        camera->setProjectionMatrix(m_topDown->projection(aspect));
        camera->setViewMatrix(m_topDown->viewMatrix());
        perPixel = m_topDown->unitsPerPixel(viewHeight());
    }
    m_scene->setView(float(perPixel), right, up, towards);
    const int side = insetSide();
    const int margin = int(std::lround(kInsetMargin * devicePixelRatioF()));
    m_scene->setInsetViewport(std::max(0, size.width() - side - margin), margin, side, side);
    requestRedraw();
}

int ControlSpaceView::insetSide() const
{
    // A square in the lower right corner, about a third of the view.
    const QSize size = deviceSize();
    return std::clamp(int(0.34 * std::min(size.width(), size.height())), 96, 320);
}

QRectF ControlSpaceView::freeArea() const
{
    // Below the tool bar, and left of the inset unless that leaves too little.
    const double top = m_toolBar->isVisible() ? m_toolBar->height() : 0.0;
    QRectF area(0.0, top, width(), std::max(1.0, height() - top));
    const double inset = insetSide() / devicePixelRatioF() + kInsetMargin;
    if (width() - inset > 0.5 * width())
        area.setRight(width() - inset);
    return area;
}

void ControlSpaceView::userMovedCamera()
{
    applyCamera();
}

void ControlSpaceView::frameAll()
{
    const PoseTreeNode* n = node();
    if (!n)
        return;
    osg::BoundingBox box = m_space->paths;
    for (const PoseTarget& t : n->targets)
        expand(box, t.at, m_dims);
    expand(box, m_cursor, m_dims);
    if (m_suggestion)
        expand(box, *m_suggestion, m_dims);
    if (box.radius() < 1e-6f) {
        const osg::Vec3 c = box.valid() ? box.center() : osg::Vec3();
        box.init();
        box.expandBy(c - osg::Vec3(1, 1, m_dims == 3 ? 1 : 0));
        box.expandBy(c + osg::Vec3(1, 1, m_dims == 3 ? 1 : 0));
    }
    // Fitted to the area the tool bar and the inset leave free, then moved
    // there from the middle of the view.
    const QRectF area = freeArea();
    const double aspect = area.width() / area.height(), shrink = viewHeight() / area.height();
    const QPointF shift = area.center() - QPointF(0.5 * width(), 0.5 * height());
    if (m_dims == 3) {
        m_orbit->frame(box, aspect, kFrameMargin);
        m_orbit->distance *= shrink;
        m_orbit->pan(shift.x(), shift.y(), viewHeight());
    } else {
        m_topDown->frame(box, aspect, kFrameMargin);
        m_topDown->halfHeight *= shrink;
        m_topDown->pan(shift.x(), shift.y(), viewHeight());
    }
    applyCamera();
}

void ControlSpaceView::resizeEvent(QResizeEvent* event)
{
    OsgViewport::resizeEvent(event);
    m_toolBar->setGeometry(0, 0, width(), m_toolBar->sizeHint().height());
    const int top = m_toolBar->height();
    m_hint->setGeometry(16, top, std::max(1, width() - 32), std::max(1, height() - top));
    updateStatus();
    applyCamera();
}

void ControlSpaceView::paintGL()
{
    // A resize reaches the GL viewport before resizeEvent has run on some
    // platforms: the projection and inset follow the size drawn at.
    const QSize size = deviceSize();
    if (size != m_paintedSize) {
        m_paintedSize = size;
        applyCamera();
    }
    OsgViewport::paintGL();
}

// --- state ---

QCborMap ControlSpaceView::saveViewState() const
{
    QCborMap state;
    state.insert(QStringLiteral("version"), 1);
    state.insert(QStringLiteral("orbit"), m_orbit->save());
    state.insert(QStringLiteral("topDown"), m_topDown->save());
    state.insert(QStringLiteral("tree"), m_tree);
    state.insert(QStringLiteral("node"), m_node);
    state.insert(QStringLiteral("lamp"), isLampOn());
    state.insert(QStringLiteral("record"), isRecording());
    state.insert(QStringLiteral("alwaysShowPoses"), alwaysShowsTargetPoses());
    state.insert(QStringLiteral("playedPath"), playedPath());
    return state;
}

void ControlSpaceView::restoreViewState(const QCborMap& state)
{
    if (state.value(QStringLiteral("version")).toInteger() != 1)
        return;
    const bool orbit = m_orbit->restore(state.value(QStringLiteral("orbit")).toMap());
    const bool topDown = m_topDown->restore(state.value(QStringLiteral("topDown")).toMap());
    auto toggle = [&](const char* key, void (ControlSpaceView::*set)(bool)) {
        const QCborValue v = state.value(QString::fromLatin1(key));
        if (v.isBool())
            (this->*set)(v.toBool());
    };
    toggle("lamp", &ControlSpaceView::setLampOn);
    toggle("record", &ControlSpaceView::setRecording);
    toggle("alwaysShowPoses", &ControlSpaceView::setAlwaysShowTargetPoses);
    // The path belongs to the node it was saved with, as the cameras do.
    if (const QCborValue path = state.value(QStringLiteral("playedPath")); path.isString())
        m_motion->restoredPath = path.toString();
    m_motion->restoredTree = PoseTreeId(state.value(QStringLiteral("tree")).toInteger(kNoPoseTree));
    m_motion->restoredNode = PoseTreeNodeId(state.value(QStringLiteral("node")).toInteger(kNoPoseTreeNode));
    refreshMotionTools();
    if (!orbit && !topDown)
        return;
    // The cameras belong to the node they were saved with: shown now, it
    // keeps them; shown later (the document loads after the layout), it
    // gets them then; another node is framed instead.
    m_restoredTree = PoseTreeId(state.value(QStringLiteral("tree")).toInteger(kNoPoseTree));
    m_restoredNode = PoseTreeNodeId(state.value(QStringLiteral("node")).toInteger(kNoPoseTreeNode));
    if (m_restoredTree == m_tree && m_restoredNode == m_node) {
        m_cameraRestored = false;
        applyCamera();
    } else {
        m_cameraRestored = true;
    }
}

}  // namespace kinema
