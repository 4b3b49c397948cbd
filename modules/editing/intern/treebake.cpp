// The "bake" action of the "posetree" technique: a node's path played into a
// new clip of the document (Spatial pose trees, §4: a motion made on a tree
// leaves it as a clip the timeline, the curve editor and the exporters take).

#include "treeoperation.h"

#include <document/clip.h>

namespace kinema::intern {

std::unique_ptr<DocumentCommand> bake(const TreeOperation& op)
{
    const PoseTreeNodeId node = op.node(QStringLiteral("node"), false, true);
    const QString branch = op.text(QStringLiteral("branch"), QString());
    if (!op.ok())
        return nullptr;
    const PoseTreeNode& n = *op.tree().node(node);
    const QString nodeName = QString::fromStdString(n.name);
    if (!branch.isEmpty()) {
        QStringList names;
        for (const PoseTreeBranch& b : n.branches)
            names << QString::fromStdString(b.name);
        if (!names.contains(branch)) {
            const QStringList close = ParameterReader::closeNames(names, branch);
            op.fail(close.isEmpty()
                        ? TreeOperation::tr("\"branch\": node \"%1\" has no branch \"%2\"").arg(nodeName, branch)
                        : TreeOperation::tr("\"branch\": node \"%1\" has no branch \"%2\" (did you mean %3?)")
                              .arg(nodeName, branch, close.join(QStringLiteral(", "))));
            return nullptr;
        }
    }
    const QString name =
        op.text(QStringLiteral("name"), branch.isEmpty() ? nodeName : QStringLiteral("%1 %2").arg(nodeName, branch));
    if (op.ok() && name.trimmed().isEmpty())
        op.fail(TreeOperation::tr("\"name\" must not be empty"));
    if (!op.ok())
        return nullptr;
    const CursorTrack* track = &n.cursor;
    for (const PoseTreeBranch& b : n.branches)
        if (!branch.isEmpty() && b.name == branch.toStdString())
            track = &b.track;
    if (track->empty()) {
        op.fail(
            branch.isEmpty()
                ? TreeOperation::tr("node \"%1\" has no cursor path to bake: record or embed one first").arg(nodeName)
                : TreeOperation::tr("branch \"%1\" of node \"%2\" has no path to bake").arg(branch, nodeName));
        return nullptr;
    }
    Motion motion = op.tree().play(node, branch.toStdString());
    if (motion.frameCount() == 0) {
        op.fail(TreeOperation::tr("the path of node \"%1\" spans more than %2 frames at %3 s per frame")
                    .arg(nodeName)
                    .arg(SpatialPoseTree::kMaxPlayFrames)
                    .arg(op.tree().frameTime()));
        return nullptr;
    }
    auto command = std::make_unique<AddClipCommand>(op.document(), prepareClip(std::move(motion), name, QString()));
    command->setText(TreeOperation::tr("Bake \"%1\" to Clip \"%2\"").arg(nodeName, name));
    command->setOperation(op.p().operation());
    // Applied here, as every action's command is; the push's redo then finds
    // the clip already in and does nothing.
    command->redo();
    return command;
}

}  // namespace kinema::intern
