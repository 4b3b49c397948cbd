#include "posepropagationpanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {
// The slider works in hundredths: finer than anyone reads a correlation.
constexpr int kSliderSteps = 100;
}  // namespace

PosePropagationPanel::PosePropagationPanel(Workbench& workbench, QWidget* parent)
    : QWidget(parent), m_workbench(&workbench)
{
    setObjectName(QStringLiteral("posePropagationPanel"));
    auto* layout = new QVBoxLayout(this);

    m_note = new QLabel(this);
    m_note->setObjectName(QStringLiteral("note"));
    m_note->setWordWrap(true);
    layout->addWidget(m_note);

    auto* form = new QFormLayout;
    m_chosen = new QLabel(this);
    m_chosen->setObjectName(QStringLiteral("chosenKeyPose"));
    form->addRow(tr("Chosen key pose:"), m_chosen);
    m_joint = new QLabel(this);
    m_joint->setObjectName(QStringLiteral("pickedJoint"));
    form->addRow(tr("Joint:"), m_joint);

    auto* thresholdRow = new QHBoxLayout;
    m_threshold = new QSlider(Qt::Horizontal, this);
    m_threshold->setObjectName(QStringLiteral("threshold"));
    m_threshold->setRange(0, kSliderSteps);
    m_threshold->setToolTip(tr("Key poses whose pose features correlate with the chosen one at least this much are "
                               "selected with it"));
    m_thresholdValue = new QLabel(this);
    m_thresholdValue->setObjectName(QStringLiteral("thresholdValue"));
    m_thresholdValue->setMinimumWidth(m_thresholdValue->fontMetrics().horizontalAdvance(QStringLiteral("0.00")));
    thresholdRow->addWidget(m_threshold, 1);
    thresholdRow->addWidget(m_thresholdValue);
    form->addRow(tr("Similarity threshold:"), thresholdRow);
    layout->addLayout(form);

    layout->addWidget(new QLabel(tr("Edits propagate to these key poses:"), this));
    m_selected = new QListWidget(this);
    m_selected->setObjectName(QStringLiteral("selectedKeyPoses"));
    layout->addWidget(m_selected, 1);

    auto* buttons = new QHBoxLayout;
    m_candidates = new QComboBox(this);
    m_candidates->setObjectName(QStringLiteral("candidateKeyPoses"));
    m_candidates->setToolTip(tr("A key pose to add to the set"));
    m_add = new QPushButton(tr("Add"), this);
    m_add->setObjectName(QStringLiteral("addKeyPose"));
    m_remove = new QPushButton(tr("Remove"), this);
    m_remove->setObjectName(QStringLiteral("removeKeyPose"));
    buttons->addWidget(m_candidates, 1);
    buttons->addWidget(m_add);
    buttons->addWidget(m_remove);
    layout->addLayout(buttons);

    Document& document = workbench.document();
    SelectionModel& selection = document.selection();
    connect(m_threshold, &QSlider::valueChanged, this, [this](int value) {
        if (m_workbench)
            m_workbench->document().selection().setThreshold(double(value) / kSliderSteps);
    });
    connect(m_add, &QPushButton::clicked, this, &PosePropagationPanel::addChosenFrame);
    connect(m_remove, &QPushButton::clicked, this, &PosePropagationPanel::removeSelectedFrame);
    connect(m_selected, &QListWidget::itemSelectionChanged, this,
            [this] { m_remove->setEnabled(!m_selected->selectedItems().isEmpty()); });
    // A key pose in the list is one to look at: the playhead goes there.
    connect(m_selected, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
        if (m_workbench && item)
            m_workbench->document().selection().setCurrentFrame(item->data(Qt::UserRole).toInt());
    });

    connect(&selection, &SelectionModel::thresholdChanged, this, &PosePropagationPanel::refreshThreshold);
    connect(&selection, &SelectionModel::keyPoseSelectionChanged, this, &PosePropagationPanel::refresh);
    connect(&selection, &SelectionModel::clipChanged, this, &PosePropagationPanel::refresh);
    connect(&selection, &SelectionModel::jointChanged, this, &PosePropagationPanel::refresh);
    connect(&document, &Document::changed, this, [this](const DocumentChange& change) {
        if (change.kinds & (DocumentChange::KeyPoses | DocumentChange::ClipRemoved | DocumentChange::Reset))
            refresh();
    });
    refreshThreshold();
    refresh();
}

const Clip* PosePropagationPanel::clip() const
{
    if (!m_workbench)
        return nullptr;
    const Document& document = m_workbench->document();
    return document.clip(document.selection().clip());
}

void PosePropagationPanel::refreshThreshold()
{
    if (!m_workbench)
        return;
    const double threshold = m_workbench->document().selection().threshold();
    const QSignalBlocker block(m_threshold);
    m_threshold->setValue(static_cast<int>(std::lround(std::clamp(threshold, 0.0, 1.0) * kSliderSteps)));
    m_thresholdValue->setText(QString::number(threshold, 'f', 2));
}

void PosePropagationPanel::refresh()
{
    const Clip* c = clip();
    const SelectionModel* selection = m_workbench ? &m_workbench->document().selection() : nullptr;
    const int chosen = c && selection ? selection->chosenKeyFrame() : -1;
    const int joint = c && selection ? selection->joint() : -1;

    if (!c)
        m_note->setText(tr("Open or import a clip to edit its poses."));
    else if (chosen < 0)
        m_note->setText(tr("No key pose chosen. Click a key pose on the timeline; similar key poses are selected "
                           "with it, and rotating a joint in the pose editor changes them all."));
    else if (joint < 0)
        m_note->setText(tr("Pick a joint in the pose editor to rotate it."));
    else
        m_note->setText(tr("Rotate the joint in the pose editor: the offset applies at every key pose listed "
                           "below."));
    m_chosen->setText(chosen >= 0 ? tr("frame %1").arg(chosen) : tr("none", "no key pose chosen"));
    m_joint->setText(joint >= 0 ? QString::fromStdString(c->motion.skeleton().joint(joint).name)
                                : tr("none", "no joint picked"));

    const std::vector<int> frames = c && selection ? selection->keyFrames() : std::vector<int>();
    const int current = m_selected->currentItem() ? m_selected->currentItem()->data(Qt::UserRole).toInt() : -1;
    m_selected->clear();
    for (int f : frames) {
        auto* item =
            new QListWidgetItem(f == chosen ? tr("Frame %1 (chosen)").arg(f) : tr("Frame %1").arg(f), m_selected);
        item->setData(Qt::UserRole, f);
        if (f == chosen) {
            QFont font = item->font();
            font.setBold(true);
            item->setFont(font);
        }
        if (f == current)
            m_selected->setCurrentItem(item);
    }

    m_candidates->clear();
    if (c)
        for (int f : c->keyPoses.frames)
            if (!std::binary_search(frames.begin(), frames.end(), f))
                m_candidates->addItem(tr("Frame %1").arg(f), f);
    m_candidates->setEnabled(m_candidates->count() > 0);
    m_add->setEnabled(m_candidates->count() > 0);
    m_remove->setEnabled(!m_selected->selectedItems().isEmpty());
}

void PosePropagationPanel::addChosenFrame()
{
    if (!m_workbench || m_candidates->currentIndex() < 0)
        return;
    m_workbench->document().selection().toggleKeyPose(m_candidates->currentData().toInt());
}

void PosePropagationPanel::removeSelectedFrame()
{
    if (!m_workbench)
        return;
    const QList<QListWidgetItem*> items = m_selected->selectedItems();
    if (items.isEmpty())
        return;
    m_workbench->document().selection().toggleKeyPose(items.front()->data(Qt::UserRole).toInt());
}

}  // namespace kinema
