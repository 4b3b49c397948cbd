#include "jointtree.h"

#include <QHeaderView>
#include <QLineEdit>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace kinema {

JointTree::JointTree(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("jointTree"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(3);
    m_filter = new QLineEdit(this);
    m_filter->setObjectName(QStringLiteral("jointFilter"));
    m_filter->setPlaceholderText(tr("Filter joints"));
    m_filter->setClearButtonEnabled(true);
    m_filter->setMinimumWidth(60);
    layout->addWidget(m_filter);
    m_tree = new QTreeWidget(this);
    m_tree->setObjectName(QStringLiteral("jointTreeView"));
    m_tree->setHeaderHidden(true);
    m_tree->setColumnCount(1);
    m_tree->setUniformRowHeights(true);
    m_tree->setIndentation(10);
    m_tree->setSelectionMode(QAbstractItemView::SingleSelection);
    m_tree->setMinimumSize(60, 60);
    m_tree->header()->setStretchLastSection(true);
    layout->addWidget(m_tree, 1);

    connect(m_filter, &QLineEdit::textChanged, this, &JointTree::applyFilter);
    connect(m_tree, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* current) {
        if (m_updating || !current)
            return;
        const int joint = current->data(0, Qt::UserRole).toInt();
        m_joint = joint;
        emit jointPicked(joint);
    });
}

void JointTree::setSkeleton(const Skeleton* skeleton)
{
    m_updating = true;
    m_tree->clear();
    m_items.clear();
    m_parents.clear();
    m_joint = -1;
    if (skeleton) {
        const int n = skeleton->jointCount();
        m_items.resize(n, nullptr);
        m_parents.resize(n, -1);
        for (int j = 0; j < n; ++j) {
            const Joint& joint = skeleton->joint(j);
            // Parents come before children, so the parent's item exists.
            const int parent = joint.parent >= 0 && joint.parent < j ? joint.parent : -1;
            m_parents[j] = parent;
            auto* item = parent >= 0 ? new QTreeWidgetItem(m_items[parent]) : new QTreeWidgetItem(m_tree);
            item->setText(0, QString::fromStdString(joint.name));
            item->setToolTip(0, item->text(0));  // a narrow tree elides it
            item->setData(0, Qt::UserRole, j);
            m_items[j] = item;
        }
    }
    m_updating = false;
    applyFilter();
}

void JointTree::setJoint(int joint)
{
    m_updating = true;
    m_joint = joint >= 0 && joint < int(m_items.size()) ? joint : -1;
    if (m_joint >= 0) {
        QTreeWidgetItem* it = m_items[m_joint];
        m_tree->setCurrentItem(it);
        m_tree->scrollToItem(it);
    } else {
        m_tree->setCurrentItem(nullptr);
        m_tree->clearSelection();
    }
    m_updating = false;
}

QTreeWidgetItem* JointTree::item(int joint) const
{
    return joint >= 0 && joint < int(m_items.size()) ? m_items[joint] : nullptr;
}

std::vector<int> JointTree::visibleJoints() const
{
    std::vector<int> out;
    for (int j = 0; j < int(m_items.size()); ++j)
        if (!m_items[j]->isHidden())
            out.push_back(j);
    return out;
}

void JointTree::applyFilter()
{
    const QString text = m_filter->text().trimmed();
    const int n = int(m_items.size());
    std::vector<char> shown(n, text.isEmpty());
    if (!text.isEmpty()) {
        // Children come after parents: walk back so each match lights up the
        // chain above it.
        for (int j = n - 1; j >= 0; --j) {
            if (m_items[j]->text(0).contains(text, Qt::CaseInsensitive))
                shown[j] = 1;
            if (shown[j] && m_parents[j] >= 0)
                shown[m_parents[j]] = 1;
        }
    }
    for (int j = 0; j < n; ++j)
        m_items[j]->setHidden(!shown[j]);
    // Filtered, everything left is worth seeing; unfiltered, a hundred joints
    // open at once are a wall.
    if (text.isEmpty()) {
        m_tree->collapseAll();
        m_tree->expandToDepth(2);
    } else {
        m_tree->expandAll();
    }
    if (m_joint >= 0 && shown[m_joint])
        m_tree->scrollToItem(m_items[m_joint]);
}

}  // namespace kinema
