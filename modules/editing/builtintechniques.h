#pragma once

#include "technique.h"

#include <editing/editingexport.h>

#include <QCoreApplication>

namespace kinema {

// The edits the shell's own views make, as techniques like any other, so the
// undo history records them as operations and edit scripts replay them. Every
// TechniqueRegistry holds them from the start.

// "interval-bars": sets the interval bar of one key pose (Timeline-based
// motion editing, §4.1.1: the bar over which an edit blends in and out).
//   {"technique": "interval-bars", "keyFrame": K, "before": B, "after": A}
// B and A are the frames the bar reaches on each side of the key pose; -1
// (or absent) makes that end automatic again. Claims the timeline's bar
// drags; the steps of one drag merge into one command.
class KINEMA_EDITING_EXPORT IntervalBarTechnique : public Technique {
    Q_DECLARE_TR_FUNCTIONS(kinema::IntervalBarTechnique)
public:
    static constexpr const char* kId = "interval-bars";
    IntervalBarTechnique();
    std::vector<GestureKind> claimedGestures() const override { return {GestureKind::BarDrag}; }
    std::optional<QJsonObject> gestureOperation(const Document& document, const Gesture& gesture,
                                                QString* error) const override;

protected:
    std::unique_ptr<DocumentCommand> build(const TechniqueEdit& edit) override;
};

// "joint-limits": sets or resets the rotation limits of one joint (§4.1.1's
// rotation constraints, which clamp pose edits).
//   {"technique": "joint-limits", "joint": J, "enabled": true,
//    "x": [min, max], "y": [min, max], "z": [min, max]}   degrees, each in -180..180
//   {"technique": "joint-limits", "joint": J, "reset": true}   the capture's defaults
// Omitted fields keep the joint's current values. Steps with one dragId (a
// held spin box arrow) merge.
class KINEMA_EDITING_EXPORT JointLimitsTechnique : public Technique {
    Q_DECLARE_TR_FUNCTIONS(kinema::JointLimitsTechnique)
public:
    static constexpr const char* kId = "joint-limits";
    JointLimitsTechnique();

protected:
    std::unique_ptr<DocumentCommand> build(const TechniqueEdit& edit) override;
};

}  // namespace kinema
