// The actions of the "posetree" technique (posetreetechnique.h lists them):
// each reads its parameters through TreeOperation and runs one edit of the
// engine's tree as a command.

#include "treeoperation.h"

#include <document/treecommands.h>
#include <posetree/hierarchysplit.h>
#include <posetree/motionembedding.h>
#include <posetree/posetreefile.h>
#include <posetree/relocation.h>

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace kinema::intern {

namespace {

QString nodeName(const TreeOperation& op, PoseTreeNodeId id)
{
    const PoseTreeNode* n = op.tree().node(id);
    return n ? QString::fromStdString(n->name) : QString::number(id);
}

std::unique_ptr<DocumentCommand> addNode(const TreeOperation& op)
{
    const QString name = op.text(QStringLiteral("name"));
    const PoseTreeNodeId parent = op.node(QStringLiteral("parent"), true);
    const int dims = op.integer(QStringLiteral("dims"), 2, 2, 3);
    if (op.ok() && parent == kNoPoseTreeNode && op.tree().root() != kNoPoseTreeNode)
        op.fail(
            TreeOperation::tr("\"parent\" is missing: the tree has a root (node %1) already").arg(op.tree().root()));
    return op.edit(TreeOperation::tr("Add Node \"%1\"").arg(name),
                   [&](SpatialPoseTree& t) { return t.addNode(name.toStdString(), dims, parent); });
}

std::unique_ptr<DocumentCommand> removeNode(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    if (op.ok())
        op.refuseLocked(op.tree().node(node)->parent);
    return op.edit(TreeOperation::tr("Delete Node \"%1\"").arg(nodeName(op, node)),
                   [&](SpatialPoseTree& t) { return t.removeNode(node); });
}

std::unique_ptr<DocumentCommand> renameNode(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const QString name = op.text(QStringLiteral("name"));
    return op.edit(TreeOperation::tr("Rename Node \"%1\" to \"%2\"").arg(nodeName(op, node), name),
                   [&](SpatialPoseTree& t) { return t.renameNode(node, name.toStdString()); });
}

std::unique_ptr<DocumentCommand> reparentNode(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    if (op.ok())
        op.refuseLocked(op.tree().node(node)->parent);
    const PoseTreeNodeId parent = op.node(QStringLiteral("parent"));
    return op.edit(TreeOperation::tr("Move Node \"%1\" under \"%2\"").arg(nodeName(op, node), nodeName(op, parent)),
                   [&](SpatialPoseTree& t) { return t.reparentNode(node, parent); });
}

std::unique_ptr<DocumentCommand> setDims(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const int dims = op.integer(QStringLiteral("dims"), std::nullopt, 2, 3);
    return op.edit(TreeOperation::tr("Make Node \"%1\" %2D").arg(nodeName(op, node)).arg(dims),
                   [&](SpatialPoseTree& t) { return t.setDims(node, dims); });
}

std::unique_ptr<DocumentCommand> setMask(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const QJsonValue value = op.p().json().value(QStringLiteral("joints"));
    const Skeleton& skeleton = op.tree().skeleton();
    JointMask mask;
    if (op.ok()) {
        if (!value.isArray()) {
            op.fail(TreeOperation::tr("\"joints\" must be an array of joint names (empty: every joint)"));
        } else if (!value.toArray().isEmpty()) {
            mask = JointMask(skeleton.jointCount());
            for (const QJsonValue& name : value.toArray()) {
                const int joint = name.isString() ? skeleton.findJoint(name.toString().toStdString()) : -1;
                if (joint < 0) {
                    const QStringList close =
                        ParameterReader::closeNames(ParameterReader::jointNames(skeleton), name.toString());
                    op.fail(close.isEmpty() ? TreeOperation::tr("\"joints\": unknown joint \"%1\"").arg(name.toString())
                                            : TreeOperation::tr("\"joints\": unknown joint \"%1\" (did you mean %2?)")
                                                  .arg(name.toString(), close.join(QStringLiteral(", "))));
                    break;
                }
                mask.set(joint);
            }
            op.p().record(QStringLiteral("joints"), value);
        } else {
            op.p().record(QStringLiteral("joints"), QJsonArray());
        }
    }
    return op.edit(TreeOperation::tr("Set Joints of \"%1\"").arg(nodeName(op, node)),
                   [&](SpatialPoseTree& t) { return t.setMask(node, mask); });
}

std::unique_ptr<DocumentCommand> addTarget(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const int dims = op.ok() ? op.tree().node(node)->dims : 2;
    PoseTarget target;
    target.at = op.position(QStringLiteral("at"), dims);
    TreePoseChoice pose;
    if (op.p().has(QStringLiteral("child"))) {
        if (op.p().has(QStringLiteral("pose")))
            op.fail(TreeOperation::tr("a target has either \"pose\" or \"child\", not both"));
        target.child = op.node(QStringLiteral("child"));
    } else {
        pose = op.pose(QStringLiteral("pose"));
    }
    return op.edit(TreeOperation::tr("Add Target to \"%1\"").arg(nodeName(op, node)), [&](SpatialPoseTree& t) {
        if (target.child == kNoPoseTreeNode) {
            std::string error;
            target.sourceClip = TreeOperation::ensureClip(t, pose.clip, &error);
            if (!error.empty())
                return error;
            target.sourceFrame = target.sourceClip >= 0 ? pose.frame : -1;
            target.pose = pose.pose;
        }
        return t.addTarget(node, target);
    });
}

std::unique_ptr<DocumentCommand> setTargetPose(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const int target = op.target(QStringLiteral("target"), node);
    const TreePoseChoice pose = op.pose(QStringLiteral("pose"));
    return op.edit(TreeOperation::tr("Re-pose Target %1 of \"%2\"").arg(target).arg(nodeName(op, node)),
                   [&](SpatialPoseTree& t) {
                       std::string error;
                       const int clip = TreeOperation::ensureClip(t, pose.clip, &error);
                       if (!error.empty())
                           return error;
                       return t.setTargetPose(node, target, pose.pose, clip, clip >= 0 ? pose.frame : -1);
                   });
}

std::unique_ptr<DocumentCommand> removeTarget(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const int target = op.target(QStringLiteral("target"), node);
    return op.edit(TreeOperation::tr("Delete Target %1 of \"%2\"").arg(target).arg(nodeName(op, node)),
                   [&](SpatialPoseTree& t) { return t.removeTarget(node, target); });
}

std::unique_ptr<DocumentCommand> moveTarget(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const int target = op.target(QStringLiteral("target"), node);
    const Eigen::Vector3d to = op.position(QStringLiteral("to"), op.ok() ? op.tree().node(node)->dims : 2);
    if (!op.ok())
        return nullptr;
    std::string error;
    auto command =
        MoveTargetCommand::run(op.document(), op.treeId(), node, target, to, op.dragId(), op.p().operation(), &error);
    if (!command)
        op.fail(QString::fromStdString(error));
    return command;
}

std::unique_ptr<DocumentCommand> relocate(const TreeOperation& op)
{
    const QString others = op.text(QStringLiteral("others"), QStringLiteral("fixed"));
    if (op.ok() && others != QLatin1String("fixed") && others != QLatin1String("lamp"))
        op.fail(TreeOperation::tr("\"others\" must be \"fixed\" or \"lamp\", not \"%1\"").arg(others));
    if (others != QLatin1String("lamp"))
        return moveTarget(op);
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const int target = op.target(QStringLiteral("target"), node);
    const Eigen::Vector3d to = op.position(QStringLiteral("to"), op.ok() ? op.tree().node(node)->dims : 2);
    if (!op.ok())
        return nullptr;
    // Each step of a drag starts from where the drag began: the before of
    // the command it merges into.
    std::vector<Eigen::Vector3d> origin;
    const PoseTreeEditCommand* drag = PoseTreeEditCommand::continuedDrag(op.document(), op.treeId(), op.dragId());
    const PoseTreeNode* was = op.tree().node(node);
    if (drag)
        for (const PoseTreeNode& n : drag->before().nodes)
            if (n.id == node)
                was = &n;
    for (const PoseTarget& t : was->targets)
        origin.push_back(t.at);
    return op.edit(TreeOperation::tr("Move Target %1 of \"%2\" (LAMP)").arg(target).arg(nodeName(op, node)),
                   [&](SpatialPoseTree& t) { return relocateWithLamp(t, node, target, to, origin, &was->cursor); });
}

std::unique_ptr<DocumentCommand> split(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const int k = op.integer(QStringLiteral("k"), std::nullopt, 1, 1000);
    HierarchySplitOptions options;
    options.seed = static_cast<uint64_t>(op.integer(QStringLiteral("seed"), 1, 0, 2147483647));
    return op.edit(TreeOperation::tr("Split \"%1\" in %2").arg(nodeName(op, node)).arg(k),
                   [&](SpatialPoseTree& t) { return splitNode(t, node, k, options); });
}

std::unique_ptr<DocumentCommand> cursorCommand(const TreeOperation& op, PoseTreeNodeId node, CursorTrack track,
                                               const QString& text)
{
    if (!op.ok())
        return nullptr;
    std::string error;
    auto command = CursorTrackCommand::run(op.document(), op.treeId(), node, std::move(track), text, op.dragId(),
                                           op.p().operation(), &error);
    if (!command)
        op.fail(QString::fromStdString(error));
    return command;
}

std::unique_ptr<DocumentCommand> cursorKey(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const double time = op.time(QStringLiteral("time"));
    const Eigen::Vector3d at = op.position(QStringLiteral("at"), op.ok() ? op.tree().node(node)->dims : 2);
    if (!op.ok())
        return nullptr;
    CursorTrack track = op.tree().node(node)->cursor;
    std::vector<double> times = track.times();
    std::vector<Eigen::Vector3d> positions = track.positions();
    const auto it = std::lower_bound(times.begin(), times.end(), time);
    const auto index = it - times.begin();
    if (it != times.end() && *it == time) {
        positions[static_cast<size_t>(index)] = at;
    } else {
        times.insert(it, time);
        positions.insert(positions.begin() + index, at);
    }
    track.setKeys(std::move(times), std::move(positions));
    return cursorCommand(op, node, std::move(track),
                         TreeOperation::tr("Cursor Key at %1 s in \"%2\"").arg(time).arg(nodeName(op, node)));
}

std::unique_ptr<DocumentCommand> removeCursorKey(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const double time = op.time(QStringLiteral("time"));
    if (!op.ok())
        return nullptr;
    CursorTrack track = op.tree().node(node)->cursor;
    std::vector<double> times = track.times();
    std::vector<Eigen::Vector3d> positions = track.positions();
    const auto it = std::find(times.begin(), times.end(), time);
    if (it == times.end()) {
        op.fail(TreeOperation::tr("\"time\": node %1's cursor has no key at %2 s").arg(node).arg(time));
        return nullptr;
    }
    positions.erase(positions.begin() + (it - times.begin()));
    times.erase(it);
    track.setKeys(std::move(times), std::move(positions));
    return cursorCommand(op, node, std::move(track),
                         TreeOperation::tr("Delete Cursor Key at %1 s in \"%2\"").arg(time).arg(nodeName(op, node)));
}

// [[a, b(, c...)], ...] with `width` numbers per row, each within the bound.
bool readRows(const TreeOperation& op, const QString& key, int width, std::vector<std::vector<double>>* rows)
{
    if (!op.ok())
        return false;
    const QJsonValue value = op.p().json().value(key);
    if (!value.isArray())
        return op.fail(TreeOperation::tr("\"%1\" must be an array of rows of %2 numbers").arg(key).arg(width));
    const QJsonArray array = value.toArray();
    for (qsizetype r = 0; r < array.size(); ++r) {
        const QJsonArray row = array[r].toArray();
        if (!array[r].isArray() || row.size() != width)
            return op.fail(TreeOperation::tr("\"%1\"[%2] must be an array of %3 numbers").arg(key).arg(r).arg(width));
        std::vector<double> values(static_cast<size_t>(width));
        for (int c = 0; c < width; ++c) {
            if (!op.p().readNumber(row[c], QStringLiteral("\"%1\"[%2][%3]").arg(key).arg(r).arg(c), &values[c]))
                return false;
            if (std::abs(values[c]) > PoseTreeFile::kMaxMagnitude)
                return op.fail(TreeOperation::tr("\"%1\"[%2][%3] %4 is outside -%5 to %5")
                                   .arg(key)
                                   .arg(r)
                                   .arg(c)
                                   .arg(values[c])
                                   .arg(PoseTreeFile::kMaxMagnitude));
        }
        if (!rows->empty() && !(values[0] > rows->back()[0]))
            return op.fail(TreeOperation::tr("\"%1\"[%2]: times must increase").arg(key).arg(r));
        rows->push_back(std::move(values));
    }
    op.p().record(key, value);
    return true;
}

std::unique_ptr<DocumentCommand> cursorPath(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const int dims = op.ok() ? op.tree().node(node)->dims : 2;
    std::vector<std::vector<double>> rows;
    readRows(op, QStringLiteral("keys"), dims + 1, &rows);
    if (!op.ok())
        return nullptr;
    CursorTrack track = op.tree().node(node)->cursor;
    std::vector<double> times;
    std::vector<Eigen::Vector3d> positions;
    for (const auto& row : rows) {
        if (row[0] < 0.0)
            op.fail(TreeOperation::tr("\"keys\": times must not be negative"));
        times.push_back(row[0]);
        positions.emplace_back(row[1], row[2], dims == 3 ? row[3] : 0.0);
    }
    track.setKeys(std::move(times), std::move(positions));
    return cursorCommand(op, node, std::move(track),
                         TreeOperation::tr("Record Cursor Path of \"%1\"").arg(nodeName(op, node)));
}

std::unique_ptr<DocumentCommand> cursorTiming(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    std::vector<std::vector<double>> rows;
    readRows(op, QStringLiteral("timing"), 2, &rows);
    if (!op.ok())
        return nullptr;
    CursorTrack track = op.tree().node(node)->cursor;
    std::vector<double> play, path;
    for (const auto& row : rows) {
        play.push_back(row[0]);
        path.push_back(row[1]);
    }
    if (!track.setTiming(std::move(play), std::move(path))) {
        op.fail(TreeOperation::tr("\"timing\": both play and path times must increase"));
        return nullptr;
    }
    return cursorCommand(op, node, std::move(track),
                         TreeOperation::tr("Re-time Cursor of \"%1\"").arg(nodeName(op, node)));
}

// The parent a new node goes under: "parent", else the root (none: it becomes the root).
PoseTreeNodeId newNodeParent(const TreeOperation& op)
{
    const PoseTreeNodeId parent = op.node(QStringLiteral("parent"), true);
    if (parent != kNoPoseTreeNode || op.tree().root() == kNoPoseTreeNode)
        return parent;
    op.p().record(QStringLiteral("parent"), op.tree().root());
    return op.tree().root();
}

std::unique_ptr<DocumentCommand> embed(const TreeOperation& op)
{
    const TreeClipChoice clip = op.clip(QStringLiteral("clip"));
    const QString layout = op.text(QStringLiteral("layout"), QStringLiteral("pca2"));
    EmbeddingOptions options;
    if (layout == QLatin1String("pca2")) {
        options.layout = EmbeddingOptions::Layout::Pca2;
    } else if (layout == QLatin1String("pca3")) {
        options.layout = EmbeddingOptions::Layout::Pca3;
    } else if (layout.startsWith(QLatin1String("joint:")) && clip.motion) {
        options.layout = EmbeddingOptions::Layout::JointPath;
        options.joint = clip.motion->skeleton().findJoint(layout.mid(6).toStdString());
        if (options.joint < 0)
            op.fail(TreeOperation::tr("\"layout\": the clip has no joint \"%1\"").arg(layout.mid(6)));
    } else if (op.ok()) {
        op.fail(TreeOperation::tr("\"layout\" must be pca2, pca3 or joint:NAME, not \"%1\"").arg(layout));
    }
    const int frames = clip.motion ? clip.motion->frameCount() : 1;
    options.first = op.integer(QStringLiteral("from"), 0, 0, frames - 1);
    options.last = op.integer(QStringLiteral("to"), frames - 1, options.first, frames - 1);
    options.progress = op.progress();
    const PoseTreeNodeId parent = newNodeParent(op);
    return op.edit(TreeOperation::tr("Embed Clip"), [&](SpatialPoseTree& t) {
        std::string error;
        const int index = TreeOperation::ensureClip(t, clip, &error);
        return error.empty() ? embedMotion(t, index, options, parent) : error;
    });
}

std::unique_ptr<DocumentCommand> keyframe(const TreeOperation& op)
{
    const TreeClipChoice clip = op.clip(QStringLiteral("clip"));
    SpatialKeyframeOptions options;
    const QString keys = op.text(QStringLiteral("keys"), QStringLiteral("simplify"));
    if (const auto method = KeyPoseExtractor::methodFromName(keys.toStdString()))
        options.keys = *method;
    else if (op.ok())
        op.fail(TreeOperation::tr("\"keys\" must be simplify, features or cluster, not \"%1\"").arg(keys));
    options.ratio = op.p().number(QStringLiteral("ratio"), 0.1, 1e-6, 1.0);
    // A projection named alone asks for its layout, as kinema-cli's does.
    const bool projectionGiven = op.p().has(QStringLiteral("projection"));
    const QString layout =
        op.text(QStringLiteral("layout"), projectionGiven ? QStringLiteral("projection") : QStringLiteral("spiral"));
    bool knownLayout = false;
    for (auto candidate : {SpatialKeyframeOptions::Layout::Spiral, SpatialKeyframeOptions::Layout::Projection,
                           SpatialKeyframeOptions::Layout::TimeLine})
        if (layout.toStdString() == keyLayoutName(candidate)) {
            options.layout = candidate;
            knownLayout = true;
        }
    if (!knownLayout && op.ok())
        op.fail(TreeOperation::tr("\"layout\" must be spiral, projection or line, not \"%1\"").arg(layout));
    if (options.layout == SpatialKeyframeOptions::Layout::Projection) {
        const QString projection = op.text(QStringLiteral("projection"), QStringLiteral("force"));
        if (const auto method = projectionMethodFromName(projection.toStdString()))
            options.projection = *method;
        else if (op.ok())
            op.fail(TreeOperation::tr("\"projection\" must be force, mds, lamp or pca, not \"%1\"").arg(projection));
    } else if (projectionGiven && op.ok()) {
        op.fail(TreeOperation::tr("\"projection\" places the keys of the projection layout only, not of \"%1\"")
                    .arg(layout));
    }
    const QString metric = op.text(QStringLiteral("metric"), QStringLiteral("positional"));
    if (metric == QLatin1String("rotational"))
        options.metric = PoseMetric::Rotational;
    else if (metric != QLatin1String("positional") && op.ok())
        op.fail(TreeOperation::tr("\"metric\" must be positional or rotational, not \"%1\"").arg(metric));
    const QString inBetween = op.text(QStringLiteral("inBetween"), QStringLiteral("fitted"));
    bool known = false;
    for (auto mode : {SpatialKeyframeOptions::InBetween::Fitted, SpatialKeyframeOptions::InBetween::Segment,
                      SpatialKeyframeOptions::InBetween::Lamp})
        if (inBetween.toStdString() == inBetweenName(mode)) {
            options.inBetween = mode;
            known = true;
        }
    if (!known && op.ok())
        op.fail(TreeOperation::tr("\"inBetween\" must be fitted, segment or lamp, not \"%1\"").arg(inBetween));
    options.progress = op.progress();
    const PoseTreeNodeId parent = newNodeParent(op);
    return op.edit(TreeOperation::tr("Build Spatial Keyframes"), [&](SpatialPoseTree& t) {
        std::string error;
        const int index = TreeOperation::ensureClip(t, clip, &error);
        return error.empty() ? buildSpatialKeyframes(t, index, options, parent) : error;
    });
}

std::unique_ptr<DocumentCommand> editBranch(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    MotionEdit edit;
    edit.branch = op.text(QStringLiteral("branch")).toStdString();
    const QString mode = op.text(QStringLiteral("mode"), QStringLiteral("interpolate"));
    if (mode == QLatin1String("displace"))
        edit.mode = PoseTreeBranch::Mode::Displace;
    else if (mode != QLatin1String("interpolate") && op.ok())
        op.fail(TreeOperation::tr("\"mode\" must be interpolate or displace, not \"%1\"").arg(mode));
    // The node's motion: the frames its cursor track plays (SpatialPoseTree::play's grid).
    int frames = 1;
    if (op.ok() && !op.tree().node(node)->cursor.empty()) {
        const CursorTrack& track = op.tree().node(node)->cursor;
        const double count = std::floor((track.endTime() - track.startTime()) / op.tree().frameTime() + 1e-6) + 1.0;
        frames = count >= 1.0 && count <= SpatialPoseTree::kMaxPlayFrames ? static_cast<int>(count) : 1;
    }
    edit.from = op.integer(QStringLiteral("from"), std::nullopt, 0, frames - 1);
    edit.to = op.integer(QStringLiteral("to"), std::nullopt, 0, frames - 1);
    edit.frame = op.integer(QStringLiteral("frame"), std::nullopt, 0, frames - 1);
    if (op.ok() && (edit.to <= edit.from || edit.frame < edit.from || edit.frame > edit.to))
        op.fail(TreeOperation::tr("\"from\" < \"to\" and \"frame\" between them, not %1, %2, %3")
                    .arg(edit.from)
                    .arg(edit.to)
                    .arg(edit.frame));
    const TreePoseChoice pose = op.pose(QStringLiteral("pose"));
    edit.pose = pose.pose;
    if (op.p().has(QStringLiteral("at")))
        edit.at = op.position(QStringLiteral("at"), op.ok() ? op.tree().node(node)->dims : 2);
    return op.edit(TreeOperation::tr("Edit Motion of \"%1\" (branch \"%2\")")
                       .arg(nodeName(op, node), QString::fromStdString(edit.branch)),
                   [&](SpatialPoseTree& t) { return editMotion(t, node, edit); });
}

std::unique_ptr<DocumentCommand> blend(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const QString a = op.text(QStringLiteral("a"), QString());
    const QString b = op.text(QStringLiteral("b"));
    const double weight = op.p().number(QStringLiteral("weight"), 0.5, 0.0, 1.0);
    const QString name = op.text(QStringLiteral("name"));
    return op.edit(TreeOperation::tr("Blend Branches of \"%1\"").arg(nodeName(op, node)), [&](SpatialPoseTree& t) {
        return blendBranches(t, node, a.toStdString(), b.toStdString(), weight, name.toStdString());
    });
}

std::unique_ptr<DocumentCommand> removeBranch(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"));
    const QString branch = op.text(QStringLiteral("branch"));
    return op.edit(TreeOperation::tr("Delete Branch \"%1\" of \"%2\"").arg(branch, nodeName(op, node)),
                   [&](SpatialPoseTree& t) { return t.removeBranch(node, branch.toStdString()); });
}

QStringList keys(std::initializer_list<const char*> names)
{
    QStringList out;
    for (const char* n : names)
        out << QString::fromLatin1(n);
    return out;
}

}  // namespace

const std::vector<TreeActionEntry>& treeActions()
{
    static const std::vector<TreeActionEntry> actions = {
        {"add-node", addNode, keys({"name", "parent", "dims"})},
        {"remove-node", removeNode, keys({"node"})},
        {"rename-node", renameNode, keys({"node", "name"})},
        {"reparent-node", reparentNode, keys({"node", "parent"})},
        {"set-dims", setDims, keys({"node", "dims"})},
        {"set-mask", setMask, keys({"node", "joints"})},
        {"add-target", addTarget, keys({"node", "at", "pose", "child"})},
        {"move-target", moveTarget, keys({"node", "target", "to"})},
        {"set-target-pose", setTargetPose, keys({"node", "target", "pose"})},
        {"remove-target", removeTarget, keys({"node", "target"})},
        {"relocate", relocate, keys({"node", "target", "to", "others"})},
        {"split", split, keys({"node", "k", "seed"})},
        {"cursor-key", cursorKey, keys({"node", "time", "at"})},
        {"remove-cursor-key", removeCursorKey, keys({"node", "time"})},
        {"cursor-path", cursorPath, keys({"node", "keys"})},
        {"cursor-timing", cursorTiming, keys({"node", "timing"})},
        {"embed", embed, keys({"clip", "layout", "from", "to", "parent"})},
        {"keyframe", keyframe,
         keys({"clip", "keys", "ratio", "layout", "projection", "metric", "inBetween", "parent"})},
        {"edit-branch", editBranch, keys({"node", "branch", "mode", "from", "to", "frame", "pose", "at"})},
        {"blend-branches", blend, keys({"node", "a", "b", "weight", "name"})},
        {"remove-branch", removeBranch, keys({"node", "branch"})},
        {"bake", bake, keys({"node", "branch", "name"})},
    };
    return actions;
}

}  // namespace kinema::intern
