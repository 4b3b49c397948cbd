// The "posetree" technique: every tree edit through the document's one undo
// stack, bit for bit on undo and redo (the tree file written after each step
// is the byte-exact witness: it writes every double by its shortest exact
// decimal), replayed headless from the recorded script, and refused with a
// message that changes nothing.

#include <document/documentcommand.h>
#include <document/treecommands.h>
#include <editing/editscript.h>
#include <editing/posetreetechnique.h>
#include <editing/techniqueregistry.h>
#include <formats/motionio.h>
#include <posetree/posetreefile.h>
#include <testpaths.h>
#include <treedocumenttestsupport.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>

using namespace kinema;

namespace {

QJsonObject op(const char* json)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray(json), &error);
    if (error.error != QJsonParseError::NoError)
        qFatal("bad test JSON %s: %s", json, qPrintable(error.errorString()));
    QJsonObject o = doc.object();
    o["technique"] = QStringLiteral("posetree");
    return o;
}

// Every rotation and translation bit for bit.
bool sameFrames(const Motion& a, const Motion& b)
{
    if (a.frameCount() != b.frameCount() || a.rotations().size() != b.rotations().size())
        return false;
    for (size_t i = 0; i < a.rotations().size(); ++i)
        if (a.rotations()[i].coeffs() != b.rotations()[i].coeffs())
            return false;
    return a.translations() == b.translations();
}

}  // namespace

class TestPoseTreeTechnique : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    TechniqueRegistry m_registry;
    QString m_clip;

    QString treePath() const { return m_dir.filePath(QStringLiteral("tree.kptree.json")); }

    // A document holding one empty tree of the walk's skeleton, filed in the
    // temporary folder (the clip's folder: clip paths are relative to it).
    void resetDocument(Document& document) const
    {
        kinema::test::resetToEmptyTree(document, readMotion(m_clip.toStdString()), QStringLiteral("tree"), treePath());
    }

    // The tree file's bytes: every position, pose and key, bit for bit.
    QByteArray text(const Document& document) const { return kinema::test::firstTreeText(document, m_dir.path()); }

    const SpatialPoseTree& tree(const Document& document) const
    {
        return document.tree(document.treeIds().front())->tree;
    }

    void run(Document& document, const QJsonObject& operation) const
    {
        const RunResult result = m_registry.runOperation(document, kNoClip, operation);
        if (!result.ok)
            QFAIL(qPrintable(QStringLiteral("%1: %2").arg(
                QString::fromUtf8(QJsonDocument(operation).toJson(QJsonDocument::Compact)), result.message)));
    }

    // A root of six targets from the walk, ready for every other edit.
    void buildBase(Document& document) const
    {
        run(document, op(R"({"action":"add-node","name":"walk","dims":2})"));
        const int frames[] = {0, 60, 120, 180, 240, 300};
        const double at[][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.4}, {2, 0.3}};
        for (int i = 0; i < 6; ++i) {
            QJsonObject o = op(R"({"action":"add-target","node":"walk"})");
            o["at"] = QJsonArray{at[i][0], at[i][1]};
            o["pose"] = QJsonObject{{"clip", "walk.bvh"}, {"frame", frames[i]}};
            run(document, o);
        }
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_clip = m_dir.filePath(QStringLiteral("walk.bvh"));
        QVERIFY(QFile::copy(kinema::test::dataFile("mocap/walk_cmu_05_01.bvh"), m_clip));
    }

    void everyActionUndoesAndRedoesBitForBit()
    {
        Document document;
        resetDocument(document);
        buildBase(document);
        const char* steps[] = {
            R"({"action":"add-node","name":"arms","parent":"walk","dims":3})",
            R"({"action":"rename-node","node":"arms","name":"upper"})",
            R"({"action":"set-mask","node":"upper","joints":["LeftArm","RightArm"]})",
            R"({"action":"move-target","node":0,"target":1,"to":[1.25,-0.125]})",
            R"({"action":"relocate","node":0,"target":2,"to":[-0.5,1.5],"others":"lamp"})",
            R"({"action":"set-target-pose","node":0,"target":3,"pose":{"clip":"walk.bvh","frame":200}})",
            R"({"action":"cursor-key","node":0,"time":0,"at":[0,0]})",
            R"({"action":"cursor-key","node":0,"time":1,"at":[1,0.5]})",
            R"({"action":"cursor-key","node":0,"time":2,"at":[0.5,1]})",
            R"({"action":"cursor-key","node":0,"time":1,"at":[1.5,0.25]})",
            R"({"action":"cursor-timing","node":0,"timing":[[0,0],[1.5,1],[3,2]]})",
            R"({"action":"remove-cursor-key","node":0,"time":2})",
            R"({"action":"split","node":0,"k":3})",
            R"({"action":"set-dims","node":"upper","dims":2})",
            R"({"action":"reparent-node","node":"upper","parent":2})",
            R"({"action":"remove-target","node":0,"target":0})",
            R"({"action":"remove-node","node":3})",
        };
        std::vector<QByteArray> states{text(document)};
        for (const char* step : steps) {
            run(document, op(step));
            states.push_back(text(document));
            QVERIFY2(states.back() != states[states.size() - 2], step);
        }
        const int count = document.undoStack().count();
        QCOMPARE(count, 7 + static_cast<int>(std::size(steps)));
        for (int i = static_cast<int>(std::size(steps)); i > 0; --i) {
            document.undoStack().undo();
            QVERIFY2(text(document) == states[static_cast<size_t>(i - 1)], steps[i - 1]);
        }
        for (size_t i = 0; i < std::size(steps); ++i) {
            document.undoStack().redo();
            QVERIFY2(text(document) == states[i + 1], steps[i]);
        }

        // The recorded script replays on a fresh document to the same tree file.
        const QJsonArray script = editScript(document);
        QCOMPARE(script.size(), count);
        Document replay;
        resetDocument(replay);
        const RunResult result = m_registry.runScript(replay, kNoClip, script);
        QVERIFY2(result.ok, qPrintable(result.message));
        QCOMPARE(text(replay), states.back());
        // Names were recorded as ids.
        QCOMPARE(script[7].toObject()["parent"].toInt(), 0);
    }

    void dragsMergeAndEndWhereTheyBegan()
    {
        Document document;
        resetDocument(document);
        buildBase(document);
        const QByteArray start = text(document);
        const int commands = document.undoStack().count();
        // A solved node: the moves update its kept factorisation.
        const Pose before = tree(document).poseAt(0, Eigen::Vector3d(0.3, 0.7, 0.0), 0.0);
        for (double x : {1.1, 1.3, 1.6}) {
            QJsonObject o = op(R"({"action":"move-target","node":0,"target":1,"dragId":7})");
            o["to"] = QJsonArray{x, 0.2};
            run(document, o);
        }
        QCOMPARE(document.undoStack().count(), commands + 1);
        QCOMPARE(tree(document).node(0)->targets[1].at.x(), 1.6);
        document.undoStack().undo();
        QCOMPARE(text(document), start);
        const Pose after = tree(document).poseAt(0, Eigen::Vector3d(0.3, 0.7, 0.0), 0.0);
        for (size_t j = 0; j < before.rotations.size(); ++j)
            QVERIFY(before.rotations[j].coeffs() == after.rotations[j].coeffs());
        document.undoStack().redo();
        QCOMPARE(tree(document).node(0)->targets[1].at.x(), 1.6);
        document.undoStack().undo();

        // A LAMP drag: every marker moves, each step from where the drag began,
        // and a drag back to the start puts every one back exactly.
        for (double y : {0.5, 0.8, 1.4}) {
            QJsonObject o = op(R"({"action":"relocate","node":0,"target":4,"others":"lamp","dragId":9})");
            o["to"] = QJsonArray{0.5, y};
            run(document, o);
        }
        QCOMPARE(document.undoStack().count(), commands + 1);
        int moved = 0;
        for (int t : {0, 1, 2, 3, 5})
            moved += tree(document).node(0)->targets[static_cast<size_t>(t)].at != Eigen::Vector3d(0, 0, 0) ? 1 : 0;
        QVERIFY(moved > 0);
        QVERIFY(text(document) != start);
        QJsonObject back = op(R"({"action":"relocate","node":0,"target":4,"others":"lamp","dragId":9})");
        back["to"] = QJsonArray{0.5, 0.4};
        run(document, back);
        QCOMPARE(text(document), start);
        document.undoStack().undo();
        QCOMPARE(text(document), start);
    }

    void lampMovesSimilarPosesMore()
    {
        Document document;
        resetDocument(document);
        buildBase(document);
        std::vector<Eigen::Vector3d> was;
        for (const PoseTarget& t : tree(document).node(0)->targets)
            was.push_back(t.at);
        run(document, op(R"({"action":"relocate","node":0,"target":0,"to":[-1,-1],"others":"lamp"})"));
        const auto& now = tree(document).node(0)->targets;
        QCOMPARE(now[0].at, Eigen::Vector3d(-1, -1, 0));
        double largest = 0.0;
        for (size_t t = 1; t < now.size(); ++t) {
            QVERIFY(now[t].at.allFinite());
            largest = std::max(largest, (now[t].at - was[t]).norm());
        }
        // The others follow, but less than the dragged one went.
        QVERIFY(largest > 1e-6);
        QVERIFY(largest < (Eigen::Vector3d(-1, -1, 0) - was[0]).norm());
    }

    void badParametersAreRefusedAndChangeNothing_data()
    {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("message");
        QTest::newRow("no action") << R"({})"
                                   << "\"action\"";
        QTest::newRow("unknown action") << R"({"action":"add-nod"})"
                                        << "did you mean \"add-node\"";
        QTest::newRow("unknown key") << R"({"action":"remove-node","nod":0})"
                                     << "did you mean \"node\"";
        QTest::newRow("unknown node") << R"({"action":"remove-node","node":42})"
                                      << "no node 42";
        QTest::newRow("unknown name") << R"({"action":"remove-node","node":"wakl"})"
                                      << "did you mean \"walk\"";
        QTest::newRow("second root") << R"({"action":"add-node","name":"x"})"
                                     << "has a root";
        QTest::newRow("dims") << R"({"action":"add-node","name":"x","parent":0,"dims":4})"
                              << "from 2 to 3";
        QTest::newRow("target index") << R"({"action":"move-target","node":0,"target":6,"to":[3,3]})"
                                      << "from 0 to 5";
        QTest::newRow("wrong dims") << R"({"action":"move-target","node":0,"target":1,"to":[3,3,3]})"
                                    << "2 numbers";
        QTest::newRow("huge") << R"({"action":"move-target","node":0,"target":1,"to":[1e308,0]})"
                              << "beyond";
        QTest::newRow("coincides") << R"({"action":"move-target","node":0,"target":1,"to":[0,0]})"
                                   << "coincide";
        QTest::newRow("no clip file")
            << R"({"action":"add-target","node":0,"at":[5,5],"pose":{"clip":"nope.bvh","frame":0}})"
            << "no clip file";
        QTest::newRow("frame beyond")
            << R"({"action":"add-target","node":0,"at":[5,5],"pose":{"clip":"walk.bvh","frame":99999}})"
            << "frame";
        QTest::newRow("pipe") << R"({"action":"add-target","node":0,"at":[5,5],"pose":{"clip":"pipe.bvh","frame":0}})"
                              << "not a regular file";
        QTest::newRow("pose layout")
            << R"({"action":"add-target","node":0,"at":[5,5],"pose":{"rotations":[],"translations":[]}})"
            << "rotations";
        QTest::newRow("pose and child")
            << R"({"action":"add-target","node":0,"at":[5,5],"child":0,"pose":{"clip":"walk.bvh","frame":0}})"
            << "not both";
        QTest::newRow("split k") << R"({"action":"split","node":0,"k":0})"
                                 << "from 1";
        QTest::newRow("negative time") << R"({"action":"cursor-key","node":0,"time":-1,"at":[0,0]})"
                                       << "time";
        QTest::newRow("timing") << R"({"action":"cursor-timing","node":0,"timing":[[0,1],[1,0]]})"
                                << "increase";
        QTest::newRow("others") << R"({"action":"relocate","node":0,"target":1,"to":[3,3],"others":"all"})"
                                << "lamp";
        QTest::newRow("reparent root") << R"({"action":"reparent-node","node":0,"parent":0})"
                                       << "root";
        QTest::newRow("tree") << R"({"action":"remove-node","node":0,"tree":5})"
                              << "no pose tree 5";
        QTest::newRow("keyframe layout")
            << R"({"action":"keyframe","clip":"walk.bvh","layout":"spiral","projection":"mds"})"
            << "projection layout only";
        QTest::newRow("unknown layout") << R"({"action":"keyframe","clip":"walk.bvh","layout":"circle"})"
                                        << "spiral, projection or line";
        QTest::newRow("mask joint") << R"({"action":"set-mask","node":0,"joints":["LeftArmm"]})"
                                    << "did you mean";
        QTest::newRow("bake nothing") << R"({"action":"bake","node":0})"
                                      << "no cursor path";
        QTest::newRow("bake branch") << R"({"action":"bake","node":0,"branch":"nope"})"
                                     << "no branch \"nope\"";
        QTest::newRow("bake name") << R"({"action":"bake","node":0,"name":" "})"
                                   << "must not be empty";
    }

    void badParametersAreRefusedAndChangeNothing()
    {
        QFETCH(QString, json);
        QFETCH(QString, message);
        const QString pipe = m_dir.filePath(QStringLiteral("pipe.bvh"));
        if (!QFile::exists(pipe))
            QCOMPARE(mkfifo(pipe.toLocal8Bit().constData(), 0600), 0);
        Document document;
        resetDocument(document);
        buildBase(document);
        const QByteArray start = text(document);
        const int commands = document.undoStack().count();
        const size_t clips = tree(document).clips().size();
        QJsonObject o = QJsonDocument::fromJson(json.toUtf8()).object();
        o["technique"] = QStringLiteral("posetree");
        const RunResult result = m_registry.runOperation(document, kNoClip, o);
        QVERIFY(!result.ok);
        QVERIFY2(result.message.contains(message), qPrintable(result.message));
        QCOMPARE(document.undoStack().count(), commands);
        QCOMPARE(text(document), start);
        QCOMPARE(tree(document).clips().size(), clips);
        QVERIFY(document.clipIds().empty());
    }

    void aRefusedTargetFromANewClipLeavesNoClip()
    {
        Document document;
        resetDocument(document);
        buildBase(document);
        QVERIFY(QFile::copy(m_clip, m_dir.filePath(QStringLiteral("walk2.bvh"))));
        const size_t clips = tree(document).clips().size();
        // Coincides with target 0: refused after the clip was taken.
        const RunResult result = m_registry.runOperation(
            document, kNoClip,
            op(R"({"action":"add-target","node":0,"at":[0,0],"pose":{"clip":"walk2.bvh","frame":3}})"));
        QVERIFY(!result.ok);
        QCOMPARE(tree(document).clips().size(), clips);
        run(document, op(R"({"action":"add-target","node":0,"at":[3,3],"pose":{"clip":"walk2.bvh","frame":3}})"));
        QCOMPARE(tree(document).clips().size(), clips + 1);
        document.undoStack().undo();
        QCOMPARE(tree(document).clips().size(), clips);
    }

    void readOnlySubtreesRefuseEdits()
    {
        Document document;
        resetDocument(document);
        buildBase(document);
        run(document, op(R"({"action":"add-node","name":"theirs","parent":0})"));
        run(document, op(R"({"action":"add-node","name":"mine","parent":0})"));
        // "theirs" lives in a file of its own, which its owner made read-only.
        PoseTreeSnapshot s = tree(document).snapshot({1});
        s.nodes.front().subtreeFile = "theirs.kptree.json";
        DocumentTree entry = *document.tree(document.treeIds().front());
        entry.tree.restore(s);
        entry.refuseReadOnlyFiles = true;
        PoseTreeFile::write(entry.tree, treePath().toStdString());
        const QString theirs = m_dir.filePath(QStringLiteral("theirs.kptree.json"));
        QVERIFY(QFile::setPermissions(theirs, QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther));
        QVERIFY(isReadOnlyFile(theirs));
        QCOMPARE(nodeFile(entry, 1), theirs);
        QCOMPARE(nodeFile(entry, 2), treePath());
        std::vector<DocumentTree> trees;
        trees.push_back(std::move(entry));
        document.reset({}, std::move(trees), {}, {});
        const QByteArray before = text(document);
        for (const char* json :
             {R"({"action":"rename-node","node":"theirs","name":"x"})",
              R"({"action":"add-node","name":"x","parent":1})", R"({"action":"remove-node","node":1})"}) {
            const RunResult result = m_registry.runOperation(document, kNoClip, op(json));
            QVERIFY2(!result.ok && result.message.contains("cannot be written"), json);
        }
        QCOMPARE(text(document), before);
        // The rest of the tree is the user's own.
        run(document, op(R"({"action":"rename-node","node":"mine","name":"still mine"})"));
        QFile::setPermissions(theirs, QFile::ReadOwner | QFile::WriteOwner);
    }

    void spatialKeyframesFromAClip()
    {
        Document document;
        resetDocument(document);
        buildBase(document);
        const QByteArray before = text(document);
        run(document, op(R"({"action":"keyframe","clip":"walk.bvh","ratio":0.05})"));
        const QJsonObject recorded = editScript(document).last().toObject();
        QCOMPARE(recorded["layout"].toString(), QStringLiteral("spiral"));
        QCOMPARE(recorded["parent"].toInt(), 0);
        const PoseTreeNode* keys = tree(document).node(tree(document).node(0)->children.back());
        QVERIFY(keys->targets.size() >= 3);
        QVERIFY(!keys->cursor.empty());
        document.undoStack().undo();
        QCOMPARE(text(document), before);
        // A projection named alone asks for its layout.
        run(document, op(R"({"action":"keyframe","clip":"walk.bvh","ratio":0.05,"projection":"mds"})"));
        QCOMPARE(editScript(document).last().toObject()["layout"].toString(), QStringLiteral("projection"));
    }

    // A path baked into a clip of the document: the frames play() gives, bit
    // for bit, the keys' poses at the keys' times, one undo step that takes
    // the clip away, a script that bakes it again, and allowed on a node of a
    // read-only file (a bake reads the node, it does not change it).
    void bakePlaysThePathIntoAClip()
    {
        Document document;
        resetDocument(document);
        buildBase(document);
        run(document, op(R"({"action":"cursor-path","node":0,"keys":[[0,0,0],[0.5,1,0],[1,0,1],[1.5,1,1]]})"));
        const QByteArray treeBefore = text(document);
        const int commands = document.undoStack().count();
        run(document, op(R"({"action":"bake","node":"walk"})"));
        QCOMPARE(document.undoStack().count(), commands + 1);
        QCOMPARE(text(document), treeBefore);
        QCOMPARE(document.clipIds().size(), size_t(1));
        const ClipId id = document.clipIds().front();
        const Clip& clip = *document.clip(id);
        QCOMPARE(clip.name, QStringLiteral("walk"));
        QVERIFY(clip.sourcePath.isEmpty());
        const Motion played = tree(document).play(0);
        QCOMPARE(clip.motion.frameCount(), played.frameCount());
        QCOMPARE(clip.motion.frameCount(), 1 + static_cast<int>(std::lround(1.5 / tree(document).frameTime())));
        QCOMPARE(clip.motion.frameTime(), tree(document).frameTime());
        QVERIFY(sameFrames(clip.motion, played));
        // At time 0 the cursor sits on target 0: the walk's frame 0 (the node's joints).
        const Motion walk = readMotion(m_clip.toStdString());
        for (int j = 0; j < walk.skeleton().jointCount(); ++j)
            QVERIFY((clip.motion.rotation(0, j).coeffs() - walk.rotation(0, j).coeffs()).norm() < 1e-9);
        QVERIFY(!clip.keyPoses.frames.empty());

        const QJsonObject recorded = editScript(document).last().toObject();
        QCOMPARE(recorded["action"].toString(), QStringLiteral("bake"));
        QCOMPARE(recorded["node"].toInt(), 0);
        QCOMPARE(recorded["name"].toString(), QStringLiteral("walk"));

        document.undoStack().undo();
        QVERIFY(document.clipIds().empty());
        QCOMPARE(text(document), treeBefore);
        document.undoStack().redo();
        QCOMPARE(document.clipIds(), std::vector<ClipId>{id});
        QCOMPARE(document.clip(id)->motion.frameCount(), played.frameCount());

        // The script bakes it again on a fresh document, bit for bit.
        Document replay;
        resetDocument(replay);
        const RunResult result = m_registry.runScript(replay, kNoClip, editScript(document));
        QVERIFY2(result.ok, qPrintable(result.message));
        QCOMPARE(replay.clipIds().size(), size_t(1));
        const Motion& again = replay.clip(replay.clipIds().front())->motion;
        QVERIFY(sameFrames(again, played));

        // A named bake of a read-only node is allowed.
        DocumentTree entry = *document.tree(document.treeIds().front());
        entry.refuseReadOnlyFiles = true;
        PoseTreeFile::write(entry.tree, treePath().toStdString());
        QVERIFY(QFile::setPermissions(treePath(), QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther));
        std::vector<DocumentTree> trees;
        trees.push_back(std::move(entry));
        document.reset({}, std::move(trees), {}, {});
        run(document, op(R"({"action":"bake","node":0,"name":"from theirs"})"));
        QCOMPARE(document.clip(document.clipIds().back())->name, QStringLiteral("from theirs"));
        QFile::setPermissions(treePath(), QFile::ReadOwner | QFile::WriteOwner);
    }

    void viewsHearWhichNodeChanged()
    {
        Document document;
        resetDocument(document);
        buildBase(document);
        std::vector<DocumentChange> heard;
        connect(&document, &Document::changed, this, [&](const DocumentChange& c) { heard.push_back(c); });
        run(document, op(R"({"action":"add-node","name":"arms","parent":0})"));
        QCOMPARE(heard.size(), size_t(1));
        QVERIFY(heard[0].has(DocumentChange::Tree));
        QVERIFY(heard[0].touchesTree(document.treeIds().front()));
        QVERIFY(heard[0].touchesNode(1, PoseTreeChange::Kind::NodeAdded));
        QVERIFY(!heard[0].touches(kNoClip));
        heard.clear();
        run(document, op(R"({"action":"move-target","node":0,"target":2,"to":[0.25,1.25]})"));
        QCOMPARE(heard.size(), size_t(1));
        QVERIFY(heard[0].touchesNode(0, PoseTreeChange::Kind::TargetsChanged));
        QVERIFY(!heard[0].touchesNode(1, PoseTreeChange::Kind::TargetsChanged));
    }
};

QTEST_GUILESS_MAIN(TestPoseTreeTechnique)
#include "test_posetreetechnique.moc"
