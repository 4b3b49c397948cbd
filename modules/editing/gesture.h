#pragma once

#include "edittechnique.h"
#include "parameterreader.h"

#include <document/document.h>
#include <editing/editingexport.h>

#include <Eigen/Geometry>

#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace kinema {

// What a user does in a view, before any technique has made an edit of it.
// The registry hands each kind to the technique that claims it, so several
// techniques are live at once (pose edits to one, bar drags to another).
enum class GestureKind {
    PoseEdit,        // rotate a joint of a key pose (pose editor ring, curve editor drag)
    IntervalSelect,  // pick a run of frames on the timeline
    BarDrag,         // move an end of a key pose's interval bar
    Copy,            // take a body part's motion or an interval's timing
    Paste,           // put what was copied on a clip
    CursorDrag,      // move a control space's cursor
};
inline constexpr int kGestureKindCount = 6;

// "pose-edit", "interval-select", "bar-drag", "copy", "paste", "cursor-drag".
KINEMA_EDITING_EXPORT QString gestureKindName(GestureKind kind);
KINEMA_EDITING_EXPORT std::optional<GestureKind> gestureKindFromName(const QString& name);

// One gesture, as a view reports it. Only the fields its kind uses are read.
struct KINEMA_EDITING_EXPORT Gesture {
    GestureKind kind = GestureKind::PoseEdit;
    ClipId clip = kNoClip;
    int keyFrame = -1;  // PoseEdit, BarDrag: the key pose it is made at
    int joint = -1;     // PoseEdit: the rotated joint; the others: the picked one, -1 for none
    // PoseEdit: the whole rotation since the press (new local = original x offset).
    Eigen::Quaterniond offset = Eigen::Quaterniond::Identity();
    FrameInterval frames;                              // IntervalSelect, Copy, Paste: the frames
    double before = -1.0;                              // BarDrag: frames the bar reaches before the key pose
    double after = -1.0;                               // BarDrag: and after it
    Eigen::Vector3d cursor = Eigen::Vector3d::Zero();  // CursorDrag: in the control space
    ClipId source = kNoClip;                           // Paste: the clip copied from
    quint64 dragId = 0;                                // the steps of one press-drag-release share it

    // The scripted form, {"gesture": "pose-edit", "keyFrame": 108, "joint":
    // "RightArm", "quaternion": [w, x, y, z], ...}, joints by name.
    QJsonObject toJson(const Document& document) const;
    // Reads the scripted form against `clip` of `document`; nothing and
    // *error (naming the field) when it is malformed.
    static std::optional<Gesture> fromJson(const Document& document, ClipId clip, const QJsonObject& json,
                                           QString* error);
};

// The part of a technique that takes gestures: which kinds it claims, and
// the operation each gesture stands for. A gesture runs as that operation,
// so it reaches the undo history and edit scripts like any other.
// Techniques built on kinema::Technique implement it; a plugin offers it by
// deriving from it beside EditTechnique.
class KINEMA_EDITING_EXPORT GestureClaimant {
public:
    virtual ~GestureClaimant() = default;
    virtual std::vector<GestureKind> claimedGestures() const = 0;
    // The operation `gesture` stands for, or nothing and *error (readable by
    // a user: "Choose a key pose to edit first.").
    virtual std::optional<QJsonObject> gestureOperation(const Document& document, const Gesture& gesture,
                                                        QString* error) const = 0;
};

}  // namespace kinema
