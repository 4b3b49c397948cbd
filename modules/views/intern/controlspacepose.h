#pragma once

#include <document/clip.h>
#include <motion/pose.h>

#include <QDateTime>
#include <QJsonObject>
#include <QString>

#include <map>
#include <memory>

namespace kinema {

// The "pose" of a posetree operation (add-target) for a frame of a document
// clip. The file form {"clip": PATH, "frame": F} keeps the target's
// provenance and a short edit script, but names what is in the file: it is
// used only when the clip's source file holds that frame bit for bit (the
// clip may have been edited since it was read). Otherwise the explicit form
// {"rotations", "translations"} carries the frame as the document has it.
//
// Each file is read once and kept (again only when its size or time of
// modification changes); an unreadable file counts as "not the same".
class ClipFrameSource {
public:
    // `treeFilePath`: the tree's file; PATH is relative to its folder, or
    // absolute when the tree has no file yet.
    QJsonObject poseParameter(const Clip& clip, int frame, const QString& treeFilePath);
    int fileReads() const { return m_reads; }

    static QJsonObject explicitPose(const Pose& pose);

private:
    struct File {
        QDateTime modified;
        qint64 size = -1;
        std::shared_ptr<const Motion> motion;  // null: unreadable
    };
    const Motion* fileMotion(const QString& path);

    std::map<QString, File> m_files;
    int m_reads = 0;
};

}  // namespace kinema
