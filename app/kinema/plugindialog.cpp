#include "plugindialog.h"

#include <editing/techniqueregistry.h>

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace kinema {

namespace {

enum Column { Name, Version, Category, Status, File, ColumnCount };

QString displayName(const PluginMetadata& metadata, const QString& filePath)
{
    if (!metadata.name.isEmpty())
        return metadata.name;
    if (!metadata.id.isEmpty())
        return metadata.id;
    return QFileInfo(filePath).fileName();
}

}  // namespace

PluginDialog::PluginDialog(const TechniqueRegistry& registry, QWidget* parent)
    : QDialog(parent), m_tree(new QTreeWidget(this))
{
    setObjectName(QStringLiteral("pluginDialog"));
    setWindowTitle(tr("Plugins"));
    setAttribute(Qt::WA_DeleteOnClose);

    m_tree->setObjectName(QStringLiteral("pluginTree"));
    m_tree->setColumnCount(ColumnCount);
    m_tree->setHeaderLabels({tr("Name"), tr("Version"), tr("Category"), tr("Status"), tr("File")});
    m_tree->setRootIsDecorated(true);
    m_tree->setWordWrap(true);
    m_tree->setTextElideMode(Qt::ElideMiddle);

    auto* loaded = new QTreeWidgetItem(m_tree, {tr("Loaded (%n)", nullptr, int(registry.loaded().size()))});
    loaded->setData(0, Qt::UserRole, QStringLiteral("loaded"));
    for (const LoadedPlugin& plugin : registry.loaded()) {
        auto* item = new QTreeWidgetItem(loaded);
        item->setText(Name, displayName(plugin.metadata, plugin.filePath));
        item->setText(Version, plugin.metadata.version);
        item->setText(Category, plugin.metadata.category);
        item->setText(Status, tr("Loaded"));
        item->setText(File, plugin.filePath.isEmpty() ? tr("built in") : plugin.filePath);
        item->setData(0, Qt::UserRole, plugin.metadata.id);
        QString tip = plugin.metadata.description;
        if (!plugin.metadata.compatVersion.isEmpty())
            tip += QLatin1Char('\n') +
                   tr("Id: %1, interface version %2").arg(plugin.metadata.id, plugin.metadata.compatVersion);
        item->setToolTip(Name, tip.trimmed());
        item->setToolTip(File, plugin.filePath);
        if (!plugin.metadata.description.isEmpty()) {
            auto* description = new QTreeWidgetItem(item, {plugin.metadata.description});
            description->setFirstColumnSpanned(true);
            description->setToolTip(Name, plugin.metadata.description);
        }
    }

    auto* refused = new QTreeWidgetItem(m_tree, {tr("Refused (%n)", nullptr, int(registry.refused().size()))});
    refused->setData(0, Qt::UserRole, QStringLiteral("refused"));
    for (const RefusedPlugin& plugin : registry.refused()) {
        auto* item = new QTreeWidgetItem(refused);
        item->setText(Name, displayName(plugin.metadata, plugin.filePath));
        item->setText(Version, plugin.metadata.version);
        item->setText(Category, plugin.metadata.category);
        item->setText(Status, tr("Refused: %1").arg(plugin.reason));
        item->setText(File, plugin.filePath);
        item->setData(0, Qt::UserRole, plugin.metadata.id);
        item->setToolTip(Status, plugin.reason);
        item->setToolTip(File, plugin.filePath);
        item->setForeground(Status, QColor(170, 30, 30));
    }
    m_tree->expandAll();
    m_tree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_tree->header()->setSectionResizeMode(File, QHeaderView::Stretch);
    m_tree->header()->setStretchLastSection(true);

    auto* note = new QLabel(tr("Kinema looks for plugins in its own plugin folder, in the folders listed in "
                               "KINEMA_PLUGIN_PATH and in the plugins folder of your data folder."),
                            this);
    note->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_tree);
    layout->addWidget(note);
    layout->addWidget(buttons);
    resize(980, 420);
}

}  // namespace kinema
