// A propagated edit must read as part of the motion, not as a flick: with
// the default interval bars, the offset an edit adds moves no faster than
// the edited joint itself usually does (its 95th-percentile speed in the
// clip), on every shipped clip and skeleton, while each selected key pose
// still gets the whole offset.
#include "propagationtestutil.h"

#include <motionspeed.h>
#include <posepropagation.h>

#include <motion/rotation.h>

#include <QTest>

using namespace kinema;
using namespace kinema::test;

namespace {

struct Measured {
    int key = 0;
    double barFrames = 0.0;
    double barMs = 0.0;
    double offsetPeak = 0.0;   // deg/s
    double offsetAccel = 0.0;  // deg/s^2, peak
    double jointP95 = 0.0;     // deg/s
    double jointAccelP95 = 0.0;
    double keyError = 0.0;  // largest quaternion error at a selected key
    std::vector<int> selected;
};

// The edit of the issue: 20 degrees about the joint's local X at the clip's
// middle key pose, similar key poses selected at 0.7, bars as given (none:
// the document's defaults).
Measured measure(const Clip& prepared, int joint, const QJsonValue& interval, const std::vector<int>& select = {})
{
    TestDocument t = makeDocument(prepared);
    const Motion before = t.motion();
    const std::vector<int>& keys = t.c().keyPoses.frames;
    Measured m;
    m.key = keys[keys.size() / 2];
    QJsonObject op{{"keyFrame", m.key},
                   {"joint", QString::fromStdString(before.skeleton().joint(joint).name)},
                   {"rotation", QJsonArray{20, 0, 0}},
                   {"order", "XYZ"}};
    if (!interval.isUndefined())
        op["interval"] = interval;
    if (!select.empty()) {
        QJsonArray frames;
        for (int f : select)
            frames.append(f);
        op["select"] = frames;
    }
    const RunResult r = PosePropagation::run(t.doc(), t.clip, op);
    if (!r.ok) {
        qWarning() << r.message;
        return m;
    }
    const QJsonObject recorded = topEdit(t.doc())->operation();
    const std::vector<int> selected = frames(recorded["select"]);
    m.selected = selected;
    for (const DisplacementKey& bar : barsOf(recorded, before.frameCount()))
        if (bar.key == m.key) {
            m.barFrames = bar.end - bar.start;
            m.barMs = m.barFrames * before.frameTime() * 1000.0;
        }
    const std::vector<double> offset = offsetSpeeds(before, t.motion(), joint);
    const std::vector<double> own = angularSpeeds(before, joint);
    m.offsetPeak = peak(offset);
    m.offsetAccel = peak(accelerations(offset, before.frameTime()));
    m.jointP95 = percentile(own, 0.95);
    m.jointAccelP95 = percentile(accelerations(own, before.frameTime()), 0.95);
    const Eigen::Quaterniond q = quaternionFromEuler({20, 0, 0}, RotationOrder::XYZ);
    for (int k : selected)
        m.keyError = std::max(m.keyError, quaternionError(t.motion().rotation(k, joint), before.rotation(k, joint) * q));
    return m;
}

// The former default for comparison: halfway to the neighbouring key poses,
// selected neighbours holding the offset between them.
QJsonArray halfwayBars(const KeyPoseSet& keys, const std::vector<int>& selected, int frameCount)
{
    QJsonArray out;
    auto isSelected = [&](int frame) { return std::binary_search(selected.begin(), selected.end(), frame); };
    for (int k : selected) {
        const int i = keys.indexOf(k);
        const int previous = i > 0 ? keys.frames[i - 1] : -1;
        const int next = i + 1 < int(keys.frames.size()) ? keys.frames[i + 1] : -1;
        double before = previous >= 0 ? 0.5 * (k - previous) : k;
        double after = next >= 0 ? 0.5 * (next - k) : frameCount - 1 - k;
        if (previous >= 0 && isSelected(previous))
            before = k - previous;
        if (next >= 0 && isSelected(next))
            after = next - k;
        out.append(QJsonObject{{"frame", k}, {"before", before}, {"after", after}});
    }
    return out;
}

}  // namespace

class TestPropagationSmoothness : public QObject {
    Q_OBJECT

private slots:
    void armEditRidesTheMotion_data() { addClipRows(); }
    void armEditRidesTheMotion();
};

void TestPropagationSmoothness::armEditRidesTheMotion()
{
    QFETCH(QString, clip);
    Clip prepared = prepareClip(loadClip(clip), clip, QString());
    const Skeleton& skeleton = prepared.motion.skeleton();
    int arm = skeleton.roleJoint(JointRole::RightShoulder);
    if (arm < 0)
        arm = skeleton.roleJoint(JointRole::LeftShoulder);
    QVERIFY(arm >= 0);
    QVERIFY(prepared.keyPoses.frames.size() >= 3);
    // The bar alone is measured: limits that clamp the 20 degrees would
    // lower the offset and flatter the speed.
    prepared.limits.setLimit(arm, JointLimit{});

    const Measured now = measure(prepared, arm, QJsonValue::Undefined);
    const Measured old = measure(
        prepared, arm, halfwayBars(prepared.keyPoses, now.selected, prepared.motion.frameCount()), now.selected);
    // clip | joint | key | selected | bar frames | bar ms | offset peak deg/s | joint p95 deg/s |
    // halfway bars: ms, offset peak | offset peak deg/s^2 | joint p95 deg/s^2
    qInfo("| %s | %s | %d | %d | %.0f | %.0f | %.0f | %.0f | %.0f, %.0f | %.0f | %.0f |", qPrintable(clip),
          skeleton.joint(arm).name.c_str(), now.key, int(now.selected.size()), now.barFrames, now.barMs,
          now.offsetPeak, now.jointP95, old.barMs, old.offsetPeak, now.offsetAccel, now.jointAccelP95);
    QVERIFY(!now.selected.empty());
    QVERIFY2(now.keyError <= 1e-12, qPrintable(QString::number(now.keyError)));
    QVERIFY2(now.offsetPeak <= now.jointP95,
             qPrintable(QStringLiteral("the offset moves at %1 deg/s, the joint's own 95th percentile is %2 deg/s")
                            .arg(now.offsetPeak)
                            .arg(now.jointP95)));
    // Its acceleration stays within the joint's own too, and it is never
    // faster than with the former halfway bars.
    QVERIFY2(now.offsetAccel <= now.jointAccelP95,
             qPrintable(QStringLiteral("the offset accelerates at %1 deg/s^2, the joint's own 95th percentile is %2")
                            .arg(now.offsetAccel)
                            .arg(now.jointAccelP95)));
    QVERIFY(now.offsetPeak <= old.offsetPeak + 1e-9);
}

QTEST_GUILESS_MAIN(TestPropagationSmoothness)
#include "test_propagationsmoothness.moc"
