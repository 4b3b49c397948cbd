#pragma once

#include <document/documentcommand.h>
#include <editing/technique.h>
#include <views/workbench.h>

#include <testpaths.h>

#include <QDir>
#include <QJsonArray>
#include <QString>

#include <vector>

namespace kinema::test {

// A stand-in for the pose-edit technique in view tests, built on the kit:
// it takes pose edit gestures, records each one, and applies it at the key
// frame only (new local = the rotation before the drag x offset), so a view's
// gestures can be checked and followed.
class RecordingHandler : public Technique {
public:
    explicit RecordingHandler(Document&)
        : Technique(QStringLiteral("test-recording"), {"keyFrame", "joint", "quaternion"})
    {
    }
    mutable std::vector<Gesture> requests;

    std::vector<GestureKind> claimedGestures() const override { return {GestureKind::PoseEdit}; }
    std::optional<QJsonObject> gestureOperation(const Document& document, const Gesture& gesture,
                                                QString* error) const override
    {
        requests.push_back(gesture);
        const Clip* clip = document.clip(gesture.clip);
        if (!clip || gesture.joint < 0 || gesture.joint >= clip->motion.jointCount()) {
            *error = QStringLiteral("bad request");
            return std::nullopt;
        }
        const Eigen::Quaterniond& q = gesture.offset;
        return QJsonObject{{"technique", techniqueId()},
                           {"keyFrame", gesture.keyFrame},
                           {"joint", QString::fromStdString(clip->motion.skeleton().joint(gesture.joint).name)},
                           {"quaternion", QJsonArray{q.w(), q.x(), q.y(), q.z()}},
                           {"dragId", static_cast<double>(gesture.dragId)}};
    }

protected:
    std::unique_ptr<DocumentCommand> build(const TechniqueEdit& edit) override
    {
        ParameterReader& p = edit.parameters();
        const int frame = p.frame("keyFrame");
        const int joint = p.joint();
        const Eigen::Quaterniond offset = p.rotation(joint);
        if (!p.ok())
            return nullptr;
        JointMask mask(edit.motion().jointCount());
        mask.set(joint);
        MotionDelta delta = edit.captureFromOrigin({{frame, 1}}, mask);
        delta.after(0, 0) = (edit.origin().rotation(frame, joint) * offset).normalized();
        return edit.motionCommand(std::move(delta), QStringLiteral("test edit"));
    }
};

// Makes `handler` the technique the workbench's pose edits go to, or, with
// nullptr, leaves pose edits to nobody: a stand-in for loading and unloading
// the pose edit technique.
inline void setPoseEditHandler(Workbench& workbench, RecordingHandler* handler)
{
    TechniqueRegistry& registry = workbench.registry();
    for (EditTechnique* claimant : registry.gestureClaimants(GestureKind::PoseEdit))
        registry.unregisterTechnique(claimant);
    if (handler)
        registry.registerTechnique(handler, {});
    workbench.notifyTechniquesChanged();
}

inline QString artifactPath(const QString& name)
{
    const QString dir = artifactsDir();
    return dir + QLatin1Char('/') + name;
}

}  // namespace kinema::test
