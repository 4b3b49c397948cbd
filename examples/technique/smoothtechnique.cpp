// "smooth": a moving average of one joint's rotations, or of every joint of a
// body part, over an interval. Each frame's rotation moves toward the mean of
// the rotations within "radius" frames of it, by "strength" (1: all the way),
// ramping in over "radius" frames at each end of the interval so the edit
// joins the frames around it without a step. Rotations only: a root's
// position channels stay as captured.
//   {"technique": "smooth", "joint": J | "part": P, "interval": [A, B],
//    "strength": 0..1, "radius": 1..60}
// "interval" defaults to the whole clip, "strength" to 1, "radius" to 4.

#include <editing/technique.h>
#include <motion/rotation.h>

#include <QObject>

#include <algorithm>
#include <cmath>

namespace kinema::example {

class SmoothTechnique : public QObject, public Technique {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KINEMA_EDIT_TECHNIQUE_IID FILE "plugin.json")
    Q_INTERFACES(kinema::EditTechnique)

public:
    SmoothTechnique() : Technique("smooth", {"joint", "part", "interval", "strength", "radius"}) {}

protected:
    std::unique_ptr<DocumentCommand> build(const TechniqueEdit& edit) override
    {
        ParameterReader& p = edit.parameters();
        if (p.has("joint") == p.has("part"))
            p.fail(p.has("joint") ? tr("give either \"joint\" or \"part\", not both")
                                  : tr("say what to smooth: \"joint\" (a joint name) or \"part\" (a body part)"));
        JointMask joints(edit.motion().jointCount());
        if (p.has("part"))
            joints = edit.motion().skeleton().bodyPartMask(p.bodyPart());
        else if (const int joint = p.joint(); joint >= 0)
            joints.set(joint);
        const FrameInterval interval = p.interval("interval", FrameInterval{0, p.frameCount() - 1});
        const double strength = p.number("strength", 1.0, 0.0, 1.0);
        const double radius = p.number("radius", 4.0, 1.0, 60.0);
        if (p.ok() && radius != std::floor(radius))
            p.fail(tr("\"radius\" must be a whole number of frames, not %1").arg(radius));
        if (p.ok() && joints.empty())
            p.fail(tr("this skeleton has no joints in body part \"%1\"").arg(p.operation()["part"].toString()));
        if (!p.ok())
            return nullptr;

        // Every value is read from the drag's origin, never from the clip as
        // the last step left it: N steps end where one run would.
        const DragOrigin& origin = edit.origin();
        const int r = static_cast<int>(radius), lastFrame = p.frameCount() - 1;
        MotionDelta delta = edit.captureFromOrigin({interval.span()}, joints);
        delta.frameSlots().forEachFrame([&](int slot, int frame) {
            // Symmetric, narrowed at the clip's ends: a steady turn stays put.
            const int reach = std::min({r, frame, lastFrame - frame});
            const int fromEnd = std::min(frame - interval.first, interval.last - frame);
            const double weight = strength * std::min(1.0, (fromEnd + 1.0) / (r + 1.0));
            for (int js = 0; js < delta.maskedJointCount(); ++js) {
                const int joint = delta.jointOfSlot(js);
                const Eigen::Quaterniond centre = origin.rotation(frame, joint);
                Eigen::Vector4d sum = Eigen::Vector4d::Zero();
                for (int f = frame - reach; f <= frame + reach; ++f)
                    sum += alignedTo(origin.rotation(f, joint), centre).coeffs();
                delta.after(slot, js) = slerpShortest(centre, Eigen::Quaterniond(sum.normalized()), weight);
            }
        });
        const QString what = p.operation()[p.has("part") ? "part" : "joint"].toString();
        return edit.motionCommand(std::move(delta), tr("Smooth %1").arg(what));
    }
};

}  // namespace kinema::example

#include "smoothtechnique.moc"
