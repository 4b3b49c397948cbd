#pragma once

#include <document/document.h>
#include <editing/techniqueregistry.h>

#include <Eigen/Geometry>

#include <QObject>

namespace kinema {

// A view's request to rotate one joint of the chosen key pose. `offset` is the
// whole rotation since the gesture began (new local = original local x
// offset); `dragId` is the same for every step of one gesture, so the steps
// merge into one command.
struct PoseEditRequest {
    ClipId clip = kNoClip;
    int keyFrame = -1;
    int joint = -1;
    Eigen::Quaterniond offset = Eigen::Quaterniond::Identity();
    quint64 dragId = 0;
};

// Who turns a pose edit into a command: the technique that owns pose edits
// (pose propagation). Views ask the workbench for it and disable their
// rotation tools when there is none.
class PoseEditHandler {
public:
    virtual ~PoseEditHandler() = default;
    virtual RunResult editPose(const PoseEditRequest& request) = 0;
};

// What the views and panels of one session share: the document and the
// techniques. One per session, owned by the application and handed to each
// window; never a global.
class Workbench : public QObject {
    Q_OBJECT
public:
    Workbench(Document& document, TechniqueRegistry& registry, QObject* parent = nullptr)
        : QObject(parent), m_document(document), m_registry(registry)
    {
    }
    Document& document() const { return m_document; }
    TechniqueRegistry& registry() const { return m_registry; }

    PoseEditHandler* poseEditHandler() const { return m_poseEditHandler; }
    void setPoseEditHandler(PoseEditHandler* handler)
    {
        m_poseEditHandler = handler;
        emit poseEditHandlerChanged();
    }

signals:
    void poseEditHandlerChanged();
    // A technique's operation ran from the GUI (for the status bar).
    void operationFailed(const QString& message);

private:
    Document& m_document;
    TechniqueRegistry& m_registry;
    PoseEditHandler* m_poseEditHandler = nullptr;
};

}  // namespace kinema
