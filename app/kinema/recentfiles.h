#pragma once

#include <QObject>
#include <QStringList>

namespace kinema {

// The projects and clips opened lately, newest first, kept in QSettings
// ("recentFiles") so every window and the next session share them.
class RecentFiles : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxCount = 8;

    explicit RecentFiles(QObject* parent = nullptr);

    QStringList files() const;
    void add(const QString& path);     // moves it to the front; drops the oldest past kMaxCount
    void remove(const QString& path);  // a file that no longer opens
    void clear();

signals:
    void changed();

private:
    void store(const QStringList& files);
};

}  // namespace kinema
