// The technique kit on the CMU walk: "test-sway" (tests/editing/plugins/sway,
// built only on the kit) loads, runs headless and from a scripted gesture,
// merges a drag into one command equal to one edit, and undoes bit for bit;
// the parameter reader's checks and messages; gesture routing with two
// claimants; the built-in techniques the views' gestures become.

#include "testdata.h"

#include <document/documentcommand.h>
#include <editing/builtintechniques.h>
#include <editing/techniqueregistry.h>
#include <motion/rotation.h>

#include <testpaths.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QtTest>

#include <cstring>

using namespace kinema;

namespace {

bool bitEqual(const Motion& a, const Motion& b)
{
    return a.rotations().size() == b.rotations().size() &&
           std::memcmp(a.rotations().data(), b.rotations().data(), a.rotations().size() * sizeof(Eigen::Quaterniond)) ==
               0 &&
           a.translations().size() == b.translations().size() &&
           std::memcmp(a.translations().data(), b.translations().data(),
                       a.translations().size() * sizeof(Eigen::Vector3d)) == 0;
}

bool bitEqualQ(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::memcmp(a.coeffs().data(), b.coeffs().data(), 4 * sizeof(double)) == 0;
}

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return a.angularDistance(b);
}

struct Session {
    Document document;
    TechniqueRegistry registry;
    ClipId clip = kNoClip;

    explicit Session(const Clip& walk)
    {
        registry.loadPlugins({kinema::test::binaryFile("tests/plugins-kit")});
        auto* add = new AddClipCommand(document, walk);
        document.undoStack().push(add);
        clip = add->clipId();
    }
    const Motion& motion() const { return document.clip(clip)->motion; }
    int joint(const char* name) const { return motion().skeleton().findJoint(name); }
};

QJsonObject parse(const char* json)
{
    return QJsonDocument::fromJson(QByteArray(json)).object();
}

// A second pose-edit technique, to be routed to instead of test-sway.
class Second : public Technique {
public:
    Second() : Technique(QStringLiteral("second"), {}) {}
    std::vector<GestureKind> claimedGestures() const override { return {GestureKind::PoseEdit}; }
    std::optional<QJsonObject> gestureOperation(const Document&, const Gesture&, QString*) const override
    {
        ++calls;
        return QJsonObject{{"technique", "second"}};
    }
    mutable int calls = 0;

protected:
    std::unique_ptr<DocumentCommand> build(const TechniqueEdit& edit) override
    {
        edit.parameters().fail(QStringLiteral("second makes no edits"));
        return nullptr;
    }
};

}  // namespace

class TestTechniqueKit : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void loadsAndRunsHeadless();
    void runsFromAScriptedGesture();
    void dragMergesIntoOneEdit();
    void dragWhoseFramesChangeStillStartsFromItsOrigin();
    void readerMessages_data();
    void readerMessages();
    void readerRecordsExplicitValues();
    void clipReferences();
    void routesToTheChosenClaimant();
    void intervalBarsAndJointLimitsAreOperations();

private:
    Clip m_walk;
};

void TestTechniqueKit::initTestCase()
{
    m_walk =
        prepareClip(test::loadClip("walk_cmu_05_01.bvh"), QStringLiteral("walk"), QStringLiteral("/clips/walk.bvh"));
}

void TestTechniqueKit::loadsAndRunsHeadless()
{
    Session s(m_walk);
    QVERIFY2(s.registry.technique("test-sway"), qPrintable(s.registry.unknownTechniqueMessage("test-sway")));
    const QJsonObject op = parse(R"({"technique": "test-sway", "frame": 120, "interval": [100, 150],
        "joint": "LeftArm", "part": "right-arm", "rotation": [0, 0, 30], "order": "XYZ"})");
    const RunResult r = s.registry.runOperation(s.document, s.clip, op);
    QVERIFY2(r.ok, qPrintable(r.message));
    QCOMPARE(s.document.undoStack().count(), 2);

    // At the peak every joint of the set turns by the full rotation, nothing
    // outside the interval or the set moves.
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(30.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
    const int leftArm = s.joint("LeftArm"), rightArm = s.joint("RightArm"), hips = s.joint("Hips");
    QVERIFY(angleBetween(s.motion().rotation(120, leftArm), m_walk.motion.rotation(120, leftArm) * turn) < 1e-12);
    QVERIFY(angleBetween(s.motion().rotation(120, rightArm), m_walk.motion.rotation(120, rightArm) * turn) < 1e-12);
    QCOMPARE(s.motion().rotation(120, hips).coeffs(), m_walk.motion.rotation(120, hips).coeffs());
    QCOMPARE(s.motion().rotation(99, leftArm).coeffs(), m_walk.motion.rotation(99, leftArm).coeffs());
    QCOMPARE(s.motion().rotation(151, leftArm).coeffs(), m_walk.motion.rotation(151, leftArm).coeffs());

    // Smooth: the arm's angle to the original grows and shrinks linearly,
    // no frame-to-frame jump larger than the ramp's slope.
    double previous = 0.0;
    for (int f = 100; f <= 150; ++f) {
        const double angle = angleBetween(s.motion().rotation(f, leftArm), m_walk.motion.rotation(f, leftArm));
        QVERIFY2(std::abs(angle - previous) <= 30.0 * M_PI / 180.0 / 20.0 + 1e-9, qPrintable(QString::number(f)));
        previous = angle;
    }

    s.document.undoStack().undo();
    QVERIFY(bitEqual(s.motion(), m_walk.motion));
    s.document.undoStack().redo();
    s.document.undoStack().undo();
    QVERIFY(bitEqual(s.motion(), m_walk.motion));
}

void TestTechniqueKit::runsFromAScriptedGesture()
{
    Session s(m_walk);
    QCOMPARE(s.registry.gestureTechnique(GestureKind::PoseEdit)->techniqueId(), QStringLiteral("test-sway"));
    const QJsonArray script{parse(R"({"gesture": "pose-edit", "keyFrame": 200, "joint": "RightUpLeg",
        "quaternion": [0.9659258262890683, 0.25881904510252074, 0, 0]})")};
    const RunResult r = s.registry.runScript(s.document, s.clip, script);
    QVERIFY2(r.ok, qPrintable(r.message));
    const int leg = s.joint("RightUpLeg");
    const Eigen::Quaterniond turn(0.9659258262890683, 0.25881904510252074, 0, 0);
    QVERIFY(angleBetween(s.motion().rotation(200, leg), m_walk.motion.rotation(200, leg) * turn) < 1e-12);
    QCOMPARE(s.motion().rotation(189, leg).coeffs(), m_walk.motion.rotation(189, leg).coeffs());

    // The history holds the technique's explicit operation, which replays it.
    const QJsonArray recorded = editScript(s.document);
    QCOMPARE(recorded.size(), qsizetype(1));
    QCOMPARE(recorded[0].toObject()["technique"].toString(), QStringLiteral("test-sway"));
    QCOMPARE(recorded[0].toObject()["interval"].toArray(), (QJsonArray{190, 210}));
    Session replay(m_walk);
    QVERIFY(replay.registry.runScript(replay.document, replay.clip, recorded).ok);
    QVERIFY(bitEqual(replay.motion(), s.motion()));

    // A malformed gesture says which field.
    const RunResult bad = s.registry.runScript(
        s.document, s.clip, QJsonArray{parse(R"({"gesture": "pose-edit", "keyFrame": 200, "joint": "RightUpLog"})")});
    QVERIFY(!bad.ok);
    QVERIFY2(bad.message.contains("did you mean \"RightUpLeg\""), qPrintable(bad.message));
    QVERIFY2(bad.message.contains("gesture pose-edit"), qPrintable(bad.message));
}

void TestTechniqueKit::dragMergesIntoOneEdit()
{
    Session dragged(m_walk);
    const int arm = dragged.joint("RightArm");
    const Eigen::Quaterniond final(Eigen::AngleAxisd(0.6, Eigen::Vector3d(0.3, 0.2, -0.9).normalized()));
    const quint64 dragId = newDragId();
    for (int step = 1; step <= 8; ++step) {
        Gesture g;
        g.clip = dragged.clip;
        g.keyFrame = 300;
        g.joint = arm;
        g.offset = Eigen::Quaterniond::Identity().slerp(step / 8.0, final);
        if (step == 8)
            g.offset = final;
        g.dragId = dragId;
        const RunResult r = dragged.registry.runGesture(dragged.document, g);
        QVERIFY2(r.ok, qPrintable(r.message));
    }
    QCOMPARE(dragged.document.undoStack().count(), 2);  // the clip, one edit

    // The same as one gesture with the last offset, bit for bit.
    Session once(m_walk);
    Gesture g;
    g.clip = once.clip;
    g.keyFrame = 300;
    g.joint = arm;
    g.offset = final;
    QVERIFY(once.registry.runGesture(once.document, g).ok);
    QVERIFY(bitEqual(dragged.motion(), once.motion()));
    QVERIFY(!editScript(dragged.document)[0].toObject().contains("dragId"));

    dragged.document.undoStack().undo();
    QVERIFY(bitEqual(dragged.motion(), m_walk.motion));
}

void TestTechniqueKit::dragWhoseFramesChangeStillStartsFromItsOrigin()
{
    // Steps over other frames cannot merge: they chain, and each is still
    // computed from the state the drag began from.
    Session s(m_walk);
    const quint64 dragId = newDragId();
    for (int last : {140, 150, 160}) {
        const QJsonObject op{{"technique", "test-sway"},          {"frame", 120},
                             {"interval", QJsonArray{100, last}}, {"joint", "Head"},
                             {"rotation", QJsonArray{20, 0, 0}},  {"dragId", double(dragId)}};
        QVERIFY(s.registry.runOperation(s.document, s.clip, op).ok);
    }
    Session once(m_walk);
    QVERIFY(once.registry
                .runOperation(once.document, once.clip,
                              {{"technique", "test-sway"},
                               {"frame", 120},
                               {"interval", QJsonArray{100, 160}},
                               {"joint", "Head"},
                               {"rotation", QJsonArray{20, 0, 0}}})
                .ok);
    QVERIFY(bitEqual(s.motion(), once.motion()));
    while (s.document.undoStack().index() > 1)  // all but the clip
        s.document.undoStack().undo();
    QVERIFY(bitEqual(s.motion(), m_walk.motion));
}

void TestTechniqueKit::readerMessages_data()
{
    QTest::addColumn<QString>("json");
    QTest::addColumn<QString>("message");
    const QString ok = R"("interval": [100, 150], "joint": "LeftArm", "rotation": [0, 0, 5])";
    QTest::newRow("frame missing") << "{" + ok + "}"
                                   << "\"frame\" is missing";
    QTest::newRow("frame outside") << R"({"frame": 5000, )" + ok + "}"
                                   << "\"frame\" is frame 5000, outside the clip (frames 0 to";
    QTest::newRow("frame fractional") << R"({"frame": 1.5, )" + ok + "}"
                                      << "whole frame";
    QTest::newRow("frame outside interval") << R"({"frame": 90, )" + ok + "}"
                                            << "outside \"interval\"";
    QTest::newRow("interval backwards")
        << R"({"frame": 120, "interval": [150, 100], "joint": "LeftArm", "rotation": [0, 0, 5]})"
        << "before it begins";
    QTest::newRow("interval shape") << R"({"frame": 120, "interval": [100], "joint": "LeftArm", "rotation": [0, 0, 5]})"
                                    << "[first, last]";
    QTest::newRow("interval object")
        << R"({"frame": 120, "interval": {"first": 100, "last": 9000}, "joint": "LeftArm", "rotation": [0, 0, 5]})"
        << "\"interval\" last is frame 9000";
    QTest::newRow("joint typo")
        << R"({"frame": 120, "interval": [100, 150], "joint": "LeftArn", "rotation": [0, 0, 5]})"
        << "did you mean \"LeftArm\"";
    QTest::newRow("part typo")
        << R"({"frame": 120, "interval": [100, 150], "joint": "LeftArm", "part": "left-amr", "rotation": [0, 0, 5]})"
        << "did you mean \"left-arm\"";
    QTest::newRow("bad order")
        << R"({"frame": 120, "interval": [100, 150], "joint": "LeftArm", "rotation": [0, 0, 5], "order": "XXY"})"
        << "\"order\" must be one of";
    QTest::newRow("both offsets")
        << R"({"frame": 120, "interval": [100, 150], "joint": "LeftArm", "rotation": [0, 0, 5], "quaternion": [1, 0, 0, 0]})"
        << "not both";
    QTest::newRow("zero quaternion")
        << R"({"frame": 120, "interval": [100, 150], "joint": "LeftArm", "quaternion": [0, 0, 0, 0]})"
        << "length other than 0";
    QTest::newRow("unknown key")
        << R"({"frame": 120, "intervall": [100, 150], "joint": "LeftArm", "rotation": [0, 0, 5]})"
        << "unknown parameter \"intervall\" (did you mean \"interval\"?";
    QTest::newRow("other technique") << R"({"technique": "retime", "frame": 120, )" + ok + "}"
                                     << "\"technique\" is \"retime\", not \"test-sway\"";
    QTest::newRow("bad dragId") << R"({"frame": 120, "dragId": 1.5, )" + ok + "}"
                                << "\"dragId\" must be a whole";
}

void TestTechniqueKit::readerMessages()
{
    QFETCH(QString, json);
    QFETCH(QString, message);
    Session s(m_walk);
    const RunResult r = s.registry.technique("test-sway")->run(s.document, s.clip, parse(json.toUtf8().constData()));
    QVERIFY(!r.ok);
    QVERIFY2(r.message.contains(message), qPrintable(r.message));
    QCOMPARE(s.document.undoStack().count(), 1);
    QVERIFY(bitEqual(s.motion(), m_walk.motion));
}

void TestTechniqueKit::readerRecordsExplicitValues()
{
    Session s(m_walk);
    const QJsonObject json = parse(R"({"a": 1.5, "keys": [30, 10, 10], "threshold": 0.5})");
    ParameterReader p(s.document, s.clip, json, QStringLiteral("t"), {"a", "b", "keys", "threshold", "joint"});
    QVERIFY(p.ok());
    QCOMPARE(p.number("a", std::nullopt, 0.0, 2.0), 1.5);
    QCOMPARE(p.number("b", 7.0), 7.0);  // a default, written out
    QCOMPARE(p.frames("keys"), (std::vector<int>{10, 30}));
    QCOMPARE(p.threshold(), 0.5);
    QVERIFY(p.ok());
    const QJsonObject op = p.operation();
    QCOMPARE(op["technique"].toString(), QStringLiteral("t"));
    QCOMPARE(op["b"].toDouble(), 7.0);
    QCOMPARE(op["keys"].toArray(), (QJsonArray{10, 30}));
    // The first failure is kept; later reads do nothing.
    QCOMPARE(p.joint(), -1);
    QVERIFY2(p.error().contains("\"joint\" (a joint name) is missing"), qPrintable(p.error()));
    QCOMPARE(p.number("a", 3.0), 3.0);
    QVERIFY(p.error().contains("joint"));
    // A rotation in another order is that order's Euler angles.
    ParameterReader q(s.document, s.clip, parse(R"({"rotation": [10, 20, 30], "order": "zyx"})"), "t",
                      {"rotation", "order"});
    const Eigen::Quaterniond r = q.rotation();
    QVERIFY(q.ok());
    QVERIFY(bitEqualQ(r, quaternionFromEuler(Eigen::Vector3d(10, 20, 30), RotationOrder::ZYX)));
    QVERIFY(angleBetween(r, quaternionFromEuler(Eigen::Vector3d(10, 20, 30), RotationOrder::XYZ)) > 0.1);
    QCOMPARE(q.operation()["order"].toString(), QStringLiteral("ZYX"));
}

void TestTechniqueKit::clipReferences()
{
    Session s(m_walk);
    auto* second = new AddClipCommand(s.document, m_walk);
    s.document.undoStack().push(second);
    auto read = [&](const QJsonValue& value, QString* error) {
        ParameterReader p(s.document, s.clip, QJsonObject{{"source", value}}, "t", {"source"});
        const ClipId id = p.clipReference("source");
        *error = p.error();
        return id;
    };
    QString error;
    QCOMPARE(read(second->clipId(), &error), second->clipId());
    QCOMPARE(read(QStringLiteral("/clips/walk.bvh"), &error), s.clip);  // by path, the first that matches
    QCOMPARE(read(QStringLiteral("walk"), &error), s.clip);             // by name
    QCOMPARE(read(QStringLiteral("wakl"), &error), kNoClip);
    QVERIFY2(error.contains("did you mean \"walk\""), qPrintable(error));
    QCOMPARE(read(99, &error), kNoClip);
    QVERIFY2(error.contains("not a clip of the document"), qPrintable(error));
}

void TestTechniqueKit::routesToTheChosenClaimant()
{
    Session s(m_walk);
    Second second;
    QVERIFY(s.registry.registerTechnique(&second, {}));
    QCOMPARE(s.registry.gestureClaimants(GestureKind::PoseEdit).size(), size_t(2));
    QCOMPARE(s.registry.gestureTechnique(GestureKind::PoseEdit)->techniqueId(), QStringLiteral("test-sway"));
    QVERIFY(!s.registry.routeGesture(GestureKind::PoseEdit, QStringLiteral("interval-bars")));  // does not claim it
    QVERIFY(s.registry.routeGesture(GestureKind::PoseEdit, QStringLiteral("second")));
    Gesture g;
    g.clip = s.clip;
    g.keyFrame = 50;
    g.joint = 3;
    const RunResult r = s.registry.runGesture(s.document, g);
    QVERIFY(!r.ok);
    QCOMPARE(r.message, QStringLiteral("second makes no edits"));
    QCOMPARE(second.calls, 1);
    QVERIFY(!s.registry.handlesGesture(GestureKind::CursorDrag));
    g.kind = GestureKind::CursorDrag;
    QVERIFY(s.registry.runGesture(s.document, g).message.contains("no technique takes cursor-drag"));
    QVERIFY(s.registry.unregisterTechnique(&second));
    QCOMPARE(s.registry.gestureTechnique(GestureKind::PoseEdit)->techniqueId(), QStringLiteral("test-sway"));
}

void TestTechniqueKit::intervalBarsAndJointLimitsAreOperations()
{
    Session s(m_walk);
    KeyPoseSet keys = s.document.clip(s.clip)->keyPoses;
    QVERIFY(keys.frames.size() > 3);
    const int key = keys.frames[2];
    const quint64 dragId = newDragId();
    for (double before : {3.0, 5.0, 8.0}) {
        Gesture bar;
        bar.kind = GestureKind::BarDrag;
        bar.clip = s.clip;
        bar.keyFrame = key;
        bar.before = before;
        bar.dragId = dragId;
        const RunResult r = s.registry.runGesture(s.document, bar);
        QVERIFY2(r.ok, qPrintable(r.message));
    }
    QCOMPARE(s.document.undoStack().count(), 2);  // one bar drag
    QCOMPARE(s.document.clip(s.clip)->keyPoses.bars.at(key), (IntervalBar{8.0, -1.0}));

    const QJsonObject limits{
        {"technique", "joint-limits"}, {"joint", "LeftForeArm"}, {"enabled", true}, {"x", QJsonArray{-10, 120}}};
    QVERIFY(s.registry.runOperation(s.document, s.clip, limits).ok);
    const int elbow = s.joint("LeftForeArm");
    QCOMPARE(s.document.clip(s.clip)->limits.limit(elbow).axes[0], (AngleRange{-10, 120}));
    QVERIFY(s.document.clip(s.clip)->limits.limit(elbow).enabled);
    const RunResult bad = s.registry.runOperation(
        s.document, s.clip, {{"technique", "joint-limits"}, {"joint", "LeftForeArm"}, {"y", QJsonArray{0, 200}}});
    QVERIFY2(bad.message.contains("outside -180 to 180"), qPrintable(bad.message));

    // Both reach the edit script and replay on a fresh document.
    const QJsonArray script = editScript(s.document);
    QCOMPARE(script.size(), qsizetype(2));
    QCOMPARE(script[0].toObject()["technique"].toString(), QStringLiteral("interval-bars"));
    QCOMPARE(script[0].toObject()["before"].toDouble(), 8.0);
    Session replay(m_walk);
    QVERIFY(replay.registry.runScript(replay.document, replay.clip, script).ok);
    QVERIFY(replay.document.clip(replay.clip)->keyPoses == s.document.clip(s.clip)->keyPoses);
    QVERIFY(replay.document.clip(replay.clip)->limits == s.document.clip(s.clip)->limits);
    s.document.undoStack().undo();
    s.document.undoStack().undo();
    QVERIFY(s.document.clip(s.clip)->keyPoses == m_walk.keyPoses);
    QVERIFY(s.document.clip(s.clip)->limits == m_walk.limits);
}

QTEST_GUILESS_MAIN(TestTechniqueKit)
#include "test_techniquekit.moc"
