#pragma once

#include <document/clip.h>
#include <views/viewsexport.h>

#include <QJsonObject>
#include <QWidget>

#include <array>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace kinema {

class Workbench;

// Edits the rotation limits of one joint of a clip: enabled, and the min/max
// of each Euler angle (degrees, in the joint's own rotation order). Every
// change is a SetJointLimitsCommand on the document's stack; consecutive
// changes of the same field merge into one.
class KINEMA_VIEWS_EXPORT JointLimitsEditor : public QWidget {
    Q_OBJECT
public:
    explicit JointLimitsEditor(Workbench& workbench, QWidget* parent = nullptr);

    void setJoint(ClipId clip, int joint);  // joint -1: nothing to edit
    // As wide as the controls need even while they are hidden, so the panel
    // holding the editor keeps its width when a joint is picked.
    QSize minimumSizeHint() const override;
    QSize sizeHint() const override;
    ClipId clip() const { return m_clip; }
    int joint() const { return m_joint; }

    QCheckBox* enabledBox() const { return m_enabled; }
    // "Pick a joint" when there is no joint; the controls are hidden then.
    QLabel* hintLabel() const { return m_hint; }
    QWidget* controls() const { return m_controls; }
    QDoubleSpinBox* minimumBox(int axis) const { return m_min[axis]; }
    QDoubleSpinBox* maximumBox(int axis) const { return m_max[axis]; }

private:
    void refresh();  // from the document
    void push(int field);
    void resetToDefault();
    // Runs a "joint-limits" operation (so edit scripts record it).
    void run(const QJsonObject& operation);

    Workbench& m_workbench;
    ClipId m_clip = kNoClip;
    int m_joint = -1;
    bool m_refreshing = false;
    int m_lastField = -1;
    quint64 m_dragId = 0;
    QLabel* m_hint = nullptr;
    QWidget* m_controls = nullptr;
    QLabel* m_role = nullptr;
    QCheckBox* m_enabled = nullptr;
    std::array<QDoubleSpinBox*, 3> m_min{};
    std::array<QDoubleSpinBox*, 3> m_max{};
    std::array<QLabel*, 3> m_axisLabels{};
    QPushButton* m_reset = nullptr;
};

}  // namespace kinema
