// PosePropagation, headless: the technique is compiled in
// (kinema_posepropagation_core) so the tests can build commands and read
// their deltas directly; test_posepropagationplugin covers the plugin as the
// application loads it.

#include "propagationtestutil.h"

#include <posepropagation.h>

#include <motion/rotation.h>

#include <QTest>

using namespace kinema;
using namespace kinema::test;

class TestPosePropagation : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void autoSelection_data();
    void autoSelection();
    void keyPoseGetsOriginalTimesOffset();
    void limitsClampTheOffset();
    void blendFollowsTheDisplacementCurve();
    void neighbouringKeysHoldTheOffset();
    void footIntoFloorLiftsRoot();
    void armEditNeverTouchesRoot();
    void undoRedoBitExact();
    void dragMergesIntoOneEdit_data();
    void dragMergesIntoOneEdit();
    void dragWithChangedFramesStartsNewCommand();
    void badParametersRefused_data();
    void badParametersRefused();
    void operationReplaysExactly();
    void documentBarsAndExplicitIntervals();
    void overlappingBarsComposeInKeyOrder();
    void poseEditOperationIsExplicit();
    void studyTaskRightShoulderForwardSwing();

private:
    Clip m_walk;
};

void TestPosePropagation::initTestCase()
{
    m_walk = prepareClip(test::loadClip("walk_cmu_05_01.bvh"), QStringLiteral("walk"), QString());
    QVERIFY(m_walk.keyPoses.frames.size() >= 10);
}

void TestPosePropagation::autoSelection_data()
{
    QTest::addColumn<int>("keyFrame");
    QTest::addColumn<double>("threshold");
    QTest::addColumn<bool>("editedBefore");
    QTest::newRow("108 at 0.7") << 108 << 0.7 << false;
    QTest::newRow("26 at 0.7") << 26 << 0.7 << false;
    QTest::newRow("393 at 0.7") << 393 << 0.7 << false;
    QTest::newRow("108 at 0.95") << 108 << 0.95 << false;
    QTest::newRow("108 at 0.2") << 108 << 0.2 << false;
    // The features of the edited frames are the document's updated ones.
    QTest::newRow("108 at 0.7, after a leg edit") << 108 << 0.7 << true;
}

void TestPosePropagation::autoSelection()
{
    QFETCH(int, keyFrame);
    QFETCH(double, threshold);
    QFETCH(bool, editedBefore);
    TestDocument t = makeDocument(m_walk);
    if (editedBefore) {
        t.doc().similarity(t.clip);
        QVERIFY(PosePropagation::run(t.doc(), t.clip,
                                     {{"keyFrame", 259}, {"joint", "LeftUpLeg"}, {"rotation", QJsonArray{40, 0, 0}}})
                    .ok);
    }
    const std::vector<int>& keys = t.c().keyPoses.frames;
    const int index = t.c().keyPoses.indexOf(keyFrame);
    QVERIFY2(index >= 0, "the walk's key poses changed: pick key frames from KeyPoseExtractor again");

    // Eq. 1 at the threshold on the unedited clip, the chosen key always in.
    const PoseSimilarity similarity = t.doc().similarity(t.clip);
    std::vector<int> expected;
    for (int i = 0; i < int(keys.size()); ++i)
        if (i == index ||
            (similarity.similarity(keyFrame, keys[i]) >= threshold && similarity.similarity(keyFrame, keys[i]) > 0.0))
            expected.push_back(keys[i]);
    std::vector<int> documents;
    for (int i : similarity.similarKeyPoses(keys, index, threshold, true))
        documents.push_back(keys[i]);
    QCOMPARE(expected, documents);

    const RunResult r = PosePropagation::run(
        t.doc(), t.clip,
        {{"keyFrame", keyFrame}, {"threshold", threshold}, {"joint", "RightArm"}, {"rotation", QJsonArray{0, 0, 5}}});
    QVERIFY2(r.ok, qPrintable(r.message));
    const std::vector<int> selected = frames(topEdit(t.doc())->operation()["select"]);
    QCOMPARE(selected, expected);
    if (threshold == 0.7 && keyFrame == 108)
        QVERIFY2(selected.size() >= 3, "a walk's key pose has similar ones in the other strides");
}

void TestPosePropagation::keyPoseGetsOriginalTimesOffset()
{
    TestDocument t = makeDocument(m_walk);
    const int arm = t.joint("RightArm");
    const Motion before = t.motion();
    const Eigen::Vector3d degrees(4.0, -3.0, 6.0);
    const Eigen::Quaterniond offset = quaternionFromEuler(degrees, RotationOrder::XYZ);
    const RunResult r = PosePropagation::run(
        t.doc(), t.clip,
        {{"keyFrame", 108}, {"joint", "RightArm"}, {"rotation", QJsonArray{4.0, -3.0, 6.0}}, {"order", "XYZ"}});
    QVERIFY2(r.ok, qPrintable(r.message));
    const std::vector<int> selected = frames(topEdit(t.doc())->operation()["select"]);
    QVERIFY(selected.size() >= 3);
    for (int k : selected) {
        const Eigen::Quaterniond target = before.rotation(k, arm) * offset;
        // The premise: the default limits leave this small offset alone.
        QVERIFY(bitEqual(t.c().limits.clamp(before.skeleton(), arm, target, before.rotation(k, arm)), target));
        QVERIFY2(quaternionError(t.motion().rotation(k, arm), target) <= 1e-12, qPrintable(QString::number(k)));
    }
}

void TestPosePropagation::limitsClampTheOffset()
{
    TestDocument t = makeDocument(m_walk);
    const Skeleton& skeleton = t.motion().skeleton();
    const int arm = t.joint("RightArm");
    const RotationOrder order = skeleton.joint(arm).rotationOrder;
    const int key = 108;
    // A tight Z range: 5 degrees above what the chosen key holds.
    const Eigen::Vector3d atKey = eulerFromQuaternion(t.motion().rotation(key, arm), order);
    JointLimits limits = t.c().limits;
    JointLimit limit;
    limit.enabled = true;
    limit.axes[2] = {atKey.z() - 90.0, atKey.z() + 5.0};
    limits.setLimit(arm, limit);
    t.doc().undoStack().push(new SetJointLimitsCommand(t.doc(), t.clip, limits));
    const Motion before = t.motion();

    const RunResult r = PosePropagation::run(t.doc(), t.clip,
                                             {{"keyFrame", key},
                                              {"select", QJsonArray{key}},
                                              {"joint", "RightArm"},
                                              {"rotation", QJsonArray{0, 0, 40}},
                                              {"order", "XYZ"}});
    QVERIFY2(r.ok, qPrintable(r.message));
    const Eigen::Quaterniond original = before.rotation(key, arm);
    const Eigen::Quaterniond target = original * quaternionFromEuler({0, 0, 40}, RotationOrder::XYZ);
    const Eigen::Quaterniond clamped = limits.clamp(skeleton, arm, target, original);
    QVERIFY(quaternionError(clamped, target) > 1e-3);  // the limit was hit
    QVERIFY(quaternionError(t.motion().rotation(key, arm), clamped) <= 1e-12);
    const Eigen::Vector3d result = eulerFromQuaternion(t.motion().rotation(key, arm), order, &atKey);
    QVERIFY2(result.z() <= atKey.z() + 5.0 + 1e-6, qPrintable(QString::number(result.z() - atKey.z())));
}

void TestPosePropagation::blendFollowsTheDisplacementCurve()
{
    TestDocument t = makeDocument(m_walk);
    const Motion before = t.motion();
    const int arm = t.joint("RightArm");
    const int n = before.frameCount(), joints = before.jointCount();
    const RunResult r = PosePropagation::run(
        t.doc(), t.clip, {{"keyFrame", 108}, {"joint", "RightArm"}, {"rotation", QJsonArray{0, 0, 20}}});
    QVERIFY2(r.ok, qPrintable(r.message));
    const MotionEditCommand* command = topEdit(t.doc());
    QCOMPARE(command->technique(), QStringLiteral("pose-propagation"));
    const std::vector<DisplacementKey> bars = barsOf(command->operation(), n);
    QVERIFY(bars.size() >= 3);

    // The delta holds exactly the frames some bar weighs, and the arm alone.
    std::vector<char> weighed(n, 0);
    for (const DisplacementKey& bar : bars)
        for (int f = 0; f < n; ++f)
            if (DisplacementCurve::weight(bar, f) > 0.0)
                weighed[f] = 1;
    const MotionDelta& delta = command->delta();
    QCOMPARE(delta.coveredFrames(), int(std::count(weighed.begin(), weighed.end(), 1)));
    QCOMPARE(delta.joints().indices(), std::vector<int>{arm});
    for (int f = 0; f < n; ++f) {
        for (int j = 0; j < joints; ++j) {
            if (j == arm && weighed[f])
                continue;
            QVERIFY2(bitEqual(before.rotation(f, j), t.motion().rotation(f, j)),
                     qPrintable(QStringLiteral("frame %1 joint %2").arg(f).arg(j)));
        }
        QVERIFY(std::memcmp(before.frameTranslations(f).data(), t.motion().frameTranslations(f).data(),
                            before.frameTranslations(f).size_bytes()) == 0);
    }

    for (const DisplacementKey& bar : bars) {
        const int key = int(bar.key);
        const double full = angularDistance(before.rotation(key, arm), t.motion().rotation(key, arm));
        QVERIFY(full > 10.0 * kDeg);
        // Integer bar ends weigh 0: bit-exact there, unless another bar weighs
        // that frame (an end held on a neighbouring selected key).
        for (double end : {bar.start, bar.end})
            if (end != bar.key && end == std::floor(end) && !weighedByAny(bars, end))
                QVERIFY(bitEqual(before.rotation(int(end), arm), t.motion().rotation(int(end), arm)));
        // Halfway in, strictly between, and exactly the curve's weight of the key's angle.
        for (double edge : {bar.start, bar.end}) {
            const int f = int(std::lround(0.5 * (edge + bar.key)));
            if (f == key || std::abs(edge - bar.key) < 2.0 || weighedByAny(bars, edge))
                continue;
            const double w = DisplacementCurve::weight(bar, f);
            const double angle = angularDistance(before.rotation(f, arm), t.motion().rotation(f, arm));
            QVERIFY2(w > 0.0 && w < 1.0, qPrintable(QString::number(w)));
            QVERIFY(angle > 0.0 && angle < full);
            QVERIFY2(std::abs(angle - w * full) <= 1e-9,
                     qPrintable(QStringLiteral("frame %1: %2 vs %3").arg(f).arg(angle).arg(w * full)));
        }
    }
}

void TestPosePropagation::neighbouringKeysHoldTheOffset()
{
    // 108 selects 119, the next key pose, too: between them the shoulder
    // keeps the whole offset instead of swinging back halfway.
    TestDocument t = makeDocument(m_walk);
    const Motion before = t.motion();
    const int arm = t.joint("RightArm");
    const Eigen::Quaterniond offset(Eigen::AngleAxisd(15.0 * kDeg, Eigen::Vector3d(0.6, 0.0, 0.8)));
    const RunResult r = PosePropagation::run(
        t.doc(), t.clip, {{"keyFrame", 108}, {"joint", "RightArm"}, {"quaternion", quaternionJson(offset)}});
    QVERIFY2(r.ok, qPrintable(r.message));
    const std::vector<int> selected = frames(topEdit(t.doc())->operation()["select"]);
    QVERIFY(std::find(selected.begin(), selected.end(), 119) != selected.end());
    const std::vector<int>& keys = t.c().keyPoses.frames;
    QCOMPARE(keys[t.c().keyPoses.indexOf(108) + 1], 119);
    for (int f = 108; f <= 119; ++f) {
        const Eigen::Quaterniond applied = before.rotation(f, arm).conjugate() * t.motion().rotation(f, arm);
        QVERIFY2(quaternionError(applied, offset) <= 1e-12, qPrintable(QStringLiteral("frame %1").arg(f)));
    }
    // Where the next key pose is not selected the offset still fades out,
    // reaching zero at the bar's end.
    const std::vector<DisplacementKey> bars = barsOf(topEdit(t.doc())->operation(), before.frameCount());
    const DisplacementKey& last = bars.back();
    QVERIFY(last.end > last.key);
    if (last.end == std::floor(last.end))
        QVERIFY(bitEqual(before.rotation(int(last.end), arm), t.motion().rotation(int(last.end), arm)));
}

void TestPosePropagation::footIntoFloorLiftsRoot()
{
    // Found on this walk: hip extension at the 108 strides sinks the right
    // foot into the floor when nothing lifts it (checked below).
    TestDocument t = makeDocument(m_walk);
    const Motion before = t.motion();
    const Clip& clip = t.c();
    const int hip = t.joint("RightUpLeg");
    const int n = before.frameCount();
    const QJsonObject op{{"keyFrame", 108}, {"joint", "RightUpLeg"}, {"rotation", QJsonArray{-30, 0, 0}}};
    const RunResult r = PosePropagation::run(t.doc(), t.clip, op);
    QVERIFY2(r.ok, qPrintable(r.message));
    const MotionEditCommand* command = topEdit(t.doc());
    const std::vector<DisplacementKey> bars = barsOf(command->operation(), n);

    // The premise: the same rotation without the lift, by DisplacementCurve::apply.
    Motion unlifted = before;
    DisplacementCurve curve(bars);
    PoseOffset offset;
    offset.rotations[hip] = quaternionFromEuler({-30, 0, 0}, before.skeleton().joint(hip).rotationOrder);
    curve.apply(unlifted, offset);
    double worstSink = 0.0;
    for (int f = 0; f < n; ++f) {
        const auto h0 = footHeights(clip, before, f), h1 = footHeights(clip, unlifted, f);
        for (int side = 0; side < 2; ++side)
            worstSink = std::max(worstSink, std::min(h0[side], 0.0) - h1[side]);
    }
    QVERIFY2(worstSink > 0.02 * before.skeleton().height(), qPrintable(QString::number(worstSink)));

    // The root is in the delta and lifts along up only, smoothly, just enough.
    const int root = 0;
    QCOMPARE(command->delta().joints().indices(), (std::vector<int>{root, hip}));
    const Eigen::Vector3d up = upAxis(clip);
    double worst = INFINITY, highest = 0.0;
    for (int f = 0; f < n; ++f) {
        const Eigen::Vector3d lift = t.motion().rootTranslation(f) - before.rootTranslation(f);
        const Eigen::Vector3d now = t.motion().rootTranslation(f), was = before.rootTranslation(f);
        for (int axis = 0; axis < 3; ++axis)  // the other axes bit-exact
            if (axis != clip.ground.upAxis)
                QVERIFY(std::memcmp(&now[axis], &was[axis], sizeof(double)) == 0);
        QVERIFY(lift.dot(up) >= 0.0);
        highest = std::max(highest, lift.dot(up));
        QVERIFY(bitEqual(t.motion().rotation(f, root), before.rotation(f, root)));
        QVERIFY(quaternionError(t.motion().rotation(f, hip), unlifted.rotation(f, hip)) <= 1e-12);
        const auto h0 = footHeights(clip, before, f), h1 = footHeights(clip, t.motion(), f);
        for (int side = 0; side < 2; ++side)
            worst = std::min(worst, h1[side] - std::min(h0[side], 0.0));
    }
    QVERIFY(highest >= worstSink * 0.999);
    QVERIFY2(worst >= -1e-9, qPrintable(QString::number(worst)));
    // Just enough: somewhere a foot ends on its limit.
    QVERIFY2(worst <= 1e-9, qPrintable(QString::number(worst)));
    for (const DisplacementKey& bar : bars)
        for (double end : {bar.start, bar.end})
            if (end != bar.key && end == std::floor(end) && !weighedByAny(bars, end))
                QVERIFY(bitEqual(t.motion().rotation(int(end), root), before.rotation(int(end), root)) &&
                        t.motion().rootTranslation(int(end)) == before.rootTranslation(int(end)));
}

void TestPosePropagation::armEditNeverTouchesRoot()
{
    // Some frames of the capture have a foot below the estimated floor; an
    // edit that does not move the feet must not "fix" them.
    TestDocument t = makeDocument(m_walk);
    int below = 0;
    for (int f = 0; f < t.motion().frameCount(); ++f) {
        const auto h = footHeights(t.c(), t.motion(), f);
        below += h[0] < -1e-6 || h[1] < -1e-6;
    }
    QVERIFY(below > 0);
    for (const char* joint : {"RightArm", "LeftLeg"}) {
        // A knee bent further raises its foot: nothing to lift either.
        const RunResult r = PosePropagation::run(
            t.doc(), t.clip, {{"keyFrame", 84}, {"joint", joint}, {"rotation", QJsonArray{30, 0, 0}}});
        QVERIFY2(r.ok, qPrintable(r.message));
        QCOMPARE(topEdit(t.doc())->delta().joints().indices(), std::vector<int>{t.joint(joint)});
    }
}

void TestPosePropagation::undoRedoBitExact()
{
    TestDocument t = makeDocument(m_walk);
    const Motion before = t.motion();
    for (const char* joint : {"RightUpLeg", "RightArm", "Hips"}) {
        const RunResult r = PosePropagation::run(
            t.doc(), t.clip, {{"keyFrame", 108}, {"joint", joint}, {"rotation", QJsonArray{-30, 10, 5}}});
        QVERIFY2(r.ok, qPrintable(r.message));
    }
    const Motion after = t.motion();
    QVERIFY(!bitEqual(before, after));
    for (int i = 0; i < 3; ++i)
        t.doc().undoStack().undo();
    QVERIFY(bitEqual(t.motion(), before));
    for (int i = 0; i < 3; ++i)
        t.doc().undoStack().redo();
    QVERIFY(bitEqual(t.motion(), after));
}

void TestPosePropagation::dragMergesIntoOneEdit_data()
{
    QTest::addColumn<QString>("joint");
    QTest::addColumn<QString>("select");
    QTest::newRow("shoulder, auto") << "RightArm"
                                    << "auto";
    QTest::newRow("hip, lifts the root") << "RightUpLeg"
                                         << "auto";
    QTest::newRow("knee, explicit set") << "RightLeg"
                                        << "108,259";
}

void TestPosePropagation::dragMergesIntoOneEdit()
{
    QFETCH(QString, joint);
    QFETCH(QString, select);
    QJsonValue selectValue(QStringLiteral("auto"));
    if (select != QLatin1String("auto")) {
        QJsonArray a;
        for (const QString& f : select.split(','))
            a.append(f.toInt());
        selectValue = a;
    }
    const Eigen::Quaterniond final(Eigen::AngleAxisd(-35.0 * kDeg, Eigen::Vector3d(1, 0.2, 0).normalized()));
    auto step = [&](const Eigen::Quaterniond& q, quint64 dragId) {
        QJsonObject op{{"keyFrame", 108}, {"joint", joint}, {"select", selectValue}, {"quaternion", quaternionJson(q)}};
        if (dragId)
            op["dragId"] = double(dragId);
        return op;
    };

    TestDocument dragged = makeDocument(m_walk);
    const Motion before = dragged.motion();
    const quint64 dragId = newDragId();
    const int steps = 8;
    for (int i = 1; i <= steps; ++i) {
        const Eigen::Quaterniond q =
            i == steps ? final : Eigen::Quaterniond::Identity().slerp(double(i) / steps, final);
        const RunResult r = PosePropagation::run(dragged.doc(), dragged.clip, step(q, dragId));
        QVERIFY2(r.ok, qPrintable(r.message));
    }
    QCOMPARE(dragged.doc().undoStack().count(), 2);  // the clip, then one edit

    TestDocument single = makeDocument(m_walk);
    const RunResult r = PosePropagation::run(single.doc(), single.clip, step(final, 0));
    QVERIFY2(r.ok, qPrintable(r.message));
    QVERIFY(bitEqual(dragged.motion(), single.motion()));
    QCOMPARE(compact(topEdit(dragged.doc())->operation()), compact(topEdit(single.doc())->operation()));
    QVERIFY(!topEdit(dragged.doc())->operation().contains("dragId"));
    dragged.doc().undoStack().undo();
    QVERIFY(bitEqual(dragged.motion(), before));
    // A new drag after the undo is its own command again.
    QVERIFY(PosePropagation::run(dragged.doc(), dragged.clip, step(final, newDragId())).ok);
    QCOMPARE(dragged.doc().undoStack().count(), 2);
    QVERIFY(bitEqual(dragged.motion(), single.motion()));
}

void TestPosePropagation::dragWithChangedFramesStartsNewCommand()
{
    // Mid-drag the set changes (the user shift-clicks another key pose): the
    // step's frames differ, so it cannot merge; it is a second command, still
    // computed from where the drag began.
    TestDocument t = makeDocument(m_walk);
    const quint64 dragId = newDragId();
    const auto op = [&](const QJsonArray& select, double degrees) {
        return QJsonObject{{"keyFrame", 108},
                           {"joint", "RightArm"},
                           {"select", select},
                           {"rotation", QJsonArray{0, 0, degrees}},
                           {"dragId", double(dragId)}};
    };
    QVERIFY(PosePropagation::run(t.doc(), t.clip, op({108}, 10)).ok);
    QVERIFY(PosePropagation::run(t.doc(), t.clip, op({108}, 20)).ok);
    QVERIFY(PosePropagation::run(t.doc(), t.clip, op({108, 259}, 30)).ok);
    QVERIFY(PosePropagation::run(t.doc(), t.clip, op({108, 259}, 40)).ok);
    QCOMPARE(t.doc().undoStack().count(), 3);

    TestDocument single = makeDocument(m_walk);
    QVERIFY(PosePropagation::run(single.doc(), single.clip,
                                 {{"keyFrame", 108},
                                  {"joint", "RightArm"},
                                  {"select", QJsonArray{108, 259}},
                                  {"rotation", QJsonArray{0, 0, 40}}})
                .ok);
    QVERIFY(bitEqual(t.motion(), single.motion()));
    t.doc().undoStack().undo();
    t.doc().undoStack().undo();
    QVERIFY(bitEqual(t.motion(), m_walk.motion));
}

void TestPosePropagation::badParametersRefused_data()
{
    QTest::addColumn<QString>("json");
    QTest::addColumn<QString>("message");
    const QString ok = QStringLiteral(R"("joint":"RightArm","rotation":[0,0,5])");
    QTest::newRow("no keyFrame") << "{" + ok + "}"
                                 << "\"keyFrame\"";
    QTest::newRow("keyFrame not a key pose") << R"({"keyFrame":100,)" + ok + "}"
                                             << "not a key pose";
    QTest::newRow("keyFrame out of range") << R"({"keyFrame":5000,)" + ok + "}"
                                           << "outside the clip";
    QTest::newRow("keyFrame negative") << R"({"keyFrame":-1,)" + ok + "}"
                                       << "outside the clip";
    QTest::newRow("keyFrame fractional") << R"({"keyFrame":108.5,)" + ok + "}"
                                         << "whole frame";
    QTest::newRow("keyFrame a string") << R"({"keyFrame":"108",)" + ok + "}"
                                       << "must be a number";
    QTest::newRow("unknown joint") << R"({"keyFrame":108,"joint":"RightArmm","rotation":[0,0,5]})"
                                   << "did you mean \"RightArm\"";
    QTest::newRow("joint unlike any") << R"({"keyFrame":108,"joint":"Tail","rotation":[0,0,5]})"
                                      << "this skeleton's joints: \"Hips\"";
    QTest::newRow("joint by index") << R"({"keyFrame":108,"joint":25,"rotation":[0,0,5]})"
                                    << "joint name";
    QTest::newRow("no offset") << R"({"keyFrame":108,"joint":"RightArm"})"
                               << "offset is missing";
    QTest::newRow("both offsets") << R"({"keyFrame":108,"joint":"RightArm","rotation":[0,0,5],"quaternion":[1,0,0,0]})"
                                  << "not both";
    QTest::newRow("rotation of 2") << R"({"keyFrame":108,"joint":"RightArm","rotation":[0,5]})"
                                   << "3 angles";
    QTest::newRow("rotation not numbers") << R"({"keyFrame":108,"joint":"RightArm","rotation":[0,"x",5]})"
                                          << "\"rotation\"[1]";
    QTest::newRow("rotation huge") << R"({"keyFrame":108,"joint":"RightArm","rotation":[0,1e300,5]})"
                                   << "not a sensible angle";
    QTest::newRow("bad order") << R"({"keyFrame":108,"joint":"RightArm","rotation":[0,0,5],"order":"XYQ"})"
                               << "\"order\"";
    QTest::newRow("zero quaternion") << R"({"keyFrame":108,"joint":"RightArm","quaternion":[0,0,0,0]})"
                                     << "length";
    // Named as too large, not as "a length of 0" (its length overflows).
    QTest::newRow("overflowing quaternion") << R"({"keyFrame":108,"joint":"RightArm","quaternion":[1e300,1e300,0,0]})"
                                            << "is outside -1e+06 to 1e+06";
    QTest::newRow("select not key") << R"({"keyFrame":108,"select":[108,109],)" + ok + "}"
                                    << "frame 109";
    QTest::newRow("select word") << R"({"keyFrame":108,"select":"similar",)" + ok + "}"
                                 << "\"select\"";
    QTest::newRow("threshold out of range") << R"({"keyFrame":108,"threshold":1.5,)" + ok + "}"
                                            << "\"threshold\"";
    QTest::newRow("negative bar") << R"({"keyFrame":108,"interval":{"before":-2,"after":4},)" + ok + "}"
                                  << "does not contain it";
    QTest::newRow("half a bar") << R"({"keyFrame":108,"interval":{"before":2},)" + ok + "}"
                                << "both";
    QTest::newRow("bar for unselected key")
        << R"({"keyFrame":108,"select":[108],"interval":[{"frame":108,"before":3,"after":3},{"frame":259,"before":3,"after":3}],)" +
               ok + "}"
        << "not a selected key pose";
    QTest::newRow("bar missing")
        << R"({"keyFrame":108,"select":[108,259],"interval":[{"frame":108,"before":3,"after":3}],)" + ok + "}"
        << "no bar for the selected key pose 259";
    QTest::newRow("bar backwards")
        << R"({"keyFrame":108,"select":[108],"interval":[{"frame":108,"before":-5,"after":3}],)" + ok + "}"
        << "does not contain it";
    QTest::newRow("typo") << R"({"keyFrame":108,"treshold":0.5,)" + ok + "}"
                          << "unknown parameter \"treshold\"";
    QTest::newRow("other technique") << R"({"technique":"retime","keyFrame":108,)" + ok + "}"
                                     << "\"retime\"";
    QTest::newRow("negative dragId") << R"({"keyFrame":108,"dragId":-4,)" + ok + "}"
                                     << "\"dragId\"";
    QTest::newRow("empty keyPoses") << R"({"keyFrame":108,"keyPoses":[],)" + ok + "}"
                                    << "empty";
    QTest::newRow("keyPoses out of range") << R"({"keyFrame":108,"keyPoses":[0,108,900],)" + ok + "}"
                                           << "\"keyPoses\"[2]";
}

void TestPosePropagation::badParametersRefused()
{
    QFETCH(QString, json);
    QFETCH(QString, message);
    QJsonParseError error;
    const QJsonObject op = QJsonDocument::fromJson(json.toUtf8(), &error).object();
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
    TestDocument t = makeDocument(m_walk);
    const RunResult r = PosePropagation::run(t.doc(), t.clip, op);
    QVERIFY(!r.ok);
    QVERIFY2(!r.message.isEmpty() && !r.message.front().isSpace(), qPrintable(r.message));
    QVERIFY2(r.message.contains(message), qPrintable(r.message));
    QCOMPARE(t.doc().undoStack().count(), 1);
    QVERIFY(bitEqual(t.motion(), m_walk.motion));
}

void TestPosePropagation::operationReplaysExactly()
{
    // Recorded with the document's defaults (its bars, auto selection),
    // replayed on a document whose bars, selection and threshold differ.
    TestDocument t = makeDocument(m_walk);
    QVERIFY(PosePropagation::run(t.doc(), t.clip,
                                 {{"keyFrame", 259}, {"joint", "LeftUpLeg"}, {"rotation", QJsonArray{25, -5, 10}}})
                .ok);
    const QJsonObject recorded = topEdit(t.doc())->operation();
    for (const char* key : {"technique", "keyFrame", "keyPoses", "select", "joint", "rotation", "order", "interval"})
        QVERIFY2(recorded.contains(key), key);
    QCOMPARE(recorded["order"].toString(), QStringLiteral("ZYX"));  // the joint's own order, written out

    TestDocument other = makeDocument(m_walk);
    KeyPoseSet keys = other.c().keyPoses;
    keys.bars[259] = {4.0, 9.0};
    keys.frames.erase(keys.frames.begin() + 3);
    other.doc().undoStack().push(new SetKeyPosesCommand(other.doc(), other.clip, keys, QStringLiteral("bars")));
    const RunResult r = PosePropagation::run(other.doc(), other.clip, recorded);
    QVERIFY2(r.ok, qPrintable(r.message));
    QVERIFY(bitEqual(other.motion(), t.motion()));
    QCOMPARE(compact(topEdit(other.doc())->operation()), compact(recorded));
}

void TestPosePropagation::documentBarsAndExplicitIntervals()
{
    TestDocument t = makeDocument(m_walk);
    KeyPoseSet keys = t.c().keyPoses;
    keys.bars[108] = {5.0, 7.0};
    t.doc().undoStack().push(new SetKeyPosesCommand(t.doc(), t.clip, keys, QStringLiteral("bars")));
    auto spansFor = [&](const QJsonObject& extra) {
        QJsonObject op{
            {"keyFrame", 108}, {"select", QJsonArray{108}}, {"joint", "RightArm"}, {"rotation", QJsonArray{0, 0, 5}}};
        for (auto it = extra.begin(); it != extra.end(); ++it)
            op[it.key()] = it.value();
        const RunResult r = PosePropagation::run(t.doc(), t.clip, op);
        if (!r.ok)
            qWarning() << r.message;
        const std::vector<FrameSpan> spans = topEdit(t.doc())->delta().spans();
        t.doc().undoStack().undo();
        return spans;
    };
    // The document's bar: 103 and 115 weigh 0, so 104..114.
    QCOMPARE(spansFor({}), (std::vector<FrameSpan>{{104, 11}}));
    // "auto" ignores the moved ends: out to the arm's turning points.
    const DisplacementKey autoBar =
        KeyPoseSet{.frames = keys.frames, .bars = {}}.resolvedBar(108, t.motion(), t.joint("RightArm"));
    const int first = int(std::floor(autoBar.start)) + 1, last = int(std::ceil(autoBar.end)) - 1;
    QCOMPARE(spansFor({{"interval", "auto"}}), (std::vector<FrameSpan>{{first, last - first + 1}}));
    QCOMPARE(spansFor({{"interval", QJsonObject{{"before", 2.5}, {"after", 0}}}}), (std::vector<FrameSpan>{{106, 3}}));
    QCOMPARE(spansFor({{"interval", QJsonArray{QJsonObject{{"frame", 108}, {"before", 0}, {"after", 0}}}}}),
             (std::vector<FrameSpan>{{108, 1}}));
    // Clipped to the clip at the first key pose.
    QCOMPARE(
        spansFor({{"keyFrame", 0}, {"select", QJsonArray{0}}, {"interval", QJsonObject{{"before", 50}, {"after", 3}}}}),
        (std::vector<FrameSpan>{{0, 3}}));
}

void TestPosePropagation::overlappingBarsComposeInKeyOrder()
{
    TestDocument t = makeDocument(m_walk);
    const Motion before = t.motion();
    const int arm = t.joint("RightArm");
    const QJsonObject op{{"keyFrame", 108},     {"select", QJsonArray{108, 119}},
                         {"joint", "RightArm"}, {"rotation", QJsonArray{0, 0, 12}},
                         {"order", "XYZ"},      {"interval", QJsonObject{{"before", 20}, {"after", 20}}}};
    QVERIFY(PosePropagation::run(t.doc(), t.clip, op).ok);
    Motion reference = before;
    PoseOffset offset;
    offset.rotations[arm] = quaternionFromEuler({0, 0, 12}, RotationOrder::XYZ);
    DisplacementCurve({{88, 108, 128}, {99, 119, 139}}).apply(reference, offset);
    QCOMPARE(topEdit(t.doc())->delta().spans(), (std::vector<FrameSpan>{{89, 50}}));
    for (int f = 0; f < before.frameCount(); ++f)
        QVERIFY2(quaternionError(t.motion().rotation(f, arm), reference.rotation(f, arm)) <= 1e-12,
                 qPrintable(QString::number(f)));
}

void TestPosePropagation::poseEditOperationIsExplicit()
{
    TestDocument t = makeDocument(m_walk);
    SelectionModel& selection = t.doc().selection();
    selection.setClip(t.clip);
    selection.chooseKeyPose(108);
    selection.toggleKeyPose(393);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.1, 0.9, -0.2).normalized()));
    const int arm = t.joint("RightArm");
    const QJsonObject op = PosePropagation::poseEditOperation(t.doc(), t.clip, 108, arm, q, 77);
    QCOMPARE(frames(op["select"]), selection.keyFrames());
    QCOMPARE(frames(op["keyPoses"]), selection.keyFrames());
    QCOMPARE(op["joint"].toString(), QStringLiteral("RightArm"));
    QCOMPARE(op["dragId"].toDouble(), 77.0);
    const QJsonArray quaternion = op["quaternion"].toArray();
    QCOMPARE(quaternion[0].toDouble(), q.w());
    QCOMPARE(quaternion[3].toDouble(), q.z());
    // The bars are left to the run, which records the document's bars for
    // this joint, selected neighbours holding the offset between them.
    QVERIFY(!op.contains("interval"));
    const std::vector<DisplacementKey> expected = t.c().keyPoses.editBars(selection.keyFrames(), t.motion(), arm);
    const RunResult r = PosePropagation::run(t.doc(), t.clip, op);
    QVERIFY2(r.ok, qPrintable(r.message));
    for (int k : selection.keyFrames())
        QVERIFY(quaternionError(t.motion().rotation(k, arm), m_walk.motion.rotation(k, arm) * q) <= 1e-12);
    const QJsonArray interval = topEdit(t.doc())->operation()["interval"].toArray();
    QCOMPARE(interval.size(), qsizetype(expected.size()));
    for (qsizetype i = 0; i < interval.size(); ++i) {
        const QJsonObject bar = interval[i].toObject();
        const int key = bar["frame"].toInt();
        QCOMPARE(double(key), expected[i].key);
        QCOMPARE(key - bar["before"].toDouble(), expected[i].start);
        QCOMPARE(key + bar["after"].toDouble(), expected[i].end);
    }
}

void TestPosePropagation::studyTaskRightShoulderForwardSwing()
{
    // The timeline seed's study task 1: "manipulate the maximum angle of the
    // right shoulder when it swung forwards ... three key frames showed such
    // a pose". Forward swing by the analysis: the right hand ahead of the
    // pelvis along the walking direction.
    TestDocument t = makeDocument(m_walk);
    const Clip& clip = t.c();
    const std::vector<int>& keys = clip.keyPoses.frames;
    // Key poses of each run of forward swing (hand ahead of the pelvis), and
    // the one reaching furthest in each run.
    std::vector<std::pair<double, int>> peaks;
    int best = -1;
    for (size_t i = 0; i <= keys.size(); ++i) {
        const double ahead = i < keys.size() ? handAhead(clip, keys[i]) : -1.0;
        if (ahead > 0.0) {
            if (best < 0 || ahead > handAhead(clip, best))
                best = keys[i];
        } else if (best >= 0) {
            peaks.push_back({handAhead(clip, best), best});
            best = -1;
        }
    }
    std::sort(peaks.rbegin(), peaks.rend());
    QVERIFY(peaks.size() >= 3);
    std::vector<int> three = {peaks[0].second, peaks[1].second, peaks[2].second};
    std::sort(three.begin(), three.end());
    // What the data shows: the three furthest forward swings peak at key
    // poses 108, 259 and 393 (a fourth, weaker one at 519 reaches 0.032
    // heights against 259's 0.037, and the swing from frame 0 barely starts).
    QCOMPARE(three, (std::vector<int>{108, 259, 393}));

    // Choosing the strongest (108) and auto-selecting at 0.7 reaches all three
    // swings, but not exactly those three key poses: it adds 119 (later in
    // 108's own swing) and takes 404 for the third swing, where the peak 393
    // correlates only 0.66 with 108. Every pose it selects swings forward.
    QVERIFY(PosePropagation::run(t.doc(), t.clip,
                                 {{"keyFrame", 108}, {"joint", "RightArm"}, {"quaternion", QJsonArray{1, 0, 0, 0}}})
                .ok);
    const std::vector<int> automatic = frames(topEdit(t.doc())->operation()["select"]);
    t.doc().undoStack().undo();
    QCOMPARE(automatic, (std::vector<int>{108, 119, 259, 404}));
    for (int k : automatic)
        QVERIFY(handAhead(clip, k) > 0.03);
    QVERIFY(t.doc().similarity(t.clip).similarity(108, 393) < 0.7);

    // So the user adds 393 to the set (one shift-click) and rotates the right
    // shoulder forward by 10 degrees about the axis that is sideways on the
    // chosen pose: one operation.
    const Skeleton& skeleton = clip.motion.skeleton();
    const int shoulder = skeleton.roleJoint(JointRole::RightShoulder);
    QCOMPARE(QString::fromStdString(skeleton.joint(shoulder).name), QStringLiteral("RightArm"));
    std::vector<Eigen::Vector3d> positions(skeleton.pointCount());
    std::vector<Eigen::Quaterniond> global(skeleton.jointCount());
    forwardKinematics(skeleton, clip.motion.frameRotations(108), clip.motion.frameTranslations(108), positions, global);
    const Eigen::Vector3d sideways = walkingDirection(clip).cross(upAxis(clip));
    const Eigen::Vector3d localAxis = global[shoulder].conjugate() * sideways;
    const Eigen::Quaterniond offset(Eigen::AngleAxisd(10.0 * kDeg, localAxis.normalized()));
    std::vector<int> edited = automatic;
    edited.push_back(393);
    std::sort(edited.begin(), edited.end());
    QJsonArray select;
    for (int k : edited)
        select.append(k);
    const Motion before = clip.motion;
    const RunResult r = PosePropagation::run(
        t.doc(), t.clip,
        {{"keyFrame", 108}, {"select", select}, {"joint", "RightArm"}, {"quaternion", quaternionJson(offset)}});
    QVERIFY2(r.ok, qPrintable(r.message));

    // Exactly 10 degrees at the chosen pose; the same local offset at the
    // other key poses, whose arm frames turn a little differently, gives
    // 9.6 to 10.0 degrees of forward swing there.
    QVERIFY(std::abs(forwardSwing(clip, t.motion(), 108) - forwardSwing(clip, before, 108) - 10.0) < 1e-6);
    for (int k : edited) {
        const double change = forwardSwing(clip, t.motion(), k) - forwardSwing(clip, before, k);
        qInfo("key pose %d: forward swing %.2f -> %.2f degrees (%+.3f)", k, forwardSwing(clip, before, k),
              forwardSwing(clip, t.motion(), k), change);
        QVERIFY2(std::abs(change - 10.0) < 0.5, qPrintable(QStringLiteral("key %1: %2").arg(k).arg(change)));
        QVERIFY(handAhead(clip, k) > 0.03);  // read from the edited clip: still swinging forward
    }
    QCOMPARE(t.doc().undoStack().count(), 2);
}

QTEST_GUILESS_MAIN(TestPosePropagation)
#include "test_posepropagation.moc"
