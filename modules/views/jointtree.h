#pragma once

#include <motion/skeleton.h>
#include <views/viewsexport.h>

#include <QWidget>

#include <vector>

class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace kinema {

// A skeleton's joints as a tree with a filter field, to pick by name where a
// click on the figure cannot tell joints apart (a hand's fingers). Typing
// keeps the joints whose name contains the text (any case) and the joints
// above them, so the hierarchy still reads. The owner keeps it in step with
// the selection (setJoint) and hears the user's pick (jointPicked).
class KINEMA_VIEWS_EXPORT JointTree : public QWidget {
    Q_OBJECT
public:
    explicit JointTree(QWidget* parent = nullptr);

    // The joints of `skeleton` (nullptr: none). The filter stays.
    void setSkeleton(const Skeleton* skeleton);
    // Marks `joint` (-1: none) without emitting jointPicked.
    void setJoint(int joint);
    int joint() const { return m_joint; }

    QLineEdit* filterField() const { return m_filter; }
    QTreeWidget* tree() const { return m_tree; }
    // The joints the filter leaves visible, in skeleton order.
    std::vector<int> visibleJoints() const;
    QTreeWidgetItem* item(int joint) const;

signals:
    void jointPicked(int joint);

private:
    void applyFilter();

    QLineEdit* m_filter = nullptr;
    QTreeWidget* m_tree = nullptr;
    std::vector<QTreeWidgetItem*> m_items;  // per joint
    std::vector<int> m_parents;
    int m_joint = -1;
    bool m_updating = false;
};

}  // namespace kinema
