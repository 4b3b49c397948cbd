// kinema-cli posetree: pose trees without a window. Embedding, spatial
// keyframes, playing, editing by branches, splitting, location suggestion
// and a JSON summary, each a thin layer over modules/posetree.

#include "commands.h"

#include <document/documentcommand.h>
#include <editing/posetreetechnique.h>
#include <editing/techniqueregistry.h>
#include <formats/formaterror.h>
#include <formats/motionio.h>
#include <posetree/hierarchysplit.h>
#include <posetree/motionembedding.h>
#include <posetree/posetreefile.h>
#include <synthesis/rbfinterpolator.h>

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QRegularExpression>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace kinema::cli {

namespace {

std::string absolutePath(const std::string& path)
{
    return QFileInfo(QString::fromStdString(path)).absoluteFilePath().toStdString();
}

std::string directoryOf(const std::string& path)
{
    return QFileInfo(QString::fromStdString(path)).absoluteDir().absolutePath().toStdString();
}

// The shortest decimal that reads back as `value` ("1e+308", "0.0333").
std::string decimal(double value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string outputArgument(const CliArgs& args)
{
    const auto out = args.value("output");
    if (!out || out->empty())
        throw UsageError("missing -o OUT");
    return *out;
}

// A refusal of the engine: the input cannot be used as asked.
[[noreturn]] void refuse(const std::string& what, const std::string& why)
{
    throw ExitError(kExitBadInput, what + ": " + why);
}

// The tree's clips are read as the command's other clips are (--allow-truncated,
// warnings). The tree file's error about a truncated clip carries the clip's
// counts, so main() can say what --allow-truncated would keep.
SpatialPoseTree readTree(const std::string& path, const CliArgs& args)
{
    std::optional<Truncation> truncation;
    PoseTreeFile::ReadOptions options;
    options.loadClip = [&args, &truncation](const std::string& clip) {
        try {
            return std::make_shared<const Motion>(readClip(clip, args));
        } catch (const FormatError& e) {
            truncation = e.truncation();
            throw;
        }
    };
    try {
        return PoseTreeFile::read(path, options);
    } catch (const FormatError& e) {
        if (!truncation || e.truncation())
            throw;
        throw FormatError(e.kind(), e.file(), e.line(), e.reason(), truncation);
    }
}

void writeTree(const SpatialPoseTree& tree, const std::string& path, const std::string& clipBase = {})
{
    PoseTreeFile::WriteOptions options;
    options.clipBase = clipBase;
    PoseTreeFile::write(tree, path, options);
}

// A tree of the clip's skeleton holding the clip, by absolute path (the file
// writes it relative to itself).
SpatialPoseTree treeForClip(const std::string& path, Motion motion)
{
    SpatialPoseTree tree(motion.skeleton());
    tree.setFrameTime(motion.frameTime());
    if (std::string error =
            tree.addClip(PoseTreeClip{absolutePath(path), std::make_shared<const Motion>(std::move(motion))});
        !error.empty())
        refuse(path, error);
    return tree;
}

PoseTreeNodeId nodeArgument(const CliArgs& args, const SpatialPoseTree& tree, const std::string& treePath)
{
    if (!args.has("node")) {
        if (tree.root() == kNoPoseTreeNode)
            refuse(treePath, "the tree has no nodes");
        return tree.root();
    }
    const int id = *args.integer("node");
    if (!tree.node(id)) {
        std::string ids;
        for (PoseTreeNodeId n : tree.nodeIds())
            ids.append(ids.empty() ? "" : " ").append(std::to_string(n));
        throw UsageError("--node " + std::to_string(id) + " is not a node of " + treePath + " (nodes: " + ids + ")");
    }
    return id;
}

bool sameLayout(const Skeleton& a, const Skeleton& b)
{
    if (a.jointCount() != b.jointCount() || a.translatedJointCount() != b.translatedJointCount())
        return false;
    for (int j = 0; j < a.jointCount(); ++j)
        if (a.joint(j).name != b.joint(j).name || a.joint(j).parent != b.joint(j).parent ||
            a.joint(j).channels != b.joint(j).channels)
            return false;
    return true;
}

// CLIP:FRAME, the clip of the tree's skeleton.
Pose poseArgument(const CliArgs& args, const SpatialPoseTree& tree)
{
    const auto text = args.value("pose");
    if (!text)
        throw UsageError("missing --pose CLIP:FRAME");
    const size_t colon = text->find_last_of(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == text->size())
        throw UsageError("--pose must be CLIP:FRAME, not '" + *text + "'");
    const std::string path = text->substr(0, colon);
    const int frame = CliArgs::parseInteger(text->substr(colon + 1), "--pose frame");
    const Motion motion = loadMotion(path, args);
    if (frame < 0 || frame >= motion.frameCount())
        throw UsageError("--pose frame " + std::to_string(frame) + " is outside " + path + " (frames 0.." +
                         std::to_string(motion.frameCount() - 1) + ")");
    if (!sameLayout(motion.skeleton(), tree.skeleton()))
        refuse(path, "its skeleton is not the tree's (joints, parents and channels must match)");
    return motion.pose(frame);
}

std::optional<Eigen::Vector3d> atArgument(const CliArgs& args, int dims)
{
    const auto text = args.value("at");
    if (!text)
        return std::nullopt;
    std::vector<double> values;
    size_t start = 0;
    while (start <= text->size()) {
        const size_t comma = text->find(',', start);
        const std::string part = text->substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        values.push_back(CliArgs::parseNumber(part, "--at"));
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    if (static_cast<int>(values.size()) != dims)
        throw UsageError("--at needs " + std::to_string(dims) + " numbers (x,y" + (dims == 3 ? ",z" : "") +
                         ") for this node, got " + std::to_string(values.size()));
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    for (int d = 0; d < dims; ++d) {
        // What a tree file may hold: the tree written must read back.
        if (std::abs(values[static_cast<size_t>(d)]) > PoseTreeFile::kMaxMagnitude)
            throw UsageError("--at " + *text + ": " + decimal(values[static_cast<size_t>(d)]) + " is beyond the " +
                             decimal(PoseTreeFile::kMaxMagnitude) + " a pose tree's positions may reach");
        at[d] = values[static_cast<size_t>(d)];
    }
    return at;
}

QJsonArray positionArray(const Eigen::Vector3d& at, int dims)
{
    QJsonArray array;
    for (int d = 0; d < dims; ++d)
        array.append(at[d]);
    return array;
}

// The frames playing `track` gives (SpatialPoseTree::play's grid), in a
// double: absurd times or frame times must not overflow the count.
double playFrames(const SpatialPoseTree& tree, const CursorTrack& track)
{
    if (track.empty())
        return 0.0;
    const double frames = std::floor((track.endTime() - track.startTime()) / tree.frameTime() + 1e-6) + 1.0;
    return std::isfinite(frames) ? frames : std::numeric_limits<double>::infinity();
}

// Refuses a track play() would not play, naming why, before any frame is made.
void checkPlayable(const SpatialPoseTree& tree, const CursorTrack& track, const std::string& treePath,
                   const std::string& what)
{
    const double frames = playFrames(tree, track);
    if (!(frames <= SpatialPoseTree::kMaxPlayFrames))
        refuse(treePath, what + " lasts " + decimal(track.endTime() - track.startTime()) + " s, which at " +
                             decimal(tree.frameTime()) + " s per frame is " + decimal(frames) + " frames; at most " +
                             std::to_string(SpatialPoseTree::kMaxPlayFrames) + " can be played");
}

int nodeFrameCount(const SpatialPoseTree& tree, const PoseTreeNode& node)
{
    const double frames = playFrames(tree, node.cursor);
    return frames <= SpatialPoseTree::kMaxPlayFrames ? static_cast<int>(frames) : 0;
}

int runEmbed(const CliArgs& args)
{
    args.expectPositionals(2, 2);
    const std::string clipPath = args.positional(1, "CLIP");
    const std::string out = outputArgument(args);
    const std::string layout = args.value("layout").value_or("pca2");
    Motion motion = loadMotion(clipPath, args);
    EmbeddingOptions options;
    if (layout == "pca2") {
        options.layout = EmbeddingOptions::Layout::Pca2;
    } else if (layout == "pca3") {
        options.layout = EmbeddingOptions::Layout::Pca3;
    } else if (layout.rfind("joint:", 0) == 0) {
        options.layout = EmbeddingOptions::Layout::JointPath;
        options.joint = motion.skeleton().findJoint(layout.substr(6));
        if (options.joint < 0)
            throw UsageError("--layout " + layout + ": " + clipPath + " has no joint '" + layout.substr(6) + "'");
    } else {
        throw UsageError("--layout must be pca2, pca3 or joint:NAME, not '" + layout + "'");
    }
    if (args.has("from") || args.has("to")) {
        options.first = args.has("from") ? frameArgument(args, "from", motion, "first frame") : 0;
        options.last = args.has("to") ? frameArgument(args, "to", motion, "last frame") : motion.frameCount() - 1;
        if (options.last < options.first)
            throw UsageError("--to must not come before --from");
    }
    SpatialPoseTree tree = treeForClip(clipPath, std::move(motion));
    PoseTreeNodeId id = kNoPoseTreeNode;
    {
        Progress progress("embed");
        options.progress = progress.callback();
        if (std::string error = embedMotion(tree, 0, options, kNoPoseTreeNode, &id); !error.empty())
            refuse(clipPath, error);
    }
    writeTree(tree, out);
    const PoseTreeNode* node = tree.node(id);
    if (args.flag("json")) {
        printJson(QJsonObject{{"node", id},
                              {"name", QString::fromStdString(node->name)},
                              {"dims", node->dims},
                              {"frames", node->cursor.keyCount()},
                              {"targets", static_cast<int>(node->targets.size())}});
        return kExitOk;
    }
    std::printf("node %d '%s': %d frames as %zu targets in %dD, written to %s\n", id, node->name.c_str(),
                node->cursor.keyCount(), node->targets.size(), node->dims, out.c_str());
    return kExitOk;
}

int runKeyframe(const CliArgs& args)
{
    args.expectPositionals(2, 2);
    const std::string clipPath = args.positional(1, "CLIP");
    const std::string out = outputArgument(args);
    SpatialKeyframeOptions options;
    const std::string keys = args.value("keys").value_or("simplify");
    const auto method = KeyPoseExtractor::methodFromName(keys);
    if (!method)
        throw UsageError("--keys must be simplify, features or cluster, not '" + keys + "'");
    options.keys = *method;
    const std::optional<std::string> projectionText = args.value("projection");
    if (projectionText) {
        const auto projection = projectionMethodFromName(*projectionText);
        if (!projection)
            throw UsageError("--projection must be force, mds, lamp or pca, not '" + *projectionText + "'");
        options.projection = *projection;
    }
    // A projection named alone asks for its layout, as before there were others.
    const std::string layout = args.value("layout").value_or(projectionText ? "projection" : "spiral");
    bool knownLayout = false;
    for (auto candidate : {SpatialKeyframeOptions::Layout::Spiral, SpatialKeyframeOptions::Layout::Projection,
                           SpatialKeyframeOptions::Layout::TimeLine})
        if (layout == keyLayoutName(candidate)) {
            options.layout = candidate;
            knownLayout = true;
        }
    if (!knownLayout)
        throw UsageError("--layout must be spiral, projection or line, not '" + layout + "'");
    if (projectionText && options.layout != SpatialKeyframeOptions::Layout::Projection)
        throw UsageError("--projection places the keys of --layout projection only, not of --layout " + layout);
    if (const auto ratio = args.number("ratio")) {
        if (!(*ratio > 0.0 && *ratio <= 1.0))
            throw UsageError("--ratio must lie in (0, 1]");
        options.ratio = *ratio;
    }
    const std::string metric = args.value("metric").value_or("positional");
    if (metric != "positional" && metric != "rotational")
        throw UsageError("--metric must be positional (eq. 1) or rotational (eq. 2), not '" + metric + "'");
    options.metric = metric == "positional" ? PoseMetric::Positional : PoseMetric::Rotational;
    const std::string inBetween = args.value("in-between").value_or("fitted");
    if (inBetween == "fitted")
        options.inBetween = SpatialKeyframeOptions::InBetween::Fitted;
    else if (inBetween == "segment")
        options.inBetween = SpatialKeyframeOptions::InBetween::Segment;
    else if (inBetween == "lamp")
        options.inBetween = SpatialKeyframeOptions::InBetween::Lamp;
    else
        throw UsageError("--in-between must be fitted, segment or lamp, not '" + inBetween + "'");

    Motion motion = loadMotion(clipPath, args);
    const Motion original = motion;
    SpatialPoseTree tree = treeForClip(clipPath, std::move(motion));
    PoseTreeNodeId id = kNoPoseTreeNode;
    Motion played;
    {
        Progress progress("spatial keyframes");
        options.progress = progress.callback();
        if (std::string error = buildSpatialKeyframes(tree, 0, options, kNoPoseTreeNode, &id); !error.empty())
            refuse(clipPath, error);
        played = tree.play(id);
    }
    writeTree(tree, out);
    std::vector<int> keyFrames;
    for (const PoseTarget& target : tree.node(id)->targets)
        keyFrames.push_back(target.sourceFrame);
    const ReconstructionError rebuilt = compareMotions(original, 0, played);
    const ReconstructionError slerp = Reconstruction::evaluate(original, keyFrames);
    const std::string layoutText = options.layout == SpatialKeyframeOptions::Layout::Projection
                                       ? std::string(projectionMethodName(options.projection))
                                       : layout;
    if (args.flag("json")) {
        QJsonArray frames;
        for (int f : keyFrames)
            frames.append(f);
        printJson(QJsonObject{{"node", id},
                              {"layout", QString::fromStdString(layoutText)},
                              {"keys", frames},
                              {"error", QJsonObject{{"mean", rebuilt.mean}, {"max", rebuilt.max}}},
                              {"slerpError", QJsonObject{{"mean", slerp.mean}, {"max", slerp.max}}}});
        return kExitOk;
    }
    std::printf("node %d: %zu key poses of %d frames, %s layout, written to %s\n", id, keyFrames.size(),
                original.frameCount(), layoutText.c_str(), out.c_str());
    std::printf(
        "rebuild     mean %.3f%%, max %.3f%% of the skeleton height (slerp from the same keys: %.3f%%, %.3f%%)\n",
        rebuilt.mean, rebuilt.max, slerp.mean, slerp.max);
    return kExitOk;
}

int runPlay(const CliArgs& args)
{
    args.expectPositionals(2, 2);
    const std::string treePath = args.positional(1, "TREE");
    const std::string out = outputArgument(args);
    if (!canWriteMotion(out))
        throw UsageError("cannot write '" + out + "': the output formats are bvh, gltf and glb");
    const SpatialPoseTree tree = readTree(treePath, args);
    const PoseTreeNodeId id = nodeArgument(args, tree, treePath);
    const std::string branch = args.value("branch").value_or("");
    const PoseTreeBranch* playedBranch = nullptr;
    if (!branch.empty()) {
        for (const PoseTreeBranch& b : tree.node(id)->branches)
            if (b.name == branch)
                playedBranch = &b;
        if (!playedBranch)
            throw UsageError("node " + std::to_string(id) + " has no branch '" + branch + "'");
    }
    if (tree.node(id)->cursor.empty())
        refuse(treePath, "node " + std::to_string(id) + " has no cursor track to play");
    checkPlayable(tree, playedBranch ? playedBranch->track : tree.node(id)->cursor, treePath,
                  "node " + std::to_string(id) + (playedBranch ? "'s branch '" + branch + "'" : "'s cursor track"));
    if (std::string error = tree.solveAll(); !error.empty())
        refuse(treePath, error);
    Motion played;
    {
        Progress progress("play");
        played = tree.play(id, branch, progress.callback());
    }
    // play() gives an empty motion for what it cannot play; a file of no
    // frames is no success.
    if (played.frameCount() == 0)
        refuse(treePath, "node " + std::to_string(id) + " played no frames");
    writeMotion(played, out);
    if (args.flag("json")) {
        printJson(QJsonObject{{"node", id}, {"frames", played.frameCount()}, {"frameTime", played.frameTime()}});
        return kExitOk;
    }
    std::printf("%d frames of node %d%s written to %s\n", played.frameCount(), id,
                branch.empty() ? "" : (" (branch " + branch + ")").c_str(), out.c_str());
    return kExitOk;
}

int runEdit(const CliArgs& args)
{
    args.expectPositionals(2, 2);
    const std::string treePath = args.positional(1, "TREE");
    const std::string out = outputArgument(args);
    SpatialPoseTree tree = readTree(treePath, args);
    const PoseTreeNodeId id = nodeArgument(args, tree, treePath);
    const PoseTreeNode& node = *tree.node(id);
    MotionEdit edit;
    const std::string mode = args.value("mode").value_or("");
    if (mode == "interpolate")
        edit.mode = PoseTreeBranch::Mode::Interpolate;
    else if (mode == "displace")
        edit.mode = PoseTreeBranch::Mode::Displace;
    else
        throw UsageError("--mode must be interpolate or displace" +
                         (mode.empty() ? std::string() : ", not '" + mode + "'"));
    const int frames = nodeFrameCount(tree, node);
    auto frame = [&](const char* name) {
        const auto value = args.integer(name);
        if (!value)
            throw UsageError(std::string("missing --") + name);
        if (*value < 0 || *value >= frames)
            throw UsageError(std::string("--") + name + " " + std::to_string(*value) + " is outside node " +
                             std::to_string(id) + "'s motion (frames 0.." + std::to_string(frames - 1) + ")");
        return *value;
    };
    edit.from = frame("from");
    edit.to = frame("to");
    edit.frame = frame("frame");
    if (edit.to <= edit.from)
        throw UsageError("--to must come after --from");
    if (edit.frame < edit.from || edit.frame > edit.to)
        throw UsageError("--frame must lie in --from..--to");
    edit.branch = args.value("branch").value_or("");
    if (edit.branch.empty())
        throw UsageError("missing --branch NAME");
    edit.at = atArgument(args, node.dims);
    edit.pose = poseArgument(args, tree);
    const size_t before = node.targets.size();
    if (std::string error = editMotion(tree, id, edit); !error.empty())
        refuse(treePath, error);
    writeTree(tree, out, directoryOf(treePath));
    const PoseTreeNode& edited = *tree.node(id);
    const PoseTreeBranch& branch = edited.branches.back();
    const Eigen::Vector3d at = branch.track.positions()[static_cast<size_t>(edit.frame)];
    if (args.flag("json")) {
        printJson(QJsonObject{{"node", id},
                              {"branch", QString::fromStdString(branch.name)},
                              {"at", positionArray(at, edited.dims)},
                              {"newTargets", static_cast<int>(edited.targets.size() - before)}});
        return kExitOk;
    }
    std::printf("branch '%s' of node %d (%s, frames %d..%d, %zu new targets) written to %s\n", branch.name.c_str(), id,
                mode.c_str(), edit.from, edit.to, edited.targets.size() - before, out.c_str());
    return kExitOk;
}

int runSplit(const CliArgs& args)
{
    args.expectPositionals(2, 2);
    const std::string treePath = args.positional(1, "TREE");
    const std::string out = outputArgument(args);
    const auto k = args.integer("k");
    if (!k)
        throw UsageError("missing --k K");
    if (*k < 1)
        throw UsageError("--k must be at least 1");
    SpatialPoseTree tree = readTree(treePath, args);
    const PoseTreeNodeId id = nodeArgument(args, tree, treePath);
    std::vector<PoseTreeNodeId> children;
    if (std::string error = splitNode(tree, id, *k, {}, &children); !error.empty())
        refuse(treePath, error);
    writeTree(tree, out, directoryOf(treePath));
    if (args.flag("json")) {
        QJsonArray ids;
        for (PoseTreeNodeId c : children)
            ids.append(c);
        printJson(QJsonObject{{"node", id}, {"children", ids}});
        return kExitOk;
    }
    std::printf("node %d split into %zu children, written to %s\n", id, children.size(), out.c_str());
    return kExitOk;
}

int runSuggest(const CliArgs& args)
{
    args.expectPositionals(2, 2);
    const std::string treePath = args.positional(1, "TREE");
    const SpatialPoseTree tree = readTree(treePath, args);
    const PoseTreeNodeId id = nodeArgument(args, tree, treePath);
    const Pose pose = poseArgument(args, tree);
    if (tree.node(id)->targets.empty())
        refuse(treePath, "node " + std::to_string(id) + " has no targets to start from");
    if (std::string error = tree.solveAll(); !error.empty())
        refuse(treePath, error);
    const LocationSuggestion s = suggestLocation(tree, id, pose);
    const int dims = tree.node(id)->dims;
    if (args.flag("json")) {
        printJson(QJsonObject{{"at", positionArray(s.at, dims)}, {"error", s.error}});
        return kExitOk;
    }
    std::printf("at          %.6g, %.6g%s\n", s.at.x(), s.at.y(),
                dims == 3 ? (", " + std::to_string(s.at.z())).c_str() : "");
    std::printf("error       %.3f%% of the skeleton height (joint positions relative to the root)\n", s.error);
    return kExitOk;
}

int runTreeInfo(const CliArgs& args)
{
    args.expectPositionals(2, 2);
    const std::string treePath = args.positional(1, "TREE");
    const SpatialPoseTree tree = readTree(treePath, args);
    QJsonArray nodes;
    for (PoseTreeNodeId id : tree.nodeIds()) {
        const PoseTreeNode& node = *tree.node(id);
        QJsonArray targets;
        for (const PoseTarget& t : node.targets)
            targets.append(QJsonObject{{"at", positionArray(t.at, node.dims)},
                                       {"frame", t.sourceFrame >= 0 ? QJsonValue(t.sourceFrame) : QJsonValue()},
                                       {"child", t.child != kNoPoseTreeNode ? QJsonValue(t.child) : QJsonValue()}});
        QJsonArray branches;
        for (const PoseTreeBranch& b : node.branches)
            branches.append(QString::fromStdString(b.name));
        nodes.append(QJsonObject{{"id", id},
                                 {"name", QString::fromStdString(node.name)},
                                 {"parent", node.parent != kNoPoseTreeNode ? QJsonValue(node.parent) : QJsonValue()},
                                 {"dims", node.dims},
                                 {"targets", targets},
                                 {"branches", branches}});
    }
    if (args.flag("json")) {
        printJson(QJsonObject{{"nodes", nodes}});
        return kExitOk;
    }
    std::printf("%s: %zu nodes, %zu clips, %.6g s per frame\n", treePath.c_str(), tree.nodeIds().size(),
                tree.clips().size(), tree.frameTime());
    for (PoseTreeNodeId id : tree.nodeIds()) {
        const PoseTreeNode& node = *tree.node(id);
        std::printf("  node %d '%s'%s: %dD, %zu targets, %d cursor keys, %zu branches\n", id, node.name.c_str(),
                    node.parent == kNoPoseTreeNode ? " (root)" : (" under " + std::to_string(node.parent)).c_str(),
                    node.dims, node.targets.size(), node.cursor.keyCount(), node.branches.size());
    }
    return kExitOk;
}

// Tree edits headless, through the document and the "posetree" technique the
// window uses: the same commands, so an edit script saved in the window
// replays here to the same tree file.
int runApplyToTree(const CliArgs& args)
{
    args.expectPositionals(2, 2);
    const std::string treePath = args.positional(1, "TREE");
    const std::string out = outputArgument(args);
    const QJsonArray operations = readOperations(args);
    const qsizetype count = operations.size();
    for (qsizetype i = 0; i < count; ++i)
        if (operations[i].toObject().value(QLatin1String("technique")).toString() !=
            QLatin1String(PoseTreeTechnique::kId))
            throw ExitError(kExitBadInput,
                            "operation " + std::to_string(i + 1) + " of " + std::to_string(count) +
                                ": posetree apply runs pose tree edits ({\"technique\": \"posetree\", ...}); "
                                "edits of a clip run with kinema-cli apply");
    TechniqueRegistry registry;
    Document document;
    {
        DocumentTree entry;
        entry.name = QFileInfo(QString::fromStdString(treePath)).fileName();
        entry.filePath = QString::fromStdString(absolutePath(treePath));
        entry.tree = readTree(treePath, args);
        std::vector<DocumentTree> trees;
        trees.push_back(std::move(entry));
        document.reset({}, std::move(trees), {}, {});
    }
    QJsonArray applied;
    for (qsizetype i = 0; i < count; ++i) {
        const QJsonObject operation = operations[i].toObject();
        const int before = document.undoStack().index();
        const RunResult result = registry.runOperation(document, kNoClip, operation);
        if (!result.ok)
            throw ExitError(kExitBadInput, "operation " + std::to_string(i + 1) + " of " + std::to_string(count) +
                                               " (" + operation.value("action").toString().toStdString() +
                                               "): " + result.message.toStdString());
        QJsonArray commands;
        for (int c = before; c < document.undoStack().index(); ++c)
            commands.append(document.undoStack().command(c)->text());
        applied.append(QJsonObject{{"action", operation.value("action")}, {"commands", commands}});
    }
    const SpatialPoseTree& tree = document.tree(document.treeIds().front())->tree;
    // The document began without clips, so every clip in it now is a bake.
    const std::vector<ClipId> baked = document.clipIds();
    const std::optional<std::string> bakedFolder = args.value("baked");
    if (!baked.empty() && !bakedFolder)
        throw ExitError(kExitUsage, std::to_string(baked.size()) + " bake operation" + (baked.size() == 1 ? "" : "s") +
                                        " made clips; --baked FOLDER says where their BVH files go");
    writeTree(tree, out, directoryOf(treePath));
    QJsonArray bakedFiles;
    if (bakedFolder) {
        QStringList taken;
        for (ClipId id : baked) {
            // A clip name is the user's text: only its safe characters name the file.
            QString stem = document.clip(id)->name;
            stem.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9._-]+")), QStringLiteral("_"));
            if (stem.isEmpty() || stem.startsWith(QLatin1Char('.')))
                stem.prepend(QStringLiteral("clip"));
            QString file = stem + QStringLiteral(".bvh");
            for (int n = 2; taken.contains(file); ++n)
                file = QStringLiteral("%1-%2.bvh").arg(stem).arg(n);
            taken << file;
            const std::string path = QDir(QString::fromStdString(*bakedFolder)).filePath(file).toStdString();
            writeMotion(document.clip(id)->motion, path);
            bakedFiles.append(QString::fromStdString(path));
        }
    }
    if (args.flag("json")) {
        printJson(QJsonObject{{"input", QString::fromStdString(treePath)},
                              {"output", QString::fromStdString(out)},
                              {"nodes", static_cast<int>(tree.nodeIds().size())},
                              {"operations", applied},
                              {"baked", bakedFiles}});
        return kExitOk;
    }
    std::printf("applied %lld operation%s to %s\n", static_cast<long long>(count), count == 1 ? "" : "s",
                treePath.c_str());
    for (qsizetype i = 0; i < applied.size(); ++i) {
        const QJsonObject summary = applied[i].toObject();
        const QJsonArray commands = summary["commands"].toArray();
        std::printf("  %lld %s: %s\n", static_cast<long long>(i + 1),
                    summary["action"].toString().toStdString().c_str(),
                    commands.isEmpty() ? "no change" : commands.first().toString().toStdString().c_str());
    }
    std::printf("wrote %s (%zu nodes)\n", out.c_str(), tree.nodeIds().size());
    for (const QJsonValue& file : bakedFiles)
        std::printf("wrote %s (baked)\n", file.toString().toStdString().c_str());
    return kExitOk;
}

}  // namespace

int runPoseTree(const CliArgs& args)
{
    if (args.positionals().empty())
        throw UsageError("missing the posetree command (embed, keyframe, play, edit, split, suggest, info or apply)");
    const std::string sub = args.positionals().front();
    if (!synthesisCpuSupported())
        throw ExitError(kExitBadInput, synthesisCpuMessage());
    if (sub == "embed")
        return runEmbed(args);
    if (sub == "keyframe")
        return runKeyframe(args);
    if (sub == "play")
        return runPlay(args);
    if (sub == "edit")
        return runEdit(args);
    if (sub == "split")
        return runSplit(args);
    if (sub == "suggest")
        return runSuggest(args);
    if (sub == "info")
        return runTreeInfo(args);
    if (sub == "apply")
        return runApplyToTree(args);
    throw UsageError("unknown posetree command '" + sub +
                     "' (embed, keyframe, play, edit, split, suggest, info or apply)");
}

}  // namespace kinema::cli
