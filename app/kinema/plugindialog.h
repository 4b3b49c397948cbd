#pragma once

#include <QDialog>

class QTreeWidget;

namespace kinema {

class TechniqueRegistry;

// Help ▸ Plugins: what loaded (with plugin.json's metadata) and what was
// refused, with the reason, so a plugin developer sees why theirs is missing.
class PluginDialog : public QDialog {
    Q_OBJECT
public:
    PluginDialog(const TechniqueRegistry& registry, QWidget* parent = nullptr);

    QTreeWidget* tree() const { return m_tree; }

private:
    QTreeWidget* m_tree;
};

}  // namespace kinema
