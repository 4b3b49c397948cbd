#include "controlspacepose.h"

#include <formats/formaterror.h>
#include <formats/motionio.h>

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>

namespace kinema {

namespace {

bool sameFrame(const Motion& a, int frameA, const Motion& b, int frameB)
{
    if (frameA < 0 || frameA >= a.frameCount() || frameB < 0 || frameB >= b.frameCount() ||
        a.jointCount() != b.jointCount() || a.skeleton().translatedJointCount() != b.skeleton().translatedJointCount())
        return false;
    const auto ra = a.frameRotations(frameA), rb = b.frameRotations(frameB);
    for (size_t j = 0; j < ra.size(); ++j)
        if (ra[j].coeffs() != rb[j].coeffs())
            return false;
    const auto ta = a.frameTranslations(frameA), tb = b.frameTranslations(frameB);
    for (size_t j = 0; j < ta.size(); ++j)
        if (ta[j] != tb[j])
            return false;
    return true;
}

}  // namespace

const Motion* ClipFrameSource::fileMotion(const QString& path)
{
    const QFileInfo info(path);
    if (!info.isFile())
        return nullptr;
    File& file = m_files[info.absoluteFilePath()];
    if (file.size != info.size() || file.modified != info.lastModified()) {
        file.size = info.size();
        file.modified = info.lastModified();
        file.motion.reset();
        ++m_reads;
        try {
            file.motion = std::make_shared<const Motion>(readMotion(info.absoluteFilePath().toStdString()));
        } catch (const FormatError&) {
            // Not readable as a clip: the explicit pose carries the frame.
        }
    }
    return file.motion.get();
}

QJsonObject ClipFrameSource::poseParameter(const Clip& clip, int frame, const QString& treeFilePath)
{
    if (!clip.sourcePath.isEmpty()) {
        const Motion* file = fileMotion(clip.sourcePath);
        if (file && sameFrame(*file, frame, clip.motion, frame)) {
            const QString absolute = QFileInfo(clip.sourcePath).absoluteFilePath();
            const QString path = treeFilePath.isEmpty()
                                     ? absolute
                                     : QDir(QFileInfo(treeFilePath).absolutePath()).relativeFilePath(absolute);
            return QJsonObject{{QStringLiteral("clip"), path}, {QStringLiteral("frame"), frame}};
        }
    }
    return explicitPose(clip.motion.pose(frame));
}

QJsonObject ClipFrameSource::explicitPose(const Pose& pose)
{
    QJsonArray rotations, translations;
    for (const Eigen::Quaterniond& q : pose.rotations)
        rotations.append(QJsonArray{q.w(), q.x(), q.y(), q.z()});
    for (const Eigen::Vector3d& t : pose.translations)
        translations.append(QJsonArray{t.x(), t.y(), t.z()});
    return QJsonObject{{QStringLiteral("rotations"), rotations}, {QStringLiteral("translations"), translations}};
}

}  // namespace kinema
