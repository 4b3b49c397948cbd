#include "cliplist.h"

#include <document/document.h>

#include <QSignalBlocker>

namespace kinema {

ClipList::ClipList(Document& document, QWidget* parent) : QListWidget(parent), m_document(document)
{
    setObjectName(QStringLiteral("clipList"));
    setSelectionMode(QAbstractItemView::SingleSelection);
    connect(&document, &Document::changed, this, [this](const DocumentChange& change) {
        if (change.kinds & (DocumentChange::ClipAdded | DocumentChange::ClipRemoved | DocumentChange::Reset))
            rebuild();
    });
    connect(&document.selection(), &SelectionModel::clipChanged, this, &ClipList::followSelection);
    connect(this, &QListWidget::currentRowChanged, this, &ClipList::itemChosen);
    rebuild();
}

void ClipList::rebuild()
{
    const QSignalBlocker blocker(this);
    clear();
    for (ClipId id : m_document.clipIds()) {
        const Clip* clip = m_document.clip(id);
        if (!clip)
            continue;
        const Motion& motion = clip->motion;
        auto* item = new QListWidgetItem(clip->name, this);
        item->setData(Qt::UserRole, id);
        const double fps = motion.frameTime() > 0.0 ? 1.0 / motion.frameTime() : 0.0;
        item->setToolTip(tr("%1\n%n frames at %2 fps, %3 joints", nullptr, motion.frameCount())
                             .arg(clip->sourcePath.isEmpty() ? clip->name : clip->sourcePath)
                             .arg(fps, 0, 'f', 1)
                             .arg(motion.jointCount()));
    }
    followSelection();
}

void ClipList::followSelection()
{
    const QSignalBlocker blocker(this);
    const ClipId current = m_document.selection().clip();
    for (int row = 0; row < count(); ++row) {
        if (item(row)->data(Qt::UserRole).toInt() == current) {
            setCurrentRow(row);
            return;
        }
    }
    setCurrentRow(-1);
}

void ClipList::itemChosen()
{
    if (QListWidgetItem* chosen = currentItem())
        m_document.selection().setClip(chosen->data(Qt::UserRole).toInt());
}

}  // namespace kinema
