// Writing pose tree files (posetreefile.h). A save is planned in memory
// first: every file's text, every number checked against what the reader
// accepts, every subtree file kept inside the root file's folder, and the
// texts read back by the reader itself. Only then does anything reach the
// disk, all files or none (treefilecommit.h).

#include "treechecks.h"
#include "treefile.h"
#include "treefilecommit.h"
#include "treefileinput.h"
#include "treejson.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>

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

// What the reader would refuse is refused before anything is written, by
// the value's name and the value: the same rule (numberProblem) on both sides.
[[noreturn]] void refuse(const std::string& name, const std::string& what)
{
    throw FormatError(FormatError::Kind::BadInput, name, 0, "cannot write: " + what);
}

void checkNumbers(const std::string& name, const std::string& what, std::initializer_list<double> values)
{
    int entry = 0;
    for (double v : values) {
        if (const std::string problem = intern::numberProblem(v); !problem.empty())
            refuse(name, what + " entry " + std::to_string(entry) + " " + problem);
        ++entry;
    }
}

QJsonArray position(const Eigen::Vector3d& p, int dims, const std::string& name, const std::string& what)
{
    checkNumbers(name, what, {p.x(), p.y(), dims == 2 ? 0.0 : p.z()});
    return dims == 2 ? numbers({p.x(), p.y()}) : numbers({p.x(), p.y(), p.z()});
}

QJsonObject cursorJson(const CursorTrack& track, const std::string& name, const std::string& what)
{
    QJsonObject cursor;
    QJsonArray keys;
    for (int k = 0; k < track.keyCount(); ++k) {
        const Eigen::Vector3d& p = track.positions()[static_cast<size_t>(k)];
        const double t = track.times()[static_cast<size_t>(k)];
        checkNumbers(name, what + " key " + std::to_string(k) + " [time, x, y, z]", {t, p.x(), p.y(), p.z()});
        keys.append(numbers({t, p.x(), p.y(), p.z()}));
    }
    cursor["keys"] = keys;
    if (!track.timingPlayTimes().empty()) {
        QJsonArray timing;
        for (size_t i = 0; i < track.timingPlayTimes().size(); ++i) {
            const double play = track.timingPlayTimes()[i], path = track.timingPathTimes()[i];
            checkNumbers(name, what + " timing point " + std::to_string(i), {play, path});
            timing.append(numbers({play, path}));
        }
        cursor["timing"] = timing;
    }
    return cursor;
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

// Where the bytes of `path` go: through a link, as a save to a linked file
// does (the link stays).
QString writePathOf(const QString& path)
{
    const QFileInfo info(path);
    if (!info.isSymLink())
        return path;
    return info.canonicalFilePath().isEmpty() ? QDir::cleanPath(info.symLinkTarget()) : info.canonicalFilePath();
}

class TreeWriter {
public:
    TreeWriter(const SpatialPoseTree& tree, const QString& clipBase, const QString& rootFolder)
        : m_tree(tree), m_rootFolder(rootFolder)
    {
        for (const PoseTreeClip& clip : tree.clips())
            m_clipPaths.push_back(QDir::cleanPath(QDir(clipBase).absoluteFilePath(QString::fromStdString(clip.path))));
    }

    // Plans the file of `root` and, before it, each subtree file it refers to.
    void stage(PoseTreeNodeId root, const QString& absolutePath, const std::string& name);
    const std::vector<intern::StagedFile>& files() const { return m_files; }
    // The reader's options for reading the staged files back: the tree's
    // own motions by the absolute paths the files name them by.
    PoseTreeFile::ReadOptions readBackOptions() const;
    const std::vector<QString>& clipPaths() const { return m_clipPaths; }

private:
    QJsonObject nodeJson(const PoseTreeNode& node, const std::map<int, int>& clipMap, const std::string& name) const;

    const SpatialPoseTree& m_tree;
    QString m_rootFolder;
    std::vector<QString> m_clipPaths;
    std::set<QString> m_paths;  // each file once, by name and by where its bytes go
    std::vector<intern::StagedFile> m_files;
};

PoseTreeFile::ReadOptions TreeWriter::readBackOptions() const
{
    std::map<std::string, std::shared_ptr<const Motion>> motions;
    for (size_t c = 0; c < m_clipPaths.size(); ++c)
        motions.emplace(m_clipPaths[c].toStdString(), m_tree.clips()[c].motion);
    PoseTreeFile::ReadOptions options;
    options.loadClip = [motions = std::move(motions)](const std::string& path) -> std::shared_ptr<const Motion> {
        const auto found = motions.find(path);
        return found == motions.end() ? nullptr : found->second;
    };
    return options;
}

QJsonObject TreeWriter::nodeJson(const PoseTreeNode& node, const std::map<int, int>& clipMap,
                                 const std::string& name) const
{
    const std::string what = "node " + std::to_string(node.id);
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
        out["cursor"] = cursorJson(node.cursor, name, what + " cursor");
    if (!node.branches.empty()) {
        QJsonArray branches;
        for (const PoseTreeBranch& b : node.branches) {
            QJsonObject branch;
            branch["name"] = QString::fromStdString(b.name);
            branch["mode"] = b.mode == PoseTreeBranch::Mode::Interpolate ? "interpolate" : "displace";
            branch["from"] = b.firstFrame;
            branch["to"] = b.lastFrame;
            branch["cursor"] = cursorJson(b.track, name, what + ", branch \"" + b.name + "\" cursor");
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
    for (size_t index = 0; index < node.targets.size(); ++index) {
        const PoseTarget& t = node.targets[index];
        const std::string where = what + ", target " + std::to_string(index);
        QJsonObject target;
        target["at"] = position(t.at, node.dims, name, where + " \"at\"");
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
            for (size_t j = 0; j < t.pose->rotations.size(); ++j) {
                const Eigen::Quaterniond& q = t.pose->rotations[j];
                checkNumbers(name, where + " rotation " + std::to_string(j), {q.w(), q.x(), q.y(), q.z()});
                rotations.append(numbers({q.w(), q.x(), q.y(), q.z()}));
            }
            for (size_t j = 0; j < t.pose->translations.size(); ++j) {
                const Eigen::Vector3d& v = t.pose->translations[j];
                checkNumbers(name, where + " translation " + std::to_string(j), {v.x(), v.y(), v.z()});
                translations.append(numbers({v.x(), v.y(), v.z()}));
            }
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

void TreeWriter::stage(PoseTreeNodeId root, const QString& absolutePath, const std::string& name)
{
    const QFileInfo info(absolutePath);
    const QString writePath = writePathOf(absolutePath);
    if (!m_paths.insert(absolutePath).second || (writePath != absolutePath && !m_paths.insert(writePath).second))
        refuse(name, "two parts of the tree would be written to this one file; give each subtree a file of its own");
    // Found now, not when the other files are already written.
    if (intern::fileKind(writePath.toStdString()) == intern::FileKind::Other)
        refuse(name, "there is a folder, a pipe or a device where the file would go");
    const QString directory = info.absolutePath();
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
        const std::string what = "node " + std::to_string(stub->id) + ": subtree file \"" + stub->subtreeFile + "\"";
        if (intern::isAbsoluteReference(stub->subtreeFile))
            refuse(name, what + " must be relative to the file that refers to it");
        const QString path =
            QDir::cleanPath(QDir(directory).absoluteFilePath(QString::fromStdString(stub->subtreeFile)));
        if (const std::string outside = intern::outsideFolder(m_rootFolder.toStdString(), path.toStdString());
            !outside.empty())
            refuse(name, what + " " + outside);
        const std::string shown = QDir::cleanPath(QFileInfo(QString::fromStdString(name)).path() + "/" +
                                                  QString::fromStdString(stub->subtreeFile))
                                      .toStdString();
        stage(stub->id, path, shown);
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
        refuse(name, "the tree has no clip, and a tree file takes its skeleton from its clips; add one");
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
        nodeArray.append(nodeJson(*node, clipMap, name));
    for (const PoseTreeNode* stub : stubs) {
        QJsonObject entry;
        entry["id"] = stub->id;
        entry["subtree"] = QString::fromStdString(stub->subtreeFile);
        nodeArray.append(entry);
    }
    top["nodes"] = nodeArray;
    m_files.push_back({absolutePath.toStdString(), writePath.toStdString(), name, intern::treeJson(top)});
}

}  // namespace

namespace {

// The files a write of `tree` to `path` makes, each checked and the whole
// read back by the reader in memory; nothing is written. `onDisk`: the
// folder named for the tree must exist (a save); off for texts kept
// elsewhere (a project holds its trees' files).
std::vector<intern::StagedFile> stageTree(const SpatialPoseTree& tree, const std::string& path,
                                          const PoseTreeFile::WriteOptions& options, bool onDisk,
                                          std::vector<std::string>* clipPaths)
{
    using namespace intern;
    const QFileInfo info(QString::fromStdString(path));
    const QString clipBase = options.clipBase.empty() ? info.absolutePath() : QString::fromStdString(options.clipBase);
    // Subtree folders are the tree's own and are made as needed; the folder
    // the user named for the tree itself must exist, as for any other save.
    if (onDisk && !QFileInfo(info.absolutePath()).isDir())
        throw FormatError(FormatError::Kind::Io, path, 0,
                          "cannot write: the folder " + info.absolutePath().toStdString() + " does not exist");
    if (const std::string problem = numberProblem(tree.frameTime()); !problem.empty())
        refuse(path, "the frame time " + problem);
    const QString root = QDir::cleanPath(info.absoluteFilePath());
    TreeWriter writer(tree, clipBase, QDir::cleanPath(info.absolutePath()));
    if (tree.root() == kNoPoseTreeNode) {
        // An empty tree is still a valid file.
        QJsonObject top;
        top["format"] = PoseTreeFile::kFormat;
        top["version"] = PoseTreeFile::kVersion;
        top["frameTime"] = tree.frameTime();
        top["nodes"] = QJsonArray();
        return {{root.toStdString(), writePathOf(root).toStdString(), path, intern::treeJson(top)}};
    }
    writer.stage(tree.root(), root, path);
    // One file where another needs a folder ("x" and "x/y.kptree.json")
    // would fail only at the rename, once other files were in place.
    std::set<QString> written;
    for (const StagedFile& file : writer.files())
        written.insert(QString::fromStdString(file.writePath));
    for (const StagedFile& file : writer.files())
        for (QString up = QFileInfo(QString::fromStdString(file.writePath)).path(); up.size() > 1;
             up = QFileInfo(up).path())
            if (written.count(up))
                refuse(file.name, "it would go inside " + up.toStdString() + ", another file of the tree");
    // What the reader makes of the texts is what a later read will: a tree
    // it would refuse is not written.
    std::map<std::string, std::string> texts;
    for (const StagedFile& file : writer.files())
        texts.emplace(file.path, file.text);
    try {
        readStagedTree(texts, root.toStdString(), writer.readBackOptions());
    } catch (const FormatError& error) {
        throw FormatError(FormatError::Kind::BadInput, error.file(), error.line(),
                          "cannot write: the file would not read back: " + error.reason());
    }
    if (clipPaths)
        for (const QString& c : writer.clipPaths())
            clipPaths->push_back(c.toStdString());
    return writer.files();
}

}  // namespace

void intern::writeTreeFile(const SpatialPoseTree& tree, const std::string& path,
                           const PoseTreeFile::WriteOptions& options)
{
    commitFiles(stageTree(tree, path, options, true, nullptr));
}

PoseTreeFile::Staged intern::stageTreeFiles(const SpatialPoseTree& tree, const std::string& path,
                                            const PoseTreeFile::WriteOptions& options)
{
    PoseTreeFile::Staged staged;
    for (StagedFile& file : stageTree(tree, path, options, false, &staged.clipPaths))
        staged.files.emplace_back(std::move(file.path), std::move(file.text));
    return staged;
}

}  // namespace kinema
