// Reading pose tree files (posetreefile.h): one FileScope per file for the
// messages, one TreeReader for the whole tree across its subtree files.
//
// A tree file is a trust boundary: it may come from someone else, and so
// may each subtree file it names. The reader refuses what a tree could not
// use (numbers beyond kMaxTreeMagnitude, branches outside their node's
// motion, tracks no command could play), every subtree file outside the
// folder of the root tree file and every clip clipFileProblem names (which
// may lie anywhere: clips are only read), and reads no more of a file than
// kMaxTreeFileBytes.

#include "treechecks.h"
#include "treefile.h"
#include "treefileinput.h"
#include "treefilescope.h"

#include <formats/motionio.h>

#include <QDir>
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

using intern::FileScope;

namespace {

constexpr size_t npos = std::string::npos;

std::string str(const QString& s)
{
    return s.toStdString();
}

std::string cleanAbsolute(const std::string& directory, const std::string& relative)
{
    return str(
        QDir::cleanPath(QDir(QString::fromStdString(directory)).absoluteFilePath(QString::fromStdString(relative))));
}

// The tree's messages start with the tree's own node id, which the reader
// of the file does not know; the caller puts the file's id in its place.
std::string withoutNodePrefix(const std::string& problem, PoseTreeNodeId treeId)
{
    const std::string prefix = "node " + std::to_string(treeId) + ": ";
    return problem.rfind(prefix, 0) == 0 ? problem.substr(prefix.size()) : problem;
}

class TreeReader {
public:
    // `staged`: the texts of a write being checked (readStagedTree); null
    // when reading from disk.
    TreeReader(const PoseTreeFile::ReadOptions& options, std::string topDirectory,
               const std::map<std::string, std::string>* staged)
        : m_options(options), m_topDirectory(std::move(topDirectory)), m_staged(staged)
    {
        if (options.skeleton)
            tree = SpatialPoseTree(*options.skeleton);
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
        int line;                   // of its "id"
    };
    // Lines of one entry of a list in a node ("targets", "branches"): where
    // it starts, and its "at" (the start where it has none).
    struct EntryLines {
        int start;
        int at;
    };

    FileScope open(const std::string& absolutePath, const std::string& name) const;
    void readClips(const FileScope& file, const QJsonObject& top, size_t topOffset, std::vector<int>& clipMap);
    void readNodeSettings(const FileScope& file, const Created& node, const std::vector<int>& clipMap,
                          const std::map<int, PoseTreeNodeId>& ids);
    void readBranches(const FileScope& file, const Created& node, const QJsonArray& branches);
    CursorTrack readCursor(const FileScope& file, const QJsonValue& value, int line, const std::string& what) const;
    void checkPlayable(const FileScope& file, const CursorTrack& track, int line, const std::string& what) const;
    PoseTarget readTarget(const FileScope& file, const QJsonValue& value, const Created& node,
                          const std::set<int>& children, int dims, int index, EntryLines lines,
                          const std::vector<int>& clipMap, const std::map<int, PoseTreeNodeId>& ids) const;
    std::vector<EntryLines> entryLines(const FileScope& file, const Created& node, const char* list,
                                       qsizetype count) const;
    PoseTreeNodeId readSubtree(const FileScope& file, const QJsonObject& object, int fileId, int line,
                               PoseTreeNodeId parent, int depth);

    const PoseTreeFile::ReadOptions& m_options;
    std::string m_topDirectory;  // clean and absolute: the folder every file stays in
    const std::map<std::string, std::string>* m_staged;
    std::map<std::string, int> m_clipIndex;  // absolute path -> tree clip
    std::vector<std::string> m_stack;        // files being read, for cycles
};

FileScope TreeReader::open(const std::string& absolutePath, const std::string& name) const
{
    FileScope file;
    file.name = name;
    file.absolutePath = absolutePath;
    file.directory = str(QFileInfo(QString::fromStdString(absolutePath)).absolutePath());
    if (m_staged) {
        const auto staged = m_staged->find(absolutePath);
        if (staged == m_staged->end())
            throw FormatError(FormatError::Kind::Io, name, 0, "no such file");
        file.text = staged->second;
    } else {
        file.text = intern::readTreeText(absolutePath, name);
    }
    file.lines = intern::LineIndex(file.text);
    return file;
}

void TreeReader::readClips(const FileScope& file, const QJsonObject& top, size_t topOffset, std::vector<int>& clipMap)
{
    if (!top.contains("clips"))
        return;
    const size_t clipsOffset = intern::jsonMember(file.text, topOffset, "clips");
    const int line = file.lineAt(clipsOffset);
    const QJsonArray clips = file.array(top.value("clips"), line, "\"clips\"");
    const std::vector<size_t> starts = intern::jsonElements(file.text, clipsOffset);
    for (qsizetype i = 0; i < clips.size(); ++i) {
        const std::string what = "clip " + std::to_string(i);
        const size_t start = starts.size() == static_cast<size_t>(clips.size()) ? starts[static_cast<size_t>(i)] : npos;
        const int pathLine = std::max(line, file.lineAt(intern::jsonMember(file.text, start, "path")));
        const QJsonObject clip = file.object(clips[i], pathLine, what);
        const std::string path = file.string(clip.value("path"), pathLine, what + " \"path\"");
        if (path.empty() || path.find('\0') != std::string::npos)
            file.fail(pathLine, what + " has an empty path");
        const std::string key = cleanAbsolute(file.directory, path);
        const auto known = m_clipIndex.find(key);
        if (known != m_clipIndex.end()) {
            clipMap.push_back(known->second);
            continue;
        }
        // A check of what is written, not of the disk: the clips are the
        // tree's own motions then.
        if (!m_staged)
            if (const std::string problem = intern::clipFileProblem(key); !problem.empty())
                file.fail(pathLine, "clip \"" + path + "\" " + problem);
        std::shared_ptr<const Motion> motion;
        try {
            motion = m_options.loadClip ? m_options.loadClip(key) : std::make_shared<const Motion>(readMotion(key));
        } catch (const FormatError& error) {
            file.fail(pathLine, "clip \"" + path + "\" could not be read: " + error.what());
        }
        if (!motion)
            file.fail(pathLine, "clip \"" + path + "\" could not be read");
        const std::string relative =
            str(QDir(QString::fromStdString(m_topDirectory)).relativeFilePath(QString::fromStdString(key)));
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
    checkPlayable(file, track, line, what);
    return track;
}

// A track longer than play() plays is of no use to any command, and counts
// of its frames would overflow the ints that edits count frames in.
void TreeReader::checkPlayable(const FileScope& file, const CursorTrack& track, int line, const std::string& what) const
{
    const double frames = intern::playFrameCount(track, tree.frameTime());
    if (frames > SpatialPoseTree::kMaxPlayFrames)
        file.fail(line, what + " lasts " + intern::decimal(track.endTime() - track.startTime()) + " s, which is " +
                            (std::isfinite(frames) ? intern::decimal(frames) : std::string("countless")) +
                            " frames of " + intern::decimal(tree.frameTime()) + " s; a tree plays at most " +
                            std::to_string(SpatialPoseTree::kMaxPlayFrames));
}

std::vector<TreeReader::EntryLines> TreeReader::entryLines(const FileScope& file, const Created& node, const char* list,
                                                           qsizetype count) const
{
    const std::vector<size_t> starts =
        node.offset == npos ? std::vector<size_t>()
                            : intern::jsonElements(file.text, intern::jsonMember(file.text, node.offset, list));
    std::vector<EntryLines> lines(static_cast<size_t>(count), EntryLines{node.line, node.line});
    if (starts.size() != static_cast<size_t>(count))
        return lines;
    for (size_t i = 0; i < lines.size(); ++i) {
        const size_t at = intern::jsonMember(file.text, starts[i], "at");
        lines[i] = EntryLines{file.lineAt(starts[i]), file.lineAt(at == npos ? starts[i] : at)};
    }
    return lines;
}

PoseTarget TreeReader::readTarget(const FileScope& file, const QJsonValue& value, const Created& node,
                                  const std::set<int>& children, int dims, int index, EntryLines lines,
                                  const std::vector<int>& clipMap, const std::map<int, PoseTreeNodeId>& ids) const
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
        if (!children.count(child))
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
        double c[4];
        for (int i = 0; i < 4; ++i)
            c[i] = file.number(q[i], line, joint + " entry " + std::to_string(i));
        p.rotations.emplace_back(c[0], c[1], c[2], c[3]);
    }
    for (qsizetype t = 0; t < translations.size(); ++t)
        p.translations.push_back(file.vector(translations[t], 3, line, what + " translation " + std::to_string(t)));
    target.pose = std::move(p);
    return target;
}

void TreeReader::readBranches(const FileScope& file, const Created& node, const QJsonArray& branches)
{
    const std::string what = "node " + std::to_string(node.fileId);
    const std::vector<EntryLines> lines = entryLines(file, node, "branches", branches.size());
    // A branch edits frames of the node's own motion (editMotion refuses
    // others), in the frames of its embedded clip.
    const PoseTreeNode& made = *tree.node(node.treeId);
    const int64_t frames = static_cast<int64_t>(intern::playFrameCount(made.cursor, tree.frameTime()));
    const int64_t first = made.firstFrame, last = first + frames - 1;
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
        if (frames == 0)
            file.fail(line, where + " covers frames " + std::to_string(read.firstFrame) + ".." +
                                std::to_string(read.lastFrame) + ", but " + what +
                                " has no cursor track, so no frames to edit");
        if (read.lastFrame >= read.firstFrame && (read.firstFrame < first || read.lastFrame > last))
            file.fail(line, where + ": frames " + std::to_string(read.firstFrame) + ".." +
                                std::to_string(read.lastFrame) + " lie outside " + what + "'s motion (frames " +
                                std::to_string(first) + ".." + std::to_string(last) + ")");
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

void TreeReader::readNodeSettings(const FileScope& file, const Created& node, const std::vector<int>& clipMap,
                                  const std::map<int, PoseTreeNodeId>& ids)
{
    const QJsonObject& object = node.object;
    const int line = node.line;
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
    if (object.contains("branches"))
        readBranches(file, node, file.array(object.value("branches"), line, what + " \"branches\""));
    if (object.contains("targets")) {
        const QJsonArray targets = file.array(object.value("targets"), line, what + " \"targets\"");
        const std::vector<EntryLines> lines = entryLines(file, node, "targets", targets.size());
        const std::set<int> children(node.children.begin(), node.children.end());
        std::vector<PoseTarget> read;
        for (qsizetype t = 0; t < targets.size(); ++t)
            read.push_back(readTarget(file, targets[t], node, children, dims, static_cast<int>(t),
                                      lines[static_cast<size_t>(t)], clipMap, ids));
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

PoseTreeNodeId TreeReader::readSubtree(const FileScope& file, const QJsonObject& object, int fileId, int line,
                                       PoseTreeNodeId parent, int depth)
{
    const std::string what = "node " + std::to_string(fileId);
    for (const QString& key : object.keys())
        if (key != QLatin1String("id") && key != QLatin1String("subtree"))
            file.fail(line, what + " lives in its subtree file; \"" + str(key) + "\" belongs there");
    const std::string relative = file.string(object.value("subtree"), line, what + " \"subtree\"");
    const std::string quoted = "subtree file \"" + relative + "\"";
    if (relative.empty() || relative.find('\0') != std::string::npos)
        file.fail(line, what + ": " + quoted + " not found");
    if (intern::isAbsoluteReference(relative))
        file.fail(line, what + ": " + quoted + " must be relative to the file that refers to it");
    const std::string absolute = cleanAbsolute(file.directory, relative);
    if (const std::string outside = intern::outsideFolder(m_topDirectory, absolute); !outside.empty())
        file.fail(line, what + ": " + quoted + " " + outside);
    const intern::FileKind kind =
        m_staged ? (m_staged->count(absolute) ? intern::FileKind::Regular : intern::FileKind::Missing)
                 : intern::fileKind(absolute);
    if (kind == intern::FileKind::Missing)
        file.fail(line, what + ": " + quoted + " not found (looked for " + absolute + ")");
    if (kind == intern::FileKind::Other)
        file.fail(line, what + ": " + quoted + " is not a regular file (a pipe, a device or a folder)");
    if (std::find(m_stack.begin(), m_stack.end(), absolute) != m_stack.end())
        file.fail(line, what + ": " + quoted + " refers back to a file that includes it");
    if (depth + 1 > PoseTreeFile::kMaxSubtreeDepth)
        file.fail(line, what + ": subtree files nest deeper than " + std::to_string(PoseTreeFile::kMaxSubtreeDepth));
    const std::string shown = str(
        QDir::cleanPath(QFileInfo(QString::fromStdString(file.name)).path() + "/" + QString::fromStdString(relative)));
    const PoseTreeNodeId sub = readFile(absolute, shown, parent, depth + 1);
    const std::string problem = tree.setSubtreeFile(sub, relative);
    if (!problem.empty())
        file.fail(line, what + ": " + withoutNodePrefix(problem, sub));
    return sub;
}

PoseTreeNodeId TreeReader::readFile(const std::string& absolutePath, const std::string& name, PoseTreeNodeId parent,
                                    int depth)
{
    const FileScope file = open(absolutePath, name);
    QJsonParseError error{};
    const QJsonDocument document = QJsonDocument::fromJson(
        QByteArray::fromRawData(file.text.data(), static_cast<qsizetype>(file.text.size())), &error);
    if (error.error != QJsonParseError::NoError)
        file.fail(file.lineAt(static_cast<size_t>(std::max(0, error.offset))),
                  "not valid JSON: " + str(error.errorString()));
    if (!document.isObject())
        file.fail(1, "a pose tree file is a JSON object with \"format\": \"kinema-posetree\"");
    const QJsonObject top = document.object();
    const size_t topOffset = intern::jsonRoot(file.text);
    auto lineOf = [&](const char* key) {
        return std::max(1, file.lineAt(intern::jsonMember(file.text, topOffset, key)));
    };
    if (top.value("format").toString() != QLatin1String(PoseTreeFile::kFormat))
        file.fail(lineOf("format"), "not a pose tree file (\"format\" must be \"kinema-posetree\")");
    const int versionLine = lineOf("version");
    const int version = file.integer(top.value("version"), versionLine, "\"version\"");
    if (version != PoseTreeFile::kVersion)
        file.fail(versionLine, "version " + std::to_string(version) + " is not supported (this build reads version " +
                                   std::to_string(PoseTreeFile::kVersion) + ")");
    if (depth == 0 && top.contains("frameTime")) {
        const int line = lineOf("frameTime");
        const double frameTime = file.number(top.value("frameTime"), line, "\"frameTime\"");
        if (!(frameTime > 0.0))
            file.fail(line, "\"frameTime\" must be positive");
        tree.setFrameTime(frameTime);
    }
    std::vector<int> clipMap;  // the file's clip index -> the tree's
    readClips(file, top, topOffset, clipMap);
    if (top.contains("joints")) {
        const int line = lineOf("joints");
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

    const size_t nodesOffset = intern::jsonMember(file.text, topOffset, "nodes");
    const int nodesLine = std::max(1, file.lineAt(nodesOffset));
    const QJsonArray nodes =
        top.contains("nodes") ? file.array(top.value("nodes"), nodesLine, "\"nodes\"") : QJsonArray();
    // Where each node is in the text, found in one pass over the list; a
    // node's messages name the line of its "id".
    const std::vector<size_t> nodeStarts = intern::jsonElements(file.text, nodesOffset);
    const bool located = nodeStarts.size() == static_cast<size_t>(nodes.size());
    struct Listed {
        QJsonObject object;
        size_t offset;
        int line;
    };
    std::map<int, Listed> byId;
    for (qsizetype i = 0; i < nodes.size(); ++i) {
        const size_t offset = located ? nodeStarts[static_cast<size_t>(i)] : npos;
        const int idLine = located ? std::max(1, file.lineAt(intern::jsonMember(file.text, offset, "id"))) : nodesLine;
        const QJsonObject object = file.object(nodes[i], idLine, "node entry " + std::to_string(i));
        const int id = file.integer(object.value("id"), idLine, "node entry " + std::to_string(i) + " \"id\"");
        if (!byId.emplace(id, Listed{object, offset, idLine}).second)
            file.fail(idLine, "duplicate node id " + std::to_string(id));
    }
    if (nodes.isEmpty()) {
        if (depth > 0)
            file.fail(1, "a subtree file needs at least its root node");
        return kNoPoseTreeNode;
    }
    const int rootLine = lineOf("root");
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
        const Listed& listed = byId.at(next.fileId);
        const QJsonObject& object = listed.object;
        const int line = listed.line;
        const std::string what = "node " + std::to_string(next.fileId);
        if (next.level > PoseTreeFile::kMaxNodeDepth)
            file.fail(line, what + " lies deeper than " + std::to_string(PoseTreeFile::kMaxNodeDepth) + " levels");
        if (object.contains("subtree")) {
            ids[next.fileId] = readSubtree(file, object, next.fileId, line, next.parent, depth);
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
        Created made{next.fileId, id, object, {}, listed.offset, line};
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
    for (const auto& [id, listed] : byId)
        if (!reached.count(id))
            file.fail(listed.line, "node " + std::to_string(id) + " is not reachable from the root");
    // Settings and targets once every node exists: targets name children.
    for (const Created& node : created)
        readNodeSettings(file, node, clipMap, ids);
    m_stack.pop_back();
    return ids.at(root);
}

std::string topDirectoryOf(const QFileInfo& info)
{
    return str(QDir::cleanPath(info.absolutePath()));
}

}  // namespace

SpatialPoseTree intern::readTreeFile(const std::string& path, const PoseTreeFile::ReadOptions& options)
{
    const QFileInfo info(QString::fromStdString(path));
    TreeReader reader(options, topDirectoryOf(info), nullptr);
    reader.readFile(str(QDir::cleanPath(info.absoluteFilePath())), path, kNoPoseTreeNode, 0);
    return std::move(reader.tree);
}

SpatialPoseTree intern::readStagedTree(const std::map<std::string, std::string>& files, const std::string& rootPath,
                                       const PoseTreeFile::ReadOptions& options)
{
    const QFileInfo info(QString::fromStdString(rootPath));
    TreeReader reader(options, topDirectoryOf(info), &files);
    reader.readFile(str(QDir::cleanPath(info.absoluteFilePath())), rootPath, kNoPoseTreeNode, 0);
    return std::move(reader.tree);
}

}  // namespace kinema
