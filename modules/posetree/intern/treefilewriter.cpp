// Writing pose tree files (posetreefile.h): each subtree file first, then the
// file that refers to it, each through QSaveFile.

#include "treefile.h"
#include "treejson.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QSaveFile>

#include <algorithm>
#include <map>
#include <set>

namespace kinema {

namespace {

QJsonArray numbers(std::initializer_list<double> values)
{
    QJsonArray out;
    for (double v : values)
        out.append(v);
    return out;
}

QJsonArray position(const Eigen::Vector3d& p, int dims)
{
    return dims == 2 ? numbers({p.x(), p.y()}) : numbers({p.x(), p.y(), p.z()});
}

QJsonObject cursorJson(const CursorTrack& track)
{
    QJsonObject cursor;
    QJsonArray keys;
    for (int k = 0; k < track.keyCount(); ++k) {
        const Eigen::Vector3d& p = track.positions()[static_cast<size_t>(k)];
        keys.append(numbers({track.times()[static_cast<size_t>(k)], p.x(), p.y(), p.z()}));
    }
    cursor["keys"] = keys;
    if (!track.timingPlayTimes().empty()) {
        QJsonArray timing;
        for (size_t i = 0; i < track.timingPlayTimes().size(); ++i)
            timing.append(numbers({track.timingPlayTimes()[i], track.timingPathTimes()[i]}));
        cursor["timing"] = timing;
    }
    return cursor;
}

void saveText(const QString& absolutePath, const std::string& name, const std::string& text)
{
    // A subtree file may sit in a folder of its own ("parts/arms.kptree.json").
    QDir().mkpath(QFileInfo(absolutePath).absolutePath());
    QSaveFile file(absolutePath);
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size()) || !file.commit())
        throw FormatError(FormatError::Kind::Io, name, 0, "cannot write: " + file.errorString().toStdString());
}

bool samePose(const Pose& a, const Pose& b)
{
    if (a.rotations.size() != b.rotations.size() || a.translations.size() != b.translations.size())
        return false;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        if (a.rotations[j].coeffs() != b.rotations[j].coeffs())
            return false;
    return a.translations == b.translations;
}

class TreeWriter {
public:
    TreeWriter(const SpatialPoseTree& tree, const QString& clipBase) : m_tree(tree)
    {
        for (const PoseTreeClip& clip : tree.clips())
            m_clipPaths.push_back(QDir::cleanPath(QDir(clipBase).absoluteFilePath(QString::fromStdString(clip.path))));
    }

    void writeFile(PoseTreeNodeId root, const QString& absolutePath, const std::string& name);

private:
    QJsonObject nodeJson(const PoseTreeNode& node, const std::map<int, int>& clipMap) const;

    const SpatialPoseTree& m_tree;
    std::vector<QString> m_clipPaths;
    std::set<QString> m_written;
};

QJsonObject TreeWriter::nodeJson(const PoseTreeNode& node, const std::map<int, int>& clipMap) const
{
    const Skeleton& skeleton = m_tree.skeleton();
    QJsonObject out;
    out["id"] = node.id;
    out["name"] = QString::fromStdString(node.name);
    out["dims"] = node.dims;
    if (!node.children.empty()) {
        QJsonArray children;
        for (PoseTreeNodeId c : node.children)
            children.append(c);
        out["children"] = children;
    }
    if (!node.mask.empty()) {
        QJsonArray mask;
        for (int j : node.mask.indices())
            if (j < skeleton.jointCount())
                mask.append(QString::fromStdString(skeleton.joint(j).name));
        out["mask"] = mask;
    }
    if (node.clip >= 0) {
        QJsonObject embedding;
        embedding["clip"] = clipMap.at(node.clip);
        embedding["firstFrame"] = node.firstFrame;
        embedding["rootPathFromClip"] = node.rootPathFromClip;
        out["embedding"] = embedding;
    }
    if (!node.cursor.empty() || !node.cursor.timingPlayTimes().empty())
        out["cursor"] = cursorJson(node.cursor);
    if (!node.branches.empty()) {
        QJsonArray branches;
        for (const PoseTreeBranch& b : node.branches) {
            QJsonObject branch;
            branch["name"] = QString::fromStdString(b.name);
            branch["mode"] = b.mode == PoseTreeBranch::Mode::Interpolate ? "interpolate" : "displace";
            branch["from"] = b.firstFrame;
            branch["to"] = b.lastFrame;
            branch["cursor"] = cursorJson(b.track);
            if (!b.sources.empty()) {
                QJsonArray sources;
                for (const std::string& source : b.sources)
                    sources.append(QString::fromStdString(source));
                branch["sources"] = sources;
            }
            branches.append(branch);
        }
        out["branches"] = branches;
    }
    QJsonArray targets;
    for (const PoseTarget& t : node.targets) {
        QJsonObject target;
        target["at"] = position(t.at, node.dims);
        if (!t.branch.empty())
            target["branch"] = QString::fromStdString(t.branch);
        if (!t.pose) {
            target["child"] = t.child;
            targets.append(target);
            continue;
        }
        const bool sourced = t.sourceClip >= 0 && t.sourceClip < static_cast<int>(m_tree.clips().size()) &&
                             t.sourceFrame >= 0 &&
                             t.sourceFrame < m_tree.clips()[static_cast<size_t>(t.sourceClip)].motion->frameCount();
        if (sourced) {
            target["clip"] = clipMap.at(t.sourceClip);
            target["frame"] = t.sourceFrame;
        }
        if (!sourced ||
            !samePose(*t.pose, m_tree.clips()[static_cast<size_t>(t.sourceClip)].motion->pose(t.sourceFrame))) {
            QJsonArray rotations, translations;
            for (const Eigen::Quaterniond& q : t.pose->rotations)
                rotations.append(numbers({q.w(), q.x(), q.y(), q.z()}));
            for (const Eigen::Vector3d& v : t.pose->translations)
                translations.append(numbers({v.x(), v.y(), v.z()}));
            QJsonObject pose;
            pose["rotations"] = rotations;
            pose["translations"] = translations;
            target["pose"] = pose;
        }
        targets.append(target);
    }
    out["targets"] = targets;
    return out;
}

void TreeWriter::writeFile(PoseTreeNodeId root, const QString& absolutePath, const std::string& name)
{
    if (!m_written.insert(absolutePath).second)
        throw FormatError(FormatError::Kind::BadInput, name, 0,
                          "two parts of the tree would be written to this one file; give each subtree a file of its "
                          "own");
    const QString directory = QFileInfo(absolutePath).absolutePath();
    // This file's nodes: the subtree from `root` down to (not into) nodes
    // that live in files of their own.
    std::vector<const PoseTreeNode*> nodes;
    std::vector<const PoseTreeNode*> stubs;
    std::vector<PoseTreeNodeId> stack{root};
    while (!stack.empty()) {
        const PoseTreeNode* node = m_tree.node(stack.back());
        stack.pop_back();
        if (node->id != root && !node->subtreeFile.empty()) {
            stubs.push_back(node);
            continue;
        }
        nodes.push_back(node);
        stack.insert(stack.end(), node->children.rbegin(), node->children.rend());
    }
    for (const PoseTreeNode* stub : stubs) {
        const QString path =
            QDir::cleanPath(QDir(directory).absoluteFilePath(QString::fromStdString(stub->subtreeFile)));
        const std::string shown = QDir::cleanPath(QFileInfo(QString::fromStdString(name)).path() + "/" +
                                                  QString::fromStdString(stub->subtreeFile))
                                      .toStdString();
        writeFile(stub->id, path, shown);
    }

    // Clips this file's nodes use, plus the tree's first, so each file
    // carries a skeleton and can be opened on its own.
    std::set<int> used;
    if (!m_tree.clips().empty())
        used.insert(0);
    bool poses = false;
    for (const PoseTreeNode* node : nodes) {
        if (node->clip >= 0)
            used.insert(node->clip);
        for (const PoseTarget& t : node->targets) {
            poses = poses || t.pose.has_value();
            if (t.pose && t.sourceClip >= 0 && t.sourceClip < static_cast<int>(m_tree.clips().size()))
                used.insert(t.sourceClip);
        }
    }
    if (poses && m_tree.clips().empty())
        throw FormatError(FormatError::Kind::BadInput, name, 0,
                          "the tree has no clip, and a tree file takes its skeleton from its clips; add one");
    std::map<int, int> clipMap;
    QJsonArray clips;
    for (int c : used) {
        clipMap[c] = static_cast<int>(clips.size());
        QJsonObject clip;
        clip["path"] = QDir(directory).relativeFilePath(m_clipPaths[static_cast<size_t>(c)]);
        clips.append(clip);
    }

    QJsonObject top;
    top["format"] = PoseTreeFile::kFormat;
    top["version"] = PoseTreeFile::kVersion;
    top["frameTime"] = m_tree.frameTime();
    QJsonArray joints;
    for (const Joint& j : m_tree.skeleton().joints())
        joints.append(QString::fromStdString(j.name));
    top["joints"] = joints;
    top["clips"] = clips;
    top["root"] = root;
    QJsonArray nodeArray;
    for (const PoseTreeNode* node : nodes)
        nodeArray.append(nodeJson(*node, clipMap));
    for (const PoseTreeNode* stub : stubs) {
        QJsonObject entry;
        entry["id"] = stub->id;
        entry["subtree"] = QString::fromStdString(stub->subtreeFile);
        nodeArray.append(entry);
    }
    top["nodes"] = nodeArray;

    saveText(absolutePath, name, intern::treeJson(top));
}

}  // namespace

void intern::writeTreeFile(const SpatialPoseTree& tree, const std::string& path,
                           const PoseTreeFile::WriteOptions& options)
{
    const QFileInfo info(QString::fromStdString(path));
    const QString clipBase = options.clipBase.empty() ? info.absolutePath() : QString::fromStdString(options.clipBase);
    // Subtree folders are the tree's own and are made as needed; the folder
    // the user named for the tree itself must exist, as for any other save.
    if (!QFileInfo(info.absolutePath()).isDir())
        throw FormatError(FormatError::Kind::Io, path, 0,
                          "cannot write: the folder " + info.absolutePath().toStdString() + " does not exist");
    if (tree.root() == kNoPoseTreeNode) {
        // An empty tree is still a valid file.
        QJsonObject top;
        top["format"] = PoseTreeFile::kFormat;
        top["version"] = PoseTreeFile::kVersion;
        top["frameTime"] = tree.frameTime();
        top["nodes"] = QJsonArray();
        saveText(info.absoluteFilePath(), path, intern::treeJson(top));
        return;
    }
    TreeWriter writer(tree, clipBase);
    writer.writeFile(tree.root(), QDir::cleanPath(info.absoluteFilePath()), path);
}

}  // namespace kinema
