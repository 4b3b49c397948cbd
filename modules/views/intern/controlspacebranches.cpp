// ControlSpaceView's motions on the tree (Spatial pose trees, §4.1-§4.2):
// the path that plays (main path or branch), frames F0..F1 selected along it
// with the edited frame F, and the edits on them ("edit-branch",
// "blend-branches", "remove-branch", "bake"), each one "posetree" operation,
// so it is undone and recorded like every other edit.

#include "controlspacebranches.h"
#include "../controlspaceview.h"
#include "../workbench.h"
#include "controlspacedrag.h"
#include "controlspacescene.h"

#include <document/document.h>

#include <QAction>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QToolBar>
#include <QToolButton>

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

constexpr double kPathPickPixels = 12.0;  // logical pixels from a frame of the played path
constexpr int kMaxHighlightSamples = 1000;

const PoseTreeBranch* branchNamed(const PoseTreeNode& node, const QString& name)
{
    if (name.isEmpty())
        return nullptr;
    const std::string wanted = name.toStdString();
    for (const PoseTreeBranch& b : node.branches)
        if (b.name == wanted)
            return &b;
    return nullptr;
}

// The blend that draws on branch `name`, if any: it must go before that
// branch is edited further or deleted.
const PoseTreeBranch* blendOf(const PoseTreeNode& node, const QString& name)
{
    const std::string wanted = name.toStdString();
    for (const PoseTreeBranch& b : node.branches)
        if (std::find(b.sources.begin(), b.sources.end(), wanted) != b.sources.end())
            return &b;
    return nullptr;
}

QColor toColor(const osg::Vec4& c)
{
    return QColor::fromRgbF(c.r(), c.g(), c.b());
}

}  // namespace

void ControlSpaceView::buildMotionTools()
{
    auto* chooser = new QComboBox(m_toolBar);
    chooser->setObjectName(QStringLiteral("playedPathChooser"));
    chooser->setToolTip(tr("The path that plays: Play, scrubbing, Edit Motion and Bake to Clip follow it"));
    chooser->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    chooser->setFocusPolicy(Qt::NoFocus);  // the view keeps its shortcuts
    m_motion->chooser = chooser;
    connect(chooser, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (!m_motion->filling && index >= 0)
            setPlayedPath(m_motion->chooser->itemData(index).toString());
    });

    auto add = [&](Action which, const QString& text) {
        auto* a = new QAction(text, this);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        m_actions.resize(std::max(m_actions.size(), size_t(which) + 1));
        m_actions[size_t(which)] = a;
        addAction(a);
        return a;
    };
    connect(add(Action::EditMotion, tr("Edit Motion\u2026")), &QAction::triggered, this,
            &ControlSpaceView::askEditMotion);
    connect(add(Action::BlendBranches, tr("Blend Branches\u2026")), &QAction::triggered, this,
            &ControlSpaceView::askBlend);
    connect(add(Action::DeleteBranch, tr("Delete Branch")), &QAction::triggered, this, [this] { deleteBranch(); });
    connect(add(Action::BakeToClip, tr("Bake to Clip")), &QAction::triggered, this, [this] { bakeToClip(); });

    m_toolBar->addSeparator();
    m_motion->chooserAction = m_toolBar->addWidget(chooser);
    m_motion->menu = new QMenu(this);
    m_motion->menu->setToolTipsVisible(true);  // a disabled entry says why
    for (Action a : {Action::EditMotion, Action::BlendBranches, Action::DeleteBranch, Action::BakeToClip})
        m_motion->menu->addAction(action(a));
    auto* button = new QToolButton(m_toolBar);
    button->setObjectName(QStringLiteral("motionButton"));
    button->setText(tr("Motion"));
    button->setToolTip(tr("Edit, blend, delete or bake the path that plays (Spatial pose trees, §4.2)"));
    button->setMenu(m_motion->menu);
    button->setPopupMode(QToolButton::InstantPopup);
    m_toolBar->addWidget(button);
}

void ControlSpaceView::updateMotionActions(const PoseTreeNode* n, bool clip)
{
    const QString played = playedPath();
    const PoseTreeBranch* branch = n ? branchNamed(*n, played) : nullptr;
    const PoseTreeBranch* blend = branch ? blendOf(*n, played) : nullptr;
    const bool path = pathFrameCount() >= 2;
    // Enabled with what it does as its tool tip, or disabled with why.
    auto set = [](QAction* a, const QString& why, const QString& what) {
        a->setEnabled(why.isEmpty());
        a->setToolTip(why.isEmpty() ? what : why);
    };
    const QString noNode = tr("Select a node of a pose tree first");
    const QString noPath = tr("The node has no motion: embed a clip in it or record a cursor path first");
    QString why = !n                 ? noNode
                  : !path            ? noPath
                  : !m_motion->range ? tr("Shift + drag along the path to select the frames to edit")
                  : !clip            ? tr("Select a clip: its current frame is the edited pose")
                  : branch && !branch->sources.empty()
                      ? tr("Branch \"%1\" is a blend: choose one of its sources or the main path to edit").arg(played)
                  : blend ? tr("Branch \"%1\" is blended into \"%2\": delete that blend to edit it further")
                                .arg(played, QString::fromStdString(blend->name))
                          : QString();
    set(action(Action::EditMotion), why,
        branch
            ? tr("Edit the selected frames of branch \"%1\" further with the selected clip's current frame").arg(played)
            : tr("A new branch: the selected frames blend into the selected clip's current frame at the edited "
                 "frame"));
    why = !n                    ? noNode
          : !path               ? noPath
          : n->branches.empty() ? tr("Blending needs a branch: make one with Edit Motion")
                                : QString();
    set(action(Action::BlendBranches), why, tr("A new branch between two paths of the node"));
    why = !n        ? noNode
          : !branch ? tr("Choose a branch in the path chooser: the main path cannot be deleted")
          : blend   ? tr("Branch \"%1\" is blended into \"%2\": delete that blend first")
                        .arg(played, QString::fromStdString(blend->name))
                  : QString();
    set(action(Action::DeleteBranch), why, tr("Delete branch \"%1\" and its targets").arg(played));
    set(action(Action::BakeToClip),
        !n      ? noNode
        : !path ? noPath
                : QString(),
        branch ? tr("Play branch \"%1\" into a new clip of the document").arg(played)
               : tr("Play the main path into a new clip of the document"));
    m_motion->chooser->setEnabled(n != nullptr);
}

// --- the path that plays ---

QString ControlSpaceView::playedPath() const
{
    return m_motion->played;
}

std::string ControlSpaceView::playedBranch() const
{
    return m_motion->played.toStdString();
}

QComboBox* ControlSpaceView::playedPathChooser() const
{
    return m_motion->chooser;
}

const CursorTrack* ControlSpaceView::playedTrack() const
{
    const PoseTreeNode* n = node();
    if (!n)
        return nullptr;
    const PoseTreeBranch* b = branchNamed(*n, m_motion->played);
    return b ? &b->track : &n->cursor;
}

void ControlSpaceView::setPlayedPath(const QString& branch)
{
    const PoseTreeNode* n = node();
    const QString chosen = n && branchNamed(*n, branch) ? branch : QString();
    if (chosen == m_motion->played) {
        refreshMotionTools();  // the chooser may show another entry
        return;
    }
    m_motion->played = chosen;
    refreshMotionTools();
    if (!n)
        return;
    if (!m_freeCursor)
        followTrack();
    else
        evaluateFigure();
    updateActions();
    updateStatus();
}

void ControlSpaceView::refreshMotionTools()
{
    const PoseTreeNode* n = node();
    if (n && m_motion->restoredPath && m_motion->restoredTree == m_tree && m_motion->restoredNode == m_node) {
        m_motion->played = *m_motion->restoredPath;
        m_motion->restoredPath.reset();
    }
    if (!n || !branchNamed(*n, m_motion->played))
        m_motion->played.clear();
    QComboBox* chooser = m_motion->chooser;
    m_motion->filling = true;
    chooser->clear();
    if (n) {
        chooser->addItem(tr("Main path"), QString());
        chooser->setItemData(0, toColor(ControlSpaceScene::mainPathColour()), Qt::DecorationRole);
        for (size_t b = 0; b < n->branches.size(); ++b) {
            const QString name = QString::fromStdString(n->branches[b].name);
            chooser->addItem(name, name);
            chooser->setItemData(chooser->count() - 1, toColor(ControlSpaceScene::branchColour(int(b))),
                                 Qt::DecorationRole);
        }
        chooser->setCurrentIndex(std::max(0, chooser->findData(m_motion->played)));
    }
    m_motion->filling = false;
    if (m_motion->range && m_motion->range->to >= pathFrameCount())
        m_motion->range.reset();
    drawPathHighlights();
}

// --- frames of the path ---

int ControlSpaceView::pathFrameCount() const
{
    // As "edit-branch" counts them: the frames the node's cursor track plays.
    const PoseTreeNode* n = node();
    const SpatialPoseTree* t = tree();
    if (!n || n->cursor.empty() || !(t->frameTime() > 0.0))
        return 0;
    const double count = std::floor((n->cursor.endTime() - n->cursor.startTime()) / t->frameTime() + 1e-6) + 1.0;
    return count >= 1.0 && count <= SpatialPoseTree::kMaxPlayFrames ? int(count) : 0;
}

double ControlSpaceView::pathFrameTime(int frame) const
{
    return node()->cursor.startTime() + CursorTrack::frameTime(frame, tree()->frameTime());
}

QPointF ControlSpaceView::projectedPathFrame(int frame) const
{
    if (frame < 0 || frame >= pathFrameCount())
        return {};
    return projectedPoint(playedTrack()->at(pathFrameTime(frame)));
}

std::vector<int> ControlSpaceView::pathFramesNear(const QPointF& position, double withinPixels) const
{
    const int count = pathFrameCount();
    std::vector<std::pair<double, int>> near;
    for (int f = 0; f < count; ++f) {
        const QPointF p = projectedPathFrame(f);
        const double d = std::hypot(p.x() - position.x(), p.y() - position.y());
        if (d <= withinPixels)
            near.emplace_back(d, f);
    }
    std::sort(near.begin(), near.end());
    std::vector<int> frames;
    for (const auto& [distance, frame] : near)
        frames.push_back(frame);
    return frames;
}

std::optional<ControlSpaceView::FrameRange> ControlSpaceView::frameRange() const
{
    return m_motion->range;
}

void ControlSpaceView::setFrameRange(const std::optional<FrameRange>& range)
{
    const int count = pathFrameCount();
    std::optional<FrameRange> clamped;
    if (range && count >= 2) {
        FrameRange r;
        r.from = std::clamp(std::min(range->from, range->to), 0, count - 1);
        r.to = std::clamp(std::max(range->from, range->to), 0, count - 1);
        r.frame = std::clamp(range->frame, r.from, r.to);
        if (r.from < r.to)
            clamped = r;
    }
    m_motion->range = clamped;
    drawPathHighlights();
    updateActions();
}

void ControlSpaceView::drawPathHighlights()
{
    const PoseTreeNode* n = node();
    const int count = pathFrameCount();
    if (!n || count < 2) {
        m_scene->setPlayedPath({}, ControlSpaceScene::mainPathColour());
        m_scene->setRange({}, std::nullopt);
        requestRedraw();
        return;
    }
    const CursorTrack& track = *playedTrack();
    auto at = [&](int f) {
        const Eigen::Vector3d p = track.at(pathFrameTime(f));
        return osg::Vec3(float(p.x()), float(p.y()), m_dims == 3 ? float(p.z()) : 0.0f);
    };
    auto samples = [&](int from, int to) {
        std::vector<osg::Vec3> out;
        const int step = std::max(1, (to - from) / kMaxHighlightSamples);
        for (int f = from; f < to; f += step)
            out.push_back(at(f));
        out.push_back(at(to));
        return out;
    };
    const PoseTreeBranch* b = branchNamed(*n, m_motion->played);
    const osg::Vec4 colour =
        b ? ControlSpaceScene::branchColour(int(b - n->branches.data())) : ControlSpaceScene::mainPathColour();
    // The glow says which of several paths plays: with no branch there is
    // no other, and a wide line over thousands of frames is the dearest
    // thing llvmpipe draws here (it makes triangles of it on the CPU).
    if (n->branches.empty())
        m_scene->setPlayedPath({}, colour);
    else
        m_scene->setPlayedPath(samples(0, count - 1), colour);
    if (const std::optional<FrameRange>& r = m_motion->range)
        m_scene->setRange(samples(r->from, r->to), at(r->frame));
    else
        m_scene->setRange({}, std::nullopt);
    requestRedraw();
}

// --- selecting frames with the mouse ---

bool ControlSpaceView::beginRangeDrag(const QPointF& position, Drag& drag)
{
    const std::vector<int> near = pathFramesNear(position, kPathPickPixels);
    if (near.empty())
        return false;
    setPlaying(false);
    drag.kind = Drag::Kind::Range;
    drag.anchorFrame = drag.lastFrame = near.front();
    return true;
}

void ControlSpaceView::dragRange(const QPointF& position)
{
    // A path crosses itself (a walk's cycles in a plane): the frames under
    // the mouse fall into stretches of consecutive frames, and the drag
    // follows the stretch next along from where it was, to its frame
    // nearest the mouse.
    const std::vector<int> near = pathFramesNear(position, kPathPickPixels);
    if (near.empty())
        return;
    Drag& drag = *m_drag;
    std::vector<int> byFrame = near;
    std::sort(byFrame.begin(), byFrame.end());
    int runStart = byFrame.front(), bestStart = runStart, bestEnd = runStart, bestGap = -1;
    for (size_t i = 0; i < byFrame.size(); ++i) {
        if (i > 0 && byFrame[i] - byFrame[i - 1] > 2)
            runStart = byFrame[i];
        const bool runEnds = i + 1 == byFrame.size() || byFrame[i + 1] - byFrame[i] > 2;
        if (!runEnds)
            continue;
        const int gap = drag.lastFrame < runStart     ? runStart - drag.lastFrame
                        : drag.lastFrame > byFrame[i] ? drag.lastFrame - byFrame[i]
                                                      : 0;
        if (bestGap < 0 || gap < bestGap) {
            bestGap = gap;
            bestStart = runStart;
            bestEnd = byFrame[i];
        }
    }
    const int frame = *std::find_if(near.begin(), near.end(), [&](int f) { return f >= bestStart && f <= bestEnd; });
    drag.lastFrame = frame;
    const int anchor = drag.anchorFrame;
    if (frame == anchor) {
        setFrameRange(std::nullopt);
        return;
    }
    const int from = std::min(anchor, frame), to = std::max(anchor, frame);
    setFrameRange(FrameRange{from, to, (from + to) / 2});
}

void ControlSpaceView::finishRangeDrag(const Drag& drag)
{
    // A click: the edited frame, the nearest under the mouse inside the
    // selected frames.
    const std::optional<FrameRange> range = m_motion->range;
    if (drag.moved || !range)
        return;
    for (int frame : pathFramesNear(drag.press, kPathPickPixels))
        if (frame >= range->from && frame <= range->to) {
            setFrameRange(FrameRange{range->from, range->to, frame});
            return;
        }
}

// --- the edits ---

bool ControlSpaceView::editMotion(const EditChoice& choice)
{
    const PoseTreeNode* n = node();
    const std::optional<FrameRange> range = m_motion->range;
    if (!n || !range)
        return false;
    const QString branch = m_motion->played.isEmpty() ? choice.branch.trimmed() : m_motion->played;
    if (branch.isEmpty()) {
        emit m_workbench.operationFailed(tr("Edit Motion: the new branch needs a name."));
        return false;
    }
    const Document& document = m_workbench.document();
    if (!document.clip(document.selection().clip())) {
        emit m_workbench.operationFailed(tr("Select a clip: its current frame is the edited pose."));
        return false;
    }
    const std::optional<QJsonObject> pose = currentFramePose();
    if (!pose)
        return false;
    QJsonObject op = operation("edit-branch");
    op[QStringLiteral("branch")] = branch;
    op[QStringLiteral("mode")] = choice.displace ? QStringLiteral("displace") : QStringLiteral("interpolate");
    op[QStringLiteral("from")] = range->from;
    op[QStringLiteral("to")] = range->to;
    op[QStringLiteral("frame")] = range->frame;
    op[QStringLiteral("pose")] = *pose;
    if (choice.atCursor)
        op[QStringLiteral("at")] = position(m_cursor);
    if (!runOperation(op))
        return false;
    setPlayedPath(branch);
    return true;
}

bool ControlSpaceView::blendPaths(const QString& a, const QString& b, double weight, const QString& name)
{
    if (!node())
        return false;
    QJsonObject op = operation("blend-branches");
    op[QStringLiteral("a")] = a;
    op[QStringLiteral("b")] = b;
    op[QStringLiteral("weight")] = weight;
    op[QStringLiteral("name")] = name.trimmed();
    if (!runOperation(op))
        return false;
    setPlayedPath(name.trimmed());
    return true;
}

bool ControlSpaceView::deleteBranch()
{
    if (!node() || m_motion->played.isEmpty())
        return false;
    QJsonObject op = operation("remove-branch");
    op[QStringLiteral("branch")] = m_motion->played;
    if (!runOperation(op))
        return false;
    setPlayedPath(QString());
    return true;
}

bool ControlSpaceView::bakeToClip()
{
    if (!node())
        return false;
    QJsonObject op = operation("bake");
    if (!m_motion->played.isEmpty())
        op[QStringLiteral("branch")] = m_motion->played;
    Document& document = m_workbench.document();
    if (!runOperation(op))
        return false;
    // The new clip is the document's last: the timeline and the curve editor show it.
    document.selection().setClip(document.clipIds().back());
    return true;
}

// --- asking ---

namespace {

QString unusedName(const PoseTreeNode& node, const std::function<QString(int)>& candidate)
{
    for (int k = 1;; ++k) {
        const QString name = candidate(k);
        if (!branchNamed(node, name))
            return name;
    }
}

}  // namespace

void ControlSpaceView::askEditMotion()
{
    const PoseTreeNode* n = node();
    if (!n || !m_motion->range || !action(Action::EditMotion)->isEnabled())
        return;
    const std::optional<FrameRange> range = m_motion->range;
    QDialog dialog(this);
    dialog.setObjectName(QStringLiteral("editMotionDialog"));
    dialog.setWindowTitle(tr("Edit Motion"));
    auto* form = new QFormLayout(&dialog);
    form->addRow(new QLabel(tr("Frames %1 to %2; the selected clip's current frame goes to frame %3.")
                                .arg(range->from)
                                .arg(range->to)
                                .arg(range->frame)));
    auto* mode = new QComboBox(&dialog);
    mode->setObjectName(QStringLiteral("editMotionMode"));
    mode->addItem(tr("Interpolate: the pose becomes a target, the path bends through it"));
    mode->addItem(tr("Displace: the frames around take the pose's difference"));
    form->addRow(tr("Mode:"), mode);
    auto* place = new QComboBox(&dialog);
    place->setObjectName(QStringLiteral("editMotionPlace"));
    place->addItem(tr("Where the pose fits the space best (§3.1)"));
    place->addItem(tr("At the cursor"));
    form->addRow(tr("Place:"), place);
    auto* name = new QLineEdit(&dialog);
    name->setObjectName(QStringLiteral("editMotionBranch"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    if (m_motion->played.isEmpty()) {
        name->setText(unusedName(*n, [](int k) { return tr("edit %1").arg(k); }));
        form->addRow(tr("New branch:"), name);
        connect(name, &QLineEdit::textChanged, &dialog, [n, name, buttons] {
            const QString text = name->text().trimmed();
            buttons->button(QDialogButtonBox::Ok)->setEnabled(!text.isEmpty() && !branchNamed(*n, text));
        });
    } else {
        name->hide();
        form->addRow(new QLabel(tr("Branch \"%1\" is edited further.").arg(m_motion->played)));
    }
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted || !node())
        return;
    EditChoice choice;
    choice.displace = mode->currentIndex() == 1;
    choice.atCursor = place->currentIndex() == 1;
    choice.branch = name->text();
    editMotion(choice);
}

void ControlSpaceView::askBlend()
{
    const PoseTreeNode* n = node();
    if (!n || n->branches.empty())
        return;
    QDialog dialog(this);
    dialog.setObjectName(QStringLiteral("blendBranchesDialog"));
    dialog.setWindowTitle(tr("Blend Branches"));
    auto* form = new QFormLayout(&dialog);
    auto paths = [&](const char* objectName) {
        auto* box = new QComboBox(&dialog);
        box->setObjectName(QString::fromLatin1(objectName));
        box->addItem(tr("Main path"), QString());
        for (const PoseTreeBranch& b : n->branches)
            box->addItem(QString::fromStdString(b.name), QString::fromStdString(b.name));
        return box;
    };
    QComboBox* first = paths("blendFirst");
    QComboBox* second = paths("blendSecond");
    // The path that plays against the first other one.
    first->setCurrentIndex(std::max(0, first->findData(m_motion->played)));
    second->setCurrentIndex(first->currentIndex() == 1 ? 0 : 1);
    auto* weight = new QDoubleSpinBox(&dialog);
    weight->setObjectName(QStringLiteral("blendWeight"));
    weight->setRange(0.0, 1.0);
    weight->setSingleStep(0.05);
    weight->setDecimals(3);
    weight->setValue(0.5);
    auto* name = new QLineEdit(unusedName(*n, [](int k) { return tr("blend %1").arg(k); }), &dialog);
    name->setObjectName(QStringLiteral("blendName"));
    form->addRow(tr("First:"), first);
    form->addRow(tr("Second:"), second);
    form->addRow(tr("Weight of the second:"), weight);
    form->addRow(tr("New branch:"), name);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(buttons);
    auto check = [n, first, second, name, buttons] {
        const QString text = name->text().trimmed();
        buttons->button(QDialogButtonBox::Ok)
            ->setEnabled(first->currentIndex() != second->currentIndex() && !text.isEmpty() && !branchNamed(*n, text));
    };
    connect(first, &QComboBox::currentIndexChanged, &dialog, check);
    connect(second, &QComboBox::currentIndexChanged, &dialog, check);
    connect(name, &QLineEdit::textChanged, &dialog, check);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    check();
    if (dialog.exec() != QDialog::Accepted || !node())
        return;
    blendPaths(first->currentData().toString(), second->currentData().toString(), weight->value(), name->text());
}

}  // namespace kinema
