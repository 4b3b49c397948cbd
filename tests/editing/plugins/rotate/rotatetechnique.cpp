// "test-rotate": the smallest real technique, for the loader, edit script and
// command line tests. It turns one joint by a quaternion offset over a frame
// range, in the joint's own frame (new local rotation = old x offset):
//   {"technique": "test-rotate", "joint": "RightArm", "quaternion": [w, x, y, z],
//    "first": F, "last": L}
// "first" and "last" (inclusive) default to the whole clip.

#include <editing/technique.h>

#include <QObject>

namespace kinema::test {

class RotateTechnique : public QObject, public Technique {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KINEMA_EDIT_TECHNIQUE_IID FILE "plugin.json")
    Q_INTERFACES(kinema::EditTechnique)

public:
    RotateTechnique() : Technique("test-rotate", {"joint", "quaternion", "first", "last"}) {}

protected:
    std::unique_ptr<DocumentCommand> build(const TechniqueEdit& edit) override
    {
        ParameterReader& p = edit.parameters();
        const int joint = p.joint();
        const Eigen::Quaterniond offset = p.rotation(joint, "rotation", "quaternion");
        const int first = p.frame("first", 0);
        const int last = p.frame("last", p.frameCount() - 1);
        if (p.ok() && last < first)
            p.fail(tr("\"last\" must not come before \"first\""));
        if (!p.ok())
            return nullptr;
        JointMask mask(edit.motion().jointCount());
        mask.set(joint);
        MotionDelta delta = edit.captureFromOrigin({FrameSpan{first, last - first + 1}}, mask);
        delta.frameSlots().forEachFrame([&](int slot, int frame) {
            delta.after(slot, 0) = (edit.origin().rotation(frame, joint) * offset).normalized();
        });
        return edit.motionCommand(std::move(delta), tr("Rotate %1").arg(p.json()["joint"].toString()));
    }
};

}  // namespace kinema::test

#include "rotatetechnique.moc"
