#include "treebuild.h"

#include "progresstask.h"
#include "treefiles.h"

#include <document/document.h>
#include <document/treecommands.h>
#include <editing/posetreetechnique.h>

#include <QDir>
#include <QFileInfo>
#include <QUndoStack>

#include <algorithm>
#include <bit>
#include <cstring>
#include <optional>

namespace kinema {

namespace {

// Takes a tree out of the scratch document without copying it (a built
// node's solve can be hundreds of megabytes); the edit API is for commands.
class DetachTree : public DocumentCommand {
public:
    DetachTree(Document& document, PoseTreeId tree) : DocumentCommand(document), m_tree(tree) {}
    std::unique_ptr<DocumentTree> take() { return document().takeTree(key(), m_tree); }

private:
    PoseTreeId m_tree;
};

bool sameLayout(const Skeleton& a, const Skeleton& b)
{
    if (a.jointCount() != b.jointCount() || a.translatedJointCount() != b.translatedJointCount())
        return false;
    for (int j = 0; j < a.jointCount(); ++j)
        if (a.joint(j).name != b.joint(j).name || a.joint(j).parent != b.joint(j).parent)
            return false;
    return true;
}

bool sameFrames(const Motion& a, const Motion& b)
{
    return a.frameCount() == b.frameCount() && sameLayout(a.skeleton(), b.skeleton()) &&
           std::bit_cast<quint64>(a.frameTime()) == std::bit_cast<quint64>(b.frameTime()) &&
           std::memcmp(a.rotations().data(), b.rotations().data(), a.rotations().size() * sizeof(Eigen::Quaterniond)) ==
               0 &&
           std::memcmp(a.translations().data(), b.translations().data(),
                       a.translations().size() * sizeof(Eigen::Vector3d)) == 0;
}

// What the worker hands back: the scratch command's parts and the tree it left.
struct Built {
    RunResult result;
    QString text;
    QJsonObject operation;
    PoseTreeSnapshot before, after;
    std::unique_ptr<DocumentTree> entry;
};

}  // namespace

QString TreeBuild::clipParameter(const Clip& clip, const QString& treeFilePath)
{
    const QString absolute = QDir::cleanPath(QFileInfo(clip.sourcePath).absoluteFilePath());
    return treeFilePath.isEmpty() ? absolute : QDir(QFileInfo(treeFilePath).absolutePath()).relativeFilePath(absolute);
}

QString TreeBuild::refusal(const Document& document, PoseTreeId tree, ClipId clipId)
{
    const Clip* clip = document.clip(clipId);
    if (!clip)
        return tr("Choose a clip.");
    if (clip->motion.frameCount() < 2)
        return tr("“%1” has fewer than two frames.").arg(clip->name);
    if (clip->sourcePath.isEmpty() || !QFileInfo(clip->sourcePath).isFile())
        return tr("“%1” has no file: a pose tree takes its clips from their files. Export the clip, then import "
                  "that file.")
            .arg(clip->name);
    if (tree == kNoPoseTree)
        return {};
    const DocumentTree* entry = document.tree(tree);
    if (!entry)
        return tr("Choose a pose tree.");
    const Skeleton& skeleton = entry->tree.skeleton();
    if (skeleton.jointCount() > 0 && !sameLayout(skeleton, clip->motion.skeleton()))
        return tr("“%1” has another skeleton than tree “%2” (%3 joints, the tree's %4).")
            .arg(clip->name, entry->name)
            .arg(clip->motion.jointCount())
            .arg(skeleton.jointCount());
    return {};
}

TreeBuild::Result TreeBuild::run(PoseTreeId tree, ClipId clipId, QJsonObject operation, const QString& label)
{
    Result result;
    result.message = refusal(m_document, tree, clipId);
    if (!result.message.isEmpty())
        return result;
    const Clip& clip = *m_document.clip(clipId);
    result.newTree = tree == kNoPoseTree;
    DocumentTree scratchEntry = result.newTree ? PoseTreeFiles::emptyTreeOf(clip) : *m_document.tree(tree);
    operation[QStringLiteral("technique")] = QString::fromLatin1(PoseTreeTechnique::kId);
    operation[QStringLiteral("clip")] = clipParameter(clip, scratchEntry.filePath);
    operation.remove(QStringLiteral("tree"));
    const QString documentFile = m_document.fileName();

    // Anything that changes the document meanwhile (only what no user input
    // starts can: the progress dialog is application-modal) makes the copy stale.
    bool stale = false;
    const QMetaObject::Connection watch =
        QObject::connect(&m_document, &Document::changed, [&stale](const DocumentChange&) { stale = true; });
    Built built;
    ProgressTask task(m_parent, label);
    const bool finished = task.run([&](const ProgressTask::Report& report) {
        Document scratch;
        std::vector<DocumentTree> trees;
        trees.push_back(std::move(scratchEntry));
        scratch.reset({}, std::move(trees), {}, documentFile);
        PoseTreeTechnique technique;
        technique.setProgress(report);
        try {
            built.result = technique.run(scratch, kNoClip, operation);
        } catch (const std::exception& e) {
            built.result = RunResult::failure(QString::fromLocal8Bit(e.what()));
        }
        const auto* command = dynamic_cast<const PoseTreeEditCommand*>(scratch.undoStack().command(0));
        if (!built.result.ok || !command)
            return;
        built.text = command->text();
        built.operation = command->operation();
        built.before = command->before();
        built.after = command->after();
        built.entry = DetachTree(scratch, scratch.treeIds().front()).take();
    });
    QObject::disconnect(watch);
    if (!finished) {
        result.cancelled = true;
        result.message = tr("Cancelled: nothing was added.");
        return result;
    }
    if (!built.result.ok || !built.entry) {
        result.message = built.result.message;
        return result;
    }
    if (stale || (!result.newTree && !m_document.tree(tree))) {
        result.message = tr("The document changed while the node was being built; nothing was added. Try again.");
        return result;
    }
    // The new node: the one the edit touched that was not there before.
    SpatialPoseTree& builtTree = built.entry->tree;
    for (PoseTreeNodeId id : built.before.absent)
        if (builtTree.node(id))
            result.node = id;
    const PoseTreeNode* node = builtTree.node(result.node);
    if (!node || node->clip < 0 || node->clip >= int(builtTree.clips().size())) {
        result.message = tr("The build made no node.");
        return result;
    }
    // The tree plays its clip's file; a document clip edited since it was
    // read is not what the node would hold.
    if (!sameFrames(*builtTree.clips()[size_t(node->clip)].motion, clip.motion)) {
        result.message = tr("“%1” has edits its file %2 does not hold, and a pose tree takes its clips from their "
                            "files. Export the clip, then build from that file.")
                             .arg(clip.name, QDir::toNativeSeparators(clip.sourcePath));
        return result;
    }

    QUndoStack& stack = m_document.undoStack();
    if (result.newTree) {
        stack.beginMacro(built.text);
        auto* add = new AddTreeCommand(m_document, PoseTreeFiles::emptyTreeOf(clip));
        tree = add->treeId();
        stack.push(add);
    }
    // As the technique records it: a script names the tree only when the
    // document holds several (the scratch held one).
    QJsonObject recorded = built.operation;
    if (m_document.treeIds().size() > 1)
        recorded[QStringLiteral("tree")] = tree;
    std::string error;
    auto command = PoseTreeEditCommand::run(
        m_document, tree, built.text,
        [&built, &builtTree](SpatialPoseTree& t) {
            t.restore(built.after);
            t = std::move(builtTree);
            return std::string();
        },
        recorded, &error);
    const bool made = command != nullptr;
    if (made)
        stack.push(command.release());
    if (result.newTree) {
        stack.endMacro();
        // Not reached while restore announces the nodes it puts back; if it
        // were, the tree made for the node goes again.
        if (!made)
            stack.undo();
    }
    if (!made) {
        result.message = QString::fromStdString(error);
        return result;
    }
    result.ok = true;
    result.tree = tree;
    m_document.selection().setTree(tree);
    m_document.selection().setNode(result.node);
    return result;
}

}  // namespace kinema
