// The "smooth" plugin as Kinema runs it: loaded from the folder it was built
// into, run headless on a real clip (the CMU walk an installed Kinema ships),
// undone bit for bit; a drag of its strength ends where one run would; bad
// parameters are refused with a message and change nothing.

#include <document/clip.h>
#include <document/documentcommand.h>
#include <editing/techniqueregistry.h>
#include <formats/motionio.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QtTest>

#include <cstring>

using namespace kinema;

namespace {

bool bitEqual(const Motion& a, const Motion& b)
{
    return a.rotations().size() == b.rotations().size() &&
           std::memcmp(a.rotations().data(), b.rotations().data(),
                       a.rotations().size() * sizeof(Eigen::Quaterniond)) == 0 &&
           a.translations().size() == b.translations().size() &&
           std::memcmp(a.translations().data(), b.translations().data(),
                       a.translations().size() * sizeof(Eigen::Vector3d)) == 0;
}

bool bitEqual(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::memcmp(a.coeffs().data(), b.coeffs().data(), 4 * sizeof(double)) == 0;
}

// How far each frame's rotation strays from the steady turn its two
// neighbours predict (radians, summed over [first + 1, last - 1]): what
// smoothing takes away.
double roughness(const Motion& motion, int joint, int first, int last)
{
    double sum = 0.0;
    for (int f = first + 1; f < last; ++f) {
        const Eigen::Quaterniond& previous = motion.rotation(f - 1, joint);
        const Eigen::Quaterniond& here = motion.rotation(f, joint);
        sum += (here * previous.conjugate() * here).angularDistance(motion.rotation(f + 1, joint));
    }
    return sum;
}

QJsonObject parse(const char* json)
{
    return QJsonDocument::fromJson(json).object();
}

struct Session {
    Document document;
    ClipId clip = kNoClip;

    explicit Session(const Clip& walk)
    {
        auto* add = new AddClipCommand(document, walk);
        document.undoStack().push(add);
        clip = add->clipId();
    }
    const Motion& motion() const { return document.clip(clip)->motion; }
    int joint(const char* name) const { return motion().skeleton().findJoint(name); }
    const MotionEditCommand* top() const
    {
        return dynamic_cast<const MotionEditCommand*>(document.undoStack().command(document.undoStack().index() - 1));
    }
};

}  // namespace

class TestSmooth : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void smoothsOneJoint();
    void smoothsABodyPart();
    void undoIsExact();
    void dragEndsWhereOneRunWould();
    void refusesBadParameters_data();
    void refusesBadParameters();

private:
    RunResult run(Session& session, const QJsonObject& operation) const
    {
        return m_registry.runOperation(session.document, session.clip, operation);
    }

    TechniqueRegistry m_registry;
    Clip m_walk;
};

void TestSmooth::initTestCase()
{
    m_registry.loadPlugins({QStringLiteral(SMOOTH_PLUGIN_DIR)});
    QVERIFY2(m_registry.refused().empty(), m_registry.refused().empty() ? "" : qPrintable(m_registry.refused()[0].reason));
    QVERIFY(m_registry.technique(QStringLiteral("smooth")));
    const QString path = QStringLiteral(SMOOTH_TEST_CLIP);
    QVERIFY2(QFileInfo(path).isFile(), qPrintable(path + QStringLiteral(" is missing")));
    m_walk = prepareClip(readMotion(path.toStdString()), QStringLiteral("walk"), path);
    QVERIFY(m_walk.motion.frameCount() > 400);
}

void TestSmooth::smoothsOneJoint()
{
    Session session(m_walk);
    const int arm = session.joint("RightForeArm");
    QVERIFY(arm >= 0);
    const RunResult result =
        run(session, parse(R"({"technique": "smooth", "joint": "RightForeArm", "interval": [100, 400]})"));
    QVERIFY2(result.ok, qPrintable(result.message));

    // One command, over exactly the interval and the joint, recording the
    // defaults it settled on: a replay needs nothing else.
    const MotionEditCommand* command = session.top();
    QVERIFY(command);
    QCOMPARE(command->delta().spans(), (std::vector<FrameSpan>{{100, 301}}));
    QCOMPARE(command->delta().joints().indices(), std::vector<int>{arm});
    QCOMPARE(command->operation(),
             parse(R"({"technique": "smooth", "joint": "RightForeArm", "interval": [100, 400],
                       "strength": 1, "radius": 4})"));

    const Motion& before = m_walk.motion;
    const Motion& after = session.motion();
    const double was = roughness(before, arm, 100, 400), now = roughness(after, arm, 100, 400);
    qInfo("RightForeArm roughness over 100..400: %.4f -> %.4f rad", was, now);
    QVERIFY2(now < 0.5 * was, qPrintable(QStringLiteral("%1 -> %2").arg(was).arg(now)));
    int changed = 0;
    for (int f = 0; f < before.frameCount(); ++f)
        for (int j = 0; j < before.jointCount(); ++j) {
            const bool same = bitEqual(before.rotation(f, j), after.rotation(f, j));
            if (j != arm || f < 100 || f > 400)
                QVERIFY2(same, qPrintable(QStringLiteral("frame %1, joint %2 changed").arg(f).arg(j)));
            else
                changed += same ? 0 : 1;
        }
    QVERIFY2(changed > 290, qPrintable(QString::number(changed)));
    QCOMPARE(after.translations(), before.translations());
}

void TestSmooth::smoothsABodyPart()
{
    Session session(m_walk);
    const RunResult result =
        run(session, parse(R"({"technique": "smooth", "part": "left-leg", "strength": 0.5, "radius": 8})"));
    QVERIFY2(result.ok, qPrintable(result.message));
    const JointMask leg = m_walk.motion.skeleton().bodyPartMask(BodyPart::LeftLeg);
    QVERIFY(leg.count() >= 3);
    QCOMPARE(session.top()->delta().joints(), leg);
    QCOMPARE(session.top()->delta().spans(), (std::vector<FrameSpan>{{0, m_walk.motion.frameCount()}}));
    // Frame 0 is the T-pose the BVH conversion adds; the walk starts after it.
    const int last = m_walk.motion.frameCount() - 1;
    for (int j : leg.indices()) {
        const double was = roughness(m_walk.motion, j, 10, last), now = roughness(session.motion(), j, 10, last);
        qInfo("%s roughness %.4f -> %.4f rad", m_walk.motion.skeleton().joint(j).name.c_str(), was, now);
        QVERIFY(was < 1e-9 ? now < 1e-9 : now < 0.8 * was);
    }
}

void TestSmooth::undoIsExact()
{
    Session session(m_walk);
    QVERIFY(run(session, parse(R"({"technique": "smooth", "part": "upper-body", "interval": [50, 500]})")).ok);
    const Motion smoothed = session.motion();
    QVERIFY(!bitEqual(smoothed, m_walk.motion));
    session.document.undoStack().undo();
    QVERIFY(bitEqual(session.motion(), m_walk.motion));
    session.document.undoStack().redo();
    QVERIFY(bitEqual(session.motion(), smoothed));
}

void TestSmooth::dragEndsWhereOneRunWould()
{
    // A strength slider dragged: every step carries one dragId.
    Session dragged(m_walk);
    const int commands = dragged.document.undoStack().count();
    for (const char* strength : {"0.25", "0.5", "0.75", "1"}) {
        const QByteArray step = QByteArray(R"({"technique": "smooth", "joint": "LeftArm", "interval": [200, 300],
                                               "dragId": 7, "strength": )") + strength + "}";
        QVERIFY(run(dragged, parse(step.constData())).ok);
    }
    QCOMPARE(dragged.document.undoStack().count(), commands + 1);

    Session once(m_walk);
    QVERIFY(run(once, parse(R"({"technique": "smooth", "joint": "LeftArm", "interval": [200, 300]})")).ok);
    QVERIFY(bitEqual(dragged.motion(), once.motion()));
    // The drag's id is not recorded: a script replays the drag's end as one edit.
    QCOMPARE(dragged.top()->operation(), once.top()->operation());

    dragged.document.undoStack().undo();
    QVERIFY(bitEqual(dragged.motion(), m_walk.motion));
}

void TestSmooth::refusesBadParameters_data()
{
    QTest::addColumn<QByteArray>("operation");
    QTest::addColumn<QString>("message");
    QTest::newRow("misspelt joint") << QByteArray(R"({"joint": "RightArmm"})")
                                    << QStringLiteral("unknown joint \"RightArmm\" (did you mean \"RightArm\"");
    QTest::newRow("unknown part") << QByteArray(R"({"part": "left-arn"})")
                                  << QStringLiteral("unknown body part \"left-arn\" (did you mean \"left-arm\"");
    QTest::newRow("joint and part") << QByteArray(R"({"joint": "Head", "part": "head"})")
                                    << QStringLiteral("give either \"joint\" or \"part\", not both");
    QTest::newRow("neither") << QByteArray(R"({"strength": 0.5})")
                             << QStringLiteral("say what to smooth: \"joint\" (a joint name) or \"part\" (a body part)");
    QTest::newRow("strength") << QByteArray(R"({"joint": "Head", "strength": 2})")
                              << QStringLiteral("\"strength\" 2 is outside 0 to 1");
    QTest::newRow("fractional radius") << QByteArray(R"({"joint": "Head", "radius": 2.5})")
                                       << QStringLiteral("\"radius\" must be a whole number of frames, not 2.5");
    QTest::newRow("interval outside") << QByteArray(R"({"joint": "Head", "interval": [100, 5000]})")
                                      << QStringLiteral("\"interval\" last is frame 5000, outside the clip");
    QTest::newRow("interval reversed") << QByteArray(R"({"joint": "Head", "interval": [300, 100]})")
                                       << QStringLiteral("\"interval\" ends at frame 100, before it begins (300)");
    QTest::newRow("misspelt parameter") << QByteArray(R"({"joint": "Head", "strenght": 1})")
                                        << QStringLiteral("unknown parameter \"strenght\" (did you mean \"strength\"?");
}

void TestSmooth::refusesBadParameters()
{
    QFETCH(QByteArray, operation);
    QFETCH(QString, message);
    Session session(m_walk);
    QJsonObject json = QJsonDocument::fromJson(operation).object();
    json[QStringLiteral("technique")] = QStringLiteral("smooth");
    const int commands = session.document.undoStack().count();
    const RunResult result = run(session, json);
    QVERIFY(!result.ok);
    QVERIFY2(result.message.startsWith(message), qPrintable(result.message));
    QCOMPARE(session.document.undoStack().count(), commands);
    QVERIFY(bitEqual(session.motion(), m_walk.motion));
}

QTEST_GUILESS_MAIN(TestSmooth)
#include "test_smooth.moc"
