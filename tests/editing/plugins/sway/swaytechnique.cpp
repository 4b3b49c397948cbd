// "test-sway", built only on the technique kit: turns a joint (and, with
// "part", every joint of a body part) by a rotation over an interval, fully
// at "frame" and fading linearly to nothing at the interval's ends. It takes
// pose edit gestures: a ring drag sways the picked joint over 10 frames
// either side of the key pose.
//   {"technique": "test-sway", "frame": F, "interval": [A, B], "joint": J,
//    "part": P, "rotation": [x, y, z] | "quaternion": [w, x, y, z]}

#include <editing/technique.h>

#include <QJsonArray>
#include <QObject>

#include <algorithm>

namespace kinema::test {

class SwayTechnique : public QObject, public Technique {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KINEMA_EDIT_TECHNIQUE_IID FILE "plugin.json")
    Q_INTERFACES(kinema::EditTechnique)

public:
    SwayTechnique() : Technique("test-sway", {"frame", "interval", "joint", "part", "rotation", "order", "quaternion"})
    {
    }

    std::vector<GestureKind> claimedGestures() const override { return {GestureKind::PoseEdit}; }

    std::optional<QJsonObject> gestureOperation(const Document& document, const Gesture& g,
                                                QString* error) const override
    {
        const Clip* clip = document.clip(g.clip);
        if (!clip || g.joint < 0 || g.joint >= clip->motion.jointCount()) {
            *error = tr("Pick a joint to sway first.");
            return std::nullopt;
        }
        const int last = clip->motion.frameCount() - 1;
        return QJsonObject{{"technique", techniqueId()},
                           {"frame", g.keyFrame},
                           {"interval", QJsonArray{std::max(0, g.keyFrame - 10), std::min(last, g.keyFrame + 10)}},
                           {"joint", QString::fromStdString(clip->motion.skeleton().joint(g.joint).name)},
                           {"quaternion", QJsonArray{g.offset.w(), g.offset.x(), g.offset.y(), g.offset.z()}},
                           {"dragId", double(g.dragId)}};
    }

protected:
    std::unique_ptr<DocumentCommand> build(const TechniqueEdit& edit) override
    {
        ParameterReader& p = edit.parameters();
        const int peak = p.frame("frame");
        const FrameInterval interval = p.interval("interval");
        const int joint = p.joint();
        JointMask mask =
            p.has("part") ? edit.motion().skeleton().bodyPartMask(p.bodyPart()) : JointMask(edit.motion().jointCount());
        const Eigen::Quaterniond rotation = p.rotation(joint);
        if (p.ok() && (peak < interval.first || peak > interval.last))
            p.fail(tr("\"frame\" %1 lies outside \"interval\"").arg(peak));
        if (!p.ok())
            return nullptr;
        mask.set(joint);
        MotionDelta delta = edit.captureFromOrigin({interval.span()}, mask);
        delta.frameSlots().forEachFrame([&](int slot, int frame) {
            const int reach = frame < peak ? peak - interval.first + 1 : interval.last - peak + 1;
            const double weight = 1.0 - double(std::abs(frame - peak)) / reach;
            const Eigen::Quaterniond turn = Eigen::Quaterniond::Identity().slerp(weight, rotation);
            for (int js = 0; js < delta.maskedJointCount(); ++js)
                delta.after(slot, js) = edit.origin().rotation(frame, delta.jointOfSlot(js)) * turn;
        });
        return edit.motionCommand(std::move(delta), tr("Sway"), EditFocus{edit.clipId(), peak, {peak}, joint});
    }
};

}  // namespace kinema::test

#include "swaytechnique.moc"
