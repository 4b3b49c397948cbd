// "test-rotate": the smallest real technique, for the loader, edit script and
// command line tests. It turns one joint by a quaternion offset over a frame
// range, in the joint's own frame (new local rotation = old x offset):
//   {"technique": "test-rotate", "joint": "RightArm", "quaternion": [w, x, y, z],
//    "first": F, "last": L}
// "first" and "last" (inclusive) default to the whole clip.

#include <document/documentcommand.h>
#include <document/mergeids.h>
#include <editing/edittechnique.h>

#include <QJsonArray>
#include <QObject>

#include <cmath>

namespace kinema::test {

class RotateTechnique : public QObject, public EditTechnique {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KINEMA_EDIT_TECHNIQUE_IID FILE "plugin.json")
    Q_INTERFACES(kinema::EditTechnique)

public:
    QString techniqueId() const override { return QStringLiteral("test-rotate"); }

    RunResult run(Document& document, ClipId clipId, const QJsonObject& parameters) override
    {
        const Clip* clip = document.clip(clipId);
        if (!clip)
            return RunResult::failure(tr("there is no clip %1").arg(clipId));
        const Motion& motion = clip->motion;

        const QString jointName = parameters.value("joint").toString();
        const int joint = motion.skeleton().findJoint(jointName.toStdString());
        if (joint < 0)
            return RunResult::failure(tr("\"joint\": \"%1\" is not a joint of this clip").arg(jointName));

        const QJsonArray q = parameters.value("quaternion").toArray();
        bool finite = q.size() == 4;
        for (const QJsonValue& v : q)
            finite = finite && v.isDouble() && std::isfinite(v.toDouble());
        if (!finite)
            return RunResult::failure(tr("\"quaternion\" must be four numbers [w, x, y, z]"));
        Eigen::Quaterniond offset(q[0].toDouble(), q[1].toDouble(), q[2].toDouble(), q[3].toDouble());
        if (!(offset.norm() > 1e-9))
            return RunResult::failure(tr("\"quaternion\" must not be zero"));
        offset.normalize();

        int first = 0, last = motion.frameCount() - 1;
        if (!frame(parameters, "first", motion, &first) || !frame(parameters, "last", motion, &last))
            return RunResult::failure(
                tr("\"first\" and \"last\" must be frames of the clip (0..%1)").arg(motion.frameCount() - 1));
        if (last < first)
            return RunResult::failure(tr("\"last\" must not come before \"first\""));

        JointMask mask(motion.jointCount());
        mask.set(joint);
        MotionDelta delta = MotionDelta::capture(motion, {FrameSpan{first, last - first + 1}}, mask);
        const int slot = delta.jointSlot(joint);
        for (int f = 0; f < delta.coveredFrames(); ++f)
            delta.after(f, slot) = (delta.before(f, slot) * offset).normalized();
        document.undoStack().push(new MotionEditCommand(document, clipId, std::move(delta),
                                                        tr("Rotate %1").arg(jointName), mergeid::kTestMotionEdit, 0,
                                                        parameters));
        return RunResult::success();
    }

private:
    static bool frame(const QJsonObject& parameters, const char* key, const Motion& motion, int* out)
    {
        const QJsonValue v = parameters.value(QLatin1String(key));
        if (v.isUndefined())
            return true;
        const double d = v.toDouble(-1.0);
        if (!v.isDouble() || d != std::floor(d) || d < 0 || d >= motion.frameCount())
            return false;
        *out = static_cast<int>(d);
        return true;
    }
};

}  // namespace kinema::test

#include "rotatetechnique.moc"
