// Reading pose tree files (posetreefile.h): one FileScope per file for the
// messages, one TreeReader for the whole tree across its subtree files.

#include "treefile.h"
#include "treejson.h"

#include <formats/motionio.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace kinema {

namespace {

constexpr qint64 kMaxFileBytes = qint64(1) << 30;

std::string str(const QString& s)
{
    return s.toStdString();
}

// One file being read: its text and name for messages, and typed access to
// its values that refuses with a message instead of guessing.
struct FileScope {
    std::string name;  // as the user or the referring file names it
    std::string absolutePath;
    std::string directory;
    std::string text;

    [[noreturn]] void fail(int line, const std::string& what) const
    {
        throw FormatError(FormatError::Kind::BadInput, name, line, what);
    }
    int lineOfNode(int id) const { return intern::lineOfKeyValue(text, "id", std::to_string(id)); }

    double number(const QJsonValue& v, int line, const std::string& what) const
    {
        if (!v.isDouble())
            fail(line, what + " must be a number");
        const double d = v.toDouble();
        if (!std::isfinite(d))
            fail(line, what + " is not finite");
        return d;
    }
    int integer(const QJsonValue& v, int line, const std::string& what) const
    {
        if (!v.isDouble())
            fail(line, what + " must be an integer");
        const double d = v.toDouble();
        if (!std::isfinite(d) || d != std::floor(d) || d < -2147483648.0 || d > 2147483647.0)
            fail(line, what + " must be an integer");
        return static_cast<int>(d);
    }
    std::string string(const QJsonValue& v, int line, const std::string& what) const
    {
        if (!v.isString())
            fail(line, what + " must be a string");
        return str(v.toString());
    }
    QJsonArray array(const QJsonValue& v, int line, const std::string& what) const
    {
        if (!v.isArray())
            fail(line, what + " must be an array");
        return v.toArray();
    }
    QJsonObject object(const QJsonValue& v, int line, const std::string& what) const
    {
        if (!v.isObject())
            fail(line, what + " must be an object");
        return v.toObject();
    }
    Eigen::Vector3d vector(const QJsonValue& v, int count, int line, const std::string& what) const
    {
        const QJsonArray a = array(v, line, what);
        if (a.size() != count)
            fail(line, what + " must have " + std::to_string(count) + " numbers, not " + std::to_string(a.size()));
        Eigen::Vector3d out = Eigen::Vector3d::Zero();
        for (int i = 0; i < count; ++i)
            out[i] = number(a[i], line, what + " entry " + std::to_string(i));
        return out;
    }
};

// The tree's messages start with the tree's own node id, which the reader
// of the file does not know; the caller puts the file's id in its place.
std::string withoutNodePrefix(const std::string& problem, PoseTreeNodeId treeId)
{
    const std::string prefix = "node " + std::to_string(treeId) + ": ";
    return problem.rfind(prefix, 0) == 0 ? problem.substr(prefix.size()) : problem;
}

class TreeReader {
public:
    TreeReader(const PoseTreeFile::ReadOptions& options, std::string topDirectory)
        : m_options(options), m_topDirectory(std::move(topDirectory))
    {
    }

    SpatialPoseTree tree;

    // Reads one file; its root becomes a child of `parent`. Returns that root's id.
    PoseTreeNodeId readFile(const std::string& absolutePath, const std::string& name, PoseTreeNodeId parent, int depth);

private:
    struct Created {
        int fileId;
        PoseTreeNodeId treeId;
        QJsonObject object;
        std::vector<int> children;  // file ids
        size_t offset;              // of the node's object in the text (npos: not found)
    };
    // Lines of one entry of a list in a node ("targets", "branches"): where
    // it starts, and its "at" (the start where it has none).
    struct EntryLines {
        int start;
        int at;
    };

    void readClips(FileScope& file, const QJsonObject& top, std::vector<int>& clipMap);
    void readNodeSettings(const FileScope& file, const Created& node, const std::vector<int>& clipMap,
                          const std::map<int, PoseTreeNodeId>& ids);
    CursorTrack readCursor(const FileScope& file, const QJsonValue& value, int line, const std::string& what) const;
    PoseTarget readTarget(const FileScope& file, const QJsonValue& value, const Created& node, int dims, int index,
                          EntryLines lines, const std::vector<int>& clipMap,
                          const std::map<int, PoseTreeNodeId>& ids) const;
    std::vector<EntryLines> entryLines(const FileScope& file, const Created& node, const char* list,
                                       qsizetype count) const;

    const PoseTreeFile::ReadOptions& m_options;
    std::string m_topDirectory;
    std::map<std::string, int> m_clipIndex;  // absolute path -> tree clip
    std::vector<std::string> m_stack;        // files being read, for cycles
};

void TreeReader::readClips(FileScope& file, const QJsonObject& top, std::vector<int>& clipMap)
{
    if (!top.contains("clips"))
        return;
    const int line = intern::lineOfKey(file.text, "clips");
    const QJsonArray clips = file.array(top.value("clips"), line, "\"clips\"");
    for (qsizetype i = 0; i < clips.size(); ++i) {
        const std::string what = "clip " + std::to_string(i);
        const QJsonObject clip = file.object(clips[i], line, what);
        const std::string path = file.string(clip.value("path"), line, what + " \"path\"");
        const int pathLine = std::max(line, intern::lineOfKeyValue(file.text, "path", "\"" + path + "\""));
        if (path.empty())
            file.fail(pathLine, what + " has an empty path");
        const QString absolute = QDir::cleanPath(
            QDir(QString::fromStdString(file.directory)).absoluteFilePath(QString::fromStdString(path)));
        const std::string key = str(absolute);
        const auto known = m_clipIndex.find(key);
        if (known != m_clipIndex.end()) {
            clipMap.push_back(known->second);
            continue;
        }
        if (!QFileInfo(absolute).isFile())
            file.fail(pathLine, "clip \"" + path + "\" not found (looked for " + key + ")");
        std::shared_ptr<const Motion> motion;
        try {
            motion = m_options.loadClip ? m_options.loadClip(key) : std::make_shared<const Motion>(readMotion(key));
        } catch (const FormatError& error) {
            file.fail(pathLine, "clip \"" + path + "\" could not be read: " + error.what());
        }
        if (!motion)
            file.fail(pathLine, "clip \"" + path + "\" could not be read");
        const std::string relative = str(QDir(QString::fromStdString(m_topDirectory)).relativeFilePath(absolute));
        int index = -1;
        const std::string problem = tree.addClip(PoseTreeClip{relative, motion}, &index);
        if (!problem.empty())
            file.fail(pathLine, "skeleton mismatch: " + problem);
        m_clipIndex[key] = index;
        clipMap.push_back(index);
    }
}

CursorTrack TreeReader::readCursor(const FileScope& file, const QJsonValue& value, int line,
                                   const std::string& what) const
{
    const QJsonObject cursor = file.object(value, line, what);
    std::vector<double> times;
    std::vector<Eigen::Vector3d> positions;
    if (cursor.contains("keys")) {
        const QJsonArray keys = file.array(cursor.value("keys"), line, what + " \"keys\"");
        for (qsizetype k = 0; k < keys.size(); ++k) {
            const std::string key = what + " key " + std::to_string(k);
            const QJsonArray entry = file.array(keys[k], line, key);
            if (entry.size() != 3 && entry.size() != 4)
                file.fail(line, key + " must be [time, x, y] or [time, x, y, z]");
            const double t = file.number(entry[0], line, key + " time");
            Eigen::Vector3d p = Eigen::Vector3d::Zero();
            for (qsizetype c = 1; c < entry.size(); ++c)
                p[static_cast<int>(c - 1)] = file.number(entry[c], line, key + " position");
            if (!times.empty() && !(t > times.back()))
                file.fail(line, key + ": times must increase");
            times.push_back(t);
            positions.push_back(p);
        }
    }
    CursorTrack track(std::move(times), std::move(positions));
    if (cursor.contains("timing")) {
        const QJsonArray timing = file.array(cursor.value("timing"), line, what + " \"timing\"");
        std::vector<double> play, path;
        for (qsizetype k = 0; k < timing.size(); ++k) {
            const std::string key = what + " timing point " + std::to_string(k);
            const QJsonArray entry = file.array(timing[k], line, key);
            if (entry.size() != 2)
                file.fail(line, key + " must be [play time, path time]");
            play.push_back(file.number(entry[0], line, key));
            path.push_back(file.number(entry[1], line, key));
        }
        if (!track.setTiming(std::move(play), std::move(path)))
            file.fail(line, what + " timing: play and path times must both increase");
    }
    return track;
}

std::vector<TreeReader::EntryLines> TreeReader::entryLines(const FileScope& file, const Created& node, const char* list,
                                                           qsizetype count) const
{
    // One pass over the node's text: a file of thousands of targets would
    // take a scan of the whole file per target otherwise.
    const std::vector<size_t> starts =
        node.offset == std::string::npos
            ? std::vector<size_t>()
            : intern::jsonElements(file.text, intern::jsonMember(file.text, node.offset, list));
    const int fallback = file.lineOfNode(node.fileId);
    std::vector<EntryLines> lines(static_cast<size_t>(count), EntryLines{fallback, fallback});
    if (starts.size() != static_cast<size_t>(count))
        return lines;
    std::vector<size_t> offsets;
    for (size_t start : starts) {
        offsets.push_back(start);
        const size_t at = intern::jsonMember(file.text, start, "at");
        offsets.push_back(at == std::string::npos ? start : at);
    }
    const std::vector<int> found = intern::linesAt(file.text, offsets);
    for (size_t i = 0; i < lines.size(); ++i)
        lines[i] = EntryLines{found[2 * i], found[2 * i + 1]};
    return lines;
}

PoseTarget TreeReader::readTarget(const FileScope& file, const QJsonValue& value, const Created& node, int dims,
                                  int index, EntryLines lines, const std::vector<int>& clipMap,
                                  const std::map<int, PoseTreeNodeId>& ids) const
{
    const int line = lines.start;
    const std::string what = "node " + std::to_string(node.fileId) + ", target " + std::to_string(index);
    const QJsonObject object = file.object(value, line, what);
    PoseTarget target;
    target.at = file.vector(object.value("at"), dims, lines.at, what + " \"at\"");
    if (object.contains("branch"))
        target.branch = file.string(object.value("branch"), line, what + " \"branch\"");
    const bool hasPose = object.contains("pose"), hasChild = object.contains("child");
    const bool hasClip = object.contains("clip") || object.contains("frame");
    if (!hasChild && !hasPose && !hasClip)
        file.fail(line, what + " needs a \"pose\", a \"child\" or a \"clip\" with a \"frame\"");
    if (hasChild && (hasPose || hasClip))
        file.fail(line, what + " takes a child's output, so it has no \"pose\", \"clip\" or \"frame\"");
    if (hasChild) {
        const int child = file.integer(object.value("child"), line, what + " \"child\"");
        if (std::find(node.children.begin(), node.children.end(), child) == node.children.end())
            file.fail(line, what + ": node " + std::to_string(child) + " is not a child of node " +
                                std::to_string(node.fileId));
        target.child = ids.at(child);
        return target;
    }
    const Skeleton& skeleton = tree.skeleton();
    if (skeleton.jointCount() == 0)
        file.fail(line, what + ": no clip gives the skeleton its pose belongs to");
    if (hasClip) {
        const int clip = file.integer(object.value("clip"), line, what + " \"clip\"");
        const int frame = file.integer(object.value("frame"), line, what + " \"frame\"");
        if (clip < 0 || clip >= static_cast<int>(clipMap.size()))
            file.fail(line, what + ": there is no clip " + std::to_string(clip) + " (the file lists " +
                                std::to_string(clipMap.size()) + ")");
        target.sourceClip = clipMap[static_cast<size_t>(clip)];
        const Motion& motion = *tree.clips()[static_cast<size_t>(target.sourceClip)].motion;
        if (frame < 0 || frame >= motion.frameCount())
            file.fail(line, what + ": frame " + std::to_string(frame) + " is outside clip " + std::to_string(clip) +
                                " (" + std::to_string(motion.frameCount()) + " frames)");
        target.sourceFrame = frame;
        if (!hasPose) {
            target.pose = motion.pose(frame);
            return target;
        }
    }
    const QJsonObject pose = file.object(object.value("pose"), line, what + " \"pose\"");
    const QJsonArray rotations = file.array(pose.value("rotations"), line, what + " rotations");
    const QJsonArray translations = pose.contains("translations")
                                        ? file.array(pose.value("translations"), line, what + " translations")
                                        : QJsonArray();
    if (rotations.size() != skeleton.jointCount() || translations.size() != skeleton.translatedJointCount())
        file.fail(line, what + ": skeleton mismatch: the pose has " + std::to_string(rotations.size()) +
                            " rotations and " + std::to_string(translations.size()) +
                            " translations where the skeleton has " + std::to_string(skeleton.jointCount()) +
                            " joints, " + std::to_string(skeleton.translatedJointCount()) + " of them translated");
    Pose p;
    for (qsizetype j = 0; j < rotations.size(); ++j) {
        const std::string joint = what + " rotation of \"" + skeleton.joint(static_cast<int>(j)).name + "\"";
        const QJsonArray q = file.array(rotations[j], line, joint);
        if (q.size() != 4)
            file.fail(line, joint + " must be [w, x, y, z]");
        p.rotations.emplace_back(file.number(q[0], line, joint), file.number(q[1], line, joint),
                                 file.number(q[2], line, joint), file.number(q[3], line, joint));
    }
    for (qsizetype t = 0; t < translations.size(); ++t)
        p.translations.push_back(file.vector(translations[t], 3, line, what + " translation " + std::to_string(t)));
    target.pose = std::move(p);
    return target;
}

void TreeReader::readNodeSettings(const FileScope& file, const Created& node, const std::vector<int>& clipMap,
                                  const std::map<int, PoseTreeNodeId>& ids)
{
    const QJsonObject& object = node.object;
    const int line = file.lineOfNode(node.fileId);
    const std::string what = "node " + std::to_string(node.fileId);
    auto check = [&](const std::string& problem) {
        if (!problem.empty())
            file.fail(line, what + ": " + withoutNodePrefix(problem, node.treeId));
    };
    const int dims = tree.node(node.treeId)->dims;
    if (object.contains("mask")) {
        const QJsonArray names = file.array(object.value("mask"), line, what + " \"mask\"");
        JointMask mask(tree.skeleton().jointCount());
        for (const QJsonValue& name : names) {
            const std::string joint = file.string(name, line, what + " mask entry");
            const int index = tree.skeleton().findJoint(joint);
            if (index < 0)
                file.fail(line, what + ": mask joint \"" + joint + "\" is not in the skeleton");
            mask.set(index);
        }
        check(tree.setMask(node.treeId, names.isEmpty() ? JointMask() : mask));
    }
    if (object.contains("embedding")) {
        const QJsonObject embedding = file.object(object.value("embedding"), line, what + " \"embedding\"");
        const int clip = file.integer(embedding.value("clip"), line, what + " embedding \"clip\"");
        if (clip < 0 || clip >= static_cast<int>(clipMap.size()))
            file.fail(line, what + ": embedding clip " + std::to_string(clip) + " is not in the file's clips");
        const int first = embedding.contains("firstFrame")
                              ? file.integer(embedding.value("firstFrame"), line, what + " embedding \"firstFrame\"")
                              : 0;
        check(tree.setEmbedding(node.treeId, clipMap[static_cast<size_t>(clip)], first));
        if (embedding.contains("rootPathFromClip")) {
            const QJsonValue on = embedding.value("rootPathFromClip");
            if (!on.isBool())
                file.fail(line, what + " embedding \"rootPathFromClip\" must be true or false");
            check(tree.setRootPathFromClip(node.treeId, on.toBool()));
        }
    }
    if (object.contains("cursor"))
        check(tree.setCursor(node.treeId, readCursor(file, object.value("cursor"), line, what + " cursor")));
    if (object.contains("branches")) {
        const QJsonArray branches = file.array(object.value("branches"), line, what + " \"branches\"");
        const std::vector<EntryLines> lines = entryLines(file, node, "branches", branches.size());
        for (qsizetype b = 0; b < branches.size(); ++b) {
            const int line = lines[static_cast<size_t>(b)].start;
            const std::string where = what + ", branch " + std::to_string(b);
            const QJsonObject branch = file.object(branches[b], line, where);
            PoseTreeBranch read;
            read.name = file.string(branch.value("name"), line, where + " \"name\"");
            const std::string mode = file.string(branch.value("mode"), line, where + " \"mode\"");
            if (mode == "interpolate")
                read.mode = PoseTreeBranch::Mode::Interpolate;
            else if (mode == "displace")
                read.mode = PoseTreeBranch::Mode::Displace;
            else
                file.fail(line, where + ": mode \"" + mode + "\" is neither \"interpolate\" nor \"displace\"");
            read.firstFrame = file.integer(branch.value("from"), line, where + " \"from\"");
            read.lastFrame = file.integer(branch.value("to"), line, where + " \"to\"");
            if (branch.contains("cursor"))
                read.track = readCursor(file, branch.value("cursor"), line, where + " cursor");
            // Absent in files from before blends kept them: an edit's own targets.
            if (branch.contains("sources"))
                for (const QJsonValue& source : file.array(branch.value("sources"), line, where + " \"sources\""))
                    read.sources.push_back(file.string(source, line, where + " source"));
            const std::string problem = tree.addBranch(node.treeId, std::move(read), {});
            if (!problem.empty())
                file.fail(line, what + ": " + withoutNodePrefix(problem, node.treeId));
        }
    }
    if (object.contains("targets")) {
        const QJsonArray targets = file.array(object.value("targets"), line, what + " \"targets\"");
        const std::vector<EntryLines> lines = entryLines(file, node, "targets", targets.size());
        std::vector<PoseTarget> read;
        for (qsizetype t = 0; t < targets.size(); ++t)
            read.push_back(readTarget(file, targets[t], node, dims, static_cast<int>(t), lines[static_cast<size_t>(t)],
                                      clipMap, ids));
        const std::string problem = withoutNodePrefix(tree.addTargets(node.treeId, std::move(read)), node.treeId);
        if (!problem.empty()) {
            // The tree names the target first ("target 3: ...", "target 3
            // coincides with target 1"): its line, at its position for a
            // coincidence.
            int at = line;
            int index = -1;
            if (std::sscanf(problem.c_str(), "target %d", &index) == 1 && index >= 0 &&
                static_cast<size_t>(index) < lines.size())
                at = problem.find("coincides") != std::string::npos ? lines[static_cast<size_t>(index)].at
                                                                    : lines[static_cast<size_t>(index)].start;
            file.fail(at, what + ": " + problem);
        }
    }
}

PoseTreeNodeId TreeReader::readFile(const std::string& absolutePath, const std::string& name, PoseTreeNodeId parent,
                                    int depth)
{
    FileScope file;
    file.name = name;
    file.absolutePath = absolutePath;
    file.directory = str(QFileInfo(QString::fromStdString(absolutePath)).absolutePath());
    QFile handle(QString::fromStdString(absolutePath));
    if (!handle.open(QIODevice::ReadOnly))
        throw FormatError(FormatError::Kind::Io, name, 0, "cannot open: " + str(handle.errorString()));
    if (handle.size() > kMaxFileBytes)
        file.fail(0, "the file is larger than a pose tree file can be (1 GiB)");
    const QByteArray bytes = handle.readAll();
    file.text.assign(bytes.constData(), static_cast<size_t>(bytes.size()));
    QJsonParseError error{};
    const QJsonDocument document = QJsonDocument::fromJson(bytes, &error);
    if (error.error != QJsonParseError::NoError)
        file.fail(intern::lineAt(file.text, static_cast<size_t>(std::max(0, error.offset))),
                  "not valid JSON: " + str(error.errorString()));
    if (!document.isObject())
        file.fail(1, "a pose tree file is a JSON object with \"format\": \"kinema-posetree\"");
    const QJsonObject top = document.object();
    if (top.value("format").toString() != QLatin1String(PoseTreeFile::kFormat))
        file.fail(std::max(1, intern::lineOfKey(file.text, "format")),
                  "not a pose tree file (\"format\" must be \"kinema-posetree\")");
    const int versionLine = std::max(1, intern::lineOfKey(file.text, "version"));
    const int version = file.integer(top.value("version"), versionLine, "\"version\"");
    if (version != PoseTreeFile::kVersion)
        file.fail(versionLine, "version " + std::to_string(version) + " is not supported (this build reads version " +
                                   std::to_string(PoseTreeFile::kVersion) + ")");
    if (depth == 0 && top.contains("frameTime")) {
        const int line = intern::lineOfKey(file.text, "frameTime");
        const double frameTime = file.number(top.value("frameTime"), line, "\"frameTime\"");
        if (!(frameTime > 0.0))
            file.fail(line, "\"frameTime\" must be positive");
        tree.setFrameTime(frameTime);
    }
    std::vector<int> clipMap;  // the file's clip index -> the tree's
    readClips(file, top, clipMap);
    if (top.contains("joints")) {
        const int line = intern::lineOfKey(file.text, "joints");
        const QJsonArray joints = file.array(top.value("joints"), line, "\"joints\"");
        const Skeleton& skeleton = tree.skeleton();
        if (skeleton.jointCount() > 0) {
            if (joints.size() != skeleton.jointCount())
                file.fail(line, "skeleton mismatch: the file names " + std::to_string(joints.size()) +
                                    " joints where its clips have " + std::to_string(skeleton.jointCount()));
            for (qsizetype j = 0; j < joints.size(); ++j)
                if (file.string(joints[j], line, "joint name") != skeleton.joint(static_cast<int>(j)).name)
                    file.fail(line, "skeleton mismatch: joint " + std::to_string(j) + " is \"" +
                                        str(joints[j].toString()) + "\" in the file and \"" +
                                        skeleton.joint(static_cast<int>(j)).name + "\" in its clips");
        }
    }

    const int nodesLine = intern::lineOfKey(file.text, "nodes");
    const QJsonArray nodes =
        top.contains("nodes") ? file.array(top.value("nodes"), nodesLine, "\"nodes\"") : QJsonArray();
    std::map<int, QJsonObject> byId;
    std::map<int, size_t> offsets;  // of each node's object in the text
    const std::vector<size_t> nodeStarts =
        intern::jsonElements(file.text, intern::jsonMember(file.text, intern::jsonRoot(file.text), "nodes"));
    for (qsizetype i = 0; i < nodes.size(); ++i) {
        const QJsonObject object = file.object(nodes[i], nodesLine, "node entry " + std::to_string(i));
        const int id = file.integer(object.value("id"), nodesLine, "node entry " + std::to_string(i) + " \"id\"");
        offsets.emplace(id, nodeStarts.size() == static_cast<size_t>(nodes.size()) ? nodeStarts[static_cast<size_t>(i)]
                                                                                   : std::string::npos);
        if (!byId.emplace(id, object).second)
            file.fail(intern::lineOfKeyValue(file.text, "id", std::to_string(id), 2),
                      "duplicate node id " + std::to_string(id));
    }
    if (nodes.isEmpty()) {
        if (depth > 0)
            file.fail(1, "a subtree file needs at least its root node");
        return kNoPoseTreeNode;
    }
    const int rootLine = std::max(1, intern::lineOfKey(file.text, "root"));
    const int root = file.integer(top.value("root"), rootLine, "\"root\"");
    if (!byId.count(root))
        file.fail(rootLine, "the root, node " + std::to_string(root) + ", is not among the nodes");

    m_stack.push_back(absolutePath);
    std::map<int, PoseTreeNodeId> ids;
    std::vector<Created> created;
    struct Pending {
        int fileId;
        PoseTreeNodeId parent;
        int level;
    };
    std::vector<Pending> pending{{root, parent, 0}};
    std::set<int> reached{root};
    while (!pending.empty()) {
        const Pending next = pending.back();
        pending.pop_back();
        const QJsonObject& object = byId.at(next.fileId);
        const int line = file.lineOfNode(next.fileId);
        const std::string what = "node " + std::to_string(next.fileId);
        if (next.level > PoseTreeFile::kMaxNodeDepth)
            file.fail(line, what + " lies deeper than " + std::to_string(PoseTreeFile::kMaxNodeDepth) + " levels");
        if (object.contains("subtree")) {
            for (const QString& key : object.keys())
                if (key != QLatin1String("id") && key != QLatin1String("subtree"))
                    file.fail(line, what + " lives in its subtree file; \"" + str(key) + "\" belongs there");
            const std::string relative = file.string(object.value("subtree"), line, what + " \"subtree\"");
            const QString absolute = QDir::cleanPath(
                QDir(QString::fromStdString(file.directory)).absoluteFilePath(QString::fromStdString(relative)));
            const std::string shown = str(QDir::cleanPath(QFileInfo(QString::fromStdString(name)).path() + "/" +
                                                          QString::fromStdString(relative)));
            if (relative.empty() || !QFileInfo(absolute).isFile())
                file.fail(line,
                          what + ": subtree file \"" + relative + "\" not found (looked for " + str(absolute) + ")");
            if (std::find(m_stack.begin(), m_stack.end(), str(absolute)) != m_stack.end())
                file.fail(line, what + ": subtree file \"" + relative + "\" refers back to a file that includes it");
            if (depth + 1 > PoseTreeFile::kMaxSubtreeDepth)
                file.fail(line,
                          what + ": subtree files nest deeper than " + std::to_string(PoseTreeFile::kMaxSubtreeDepth));
            const PoseTreeNodeId sub = readFile(str(absolute), shown, next.parent, depth + 1);
            const std::string problem = tree.setSubtreeFile(sub, relative);
            if (!problem.empty())
                file.fail(line, what + ": " + withoutNodePrefix(problem, sub));
            ids[next.fileId] = sub;
            continue;
        }
        if (object.contains("name") && !object.value("name").isString())
            file.fail(line, what + " \"name\" must be a string");
        const int dims = file.integer(object.value("dims"), line, what + " \"dims\"");
        PoseTreeNodeId id = kNoPoseTreeNode;
        const std::string problem = tree.addNode(str(object.value("name").toString()), dims, next.parent, &id);
        if (!problem.empty())
            file.fail(line, what + ": " + problem);
        ids[next.fileId] = id;
        Created made{next.fileId, id, object, {}, offsets.at(next.fileId)};
        if (object.contains("children")) {
            const QJsonArray children = file.array(object.value("children"), line, what + " \"children\"");
            for (const QJsonValue& c : children) {
                const int child = file.integer(c, line, what + " child id");
                if (!byId.count(child))
                    file.fail(line, what + ": child " + std::to_string(child) + " is not among the nodes");
                if (!reached.insert(child).second)
                    file.fail(line, what + ": node " + std::to_string(child) +
                                        " is listed as a child more than once (or is the root)");
                made.children.push_back(child);
            }
        }
        for (auto it = made.children.rbegin(); it != made.children.rend(); ++it)
            pending.push_back({*it, id, next.level + 1});
        created.push_back(std::move(made));
    }
    for (const auto& [id, object] : byId)
        if (!reached.count(id))
            file.fail(file.lineOfNode(id), "node " + std::to_string(id) + " is not reachable from the root");
    // Settings and targets once every node exists: targets name children.
    for (const Created& node : created)
        readNodeSettings(file, node, clipMap, ids);
    m_stack.pop_back();
    return ids.at(root);
}

}  // namespace

SpatialPoseTree intern::readTreeFile(const std::string& path, const PoseTreeFile::ReadOptions& options)
{
    const QFileInfo info(QString::fromStdString(path));
    if (!info.isFile())
        throw FormatError(FormatError::Kind::Io, path, 0, "no such file");
    TreeReader reader(options, str(info.absolutePath()));
    reader.readFile(str(QDir::cleanPath(info.absoluteFilePath())), path, kNoPoseTreeNode, 0);
    return std::move(reader.tree);
}

}  // namespace kinema
