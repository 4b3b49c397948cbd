#pragma once

#include <document/documentcommand.h>
#include <editing/technique.h>

#include <Eigen/Geometry>

#include <QCoreApplication>
#include <QJsonObject>

#include <memory>

namespace kinema {

// Pose edit propagation (Timeline-based motion editing, §4.1.1), headless: one local
// rotation offset of one joint, applied at the chosen key pose and at every
// selected similar key pose, clamped by the clip's joint limits, blended in
// over each key pose's interval bar by the DisplacementCurve weights, with
// the root lifted over a bar where a foot would otherwise sink into the
// floor. The result is one MotionEditCommand whose delta covers exactly the
// frames inside the bars and the edited joint (and the root when it lifts).
//
// Parameters (JSON):
//   keyFrame    the chosen key pose (a frame of `keyPoses`)
//   keyPoses    [frames]; default: the clip's key pose set. Recorded
//               operations list the selected key poses only: with the
//               selection and the bars explicit, that is all a replay needs
//   threshold   eq. 1 similarity for "auto" selection; default 0.7
//   select      "auto" (default) | [key frames]; keyFrame is always included
//   joint       joint name
//   rotation    [x, y, z] degrees, Euler angles in `order` (default: the
//               joint's own channel order), in the joint's frame: new local
//               rotation = original local x offset
//   quaternion  [w, x, y, z], the exact alternative to rotation/order
//   interval    "auto" (ends that follow the joint's movement out to its
//               neighbouring turning points, KeyPoseSet::editBars) |
//               {"before": B, "after": A} for every selected key |
//               [{"frame", "before", "after"}] one per selected key;
//               default: the document's bars (KeyPoseSet::resolvedBar)
//   dragId      steps of one drag with the same id merge into one command
//               equal to a single edit with the last step's offset
//
// Built on the technique kit (editing/technique.h): the kit reads the common
// parameters, continues the drag and pushes; this class holds what is pose
// propagation's own.
class PosePropagationTechnique : public Technique {
public:
    PosePropagationTechnique();
    // Pose edits (the pose editor's rings, the curve editor's drags).
    std::vector<GestureKind> claimedGestures() const override { return {GestureKind::PoseEdit}; }
    std::optional<QJsonObject> gestureOperation(const Document& document, const Gesture& gesture,
                                                QString* error) const override;

protected:
    std::unique_ptr<DocumentCommand> build(const TechniqueEdit& edit) override;
};

// The technique without a plugin object, for tests and benches.
class PosePropagation {
    Q_DECLARE_TR_FUNCTIONS(PosePropagation)
public:
    static constexpr const char* kTechniqueId = "pose-propagation";

    // Validates `parameters`, builds the command and pushes it on the
    // document's stack; bad parameters push nothing and say what is wrong.
    static RunResult run(Document& document, ClipId clip, const QJsonObject& parameters);

    // The same without pushing (benches and tests time and inspect it);
    // nullptr and *error on failure.
    static std::unique_ptr<MotionEditCommand> buildCommand(Document& document, ClipId clip,
                                                           const QJsonObject& parameters, QString* error);

    // How the undo history names an offset: "20.0° about X" for a rotation
    // about one of the joint's axes, else its angle and axis.
    static QString describeRotation(const Eigen::Quaterniond& offset);

    // The operation a pose editor gesture stands for: the document's
    // selection as the key poses and the selection, the exact quaternion,
    // and the document's bars (left for the run to resolve, which records
    // them explicitly), so the recorded edit does not depend on state a
    // script lacks.
    static QJsonObject poseEditOperation(const Document& document, ClipId clip, int keyFrame, int joint,
                                         const Eigen::Quaterniond& offset, quint64 dragId);
};

}  // namespace kinema
