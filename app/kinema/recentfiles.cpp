#include "recentfiles.h"

#include <QDir>
#include <QFileInfo>
#include <QHash>
#include <QSet>
#include <QSettings>

namespace kinema {

namespace {
const QString kKey = QStringLiteral("recentFiles");
constexpr int kMinFolders = 2;

// The last `count` folders of the file's directory ("mocap/a"), or all of it.
QString lastFolders(const QString& path, int count, bool* whole)
{
    const QString directory = QFileInfo(path).absolutePath();
    const QStringList parts = directory.split(QLatin1Char('/'), Qt::SkipEmptyParts);
    *whole = count >= parts.size();
    if (*whole)
        return QDir::toNativeSeparators(directory);
    return QDir::toNativeSeparators(parts.mid(parts.size() - count).join(QLatin1Char('/')));
}
}  // namespace

RecentFiles::RecentFiles(QObject* parent) : QObject(parent) {}

QString RecentFiles::canonicalPath(const QString& path)
{
    const QFileInfo info(path);
    const QString canonical = info.canonicalFilePath();
    return canonical.isEmpty() ? QDir::cleanPath(info.absoluteFilePath()) : canonical;
}

QStringList RecentFiles::files() const
{
    // Lists stored before paths were canonical may name one file twice.
    QStringList list;
    for (const QString& stored : QSettings().value(kKey).toStringList()) {
        if (stored.isEmpty())
            continue;
        const QString path = canonicalPath(stored);
        if (!list.contains(path))
            list << path;
    }
    if (list.size() > kMaxCount)
        list.resize(kMaxCount);
    return list;
}

void RecentFiles::add(const QString& path)
{
    const QString canonical = canonicalPath(path);
    QStringList list = files();
    list.removeAll(canonical);
    list.prepend(canonical);
    if (list.size() > kMaxCount)
        list.resize(kMaxCount);
    store(list);
}

void RecentFiles::remove(const QString& path)
{
    QStringList list = files();
    if (list.removeAll(canonicalPath(path)) > 0)
        store(list);
}

void RecentFiles::clear()
{
    store({});
}

QStringList RecentFiles::displayNames(const QStringList& paths)
{
    QHash<QString, QList<int>> byName;
    for (int i = 0; i < paths.size(); ++i)
        byName[QFileInfo(paths[i]).fileName()].append(i);
    QStringList names;
    for (const QString& path : paths)
        names << QFileInfo(path).fileName();
    for (auto it = byName.cbegin(); it != byName.cend(); ++it) {
        const QList<int>& same = it.value();
        if (same.size() < 2)
            continue;
        // More folders until every one of them reads differently (or the
        // whole directory is shown).
        for (int count = kMinFolders;; ++count) {
            QStringList folders;
            bool allWhole = true;
            for (int i : same) {
                bool whole = false;
                folders << lastFolders(paths[i], count, &whole);
                allWhole = allWhole && whole;
            }
            if (allWhole || QSet<QString>(folders.begin(), folders.end()).size() == folders.size()) {
                for (int k = 0; k < same.size(); ++k)
                    names[same[k]] = tr("%1 — %2").arg(it.key(), folders[k]);
                break;
            }
        }
    }
    return names;
}

void RecentFiles::store(const QStringList& files)
{
    QSettings().setValue(kKey, files);
    emit changed();
}

}  // namespace kinema
