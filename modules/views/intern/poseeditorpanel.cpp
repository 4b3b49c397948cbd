// PoseEditorView's widgets: the view with its tool row, and the side (joint
// tree over the angles and limits), split so the view keeps most of a narrow
// dock. Apart from poseeditorview.cpp, which is about what they show.

#include "../poseeditorview.h"

#include "../jointlimitseditor.h"
#include "../jointtree.h"
#include "../osgviewport.h"
#include <views/figuregeometry.h>
#include <views/poseeditorscene.h>

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace kinema {

namespace {

const char* const kAxisColourNames[3] = {"#e85555", "#5fcf5f", "#5c94ff"};
// Small enough that two windows side by side on a 1600 px screen keep the
// pose editor usable; the default share gives the view much more.
constexpr int kMinViewWidth = 110;
constexpr int kMinSideWidth = 130;
constexpr double kMaxSideShare = 0.45;

}  // namespace

void PoseEditorView::buildPanel()
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_splitter = new QSplitter(Qt::Horizontal, this);
    m_splitter->setObjectName(QStringLiteral("poseEditorSplitter"));
    m_splitter->setChildrenCollapsible(false);
    layout->addWidget(m_splitter);

    // The view and its tool row.
    auto* column = new QWidget(m_splitter);
    auto* columnLayout = new QVBoxLayout(column);
    columnLayout->setContentsMargins(0, 0, 0, 0);
    columnLayout->setSpacing(0);
    auto* tools = new QHBoxLayout;
    tools->setContentsMargins(4, 2, 4, 2);
    tools->setSpacing(2);
    m_frameButton = new QToolButton(column);
    m_frameButton->setObjectName(QStringLiteral("poseEditorFrame"));
    m_frameButton->setText(tr("Frame"));
    m_frameButton->setToolTip(tr("Fit the figure in the view (F); the view follows the figure again"));
    m_frameButton->setAutoRaise(true);
    m_resetButton = new QToolButton(column);
    m_resetButton->setObjectName(QStringLiteral("poseEditorResetView"));
    m_resetButton->setText(tr("Reset View"));
    m_resetButton->setToolTip(tr("Back to the three-quarter front view, framed"));
    m_resetButton->setAutoRaise(true);
    // The row may clip its labels rather than widen the view's minimum.
    for (QToolButton* button : {m_frameButton, m_resetButton})
        button->setMinimumWidth(36);
    tools->addWidget(m_frameButton);
    tools->addWidget(m_resetButton);
    tools->addStretch(1);
    columnLayout->addLayout(tools);

    m_viewport = new OsgViewport(column);
    m_viewport->setObjectName(QStringLiteral("poseEditorViewport"));
    m_viewport->setMinimumSize(kMinViewWidth, 120);
    m_viewport->setMouseTracking(true);
    m_viewport->installEventFilter(this);
    m_viewport->viewer()->getCamera()->setClearColor(figure::colour::kBackground);
    m_viewport->sceneRoot()->addChild(m_scene->root());
    columnLayout->addWidget(m_viewport, 1);
    m_hoverLabel = new QLabel(m_viewport);
    m_hoverLabel->setObjectName(QStringLiteral("poseEditorHoverLabel"));
    m_hoverLabel->setAttribute(Qt::WA_TransparentForMouseEvents);
    m_hoverLabel->setStyleSheet(QStringLiteral(
        "QLabel { background: rgba(18, 20, 24, 215); color: #f2f3f5; padding: 2px 6px; border-radius: 3px; }"));
    m_hoverLabel->hide();

    // The side: joints by name over the angles and limits.
    m_side = new QSplitter(Qt::Vertical, m_splitter);
    m_side->setObjectName(QStringLiteral("poseEditorSide"));
    m_side->setChildrenCollapsible(false);
    m_tree = new JointTree(m_side);

    auto* panel = new QWidget;
    panel->setObjectName(QStringLiteral("poseEditorPanel"));
    auto* side = new QVBoxLayout(panel);
    side->setContentsMargins(6, 4, 4, 4);
    m_title = new QLabel(panel);
    QFont bold = m_title->font();
    bold.setBold(true);
    m_title->setFont(bold);
    m_title->setWordWrap(true);
    side->addWidget(m_title);
    m_jointName = new QLabel(panel);
    m_jointName->setWordWrap(true);
    side->addWidget(m_jointName);

    m_rotationBox = new QGroupBox(tr("Rotation"), panel);
    auto* grid = new QGridLayout(m_rotationBox);
    grid->setContentsMargins(6, 4, 6, 4);
    grid->setColumnStretch(1, 1);
    grid->setVerticalSpacing(2);
    QFont small = m_rotationBox->font();
    small.setPointSizeF(small.pointSizeF() * 0.88);
    for (int a = 0; a < 3; ++a) {
        m_axisNames[a] = new QLabel(
            QStringLiteral("<b style='color:%1'>%2</b>").arg(QLatin1String(kAxisColourNames[a]), QChar('X' + a)),
            m_rotationBox);
        auto* field = new QDoubleSpinBox(m_rotationBox);
        field->setObjectName(QStringLiteral("angleField%1").arg(QChar('X' + a)));
        field->setRange(-1080.0, 1080.0);
        field->setDecimals(2);
        field->setSingleStep(1.0);
        field->setSuffix(QString(QChar(0x00B0)));
        // One edit when the user is done typing, not one per keystroke.
        field->setKeyboardTracking(false);
        field->setAccelerated(true);
        field->setMinimumWidth(64);
        field->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
        m_fields[a] = field;
        // The range under its field, so the box stays narrow.
        m_ranges[a] = new QLabel(m_rotationBox);
        m_ranges[a]->setFont(small);
        m_ranges[a]->setWordWrap(true);  // "min … max" breaks in two when narrow
        grid->addWidget(m_axisNames[a], 2 * a, 0);
        grid->addWidget(field, 2 * a, 1);
        grid->addWidget(m_ranges[a], 2 * a + 1, 1);
        connect(field, &QDoubleSpinBox::valueChanged, this, [this, a] { fieldEdited(a); });
    }
    side->addWidget(m_rotationBox);
    m_hint = new QLabel(panel);
    m_hint->setWordWrap(true);
    m_hint->setObjectName(QStringLiteral("poseEditorHint"));
    m_hint->setFont(small);
    side->addWidget(m_hint);

    auto* limitsBox = new QGroupBox(tr("Joint Limits"), panel);
    auto* limitsLayout = new QVBoxLayout(limitsBox);
    limitsLayout->setContentsMargins(6, 4, 6, 4);
    m_limits = new JointLimitsEditor(m_workbench, limitsBox);
    limitsLayout->addWidget(m_limits);
    side->addWidget(limitsBox);
    side->addStretch(1);

    m_panelArea = new QScrollArea(m_side);
    m_panelArea->setObjectName(QStringLiteral("poseEditorPanelArea"));
    m_panelArea->setWidget(panel);
    m_panelArea->setWidgetResizable(true);
    m_panelArea->setFrameShape(QFrame::NoFrame);
    // Only up and down: a panel wider than the area gets its wrapped labels'
    // height for the wrong width, and its rows are squeezed (layoutSplit keeps
    // the area as wide as the panel's minimum).
    m_panelArea->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_side->addWidget(m_tree);
    m_side->addWidget(m_panelArea);
    m_side->setStretchFactor(0, 2);
    m_side->setStretchFactor(1, 3);

    m_splitter->addWidget(column);
    m_splitter->addWidget(m_side);
    m_splitter->setStretchFactor(0, 1);
    m_splitter->setStretchFactor(1, 0);
}

void PoseEditorView::keepPanelWidth()
{
    // The area never narrower than the panel's minimum, measured now: fonts
    // and style are final once shown, and a picked joint's texts differ.
    const int bar = m_panelArea->verticalScrollBar()->sizeHint().width();
    m_panelArea->setMinimumWidth(std::max(kMinSideWidth, m_panelArea->widget()->minimumSizeHint().width() + bar));
}

void PoseEditorView::layoutSplit(int width)
{
    keepPanelWidth();
    if (m_userSplit || width <= 0)
        return;
    const int bar = m_panelArea->verticalScrollBar()->sizeHint().width();
    // The side as wide as its panel wants, but never more than a share of
    // the dock: the view gets the rest, at least a little over half.
    const int preferred = m_panelArea->widget()->sizeHint().width() + bar;
    const int least = std::max(m_side->minimumSizeHint().width(), m_panelArea->minimumWidth());
    const int side = std::clamp(preferred, least, std::max(least, int(width * kMaxSideShare)));
    m_splitter->setSizes({std::max(kMinViewWidth, width - side - m_splitter->handleWidth()), side});
}

}  // namespace kinema
