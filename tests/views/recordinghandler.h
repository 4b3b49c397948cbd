#pragma once

#include <document/documentcommand.h>
#include <document/mergeids.h>
#include <views/workbench.h>

#include <QDir>
#include <QString>

#include <vector>

namespace kinema::test {

// A stand-in for the pose-edit technique in view tests: records every request
// and applies it at the key frame only, new local = the rotation before the
// drag x offset, through a merging MotionEditCommand, so a view's requests can
// be checked and followed.
class RecordingHandler : public PoseEditHandler {
public:
    explicit RecordingHandler(Document& document) : m_document(document) {}
    std::vector<PoseEditRequest> requests;

    RunResult editPose(const PoseEditRequest& request) override
    {
        requests.push_back(request);
        const Clip* clip = m_document.clip(request.clip);
        if (!clip || request.keyFrame < 0 || request.keyFrame >= clip->motion.frameCount() || request.joint < 0 ||
            request.joint >= clip->motion.jointCount())
            return RunResult::failure(QStringLiteral("bad request"));
        JointMask mask(clip->motion.jointCount());
        mask.set(request.joint);
        MotionDelta delta = MotionDelta::capture(clip->motion, {{request.keyFrame, 1}}, mask);
        const MotionEditCommand* previous =
            MotionEditCommand::continuedDrag(m_document, request.clip, mergeid::kTestMotionEdit, request.dragId);
        const Eigen::Quaterniond original = previous ? previous->delta().before(0, 0) : delta.before(0, 0);
        delta.after(0, 0) = (original * request.offset).normalized();
        m_document.undoStack().push(new MotionEditCommand(m_document, request.clip, std::move(delta),
                                                          QStringLiteral("test edit"), mergeid::kTestMotionEdit,
                                                          request.dragId));
        return RunResult::success();
    }

private:
    Document& m_document;
};

inline QString artifactPath(const QString& name)
{
    QString dir = qEnvironmentVariable("KINEMA_TEST_ARTIFACTS");
    if (dir.isEmpty())
        dir = QStringLiteral(KINEMA_TEST_ARTIFACTS);
    QDir().mkpath(dir);
    return dir + QLatin1Char('/') + name;
}

}  // namespace kinema::test
