#pragma once

#include <QObject>
#include <QStringList>

namespace kinema {

// The projects and clips opened lately, newest first, kept in QSettings
// ("recentFiles") so every window and the next session share them. Each file
// is listed once, by its canonical path (symbolic links and "a/../a" resolved).
class RecentFiles : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxCount = 8;

    explicit RecentFiles(QObject* parent = nullptr);

    QStringList files() const;
    void add(const QString& path);     // moves it to the front; drops the oldest past kMaxCount
    void remove(const QString& path);  // a file that no longer opens
    void clear();

    // The canonical path of a file that exists, else its clean absolute path.
    static QString canonicalPath(const QString& path);
    // What a menu shows for each of `paths`: the file name, followed by as
    // many of its last folders as tell it from others of the same name
    // ("walk.bvh — mocap/a", "walk.bvh — mocap/b"), never fewer than two.
    static QStringList displayNames(const QStringList& paths);

signals:
    void changed();

private:
    void store(const QStringList& files);
};

}  // namespace kinema
