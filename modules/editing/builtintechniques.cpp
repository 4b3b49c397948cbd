#include "builtintechniques.h"

#include <document/mergeids.h>

#include <QJsonArray>

namespace kinema {

// ------------------------------------------------------------ interval bars

IntervalBarTechnique::IntervalBarTechnique()
    : Technique(QString::fromLatin1(kId),
                {QStringLiteral("keyFrame"), QStringLiteral("before"), QStringLiteral("after")})
{
}

std::optional<QJsonObject> IntervalBarTechnique::gestureOperation(const Document&, const Gesture& gesture,
                                                                  QString* error) const
{
    if (gesture.kind != GestureKind::BarDrag || gesture.keyFrame < 0) {
        if (error)
            *error = tr("Drag an end of a key pose's interval bar.");
        return std::nullopt;
    }
    QJsonObject op{{"technique", QString::fromLatin1(kId)},
                   {"keyFrame", gesture.keyFrame},
                   {"before", gesture.before},
                   {"after", gesture.after}};
    if (gesture.dragId != 0)
        op["dragId"] = static_cast<double>(gesture.dragId);
    return op;
}

std::unique_ptr<DocumentCommand> IntervalBarTechnique::build(const TechniqueEdit& edit)
{
    ParameterReader& p = edit.parameters();
    const int key = p.frame(QStringLiteral("keyFrame"), std::nullopt, tr("the key pose whose bar moves"));
    // -1 is "automatic"; anything else reaches 0 or more frames.
    const double before = p.number(QStringLiteral("before"), -1.0, -1.0, p.frameCount());
    const double after = p.number(QStringLiteral("after"), -1.0, -1.0, p.frameCount());
    if (!p.ok())
        return nullptr;
    KeyPoseSet keyPoses = edit.clip().keyPoses;
    if (keyPoses.indexOf(key) < 0) {
        p.fail(tr("\"keyFrame\" %1 is not a key pose").arg(key));
        return nullptr;
    }
    const IntervalBar bar{before < 0.0 ? -1.0 : before, after < 0.0 ? -1.0 : after};
    if (bar.isAuto())
        keyPoses.bars.erase(key);
    else
        keyPoses.bars[key] = bar;
    return std::make_unique<SetKeyPosesCommand>(edit.document(), edit.clipId(), std::move(keyPoses),
                                                tr("Move Interval Bar"), mergeid::kIntervalBarDrag, edit.dragId(),
                                                p.operation());
}

// ------------------------------------------------------------ joint limits

namespace {

const char* const kAxisKeys[3] = {"x", "y", "z"};

}  // namespace

JointLimitsTechnique::JointLimitsTechnique()
    : Technique(QString::fromLatin1(kId), {QStringLiteral("joint"), QStringLiteral("enabled"), QStringLiteral("x"),
                                           QStringLiteral("y"), QStringLiteral("z"), QStringLiteral("reset")})
{
}

std::unique_ptr<DocumentCommand> JointLimitsTechnique::build(const TechniqueEdit& edit)
{
    ParameterReader& p = edit.parameters();
    const int joint = p.joint(QStringLiteral("joint"), tr("the joint whose limits change"));
    if (!p.ok())
        return nullptr;
    const Motion& motion = edit.motion();
    JointLimits limits =
        edit.clip().limits.jointCount() == motion.jointCount() ? edit.clip().limits : JointLimits(motion.jointCount());
    JointLimit limit = limits.limit(joint);
    const QJsonValue reset = p.json()["reset"];
    if (!reset.isUndefined() && !reset.isBool())
        p.fail(tr("\"reset\" must be true or false"));
    if (reset.toBool()) {
        if (p.has(QStringLiteral("enabled")) || p.has("x") || p.has("y") || p.has("z"))
            p.fail(tr("\"reset\" takes the capture's defaults; give no \"enabled\", \"x\", \"y\" or \"z\" with it"));
        limit = JointLimits::fromMotion(motion).limit(joint);
        p.record(QStringLiteral("reset"), true);
    } else {
        const QJsonValue enabled = p.json()["enabled"];
        if (!enabled.isUndefined() && !enabled.isBool())
            p.fail(tr("\"enabled\" must be true or false"));
        limit.enabled = enabled.isBool() ? enabled.toBool() : limit.enabled;
        for (int axis = 0; axis < 3; ++axis) {
            const QString key = QString::fromLatin1(kAxisKeys[axis]);
            if (p.has(key)) {
                const QJsonArray range = p.json()[key].toArray();
                if (!p.json()[key].isArray() || range.size() != 2) {
                    p.fail(tr("\"%1\" must be [min, max] in degrees").arg(key));
                    break;
                }
                double ends[2] = {};
                for (int i = 0; i < 2; ++i)
                    if (p.readNumber(range[i], QStringLiteral("\"%1\"[%2]").arg(key).arg(i), &ends[i]) &&
                        (ends[i] < -180.0 || ends[i] > 180.0))
                        p.fail(tr("\"%1\"[%2] = %3 is outside -180 to 180 degrees").arg(key).arg(i).arg(ends[i]));
                limit.axes[axis] = {ends[0], ends[1]};
            }
            p.record(key, QJsonArray{limit.axes[axis].min, limit.axes[axis].max});
        }
        p.record(QStringLiteral("enabled"), limit.enabled);
    }
    if (!p.ok())
        return nullptr;
    limits.setLimit(joint, limit);
    return std::make_unique<SetJointLimitsCommand>(edit.document(), edit.clipId(), std::move(limits), edit.dragId(),
                                                   p.operation());
}

}  // namespace kinema
