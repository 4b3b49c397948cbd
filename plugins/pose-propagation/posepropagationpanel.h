#pragma once

#include <views/workbench.h>

#include <QPointer>
#include <QWidget>

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;

namespace kinema {

// The technique's dock in one window: the similarity threshold (0..1, wired
// to the selection), the key poses an edit propagates to with add and remove,
// the chosen key pose and the picked joint. It edits the selection only;
// edits themselves come from the pose editor through the PoseEditHandler.
class PosePropagationPanel : public QWidget {
    Q_OBJECT
public:
    PosePropagationPanel(Workbench& workbench, QWidget* parent = nullptr);

private:
    void refresh();
    void refreshThreshold();
    void addChosenFrame();
    void removeSelectedFrame();
    const Clip* clip() const;

    QPointer<Workbench> m_workbench;
    QLabel* m_chosen = nullptr;
    QLabel* m_joint = nullptr;
    QLabel* m_note = nullptr;
    QSlider* m_threshold = nullptr;
    QLabel* m_thresholdValue = nullptr;
    QListWidget* m_selected = nullptr;
    QComboBox* m_candidates = nullptr;
    QPushButton* m_add = nullptr;
    QPushButton* m_remove = nullptr;
};

}  // namespace kinema
