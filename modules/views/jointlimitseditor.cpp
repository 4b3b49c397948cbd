#include "jointlimitseditor.h"

#include "workbench.h"

#include <document/documentcommand.h>
#include <editing/builtintechniques.h>

#include <QJsonArray>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

namespace kinema {

namespace {

// push() field numbers: 2 * axis + (0 min, 1 max), then the enabled box.
constexpr int kEnabledField = 6;

QString roleLabel(const Skeleton& skeleton, int joint)
{
    for (int r = 0; r < kJointRoleCount; ++r) {
        const auto role = static_cast<JointRole>(r);
        if (skeleton.roleJoint(role) == joint)
            return QString::fromLatin1(jointRoleName(role).data(), qsizetype(jointRoleName(role).size()));
    }
    return {};
}

}  // namespace

JointLimitsEditor::JointLimitsEditor(Workbench& workbench, QWidget* parent) : QWidget(parent), m_workbench(workbench)
{
    setObjectName(QStringLiteral("jointLimitsEditor"));
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    // Without a joint nothing of another joint may linger: the controls go
    // and a hint says what to do.
    m_hint = new QLabel(tr("Pick a joint to see and edit its limits."), this);
    m_hint->setObjectName(QStringLiteral("jointLimitsHint"));
    m_hint->setWordWrap(true);
    outer->addWidget(m_hint);
    m_controls = new QWidget(this);
    outer->addWidget(m_controls);
    auto* layout = new QVBoxLayout(m_controls);
    layout->setContentsMargins(0, 0, 0, 0);
    QWidget* const owner = m_controls;
    m_role = new QLabel(owner);
    m_role->setWordWrap(true);
    layout->addWidget(m_role);
    m_enabled = new QCheckBox(tr("Limit this joint"), owner);
    m_enabled->setToolTip(tr("Edits cannot turn this joint beyond these angles"));
    layout->addWidget(m_enabled);

    auto* grid = new QGridLayout;
    grid->addWidget(new QLabel(tr("Min"), owner), 0, 1, Qt::AlignCenter);
    grid->addWidget(new QLabel(tr("Max"), owner), 0, 2, Qt::AlignCenter);
    for (int a = 0; a < 3; ++a) {
        m_axisLabels[a] = new QLabel(owner);
        grid->addWidget(m_axisLabels[a], a + 1, 0);
        for (int side = 0; side < 2; ++side) {
            auto* box = new QDoubleSpinBox(owner);
            box->setRange(-180.0, 180.0);
            box->setDecimals(1);
            box->setSingleStep(1.0);
            box->setSuffix(QString(QChar(0x00B0)));
            box->setKeyboardTracking(false);
            box->setAccelerated(true);
            // Narrow docks: the boxes give way before the panel scrolls.
            box->setMinimumWidth(44);
            box->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
            (side == 0 ? m_min : m_max)[a] = box;
            grid->addWidget(box, a + 1, side + 1);
            const int field = 2 * a + side;
            connect(box, &QDoubleSpinBox::valueChanged, this, [this, field] { push(field); });
        }
    }
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(2, 1);
    m_axisLabels[0]->setText(tr("X"));
    m_axisLabels[1]->setText(tr("Y"));
    m_axisLabels[2]->setText(tr("Z"));
    layout->addLayout(grid);
    m_reset = new QPushButton(tr("Reset to Captured Range"), owner);
    m_reset->setToolTip(tr("The range the clip visits, widened by the margin for "
                           "this joint's role"));
    m_reset->setMinimumWidth(60);
    m_reset->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    layout->addWidget(m_reset);

    connect(m_enabled, &QCheckBox::toggled, this, [this] { push(kEnabledField); });
    connect(m_reset, &QPushButton::clicked, this, &JointLimitsEditor::resetToDefault);
    connect(&workbench.document(), &Document::changed, this, [this](const DocumentChange& change) {
        if (change.touches(m_clip) && (change.has(DocumentChange::JointLimits) || change.has(DocumentChange::Reset)))
            refresh();
    });
    refresh();
}

QSize JointLimitsEditor::minimumSizeHint() const
{
    QSize size = QWidget::minimumSizeHint();
    size.setWidth(std::max(size.width(), m_controls->minimumSizeHint().width()));
    return size;
}

QSize JointLimitsEditor::sizeHint() const
{
    QSize size = QWidget::sizeHint();
    size.setWidth(std::max(size.width(), m_controls->sizeHint().width()));
    return size;
}

void JointLimitsEditor::setJoint(ClipId clip, int joint)
{
    if (clip == m_clip && joint == m_joint)
        return;
    m_clip = clip;
    m_joint = joint;
    m_lastField = -1;
    refresh();
}

void JointLimitsEditor::refresh()
{
    const Clip* c = m_workbench.document().clip(m_clip);
    const bool valid = c && m_joint >= 0 && m_joint < c->motion.jointCount();
    m_refreshing = true;
    setEnabled(valid);
    m_hint->setVisible(!valid);
    m_controls->setVisible(valid);
    if (!valid) {
        m_role->clear();
        m_enabled->setChecked(false);
        for (int a = 0; a < 3; ++a) {
            m_min[a]->setValue(0.0);
            m_max[a]->setValue(0.0);
        }
    } else {
        const Skeleton& skeleton = c->motion.skeleton();
        const QString role = roleLabel(skeleton, m_joint);
        const QString order = QString::fromLatin1(rotationOrderName(skeleton.joint(m_joint).rotationOrder).data(), 3);
        m_role->setText(role.isEmpty() ? tr("Euler angles in %1 order").arg(order)
                                       : tr("Role: %1 \u00b7 Euler angles in %2 order").arg(role, order));
        const JointLimit limit = m_joint < c->limits.jointCount() ? c->limits.limit(m_joint) : JointLimit{};
        m_enabled->setChecked(limit.enabled);
        for (int a = 0; a < 3; ++a) {
            // No min <= max constraint: a range with min > max wraps through
            // +-180 degrees, which JointLimits::fromMotion gives an axis the
            // capture holds around 180 (common on iClone rigs).
            m_min[a]->setRange(-180.0, 180.0);
            m_max[a]->setRange(-180.0, 180.0);
            m_min[a]->setValue(limit.axes[a].min);
            m_max[a]->setValue(limit.axes[a].max);
            const QString wrapNote =
                limit.axes[a].wraps() ? tr("Minimum above maximum: the range wraps through ±180°.") : QString();
            m_min[a]->setToolTip(wrapNote);
            m_max[a]->setToolTip(wrapNote);
            m_min[a]->setEnabled(limit.enabled);
            m_max[a]->setEnabled(limit.enabled);
        }
    }
    m_refreshing = false;
}

void JointLimitsEditor::push(int field)
{
    if (m_refreshing)
        return;
    const Clip* c = m_workbench.document().clip(m_clip);
    if (!c || m_joint < 0 || m_joint >= c->motion.jointCount())
        return;
    const JointLimit current =
        c->limits.jointCount() == c->motion.jointCount() ? c->limits.limit(m_joint) : JointLimit();
    // Only the edited field is sent: the others keep their stored values,
    // not the one-decimal numbers their boxes show.
    QJsonObject op{{"technique", QString::fromLatin1(JointLimitsTechnique::kId)},
                   {"joint", QString::fromStdString(c->motion.skeleton().joint(m_joint).name)}};
    JointLimit limit = current;
    if (field == kEnabledField) {
        limit.enabled = m_enabled->isChecked();
        op["enabled"] = limit.enabled;
    } else {
        const int axis = field / 2;
        const double value = (field % 2 == 0 ? m_min : m_max)[axis]->value();
        AngleRange& range = limit.axes[axis];
        (field % 2 == 0 ? range.min : range.max) = value;
        static const char* const kAxes[3] = {"x", "y", "z"};
        op[QLatin1String(kAxes[axis])] = QJsonArray{range.min, range.max};
    }
    if (limit == current)
        return;
    // Holding a spin box's arrow is one edit, not dozens.
    if (field != m_lastField || m_dragId == 0)
        m_dragId = newDragId();
    m_lastField = field;
    op["dragId"] = static_cast<double>(m_dragId);
    run(op);
}

void JointLimitsEditor::resetToDefault()
{
    const Clip* c = m_workbench.document().clip(m_clip);
    if (!c || m_joint < 0 || m_joint >= c->motion.jointCount())
        return;
    const JointLimit current =
        c->limits.jointCount() == c->motion.jointCount() ? c->limits.limit(m_joint) : JointLimit();
    if (current == JointLimits::fromMotion(c->motion).limit(m_joint))
        return;
    m_lastField = -1;
    run({{"technique", QString::fromLatin1(JointLimitsTechnique::kId)},
         {"joint", QString::fromStdString(c->motion.skeleton().joint(m_joint).name)},
         {"reset", true}});
}

void JointLimitsEditor::run(const QJsonObject& operation)
{
    const RunResult result = m_workbench.registry().runOperation(m_workbench.document(), m_clip, operation);
    if (!result.ok)
        emit m_workbench.operationFailed(result.message);
}

}  // namespace kinema
