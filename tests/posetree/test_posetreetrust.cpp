// Pose tree files as a trust boundary: files from someone else, subtree
// files owned by others. What the reader refuses (files outside the root
// file's folder, pipes and devices as trees or clips, numbers and tracks no
// tree can use, branches outside their motion), what the writer refuses
// before it writes anything, and that a failed save leaves every file as it
// was.

#include <posetree/posetreefile.h>

#include "treetestsupport.h"

#include <testdata.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cstdio>
#include <functional>

#include <sys/stat.h>

using namespace kinema;

namespace {

const char* const kWalk = "walk_cmu_05_01.bvh";

QString walkPath()
{
    return QString::fromStdString(test::mocapPath(kWalk));
}

void writeText(const QString& path, const QByteArray& text)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile file(path);
    QVERIFY2(file.open(QIODevice::WriteOnly), qPrintable(path));
    file.write(text);
}

QByteArray readText(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// Everything under `folder`, hidden files too (a temporary left behind
// would be one), as paths relative to it.
QStringList listing(const QString& folder)
{
    QStringList out;
    QDir dir(folder);
    for (const QFileInfo& entry :
         dir.entryInfoList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot, QDir::Name)) {
        out << entry.fileName();
        if (entry.isDir() && !entry.isSymLink())
            for (const QString& inner : listing(entry.filePath()))
                out << entry.fileName() + "/" + inner;
    }
    return out;
}

// A tree file of the walk: `top` members and the nodes, each a JSON object.
QByteArray treeFile(const QStringList& nodes, const QString& top = {})
{
    return ("{\n  \"format\": \"kinema-posetree\",\n  \"version\": 1,\n" + top + "  \"clips\": [{\"path\": \"" +
            walkPath() + "\"}],\n  \"root\": 0,\n  \"nodes\": [\n    " + nodes.join(",\n    ") + "\n  ]\n}\n")
        .toUtf8();
}

// A node of two clip targets, its children `children` ("[1]").
QString node(int id, const QString& children = {}, const QString& extra = {})
{
    return QString("{\"id\": %1, \"name\": \"n%1\", \"dims\": 2, %2%3\"targets\": [{\"at\": [0, 0], \"clip\": 0, "
                   "\"frame\": 0}, {\"at\": [1, 0], \"clip\": 0, \"frame\": 10}]}")
        .arg(id)
        .arg(children.isEmpty() ? QString() : "\"children\": " + children + ", ")
        .arg(extra);
}

QString subtree(int id, const QString& path)
{
    return QString("{\"id\": %1, \"subtree\": \"%2\"}").arg(id).arg(path);
}

// The reader's refusal of `path`, empty if it read.
std::string refusal(const QString& path, FormatError::Kind* kind = nullptr, int* line = nullptr)
{
    try {
        PoseTreeFile::read(path.toStdString());
    } catch (const FormatError& error) {
        if (kind)
            *kind = error.kind();
        if (line)
            *line = error.line();
        return error.what();
    }
    return {};
}

std::string writeRefusal(const SpatialPoseTree& tree, const QString& path)
{
    try {
        PoseTreeFile::write(tree, path.toStdString());
    } catch (const FormatError& error) {
        return error.what();
    }
    return {};
}

void check(const std::string& problem)
{
    if (!problem.empty())
        QFAIL(problem.c_str());
}

// Root (2D) <- one child per subtree file in `files`, each of two targets.
SpatialPoseTree treeWithSubtrees(const std::shared_ptr<const Motion>& clip, const QStringList& files)
{
    SpatialPoseTree tree(clip->skeleton());
    tree.setFrameTime(clip->frameTime());
    check(tree.addClip({test::mocapPath(kWalk), clip}));
    PoseTreeNodeId root = kNoPoseTreeNode;
    check(tree.addNode("body", 2, kNoPoseTreeNode, &root));
    check(tree.addTargets(root, {test::clipTarget(*clip, 0, {0, 0, 0}), test::clipTarget(*clip, 5, {1, 0, 0})}));
    for (const QString& file : files) {
        PoseTreeNodeId child = kNoPoseTreeNode;
        check(tree.addNode("part", 2, root, &child));
        check(tree.addTargets(child, {test::clipTarget(*clip, 20, {0, 0, 0}), test::clipTarget(*clip, 30, {0, 1, 0})}));
        check(tree.setSubtreeFile(child, file.toStdString()));
    }
    return tree;
}

}  // namespace

class TestPoseTreeTrust : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_clip = std::make_shared<const Motion>(test::loadClip(kWalk));
        // A valid subtree file outside the folder of the trees below.
        writeText(m_dir.filePath("outside.kptree.json"), treeFile({node(0)}));
        QVERIFY(QDir().mkpath(m_dir.filePath("elsewhere")));
        writeText(m_dir.filePath("elsewhere/part.kptree.json"), treeFile({node(0)}));
    }

    // A subtree path that leaves the folder of the root tree file, by "..",
    // as an absolute path or through a link, is refused before the file is
    // opened; one that stays inside (also through "..") reads.
    void subtreeFilesStayInside_data()
    {
        QTest::addColumn<QString>("reference");
        QTest::addColumn<QString>("message");  // empty: reads
        QTest::newRow("parent folder") << "../outside.kptree.json"
                                       << "lies outside the folder of the tree file";
        QTest::newRow("a long chain") << "../../../../../../../../../../../" + m_dir.path() + "/outside.kptree.json"
                                      << "lies outside the folder of the tree file";
        QTest::newRow("absolute") << m_dir.filePath("outside.kptree.json") << "must be relative";
        QTest::newRow("a link to a file outside") << "link.kptree.json"
                                                  << "through a symbolic link";
        QTest::newRow("a link to a folder outside") << "linked/part.kptree.json"
                                                    << "through a symbolic link";
        QTest::newRow("in and out again") << "parts/../inner.kptree.json"
                                          << "";
    }
    void subtreeFilesStayInside()
    {
        QFETCH(QString, reference);
        QFETCH(QString, message);
        QTemporaryDir tmp(m_dir.filePath("rootXXXXXX"));
        const QString root = tmp.filePath("tree.kptree.json");
        writeText(root, treeFile({node(0, "[1]"), subtree(1, reference)}));
        writeText(tmp.filePath("inner.kptree.json"), treeFile({node(0)}));
        QVERIFY(QFile::link(m_dir.filePath("outside.kptree.json"), tmp.filePath("link.kptree.json")));
        QVERIFY(QFile::link(m_dir.filePath("elsewhere"), tmp.filePath("linked")));
        QVERIFY(QDir().mkpath(tmp.filePath("parts")));
        const std::string what = refusal(root);
        if (message.isEmpty()) {
            QVERIFY2(what.empty(), what.c_str());
            return;
        }
        QVERIFY2(what.find(message.toStdString()) != std::string::npos, what.c_str());
        QVERIFY2(what.find("tree.kptree.json:") == 0 || what.find(root.toStdString() + ":") == 0, what.c_str());
    }

    // The writer puts no file outside the folder of the file it writes, and
    // refuses before it writes any.
    void writerStaysInside_data()
    {
        QTest::addColumn<QString>("reference");
        QTest::newRow("parent folder") << "../escape.kptree.json";
        QTest::newRow("a long chain") << "../../../../../../../../../../../../tmp/escape.kptree.json";
        QTest::newRow("a link to a folder outside") << "linked/escape.kptree.json";
    }
    void writerStaysInside()
    {
        QFETCH(QString, reference);
        QTemporaryDir outside(m_dir.filePath("outsideXXXXXX"));
        QTemporaryDir tmp(m_dir.filePath("rootXXXXXX"));
        QVERIFY(QFile::link(outside.path(), tmp.filePath("linked")));
        const QStringList before = listing(m_dir.path()), outsideBefore = listing(outside.path());
        const bool tmpEscapeExisted = QFile::exists("/tmp/escape.kptree.json");
        const std::string what = writeRefusal(treeWithSubtrees(m_clip, {reference}), tmp.filePath("tree.kptree.json"));
        QVERIFY2(what.find("outside the folder of the tree file") != std::string::npos, what.c_str());
        QCOMPARE(listing(m_dir.path()), before);
        QCOMPARE(listing(outside.path()), outsideBefore);
        QCOMPARE(QFile::exists("/tmp/escape.kptree.json"), tmpEscapeExisted);
    }

    // Two subtrees to one file, a subtree file where a folder is, or a
    // folder that cannot be made: refused, and the files that were there
    // stay as they were, with no temporary and no new folder left.
    void failedWriteLeavesNothing_data()
    {
        QTest::addColumn<QStringList>("subtrees");
        QTest::addColumn<QString>("message");
        QTest::newRow("two subtrees, one file")
            << QStringList{"parts/a.kptree.json", "parts/a.kptree.json"} << "two parts of the tree";
        QTest::newRow("the same file by two names")
            << QStringList{"parts/a.kptree.json", "parts/../parts/a.kptree.json"} << "two parts of the tree";
        QTest::newRow("a subtree file that is a folder")
            << QStringList{"new/b.kptree.json", "folder.kptree.json"} << "folder.kptree.json";
        QTest::newRow("a file of the tree inside another")
            << QStringList{"x.kptree.json", "x.kptree.json/y.kptree.json"} << "another file of the tree";
        QTest::newRow("a folder inside a file")
            << QStringList{"new/deeper/b.kptree.json", "plain.txt/c.kptree.json"} << "plain.txt/c.kptree.json";
    }
    void failedWriteLeavesNothing()
    {
        QFETCH(QStringList, subtrees);
        QFETCH(QString, message);
        QTemporaryDir tmp(m_dir.filePath("rootXXXXXX"));
        const QString root = tmp.filePath("tree.kptree.json");
        writeText(root, "old tree\n");
        writeText(tmp.filePath("parts/a.kptree.json"), "old part\n");
        writeText(tmp.filePath("plain.txt"), "a file\n");
        QVERIFY(QDir().mkpath(tmp.filePath("folder.kptree.json")));
        const QStringList before = listing(tmp.path());
        const std::string what = writeRefusal(treeWithSubtrees(m_clip, subtrees), root);
        QVERIFY2(what.find(message.toStdString()) != std::string::npos, what.c_str());
        QCOMPARE(listing(tmp.path()), before);
        QCOMPARE(readText(root), QByteArray("old tree\n"));
        QCOMPARE(readText(tmp.filePath("parts/a.kptree.json")), QByteArray("old part\n"));
    }

    // A save that succeeds replaces every file, keeps a file's permissions
    // and leaves no temporary.
    void successfulWriteReplacesAll()
    {
        QTemporaryDir tmp(m_dir.filePath("rootXXXXXX"));
        const QString root = tmp.filePath("tree.kptree.json");
        writeText(root, "old tree\n");
        QVERIFY(QFile::setPermissions(root, QFile::ReadOwner | QFile::WriteOwner));
        const SpatialPoseTree tree = treeWithSubtrees(m_clip, {"parts/a.kptree.json", "b.kptree.json"});
        PoseTreeFile::write(tree, root.toStdString());
        QCOMPARE(listing(tmp.path()),
                 (QStringList{"b.kptree.json", "parts", "parts/a.kptree.json", "tree.kptree.json"}));
        QCOMPARE(QFile::permissions(root), QFile::ReadOwner | QFile::WriteOwner | QFile::ReadUser | QFile::WriteUser);
        QCOMPARE(PoseTreeFile::read(root.toStdString()).nodeIds().size(), size_t(3));
    }

    // What the writer writes, its reader reads: a value the reader would
    // refuse is refused before writing, naming it.
    void writtenTreesReadBack_data()
    {
        QTest::addColumn<int>("breakage");
        QTest::addColumn<QString>("message");
        QTest::newRow("a position beyond 1e12") << 0 << "node 0, target 2 \"at\" entry 0 is 1e+13, beyond";
        QTest::newRow("a branch beyond the motion") << 1 << "would not read back";
        QTest::newRow("a cursor of 1e13 s") << 2 << "node 0 cursor key 1 [time, x, y, z] entry 0 is 1e+13";
    }
    void writtenTreesReadBack()
    {
        QFETCH(int, breakage);
        QFETCH(QString, message);
        SpatialPoseTree tree = treeWithSubtrees(m_clip, {});
        const PoseTreeNodeId root = tree.root();
        check(tree.setCursor(root, CursorTrack({0.0, 1.0}, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)})));
        if (breakage == 0)
            check(tree.addTarget(root, test::clipTarget(*m_clip, 40, {1e13, 0, 0})));
        if (breakage == 1) {
            PoseTreeBranch branch;
            branch.name = "far";
            branch.firstFrame = 2;
            branch.lastFrame = 1'000'000'000;
            branch.track = tree.node(root)->cursor;
            check(tree.addBranch(root, branch, {}));
        }
        if (breakage == 2)
            check(tree.setCursor(root, CursorTrack({0.0, 1e13}, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)})));
        QTemporaryDir tmp(m_dir.filePath("rootXXXXXX"));
        const std::string what = writeRefusal(tree, tmp.filePath("tree.kptree.json"));
        QVERIFY2(what.find(message.toStdString()) != std::string::npos, what.c_str());
        QVERIFY(listing(tmp.path()).isEmpty());
    }

    // Branches edit frames of their node's motion; the reader refuses
    // others, as editMotion does, at the branch's line.
    void branchesOutsideTheMotion_data()
    {
        QTest::addColumn<QString>("node");
        QTest::addColumn<QString>("message");
        const QString cursor = "\"cursor\": {\"keys\": [[0, 0, 0], [1, 1, 0]]}, ";  // 31 frames of 1/30 s
        const QString branch =
            "\"branches\": [\n{\"name\": \"b\", \"mode\": \"displace\", \"from\": %1, \"to\": %2}], ";
        QTest::newRow("to 1e9") << node(0, {}, cursor + branch.arg(2).arg(1000000000))
                                << "frames 2..1000000000 lie "
                                   "outside node 0's motion "
                                   "(frames 0..30)";
        QTest::newRow("before the first frame")
            << node(0, {}, "\"embedding\": {\"clip\": 0, \"firstFrame\": 50}, " + cursor + branch.arg(10).arg(20))
            << "lie outside node 0's motion (frames 50..80)";
        QTest::newRow("no cursor") << node(0, {}, branch.arg(0).arg(9)) << "has no cursor track";
        QTest::newRow("inside") << node(0, {}, cursor + branch.arg(0).arg(30)) << "";
    }
    void branchesOutsideTheMotion()
    {
        QFETCH(QString, node);
        QFETCH(QString, message);
        QTemporaryDir tmp(m_dir.filePath("rootXXXXXX"));
        const QString path = tmp.filePath("tree.kptree.json");
        writeText(path, treeFile({node}));
        int line = 0;
        const std::string what = refusal(path, nullptr, &line);
        if (message.isEmpty()) {
            QVERIFY2(what.empty(), what.c_str());
            return;
        }
        QVERIFY2(what.find(message.toStdString()) != std::string::npos, what.c_str());
        QCOMPARE(line, 8);  // the branch's line
    }

    // Numbers beyond the bound and tracks no command could play are named
    // for what they are (not "a zero quaternion", not "coincident").
    void absurdNumbers_data()
    {
        QTest::addColumn<QString>("node");
        QTest::addColumn<QString>("top");
        QTest::addColumn<QString>("message");
        Pose pose = m_clip->pose(3);
        QStringList rotations, translations;
        for (size_t j = 0; j < pose.rotations.size(); ++j)
            rotations << (j == 1 ? "[1e308, 0, 0, 0]" : "[1, 0, 0, 0]");
        for (size_t t = 0; t < pose.translations.size(); ++t)
            translations << "[0, 0, 0]";
        const QString explicitPose = "{\"id\": 0, \"name\": \"p\", \"dims\": 2, \"targets\": [{\"at\": [0, 0], "
                                     "\"pose\": {\"rotations\": [" +
                                     rotations.join(", ") + "], \"translations\": [" + translations.join(", ") +
                                     "]}}]}";
        QTest::newRow("a quaternion of 1e308") << explicitPose << ""
                                               << "entry 0 is 1e+308, beyond the 1e+12";
        QTest::newRow("a position of 1e300") << "{\"id\": 0, \"name\": \"p\", \"dims\": 2, \"targets\": [{\"at\": "
                                                "[1e300, 0], \"clip\": 0, \"frame\": 1}]}"
                                             << ""
                                             << "\"at\" entry 0 is 1e+300, beyond";
        QTest::newRow("a cursor time of 1e308")
            << node(0, {}, "\"cursor\": {\"keys\": [[0, 0, 0], [1e308, 1, 0]]}, ") << ""
            << "key 1 time is 1e+308, beyond";
        QTest::newRow("a cursor of 1e12 s") << node(0, {}, "\"cursor\": {\"keys\": [[0, 0, 0], [1e12, 1, 0]]}, ") << ""
                                            << "cursor lasts 1e+12 s";
        QTest::newRow("a frame time of 1e-308")
            << node(0, {}, "\"cursor\": {\"keys\": [[0, 0, 0], [1, 1, 0]]}, ") << "  \"frameTime\": 1e-308,\n"
            << "frames of 1e-308 s; a tree plays at most 1000000";
        QTest::newRow("a frame time of 1e308") << node(0) << "  \"frameTime\": 1e308,\n"
                                               << "\"frameTime\" is 1e+308, beyond";
    }
    void absurdNumbers()
    {
        QFETCH(QString, node);
        QFETCH(QString, top);
        QFETCH(QString, message);
        QTemporaryDir tmp(m_dir.filePath("rootXXXXXX"));
        const QString path = tmp.filePath("tree.kptree.json");
        writeText(path, treeFile({node}, top));
        int line = 0;
        const std::string what = refusal(path, nullptr, &line);
        QVERIFY2(what.find(message.toStdString()) != std::string::npos, what.c_str());
        QVERIFY2(line > 0, what.c_str());
    }

    // Coincidence is measured against each pair's own scale: a far-away
    // target makes no other two coincide; two truly coincident ones still do.
    void onlyCoincidentTargetsCoincide()
    {
        QTemporaryDir tmp(m_dir.filePath("rootXXXXXX"));
        const QString path = tmp.filePath("tree.kptree.json");
        auto targets = [](const QStringList& at) {
            QStringList out;
            for (int i = 0; i < at.size(); ++i)
                out << QString("{\"at\": %1, \"clip\": 0, \"frame\": %2}").arg(at[i]).arg(i);
            return "{\"id\": 0, \"name\": \"n\", \"dims\": 2, \"targets\": [" + out.join(", ") + "]}";
        };
        writeText(path, treeFile({targets({"[1e11, 0]", "[0, 0]", "[0.5, 0]", "[0, 1e-3]"})}));
        std::string what = refusal(path);
        QVERIFY2(what.empty(), what.c_str());
        QCOMPARE(PoseTreeFile::read(path.toStdString()).node(0)->targets.size(), size_t(4));
        writeText(path, treeFile({targets({"[1e11, 0]", "[0, 0]", "[0.5, 0]", "[5e-10, 0]"})}));
        what = refusal(path);
        QVERIFY2(what.find("target 3 coincides with target 1") != std::string::npos, what.c_str());
        writeText(path, treeFile({targets({"[1e11, 0]", "[0, 0]", "[100000000000.00002, 0]"})}));
        what = refusal(path);
        QVERIFY2(what.find("target 2 coincides with target 0") != std::string::npos, what.c_str());
    }

    // Pipes, devices and folders are refused at once, never opened for a
    // read that would block or never end; a file past the size limit is
    // refused before it is read.
    void onlyRegularFilesAreRead()
    {
        QTemporaryDir tmp(m_dir.filePath("rootXXXXXX"));
        const QString fifo = tmp.filePath("fifo.kptree.json");
        QCOMPARE(::mkfifo(fifo.toLocal8Bit().constData(), 0600), 0);
        FormatError::Kind kind = FormatError::Kind::BadInput;
        for (const QString& path : {fifo, QString("/dev/zero"), tmp.path()}) {
            const std::string what = refusal(path, &kind);
            QVERIFY2(what.find("is not a regular file") != std::string::npos, what.c_str());
            QVERIFY(kind == FormatError::Kind::Io);
        }
        // As a subtree (a link to a device leads outside the folder, which
        // subtreeFilesStayInside covers).
        QVERIFY(QDir().mkpath(tmp.filePath("folder.kptree.json")));
        for (const QString& name : {QString("fifo.kptree.json"), QString("folder.kptree.json")}) {
            const QString root = tmp.filePath("tree.kptree.json");
            writeText(root, treeFile({node(0, "[1]"), subtree(1, name)}));
            int line = 0;
            const std::string what = refusal(root, nullptr, &line);
            QVERIFY2(what.find("is not a regular file") != std::string::npos, what.c_str());
            QCOMPARE(line, 8);
        }
        // Sparse: past the limit without taking the disk space.
        const QString huge = tmp.filePath("huge.kptree.json");
        writeText(huge, treeFile({node(0)}));
        QVERIFY(QFile(huge).resize(qint64(257) << 20));
        const std::string what = refusal(huge);
        QVERIFY2(what.find("larger than a pose tree file may be (256 MiB)") != std::string::npos, what.c_str());
    }

    // A clip may lie anywhere (a sibling mocap folder, an absolute path),
    // but only a regular file of a motion format, not empty and within the
    // size limit, is read; anything else is refused at the clip's line,
    // before a loader opens it (one that did would wait on the pipe, read
    // /dev/zero forever or parse /proc as mocap).
    void clipsAreCheckedBeforeTheyAreRead()
    {
        QTemporaryDir tmp(m_dir.filePath("rootXXXXXX"));
        const QString mocap = tmp.filePath("mocap");
        QVERIFY(QDir().mkpath(mocap + "/folder.bvh"));
        QVERIFY(QFile::copy(walkPath(), mocap + "/walk.bvh"));
        QVERIFY(QFile::copy(walkPath(), mocap + "/walk.txt"));
        QCOMPARE(::mkfifo((mocap + "/fifo.bvh").toLocal8Bit().constData(), 0600), 0);
        QVERIFY(QFile::link("/dev/zero", mocap + "/zero.bvh"));
        QVERIFY(QFile::link("/proc/self/status", mocap + "/status.bvh"));
        writeText(mocap + "/empty.bvh", {});
        writeText(mocap + "/huge.bvh", "HIERARCHY\n");
        QVERIFY(QFile(mocap + "/huge.bvh").resize((qint64(1) << 30) + 1));  // sparse
        const std::pair<QString, QByteArray> cases[] = {
            {"../mocap/walk.bvh", ""},
            {mocap + "/walk.bvh", ""},
            {"../mocap/fifo.bvh", "is not a regular file"},
            {"../mocap/zero.bvh", "is not a regular file"},
            {"../mocap/folder.bvh", "is not a regular file"},
            {"../mocap/empty.bvh", "is empty"},
            {"../mocap/status.bvh", "is empty"},
            {"../mocap/walk.txt", "is not a motion file (.bvh, .fbx, .gltf, .glb, .dae)"},
            {"../mocap/huge.bvh", "is larger than a clip of a pose tree may be (1024 MiB)"},
            {"../mocap/none.bvh", "not found (looked for " + mocap.toUtf8() + "/none.bvh)"},
        };
        const QString path = tmp.filePath("trees/tree.kptree.json");
        for (const auto& [clip, message] : cases) {
            writeText(path, treeFile({node(0)}).replace(walkPath().toUtf8(), clip.toUtf8()));
            int line = 0;
            const std::string what = refusal(path, nullptr, &line);
            if (message.isEmpty()) {
                QVERIFY2(what.empty(), what.c_str());
                continue;
            }
            QVERIFY2(what.find("clip \"" + clip.toStdString() + "\"") != std::string::npos, what.c_str());
            QVERIFY2(what.find(message.toStdString()) != std::string::npos, what.c_str());
            QCOMPARE(line, 4);
        }
    }

    // Lines come from one index of the text: the last of 3,000 nodes is
    // named at its own line.
    void linesOfALongFile()
    {
        QStringList nodes;
        QString children;
        for (int i = 1; i < 3000; ++i)
            children += (i > 1 ? ", " : "") + QString::number(i);
        nodes << node(0, "[" + children + "]");
        for (int i = 1; i < 3000; ++i)
            nodes << (i == 2999 ? "{\"id\": 2999, \"name\": \"last\", \"dims\": 4}" : node(i));
        QTemporaryDir tmp(m_dir.filePath("rootXXXXXX"));
        const QString path = tmp.filePath("tree.kptree.json");
        writeText(path, treeFile(nodes));
        int line = 0;
        const std::string what = refusal(path, nullptr, &line);
        QVERIFY2(what.find("node 2999: a control space has 2 or 3 dimensions, not 4") != std::string::npos,
                 what.c_str());
        QCOMPARE(line, 6 + 3000);
    }

private:
    QTemporaryDir m_dir;
    std::shared_ptr<const Motion> m_clip;
};

QTEST_GUILESS_MAIN(TestPoseTreeTrust)
#include "test_posetreetrust.moc"
