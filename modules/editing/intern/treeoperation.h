#pragma once

// What the actions of the "posetree" technique share: the tree an operation
// names, and readers for its nodes, positions, poses and clips, each
// recording the value it settled on in the operation.

#include <document/documentcommand.h>
#include <document/documenttree.h>
#include <editing/parameterreader.h>

#include <QCoreApplication>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace kinema::intern {

// A clip an operation takes poses from: one of the tree's (index), or a file
// the tree does not hold yet (index -1, `motion` read from `path`).
struct TreeClipChoice {
    int index = -1;
    std::string path;  // absolute
    std::shared_ptr<const Motion> motion;
};

struct TreePoseChoice {
    Pose pose;
    TreeClipChoice clip;  // motion null and index -1: an explicit pose
    int frame = -1;
};

class TreeOperation {
    Q_DECLARE_TR_FUNCTIONS(kinema::PoseTreeTechnique)
public:
    TreeOperation(Document& document, PoseTreeId tree, ParameterReader& parameters, quint64 dragId)
        : m_document(document), m_tree(tree), m_p(parameters), m_dragId(dragId)
    {
    }

    Document& document() const { return m_document; }
    PoseTreeId treeId() const { return m_tree; }
    const DocumentTree& entry() const { return *m_document.tree(m_tree); }
    const SpatialPoseTree& tree() const { return entry().tree; }
    ParameterReader& p() const { return m_p; }
    quint64 dragId() const { return m_dragId; }
    bool ok() const { return m_p.ok(); }
    bool fail(const QString& message) const { return m_p.fail(message); }
    // PoseTreeTechnique::setProgress's callback, for the engine steps that take it.
    const std::function<bool(double)>& progress() const { return m_progress; }
    void setProgress(std::function<bool(double)> progress) { m_progress = std::move(progress); }

    // --- readers; each fails the reader with a message and returns a fallback ---
    // A node by id (number) or name (string); kNoPoseTreeNode when absent
    // and `optional`, or once failed. Recorded as its id.
    // "node" and "parent" name nodes the edit changes: refused when they live
    // in a read-only file of a tree that guards them (refuseLocked), unless
    // the action only reads the node (`readsOnly`, e.g. a bake).
    PoseTreeNodeId node(const QString& key, bool optional = false, bool readsOnly = false) const;
    // Fails when `node` lives in a file that cannot be written and the tree
    // refuses edits there (DocumentTree::refuseReadOnlyFiles).
    bool refuseLocked(PoseTreeNodeId node) const;
    // A node's target index.
    int target(const QString& key, PoseTreeNodeId node) const;
    // `dims` numbers, each within the tree file's bound.
    Eigen::Vector3d position(const QString& key, int dims) const;
    QString text(const QString& key, std::optional<QString> fallback = std::nullopt) const;
    int integer(const QString& key, std::optional<int> fallback, int min, int max) const;
    // A non-negative time in seconds within the tree file's bound.
    double time(const QString& key) const;
    // A clip file, relative to the tree's folder (or absolute).
    TreeClipChoice clip(const QString& key) const;
    // {"clip": PATH, "frame": F} or {"rotations": [...], "translations": [...]}.
    TreePoseChoice pose(const QString& key) const;
    // The folder clip paths are relative to: the tree file's, else the
    // project's, else the working folder.
    QString folder() const;

    // --- commands ---
    // Runs `edit` as a PoseTreeEditCommand (with the clip of `pose` added
    // first when the tree lacks it); nullptr after failing the reader.
    std::unique_ptr<DocumentCommand> edit(const QString& text,
                                          const std::function<std::string(SpatialPoseTree&)>& edit) const;
    // Adds the clip of `choice` to `tree` when it is new; its index, or -1
    // with *error.
    static int ensureClip(SpatialPoseTree& tree, const TreeClipChoice& choice, std::string* error);

private:
    Document& m_document;
    PoseTreeId m_tree;
    ParameterReader& m_p;
    quint64 m_dragId;
    std::function<bool(double)> m_progress;
};

// Plays a node's path (or branch) into a new clip of the document (treebake.cpp).
std::unique_ptr<DocumentCommand> bake(const TreeOperation& op);

// One action: reads its parameters and returns its command, already applied
// (nullptr after failing the reader).
using TreeAction = std::unique_ptr<DocumentCommand> (*)(const TreeOperation& op);
struct TreeActionEntry {
    const char* name;
    TreeAction run;
    QStringList keys;  // besides technique, action, tree, dragId
};
const std::vector<TreeActionEntry>& treeActions();

}  // namespace kinema::intern
