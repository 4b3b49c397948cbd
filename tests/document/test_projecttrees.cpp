// Pose trees in project files: a tree (with a subtree file, a target taken
// from a project clip, a clip of its own that no project clip equals, and a
// tree never saved) comes back from the project bit for bit, the project
// reopened encodes to the same bytes, and a damaged tree inside a project is
// refused with where it is, opening no other file.

#include "testdata.h"

#include <document/document.h>
#include <document/documentcommand.h>
#include <document/projectfile.h>
#include <document/treecommands.h>
#include <posetree/posetreefile.h>

#include <QCborArray>
#include <QCborValue>
#include <QDir>
#include <QTemporaryDir>
#include <QTest>

using namespace kinema;

namespace {

// Every position, pose and key, bit for bit, as the writer stages them.
std::string texts(const SpatialPoseTree& tree, const QString& root)
{
    PoseTreeFile::WriteOptions options;
    options.clipBase = QFileInfo(root).absolutePath().toStdString();
    std::string all;
    for (const auto& [path, text] : PoseTreeFile::stage(tree, root.toStdString(), options).files)
        all += path + "\n" + text;
    return all;
}

PoseTarget target(const Motion& motion, int clip, int frame, double x, double y)
{
    PoseTarget t;
    t.at = Eigen::Vector3d(x, y, 0);
    t.pose = motion.pose(frame);
    t.sourceClip = clip;
    t.sourceFrame = frame;
    return t;
}

}  // namespace

class TestProjectTrees : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    // The walk as a project clip; the tree holds it and a copy of it turned
    // a little (a clip of the tree's own, as after the project clip changed).
    void makeDocument(Document& document)
    {
        const QString walkPath = QString::fromStdString(test::mocapPath("walk_cmu_05_01.bvh"));
        Clip clip = prepareClip(test::loadClip("walk_cmu_05_01.bvh"), QStringLiteral("walk"), walkPath);
        auto walk = std::make_shared<const Motion>(clip.motion);
        Motion turned = clip.motion;
        turned.rotation(5, 3) = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
        auto own = std::make_shared<const Motion>(std::move(turned));
        document.undoStack().push(new AddClipCommand(document, std::move(clip)));

        DocumentTree saved;
        saved.name = QStringLiteral("walk.kptree.json");
        saved.filePath = m_dir.filePath(QStringLiteral("walk.kptree.json"));
        saved.refuseReadOnlyFiles = true;
        saved.tree = SpatialPoseTree(walk->skeleton());
        saved.tree.setFrameTime(walk->frameTime());
        saved.tree.addClip(PoseTreeClip{walkPath.toStdString(), walk});
        saved.tree.addClip(PoseTreeClip{m_dir.filePath(QStringLiteral("own.bvh")).toStdString(), own});
        PoseTreeNodeId root = kNoPoseTreeNode, arms = kNoPoseTreeNode;
        saved.tree.addNode("walk", 2, kNoPoseTreeNode, &root);
        saved.tree.addNode("arms", 3, root, &arms);
        saved.tree.addTargets(root, {target(*walk, 0, 10, 0, 0), target(*own, 1, 5, 1, 0.25)});
        saved.tree.addTarget(arms, target(*walk, 0, 40, 0.5, 0.5));
        saved.tree.setCursor(root, CursorTrack({0.0, 1.0 / 3.0}, {{0, 0, 0}, {1, 0.25, 0}}));
        saved.tree.setSubtreeFile(arms, "parts/arms.kptree.json");
        document.undoStack().push(new AddTreeCommand(document, std::move(saved)));

        DocumentTree unsaved;
        unsaved.name = QStringLiteral("sketch");
        unsaved.tree = SpatialPoseTree(walk->skeleton());
        unsaved.tree.addNode("root", 2, kNoPoseTreeNode);
        document.undoStack().push(new AddTreeCommand(document, std::move(unsaved)));
    }

private slots:
    void treesComeBackBitForBit()
    {
        Document document;
        makeDocument(document);
        const QByteArray bytes = ProjectFile::encode(document);
        std::vector<Clip> clips;
        std::vector<DocumentTree> trees;
        QString error;
        QVERIFY2(ProjectFile::decode(bytes, QStringLiteral("t.kinema"), &clips, &trees, nullptr, &error),
                 qPrintable(error));
        QCOMPARE(trees.size(), size_t(2));
        const std::vector<PoseTreeId> ids = document.treeIds();
        for (size_t t = 0; t < trees.size(); ++t) {
            const DocumentTree& was = *document.tree(ids[t]);
            QCOMPARE(trees[t].name, was.name);
            QCOMPARE(trees[t].filePath, was.filePath);
            QCOMPARE(trees[t].refuseReadOnlyFiles, was.refuseReadOnlyFiles);
            const QString root = was.filePath.isEmpty() ? QStringLiteral("/x/sketch.kptree.json") : was.filePath;
            const std::string got = texts(trees[t].tree, root), want = texts(was.tree, root);
            if (got != want) {
                size_t i = 0;
                while (i < got.size() && i < want.size() && got[i] == want[i])
                    ++i;
                qWarning("tree %zu differs at %zu: got [%s] want [%s]", t, i, got.substr(i > 80 ? i - 80 : 0, 200).c_str(),
                         want.substr(i > 80 ? i - 80 : 0, 200).c_str());
            }
            QVERIFY(got == want);
        }
        // The tree's own clip came back as it was, not as the project clip.
        const SpatialPoseTree& tree = trees[0].tree;
        QCOMPARE(tree.clips().size(), size_t(2));
        QVERIFY(tree.clips()[1].motion->rotation(5, 3).coeffs() ==
                document.tree(ids[0])->tree.clips()[1].motion->rotation(5, 3).coeffs());
        QVERIFY(tree.node(1)->subtreeFile == "parts/arms.kptree.json");
        // Reopened, the project encodes to the same bytes.
        Document reopened;
        reopened.reset(std::move(clips), std::move(trees), {}, {});
        QCOMPARE(ProjectFile::encode(reopened), bytes);
    }

    void aDamagedTreeIsRefusedWithWhereItIs()
    {
        Document document;
        makeDocument(document);
        QCborMap top = ProjectFile::toCbor(document);
        QCborArray trees = top.value(QStringLiteral("trees")).toArray();
        QCborMap first = trees[0].toMap();
        QCborArray files = first.value(QStringLiteral("files")).toArray();
        QCborArray rootFile = files[0].toArray();
        QByteArray text = rootFile[1].toByteArray();
        text.replace("\"kinema-posetree\"", "\"kinema-posetreX\"");
        rootFile[1] = text;
        files[0] = rootFile;
        first[QStringLiteral("files")] = files;
        trees[0] = first;
        top[QStringLiteral("trees")] = trees;
        std::vector<Clip> clips;
        std::vector<DocumentTree> read;
        QString error;
        QVERIFY(
            !ProjectFile::decode(QCborValue(top).toCbor(), QStringLiteral("t.kinema"), &clips, &read, nullptr, &error));
        QVERIFY2(error.contains(QStringLiteral("trees[0]")), qPrintable(error));
        QVERIFY(clips.empty() && read.empty());

        // A clip the project does not hold is not looked for on disk.
        top = ProjectFile::toCbor(document);
        trees = top.value(QStringLiteral("trees")).toArray();
        first = trees[0].toMap();
        first[QStringLiteral("clips")] = QCborArray();
        trees[0] = first;
        top[QStringLiteral("trees")] = trees;
        QVERIFY(
            !ProjectFile::decode(QCborValue(top).toCbor(), QStringLiteral("t.kinema"), &clips, &read, nullptr, &error));
        QVERIFY2(error.contains(QStringLiteral("not in the project")), qPrintable(error));
    }

    void oldProjectsReadWithoutTrees()
    {
        Document document;
        makeDocument(document);
        QCborMap top = ProjectFile::toCbor(document);
        top.remove(QStringLiteral("trees"));
        std::vector<Clip> clips;
        std::vector<DocumentTree> trees;
        QString error;
        QVERIFY2(
            ProjectFile::decode(QCborValue(top).toCbor(), QStringLiteral("t.kinema"), &clips, &trees, nullptr, &error),
            qPrintable(error));
        QCOMPARE(clips.size(), size_t(1));
        QVERIFY(trees.empty());
    }
};

QTEST_GUILESS_MAIN(TestProjectTrees)
#include "test_projecttrees.moc"
